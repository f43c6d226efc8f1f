// The COLREGs failures fixed in issue 20, each pinned by a test that fails if its fix is undone:
// the Imazu problems that failed (4, 6, 13, 14), the coast demo's BELT FERRY (Rule 8(d)), the
// "so close" Rule 17(b) and the track-aware latch margins.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "usvplan/bench/encounters.hpp"
#include "usvplan/data/scenario_loader.hpp"
#include "usvplan/local/colregs.hpp"
#include "usvplan/local/colregs_params.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan {
namespace {

std::filesystem::path scenes() { return std::filesystem::path(USVPLAN_SOURCE_DIR) / "scenarios"; }

void expectEveryEncounterCompliant(const SimResult& r) {
  EXPECT_TRUE(r.reached_goal) << r.message;
  EXPECT_EQ(r.collisions, 0);
  for (const EncounterRecord& e : r.encounters) EXPECT_TRUE(e.compliant) << e.ship << " (" << e.type << "): " << e.reason;
}

// Before the fixes: 4 and 13 "did not keep course before Rule 17(b)", 6 and 14 "no apparent
// starboard turn" (docs/encounters.md, history).
TEST(ColregsFixes, TheImazuProblemsThatFailedNowComply) {
  for (const char* n : {"04", "06", "13", "14"}) {
    SCOPED_TRACE(std::string("imazu-") + n);
    const Scenario s = loadScenario(scenes() / "imazu" / (std::string("imazu-") + n + ".yaml"));
    expectEveryEncounterCompliant(simulate(s, "astar", "proposed"));
  }
}

// Rule 8(d): the give-way duty to BELT FERRY lasts until the resumed route no longer closes on it.
TEST(ColregsFixes, TheCoastDemoCompliesWithEveryShip) {
  const Scenario s = loadScenario(scenes() / "demo-coast" / "demo-crude.yaml");
  const SimResult r = simulate(s, "coc-rrtstar", "proposed");
  expectEveryEncounterCompliant(r);
  ASSERT_EQ(r.encounters.size(), 3u);
}

#ifdef USVPLAN_HAVE_GMT
// At full resolution with a 150 m margin: before eq. 16's heading counted the turn, the own ship
// looped behind KAROLINE and drifted off the map (docs/paper-notes.md).
TEST(ColregsFixes, TheFullResolutionCoastDemoArrivesCompliant) {
  const Scenario s = loadScenario(scenes() / "demo-coast" / "demo.yaml");
  const SimResult r = simulate(s, "coc-rrtstar", "proposed");
  EXPECT_TRUE(r.reached_goal) << r.message;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_LT(r.sailing_time, 1.1 * r.first_plan.sailing_time);
  expectEveryEncounterCompliant(r);
  ASSERT_EQ(r.encounters.size(), 3u);
}
#endif

ColregsThresholds defaults() { return colregsThresholds(ColregsParams{}); }

// Rule 17(b) "so close": a ship converging slowly from abeam, 25 m off hull to hull on a collision
// course, calls for action although its TCPA is 20 s; 60 m off it does not yet.
TEST(ColregsFixes, Rule17bAppliesToASlowlyConvergingShipThatIsNear) {
  const ColregsThresholds th = defaults();
  const ClosestApproach cpa{1.0, 20.0};
  EXPECT_TRUE(rule17bApplies(cpa, 8.0 + 25.0, 8.0, th));
  EXPECT_FALSE(rule17bApplies(cpa, 8.0 + 60.0, 8.0, th));
  EXPECT_TRUE(rule17bApplies({1.0, 11.0}, 8.0 + 60.0, 8.0, th));  // the TCPA rule as before
}

// On a track the duty outlasts the CPA by release_after; on the truth (0) it ends at the CPA.
TEST(ColregsFixes, ATrackedShipsDutyIsHeldPastItsCpaByTheMargin) {
  // Own ship north at 10 m/s; a ship from starboard crossing westward: give way.
  auto latchAt = [](double release_after, double t) {
    EncounterLatch latch(defaults());
    LatchMargins margins;
    margins.release_after = release_after;
    const Vec2 other_v{-10, 0};
    const double kPi2 = 1.5707963267948966;
    for (double s = 0.0; s <= t + 1e-9; s += 0.1) {
      const Vec2 own{0, 10 * s}, other{150 - 10 * s, 150};
      latch.update("TS1", s, own, kPi2, 10.0, {0, 10}, other, other_v, 8.0, margins);
    }
    return latch.find("TS1")->type;
  };
  EXPECT_EQ(latchAt(0.0, 10.0), EncounterType::CrossingGiveWay);  // before the CPA (t = 15 s)
  EXPECT_EQ(latchAt(0.0, 16.0), EncounterType::None);             // released at the CPA
  EXPECT_EQ(latchAt(3.0, 16.0), EncounterType::CrossingGiveWay);  // held 3 s past it
  EXPECT_EQ(latchAt(3.0, 18.5), EncounterType::None);
}

// A track's TCPA doubt: the position error over the closing speed, and the velocity error over
// the time to the CPA. Head-on at 10 m/s closing, 100 m off: 1 s per 10 m of position, 1 s per
// 1 m/s of velocity (10 s out); the DCPA's doubt is the position error and 10 s of velocity error.
TEST(ColregsFixes, ATracksCpaDoubtCountsItsVelocityError) {
  const Vec2 rel{0, 100}, w{0, -10};
  EXPECT_NEAR(tcpaSigma(rel, w, 10.0, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(tcpaSigma(rel, w, 0.0, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(tcpaSigma(rel, w, 10.0, 1.0), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(dcpaSigma(rel, w, 8.0, 0.6), 10.0, 1e-12);    // hypot(8, 0.6 x 10)
  EXPECT_NEAR(dcpaSigma(-rel, w, 8.0, 0.6), 8.0, 1e-12);    // past the CPA: the position error only
  // First order: the spread of TCPA over velocity errors of one sigma along the closing line.
  const double plus = closestApproach(rel, w + Vec2{0, -0.01}).tcpa, minus = closestApproach(rel, w - Vec2{0, -0.01}).tcpa;
  EXPECT_NEAR(std::abs(plus - minus) / 0.02, tcpaSigma(rel, w, 0.0, 1.0), 1e-3);
}

// Rule 17(b) on a track: a stand-on vessel whose tracked DCPA (15 m) is within its doubt (8 m) of
// the action margin (radii 8 + 10 = 18 m) holds on at TCPA 10 s, where the truth would act; once
// "so close" (hull to hull under 30 m) it acts, doubt or not.
TEST(ColregsFixes, AStandOnVesselDoesNotActOnADcpaInDoubtUntilSoClose) {
  auto acting = [](double act_dcpa, double tcpa) {
    EncounterLatch latch(defaults());
    LatchMargins margins;
    margins.act_dcpa = act_dcpa;
    // Own ship north at 10 m/s from the origin; a ship from port steering east at 10 m/s, its
    // CPA 15 m off (perpendicular to the relative velocity (10, -10)) in `tcpa` seconds.
    const Vec2 w{10, -10};
    const Vec2 at_cpa = Vec2{1, 1}.normalized() * 15.0;
    latch.update("TS1", 0.0, {0, 0}, 1.5707963267948966, 10.0, {0, 10}, at_cpa - w * tcpa, {10, 0}, 8.0, margins);
    const LatchedEncounter& e = *latch.find("TS1");
    EXPECT_EQ(e.type, EncounterType::CrossingStandOn);
    EXPECT_NEAR(e.last.cpa.dcpa, 15.0, 1e-9);
    return e.acting;
  };
  EXPECT_TRUE(acting(0.0, 10.0));   // TCPA 10 s < 12 s, DCPA < 18 m: the truth's Rule 17(b)
  EXPECT_FALSE(acting(8.0, 10.0));  // 15 + 8 >= 18: not yet sure (141 m off)
  EXPECT_TRUE(acting(8.0, 1.5));    // 26 m off, 18 m hull to hull: so close, act
}

// The two latches in doubt, on the latch itself: a ship from port whose CPA is 45 m off (beyond
// dcpa_safe, 40 m) is no encounter; within a DCPA doubt of 10 m it is one, a stand-on ship. And a
// ship that the present course passes clear but the course the yaw stops at does not is latched
// as that course makes it, with that course to hold.
TEST(ColregsFixes, TheLatchDeemsARiskInDoubtToExist) {
  const Vec2 w{10, -10};  // own ship north at 10 m/s, the ship steering east at 10 m/s
  const Vec2 ship = Vec2{1, 1}.normalized() * 45.0 - w * 10.0;  // CPA 45 m off in 10 s, 148 m away
  auto latched = [&](LatchMargins margins) {
    EncounterLatch latch(defaults());
    return latch.update("TS1", 0.0, {0, 0}, 1.5707963267948966, 10.0, {0, 10}, ship, {10, 0}, 8.0, margins);
  };
  EXPECT_EQ(latched({}).type, EncounterType::None);
  LatchMargins doubt;
  doubt.latch_dcpa = 10.0;
  const LatchedEncounter e = latched(doubt);
  EXPECT_EQ(e.type, EncounterType::CrossingStandOn);
  EXPECT_NEAR(e.held_heading, 1.5707963267948966, 1e-12);
  // Turning to starboard, toward the ship's track: stopped 10 deg further on, the course passes
  // 32.5 m off.
  LatchMargins swing;
  const double stop = 1.5707963267948966 - 10.0 * kPi / 180.0;
  swing.stopping_course = std::pair{stop, Vec2::polar(10.0, stop)};
  const LatchedEncounter s = latched(swing);
  EXPECT_EQ(s.type, EncounterType::CrossingStandOn);
  EXPECT_NEAR(s.held_heading, stop, 1e-12);
}

/// The benchmark's own text of random encounter i of seed 1 with realistic sensing.
Scenario realisticRandomEncounter(std::uint64_t i, const std::string& planner_block = "", bool three_dof = false) {
  bench::EncounterBenchOptions o;
  o.set = "random";
  o.sensing = {"realistic"};
  const bench::EncounterJob job{0, "random", i, "proposed", "realistic", "kinematic"};
  std::string text = bench::encounterScenarioText(job, o) + planner_block;
  if (three_dof) text.replace(text.find("vessel: {"), 9, "vessel: {model: 3dof, ");
  return loadScenarioFromString(text, ".", "random");
}

/// The benchmark's own text of Imazu problem n with realistic sensing.
Scenario realisticImazu(std::uint64_t n, const std::string& planner_block = "", bool three_dof = false) {
  bench::EncounterBenchOptions o;
  o.set = "imazu";
  o.imazu_dir = scenes() / "imazu";
  o.sensing = {"realistic"};
  const bench::EncounterJob job{0, "imazu", n, "proposed", "realistic", "kinematic"};
  std::string text = bench::encounterScenarioText(job, o) + planner_block;
  if (three_dof) text.replace(text.find("vessel: {"), 9, "vessel: {model: 3dof, ");
  return loadScenarioFromString(text, o.imazu_dir, "imazu");
}

bool compliantWith(const SimResult& r, const std::string& ship) {
  for (const EncounterRecord& e : r.encounters)
    if (e.ship == ship) return e.compliant;
  ADD_FAILURE() << "no record of " << ship;
  return false;
}

// A duty to act for one ship, on tracks, ends later than the truth's; turning back to the route
// then was a course change toward the stand-on ship still latched. Now the present course is kept
// once the duty needs no alteration (random encounters 27 and 31 of seed 1: give-way to TS2, TS1
// stand-on; TS1 overtaking, TS2 stand-on).
TEST(ColregsFixes, AfterADutyToOneShipTheStandOnCourseIsKeptForAnother) {
  EXPECT_TRUE(compliantWith(simulate(realisticRandomEncounter(27), "astar", "proposed"), "TS1"));
  EXPECT_TRUE(compliantWith(simulate(realisticRandomEncounter(31), "astar", "proposed"), "TS2"));
}

// Random encounters 14 and 126 of seed 1 with realistic sensing: the tracked DCPA of the ship from
// port dipped under Rule 17(b)'s margin while the true one (24 and 23 m) stayed above it, and the
// vessel acted where the judge holds it to its course. With the DCPA doubt it holds on.
TEST(ColregsFixes, AStandOnVesselHoldsOnWhileTheTrackedCollisionCourseIsInDoubt) {
  for (const std::uint64_t i : {14u, 126u}) {
    SCOPED_TRACE(i);
    EXPECT_TRUE(compliantWith(simulate(realisticRandomEncounter(i), "astar", "proposed"), "TS1"));
    // The IMM's surer tracks (track_steady_accel_psd) keep it from happening too: without the
    // doubt it fails with the single filter the fix was made for.
    const Scenario without =
        realisticRandomEncounter(i, "planner: {colregs_act_dcpa_sigmas: 0, track_steady_accel_psd: 0.05}\n");
    EXPECT_FALSE(compliantWith(simulate(without, "astar", "proposed"), "TS1"));
  }
}

// Head-on, once the avoidance course passes clear, the vessel holds it until the ship is past and
// clear. It used to make for the route at once: port turns toward the ship being filtered out and
// the route then abaft the beam, it went on turning to starboard round a full circle and passed
// the ship starboard to starboard (random encounter 65 of seed 1, realistic sensing).
TEST(ColregsFixes, AHeadOnVesselHoldsItsClearCourseInsteadOfARoundTurn) {
  const SimResult r = simulate(realisticRandomEncounter(65), "astar", "proposed");
  EXPECT_TRUE(compliantWith(r, "TS2"));
  double turned = 0.0, most = 0.0;  // the largest starboard swing from the first heading, unwrapped
  for (std::size_t k = 1; k < r.trajectory.size(); ++k) {
    turned += angleDiff(r.trajectory[k].heading, r.trajectory[k - 1].heading);
    most = std::max(most, -turned);
  }
  EXPECT_LT(most, kPi) << "a turn of " << most * 180.0 / kPi << " deg to starboard";
}

// Alongside a ship at nearly its speed a track's TCPA doubt runs to minutes, and a release margin
// of 3 sigma kept the stand-on duty (and its course) until the time limit, 4 km past the goal
// (random encounter 969 of seed 1, 3-DOF, with the single filter; the IMM's TCPA doubt is
// smaller and ends it too). colregs_release_max caps it.
TEST(ColregsFixes, AStandOnDutyBesideASlowlyClosingTrackEnds) {
  const SimResult capped = simulate(realisticRandomEncounter(969, "", true), "astar", "proposed");
  EXPECT_TRUE(capped.reached_goal) << capped.message;
  EXPECT_LT(capped.sailing_time, 300.0);
  // With the sweep test (colregs_new_risk_sweep) or either latch in doubt (colregs_latch_dcpa_sigmas,
  // colregs_latch_stopping) on, as by default, the uncapped run reaches the goal too, so the cap is
  // pinned with them off, as the run was when the cap came in.
  const SimResult uncapped = simulate(
      realisticRandomEncounter(969,
                               "planner: {colregs_release_max: 10000, track_steady_accel_psd: 0.05, "
                               "colregs_new_risk_sweep: 0, colregs_latch_dcpa_sigmas: 0, colregs_latch_stopping: 0}\n",
                               true),
      "astar", "proposed");
  EXPECT_FALSE(uncapped.reached_goal);
}

// Turning back to the route after a give-way, the vessel turned 45 deg to port toward a ship
// 270 m off, just beyond colregs_range and clear on the present course; the turn made it a
// crossing at 13 s from the CPA, and with the 3-DOF hull they collided (random encounter 180 of
// seed 1, realistic sensing). colregs_new_risk_range keeps such a turn from making a new risk.
TEST(ColregsFixes, NoTurnBackToTheRouteMakesANewRisk) {
  const SimResult with = simulate(realisticRandomEncounter(180, "", true), "astar", "proposed");
  EXPECT_EQ(with.collisions, 0);
  EXPECT_TRUE(with.reached_goal) << with.message;
  EXPECT_TRUE(compliantWith(with, "TS1"));
  // Pinned with the tracking and latching of the time (the IMM's mode sojourn 60 s and steady q
  // 0.002, no latch in doubt): with today's defaults the vessel latches TS1 earlier, holds its
  // course, and passes 49.7 m off even without the rule.
  const SimResult without = simulate(
      realisticRandomEncounter(180,
                               "planner: {colregs_new_risk_range: 0, track_mode_sojourn: 60, track_steady_accel_psd: "
                               "0.002, colregs_latch_dcpa_sigmas: 0, colregs_latch_stopping: 0}\n",
                               true),
      "astar", "proposed");
  EXPECT_EQ(without.collisions, 1);
}

// Turning back to the route after another duty, the vessel swept its velocity through courses
// that were a risk of collision with a ship not yet latched, though the curved path itself
// passed clear; the judge latched the encounter mid-turn and the 3-DOF hull's yaw ran 8-23 deg
// past the latched heading (random encounters 24 and 72 of seed 1, realistic sensing).
// colregs_new_risk_sweep (250 m by default) keeps any sample from passing through such a course:
// the ship never becomes a risk. Off, they fail so.
TEST(ColregsFixes, NoTurnSweepsThroughARiskOfCollision) {
  for (const auto& [i, ship] : {std::pair<std::uint64_t, const char*>{24, "TS2"}, {72, "TS3"}}) {
    SCOPED_TRACE(i);
    const SimResult with = simulate(realisticRandomEncounter(i, "", true), "astar", "proposed");
    EXPECT_EQ(with.collisions, 0);
    EXPECT_TRUE(with.reached_goal) << with.message;
    EXPECT_TRUE(compliantWith(with, ship));
    const SimResult off =
        simulate(realisticRandomEncounter(i, "planner: {colregs_new_risk_sweep: 0}\n", true), "astar", "proposed");
    EXPECT_FALSE(compliantWith(off, ship));
  }
}

// The sweep test lets a starboard turn make a head-on or give-way risk (scene 2's TS2: the turn
// is the duty), but only one that turns on 15 deg past the state where it makes it: the judge
// measures the alteration from the latched heading, and turns that ended there were judged "no
// apparent starboard turn" (random encounter 436 of seed 1, 3-DOF: 6.2 deg from TS1's latched
// heading; 966: 4.5 deg from TS2's). Both pass every ship lawfully.
TEST(ColregsFixes, AStarboardTurnIntoAMeetingTurnsOnPastIt) {
  for (const std::uint64_t i : {436u, 966u}) {
    SCOPED_TRACE(i);
    const SimResult r = simulate(realisticRandomEncounter(i, "", true), "astar", "proposed");
    EXPECT_EQ(r.collisions, 0);
    EXPECT_TRUE(r.reached_goal) << r.message;
    for (const EncounterRecord& e : r.encounters) EXPECT_TRUE(e.compliant) << e.ship << " " << e.type << ": " << e.reason;
  }
}

// Rule 7(a): "if there is any doubt such risk shall be deemed to exist". On a track the judge's
// truth crosses dcpa_safe seconds before the track does, and what the vessel did in between
// (turning back to the route, mostly) broke the duty the judge latched: random encounters 138 and
// 500 of seed 1 (3-DOF) "did not keep course" by 5.7 and 7.2 deg for a stand-on ship latched
// 0.2 and 1.7 s before the planner did; 22 turned 20.8 deg to port for a give-way ship latched
// 4.6 s early. colregs_latch_dcpa_sigmas (1 by default) latches within one sigma_DCPA.
TEST(ColregsFixes, AnEncounterInDoubtIsLatched) {
  for (const auto& [i, ship] :
       {std::pair<std::uint64_t, const char*>{138, "TS3"}, {500, "TS3"}, {22, "TS1"}}) {
    SCOPED_TRACE(i);
    const SimResult with = simulate(realisticRandomEncounter(i, "", true), "astar", "proposed");
    EXPECT_EQ(with.collisions, 0);
    EXPECT_TRUE(with.reached_goal) << with.message;
    for (const EncounterRecord& e : with.encounters) EXPECT_TRUE(e.compliant) << e.ship << " " << e.type << ": " << e.reason;
    const SimResult off =
        simulate(realisticRandomEncounter(i, "planner: {colregs_latch_dcpa_sigmas: 0}\n", true), "astar", "proposed");
    EXPECT_FALSE(compliantWith(off, ship));
  }
}

// The 3-DOF hull swings on after the rudder is eased: turning back to the route at 13 deg/s,
// the vessel made Imazu 19's TS1 a stand-on risk, and its heading ran 12.7 deg past the one the
// judge latched. colregs_latch_stopping (on by default) latches the encounter once the heading
// the present yaw would stop at makes the risk, and holds that heading: every ship complies.
TEST(ColregsFixes, AnEncounterTheSwingWouldMakeIsLatchedBeforeIt) {
  const SimResult with = simulate(realisticImazu(19, "", true), "astar", "proposed");
  EXPECT_EQ(with.collisions, 0);
  EXPECT_TRUE(with.reached_goal) << with.message;
  for (const EncounterRecord& e : with.encounters) EXPECT_TRUE(e.compliant) << e.ship << " " << e.type << ": " << e.reason;
  const SimResult off =
      simulate(realisticImazu(19, "planner: {colregs_latch_stopping: 0}\n", true), "astar", "proposed");
  EXPECT_FALSE(compliantWith(off, "TS1"));
}

}  // namespace
}  // namespace usvplan
