#pragma once
// Swept collision tests, judged continuously between control steps: a 1 s (or even 0.1 s)
// sampling of positions misses two fast hulls that cross between samples, so every test here
// takes the motion over the whole step. Over a step every body moves linearly (its start and
// end positions), which is exact for constant-velocity ships and accurate to O(dt^2) for the
// own ship's arc.
#include <optional>
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/env/obstacles.hpp"

namespace usvplan {

/// Where in a step, as fractions in [0, 1], a contact holds: from `enter` to `exit`.
/// exit == 1 means still in contact at the end of the step.
struct StepInterval {
  double enter{0};
  double exit{0};
};

/// Closest approach of two points moving linearly a0 -> a1 and b0 -> b1 over the same step.
struct Approach {
  double fraction{0};  ///< in [0, 1], when it happens
  double distance{0};  ///< centre distance then
};
Approach closestApproach(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

/// When two discs whose radii sum to `radius_sum`, moving linearly a0 -> a1 and b0 -> b1,
/// overlap (centre distance <= radius_sum) during the step; nullopt when they never do.
std::optional<StepInterval> discContact(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, double radius_sum);

/// A disc of `radius` whose centre moves a -> b against one island outline.
struct IslandContact {
  int island{-1};
  StepInterval
      when;  ///< enter: first touch (bisection to 1e-6 of the step); exit: 1 if still touching at b, else = enter
};
/// Every island of `islands` the swept disc touches (outline within `radius` of the segment
/// [a, b], which is ObstacleMap::segmentClearance <= radius; a segment wholly inside counts),
/// in island order.
std::vector<IslandContact> islandContacts(const ObstacleMap& islands, Vec2 a, Vec2 b, double radius);

/// One event per contact: entering contact starts an event, and the two must separate (be
/// apart at a step boundary, or part within a step) before another contact counts.
class ContactLatch {
 public:
  /// Feeds one step's contact (nullopt: none). True when this step starts a new event.
  bool update(const std::optional<StepInterval>& contact);
  bool inContact() const { return in_contact_; }

 private:
  bool in_contact_{false};
};

}  // namespace usvplan
