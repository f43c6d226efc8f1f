// OMPL 1.5.2 as a peer: ompl-rrtstar (Karaman & Frazzoli 2011), ompl-informed-rrtstar (Gammell,
// Srinivasa & Barfoot 2014) and ompl-bitstar (Gammell, Barfoot & Srinivasa 2015), planning on
// the same problem as usvplan's own planners (docs/benchmarks.md, "OMPL as a peer"):
//
//   space      RealVectorStateSpace(2) over the scenario bounds
//   validity   inside the bounds and outside every inflated island (eq. 2)
//   motions    ObstacleMap::segmentFree on the inflated islands: exact segments, no stepping
//   objective  eq. 6 sailing time of the leg in the direction of travel, +inf where the current
//              forbids it; asymmetric (isSymmetric() false); heuristics |b - a| / (V + c_max)
//   goal       GoalState at the goal point (threshold 1 nm: the path ends at the goal, as usvplan's do)
//
// Why the current lives in the objective and not in the motion validator: RRTstar reuses a
// validity check made nbh -> new when it rewires new -> nbh, so a direction-dependent validator
// would be wrong; an infinite motion cost is never preferred. The solution path is NOT
// simplified: 1.5.2's PathSimplifier shortens by length, ignoring the objective.
//
// Determinism: ompl::RNG::setSeed is process-global and may be set only once, so it cannot give
// each run its own seed. 1.5.2 offers RNG::setLocalSeed on an instance instead, and every RNG
// that shapes the result is reachable: the planner's own (goal bias; RRTstar::rng_ is protected,
// reached by a subclass), the state samplers (our allocator builds them with local seeds) and
// the informed sampler (our objective builds it). All seeds derive from the caller's Rng, so the
// same seed gives the same path bit for bit. The RNGs that stay unseeded (GNAT's pivot choice,
// BIT*'s ImplicitGraph::rng_) change the nearest-neighbour structure's layout, not its exact
// answers.
//
// In a time-varying field OMPL's motionCost has no clock, so these planners price every leg on
// the field frozen at the request's start time; the reported sailing time is recomputed on the
// live field by finalizePlanResult like every other planner's.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include <fmt/format.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "factories.hpp"
#include "ompl_planners.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/core/timer.hpp"
#include "usvplan/cost/sailing_time.hpp"
#include "usvplan/global/sampling_params.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace usvplan::detail {
namespace {

Vec2 toVec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

/// Hands out 32-bit seeds for OMPL's RNG instances, all derived from the caller's seed, in the
/// order OMPL asks for them (which is itself deterministic).
class SeedSource {
 public:
  explicit SeedSource(std::uint64_t seed) : rng_(seed) {}
  std::uint32_t next() { return static_cast<std::uint32_t>(rng_.next() >> 32); }

 private:
  Rng rng_;
};

class SeededRealVectorSampler final : public ob::RealVectorStateSampler {
 public:
  SeededRealVectorSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// Bounds the informed rejection sampling. BIT*'s batch generation (ImplicitGraph::updateSamples)
/// loops without consulting the termination condition, so a rejection sampler that keeps failing
/// (an informed shell that holds almost no state) kept it there for ever: --time-limit could not
/// stop it (found by `usvplan robust`). Once the CPU deadline or the draw cap is passed, the
/// samplers return plain uniform states (valid samples, just not informed ones), BIT* finishes its
/// batch and the termination condition ends the solve.
struct SamplingBudget {
  double cpu_deadline{kInfinity};  ///< threadCpuSeconds() value
  std::uint64_t max_draws{50'000'000};
  std::uint64_t draws{0};
  bool spent{false};
  bool draw() {
    if (spent) return true;
    ++draws;
    if (draws > max_draws || ((draws & 1023u) == 0 && cpu_deadline < kInfinity && threadCpuSeconds() > cpu_deadline))
      spent = true;
    return spent;
  }
};

/// Rejection sampling of the informed set (heuristic solution cost below the best so far), as
/// OMPL's RejectionInfSampler but drawing from a seeded sampler. The direct ellipse sampler
/// only suits path length; rejection works for any admissible heuristic, ours included.
class SeededRejectionSampler final : public ob::InformedSampler {
 public:
  SeededRejectionSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls,
                         std::shared_ptr<SamplingBudget> budget)
      : ob::InformedSampler(pdef, max_calls), base_(space_->allocStateSampler()), budget_(std::move(budget)) {}

  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override {
    for (unsigned int i = 0; i < numIters_; ++i) {
      base_->sampleUniform(state);
      if (budget_->draw()) return true;
      if (opt_->isCostBetterThan(heuristicSolnCost(state), max_cost)) return true;
    }
    return false;
  }
  bool sampleUniform(ob::State* state, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
    for (unsigned int i = 0; i < numIters_; ++i) {
      base_->sampleUniform(state);
      if (budget_->draw()) return true;
      const ob::Cost h = heuristicSolnCost(state);
      if (opt_->isCostBetterThan(h, max_cost) && !opt_->isCostBetterThan(h, min_cost)) return true;
    }
    return false;
  }
  bool hasInformedMeasure() const override { return false; }
  double getInformedMeasure(const ob::Cost&) const override { return space_->getMeasure(); }
  double getInformedMeasure(const ob::Cost&, const ob::Cost&) const override { return space_->getMeasure(); }

 private:
  ob::StateSamplerPtr base_;
  std::shared_ptr<SamplingBudget> budget_;
};

class ScenarioValidity final : public ob::StateValidityChecker {
 public:
  ScenarioValidity(const ob::SpaceInformationPtr& si, const Scenario& s) : ob::StateValidityChecker(si), s_(s) {}
  bool isValid(const ob::State* state) const override {
    const Vec2 p = toVec(state);
    return s_.bounds.contains(p) && !s_.inflated_islands.inside(p);
  }

 private:
  const Scenario& s_;
};

/// Exact segment test against the inflated islands (the bounds are convex, so a segment between
/// two states inside them stays inside).
class SegmentValidator final : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const Scenario& s) : ob::MotionValidator(si), s_(s) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Vec2 a = toVec(s1), b = toVec(s2);
    const bool ok = s_.bounds.contains(a) && s_.bounds.contains(b) && s_.inflated_islands.segmentFree(a, b);
    if (ok) ++valid_; else ++invalid_;
    return ok;
  }

  /// Only planners that extend up to an obstacle call this (none of ours do): bisects for the
  /// last free fraction of the segment to within 1 mm.
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    const Vec2 a = toVec(s1), b = toVec(s2);
    double lo = 0.0, hi = 1.0;
    const double len = distance(a, b);
    while ((hi - lo) * len > 1e-3) {
      const double mid = 0.5 * (lo + hi);
      const Vec2 m = a + (b - a) * mid;
      if (s_.bounds.contains(m) && s_.inflated_islands.segmentFree(a, m)) lo = mid; else hi = mid;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    last_valid.second = lo;
    return false;
  }

 private:
  const Scenario& s_;
};

/// Eq. 6 sailing time, in the direction of travel.
class SailingTimeObjective final : public ob::OptimizationObjective {
 public:
  SailingTimeObjective(const ob::SpaceInformationPtr& si, const Scenario& s, double t0, double top_speed,
                       std::shared_ptr<SamplingBudget> budget)
      : ob::OptimizationObjective(si), field_(*s.current), speed_(s.vessel.speed), t0_(t0),
        inv_top_speed_(1.0 / top_speed), budget_(std::move(budget)) {
    description_ = "sailing time (eq. 6)";
    setCostToGoHeuristic([this](const ob::State* state, const ob::Goal* goal) {
      const auto* region = goal->as<ob::GoalRegion>();
      return ob::Cost(std::max(region->distanceGoal(state) - region->getThreshold(), 0.0) * inv_top_speed_);
    });
  }

  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(legTime(field_, toVec(s1), toVec(s2), speed_, t0_));
  }
  bool isSymmetric() const override { return false; }
  /// Admissible: no leg is sailed faster than V + c_max over ground.
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(distance(toVec(s1), toVec(s2)) * inv_top_speed_);
  }
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override {
    return std::make_shared<SeededRejectionSampler>(pdef, max_calls, budget_);
  }

 private:
  const CurrentField& field_;
  double speed_, t0_, inv_top_speed_;
  std::shared_ptr<SamplingBudget> budget_;
};

/// RRTstar with its goal-bias RNG seeded and its tree size visible.
template <class Base>
class Seeded final : public Base {
 public:
  explicit Seeded(const ob::SpaceInformationPtr& si) : Base(si) {}
  void seed(std::uint32_t s) { this->rng_.setLocalSeed(s); }
  std::size_t treeSize() const { return this->nn_ ? this->nn_->size() : 0; }
};

enum class Kind { RrtStar, InformedRrtStar, BitStar };

void quietOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

/// The strongest current over the bounds at t0 on a 200 x 200 grid, padded by 10% (the grid
/// can fall just beside an eddy's rim, where the peak is).
double topCurrent(const Scenario& s, double t0) {
  const double h = std::max(std::max(s.bounds.width(), s.bounds.height()) / 200.0, 1e-3);
  return 1.1 * strongestCurrent(*s.current, s.bounds, h, t0).speed;
}

struct OmplProblem {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  double top_speed{0};
};

/// The space, validity checker, motion validator, objective and goal of a request.
OmplProblem makeProblem(const Scenario& s, const PlanRequest& request, const std::shared_ptr<SeedSource>& seeds,
                        std::shared_ptr<SamplingBudget> budget = std::make_shared<SamplingBudget>()) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, s.bounds.min.x);
  bounds.setLow(1, s.bounds.min.y);
  bounds.setHigh(0, s.bounds.max.x);
  bounds.setHigh(1, s.bounds.max.y);
  space->setBounds(bounds);
  space->setStateSamplerAllocator([seeds](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
    return std::make_shared<SeededRealVectorSampler>(sp, seeds->next());
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ScenarioValidity>(si, s));
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, s));
  si->setup();

  const double top_speed = s.vessel.speed + topCurrent(s, request.t0);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal_state(space);
  start[0] = request.start.x;
  start[1] = request.start.y;
  goal_state[0] = request.goal.x;
  goal_state[1] = request.goal.y;
  pdef->addStartState(start);
  auto goal = std::make_shared<ob::GoalState>(si);
  goal->setState(goal_state);
  // The goal point itself, not the tolerance disc: every usvplan planner ends its path at the
  // goal, and RRTstar stopping on the near rim of a 10 m disc would gain ~1 s on scene 1.
  // Not 0: 1.5.2's GoalRegion::isSatisfied tests distance < threshold (strictly), so with 0
  // RRTstar never accepts the goal sample it has just copied and reports only an approximate
  // solution. A nanometre is "the goal point" for any vessel.
  goal->setThreshold(1e-9);
  pdef->setGoal(goal);
  pdef->setOptimizationObjective(std::make_shared<SailingTimeObjective>(si, s, request.t0, top_speed, std::move(budget)));
  return {si, pdef, top_speed};
}

class OmplPlanner final : public GlobalPlanner {
 public:
  OmplPlanner(Kind kind, std::string name, const SamplingParams& params)
      : kind_(kind), name_(std::move(name)), params_(params) {}
  std::string name() const override { return name_; }
  GlobalPlannerTraits traits() const override { return {.peer = true}; }

 protected:
  PlanResult solve(const PlanRequest& request, Rng& rng, const Stopwatch& clock) override;

 private:
  Kind kind_;
  std::string name_;
  SamplingParams params_;
};

PlanResult OmplPlanner::solve(const PlanRequest& request, Rng& rng, const Stopwatch&) {
  quietOmpl();
  const Scenario& s = *request.scenario;
  PlanResult result;
  result.planner = name_;

  auto seeds = std::make_shared<SeedSource>(rng.next());
  auto sampling = std::make_shared<SamplingBudget>();
  if (request.budget.time_limit) sampling->cpu_deadline = threadCpuSeconds() + *request.budget.time_limit;
  const OmplProblem problem = makeProblem(s, request, seeds, sampling);
  const auto& si = problem.si;
  const auto& pdef = problem.pdef;
  const double top_speed = problem.top_speed;

  // Budget: iterations (default: rrt_iterations, as usvplan's sampling planners), CPU time, tree size.
  const bool deadline_only = request.budget.time_limit && !request.budget.iterations;
  const std::uint64_t max_iterations =
      request.budget.iterations.value_or(deadline_only ? UINT64_MAX : static_cast<std::uint64_t>(params_.rrt_iterations));
  const double time_limit = request.budget.time_limit.value_or(kInfinity);
  const std::size_t max_nodes = request.budget.max_nodes.value_or(kDefaultMaxNodes);
  const double cpu0 = threadCpuSeconds();

  ob::PlannerPtr planner;
  std::function<std::uint64_t()> iterations;
  std::function<std::size_t()> tree_size;
  if (kind_ == Kind::BitStar) {
    // 1.5.2's BIT* defaults to k-nearest neighbourhoods and then insists on the name "kBITstar".
    auto bit = std::make_shared<og::BITstar>(si, "kBITstar");
    bit->setConsiderApproximateSolutions(false);
    iterations = [p = bit.get()] { return static_cast<std::uint64_t>(p->numIterations()); };
    // BIT*'s vertex count is only exposed as a progress property (a string).
    tree_size = [p = bit.get()] {
      return static_cast<std::size_t>(std::stoull(p->getPlannerProgressProperties().at("current graph vertices INTEGER")()));
    };
    planner = bit;
  } else {
    auto setupStar = [&](auto star) {
      star->seed(seeds->next());
      // r-disc neighbourhoods, radius min(r_rrg (log n / n)^(1/2), range), range = M: the same cap
      // as usvplan's rrtstar. Not OMPL's default k-nearest: 1.5.2 prices all k neighbours
      // (motionCost, an integral here) before it drops those beyond the range, ~50x slower per
      // iteration for the same tree (docs/benchmarks.md).
      star->setKNearest(false);
      star->setRange(params_.sampling_range);
      iterations = [p = star.get()] { return static_cast<std::uint64_t>(p->numIterations()); };
      tree_size = [p = star.get()] { return p->treeSize(); };
      planner = star;
    };
    if (kind_ == Kind::RrtStar) setupStar(std::make_shared<Seeded<og::RRTstar>>(si));
    else setupStar(std::make_shared<Seeded<og::InformedRRTstar>>(si));
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  std::string stopped_by = "iterations";
  std::uint64_t size_checks = 0;
  const ob::PlannerTerminationCondition ptc([&] {
    if (iterations() >= max_iterations) return true;
    if (time_limit < kInfinity && threadCpuSeconds() - cpu0 >= time_limit) {
      stopped_by = "time limit reached";
      return true;
    }
    // BIT*'s count is a string property built on each call: read it every 64th call only.
    const bool look = kind_ != Kind::BitStar || (++size_checks & 63u) == 0;
    if (look && tree_size() >= max_nodes) {
      stopped_by = "node limit reached";
      return true;
    }
    return false;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  result.iterations = iterations();
  result.tree_size = tree_size();
  if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution()) {
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (const ob::State* st : path->getStates()) result.path.push_back(toVec(st));
    result.feasible = true;
  } else {
    result.message = fmt::format("no path to the goal within the budget ({} iterations)", result.iterations);
  }
  if (request.record_tree) {
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
      std::vector<unsigned int> out;
      data.getEdges(i, out);
      for (unsigned int j : out)
        result.tree.emplace_back(toVec(data.getVertex(i).getState()), toVec(data.getVertex(j).getState()));
    }
  }
  if (stopped_by != "iterations") result.message += (result.message.empty() ? "" : "; ") + stopped_by;
  finalizePlanResult(result, request);
  if (!result.feasible && result.message.empty()) result.message = "best path crosses a current it cannot stem";
  result.extra.emplace_back("top_speed_bound", top_speed);
  return result;
}

}  // namespace

OmplObjectiveProbe probeOmplObjective(const Scenario& s, Vec2 a, Vec2 b, double t0) {
  quietOmpl();
  PlanRequest request = PlanRequest::fromScenario(s);
  request.start = a;
  request.goal = b;
  request.t0 = t0;
  const OmplProblem problem = makeProblem(s, request, std::make_shared<SeedSource>(0));
  const auto& space = problem.si->getStateSpace();
  ob::ScopedState<ob::RealVectorStateSpace> sa(space), sb(space);
  sa[0] = a.x;
  sa[1] = a.y;
  sb[0] = b.x;
  sb[1] = b.y;
  const auto& objective = problem.pdef->getOptimizationObjective();
  OmplObjectiveProbe probe;
  probe.motion_cost = objective->motionCost(sa.get(), sb.get()).value();
  probe.heuristic = objective->motionCostHeuristic(sa.get(), sb.get()).value();
  probe.symmetric = objective->isSymmetric();
  probe.motion_valid = problem.si->checkMotion(sa.get(), sb.get());
  probe.state_valid = problem.si->isValid(sb.get());
  return probe;
}

std::unique_ptr<GlobalPlanner> makeOmplRrtStar(const ParamValues& p) {
  return std::make_unique<OmplPlanner>(Kind::RrtStar, "ompl-rrtstar", SamplingParams::from(p));
}
std::unique_ptr<GlobalPlanner> makeOmplInformedRrtStar(const ParamValues& p) {
  return std::make_unique<OmplPlanner>(Kind::InformedRrtStar, "ompl-informed-rrtstar", SamplingParams::from(p));
}
std::unique_ptr<GlobalPlanner> makeOmplBitStar(const ParamValues& p) {
  return std::make_unique<OmplPlanner>(Kind::BitStar, "ompl-bitstar", SamplingParams::from(p));
}

}  // namespace usvplan::detail
