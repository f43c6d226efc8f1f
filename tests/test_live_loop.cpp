// The live loop (live/voyage_loop.hpp; docs/live.md, "The loop"): its faults in process (the fix
// lost for 10 s, a stale target, an implausible fix, garbage), the replay of its log bit for bit,
// and the whole loop with real processes: a gpsd child (tests/gpsd_fixture.hpp), `usvplan hil`
// as the boat and `usvplan live` steering it on scene 2; gpsd killed and restarted under a
// running `live`; a gpsfake replay of a recorded head-on encounter.
#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"
#include "gpsd_fixture.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/live/aivdm.hpp"
#include "usvplan/live/gpsd_decoder.hpp"
#include "usvplan/live/nmea.hpp"
#include "usvplan/live/udp.hpp"
#include "usvplan/live/units.hpp"
#include "usvplan/live/voyage_loop.hpp"
#include "usvplan/sim/simulator.hpp"

namespace fs = std::filesystem;
using namespace usvplan;
using namespace usvplan::live;
using usvplan::cli_test::kScenes;
using usvplan::cli_test::scratchDir;
using usvplan::cli_test::slurp;

namespace {

constexpr UtcSeconds kT0 = 1797897600.0;  // 2026-12-22T00:00:00Z

/// A loop on scene 2 fed with gpsd JSON lines made here and decoded by the real decoder, so
/// that its log replays.
struct LoopRig {
  Scenario scenario = loadScenario(kScenes / "scene2-ships.yaml");
  std::unique_ptr<GlobalPlanner> global = makeGlobalPlanner("coc-rrtstar", scenario.params);
  std::unique_ptr<LocalPlanner> local = makeLocalPlanner("proposed", scenario);
  LocalProjection projection{kDefaultLiveOrigin};
  GpsdDecoder decoder;
  std::ostringstream log;
  std::vector<std::string> notes;
  std::unique_ptr<VoyageLoop> loop;

  LoopRig() {
    LoopStart s;
    s.scenario = (kScenes / "scene2-ships.yaml").string();
    s.global_planner = "coc-rrtstar";
    s.local_planner = "proposed";
    log << logStartRecord(s) << '\n';
    VoyageLoopOptions o;
    o.log = [this](const std::string& r) { log << r << '\n'; };
    o.say = [this](const std::string& n) { notes.push_back(n); };
    loop = std::make_unique<VoyageLoop>(scenario, *global, *local, o);
  }

  void line(const std::string& json, UtcSeconds t) { loop->hear(decoder.decode(json, t)); }
  /// A TPV at scenario point p, heading and course `bearing` (degrees true), speed m/s.
  void fix(UtcSeconds t, Vec2 p, double bearing, double speed) {
    const LatLon g = projection.toLatLon(p);
    line(fmt::format(R"({{"class":"ATT","device":"udp://x","heading":{:.3f}}})", bearing), t);
    line(fmt::format(R"({{"class":"TPV","device":"udp://x","mode":3,"time":"{}","lat":{:.9f},"lon":{:.9f},)"
                     R"("track":{:.4f},"speed":{:.3f}}})",
                     formatUtcTime(t), g.lat, g.lon, bearing, speed),
         t);
  }
  void ais(UtcSeconds t, std::uint32_t mmsi, Vec2 p, double bearing, double speed) {
    const LatLon g = projection.toLatLon(p);
    line(fmt::format(R"({{"class":"AIS","device":"udp://x","type":1,"repeat":0,"mmsi":{},"scaled":false,"status":0,)"
                     R"("turn":-128,"speed":{},"accuracy":true,"lon":{},"lat":{},"course":{},"heading":{},"second":10,)"
                     R"("maneuver":0,"raim":false,"radio":0}})",
                     mmsi, ais::mpsToSpeed(speed), ais::degreesToLongitude(g.lon), ais::degreesToLatitude(g.lat),
                     ais::degreesToCourse(bearing), ais::degreesToHeading(bearing)),
         t);
  }
  bool noted(const std::string& text) const {
    for (const auto& n : notes)
      if (n.find(text) != std::string::npos) return true;
    return false;
  }
};

/// The own ship sails straight along scene 2's start heading (45° true) at 10 m/s.
Vec2 straight(double t) { return Vec2{-410, -410} + Vec2{std::cos(kPi / 4), std::sin(kPi / 4)} * (10.0 * t); }

}  // namespace

TEST(LiveLoop, NoFixYetIsTheSafeState) {
  LoopRig rig;
  const LoopTick t = rig.loop->tick(kT0);
  EXPECT_TRUE(t.safe_state);
  EXPECT_EQ(t.command.mode, DemandMode::SafeState);
  EXPECT_EQ(t.decision.command.u, 0.0);
  EXPECT_EQ(t.decision.command.r, 0.0);
  EXPECT_TRUE(rig.noted("safe state (stop): no fix yet"));
  EXPECT_FALSE(rig.loop->planned());
}

TEST(LiveLoop, FixLostForTenSecondsCommandsStopThenResumes) {
  LoopRig rig;
  std::vector<LoopTick> ticks;
  double t = 0;
  for (; t < 5.0 - 1e-9; t += 0.1) {  // 5 s of fixes at 5 Hz, ticks at 10 Hz
    if (std::fmod(std::round(t * 10), 2.0) == 0) rig.fix(kT0 + t, straight(t), 45.0, 10.0);
    ticks.push_back(rig.loop->tick(kT0 + t));
  }
  EXPECT_TRUE(rig.loop->planned());
  EXPECT_FALSE(ticks.back().safe_state);
  EXPECT_EQ(ticks.back().command.mode, DemandMode::Autonomous);
  EXPECT_GT(ticks.back().decision.command.u, 0.0);
  const double last_fix = 4.8;
  std::vector<LoopTick> outage;
  for (; t < 15.0 - 1e-9; t += 0.1) outage.push_back(rig.loop->tick(kT0 + t));  // 10 s without a fix
  for (const LoopTick& k : outage) {
    if (k.utc - (kT0 + last_fix) <= rig.loop->params().live_fix_timeout + 1e-9) {
      EXPECT_FALSE(k.safe_state) << k.utc - kT0;  // still within the fix timeout: dead reckoning
    } else {
      EXPECT_TRUE(k.safe_state) << k.utc - kT0;
      EXPECT_EQ(k.command.mode, DemandMode::SafeState);
      EXPECT_EQ(k.decision.command.u, 0.0);
      EXPECT_EQ(k.decision.command.r, 0.0);
    }
  }
  EXPECT_TRUE(rig.noted("safe state (stop): no fix for 2.1 s")) << ::testing::PrintToString(rig.notes);
  // The fixes come back (the boat has stopped where it lost them): the loop steers again.
  LoopTick back;
  for (int i = 0; i < 10; ++i, t += 0.1) {
    if (i % 2 == 0) rig.fix(kT0 + t, straight(last_fix), 45.0, 0.0);
    back = rig.loop->tick(kT0 + t);
  }
  EXPECT_FALSE(back.safe_state);
  EXPECT_EQ(back.command.mode, DemandMode::Autonomous);
  EXPECT_GT(back.decision.command.u, 0.0);
  EXPECT_TRUE(rig.noted("fix again: leaving the safe state"));
}

TEST(LiveLoop, HoldIsTheOtherSafeState) {
  LoopRig rig;
  rig.scenario.params.set("live_safe_state", 1);
  VoyageLoopOptions o;
  VoyageLoop loop(rig.scenario, *rig.global, *rig.local, o);
  GpsdDecoder d;
  const LatLon g = rig.projection.toLatLon(straight(0));
  loop.hear(d.decode(fmt::format(R"({{"class":"TPV","mode":3,"time":"{}","lat":{:.9f},"lon":{:.9f},"track":45.0,"speed":10.0}})",
                                 formatUtcTime(kT0), g.lat, g.lon),
                     kT0));
  const LoopTick steer = loop.tick(kT0);
  const LoopTick hold = loop.tick(kT0 + 5.0);
  EXPECT_FALSE(steer.safe_state);
  EXPECT_TRUE(hold.safe_state);
  EXPECT_EQ(hold.decision.command.u, steer.decision.command.u);  // the last speed
  EXPECT_EQ(hold.decision.command.r, 0.0);
  EXPECT_EQ(hold.command.heading_to_steer, steer.command.heading_to_steer);
}

TEST(LiveLoop, StaleTargetIsDroppedWithANote) {
  LoopRig rig;
  rig.fix(kT0, straight(0), 45.0, 10.0);
  rig.ais(kT0, 257990001, {0, 0}, 225.0, 5.0);
  rig.loop->tick(kT0);
  EXPECT_EQ(rig.loop->targets(), 1u);
  const double drop = rig.loop->params().live_target_drop_time;
  for (double t = 0.5; t <= drop + 1.0; t += 0.5) {
    rig.fix(kT0 + t, straight(t), 45.0, 10.0);
    rig.loop->tick(kT0 + t);
    if (t <= drop) {
      EXPECT_EQ(rig.loop->targets(), 1u) << t;
    }
  }
  EXPECT_EQ(rig.loop->targets(), 0u);
  EXPECT_TRUE(rig.noted("AIS target 257990001 dropped: not heard for 30.5 s")) << ::testing::PrintToString(rig.notes);
  EXPECT_NE(rig.log.str().find("dropped: not heard"), std::string::npos);
}

TEST(LiveLoop, ImplausibleFixesAreDiscardedWithANote) {
  LoopRig rig;
  rig.fix(kT0, straight(0), 45.0, 10.0);
  rig.loop->tick(kT0);
  const Vec2 before = rig.loop->own().position;
  rig.fix(kT0 + 0.2, straight(0) + Vec2{3000, 0}, 45.0, 10.0);  // 3 km away
  rig.line(R"({"class":"TPV","mode":3,"lat":1e999,"lon":10.6})", kT0 + 0.3);
  rig.fix(kT0 + 0.4, straight(0.4), 45.0, 40.0);  // 40 m/s: beyond the vessel's 10 m/s × 1.5 + 2
  rig.loop->tick(kT0 + 0.4);
  EXPECT_TRUE(rig.noted("fix discarded: a jump of 3.0 km")) << ::testing::PrintToString(rig.notes);
  EXPECT_TRUE(rig.noted("fix discarded: a position at infinity")) << ::testing::PrintToString(rig.notes);
  EXPECT_TRUE(rig.noted("fix discarded: speed over ground 40.0 m/s")) << ::testing::PrintToString(rig.notes);
  // Dead reckoning from the one good fix, not a jump to any of the bad ones.
  EXPECT_NEAR(distance(rig.loop->own().position, before), 4.0, 0.5);
}

TEST(LiveLoop, GarbageLinesAreNotedAndTheLoopCarriesOn) {
  LoopRig rig;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 200; ++i) {
    std::string junk(static_cast<std::size_t>(1 + i % 90), ' ');
    for (char& c : junk) c = static_cast<char>(byte(rng));
    rig.line(junk, kT0 + 0.001 * i);
  }
  rig.line(R"({"class":"TPV","mode":3,"lat":)", kT0 + 0.3);  // a truncated TPV
  rig.fix(kT0 + 0.4, straight(0), 45.0, 10.0);
  const LoopTick k = rig.loop->tick(kT0 + 0.5);
  EXPECT_FALSE(k.safe_state);
  EXPECT_TRUE(rig.loop->planned());
  EXPECT_TRUE(rig.noted("gpsd line ignored"));
}

TEST(LiveLoop, HeadOnTargetTurnsToStarboard) {
  LoopRig rig;
  bool starboard = false;
  std::string note;
  for (double t = 0; t < 25.0 && !starboard; t += 0.1) {
    if (std::fmod(std::round(t * 10), 2.0) == 0) {
      rig.fix(kT0 + t, straight(t), 45.0, 10.0);
      // Dead ahead, 400 m off at t = 0, on the reciprocal course at 5 m/s.
      rig.ais(kT0 + t, 257990002, straight(40.0) - Vec2{std::cos(kPi / 4), std::sin(kPi / 4)} * (5.0 * t), 225.0, 5.0);
    }
    const LoopTick k = rig.loop->tick(kT0 + t);
    if (k.decision.note.find("head-on") != std::string::npos && k.decision.command.r < -0.01) {
      starboard = true;
      note = k.decision.note;
      EXPECT_GT(k.json.find("\"turn_rate\":"), 0u);
    }
  }
  EXPECT_TRUE(starboard) << ::testing::PrintToString(rig.notes);
}

#ifdef USVPLAN_HAVE_GPSD
TEST(LiveLoop, ReplayOfTheLogReproducesEveryDecisionBitForBit) {
  LoopRig rig;
  for (double t = 0; t < 20.0; t += 0.1) {
    const bool lost = t > 8.0 && t < 12.0;  // an outage: the safe state is replayed too
    if (!lost && std::fmod(std::round(t * 10), 2.0) == 0) {
      rig.fix(kT0 + t, straight(t), 45.0, 10.0);
      rig.ais(kT0 + t, 257990002, straight(40.0) - Vec2{std::cos(kPi / 4), std::sin(kPi / 4)} * (5.0 * t), 225.0, 5.0);
    }
    if (std::fmod(t, 3.0) < 0.1) rig.line("\x01garbage{\"class\":", kT0 + t);
    rig.loop->tick(kT0 + t + 0.013);
  }
  const std::string log = rig.log.str();
  const auto make = [](const LoopStart& s) {
    static Scenario sc;
    static std::unique_ptr<GlobalPlanner> g;
    static std::unique_ptr<LocalPlanner> l;
    sc = loadScenario(s.scenario);
    g = makeGlobalPlanner(s.global_planner, sc.params);
    l = makeLocalPlanner(s.local_planner, sc);
    VoyageLoopOptions o;
    o.seed = s.seed;
    return std::make_unique<VoyageLoop>(sc, *g, *l, o);
  };
  std::istringstream in(log);
  const ReplayOutcome same = replayLog(in, "log", make);
  EXPECT_TRUE(same.identical) << same.message;
  EXPECT_EQ(same.ticks, 200u);
  EXPECT_GT(same.heard, 200u);

  // One digit changed in one command: found, at its line.
  std::string tampered = log;
  const std::size_t at = tampered.find("\"speed\":", tampered.find("\"class\":\"TICK\"", tampered.size() / 2));
  ASSERT_NE(at, std::string::npos);
  tampered.insert(at + 8, "1");
  std::istringstream in2(tampered);
  const ReplayOutcome differ = replayLog(in2, "log", make);
  EXPECT_FALSE(differ.identical);
  EXPECT_GT(differ.first_difference_line, 1u);
  EXPECT_NE(differ.message.find("differ first at line"), std::string::npos);
}

TEST(LiveLoop, ReplayRefusesALogLineThatIsJsonButNoRecord) {
  // An array, or a "class" that is not a string: json's value() threw its type_error out of
  // the replay; it is an InputError that names the line.
  const auto make = [](const LoopStart&) -> std::unique_ptr<VoyageLoop> { return nullptr; };
  for (const std::string log : {"[1, 2]\n", "{\"class\": 7}\n"}) {
    std::istringstream in(log);
    try {
      replayLog(in, "log", make);
      ADD_FAILURE() << "accepted " << log;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("does not begin with a LOOP.START record"), std::string::npos) << e.what();
    }
  }
}
#endif

// ---------------------------------------------------------------------------------------------
// The whole loop, with processes

namespace {

/// A child process `usvplan ARGS…` with stdout and stderr to files; killed with the test.
struct Child {
  pid_t pid{-1};
  fs::path out, err;
  int status{-1};

  Child(const std::vector<std::string>& args, const fs::path& dir, const std::string& name)
      : out(dir / (name + ".out")), err(dir / (name + ".err")) {
    std::vector<std::string> a = args;
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    pid = ::fork();
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(o, 1);
      ::dup2(e, 2);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid > 0 && status < 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
  /// Waits at most `timeout`; the exit code, or -1 (then it is killed).
  int wait(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      int st = 0;
      if (::waitpid(pid, &st, WNOHANG) == pid) {
        status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        return status;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    status = -1;
    return -1;
  }
  void signal(int sig) const { ::kill(pid, sig); }
  std::string output() const { return slurp(out) + slurp(err); }
};

std::uint16_t freeUdpPort() { return live_test::freeLoopbackPort(SOCK_DGRAM); }

}  // namespace

#ifdef USVPLAN_HAVE_GPSD
// gpsd + hil + live on scene 2 at 4x real time (the voyage's 119 s in about 30 s).
TEST(LiveWholeLoop, HilAndLiveThroughGpsdSailScene2LikeTheSimulation) {
  live_test::GpsdProcess gpsd;
  if (!gpsd.available()) GTEST_SKIP() << gpsd.skipReason();
  ASSERT_TRUE(gpsd.start()) << gpsd.log();
  const fs::path dir = scratchDir("live-whole");
  const std::string scene = (kScenes / "scene2-ships.yaml").string();
  const std::string listen = fmt::format("udp://127.0.0.1:{}", freeUdpPort());
  const std::string speed = "4";
  Child hil({USVPLAN_CLI, "hil", scene, "--gpsd-udp", fmt::format("127.0.0.1:{}", gpsd.udpPort()), "--listen", listen,
             "--speed", speed, "--json", (dir / "hil.json").string()},
            dir, "hil");
  Child live({USVPLAN_CLI, "live", scene, "--gpsd", "127.0.0.1:" + gpsd.portText(), "--autopilot", listen, "--speed", speed,
              "--log", (dir / "live.log").string()},
             dir, "live");
  const int live_code = live.wait(std::chrono::seconds(90));
  const int hil_code = hil.wait(std::chrono::seconds(30));
  ASSERT_EQ(live_code, 0) << live.output();
  EXPECT_NE(live.output().find("stopped (at the goal)"), std::string::npos) << live.output();
  ASSERT_EQ(hil_code, 0) << hil.output() << live.output();

  const auto r = nlohmann::json::parse(slurp(dir / "hil.json"));
  const Scenario sc = loadScenario(kScenes / "scene2-ships.yaml");
  const SimResult ref = simulate(sc, "coc-rrtstar", "proposed");
  ASSERT_TRUE(ref.reached_goal);
  // The goal is reached when the simulator's boat enters its tolerance, or when live stops at
  // the goal by its own estimate with the boat at most 1 m outside it (hil --arrival-slack): the
  // estimate and the truth differ by gpsd's latency times the speed.
  const bool sim_reached = r.at("reached_goal").get<bool>();
  const auto& h = r.at("hil");
  EXPECT_TRUE(sim_reached || (h.at("planner_arrived").get<bool>() && h.at("arrival_distance").get<double>() <= 11.0))
      << hil.output();
  EXPECT_EQ(r.at("collisions").get<int>(), 0) << hil.output();
  ASSERT_EQ(r.at("encounters").size(), ref.encounters.size()) << hil.output();
  // Tolerances: the loop is asynchronous (fixes at 5 Hz, 1 cm and 0.01° resolution, gpsd's
  // latency, two clocks), so the track differs from the in-process run by metres, not more.
  // On a quiet machine the loop is within 0.3% of the in-process run. On a loaded one (ctest -j2
  // beside other tests, or the AddressSanitizer build, 2-3x slower) hil and live lag the 4x clock
  // and the route comes out longer: 126.97 s, 1269.6 m against 118.62 s, 1186.1 m (+7%) was
  // measured so. 15% on time and length keeps the test about the loop, not the machine's load;
  // the CPAs, types, compliance and collisions are checked as tightly as before.
  constexpr double kLoopTolerance = 0.15;
  const double t_hil = sim_reached ? r.at("sailing_time").get<double>() : h.at("arrival_time").get<double>();
  const double len_hil = r.at("path_length").get<double>();
  EXPECT_NEAR(t_hil, ref.sailing_time, kLoopTolerance * ref.sailing_time) << hil.output();
  EXPECT_NEAR(len_hil, ref.path_length, kLoopTolerance * ref.path_length) << hil.output();
  for (std::size_t i = 0; i < ref.encounters.size(); ++i) {
    const auto& e = r.at("encounters")[i];
    EXPECT_TRUE(e.at("compliant").get<bool>()) << hil.output();
    EXPECT_EQ(e.at("type").get<std::string>(), ref.encounters[i].type);
    EXPECT_NEAR(e.at("cpa").get<double>(), ref.encounters[i].cpa, 10.0) << e.at("ship");
  }
  std::cout << fmt::format("[ figures ] loop: {:.2f} s, {:.1f} m; in-process: {:.2f} s, {:.1f} m\n", t_hil, len_hil,
                           ref.sailing_time, ref.path_length);
  for (std::size_t i = 0; i < ref.encounters.size(); ++i)
    std::cout << fmt::format("[ figures ] {}: CPA loop {:.1f} m, in-process {:.1f} m\n", ref.encounters[i].ship,
                             r.at("encounters")[i].at("cpa").get<double>(), ref.encounters[i].cpa);

  // And the log of this real run replays into the same decisions.
  const cli_test::CliRun replay = cli_test::runCli("replay-log " + cli_test::quoted(dir / "live.log"), dir);
  EXPECT_EQ(replay.code, 0) << replay.out << replay.err;
  EXPECT_NE(replay.out.find("every one identical"), std::string::npos) << replay.out;
}

TEST(LiveWholeLoop, LiveReconnectsWhenGpsdIsKilledAndRestarted) {
  live_test::GpsdProcess gpsd;
  if (!gpsd.available()) GTEST_SKIP() << gpsd.skipReason();
  ASSERT_TRUE(gpsd.start()) << gpsd.log();
  const fs::path dir = scratchDir("live-reconnect");
  const std::string scene = (kScenes / "scene2-ships.yaml").string();
  const std::string listen = fmt::format("udp://127.0.0.1:{}", freeUdpPort());
  Child hil({USVPLAN_CLI, "hil", scene, "--gpsd-udp", fmt::format("127.0.0.1:{}", gpsd.udpPort()), "--listen", listen,
             "--silence", "1000", "--command-timeout", "1000"},
            dir, "hil");
  Child live({USVPLAN_CLI, "live", scene, "--gpsd", "127.0.0.1:" + gpsd.portText(), "--autopilot", listen, "--duration",
              "12", "--log", (dir / "live.log").string()},
             dir, "live");
  std::this_thread::sleep_for(std::chrono::seconds(4));
  gpsd.kill();  // gone without a word
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_TRUE(gpsd.start()) << gpsd.log();  // the same ports
  ASSERT_EQ(live.wait(std::chrono::seconds(30)), 0) << live.output();
  hil.signal(SIGINT);
  hil.wait(std::chrono::seconds(10));
  const std::string err = live.output();
  EXPECT_NE(err.find("stopped (--duration 12 s is up)"), std::string::npos) << err;
  const std::string log = slurp(dir / "live.log");
  EXPECT_NE(log.find(R"("kind":"lost")"), std::string::npos) << err;
  EXPECT_NE(log.find(R"("kind":"connect_failed")"), std::string::npos) << err;
  const std::size_t lost = log.find(R"("kind":"lost")");
  EXPECT_NE(log.find(R"("kind":"connected")", lost), std::string::npos) << err;  // back again
  EXPECT_NE(err.find("safe state (stop): no fix for"), std::string::npos) << err;
  EXPECT_NE(err.find("fix again: leaving the safe state"), std::string::npos) << err;
  std::cout << "[ faults  ] " << err.substr(0, 3000) << '\n';
}

// A recorded NMEA log (own ship GGA/RMC/HDT at 1 Hz sailing 45° at 10 m/s, and a head-on
// target's AIVDM 1 and 5) replayed by gpsfake into live: the commands turn to starboard.
TEST(LiveWholeLoop, GpsfakeReplayOfAHeadOnEncounterTurnsToStarboard) {
  const char* gpsfake = "/usr/bin/gpsfake";
  if (::access(gpsfake, X_OK) != 0) GTEST_SKIP() << "gpsfake (Debian gpsd-clients) is not installed";
  if (std::system("/usr/bin/python3 -c 'import gps' 2>/dev/null") != 0) GTEST_SKIP() << "gpsfake's python3-gps is missing";
  const fs::path dir = scratchDir("live-gpsfake");
  const fs::path nmea = dir / "head-on.nmea";
  {
    std::ofstream f(nmea, std::ios::binary);
    const LocalProjection proj(kDefaultLiveOrigin);
    const Vec2 dir45{std::cos(kPi / 4), std::sin(kPi / 4)};
    AisStaticVoyage sv;
    sv.mmsi = 257990002;
    sv.name = "HEADON";
    sv.to_bow = sv.to_stern = 5;
    sv.to_port = sv.to_starboard = 2;
    for (const auto& s : encodeAivdm(sv)) f << s;
    for (int k = 0; k < 25; ++k) {
      const double t = k;
      OwnShipNmea n;
      n.utc = kT0 + t;
      const LatLon g = proj.toLatLon(straight(t));
      n.lat = g.lat;
      n.lon = g.lon;
      n.sog_knots = mpsToKnots(10.0);
      n.cog_deg = n.heading_deg = 45.0;
      f << encodeHdt(n) << encodeGga(n) << encodeRmc(n);
      AisPositionA m;
      m.mmsi = 257990002;
      m.nav_status = 0;
      const LatLon a = proj.toLatLon(straight(40.0) - dir45 * (5.0 * t));
      m.lat = a.lat;
      m.lon = a.lon;
      m.sog = mpsToKnots(5.0);
      m.cog = m.heading = 225.0;
      m.second = static_cast<unsigned>(k % 60);
      for (const auto& s : encodeAivdm(m)) f << s;
    }
  }
  const std::uint16_t port = live_test::freeLoopbackPort(SOCK_STREAM);
  live::UdpReceiver autopilot(live::UdpEndpoint{"127.0.0.1", 0});
  // -c 0.2: a sentence every 0.2 s, so the 5 sentences of each second take about 1 s.
  Child fake({gpsfake, "-1", "-q", "-c", "0.2", "-P", std::to_string(port), nmea.string()}, dir, "gpsfake");
  Child live({USVPLAN_CLI, "live", (kScenes / "scene2-ships.yaml").string(), "--gpsd", fmt::format("127.0.0.1:{}", port),
              "--autopilot", fmt::format("udp://127.0.0.1:{}", autopilot.port()), "--duration", "25", "--log",
              (dir / "live.log").string()},
             dir, "live");
  bool starboard = false, heard_target = false;
  std::string seen;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  while (std::chrono::steady_clock::now() < until && !starboard) {
    const auto d = autopilot.receive(std::chrono::milliseconds(200));
    if (!d || d->front() != '{') continue;
    const auto j = nlohmann::json::parse(*d);
    const std::string note = j.value("note", "");
    if (note.find("257990002") != std::string::npos) heard_target = true;
    if (note.find("head-on") != std::string::npos && j.at("turn_rate").get<double>() > 0.5 && j.at("mode") == "A") {
      starboard = true;  // positive to starboard, in degrees per second
      seen = *d;
    }
  }
  live.signal(SIGTERM);
  const int code = live.wait(std::chrono::seconds(10));
  fake.signal(SIGTERM);
  fake.wait(std::chrono::seconds(5));
  EXPECT_TRUE(heard_target) << live.output() << fake.output();
  EXPECT_TRUE(starboard) << live.output() << fake.output();
  EXPECT_EQ(code, 0) << live.output();
  EXPECT_NE(live.output().find("stopped (SIGTERM)"), std::string::npos) << live.output();
  std::cout << "[ gpsfake ] " << seen;
}
#endif
