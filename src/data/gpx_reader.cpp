#include "usvplan/data/gpx_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <pugixml.hpp>

#include "usvplan/core/error.hpp"

namespace usvplan {
namespace {

/// A station list is small; a bigger file is not one (and would only cost memory).
constexpr std::uintmax_t kMaxGpxBytes = 64u << 20;

/// "gpx:rtept" and "rtept" alike: GPX files come with and without a namespace prefix.
bool named(pugi::xml_node n, const char* local) {
  if (n.type() != pugi::node_element) return false;
  const char* name = n.name();
  if (const char* colon = std::strrchr(name, ':')) name = colon + 1;
  return std::strcmp(name, local) == 0;
}

pugi::xml_node firstChild(pugi::xml_node parent, const char* local) {
  for (pugi::xml_node c : parent.children())
    if (named(c, local)) return c;
  return {};
}

std::string trim(std::string s) {
  const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
  s.erase(s.begin(), std::find_if_not(s.begin(), s.end(), space));
  s.erase(std::find_if_not(s.rbegin(), s.rend(), space).base(), s.end());
  return s;
}

/// The attribute as a decimal number in [-limit, limit].
double coordinate(pugi::xml_node point, const char* attr, double limit, const std::string& file, const std::string& key) {
  const pugi::xml_attribute a = point.attribute(attr);
  if (!a) throw InputError(file, key, "missing");
  const std::string text = trim(a.value());
  // xsd:decimal: digits, a sign, a point (from_chars alone would also take "inf" and "nan").
  const bool decimal = !text.empty() && text.find_first_not_of("+-.0123456789eE") == std::string::npos;
  double v = 0;
  const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
  if (!decimal || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw InputError(file, key, fmt::format("'{}' is not a number of degrees", text.substr(0, 40)));
  if (v < -limit || v > limit) throw InputError(file, key, fmt::format("{} is outside [-{}, {}]", v, limit, limit));
  return v;
}

std::size_t lineOf(const std::string& text, std::ptrdiff_t offset) {
  const auto end = text.begin() + std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text.size()));
  return 1 + static_cast<std::size_t>(std::count(text.begin(), end, '\n'));
}

}  // namespace

std::vector<NamedPosition> readGpxStations(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(file, "", "cannot read: " + ec.message());
  if (size > kMaxGpxBytes) throw InputError(file, "", fmt::format("{} bytes: too big for a list of stations (at most {})", size, kMaxGpxBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open: permission denied or unreadable");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));

  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  if (!parsed)
    throw InputError(file, "", fmt::format("not well-formed XML: {} (line {})", parsed.description(), lineOf(text, parsed.offset)));
  const pugi::xml_node gpx = doc.document_element();
  if (!named(gpx, "gpx"))
    throw InputError(file, "", fmt::format("not a GPX file: the root element is <{}>, not <gpx>", std::string(gpx.name()).substr(0, 40)));

  // The first route's points, else the waypoints.
  const pugi::xml_node rte = firstChild(gpx, "rte");
  const pugi::xml_node parent = rte ? rte : gpx;
  const char* element = rte ? "rtept" : "wpt";
  const std::string prefix = rte ? "rte[0]." : "";

  std::vector<NamedPosition> stations;
  for (pugi::xml_node p : parent.children()) {
    if (!named(p, element)) continue;
    const std::string key = fmt::format("{}{}[{}]", prefix, element, stations.size());
    NamedPosition s;
    s.position.lat = coordinate(p, "lat", 90.0, file, key + ".lat");
    s.position.lon = coordinate(p, "lon", 180.0, file, key + ".lon");
    if (const pugi::xml_node name = firstChild(p, "name")) s.name = trim(name.text().get());
    if (s.name.empty()) s.name = fmt::format("WP{}", stations.size() + 1);
    stations.push_back(std::move(s));
  }
  if (stations.empty())
    throw InputError(file, rte ? "rte[0]" : "",
                     rte ? "the first route has no <rtept> points" : "no stations: neither a <rte> nor any <wpt>");
  return stations;
}

}  // namespace usvplan
