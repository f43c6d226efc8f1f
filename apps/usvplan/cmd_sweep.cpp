// usvplan sweep SCENARIO --param KEY=V1,V2,... [--param ...] [--planner P] [--local L] [--runs N]
//                        [--iterations N] [--out DIR]
// A parameter study (the paper's Figs. 11-12): mean ± sd of every metric per grid point, CSV and
// JSON Lines, a chart of sailing time against the first parameter and the routes overlaid.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "options.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/global/planner.hpp"
#include "usvplan/report/plot.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/study/sweep.hpp"

namespace usvplan::cli {
namespace {

struct SweepCliOptions {
  std::string scenario;
  std::vector<std::string> params;
  std::string planner{"coc-rrtstar"};
  std::string local;
  int runs{5};
  std::optional<std::uint64_t> iterations;
  std::string out{"out/sweep"};
};

std::string pointLabel(const std::vector<study::SweepAxis>& axes, const std::vector<double>& point) {
  std::string s;
  for (std::size_t i = 0; i < axes.size(); ++i) s += fmt::format("{}{}={:g}", i ? " " : "", axes[i].key, point[i]);
  return s;
}

/// A small hand-written SVG line chart: mean sailing time ± sd against the first axis.
void writeChart(const std::filesystem::path& file, const std::vector<study::SweepAxis>& axes,
                const std::vector<study::SweepSummary>& rows, const std::string& title) {
  const double W = 720, H = 440, L = 80, R = 20, T = 50, B = 60;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& r : rows) {
    if (!std::isfinite(r.time_mean)) continue;
    xmin = std::min(xmin, r.point[0]);
    xmax = std::max(xmax, r.point[0]);
    ymin = std::min(ymin, r.time_mean - r.time_sd);
    ymax = std::max(ymax, r.time_mean + r.time_sd);
  }
  std::ofstream out(file);
  out << fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" font-size=\"13\">\n", W, H);
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << fmt::format("<text x=\"{}\" y=\"28\" font-size=\"16\">{}</text>\n", L, title);
  if (xmin > xmax) {
    out << fmt::format("<text x=\"{}\" y=\"{}\">no feasible run</text></svg>\n", L, H / 2);
    return;
  }
  if (xmax == xmin) xmax = xmin + 1;
  if (ymax - ymin < 1e-9) ymax = ymin + 1;
  const double pad = 0.08 * (ymax - ymin);
  ymin -= pad;
  ymax += pad;
  auto X = [&](double x) { return L + (x - xmin) / (xmax - xmin) * (W - L - R); };
  auto Y = [&](double y) { return H - B - (y - ymin) / (ymax - ymin) * (H - T - B); };
  out << fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\"/>\n", L, H - B, W - R, H - B);
  out << fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"black\"/>\n", L, T, L, H - B);
  for (int k = 0; k <= 5; ++k) {
    const double y = ymin + (ymax - ymin) * k / 5.0;
    out << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{:.1f}</text>\n", L - 6, Y(y) + 4, y);
  }
  std::string line;
  for (const auto& r : rows) {
    if (!std::isfinite(r.time_mean)) continue;
    const double x = X(r.point[0]);
    line += fmt::format("{:.1f},{:.1f} ", x, Y(r.time_mean));
    out << fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#1f77b4\"/>\n", x,
                       Y(r.time_mean - r.time_sd), Y(r.time_mean + r.time_sd));
    out << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"#1f77b4\"/>\n", x, Y(r.time_mean));
    out << fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:g}</text>\n", x, H - B + 18, r.point[0]);
  }
  out << fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\"/>\n", line);
  out << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (L + W - R) / 2, H - 18, axes[0].key);
  out << fmt::format("<text x=\"18\" y=\"{}\" transform=\"rotate(-90 18 {})\" text-anchor=\"middle\">sailing time (s), mean ± sd</text>\n",
                     (T + H - B) / 2, (T + H - B) / 2);
  out << "</svg>\n";
}

int runSweepCommand(const SweepCliOptions& o) {
  const Scenario base = loadScenario(o.scenario);
  study::SweepOptions so;
  for (const auto& p : o.params) so.axes.push_back(study::parseSweepAxis(p));
  if (so.axes.empty()) throw InputError("", "--param", "give at least one --param KEY=V1,V2,...");
  (void)makeGlobalPlanner(o.planner, base.params);  // unknown names fail before any work
  so.planner = o.planner;
  so.local = o.local;
  so.runs = o.runs;
  so.iterations = o.iterations;
  if (isatty(2))
    so.progress = [](std::size_t done, std::size_t total) {
      std::cerr << fmt::format("\rsweep: {}/{} runs", done, total) << (done == total ? "\n" : "") << std::flush;
    };
  const auto runs = study::runSweep(base, so);
  const auto rows = study::summarise(runs, so.axes.size());

  std::filesystem::create_directories(o.out);
  std::ofstream csv(std::filesystem::path(o.out) / "sweep.csv");
  std::ofstream jsonl(std::filesystem::path(o.out) / "sweep.jsonl");
  for (const auto& a : so.axes) csv << a.key << ',';
  csv << "runs,ok,path_length_mean,path_length_sd,sailing_time_mean,sailing_time_sd,compute_time_mean,collisions_mean\n";
  std::cout << fmt::format("{} — {}{}, {} runs per point\n", base.name, o.planner, o.local.empty() ? "" : " + " + o.local, o.runs);
  std::cout << fmt::format("{:<36} {:>5} {:>22} {:>22} {:>10}\n", "point", "ok", "path length (m)", "sailing time (s)", "cpu (s)");
  auto num = [](double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string(); };
  for (const auto& r : rows) {
    for (double v : r.point) csv << fmt::format("{:g},", v);
    csv << fmt::format("{},{},{},{},{},{},{},{}\n", r.runs, r.ok, num(r.length_mean), num(r.length_sd), num(r.time_mean),
                       num(r.time_sd), num(r.compute_mean), num(r.collisions_mean));
    std::cout << fmt::format("{:<36} {:>2}/{:<2} {:>12.2f} ± {:<7.2f} {:>12.2f} ± {:<7.2f} {:>10.3f}\n", pointLabel(so.axes, r.point),
                             r.ok, r.runs, r.length_mean, r.length_sd, r.time_mean, r.time_sd, r.compute_mean);
  }
  for (const auto& r : runs) {
    nlohmann::json j;
    for (std::size_t i = 0; i < so.axes.size(); ++i) j[so.axes[i].key] = r.point[i];
    j["planner"] = o.planner;
    j["local"] = o.local;
    j["seed"] = r.seed;
    j["ok"] = r.ok;
    j["path_length"] = std::isfinite(r.path_length) ? nlohmann::json(r.path_length) : nlohmann::json(nullptr);
    j["sailing_time"] = std::isfinite(r.sailing_time) ? nlohmann::json(r.sailing_time) : nlohmann::json(nullptr);
    j["compute_time"] = r.compute_time;
    j["collisions"] = r.collisions;
    jsonl << j.dump() << '\n';
  }
  writeChart(std::filesystem::path(o.out) / "sweep-time.svg", so.axes, rows,
             fmt::format("{}: sailing time against {}", base.name, so.axes[0].key));
  // The routes of seed 1 at every grid point, overlaid (planner name = the grid point).
  std::vector<PlanResult> routes;
  for (const auto& r : runs) {
    if (r.seed != 1 || !r.ok) continue;
    PlanResult p;
    p.planner = pointLabel(so.axes, r.point);
    p.feasible = true;
    p.path = r.path;
    p.path_length = r.path_length;
    p.sailing_time = r.sailing_time;
    routes.push_back(std::move(p));
  }
  const auto png = (std::filesystem::path(o.out) / "sweep-routes.png").string();
  drawPlanPictures(base, routes, "", png);
  std::cout << fmt::format("wrote {0}/sweep.csv {0}/sweep.jsonl {0}/sweep-time.svg {0}/sweep-routes.png\n", o.out);
  for (const auto& r : rows)
    if (r.ok == 0) return 1;
  return 0;
}

}  // namespace

Runner registerSweep(CLI::App& app) {
  auto opt = std::make_shared<SweepCliOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "Parameter study: every metric against one or more scenario keys (Figs. 11-12)");
  addScenarioArgument(*sub, opt->scenario);
  sub->add_option("--param", opt->params, "KEY=V1,V2,... (planner.<name>, vessel.<field>, inflation); several give a grid")->required();
  addGlobalPlannerOption(*sub, "--planner", opt->planner);
  sub->add_option("--local", opt->local, "Local planner: simulate each run instead of planning only");
  sub->add_option("--runs", opt->runs, "Seeds 1..N per grid point")->capture_default_str()->check(CLI::Range(1, 100000));
  addIterationsOption(*sub, opt->iterations);
  sub->add_option("--out", opt->out, "Output folder")->capture_default_str();
  return [opt] { return runSweepCommand(*opt); };
}

}  // namespace usvplan::cli
