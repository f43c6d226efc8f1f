// The map-drawing layer over Cairo (include/usvplan/report/canvas.hpp) and the map parts both
// pictures share: current, islands, start/goal, frame, title, legend.
#include "usvplan/report/canvas.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <fstream>
#include <limits>

#include "usvplan/core/error.hpp"

namespace usvplan {

// ---------------------------------------------------------------------------------------------
// Colours

Rgba rgbHex(std::uint32_t hex, double alpha) {
  return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0, alpha};
}

namespace {

// Nine evenly spaced stops of matplotlib's maps; linear interpolation between them is within
// a few units of 255 of the full 256-entry tables, plenty for a map's background.
constexpr std::array<std::uint32_t, 9> kViridis{0x440154, 0x472d7b, 0x3b528b, 0x2c728e, 0x21918c,
                                                0x28ae80, 0x5ec962, 0xaddc30, 0xfde725};
constexpr std::array<std::uint32_t, 9> kPlasma{0x0d0887, 0x4c02a1, 0x7e03a8, 0xa92395, 0xcc4778,
                                               0xe56b5d, 0xf89441, 0xfdc328, 0xf0f921};

Rgba interpolateStops(const std::array<std::uint32_t, 9>& stops, double t) {
  if (!(t > 0.0)) t = 0.0;  // also NaN
  if (t > 1.0) t = 1.0;
  const double s = t * (stops.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(s), stops.size() - 2);
  const double f = s - static_cast<double>(i);
  const Rgba a = rgbHex(stops[i]), b = rgbHex(stops[i + 1]);
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, 1.0};
}

std::vector<std::string> hexList(const std::array<std::uint32_t, 9>& stops) {
  std::vector<std::string> out;
  for (auto s : stops) out.push_back(cssHex(rgbHex(s)));
  return out;
}

}  // namespace

Rgba viridis(double t) { return interpolateStops(kViridis, t); }
Rgba plasma(double t) { return interpolateStops(kPlasma, t); }
const std::vector<std::string>& viridisStops() {
  static const std::vector<std::string> v = hexList(kViridis);
  return v;
}
const std::vector<std::string>& plasmaStops() {
  static const std::vector<std::string> v = hexList(kPlasma);
  return v;
}

std::string cssHex(const Rgba& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

Rgba palette::fleetColour(std::size_t i) {
  // Blue, crimson, magenta, teal, brown, violet, black, olive: none is the ships' amber, the
  // start's green or a viridis colour.
  static constexpr std::array<std::uint32_t, 8> kFleet{0x1f3fbf, 0xc8102e, 0xd6119b, 0x00897b,
                                                       0x8c564b, 0x6a3d9a, 0x111111, 0x7a7a00};
  return rgbHex(kFleet[i % kFleet.size()]);
}

Rgba palette::pathColour(std::size_t i) {
  // Red, black, orange, magenta, blue, brown, cyan, grey: none of them is a viridis colour.
  static constexpr std::array<std::uint32_t, 8> kPaths{0xd62728, 0x111111, 0xff7f0e, 0xe3119b,
                                                       0x1f3fbf, 0x8c564b, 0x17becf, 0x7f7f7f};
  return rgbHex(kPaths[i % kPaths.size()]);
}

// ---------------------------------------------------------------------------------------------
// Numbers

double niceStep(double range, int target) {
  if (!(range > 0.0) || !std::isfinite(range)) return 1.0;
  const double raw = range / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = norm < 1.5 ? 1.0 : norm < 3.5 ? 2.0 : norm < 7.5 ? 5.0 : 10.0;
  return step * mag;
}

double niceCeil(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return v;
  const double step = niceStep(v, 5);
  return std::ceil(v / step - 1e-9) * step;
}

std::string formatNumber(double value, int decimals) {
  if (std::isnan(value)) return "\u2013";
  if (std::isinf(value)) return value > 0 ? "\u221e" : "-\u221e";
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.rfind("-0", 0) == 0 && std::stod(s) == 0.0) s.erase(0, 1);  // no "-0.0"
  return s;
}

// ---------------------------------------------------------------------------------------------
// Layout

namespace {
constexpr double kTitleHeight = 92;   // px above the map: title and two lines
constexpr double kAxisLeft = 66;      // px left of the map: tick labels
constexpr double kAxisBottom = 46;    // px below the map: tick labels
constexpr double kFrameRight = 18;    // px right of the map inside the frame
}  // namespace

MapLayout::MapLayout(const Bounds& bounds, const PictureOptions& options) : bounds_(bounds), options_(options) {
  if (options_.map_size < 200 || options_.map_size > 20000)
    throw InputError("", "picture.map_size", fmt::format("must be in [200, 20000] px, got {}", options_.map_size));
  if (options_.legend_width < 0 || options_.legend_width > 20000)
    throw InputError("", "picture.legend_width", fmt::format("must be in [0, 20000] px, got {}", options_.legend_width));
  if (!bounds.min.finite() || !bounds.max.finite() || !(bounds.width() > 0) || !(bounds.height() > 0))
    throw InputError("", "bounds", "the map bounds must be finite with max > min");
  options_.font_size = std::max(12.0, options_.font_size);
  width_ = options_.map_size + options_.legend_width;
  height_ = options_.map_size;
  const double avail_w = options_.map_size - kAxisLeft - kFrameRight;
  const double avail_h = options_.map_size - kTitleHeight - kAxisBottom;
  scale_ = std::min(avail_w / bounds.width(), avail_h / bounds.height());
  map_.w = bounds.width() * scale_;
  map_.h = bounds.height() * scale_;
  map_.x = kAxisLeft + (avail_w - map_.w) / 2.0;
  map_.y = kTitleHeight + (avail_h - map_.h) / 2.0;
  legend_ = {static_cast<double>(options_.map_size), kTitleHeight, static_cast<double>(options_.legend_width) - 16.0,
             static_cast<double>(height_) - kTitleHeight - 16.0};
  title_baseline_ = 34;
}

Vec2 MapLayout::toPixel(Vec2 w) const {
  return {map_.x + (w.x - bounds_.min.x) * scale_, map_.y + (bounds_.max.y - w.y) * scale_};
}

Vec2 MapLayout::toWorld(Vec2 p) const {
  return {bounds_.min.x + (p.x - map_.x) / scale_, bounds_.max.y - (p.y - map_.y) / scale_};
}

// ---------------------------------------------------------------------------------------------
// Canvas

namespace {

/// Replaces invalid UTF-8 with '?', so a scenario's name can never put Cairo into an error state.
std::string sanitizeUtf8(const std::string& s) {
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool ok = len > 0 && i + len <= s.size() && (c >= 0x20 || c == '\t');
    for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) >> 6) == 0x2;
    if (ok && len == 2 && c < 0xc2) ok = false;  // overlong
    if (ok) {
      out.append(s, i, len);
      i += len;
    } else {
      out.push_back('?');
      ++i;
    }
  }
  return out;
}

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Layer markers: Cairo's SVG surface cannot name groups, so each layer boundary draws a tiny
// white square at the origin (invisible on the white background); save() swaps the k-th such
// element for the k-th recorded "<g id=...>" or "</g>". Markers are drawn with the clip reset,
// so they always sit at the top level of Cairo's output and the groups nest properly.
constexpr double kMarkerSize = 1.0 / 64.0;

bool isMarkerElement(const std::string& element) {
  if (element.rfind("<path", 0) != 0) return false;
  if (element.find("fill:rgb(100%,100%,100%)") == std::string::npos) return false;
  const auto d = element.find(" d=\"");
  if (d == std::string::npos) return false;
  const auto end = element.find('"', d + 4);
  const std::string path = element.substr(d + 4, end - d - 4);
  bool any = false;
  for (std::size_t i = 0; i < path.size();) {
    if (std::isdigit(static_cast<unsigned char>(path[i])) || path[i] == '-' || path[i] == '.') {
      std::size_t used = 0;
      const double v = std::stod(path.substr(i), &used);
      if (std::abs(v) > 0.05) return false;
      any = true;
      i += used;
    } else {
      ++i;
    }
  }
  return any;
}

std::string groupLayers(const std::string& svg, const std::vector<std::string>& events) {
  std::string out;
  out.reserve(svg.size() + events.size() * 24);
  std::size_t pos = 0, k = 0;
  std::size_t markers = 0;
  while (pos < svg.size()) {
    std::size_t eol = svg.find('\n', pos);
    if (eol == std::string::npos) eol = svg.size();
    const std::string line = svg.substr(pos, eol - pos);
    if (isMarkerElement(line)) {
      ++markers;
      if (k < events.size()) out += events[k++];
    } else {
      out += line;
    }
    out += '\n';
    pos = eol + 1;
  }
  if (markers != events.size())
    throw Error(fmt::format("svg: {} layer markers found for {} layer boundaries", markers, events.size()));
  return out;
}

void setSource(cairo_t* cr, const Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

bool usable(Vec2 p) { return p.finite() && std::abs(p.x) < 1e6 && std::abs(p.y) < 1e6; }

}  // namespace

struct Canvas::Impl {
  cairo_surface_t* surface{nullptr};
  cairo_t* cr{nullptr};
  std::string svg;
  std::vector<std::string> events;  // "<g id=..>" / "</g>" in marker order
  std::vector<bool> clips;          // per open layer: did it clip?
  bool saved{false};

  ~Impl() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }

  void marker() {
    cairo_save(cr);
    cairo_reset_clip(cr);
    cairo_new_path(cr);
    cairo_rectangle(cr, 0, 0, kMarkerSize, kMarkerSize);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill(cr);
    cairo_restore(cr);
  }

  void applyStroke(const Stroke& s) {
    setSource(cr, s.colour);
    cairo_set_line_width(cr, s.width);
    cairo_set_line_cap(cr, s.round ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
    cairo_set_line_join(cr, s.round ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
    cairo_set_dash(cr, s.dash.empty() ? nullptr : s.dash.data(), static_cast<int>(s.dash.size()), 0);
  }

  void finishShape(const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke) {
    if (fill) {
      setSource(cr, *fill);
      if (stroke) cairo_fill_preserve(cr); else cairo_fill(cr);
    }
    if (stroke) {
      applyStroke(*stroke);
      cairo_stroke(cr);
    }
    cairo_new_path(cr);
  }

  void font(const TextStyle& style) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           style.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, style.size);
  }
};

Canvas::Canvas(CanvasFormat format, const MapLayout& layout)
    : format_(format), layout_(layout), impl_(std::make_unique<Impl>()) {
  if (format == CanvasFormat::Svg) {
    impl_->surface = cairo_svg_surface_create_for_stream(appendToString, &impl_->svg, layout.width(), layout.height());
    cairo_svg_surface_set_document_unit(impl_->surface, CAIRO_SVG_UNIT_USER);
  } else {
    impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, layout.width(), layout.height());
  }
  if (cairo_surface_status(impl_->surface) != CAIRO_STATUS_SUCCESS)
    throw Error(fmt::format("cairo: cannot create a {} x {} surface: {}", layout.width(), layout.height(),
                            cairo_status_to_string(cairo_surface_status(impl_->surface))));
  impl_->cr = cairo_create(impl_->surface);
  setSource(impl_->cr, palette::kBackground);
  cairo_paint(impl_->cr);
}

Canvas::~Canvas() = default;

void Canvas::beginLayer(const std::string& id, bool clip_to_map) {
  if (format_ == CanvasFormat::Svg) {
    impl_->marker();
    impl_->events.push_back(fmt::format("<g id=\"{}\">", id));
  }
  impl_->clips.push_back(clip_to_map);
  if (clip_to_map) {
    const auto& m = layout_.mapBox();
    cairo_save(impl_->cr);
    cairo_rectangle(impl_->cr, m.x, m.y, m.w, m.h);
    cairo_clip(impl_->cr);
  }
}

void Canvas::endLayer() {
  if (impl_->clips.empty()) throw Error("Canvas::endLayer without beginLayer");
  if (impl_->clips.back()) cairo_restore(impl_->cr);
  impl_->clips.pop_back();
  if (format_ == CanvasFormat::Svg) {
    impl_->marker();
    impl_->events.emplace_back("</g>");
  }
}

void Canvas::polyline(const std::vector<Vec2>& points, const Stroke& stroke) {
  std::vector<Vec2> px;
  px.reserve(points.size());
  for (const auto& p : points) px.push_back(p.finite() ? layout_.toPixel(p) : Vec2{NAN, NAN});
  polylinePx(px, stroke);
}

void Canvas::polygon(const std::vector<Vec2>& points, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke) {
  std::vector<Vec2> px;
  px.reserve(points.size());
  for (const auto& p : points) px.push_back(layout_.toPixel(p));
  polygonPx(px, fill, stroke);
}

void Canvas::circle(Vec2 center, double radius_m, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke) {
  circlePx(layout_.toPixel(center), radius_m * layout_.pixelsPerMetre(), fill, stroke);
}

void Canvas::polylinePx(const std::vector<Vec2>& points, const Stroke& stroke) {
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  bool pen_down = false, any = false;
  for (const auto& p : points) {
    if (!usable(p)) {
      pen_down = false;
      continue;
    }
    if (pen_down) {
      cairo_line_to(cr, p.x, p.y);
      any = true;
    } else {
      cairo_move_to(cr, p.x, p.y);
      pen_down = true;
    }
  }
  if (!any) {
    cairo_new_path(cr);
    return;
  }
  impl_->applyStroke(stroke);
  cairo_stroke(cr);
}

void Canvas::polygonPx(const std::vector<Vec2>& points, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke) {
  if (points.size() < 3 || !std::all_of(points.begin(), points.end(), usable)) return;
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  cairo_close_path(cr);
  impl_->finishShape(fill, stroke);
}

void Canvas::circlePx(Vec2 c, double r, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke) {
  if (!usable(c) || !std::isfinite(r) || r <= 0.0 || r > 1e6) return;
  cairo_new_path(impl_->cr);
  cairo_arc(impl_->cr, c.x, c.y, r, 0.0, kTwoPi);
  cairo_close_path(impl_->cr);
  impl_->finishShape(fill, stroke);
}

void Canvas::rectPx(const MapLayout::Box& b, const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke) {
  cairo_new_path(impl_->cr);
  cairo_rectangle(impl_->cr, b.x, b.y, b.w, b.h);
  impl_->finishShape(fill, stroke);
}

double Canvas::textWidth(const std::string& utf8, const TextStyle& style) {
  impl_->font(style);
  cairo_text_extents_t ext;
  const std::string s = sanitizeUtf8(utf8);
  cairo_text_extents(impl_->cr, s.c_str(), &ext);
  return ext.x_advance;
}

void Canvas::text(Vec2 anchor, const std::string& utf8, const TextStyle& style) {
  if (!usable(anchor) || utf8.empty()) return;
  cairo_t* cr = impl_->cr;
  const std::string s = sanitizeUtf8(utf8);
  const double w = textWidth(s, style);
  const double dx = style.align == Align::Left ? 0.0 : style.align == Align::Centre ? -w / 2 : -w;
  cairo_save(cr);
  cairo_translate(cr, anchor.x, anchor.y);
  if (style.rotation != 0.0) cairo_rotate(cr, -style.rotation);  // Cairo turns clockwise on screen
  cairo_new_path(cr);
  cairo_move_to(cr, dx, 0.0);
  if (style.halo) {
    cairo_text_path(cr, s.c_str());
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_set_line_width(cr, std::max(2.5, style.size / 5));
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_stroke_preserve(cr);
    setSource(cr, style.colour);
    cairo_fill(cr);
  } else {
    setSource(cr, style.colour);
    cairo_show_text(cr, s.c_str());
  }
  cairo_new_path(cr);
  cairo_restore(cr);
}

void Canvas::rasterPx(const Raster& raster, const MapLayout::Box& box) {
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.pixels.size() != static_cast<std::size_t>(raster.width) * raster.height)
    return;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, raster.width, raster.height);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int y = 0; y < raster.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < raster.width; ++x) {
      const Rgba c = raster.at(x, y);
      const double a = std::clamp(c.a, 0.0, 1.0);
      auto chan = [a](double v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * a * 255.0)); };
      row[x] = (static_cast<std::uint32_t>(std::lround(a * 255.0)) << 24) | (chan(c.r) << 16) | (chan(c.g) << 8) | chan(c.b);
    }
  }
  cairo_surface_mark_dirty(img);
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_rectangle(cr, box.x, box.y, box.w, box.h);
  cairo_clip(cr);
  cairo_translate(cr, box.x, box.y);
  cairo_scale(cr, box.w / raster.width, box.h / raster.height);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_BILINEAR);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

void Canvas::arrowPx(Vec2 from, Vec2 to, double head, const Rgba& colour, double width) {
  const Vec2 d = to - from;
  const double len = d.norm();
  if (!(len > 0.0) || !usable(from) || !usable(to)) return;
  const Vec2 u = d / len;
  head = std::min(head, len * 0.6);
  const Vec2 base = to - u * head;
  polylinePx({from, base + u * (head * 0.3)}, Stroke{colour, width, {}, false});
  const Vec2 n = u.perp() * (head * 0.45);
  polygonPx({to, base + n, base - n}, colour, std::nullopt);
}

void Canvas::save(const std::string& file) {
  if (!impl_->clips.empty()) throw Error("Canvas::save with an open layer");
  if (impl_->saved) throw Error("Canvas::save called twice");
  impl_->saved = true;
  cairo_status_t status = cairo_status(impl_->cr);
  if (status != CAIRO_STATUS_SUCCESS) throw Error(fmt::format("cairo: drawing failed: {}", cairo_status_to_string(status)));
  if (format_ == CanvasFormat::Png) {
    status = cairo_surface_write_to_png(impl_->surface, file.c_str());
    if (status != CAIRO_STATUS_SUCCESS)
      throw InputError(file, "", fmt::format("cannot write the PNG picture: {}", cairo_status_to_string(status)));
    return;
  }
  cairo_destroy(impl_->cr);
  impl_->cr = nullptr;
  cairo_surface_finish(impl_->surface);
  status = cairo_surface_status(impl_->surface);
  if (status != CAIRO_STATUS_SUCCESS) throw Error(fmt::format("cairo: SVG output failed: {}", cairo_status_to_string(status)));
  const std::string svg = groupLayers(impl_->svg, impl_->events);
  std::ofstream out(file, std::ios::binary);
  if (out) out << svg;
  if (!out) throw InputError(file, "", "cannot write the SVG picture");
}

Raster readPng(const std::string& file) {
  cairo_surface_t* img = cairo_image_surface_create_from_png(file.c_str());
  const cairo_status_t status = cairo_surface_status(img);
  if (status != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(img);
    throw Error(fmt::format("{}: cannot read PNG: {}", file, cairo_status_to_string(status)));
  }
  Raster r;
  r.width = cairo_image_surface_get_width(img);
  r.height = cairo_image_surface_get_height(img);
  const int stride = cairo_image_surface_get_stride(img);
  const cairo_format_t fmt_ = cairo_image_surface_get_format(img);
  const unsigned char* data = cairo_image_surface_get_data(img);
  r.pixels.resize(static_cast<std::size_t>(r.width) * r.height);
  for (int y = 0; y < r.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < r.width; ++x) {
      const std::uint32_t v = row[x];
      const double a = fmt_ == CAIRO_FORMAT_ARGB32 ? ((v >> 24) & 0xff) / 255.0 : 1.0;
      auto chan = [a](std::uint32_t c) { return a > 0 ? std::min(1.0, (c & 0xff) / 255.0 / a) : 0.0; };
      r.pixels[static_cast<std::size_t>(y) * r.width + x] = {chan(v >> 16), chan(v >> 8), chan(v), a};
    }
  }
  cairo_surface_destroy(img);
  return r;
}

// ---------------------------------------------------------------------------------------------
// Shared map parts

CurrentSummary drawCurrentLayer(Canvas& canvas, const CurrentField* field, double t) {
  const MapLayout& L = canvas.layout();
  const Bounds& b = L.bounds();
  const auto& opt = L.options();
  canvas.beginLayer("current", true);
  canvas.rectPx(L.mapBox(), palette::kWater, std::nullopt);
  CurrentSummary summary;
  if (field == nullptr) {
    canvas.endLayer();
    return summary;
  }
  // Colour-map samples at cell centres, then arrows on a coarser grid.
  const double longer = std::max(b.width(), b.height());
  const double cell = longer / std::max(4, opt.colour_cells);
  const int nx = std::max(1, static_cast<int>(std::ceil(b.width() / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil(b.height() / cell)));
  std::vector<double> speed(static_cast<std::size_t>(nx) * ny, NAN);
  double vmax = 0.0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 p{b.min.x + (i + 0.5) * b.width() / nx, b.max.y - (j + 0.5) * b.height() / ny};
      if (!field->hasData(p, t)) continue;
      const double s = field->at(p, t).norm();
      if (!std::isfinite(s)) continue;
      speed[static_cast<std::size_t>(j) * nx + i] = s;
      vmax = std::max(vmax, s);
    }
  }
  const double spacing = longer / std::max(2, opt.arrow_grid);
  const int ax = std::max(1, static_cast<int>(std::round(b.width() / spacing)));
  const int ay = std::max(1, static_cast<int>(std::round(b.height() / spacing)));
  struct Arrow { Vec2 p, c; };
  std::vector<Arrow> arrows;
  for (int j = 0; j < ay; ++j) {
    for (int i = 0; i < ax; ++i) {
      const Vec2 p{b.min.x + (i + 0.5) * b.width() / ax, b.min.y + (j + 0.5) * b.height() / ay};
      if (!field->hasData(p, t)) continue;
      const Vec2 c = field->at(p, t);
      if (!c.finite()) continue;
      arrows.push_back({p, c});
      vmax = std::max(vmax, c.norm());
    }
  }
  if (!(vmax > 1e-9)) {  // calm water: say so in the legend, draw nothing
    canvas.endLayer();
    return summary;
  }
  const double top = niceCeil(vmax);
  Raster raster;
  raster.width = nx;
  raster.height = ny;
  raster.pixels.resize(speed.size());
  for (std::size_t k = 0; k < speed.size(); ++k)
    raster.pixels[k] = std::isnan(speed[k]) ? Rgba{0, 0, 0, 0} : viridis(speed[k] / top).withAlpha(kCurrentAlpha);
  canvas.rasterPx(raster, L.mapBox());
  const double spacing_px = std::min(b.width() / ax, b.height() / ay) * L.pixelsPerMetre();
  for (const auto& a : arrows) {
    const double len = a.c.norm() / top * 0.9 * spacing_px;
    if (len < 2.0) continue;
    const Vec2 from = L.toPixel(a.p);
    const Vec2 dir{a.c.x / a.c.norm(), -a.c.y / a.c.norm()};  // pixel y is down
    const Vec2 tail = from - dir * (len / 2), tip = from + dir * (len / 2);
    canvas.arrowPx(tail, tip, std::clamp(len * 0.35, 4.0, 9.0), palette::kArrow, 1.3);
  }
  canvas.endLayer();
  summary.drawn = true;
  summary.max_speed = top;
  return summary;
}

void drawIslandLayers(Canvas& canvas, const std::vector<std::vector<Vec2>>& islands,
                      const std::vector<std::vector<Vec2>>& inflated) {
  canvas.beginLayer("inflated", true);
  for (const auto& poly : inflated) canvas.polygon(poly, std::nullopt, Stroke{palette::kInflated, 1.4, {7, 5}});
  canvas.endLayer();
  canvas.beginLayer("islands", true);
  for (const auto& poly : islands) canvas.polygon(poly, palette::kIslandFill, Stroke{palette::kIslandEdge, 1.2});
  canvas.endLayer();
}

std::vector<Vec2> hullTrianglePx(Vec2 c, double heading, double length) {
  if (!std::isfinite(heading)) heading = 0.0;
  const Vec2 u{std::cos(heading), -std::sin(heading)};  // pixel y is down, so the sine flips
  const Vec2 n = u.perp();
  return {c + u * (0.6 * length), c - u * (0.4 * length) + n * (0.33 * length), c - u * (0.25 * length),
          c - u * (0.4 * length) - n * (0.33 * length)};
}

void drawStartMarkerPx(Canvas& canvas, Vec2 c, double heading) {
  canvas.polygonPx(hullTrianglePx(c, heading, 24), palette::kStart, Stroke{{1, 1, 1, 1}, 1.5});
}
void drawGoalMarkerPx(Canvas& canvas, Vec2 c) {
  std::vector<Vec2> star;
  for (int k = 0; k < 10; ++k) {
    const double a = -kPi / 2 + k * kPi / 5;
    star.push_back(c + Vec2::polar(k % 2 == 0 ? 11.0 : 4.5, a));
  }
  canvas.polygonPx(star, palette::kGoal, Stroke{{1, 1, 1, 1}, 1.2});
}

void drawStartGoal(Canvas& canvas, Vec2 start, double start_heading, Vec2 goal, double tolerance) {
  const MapLayout& L = canvas.layout();
  canvas.beginLayer("markers", true);
  canvas.circle(goal, tolerance, palette::kGoal.withAlpha(0.12), Stroke{palette::kGoal, 1.5, {5, 3}});
  drawGoalMarkerPx(canvas, L.toPixel(goal));
  drawStartMarkerPx(canvas, L.toPixel(start), std::isfinite(start_heading) ? start_heading : 0.0);
  canvas.endLayer();
}

void drawTargetMarker(Canvas& canvas, const MissionTarget& t, std::size_t number, const Rgba& ink) {
  const MapLayout& L = canvas.layout();
  const double fs = L.options().font_size;
  canvas.circle(t.position, t.tolerance, ink.withAlpha(0.10), Stroke{ink, 1.2, {4, 3}});
  const Vec2 c = L.toPixel(t.position);
  canvas.circlePx(c, fs * 0.75, Rgba{1, 1, 1, 0.95}, Stroke{ink, 1.8});
  canvas.text(c + Vec2{0, fs * 0.32}, std::to_string(number), TextStyle{fs * 0.8, ink, true, Align::Centre});
  canvas.text(c + Vec2{fs * 0.95, -fs * 0.55}, t.dwell > 0 ? fmt::format("{} ({:g} s)", t.name, t.dwell) : t.name,
              TextStyle{fs * 0.8, ink, false, Align::Left, true});
}

void drawMissionTargets(Canvas& canvas, const MissionSpec& mission, const std::vector<std::string>& order) {
  const Rgba ink{0.10, 0.10, 0.45, 1.0};
  canvas.beginLayer("targets", true);
  for (std::size_t i = 0; i < mission.targets.size(); ++i) {
    const MissionTarget& t = mission.targets[i];
    std::size_t number = i + 1;
    if (const auto it = std::find(order.begin(), order.end(), t.name); it != order.end())
      number = static_cast<std::size_t>(it - order.begin()) + 1;
    drawTargetMarker(canvas, t, number, ink);
  }
  canvas.endLayer();
}

void drawFleetTargets(Canvas& canvas, const MissionSpec& mission, const std::vector<std::vector<std::string>>& orders) {
  canvas.beginLayer("targets", true);
  for (const MissionTarget& t : mission.targets) {
    std::size_t number = 0, vessel = orders.size();
    for (std::size_t v = 0; v < orders.size() && vessel == orders.size(); ++v)
      if (const auto it = std::find(orders[v].begin(), orders[v].end(), t.name); it != orders[v].end()) {
        vessel = v;
        number = static_cast<std::size_t>(it - orders[v].begin()) + 1;
      }
    // A target no vessel was given (no allocation) is drawn unnumbered-grey as 0.
    drawTargetMarker(canvas, t, number, vessel < orders.size() ? palette::fleetColour(vessel) : Rgba{0.45, 0.45, 0.45, 1.0});
  }
  canvas.endLayer();
}

void drawFrame(Canvas& canvas) {
  const MapLayout& L = canvas.layout();
  const auto& m = L.mapBox();
  const Bounds& b = L.bounds();
  const double fs = L.options().font_size;
  const TextStyle tick{fs * 0.87, palette::kText, false, Align::Centre};
  canvas.beginLayer("decorations");
  canvas.rectPx(m, std::nullopt, Stroke{palette::kText, 1.2, {}, false});
  // Axis ticks in metres.
  const double step = niceStep(std::max(b.width(), b.height()), 8);
  const Stroke tick_stroke{palette::kText, 1.0, {}, false};
  for (double x = std::ceil(b.min.x / step) * step; x <= b.max.x + 1e-9; x += step) {
    const double px = L.toPixel({x, b.min.y}).x;
    canvas.polylinePx({{px, m.y + m.h}, {px, m.y + m.h + 6}}, tick_stroke);
    canvas.text({px, m.y + m.h + 8 + tick.size}, formatNumber(x, step < 1 ? 1 : 0), tick);
  }
  TextStyle ytick = tick;
  ytick.align = Align::Right;
  for (double y = std::ceil(b.min.y / step) * step; y <= b.max.y + 1e-9; y += step) {
    const double py = L.toPixel({b.min.x, y}).y;
    canvas.polylinePx({{m.x - 6, py}, {m.x, py}}, tick_stroke);
    canvas.text({m.x - 9, py + tick.size * 0.35}, formatNumber(y, step < 1 ? 1 : 0), ytick);
  }
  canvas.text({m.x + m.w, m.y + m.h + 8 + 2.2 * tick.size}, "x east (m)",
              TextStyle{tick.size, palette::kText, false, Align::Right});
  TextStyle ylabel{tick.size, palette::kText, false, Align::Right};
  ylabel.rotation = kPi / 2;
  canvas.text({m.x - 50, m.y}, "y north (m)", ylabel);

  // Scale bar, bottom left inside the map, on a white plate.
  const double bar_m = niceStep(b.width(), 5);
  const double bar_px = bar_m * L.pixelsPerMetre();
  const Vec2 o{m.x + 18, m.y + m.h - 22};
  canvas.rectPx({o.x - 8, o.y - 10 - fs * 1.3, bar_px + 16, fs * 1.3 + 24}, Rgba{1, 1, 1, 0.8}, std::nullopt);
  const double half = bar_px / 2;
  canvas.rectPx({o.x, o.y - 4, half, 6}, palette::kText, Stroke{palette::kText, 1.0, {}, false});
  canvas.rectPx({o.x + half, o.y - 4, half, 6}, Rgba{1, 1, 1, 1}, Stroke{palette::kText, 1.0, {}, false});
  canvas.text({o.x + half, o.y - 10}, formatNumber(bar_m, bar_m < 1 ? 1 : 0) + " m",
              TextStyle{fs * 0.9, palette::kText, false, Align::Centre});

  // North arrow, top right inside the map (north is up: y is north).
  const Vec2 n{m.x + m.w - 30, m.y + 58};
  canvas.circlePx(n - Vec2{0, 8}, 24, Rgba{1, 1, 1, 0.8}, std::nullopt);
  canvas.polygonPx({n - Vec2{0, 26}, n + Vec2{9, 4}, n, n + Vec2{-9, 4}}, palette::kText, Stroke{palette::kText, 1.0});
  canvas.text(n + Vec2{0, 20}, "N", TextStyle{fs, palette::kText, true, Align::Centre});
  canvas.endLayer();
}

void drawTitle(Canvas& canvas, const std::string& title, const std::vector<std::string>& lines) {
  const MapLayout& L = canvas.layout();
  const double fs = L.options().font_size;
  const double avail = L.width() - 2 * 20.0;
  canvas.beginLayer("title");
  auto fitted = [&](const std::string& s, TextStyle st) {
    while (st.size > 12.0 && canvas.textWidth(s, st) > avail) st.size -= 0.5;
    return st;
  };
  double y = L.titleBaseline();
  canvas.text({20, y}, title, fitted(title, TextStyle{fs * 1.45, palette::kText, true}));
  for (std::size_t i = 0; i < lines.size() && i < 2; ++i) {
    y += fs * 1.55;
    canvas.text({20, y}, lines[i], fitted(lines[i], TextStyle{fs, palette::kText, false}));
  }
  canvas.endLayer();
}

// ---------------------------------------------------------------------------------------------
// Legend

LegendWriter::LegendWriter(Canvas& canvas) : canvas_(canvas) {
  const auto& box = canvas.layout().legendBox();
  x_ = box.x + 12;
  y_ = box.y + 4;
  w_ = box.w - 16;
  size_ = canvas.layout().options().font_size;
}

void LegendWriter::heading(const std::string& text) {
  y_ += size_ * 1.5;
  canvas_.text({x_, y_}, text, TextStyle{size_ * 1.07, palette::kText, true});
  y_ += size_ * 0.5;
}

void LegendWriter::text(const std::string& text, bool small) {
  const double s = small ? size_ * 0.87 : size_;
  y_ += s * 1.45;
  canvas_.text({x_, y_}, text, TextStyle{std::max(12.0, s), palette::kText});
}

void LegendWriter::gap(double px) { y_ += px; }

void LegendWriter::lineEntry(const Stroke& stroke, const std::string& label, const std::string& detail) {
  y_ += size_ * 1.6;
  const double mid = y_ - size_ * 0.35;
  if (stroke.width >= 2.5) canvas_.polylinePx({{x_, mid}, {x_ + 40, mid}}, Stroke{{1, 1, 1, 1}, stroke.width + 2.5});
  canvas_.polylinePx({{x_, mid}, {x_ + 40, mid}}, stroke);
  canvas_.text({x_ + 52, y_}, label, TextStyle{size_, palette::kText});
  if (!detail.empty()) {
    y_ += size_ * 1.3;
    canvas_.text({x_ + 52, y_}, detail, TextStyle{std::max(12.0, size_ * 0.87), palette::kText});
  }
}

void LegendWriter::swatchEntry(const std::optional<Rgba>& fill, const std::optional<Stroke>& stroke, const std::string& label) {
  y_ += size_ * 1.6;
  canvas_.rectPx({x_ + 6, y_ - size_ * 0.95, 28, size_ * 1.05}, fill, stroke);
  canvas_.text({x_ + 52, y_}, label, TextStyle{size_, palette::kText});
}

void LegendWriter::markerEntry(const std::string& label, void (*draw)(Canvas&, Vec2)) {
  y_ += size_ * 1.7;
  draw(canvas_, {x_ + 20, y_ - size_ * 0.35});
  canvas_.text({x_ + 52, y_}, label, TextStyle{size_, palette::kText});
}

void LegendWriter::colourBar(const std::string& title, double max, Rgba (*map)(double), double alpha) {
  if (!(max > 0.0) || !std::isfinite(max)) return;
  y_ += size_ * 1.6;
  canvas_.text({x_, y_}, title, TextStyle{size_, palette::kText});
  y_ += 8;
  const double w = w_ - 20, h = 18;
  constexpr int kSteps = 120;
  for (int k = 0; k < kSteps; ++k) {
    const double t = (k + 0.5) / kSteps;
    // Composite over white as the map shows it, so bar and map read the same.
    const Rgba c = map(t);
    const Rgba shown{1 - alpha + alpha * c.r, 1 - alpha + alpha * c.g, 1 - alpha + alpha * c.b, 1};
    canvas_.rectPx({x_ + w * k / kSteps, y_, w / kSteps + 0.6, h}, shown, std::nullopt);
  }
  canvas_.rectPx({x_, y_, w, h}, std::nullopt, Stroke{palette::kText, 1.0, {}, false});
  const double step = niceStep(max, 5);
  const int decimals = step < 0.1 ? 2 : step < 1 ? 1 : 0;
  for (double v = 0; v <= max + 1e-9; v += step) {
    const double px = x_ + w * v / max;
    canvas_.polylinePx({{px, y_ + h}, {px, y_ + h + 5}}, Stroke{palette::kText, 1.0, {}, false});
    canvas_.text({px, y_ + h + 6 + size_ * 0.9}, formatNumber(v, decimals),
                 TextStyle{std::max(12.0, size_ * 0.87), palette::kText, false, Align::Centre});
  }
  y_ += h + 6 + size_ * 0.9;
}

std::string planningOutlineLabel(double inflation, const std::vector<double>& margins) {
  const auto [least, most] = std::minmax_element(margins.begin(), margins.end());
  if (least == margins.end() || *most <= 0.0) return "inflated outline (eq. 2), planners keep out";
  // Short enough for the legend's column.
  const std::string margin = *least == *most ? fmt::format("{} m margin", formatNumber(*most, 0))
                                             : fmt::format("{}–{} m margins", formatNumber(*least, 0), formatNumber(*most, 0));
  return fmt::format("{} + {}, planners keep out", inflation == 1.0 ? "outline" : "eq. 2", margin);
}

void LegendWriter::mapKey(const CurrentSummary& current, double goal_tolerance, double current_time,
                          const std::string& outline_label) {
  heading("Map");
  swatchEntry(palette::kIslandFill, Stroke{palette::kIslandEdge, 1.2}, "island");
  lineEntry(Stroke{palette::kInflated, 1.4, {7, 5}}, outline_label);
  markerEntry("start (pointing along the heading)", [](Canvas& c, Vec2 p) { drawStartMarkerPx(c, p, 0.0); });
  markerEntry(fmt::format("goal, tolerance circle {} m", formatNumber(goal_tolerance, 1)),
              [](Canvas& c, Vec2 p) { drawGoalMarkerPx(c, p); });
  if (current.drawn) {
    markerEntry("current direction (length ~ speed)", [](Canvas& c, Vec2 p) {
      c.arrowPx(p - Vec2{14, 0}, p + Vec2{14, 0}, 8, palette::kArrow, 1.3);
    });
    colourBar(fmt::format("current speed (m/s) at t = {} s", formatNumber(current_time, 0)), current.max_speed, viridis,
              kCurrentAlpha);
  } else {
    text("no current drawn: calm water");
  }
}

}  // namespace usvplan
