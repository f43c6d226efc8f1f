// Constant-velocity Kalman filters, one per ship, with late reports filtered in their place
// (ship_tracker.hpp). Model per axis (continuous white acceleration of spectral density q,
// Bar-Shalom, Li & Kirubarajan, "Estimation with Applications to Tracking and Navigation",
// 2001, sec. 6.2.2):
//   F(dt) = [1 dt; 0 1],   Q(dt) = q [dt^3/3 dt^2/2; dt^2/2 dt]
// AIS measures [x y vx vy] (H = I), radar [x y] (H = [I 0]). Updates use the Joseph form,
// which keeps P symmetric and positive definite whatever the rounding.
#include "usvplan/local/ship_tracker.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace usvplan {
namespace {

using Vector4 = Eigen::Matrix<double, 4, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;

/// A sigma of zero would make a measurement certain and, with q = 0, the innovation covariance
/// singular: the filter takes at least these (far below any sensor's).
constexpr double kMinPositionSigma = 1e-3;  // m
constexpr double kMinVelocitySigma = 1e-4;  // m/s
/// Recent reports kept per track for reordering, whatever the window (bounds the memory).
constexpr std::size_t kMaxKept = 1024;

struct State {
  Vector4 x;
  Matrix4 P;
  double t{0};
};

State predictState(const State& s, double t, double q) {
  const double dt = t - s.t;
  if (dt == 0.0) return s;
  Matrix4 F = Matrix4::Identity();
  F(0, 2) = F(1, 3) = dt;
  // Backwards (never asked for by the tracker) moves the mean only; noise grows forwards.
  const double h = std::max(dt, 0.0);
  Matrix4 Q = Matrix4::Zero();
  Q(0, 0) = Q(1, 1) = q * h * h * h / 3.0;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q * h * h / 2.0;
  Q(2, 2) = Q(3, 3) = q * h;
  return {F * s.x, F * s.P * F.transpose() + Q, t};
}

template <int M>
State updateState(const State& s, const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, 4>& H,
                  const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, M, M> S = H * s.P * H.transpose() + R;
  const Eigen::Matrix<double, 4, M> K = s.P * H.transpose() * S.inverse();
  const Matrix4 I_KH = Matrix4::Identity() - K * H;
  State out;
  out.x = s.x + K * (z - H * s.x);
  out.P = I_KH * s.P * I_KH.transpose() + K * R * K.transpose();
  out.t = s.t;
  return out;
}

double positionVar(const ShipReport& r) {
  const double s = std::max(r.position_sigma, kMinPositionSigma);
  return s * s;
}
double velocityVar(const ShipReport& r) {
  const double s = std::max(r.velocity_sigma, kMinVelocitySigma);
  return s * s;
}

/// A track's first state: the report itself, velocity unknown (zero, wide) for radar.
State initialState(const ShipReport& r, const TrackerParams& p) {
  State s;
  s.t = r.t_valid;
  s.x << r.position.x, r.position.y, 0.0, 0.0;
  s.P = Matrix4::Zero();
  s.P(0, 0) = s.P(1, 1) = positionVar(r);
  if (r.velocity) {
    s.x(2) = r.velocity->x;
    s.x(3) = r.velocity->y;
    s.P(2, 2) = s.P(3, 3) = velocityVar(r);
  } else {
    s.P(2, 2) = s.P(3, 3) = p.track_initial_speed_sigma * p.track_initial_speed_sigma;
  }
  return s;
}

/// `prior` (nullopt: no track yet) brought to the report's time and updated with it.
State filterReport(const std::optional<State>& prior, const ShipReport& r, const TrackerParams& p) {
  if (!prior) return initialState(r, p);
  const State s = predictState(*prior, r.t_valid, p.track_accel_psd);
  if (r.velocity) {
    const Vector4 z(r.position.x, r.position.y, r.velocity->x, r.velocity->y);
    Matrix4 R = Matrix4::Zero();
    R(0, 0) = R(1, 1) = positionVar(r);
    R(2, 2) = R(3, 3) = velocityVar(r);
    return updateState<4>(s, z, Matrix4::Identity(), R);
  }
  const Eigen::Vector2d z(r.position.x, r.position.y);
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * positionVar(r);
  return updateState<2>(s, z, H, R);
}

/// A report and the track's state after it.
struct Step {
  ShipReport report;
  State after;
};

/// One ship's track: its recent reports in time-of-validity order, each with the state after
/// it, and the state before the oldest of them (nullopt while the track's first report is
/// still kept: the track began with it).
struct Track {
  std::optional<State> before;
  std::deque<Step> steps;  // never empty

  double newest() const { return steps.back().report.t_valid; }
  const State& state() const { return steps.back().after; }

  /// Forgets the reports that left the window; the oldest forgotten becomes `before`.
  void commit(double window) {
    while (steps.size() > 1 && (steps.front().report.t_valid < newest() - window || steps.size() > kMaxKept)) {
      before = steps.front().after;
      steps.pop_front();
    }
  }
};

}  // namespace

struct ShipTracker::Impl {
  std::map<std::size_t, Track> tracks;
};

ShipTracker::ShipTracker(const TrackerParams& params) : params_(params), impl_(std::make_unique<Impl>()) {}
ShipTracker::~ShipTracker() = default;
ShipTracker::ShipTracker(ShipTracker&&) noexcept = default;
ShipTracker& ShipTracker::operator=(ShipTracker&&) noexcept = default;

ReportUse ShipTracker::add(const ShipReport& r) {
  auto it = impl_->tracks.find(r.ship);
  if (it == impl_->tracks.end()) {
    Track track;
    track.steps.push_back({r, initialState(r, params_)});
    impl_->tracks.emplace(r.ship, std::move(track));
    return ReportUse::Started;
  }
  Track& track = it->second;
  const double tau = r.t_valid;
  if (tau >= track.newest()) {
    track.steps.push_back({r, filterReport(track.state(), r, params_)});
    track.commit(params_.track_reorder_window);
    return ReportUse::Filtered;
  }
  // Late: its place is after every kept report measured no later than it.
  if (tau < track.newest() - params_.track_reorder_window) return ReportUse::Discarded;
  const auto place = std::upper_bound(track.steps.begin(), track.steps.end(), tau,
                                      [](double t, const Step& s) { return t < s.report.t_valid; });
  if (place == track.steps.begin() && track.before && tau < track.before->t) return ReportUse::Discarded;
  const auto k = static_cast<std::size_t>(place - track.steps.begin());
  std::optional<State> s = k == 0 ? track.before : std::optional<State>(track.steps[k - 1].after);
  track.steps.insert(place, Step{r, State{}});
  for (std::size_t j = k; j < track.steps.size(); ++j) {
    track.steps[j].after = filterReport(s, track.steps[j].report, params_);
    s = track.steps[j].after;
  }
  track.commit(params_.track_reorder_window);
  return ReportUse::Reordered;
}

std::vector<std::size_t> ShipTracker::dropStale(double t) {
  std::vector<std::size_t> dropped;
  for (auto it = impl_->tracks.begin(); it != impl_->tracks.end();) {
    if (t - it->second.newest() > params_.track_drop_time) {
      dropped.push_back(it->first);
      it = impl_->tracks.erase(it);
    } else {
      ++it;
    }
  }
  return dropped;
}

std::optional<TrackEstimate> ShipTracker::predict(std::size_t ship, double t) const {
  const auto it = impl_->tracks.find(ship);
  if (it == impl_->tracks.end()) return std::nullopt;
  const State& last = it->second.state();
  const State s = predictState(last, std::max(t, last.t), params_.track_accel_psd);
  TrackEstimate e;
  e.ship = ship;
  e.t = s.t;
  e.position = {s.x(0), s.x(1)};
  e.velocity = {s.x(2), s.x(3)};
  e.position_sigma = std::sqrt(0.5 * (s.P(0, 0) + s.P(1, 1)));
  e.velocity_sigma = std::sqrt(0.5 * (s.P(2, 2) + s.P(3, 3)));
  e.last_report = it->second.newest();
  return e;
}

bool ShipTracker::hasTrack(std::size_t ship) const { return impl_->tracks.count(ship) != 0; }

std::vector<std::size_t> ShipTracker::ships() const {
  std::vector<std::size_t> out;
  for (const auto& [ship, track] : impl_->tracks) out.push_back(ship);
  return out;
}

}  // namespace usvplan
