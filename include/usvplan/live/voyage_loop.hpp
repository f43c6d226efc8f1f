#pragma once
// The live loop (docs/live.md, "The loop"): what `usvplan live` runs between gpsd and the
// autopilot, and what `usvplan replay-log` runs again from a log.
//
// It is told what was heard (hear(): the reports of live/reports.hpp, as GpsdClient or the
// replay decodes them) and, at each control tick, asked for a decision (tick(now)). It
//
//  * checks every fix and AIS report for plausibility (live/plausibility.hpp) and discards what
//    cannot be right, with a note;
//  * plans the route at the first tick with a fresh fix, from that fix, then follows it with the
//    simulator's line-of-sight guidance and replans as the simulator does (a time-varying
//    current: every replan_period; the track ahead blocked: at most once per replan_period);
//  * keeps each AIS target (by MMSI) as last heard and predicts it forward by the report's age;
//    a target not heard for live_target_drop_time is dropped, with a note;
//  * with no fix yet, or none accepted for live_fix_timeout, commands its safe state
//    (live_safe_state: stop, or hold the last speed and heading) with a note, and leaves it, with
//    another, when a fix comes again;
//  * logs everything heard, noted and commanded as JSON lines (LoopLog), from which
//    replayLog() reproduces every decision bit for bit.
//
// Nothing in it reads a clock: time is what the reports and tick() say, so the same input
// sequence at the same tick times gives the same decisions (the planners are seeded).
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/rng.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/live/autopilot.hpp"
#include "usvplan/live/plausibility.hpp"
#include "usvplan/live/reports.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/sim/live_params.hpp"
#include "usvplan/sim/sim_params.hpp"

namespace usvplan::live {

/// Where a scenario without `origin:` is placed on the globe by live and hil (both must agree):
/// 59.9° N 10.6° E, the Oslofjord. `--origin LAT,LON` overrides it.
inline constexpr GeoOrigin kDefaultLiveOrigin{59.9, 10.6};

struct VoyageLoopOptions {
  std::uint64_t seed{1};           ///< the global planner's random stream
  PlanBudget global_budget;        ///< default: the planner's default (keep it iteration-bound: a time budget is not replayable)
  std::optional<GeoOrigin> origin; ///< default: the scenario's, else kDefaultLiveOrigin
  /// Each log record, one JSON object without its newline (LoopLog writes them to a file).
  std::function<void(const std::string&)> log;
  /// Each note, as one line for a person ("safe state (stop): no fix for 2.1 s").
  std::function<void(const std::string&)> say;
};

/// One control tick's outcome.
struct LoopTick {
  UtcSeconds utc{0};             ///< the tick's time
  LocalDecision decision;        ///< the planner's (or the safe state's) demand
  AutopilotCommand command;      ///< what is sent
  bool safe_state{false};        ///< the safe state is commanded
  bool arrived{false};           ///< within the goal's tolerance: the voyage is over
  std::string json;              ///< commandJson(command), without the newline: what the log and the replay compare
};

class VoyageLoop {
 public:
  /// The planners must outlive the loop; the local planner serves this voyage only.
  VoyageLoop(const Scenario& scenario, GlobalPlanner& global, LocalPlanner& local, VoyageLoopOptions options = {});
  ~VoyageLoop();
  VoyageLoop(const VoyageLoop&) = delete;
  VoyageLoop& operator=(const VoyageLoop&) = delete;

  /// Something heard from gpsd (logged; fixes and AIS reports filtered and kept).
  void hear(const GpsdReport& report);
  /// The decision at `now` (UtcSeconds of the same clock as the reports' utc_received).
  LoopTick tick(UtcSeconds now);

  bool arrived() const;
  bool planned() const;
  /// The targets kept now.
  std::size_t targets() const;
  const LiveParams& params() const;
  double controlPeriod() const { return 1.0 / params().live_control_rate; }
  GeoOrigin origin() const;
  const std::vector<Vec2>& route() const;
  /// The own state the last tick decided on (scenario metres).
  const VesselState& own() const;
  /// Replans so far.
  int replans() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A log of the loop as JSON lines, one record per line: `{"class":"LOOP.START",…}` (the
/// scenario, the planners, the seed and origin: what replay-log rebuilds the loop from), then
/// `HEARD` (arrival time and gpsd's line), `LINK` (connection changes), `NOTE` (the loop's
/// notes) and `TICK` (tick time and the command sent). docs/live.md gives the fields.
struct LoopStart {
  std::string scenario;  ///< the scenario file (absolute)
  std::string global_planner, local_planner;
  std::uint64_t seed{1};
  std::optional<std::uint64_t> iterations;
  std::optional<GeoOrigin> origin;
};
std::string logStartRecord(const LoopStart& start);
std::string logLinkRecord(const GpsdLink& link);

/// The outcome of a replay.
struct ReplayOutcome {
  std::size_t ticks{0};       ///< TICK records replayed
  std::size_t heard{0};       ///< HEARD records decoded again
  bool identical{true};
  std::size_t first_difference_line{0};  ///< 1-based line of the first TICK that differs
  std::string logged, replayed;          ///< the two command lines there
  std::string message;                   ///< one line for a person
};

#ifdef USVPLAN_HAVE_GPSD
/// Replays the log: decodes every HEARD line again (live/gpsd_decoder.hpp, reset at each LINK
/// "connected", as the client does), feeds the loop, ticks it at every TICK's time and compares
/// the command with the logged one, character for character. `make` builds the loop from the
/// LOOP.START record (the CLI loads the scenario and planners; a test hands its own).
/// Throws usvplan::InputError for a log that cannot be read.
ReplayOutcome replayLog(std::istream& log, const std::string& file,
                        const std::function<std::unique_ptr<VoyageLoop>(const LoopStart&)>& make);
#endif

}  // namespace usvplan::live
