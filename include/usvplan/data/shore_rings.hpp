#pragma once
// From shoreline pieces to simple land polygons: the geometry behind the GSHHG coastlines
// (src/data/gshhg_coastline.cpp), kept apart from GMT so that it is tested without it.
//
// 1. assembleShoreRings: GMT's `coast -M -W` dumps a region's shorelines as pieces: closed
//    rings, and open lines cut where they cross a GSHHG bin's edge or the region's edge. The
//    pieces of one level are joined end to start, and a line that still ends on the region's
//    edge is closed along that edge, so that every ring is a whole polygon of the region.
// 2. landWithLakes: GSHHG nests its levels (1 land, 2 lake, 3 island in a lake, 4 pond on that
//    island). Land is (L1 − L2) ∪ (L3 − L4). usvplan's obstacles are simple polygons without
//    holes, so a piece of land that keeps a lake inside it is cut into strips across every lake:
//    the strips together are exactly that land, and the lake stays water.
#include <vector>

#include "usvplan/core/vec2.hpp"

namespace usvplan {

using ShoreRing = std::vector<Vec2>;  ///< not closed (the first point is not repeated)

/// An axis-aligned box: the region the pieces were cut to.
struct ShoreBox {
  Vec2 lo, hi;
};

struct ShorePiece {
  std::vector<Vec2> points;  ///< as dumped: a closed ring repeats its first point at the end
};

struct AssembledShore {
  std::vector<ShoreRing> rings;   ///< counter-clockwise: the level's polygon on the left
  std::size_t joined{0};          ///< pieces joined to another at a bin's edge
  std::size_t closed_on_edge{0};  ///< rings closed along the region's edge
  std::size_t dropped{0};         ///< open lines neither joined nor ending on the edge (dropped)
};

/// Joins and closes the pieces of one level. `polygon_on_left`: GSHHG keeps land on the left of
/// every shoreline, so the polygon of an odd level (land) is on the left of its pieces and that
/// of an even level (a lake) on the right; the rings come out counter-clockwise either way. An
/// open line whose ends are not on the box's edge (within `edge_tolerance`) cannot be closed
/// truthfully and is counted in `dropped`.
AssembledShore assembleShoreRings(const std::vector<ShorePiece>& pieces, const ShoreBox& box, bool polygon_on_left,
                                  double edge_tolerance);

/// (L1 − L2) ∪ (L3 − L4) ... for rings by level (levels[0] is level 1; each ring counter-
/// clockwise, in metres), as simple counter-clockwise polygons without holes: a polygon with
/// lakes inside is cut into horizontal strips, one cut through the middle of each lake, so
/// that no lake is enclosed by a single piece. Pieces of one polygon share their cut edges
/// exactly. Works in integer millimetres (Clipper).
struct LandPieces {
  std::vector<ShoreRing> polygons;
  std::size_t lakes_kept{0};  ///< holes that stayed water (each cut through)
};
LandPieces landWithLakes(const std::vector<std::vector<ShoreRing>>& rings_by_level);

}  // namespace usvplan
