#pragma once
// A small map-drawing layer over Cairo for usvplan's pictures (docs/pictures.md): a
// world -> pixel transform with y up (north), SVG and PNG surfaces, layers that become SVG
// groups with ids, and the colour maps the pictures share. Cairo stays private to the
// library: nothing of it leaks through this header.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/scenario/mission.hpp"
#include "usvplan/env/current.hpp"

namespace usvplan {

struct Rgba {
  double r{0}, g{0}, b{0}, a{1};
  Rgba withAlpha(double alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Rgba&) const = default;
};

/// 0xRRGGBB -> colour.
Rgba rgbHex(std::uint32_t hex, double alpha = 1.0);
/// Viridis (perceptually uniform, colour-blind safe), t in [0, 1] (clamped; NaN -> 0).
Rgba viridis(double t);
/// Plasma, a second perceptually uniform map for quantities drawn over viridis.
Rgba plasma(double t);
/// The nine stops each map interpolates, as "#rrggbb" (the replay page uses the same).
const std::vector<std::string>& viridisStops();
const std::vector<std::string>& plasmaStops();
/// "#rrggbb" of a colour (alpha dropped).
std::string cssHex(const Rgba& c);

/// The fixed colours of the pictures, named so tests and docs can refer to them.
namespace palette {
inline constexpr Rgba kBackground{1.0, 1.0, 1.0, 1.0};
inline constexpr Rgba kWater{0.93, 0.96, 0.99, 1.0};          ///< map area where no current is drawn
inline constexpr Rgba kIslandFill{0.827, 0.741, 0.549, 1.0};  ///< sand, #d3bd8c
inline constexpr Rgba kIslandEdge{0.35, 0.28, 0.16, 1.0};
inline constexpr Rgba kInflated{0.35, 0.28, 0.16, 0.9};       ///< dashed eq. 2 outline
inline constexpr Rgba kArrow{0.08, 0.08, 0.16, 0.70};
inline constexpr Rgba kStart{0.10, 0.60, 0.20, 1.0};
inline constexpr Rgba kGoal{0.85, 0.10, 0.10, 1.0};
inline constexpr Rgba kShip{0.93, 0.63, 0.00, 1.0};           ///< threat ships: amber, as the paper's yellow
inline constexpr Rgba kShipEdge{0.35, 0.22, 0.00, 1.0};
inline constexpr Rgba kCollision{0.85, 0.00, 0.00, 1.0};
inline constexpr Rgba kCpa{0.10, 0.10, 0.10, 1.0};
inline constexpr Rgba kTree{0.25, 0.25, 0.30, 0.18};
inline constexpr Rgba kText{0.08, 0.08, 0.08, 1.0};
/// Colour of the i-th planner's path (cycles): chosen to stand out from viridis.
Rgba pathColour(std::size_t i);
/// Colour of the i-th fleet vessel (cycles): its path, track, targets, start and goal.
Rgba fleetColour(std::size_t i);
}  // namespace palette

/// Size and sampling of a picture. Defaults: a 1200 x 1200 px map frame (title, axes, map)
/// plus a legend panel on the right.
struct PictureOptions {
  int map_size{1200};       ///< px, the square frame holding title lines, axes and the map
  int legend_width{420};    ///< px added to the right for the legend (0 = no legend panel)
  int arrow_grid{25};       ///< current arrows along the longer side of the map
  int colour_cells{200};    ///< current colour-map samples along the longer side
  double font_size{15};     ///< px, body text (title is larger); >= 12 keeps 1200 px readable
  double current_time{0};   ///< s, when the current field is sampled
  /// A mission's targets in visiting order (names), to number them so; empty: as listed.
  std::vector<std::string> visit_order;
};

/// World (metres, x east, y north) -> pixel (x right, y down) for a picture: the bounds fitted
/// into the map area at one scale for both axes, north up.
class MapLayout {
 public:
  struct Box {
    double x{0}, y{0}, w{0}, h{0};
    bool contains(Vec2 p) const { return p.x >= x && p.x <= x + w && p.y >= y && p.y <= y + h; }
  };

  MapLayout(const Bounds& bounds, const PictureOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  Vec2 toPixel(Vec2 world) const;
  Vec2 toWorld(Vec2 pixel) const;
  double pixelsPerMetre() const { return scale_; }
  const Bounds& bounds() const { return bounds_; }
  const Box& mapBox() const { return map_; }
  const Box& legendBox() const { return legend_; }
  const PictureOptions& options() const { return options_; }
  double titleBaseline() const { return title_baseline_; }

 private:
  Bounds bounds_;
  PictureOptions options_;
  int width_{0}, height_{0};
  double scale_{1};
  Box map_, legend_;
  double title_baseline_{0};
};

struct Stroke {
  Rgba colour;
  double width{1.5};           ///< px
  std::vector<double> dash{};  ///< px on/off lengths; empty = solid
  bool round{true};            ///< round caps and joins
};

enum class Align { Left, Centre, Right };

struct TextStyle {
  double size{15};  ///< px
  Rgba colour{palette::kText};
  bool bold{false};
  Align align{Align::Left};
  bool halo{false};  ///< white outline so the text reads over the map
  double rotation{0};  ///< rad, counter-clockwise on screen about the anchor (pi/2: reads upwards)
};

/// An RGBA raster (straight alpha) drawn scaled into a box: the current's colour map.
struct Raster {
  int width{0}, height{0};
  std::vector<Rgba> pixels;  ///< row-major, top row first
  Rgba at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

/// Reads a PNG file back (tests, comparisons). Throws Error when it cannot be read.
Raster readPng(const std::string& file);

enum class CanvasFormat { Svg, Png };

/// One picture being drawn. World-space calls take metres and are clipped to the map area when
/// the current layer clips; pixel-space calls (suffix Px) take picture pixels. Non-finite
/// vertices split a polyline instead of breaking the drawing.
class Canvas {
 public:
  Canvas(CanvasFormat format, const MapLayout& layout);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  const MapLayout& layout() const { return layout_; }
  CanvasFormat format() const { return format_; }

  /// Starts a layer: an SVG group <g id="id">. Layers nest; `clip_to_map` clips its drawing
  /// to the map area.
  void beginLayer(const std::string& id, bool clip_to_map = false);
  void endLayer();

  // --- world space (metres) ---
  void polyline(const std::vector<Vec2>& points, const Stroke& stroke);
  void polygon(const std::vector<Vec2>& points, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke);
  void circle(Vec2 center, double radius_m, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke);
  void segment(Vec2 a, Vec2 b, const Stroke& stroke) { polyline({a, b}, stroke); }

  // --- pixel space ---
  void polylinePx(const std::vector<Vec2>& points, const Stroke& stroke);
  void polygonPx(const std::vector<Vec2>& points, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke);
  void circlePx(Vec2 center, double radius_px, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke);
  void rectPx(const MapLayout::Box& box, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke);
  /// Text with its baseline at `anchor`; invalid UTF-8 is replaced, never an error.
  void text(Vec2 anchor, const std::string& utf8, const TextStyle& style);
  /// Advance width of the text in px.
  double textWidth(const std::string& utf8, const TextStyle& style);
  /// Draws the raster stretched over `box`, smoothly interpolated.
  void rasterPx(const Raster& raster, const MapLayout::Box& box);
  /// An arrow from `from` to `to` (px) with a filled head of length `head` px.
  void arrowPx(Vec2 from, Vec2 to, double head, const Rgba& colour, double width);

  /// Finishes and writes the picture. Throws InputError naming the file when it cannot be written.
  void save(const std::string& file);

 private:
  struct Impl;
  CanvasFormat format_;
  MapLayout layout_;
  std::unique_ptr<Impl> impl_;
};

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` ticks over `range`.
double niceStep(double range, int target);
/// v rounded up to a multiple of niceStep(v, 5): the top of a colour bar.
double niceCeil(double v);
/// Number text with `decimals` digits; "∞" for infinity, "–" for NaN.
std::string formatNumber(double value, int decimals);

/// Draws the parts both pictures share, in map order: background, the current (colour map and
/// arrows, layer "current"), inflated outlines ("inflated"), islands ("islands"), start and goal
/// ("markers"); and the frame decorations: axes, scale bar, north arrow ("decorations").
struct CurrentSummary {
  bool drawn{false};
  double max_speed{0};  ///< m/s, top of the colour bar
};
CurrentSummary drawCurrentLayer(Canvas& canvas, const CurrentField* field, double t);
void drawIslandLayers(Canvas& canvas, const std::vector<std::vector<Vec2>>& islands,
                      const std::vector<std::vector<Vec2>>& inflated);
void drawStartGoal(Canvas& canvas, Vec2 start, double start_heading, Vec2 goal, double tolerance);
/// A mission's targets (layer "targets"): each one's tolerance circle, a disc with its number in
/// visiting order (`order`: names; empty or incomplete: as listed) and its name.
void drawMissionTargets(Canvas& canvas, const MissionSpec& mission, const std::vector<std::string>& order);
/// One target: its tolerance circle, a disc with `number` and its name (with its dwell), in `ink`.
void drawTargetMarker(Canvas& canvas, const MissionTarget& target, std::size_t number, const Rgba& ink);
/// A fleet's targets (layer "targets"): each in the colour of the vessel whose order
/// (`orders[v]`: names) holds it (palette::fleetColour), numbered in that vessel's visiting order.
void drawFleetTargets(Canvas& canvas, const MissionSpec& mission, const std::vector<std::vector<std::string>>& orders);
/// The start (a hull triangle along the heading) and goal (a star) markers at a pixel position.
void drawStartMarkerPx(Canvas& canvas, Vec2 centre, double heading);
void drawGoalMarkerPx(Canvas& canvas, Vec2 centre);
/// A hull triangle (pointed bow) of length `length` px centred on `centre`, heading in the
/// world's sense (rad counter-clockwise from east; pixel y is down).
std::vector<Vec2> hullTrianglePx(Vec2 centre, double heading, double length);
void drawFrame(Canvas& canvas);
/// Title (bold) and up to two more lines above the map.
void drawTitle(Canvas& canvas, const std::string& title, const std::vector<std::string>& lines);

/// Vertical legend builder in the legend panel.
class LegendWriter {
 public:
  explicit LegendWriter(Canvas& canvas);
  void heading(const std::string& text);
  /// A line sample, then the label (and an optional second, smaller line).
  void lineEntry(const Stroke& stroke, const std::string& label, const std::string& detail = {});
  /// A filled swatch (with optional outline).
  void swatchEntry(const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke, const std::string& label);
  /// A marker drawn by `draw` at the given centre (px), then the label.
  void markerEntry(const std::string& label, void (*draw)(Canvas&, Vec2 centre));
  /// A horizontal colour bar from 0 to max with ticks, titled.
  void colourBar(const std::string& title, double max, Rgba (*map)(double), double alpha);
  void text(const std::string& text, bool small = false);
  /// The map's key: islands, inflated outlines, start, goal, and the current's colour bar
  /// (or "calm water" when no current was drawn).
  /// The map's key; `outline_label` names the dashed planning outline (planningOutlineLabel).
  void mapKey(const CurrentSummary& current, double goal_tolerance, double current_time, const std::string& outline_label);
  void gap(double px);

 private:
  Canvas& canvas_;
  double x_, y_, w_;
  double size_;
};

/// The legend's name for the planning outline: eq. 2's as always, or with the safety margin
/// (`Scenario::island_margins`, empty or all 0 without one).
std::string planningOutlineLabel(double inflation, const std::vector<double>& margins);

/// The current's colour-map opacity over white (the colour bar uses the same).
inline constexpr double kCurrentAlpha = 0.55;

}  // namespace usvplan
