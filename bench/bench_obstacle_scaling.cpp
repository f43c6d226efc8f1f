// How the obstacle queries scale with the coastline (issue 21): an island of N vertices (a
// jagged star-shaped outline, like a full-resolution shore) and 20 islets, N from 1e2 to 1e5.
// Per query: segmentClearance, segmentFree (200 m legs), nearest and containing (points), for
// ObstacleMap (an R-tree of the polygons' boxes, and of the edges of every polygon with >= 256
// vertices) against the peer, Boost.Geometry's own distance / intersects / covered_by over the
// same polygons (linear in their vertices), run in the same process on the same queries. Prints
// a table, the fitted exponent of each (time ~ N^k, least squares on log-log) and checks that
// both give the same answers.
//   build/bench/bench_obstacle_scaling [--queries Q] [--csv FILE]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

#include "bench_main.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/env/boost_polygon.hpp"
#include "usvplan/env/obstacles.hpp"

namespace usvplan {
namespace {

namespace bg = boost::geometry;

constexpr double kRadius = 10000.0;  // m, the island's mean radius

/// A star-shaped island of n vertices whose radius wanders by a few octaves of random bumps:
/// simple by construction, jagged at every scale like a digitised shore.
Polygon jaggedIsland(int n, Rng& rng) {
  std::vector<double> phase(6), amp(6);
  for (int o = 0; o < 6; ++o) {
    phase[static_cast<std::size_t>(o)] = rng.uniform(0.0, kTwoPi);
    amp[static_cast<std::size_t>(o)] = 0.25 / (1 << o);
  }
  Polygon p;
  p.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = kTwoPi * i / n;
    double r = 1.0;
    for (int o = 0; o < 6; ++o) r += amp[static_cast<std::size_t>(o)] * std::sin((3 << o) * t + phase[static_cast<std::size_t>(o)]);
    r *= 1.0 + 0.01 * rng.uniform(-1.0, 1.0);  // the fine-scale jitter of a full-resolution coast
    p.push_back(Vec2::polar(kRadius * r, t));
  }
  return p;
}

std::vector<Polygon> archipelago(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Polygon> islands{jaggedIsland(n, rng)};
  for (int k = 0; k < 20; ++k)
    islands.push_back(circlePolygon(Vec2::polar(kRadius * 1.9, kTwoPi * k / 20), 300.0, 16));
  return islands;
}


struct Queries {
  std::vector<std::pair<Vec2, Vec2>> legs;
  std::vector<Vec2> points;
};

Queries drawQueries(int count, std::uint64_t seed) {
  Rng rng(seed);
  Queries q;
  for (int i = 0; i < count; ++i) {
    const Vec2 a{rng.uniform(-2.2 * kRadius, 2.2 * kRadius), rng.uniform(-2.2 * kRadius, 2.2 * kRadius)};
    q.legs.emplace_back(a, a + Vec2::polar(200.0, rng.uniform(0.0, kTwoPi)));
    q.points.push_back({rng.uniform(-2.2 * kRadius, 2.2 * kRadius), rng.uniform(-2.2 * kRadius, 2.2 * kRadius)});
  }
  return q;
}

template <class F>
double microsPerCall(int calls, F f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / calls;
}

struct Row {
  int vertices;
  double ours[4], peer[4];  // us per query: clearance, free, nearest, containing
  int mismatches;
};

double slope(const std::vector<Row>& rows, bool ours, int k) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(rows.size());
  for (const Row& r : rows) {
    const double x = std::log(r.vertices), y = std::log(ours ? r.ours[k] : r.peer[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

int run(int argc, char** argv) {
  int count = 2000;
  std::string csv;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--queries") == 0 && i + 1 < argc) count = std::max(1, std::atoi(argv[++i]));
    else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) csv = argv[++i];
    else throw InputError("", argv[i], "unknown option (bench_obstacle_scaling [--queries Q] [--csv FILE])");
  }
  const Queries q = drawQueries(count, 7);
  std::vector<Row> rows;
  for (int n : {100, 316, 1000, 3162, 10000, 31623, 100000}) {
    const std::vector<Polygon> islands = archipelago(n, 1);
    const ObstacleMap map(islands);
    std::vector<BoostPolygon> peer;
    for (const Polygon& p : islands) peer.push_back(toBoost(p));
    Row row{n, {}, {}, 0};
    std::vector<double> clear_ours(q.legs.size()), clear_peer(q.legs.size());
    std::vector<char> free_ours(q.legs.size()), free_peer(q.legs.size());
    std::vector<double> near_ours(q.points.size()), near_peer(q.points.size());
    std::vector<char> in_ours(q.points.size()), in_peer(q.points.size());
    const int m = count;
    row.ours[0] = microsPerCall(m, [&] {
      for (std::size_t i = 0; i < q.legs.size(); ++i) clear_ours[i] = map.segmentClearance(q.legs[i].first, q.legs[i].second);
    });
    row.peer[0] = microsPerCall(m, [&] {
      for (std::size_t i = 0; i < q.legs.size(); ++i) {
        const BoostSegment s({q.legs[i].first.x, q.legs[i].first.y}, {q.legs[i].second.x, q.legs[i].second.y});
        double best = 1e300;
        for (const BoostPolygon& p : peer) best = std::min(best, bg::distance(s, p));
        clear_peer[i] = best;
      }
    });
    row.ours[1] = microsPerCall(m, [&] {
      for (std::size_t i = 0; i < q.legs.size(); ++i) free_ours[i] = map.segmentFree(q.legs[i].first, q.legs[i].second);
    });
    row.peer[1] = microsPerCall(m, [&] {
      for (std::size_t i = 0; i < q.legs.size(); ++i) {
        const BoostSegment s({q.legs[i].first.x, q.legs[i].first.y}, {q.legs[i].second.x, q.legs[i].second.y});
        free_peer[i] = std::none_of(peer.begin(), peer.end(), [&](const BoostPolygon& p) { return bg::intersects(s, p); });
      }
    });
    row.ours[2] = microsPerCall(m, [&] {
      for (std::size_t i = 0; i < q.points.size(); ++i) near_ours[i] = map.nearest(q.points[i]).distance;
    });
    row.peer[2] = microsPerCall(m, [&] {
      for (std::size_t i = 0; i < q.points.size(); ++i) {
        const BoostPoint p(q.points[i].x, q.points[i].y);
        double best = 1e300;
        for (const BoostPolygon& poly : peer) best = std::min(best, bg::distance(p, poly));
        near_peer[i] = best;
      }
    });
    row.ours[3] = microsPerCall(m, [&] {
      for (std::size_t i = 0; i < q.points.size(); ++i) in_ours[i] = map.containing(q.points[i]) >= 0;
    });
    row.peer[3] = microsPerCall(m, [&] {
      for (std::size_t i = 0; i < q.points.size(); ++i) {
        const BoostPoint p(q.points[i].x, q.points[i].y);
        in_peer[i] = std::any_of(peer.begin(), peer.end(), [&](const BoostPolygon& poly) { return bg::covered_by(p, poly); });
      }
    });
    for (std::size_t i = 0; i < q.legs.size(); ++i) {
      if (std::abs(clear_ours[i] - clear_peer[i]) > 1e-6 * (1.0 + clear_peer[i])) ++row.mismatches;
      if (free_ours[i] != free_peer[i]) ++row.mismatches;
      if (std::abs(near_ours[i] - near_peer[i]) > 1e-6 * (1.0 + near_peer[i])) ++row.mismatches;
      if (in_ours[i] != in_peer[i]) ++row.mismatches;
    }
    rows.push_back(row);
    std::fprintf(stderr, "bench_obstacle_scaling: %d vertices done\n", n);
  }
  const char* names[4] = {"segmentClearance", "segmentFree", "nearest", "containing"};
  std::printf("us per query, %d queries each; island of N vertices + 20 islets of 16; peer: Boost.Geometry distance / "
              "intersects / covered_by over every polygon\n",
              count);
  std::printf("%8s", "N");
  for (const char* n : names) std::printf(" | %16s ours   peer  ratio", n);
  std::printf(" | mismatches\n");
  for (const Row& r : rows) {
    std::printf("%8d", r.vertices);
    for (int k = 0; k < 4; ++k) std::printf(" | %16.2f %7.1f %6.0fx", r.ours[k], r.peer[k], r.peer[k] / r.ours[k]);
    std::printf(" | %d\n", r.mismatches);
  }
  std::printf("%8s", "exponent");
  for (int k = 0; k < 4; ++k) std::printf(" | %16.2f %7.2f %7s", slope(rows, true, k), slope(rows, false, k), "");
  std::printf(" |\n");
  if (!csv.empty()) {
    std::ofstream out(csv);
    out << "vertices,query,ours_us,peer_us\n";
    for (const Row& r : rows)
      for (int k = 0; k < 4; ++k) out << r.vertices << ',' << names[k] << ',' << r.ours[k] << ',' << r.peer[k] << '\n';
  }
  int bad = 0;
  for (const Row& r : rows) bad += r.mismatches;
  if (bad > 0) {
    std::fprintf(stderr, "bench_obstacle_scaling: %d answers differ from Boost.Geometry's\n", bad);
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace usvplan

int main(int argc, char** argv) {
  return usvplan::bench_main::guarded("bench_obstacle_scaling", [&] { return usvplan::run(argc, argv); });
}
