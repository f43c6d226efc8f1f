#pragma once
// A current field given on a rectilinear grid (read from NetCDF by io/netcdf_reader.hpp):
// bilinear in space, linear in time, land (fill values) as "no data".
//
// The grid has its own coordinates (x, y): longitude/latitude in degrees, or metres. A
// GridFrame maps scenario metres onto them. Projecting every query through PROJ would cost
// microseconds under a lock, so the frame is a table: grid coordinates and the angle of the
// grid's x axis, sampled on a regular lattice in scenario metres and interpolated bilinearly
// (the projection is smooth over a scenario, so a 1 km lattice is exact to well below a
// metre). An empty frame is the identity: the grid is in scenario metres.
#include <cstddef>
#include <vector>

#include "usvplan/env/current.hpp"

namespace usvplan {

/// Scenario metres → grid coordinates, by table. Outside the table the nearest edge cell is
/// extended linearly.
class GridFrame {
 public:
  GridFrame() = default;  ///< identity: grid coordinates are scenario metres, axes aligned
  /// `coords[j * nx + i]` and `angles[j * nx + i]` belong to the lattice node
  /// area.min + (i·(w/(nx−1)), j·(h/(ny−1))); nx, ny >= 2. `angles` (rad) turn a vector along
  /// the grid's +x (east) into the scenario frame.
  GridFrame(Bounds area, std::size_t nx, std::size_t ny, std::vector<Vec2> coords, std::vector<double> angles);

  bool identity() const { return coords_.empty(); }
  /// The lattice's extent in scenario metres (empty for the identity).
  Bounds area() const { return area_; }
  Vec2 toGrid(Vec2 p) const;
  /// Angle (rad) from the scenario's x axis to the grid's x axis at p; 0 for the identity.
  double angle(Vec2 p) const;
  struct Mapped {
    Vec2 grid;
    double angle;
  };
  /// toGrid and angle in one table lookup.
  Mapped map(Vec2 p) const;

 private:
  struct Cell {
    std::size_t i, j;
    double fx, fy;
  };
  Cell cell(Vec2 p) const;
  Bounds area_{};
  std::size_t nx_{0}, ny_{0};
  std::vector<Vec2> coords_;
  std::vector<double> angles_;
};

/// The gridded data. Node (i, j, k) is at (x[i], y[j], t[k]); values are stored at
/// index (k·ny + j)·nx + i. u, v are the grid's +x (east) and +y (north) components in m/s;
/// NaN marks a node without data (land).
struct CurrentGrid {
  std::vector<double> x, y;  ///< strictly increasing
  std::vector<double> t;     ///< s since the run's t = 0, strictly increasing; size 1 = static
  std::vector<float> u, v;
  /// 360 for a longitude axis: a query x is first shifted by whole periods into
  /// [x.front(), x.front() + period), so -10° finds a 0…360 grid's 350°. 0 = no wrapping.
  double x_period{0};
};

/// Land-masked interpolation (docs/real-data.md): the trilinear weights of the eight
/// surrounding nodes (four in space, two in time) are renormalised over the nodes that have
/// data. A point has data when those nodes carry at least half of its weight — so land
/// owns the part of a coastal cell nearest its land nodes, and the mask does not flicker
/// with rounding near a land node. Elsewhere — on land, and outside the grid's x/y extent —
/// at() is zero and hasData() false. Before the first and after the last time step the field
/// holds that step.
class GridCurrentField final : public CurrentField {
 public:
  /// Throws std::invalid_argument when sizes disagree or an axis is not strictly increasing.
  GridCurrentField(CurrentGrid grid, GridFrame frame = {});

  Vec2 at(Vec2 p, double t) const override;
  bool timeVarying() const override { return grid_.t.size() > 1; }
  bool hasData(Vec2 p, double t) const override;
  /// 1/8 of the smallest cell side in metres (at the frame's centre), at least 2 m: bilinear
  /// data is smooth within a cell, and a 70 km route in 2 m sub-legs costs the planners
  /// ~35 000 lookups per path (docs/real-data.md).
  double integrationStep() const override { return step_; }
  /// Its time steps inside (t0, t1), when every step has the same land mask (the interpolation
  /// is then linear in t between steps); nullopt when the mask changes from step to step.
  std::optional<std::vector<double>> timeBreakpoints(double t0, double t1) const override;

  const CurrentGrid& grid() const { return grid_; }
  const GridFrame& frame() const { return frame_; }
  /// Number of nodes with data in time step k.
  std::size_t seaNodes(std::size_t k) const;

 private:
  struct Sample {
    Vec2 c;
    bool data{false};
  };
  Sample sample(Vec2 p, double t) const;
  CurrentGrid grid_;
  GridFrame frame_;
  // Node spacing of each axis when it is regular (to 1e-9 of a step), else 0: a regular axis
  // finds its cell by division instead of a binary search.
  double dx_{0}, dy_{0}, dt_{0};
  double step_{kDefaultIntegrationStep};
  bool mask_fixed_{true};  ///< every time step has data at the same nodes
};

}  // namespace usvplan
