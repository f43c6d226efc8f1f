#include "usvplan/env/current.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "usvplan/core/rng.hpp"

namespace usvplan {
namespace {

double sgn(double v) { return v < 0.0 ? -1.0 : 1.0; }  // sgn(0) read as +1: counter-clockwise

}  // namespace

Vec2 Eddy::velocity(Vec2 p) const {
  const Vec2 d = p - center;
  const double r2 = d.squaredNorm();
  const double core2 = core_radius * core_radius;
  const double ax = std::abs(a.x), ay = std::abs(a.y), s = sgn(a.y);
  if (model == EddyModel::LambOseen) {
    // v_theta(r) = K/r (1 - exp(-1.2564 r^2 / rc^2)): peak at r = rc. K is set so that the peak
    // equals the spiral's: sqrt(2) max(|a_x|, |a_y|) / rc at r = rc.
    if (r2 == 0.0) return {};
    const double r = std::sqrt(r2);
    constexpr double kAlpha = 1.25643;  // makes r = rc the radius of peak speed
    const double rc = core_radius > 0.0 ? core_radius : 1e-9;
    const double peak_shape = 1.0 - std::exp(-kAlpha);  // (1 - e^-alpha) / rc at r = rc, times K
    const double k = std::sqrt(2.0) * std::max(ax, ay) / peak_shape;
    const double vt = k / r * (1.0 - std::exp(-kAlpha * r2 / (rc * rc)));
    return d.perp() * (s * vt / r);
  }
  // Eq. 1 with grad f = 2 d: the 2's cancel against 1/(2f). Inside the core f = core^2.
  const double f = std::max(r2, core2);
  if (f == 0.0) return {};
  if (model == EddyModel::Literal) return {(-ax * d.x - ay * d.y) / f, (s * ax * d.x - ay * d.y) / f};
  return {(-ax * d.x - s * ay * d.y) / f, (s * ax * d.x - ay * d.y) / f};
}

double Eddy::peakSpeed() const {
  if (core_radius <= 0.0) return std::numeric_limits<double>::infinity();
  const double ax = std::abs(a.x), ay = std::abs(a.y);
  // Literal eq. 1 with a_y < 0 is c = -(a_x dx + a_y dy)/f (1, 1): largest along (a_x, a_y).
  if (model == EddyModel::Literal && a.y < 0.0) return std::sqrt(2.0) * std::hypot(ax, ay) / core_radius;
  return std::sqrt(2.0) * std::max(ax, ay) / core_radius;
}

Eddy Eddy::withPeakSpeed(double speed) const {
  Eddy e = *this;
  const double p = peakSpeed();
  if (std::isfinite(p) && p > 0.0) {
    // Keep the sign of a_y (the turning sense) even when the new speed is 0.
    const double k = speed / p;
    e.a = {a.x * k, a.y * k};
    if (e.a.y == 0.0 && a.y < 0.0) e.a.y = -0.0;
  }
  return e;
}

Vec2 EddyField::at(Vec2 p, double) const {
  Vec2 c = uniform_;
  for (const Eddy& e : eddies_) c += e.velocity(p);
  return c;
}

Vec2 SumField::at(Vec2 p, double t) const {
  Vec2 c;
  for (const auto& f : parts_) c += f->at(p, t);
  return c;
}
bool SumField::timeVarying() const {
  return std::any_of(parts_.begin(), parts_.end(), [](const auto& f) { return f->timeVarying(); });
}
bool SumField::hasData(Vec2 p, double t) const {
  return std::all_of(parts_.begin(), parts_.end(), [&](const auto& f) { return f->hasData(p, t); });
}

std::optional<std::vector<double>> SumField::timeBreakpoints(double t0, double t1) const {
  std::vector<double> all;
  for (const auto& part : parts_) {
    const auto b = part->timeBreakpoints(t0, t1);
    if (!b) return std::nullopt;
    all.insert(all.end(), b->begin(), b->end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

double SumField::integrationStep() const {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& f : parts_) h = std::min(h, f->integrationStep());
  return h;
}

TimeVaryingEddyField::TimeVaryingEddyField(std::vector<Eddy> home, Vec2 uniform, CurrentVariation v)
    : home_(std::move(home)), uniform_(uniform), v_(v) {
  // The epochs of the first kTableHorizon seconds, drawn once: a leg's sub-steps and a DWA
  // rollout query the same epoch thousands of times, and redrawing it each time (hashes,
  // sincos, hypot) was half of scene 3's simulation time. Later (or negative) times draw.
  if (!home_.empty() && v_.period > 0.0)
    table_epochs_ = static_cast<std::size_t>(
        std::min(std::ceil(kTableHorizon / v_.period), static_cast<double>(kMaxTableEddies / home_.size())));
  table_.reserve(table_epochs_ * home_.size());
  for (std::size_t k = 0; k < table_epochs_; ++k)
    for (std::size_t i = 0; i < home_.size(); ++i) table_.push_back(drawEddy(i, static_cast<std::int64_t>(k)));
}

double TimeVaryingEddyField::epochStart(double t) const {
  return std::floor(t / v_.period) * v_.period;
}

namespace {

/// floor(t / period) as an integer, saturated (a time beyond ~1e18 periods, or NaN, would make
/// the cast undefined).
std::int64_t epochIndex(double t, double period) {
  const double epoch = std::floor(t / period);
  if (!(epoch > -9.0e18)) return std::numeric_limits<std::int64_t>::min();
  if (!(epoch < 9.0e18)) return std::numeric_limits<std::int64_t>::max();
  return static_cast<std::int64_t>(epoch);
}

}  // namespace

Eddy TimeVaryingEddyField::eddyAt(std::size_t i, double t) const { return drawEddy(i, epochIndex(t, v_.period)); }

Eddy TimeVaryingEddyField::drawEddy(std::size_t i, std::int64_t epoch) const {
  const auto k = static_cast<std::uint64_t>(epoch);
  // Counter-based draws (SplitMix64 of seed, epoch, eddy, draw): cheap enough for the planners'
  // inner loops and free of shared state, so queries may come in any order from any thread.
  const std::uint64_t base = splitmix64(v_.seed ^ splitmix64(k ^ splitmix64(static_cast<std::uint64_t>(i) + 1)));
  auto draw = [base](std::uint64_t j) { return static_cast<double>(splitmix64(base + j) >> 11) * 0x1.0p-53; };
  // Uniform in the disc of radius center_jitter (sqrt for an area-uniform radius).
  const double rad = v_.center_jitter * std::sqrt(draw(0));
  const double ang = -kPi + kTwoPi * draw(1);
  const double peak = v_.peak_lo + (v_.peak_hi - v_.peak_lo) * draw(2);
  Eddy e = home_[i].withPeakSpeed(peak);
  e.center = home_[i].center + Vec2::polar(rad, ang);
  return e;
}

std::vector<Eddy> TimeVaryingEddyField::eddiesAt(double t) const {
  std::vector<Eddy> out;
  out.reserve(home_.size());
  for (std::size_t i = 0; i < home_.size(); ++i) out.push_back(eddyAt(i, t));
  return out;
}

// No SLP vectorisation here: GCC 12 (since the library is built with -fno-semantic-interposition)
// turned the sum into a 16-byte reload of the two 8-byte halves just stored, a store-forwarding
// stall per eddy that made scene 3's replans 25% slower (perf, issue 16). Scalar additions in the
// same order: the same result, bit for bit.
#if defined(__GNUC__) && !defined(__clang__)
[[gnu::optimize("no-tree-slp-vectorize")]]
#endif
Vec2 TimeVaryingEddyField::at(Vec2 p, double t) const {
  double cx = uniform_.x, cy = uniform_.y;
  const std::int64_t k = epochIndex(t, v_.period);
  const std::size_t n = home_.size();
  if (k >= 0 && static_cast<std::uint64_t>(k) < table_epochs_) {
    const Eddy* e = table_.data() + static_cast<std::size_t>(k) * n;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 v = e[i].velocity(p);
      cx += v.x;
      cy += v.y;
    }
    return {cx, cy};
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 v = drawEddy(i, k).velocity(p);
    cx += v.x;
    cy += v.y;
  }
  return {cx, cy};
}

FieldMaximum strongestCurrent(const CurrentField& field, const Bounds& b, double h, double t) {
  FieldMaximum best;
  const int nx = static_cast<int>(std::floor(b.width() / h)) + 1;
  const int ny = static_cast<int>(std::floor(b.height() / h)) + 1;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const Vec2 p{b.min.x + i * h, b.min.y + j * h};
      const double s = field.at(p, t).norm();
      if (s > best.speed) best = {s, p};
    }
  return best;
}

}  // namespace usvplan
