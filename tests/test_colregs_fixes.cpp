// The COLREGs failures fixed in issue 20, each pinned by a test that fails if its fix is undone:
// the Imazu problems that failed (4, 6, 13, 14), the coast demo's BELT FERRY (Rule 8(d)), the
// "so close" Rule 17(b) and the track-aware latch margins.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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

}  // namespace
}  // namespace usvplan
