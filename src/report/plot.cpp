// Pictures of global plans (usvplan plan --svg/--png): every planner's path over the current,
// the islands and their inflated outlines; with several planners, the paper's Fig. 10 in one map.
#include "usvplan/report/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "picture_files.hpp"

namespace usvplan {

namespace {

std::string planFigures(const PlanResult& p) {
  if (!p.feasible || p.path.size() < 2) return "no feasible path" + (p.message.empty() ? std::string{} : ": " + p.message);
  return fmt::format("sailing time {} s, length {} m", formatNumber(p.sailing_time, 1), formatNumber(p.path_length, 1));
}

std::string summaryLine(const std::vector<PlanResult>& plans) {
  if (plans.empty()) return "no plans";
  if (plans.size() == 1) {
    const auto& p = plans.front();
    return fmt::format("{}: {} \u00b7 compute {} s \u00b7 {} iterations", p.planner, planFigures(p),
                       formatNumber(p.compute_time, 2), p.iterations);
  }
  const PlanResult* fastest = nullptr;
  const PlanResult* shortest = nullptr;
  int feasible = 0;
  for (const auto& p : plans) {
    if (!p.feasible || p.path.size() < 2) continue;
    ++feasible;
    if (std::isfinite(p.sailing_time) && (!fastest || p.sailing_time < fastest->sailing_time)) fastest = &p;
    if (std::isfinite(p.path_length) && (!shortest || p.path_length < shortest->path_length)) shortest = &p;
  }
  std::string s = fmt::format("{} planners, {} feasible", plans.size(), feasible);
  if (fastest) s += fmt::format(" \u00b7 fastest: {} {} s", fastest->planner, formatNumber(fastest->sailing_time, 1));
  if (shortest) s += fmt::format(" \u00b7 shortest: {} {} m", shortest->planner, formatNumber(shortest->path_length, 1));
  return s;
}

/// Line widths, px: the last path 3 px, each earlier one 2.5 px wider (at most 11 px), so an
/// earlier path shows as a 1.25 px rim where a later one runs on top of it.
std::vector<double> pathWidths(std::size_t n) {
  std::vector<double> w(n, 3.0);
  if (n < 2) return w;
  const double step = std::min(2.5, 8.0 / static_cast<double>(n - 1));
  for (std::size_t i = 0; i < n; ++i) w[i] = 3.0 + step * static_cast<double>(n - 1 - i);
  return w;
}

void drawPlans(Canvas& canvas, const Scenario& s, const std::vector<PlanResult>& plans) {
  const auto& opt = canvas.layout().options();
  const CurrentSummary current = drawCurrentLayer(canvas, s.current.get(), opt.current_time);

  // Trees first and faint: they explain the search, the paths are the answer.
  bool any_tree = false;
  canvas.beginLayer("tree", true);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const Stroke edge{palette::pathColour(i).withAlpha(0.16), 0.7, {}, false};
    for (const auto& [a, b] : plans[i].tree) {
      canvas.segment(a, b, edge);
      any_tree = true;
    }
  }
  canvas.endLayer();

  drawIslandLayers(canvas, s.islands.polygons(), s.inflated_islands.polygons());

  // Wider first, thinner last, halos under all: where two planners agree both stay visible
  // (the earlier one as a coloured rim around the later one).
  canvas.beginLayer("paths", true);
  const auto widths = pathWidths(plans.size());
  for (std::size_t i = 0; i < plans.size(); ++i)
    if (plans[i].path.size() >= 2) canvas.polyline(plans[i].path, Stroke{{1, 1, 1, 0.9}, widths[i] + 3.0});
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const auto& p = plans[i];
    if (p.path.size() < 2) continue;
    const Rgba c = palette::pathColour(i);
    canvas.polyline(p.path, Stroke{p.feasible ? c : c.withAlpha(0.5), widths[i],
                                   p.feasible ? std::vector<double>{} : std::vector<double>{8, 6}});
  }
  canvas.endLayer();

  drawStartGoal(canvas, s.start.position, s.start.heading, s.goal.position, s.goal.tolerance);
  if (s.mission) drawMissionTargets(canvas, *s.mission, canvas.layout().options().visit_order);
  drawFrame(canvas);

  const std::string name = s.name.empty() ? std::string{"scenario"} : s.name;
  std::vector<std::string> lines{summaryLine(plans)};
  std::string where = fmt::format("start ({}, {}) \u2192 goal ({}, {}) m", formatNumber(s.start.position.x, 1),
                                  formatNumber(s.start.position.y, 1), formatNumber(s.goal.position.x, 1),
                                  formatNumber(s.goal.position.y, 1));
  if (!s.description.empty()) where += " \u00b7 " + s.description;
  lines.push_back(where);
  drawTitle(canvas, fmt::format("{} \u2014 global plan{}", name, plans.size() > 1 ? "s" : ""), lines);

  if (canvas.layout().options().legend_width <= 0) return;
  canvas.beginLayer("legend");
  LegendWriter legend(canvas);
  legend.heading(plans.size() > 1 ? "Planners" : "Planner");
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const auto& p = plans[i];
    const bool ok = p.feasible && p.path.size() >= 2;
    legend.lineEntry(Stroke{ok ? palette::pathColour(i) : palette::pathColour(i).withAlpha(0.5), std::min(widths[i], 6.0),
                            ok ? std::vector<double>{} : std::vector<double>{8, 6}},
                     p.planner.empty() ? fmt::format("planner {}", i + 1) : p.planner, planFigures(p));
  }
  if (any_tree) legend.lineEntry(Stroke{{0.3, 0.3, 0.35, 0.5}, 1.0}, "search trees (faint, in the planner's colour)");
  legend.gap(8);
  legend.mapKey(current, s.goal.tolerance, opt.current_time, planningOutlineLabel(s.inflation, s.island_margins));
  canvas.endLayer();
}

}  // namespace

void drawPlanPictures(const Scenario& s, const std::vector<PlanResult>& plans, const std::string& svg,
                      const std::string& png, const PictureOptions& options) {
  detail::drawToFiles(MapLayout(s.bounds, options), svg, png, [&](Canvas& canvas) { drawPlans(canvas, s, plans); });
}

void drawPlanPictures(const Scenario& s, const std::vector<PlanResult>& plans, const std::string& svg,
                      const std::string& png) {
  drawPlanPictures(s, plans, svg, png, PictureOptions{});
}

}  // namespace usvplan
