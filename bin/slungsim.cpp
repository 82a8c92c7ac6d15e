// slungsim command line: wiring only, no physics here. Each subcommand is in its own file.

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim::cli {

std::atomic<bool>& stopRequested() {
  static std::atomic<bool> flag{false};
  return flag;
}

}  // namespace slungsim::cli

namespace {
extern "C" void onSignal(int) {
  slungsim::cli::stopRequested().store(true);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace slungsim;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  CLI::App app{"slungsim - quadrotor with a slung mass on a hinged rod (Bullet physics)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "slungsim 0.1.0");

  cli::CommandList commands;
  cli::addRunCommands(app, commands);  // run, validate, list
  cli::addPlotCommand(app, commands);
  cli::addReproduceCommand(app, commands);
  cli::addStudyCommand(app, commands);
  cli::addRenderCommand(app, commands);
  // Further subcommands register here, one line each.

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_code::kOk : exit_code::kBadInput;
  }
  try {
    for (const cli::CommandRegistration& c : commands) {
      if (c.subcommand->parsed()) return c.action();
    }
  } catch (const ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_code::kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: invalid parameter: " << e.what() << "\n";
    return exit_code::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_code::kInternalError;
  }
  return exit_code::kInternalError;
}
