// usvplan live SCENARIO --gpsd HOST:PORT --autopilot udp://HOST:PORT [--log FILE] [--duration S] [--speed N]
// usvplan replay-log FILE
// usvplan hil SCENARIO --gpsd-udp HOST:PORT --listen udp://HOST:PORT [--speed N] [--json F]
//
// live: gpsd (libgps) -> the live loop (live/voyage_loop.hpp) -> the autopilot over UDP (APB +
// $PUSVS as one datagram, the JSON line as another). Stops on SIGINT/SIGTERM, --duration or at
// the goal, and says why. replay-log: the log into the same decisions, bit for bit.
// hil: the simulator as the boat: own NMEA and the ships' AIVDM to gpsd, steered by the
// commands heard on --listen; the judge's verdicts at the end. docs/live.md.
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "commands.hpp"
#include "options.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/live/aivdm.hpp"
#include "usvplan/live/autopilot.hpp"
#include "usvplan/live/nmea.hpp"
#include "usvplan/live/udp.hpp"
#include "usvplan/live/units.hpp"
#include "usvplan/live/voyage_loop.hpp"
#include "usvplan/report/sim_json.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/vessel/model.hpp"
#ifdef USVPLAN_HAVE_GPSD
#include "usvplan/live/gpsd_client.hpp"
#endif

namespace usvplan::cli {
namespace {

std::atomic<int> g_signal{0};
extern "C" void onSignal(int sig) { g_signal.store(sig); }

void installSignals() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

double wallNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// A clock that runs `speed` times real time from the moment it is made (speed 1: the system clock).
struct ScaledClock {
  double speed{1};
  double wall0{wallNow()};
  UtcSeconds now() const { return wall0 + speed * (wallNow() - wall0); }
  /// Real seconds until the scaled instant t.
  double wallUntil(UtcSeconds t) const { return (t - now()) / speed; }
};

std::optional<GeoOrigin> parseOrigin(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const Vec2 p = parsePoint(text, "--origin");
  if (!(std::abs(p.x) <= 90 && std::abs(p.y) <= 180)) throw InputError("", "--origin", "LAT,LON in degrees");
  return GeoOrigin{p.x, p.y};
}

void addSpeedOption(CLI::App& sub, double& speed) {
  sub.add_option("--speed", speed,
                 "Run the clock N times faster than real time (for a simulated boat: give hil and live the same N)")
      ->check(CLI::Range(0.01, 100.0))
      ->capture_default_str();
}

// ---------------------------------------------------------------------------------------------
// live

struct LiveOptions {
  std::string scenario;
  std::string gpsd{"127.0.0.1:2947"};
  std::string autopilot;
  std::string log;
  std::string global{"coc-rrtstar"};
  std::string local{"proposed"};
  std::string origin;
  std::uint64_t seed{1};
  std::optional<std::uint64_t> iterations;
  double duration{0};
  double speed{1};
  bool quiet{false};
};

#ifdef USVPLAN_HAVE_GPSD
int runLive(const LiveOptions& o) {
  const Scenario scenario = loadScenario(o.scenario);
  live::GpsdClientOptions go;
  live::parseGpsdAddress(o.gpsd, go, "--gpsd");
  const live::UdpEndpoint ap = live::parseUdpUrl(o.autopilot, "--autopilot");
  live::UdpSender sender(ap);
  std::ofstream log;
  if (!o.log.empty()) {
    log.open(o.log, std::ios::binary);
    if (!log) throw InputError("", "--log", fmt::format("cannot write '{}'", o.log));
  }
  auto global = makeGlobalPlanner(o.global, scenario.params);
  auto local = makeLocalPlanner(o.local, scenario);
  live::LoopStart start;
  start.scenario = std::filesystem::absolute(o.scenario).string();
  start.global_planner = o.global;
  start.local_planner = o.local;
  start.seed = o.seed;
  start.iterations = o.iterations;
  start.origin = parseOrigin(o.origin);

  live::VoyageLoopOptions lo;
  lo.seed = o.seed;
  if (o.iterations) lo.global_budget.iterations = *o.iterations;
  lo.origin = start.origin;
  if (log.is_open()) {
    log << live::logStartRecord(start) << '\n';
    lo.log = [&log](const std::string& rec) { log << rec << '\n'; };
  }
  const bool quiet = o.quiet;
  lo.say = [quiet](const std::string& text) {
    if (!quiet) std::cerr << "live: " << text << '\n';
  };
  live::VoyageLoop loop(scenario, *global, *local, lo);

  const ScaledClock clock{o.speed};
  go.clock = [&clock] { return clock.now(); };
  // The back-off is in real seconds; at --speed N a boat N times faster needs it N times shorter.
  go.initial_backoff /= std::max(1.0, o.speed);
  go.max_backoff /= std::max(1.0, o.speed);
  live::GpsdClient client(go);
  installSignals();

  const double period = loop.controlPeriod();
  const UtcSeconds t0 = clock.now();
  UtcSeconds next_tick = t0;
  std::size_t ticks = 0, dropped = 0;
  std::string why;
  int code = 0;
  for (;;) {
    if (const int sig = g_signal.load()) {
      why = sig == SIGINT ? "SIGINT" : "SIGTERM";
      break;
    }
    const double wait = std::max(0.0, clock.wallUntil(next_tick));
    for (const live::GpsdReport& r : client.poll(std::chrono::milliseconds(static_cast<long>(std::ceil(wait * 1000.0)))))
      loop.hear(r);
    const UtcSeconds now = clock.now();
    if (now < next_tick) continue;
    const live::LoopTick tick = loop.tick(now);
    ++ticks;
    const live::AutopilotLines lines = live::encodeAutopilot(tick.command);
    if (!sender.send(lines.nmea())) ++dropped;
    if (!sender.send(lines.json)) ++dropped;
    if (log.is_open()) log.flush();
    next_tick += period;
    if (next_tick < now) next_tick = now + period;  // fell behind (a long plan): no burst of catch-up ticks
    if (tick.arrived) {
      why = "at the goal";
      break;
    }
    if (o.duration > 0 && now - t0 >= o.duration) {
      why = fmt::format("--duration {:g} s is up", o.duration);
      code = 0;
      break;
    }
  }
  std::cerr << fmt::format("live: stopped ({}) after {:.1f} s, {} decisions sent{}, {} replan(s)\n", why, clock.now() - t0,
                           ticks, dropped ? fmt::format(" ({} datagrams dropped)", dropped) : "", loop.replans());
  return code;
}

int runReplay(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot read the log");
  struct Holder {
    Scenario scenario;
    std::unique_ptr<GlobalPlanner> global;
    std::unique_ptr<LocalPlanner> local;
  };
  std::unique_ptr<Holder> holder;
  const live::ReplayOutcome out = live::replayLog(in, file, [&holder](const live::LoopStart& s) {
    holder = std::make_unique<Holder>();
    holder->scenario = loadScenario(s.scenario);
    holder->global = makeGlobalPlanner(s.global_planner, holder->scenario.params);
    holder->local = makeLocalPlanner(s.local_planner, holder->scenario);
    live::VoyageLoopOptions lo;
    lo.seed = s.seed;
    if (s.iterations) lo.global_budget.iterations = *s.iterations;
    lo.origin = s.origin;
    return std::make_unique<live::VoyageLoop>(holder->scenario, *holder->global, *holder->local, lo);
  });
  std::cout << out.message << '\n';
  return out.identical ? 0 : 1;
}
#else
int runLive(const LiveOptions&) {
  throw InputError("", "live", "this usvplan was built without libgps (USVPLAN_WITH_GPSD): no gpsd client");
}
int runReplay(const std::string&) {
  throw InputError("", "replay-log", "this usvplan was built without libgps (USVPLAN_WITH_GPSD): cannot decode the log");
}
#endif

// ---------------------------------------------------------------------------------------------
// hil

struct HilOptions {
  std::string scenario;
  std::string gpsd_udp;
  std::string listen;
  std::string global{"coc-rrtstar"};
  std::string origin;
  std::string json;
  std::uint64_t seed{1};
  double speed{1};
  double fix_rate{5};
  double ais_interval{2};
  double static_interval{30};
  double wait{60};
  double command_timeout{2};
  double silence{10};
  double arrival_slack{1};
  std::uint32_t first_mmsi{257990001};
};

/// The hil vessel's local planner: the last command heard from the autopilot link.
class RemoteCommand : public LocalPlanner {
 public:
  std::string name() const override { return "remote (hil)"; }
  LocalDecision decide(const LocalContext&) override { return {command, note}; }
  VesselCommand command;
  std::string note;
  bool arrived{false};  ///< the planner said "arrived" (the JSON line)
};

/// Reads one datagram of commands: $PUSVS first, else the JSON line, else APB's heading to steer
/// (a proportional turn). Returns whether it held a command, and its mode.
bool readCommand(const std::string& datagram, const VesselState& own, const VesselSpec& vessel, double east,
                 RemoteCommand& out, char& mode) {
  std::optional<live::ApbFields> apb;
  for (std::string_view line : live::splitNmeaLines(datagram)) {
    if (!line.empty() && line.front() == '{') {
      try {
        const auto j = nlohmann::json::parse(line);
        if (j.value("class", "") != "USVPLAN.CMD") continue;
        out.command = {j.at("speed").get<double>(), j.at("r").get<double>()};
        const std::string m = j.value("mode", std::string("A"));
        mode = m.empty() ? 'A' : m.front();  // "" is no mode: front() of it is undefined
        out.note = j.value("note", "");
        // The loop's stop at the goal (its note; "arrived" is APB's arrival circle of the waypoint).
        out.arrived = out.arrived || out.note.rfind("safe state: at the goal", 0) == 0;
        return true;
      } catch (const std::exception&) {
        continue;
      }
    }
    const auto s = live::parseNmea(line);
    if (!s) continue;
    if (s->address == "PUSVS") {
      if (const auto d = live::decodeSpeedDemand(*s, 0.0)) {
        out.command = {d->speed, live::turnRateToYawRate(d->turn_rate)};
        mode = static_cast<char>(d->mode);
        return true;
      }
    } else if (s->formatter == "APB") {
      if (const auto a = live::decodeApb(*s)) apb = *a;
    }
  }
  if (apb) {
    const double err = angleDiff(live::bearingToHeading(apb->heading_to_steer, east), own.heading);
    out.command = {apb->valid ? vessel.speed : 0.0, std::clamp(0.5 * err, -vessel.max_yaw_rate, vessel.max_yaw_rate)};
    mode = apb->valid ? 'A' : 'V';
    return true;
  }
  return false;
}

int runHil(const HilOptions& o) {
  const Scenario scenario = loadScenario(o.scenario);
  if (!scenario.fleet.empty()) throw InputError(o.scenario, "fleet", "hil sails one vessel");
  const live::UdpEndpoint to = live::parseUdpUrl(o.gpsd_udp, "--gpsd-udp", false, true);
  const live::UdpEndpoint at = live::parseUdpUrl(o.listen, "--listen", true);
  live::UdpSender gpsd(to);
  live::UdpReceiver commands(at);
  const LocalProjection projection(parseOrigin(o.origin).value_or(scenario.origin.value_or(live::kDefaultLiveOrigin)));
  auto global = makeGlobalPlanner(o.global, scenario.params);
  RemoteCommand remote;
  SimOptions so;
  so.seed = o.seed;
  Simulation sim(scenario, *global, remote, so);
  installSignals();
  std::cerr << fmt::format("hil: the boat of {} sends NMEA and AIVDM to {}, hears commands on udp://{}:{}, {:g}x real time\n",
                           scenario.name, to.url(), at.host, commands.port(), o.speed);

  const UtcSeconds utc0 = std::floor(wallNow());
  unsigned seq = 0;
  const auto emitState = [&](double t, const VesselState& s) {
    const double east = projection.eastAngle(s.position);
    const LatLon g = projection.toLatLon(s.position);
    const Vec2 v = VesselModel::groundVelocity(s, scenario.current->at(s.position, t));
    live::OwnShipNmea n;
    n.utc = utc0 + t;
    n.lat = g.lat;
    n.lon = g.lon;
    n.sog_knots = live::mpsToKnots(v.norm());
    n.cog_deg = live::headingToBearing(v.norm() > 1e-9 ? v.angle() : s.heading, east);
    n.heading_deg = live::headingToBearing(s.heading, east);
    gpsd.send(live::encodeHdt(n));
    gpsd.send(live::encodeGga(n));
    gpsd.send(live::encodeRmc(n));
  };
  const auto emitOwn = [&](double t) { emitState(t, sim.own()); };
  const auto emitShips = [&](double t, bool statics) {
    const auto& ships = sim.ships();
    for (std::size_t i = 0; i < ships.size(); ++i) {
      const auto mmsi = static_cast<std::uint32_t>(o.first_mmsi + i);
      const LatLon g = projection.toLatLon(ships[i].position);
      const double east = projection.eastAngle(ships[i].position);
      live::AisPositionA m;
      m.mmsi = mmsi;
      m.nav_status = 0;
      m.sog = live::mpsToKnots(ships[i].velocity.norm());
      m.lat = g.lat;
      m.lon = g.lon;
      m.cog = live::headingToBearing(ships[i].velocity.angle(), east);
      m.heading = m.cog;
      m.second = static_cast<unsigned>(std::fmod(std::floor(utc0 + t), 60.0));
      m.accuracy = true;
      for (const std::string& s : live::encodeAivdm(m)) gpsd.send(s);
      if (statics) {
        live::AisStaticVoyage sv;
        sv.mmsi = mmsi;
        sv.name = scenario.ships[i].name;
        sv.callsign = fmt::format("HIL{}", i + 1);
        sv.ship_type = 70;
        const auto half = static_cast<unsigned>(std::lround(scenario.ships[i].radius));
        sv.to_bow = sv.to_stern = half;
        sv.to_port = sv.to_starboard = std::max(1u, half / 2);
        sv.destination = "HIL";
        live::AivdmOptions ao;
        ao.sequence_id = seq;
        seq = (seq + 1) % 10;
        for (const std::string& s : live::encodeAivdm(sv, ao)) gpsd.send(s);
      }
    }
  };
  double last_command_wall = 0;  // steady seconds of the last command heard
  const auto steadyNow = [] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); };
  const auto drain = [&](double wall_seconds) -> bool {  // true when an autonomous command arrived
    bool autonomous = false;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(0.0, wall_seconds));
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      const auto d = commands.receive(std::max(std::chrono::milliseconds{0}, left));
      if (d) {
        char mode = 'A';
        const VesselState& s = sim.own();
        if (readCommand(*d, s, scenario.vessel, projection.eastAngle(s.position), remote, mode)) {
          if (mode == 'V') remote.command = {0.0, 0.0};  // void: the boat's own failsafe, stop
          autonomous = autonomous || mode == 'A';
          last_command_wall = steadyNow();
        }
        continue;
      }
      if (std::chrono::steady_clock::now() >= until || g_signal.load()) return autonomous;
    }
  };

  // Before the clock starts: the boat lies at its start, reporting, until the planner steers.
  const double fix_period = 1.0 / o.fix_rate;
  double waited = 0;
  emitShips(0.0, true);
  bool started = false;
  while (waited < o.wait && !g_signal.load()) {
    emitState(0.0, sim.own());  // underway at service speed, as the simulation starts
    if (std::fmod(waited, o.ais_interval) < fix_period / o.speed) emitShips(0.0, false);
    if (drain(fix_period / o.speed)) {
      started = true;
      break;
    }
    waited += fix_period / o.speed;
  }
  if (!started) {
    std::cerr << fmt::format("hil: no autonomous command heard on udp://{}:{} in {:g} s\n", at.host, commands.port(), o.wait);
    return 1;
  }
  std::cerr << "hil: the first command is in; the voyage starts\n";

  const auto wall0 = std::chrono::steady_clock::now();
  double next_fix = 0, next_ais = o.ais_interval, next_static = o.static_interval;
  std::string silent;
  std::optional<double> live_arrival;  // the boat's distance from the goal when the planner said it had arrived
  while (!sim.done() && !g_signal.load()) {
    const double t = sim.time();
    if (remote.arrived) {
      live_arrival = distance(sim.own().position, scenario.goal.position);
      break;
    }
    if ((steadyNow() - last_command_wall) * o.speed > o.silence) {
      silent = fmt::format("no command heard for {:g} simulated s: the planner is gone", o.silence);
      break;
    }
    if ((steadyNow() - last_command_wall) * o.speed > o.command_timeout && (remote.command.u != 0.0 || remote.command.r != 0.0)) {
      remote.command = {0.0, 0.0};  // the boat's own failsafe: stop
      std::cerr << fmt::format("hil: no command for {:g} simulated s: stopping the boat\n", o.command_timeout);
    }
    const double ahead =
        t / o.speed - std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    drain(ahead);
    if (t >= next_fix - 1e-9) {
      emitOwn(t);
      next_fix += fix_period;
    }
    if (t >= next_ais - 1e-9) {
      const bool statics = t >= next_static - 1e-9;
      emitShips(t, statics);
      next_ais += o.ais_interval;
      if (statics) next_static += o.static_interval;
    }
    sim.step();
  }
  const bool interrupted = g_signal.load() != 0;
  const SimResult& r = sim.finish();
  std::string after;
  if (r.reached_goal && !interrupted) {
    // The judge has its figures; the boat sails on under the commands until the planner, which
    // only estimates where the boat is, sees the goal too and stops commanding.
    const auto model = makeVesselModel(scenario.vessel);
    VesselState s = sim.own();
    const double dt = 0.1, t_goal = sim.time();
    double t = t_goal, next = t_goal;
    while (!g_signal.load() && !remote.arrived && steadyNow() - last_command_wall < 1.0 && t - t_goal < o.silence) {
      if (t >= next - 1e-9) {
        emitState(t, s);
        next += fix_period;
      }
      drain(dt / o.speed);
      s = model->step(s, remote.command, scenario.current->at(s.position, t), dt);
      t += dt;
    }
    after = fmt::format("  after the goal: the commands stopped {:.1f} s later, {:.1f} m from the goal\n", t - t_goal,
                        distance(s.position, scenario.goal.position));
  }
  std::string s = fmt::format("hil: {} after {:.1f} s: {}\n", interrupted ? "interrupted" : silent.empty() ? "done" : silent,
                              sim.time(), r.reached_goal ? r.message : "goal not reached");
  s += fmt::format("  sailed {:.1f} m in {:.2f} s; {} collision(s)\n", r.path_length, r.sailing_time, r.collisions);
  s += after;
  if (live_arrival)
    s += fmt::format("  the planner stopped at the goal by its estimate at t = {:.2f} s, {:.2f} m from it (tolerance {:g} m)\n",
                     sim.time(), *live_arrival, scenario.goal.tolerance);
  for (const CollisionEvent& e : r.collision_events)
    s += fmt::format("  collision with {} at t = {:.2f} s, ({:.1f}, {:.1f})\n", e.with, e.t, e.position.x, e.position.y);
  for (const EncounterRecord& e : r.encounters)
    s += fmt::format("  {}: {}, CPA {:.1f} m at t = {:.1f} s ({} of the own ship), {}\n", e.ship, e.type, e.cpa, e.t_cpa,
                     e.side, e.compliant ? "compliant" : "NOT compliant: " + e.reason);
  std::cout << s << std::flush;
  if (!o.json.empty()) {
    std::ofstream out(o.json, std::ios::binary);
    if (!out) throw InputError("", "--json", fmt::format("cannot write '{}'", o.json));
    SimJsonOptions jo;
    nlohmann::json j = simResultToJson(r, &scenario, jo);
    j["hil"] = {{"planner_arrived", remote.arrived},
                {"arrival_distance", live_arrival ? nlohmann::json(*live_arrival) : nlohmann::json(nullptr)},
                {"arrival_time", live_arrival ? nlohmann::json(sim.time()) : nlohmann::json(nullptr)}};
    out << j.dump(2) << '\n';
  }
  return r.reached_goal || (live_arrival && *live_arrival <= scenario.goal.tolerance + o.arrival_slack) ? 0 : 1;
}

}  // namespace

Runner registerLive(CLI::App& app) {
  auto o = std::make_shared<LiveOptions>();
  CLI::App* sub = app.add_subcommand("live", "Sail a real vessel: GNSS and AIS from gpsd, commands to an autopilot over UDP");
  addScenarioArgument(*sub, o->scenario);
  sub->add_option("--gpsd", o->gpsd, "gpsd's HOST:PORT")->capture_default_str();
  sub->add_option("--autopilot", o->autopilot, "Where the commands go: udp://HOST:PORT (APB + $PUSVS, then a JSON line)")
      ->required();
  sub->add_option("--log", o->log, "Write everything heard and commanded as JSON lines to FILE (usvplan replay-log reads it)");
  sub->add_option("--duration", o->duration, "Stop after S seconds (0: at the goal or a signal)")->check(CLI::NonNegativeNumber);
  addGlobalPlannerOption(*sub, "--global", o->global);
  sub->add_option("--local", o->local, "Local planner: " + joinNames(localPlannerNames()))->capture_default_str();
  addSeedOption(*sub, o->seed);
  addIterationsOption(*sub, o->iterations);
  sub->add_option("--origin", o->origin, "LAT,LON of the scenario's (0, 0) when it has no origin: (default 59.9,10.6)");
  addSpeedOption(*sub, o->speed);
  sub->add_flag("--quiet", o->quiet, "Say only why it stopped");
  return [o] { return runLive(*o); };
}

Runner registerReplayLog(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("replay-log", "Replay a `usvplan live` log into the same decisions (exit 0: identical)");
  sub->add_option("FILE", *file, "The log (live --log)")->required();
  return [file] { return runReplay(*file); };
}

Runner registerHil(CLI::App& app) {
  auto o = std::make_shared<HilOptions>();
  CLI::App* sub = app.add_subcommand("hil", "The simulator as the boat: own NMEA and ships' AIS to gpsd, steered by live's commands");
  addScenarioArgument(*sub, o->scenario);
  sub->add_option("--gpsd-udp", o->gpsd_udp, "gpsd's UDP source, HOST:PORT (gpsd ... udp://HOST:PORT)")->required();
  sub->add_option("--listen", o->listen, "Where the commands arrive: udp://HOST:PORT (live --autopilot)")->required();
  addGlobalPlannerOption(*sub, "--global", o->global);
  addSeedOption(*sub, o->seed);
  sub->add_option("--origin", o->origin, "LAT,LON of the scenario's (0, 0) when it has no origin: (default 59.9,10.6)");
  addSpeedOption(*sub, o->speed);
  sub->add_option("--fix-rate", o->fix_rate, "Own-ship fixes (HDT, GGA, RMC) per simulated second")
      ->check(CLI::Range(0.1, 50.0))
      ->capture_default_str();
  sub->add_option("--ais-interval", o->ais_interval, "Simulated seconds between each ship's AIS position reports (type 1)")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  sub->add_option("--wait", o->wait, "Real seconds to wait for the first autonomous command")->capture_default_str();
  sub->add_option("--command-timeout", o->command_timeout, "Simulated seconds without a command before the boat stops itself")
      ->capture_default_str();
  sub->add_option("--silence", o->silence, "Simulated seconds without a command before hil ends the voyage")->capture_default_str();
  sub->add_option("--arrival-slack", o->arrival_slack,
                  "m: the planner's own arrival counts as the goal's when the boat is within the tolerance plus this (exit 0)")
      ->capture_default_str();
  sub->add_option("--json", o->json, "Write the result (collisions, encounters, the judge's verdicts) as JSON to F");
  return [o] { return runHil(*o); };
}

}  // namespace usvplan::cli
