// The encounter benchmark's picture (bench/encounters.hpp): on the left the distribution of the
// hull-to-hull gaps per variant as cumulative curves, the safety domain and a collision (0 m)
// marked; on the right compliance per COLREGs rule as grouped bars. Drawn in pixel space on the
// project's Cairo canvas (report/canvas.hpp).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "usvplan/bench/encounters.hpp"
#include "usvplan/report/canvas.hpp"

namespace usvplan::bench {
namespace {

struct Panel {
  double x, y, w, h;  ///< px, the plotting area (axes outside it)
};

std::string variantLabel(const VariantSummary& v) { return fmt::format("{} / {} / {}", v.local, v.sensing, v.model); }

void axisBox(Canvas& c, const Panel& p) {
  c.rectPx({p.x, p.y, p.w, p.h}, std::nullopt, Stroke{palette::kText, 1.2, {}, false});
}

void gapPanel(Canvas& c, const Panel& p, const std::vector<VariantSummary>& summary, double domain, double font) {
  double lo = 0.0, hi = 2.0 * domain;
  for (const VariantSummary& v : summary)
    if (!v.gaps.empty()) lo = std::min(lo, v.gaps.front()), hi = std::max(hi, v.gaps.back());
  hi = std::min(hi, 10.0 * domain);  // a far pass says nothing more: clip the axis there
  const double step = niceStep(hi - lo, 8);
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  const auto px = [&](double gap) { return p.x + (std::clamp(gap, lo, hi) - lo) / (hi - lo) * p.w; };
  const auto py = [&](double f) { return p.y + p.h - f * p.h; };
  const TextStyle tick{font * 0.9, palette::kText, false, Align::Centre};
  const Stroke grid{rgbHex(0xdddddd), 1.0, {}, false};
  for (double g = lo; g <= hi + 1e-9; g += step) {
    c.polylinePx({{px(g), p.y}, {px(g), p.y + p.h}}, grid);
    c.text({px(g), p.y + p.h + font * 1.3}, formatNumber(g, step < 1 ? 1 : 0), tick);
  }
  for (int k = 0; k <= 4; ++k) {
    const double f = 0.25 * k;
    c.polylinePx({{p.x, py(f)}, {p.x + p.w, py(f)}}, grid);
    c.text({p.x - 8, py(f) + font * 0.35}, fmt::format("{:.0f}%", 100 * f), TextStyle{font * 0.9, palette::kText, false, Align::Right});
  }
  if (lo < 0.0) c.polylinePx({{px(0), p.y}, {px(0), p.y + p.h}}, Stroke{palette::kCollision, 2.0, {6, 4}, false});
  c.polylinePx({{px(domain), p.y}, {px(domain), p.y + p.h}}, Stroke{palette::kText, 2.0, {8, 5}, false});
  c.text({px(domain) + 6, p.y + font * 1.4}, fmt::format("safety domain {} m", formatNumber(domain, 0)),
         TextStyle{font * 0.9, palette::kText});
  for (std::size_t i = 0; i < summary.size(); ++i) {
    const auto& g = summary[i].gaps;
    if (g.empty()) continue;
    std::vector<Vec2> line{{px(lo), py(0)}};
    for (std::size_t k = 0; k < g.size(); ++k) {
      const double f0 = static_cast<double>(k) / static_cast<double>(g.size());
      const double f1 = static_cast<double>(k + 1) / static_cast<double>(g.size());
      line.push_back({px(g[k]), py(f0)});
      line.push_back({px(g[k]), py(f1)});
    }
    line.push_back({px(hi), py(1)});
    c.polylinePx(line, Stroke{palette::pathColour(i), 2.5, {}, false});
  }
  axisBox(c, p);
  c.text({p.x + p.w / 2, p.y + p.h + font * 3.0}, "smallest hull-to-hull gap to a ship (m)",
         TextStyle{font, palette::kText, false, Align::Centre});
  c.text({p.x - font * 3.6, p.y + p.h / 2}, "share of ship encounters with a smaller gap",
         TextStyle{font, palette::kText, false, Align::Centre, false, kPi / 2});
  c.text({p.x, p.y - font * 0.8}, "Distribution of the closest approaches (CDF)", TextStyle{font * 1.1, palette::kText, true});
}

void rulePanel(Canvas& c, const Panel& p, const std::vector<VariantSummary>& summary, double font) {
  const auto& rules = ruleColumns();
  const auto py = [&](double f) { return p.y + p.h - f * p.h; };
  const Stroke grid{rgbHex(0xdddddd), 1.0, {}, false};
  for (int k = 0; k <= 4; ++k) {
    const double f = 0.25 * k;
    c.polylinePx({{p.x, py(f)}, {p.x + p.w, py(f)}}, grid);
    c.text({p.x - 8, py(f) + font * 0.35}, fmt::format("{:.0f}%", 100 * f), TextStyle{font * 0.9, palette::kText, false, Align::Right});
  }
  const double group = p.w / static_cast<double>(rules.size());
  const double n = static_cast<double>(std::max<std::size_t>(1, summary.size()));
  const double bar = std::min(60.0, group * 0.8 / n);
  for (std::size_t r = 0; r < rules.size(); ++r) {
    const double x0 = p.x + group * static_cast<double>(r) + (group - bar * n) / 2.0;
    for (std::size_t i = 0; i < summary.size(); ++i) {
      const std::size_t judged = summary[i].judged[r], ok = summary[i].compliant[r];
      const double x = x0 + bar * static_cast<double>(i);
      if (judged == 0) {
        c.text({x + bar / 2, py(0) - 6}, "–", TextStyle{font * 0.8, palette::kText, false, Align::Centre});
        continue;
      }
      const double f = static_cast<double>(ok) / static_cast<double>(judged);
      c.rectPx({x + 2, py(f), bar - 4, f * p.h}, palette::pathColour(i).withAlpha(0.85), std::nullopt);
      // Inside the bar near the top, where above it the label would cross the frame and title.
      const double label_y = f > 0.92 ? py(f) + font * 1.0 : py(f) - 6;
      c.text({x + bar / 2, label_y}, fmt::format("{}/{}", ok, judged),
             TextStyle{std::max(12.0, font * 0.75), palette::kText, false, Align::Centre, true});
    }
    c.text({p.x + group * (static_cast<double>(r) + 0.5), p.y + p.h + font * 1.4}, rules[r].second,
           TextStyle{font, palette::kText, false, Align::Centre});
  }
  axisBox(c, p);
  c.text({p.x - font * 3.6, p.y + p.h / 2}, "verdicts compliant", TextStyle{font, palette::kText, false, Align::Centre, false, kPi / 2});
  c.text({p.x, p.y - font * 0.8}, "COLREGs compliance per rule (the judge's verdicts)", TextStyle{font * 1.1, palette::kText, true});
}

}  // namespace

void drawEncounterPicture(const std::vector<EncounterRun>& runs, const std::string& png) {
  const auto summary = summarizeEncounters(runs);
  const double domain = runs.empty() ? 50.0 : runs.front().safety_domain;
  PictureOptions options;
  options.map_size = 900;
  options.legend_width = 900;
  const MapLayout layout(Bounds{{0, 0}, {1, 1}}, options);  // pixel-space drawing only
  Canvas c(CanvasFormat::Png, layout);
  const double font = options.font_size;
  c.rectPx({0, 0, static_cast<double>(layout.width()), static_cast<double>(layout.height())}, palette::kBackground, std::nullopt);
  std::size_t encounters = 0, ships = 0;
  for (const VariantSummary& v : summary) encounters = std::max(encounters, v.runs), ships += v.ships;
  c.text({40, 40}, fmt::format("Encounter benchmark: {} runs, {} ship encounters", runs.size(), ships),
         TextStyle{font * 1.5, palette::kText, true});
  const std::size_t rows = (summary.size() + 2) / 3;
  const double legend_h = static_cast<double>(rows) * font * 1.8;
  const double top = 110, bottom = layout.height() - 90 - legend_h;
  gapPanel(c, {110, top, 740, bottom - top}, summary, domain, font);
  rulePanel(c, {1010, top, 750, bottom - top}, summary, font);
  for (std::size_t i = 0; i < summary.size(); ++i) {
    const double x = 110 + 560.0 * static_cast<double>(i % 3);
    const double y = layout.height() - legend_h - 10 + font * 1.8 * static_cast<double>(i / 3);
    c.polylinePx({{x, y - font * 0.35}, {x + 40, y - font * 0.35}}, Stroke{palette::pathColour(i), 4.0, {}, false});
    c.text({x + 50, y}, fmt::format("{} ({} runs)", variantLabel(summary[i]), summary[i].runs), TextStyle{font, palette::kText});
  }
  c.save(png);
}

}  // namespace usvplan::bench
