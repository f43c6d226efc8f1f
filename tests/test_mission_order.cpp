// Mission order (include/usvplan/mission/order.hpp): Held–Karp against every permutation, the
// heuristic against Held–Karp and its own bound, infeasible legs, refused input, and the
// time-dependent driver.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "mission_support.hpp"
#include "test_support.hpp"
#include "usvplan/core/error.hpp"
#include "usvplan/mission/order.hpp"

namespace {

using namespace usvplan;
using namespace usvplan::mission;
using namespace usvplan::mission_test;

OrderProblem randomProblem(Rng& rng, int k, EndMode end, double p_inf = 0.0) {
  OrderProblem p;
  p.end = end;
  p.times = randomTimes(rng, pointsFor(k, end), p_inf);
  p.dwell = randomDwell(rng, k);
  return p;
}

OrderProblem geometricProblem(Rng& rng, int k, EndMode end) {
  OrderProblem p;
  p.end = end;
  p.times = geometricTimes(rng, pointsFor(k, end));
  return p;
}

double tolerance(double x) { return 1e-9 * (std::abs(x) + 1.0); }

void expectConsistent(const OrderProblem& p, const OrderResult& r) {
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  EXPECT_TRUE(isPermutationOfTargets(r.order, p.targets()));
  EXPECT_NEAR(r.cost, referenceCost(p, r.order), tolerance(r.cost)) << "the reported cost is not the order's";
  EXPECT_LE(r.lower_bound, r.cost);
  EXPECT_FALSE(std::isnan(r.gap()));
}

TEST(MissionOrder, HeldKarpMatchesEveryPermutationInEveryEndMode) {
  for (const EndMode end : kEndModes)
    for (int k = 0; k <= 8; ++k)
      for (std::uint64_t seed = 1; seed <= (k == 8 ? 2u : 4u); ++seed) {
        SCOPED_TRACE(::testing::Message() << "end " << static_cast<int>(end) << " k " << k << " seed " << seed);
        Rng rng(seed * 100 + static_cast<std::uint64_t>(k));
        const OrderProblem p = randomProblem(rng, k, end);
        const OrderResult r = solveOrder(p);
        expectConsistent(p, r);
        EXPECT_EQ(r.method, SolveMethod::HeldKarp);
        EXPECT_TRUE(r.proven_optimal);
        EXPECT_EQ(r.lower_bound, r.cost);
        EXPECT_NEAR(r.cost, bruteForceCost(p, allTargets(k)), tolerance(r.cost));
        EXPECT_NEAR(evaluateOrder(p, r.order), r.cost, tolerance(r.cost));
      }
}

TEST(MissionOrder, NeverChoosesAnInfeasibleLegWhenAFiniteOrderExists) {
  int finite = 0, infeasible = 0;
  for (const EndMode end : kEndModes)
    for (int k = 1; k <= 7; ++k)
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        SCOPED_TRACE(::testing::Message() << "end " << static_cast<int>(end) << " k " << k << " seed " << seed);
        Rng rng(seed * 7919 + static_cast<std::uint64_t>(k));
        const OrderProblem p = randomProblem(rng, k, end, 0.45);
        const double best = bruteForceCost(p, allTargets(k));
        for (const int limit : {16, 0}) {  // Held–Karp, then the heuristic (k >= 2)
          OrderOptions o;
          o.exact_limit = limit;
          const OrderResult r = solveOrder(p, o);
          if (best < kInf) {
            expectConsistent(p, r);
            EXPECT_NEAR(r.cost, best, tolerance(best)) << "exact limit " << limit;
          } else {
            EXPECT_NE(r.status, SolveStatus::Solved);
            EXPECT_TRUE(r.order.empty());
            EXPECT_EQ(r.cost, kInf);
            EXPECT_FALSE(r.message.empty());
            EXPECT_FALSE(std::isnan(r.gap()));
          }
        }
        (best < kInf ? finite : infeasible)++;
      }
  EXPECT_GT(finite, 20);
  EXPECT_GT(infeasible, 5) << "the instances should exercise both cases";
}

TEST(MissionOrder, ProvesInfeasibilityOfATargetNoLegReaches) {
  Rng rng(5);
  OrderProblem p = randomProblem(rng, 30, EndMode::Goal);
  for (std::size_t i = 0; i < p.times.size(); ++i) p.times[i][7] = kInf;  // nothing sails to target 7
  for (const int limit : {16, 0}) {
    OrderOptions o;
    o.exact_limit = limit;
    OrderProblem small = randomProblem(rng, 10, EndMode::FreeEnd);
    for (auto& row : small.times) row[3] = kInf;
    for (const OrderProblem* q : {&p, &small}) {
      const OrderResult r = solveOrder(*q, o);
      EXPECT_EQ(r.status, SolveStatus::Infeasible) << r.message;
      EXPECT_EQ(r.lower_bound, kInf);
      EXPECT_TRUE(r.order.empty());
      EXPECT_NE(r.message.find("infeasible"), std::string::npos) << r.message;
    }
  }
}

TEST(MissionOrder, NoTargetsAndOneTarget) {
  Rng rng(3);
  for (const EndMode end : kEndModes) {
    const OrderProblem none = randomProblem(rng, 0, end);
    const OrderResult r0 = solveOrder(none);
    ASSERT_EQ(r0.status, SolveStatus::Solved);
    EXPECT_TRUE(r0.order.empty());
    EXPECT_EQ(r0.cost, end == EndMode::Goal ? none.times[0][1] : 0.0);
    EXPECT_TRUE(r0.proven_optimal);
    EXPECT_EQ(r0.gap(), 0.0);

    const OrderProblem one = randomProblem(rng, 1, end);
    for (const int limit : {16, 0}) {
      OrderOptions o;
      o.exact_limit = limit;
      const OrderResult r1 = solveOrder(one, o);
      ASSERT_EQ(r1.status, SolveStatus::Solved);
      EXPECT_EQ(r1.order, std::vector<int>{1});
      EXPECT_NEAR(r1.cost, referenceCost(one, {1}), 1e-9);
      EXPECT_TRUE(r1.proven_optimal);
    }
  }
  // Zero-length legs: a bound of 0 is equal to the cost, not an infinite gap.
  OrderProblem zero;
  zero.end = EndMode::FreeEnd;
  zero.times.assign(4, std::vector<double>(4, 0.0));
  const OrderResult rz = solveOrder(zero);
  EXPECT_EQ(rz.cost, 0.0);
  EXPECT_EQ(rz.gap(), 0.0);
}

TEST(MissionOrder, RefusesNaNNegativeAndMisshapenInput) {
  using test_support::refusal;
  Rng rng(9);
  const OrderProblem good = randomProblem(rng, 4, EndMode::Goal);
  OrderProblem p = good;
  p.times[1][2] = std::nan("");
  EXPECT_NE(refusal([&] { solveOrder(p); }).find("times[1][2]: is NaN"), std::string::npos)
      << refusal([&] { solveOrder(p); });
  p = good;
  p.times[3][0] = -1.0;
  EXPECT_NE(refusal([&] { solveOrder(p); }).find("times[3][0]: is negative"), std::string::npos);
  p = good;
  p.times[2].pop_back();
  EXPECT_NE(refusal([&] { solveOrder(p); }).find("times[2]: has 5 entries"), std::string::npos);
  p = good;
  p.dwell[1] = -5.0;
  EXPECT_NE(refusal([&] { solveOrder(p); }).find("dwell[1]"), std::string::npos);
  p = good;
  p.dwell.push_back(1.0);
  EXPECT_NE(refusal([&] { solveOrder(p); }).find("dwell: has 5 entries for 4 targets"), std::string::npos);
  p = good;
  p.times = {{0.0}};
  EXPECT_NE(refusal([&] { solveOrder(p); }).find("at least the start and the goal"), std::string::npos);
  EXPECT_NE(refusal([&] { evaluateOrder(good, {1, 2, 2, 4}); }).find("twice"), std::string::npos);
  EXPECT_NE(refusal([&] { evaluateOrder(good, {1, 2, 3}); }).find("order: has 3 targets"), std::string::npos);
  EXPECT_NE(refusal([&] { evaluateOrder(good, {1, 2, 3, 5}); }).find("targets are 1..4"), std::string::npos);
  OrderOptions o;
  o.exact_limit = kMaxExactTargets + 1;
  EXPECT_NE(refusal([&] { solveOrder(good, o); }).find("exact_limit"), std::string::npos);
  // +inf is a legal entry (an infeasible leg), and so is anything on the diagonal >= 0.
  p = good;
  p.times[1][2] = kInf;
  p.times[2][2] = 1e9;
  EXPECT_EQ(refusal([&] { solveOrder(p); }), "(not refused)");
}

TEST(MissionHeuristic, BoundBelowTheExactOptimumJustInsideTheLimit) {
  // Run Held–Karp and the heuristic (exact_limit = 0) on the same instances.
  int proven = 0, runs = 0;
  for (const EndMode end : kEndModes)
    for (int k = 12; k <= 14; ++k)
      for (std::uint64_t seed = 1; seed <= 2; ++seed)
        for (const bool geometric : {false, true}) {
          SCOPED_TRACE(::testing::Message() << "end " << static_cast<int>(end) << " k " << k << " seed " << seed
                                            << (geometric ? " geometric" : " uniform"));
          Rng rng(seed * 31 + static_cast<std::uint64_t>(k));
          const OrderProblem p = geometric ? geometricProblem(rng, k, end) : randomProblem(rng, k, end);
          const OrderResult exact = solveOrder(p);
          OrderOptions o;
          o.exact_limit = 0;
          const OrderResult heur = solveOrder(p, o);
          expectConsistent(p, heur);
          EXPECT_EQ(heur.method, SolveMethod::LocalSearch);
          EXPECT_LE(heur.lower_bound, exact.cost + tolerance(exact.cost)) << "the bound is not a bound";
          EXPECT_GE(heur.cost, exact.cost - tolerance(exact.cost));
          EXPECT_GE(heur.cost, heur.lower_bound);
          if (heur.proven_optimal) {
            EXPECT_NEAR(heur.cost, exact.cost, tolerance(exact.cost));
            ++proven;
          }
          ++runs;
        }
  RecordProperty("proven_optimal", proven);
  RecordProperty("runs", runs);
}

TEST(MissionHeuristic, SixteenTargetsAgreeWithHeldKarp) {
  Rng rng(16);
  const OrderProblem p = geometricProblem(rng, 16, EndMode::Goal);
  const OrderResult exact = solveOrder(p);
  EXPECT_EQ(exact.method, SolveMethod::HeldKarp);
  OrderOptions o;
  o.exact_limit = 0;
  const OrderResult heur = solveOrder(p, o);
  expectConsistent(p, heur);
  EXPECT_LE(heur.lower_bound, exact.cost + tolerance(exact.cost));
  EXPECT_GE(heur.cost, exact.cost - tolerance(exact.cost));
}

TEST(MissionHeuristic, BoundIsReasonablyTight) {
  // lower bound / optimum on random instances of 10 targets: the docs report the distribution
  // (bench_order); here a floor that a broken bound (e.g. the plain assignment on near-symmetric
  // geometric matrices) would not reach.
  double worst = 1.0, sum = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
    for (const bool geometric : {false, true}) {
      Rng rng(seed);
      const OrderProblem p = geometric ? geometricProblem(rng, 10, EndMode::FreeEnd) : randomProblem(rng, 10, EndMode::Goal);
      OrderOptions o;
      o.exact_limit = 0;
      const double ratio = solveOrder(p, o).lower_bound / solveOrder(p).cost;
      EXPECT_LE(ratio, 1.0 + 1e-9);
      worst = std::min(worst, ratio);
      sum += ratio;
      ++n;
    }
  EXPECT_GT(worst, 0.85);
  EXPECT_GT(sum / n, 0.95);
}

TEST(MissionHeuristic, BeyondTheLimitCostIsAboveItsBound) {
  for (const int k : {20, 40})
    for (const EndMode end : kEndModes)
      for (const bool geometric : {false, true}) {
        SCOPED_TRACE(::testing::Message() << "k " << k << " end " << static_cast<int>(end));
        Rng rng(static_cast<std::uint64_t>(k) + (geometric ? 1000u : 0u));
        const OrderProblem p = geometric ? geometricProblem(rng, k, end) : randomProblem(rng, k, end);
        const OrderResult r = solveOrder(p);
        expectConsistent(p, r);
        EXPECT_EQ(r.method, SolveMethod::LocalSearch);
        EXPECT_GT(r.lower_bound, 0.0);
        EXPECT_LT(r.gap(), 0.25) << r.message;
        EXPECT_FALSE(r.message.empty());
      }
}

TEST(MissionHeuristic, SameInputGivesBitIdenticalOutput) {
  Rng rng(77);
  const OrderProblem p = geometricProblem(rng, 35, EndMode::ReturnToStart);
  const OrderResult a = solveOrder(p), b = solveOrder(p);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.cost), std::bit_cast<std::uint64_t>(b.cost));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.lower_bound), std::bit_cast<std::uint64_t>(b.lower_bound));
  EXPECT_EQ(a.message, b.message);
  OrderOptions other;
  other.seed = 2;
  expectConsistent(p, solveOrder(p, other));  // another seed: another valid answer
}

TEST(MissionHeuristic, FindsTheOnlyFiniteOrder) {
  // Only the legs of one hidden order (and a few stray ones) are finite.
  Rng rng(4);
  const int k = 25;
  OrderProblem p;
  p.end = EndMode::Goal;
  p.times.assign(static_cast<std::size_t>(k + 2), std::vector<double>(static_cast<std::size_t>(k + 2), kInf));
  std::vector<int> hidden = allTargets(k);
  for (int i = k - 1; i > 0; --i) std::swap(hidden[static_cast<std::size_t>(i)], hidden[rng.below(static_cast<std::uint64_t>(i) + 1)]);
  std::vector<int> path{0};
  path.insert(path.end(), hidden.begin(), hidden.end());
  path.push_back(k + 1);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    p.times[static_cast<std::size_t>(path[i])][static_cast<std::size_t>(path[i + 1])] = rng.uniform(10, 100);
  for (int q = 0; q < 40; ++q)
    p.times[rng.below(k + 1)][1 + rng.below(k)] = rng.uniform(10, 100);
  const OrderResult r = solveOrder(p);
  expectConsistent(p, r);
  EXPECT_LT(r.cost, kInf);
}

// ---- Time-dependent ----------------------------------------------------------------------------

/// Two targets, free end. Leaving target 1 before t = 5 s or after, the leg 1 -> 2 takes 10 s
/// or 100 s (the current turns against it); every other leg is constant. At t0 = 0 the static
/// matrix prefers 0 -> 1 -> 2 (20 s against 22 s), which really takes 110 s; 0 -> 2 -> 1 takes
/// 22 s whatever the clock.
TimeDependentProblem turningCurrent() {
  TimeDependentProblem p;
  p.targets = 2;
  p.end = EndMode::FreeEnd;
  p.row = [](int from, double t) -> std::vector<double> {
    switch (from) {
      case 0: return {0.0, 10.0, 12.0};
      case 1: return {10.0, 0.0, t < 5.0 ? 10.0 : 100.0};
      default: return {12.0, 10.0, 0.0};
    }
  };
  return p;
}

TEST(MissionTimeDependent, TimeAwareOrderBeatsTheStaticOne) {
  const TimeDependentProblem p = turningCurrent();
  const TimeDependentResult r = solveTimeDependentOrder(p);
  ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
  EXPECT_EQ(r.static_order, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(r.static_cost, 110.0);
  EXPECT_EQ(r.order, (std::vector<int>{2, 1}));
  EXPECT_DOUBLE_EQ(r.cost, 22.0);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 3);  // t0 solve, the solve that finds 2-1, the one that repeats it
  ASSERT_EQ(r.legs.size(), 2u);
  EXPECT_EQ(r.legs[1].from, 2);
  EXPECT_DOUBLE_EQ(r.legs[1].depart, 12.0);
  // The static matrix at t0 indeed prefers the order that is worse on the clock.
  OrderProblem at_t0;
  at_t0.end = EndMode::FreeEnd;
  for (int i = 0; i < 3; ++i) at_t0.times.push_back(p.row(i, 0.0));
  EXPECT_EQ(solveOrder(at_t0).order, (std::vector<int>{1, 2}));
}

TEST(MissionTimeDependent, RetimingRunsTheClockThroughDwells) {
  TimeDependentProblem p = turningCurrent();
  p.t0 = 100.0;
  p.dwell = {3.0, 4.0};
  p.end = EndMode::ReturnToStart;
  const std::vector<TimedLeg> legs = retimeOrder(p, {2, 1});
  ASSERT_EQ(legs.size(), 3u);
  EXPECT_DOUBLE_EQ(legs[0].depart, 100.0);
  EXPECT_DOUBLE_EQ(legs[0].arrive, 112.0);
  EXPECT_DOUBLE_EQ(legs[1].depart, 116.0);  // after the 4 s dwell at target 2
  EXPECT_DOUBLE_EQ(legs[2].depart, 129.0);  // 116 + 10 s + 3 s at target 1
  EXPECT_EQ(legs[2].to, 0);
  const TimeDependentResult r = solveTimeDependentOrder(p);
  EXPECT_DOUBLE_EQ(r.cost, 12.0 + 4.0 + 10.0 + 3.0 + 10.0);
  // A row with a NaN is refused with the point and time it came from.
  p.row = [](int, double) { return std::vector<double>{0.0, std::nan(""), 1.0}; };
  EXPECT_NE(test_support::refusal([&] { solveTimeDependentOrder(p); }).find("row(0, 100 s)[1]"), std::string::npos);
}

TEST(MissionTimeDependent, NeverWorseThanTheStaticOrderOnASmoothlyVaryingCurrent) {
  // Legs slow down and speed up with a 20-minute period, differently for each pair of points.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(seed);
    const int k = 7;
    const auto base = randomTimes(rng, k + 2);
    const auto phase = randomTimes(rng, k + 2);
    TimeDependentProblem p;
    p.targets = k;
    p.end = EndMode::Goal;
    p.dwell = randomDwell(rng, k);
    p.row = [base, phase](int from, double t) {
      std::vector<double> r = base[static_cast<std::size_t>(from)];
      for (std::size_t j = 0; j < r.size(); ++j)
        r[j] *= 1.0 + 0.6 * std::sin(2.0 * 3.14159265358979 * t / 1200.0 + phase[static_cast<std::size_t>(from)][j]);
      return r;
    };
    const TimeDependentResult r = solveTimeDependentOrder(p);
    ASSERT_EQ(r.status, SolveStatus::Solved);
    EXPECT_LE(r.cost, r.static_cost);
    EXPECT_LE(r.iterations, TimeDependentOptions{}.max_iterations);
    // The re-timed cost is what the legs say.
    ASSERT_EQ(r.legs.size(), static_cast<std::size_t>(k + 1));
    EXPECT_NEAR(r.legs.back().arrive - p.t0, r.cost, 1e-9);
    for (std::size_t i = 0; i < r.legs.size(); ++i)
      EXPECT_DOUBLE_EQ(r.legs[i].duration, p.row(r.legs[i].from, r.legs[i].depart)[static_cast<std::size_t>(r.legs[i].to)]);
  }
}

}  // namespace
