// Plans the installed scene 1 with A* through the installed library and prints the sailing time.
//   plan_scene1 [SCENARIO]     default: scene1-currents.yaml of the installed scenarios
#include <cstdio>
#include <exception>
#include <filesystem>

#include <usvplan/core/rng.hpp>
#include <usvplan/global/planner.hpp>
#include <usvplan/data/scenario_loader.hpp>
#include <usvplan/version.hpp>

int main(int argc, char** argv) {
  const std::filesystem::path file =
      argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::path(USVPLAN_SCENARIO_DIR) / "scene1-currents.yaml";
  try {
    const usvplan::Scenario scenario = usvplan::loadScenario(file);
    auto planner = usvplan::makeGlobalPlanner("astar", scenario.params);
    usvplan::Rng rng(1);
    const usvplan::PlanResult r = planner->plan(usvplan::PlanRequest::fromScenario(scenario), rng);
    std::printf("usvplan %s: %s with %s: %s, path %.1f m, sailing time %.2f s\n", usvplan::kVersion,
                file.filename().c_str(), r.planner.c_str(), r.feasible ? "feasible" : "infeasible",
                r.path_length, r.sailing_time);
    return r.feasible ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plan_scene1: %s\n", e.what());
    return 2;
  }
}
