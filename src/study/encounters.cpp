// Encounter designs, their scenario text and the seeded random generator (study/encounters.hpp).
#include "usvplan/study/encounters.hpp"

#include <cmath>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/sim/colregs_judge.hpp"
#include "usvplan/sim/judge_params.hpp"

namespace usvplan::study {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kLatchStep = 0.1;  ///< s: the judge samples once per control step (10 Hz)

/// Fixed decimals, and never "-0.000": the text must not depend on the sign of a rounded zero.
std::string fixed(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

/// Shortest text that reads back as the same double (fmt's algorithm: the same everywhere).
std::string exact(double v) { return v == 0.0 ? std::string("0") : fmt::format("{}", v); }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? '\'' : c;
  return out + "\"";
}

/// Degrees off our course, signed as the frame is (counter-clockwise: to port).
double relativeCourseDeg(Vec2 velocity, double own_heading) {
  return velocity.squaredNorm() > 0.0 ? angleDiff(velocity.angle(), own_heading) / kDeg : 0.0;
}

struct Draw {
  double relative_course;  ///< rad, counter-clockwise from our course
  double speed;            ///< m/s
};

/// The course and speed ranges of each situation (docs/encounters.md, "The random encounters").
Draw drawCourseAndSpeed(EncounterType type, Rng& rng, double own_speed) {
  switch (type) {
    case EncounterType::HeadOn: return {kPi + rng.uniform(-10.0, 10.0) * kDeg, rng.uniform(2.0, 12.0)};
    case EncounterType::CrossingGiveWay: return {rng.uniform(10.0, 170.0) * kDeg, rng.uniform(2.0, 12.0)};
    case EncounterType::CrossingStandOn: return {-rng.uniform(10.0, 170.0) * kDeg, rng.uniform(2.0, 12.0)};
    case EncounterType::Overtaking: return {rng.uniform(-25.0, 25.0) * kDeg, rng.uniform(0.2, 0.7) * own_speed};
    case EncounterType::Overtaken: return {rng.uniform(-25.0, 25.0) * kDeg, rng.uniform(1.3, 1.8) * own_speed};
    case EncounterType::None: break;
  }
  throw Error("randomEncounter: no ranges for encounter type none");
}

DesignedShip drawShip(const EncounterDesign& d, const EncounterGeneratorOptions& o, const ColregsThresholds& th,
                      int number, Rng& rng) {
  DesignedShip ship;
  ship.name = fmt::format("TS{}", number);
  const auto& types = generatedTypes();
  ship.designed = types[rng.below(types.size())];  // drawn once: the situations stay equally likely
  const double heading = d.ownHeading();
  const Vec2 own_velocity = Vec2::polar(d.own_speed, heading);
  constexpr int kAttempts = 10000;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const Draw draw = drawCourseAndSpeed(ship.designed, rng, d.own_speed);
    const double t_cpa = rng.uniform(o.t_cpa_min, o.t_cpa_max);
    const double dcpa = rng.uniform(-o.dcpa_max, o.dcpa_max);
    const Vec2 velocity = Vec2::polar(draw.speed, heading + draw.relative_course);
    // At the CPA the relative position is across the relative velocity; > 0 puts the ship on
    // our port side (or ahead when it crosses square to our track).
    const Vec2 rel_velocity = velocity - own_velocity;
    Vec2 across = rel_velocity.perp().normalized();
    if (across.dot(Vec2::polar(1.0, heading).perp()) < 0.0) across = -across;
    const Vec2 at_cpa = d.ownAt(t_cpa) + across * dcpa;
    const Vec2 start = at_cpa - velocity * t_cpa;
    if (distance(start, d.own_start) < o.min_start_range) continue;
    const Ship probe{ship.name, 0.0, ShipTrack::constantVelocity(start, velocity)};
    if (expectedEncounterType(d.own_start, own_velocity, d.straightTime(), probe, th) != ship.designed) continue;
    ship.start = start;
    ship.velocity = velocity;
    ship.t_cpa = t_cpa;
    ship.dcpa = dcpa;
    ship.radius = std::round(rng.uniform(o.radius_min, o.radius_max) * 10.0) / 10.0;
    ship.ais = !rng.chance(o.no_ais_share);
    ship.note = fmt::format("{}: {} m/s on a course {} deg off ours, CPA {} m at t = {} s{}",
                            encounterTypeName(ship.designed), fixed(draw.speed, 1),
                            fixed(relativeCourseDeg(velocity, heading), 0), fixed(std::abs(dcpa), 1), fixed(t_cpa, 1),
                            ship.ais ? "" : ", radar only (no AIS)");
    return ship;
  }
  throw Error(fmt::format("randomEncounter: no {} geometry after {} draws", encounterTypeName(ship.designed), kAttempts));
}

}  // namespace

Bounds encounterBounds(double half_length) {
  const double h = 1.2 * half_length + 2.5;
  return {{-h, -h}, {h, h}};
}

Vec2 EncounterDesign::ownAt(double t) const { return own_start + (goal - own_start).normalized() * (own_speed * t); }

std::string realisticSensingBlock(std::uint64_t seed) {
  return fmt::format(
      "sensing: {{ais: {{interval: 10, latency: 1.0, position_sigma: 10, velocity_sigma: 0.3, dropout: 0.05}}, "
      "radar: {{range: 3000, sweep: 2.5, position_sigma: 15}}, seed: {}}}\n",
      seed);
}

std::string encounterYaml(const EncounterDesign& d, const YamlOptions& options) {
  std::string y;
  y += fmt::format("# usvplan scenario (format 1): {} (docs/encounters.md); written by `usvplan bench --encounters "
                   "--emit`.\n",
                   d.set == "imazu" ? fmt::format("Imazu problem {}", d.index)
                                    : fmt::format("random encounter {} of seed {}", d.index, d.seed));
  y += fmt::format("# The own ship sails north along x = {} at {} m/s from ({}, {}) to ({}, {}): it is at y = {} + {} t.\n",
                   fixed(d.own_start.x, 0), fixed(d.own_speed, 0), fixed(d.own_start.x, 0), fixed(d.own_start.y, 0),
                   fixed(d.goal.x, 0), fixed(d.goal.y, 0), fixed(d.own_start.y, 0), fixed(d.own_speed, 0));
  y += "# Every ship holds its velocity (none reacts); each comment says what it would do if nobody altered.\n";
  y += "# Rerun as the benchmark does: usvplan simulate THIS.yaml --global astar --local proposed\n";
  y += "format: 1\n";
  y += "name: " + d.name + "\n";
  y += "description: " + quoted(d.description) + "\n";
  y += fmt::format("bounds: [[{}, {}], [{}, {}]]\n", exact(d.bounds.min.x), exact(d.bounds.min.y),
                   exact(d.bounds.max.x), exact(d.bounds.max.y));
  y += fmt::format("start: {{position: [{}, {}], heading: {}}}\n", fixed(d.own_start.x, 3), fixed(d.own_start.y, 3),
                   exact(d.ownHeading()));
  y += fmt::format("goal: {{position: [{}, {}], tolerance: {}}}\n", fixed(d.goal.x, 3), fixed(d.goal.y, 3),
                   exact(d.goal_tolerance));
  y += fmt::format("vessel: {{speed: {}, max_yaw_rate: 0.8, max_accel: 2.0, max_yaw_accel: 1.6, radius: {}}}\n",
                   exact(d.own_speed), exact(d.own_radius));
  if (!d.ships.empty()) y += "ships:\n";
  for (const DesignedShip& s : d.ships) {
    y += fmt::format("  - {{name: {}, radius: {}, start: [{}, {}], velocity: [{}, {}]{}}}", s.name, exact(s.radius),
                     fixed(s.start.x, 3), fixed(s.start.y, 3), fixed(s.velocity.x, 4), fixed(s.velocity.y, 4),
                     options.ais_key && !s.ais ? ", ais: false" : "");
    y += s.note.empty() ? "\n" : "  # " + s.note + "\n";
  }
  if (options.sensing_seed) y += realisticSensingBlock(*options.sensing_seed);
  return y;
}

EncounterType expectedEncounterType(Vec2 own_start, Vec2 own_velocity, double t_end, const Ship& ship,
                                    const ColregsThresholds& th, double* t_latch) {
  const double heading = own_velocity.angle();
  for (long k = 0;; ++k) {
    const double t = kLatchStep * static_cast<double>(k);
    if (t > t_end) break;
    const ShipState other = ship.at(t);
    const EncounterAssessment a =
        classifyEncounter(own_start + own_velocity * t, heading, own_velocity, other.position, other.velocity, th);
    if (a.type != EncounterType::None) {
      if (t_latch) *t_latch = t;
      return a.type;
    }
  }
  return EncounterType::None;
}

EncounterType expectedEncounterType(const Scenario& scenario, const Ship& ship, double* t_latch) {
  const Vec2 leg = scenario.goal.position - scenario.start.position;
  const Vec2 velocity = leg.normalized() * scenario.vessel.speed;
  return expectedEncounterType(scenario.start.position, velocity, leg.norm() / scenario.vessel.speed, ship,
                               judgeThresholds(JudgeParams::from(scenario.params)), t_latch);
}

const std::vector<EncounterType>& generatedTypes() {
  static const std::vector<EncounterType> types = {EncounterType::HeadOn, EncounterType::CrossingGiveWay,
                                                   EncounterType::CrossingStandOn, EncounterType::Overtaking,
                                                   EncounterType::Overtaken};
  return types;
}

EncounterDesign randomEncounter(std::uint64_t seed, std::uint64_t index, const EncounterGeneratorOptions& o) {
  if (o.min_ships < 1 || o.max_ships < o.min_ships) throw Error("randomEncounter: need 1 <= min_ships <= max_ships");
  Rng rng = Rng::stream(seed, index);  // encounter i of seed s alone: the same in any shard
  EncounterDesign d;
  d.set = "random";
  d.seed = seed;
  d.index = index;
  d.name = fmt::format("random-{}-{:06d}", seed, index);
  const double l = o.half_length;
  d.bounds = encounterBounds(l);
  d.own_start = {0.0, -l};
  d.goal = {0.0, l};
  d.own_speed = o.own_speed;
  const ColregsThresholds th = judgeThresholds(JudgeParams{});
  const int n = o.min_ships + static_cast<int>(rng.below(static_cast<std::uint64_t>(o.max_ships - o.min_ships + 1)));
  std::string kinds;
  for (int i = 1; i <= n; ++i) {
    d.ships.push_back(drawShip(d, o, th, i, rng));
    kinds += (kinds.empty() ? "" : ", ") + std::string(encounterTypeName(d.ships.back().designed));
  }
  d.description = fmt::format("Random encounter {} of seed {}: {} ship{} ({})", index, seed, n, n == 1 ? "" : "s", kinds);
  return d;
}

}  // namespace usvplan::study
