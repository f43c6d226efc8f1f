// How the cost grows with the map and with the chart (issue 21's scaling study, its second part;
// the obstacle queries alone are bench_obstacle_scaling). On a real chart, the archipelago of
// scenarios/archipelago/turku-uto.yaml (GSHHG full, 50 m margin):
//
//   A. the map grows: square windows from 1 km to 200 km across, centred on the voyage's middle,
//      each planning the part of the voyage's own route (astar on the whole map) inside it;
//   B. the chart grows: the whole 52 x 84 km map with Douglas-Peucker tolerances from 1000 m down
//      to 0, so the coastline holds from a few thousand to ~37 000 vertices.
//
// Per point: loading the scenario (what `check` costs), astar, astar-time and coc-rrtstar
// (20 000 iterations) plans, and in A `simulate` (astar-time + proposed) while the window is
// at most 84 km. CPU seconds; the fitted exponent of each against the map's side (A) and the
// coastline's vertices (A and B), least squares on the log-log points. Writes a CSV and an SVG
// log-log chart when asked.
// `simulate` is reported as CPU seconds per simulated second (the inverse of the speed-up over
// real time) with whether the goal was reached. --dump DIR writes each point's scenario there.
//   build/bench/bench_map_scaling [--scenario FILE] [--csv FILE] [--svg FILE] [--dump DIR] [--no-simulate]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench_main.hpp"
#include "usvplan/bench/tables.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/rng.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan {
namespace {

namespace fs = std::filesystem;

struct Point {
  std::string study;  // "map" or "chart"
  double side_km{0};
  double tolerance{0};
  std::size_t vertices{0}, islands{0};
  double route_km{0};
  std::map<std::string, double> seconds;  // per measurement; NaN when it failed
  std::string sim_outcome;                // "goal at 812 s", "time limit", ...
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The scenario's text with the line that starts with `key:` replaced by `line`.
std::string withLine(const std::string& yaml, const std::string& key, const std::string& line) {
  std::istringstream in(yaml);
  std::string out, l;
  bool done = false;
  while (std::getline(in, l)) {
    const auto first = l.find_first_not_of(' ');
    if (!done && first != std::string::npos && l.compare(first, key.size() + 1, key + ":") == 0) {
      out += std::string(first, ' ') + line + "\n";
      done = true;
    } else {
      out += l + "\n";
    }
  }
  if (!done) throw InputError("", key, "the scenario has no such line to vary");
  return out;
}

double cpuOf(const std::function<void()>& f) {
  const Stopwatch clock;
  f();
  return clock.cpu();
}

/// The part of `route` inside the square [c - h, c + h]^2: its longest run of vertices there.
std::vector<Vec2> insideRun(const std::vector<Vec2>& route, Vec2 c, double h) {
  std::vector<Vec2> best, cur;
  for (const Vec2& p : route) {
    if (std::abs(p.x - c.x) <= 0.95 * h && std::abs(p.y - c.y) <= 0.95 * h) {
      cur.push_back(p);
      if (cur.size() > best.size()) best = cur;
    } else {
      cur.clear();
    }
  }
  return best;
}

double slope(const std::vector<Point>& pts, const std::string& study, const std::string& what, bool by_vertices) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const Point& p : pts) {
    if (p.study != study || !p.seconds.count(what)) continue;
    const double y = p.seconds.at(what), x = by_vertices ? static_cast<double>(p.vertices) : p.side_km;
    if (!(y > 0.0) || !(x > 0.0)) continue;
    const double lx = std::log(x), ly = std::log(y);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    ++n;
  }
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

const std::vector<std::string> kMeasures{"load", "astar", "astar-time", "coc-rrtstar", "simulate"};

/// A log-log chart of every measure against one axis (SVG, by hand: no plotting library in Debian's C++).
void writeSvg(const fs::path& file, const std::vector<Point>& pts) {
  const int W = 980, H = 420, panel = 440, L = 60, T = 40;
  const char* colours[] = {"#444444", "#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  std::ofstream out(file);
  out << fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
                     "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
                     W, H);
  for (int s = 0; s < 2; ++s) {
    const std::string study = s == 0 ? "map" : "chart";
    const bool by_vertices = s == 1;
    double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
    for (const Point& p : pts) {
      if (p.study != study && !(by_vertices && p.study == "map")) continue;
      const double x = by_vertices ? static_cast<double>(p.vertices) : p.side_km;
      if (!(x > 0.0)) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x);
      for (const auto& [k, v] : p.seconds)
        if (v > 0.0) y0 = std::min(y0, v), y1 = std::max(y1, v);
    }
    if (!(x1 > 0.0) || !(y1 > 0.0)) continue;
    const double lx0 = std::floor(std::log10(x0)), lx1 = std::ceil(std::log10(x1));
    const double ly0 = std::floor(std::log10(y0)), ly1 = std::ceil(std::log10(y1));
    const int ox = L + s * (panel + 60), ow = panel - 40, oh = H - T - 60;
    const auto px = [&](double x) { return ox + (std::log10(x) - lx0) / std::max(1.0, lx1 - lx0) * ow; };
    const auto py = [&](double y) { return T + oh - (std::log10(y) - ly0) / std::max(1.0, ly1 - ly0) * oh; };
    out << fmt::format("<text x=\"{}\" y=\"{}\" font-weight=\"bold\">{}</text>\n", ox, T - 15,
                       by_vertices ? "CPU s against coastline vertices (A: o, B: +)" : "A. CPU s against the map's side (km)");
    out << fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n", ox, T, ow, oh);
    for (double d = lx0; d <= lx1; ++d)
      out << fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">1e{:.0f}</text>\n", px(std::pow(10.0, d)), T + oh + 16, d);
    for (double d = ly0; d <= ly1; ++d)
      out << fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">1e{:.0f}</text>\n", ox - 4, py(std::pow(10.0, d)) + 4, d);
    for (std::size_t m = 0; m < kMeasures.size(); ++m) {
      for (const char* st : {"map", "chart"}) {
        if (!by_vertices && std::string(st) == "chart") continue;
        std::string d;
        for (const Point& p : pts) {
          if (p.study != st || !p.seconds.count(kMeasures[m]) || !(p.seconds.at(kMeasures[m]) > 0.0)) continue;
          const double x = by_vertices ? static_cast<double>(p.vertices) : p.side_km;
          d += fmt::format("{}{:.1f},{:.1f}", d.empty() ? "M" : " L", px(x), py(p.seconds.at(kMeasures[m])));
        }
        if (d.empty()) continue;
 out << fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{}/>\n", d, colours[m],
                           std::string(st) == "chart" ? " stroke-dasharray=\"5,3\"" : "");
      }
      const double k = slope(pts, by_vertices ? "chart" : "map", kMeasures[m], by_vertices);
      const std::string label = kMeasures[m] == "simulate" ? "simulate, per simulated s" : kMeasures[m];
      out << fmt::format("<text x=\"{}\" y=\"{}\" fill=\"{}\">{} (k = {})</text>\n", ox + 8, T + 16 + 15 * static_cast<int>(m),
                         colours[m], label, std::isfinite(k) ? fmt::format("{:.2f}", k) : "-");
    }
  }
  out << fmt::format("<text x=\"{}\" y=\"{}\">exponent k of CPU ~ x^k; right panel: solid = study A (the map grows), dashed = "
                     "study B (the tolerance shrinks on the whole map), k from B</text>\n</svg>\n",
                     L, H - 10);
}

int run(int argc, char** argv) {
  std::error_code ec;
  fs::path scenario_file =
      bench::findScenesDir(std::nullopt, fs::read_symlink("/proc/self/exe", ec)) / "archipelago" / "turku-uto.yaml";
  std::string csv, svg, dump;
  bool simulate_too = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError("", a, "needs a value");
      return argv[++i];
    };
    if (a == "--scenario") scenario_file = value();
    else if (a == "--csv") csv = value();
    else if (a == "--svg") svg = value();
    else if (a == "--dump") dump = value();
    else if (a == "--no-simulate") simulate_too = false;
    else throw InputError("", a, "unknown option (see the comment at the top of bench_map_scaling.cpp)");
  }
  const std::string yaml = slurp(scenario_file);
  const fs::path dir = scenario_file.parent_path();
  const Scenario whole = loadScenario(scenario_file);
  Rng rng0(1);
  const PlanResult route = makeGlobalPlanner("astar", whole.params)->plan(voyagePlanRequest(whole), rng0);
  if (!route.feasible) throw InfeasibleError("astar found no route on the whole map: " + route.message);
  // The voyage's middle: half way along the route.
  double half = 0.5 * route.path_length, walked = 0.0;
  Vec2 centre = route.path.front();
  for (std::size_t k = 1; k < route.path.size(); ++k) {
    const double leg = distance(route.path[k - 1], route.path[k]);
    if (walked + leg >= half) {
      centre = route.path[k - 1] + (route.path[k] - route.path[k - 1]) * ((half - walked) / leg);
      break;
    }
    walked += leg;
  }

  std::vector<Point> pts;
  const auto measure = [&](Point p, const std::string& text, bool sim) {
    Scenario s;
    p.seconds["load"] = cpuOf([&] { s = loadScenarioFromString(text, dir, scenario_file.string()); });
    p.islands = s.islands.size();
    for (const Polygon& poly : s.islands.polygons()) p.vertices += poly.size();
    const PlanRequest request = voyagePlanRequest(s);
    p.route_km = distance(request.start, request.goal) / 1000.0;
    for (const char* name_c : {"astar", "astar-time", "coc-rrtstar"}) {
      const std::string name = name_c;
      PlanRequest r = request;
      if (name == "coc-rrtstar") r.budget.iterations = 20000;
      Rng rng(1);
      const PlanResult res = makeGlobalPlanner(name, s.params)->plan(r, rng);
      p.seconds[name] = res.compute_time;
      if (!res.feasible) std::fprintf(stderr, "bench_map_scaling: %s: %s\n", name.c_str(), res.message.c_str());
    }
    if (sim) {
      SimResult r;
      const double cpu = cpuOf([&] { r = simulate(s, "astar-time", "proposed"); });
      p.seconds["simulate"] = r.sailing_time > 0.0 ? cpu / r.sailing_time : cpu;  // CPU s per simulated s
      p.sim_outcome = r.reached_goal ? fmt::format("goal at {:.0f} s, {} collisions", r.sailing_time, r.collisions)
                                     : fmt::format("NOT reached ({:.0f} s): {}", r.sailing_time, r.message);
    }
    if (!dump.empty()) {
      fs::create_directories(dump);
      std::ofstream(fs::path(dump) / (p.study == "map" ? fmt::format("map-{:g}km.yaml", p.side_km)
                                                       : fmt::format("chart-tolerance-{:g}m.yaml", p.tolerance)))
          << text;
    }
    std::fprintf(stderr, "bench_map_scaling: %s %.0f km, tolerance %.0f m: %zu vertices\n", p.study.c_str(), p.side_km,
                 p.tolerance, p.vertices);
    pts.push_back(p);
  };

  // A. The map grows about the voyage's middle; the voyage is the route's part inside.
  for (const double side : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 84.0, 200.0}) {
    const double h = 500.0 * side;
    std::vector<Vec2> run = insideRun(route.path, centre, h);
    if (run.size() < 2) run = {route.path.front(), route.path.back()};
    std::string text = withLine(yaml, "bounds",
                                fmt::format("bounds: [[{:.0f}, {:.0f}], [{:.0f}, {:.0f}]]", centre.x - h, centre.y - h,
                                            centre.x + h, centre.y + h));
    text = withLine(text, "start", fmt::format("start: {{position: [{:.1f}, {:.1f}]}}", run.front().x, run.front().y));
    text = withLine(text, "goal", fmt::format("goal: {{position: [{:.1f}, {:.1f}], tolerance: {:.0f}}}", run.back().x,
                                              run.back().y, std::min(200.0, 0.05 * h)));
    Point p;
    p.study = "map", p.side_km = side, p.tolerance = 10;
    measure(p, text, simulate_too && side <= 84.0);
  }
  // B. The chart grows on the whole map.
  for (const double tolerance : {1000.0, 300.0, 100.0, 30.0, 10.0, 0.0}) {
    Point p;
    p.study = "chart", p.side_km = 0, p.tolerance = tolerance;
    measure(p, withLine(yaml, "tolerance", fmt::format("tolerance: {:g}", tolerance)), false);
  }

  std::printf("CPU seconds; A: the map grows (square windows about the voyage's middle), B: the chart grows (the whole map, "
              "Douglas-Peucker tolerance)\n");
  std::printf("%-6s %8s %9s %8s %9s %9s", "study", "side_km", "tol_m", "islands", "vertices", "start-goal_km");
  for (const std::string& m : kMeasures) std::printf(" %11s", m.c_str());
  std::printf("\n");
  for (const Point& p : pts) {
    std::printf("%-6s %8.0f %9.0f %8zu %9zu %13.1f", p.study.c_str(), p.side_km, p.tolerance, p.islands, p.vertices, p.route_km);
    for (const std::string& m : kMeasures)
      if (p.seconds.count(m)) std::printf(" %11.4f", p.seconds.at(m));
      else std::printf(" %11s", "-");
    std::printf("  %s\n", p.sim_outcome.c_str());
  }
  std::printf("(simulate: CPU s per simulated s; 0.01 is 100x faster than real time)\n");
  std::printf("exponent k (CPU ~ x^k):\n");
  for (const std::string& m : kMeasures)
    std::printf("  %-12s A vs side %6.2f   A vs vertices %6.2f   B vs vertices %6.2f\n", m.c_str(), slope(pts, "map", m, false),
                slope(pts, "map", m, true), slope(pts, "chart", m, true));
  if (!csv.empty()) {
    std::ofstream out(csv);
    out << "study,side_km,tolerance_m,islands,vertices,start_goal_km,measure,cpu_s\n";
    for (const Point& p : pts)
      for (const auto& [m, v] : p.seconds)
        out << p.study << ',' << p.side_km << ',' << p.tolerance << ',' << p.islands << ',' << p.vertices << ',' << p.route_km
            << ',' << m << ',' << v << '\n';
  }
  if (!svg.empty()) writeSvg(svg, pts);
  return 0;
}

}  // namespace
}  // namespace usvplan

int main(int argc, char** argv) {
  return usvplan::bench_main::guarded("bench_map_scaling", [&] { return usvplan::run(argc, argv); });
}
