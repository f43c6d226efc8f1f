// Constant-velocity Kalman filters, one per ship, with late reports filtered in their place
// (ship_tracker.hpp). Model per axis (continuous white acceleration of spectral density q,
// Bar-Shalom, Li & Kirubarajan, "Estimation with Applications to Tracking and Navigation",
// 2001, sec. 6.2.2):
//   F(dt) = [1 dt; 0 1],   Q(dt) = q [dt^3/3 dt^2/2; dt^2/2 dt]
// AIS measures [x y vx vy] (H = I), radar [x y] (H = [I 0]). Updates use the Joseph form,
// which keeps P symmetric and positive definite whatever the rounding.
//
// With track_steady_accel_psd below track_accel_psd a track is an interacting multiple model
// (IMM, ibid. sec. 11.6.6) of two such filters: a steady mode (a ship holding its course and
// speed, small q) and a manoeuvring mode (q = track_accel_psd). Why: one filter must choose
// between averaging the reports of a ship that holds course (small q) and following one that
// turns (large q); at sea most ships hold course most of the time, and the planner's doubt
// about a track (its sigmas) is what decides Rules 17 and 15 on a track. The mode switches with
// probability 1 - exp(-dt / track_mode_sojourn) between reports (a Markov chain in continuous
// time, so irregular report intervals are handled), and the modes' likelihoods decide which is
// believed. Otherwise a track is the single filter, exactly as before the IMM.
#include "usvplan/local/ship_tracker.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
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
  Vector4 x{Vector4::Zero()};
  Matrix4 P{Matrix4::Zero()};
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

/// The Kalman update; `log_likelihood` (if given) receives log N(innovation; 0, S), which the
/// IMM weighs its modes by.
template <int M>
State updateState(const State& s, const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, 4>& H,
                  const Eigen::Matrix<double, M, M>& R, double* log_likelihood = nullptr) {
  const Eigen::Matrix<double, M, M> S = H * s.P * H.transpose() + R;
  const Eigen::Matrix<double, M, M> S_inv = S.inverse();
  const Eigen::Matrix<double, 4, M> K = s.P * H.transpose() * S_inv;
  const Matrix4 I_KH = Matrix4::Identity() - K * H;
  const Eigen::Matrix<double, M, 1> innovation = z - H * s.x;
  if (log_likelihood) {
    constexpr double kLog2Pi = 1.8378770664093453;
    *log_likelihood = -0.5 * (innovation.dot(S_inv * innovation) + std::log(S.determinant()) + M * kLog2Pi);
  }
  State out;
  out.x = s.x + K * innovation;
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

/// One filter's first state: the report itself, velocity unknown (zero, wide) for radar.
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

/// `s`, already predicted to the report's time, updated with it.
State updateWith(const State& s, const ShipReport& r, double* log_likelihood) {
  if (r.velocity) {
    const Vector4 z(r.position.x, r.position.y, r.velocity->x, r.velocity->y);
    Matrix4 R = Matrix4::Zero();
    R(0, 0) = R(1, 1) = positionVar(r);
    R(2, 2) = R(3, 3) = velocityVar(r);
    return updateState<4>(s, z, Matrix4::Identity(), R, log_likelihood);
  }
  const Eigen::Vector2d z(r.position.x, r.position.y);
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * positionVar(r);
  return updateState<2>(s, z, H, R, log_likelihood);
}

/// What a track believes: one filter state per mode and the modes' probabilities. One mode is
/// the plain filter; two are the IMM's steady (0) and manoeuvring (1) modes.
struct Belief {
  std::array<State, 2> mode;
  std::array<double, 2> mu{1.0, 0.0};
  int modes{1};

  double t() const { return mode[0].t; }
};

bool usesImm(const TrackerParams& p) { return p.track_steady_accel_psd < p.track_accel_psd; }

double modeAccelPsd(const TrackerParams& p, const Belief& b, int j) {
  return b.modes == 2 && j == 0 ? p.track_steady_accel_psd : p.track_accel_psd;
}

/// The modes weighted into one Gaussian: the weighted mean, and the covariance with the
/// spread of the modes' means counted.
State mixture(const std::array<State, 2>& modes, const std::array<double, 2>& weight) {
  State s;
  s.t = modes[0].t;
  for (int i = 0; i < 2; ++i) s.x += weight[i] * modes[i].x;
  for (int i = 0; i < 2; ++i) {
    const Vector4 d = modes[i].x - s.x;
    s.P += weight[i] * (modes[i].P + d * d.transpose());
  }
  return s;
}

/// The IMM's interaction step brought to time t: each mode's filter started from the mixture
/// the mode-switch chain gives over t - b.t() and predicted to t, with the modes' probabilities
/// as the chain predicts them before any measurement at t (ibid. sec. 11.6.6, steps 1-2).
Belief mixAndPredict(const Belief& b, double t, const TrackerParams& p) {
  Belief out = b;
  if (b.modes == 1) {
    out.mode[0] = predictState(b.mode[0], t, p.track_accel_psd);
    return out;
  }
  const double dt = std::max(t - b.t(), 0.0);
  const double stay = std::exp(-dt / p.track_mode_sojourn);
  const double pi[2][2] = {{stay, 1.0 - stay}, {1.0 - stay, stay}};  // pi[i][j]: from mode i to j
  for (int j = 0; j < 2; ++j) {
    const double c = pi[0][j] * b.mu[0] + pi[1][j] * b.mu[1];
    out.mu[j] = c;
    // c <= 0 is unreachable with both probabilities in (0, 1); the mode is then kept as it was.
    const State mixed =
        c <= 0.0 ? b.mode[j] : mixture(b.mode, {pi[0][j] * b.mu[0] / c, pi[1][j] * b.mu[1] / c});
    out.mode[j] = predictState(mixed, t, modeAccelPsd(p, b, j));
  }
  return out;
}

/// The modes combined into one estimate: the mixture's mean and covariance (its spread counted).
State combined(const Belief& b) { return b.modes == 1 ? b.mode[0] : mixture(b.mode, b.mu); }

/// A track's first belief: the report itself, velocity unknown (zero, wide) for radar; with
/// the IMM, both modes start there, equally likely (the chain's stationary split).
Belief initialBelief(const ShipReport& r, const TrackerParams& p) {
  Belief b;
  b.mode[0] = b.mode[1] = initialState(r, p);
  if (usesImm(p)) {
    b.modes = 2;
    b.mu = {0.5, 0.5};
  }
  return b;
}

/// `prior` (nullopt: no track yet) brought to the report's time and updated with it.
Belief filterReport(const std::optional<Belief>& prior, const ShipReport& r, const TrackerParams& p) {
  if (!prior) return initialBelief(r, p);
  Belief b = mixAndPredict(*prior, r.t_valid, p);
  if (b.modes == 1) {
    b.mode[0] = updateWith(b.mode[0], r, nullptr);
    return b;
  }
  std::array<double, 2> ll{};
  for (int j = 0; j < 2; ++j) b.mode[j] = updateWith(b.mode[j], r, &ll[j]);
  // mu_j proportional to likelihood_j c_j, in logs so that a far-off report underflows neither.
  const double top = std::max(ll[0], ll[1]);
  std::array<double, 2> w{};
  for (int j = 0; j < 2; ++j) w[j] = b.mu[j] * std::exp(ll[j] - top);
  const double sum = w[0] + w[1];
  if (sum > 0.0 && std::isfinite(sum)) {
    // A floor keeps either mode able to come back (a probability of exactly 0 would stay 0).
    constexpr double kMinModeProbability = 1e-6;
    for (int j = 0; j < 2; ++j) b.mu[j] = std::clamp(w[j] / sum, kMinModeProbability, 1.0 - kMinModeProbability);
  }
  return b;
}

/// A report and the track's state after it.
struct Step {
  ShipReport report;
  Belief after;
};

/// One ship's track: its recent reports in time-of-validity order, each with the state after
/// it, and the state before the oldest of them (nullopt while the track's first report is
/// still kept: the track began with it).
struct Track {
  std::optional<Belief> before;
  std::deque<Step> steps;  // never empty

  double newest() const { return steps.back().report.t_valid; }
  const Belief& state() const { return steps.back().after; }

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
    track.steps.push_back({r, initialBelief(r, params_)});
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
  if (place == track.steps.begin() && track.before && tau < track.before->t()) return ReportUse::Discarded;
  const auto k = static_cast<std::size_t>(place - track.steps.begin());
  std::optional<Belief> s = k == 0 ? track.before : std::optional<Belief>(track.steps[k - 1].after);
  track.steps.insert(place, Step{r, Belief{}});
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
  const Belief& last = it->second.state();
  const State s = combined(mixAndPredict(last, std::max(t, last.t()), params_));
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
