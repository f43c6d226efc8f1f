#pragma once
// The options several sub-commands share (plan, simulate, sweep): one registration, one help
// text and one parser each, so that they read and behave alike everywhere.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "usvplan/core/vec2.hpp"

namespace usvplan::cli {

/// The positional scenario file (required).
void addScenarioArgument(CLI::App& sub, std::string& scenario);
/// The global planner by name, as `flag` (--global, --planner); its default shown.
void addGlobalPlannerOption(CLI::App& sub, const std::string& flag, std::string& planner);
/// --seed N (its default shown).
void addSeedOption(CLI::App& sub, std::uint64_t& seed);
/// --iterations N: the global planner's iteration budget.
void addIterationsOption(CLI::App& sub, std::optional<std::uint64_t>& iterations);
/// --start x,y and --goal x,y in metres, each replacing the scenario's (see parsePoint).
void addStartGoalOptions(CLI::App& sub, std::string& start, std::string& goal);

/// "x,y" in metres; anything else is bad input naming the option.
Vec2 parsePoint(const std::string& text, const char* option);

}  // namespace usvplan::cli
