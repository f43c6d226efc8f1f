#pragma once
// NetCDF ocean currents (CF conventions, e.g. CMEMS, HYCOM, ROMS rectilinear output) → a
// GridCurrentField in the scenario frame. See docs/real-data.md for the rules:
//  - u/v: the variables named in the options, else the ones whose standard_name is
//    (surface_)eastward/northward_sea_water_velocity (or sea_water_x/y_velocity), else the
//    common names uo/vo, water_u/water_v, u/v;
//  - axes: longitude/latitude in degrees (−180…180 or 0…360) or projected x/y in metres, an
//    optional CF time axis ("hours since 1950-01-01"), an optional depth axis (the level
//    nearest the surface, or nearest the depth asked for);
//  - _FillValue / missing_value / valid_range mark land; scale_factor / add_offset are applied
//    here (netCDF-C does not);
//  - the run's t = 0 is the file's first time step, or `start_time` when given.
// A bad file is refused with InputError naming the file, the variable and the problem.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/env/grid_field.hpp"
#include "usvplan/data/geo.hpp"

namespace usvplan {

struct NetcdfCurrentOptions {
  std::string u, v;             ///< variable names; empty = recognise (see above)
  std::string time;             ///< time coordinate variable; empty = recognise by CF units
  std::string depth;            ///< depth coordinate variable; empty = recognise
  std::string lon, lat, x, y;   ///< horizontal coordinate variables; empty = recognise
  std::optional<double> depth_m;             ///< take the level nearest this depth (m); default: nearest 0
  std::optional<UtcSeconds> start_time;      ///< the instant of t = 0; default: the first time step
};

struct NetcdfCurrent {
  std::shared_ptr<const GridCurrentField> field;
  /// The instant of the run's t = 0: start_time, the first time step, or nullopt when the file
  /// has no time axis (a static field).
  std::optional<UtcSeconds> start_time;
  /// One line each: what was chosen (variables, axes, depth level, time span, land nodes).
  std::vector<std::string> notes;
};

/// Reads the current in `file`. `projection` is required when the grid is in degrees (it maps
/// the scenario frame onto latitude/longitude); a grid in metres is taken as already in the
/// scenario frame. `area` (the scenario's bounds) limits what is read and where the frame
/// table is built; a file with no sea data inside it is refused.
NetcdfCurrent readNetcdfCurrent(const std::filesystem::path& file, const NetcdfCurrentOptions& options,
                                const std::optional<LocalProjection>& projection, const Bounds& area);

/// Largest number of values read per variable (after cropping to the area): a bigger read is
/// refused with a message, not an out-of-memory crash.
inline constexpr std::size_t kMaxGridValues = 64u * 1024u * 1024u;

/// Largest current component accepted, m/s. The fastest tidal races run at about 8 m/s; a value
/// beyond this is a wrong unit or packing (scale_factor/add_offset), refused rather than sailed.
inline constexpr double kMaxSeaWaterSpeed = 50.0;

}  // namespace usvplan
