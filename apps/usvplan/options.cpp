#include "options.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "usvplan/core/error.hpp"

namespace usvplan::cli {

void addScenarioArgument(CLI::App& sub, std::string& scenario) {
  sub.add_option("scenario", scenario, "Scenario file (YAML, format 1)")->required();
}

void addGlobalPlannerOption(CLI::App& sub, const std::string& flag, std::string& planner) {
  sub.add_option(flag, planner, "Global planner (see `usvplan plan --help`)")->capture_default_str();
}

void addSeedOption(CLI::App& sub, std::uint64_t& seed) {
  sub.add_option("--seed", seed, "Random seed: the same seed gives the same run")->capture_default_str();
}

void addIterationsOption(CLI::App& sub, std::optional<std::uint64_t>& iterations) {
  sub.add_option("--iterations", iterations, "Global planner's iteration / expansion budget (default: the planner's)");
}

void addStartGoalOptions(CLI::App& sub, std::string& start, std::string& goal) {
  sub.add_option("--start", start, "Start position x,y in metres (default: the scenario's)");
  sub.add_option("--goal", goal, "Goal position x,y in metres (default: the scenario's)");
}

Vec2 parsePoint(const std::string& text, const char* option) {
  const auto bad = [&] {
    return InputError("", option, fmt::format("expected x,y in metres (e.g. -430,-346), got '{}'", text));
  };
  const auto comma = text.find(',');
  if (comma == std::string::npos) throw bad();
  const auto number = [&](const std::string& s) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) throw bad();
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) throw bad();
    return v;
  };
  return {number(text.substr(0, comma)), number(text.substr(comma + 1))};
}

}  // namespace usvplan::cli
