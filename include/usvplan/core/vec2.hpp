#pragma once
// Plane vectors and angle helpers. Frame: x east, y north, angles in radians counter-clockwise
// from east (mathematical convention), as in the scenario format.
#include <cmath>
#include <limits>
#include <numbers>

namespace usvplan {

struct Vec2 {
  double x{0.0};
  double y{0.0};

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(const Vec2&) const = default;

  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  /// z component of the 3-D cross product: > 0 when o is counter-clockwise of *this.
  constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
  constexpr double squaredNorm() const { return x * x + y * y; }
  /// sqrt(x² + y²); std::hypot only where the squares would overflow or underflow. hypot's
  /// extra care cost a tenth of the planners' time, and no value in range needs it.
  double norm() const {
    const double s = x * x + y * y;
    if (s >= std::numeric_limits<double>::min() && s <= std::numeric_limits<double>::max()) return std::sqrt(s);
    return std::hypot(x, y);
  }
  /// Angle of the vector, (-pi, pi], counter-clockwise from east.
  double angle() const { return std::atan2(y, x); }
  Vec2 normalized() const { const double n = norm(); return n > 0.0 ? Vec2{x / n, y / n} : Vec2{}; }
  /// Rotated +90 degrees (to the left / port of a vector pointing ahead).
  constexpr Vec2 perp() const { return {-y, x}; }
  Vec2 rotated(double a) const {
    const double c = std::cos(a), s = std::sin(a);
    return {c * x - s * y, s * x + c * y};
  }
  bool finite() const { return std::isfinite(x) && std::isfinite(y); }

  static Vec2 polar(double r, double a) { return {r * std::cos(a), r * std::sin(a)}; }
};

constexpr Vec2 operator*(double s, Vec2 v) { return v * s; }
inline double distance(Vec2 a, Vec2 b) { return (a - b).norm(); }

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  double w = std::fmod(a + kPi, kTwoPi);
  if (w <= 0.0) w += kTwoPi;
  return w - kPi;
}

/// Signed smallest rotation from `from` to `to`, in (-pi, pi]. Positive = counter-clockwise (port).
inline double angleDiff(double to, double from) { return wrapAngle(to - from); }

/// Distance from point p to the segment [a, b].
inline double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0.0 ? (p - a).dot(ab) / l2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return distance(p, a + ab * t);
}

}  // namespace usvplan
