#include "usvplan/data/ais_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"

namespace usvplan {
namespace {

constexpr double kKnot = 1852.0 / 3600.0;  // m/s

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// One CSV record (RFC 4180: quoted fields may hold commas, doubled quotes, line breaks).
/// Returns false at the end of the input. `line` counts physical lines read.
bool readRecord(std::istream& in, std::vector<std::string>& fields, std::size_t& line) {
  fields.clear();
  std::string field;
  bool quoted = false, any = false;
  char c = 0;
  while (in.get(c)) {
    any = true;
    if (quoted) {
      if (c == '"') {
        if (in.peek() == '"') field += static_cast<char>(in.get());
        else quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') quoted = true;
    else if (c == ',') fields.push_back(std::move(field)), field.clear();
    else if (c == '\n') break;
    else if (c != '\r') field += c;
  }
  if (!any) return false;
  ++line;
  fields.push_back(std::move(field));
  return true;
}

struct Report {
  UtcSeconds time;
  LatLon where;
  Vec2 local;  // `where` projected
  std::optional<double> sog, cog;  // m/s; compass degrees
  std::size_t line;
};

struct Failer {
  const std::string& file;
  [[noreturn]] void operator()(const std::string& where, const std::string& what) const {
    throw InputError(file, where, what);
  }
};

struct Vessel {
  std::string mmsi, name;
  std::optional<double> length;
  std::vector<Report> reports;
  std::size_t inside{0};
};

}  // namespace

AisTraffic readAis(const std::filesystem::path& file, const LocalProjection& projection, const Bounds& bounds,
                   const AisOptions& options) {
  const std::string name = file.string();
  const Failer fail{name};
  if (!std::filesystem::exists(file)) fail("", "file not found");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("", "cannot be read");

  std::vector<std::string> header;
  std::size_t line = 0;
  if (!readRecord(in, header, line)) fail("", "is empty: expected a header line MMSI,BaseDateTime,LAT,LON,...");
  if (!header.empty() && header[0].rfind("\xEF\xBB\xBF", 0) == 0) header[0].erase(0, 3);  // UTF-8 byte-order mark
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column.emplace(lower(trim(header[i])), i);
  auto find = [&](const char* key) -> std::optional<std::size_t> {
    auto it = column.find(lower(key));
    return it == column.end() ? std::nullopt : std::optional<std::size_t>(it->second);
  };
  std::size_t required[4] = {};
  const char* required_names[4] = {"MMSI", "BaseDateTime", "LAT", "LON"};
  for (int k = 0; k < 4; ++k) {
    const auto c = find(required_names[k]);
    if (!c) {
      std::vector<std::string> have;
      for (const auto& h : header) have.push_back(trim(h));
      fail("line 1", fmt::format("missing column '{}' (the header has: {})", required_names[k], fmt::join(have, ", ")));
    }
    required[k] = *c;
  }
  const auto c_sog = find("SOG"), c_cog = find("COG"), c_name = find("VesselName"), c_length = find("Length");

  auto number = [&](const std::string& text, const char* col, std::size_t at) -> std::optional<double> {
    const std::string t = trim(text);
    if (t.empty()) return std::nullopt;
    double v = 0.0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v))
      fail(fmt::format("line {}", at), fmt::format("{} '{}' is not a number", col, t));
    return v;
  };

  std::map<std::string, Vessel> vessels;
  std::size_t rows = 0, no_position = 0, unprojectable = 0;
  std::vector<std::string> f;
  while (readRecord(in, f, line)) {
    if (f.size() == 1 && trim(f[0]).empty()) continue;  // blank line
    ++rows;
    if (f.size() < header.size())
      fail(fmt::format("line {}", line), fmt::format("has {} fields, the header {}", f.size(), header.size()));
    const std::string mmsi = trim(f[required[0]]);
    if (mmsi.empty() || !std::all_of(mmsi.begin(), mmsi.end(), [](unsigned char ch) { return std::isdigit(ch); }))
      fail(fmt::format("line {}", line), fmt::format("MMSI '{}' is not a number", mmsi));
    const auto when = parseUtcTime(f[required[1]]);
    if (!when) fail(fmt::format("line {}", line), fmt::format("BaseDateTime '{}' is not a time", trim(f[required[1]])));
    const auto lat = number(f[required[2]], "LAT", line), lon = number(f[required[3]], "LON", line);
    // LAT 91 / LON 181 are AIS's "not available".
    if (!lat || !lon || std::abs(*lat) > 90.0 || std::abs(*lon) > 180.0) {
      ++no_position;
      continue;
    }
    Report r{*when, {*lat, *lon}, projection.toLocal({*lat, *lon}), std::nullopt, std::nullopt, line};
    // A position beyond the local projection's domain (a transverse Mercator 90 deg of longitude
    // away) has no local coordinates: PROJ answers infinity, and the ship's track would be
    // infinite (found by fuzz_ais, with the glitch filter off).
    if (!r.local.finite()) {
      ++unprojectable;
      continue;
    }
    if (c_sog)
      if (auto s = number(f[*c_sog], "SOG", line); s && *s >= 0.0 && *s < 102.25) r.sog = *s * kKnot;  // 102.3 = n/a
    if (c_cog)
      if (auto c = number(f[*c_cog], "COG", line); c && *c >= 0.0 && *c < 360.0) r.cog = *c;  // 360 = n/a
    Vessel& v = vessels[mmsi];
    v.mmsi = mmsi;
    if (c_name && v.name.empty()) v.name = trim(f[*c_name]);
    if (c_length && !v.length)
      if (auto l = number(f[*c_length], "Length", line); l && *l > 0.0) v.length = *l;
    v.reports.push_back(r);
  }
  if (rows == 0) fail("", "has a header but no reports");

  AisTraffic out;
  std::size_t duplicates = 0, glitches = 0, outside = 0;
  std::vector<Vessel*> kept;
  for (auto& [mmsi, v] : vessels) {
    std::stable_sort(v.reports.begin(), v.reports.end(), [](const Report& a, const Report& b) { return a.time < b.time; });
    std::vector<Report> clean;
    for (const Report& r : v.reports) {
      if (!clean.empty() && r.time == clean.back().time) {
        ++duplicates;  // two reports at one instant: keep the first in the file
        continue;
      }
      if (!clean.empty() && options.max_speed > 0.0) {
        const double d = distance(r.local, clean.back().local);
        if (d / (r.time - clean.back().time) > options.max_speed) {
          ++glitches;
          continue;
        }
      }
      clean.push_back(r);
    }
    v.reports = std::move(clean);
    for (const Report& r : v.reports) v.inside += bounds.contains(r.local);
    if (v.inside == 0) {
      ++outside;
      continue;
    }
    kept.push_back(&v);
  }
  // Most reports inside the bounds first, ties to the smaller MMSI (numerically).
  std::stable_sort(kept.begin(), kept.end(), [](const Vessel* a, const Vessel* b) {
    if (a->inside != b->inside) return a->inside > b->inside;
    if (a->mmsi.size() != b->mmsi.size()) return a->mmsi.size() < b->mmsi.size();
    return a->mmsi < b->mmsi;
  });
  const std::size_t dropped_by_cap = options.max_ships > 0 && kept.size() > options.max_ships ? kept.size() - options.max_ships : 0;
  if (dropped_by_cap > 0) kept.resize(options.max_ships);

  UtcSeconds t0 = 0.0;
  if (options.start_time) {
    t0 = *options.start_time;
  } else {
    t0 = std::numeric_limits<double>::infinity();
    for (const Vessel* v : kept) t0 = std::min(t0, v->reports.front().time);
    if (kept.empty()) t0 = 0.0;
  }
  out.start_time = t0;

  std::size_t extrapolated = 0;
  for (const Vessel* v : kept) {
    Ship ship;
    ship.name = v->name.empty() ? "MMSI " + v->mmsi : v->name;
    ship.radius = v->length ? 0.5 * *v->length : options.default_radius;
    std::vector<double> times;
    std::vector<Vec2> points;
    for (const Report& r : v->reports) {
      times.push_back(r.time - t0);
      points.push_back(r.local);
    }
    const Report& only = v->reports.front();
    if (v->reports.size() == 1 && only.sog && only.cog) {
      // One report with a speed and course: sail it on at constant velocity. COG is a compass
      // bearing (clockwise from north): the scenario's angle is 90° minus it.
      const double heading = kPi / 2.0 - only.cog.value() * kPi / 180.0;
      const Vec2 vel = Vec2::polar(only.sog.value(), heading);
      ship.track = ShipTrack::constantVelocity(points[0] - vel * times[0], vel);
      ++extrapolated;
    } else {
      ship.track = ShipTrack::timed(std::move(times), std::move(points));
    }
    out.ships.push_back(std::move(ship));
    out.mmsi.push_back(v->mmsi);
  }

  // Two vessels may share a name (VesselName is free text); ship names must be unique.
  std::map<std::string, int> uses;
  for (const Ship& s : out.ships) ++uses[s.name];
  for (std::size_t i = 0; i < out.ships.size(); ++i)
    if (uses[out.ships[i].name] > 1 && out.ships[i].name != "MMSI " + out.mmsi[i])
      out.ships[i].name += " (MMSI " + out.mmsi[i] + ")";

  out.notes.push_back(fmt::format("ais {}: {} reports of {} vessels; {} ship{} kept, t = 0 at {}", name, rows,
                                  vessels.size(), out.ships.size(), out.ships.size() == 1 ? "" : "s",
                                  formatUtcTime(t0)));
  if (no_position > 0) out.notes.push_back(fmt::format("ais: {} reports without a position (LAT 91 / LON 181) skipped", no_position));
  if (unprojectable > 0)
    out.notes.push_back(fmt::format("ais: {} reports too far from the origin to project skipped", unprojectable));
  if (duplicates > 0)
    out.notes.push_back(fmt::format("ais: {} report{} repeating an instant dropped", duplicates, duplicates == 1 ? "" : "s"));
  if (glitches > 0)
    out.notes.push_back(fmt::format("ais: {} reports implying more than {} m/s from the previous one dropped as glitches",
                                    glitches, options.max_speed));
  if (outside > 0) out.notes.push_back(fmt::format("ais: {} vessels never inside the bounds left out", outside));
  if (dropped_by_cap > 0)
    out.notes.push_back(fmt::format("ais: {} more vessels left out by max_ships {}", dropped_by_cap, options.max_ships));
  if (extrapolated > 0)
    out.notes.push_back(fmt::format("ais: {} ship{} with a single report sail on at its SOG/COG", extrapolated,
                                    extrapolated == 1 ? "" : "s"));
  return out;
}

}  // namespace usvplan
