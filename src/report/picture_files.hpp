#pragma once
// One picture written as SVG and/or PNG: what the plan and the simulation pictures share.
#include <string>
#include <utility>

#include "usvplan/report/canvas.hpp"

namespace usvplan::detail {

/// Draws the picture `draw(canvas)` makes into `svg`, then into `png`; an empty name skips
/// that format.
template <class Draw>
void drawToFiles(const MapLayout& layout, const std::string& svg, const std::string& png, Draw&& draw) {
  for (const auto& [format, file] : {std::pair{CanvasFormat::Svg, &svg}, std::pair{CanvasFormat::Png, &png}}) {
    if (file->empty()) continue;
    Canvas canvas(format, layout);
    draw(canvas);
    canvas.save(*file);
  }
}

}  // namespace usvplan::detail
