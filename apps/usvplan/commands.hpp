#pragma once
// Each sub-command registers itself on the CLI11 app and returns the exit code of its run.
// Exit codes (DESIGN.md): 0 done, 1 no feasible plan / goal not reached, 2 bad input.
#include <CLI/CLI.hpp>
#include <functional>

namespace usvplan::cli {

using Runner = std::function<int()>;

/// The sub-commands in the order `usvplan --help` lists them: X(Name) for each registerName.
/// A new sub-command is one file with its register function and one entry here.
#define USVPLAN_CLI_COMMANDS(X) \
  X(Check) X(Plan) X(Simulate) X(Bench) X(Vessel) X(Sweep) X(Tune) X(Robust) X(Params) X(Planners) X(Live) X(ReplayLog) X(Hil)

/// Each register function adds its sub-command to `app` and returns the function to run when
/// that sub-command was chosen.
#define USVPLAN_DECLARE_COMMAND(Name) Runner register##Name(CLI::App& app);
USVPLAN_CLI_COMMANDS(USVPLAN_DECLARE_COMMAND)
#undef USVPLAN_DECLARE_COMMAND

}  // namespace usvplan::cli
