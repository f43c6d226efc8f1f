#include "usvplan/data/netcdf_reader.hpp"

#include <netcdf.h>

#include <algorithm>
#include <fstream>
#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <limits>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"

namespace usvplan {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// netCDF-C trusts the counts in a classic (CDF-1/2/5) header: a 616-byte file declaring a
/// 2^31-byte name made NC3_open allocate 2 GB (found by fuzz_netcdf). This walks the header first
/// and returns why a declared name, list or attribute cannot fit in the file ("" when all fit,
/// or when the file is not classic: HDF5 files are left to netCDF-C).
std::string classicHeaderProblem(const std::filesystem::path& path) {
  // The header only: at most the first 64 MiB (a real header is a few kilobytes); the counts are
  // judged against the whole file's size.
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return {};
  std::ifstream in(path, std::ios::binary);
  std::string h(static_cast<std::size_t>(std::min<std::uint64_t>(file_size, 64u << 20)), '\0');
  in.read(h.data(), static_cast<std::streamsize>(h.size()));
  if (h.size() < 4 || h.compare(0, 3, "CDF") != 0) return {};
  const int version = static_cast<unsigned char>(h[3]);
  if (version != 1 && version != 2 && version != 5) return {};
  const bool wide = version == 5;  // 8-byte counts
  std::size_t pos = 4;
  bool truncated = false;
  auto uint = [&](bool eight) -> std::uint64_t {
    const std::size_t n = eight ? 8 : 4;
    if (pos + n > h.size()) {
      truncated = true;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(h[pos + i]);
    pos += n;
    return v;
  };
  auto fits = [&](std::uint64_t count, std::uint64_t each) {
    const std::uint64_t left = file_size - std::min<std::uint64_t>(pos, file_size);
    return each == 0 || count <= left / each;
  };
  std::string problem;
  auto fail = [&](const std::string& what, std::uint64_t count) {
    if (problem.empty())
      problem = fmt::format("its header declares {} of {} bytes/items in a file of {} bytes", what, count, file_size);
    return false;
  };
  // A header that runs past the end of the file is refused too: netCDF-C then reads counts from
  // beyond it and once asked for 3.2 GB (fuzz_netcdf, tests/data/fuzz-regressions/netcdf/oom-truncated-header-3gb.nc).
  auto finish = [&]() -> std::string {
    if (problem.empty() && truncated && h.size() == file_size)
      problem = fmt::format("its header runs past the end of the file ({} bytes)", file_size);
    return problem;
  };
  auto name = [&]() {
    const std::uint64_t n = uint(wide);
    if (!fits(n, 1)) return fail("a name", n);
    pos += (n + 3) / 4 * 4;
    return !truncated;
  };
  // External types of the format: 1..6 in CDF-1/2, 1..11 in CDF-5. Anything else is refused
  // here: netCDF-C 4.9 gives it element size 0 and NC_check_vlen divides by it (SIGFPE, found
  // by fuzz_netcdf: a CDF-1 variable of type 12).
  const std::uint64_t max_type = version == 5 ? 11 : 6;
  auto typeSize = [max_type](std::uint64_t t) -> std::uint64_t {
    if (t > max_type) return 0;
    switch (t) {
      case 1: case 2: case 7: return 1;
      case 3: case 8: return 2;
      case 4: case 5: case 9: return 4;
      case 6: case 10: case 11: return 8;
      default: return 0;
    }
  };
  auto attributes = [&]() {
    const std::uint64_t tag = uint(false), n = uint(wide);
    if (tag == 0) return !truncated;
    if (!fits(n, 12)) return fail("an attribute list", n);
    for (std::uint64_t i = 0; i < n && !truncated; ++i) {
      if (!name()) return false;
      const std::uint64_t type = uint(false), size = typeSize(type), count = uint(wide);
      if (size == 0) return truncated ? false : fail("an attribute of unknown type", type);
      if (!fits(count, size)) return fail("attribute values", count);
      pos += (count * size + 3) / 4 * 4;
    }
    return !truncated;
  };
  (void)uint(wide);  // numrecs
  const std::uint64_t dim_tag = uint(false), dims = uint(wide);
  if (dim_tag != 0 && !fits(dims, 8)) return fail("a dimension list", dims), problem;
  std::vector<std::uint64_t> dim_length;
  for (std::uint64_t i = 0; dim_tag != 0 && i < dims && !truncated; ++i) {
    if (!name()) return finish();
    dim_length.push_back(uint(wide));
  }
  if (!attributes()) return finish();
  const std::uint64_t var_tag = uint(false), vars = uint(wide);
  if (var_tag != 0 && !fits(vars, 16)) return fail("a variable list", vars), problem;
  for (std::uint64_t i = 0; var_tag != 0 && i < vars && !truncated; ++i) {
    if (!name()) return finish();
    const std::uint64_t nd = uint(wide);
    if (!fits(nd, wide ? 8 : 4)) return fail("a variable's dimension list", nd), problem;
    // The unlimited (length-0) dimension may only come first: netCDF-C 4.9's NC_check_vlen
    // divides by the product of the later lengths (SIGFPE, found by fuzz_netcdf).
    for (std::uint64_t k = 0; k < nd && !truncated; ++k) {
      const std::uint64_t id = uint(wide);
      if (k > 0 && id < dim_length.size() && dim_length[id] == 0)
        return fail("the unlimited dimension after the first of a variable's dimensions, at position", k), problem;
    }
    if (!attributes()) return finish();
    if (const std::uint64_t type = uint(false); !truncated && typeSize(type) == 0)
      return fail("a variable of unknown type", type), problem;
    (void)uint(wide);
    (void)uint(version != 1);
  }
  return finish();
}

/// One open file; every failure becomes an InputError naming it.
class NcFile {
 public:
  explicit NcFile(const std::filesystem::path& path) : name_(path.string()) {
    if (!std::filesystem::exists(path)) fail("", "file not found");
    if (std::filesystem::is_regular_file(path))
      if (const std::string problem = classicHeaderProblem(path); !problem.empty())
        fail("", "is not a valid NetCDF file: " + problem);
    const int status = nc_open(name_.c_str(), NC_NOWRITE, &id_);
    if (status != NC_NOERR) fail("", fmt::format("cannot open as NetCDF: {}", nc_strerror(status)));
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  [[noreturn]] void fail(const std::string& var, const std::string& what) const { throw InputError(name_, var, what); }
  void check(int status, const std::string& var, const char* doing) const {
    if (status != NC_NOERR) fail(var, fmt::format("{}: {}", doing, nc_strerror(status)));
  }
  int id() const { return id_; }

  std::vector<std::string> variables() const {
    int n = 0;
    check(nc_inq_nvars(id_, &n), "", "listing variables");
    std::vector<std::string> out;
    for (int v = 0; v < n; ++v) out.push_back(varName(v));
    return out;
  }
  std::optional<int> varId(const std::string& name) const {
    int v = -1;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) return std::nullopt;
    return v;
  }
  std::string varName(int v) const {
    char buf[NC_MAX_NAME + 1] = {};
    check(nc_inq_varname(id_, v, buf), "", "reading a variable name");
    return buf;
  }
  std::vector<int> dims(int v) const {
    int nd = 0;
    check(nc_inq_varndims(id_, v, &nd), varName(v), "reading dimensions");
    std::vector<int> d(static_cast<std::size_t>(nd));
    if (nd > 0) check(nc_inq_vardimid(id_, v, d.data()), varName(v), "reading dimensions");
    return d;
  }
  std::string dimName(int d) const {
    char buf[NC_MAX_NAME + 1] = {};
    check(nc_inq_dimname(id_, d, buf), "", "reading a dimension name");
    return buf;
  }
  std::size_t dimLen(int d) const {
    std::size_t n = 0;
    check(nc_inq_dimlen(id_, d, &n), dimName(d), "reading a dimension length");
    return n;
  }
  std::optional<std::string> textAttr(int v, const char* att) const {
    nc_type type{};
    std::size_t len = 0;
    if (nc_inq_att(id_, v, att, &type, &len) != NC_NOERR || (type != NC_CHAR && type != NC_STRING)) return std::nullopt;
    if (type == NC_STRING) {
      std::vector<char*> s(len, nullptr);
      check(nc_get_att_string(id_, v, att, s.data()), varName(v), att);
      std::string out = len > 0 && s[0] ? s[0] : "";
      nc_free_string(len, s.data());
      return out;
    }
    std::string out(len, '\0');
    if (len > 0) check(nc_get_att_text(id_, v, att, out.data()), varName(v), att);
    while (!out.empty() && out.back() == '\0') out.pop_back();
    return out;
  }
  std::vector<double> numAttr(int v, const char* att) const {
    nc_type type{};
    std::size_t len = 0;
    if (nc_inq_att(id_, v, att, &type, &len) != NC_NOERR || type == NC_CHAR || type == NC_STRING) return {};
    std::vector<double> out(len);
    if (len > 0) check(nc_get_att_double(id_, v, att, out.data()), varName(v), att);
    return out;
  }
  nc_type varType(int v) const {
    nc_type t{};
    check(nc_inq_vartype(id_, v, &t), varName(v), "reading the type");
    return t;
  }

 private:
  std::string name_;
  int id_{-1};
};

// ---------------------------------------------------------------------------------------------
// Packing and fill values

/// How raw stored numbers become physical values, and which raw numbers mean "no data".
struct Unpack {
  double scale{1}, offset{0};
  std::vector<double> fills;  // _FillValue, missing_value, or the type's default fill
  std::optional<double> valid_min, valid_max;

  bool missing(double raw) const {
    if (std::isnan(raw)) return true;
    for (double f : fills)
      if (raw == f || (std::abs(f) > 1e30 && std::abs(raw - f) <= 1e-6 * std::abs(f))) return true;
    if (valid_min && raw < *valid_min) return true;
    if (valid_max && raw > *valid_max) return true;
    return false;
  }
  double apply(double raw) const { return raw * scale + offset; }
};

double defaultFill(nc_type t) {
  switch (t) {
    case NC_BYTE: return NC_FILL_BYTE;
    case NC_SHORT: return NC_FILL_SHORT;
    case NC_INT: return NC_FILL_INT;
    case NC_FLOAT: return static_cast<double>(NC_FILL_FLOAT);
    case NC_DOUBLE: return NC_FILL_DOUBLE;
    case NC_UBYTE: return NC_FILL_UBYTE;
    case NC_USHORT: return NC_FILL_USHORT;
    case NC_UINT: return NC_FILL_UINT;
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

Unpack unpackOf(const NcFile& nc, int v) {
  Unpack p;
  if (auto s = nc.numAttr(v, "scale_factor"); !s.empty()) p.scale = s[0];
  if (auto o = nc.numAttr(v, "add_offset"); !o.empty()) p.offset = o[0];
  const auto fill = nc.numAttr(v, "_FillValue");
  // Without a _FillValue attribute, netCDF's default fill of the type marks unwritten values.
  p.fills = fill.empty() ? std::vector<double>{defaultFill(nc.varType(v))} : fill;
  for (double m : nc.numAttr(v, "missing_value")) p.fills.push_back(m);
  // valid_* are in raw (packed) units, like _FillValue (CF 2.5.1).
  if (auto r = nc.numAttr(v, "valid_range"); r.size() == 2) {
    p.valid_min = r[0];
    p.valid_max = r[1];
  }
  if (auto m = nc.numAttr(v, "valid_min"); !m.empty()) p.valid_min = m[0];
  if (auto m = nc.numAttr(v, "valid_max"); !m.empty()) p.valid_max = m[0];
  if (!std::isfinite(p.scale) || p.scale == 0.0 || !std::isfinite(p.offset))
    nc.fail(nc.varName(v), fmt::format("scale_factor {} / add_offset {} are not usable", p.scale, p.offset));
  return p;
}

std::vector<double> readAxis(const NcFile& nc, int v) {
  const auto d = nc.dims(v);
  if (d.size() != 1)
    nc.fail(nc.varName(v), fmt::format("coordinate variable has {} dimensions; only 1-D (rectilinear) axes are "
                                       "supported (curvilinear grids need regridding first)",
                                       d.size()));
  // A header may declare any length (found by fuzz_netcdf: 1.09e9 nodes, an 8.7 GB vector);
  // no real grid has millions of nodes along one axis (1/100 degree round the globe: 36 000).
  constexpr std::size_t kMaxAxisNodes = std::size_t{1} << 22;
  if (nc.dimLen(d[0]) > kMaxAxisNodes)
    nc.fail(nc.varName(v), fmt::format("axis of {} nodes: more than the {} usvplan reads along one axis", nc.dimLen(d[0]),
                                       kMaxAxisNodes));
  std::vector<double> a(nc.dimLen(d[0]));
  if (!a.empty()) nc.check(nc_get_var_double(nc.id(), v, a.data()), nc.varName(v), "reading values");
  const Unpack p = unpackOf(nc, v);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (p.missing(a[i])) nc.fail(nc.varName(v), fmt::format("axis value [{}] is a fill value", i));
    a[i] = p.apply(a[i]);
  }
  return a;
}

// ---------------------------------------------------------------------------------------------
// Recognising variables and axes

enum class AxisKind { None, Lon, Lat, X, Y, Time, Depth };

const char* kindName(AxisKind k) {
  switch (k) {
    case AxisKind::Lon: return "longitude";
    case AxisKind::Lat: return "latitude";
    case AxisKind::X: return "x";
    case AxisKind::Y: return "y";
    case AxisKind::Time: return "time";
    case AxisKind::Depth: return "depth";
    default: return "unknown";
  }
}

bool oneOf(const std::string& s, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return s == n; });
}

bool degreesEast(const std::string& u) {
  return oneOf(lower(u), {"degrees_east", "degree_east", "degrees_e", "degree_e", "degreese", "degreee"});
}
bool degreesNorth(const std::string& u) {
  return oneOf(lower(u), {"degrees_north", "degree_north", "degrees_n", "degree_n", "degreesn", "degreen"});
}
/// Metres per unit of a length, or nullopt.
std::optional<double> lengthUnit(const std::string& u) {
  const std::string s = lower(u);
  if (oneOf(s, {"m", "meter", "meters", "metre", "metres"})) return 1.0;
  if (oneOf(s, {"km", "kilometer", "kilometers", "kilometre", "kilometres"})) return 1000.0;
  return std::nullopt;
}
/// m/s per unit of a speed, or nullopt.
std::optional<double> speedUnit(const std::string& u) {
  std::string s;
  for (char c : lower(u))
    if (c != ' ' && c != '.' && c != '*' && c != '^') s += c;
  if (oneOf(s, {"m/s", "ms-1", "meters/second", "metres/second", "meter/second", "metre/second", "meterssecond-1",
                "metressecond-1", "metersecond-1", "metresecond-1", "msec-1", "meterspersecond", "metrespersecond"}))
    return 1.0;
  if (oneOf(s, {"cm/s", "cms-1", "centimeters/second", "centimetres/second"})) return 0.01;
  if (oneOf(s, {"knots", "knot", "kt", "kts", "kn"})) return 1852.0 / 3600.0;
  return std::nullopt;
}

/// What a coordinate variable is, from its CF attributes (standard_name, units, axis,
/// positive) and, failing those, its name.
AxisKind recognise(const NcFile& nc, int v) {
  const std::string name = lower(nc.varName(v));
  const std::string sn = lower(nc.textAttr(v, "standard_name").value_or(""));
  const std::string units = nc.textAttr(v, "units").value_or("");
  const std::string axis = lower(nc.textAttr(v, "axis").value_or(""));
  if (sn == "longitude" || degreesEast(units)) return AxisKind::Lon;
  if (sn == "latitude" || degreesNorth(units)) return AxisKind::Lat;
  if (sn == "time" || axis == "t" || parseCfTimeUnits(units)) return AxisKind::Time;
  if (sn == "projection_x_coordinate" || sn == "grid_longitude") return AxisKind::X;
  if (sn == "projection_y_coordinate" || sn == "grid_latitude") return AxisKind::Y;
  if (sn == "depth" || sn == "height" || sn == "altitude" || axis == "z" || nc.textAttr(v, "positive")) return AxisKind::Depth;
  if (axis == "x") return lengthUnit(units) ? AxisKind::X : AxisKind::Lon;
  if (axis == "y") return lengthUnit(units) ? AxisKind::Y : AxisKind::Lat;
  if (oneOf(name, {"lon", "longitude", "nav_lon"})) return AxisKind::Lon;
  if (oneOf(name, {"lat", "latitude", "nav_lat"})) return AxisKind::Lat;
  if (oneOf(name, {"time", "t", "time_counter", "ocean_time"})) return AxisKind::Time;
  if (oneOf(name, {"depth", "deptht", "depthu", "depthv", "lev", "level", "z", "s_rho"})) return AxisKind::Depth;
  if (oneOf(name, {"x", "xc", "easting"})) return AxisKind::X;
  if (oneOf(name, {"y", "yc", "northing"})) return AxisKind::Y;
  return AxisKind::None;
}

struct VelocityNames {
  std::initializer_list<const char*> standard;
  std::initializer_list<const char*> common;
};
const VelocityNames kEast{{"eastward_sea_water_velocity", "surface_eastward_sea_water_velocity", "sea_water_x_velocity",
                           "eastward_sea_water_velocity_assuming_no_tide", "baroclinic_eastward_sea_water_velocity"},
                          {"uo", "water_u", "u", "uvel", "ucur", "U"}};
const VelocityNames kNorth{{"northward_sea_water_velocity", "surface_northward_sea_water_velocity",
                            "sea_water_y_velocity", "northward_sea_water_velocity_assuming_no_tide",
                            "baroclinic_northward_sea_water_velocity"},
                           {"vo", "water_v", "v", "vvel", "vcur", "V"}};

int findVelocity(const NcFile& nc, const std::string& given, const VelocityNames& names, const char* component,
                 const char* key) {
  const auto vars = nc.variables();
  if (!given.empty()) {
    if (auto v = nc.varId(given)) return *v;
    nc.fail("", fmt::format("no variable '{}' (named by current.grid.{}); the file has: {}", given, key,
                            fmt::join(vars, ", ")));
  }
  for (int v = 0; v < static_cast<int>(vars.size()); ++v) {
    const std::string sn = nc.textAttr(v, "standard_name").value_or("");
    if (oneOf(sn, names.standard)) return v;
  }
  for (const char* n : names.common)
    if (auto v = nc.varId(n)) return *v;
  nc.fail("", fmt::format("no {} current: no variable with standard_name {} and none named {}; name it with "
                          "current.grid.{} (the file has: {})",
                          component, *names.standard.begin(), fmt::join(names.common, "/"), key,
                          fmt::join(vars, ", ")));
}

// ---------------------------------------------------------------------------------------------
// Axes of the velocity variable

struct Axis {
  AxisKind kind{AxisKind::None};
  int dim{-1};
  int var{-1};  // coordinate variable, -1 when the dimension has none (size 1 only)
  std::string name;
  std::vector<double> values;  // physical values, as stored (maybe decreasing)
  bool reversed{false};        // values decrease: flipped when copied into the grid
};

/// Strictly increasing, strictly decreasing, or refused with the first offending index.
void checkMonotonic(const NcFile& nc, Axis& a) {
  const auto& v = a.values;
  if (v.size() < 2) return;
  const bool up = v[1] > v[0];
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (up ? !(v[i] > v[i - 1]) : !(v[i] < v[i - 1]))
      nc.fail(a.name, fmt::format("{} axis is not monotonic: value [{}] = {} follows [{}] = {}", kindName(a.kind), i, v[i],
                                  i - 1, v[i - 1]));
  }
  a.reversed = !up;
}

/// A longitude axis stored across the seam (… 358, 359, 0, 1 …) becomes monotonic once 360 is
/// added after the drop; anything else is left for checkMonotonic to judge.
bool unwrapLongitude(std::vector<double>& lon) {
  if (lon.size() < 3) return false;
  const bool up = lon.back() > lon.front() ? true : lon[1] > lon[0];
  double shift = 0.0;
  bool changed = false;
  std::vector<double> out = lon;
  for (std::size_t i = 1; i < lon.size(); ++i) {
    const double step = lon[i] - lon[i - 1];
    if (up && step < -180.0) shift += 360.0, changed = true;
    if (!up && step > 180.0) shift -= 360.0, changed = true;
    out[i] = lon[i] + shift;
  }
  if (changed) lon = out;
  return changed;
}

struct Layout {
  std::vector<Axis> axes;  // one per dimension of the velocity variable, in file order
  int ix{-1}, iy{-1}, it{-1}, iz{-1};  // positions in `axes`
  bool geographic{false};
};

Layout layoutOf(const NcFile& nc, int uvar, const NetcdfCurrentOptions& o) {
  Layout L;
  const std::string uname = nc.varName(uvar);
  const auto dims = nc.dims(uvar);
  auto named = [&](const std::string& var) -> AxisKind {
    if (var == o.lon && !o.lon.empty()) return AxisKind::Lon;
    if (var == o.lat && !o.lat.empty()) return AxisKind::Lat;
    if (var == o.x && !o.x.empty()) return AxisKind::X;
    if (var == o.y && !o.y.empty()) return AxisKind::Y;
    if (var == o.time && !o.time.empty()) return AxisKind::Time;
    if (var == o.depth && !o.depth.empty()) return AxisKind::Depth;
    return AxisKind::None;
  };
  // Named coordinate variables must exist and be one of the velocity's dimensions.
  const std::pair<const char*, std::string> named_keys[] = {{"lon", o.lon},   {"lat", o.lat},   {"x", o.x},
                                                            {"y", o.y},       {"time", o.time}, {"depth", o.depth}};
  for (const auto& [key, var] : named_keys) {
    if (var.empty()) continue;
    const auto id = nc.varId(var);
    if (!id) nc.fail("", fmt::format("no variable '{}' (named by current.grid.{})", var, key));
    const auto d = nc.dims(*id);
    if (d.size() != 1 || std::find(dims.begin(), dims.end(), d[0]) == dims.end())
      nc.fail(var, fmt::format("is not a 1-D coordinate of '{}' (current.grid.{})", uname, key));
  }

  for (int d : dims) {
    Axis a;
    a.dim = d;
    a.name = nc.dimName(d);
    // The coordinate variable of a dimension has its name (CF 5); otherwise a named 1-D variable on it.
    if (auto v = nc.varId(a.name); v && nc.dims(*v).size() == 1 && nc.dims(*v)[0] == d) a.var = *v;
    for (const std::string& var : {o.lon, o.lat, o.x, o.y, o.time, o.depth}) {
      if (var.empty()) continue;
      const int id = *nc.varId(var);
      if (nc.dims(id)[0] == d) a.var = id;
    }
    if (a.var < 0) {
      if (nc.dimLen(d) == 1) {  // a length-1 dimension without coordinates is harmless
        a.values = {0.0};
        L.axes.push_back(a);
        continue;
      }
      nc.fail(uname, fmt::format("dimension '{}' (length {}) has no coordinate variable", a.name, nc.dimLen(d)));
    }
    a.name = nc.varName(a.var);
    a.kind = named(a.name);
    if (a.kind == AxisKind::None) a.kind = recognise(nc, a.var);
    if (a.kind == AxisKind::None) {
      if (nc.dimLen(d) == 1) {
        a.values = {0.0};
        L.axes.push_back(a);
        continue;
      }
      nc.fail(a.name, fmt::format("dimension of '{}' is not a recognisable axis (no standard_name, units or axis "
                                  "attribute saying longitude, latitude, x, y, time or depth)",
                                  uname));
    }
    L.axes.push_back(a);
  }
  for (std::size_t i = 0; i < L.axes.size(); ++i) {
    const int pos = static_cast<int>(i);
    auto set = [&](int& slot) {
      if (slot >= 0)
        nc.fail(uname, fmt::format("two {} axes ('{}' and '{}')", kindName(L.axes[i].kind), L.axes[slot].name,
                                   L.axes[i].name));
      slot = pos;
    };
    switch (L.axes[i].kind) {
      case AxisKind::Lon: case AxisKind::X: set(L.ix); break;
      case AxisKind::Lat: case AxisKind::Y: set(L.iy); break;
      case AxisKind::Time: set(L.it); break;
      case AxisKind::Depth: set(L.iz); break;
      default: break;
    }
  }
  if (L.ix < 0 || L.iy < 0)
    nc.fail(uname, "needs a longitude and a latitude axis (or projected x and y): name them with current.grid.lon/lat "
                   "or x/y");
  const bool lon = L.axes[L.ix].kind == AxisKind::Lon, lat = L.axes[L.iy].kind == AxisKind::Lat;
  if (lon != lat)
    nc.fail(uname, fmt::format("mixes a {} axis '{}' with a {} axis '{}'", kindName(L.axes[L.ix].kind),
                               L.axes[L.ix].name, kindName(L.axes[L.iy].kind), L.axes[L.iy].name));
  L.geographic = lon;
  return L;
}

/// Reads and checks the values and units of every axis.
void readAxes(const NcFile& nc, Layout& L) {
  for (Axis& a : L.axes) {
    if (a.var < 0) continue;
    a.values = readAxis(nc, a.var);
    // A dimension of length 0 (an empty unlimited time axis, say): nothing to read a current from.
    if (a.values.empty()) nc.fail(a.name, "has no values (its dimension has length 0)");
    const std::string units = nc.textAttr(a.var, "units").value_or("");
    switch (a.kind) {
      case AxisKind::Lon:
        if (!units.empty() && !degreesEast(units) && lower(units) != "degrees" && lower(units) != "degree")
          nc.fail(a.name, fmt::format("longitude has no recognisable units '{}' (expected degrees_east)", units));
        unwrapLongitude(a.values);  // a seam inside the axis (... 359, 0, 1 ...) is not a defect
        break;
      case AxisKind::Lat:
        if (!units.empty() && !degreesNorth(units) && lower(units) != "degrees" && lower(units) != "degree")
          nc.fail(a.name, fmt::format("latitude has no recognisable units '{}' (expected degrees_north)", units));
        for (double v : a.values)
          if (std::abs(v) > 90.0) nc.fail(a.name, fmt::format("latitude {} is outside [-90, 90]", v));
        break;
      case AxisKind::X: case AxisKind::Y: {
        const auto k = lengthUnit(units);
        if (!k) nc.fail(a.name, fmt::format("no recognisable units '{}' (expected m or km)", units));
        for (double& v : a.values) v *= *k;
        break;
      }
      case AxisKind::Time: {
        const auto cf = parseCfTimeUnits(units);
        if (!cf)
          nc.fail(a.name, fmt::format("time axis has no recognisable units '{}' (expected e.g. \"hours since "
                                      "1950-01-01\")",
                                      units));
        const std::string cal = lower(nc.textAttr(a.var, "calendar").value_or("standard"));
        if (!oneOf(cal, {"standard", "gregorian", "proleptic_gregorian", ""}))
          nc.fail(a.name, fmt::format("calendar '{}' is not supported (standard/gregorian only)", cal));
        for (double& v : a.values) v = cf->reference + v * cf->seconds_per_unit;
        break;
      }
      case AxisKind::Depth: {
        const auto k = lengthUnit(units);
        if (!units.empty() && !k && lower(units) != "level" && lower(units) != "1")
          nc.fail(a.name, fmt::format("depth has no recognisable units '{}' (expected m)", units));
        if (k)
          for (double& v : a.values) v *= *k;
        break;
      }
      default: break;
    }
    // A value beyond double's range once in metres (3.8e305 km, found by fuzz_netcdf) or a NaN.
    for (std::size_t k = 0; k < a.values.size(); ++k)
      if (!std::isfinite(a.values[k]))
        nc.fail(a.name, fmt::format("value [{}] is not finite (in metres or seconds)", k));
    checkMonotonic(nc, a);
  }
}

std::size_t nearestIndex(const std::vector<double>& v, double target) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (std::abs(std::abs(v[i]) - target) < std::abs(std::abs(v[best]) - target)) best = i;
  return best;
}

// ---------------------------------------------------------------------------------------------
// The frame table and the crop window

/// Scenario metres → (lon, lat) on a lattice over `area`, spacing about 1 km (at most 129
/// nodes a side, at least 2). Longitudes are unwrapped about the origin so the table is
/// continuous across the antimeridian.
GridFrame geographicFrame(const LocalProjection& proj, const Bounds& area) {
  auto nodes = [](double extent) {
    return static_cast<std::size_t>(std::clamp(std::ceil(extent / 1000.0) + 1.0, 2.0, 129.0));
  };
  const std::size_t nx = nodes(area.width()), ny = nodes(area.height());
  std::vector<Vec2> pts;
  pts.reserve(nx * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      pts.push_back({area.min.x + area.width() * static_cast<double>(i) / static_cast<double>(nx - 1),
                     area.min.y + area.height() * static_cast<double>(j) / static_cast<double>(ny - 1)});
  const auto geo = proj.toLatLon(pts);
  const double lon0 = proj.origin().lon;
  std::vector<Vec2> coords;
  std::vector<double> angles;
  coords.reserve(pts.size());
  angles.reserve(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    double lon = geo[k].lon;
    lon = lon0 + std::remainder(lon - lon0, 360.0);
    coords.push_back({lon, geo[k].lat});
    angles.push_back(proj.eastAngle(pts[k]));
  }
  return GridFrame(area, nx, ny, std::move(coords), std::move(angles));
}

struct Window {
  std::size_t start{0}, count{0};
};

/// Index window of `axis` covering [lo, hi] plus one node each side (bilinear needs the
/// bracketing nodes). Empty count when the axis misses the range.
Window windowOf(const Axis& a, double lo, double hi) {
  const auto& v = a.values;
  const std::size_t n = v.size();
  std::size_t first = n, last = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (v[i] >= lo && v[i] <= hi) first = std::min(first, i), last = std::max(last, i);
  if (first == n) {
    // No node inside: the range may still fall between two nodes.
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double a0 = std::min(v[i], v[i + 1]), a1 = std::max(v[i], v[i + 1]);
      if (a0 <= hi && a1 >= lo) return {i, 2};
    }
    return {0, 0};
  }
  const std::size_t s = first > 0 ? first - 1 : 0;
  const std::size_t e = std::min(n - 1, last + 1);
  return {s, e - s + 1};
}

}  // namespace

NetcdfCurrent readNetcdfCurrent(const std::filesystem::path& file, const NetcdfCurrentOptions& o,
                                const std::optional<LocalProjection>& projection, const Bounds& area) {
  const NcFile nc(file);
  NetcdfCurrent out;
  const int uvar = findVelocity(nc, o.u, kEast, "eastward", "u");
  const int vvar = findVelocity(nc, o.v, kNorth, "northward", "v");
  const std::string uname = nc.varName(uvar), vname = nc.varName(vvar);
  if (uvar == vvar) nc.fail(uname, "is both the eastward and the northward current");
  if (nc.dims(uvar) != nc.dims(vvar))
    nc.fail(vname, fmt::format("has other dimensions than '{}': u and v must share one grid", uname));

  double speed_unit[2] = {1.0, 1.0};
  for (int k = 0; k < 2; ++k) {
    const int var = k == 0 ? uvar : vvar;
    const std::string units = nc.textAttr(var, "units").value_or("");
    const auto f = speedUnit(units);
    if (!f)
      nc.fail(nc.varName(var), units.empty() ? "has no units attribute (expected m s-1)"
                                             : fmt::format("no recognisable units '{}' (expected m s-1)", units));
    speed_unit[k] = *f;
  }

  Layout L = layoutOf(nc, uvar, o);
  readAxes(nc, L);
  Axis& ax = L.axes[static_cast<std::size_t>(L.ix)];
  Axis& ay = L.axes[static_cast<std::size_t>(L.iy)];
  if (ax.values.size() < 2 || ay.values.size() < 2)
    nc.fail(uname, fmt::format("grid is {}x{} nodes: bilinear interpolation needs at least 2x2", ax.values.size(),
                               ay.values.size()));
  if (L.geographic && !projection)
    nc.fail(uname, "is on a latitude/longitude grid: the scenario needs origin: {lat, lon} to place it");
  out.notes.push_back(fmt::format("current: {} / {} on {} '{}' x '{}' ({}x{} nodes)", uname, vname,
                                  L.geographic ? "lon/lat" : "x/y metres", ax.name, ay.name, ax.values.size(),
                                  ay.values.size()));

  // The frame (scenario metres -> grid coordinates) and the part of the grid that the area needs.
  const double margin = 0.05 * std::max(area.width(), area.height());
  const Bounds frame_area{{area.min.x - margin, area.min.y - margin}, {area.max.x + margin, area.max.y + margin}};
  GridFrame frame = L.geographic ? geographicFrame(*projection, frame_area) : GridFrame{};
  double x_period = 0.0;
  if (L.geographic) {
    // Longitudes: shift the axis by whole turns so it lies nearest the scenario (0...360 vs
    // -180...180), then let the field wrap queries if the grid is still elsewhere.
    const double mid = 0.5 * (ax.values.front() + ax.values.back());
    const double shift = 360.0 * std::round((projection->origin().lon - mid) / 360.0);
    if (shift != 0.0) {
      for (double& v : ax.values) v += shift;
      out.notes.push_back(fmt::format("current: longitudes shifted by {} degrees to the scenario's side", shift));
    }
    if (std::abs(ax.values.back() - ax.values.front()) < 360.0) x_period = 360.0;
  }
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (int i = 0; i <= 32; ++i) {  // the area's outline, sampled: its image is not a rectangle
    const double s = i / 32.0;
    for (Vec2 p : {Vec2{area.min.x + s * area.width(), area.min.y}, Vec2{area.min.x + s * area.width(), area.max.y},
                   Vec2{area.min.x, area.min.y + s * area.height()}, Vec2{area.max.x, area.min.y + s * area.height()}}) {
      const Vec2 g = frame.toGrid(p);
      lo_x = std::min(lo_x, g.x), hi_x = std::max(hi_x, g.x), lo_y = std::min(lo_y, g.y), hi_y = std::max(hi_y, g.y);
    }
  }
  const Window wx = windowOf(ax, lo_x, hi_x), wy = windowOf(ay, lo_y, hi_y);
  if (wx.count < 2 || wy.count < 2)
    nc.fail(uname, fmt::format("grid ({} {}…{}, {} {}…{}) does not reach the scenario's bounds ({:.6g}…{:.6g}, "
                               "{:.6g}…{:.6g} in the grid's coordinates)",
                               ax.name, std::min(ax.values.front(), ax.values.back()),
                               std::max(ax.values.front(), ax.values.back()), ay.name,
                               std::min(ay.values.front(), ay.values.back()),
                               std::max(ay.values.front(), ay.values.back()), lo_x, hi_x, lo_y, hi_y));
  const bool covers_x = std::min(ax.values.front(), ax.values.back()) <= lo_x && std::max(ax.values.front(), ax.values.back()) >= hi_x;
  const bool covers_y = std::min(ay.values.front(), ay.values.back()) <= lo_y && std::max(ay.values.front(), ay.values.back()) >= hi_y;
  if (!covers_x || !covers_y)
    out.notes.push_back(fmt::format("current: the grid covers only part of the scenario's bounds (no data elsewhere; "
                                    "the bounds span {:.6g}…{:.6g}, {:.6g}…{:.6g} in '{}', '{}')",
                                    lo_x, hi_x, lo_y, hi_y, ax.name, ay.name));

  // Depth level.
  std::size_t zi = 0;
  if (L.iz >= 0) {
    const Axis& az = L.axes[static_cast<std::size_t>(L.iz)];
    zi = nearestIndex(az.values, o.depth_m.value_or(0.0));
    out.notes.push_back(fmt::format("current: depth level {} of '{}' ({:.4g} m){}", zi, az.name, az.values[zi],
                                    o.depth_m ? fmt::format(", nearest {} m", *o.depth_m) : ", nearest the surface"));
  } else if (o.depth_m) {
    nc.fail(uname, fmt::format("has no depth axis, but current.grid.depth asks for {} m", *o.depth_m));
  }

  // Time axis -> seconds since the run's t = 0.
  std::vector<double> times{0.0};
  std::size_t nt = 1;
  if (L.it >= 0) {
    Axis& at = L.axes[static_cast<std::size_t>(L.it)];
    if (at.reversed) nc.fail(at.name, "time axis decreases (it must increase)");
    const double first = at.values.front(), last = at.values.back();
    UtcSeconds t0 = first;
    if (o.start_time) {
      if (*o.start_time < first || *o.start_time > last)
        nc.fail(at.name, fmt::format("start_time {} is outside the file's time span {} … {}", formatUtcTime(*o.start_time),
                                     formatUtcTime(first), formatUtcTime(last)));
      t0 = *o.start_time;
    }
    out.start_time = t0;
    nt = at.values.size();
    times.resize(nt);
    for (std::size_t k = 0; k < nt; ++k) times[k] = at.values[k] - t0;
    out.notes.push_back(fmt::format("current: {} time step{} {} … {}; t = 0 at {}", nt, nt == 1 ? "" : "s",
                                    formatUtcTime(first), formatUtcTime(last), formatUtcTime(t0)));
  } else if (o.start_time) {
    out.notes.push_back("current: the file has no time axis: the field is static and start_time does not apply to it");
  }

  // Hyperslab: all times, one depth, the window in x/y; other length-1 dimensions at 0.
  const std::size_t nd = L.axes.size();
  std::vector<std::size_t> start(nd, 0), count(nd, 1);
  for (std::size_t d = 0; d < nd; ++d) {
    const int pos = static_cast<int>(d);
    if (pos == L.ix) start[d] = wx.start, count[d] = wx.count;
    else if (pos == L.iy) start[d] = wy.start, count[d] = wy.count;
    else if (pos == L.it) count[d] = nt;
    else if (pos == L.iz) start[d] = zi;
  }
  const std::size_t n = wx.count * wy.count * nt;
  if (n > kMaxGridValues)
    nc.fail(uname, fmt::format("the part inside the bounds has {} values ({}x{}x{}), more than the limit {}: cut the "
                               "file down first (e.g. ncks -d)",
                               n, wx.count, wy.count, nt, kMaxGridValues));

  CurrentGrid g;
  g.x_period = x_period;
  g.t = times;
  g.x.assign(ax.values.begin() + static_cast<std::ptrdiff_t>(wx.start),
             ax.values.begin() + static_cast<std::ptrdiff_t>(wx.start + wx.count));
  g.y.assign(ay.values.begin() + static_cast<std::ptrdiff_t>(wy.start),
             ay.values.begin() + static_cast<std::ptrdiff_t>(wy.start + wy.count));
  if (ax.reversed) std::reverse(g.x.begin(), g.x.end());
  if (ay.reversed) std::reverse(g.y.begin(), g.y.end());
  g.u.assign(n, 0.0f);
  g.v.assign(n, 0.0f);

  // Strides of the hyperslab as read (row-major over the file's dimension order).
  std::vector<std::size_t> stride(nd, 1);
  for (std::size_t d = nd; d-- > 1;) stride[d - 1] = stride[d] * count[d];
  const std::size_t sx = stride[static_cast<std::size_t>(L.ix)], sy = stride[static_cast<std::size_t>(L.iy)];
  const std::size_t st = L.it >= 0 ? stride[static_cast<std::size_t>(L.it)] : 0;

  std::size_t sea = 0, total_land = 0;
  std::vector<double> raw(n);
  for (int k = 0; k < 2; ++k) {
    const int var = k == 0 ? uvar : vvar;
    nc.check(nc_get_vara_double(nc.id(), var, start.data(), count.data(), raw.data()), nc.varName(var), "reading values");
    const Unpack p = unpackOf(nc, var);
    std::vector<float>& dst = k == 0 ? g.u : g.v;
    for (std::size_t tk = 0; tk < nt; ++tk)
      for (std::size_t j = 0; j < wy.count; ++j)
        for (std::size_t i = 0; i < wx.count; ++i) {
          const std::size_t si = ax.reversed ? wx.count - 1 - i : i;
          const std::size_t sj = ay.reversed ? wy.count - 1 - j : j;
          const double r = raw[tk * st + sj * sy + si * sx];
          const double val = p.missing(r) ? std::numeric_limits<double>::quiet_NaN() : p.apply(r) * speed_unit[k];
          if (std::fabs(val) > kMaxSeaWaterSpeed)  // infinity too; NaN (land) compares false
            nc.fail(nc.varName(var),
                    fmt::format("value {} unpacks to {:.6g} m/s, beyond any sea-water velocity (limit {} m/s): "
                                "check units, scale_factor and add_offset",
                                r, val, kMaxSeaWaterSpeed));
          dst[(tk * wy.count + j) * wx.count + i] = static_cast<float>(val);
        }
  }
  for (std::size_t i = 0; i < n; ++i) {
    // A node counts as sea only when both components are present.
    if (std::isnan(g.u[i]) || std::isnan(g.v[i])) g.u[i] = g.v[i] = std::numeric_limits<float>::quiet_NaN(), ++total_land;
    else ++sea;
  }
  if (sea == 0)
    nc.fail(uname, fmt::format("all {} values {} are fill values (land): no current data", n,
                               wx.count == ax.values.size() && wy.count == ay.values.size() ? "in the file"
                                                                                            : "inside the scenario's bounds"));
  out.notes.push_back(fmt::format("current: read {}x{} nodes around the bounds, {} of {} values land (fill)", wx.count,
                                  wy.count, total_land, n));
  try {
    out.field = std::make_shared<GridCurrentField>(std::move(g), std::move(frame));
  } catch (const std::invalid_argument& e) {  // a grid the checks above let through: refused, not a crash
    nc.fail(uname, fmt::format("cannot be used as a current grid: {}", e.what()));
  }
  return out;
}

}  // namespace usvplan
