// slungsim command line: wiring only, no physics here. Each subcommand is in its own file.

#include <signal.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <string>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "RenderDispatch.hpp"
#include "engine/BuildInfo.hpp"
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

/// First thing in main: from here on SIGINT/SIGTERM only ask the running command to stop (it
/// finishes the tick, writes what it has and exits 130). sigaction, not signal(): the handler
/// stays installed and interrupted system calls are restarted.
void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

/// Test hook, inert unless the environment asks: with SLUNGSIM_TEST_SIGTERM_AT_START=1 the
/// process sends itself SIGTERM right after installStopHandlers(), the earliest moment a signal
/// can be handled, so a test can provoke "a signal right after start" every time instead of
/// racing for it (tests/cli/CliRunFolderTest.cpp, Cli.SignalRightAfterStartIsHandledNotFatal).
void sigtermAtStartIfTestAsks() {
  const char* value = std::getenv("SLUNGSIM_TEST_SIGTERM_AT_START");
  if (value != nullptr && std::string(value) == "1") ::raise(SIGTERM);
}
}  // namespace

int main(int argc, char** argv) {
  installStopHandlers();
  sigtermAtStartIfTestAsks();
#if !SLUNGSIM_WITH_RENDER
  if (slungsim::cli::needsRenderer(argc, argv)) {
    slungsim::cli::execRenderer(argv);
    return slungsim::exit_code::kInternalError;
  }
#endif
  using namespace slungsim;
  CLI::App app{"slungsim - quadrotor with a slung mass on a hinged rod (Bullet physics)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("slungsim ") + slungsimVersion() + " (" +
                                        gitRevision() + ", " + buildType() + ", Bullet " +
                                        std::to_string(bulletVersion()) + " double)");

  cli::CommandList commands;
  cli::addRunCommands(app, commands);  // run, validate, list
  cli::addPlotCommand(app, commands);
  cli::addPlotSweepCommand(app, commands);
  cli::addReproduceCommand(app, commands);
  cli::addStudyCommand(app, commands);
#if SLUNGSIM_WITH_RENDER
  cli::addRenderCommand(app, commands);
#else
  // Listed for --help; never parsed here (main hands it to slungsim-render first).
  app.add_subcommand("render", "simulate and render a flight video / PNG frames (slungsim-render)")
      ->allow_extras();
#endif
  cli::addSweepCommand(app, commands);
  cli::addSchemaCommand(app, commands);
  cli::addCompareCommand(app, commands);
  cli::addReportCommand(app, commands);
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
