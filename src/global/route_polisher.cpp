#include "route_polisher.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "usvplan/cost/sailing_time.hpp"

namespace usvplan::detail {
namespace {

/// The 8 compass directions, axes first: both recipes try them in this order.
constexpr double kDiag = std::numbers::sqrt2 / 2.0;
constexpr std::array<Vec2, 8> kCompass = {Vec2{1, 0},         Vec2{0, 1},          Vec2{-1, 0},         Vec2{0, -1},
                                          Vec2{kDiag, kDiag}, Vec2{-kDiag, kDiag}, Vec2{-kDiag, -kDiag}, Vec2{kDiag, -kDiag}};
/// s: smaller "improvements" of a vertex sweep are rounding.
constexpr double kGain = 1e-9;
/// s: a shift of the departure clock below which a vertex sweep does not re-try a vertex that
/// found no move (a gridded current changes over hours, eq. 1's scene-3 eddies every period).
constexpr double kRetryShift = 1e-3;

}  // namespace

RoutePolisher::RoutePolisher(const PlanRequest& request, std::vector<Vec2>& route)
    : field_(*request.scenario->current),
      obstacles_(request.scenario->inflated_islands),
      bounds_(request.scenario->bounds),
      speed_(request.scenario->vessel.speed),
      t0_(request.t0),
      varying_(field_.timeVarying()),
      route_(route) {
  recomputeFrom(0);
}

double RoutePolisher::leg(Vec2 a, Vec2 b, double t) const { return legTime(field_, a, b, speed_, t); }

double RoutePolisher::total() const { return pathTime(field_, route_, speed_, t0_); }

void RoutePolisher::recomputeFrom(std::size_t k) {
  arrive_.resize(route_.size(), t0_);
  if (!arrive_.empty()) arrive_[0] = t0_;
  timed_ = std::min(timed_, k);
}

double RoutePolisher::arrival(std::size_t j) {
  // The same recurrence, in the same order, as an eager re-timing: the values are identical.
  for (; timed_ < j; ++timed_) arrive_[timed_ + 1] = arrive_[timed_] + leg(route_[timed_], route_[timed_ + 1], arrive_[timed_]);
  return arrive_[j];
}

double RoutePolisher::baseline(std::size_t i) { return varying_ ? arrival(i + 1) : arrival(route_.size() - 1) - t0_; }

double RoutePolisher::with(std::size_t i, Vec2 q) {
  const double t0 = arrival(i - 1);
  const double t1 = t0 + leg(route_[i - 1], q, t0);
  const double t2 = t1 + leg(q, route_[i + 1], t1);
  return varying_ ? t2 : (arrival(route_.size() - 1) - t0_) + (t2 - arrival(i + 1));
}

double RoutePolisher::without(std::size_t i) {
  const double t0 = arrival(i - 1);
  const double t2 = t0 + leg(route_[i - 1], route_[i + 1], t0);
  return varying_ ? t2 : (arrival(route_.size() - 1) - t0_) + (t2 - arrival(i + 1));
}

void RoutePolisher::dropUseless() {
  for (std::size_t i = 1; i + 1 < route_.size();) {
    if (without(i) <= baseline(i) && obstacles_.segmentFree(route_[i - 1], route_[i + 1])) {
      route_.erase(route_.begin() + static_cast<std::ptrdiff_t>(i));
      recomputeFrom(i - 1);
    } else {
      ++i;
    }
  }
}

void RoutePolisher::split(double max_leg) {
  std::vector<Vec2> out{route_.front()};
  for (std::size_t i = 1; i < route_.size(); ++i) {
    const Vec2 a = route_[i - 1], b = route_[i];
    const int parts = std::max(1, static_cast<int>(std::ceil(distance(a, b) / max_leg)));
    for (int k = 1; k < parts; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / parts));
    out.push_back(b);
  }
  route_ = std::move(out);
  recomputeFrom(0);
}

void RoutePolisher::shortcut() {
  std::vector<double> legs;
  double t = t0_;
  for (std::size_t i = 0; i + 2 < route_.size(); ++i) {
    // Times of the legs after i, departing in turn.
    legs.clear();
    double tk = t;
    for (std::size_t k = i; k + 1 < route_.size(); ++k) {
      const double dt = leg(route_[k], route_[k + 1], tk);
      legs.push_back(dt);
      tk += dt;
    }
    for (std::size_t j = route_.size() - 1; j >= i + 2; --j) {
      double skipped = 0.0;
      for (std::size_t k = i; k < j; ++k) skipped += legs[k - i];
      if (!obstacles_.segmentFree(route_[i], route_[j])) continue;
      if (leg(route_[i], route_[j], t) < skipped) {
        route_.erase(route_.begin() + static_cast<std::ptrdiff_t>(i + 1), route_.begin() + static_cast<std::ptrdiff_t>(j));
        break;
      }
    }
    t += leg(route_[i], route_[i + 1], t);
  }
  recomputeFrom(0);
}

std::uint64_t RoutePolisher::sweepVertices(double step, double min_step, int max_sweeps, int& sweeps,
                                           const std::function<bool()>& out_of_time) {
  // Active set: a vertex that found no paying move at this step is tried again only once it or
  // a neighbour has moved, or (time-varying field) the clock at its predecessor has shifted by
  // more than kRetryShift since. Its trial would otherwise repeat with the same legs and so the
  // same outcome; without this, the late sweeps of a long route re-try every vertex to move a few.
  constexpr std::uint64_t kNever = ~std::uint64_t{0};
  std::uint64_t moves = 0;
  std::vector<std::uint64_t> moved_at, failed_at;  // move counter when vertex i last moved / failed
  std::vector<double> failed_clock;                // arrival at i - 1 when it failed
  auto reset = [&] {
    moved_at.assign(route_.size(), 0);
    failed_at.assign(route_.size(), kNever);
    failed_clock.assign(route_.size(), 0.0);
  };
  reset();
  while (step >= min_step && sweeps < max_sweeps && !out_of_time()) {
    bool improved = false;
    for (std::size_t i = 1; i + 1 < route_.size(); ++i) {
      if (failed_at[i] != kNever && std::max({moved_at[i - 1], moved_at[i], moved_at[i + 1]}) < failed_at[i] &&
          (!varying_ || std::abs(arrival(i - 1) - failed_clock[i]) <= kRetryShift))
        continue;
      bool moved = false;
      for (const Vec2& d : kCompass)
        for (;;) {  // keep going while this direction pays
          const Vec2 q = route_[i] + d * step;
          if (!bounds_.contains(q)) break;
          if (!(with(i, q) < baseline(i) - kGain)) break;
          if (!obstacles_.segmentFree(route_[i - 1], q) || !obstacles_.segmentFree(q, route_[i + 1])) break;
          route_[i] = q;
          recomputeFrom(i - 1);
          moved = true;
          ++moves;
        }
      if (moved) {
        improved = true;
        moved_at[i] = moves;
        failed_at[i] = kNever;
      } else {
        failed_at[i] = moves + 1;  // later than every move so far, earlier than the next
        failed_clock[i] = arrival(i - 1);
      }
    }
    ++sweeps;
    if (!improved) {
      dropUseless();
      step *= 0.5;
      reset();
    }
  }
  return moves;
}

void RoutePolisher::bendStretches(std::size_t stride, double h0, double h_min, const std::function<bool()>& out_of_time) {
  const std::size_t last = route_.size() - 1;
  if (last < 2) return;
  recomputeFrom(0);
  arrival(last);
  for (std::size_t c = std::min(stride, last - 1); c < last; c += stride) {
    if (out_of_time()) return;
    const std::size_t lo = c >= stride ? c - stride : 0, hi = std::min(c + stride, last);
    // Legs lo..hi of a candidate, departing at the arrival time at lo.
    auto stretch = [&](const std::vector<Vec2>& pts) {
      double t = arrive_[lo];
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        t += leg(pts[i], pts[i + 1], t);
        if (!std::isfinite(t)) return kInfinity;
      }
      return t - arrive_[lo];
    };
    auto free = [&](const std::vector<Vec2>& pts) {
      for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        if (!bounds_.contains(pts[i + 1]) || !obstacles_.segmentFree(pts[i], pts[i + 1])) return false;
      return true;
    };
    std::vector<Vec2> cur(route_.begin() + static_cast<std::ptrdiff_t>(lo), route_.begin() + static_cast<std::ptrdiff_t>(hi + 1));
    std::vector<Vec2> cand = cur;
    double best = stretch(cur);
    for (double h = h0; h >= h_min; h *= 0.5) {
      bool moved = true;
      while (moved) {
        moved = false;
        for (const Vec2& d : kCompass) {
          for (std::size_t i = lo + 1; i < hi; ++i) {
            const double w = 1.0 - static_cast<double>(i > c ? i - c : c - i) / static_cast<double>(stride);
            cand[i - lo] = cur[i - lo] + d * (h * w);
          }
          const double tc = stretch(cand);
          if (tc < best && free(cand)) {
            cur = cand;
            best = tc;
            moved = true;
            break;
          }
        }
      }
    }
    std::copy(cur.begin(), cur.end(), route_.begin() + static_cast<std::ptrdiff_t>(lo));
    // The clock along the moved stretch: the next stretch starts inside it.
    recomputeFrom(lo);
    arrival(hi);
  }
}

// ---------------------------------------------------------------------------------------------
// The recipes

std::vector<Vec2> polishRoute(const PlanRequest& req, std::vector<Vec2> route, const PolishOptions& opt,
                              PolishReport& report, const Stopwatch* clock) {
  const Scenario& s = *req.scenario;
  route = dropCollinear(route);
  report.time_before = pathTime(*s.current, route, s.vessel.speed, req.t0);
  report.time_after = report.time_before;
  report.vertices_after = route.size();
  if (route.size() < 2 || !std::isfinite(report.time_before)) return route;
  const std::vector<Vec2> input = route;
  const std::function<bool()> out_of_time = [&] {
    return clock && req.budget.time_limit && clock->cpu() > *req.budget.time_limit;
  };
  RoutePolisher polish(req, route);
  double level_step = opt.initial_step;
  for (const double max_leg : opt.leg_levels) {
    polish.split(max_leg);
    report.moves += polish.sweepVertices(level_step, opt.min_step, opt.max_sweeps, report.sweeps, out_of_time);
    polish.dropUseless();
    level_step = std::max(opt.min_step, 0.5 * level_step);
  }
  report.time_after = pathTime(*s.current, route, s.vessel.speed, req.t0);
  if (!(report.time_after <= report.time_before)) {  // only possible in a non-FIFO time-varying field
    route = input;
    report.time_after = report.time_before;
  }
  report.vertices_after = route.size();
  return route;
}

void polishInSailingTime(std::vector<Vec2>& path, const PlanRequest& request, double step, int rounds,
                         const std::function<bool()>& out_of_time,
                         std::vector<std::pair<std::string, double>>& extra) {
  if (path.size() < 2) return;
  const std::vector<Vec2> original = path;
  RoutePolisher polish(request, path);
  const double before = polish.total();
  extra.emplace_back("time_tree_path", before);
  polish.shortcut();
  extra.emplace_back("time_after_shortcut", polish.total());
  polish.split(step);
  for (std::size_t stride : {8u, 4u, 2u, 1u})
    for (int r = 0; r < rounds; ++r) polish.bendStretches(stride, step / 4.0, 0.25, out_of_time);
  extra.emplace_back("time_after_descent", polish.total());
  polish.shortcut();
  const double after = polish.total();
  // Each move is judged on the legs it changes, departing at the arrival time it finds; in a
  // time-varying field the later legs' clocks shift too, so keep the polish only if it paid.
  if (!(after <= before)) path = original;
  extra.emplace_back("time_polished", std::min(after, before));
}

std::vector<Vec2> dropCollinear(const std::vector<Vec2>& path) {
  if (path.size() < 3) return path;
  std::vector<Vec2> out{path.front()};
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Vec2 a = out.back() - path[i], b = path[i + 1] - path[i];
    const double scale = std::sqrt(a.squaredNorm() * b.squaredNorm());
    const bool straight = scale > 0.0 && std::abs(a.cross(b)) <= 1e-9 * scale && a.dot(b) < 0.0;
    const bool duplicate = a.squaredNorm() == 0.0;
    if (!straight && !duplicate) out.push_back(path[i]);
  }
  out.push_back(path.back());
  return out;
}

}  // namespace usvplan::detail
