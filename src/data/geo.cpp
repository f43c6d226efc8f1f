#include "usvplan/data/geo.hpp"

#include <proj.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <mutex>

#include <fmt/format.h>

#include "usvplan/core/civil_date.hpp"
#include "usvplan/core/error.hpp"

namespace usvplan {

struct LocalProjection::Impl {
  PJ_CONTEXT* ctx{nullptr};
  PJ* pj{nullptr};
  mutable std::mutex mutex;

  explicit Impl(const std::string& definition) {
    ctx = proj_context_create();
    // Only a +proj string is needed: no database or grid files, so nothing is looked up on disk.
    pj = proj_create(ctx, definition.c_str());
    if (pj == nullptr) {
      const std::string why = proj_context_errno_string(ctx, proj_context_errno(ctx));
      proj_context_destroy(ctx);
      throw Error(fmt::format("PROJ refused the projection '{}': {}", definition, why));
    }
  }
  ~Impl() {
    proj_destroy(pj);
    proj_context_destroy(ctx);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Callers hold `mutex`. A +proj operation takes and gives geographic coordinates in radians.
  Vec2 forward(LatLon g) const {
    const PJ_COORD in = proj_coord(proj_torad(g.lon), proj_torad(g.lat), 0, 0);
    const PJ_COORD out = proj_trans(pj, PJ_FWD, in);
    return {out.xy.x, out.xy.y};
  }
  LatLon inverse(Vec2 p) const {
    const PJ_COORD out = proj_trans(pj, PJ_INV, proj_coord(p.x, p.y, 0, 0));
    return {proj_todeg(out.lp.phi), proj_todeg(out.lp.lam)};
  }
};

namespace {

std::string projDefinition(GeoOrigin o, ProjectionKind kind) {
  if (!std::isfinite(o.lat) || !std::isfinite(o.lon) || std::abs(o.lat) > 90.0)
    throw Error(fmt::format("origin ({}, {}) is not a latitude/longitude", o.lat, o.lon));
  const char* proj = kind == ProjectionKind::TransverseMercator ? "tmerc" : "aeqd";
  return fmt::format("+proj={} +lat_0={:.10f} +lon_0={:.10f} +x_0=0 +y_0=0 +ellps=WGS84 +units=m", proj, o.lat,
                     o.lon);
}

double wrapLongitude(double lon) {
  double w = std::fmod(lon + 180.0, 360.0);
  if (w <= 0.0) w += 360.0;
  return w - 180.0;
}

}  // namespace

LocalProjection::LocalProjection(GeoOrigin origin, ProjectionKind kind)
    : origin_(origin), kind_(kind), definition_(projDefinition(origin, kind)),
      impl_(std::make_unique<Impl>(definition_)) {}
LocalProjection::~LocalProjection() = default;
LocalProjection::LocalProjection(const LocalProjection& other)
    : origin_(other.origin_), kind_(other.kind_), definition_(other.definition_),
      impl_(std::make_unique<Impl>(definition_)) {}
LocalProjection& LocalProjection::operator=(const LocalProjection& other) {
  if (this != &other) *this = LocalProjection(other);
  return *this;
}
LocalProjection::LocalProjection(LocalProjection&&) noexcept = default;
LocalProjection& LocalProjection::operator=(LocalProjection&&) noexcept = default;

Vec2 LocalProjection::toLocal(LatLon g) const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->forward({g.lat, wrapLongitude(g.lon - origin_.lon) + origin_.lon});
}

std::vector<Vec2> LocalProjection::toLocal(const std::vector<LatLon>& g) const {
  std::vector<Vec2> out;
  out.reserve(g.size());
  const std::lock_guard lock(impl_->mutex);
  for (const LatLon& q : g) out.push_back(impl_->forward({q.lat, wrapLongitude(q.lon - origin_.lon) + origin_.lon}));
  return out;
}

LatLon LocalProjection::toLatLon(Vec2 p) const {
  const std::lock_guard lock(impl_->mutex);
  LatLon g = impl_->inverse(p);
  g.lon = wrapLongitude(g.lon);
  return g;
}

std::vector<LatLon> LocalProjection::toLatLon(const std::vector<Vec2>& p) const {
  std::vector<LatLon> out;
  out.reserve(p.size());
  const std::lock_guard lock(impl_->mutex);
  for (const Vec2& q : p) {
    LatLon g = impl_->inverse(q);
    g.lon = wrapLongitude(g.lon);
    out.push_back(g);
  }
  return out;
}

double LocalProjection::eastAngle(Vec2 p) const {
  const std::lock_guard lock(impl_->mutex);
  const LatLon g = impl_->inverse(p);
  constexpr double kStep = 1e-4;  // degrees of longitude: ~10 m, far below the field's scale
  const Vec2 east = impl_->forward({g.lat, g.lon + kStep}) - impl_->forward({g.lat, g.lon - kStep});
  return east.angle();
}

LatLon toLatLon(const GeoOrigin& origin, Vec2 p) { return LocalProjection(origin).toLatLon(p); }

// ---------------------------------------------------------------------------------------------
// Time

namespace {

bool leap(long long y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }
unsigned daysInMonth(long long y, unsigned m) {
  static constexpr unsigned kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : kDays[m - 1];
}

// A tiny cursor over the text: reads fixed-width digit groups and separators.
struct Cursor {
  const std::string& s;
  std::size_t i{0};
  bool done() const { return i >= s.size(); }
  bool digits(int minimum, int maximum, long long& out) {
    const std::size_t start = i;
    out = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) && static_cast<int>(i - start) < maximum)
      out = out * 10 + (s[i++] - '0');
    return static_cast<int>(i - start) >= minimum;
  }
  bool take(char c) {
    if (i < s.size() && s[i] == c) {
      ++i;
      return true;
    }
    return false;
  }
};

std::string trimmed(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

}  // namespace

std::optional<UtcSeconds> parseUtcTime(const std::string& raw) {
  const std::string text = trimmed(raw);
  Cursor c{text};
  long long y = 0, mo = 0, d = 0, h = 0, mi = 0, se = 0;
  const bool negative_year = c.take('-');
  if (!c.digits(1, 6, y)) return std::nullopt;
  if (negative_year) y = -y;
  const char sep = c.done() ? '\0' : text[c.i];
  if (sep != '-' && sep != '/') return std::nullopt;
  ++c.i;
  if (!c.digits(1, 2, mo) || !c.take(sep) || !c.digits(1, 2, d)) return std::nullopt;
  if (mo < 1 || mo > 12 || d < 1 || d > static_cast<long long>(daysInMonth(y, static_cast<unsigned>(mo))))
    return std::nullopt;
  double fraction = 0.0;
  double offset = 0.0;
  if (!c.done()) {
    if (!c.take('T') && !c.take(' ')) return std::nullopt;
    while (c.take(' ')) {}
    if (!c.digits(1, 2, h) || !c.take(':') || !c.digits(1, 2, mi)) return std::nullopt;
    if (c.take(':')) {
      if (!c.digits(1, 2, se)) return std::nullopt;
      if (c.take('.')) {
        const std::size_t start = c.i;
        long long f = 0;
        if (!c.digits(1, 9, f)) return std::nullopt;
        fraction = static_cast<double>(f) / std::pow(10.0, static_cast<double>(c.i - start));
      }
    }
    if (h > 24 || mi > 59 || se > 60 || (h == 24 && (mi > 0 || se > 0))) return std::nullopt;
    while (c.take(' ')) {}
    if (c.take('Z') || c.take('z')) {
    } else if (!c.done() && (text[c.i] == '+' || text[c.i] == '-')) {
      const double sign = text[c.i++] == '-' ? -1.0 : 1.0;
      long long oh = 0, om = 0;
      if (!c.digits(2, 2, oh)) return std::nullopt;
      c.take(':');
      if (!c.done() && !c.digits(2, 2, om)) return std::nullopt;
      if (oh > 23 || om > 59) return std::nullopt;
      offset = sign * static_cast<double>(oh * 3600 + om * 60);
    } else if (c.take('U') && c.take('T') && c.take('C')) {
    }
    if (!c.done()) return std::nullopt;
  }
  const long long days = daysFromCivil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d));
  return static_cast<double>(days * 86400 + h * 3600 + mi * 60 + se) + fraction - offset;
}

std::string formatUtcTime(UtcSeconds t) {
  // Beyond about +-9999 years (or NaN) there is no calendar date to print, and the casts below
  // would overflow (found by fuzz_netcdf: a time axis at 5e251 s).
  if (!(std::abs(t) < 3.0e11)) return fmt::format("{:g} s from 1970-01-01T00:00:00Z", t);
  const double whole = std::floor(t);
  const long long secs = static_cast<long long>(whole);
  const long long ms = static_cast<long long>(std::llround((t - whole) * 1000.0));
  long long days = secs / 86400, rem = secs % 86400;
  if (rem < 0) {
    rem += 86400;
    --days;
  }
  const CivilDate c = civilFromDays(days);
  std::string out = fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}", c.year, c.month, c.day, rem / 3600, rem / 60 % 60,
                                rem % 60);
  if (ms > 0 && ms < 1000) out += fmt::format(".{:03d}", ms);
  return out + "Z";
}

std::optional<CfTimeUnits> parseCfTimeUnits(const std::string& units) {
  std::string text = trimmed(units);
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
  const std::size_t since = lower.find(" since ");
  if (since == std::string::npos) return std::nullopt;
  const std::string unit = trimmed(lower.substr(0, since));
  double per = 0.0;
  if (unit == "seconds" || unit == "second" || unit == "secs" || unit == "sec" || unit == "s") per = 1.0;
  else if (unit == "minutes" || unit == "minute" || unit == "mins" || unit == "min") per = 60.0;
  else if (unit == "hours" || unit == "hour" || unit == "hrs" || unit == "hr" || unit == "h") per = 3600.0;
  else if (unit == "days" || unit == "day" || unit == "d") per = 86400.0;
  else return std::nullopt;
  const auto reference = parseUtcTime(text.substr(since + 7));
  if (!reference) return std::nullopt;
  return CfTimeUnits{per, *reference};
}

}  // namespace usvplan
