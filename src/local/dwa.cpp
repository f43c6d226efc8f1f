#include "usvplan/local/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/local/critics.hpp"

namespace usvplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Rollout steps per chord when measuring island clearance (see measureIslands).
constexpr std::size_t kIslandChordSteps = 3;

/// n values spread over [lo, hi], both ends included; one value = the middle.
double gridValue(double lo, double hi, int i, int n) {
  return n <= 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
}

/// Squared distance from the origin to the segment [p, q] (no hypot: this is the hot loop).
double originSegmentDistanceSquared(Vec2 p, Vec2 q) {
  const Vec2 d = q - p;
  const double l2 = d.squaredNorm();
  double t = l2 > 0.0 ? -p.dot(d) / l2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (p + d * t).squaredNorm();
}

int sampleCount(int v) { return std::max(1, v); }

void checkContext(const LocalContext& ctx) {
  if (ctx.scenario == nullptr) throw Error("DWA: LocalContext.scenario is null");
  if (!ctx.scenario->current) throw Error("DWA: the scenario has no current field (expected a zero field)");
  if (!ctx.own.position.finite() || !std::isfinite(ctx.own.heading) || !std::isfinite(ctx.own.u) ||
      !std::isfinite(ctx.own.r))
    throw Error("DWA: own state is not finite");
}

}  // namespace

double Candidate::clearance() const {
  double c = island_clearance;
  for (double s : ship_clearance) c = std::min(c, s);
  return c;
}

DynamicWindow dynamicWindow(const VesselState& own, const VesselSpec& spec, double dt) {
  const double du = spec.max_accel * dt, dr = spec.max_yaw_accel * dt;
  DynamicWindow w;
  w.u_min = std::clamp(own.u - du, 0.0, spec.speed);
  w.u_max = std::clamp(own.u + du, 0.0, spec.speed);
  w.r_min = std::clamp(own.r - dr, -spec.max_yaw_rate, spec.max_yaw_rate);
  w.r_max = std::clamp(own.r + dr, -spec.max_yaw_rate, spec.max_yaw_rate);
  return w;
}

// ---------------------------------------------------------------- TrajectoryGenerator

TrajectoryGenerator::TrajectoryGenerator(const DwaParams& params) : params_(params) {}

// A track's position is off by about its sigma: the rollouts keep that much farther from its
// hull (a chance margin), so admissibility and the clearance critics do not trust a tracked
// position to the metre. On the truth the sigma is 0 and the hull is the ship's.
double TrajectoryGenerator::trackedRadius(const ObservedShip& ship) const {
  return ship.radius + params_.dwa_track_sigmas * ship.position_sigma;
}
TrajectoryGenerator::~TrajectoryGenerator() = default;

const VesselModel& TrajectoryGenerator::modelFor(const LocalContext& ctx) {
  if (ctx.model != nullptr) {
    // Rollouts predict 6 s ahead to rank samples: the truth's fine RK4 step buys nothing there
    // (docs/vessel-model.md, "Rollouts"), so they integrate at dwa_model_step.
    // Made afresh each cycle (one small object): ctx.model may be another model next time.
    if (params_.dwa_model_step <= 0.0) return *ctx.model;
    prediction_model_ = ctx.model->withIntegrationStep(params_.dwa_model_step);
    return prediction_model_ ? *prediction_model_ : *ctx.model;
  }
  if (!fallback_model_) fallback_model_ = makeKinematicModel(ctx.scenario->vessel);
  return *fallback_model_;
}

void TrajectoryGenerator::generate(const LocalContext& ctx, std::vector<Candidate>& out) {
  checkContext(ctx);
  const DynamicWindow w = dynamicWindow(ctx.own, ctx.scenario->vessel, ctx.dt > 0.0 ? ctx.dt : 0.1);
  const int nu = sampleCount(params_.dwa_speed_samples), nr = sampleCount(params_.dwa_yaw_samples);
  std::vector<double> rs(static_cast<std::size_t>(nr));
  for (int j = 0; j < nr; ++j) rs[static_cast<std::size_t>(j)] = gridValue(w.r_min, w.r_max, j, nr);
  if (w.r_min <= 0.0 && w.r_max >= 0.0) {  // offer "hold course" exactly
    auto nearest = std::min_element(rs.begin(), rs.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    *nearest = 0.0;
  }
  std::vector<VesselCommand> cmds;
  cmds.reserve(static_cast<std::size_t>(nu * nr));
  for (int i = 0; i < nu; ++i)
    for (double r : rs) cmds.push_back({gridValue(w.u_min, w.u_max, i, nu), r});
  generateCommands(ctx, cmds, out);
}

void TrajectoryGenerator::generateWidened(const LocalContext& ctx, std::vector<Candidate>& out) {
  checkContext(ctx);
  const VesselSpec& spec = ctx.scenario->vessel;
  const DynamicWindow w = dynamicWindow(ctx.own, spec, ctx.dt > 0.0 ? ctx.dt : 0.1);
  const int nr = 2 * sampleCount(params_.dwa_yaw_samples) + 1;  // odd: r = 0 included
  std::vector<VesselCommand> cmds;
  for (double u : {0.0, w.u_min})
    for (int j = 0; j < nr; ++j) cmds.push_back({u, gridValue(-spec.max_yaw_rate, spec.max_yaw_rate, j, nr)});
  generateCommands(ctx, cmds, out);
  for (Candidate& c : out) c.widened = true;
}

void TrajectoryGenerator::generateCommands(const LocalContext& ctx, const std::vector<VesselCommand>& commands,
                                           std::vector<Candidate>& out) {
  checkContext(ctx);
  const VesselModel& model = modelFor(ctx);
  out.resize(commands.size());
  for (std::size_t i = 0; i < commands.size(); ++i) rollout(ctx, model, commands[i], out[i]);
  measureIslands(ctx, out);
}

void TrajectoryGenerator::rollout(const LocalContext& ctx, const VesselModel& model, VesselCommand cmd,
                                  Candidate& c) const {
  const CurrentField& current = *ctx.scenario->current;
  const double dt = params_.dwa_rollout_dt;
  const int steps = std::max(1, static_cast<int>(std::lround(params_.dwa_horizon / dt)));
  c.cmd = cmd;
  c.rollout_dt = dt;
  c.widened = false;
  c.vetoed = false;
  c.vetoed_by = nullptr;
  c.states.resize(static_cast<std::size_t>(steps) + 1);
  c.states[0] = ctx.own;
  VesselState s = ctx.own;
  for (int k = 1; k <= steps; ++k) {
    s = model.step(s, cmd, current.at(s.position, ctx.t + (k - 1) * dt), dt);
    c.states[static_cast<std::size_t>(k)] = s;
  }
  const double t_end = ctx.t + steps * dt;
  c.end_ground_velocity = VesselModel::groundVelocity(s, current.at(s.position, t_end));

  // Ships move along their own velocity; between samples the relative motion is straight, so
  // the distance from the origin to the relative segment is the exact closest approach.
  const double own_radius = ctx.scenario->vessel.radius;
  const std::size_t n = ctx.ships.size();
  c.ship_clearance.assign(n, kInf);
  c.end_ship_clearance.assign(n, kInf);
  c.contact_time = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const ObservedShip& ship = ctx.ships[i];
    const double radii = own_radius + trackedRadius(ship), radii2 = radii * radii;
    Vec2 prev = c.states[0].position - ship.position;
    double best2 = prev.squaredNorm();
    for (int k = 1; k <= steps; ++k) {
      const Vec2 rel = c.states[static_cast<std::size_t>(k)].position - (ship.position + ship.velocity * (k * dt));
      best2 = std::min(best2, originSegmentDistanceSquared(prev, rel));
      if (best2 <= radii2) c.contact_time = std::min(c.contact_time, k * dt);
      prev = rel;
    }
    c.ship_clearance[i] = std::sqrt(best2) - radii;
    c.end_ship_clearance[i] = std::sqrt(prev.squaredNorm()) - radii;
  }
}

void TrajectoryGenerator::measureIslands(const LocalContext& ctx, std::vector<Candidate>& out) {
  const Scenario& sc = *ctx.scenario;
  // Already inside an inflated outline (a start near the coast, or pushed by the current):
  // steer by the real outlines until out, or every sample would be vetoed.
  const ObstacleMap* source = sc.inflated_islands.inside(ctx.own.position) ? &sc.islands : &sc.inflated_islands;
  double reach = 0.0;
  for (const Candidate& c : out)
    for (const VesselState& s : c.states) reach = std::max(reach, (s.position - ctx.own.position).squaredNorm());
  reach = std::sqrt(reach) + params_.dwa_dist_cap;
  std::vector<int> ids = source->empty() ? std::vector<int>{} : source->within(ctx.own.position, ctx.own.position, reach);
  if (ids.empty()) {
    for (Candidate& c : out) c.island_clearance = c.end_island_clearance = kInf;
    return;
  }
  if (ids != island_ids_ || source != island_source_) {
    std::vector<Polygon> polys;
    for (int id : ids) polys.push_back(source->polygons()[static_cast<std::size_t>(id)]);
    near_islands_ = ObstacleMap(std::move(polys));
    island_ids_ = std::move(ids);
    island_source_ = source;
  }
  // The rollout is measured by chords of kIslandChordSteps steps: every point of the polyline
  // lies within `dev` (its largest distance from the chord) of the chord, so chord clearance
  // minus dev is a lower bound, tight to a few decimetres. Where that bound reaches 0 the steps
  // are measured one by one (contact is exact). A chord whose bound from the last exact
  // clearance (minus the distance sailed since) cannot beat the running minimum, or the cap,
  // is skipped: the critics need the clearance only below the cap.
  const double cap = params_.dwa_dist_cap;
  for (Candidate& c : out) {
    double best = kInf, bound = -kInf;
    const std::size_t last = c.states.size() - 1;
    for (std::size_t k0 = 0; k0 < last && best > 0.0; k0 += kIslandChordSteps) {
      const std::size_t k1 = std::min(last, k0 + kIslandChordSteps);
      const Vec2 a = c.states[k0].position, b = c.states[k1].position;
      double sailed = 0.0, dev2 = 0.0;
      for (std::size_t k = k0 + 1; k <= k1; ++k) {
        sailed += std::sqrt((c.states[k].position - c.states[k - 1].position).squaredNorm());
        if (k < k1) dev2 = std::max(dev2, originSegmentDistanceSquared(a - c.states[k].position, b - c.states[k].position));
      }
      bound -= sailed;
      if (bound >= std::min(best, cap)) continue;
      double d = near_islands_.segmentClearance(a, b) - std::sqrt(dev2);
      if (d <= 0.0) {  // possible contact: step by step, exactly
        d = kInf;
        for (std::size_t k = k0 + 1; k <= k1 && d > 0.0; ++k) {
          d = std::min(d, near_islands_.segmentClearance(c.states[k - 1].position, c.states[k].position));
          if (d <= 0.0) c.contact_time = std::min(c.contact_time, c.rollout_dt * static_cast<double>(k));
        }
      }
      best = std::min(best, d);
      bound = d;
    }
    c.island_clearance = best;
    c.end_island_clearance = best <= 0.0 ? 0.0 : near_islands_.clearance(c.end().position);
  }
}

void TrajectoryGenerator::refineContactTimes(const LocalContext& ctx, std::vector<Candidate>& cands) const {
  const double own_radius = ctx.scenario->vessel.radius;
  for (Candidate& c : cands) {
    if (!std::isfinite(c.contact_time)) continue;
    double first = kInf;
    if (c.island_clearance <= 0.0 && island_source_ != nullptr) {
      for (std::size_t k = 1; k < c.states.size(); ++k) {
        const Vec2 a = c.states[k - 1].position, b = c.states[k].position;
        if (near_islands_.segmentClearance(a, b) > 0.0) continue;
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 20; ++it) {
          const double mid = 0.5 * (lo + hi);
          (near_islands_.segmentClearance(a, a + (b - a) * mid) > 0.0 ? lo : hi) = mid;
        }
        first = (static_cast<double>(k - 1) + hi) * c.rollout_dt;
        break;
      }
    }
    for (std::size_t i = 0; i < ctx.ships.size(); ++i) {
      const ObservedShip& ship = ctx.ships[i];
      const double radii = own_radius + trackedRadius(ship);
      for (std::size_t k = 1; k < c.states.size(); ++k) {
        const double t0 = c.rollout_dt * static_cast<double>(k - 1), t1 = c.rollout_dt * static_cast<double>(k);
        if (t0 >= first) break;
        const Vec2 p = c.states[k - 1].position - (ship.position + ship.velocity * t0);
        const Vec2 q = c.states[k].position - (ship.position + ship.velocity * t1);
        // |p + (q - p) f| = radii, smallest f in [0, 1].
        const Vec2 d = q - p;
        const double a = d.squaredNorm(), b = 2.0 * p.dot(d), cc = p.squaredNorm() - radii * radii;
        if (cc <= 0.0) {
          first = std::min(first, t0);
          break;
        }
        const double disc = b * b - 4.0 * a * cc;
        if (a == 0.0 || disc < 0.0) continue;
        const double f = (-b - std::sqrt(disc)) / (2.0 * a);
        if (f >= 0.0 && f <= 1.0) {
          first = std::min(first, t0 + f * (t1 - t0));
          break;
        }
      }
    }
    if (std::isfinite(first)) c.contact_time = first;
  }
}

// ---------------------------------------------------------------- DwaPlanner

DwaPlanner::DwaPlanner(std::string name, const DwaParams& params, std::vector<std::unique_ptr<Critic>> critics,
                       DwaOptions options)
    : name_(std::move(name)), params_(params), critics_(std::move(critics)), options_(options), generator_(params) {}
DwaPlanner::~DwaPlanner() = default;

int DwaPlanner::score(const LocalContext& ctx, std::vector<Candidate>& cands, std::string& note) {
  const std::size_t n = cands.size();
  raw_.assign(critics_.size(), std::vector<double>(n, 0.0));
  DwaHints hints;
  for (std::size_t k = 0; k < critics_.size(); ++k) {
    Critic& critic = *critics_[k];
    critic.prepare(ctx, cands, hints);
    for (std::size_t j = 0; j < n; ++j) {
      if (cands[j].vetoed) continue;
      const double s = critic.score(cands[j]);
      if (!(s >= 0.0)) {  // negative (or NaN): vetoed
        cands[j].vetoed = true;
        cands[j].vetoed_by = critic.name();
      } else {
        raw_[k][j] = s;
      }
    }
  }
  // Eq. 16 with every weighted term normalised over the survivors (Nav2's lesson: unnormalised
  // critics make the weights depend on units and map scale).
  std::vector<double> total(n, 0.0);
  bool any = false;
  for (std::size_t k = 0; k < critics_.size(); ++k) {
    const double w = critics_[k]->weight();
    if (w == 0.0) continue;
    double sum = 0.0;
    for (std::size_t j = 0; j < n; ++j)
      if (!cands[j].vetoed) sum += raw_[k][j];
    const double scale = options_.normalise ? (sum > 0.0 ? 1.0 / sum : 0.0) : 1.0;
    for (std::size_t j = 0; j < n; ++j)
      if (!cands[j].vetoed) total[j] += w * raw_[k][j] * scale;
  }
  int best = -1;
  for (std::size_t j = 0; j < n; ++j) {
    if (cands[j].vetoed) continue;
    any = true;
    if (best < 0 || total[j] > total[static_cast<std::size_t>(best)]) best = static_cast<int>(j);
  }
  if (!any) return -1;
  for (const auto& critic : critics_) critic->debrief(cands[static_cast<std::size_t>(best)], note);
  return best;
}

LocalDecision DwaPlanner::decide(const LocalContext& ctx) {
  generator_.generate(ctx, candidates_);
  LocalDecision d;
  std::string note;
  int best = score(ctx, candidates_, note);
  if (best >= 0) {
    d.command = candidates_[static_cast<std::size_t>(best)].cmd;
    d.note = note;
    return d;
  }
  // Dead end: no sample of the window survives. Count who vetoed what, then brake and widen the
  // yaw samples to the whole rate range; if even those all fail, take the one that keeps the
  // most clearance (turn toward free water while braking). Never return nothing.
  std::string vetoes;
  for (const auto& critic : critics_) {
    const auto count = std::count_if(candidates_.begin(), candidates_.end(),
                                     [&](const Candidate& c) { return c.vetoed_by == critic->name(); });
    if (count > 0) vetoes += fmt::format("{}{} {}", vetoes.empty() ? "" : ", ", critic->name(), count);
  }
  generator_.generateWidened(ctx, candidates_);
  note.clear();
  best = score(ctx, candidates_, note);
  if (best >= 0) {
    const Candidate& c = candidates_[static_cast<std::size_t>(best)];
    d.command = c.cmd;
    d.note = fmt::format("dead end ({} vetoed): slowing, yaw samples widened", vetoes);
  } else {
    // Free water: the sample that stays clear longest, then the one with most clearance.
    generator_.refineContactTimes(ctx, candidates_);
    auto it = std::max_element(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
      if (a.contact_time != b.contact_time) return a.contact_time < b.contact_time;
      return a.clearance() < b.clearance();
    });
    d.command = it->cmd;
    d.note = fmt::format("dead end ({} vetoed): braking, turning toward free water", vetoes);
  }
  if (!note.empty()) d.note += "; " + note;
  return d;
}

}  // namespace usvplan
