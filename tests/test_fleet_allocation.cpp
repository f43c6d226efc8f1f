// Fleet allocation (include/usvplan/mission/allocation.hpp): the subset DP against brute force
// (every assignment of targets to vessels x every order per vessel), the heuristic against the
// DP and its own bound, vessels with and without goals, infeasible legs, refused input.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "mission_support.hpp"
#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/mission/allocation.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::mission;
using namespace usvplan::mission_test;

/// Vessel v ends by kEndModes[(v + shift) % 3]: a mix of goals, returns and free ends.
FleetProblem randomFleet(Rng& rng, int m, int k, FleetObjective objective, int shift, bool geometric = false,
                         double p_inf = 0.0) {
  FleetProblem f;
  f.objective = objective;
  for (int v = 0; v < m; ++v) {
    OrderProblem p;
    p.end = kEndModes[(v + shift) % 3];
    const int n = pointsFor(k, p.end);
    p.times = geometric ? geometricTimes(rng, n, rng.uniform(1.5, 3.0)) : randomTimes(rng, n, p_inf);
    p.dwell = randomDwell(rng, k);
    f.vessels.push_back(std::move(p));
  }
  return f;
}

/// The subset's targets (bit t - 1 for target t).
std::vector<int> targetsOf(unsigned subset) {
  std::vector<int> out;
  for (int t = 1; subset != 0; ++t, subset >>= 1)
    if (subset & 1u) out.push_back(t);
  return out;
}

struct BruteForce {
  double makespan = kInf, total = kInf;  ///< the objective's optimum; for makespan, the least total among its optima
};

/// Every assignment of the k targets to the m vessels (m^k), each vessel's subset in its best
/// order found by trying every permutation.
BruteForce bruteForce(const FleetProblem& f) {
  const int m = static_cast<int>(f.vessels.size());
  const int k = f.vessels[0].targets();
  std::vector<std::vector<double>> best(static_cast<std::size_t>(m), std::vector<double>(1u << k));
  for (int v = 0; v < m; ++v)
    for (unsigned s = 0; s < (1u << k); ++s)
      best[static_cast<std::size_t>(v)][s] = bruteForceCost(f.vessels[static_cast<std::size_t>(v)], targetsOf(s));
  BruteForce out;
  std::vector<int> owner(static_cast<std::size_t>(k), 0);
  for (;;) {
    std::vector<unsigned> subset(static_cast<std::size_t>(m), 0);
    for (int t = 0; t < k; ++t) subset[static_cast<std::size_t>(owner[static_cast<std::size_t>(t)])] |= 1u << t;
    double worst = 0.0, sum = 0.0;
    for (int v = 0; v < m; ++v) {
      const double x = best[static_cast<std::size_t>(v)][subset[static_cast<std::size_t>(v)]];
      worst = std::max(worst, x);
      sum += x;
    }
    if (f.objective == FleetObjective::Total) {
      out.total = std::min(out.total, sum);
    } else if (worst < out.makespan || (worst == out.makespan && sum < out.total)) {
      out.makespan = worst;
      out.total = sum;
    }
    int t = 0;  // next assignment, counting in base m
    while (t < k && ++owner[static_cast<std::size_t>(t)] == m) owner[static_cast<std::size_t>(t++)] = 0;
    if (t == k) break;
  }
  return out;
}

double tolerance(double x) { return 1e-9 * (std::abs(x) + 1.0); }

/// Every target exactly once, each vessel's time its order's, makespan and total their max and sum.
void expectConsistent(const FleetProblem& f, const FleetResult& r) {
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  ASSERT_EQ(r.vessels.size(), f.vessels.size());
  std::vector<int> all;
  double worst = 0.0, sum = 0.0;
  for (std::size_t v = 0; v < f.vessels.size(); ++v) {
    const double t = referenceCost(f.vessels[v], r.vessels[v].order);
    EXPECT_NEAR(r.vessels[v].time, t, tolerance(t)) << "vessel " << v;
    worst = std::max(worst, t);
    sum += t;
    all.insert(all.end(), r.vessels[v].order.begin(), r.vessels[v].order.end());
  }
  EXPECT_TRUE(isPermutationOfTargets(all, f.vessels[0].targets()));
  EXPECT_NEAR(r.makespan, worst, tolerance(worst));
  EXPECT_NEAR(r.total, sum, tolerance(sum));
  EXPECT_LE(r.lower_bound, r.objectiveValue());
  EXPECT_FALSE(std::isnan(r.gap()));
}

TEST(FleetAllocation, SubsetDpMatchesBruteForce) {
  for (const FleetObjective objective : {FleetObjective::Makespan, FleetObjective::Total})
    for (int m = 2; m <= 3; ++m)
      for (int k = 0; k <= 6; ++k)
        for (int shift = 0; shift < 3; ++shift) {
          SCOPED_TRACE(::testing::Message() << "objective " << static_cast<int>(objective) << " m " << m << " k " << k
                                            << " shift " << shift);
          Rng rng(static_cast<std::uint64_t>(1000 * m + 10 * k + shift));
          const FleetProblem f = randomFleet(rng, m, k, objective, shift);
          const FleetResult r = allocateTargets(f);
          expectConsistent(f, r);
          EXPECT_EQ(r.method, SolveMethod::SubsetDp);
          EXPECT_TRUE(r.proven_optimal);
          EXPECT_EQ(r.lower_bound, r.objectiveValue());
          const BruteForce b = bruteForce(f);
          if (objective == FleetObjective::Makespan) {
            EXPECT_NEAR(r.makespan, b.makespan, tolerance(b.makespan));
            EXPECT_NEAR(r.total, b.total, tolerance(b.total)) << "not the least total among the makespan optima";
          } else {
            EXPECT_NEAR(r.total, b.total, tolerance(b.total));
          }
        }
}

TEST(FleetAllocation, AVesselWithoutTargetsSailsToItsGoalOrStaysPut) {
  // Vessel 1 reaches any target a thousand times slower than it reaches its goal: it gets
  // nothing, and sails start -> goal (or stays put without a goal).
  for (const FleetObjective objective : {FleetObjective::Makespan, FleetObjective::Total})
    for (const EndMode end : {EndMode::Goal, EndMode::FreeEnd}) {
      Rng rng(12);
      FleetProblem f = randomFleet(rng, 2, 5, objective, 0);
      f.vessels[1].end = end;
      f.vessels[1].times = randomTimes(rng, pointsFor(5, end));
      for (std::size_t i = 0; i < f.vessels[1].times.size(); ++i)
        for (std::size_t j = 1; j <= 5; ++j) f.vessels[1].times[i][j] *= 1000.0;
      for (const int limit : {12, 0}) {
        FleetOptions o;
        o.exact_limit = limit;
        const FleetResult r = allocateTargets(f, o);
        expectConsistent(f, r);
        EXPECT_TRUE(r.vessels[1].order.empty());
        EXPECT_EQ(r.vessels[1].time, end == EndMode::Goal ? f.vessels[1].times[0][6] : 0.0);
      }
    }
}

TEST(FleetAllocation, NoTargets) {
  Rng rng(2);
  const FleetProblem f = randomFleet(rng, 3, 0, FleetObjective::Makespan, 0);
  const FleetResult r = allocateTargets(f);
  expectConsistent(f, r);
  EXPECT_DOUBLE_EQ(r.makespan, f.vessels[0].times[0][1]);  // vessel 0 has a goal, the others do not
}

TEST(FleetHeuristic, BoundBelowTheDpOptimumAndCostAbove) {
  for (const FleetObjective objective : {FleetObjective::Makespan, FleetObjective::Total})
    for (const int k : {8, 10})
      for (std::uint64_t seed = 1; seed <= 3; ++seed)
        for (const bool geometric : {false, true}) {
          SCOPED_TRACE(::testing::Message() << "objective " << static_cast<int>(objective) << " k " << k << " seed "
                                            << seed << (geometric ? " geometric" : " uniform"));
          Rng rng(seed * 17 + static_cast<std::uint64_t>(k));
          const FleetProblem f = randomFleet(rng, 3, k, objective, static_cast<int>(seed % 3), geometric);
          const FleetResult exact = allocateTargets(f);
          FleetOptions o;
          o.exact_limit = 0;
          o.kicks = 60;  // fewer than the default: a Debug build runs these 24 instances
          const FleetResult heur = allocateTargets(f, o);
          expectConsistent(f, heur);
          EXPECT_EQ(heur.method, SolveMethod::FleetLocalSearch);
          EXPECT_LE(heur.lower_bound, exact.objectiveValue() + tolerance(exact.objectiveValue()));
          EXPECT_GE(heur.objectiveValue(), exact.objectiveValue() - tolerance(exact.objectiveValue()));
        }
}

TEST(FleetHeuristic, BeyondTheLimitDeterministicAndAboveItsBound) {
  for (const FleetObjective objective : {FleetObjective::Makespan, FleetObjective::Total}) {
    Rng rng(objective == FleetObjective::Total ? 5 : 6);
    const FleetProblem f = geometricFleet(rng, 3, 24, objective, {EndMode::Goal, EndMode::FreeEnd}, 600.0);
    FleetOptions o;
    o.kicks = 60;
    const FleetResult a = allocateTargets(f, o), b = allocateTargets(f, o);
    expectConsistent(f, a);
    EXPECT_EQ(a.method, SolveMethod::FleetLocalSearch);
    EXPECT_GT(a.lower_bound, 0.0);
    EXPECT_LT(a.gap(), 0.5) << a.message;
    ASSERT_EQ(a.vessels.size(), b.vessels.size());
    for (std::size_t v = 0; v < a.vessels.size(); ++v) {
      EXPECT_EQ(a.vessels[v].order, b.vessels[v].order);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.vessels[v].time), std::bit_cast<std::uint64_t>(b.vessels[v].time));
    }
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.lower_bound), std::bit_cast<std::uint64_t>(b.lower_bound));
  }
}

TEST(FleetAllocation, InfeasibleLegsAvoidedOrReported) {
  // Brute force decides; both methods must agree with it.
  int finite = 0, infeasible = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    Rng rng(seed);
    const FleetProblem f = randomFleet(rng, 2, 5, seed % 2 ? FleetObjective::Total : FleetObjective::Makespan,
                                       static_cast<int>(seed % 3), false, 0.6);
    const BruteForce b = bruteForce(f);
    const double best = f.objective == FleetObjective::Total ? b.total : b.makespan;
    for (const int limit : {12, 0}) {
      FleetOptions o;
      o.exact_limit = limit;
      const FleetResult r = allocateTargets(f, o);
      if (best < kInf) {
        expectConsistent(f, r);
        if (limit > 0) {
          EXPECT_NEAR(r.objectiveValue(), best, tolerance(best));
        }
      } else {
        EXPECT_NE(r.status, SolveStatus::Solved);
        EXPECT_TRUE(r.vessels.empty());
        EXPECT_FALSE(r.message.empty());
      }
    }
    (best < kInf ? finite : infeasible)++;
  }
  EXPECT_GT(finite, 2);
  EXPECT_GT(infeasible, 0);
  // A target no vessel can reach: proven infeasible by the DP (8 targets) and the heuristic (20).
  for (const int k : {8, 20}) {
    Rng rng(3);
    FleetProblem f = randomFleet(rng, 3, k, FleetObjective::Makespan, 0);
    for (auto& vessel : f.vessels)
      for (auto& row : vessel.times) row[4] = kInf;
    const FleetResult r = allocateTargets(f);
    EXPECT_EQ(r.method, k == 8 ? SolveMethod::SubsetDp : SolveMethod::FleetLocalSearch);
    EXPECT_EQ(r.status, SolveStatus::Infeasible) << r.message;
    EXPECT_EQ(r.lower_bound, kInf);
  }
}

TEST(FleetAllocation, RefusesBadInput) {
  using test_support::refusal;
  Rng rng(8);
  const FleetProblem good = randomFleet(rng, 3, 4, FleetObjective::Total, 0);
  FleetProblem f = good;
  f.vessels[1].times[2][3] = std::nan("");
  EXPECT_NE(refusal([&] { allocateTargets(f); }).find("vessels[1].times[2][3]: is NaN"), std::string::npos);
  f = good;
  f.vessels[2].times[0][1] = -2.0;
  EXPECT_NE(refusal([&] { allocateTargets(f); }).find("vessels[2].times[0][1]: is negative"), std::string::npos);
  f = good;
  f.vessels[2].times = randomTimes(rng, pointsFor(5, f.vessels[2].end));
  f.vessels[2].dwell.clear();
  EXPECT_NE(refusal([&] { allocateTargets(f); }).find("has 5 targets; vessels[0] has 4"), std::string::npos);
  f.vessels.clear();
  EXPECT_NE(refusal([&] { allocateTargets(f); }).find("vessels: is empty"), std::string::npos);
}

}  // namespace
