#pragma once
// The tests' shorthand for a simulation named by its planners: the fields the tests set, then
// usvplan::simulate by name (the library's edge shorthand).
#include <string>

#include "usvplan/sim/simulator.hpp"

namespace usvplan::test_support {

struct NamedRun {
  const Scenario* scenario{nullptr};
  std::string global_planner{"coc-rrtstar"};
  std::string local_planner{"proposed"};
  SimOptions options{};
};

inline SimResult simulate(const NamedRun& run) {
  return usvplan::simulate(*run.scenario, run.global_planner, run.local_planner, run.options);
}

}  // namespace usvplan::test_support
