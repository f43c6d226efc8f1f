// The live loop (voyage_loop.hpp; docs/live.md, "The loop").
#include "usvplan/live/voyage_loop.hpp"

#include <fmt/format.h>

#include <cmath>
#include <istream>
#include <nlohmann/json.hpp>

#include "usvplan/core/error.hpp"
#include "usvplan/live/units.hpp"
#include "usvplan/sim/guidance.hpp"
#include "usvplan/sim/simulator.hpp"
#include "usvplan/vessel/model.hpp"
#ifdef USVPLAN_HAVE_GPSD
#include "usvplan/live/gpsd_decoder.hpp"
#endif

namespace usvplan::live {
namespace {

using Json = nlohmann::ordered_json;

std::string dump(const Json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

const char* linkKind(GpsdLink::Kind k) {
  switch (k) {
    case GpsdLink::Kind::Connected: return "connected";
    case GpsdLink::Kind::ConnectFailed: return "connect_failed";
    case GpsdLink::Kind::Lost: return "lost";
  }
  return "?";
}

/// An AIS target as last heard.
struct Target {
  std::optional<LatLon> position;
  Vec2 p;                 ///< scenario metres
  Vec2 velocity;          ///< m/s over ground, scenario frame
  UtcSeconds heard{0};    ///< arrival of the last accepted position report
  UtcSeconds static_heard{0};
  std::string name;       ///< from type 5/19/24, "" before
  std::optional<double> length;
};

}  // namespace

struct VoyageLoop::Impl {
  const Scenario& sc;
  GlobalPlanner& global;
  LocalPlanner& local;
  VoyageLoopOptions options;
  LiveParams params;
  SimParams sim;
  LocalProjection projection;
  std::unique_ptr<VesselModel> model;
  Rng rng;
  FixFilter fix_filter;
  AisFilter ais_filter;
  ObstacleMap blocking;
  bool live_current{false};

  std::optional<OwnFix> fix;   ///< the last accepted fix
  Vec2 fix_position;           ///< its position, scenario metres
  double fix_heading{0};       ///< rad, scenario frame: the fix's heading, else its course, else the last
  bool have_heading{false};
  std::map<std::uint32_t, Target> targets;

  std::optional<UtcSeconds> t_start;  ///< the first tick: the voyage's clock starts here
  std::optional<LineOfSight> guidance;
  bool planning_failed{false};
  double last_plan_attempt{-1e300};
  double last_replan{0};
  int replans{0};
  bool arrived{false};
  bool in_safe_state{false};
  std::string last_note;
  VesselCommand last_command;
  double last_heading_to_steer{0};
  VesselState own;

  Impl(const Scenario& s, GlobalPlanner& g, LocalPlanner& l, VoyageLoopOptions o)
      : sc(s),
        global(g),
        local(l),
        options(std::move(o)),
        params(LiveParams::from(s.params)),
        sim(SimParams::from(s.params)),
        projection(options.origin.value_or(s.origin.value_or(kDefaultLiveOrigin))),
        model(makeVesselModel(s.vessel)),
        rng(options.seed),
        fix_filter([&] {
          PlausibilityLimits lim;
          lim.vessel_speed = s.vessel.speed;
          return lim;
        }()),
        blocking(blockingOutlines(s)),
        live_current(s.current->timeVarying()) {
    own.position = s.start.position;
    own.heading = s.start.heading;
    fix_heading = s.start.heading;
  }

  void log(const Json& j) const {
    if (options.log) options.log(dump(j));
  }
  /// One log line {"class": what, "t": t, key: text}.
  void logText(const char* what, UtcSeconds t, const char* key, const std::string& text) const {
    Json j;
    j["class"] = what;
    j["t"] = t;
    j[key] = text;
    log(j);
  }
  void note(UtcSeconds t, const std::string& text) const {
    logText("NOTE", t, "text", text);
    if (options.say) options.say(text);
  }
  void heard(UtcSeconds t, const std::string& line) const { logText("HEARD", t, "line", line); }

  void hearFix(const OwnFix& f) {
    heard(f.utc_received, f.json);
    const Verdict v = fix_filter.check(f);
    if (!v.accepted) {
      note(f.utc_received, "fix discarded: " + v.reason);
      return;
    }
    if (!v.reason.empty()) note(f.utc_received, "fix: " + v.reason);
    fix = f;
    fix_position = projection.toLocal(LatLon{f.lat, f.lon});
    const double east = projection.eastAngle(fix_position);
    if (f.heading && std::isfinite(*f.heading)) {
      fix_heading = bearingToHeading(*f.heading, east);
      have_heading = true;
    } else if (f.cog && std::isfinite(*f.cog) && f.sog && *f.sog > 0.5) {
      fix_heading = bearingToHeading(*f.cog, east);  // no heading sensor: the course will do under way
      have_heading = true;
    }
  }

  void hearAis(const AisReport& r) {
    heard(r.utc_received, r.json);
    const Verdict v = ais_filter.check(r);
    if (!v.accepted) {
      note(r.utc_received, fmt::format("AIS {} discarded: {}", r.mmsi, v.reason));
      return;
    }
    const auto found = targets.find(r.mmsi);
    const bool had_position = found != targets.end() && found->second.position;
    Target& t = targets[r.mmsi];
    if (!r.name.empty()) t.name = r.name;
    if (r.length && *r.length > 0) t.length = r.length;
    if (r.position) {
      t.position = r.position;
      t.p = projection.toLocal(*r.position);
      const double sog = r.sog.value_or(0.0);
      const double course = r.cog ? *r.cog : r.heading.value_or(0.0);
      t.velocity = std::isfinite(sog) ? Vec2{std::cos(bearingToHeading(course, projection.eastAngle(t.p))),
                                             std::sin(bearingToHeading(course, projection.eastAngle(t.p)))} *
                                            sog
                                      : Vec2{};
      t.heard = r.utc_received;
      if (!had_position) note(r.utc_received, fmt::format("AIS target {} heard", r.mmsi));
    } else {
      t.static_heard = r.utc_received;
    }
  }

  void hear(const GpsdReport& report) {
    if (const auto* f = std::get_if<OwnFix>(&report)) {
      hearFix(*f);
    } else if (const auto* a = std::get_if<AisReport>(&report)) {
      hearAis(*a);
    } else if (const auto* h = std::get_if<OwnHeading>(&report)) {
      heard(h->utc_received, h->json);
    } else if (const auto* o = std::get_if<GpsdOther>(&report)) {
      heard(o->utc_received, o->json);
      if (!o->note.empty()) note(o->utc_received, "gpsd line ignored: " + o->note);
    } else if (const auto* l = std::get_if<GpsdLink>(&report)) {
      log(Json::parse(logLinkRecord(*l)));
      if (options.say) options.say(l->message);
    }
  }

  Vec2 objective() const { return sc.goal.position; }

  void plan(double t, UtcSeconds now) {
    PlanRequest req = voyagePlanRequest(sc);
    req.start = own.position;
    req.t0 = t;
    req.budget = options.global_budget;
    last_plan_attempt = t;
    PlanResult res = global.plan(req, rng);
    if (res.feasible && !res.path.empty()) {
      guidance.emplace(trackedPath(std::move(res.path), objective()), sim.lookahead);
      guidance->update(own.position);
      last_replan = t;
      note(now, fmt::format("planned from the first fix ({:.1f}, {:.1f}): {:.1f} m, {:.1f} s to go", own.position.x,
                            own.position.y, res.path_length, res.sailing_time));
    } else {
      note(now, "no feasible global plan from the fix (" + res.message + "): safe state, trying again in " +
                    fmt::format("{:g} s", sim.replan_period));
    }
  }

  void replan(double t, UtcSeconds now) {
    const bool can_replan = t - last_replan >= sim.replan_period - 1e-9 && sc.placementProblem(own.position).empty();
    const bool periodic = can_replan && live_current && t > 0.0;
    const bool blocked = can_replan && !periodic && trackAheadBlocked(blocking, *guidance, own.position);
    if (!periodic && !blocked) return;
    PlanRequest again = voyagePlanRequest(sc);
    again.start = own.position;
    again.t0 = t;
    again.budget = options.global_budget;
    if (global.traits().warm_starts) {
      again.warm_start.push_back(own.position);
      const std::vector<Vec2>& route = guidance->path();
      again.warm_start.insert(again.warm_start.end(), route.begin() + static_cast<std::ptrdiff_t>(guidance->nextVertex()),
                              route.end());
      if (sim.replan_iterations > 0) {
        const auto n = static_cast<std::uint64_t>(sim.replan_iterations);
        again.budget.iterations = std::min(n, options.global_budget.iterations.value_or(n));
      }
    }
    PlanResult res = global.plan(again, rng);
    last_replan = t;
    const char* why = periodic ? "live current" : "track ahead blocked";
    if (res.feasible && !res.path.empty()) {
      ++replans;
      guidance.emplace(trackedPath(std::move(res.path), objective()), sim.lookahead);
      guidance->update(own.position);
      note(now, fmt::format("replanned ({}): {:.1f} m, {:.2f} s to go", why, res.path_length, res.sailing_time));
    } else {
      note(now, fmt::format("replan ({}) failed, keeping the old path: {}", why, res.message));
    }
  }

  void dropStale(UtcSeconds now) {
    for (auto it = targets.begin(); it != targets.end();) {
      const UtcSeconds last = it->second.position ? it->second.heard : it->second.static_heard;
      if (now - last > params.live_target_drop_time) {
        note(now, fmt::format("AIS target {}{} dropped: not heard for {:.1f} s", it->first,
                              it->second.name.empty() ? "" : " (" + it->second.name + ")", now - last));
        it = targets.erase(it);
      } else {
        ++it;
      }
    }
    ais_filter.forgetOlderThan(now - params.live_target_drop_time);
  }

  /// The command's route fields (APB) from the guidance.
  void routeFields(AutopilotCommand& c) const {
    const double east = projection.eastAngle(own.position);
    if (!guidance || guidance->path().size() < 2) {
      c.destination_id = "GOAL";
      c.bearing_to_destination = c.bearing_origin_to_destination =
          headingToBearing((objective() - own.position).angle(), east);
      return;
    }
    const auto& path = guidance->path();
    const std::size_t k = std::max<std::size_t>(guidance->nextVertex(), 1);
    const Vec2 a = path[k - 1], b = path[k];
    c.destination_id = k + 1 == path.size() ? "GOAL" : fmt::format("WP{}", k);
    c.bearing_origin_to_destination = headingToBearing((b - a).angle(), east);
    c.bearing_to_destination = headingToBearing((b - own.position).angle(), east);
    const Vec2 ab = b - a;
    const double len = ab.norm();
    if (len > 1e-9) {
      const Vec2 ap = own.position - a;
      c.cross_track_error = -(ab.x * ap.y - ab.y * ap.x) / len;  // + = right of the leg
      c.perpendicular_passed = ap.dot(ab) / len >= len;
    }
    c.arrival_circle_entered = distance(own.position, b) <= (k + 1 == path.size() ? sc.goal.tolerance : sim.lookahead);
  }

  LoopTick tick(UtcSeconds now) {
    if (!t_start) t_start = now;
    const double t = now - *t_start;
    dropStale(now);

    LoopTick out;
    out.utc = now;
    const bool fresh = fix && now - fix->utc_received <= params.live_fix_timeout;
    if (fresh) {
      // The own state at `now`: the fix carried forward by its age at its speed and the yaw
      // rate last commanded (what the vessel was told to do since).
      const double age = std::max(0.0, now - fix->utc_received);
      own = VesselState{};
      own.heading = wrapAngle(fix_heading + last_command.r * age);
      own.u = fix->sog.value_or(0.0);
      own.r = last_command.r;
      own.position = fix_position + Vec2{std::cos(fix_heading), std::sin(fix_heading)} * (own.u * age);
      if (!have_heading) own.heading = fix_heading;
    }

    bool safe = !fresh || arrived;
    std::string why;
    if (!fresh)
      why = fix ? fmt::format("no fix for {:.1f} s", now - fix->utc_received) : std::string("no fix yet");
    if (fresh && !arrived && !guidance) {
      if (t - last_plan_attempt >= sim.replan_period - 1e-9 || last_plan_attempt < -1e299) plan(t, now);
      if (!guidance) {
        safe = true;
        why = "no route";
      }
    }
    if (fresh && guidance && !arrived) {
      guidance->update(own.position);
      replan(t, now);
      if (distance(own.position, objective()) <= std::max(0.0, sc.goal.tolerance - params.live_goal_margin)) {
        arrived = true;
        note(now, fmt::format("at the goal: {:.1f} m from it", distance(own.position, objective())));
        safe = true;
        why = "at the goal";
      }
    }

    if (safe) {
      if (!in_safe_state)
        note(now, fmt::format("safe state ({}): {}", params.live_safe_state == 1 ? "hold" : "stop", why));
      in_safe_state = true;
      if (params.live_safe_state == 1 && !arrived) {
        out.decision.command = {last_command.u, 0.0};
      } else {
        out.decision.command = {0.0, 0.0};
      }
      out.decision.note = "safe state: " + why;
      out.safe_state = true;
      out.command.mode = DemandMode::SafeState;
      out.command.heading_to_steer = last_heading_to_steer;
      if (params.live_safe_state != 1 || arrived) out.command.heading_to_steer = headingToBearing(own.heading, projection.eastAngle(own.position));
    } else {
      if (in_safe_state) note(now, "fix again: leaving the safe state");
      in_safe_state = false;
      LocalContext ctx;
      ctx.scenario = &sc;
      ctx.model = model.get();
      ctx.t = t;
      ctx.own = own;
      for (const auto& [mmsi, target] : targets) {
        if (!target.position) continue;
        ObservedShip s;
        s.name = std::to_string(mmsi);
        s.radius = target.length ? 0.5 * *target.length : params.live_target_radius;
        s.position = target.p + target.velocity * std::max(0.0, now - target.heard);
        s.velocity = target.velocity;
        ctx.ships.push_back(std::move(s));
      }
      ctx.global_path = &guidance->path();
      ctx.path_index = guidance->nextVertex();
      ctx.lookahead = guidance->aim(own.position);
      ctx.goal = objective();
      ctx.goal_tolerance = sc.goal.tolerance;
      ctx.dt = 1.0 / params.live_control_rate;
      out.decision = local.decide(ctx);
      if (out.decision.note != last_note) {
        note(now, "local: " + (out.decision.note.empty() ? std::string("no encounter, no dead end") : out.decision.note));
        last_note = out.decision.note;
      }
      out.command.mode = DemandMode::Autonomous;
      out.command.heading_to_steer =
          headingToBearing(own.heading + out.decision.command.r * params.live_heading_lead, projection.eastAngle(own.position));
    }
    out.arrived = arrived;
    out.command.utc = fix && std::isfinite(fix->utc) ? fix->utc : now;
    out.command.command = out.decision.command;
    out.command.note = out.decision.note;
    routeFields(out.command);
    last_command = out.decision.command;
    last_heading_to_steer = out.command.heading_to_steer;
    out.json = commandJson(out.command);
    if (!out.json.empty() && out.json.back() == '\n') out.json.pop_back();

    Json j;
    j["class"] = "TICK";
    j["t"] = now;
    j["cmd"] = Json::parse(out.json);
    log(j);
    return out;
  }
};

VoyageLoop::VoyageLoop(const Scenario& scenario, GlobalPlanner& global, LocalPlanner& local, VoyageLoopOptions options)
    : impl_(std::make_unique<Impl>(scenario, global, local, std::move(options))) {}
VoyageLoop::~VoyageLoop() = default;
void VoyageLoop::hear(const GpsdReport& report) { impl_->hear(report); }
LoopTick VoyageLoop::tick(UtcSeconds now) { return impl_->tick(now); }
bool VoyageLoop::arrived() const { return impl_->arrived; }
bool VoyageLoop::planned() const { return impl_->guidance.has_value(); }
std::size_t VoyageLoop::targets() const { return impl_->targets.size(); }
const LiveParams& VoyageLoop::params() const { return impl_->params; }
GeoOrigin VoyageLoop::origin() const { return impl_->projection.origin(); }
const std::vector<Vec2>& VoyageLoop::route() const {
  static const std::vector<Vec2> none;
  return impl_->guidance ? impl_->guidance->path() : none;
}
const VesselState& VoyageLoop::own() const { return impl_->own; }
int VoyageLoop::replans() const { return impl_->replans; }

std::string logStartRecord(const LoopStart& s) {
  Json j;
  j["class"] = "LOOP.START";
  j["scenario"] = s.scenario;
  j["global"] = s.global_planner;
  j["local"] = s.local_planner;
  j["seed"] = s.seed;
  if (s.iterations) j["iterations"] = *s.iterations;
  if (s.origin) j["origin"] = {{"lat", s.origin->lat}, {"lon", s.origin->lon}};
  return dump(j);
}

std::string logLinkRecord(const GpsdLink& l) {
  Json j;
  j["class"] = "LINK";
  j["t"] = l.utc;
  j["kind"] = linkKind(l.kind);
  j["attempt"] = l.attempt;
  j["retry_in"] = l.retry_in;
  j["message"] = l.message;
  return dump(j);
}

#ifdef USVPLAN_HAVE_GPSD
ReplayOutcome replayLog(std::istream& in, const std::string& file,
                        const std::function<std::unique_ptr<VoyageLoop>(const LoopStart&)>& make) {
  ReplayOutcome out;
  std::unique_ptr<VoyageLoop> loop;
  GpsdDecoder decoder;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    Json j;
    try {
      j = Json::parse(line);
    } catch (const std::exception& e) {
      throw InputError(file, fmt::format("line {}", n), std::string("not JSON: ") + e.what());
    }
    // Not j.value("class", ""): it throws json's type_error on a line that is an array, or whose
    // "class" is not a string.
    const std::string cls = j.is_object() && j.contains("class") && j["class"].is_string() ? j["class"].get<std::string>() : "";
    try {
      if (cls == "LOOP.START") {
        LoopStart s;
        s.scenario = j.at("scenario").get<std::string>();
        s.global_planner = j.at("global").get<std::string>();
        s.local_planner = j.at("local").get<std::string>();
        s.seed = j.at("seed").get<std::uint64_t>();
        if (j.contains("iterations")) s.iterations = j.at("iterations").get<std::uint64_t>();
        if (j.contains("origin")) s.origin = GeoOrigin{j["origin"].at("lat").get<double>(), j["origin"].at("lon").get<double>()};
        loop = make(s);
        decoder.reset();
        continue;
      }
      if (!loop) throw InputError(file, fmt::format("line {}", n), "the log does not begin with a LOOP.START record");
      if (cls == "HEARD") {
        ++out.heard;
        loop->hear(decoder.decode(j.at("line").get<std::string>(), j.at("t").get<double>()));
      } else if (cls == "LINK") {
        if (j.at("kind").get<std::string>() == "connected") decoder.reset();
      } else if (cls == "TICK") {
        ++out.ticks;
        const LoopTick tick = loop->tick(j.at("t").get<double>());
        const std::string logged = dump(j.at("cmd"));
        if (tick.json != logged && out.identical) {
          out.identical = false;
          out.first_difference_line = n;
          out.logged = logged;
          out.replayed = tick.json;
        }
      }
    } catch (const nlohmann::json::exception& e) {
      throw InputError(file, fmt::format("line {}", n), std::string("a ") + cls + " record without its fields: " + e.what());
    }
  }
  if (!loop) throw InputError(file, "", "no LOOP.START record: not a usvplan live log");
  out.message = out.identical ? fmt::format("{} decisions replayed from {} reports: every one identical", out.ticks, out.heard)
                              : fmt::format("decisions differ first at line {}:\n  logged:   {}\n  replayed: {}",
                                            out.first_difference_line, out.logged, out.replayed);
  return out;
}
#endif

}  // namespace usvplan::live
