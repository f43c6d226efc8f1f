// Decision latency of `usvplan live` from a fix to the command sent, with 20 AIS targets in
// play on scene 2: the gpsd TPV line decoded (libgps, as GpsdClient does: gps_unpack twice),
// heard by the loop (plausibility, projection), the tick (prediction of the 20 targets, the
// local planner "proposed"), the command encoded (APB, $PUSVS, JSON) and sent over loopback
// UDP. Goal: under 5 ms. The peer: the in-process Simulation's decision with the same 20 ships
// (LocalPlanner::decide on the simulator's context, and a whole Simulation::step).
//   build/bench/bench_live_latency [iterations]   (scene 2 found as `usvplan bench` finds it, or in $USVPLAN_SCENES)
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/live/autopilot.hpp"
#include "usvplan/live/udp.hpp"
#include "usvplan/live/units.hpp"
#include "usvplan/live/voyage_loop.hpp"
#include "usvplan/sim/simulator.hpp"
#ifdef USVPLAN_HAVE_GPSD
#include "usvplan/live/gpsd_decoder.hpp"
#endif

namespace usvplan {
namespace {

using Clock = std::chrono::steady_clock;

struct Figures {
  double median{0}, p99{0}, max{0};
};

Figures figures(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) { return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * static_cast<double>(ms.size())))]; };
  return {at(0.5), at(0.99), ms.back()};
}

constexpr int kTargets = 20;
constexpr UtcSeconds kT0 = 1797897600.0;

/// The 20 ships: a ring 80-270 m about p, each heading past it at 5 m/s.
std::vector<std::pair<Vec2, Vec2>> ring(Vec2 p) {
  std::vector<std::pair<Vec2, Vec2>> out;
  for (int i = 0; i < kTargets; ++i) {
    const double bearing = kTwoPi * i / kTargets + 0.3;
    out.push_back({p + Vec2::polar(80.0 + 10.0 * i, bearing), Vec2::polar(5.0, bearing + kPi + 0.5)});
  }
  return out;
}

int run(int iterations) {
  namespace fs = std::filesystem;
  const char* env = std::getenv("USVPLAN_SCENES");
  std::error_code ec;
  const fs::path dir = bench::findScenesDir(env ? std::optional<fs::path>(env) : std::nullopt, fs::read_symlink("/proc/self/exe", ec));
  Scenario sc = loadScenario(dir / "scene2-ships.yaml");
  const Vec2 own{-300, -300};  // on the route, clear of the islands
  const auto ships = ring(own);

#ifdef USVPLAN_HAVE_GPSD
  auto global = makeGlobalPlanner("coc-rrtstar", sc.params);
  auto local = makeLocalPlanner("proposed", sc);
  live::VoyageLoop loop(sc, *global, *local, {});
  live::GpsdDecoder decoder, unpack_again;
  const LocalProjection proj(live::kDefaultLiveOrigin);
  live::UdpReceiver autopilot(live::UdpEndpoint{"127.0.0.1", 0});
  live::UdpSender sender(live::UdpEndpoint{"127.0.0.1", autopilot.port()});
  const auto aisLine = [&](int i, UtcSeconds t) {
    const Vec2 p = ships[static_cast<std::size_t>(i)].first + ships[static_cast<std::size_t>(i)].second * (t - kT0);
    const Vec2 v = ships[static_cast<std::size_t>(i)].second;
    const LatLon g = proj.toLatLon(p);
    return fmt::format(R"({{"class":"AIS","device":"udp://x","type":1,"repeat":0,"mmsi":{},"scaled":false,"status":0,)"
                       R"("turn":-128,"speed":{},"accuracy":true,"lon":{},"lat":{},"course":{},"heading":{},"second":10,)"
                       R"("maneuver":0,"raim":false,"radio":0}})",
                       257990100 + i, live::ais::mpsToSpeed(v.norm()), live::ais::degreesToLongitude(g.lon),
                       live::ais::degreesToLatitude(g.lat), live::ais::degreesToCourse(live::headingToBearing(v.angle())),
                       live::ais::degreesToHeading(live::headingToBearing(v.angle())));
  };
  std::vector<double> live_ms;
  for (int k = 0; k < iterations + 50; ++k) {
    const UtcSeconds t = kT0 + 0.1 * k;
    if (k % 10 == 0)  // the targets report every second (outside the timing: not on the fix's path)
      for (int i = 0; i < kTargets; ++i) loop.hear(decoder.decode(aisLine(i, t), t));
    // The own ship holds its place (the geometry stays: every target in play all along).
    const LatLon g = proj.toLatLon(own);
    const std::string tpv = fmt::format(
        R"({{"class":"TPV","device":"udp://x","mode":3,"time":"{}","lat":{:.9f},"lon":{:.9f},"track":45.0,"speed":10.000}})",
        formatUtcTime(t), g.lat, g.lon);
    const auto t0 = Clock::now();
    (void)unpack_again.decode(tpv, t);  // GpsdClient: gps_read's unpack, then the decoder's
    loop.hear(decoder.decode(tpv, t));
    const live::LoopTick tick = loop.tick(t);
    const live::AutopilotLines lines = live::encodeAutopilot(tick.command);
    sender.send(lines.nmea());
    sender.send(lines.json);
    const auto t1 = Clock::now();
    while (autopilot.receive()) {
    }
    if (k >= 50) live_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());  // after the first plan
  }
  const Figures lf = figures(live_ms);
  std::printf("live, fix -> command sent (%d targets, %zu decisions): median %.3f ms, p99 %.3f ms, max %.3f ms  (goal < 5 ms: %s)\n",
              kTargets, live_ms.size(), lf.median, lf.p99, lf.max, lf.p99 < 5.0 ? "met" : "NOT met");
#else
  std::printf("live: built without libgps; the gpsd decoding is left out of the figures\n");
#endif

  // The peer: the simulator's own decision with the same 20 ships, told the truth.
  sc.ships.clear();
  for (int i = 0; i < kTargets; ++i) {
    Ship s;
    s.name = fmt::format("TS{}", i + 1);
    s.radius = 5.0;
    s.track = ShipTrack::constantVelocity(ships[static_cast<std::size_t>(i)].first, ships[static_cast<std::size_t>(i)].second);
    sc.ships.push_back(s);
  }
  auto g2 = makeGlobalPlanner("coc-rrtstar", sc.params);
  auto l2 = makeLocalPlanner("proposed", sc);
  std::vector<double> decide_ms, step_ms;
  Simulation sim(sc, *g2, *l2, {});
  for (int k = 0; k < iterations && !sim.done(); ++k) {
    const auto t0 = Clock::now();
    sim.step();
    step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    LocalContext ctx = sim.lastContext();
    const auto t1 = Clock::now();
    const LocalDecision d = l2->decide(ctx);
    decide_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t1).count());
    (void)d;
  }
  const Figures df = figures(decide_ms), sf = figures(step_ms);
  std::printf("in-process Simulation, decide (%d ships, %zu decisions): median %.3f ms, p99 %.3f ms, max %.3f ms\n", kTargets,
              decide_ms.size(), df.median, df.p99, df.max);
  std::printf("in-process Simulation, whole step (%zu steps): median %.3f ms, p99 %.3f ms, max %.3f ms\n", step_ms.size(),
              sf.median, sf.p99, sf.max);
  return 0;
}

}  // namespace
}  // namespace usvplan

int main(int argc, char** argv) {
  return usvplan::bench_main::guarded("bench_live_latency", [&] { return usvplan::run(argc > 1 ? std::atoi(argv[1]) : 2000); });
}
