#pragma once
// DWA critics (Nav2 DWB's shape; docs/local-planners.md). Each critic is prepared once per
// control cycle with every candidate (the ones earlier critics vetoed are marked), then scores
// each surviving candidate: a benefit >= 0 (higher is better), or kVeto to drop it. The planner
// normalises each weighted critic's scores over the survivors (score / sum of scores), so the
// weights alpha, beta, gamma of eq. 16 compare unit-free shares, whatever the units or scale.
//
// Critics are built by name from the critic registry (bottom of this file), each from the same
// CriticSettings: its weight in the list (or its own default) and the parameter values, from
// which it reads its own group. A local planner is a named list of critics (local/planner.hpp).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvplan/core/parameters.hpp"
#include "usvplan/core/registry.hpp"
#include "usvplan/local/colregs.hpp"
#include "usvplan/local/colregs_params.hpp"
#include "usvplan/local/dwa.hpp"

namespace usvplan {

/// What one critic tells the later ones during a cycle (reset every cycle). The COLREGs filter
/// sets `course` when a rule dictates where to steer: the avoidance course of a give-way ship,
/// or the held course of a stand-on ship; the heading critic then aims along it.
struct DwaHints {
  bool has_course{false};
  double course{0};  ///< rad, course over ground to aim along
};

/// What every critic is built from.
struct CriticSettings {
  /// The weight the critic list gives it; nullopt: the critic's default (its weight parameter,
  /// e.g. heading_weight). Filters (weight 0) take none.
  std::optional<double> weight;
  ParamValues params;  ///< the scenario's parameter values; each critic reads its own group
};

class Critic {
 public:
  static constexpr double kVeto = -1.0;
  virtual ~Critic() = default;
  virtual const char* name() const = 0;
  /// Eq. 16's weight; 0 for a pure filter (its scores only veto).
  virtual double weight() const { return 0.0; }
  virtual void prepare(const LocalContext& /*ctx*/, const std::vector<Candidate>& /*candidates*/, DwaHints& /*hints*/) {}
  virtual double score(const Candidate& c) const = 0;
  /// After the choice: add what this critic did to the decision's note (may add nothing).
  virtual void debrief(const Candidate& /*chosen*/, std::string& /*note*/) const {}
};

/// A critic of eq. 16's weighted sum: its weight is fixed at construction (the scenario's or the
/// critic list's, else its parameter's default).
class WeightedCritic : public Critic {
 public:
  explicit WeightedCritic(double weight) : weight_(weight) {}
  double weight() const final { return weight_; }

 private:
  double weight_;
};

/// H of eq. 16: pi - |angle between the course over ground at the rollout's end and the bearing
/// from there to the target| (the classic DWA heading term, crab-aware). The target is the
/// lookahead point pushed along the line of sight by the rollouts' reach, so a rollout longer
/// than the lookahead distance is not scored as overshooting it. With a course hint (COLREGs)
/// the score is pi - |angle between the end course and the hinted course|. Both angles are
/// counted along the rollout's turn (endCourseErrorAlongTheTurn): a loop is not "on course".
/// Arrival: once the goal disc is within the rollouts' reach (and no COLREGs course is hinted),
/// the score is pi x (1 - closest approach of the rollout to the goal / (reach + tolerance)),
/// pi for every rollout that enters the disc. Scoring the end's bearing there lets a vessel whose
/// turning circle does not fit around the goal orbit it for ever at the turning radius.
/// The heading term's error (rad, signed): the course over ground `course` at the rollout's end
/// against the `wanted` course, counted along the turn the rollout makes from its first heading
/// (a full circle is an error of 2 pi, not 0). A wanted course abaft the beam (more than pi/2 from
/// the first heading) may be reached turning either way: the smaller error of the two counts.
/// H = max(0, pi - |error|).
double endCourseErrorAlongTheTurn(const Candidate& c, double course, double wanted);

class HeadingCritic final : public WeightedCritic {
 public:
  /// Default weight: heading_weight (alpha).
  explicit HeadingCritic(const CriticSettings& s);
  const char* name() const override { return "heading"; }
  void prepare(const LocalContext& ctx, const std::vector<Candidate>& candidates, DwaHints& hints) override;
  double score(const Candidate& c) const override;

 private:
  Vec2 target_;
  bool use_course_{false};
  double course_{0};
  bool arriving_{false};
  Vec2 goal_;
  double goal_tolerance_{0}, arrival_scale_{1};
};

/// V of eq. 16: the commanded surge speed.
class VelocityCritic final : public WeightedCritic {
 public:
  /// Default weight: velocity_weight (gamma).
  explicit VelocityCritic(const CriticSettings& s);
  const char* name() const override { return "velocity"; }
  double score(const Candidate& c) const override;

};

/// D of eq. 16: clearance of the rollout to the nearest obstacle (inflated islands, ships'
/// hulls moved along their velocity), capped at dwa_dist_cap.
class DistCritic final : public WeightedCritic {
 public:
  /// Default weight: dist_weight (beta).
  explicit DistCritic(const CriticSettings& s);
  const char* name() const override { return "dist"; }
  double score(const Candidate& c) const override;

 private:
  double cap_;
};

/// D* of eqs. 18-19 (reading in docs/local-planners.md): every obstacle i in play has the speed
/// factor psi_i = sum_j V_j / (V_i + sum_j V_j) (1 for an island, in [1/2, 1) for a moving ship);
/// a sample's score is min_i psi_i * min(d_i, cap): eq. 18's psi times the capped DWA dist of
/// each obstacle, the nearest in that measure counting. A fast ship at 30 m thus counts like an
/// island at 15 m or less.
class DStarCritic final : public WeightedCritic {
 public:
  /// Default weight: dist_weight (beta); the cap is dwa_dist_cap.
  explicit DStarCritic(const CriticSettings& s);
  const char* name() const override { return "dstar"; }
  void prepare(const LocalContext& ctx, const std::vector<Candidate>& candidates, DwaHints& hints) override;
  double score(const Candidate& c) const override;
  /// psi per ctx.ships entry after prepare (0 for ships not in play: no sample within the cap).
  const std::vector<double>& speedFactors() const { return psi_; }

 private:
  double cap_;
  std::vector<double> psi_;
};

/// The admissibility veto (Fox et al.'s admissible velocities, DESIGN.md "Eq. 16"): a sample is
/// dropped when its rollout touches an inflated island or comes within the hull radii of a
/// ship, or when at the rollout's end it could neither stop (u^2 / 2 max_accel) nor turn away
/// (u / max_yaw_rate) before the nearest island or a closing ship.
class AdmissibilityCritic final : public Critic {
 public:
  explicit AdmissibilityCritic(const CriticSettings& /*s*/) {}
  const char* name() const override { return "admissibility"; }
  void prepare(const LocalContext& ctx, const std::vector<Candidate>& candidates, DwaHints& hints) override;
  double score(const Candidate& c) const override;

 private:
  const LocalContext* ctx_{nullptr};
  double max_accel_{1}, max_yaw_rate_{1};
};

/// The COLREGs filter (eq. 17, Rules 8, 13-17; docs/local-planners.md). Latches each ship's
/// encounter type (EncounterLatch) and keeps only the samples its rule allows. A sample
/// "passes clear" of a ship when its rollout and the straight continuation from the rollout's
/// end stay at least dcpa_safe from it (for head-on: with the ship on our port side).
///  - head-on / crossing give-way: samples that pass clear or turn to starboard
///    (r < -turn_tolerance: eq. 17's r_i - w_c dt); for a crossing, none that crosses ahead of
///    the other ship's bow (Rule 15). While the present course does not pass clear, the heading
///    critic is told to aim along the avoidance course: the smallest alteration to starboard
///    that does (Rules 8, 16: substantial, early action). A port turn is allowed only when it
///    still passes clear (returning to the path).
///  - crossing stand-on / overtaken: keep course and speed: only the sample nearest to
///    (held speed, yaw rate that steers back to the held heading), until Rule 17(b) applies;
///    then act: an avoidance course, for a crossing to starboard only (Rule 17(c)).
///  - overtaking: keep clear: samples that pass clear, an avoidance course on either side.
/// Each constraint is applied only when it leaves a survivor (Rule 2(b): the rules give way to
/// avoiding immediate danger); a relaxed constraint is named in the note. Give-way duties to
/// one ship suspend course-keeping for another.
class ColregsCritic final : public Critic {
 public:
  explicit ColregsCritic(const CriticSettings& s) : ColregsCritic(ColregsParams::from(s.params)) {}
  explicit ColregsCritic(const ColregsParams& params);
  const char* name() const override { return "colregs"; }
  void prepare(const LocalContext& ctx, const std::vector<Candidate>& candidates, DwaHints& hints) override;
  double score(const Candidate& c) const override;
  void debrief(const Candidate& chosen, std::string& note) const override;
  const EncounterLatch& latch() const { return latch_; }

 private:
  ColregsParams params_;
  EncounterLatch latch_;
  bool hinting_{false};  ///< last cycle steered for an avoidance course (hysteresis)
  const std::vector<Candidate>* candidates_{nullptr};
  std::vector<char> keep_;
  std::string note_;
};

// ---------------------------------------------------------------------------------------------
// The registry (critic names in a local planner's list)

struct CriticEntry {
  std::string name;
  std::string summary;  ///< one line for help texts and docs
  bool filter{false};   ///< vetoes only (weight 0): a list may not give it a weight
  std::vector<const ParamGroup*> params;  ///< the parameter groups it reads
  std::function<std::unique_ptr<Critic>(const CriticSettings&)> make;
};

/// Every critic: the built-in ones (src/local/registry.cpp), then those registered.
Registry<CriticEntry>& criticRegistry();
/// One line, for a critic defined outside the library (a test, a program of one's own).
inline const CriticEntry& registerCritic(CriticEntry entry) { return criticRegistry().add(std::move(entry)); }
/// Builds a critic by name (InputError for an unknown one, or a weight given to a filter).
std::unique_ptr<Critic> makeCritic(const std::string& name, const CriticSettings& settings);

}  // namespace usvplan
