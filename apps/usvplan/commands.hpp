#pragma once
// Each sub-command registers itself on the CLI11 app and returns the exit code of its run.
// Exit codes (DESIGN.md): 0 done, 1 no feasible plan / goal not reached, 2 bad input.
#include <CLI/CLI.hpp>
#include <functional>

namespace usvplan::cli {

using Runner = std::function<int()>;

/// Each register function adds its sub-command to `app` and returns the function to run when
/// that sub-command was chosen.
Runner registerCheck(CLI::App& app);
Runner registerPlan(CLI::App& app);
Runner registerSimulate(CLI::App& app);
Runner registerBench(CLI::App& app);
Runner registerVessel(CLI::App& app);
Runner registerSweep(CLI::App& app);
Runner registerTune(CLI::App& app);
Runner registerRobust(CLI::App& app);
Runner registerParams(CLI::App& app);
Runner registerPlanners(CLI::App& app);
Runner registerLive(CLI::App& app);
Runner registerReplayLog(CLI::App& app);
Runner registerHil(CLI::App& app);

}  // namespace usvplan::cli
