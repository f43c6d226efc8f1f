// Scenario YAML (format 1) -> validated Scenario. Layout of this file:
//   1. pre-scan of the raw text (size, binary data, tabs, nesting depth) before yaml-cpp runs;
//   2. Value / MapReader: typed, range-checked reads that know their key path;
//   3. one reader per section (bounds, start, goal, vessel, current, obstacles, ships, ...);
//   4. the real-data hook (current.grid, coastlines, ais);
//   5. assembly and the cross-checks that need several sections (start/goal vs islands).
#include "usvplan/data/scenario_loader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "usvplan/core/error.hpp"
#include "usvplan/core/registry.hpp"
#include "usvplan/data/ais_reader.hpp"
#include "usvplan/data/coastline_reader.hpp"
#include "usvplan/data/gpx_reader.hpp"
#include "usvplan/data/geo.hpp"
#include "usvplan/data/netcdf_reader.hpp"
#include "usvplan/local/critics.hpp"
#include "usvplan/local/planner.hpp"
#include "usvplan/sim/parameter_catalog.hpp"
#include "usvplan/vessel/three_dof.hpp"

namespace usvplan {
namespace {

namespace fs = std::filesystem;

struct Ctx {
  std::string file;  ///< display name, first field of every message
  fs::path base_dir; ///< relative file names inside the scenario resolve here
};

[[noreturn]] void failFile(const Ctx& ctx, const std::string& problem) { throw InputError(ctx.file, "", problem); }

// ---------------------------------------------------------------------------------------------
// 1. Pre-scan. yaml-cpp recurses once per nesting level, so 10 000 nested brackets would
// exhaust the stack (its own guard stops at 2000, which still costs deep recursion). This
// scan estimates the nesting depth from indentation, "- " indicators and flow brackets,
// skipping quoted text, comments and block scalars, and refuses deep files before parsing.
// It also refuses binary data and tab indentation with messages that say what is wrong.
// ---------------------------------------------------------------------------------------------

/// Byte offset of the first byte that is not valid UTF-8, or npos.
std::size_t invalidUtf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || (len == 2 && c < 0xC2) || i + len > s.size()) return i;
    for (std::size_t k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return i;
    i += len;
  }
  return std::string::npos;
}

int lineOfOffset(const std::string& s, std::size_t offset) {
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

void refuseBinary(const std::string& text, const Ctx& ctx) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F)
      failFile(ctx, fmt::format("binary data, not YAML text (byte 0x{:02X} at line {})", c, lineOfOffset(text, i)));
  }
  if (const std::size_t bad = invalidUtf8(text); bad != std::string::npos)
    failFile(ctx, fmt::format("not UTF-8 text (invalid byte at line {})", lineOfOffset(text, bad)));
}

bool startsToken(std::string_view line, std::size_t i, bool in_flow) {
  // A quote or bracket opens a token only at the start of a value, not inside plain text
  // (it's, x[1]). Outside brackets a value starts after "key:", "- ", "? " or the indentation.
  std::size_t j = i;
  while (j > 0 && (line[j - 1] == ' ' || line[j - 1] == '\t')) --j;
  if (j == 0) return true;
  const char p = line[j - 1];
  if (p == ':' || p == '-' || p == '?') return true;
  return in_flow && (p == '[' || p == '{' || p == ',');
}

bool endsWithBlockScalarIndicator(std::string_view content) {
  while (!content.empty() && (content.back() == ' ' || content.back() == '\t')) content.remove_suffix(1);
  std::size_t i = content.size();
  while (i > 0 && (content[i - 1] == '-' || content[i - 1] == '+' || (content[i - 1] >= '0' && content[i - 1] <= '9'))) --i;
  if (i == 0 || (content[i - 1] != '|' && content[i - 1] != '>')) return false;
  return i == 1 || content[i - 2] == ' ' || content[i - 2] == ':' || content[i - 2] == '-';
}

void prescan(const std::string& text, const Ctx& ctx) {
  refuseBinary(text, ctx);
  std::vector<std::size_t> block;  // columns of the open block-level nodes
  int flow = 0;                    // open [ and { brackets
  bool in_double = false, in_single = false;
  long block_scalar_parent = -1;  // indentation of the line that opened a | or > block scalar
  int line_no = 0;
  auto tooDeep = [&](std::size_t depth) {
    if (depth > static_cast<std::size_t>(kMaxScenarioNesting))
      failFile(ctx, fmt::format("nesting deeper than {} levels at line {}; a scenario nests about 5 deep",
                                kMaxScenarioNesting, line_no));
  };
  std::istringstream in(text);
  std::string raw;
  while (std::getline(in, raw)) {
    ++line_no;
    std::string_view line(raw);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) continue;  // blank
    if (block_scalar_parent >= 0) {
      const std::size_t indent = line.find_first_not_of(' ');
      if (static_cast<long>(indent) > block_scalar_parent) continue;  // literal text of the block scalar
      block_scalar_parent = -1;
    }
    std::size_t i = 0;
    if (!in_double && !in_single && flow == 0) {
      if (line.substr(0, first).find('\t') != std::string_view::npos)
        failFile(ctx, fmt::format("tab character in the indentation of line {} (YAML indents with spaces)", line_no));
      if (line[first] == '#') continue;
      if (line.substr(first, 3) == "---" || line.substr(first, 3) == "...") continue;
      while (!block.empty() && block.back() >= first) block.pop_back();
      // Each "- " or "? " indicator opens a node; so does the content after them.
      i = first;
      while (i < line.size() && (line[i] == '-' || line[i] == '?') && (i + 1 == line.size() || line[i + 1] == ' ')) {
        block.push_back(i);
        tooDeep(block.size());
        i = line.find_first_not_of(' ', i + 1);
        if (i == std::string_view::npos) i = line.size();
      }
      if (i < line.size()) block.push_back(i);
      tooDeep(block.size());
    }
    std::size_t content_end = line.size();
    for (; i < line.size(); ++i) {
      const char c = line[i];
      if (in_double) {
        if (c == '\\') ++i;
        else if (c == '"') in_double = false;
        continue;
      }
      if (in_single) {
        if (c == '\'' && i + 1 < line.size() && line[i + 1] == '\'') ++i;
        else if (c == '\'') in_single = false;
        continue;
      }
      if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
        content_end = i;
        break;
      }
      if ((c == '"' || c == '\'') && startsToken(line, i, flow > 0)) {
        (c == '"' ? in_double : in_single) = true;
      } else if ((c == '[' || c == '{') && (flow > 0 || startsToken(line, i, false))) {
        ++flow;
        tooDeep(block.size() + static_cast<std::size_t>(flow));
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
    if (!in_double && !in_single && flow == 0 && endsWithBlockScalarIndicator(line.substr(0, content_end)))
      block_scalar_parent = static_cast<long>(first);
  }
}

// ---------------------------------------------------------------------------------------------
// 2. Typed reads with key paths.
// ---------------------------------------------------------------------------------------------

/// Where a value was given: its key path and (0-based) line, for messages.
struct Where {
  std::string path;
  int line{-1};
};

[[noreturn]] void failAt(const Ctx& ctx, const Where& w, const std::string& problem) {
  throw InputError(ctx.file, w.path, w.line >= 0 ? fmt::format("{} (line {})", problem, w.line + 1) : problem);
}

std::vector<std::string> strings(const std::vector<std::string_view>& names) { return {names.begin(), names.end()}; }
/// The closest name within two edits, or "" when none is that close.
std::string suggestion(std::string_view key, const std::vector<std::string_view>& names) {
  return nearestName(key, strings(names));
}
std::string joined(const std::vector<std::string_view>& names) { return joinNames(strings(names)); }

bool isNonFiniteSpelling(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  if (!s.empty() && s[0] == '.') s.erase(0, 1);
  return s == "inf" || s == "infinity" || s == "nan";
}

bool isDecimalNumber(std::string_view s) {
  std::size_t i = 0, digits = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t exp_start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == exp_start) return false;
  }
  return i == s.size();
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return fmt::format("a sequence of {}", n.size());
  std::string s = n.Scalar();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return (n.Tag() == "!" ? "the quoted text \"" : "\"") + s + "\"";
}

/// A finite number from a plain scalar, or the reason it is not one.
std::optional<double> parseNumber(const YAML::Node& n, std::string& why) {
  static const std::string kInt = "tag:yaml.org,2002:int", kFloat = "tag:yaml.org,2002:float";
  if (!n.IsScalar() || (n.Tag() != "?" && n.Tag() != kInt && n.Tag() != kFloat)) {
    why = "expected a number, got " + describe(n);
    return std::nullopt;
  }
  const std::string& s = n.Scalar();
  if (isNonFiniteSpelling(s)) {
    why = "must be a finite number, got " + s;
    return std::nullopt;
  }
  if (!isDecimalNumber(s)) {
    why = "expected a number, got " + describe(n);
    return std::nullopt;
  }
  double v = 0.0;
  const char* b = s.data() + (s[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(b, s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range || (ec == std::errc{} && !std::isfinite(v))) {
    why = "must be a finite number, got " + s + " (out of the range of a double)";
    return std::nullopt;
  }
  if (ec != std::errc{} || end != s.data() + s.size()) {
    why = "expected a number, got " + describe(n);
    return std::nullopt;
  }
  return v;
}

class MapReader;

/// A YAML node with its key path, line and file: every read either returns a checked value
/// or throws InputError naming `path`.
class Value {
 public:
  Value(const Ctx& ctx, YAML::Node node, Where where) : ctx_(&ctx), node_(std::move(node)), where_(std::move(where)) {}

  const std::string& path() const { return where_.path; }
  const Where& where() const { return where_; }
  const Ctx& ctx() const { return *ctx_; }
  const YAML::Node& node() const { return node_; }
  [[noreturn]] void fail(const std::string& problem) const { failAt(*ctx_, where_, problem); }

  double number() const {
    std::string why;
    if (const auto v = parseNumber(node_, why)) return *v;
    fail(why);
  }
  double positive() const {
    const double v = number();
    if (!(v > 0.0)) fail(fmt::format("must be > 0, got {}", v));
    return v;
  }
  double nonNegative() const {
    const double v = number();
    if (!(v >= 0.0)) fail(fmt::format("must be >= 0, got {}", v));
    return v;
  }
  double atLeast(double lo) const {
    const double v = number();
    if (!(v >= lo)) fail(fmt::format("must be >= {}, got {}", lo, v));
    return v;
  }
  double inRange(double lo, double hi) const {
    const double v = number();
    if (!(v >= lo && v <= hi)) fail(fmt::format("must be in [{}, {}], got {}", lo, hi, v));
    return v;
  }
  std::uint64_t unsignedInteger() const {
    if (!node_.IsScalar() || node_.Tag() != "?") fail("expected a non-negative integer, got " + describe(node_));
    const std::string& s = node_.Scalar();
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || end != s.data() + s.size())
      fail("expected a non-negative integer below 2^64, got " + describe(node_));
    return v;
  }
  std::string text() const {
    if (!node_.IsScalar()) fail("expected text, got " + describe(node_));
    return node_.Scalar();
  }
  /// `true` or `false`, plain (YAML 1.2's core schema; not yes/no/on/off).
  bool boolean() const {
    if (node_.IsScalar() && node_.Tag() == "?") {
      if (node_.Scalar() == "true") return true;
      if (node_.Scalar() == "false") return false;
    }
    fail("expected true or false, got " + describe(node_));
  }
  /// One of `choices`; the message lists them.
  std::string choice(const std::vector<std::string_view>& choices) const {
    const std::string s = text();
    if (std::find(choices.begin(), choices.end(), s) == choices.end())
      fail(fmt::format("expected one of {}, got {}", joined(choices), describe(node_)));
    return s;
  }
  /// `[x, y]`, both finite.
  Vec2 point() const {
    if (!node_.IsSequence() || node_.size() != 2) fail("expected [x, y], got " + describe(node_));
    double xy[2];
    for (std::size_t i = 0; i < 2; ++i) {
      std::string why;
      const auto v = parseNumber(node_[i], why);
      if (!v) fail(std::string(i == 0 ? "x " : "y ") + why);
      xy[i] = *v;
    }
    return {xy[0], xy[1]};
  }
  std::vector<Value> items() const {
    if (!node_.IsSequence()) fail("expected a sequence, got " + describe(node_));
    std::vector<Value> out;
    for (std::size_t i = 0; i < node_.size(); ++i) {
      const YAML::Node child = node_[i];
      const int line = child.Mark().is_null() ? where_.line : child.Mark().line;
      out.emplace_back(*ctx_, child, Where{fmt::format("{}[{}]", where_.path, i), line});
    }
    return out;
  }
  /// This value as a mapping whose keys must all be in `allowed` (unless check_unknown is false).
  MapReader map(std::vector<std::string_view> allowed, bool check_unknown = true) const;

 private:
  const Ctx* ctx_;
  YAML::Node node_;
  Where where_;
};

/// The keys of a mapping, in document order; refuses duplicates, complex keys and (on request)
/// keys outside the allowed list.
class MapReader {
 public:
  MapReader(const Value& v, std::vector<std::string_view> allowed) : parent_(v), allowed_(std::move(allowed)) {
    if (!v.node().IsMap()) v.fail("expected a mapping of keys, got " + describe(v.node()));
    for (const auto& kv : v.node()) {
      if (!kv.first.IsScalar()) v.fail("keys must be plain names, got " + describe(kv.first));
      const std::string key = kv.first.Scalar();
      const Where where{v.path().empty() ? key : v.path() + "." + key, kv.first.Mark().line};
      for (const auto& [k, prev] : entries_)
        if (k == key)
          failAt(v.ctx(), where,
                 prev.where().line == where.line ? std::string("duplicate key (given twice on this line)")
                                                 : fmt::format("duplicate key (first given on line {})", prev.where().line + 1));
      entries_.emplace_back(key, Value(v.ctx(), kv.second, where));
    }
  }

  void rejectUnknown() const {
    for (const auto& [key, value] : entries_) {
      if (std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end()) continue;
      const std::string near = suggestion(key, allowed_);
      value.fail(near.empty() ? fmt::format("unknown key (allowed here: {})", joined(allowed_))
                              : fmt::format("unknown key; did you mean {}?", near));
    }
  }

  std::optional<Value> get(std::string_view key) const {
    for (const auto& [k, v] : entries_)
      if (k == key) return v;
    return std::nullopt;
  }
  bool has(std::string_view key) const { return get(key).has_value(); }
  /// The value of a required key; `why` says why it is required where that is not obvious.
  Value need(std::string_view key, std::string_view why = "required") const {
    if (auto v = get(key)) return *v;
    const std::string path = parent_.path().empty() ? std::string(key) : parent_.path() + "." + std::string(key);
    failAt(parent_.ctx(), Where{path, parent_.where().line}, fmt::format("missing ({})", why));
  }
  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }
  const Value& value() const { return parent_; }

 private:
  Value parent_;
  std::vector<std::string_view> allowed_;
  std::vector<std::pair<std::string, Value>> entries_;
};

MapReader Value::map(std::vector<std::string_view> allowed, bool check_unknown) const {
  MapReader m(*this, std::move(allowed));
  if (check_unknown) m.rejectUnknown();
  return m;
}

// ---------------------------------------------------------------------------------------------
// 3. Sections.
// ---------------------------------------------------------------------------------------------

/// Everything read so far, before the cross-checks; the real-data hook adds to it.
struct Draft {
  Scenario s;
  std::optional<double> start_heading;  ///< absent: the bearing of the goal
  Where start_where, goal_where;
  // current
  bool has_current{false};
  std::vector<Eddy> eddies;
  std::vector<Where> eddy_where;
  Vec2 uniform;
  std::optional<CurrentVariation> variation;
  Where variation_where;
  std::vector<std::shared_ptr<const CurrentField>> extra_currents;  ///< e.g. gridded data, summed in
  // islands and ships, each with where it was given
  std::vector<Polygon> islands;
  std::vector<Where> island_where;
  /// Per island: its coastline entry's own `margin`, or none (obstacles.margin applies).
  std::vector<std::optional<double>> island_margin;
  std::vector<Where> ship_name_where;
  std::vector<Where> target_where;  ///< mission.targets[i] (or the GPX file's point)
  bool has_goal{false};
  bool has_start{false};
  // fleet
  std::vector<Where> fleet_name_where, fleet_start_where, fleet_goal_where;
  Where fleet_where;
};

Bounds readBounds(const Value& v) {
  const auto corners = v.items();
  if (corners.size() != 2) v.fail("expected [[xmin, ymin], [xmax, ymax]], got " + describe(v.node()));
  const Vec2 lo = corners[0].point(), hi = corners[1].point();
  if (!(lo.x < hi.x)) v.fail(fmt::format("xmin must be < xmax, got xmin {} and xmax {}", lo.x, hi.x));
  if (!(lo.y < hi.y)) v.fail(fmt::format("ymin must be < ymax, got ymin {} and ymax {}", lo.y, hi.y));
  return {lo, hi};
}

/// Headings are radians; a value beyond one turn is almost surely degrees given by mistake.
double readHeading(const Value& v) {
  const double h = v.number();
  if (std::abs(h) > kTwoPi)
    v.fail(fmt::format("must be in [-2pi, 2pi] (radians, counter-clockwise from east), got {}; degrees?", h));
  return wrapAngle(h);
}

void readStart(const Value& v, Draft& d) {
  const MapReader m = v.map({"position", "heading"});
  const Value pos = m.need("position");
  d.s.start.position = pos.point();
  d.start_where = pos.where();
  if (auto h = m.get("heading")) d.start_heading = readHeading(*h);
}

void readGoal(const Value& v, Draft& d) {
  const MapReader m = v.map({"position", "tolerance"});
  const Value pos = m.need("position");
  d.s.goal.position = pos.point();
  d.goal_where = pos.where();
  if (auto t = m.get("tolerance")) d.s.goal.tolerance = t->positive();
}

/// `merged`: a fleet vessel's block, every key optional and merged over `out` (the scenario's).
void readVessel(const Value& v, VesselSpec& out, bool merged = false) {
  const MapReader m = v.map({"speed", "max_yaw_rate", "max_accel", "max_yaw_accel", "radius", "model", "preset"});
  if (!merged || m.has("speed")) out.speed = m.need("speed").positive();
  if (auto x = m.get("max_yaw_rate")) out.max_yaw_rate = x->positive();
  if (auto x = m.get("max_accel")) out.max_accel = x->positive();
  if (auto x = m.get("max_yaw_accel")) out.max_yaw_accel = x->positive();
  if (auto x = m.get("radius")) out.radius = x->nonNegative();
  if (auto x = m.get("model")) out.model.enabled = x->choice({"kinematic", "3dof"}) == "3dof";
  if (auto x = m.get("preset")) {
    if (!out.model.enabled) x->fail("applies to the 3-DOF model only: add model: 3dof");
    const std::vector<std::string> names = threeDofPresetNames();
    out.model.preset = x->choice(std::vector<std::string_view>(names.begin(), names.end()));
  }
}

EddyModel readEddyModel(const Value& v) {
  const std::string s = v.choice({"spiral", "literal", "lamb-oseen"});
  return s == "literal" ? EddyModel::Literal : s == "lamb-oseen" ? EddyModel::LambOseen : EddyModel::Spiral;
}

void readVariation(const Value& v, Draft& d) {
  const MapReader m = v.map({"center_jitter", "peak_speed", "period", "seed"});
  CurrentVariation var;
  if (auto x = m.get("center_jitter")) var.center_jitter = x->nonNegative();
  const Value peak = m.need("peak_speed");
  const auto range = peak.items();
  if (range.size() != 2) peak.fail("expected [lo, hi] in m/s, got " + describe(peak.node()));
  var.peak_lo = range[0].nonNegative();
  var.peak_hi = range[1].nonNegative();
  if (var.peak_lo > var.peak_hi)
    peak.fail(fmt::format("must be [lo, hi] with lo <= hi, got [{}, {}]", var.peak_lo, var.peak_hi));
  var.period = m.need("period").positive();
  if (auto x = m.get("seed")) var.seed = x->unsignedInteger();
  d.variation = var;
  d.variation_where = v.where();
}

void readCurrent(const Value& v, Draft& d, std::optional<Value>& grid) {
  const MapReader m = v.map({"eddies", "uniform", "variation", "eddy_model", "grid"});
  d.has_current = true;
  const EddyModel default_model = m.has("eddy_model") ? readEddyModel(*m.get("eddy_model")) : EddyModel::Spiral;
  if (auto list = m.get("eddies")) {
    for (const Value& item : list->items()) {
      const MapReader e = item.map({"center", "a", "core_radius", "model"});
      Eddy eddy;
      eddy.center = e.need("center").point();
      eddy.a = e.need("a").point();
      if (auto x = e.get("core_radius")) eddy.core_radius = x->nonNegative();
      eddy.model = e.has("model") ? readEddyModel(*e.get("model")) : default_model;
      d.eddies.push_back(eddy);
      d.eddy_where.push_back(item.where());
    }
  }
  if (auto x = m.get("uniform")) d.uniform = x->point();
  if (auto x = m.get("variation")) {
    readVariation(*x, d);
    if (d.eddies.empty()) x->fail("needs at least one eddy in current.eddies to vary");
    // Redrawing a peak speed scales |a| to it: that needs a finite peak (core) and a direction.
    for (std::size_t i = 0; i < d.eddies.size(); ++i) {
      const Where w{d.eddy_where[i].path + ".core_radius", d.eddy_where[i].line};
      if (!(d.eddies[i].core_radius > 0.0))
        failAt(v.ctx(), w, "must be > 0 when current.variation is given (a peak speed needs a finite core)");
      if (d.eddies[i].a == Vec2{})
        failAt(v.ctx(), Where{d.eddy_where[i].path + ".a", d.eddy_where[i].line},
               "must not be [0, 0] when current.variation is given (its peak speed cannot be scaled)");
    }
  }
  if (auto x = m.get("grid")) grid = *x;
}

Polygon readPolygon(const Value& v) {
  const auto vertices = v.items();
  if (vertices.size() < 3) v.fail(fmt::format("needs at least 3 vertices, got {}", vertices.size()));
  Polygon poly;
  for (const Value& vertex : vertices) {
    const Vec2 p = vertex.point();
    if (!poly.empty() && p == poly.back()) vertex.fail("repeats the previous vertex");
    poly.push_back(p);
  }
  if (poly.front() == poly.back())
    vertices.back().fail("repeats the first vertex (leave the outline open: the last edge is implied)");
  // Collinear first (a flat outline also "crosses itself" where its edges fold back), then
  // crossings (a bow-tie's two lobes can cancel to zero signed area), then any leftover.
  const Vec2 o = poly.front();
  const Vec2 far = *std::max_element(poly.begin(), poly.end(),
                                     [o](Vec2 a, Vec2 b) { return (a - o).squaredNorm() < (b - o).squaredNorm(); });
  const Vec2 dir = far - o;
  const bool collinear = std::all_of(poly.begin(), poly.end(),
                                     [&](Vec2 p) { return std::abs(dir.cross(p - o)) <= 1e-9 * dir.squaredNorm(); });
  if (collinear) v.fail("has zero area (its vertices lie on one line)");
  if (selfIntersecting(poly)) v.fail("outline crosses itself (a simple polygon's edges must not intersect)");
  if (polygonArea(poly) == 0.0) v.fail("has zero area");
  return poly;
}

/// A safety margin in metres: finite, >= 0 and below 100 km (a larger one is a typo).
double readMargin(const Value& v) {
  const double m = v.nonNegative();
  if (m > 1e5) v.fail("is more than 100 km; a safety margin is in metres");
  return m;
}

void readObstacles(const Value& v, Draft& d) {
  const MapReader m = v.map({"inflation", "margin", "static"});
  if (auto x = m.get("inflation")) d.s.inflation = x->atLeast(1.0);
  if (auto x = m.get("margin")) d.s.margin = readMargin(*x);
  if (auto list = m.get("static")) {
    for (const Value& item : list->items()) {
      const MapReader o = item.map({"polygon", "circle"});
      if (o.has("polygon") == o.has("circle")) item.fail("needs exactly one of polygon or circle");
      if (auto poly = o.get("polygon")) {
        d.islands.push_back(readPolygon(*poly));
        d.island_where.push_back(poly->where());
        d.island_margin.emplace_back();
      } else {
        const Value circle = *o.get("circle");
        const MapReader c = circle.map({"center", "radius"});
        const Vec2 center = c.need("center").point();
        d.islands.push_back(circlePolygon(center, c.need("radius").positive()));
        d.island_where.push_back(circle.where());
        d.island_margin.emplace_back();
      }
    }
  }
}

void readShips(const Value& v, Draft& d) {
  for (const Value& item : v.items()) {
    const MapReader m = item.map({"name", "radius", "start", "velocity", "waypoints", "speed", "ais", "ais_class"});
    Ship ship;
    const Value name = m.need("name");
    ship.name = name.text();
    if (ship.name.empty()) name.fail("must not be empty");
    ship.radius = m.need("radius").nonNegative();
    const bool constant = m.has("start") || m.has("velocity");
    const bool route = m.has("waypoints") || m.has("speed");
    if (constant && route)
      item.fail("give either start + velocity (constant velocity) or waypoints + speed (a route), not both");
    if (!constant && !route) item.fail("needs its motion: start + velocity (constant velocity) or waypoints + speed");
    if (constant) {
      constexpr std::string_view kWhy = "a constant-velocity ship needs start and velocity";
      const Vec2 start = m.need("start", kWhy).point();
      ship.track = ShipTrack::constantVelocity(start, m.need("velocity", kWhy).point());
    } else {
      constexpr std::string_view kWhy = "a ship on a route needs waypoints and speed";
      const Value list = m.need("waypoints", kWhy);
      std::vector<Vec2> points;
      for (const Value& p : list.items()) points.push_back(p.point());
      if (points.empty()) list.fail("needs at least 1 waypoint");
      ship.track = ShipTrack::waypoints(points, m.need("speed", kWhy).positive());
    }
    // Read with `sensing:` only (docs/scenario-format.md, "sensing").
    if (auto x = m.get("ais")) ship.ais = x->boolean();
    if (auto x = m.get("ais_class")) ship.ais_class = x->choice({"A", "B"}) == "B" ? AisClass::B : AisClass::A;
    d.s.ships.push_back(std::move(ship));
    d.ship_name_where.push_back(name.where());
  }
}

/// `sensing: {ais: {...}, radar: {...}, seed}` (docs/scenario-format.md, "sensing"); every key
/// optional. The upper bounds keep a run's report count and a filter's numbers sane.
SensingSpec readSensing(const Value& v) {
  const MapReader m = v.map({"ais", "radar", "seed"});
  SensingSpec s;
  if (auto x = m.get("ais")) {
    const MapReader a = x->map({"interval", "latency", "position_sigma", "velocity_sigma", "dropout"});
    if (auto i = a.get("interval")) {
      std::string why;
      if (i->node().IsScalar() && i->node().Scalar() == "auto")
        s.ais.interval.reset();
      else if (parseNumber(i->node(), why))
        s.ais.interval = i->inRange(0.1, 3600.0);
      else
        i->fail("expected a number of seconds or auto, got " + describe(i->node()));
    }
    if (auto y = a.get("latency")) s.ais.latency = y->inRange(0.0, 600.0);
    if (auto y = a.get("position_sigma")) s.ais.position_sigma = y->inRange(0.0, 1e4);
    if (auto y = a.get("velocity_sigma")) s.ais.velocity_sigma = y->inRange(0.0, 100.0);
    if (auto y = a.get("dropout")) s.ais.dropout = y->inRange(0.0, 1.0);
  }
  if (auto x = m.get("radar")) {
    const MapReader r = x->map({"range", "sweep", "position_sigma"});
    RadarSensingSpec radar;
    if (auto y = r.get("range")) radar.range = y->inRange(1.0, 1e5);
    if (auto y = r.get("sweep")) radar.sweep = y->inRange(0.1, 600.0);
    if (auto y = r.get("position_sigma")) radar.position_sigma = y->inRange(0.0, 1e4);
    s.radar = radar;
  }
  if (auto x = m.get("seed")) s.seed = x->unsignedInteger();
  return s;
}

GeoOrigin readOrigin(const Value& v) {
  const MapReader m = v.map({"lat", "lon"});
  GeoOrigin o;
  o.lat = m.need("lat").inRange(-90.0, 90.0);
  o.lon = m.need("lon").inRange(-180.0, 180.0);
  return o;
}

/// `planner:` values, each checked against its owner's declaration (sim/parameter_catalog.hpp).
void readPlanner(const Value& v, ParamValues& params) {
  const MapReader m = v.map({}, /*check_unknown=*/false);
  for (const auto& [key, value] : m.entries()) {
    const double x = value.number();
    try {
      setParameter(params, key, x);
    } catch (const InputError& e) {
      value.fail(e.problem());
    }
  }
}

/// `local_planners: {NAME: {critics: [{critic, weight}, ...]}}`: DWA planners as critic lists.
void readLocalPlanners(const Value& v, std::vector<LocalPlannerDefinition>& out) {
  const MapReader m = v.map({}, /*check_unknown=*/false);
  for (const auto& [name, value] : m.entries()) {
    if (localPlannerRegistry().find(name) != nullptr)
      value.fail("a built-in local planner has this name (known: " + joinNames(localPlannerNames()) + ")");
    LocalPlannerDefinition def{name, {}};
    const Value list = value.map({"critics"}).need("critics");
    for (const Value& item : list.items()) {
      const MapReader c = item.map({"critic", "weight"});
      const Value which = c.need("critic");
      CriticUse use{which.text(), std::nullopt};
      const CriticEntry* entry = criticRegistry().find(use.critic);
      if (entry == nullptr) {
        const std::string near = nearestName(use.critic, criticRegistry().names());
        which.fail(fmt::format("unknown critic{} (known: {})", near.empty() ? "" : "; did you mean " + near + "?",
                               joinNames(criticRegistry().names())));
      }
      if (auto w = c.get("weight")) {
        if (entry->filter) w->fail("critic '" + use.critic + "' only vetoes samples: it takes no weight");
        use.weight = w->inRange(0.0, 100.0);
      }
      def.critics.push_back(std::move(use));
    }
    if (def.critics.empty()) list.fail("needs at least one critic");
    out.push_back(std::move(def));
  }
}

/// `fleet:` (docs/scenario-format.md, "fleet"): each vessel's name, start, vessel keys merged over
/// the scenario's `vessel`, and goal. Read after `vessel` (the base) and the goal (whose tolerance
/// is a vessel goal's default).
void readFleet(const Value& v, Draft& d) {
  d.fleet_where = v.where();
  const std::vector<Value> items = v.items();
  if (items.empty()) v.fail("a fleet needs at least one vessel (leave fleet out for one vessel)");
  std::map<std::string, std::size_t> seen;
  for (const Value& item : items) {
    const MapReader m = item.map({"name", "start", "vessel", "goal"});
    FleetVessel f;
    Where name_where = item.where();
    if (auto name = m.get("name")) {
      f.name = name->text();
      if (f.name.empty()) name->fail("must not be empty");
      name_where = name->where();
    } else {
      f.name = fmt::format("V{}", d.s.fleet.size() + 1);
    }
    if (const auto [it, fresh] = seen.emplace(f.name, d.s.fleet.size()); !fresh)
      failAt(item.ctx(), name_where,
             fmt::format("duplicate vessel name \"{}\" (also fleet[{}])", f.name, it->second));
    const MapReader st = m.need("start").map({"position", "heading"});
    const Value pos = st.need("position");
    f.start.position = pos.point();
    if (auto h = st.get("heading")) {
      f.start.heading = readHeading(*h);
      f.heading_given = true;
    }
    f.vessel = d.s.vessel;
    if (auto x = m.get("vessel")) readVessel(*x, f.vessel, /*merged=*/true);
    Where goal_where = item.where();
    if (auto g = m.get("goal")) {
      const MapReader gm = g->map({"position", "tolerance"});
      const Value gp = gm.need("position");
      GoalSpec goal;
      goal.position = gp.point();
      goal.tolerance = d.s.goal.tolerance;
      if (auto t = gm.get("tolerance")) goal.tolerance = t->positive();
      f.goal = goal;
      goal_where = gp.where();
    }
    d.fleet_name_where.push_back(name_where);
    d.fleet_start_where.push_back(pos.where());
    d.fleet_goal_where.push_back(goal_where);
    d.s.fleet.push_back(std::move(f));
  }
}

/// `mission:` targets in metres, or in degrees with the scenario's origin, or from a GPX file's
/// route points (else its waypoints), names kept (docs/scenario-format.md, "mission").
void readMission(const Value& v, const Ctx& ctx, Draft& d) {
  const MapReader m = v.map({"targets", "targets_file", "order", "return_to_start", "objective"});
  MissionSpec spec;
  const bool fleet = !d.s.fleet.empty();
  if (auto x = m.get("order")) {
    spec.optimise = x->choice({"given", "optimise"}) == "optimise";
    if (fleet && !spec.optimise)
      x->fail("a fleet shares the targets out and orders each vessel's share: order: given does not apply (use optimise, or leave order out)");
  }
  if (fleet) spec.optimise = true;
  if (auto x = m.get("objective")) {
    if (!fleet) x->fail("applies to a fleet only (the allocation among several vessels): add fleet: [...] or leave objective out");
    spec.objective = x->choice({"makespan", "total"}) == "total" ? MissionObjective::Total : MissionObjective::Makespan;
  }
  if (auto x = m.get("return_to_start")) {
    if (!x->node().IsScalar() || (x->node().Scalar() != "true" && x->node().Scalar() != "false"))
      x->fail("expected true or false");
    spec.return_to_start = x->node().Scalar() == "true";
  }
  const auto list = m.get("targets");
  const auto file = m.get("targets_file");
  if (list && file) file->fail("give targets or targets_file, not both");
  if (!list && !file) v.fail("a mission needs targets (or targets_file)");
  const double default_tolerance = d.s.goal.tolerance;
  if (list) {
    for (const Value& item : list->items()) {
      const MapReader t = item.map({"name", "position", "lat", "lon", "tolerance", "dwell"});
      MissionTarget target;
      target.name = t.has("name") ? t.get("name")->text() : fmt::format("T{}", spec.targets.size() + 1);
      if (target.name.empty()) t.get("name")->fail("must not be empty");
      const auto pos = t.get("position");
      const auto lat = t.get("lat"), lon = t.get("lon");
      if (pos && (lat || lon)) pos->fail("give position or lat/lon, not both");
      if (pos) {
        target.position = pos->point();
        d.target_where.push_back(pos->where());
      } else {
        if (!lat || !lon) item.fail("needs position: [x, y], or lat and lon");
        if (!d.s.origin) lat->fail("latitude/longitude need the scenario's origin: {lat, lon}");
        target.position = LocalProjection(*d.s.origin).toLocal({lat->inRange(-90, 90), lon->inRange(-180, 180)});
        d.target_where.push_back(lat->where());
      }
      target.tolerance = t.has("tolerance") ? t.get("tolerance")->positive() : default_tolerance;
      if (auto x = t.get("dwell")) target.dwell = x->nonNegative();
      spec.targets.push_back(std::move(target));
    }
  } else {
    if (!d.s.origin) file->fail("a GPX file's stations are latitude/longitude: the scenario needs origin: {lat, lon}");
    fs::path path = file->text();
    if (path.is_relative()) path = ctx.base_dir / path;  // as every file a scenario names
    std::vector<NamedPosition> stations;
    try {
      stations = readGpxStations(path);
    } catch (const InputError& e) {
      file->fail(e.what());
    }
    const LocalProjection proj(*d.s.origin);
    for (const NamedPosition& st : stations) {
      spec.targets.push_back({st.name, proj.toLocal(st.position), default_tolerance, 0.0});
      d.target_where.push_back(Where{file->path() + " (" + st.name + ")", file->where().line});
    }
  }
  if (spec.targets.empty()) v.fail("a mission needs at least one target");
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < spec.targets.size(); ++i)
    if (!seen.emplace(spec.targets[i].name, i).second)
      failAt(ctx, d.target_where[i], fmt::format("duplicate target name \"{}\"", spec.targets[i].name));
  if (spec.return_to_start && d.has_goal && !fleet)
    failAt(ctx, d.goal_where, "with mission.return_to_start: true the voyage ends at the start: leave goal out");
  if (spec.return_to_start)
    for (std::size_t i = 0; i < d.s.fleet.size(); ++i)
      if (d.s.fleet[i].goal)
        failAt(ctx, d.fleet_goal_where[i],
               "with mission.return_to_start: true every vessel ends back at its own start: leave the vessel's goal out");
  d.s.mission = std::move(spec);
}

// ---------------------------------------------------------------------------------------------
// 4. REAL-DATA HOOK: the one place where gridded currents (`current.grid`), coastlines
// (`coastlines`) and AIS tracks (`ais`) enter a scenario. It runs after every other section
// has been read (so `d.s.origin` is known for lat/lon data) and before the cross-checks (so
// coastline islands are inflated and tested against start/goal, and AIS ship names are
// checked for duplicates). Each source feeds the draft:
//   - current.grid: the field goes onto d.extra_currents (it is summed with the eddies);
//   - coastlines:   polygons onto d.islands with their Where onto d.island_where;
//   - ais:          ships onto d.s.ships with their Where onto d.ship_name_where.
// File names resolve against ctx.base_dir (the scenario's own folder).
// ---------------------------------------------------------------------------------------------
struct RealDataKeys {
  std::optional<Value> grid, coastlines, ais;
};

// The keys and their rules are in docs/real-data.md; the readers do the work and throw
// InputError naming the data file, which is re-thrown here with the scenario's key path.
fs::path dataFile(const Ctx& ctx, const Value& v) {
  const fs::path p = v.text();
  return p.is_absolute() ? p : ctx.base_dir / p;
}

std::optional<UtcSeconds> readStartTime(const MapReader& m) {
  const auto x = m.get("start_time");
  if (!x) return std::nullopt;
  const auto t = parseUtcTime(x->text());
  if (!t) x->fail("expected a UTC time such as \"2024-01-01T06:00:00Z\", got " + describe(x->node()));
  return t;
}

template <class Read>
auto readData(const Value& where, Read&& read) {
  try {
    return read();
  } catch (const std::exception& e) {
    where.fail(e.what());
  }
}

void loadRealData(const RealDataKeys& keys, const Ctx& ctx, Draft& d) {
  std::optional<LocalProjection> proj;
  if (d.s.origin) proj.emplace(*d.s.origin);
  // One clock for all sources: current.grid.start_time, else ais.start_time, else the grid's
  // first time step, else the earliest AIS report.
  std::optional<MapReader> grid, ais;
  if (keys.grid) grid = keys.grid->map({"file", "u", "v", "time", "depth", "lon", "lat", "x", "y", "start_time"});
  if (keys.ais) ais = keys.ais->map({"file", "start_time", "max_ships", "radius"});
  const auto grid_start = grid ? readStartTime(*grid) : std::nullopt;
  const auto ais_start = ais ? readStartTime(*ais) : std::nullopt;
  if (grid_start && ais_start && *grid_start != *ais_start)
    ais->get("start_time")->fail("differs from current.grid.start_time: the scenario has one clock; give it once");
  std::optional<UtcSeconds> start = grid_start ? grid_start : ais_start;

  if (grid) {
    NetcdfCurrentOptions o;
    const std::pair<const char*, std::string*> names[] = {{"u", &o.u},     {"v", &o.v},     {"time", &o.time},
                                                          {"lon", &o.lon}, {"lat", &o.lat}, {"x", &o.x},
                                                          {"y", &o.y}};
    for (const auto& [key, out] : names)
      if (auto x = grid->get(key)) *out = x->text();
    if (auto x = grid->get("depth")) {  // a number: metres; text: the depth variable's name
      std::string why;
      if (const auto metres = parseNumber(x->node(), why)) o.depth_m = std::abs(*metres);
      else o.depth = x->text();
    }
    o.start_time = start;
    const fs::path file = dataFile(ctx, grid->need("file"));
    const NetcdfCurrent cur = readData(*keys.grid, [&] { return readNetcdfCurrent(file, o, proj, d.s.bounds); });
    d.extra_currents.push_back(cur.field);
    if (cur.start_time) start = cur.start_time;
    d.s.notes.insert(d.s.notes.end(), cur.notes.begin(), cur.notes.end());
  }

  if (keys.coastlines) {
    for (const Value& item : keys.coastlines->items()) {
      const MapReader m = item.map({"file", "gshhg", "levels", "tolerance", "layer", "units", "fallback", "margin"});
      const std::optional<double> margin = m.has("margin") ? std::optional<double>(readMargin(*m.get("margin"))) : std::nullopt;
      CoastlineOptions o;
      if (auto x = m.get("tolerance")) o.tolerance = x->nonNegative();
      const auto add = [&](const Coastline& c) {
        for (std::size_t k = 0; k < c.land.size(); ++k) {
          d.islands.push_back(c.land[k]);
          d.island_where.push_back(Where{fmt::format("{} polygon {}", item.path(), k), item.where().line});
          d.island_margin.push_back(margin);
        }
        d.s.notes.insert(d.s.notes.end(), c.notes.begin(), c.notes.end());
      };
      if (auto g = m.get("gshhg")) {
        if (m.has("file")) item.fail("give either file: or gshhg:, not both");
        for (const char* key : {"layer", "units", "fallback"})
          if (auto x = m.get(key)) x->fail(fmt::format("does not apply to gshhg: (GSHHG is longitude/latitude, one dataset)"));
        if (!proj) g->fail("GSHHG is longitude/latitude: the scenario needs origin: {lat, lon}");
        const std::string resolution = g->choice({"full", "high", "intermediate", "low", "crude"});
        int max_level = 1;
        if (auto lv = m.get("levels")) {
          // Levels nest (a lake is inside land, an island inside a lake): only 1..k make sense.
          const std::vector<Value> items = lv->items();
          if (items.empty()) lv->fail("needs at least level 1");
          for (std::size_t k = 0; k < items.size(); ++k) {
            const auto level = items[k].unsignedInteger();
            if (level != k + 1)
              items[k].fail(fmt::format("levels nest (1 land, 2 lakes, 3 islands in lakes, 4 ponds): give 1 to k in order, "
                                        "e.g. [1, 2]; {} here is out of place",
                                        level));
          }
          max_level = static_cast<int>(items.size());
          if (max_level > 4) items[4].fail("GSHHG has levels 1 to 4");
        }
        const GshhgRequest request = *gshhgRequest(resolution, max_level);
        add(readData(item, [&] { return readGshhgCoastline(request, d.s.bounds, *proj, o); }));
        continue;
      }
      if (auto lv = m.get("levels")) lv->fail("applies to gshhg: only");
      if (auto x = m.get("layer")) o.layer = x->text();
      if (auto x = m.get("units")) {
        const std::string u = x->choice({"auto", "degrees", "metres"});
        o.units = u == "degrees" ? CoordinateUnits::Degrees : u == "metres" ? CoordinateUnits::Metres : CoordinateUnits::Auto;
      }
      fs::path file = dataFile(ctx, m.need("file"));
      if (!fs::exists(file) && m.has("fallback")) {
        d.s.notes.push_back(fmt::format("{}: {} not found; using the fallback", item.path(), file.string()));
        file = dataFile(ctx, *m.get("fallback"));
      }
      add(readData(item, [&] { return readCoastline(file, d.s.bounds, proj, o); }));
    }
  }

  if (ais) {
    if (!proj) keys.ais->fail("AIS positions are latitude/longitude: the scenario needs origin: {lat, lon}");
    AisOptions o;
    o.start_time = start;
    if (auto x = ais->get("max_ships")) o.max_ships = static_cast<std::size_t>(x->unsignedInteger());
    if (auto x = ais->get("radius")) o.default_radius = x->positive();
    const fs::path file = dataFile(ctx, ais->need("file"));
    AisTraffic t = readData(*keys.ais, [&] { return readAis(file, *proj, d.s.bounds, o); });
    start = t.start_time;
    for (Ship& ship : t.ships) {
      d.s.ships.push_back(std::move(ship));
      d.ship_name_where.push_back(keys.ais->where());
    }
    d.s.notes.insert(d.s.notes.end(), t.notes.begin(), t.notes.end());
  }
  d.s.start_utc = start;
}

// ---------------------------------------------------------------------------------------------
// 5. Assembly and cross-checks.
// ---------------------------------------------------------------------------------------------

std::shared_ptr<const CurrentField> buildCurrent(const Draft& d) {
  std::shared_ptr<const CurrentField> base;
  if (d.variation)
    base = std::make_shared<TimeVaryingEddyField>(d.eddies, d.uniform, *d.variation);
  else if (d.has_current)
    base = std::make_shared<EddyField>(d.eddies, d.uniform);
  else
    base = std::make_shared<UniformField>(Vec2{0.0, 0.0});
  if (d.extra_currents.empty()) return base;
  std::vector<std::shared_ptr<const CurrentField>> parts{base};
  parts.insert(parts.end(), d.extra_currents.begin(), d.extra_currents.end());
  return std::make_shared<SumField>(std::move(parts));
}

void checkPlacement(const Ctx& ctx, const Draft& d, Vec2 p, const Where& where) {
  std::string problem = d.s.placementProblem(p);
  if (problem.empty()) return;
  const int island = d.s.inflated_islands.containing(p);
  if (island >= 0 && static_cast<std::size_t>(island) < d.island_where.size())
    problem += " from " + d.island_where[static_cast<std::size_t>(island)].path;
  failAt(ctx, where, problem);
}

/// The fleet's cross-checks (names against ships, something to sail) and its defaults: a heading
/// not given is the bearing of the vessel's goal (of the nearest target without one; the fleet
/// code re-aims it at the first target of its share), and a scenario without its own start
/// (goal) takes the first vessel's.
void finishFleet(const Ctx& ctx, Draft& d) {
  Scenario& s = d.s;
  if (s.fleet.empty()) return;
  for (std::size_t i = 0; i < s.fleet.size(); ++i) {
    FleetVessel& f = s.fleet[i];
    for (const Ship& ship : s.ships)
      if (ship.name == f.name)
        failAt(ctx, d.fleet_name_where[i],
               fmt::format("\"{}\" is also a ship's name: to each vessel the others are traffic, so names must differ", f.name));
    if (!f.goal && !s.mission)
      failAt(ctx, d.fleet_start_where[i],
             fmt::format("fleet vessel \"{}\" has no goal and the scenario no mission: it would have nothing to sail "
                         "(give it a goal, or add mission.targets to share)", f.name));
    if (!f.heading_given) {
      std::optional<Vec2> aim;
      if (f.goal) aim = f.goal->position;
      else if (s.mission && !s.mission->return_to_start) {
        for (const MissionTarget& t : s.mission->targets)
          if (!aim || distance(t.position, f.start.position) < distance(*aim, f.start.position)) aim = t.position;
      } else if (s.mission) {
        aim = s.mission->targets.front().position;
      }
      f.start.heading = aim && distance(*aim, f.start.position) > 0.0 ? (*aim - f.start.position).angle() : 0.0;
    }
  }
  if (!d.has_start) s.start = s.fleet.front().start;
  if (!d.has_goal) {
    s.goal.position = s.fleet.front().goal ? s.fleet.front().goal->position : s.fleet.front().start.position;
    if (s.fleet.front().goal) s.goal.tolerance = s.fleet.front().goal->tolerance;
  }
  if (d.has_start || d.has_goal)
    s.notes.push_back("fleet: the scenario's own start/goal are not sailed; each vessel sails from its fleet[i].start "
                      "to its fleet[i].goal (or its last target)");
}

Scenario finish(Draft& d, const Ctx& ctx) {
  Scenario& s = d.s;
  s.current = buildCurrent(d);
  std::vector<double> margins;
  const bool any_margin = s.margin > 0.0 || std::any_of(d.island_margin.begin(), d.island_margin.end(),
                                                        [](const auto& m) { return m && *m > 0.0; });
  if (any_margin)
    for (const auto& m : d.island_margin) margins.push_back(m.value_or(s.margin));
  s.setIslands(d.islands, s.inflation, std::move(margins));
  if (d.has_start) checkPlacement(ctx, d, s.start.position, d.start_where);
  if (d.has_goal || s.fleet.empty()) checkPlacement(ctx, d, s.goal.position, d.goal_where);
  for (std::size_t i = 0; i < s.fleet.size(); ++i) {
    checkPlacement(ctx, d, s.fleet[i].start.position, d.fleet_start_where[i]);
    if (s.fleet[i].goal) checkPlacement(ctx, d, s.fleet[i].goal->position, d.fleet_goal_where[i]);
  }
  if (s.mission)
    for (std::size_t i = 0; i < s.mission->targets.size(); ++i)
      checkPlacement(ctx, d, s.mission->targets[i].position, d.target_where[i]);
  // Without a heading, the bearing of the first point to make for (the first listed target of a
  // mission; the goal otherwise).
  const Vec2 first = s.mission ? s.mission->targets.front().position : s.goal.position;
  s.start.heading = d.start_heading ? *d.start_heading : (first - s.start.position).angle();
  std::map<std::string, std::size_t> first_with_name;
  for (std::size_t i = 0; i < s.ships.size(); ++i) {
    const auto [it, fresh] = first_with_name.emplace(s.ships[i].name, i);
    if (!fresh)
      failAt(ctx, d.ship_name_where[i],
             fmt::format("duplicate ship name \"{}\" (also at {})", s.ships[i].name, d.ship_name_where[it->second].path));
  }
  finishFleet(ctx, d);
  return std::move(s);
}

Scenario readScenario(const YAML::Node& root_node, const Ctx& ctx) {
  const Value root(ctx, root_node, Where{"", -1});
  if (!root_node.IsMap()) root.fail("expected a mapping of scenario keys at the top level, got " + describe(root_node));
  const MapReader m = root.map({"format", "name", "description", "bounds", "start", "goal", "vessel", "current",
                                "obstacles", "ships", "origin", "planner", "local_planners", "mission", "coastlines", "ais",
                                "sensing", "fleet"},
                               /*check_unknown=*/false);
  // The format comes first: a newer file's keys are unknown to us because of its format.
  const Value format = m.need("format");
  const double f = format.number();
  if (f != 1.0) format.fail(fmt::format("unsupported format {} (this usvplan reads format 1)", f));
  m.rejectUnknown();

  Draft d;
  d.s.format = 1;
  d.s.file = ctx.file;
  d.s.name = m.has("name") ? m.get("name")->text() : fs::path(ctx.file).stem().string();
  if (auto x = m.get("description")) d.s.description = x->text();
  d.s.bounds = readBounds(m.need("bounds"));
  // With a fleet each vessel has its own start and goal: the scenario's may be left out.
  const auto fleet = m.get("fleet");
  if (auto st = m.get("start")) {
    readStart(*st, d);
    d.has_start = true;
  } else if (!fleet) {
    (void)m.need("start");
  }
  // The goal may be left out when the mission returns to the start (checked in readMission).
  const auto mission = m.get("mission");
  const bool returns = mission && mission->node().IsMap() && mission->node()["return_to_start"] &&
                       mission->node()["return_to_start"].IsScalar() &&
                       mission->node()["return_to_start"].Scalar() == "true";
  if (auto g = m.get("goal")) {
    readGoal(*g, d);
    d.has_goal = true;
  } else if (!returns && !fleet) {
    (void)m.need("goal");
  } else {
    d.s.goal.position = d.s.start.position;
    d.goal_where = d.start_where;
  }
  readVessel(m.need("vessel"), d.s.vessel);
  if (fleet) readFleet(*fleet, d);
  RealDataKeys real;
  if (auto x = m.get("current")) readCurrent(*x, d, real.grid);
  if (auto x = m.get("obstacles")) readObstacles(*x, d);
  if (auto x = m.get("ships")) readShips(*x, d);
  if (auto x = m.get("origin")) d.s.origin = readOrigin(*x);
  if (auto x = m.get("sensing")) d.s.sensing = readSensing(*x);
  if (auto x = m.get("planner")) readPlanner(*x, d.s.params);
  if (auto x = m.get("local_planners")) readLocalPlanners(*x, d.s.local_planners);
  if (mission) readMission(*mission, ctx, d);
  real.coastlines = m.get("coastlines");
  real.ais = m.get("ais");
  loadRealData(real, ctx, d);
  return finish(d, ctx);
}

/// Counts the events of a parse and nothing else.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// Documents in the text: 0, 1, or 2 for "more than one". Not YAML::LoadAll: yaml-cpp 0.7
/// loops forever on a stray top-level ',' (jbeder/yaml-cpp#1040, fixed upstream by PR #1319),
/// because the parser reports a new empty document without consuming the token. A document
/// that starts where the previous one started is that stuck token: a syntax error.
std::size_t countDocuments(const std::string& yaml, const Ctx& ctx) {
  std::istringstream in(yaml);
  YAML::Parser parser(in);
  DocumentStarts events;
  while (events.starts.size() < 3 && parser.HandleNextDocument(events)) {
    const auto& m = events.starts;
    if (m.size() < 2 || m[m.size() - 1].pos != m[m.size() - 2].pos) continue;
    const auto at = static_cast<std::size_t>(m.back().pos);
    failFile(ctx, fmt::format("YAML syntax error at line {}, column {}: unexpected '{}' outside brackets",
                              m.back().line + 1, m.back().column + 1, at < yaml.size() ? yaml[at] : '?'));
  }
  if (events.starts.size() == 3) return 2;
  return std::min<std::size_t>(events.starts.size(), 2);
}

}  // namespace

const char* eddyModelName(EddyModel model) {
  switch (model) {
    case EddyModel::Literal: return "literal";
    case EddyModel::LambOseen: return "lamb-oseen";
    case EddyModel::Spiral: break;
  }
  return "spiral";
}

Scenario loadScenarioFromString(const std::string& yaml, const std::filesystem::path& base_dir,
                                const std::string& display_name) {
  const Ctx ctx{display_name, base_dir};
  prescan(yaml, ctx);
  YAML::Node root;
  try {
    if (const std::size_t docs = countDocuments(yaml, ctx); docs == 0) failFile(ctx, "empty file (no YAML document in it)");
    else if (docs > 1) failFile(ctx, "holds more than one YAML document (---); a scenario is exactly one");
    root = YAML::Load(yaml);  // one document: Load parses only the first
  } catch (const YAML::Exception& e) {
    if (e.mark.is_null()) failFile(ctx, "YAML error: " + e.msg);
    failFile(ctx, fmt::format("YAML syntax error at line {}, column {}: {}", e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  return readScenario(root, ctx);
}

Scenario loadScenario(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (ec || !fs::exists(status)) throw InputError(name, "", "cannot open: no such file");
  if (!fs::is_regular_file(status)) throw InputError(name, "", "cannot open: not a regular file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (!ec && size > kMaxScenarioBytes)
    throw InputError(name, "", fmt::format("file of {} bytes is too large for a scenario (limit {})", size, kMaxScenarioBytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, "", "cannot open: permission denied or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(name, "", "read error");
  const fs::path base = file.has_parent_path() ? file.parent_path() : fs::path(".");
  return loadScenarioFromString(text.str(), base, name);
}

}  // namespace usvplan
