// Decision time of the DWA local planners per control cycle with 1, 5 and 10 ships in range,
// near two islands (so the island clearance queries run too). Target: <= 1 ms median with 10
// ships for "proposed" at the default sample counts and horizon (docs/local-planners.md).
//   build-*/bench/bench_dwa --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/local/dwa.hpp"
#include "usvplan/sim/sim_params.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan {
namespace {

/// One spiral eddy and two islands (inflated by eq. 2) about the own ship's line to the goal.
Scenario benchScene() {
  return loadScenarioFromString(R"(format: 1
name: bench-dwa
bounds: [[-500, -500], [500, 500]]
start: {position: [0, 0], heading: 0.1}
goal: {position: [400, 0]}
vessel: {speed: 10, max_yaw_rate: 0.8, max_accel: 2, max_yaw_accel: 1.6, radius: 3}
current:
  eddies:
    - {center: [80, -120], a: [150, 150], core_radius: 20}
obstacles:
  inflation: 1.3
  static:
    - polygon: [[50, 25], [75, 25], [75, 50], [50, 50]]
    - polygon: [[30, -70], [55, -70], [55, -40], [30, -40]]
)",
                                ".", "bench-dwa");
}

/// n ships on a ring around the own ship, each heading past it (0.5 rad off) at 5 m/s.
std::vector<ObservedShip> ring(int n) {
  std::vector<ObservedShip> ships;
  for (int i = 0; i < n; ++i) {
    const double bearing = kTwoPi * i / n + 0.3;
    const Vec2 p = Vec2::polar(70.0 + 12.0 * i, bearing);
    ships.push_back({"TS" + std::to_string(i + 1), 5.0, p, Vec2::polar(5.0, bearing + kPi + 0.5)});
  }
  return ships;
}

void decide(benchmark::State& state, const char* planner_name) {
  const Scenario s = benchScene();
  const auto model = makeKinematicModel(s.vessel);
  auto planner = makeLocalPlanner(planner_name, s.params);
  LocalContext ctx;
  ctx.scenario = &s;
  ctx.model = model.get();
  ctx.own.heading = 0.1;
  ctx.own.u = s.vessel.speed;
  ctx.ships = ring(static_cast<int>(state.range(0)));
  ctx.lookahead = {40, 5};
  ctx.goal = {400, 0};
  ctx.dt = 1.0 / SimParams::from(s.params).control_rate;
  for (auto _ : state) {
    LocalDecision d = planner->decide(ctx);
    benchmark::DoNotOptimize(d);
    ctx.t += ctx.dt;  // the latch sees time pass; the geometry stays (worst case: every ship in play)
  }
  const DwaParams dwa = DwaParams::from(s.params);
  state.counters["samples"] = dwa.dwa_speed_samples * dwa.dwa_yaw_samples;
}

void BM_DwaDecide(benchmark::State& state) { decide(state, "dwa"); }
void BM_ProposedDecide(benchmark::State& state) { decide(state, "proposed"); }

BENCHMARK(BM_DwaDecide)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ProposedDecide)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace usvplan

BENCHMARK_MAIN();
