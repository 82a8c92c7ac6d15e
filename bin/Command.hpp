#pragma once
// Each subcommand lives in its own file and registers itself with the CLI11 app: it adds its
// options and returns the action to run when it was chosen. main() only wires them together.

#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <vector>

namespace slungsim::cli {

struct CommandRegistration {
  CLI::App* subcommand;
  std::function<int()> action;
};

/// Set by SIGINT/SIGTERM; long-running commands poll it and stop cleanly.
std::atomic<bool>& stopRequested();

using CommandList = std::vector<CommandRegistration>;

void addRunCommands(CLI::App& app, CommandList& commands);       ///< run, validate, list
void addPlotCommand(CLI::App& app, CommandList& commands);       ///< plot
void addPlotSweepCommand(CLI::App& app, CommandList& commands);  ///< plot-sweep
void addReproduceCommand(CLI::App& app, CommandList& commands);  ///< reproduce
void addStudyCommand(CLI::App& app, CommandList& commands);      ///< study drag
void addRenderCommand(CLI::App& app, CommandList& commands);
void addSweepCommand(CLI::App& app, CommandList& commands);   ///< sweep, sweep merge, sweep slurm
void addSchemaCommand(CLI::App& app, CommandList& commands);  ///< schema
void addReportCommand(CLI::App& app, CommandList& commands);  ///< report

/// compare: finished runs side by side (bin/CompareCommand.cpp)
void addCompareCommand(CLI::App& app, CommandList& commands);

}  // namespace slungsim::cli
