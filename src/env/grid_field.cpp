#include "usvplan/env/grid_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace usvplan {
namespace {

bool strictlyIncreasing(const std::vector<double>& a) {
  for (std::size_t i = 1; i < a.size(); ++i)
    if (!(a[i] > a[i - 1])) return false;
  return std::all_of(a.begin(), a.end(), [](double v) { return std::isfinite(v); });
}

/// Index i with a[i] <= q <= a[i+1] and the fraction of the way, or i = npos outside [a0, an].
struct Bracket {
  std::size_t i;
  double f;
};
constexpr std::size_t kOutside = static_cast<std::size_t>(-1);
constexpr double kSeaShare = 0.5 - 1e-12;  // see GridCurrentField: at least half the weight on sea nodes
Bracket bracket(const std::vector<double>& a, double q, double step) {
  if (!(q >= a.front() && q <= a.back())) return {kOutside, 0.0};
  if (step > 0.0) {
    // Rounding may land one cell off at a node: the clamped fraction makes that exact.
    const std::size_t i = std::min(static_cast<std::size_t>((q - a.front()) / step), a.size() - 2);
    return {i, std::clamp((q - a[i]) / (a[i + 1] - a[i]), 0.0, 1.0)};
  }
  auto it = std::upper_bound(a.begin(), a.end(), q);
  std::size_t i = it == a.begin() ? 0 : static_cast<std::size_t>(it - a.begin()) - 1;
  i = std::min(i, a.size() - 2);
  return {i, (q - a[i]) / (a[i + 1] - a[i])};
}

/// The spacing of an evenly spaced axis, or 0.
double smallestGap(const std::vector<double>& a) {
  double g = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < a.size(); ++i) g = std::min(g, a[i] - a[i - 1]);
  return g;
}

/// GridCurrentField::integrationStep: the smallest cell side converted to metres with the
/// frame's local scale at its centre (grid units per metre along each grid axis).
double cellStepMetres(const CurrentGrid& grid, const GridFrame& frame) {
  double gx = smallestGap(grid.x), gy = smallestGap(grid.y);  // grid units
  if (!frame.identity()) {
    const Bounds a = frame.area();
    const Vec2 c = (a.min + a.max) * 0.5;
    const Vec2 g0 = frame.toGrid(c), ge = frame.toGrid(c + Vec2{1.0, 0.0}), gn = frame.toGrid(c + Vec2{0.0, 1.0});
    // |d(grid x)/d(p)| is grid-x units per metre: a cell of gx units spans gx / that metres.
    const double ux = std::hypot(ge.x - g0.x, gn.x - g0.x), uy = std::hypot(ge.y - g0.y, gn.y - g0.y);
    if (!(ux > 0.0) || !(uy > 0.0) || !std::isfinite(ux) || !std::isfinite(uy)) return CurrentField::kDefaultIntegrationStep;
    gx /= ux;
    gy /= uy;
  }
  const double h = std::min(gx, gy) / 8.0;
  return std::isfinite(h) ? std::max(CurrentField::kDefaultIntegrationStep, h) : CurrentField::kDefaultIntegrationStep;
}

double regularStep(const std::vector<double>& a) {
  if (a.size() < 2) return 0.0;
  const double step = (a.back() - a.front()) / static_cast<double>(a.size() - 1);
  for (std::size_t i = 1; i < a.size(); ++i)
    if (std::abs(a[i] - (a.front() + step * static_cast<double>(i))) > 1e-9 * step) return 0.0;
  return step;
}

}  // namespace

GridFrame::GridFrame(Bounds area, std::size_t nx, std::size_t ny, std::vector<Vec2> coords,
                     std::vector<double> angles)
    : area_(area), nx_(nx), ny_(ny), coords_(std::move(coords)), angles_(std::move(angles)) {
  if (nx_ < 2 || ny_ < 2 || coords_.size() != nx_ * ny_ || angles_.size() != nx_ * ny_ || !(area_.width() > 0.0) ||
      !(area_.height() > 0.0))
    throw std::invalid_argument("GridFrame: needs at least 2x2 nodes, matching sizes and a non-empty area");
}

GridFrame::Cell GridFrame::cell(Vec2 p) const {
  // Fractional lattice position; clamping the cell (not the fraction) extends the edge cells
  // linearly beyond the table.
  const double gx = (p.x - area_.min.x) / area_.width() * static_cast<double>(nx_ - 1);
  const double gy = (p.y - area_.min.y) / area_.height() * static_cast<double>(ny_ - 1);
  const double ci = std::clamp(std::floor(gx), 0.0, static_cast<double>(nx_ - 2));
  const double cj = std::clamp(std::floor(gy), 0.0, static_cast<double>(ny_ - 2));
  return {static_cast<std::size_t>(ci), static_cast<std::size_t>(cj), gx - ci, gy - cj};
}

Vec2 GridFrame::toGrid(Vec2 p) const {
  if (identity()) return p;
  const Cell c = cell(p);
  const std::size_t k = c.j * nx_ + c.i;
  const Vec2 a = coords_[k], b = coords_[k + 1], d = coords_[k + nx_], e = coords_[k + nx_ + 1];
  return (a * (1 - c.fx) + b * c.fx) * (1 - c.fy) + (d * (1 - c.fx) + e * c.fx) * c.fy;
}

GridFrame::Mapped GridFrame::map(Vec2 p) const {
  if (identity()) return {p, 0.0};
  const Cell c = cell(p);
  const std::size_t k = c.j * nx_ + c.i;
  const double w00 = (1 - c.fx) * (1 - c.fy), w10 = c.fx * (1 - c.fy), w01 = (1 - c.fx) * c.fy, w11 = c.fx * c.fy;
  return {coords_[k] * w00 + coords_[k + 1] * w10 + coords_[k + nx_] * w01 + coords_[k + nx_ + 1] * w11,
          angles_[k] * w00 + angles_[k + 1] * w10 + angles_[k + nx_] * w01 + angles_[k + nx_ + 1] * w11};
}

double GridFrame::angle(Vec2 p) const {
  if (identity()) return 0.0;
  const Cell c = cell(p);
  const std::size_t k = c.j * nx_ + c.i;
  // Angles of a local frame vary by far less than pi across a cell: no wrapping needed.
  return (angles_[k] * (1 - c.fx) + angles_[k + 1] * c.fx) * (1 - c.fy) +
         (angles_[k + nx_] * (1 - c.fx) + angles_[k + nx_ + 1] * c.fx) * c.fy;
}

GridCurrentField::GridCurrentField(CurrentGrid grid, GridFrame frame) : grid_(std::move(grid)), frame_(std::move(frame)) {
  const std::size_t n = grid_.x.size() * grid_.y.size() * grid_.t.size();
  if (grid_.x.size() < 2 || grid_.y.size() < 2 || grid_.t.empty())
    throw std::invalid_argument("GridCurrentField: needs at least 2 x nodes, 2 y nodes and 1 time step");
  if (grid_.u.size() != n || grid_.v.size() != n)
    throw std::invalid_argument("GridCurrentField: u/v size " + std::to_string(grid_.u.size()) + " != nx*ny*nt " +
                                std::to_string(n));
  if (!strictlyIncreasing(grid_.x) || !strictlyIncreasing(grid_.y) || !strictlyIncreasing(grid_.t))
    throw std::invalid_argument("GridCurrentField: axes must be finite and strictly increasing");
  if (grid_.x_period < 0.0 || (grid_.x_period > 0.0 && grid_.x.back() - grid_.x.front() >= grid_.x_period))
    throw std::invalid_argument("GridCurrentField: x axis spans more than its period");
  dx_ = regularStep(grid_.x);
  dy_ = regularStep(grid_.y);
  dt_ = regularStep(grid_.t);
  step_ = cellStepMetres(grid_, frame_);
  const std::size_t per_step = grid_.x.size() * grid_.y.size();
  for (std::size_t i = per_step; i < n && mask_fixed_; ++i) {
    const bool land = std::isnan(grid_.u[i]) || std::isnan(grid_.v[i]);
    const bool land_before = std::isnan(grid_.u[i - per_step]) || std::isnan(grid_.v[i - per_step]);
    mask_fixed_ = land == land_before;
  }
}

std::optional<std::vector<double>> GridCurrentField::timeBreakpoints(double t0, double t1) const {
  if (!mask_fixed_) return std::nullopt;
  std::vector<double> inside;
  for (double t : grid_.t)
    if (t > t0 && t < t1) inside.push_back(t);
  return inside;
}

GridCurrentField::Sample GridCurrentField::sample(Vec2 p, double t) const {
  const GridFrame::Mapped m = frame_.map(p);
  Vec2 q = m.grid;
  if (grid_.x_period > 0.0) {
    const double x0 = grid_.x.front();
    q.x = x0 + std::fmod(std::fmod(q.x - x0, grid_.x_period) + grid_.x_period, grid_.x_period);
  }
  const Bracket bx = bracket(grid_.x, q.x, dx_), by = bracket(grid_.y, q.y, dy_);
  if (bx.i == kOutside || by.i == kOutside) return {};

  // Time: hold the first/last step outside the file's span.
  std::size_t k0 = 0;
  double ft = 0.0;
  const std::size_t nt = grid_.t.size();
  if (nt > 1) {
    if (t <= grid_.t.front()) {
      k0 = 0;
    } else if (t >= grid_.t.back()) {
      k0 = nt - 2;
      ft = 1.0;
    } else {
      const Bracket bt = bracket(grid_.t, t, dt_);
      k0 = bt.i;
      ft = bt.f;
    }
  }

  const std::size_t nx = grid_.x.size(), ny = grid_.y.size();
  double wsum = 0.0, su = 0.0, sv = 0.0;
  for (int dk = 0; dk < (nt > 1 ? 2 : 1); ++dk) {
    const double wt = nt > 1 ? (dk == 0 ? 1.0 - ft : ft) : 1.0;
    if (wt == 0.0) continue;
    for (int dj = 0; dj < 2; ++dj) {
      const double wy = dj == 0 ? 1.0 - by.f : by.f;
      if (wy == 0.0) continue;
      for (int di = 0; di < 2; ++di) {
        const double wx = di == 0 ? 1.0 - bx.f : bx.f;
        if (wx == 0.0) continue;
        const std::size_t idx = ((k0 + static_cast<std::size_t>(dk)) * ny + by.i + static_cast<std::size_t>(dj)) * nx +
                                bx.i + static_cast<std::size_t>(di);
        const float u = grid_.u[idx], v = grid_.v[idx];
        if (std::isnan(u) || std::isnan(v)) continue;  // land: not part of the average
        const double w = wt * wy * wx;
        wsum += w;
        su += w * static_cast<double>(u);
        sv += w * static_cast<double>(v);
      }
    }
  }
  // The weights of all eight nodes sum to 1; land owns the point when it holds most of it.
  if (wsum < kSeaShare) return {};
  const Vec2 c_grid{su / wsum, sv / wsum};
  return {m.angle == 0.0 ? c_grid : c_grid.rotated(m.angle), true};
}

Vec2 GridCurrentField::at(Vec2 p, double t) const { return sample(p, t).c; }
bool GridCurrentField::hasData(Vec2 p, double t) const { return sample(p, t).data; }

std::size_t GridCurrentField::seaNodes(std::size_t k) const {
  const std::size_t n = grid_.x.size() * grid_.y.size();
  std::size_t sea = 0;
  for (std::size_t i = k * n; i < (k + 1) * n && i < grid_.u.size(); ++i)
    sea += !(std::isnan(grid_.u[i]) || std::isnan(grid_.v[i]));
  return sea;
}

}  // namespace usvplan
