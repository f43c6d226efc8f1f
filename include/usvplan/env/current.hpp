#pragma once
// Ocean-current fields behind one interface: current(position, time) -> velocity (m/s).
// The paper's eddy (eq. 1), a Lamb–Oseen vortex, a uniform current, their sum, the
// time-varying field of scene 3, and (grid.hpp) gridded NetCDF data.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "usvplan/core/vec2.hpp"

namespace usvplan {

class CurrentField {
 public:
  virtual ~CurrentField() = default;
  /// Water velocity over ground at `p` (m) and time `t` (s since the run's start).
  virtual Vec2 at(Vec2 p, double t) const = 0;
  /// False when at(p, t) does not depend on t (planners may then cache).
  virtual bool timeVarying() const { return false; }
  /// Where the field has no data (land in a gridded file). Default: data everywhere.
  virtual bool hasData(Vec2 /*p*/, double /*t*/) const { return true; }
  /// Sub-leg length (m) with which eq. 6 is integrated along a leg (cost/sailing_time.hpp):
  /// short against the distance over which the field changes. 2 m for the analytic fields
  /// (eddies of tens to hundreds of metres); a gridded field says 1/8 of its cell; a field
  /// that does not vary in space says +inf (one sub-leg per leg is exact).
  virtual double integrationStep() const { return kDefaultIntegrationStep; }
  static constexpr double kDefaultIntegrationStep = 2.0;  ///< m
  /// The times in (t0, t1) where the field's time dependence changes slope, when between them
  /// the velocity at every point is linear in t (a gridded field interpolates linearly between
  /// its time steps). |v| is then convex between breakpoints, so its largest value over
  /// [t0, t1] at a point is at t0, t1 or a breakpoint: the planners' speed bound samples only
  /// those (global/grid.cpp). nullopt when the field is not piecewise linear in time (the
  /// eddies of scene 3); empty when it does not vary in time.
  virtual std::optional<std::vector<double>> timeBreakpoints(double /*t0*/, double /*t1*/) const {
    if (timeVarying()) return std::nullopt;
    return std::vector<double>{};
  }
};

/// How an eddy turns eq. 1's coefficients into a velocity; see docs/paper-notes.md.
enum class EddyModel {
  /// Default. Eq. 1 with sgn(a_y) applied to both rotational terms: a spiral sink whose
  /// turning sense is sgn(a_y) (counter-clockwise for a_y > 0). Identical to eq. 1 as
  /// printed when a_y > 0.
  Spiral,
  /// Eq. 1 exactly as printed. For a_y < 0 it degenerates to a flow along (1, 1) only.
  Literal,
  /// Divergence-free Lamb–Oseen vortex with the same peak speed and turning sense.
  LambOseen,
};

struct Eddy {
  Vec2 center;
  Vec2 a;                 ///< eq. 1's strength coefficients (a_x, a_y), m^2/s
  double core_radius{0};  ///< m; inside it f = core_radius^2 (solid-body core, continuous at the rim)
  EddyModel model{EddyModel::Spiral};

  Vec2 velocity(Vec2 p) const;
  /// The eddy's peak speed: the largest speed of this eddy alone, reached on the core rim
  /// (sqrt(2)·max(|a_x|, |a_y|)/core_radius for Spiral). Infinite when core_radius == 0.
  double peakSpeed() const;
  /// The same eddy with |a| scaled so that peakSpeed() == speed.
  Eddy withPeakSpeed(double speed) const;
};

/// Sum of eddies plus a uniform part: scene 1's field.
class EddyField final : public CurrentField {
 public:
  explicit EddyField(std::vector<Eddy> eddies, Vec2 uniform = {}) : eddies_(std::move(eddies)), uniform_(uniform) {}
  Vec2 at(Vec2 p, double t) const override;
  const std::vector<Eddy>& eddies() const { return eddies_; }
  Vec2 uniform() const { return uniform_; }
  /// No eddies: a uniform flow, exact in one sub-leg.
  double integrationStep() const override {
    return eddies_.empty() ? std::numeric_limits<double>::infinity() : kDefaultIntegrationStep;
  }

 private:
  std::vector<Eddy> eddies_;
  Vec2 uniform_;
};

class UniformField final : public CurrentField {
 public:
  explicit UniformField(Vec2 c) : c_(c) {}
  Vec2 at(Vec2, double) const override { return c_; }
  double integrationStep() const override { return std::numeric_limits<double>::infinity(); }  ///< exact in one

 private:
  Vec2 c_;
};

/// Sum of fields (e.g. gridded data plus an eddy).
class SumField final : public CurrentField {
 public:
  explicit SumField(std::vector<std::shared_ptr<const CurrentField>> parts) : parts_(std::move(parts)) {}
  Vec2 at(Vec2 p, double t) const override;
  bool timeVarying() const override;
  bool hasData(Vec2 p, double t) const override;
  double integrationStep() const override;  ///< the finest of the parts'
  /// The union of the parts' (a sum of piecewise linear functions is piecewise linear); nullopt
  /// when a part has none.
  std::optional<std::vector<double>> timeBreakpoints(double t0, double t1) const override;

 private:
  std::vector<std::shared_ptr<const CurrentField>> parts_;
};

/// Scene 3 (paper 4.3): every `period` s each eddy centre jumps to a uniformly random point
/// within `center_jitter` of its home and its peak speed is redrawn uniformly in
/// [peak_lo, peak_hi]. The draw for epoch k = floor(t / period) is a pure function of
/// (seed, k, eddy index), so at(p, t) is thread-safe and reproducible in any query order.
/// Epoch 0 (t in [0, period)) is drawn too: the planner starts on a live field.
struct CurrentVariation {
  double center_jitter{0};
  double peak_lo{0}, peak_hi{0};
  double period{1};
  std::uint64_t seed{0};
};

class TimeVaryingEddyField final : public CurrentField {
 public:
  TimeVaryingEddyField(std::vector<Eddy> home, Vec2 uniform, CurrentVariation v);
  Vec2 at(Vec2 p, double t) const override;
  bool timeVarying() const override { return true; }
  /// The eddies as they are during epoch containing t.
  std::vector<Eddy> eddiesAt(double t) const;
  Eddy eddyAt(std::size_t i, double t) const;
  const std::vector<Eddy>& home() const { return home_; }
  const CurrentVariation& variation() const { return v_; }
  /// Start time of the epoch containing t (the field is constant on [epochStart, epochStart+period)).
  double epochStart(double t) const;

 private:
  Eddy drawEddy(std::size_t i, std::int64_t epoch) const;  ///< eddy i during epoch `epoch`

  /// Epochs drawn ahead in the constructor: those starting in [0, kTableHorizon) s, at most
  /// kMaxTableEddies eddies in all (the rest are drawn per query, with the same result).
  static constexpr double kTableHorizon = 3600.0;
  static constexpr std::size_t kMaxTableEddies = std::size_t{1} << 16;

  std::vector<Eddy> home_;
  Vec2 uniform_;
  CurrentVariation v_;
  std::size_t table_epochs_{0};
  std::vector<Eddy> table_;  ///< epoch-major: table_[k * home_.size() + i]
};

struct Bounds {
  Vec2 min, max;
  bool contains(Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
};

struct FieldMaximum {
  double speed{0};
  Vec2 where;
};
/// Strongest current on a regular grid of spacing h over the bounds at time t.
FieldMaximum strongestCurrent(const CurrentField& field, const Bounds& b, double h, double t = 0.0);

}  // namespace usvplan
