#include "grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/cost/sailing_time.hpp"

namespace usvplan::detail {

// ---------------------------------------------------------------------------------------------
// Moves
// ---------------------------------------------------------------------------------------------

void checkDirections(double directions, const char* key) {
  const double r = std::round(directions);
  if (!(r == directions) || r < 8 || r > 64 || static_cast<int>(r) % 8 != 0)
    throw InputError("", key,
                     fmt::format("{} directions: must be a multiple of 8 in [8, 64] (8, 16, 24, 32, ... 64)", directions));
}

std::vector<LatticeMove> latticeMoves(int directions, double h, double field_step) {
  checkDirections(directions, "directions");
  // Primitive vectors in the first octant (0 <= j <= i), by length: each gives one orbit of 8
  // (4 for the axis and the diagonal, which pair up as (1,0) + (1,1)).
  struct Prim {
    int i, j;
  };
  std::vector<Prim> octant;
  for (int i = 1; i <= 12; ++i)
    for (int j = 0; j <= i; ++j)
      if (std::gcd(i, j) == 1) octant.push_back({i, j});
  std::stable_sort(octant.begin(), octant.end(), [](Prim a, Prim b) {
    const int la = a.i * a.i + a.j * a.j, lb = b.i * b.i + b.j * b.j;
    return la != lb ? la < lb : a.j < b.j;
  });
  std::vector<std::pair<int, int>> vecs;
  for (const Prim& p : octant) {
    if (static_cast<int>(vecs.size()) >= directions) break;
    // The 8 images of (i, j) under the square's symmetries; (1,0) and (1,1) have 4 each.
    const std::pair<int, int> images[8] = {{p.i, p.j}, {p.j, p.i}, {-p.j, p.i}, {-p.i, p.j},
                                           {-p.i, -p.j}, {-p.j, -p.i}, {p.j, -p.i}, {p.i, -p.j}};
    for (const auto& v : images)
      if (std::find(vecs.begin(), vecs.end(), v) == vecs.end()) vecs.push_back(v);
  }
  vecs.resize(static_cast<std::size_t>(directions));
  std::vector<LatticeMove> moves;
  for (const auto& [i, j] : vecs) {
    LatticeMove m;
    m.di = i;
    m.dj = j;
    m.length = h * std::hypot(i, j);
    m.dir = Vec2(i, j).normalized();
    m.sublegs = std::max(1, static_cast<int>(std::ceil(m.length / field_step)));
    m.sublen = m.length / m.sublegs;
    moves.push_back(m);
  }
  // Deterministic, angle order (counter-clockwise from east) within equal lengths.
  std::stable_sort(moves.begin(), moves.end(), [](const LatticeMove& a, const LatticeMove& b) {
    const long la = a.di * a.di + a.dj * a.dj, lb = b.di * b.di + b.dj * b.dj;
    if (la != lb) return la < lb;
    return std::atan2(a.dj, a.di) < std::atan2(b.dj, b.di);
  });
  return moves;
}

// ---------------------------------------------------------------------------------------------
// Lattice
// ---------------------------------------------------------------------------------------------

namespace {

constexpr double kMaxCells = 2.0e7;  // ~300 MB of search state: beyond that the resolution is a mistake

/// Index range of centres whose coordinate lies in [lo, hi].
std::pair<int, int> span(double lo, double hi, double x0, double h, int n) {
  const int a = std::max(0, static_cast<int>(std::ceil((lo - x0) / h)));
  const int b = std::min(n - 1, static_cast<int>(std::floor((hi - x0) / h)));
  return {a, b};
}

struct Box {
  Vec2 lo, hi;
};
Box boxOf(const Polygon& poly) {
  Box b{poly.front(), poly.front()};
  for (const Vec2& v : poly) {
    b.lo = {std::min(b.lo.x, v.x), std::min(b.lo.y, v.y)};
    b.hi = {std::max(b.hi.x, v.x), std::max(b.hi.y, v.y)};
  }
  return b;
}

}  // namespace

Lattice::Lattice(const Scenario& scenario, double h, double t0, const char* resolution_key)
    : scenario_(&scenario), h_(h) {
  const Bounds& b = scenario.bounds;
  if (!(h > 0.0) || !std::isfinite(h)) throw InputError("", resolution_key, fmt::format("{} m: must be positive", h));
  if (!(b.width() > 0.0) || !(b.height() > 0.0))
    throw InputError("", "bounds", "the map bounds are empty (max must exceed min)");
  const double fx = std::max(1.0, std::floor(b.width() / h + 1e-9));
  const double fy = std::max(1.0, std::floor(b.height() / h + 1e-9));
  if (fx * fy > kMaxCells)
    throw InputError("", resolution_key,
                     fmt::format("{} m gives {:.0f} x {:.0f} cells over the map; at most {:.0f} cells are allowed", h,
                                 fx, fy, kMaxCells));
  nx_ = static_cast<int>(fx);
  ny_ = static_cast<int>(fy);
  x0_ = b.min.x + 0.5 * (b.width() - (nx_ - 1) * h);
  y0_ = b.min.y + 0.5 * (b.height() - (ny_ - 1) * h);
  const auto n = static_cast<std::size_t>(cells());
  free_.assign(n, 1);
  const CurrentField& field = *scenario.current;
  for (int c = 0; c < cells(); ++c)
    if (!field.hasData(centre(c), t0)) free_[static_cast<std::size_t>(c)] = 0;
  // Only centres inside an island's bounding box can be inside it.
  const ObstacleMap& map = scenario.inflated_islands;
  for (const Polygon& poly : map.polygons()) {
    const Box bb = boxOf(poly);
    const auto [ix0, ix1] = span(bb.lo.x, bb.hi.x, x0_, h_, nx_);
    const auto [iy0, iy1] = span(bb.lo.y, bb.hi.y, y0_, h_, ny_);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix)
        if (map.inside(centre(ix, iy))) free_[static_cast<std::size_t>(iy * nx_ + ix)] = 0;
  }
}

void Lattice::prepareReach(double reach) {
  if (reach == reach_) return;
  reach_ = reach;
  open_.assign(static_cast<std::size_t>(cells()), 1);
  // A move of length <= reach stays in the L-infinity box of half-width reach around its
  // centre; if that box misses an island's bounding box the move cannot touch the island.
  const double pad = reach + 1e-6 * (1.0 + reach);
  for (const Polygon& poly : scenario_->inflated_islands.polygons()) {
    const Box bb = boxOf(poly);
    const auto [ix0, ix1] = span(bb.lo.x - pad, bb.hi.x + pad, x0_, h_, nx_);
    const auto [iy0, iy1] = span(bb.lo.y - pad, bb.hi.y + pad, y0_, h_, ny_);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) open_[static_cast<std::size_t>(iy * nx_ + ix)] = 0;
  }
}

int Lattice::cellOf(Vec2 p) const {
  const int ix = std::clamp(static_cast<int>(std::lround((p.x - x0_) / h_)), 0, nx_ - 1);
  const int iy = std::clamp(static_cast<int>(std::lround((p.y - y0_) / h_)), 0, ny_ - 1);
  return iy * nx_ + ix;
}

// ---------------------------------------------------------------------------------------------
// Requests
// ---------------------------------------------------------------------------------------------

SpeedBound speedBound(const Scenario& s, double t0, double horizon_limit) {
  const CurrentField& f = *s.current;
  const double extent = std::max(s.bounds.width(), s.bounds.height());
  double cmax = strongestCurrent(f, s.bounds, extent / 100.0, t0).speed;
  if (f.timeVarying()) {
    // Sampled over the voyage horizon: the bound is then as good as the sampling (documented).
    // A field linear in time between breakpoints (a gridded one) peaks at one of them or at an
    // end: the same bound from a few samples instead of one every 2.5 s (6000 over a 4 h
    // horizon, 0.7 s of every plan on the archipelago).
    const double horizon = std::max(60.0, horizon_limit);
    const double last = t0 + 2.5 * std::floor(horizon / 2.5);  // the 2.5 s sampling's last instant
    std::vector<double> times;
    if (const auto breaks = f.timeBreakpoints(t0, last)) {
      times = {t0};
      times.insert(times.end(), breaks->begin(), breaks->end());
      times.push_back(last);
    } else {
      for (double t = t0; t <= t0 + horizon; t += 2.5) times.push_back(t);
    }
    for (double t : times) cmax = std::max(cmax, strongestCurrent(f, s.bounds, extent / 40.0, t).speed);
  }
  return {cmax, s.vessel.speed + 1.1 * cmax};
}

// ---------------------------------------------------------------------------------------------
// Search
// ---------------------------------------------------------------------------------------------

namespace {

struct HeapEntry {
  double f, g;
  int node;
};
/// Lowest f first; among equal f the deeper node (larger g), then the lower index: deterministic.
struct HeapOrder {
  bool operator()(const HeapEntry& a, const HeapEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.node > b.node;
  }
};

/// Eq. 6 along a lattice move from `a`, exactly as legTime computes it (same sub-legs).
double moveTime(const CurrentField& field, Vec2 a, const LatticeMove& m, double speed, double t0) {
  double t = t0;
  for (int k = 0; k < m.sublegs; ++k) {
    const Vec2 mid = a + m.dir * (m.sublen * (k + 0.5));
    const double s = groundSpeedAlong(field.at(mid, t), m.dir, speed);
    if (s <= 0.0) return kInfinity;
    t += m.sublen / s;
  }
  return t - t0;
}

}  // namespace

SearchOutcome latticeSearch(const PlanRequest& req, Lattice& L, const SearchSpec& spec) {
  const Scenario& s = *req.scenario;
  const CurrentField& field = *s.current;
  const ObstacleMap& obstacles = s.inflated_islands;
  const double speed = s.vessel.speed;
  const bool timed = spec.cost == LegCost::Time;
  double reach = 0.0;
  for (const LatticeMove& m : spec.moves) reach = std::max(reach, m.length);
  L.prepareReach(reach);
  const double connect = std::max(reach, L.h());  // start / goal join every centre this close

  const int n = L.cells();
  const int kStart = n, kGoal = n + 1;
  const Vec2 start = req.start, goal = req.goal;
  const double tol = req.goal_tolerance;
  // A goal inside an inflated outline cannot be reached exactly: any centre within the
  // tolerance then ends the search.
  const bool goal_free = !obstacles.inside(goal);
  const double hs = spec.heuristic_speed;
  auto heuristic = [&](Vec2 p) {
    const double d = distance(p, goal);
    return (goal_free ? d : std::max(0.0, d - tol)) / hs;
  };
  auto position = [&](int u) { return u < n ? L.centre(u) : (u == kStart ? start : goal); };

  SearchOutcome out;
  std::vector<double> g(static_cast<std::size_t>(n + 2), kInfinity);
  std::vector<int> parent(static_cast<std::size_t>(n + 2), -1);
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, HeapOrder> open;

  auto reconstruct = [&](int target) {
    std::vector<Vec2> path;
    for (int u = target; u >= 0; u = parent[static_cast<std::size_t>(u)]) path.push_back(position(u));
    std::reverse(path.begin(), path.end());
    out.path = std::move(path);
    out.cost = g[static_cast<std::size_t>(target)];
    out.stop = SearchStop::Found;
  };
  auto recordTree = [&] {
    if (!req.record_tree) return;
    for (int v = 0; v < n + 2; ++v)
      if (const int p = parent[static_cast<std::size_t>(v)]; p >= 0) out.tree.emplace_back(position(p), position(v));
  };

  // Relaxes u -> v: cheap lower bound first, then the exact cost, then (lazily) the collision
  // check, which is the expensive part near islands.
  auto relax = [&](int u, Vec2 pu, int v, Vec2 pv, double lower, auto&& exact_cost, bool surely_free) {
    const double gu = g[static_cast<std::size_t>(u)];
    double& gv = g[static_cast<std::size_t>(v)];
    if (gu + lower >= gv) return;
    const double c = exact_cost();
    if (!std::isfinite(c)) {
      ++out.infeasible_legs;
      return;
    }
    const double ng = gu + c;
    if (ng >= gv) return;
    if (!surely_free && !obstacles.segmentFree(pu, pv)) {
      ++out.blocked_legs;
      return;
    }
    if (!std::isfinite(gv)) ++out.generated;
    gv = ng;
    parent[static_cast<std::size_t>(v)] = u;
    open.push({ng + heuristic(pv), ng, v});
  };
  auto legCost = [&](Vec2 a, Vec2 b, double ga) {
    return timed ? legTime(field, a, b, speed, req.t0 + ga) : distance(a, b);
  };
  auto connectGoal = [&](int u, Vec2 pu) {
    if (!goal_free) return;
    const double d = distance(pu, goal);
    if (d > connect) return;
    const double gu = g[static_cast<std::size_t>(u)];
    relax(u, pu, kGoal, goal, timed ? d / hs : d, [&] { return legCost(pu, goal, gu); }, false);
  };

  // A free goal that no leg reaches (it hugs an outline) still counts as reached at the first
  // centre popped within the tolerance, once the search has run out of everything else.
  int fallback = -1;
  g[static_cast<std::size_t>(kStart)] = 0.0;
  out.generated = 1;
  open.push({heuristic(start), 0.0, kStart});
  const auto& budget = req.budget;

  while (!open.empty()) {
    const HeapEntry e = open.top();
    open.pop();
    const int u = e.node;
    if (e.g > g[static_cast<std::size_t>(u)]) continue;  // stale duplicate (decrease-key by duplicates)
    const Vec2 pu = position(u);
    const bool in_tolerance = u < n && distance(pu, goal) <= tol;
    if (u == kGoal || (!goal_free && in_tolerance)) {
      reconstruct(u);
      recordTree();
      return out;
    }
    if (in_tolerance && fallback < 0) fallback = u;
    if (budget.iterations && out.expansions >= *budget.iterations) {
      out.stop = SearchStop::IterationBudget;
      break;
    }
    if (budget.time_limit && spec.clock && (out.expansions & 63u) == 0 && spec.clock->cpu() > *budget.time_limit) {
      out.stop = SearchStop::TimeBudget;
      break;
    }
    if (budget.max_nodes && out.generated > *budget.max_nodes) {
      out.stop = SearchStop::NodeBudget;
      break;
    }
    ++out.expansions;
    const double gu = g[static_cast<std::size_t>(u)];

    if (u == kStart) {
      const int c0 = L.cellOf(start);
      const int r = static_cast<int>(std::ceil(connect / L.h())) + 1;
      const int cx = c0 % L.nx(), cy = c0 / L.nx();
      for (int iy = std::max(0, cy - r); iy <= std::min(L.ny() - 1, cy + r); ++iy)
        for (int ix = std::max(0, cx - r); ix <= std::min(L.nx() - 1, cx + r); ++ix) {
          const int v = iy * L.nx() + ix;
          const Vec2 pv = L.centre(ix, iy);
          const double d = distance(start, pv);
          if (!L.free(v) || d > connect) continue;
          relax(u, pu, v, pv, timed ? d / hs : d, [&] { return legCost(pu, pv, gu); }, false);
        }
      connectGoal(u, pu);
      continue;
    }

    const int ix = u % L.nx(), iy = u / L.nx();
    const bool open_cell = L.open(u);
    const double t_here = req.t0 + gu;
    for (const LatticeMove& m : spec.moves) {
      const int jx = ix + m.di, jy = iy + m.dj;
      if (jx < 0 || jy < 0 || jx >= L.nx() || jy >= L.ny()) continue;
      const int v = jy * L.nx() + jx;
      if (!L.free(v)) continue;
      const Vec2 pv = L.centre(jx, jy);
      if (timed)
        relax(u, pu, v, pv, m.length / hs, [&] { return moveTime(field, pu, m, speed, t_here); }, open_cell);
      else
        relax(u, pu, v, pv, m.length, [&] { return m.length; }, open_cell);
    }
    connectGoal(u, pu);
  }
  if (open.empty()) {
    out.stop = SearchStop::Exhausted;
    if (fallback >= 0) reconstruct(fallback);
  }
  recordTree();
  return out;
}

std::vector<double> latticeTimesFrom(const Scenario& s, Lattice& L, const std::vector<LatticeMove>& moves, Vec2 from,
                                     double t0, const std::vector<Vec2>& targets) {
  const CurrentField& field = *s.current;
  const ObstacleMap& obstacles = s.inflated_islands;
  const double speed = s.vessel.speed;
  double reach = 0.0;
  for (const LatticeMove& m : moves) reach = std::max(reach, m.length);
  L.prepareReach(reach);
  const double connect = std::max(reach, L.h());
  const int n = L.cells();
  const int r = static_cast<int>(std::ceil(connect / L.h())) + 1;
  // The free centres that join a point, with the leg's length (start side and target side alike).
  auto joining = [&](Vec2 p, auto&& visit) {
    const int c0 = L.cellOf(p), cx = c0 % L.nx(), cy = c0 / L.nx();
    for (int iy = std::max(0, cy - r); iy <= std::min(L.ny() - 1, cy + r); ++iy)
      for (int ix = std::max(0, cx - r); ix <= std::min(L.nx() - 1, cx + r); ++ix) {
        const int v = iy * L.nx() + ix;
        if (L.free(v) && distance(p, L.centre(ix, iy)) <= connect) visit(v, L.centre(ix, iy));
      }
  };

  std::vector<double> out(targets.size(), kInfinity);
  std::vector<double> g(static_cast<std::size_t>(n), kInfinity);
  std::vector<char> settled(static_cast<std::size_t>(n), 0);
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, HeapOrder> open;
  joining(from, [&](int v, Vec2 pv) {
    const double c = legTime(field, from, pv, speed, t0);
    if (std::isfinite(c) && c < g[static_cast<std::size_t>(v)] && obstacles.segmentFree(from, pv)) {
      g[static_cast<std::size_t>(v)] = c;
      open.push({c, c, v});
    }
  });
  // Each target waits for the centres that join it; the search ends when all are settled.
  std::vector<std::vector<int>> waiting(static_cast<std::size_t>(n));
  std::size_t pending = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Vec2 q = targets[k];
    if (distance(from, q) <= 1e-9) {
      out[k] = 0.0;
      continue;
    }
    if (distance(from, q) <= connect && obstacles.segmentFree(from, q)) out[k] = legTime(field, from, q, speed, t0);
    joining(q, [&](int v, Vec2) {
      waiting[static_cast<std::size_t>(v)].push_back(static_cast<int>(k));
      ++pending;
    });
  }
  while (!open.empty() && pending > 0) {
    const HeapEntry e = open.top();
    open.pop();
    const int u = e.node;
    if (settled[static_cast<std::size_t>(u)] || e.g > g[static_cast<std::size_t>(u)]) continue;
    settled[static_cast<std::size_t>(u)] = 1;
    const double gu = g[static_cast<std::size_t>(u)];
    const Vec2 pu = L.centre(u);
    for (int k : waiting[static_cast<std::size_t>(u)]) {
      --pending;
      const Vec2 q = targets[static_cast<std::size_t>(k)];
      const double c = legTime(field, pu, q, speed, t0 + gu);
      if (std::isfinite(c) && gu + c < out[static_cast<std::size_t>(k)] && obstacles.segmentFree(pu, q))
        out[static_cast<std::size_t>(k)] = gu + c;
    }
    const int ix = u % L.nx(), iy = u / L.nx();
    const bool open_cell = L.open(u);
    for (const LatticeMove& m : moves) {
      const int jx = ix + m.di, jy = iy + m.dj;
      if (jx < 0 || jy < 0 || jx >= L.nx() || jy >= L.ny()) continue;
      const int v = jy * L.nx() + jx;
      if (!L.free(v) || settled[static_cast<std::size_t>(v)]) continue;
      const double c = moveTime(field, pu, m, speed, t0 + gu);
      if (!std::isfinite(c) || gu + c >= g[static_cast<std::size_t>(v)]) continue;
      if (!open_cell && !obstacles.segmentFree(pu, L.centre(jx, jy))) continue;
      g[static_cast<std::size_t>(v)] = gu + c;
      open.push({gu + c, gu + c, v});
    }
  }
  return out;
}

std::string stopMessage(const SearchOutcome& o, const PlanRequest& req, const Lattice& L) {
  switch (o.stop) {
    case SearchStop::Found:
      return {};
    case SearchStop::IterationBudget:
      return fmt::format("expansion budget of {} reached before the goal", *req.budget.iterations);
    case SearchStop::TimeBudget:
      return fmt::format("time limit of {} s CPU reached before the goal", *req.budget.time_limit);
    case SearchStop::NodeBudget:
      return fmt::format("node budget of {} reached before the goal", *req.budget.max_nodes);
    case SearchStop::Exhausted:
      break;
  }
  const Scenario& s = *req.scenario;
  std::string why = fmt::format("no route to the goal on the {} m lattice: searched {} reachable cells", L.h(),
                                o.expansions);
  if (o.infeasible_legs > 0)
    why += fmt::format("; {} legs were infeasible because the current defeats the vessel's {} m/s there",
                       o.infeasible_legs, s.vessel.speed);
  if (o.blocked_legs > 0) why += fmt::format("; {} legs were blocked by inflated islands", o.blocked_legs);
  if (s.inflated_islands.inside(req.goal))
    why += "; the goal lies inside an inflated island and no free water within its tolerance was reached";
  else
    why += " (the goal is walled in, or the current is too strong on every way to it)";
  return why;
}

// ---------------------------------------------------------------------------------------------
// Path utilities
// ---------------------------------------------------------------------------------------------

int firstBlockedLeg(const ObstacleMap& map, const std::vector<Vec2>& path) {
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!map.segmentFree(path[i - 1], path[i])) return static_cast<int>(i - 1);
  return -1;
}

bool settledWithoutSearch(PlanResult& r, const PlanRequest& req) {
  if (distance(req.start, req.goal) > req.goal_tolerance) return false;
  const bool direct = req.scenario->inflated_islands.segmentFree(req.start, req.goal);
  finishGridResult(r, req, {req.start, direct ? req.goal : req.start});
  r.message = "the start is already within the goal tolerance";
  return true;
}

void failGridResult(PlanResult& r, std::string message) {
  r.feasible = false;
  r.path.clear();
  r.message = std::move(message);
}

void finishGridResult(PlanResult& r, const PlanRequest& req, std::vector<Vec2> path) {
  r.path = std::move(path);
  r.feasible = r.path.size() >= 2;
  finalizePlanResult(r, req);
  if (r.feasible) {
    // Safety net: the contract is that every returned leg is free of the inflated outlines.
    if (const int leg = firstBlockedLeg(req.scenario->inflated_islands, r.path); leg >= 0) {
      r.feasible = false;
      r.message = fmt::format("internal error: leg {} of the {} path touches an inflated island", leg, r.planner);
    } else if (r.path.front() != req.start || distance(r.path.back(), req.goal) > req.goal_tolerance) {
      r.feasible = false;
      r.message = fmt::format("internal error: the {} path does not join start and goal", r.planner);
    }
  } else if (r.message.empty()) {
    r.message = "the path has an infinite sailing time (the current defeats the vessel on a leg)";
  }
}

double timeToTolerance(const PlanRequest& req, const std::vector<Vec2>& path) {
  const Scenario& s = *req.scenario;
  std::vector<Vec2> cut{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    if (distance(a, req.goal) <= req.goal_tolerance) break;
    if (distance(b, req.goal) > req.goal_tolerance && pointSegmentDistance(req.goal, a, b) > req.goal_tolerance) {
      cut.push_back(b);
      continue;
    }
    // First point of [a, b] on the tolerance circle: |a + u (b - a) - goal| = tol, smallest u.
    const Vec2 d = b - a, f = a - req.goal;
    const double A = d.squaredNorm(), B = 2.0 * f.dot(d), C = f.squaredNorm() - req.goal_tolerance * req.goal_tolerance;
    const double u = (-B - std::sqrt(std::max(0.0, B * B - 4.0 * A * C))) / (2.0 * A);
    cut.push_back(a + d * std::clamp(u, 0.0, 1.0));
    break;
  }
  return cut.size() < 2 ? 0.0 : pathTime(*s.current, cut, s.vessel.speed, req.t0);
}

}  // namespace usvplan::detail
