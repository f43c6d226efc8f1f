// Cost of sensing as at sea (docs/simulation.md, "Sensing"): the sense stage with the issue's
// AIS (10 s, latency 1 s, noise, 5 % dropout) and radar (3 km, 2.5 s sweep) for 1, 5 and 10
// ships, a 100 s voyage of 1000 control cycles per iteration. `per_cycle` is the time of one
// cycle (sensor reports due, the Kalman updates, the predictions for the planner, the scoring),
// to set beside the ~0.6 ms `proposed` takes to decide with 10 ships (bench_dwa).
//   build/bench/bench_sensing --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "usvplan/sim/sensing.hpp"

namespace usvplan {
namespace {

constexpr int kCycles = 1000;
constexpr double kDt = 0.1;

Scenario sensedScene(int n) {
  Scenario s;
  s.name = "bench-sensing";
  for (int i = 0; i < n; ++i) {
    Ship ship;
    ship.name = "TS" + std::to_string(i + 1);
    ship.radius = 5.0;
    const double bearing = kTwoPi * i / n + 0.3;
    ship.track = ShipTrack::constantVelocity(Vec2::polar(800.0 + 40.0 * i, bearing), Vec2::polar(5.0, bearing + kPi + 0.5));
    s.ships.push_back(std::move(ship));
  }
  SensingSpec spec;
  spec.ais.interval = 10.0;
  spec.radar = RadarSensingSpec{};
  s.sensing = spec;
  return s;
}

void BM_SenseCycle(benchmark::State& state) {
  const Scenario s = sensedScene(static_cast<int>(state.range(0)));
  std::vector<ShipState> truth(s.ships.size());
  std::vector<ObservedShip> out;
  std::vector<SimEvent> events;
  for (auto _ : state) {
    SensedTraffic sensed(s, TrackerParams{});
    events.clear();
    for (int k = 0; k < kCycles; ++k) {
      const double t = kDt * k;
      for (std::size_t i = 0; i < s.ships.size(); ++i) truth[i] = s.ships[i].at(t);
      const Vec2 own = Vec2{7.0, 7.0} * t;
      sensed.sense(t, own, truth, out, events);
      benchmark::DoNotOptimize(out.data());
    }
  }
  state.counters["per_cycle"] =
      benchmark::Counter(kCycles, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_SenseCycle)->Arg(1)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace usvplan

BENCHMARK_MAIN();
