// The 22 Imazu problems (study/imazu.hpp; sources and choices in docs/encounters.md).
#include "usvplan/study/imazu.hpp"

#include <cmath>

#include <fmt/format.h>

#include "usvplan/core/error.hpp"
#include "usvplan/sim/colregs_judge.hpp"
#include "usvplan/sim/judge_params.hpp"

namespace usvplan::study {
namespace {

constexpr double kDeg = kPi / 180.0;

// Sawada et al. (2021) Table 4 as transcribed in the implementations named in
// docs/encounters.md: (X north NM, Y east NM, course deg, speed factor). Where they disagree
// (problems 12 and 16), the choice made is the one docs/encounters.md explains.
constexpr ImazuShip kHeadOn{6.000, 0.000, 180, 1};
constexpr ImazuShip kFromStarboard90{0.000, 6.000, -90, 1};
constexpr ImazuShip kFromPort90{0.000, -6.000, 90, 1};
constexpr ImazuShip kAheadSlow{-4.200, 0.000, 0, 0.7};  // ahead, slower: the own ship overtakes it
constexpr ImazuShip kPort45{-4.243, -4.243, 45, 1};
constexpr ImazuShip kPort45Slow{-2.970, -2.970, 45, 0.7};
constexpr ImazuShip kStarboard45{-4.243, 4.243, -45, 1};
constexpr ImazuShip kStarboard10{-5.909, 1.042, -10, 1};
constexpr ImazuShip kPort10{-5.909, -1.042, 10, 1};
constexpr ImazuShip kStarboard15{-5.796, 1.553, -15, 1};
constexpr ImazuShip kPort15{-5.796, -1.553, 15, 1};
constexpr ImazuShip kStarboard30{-5.196, 3.000, -30, 1};
constexpr ImazuShip kStarboardBow135{4.243, 4.243, -135, 1};

}  // namespace

const std::vector<ImazuProblem>& imazuTable() {
  static const std::vector<ImazuProblem> table = {
      {1, {kHeadOn}},
      {2, {kFromStarboard90}},
      {3, {kAheadSlow}},
      {4, {kPort45}},
      {5, {kHeadOn, kFromStarboard90}},
      {6, {kStarboard10, kStarboard45}},
      {7, {kAheadSlow, kStarboard45}},
      {8, {kHeadOn, kFromStarboard90}},  // as problem 5 in every transcription of Table 4
      {9, {kStarboard30, kFromStarboard90}},
      {10, {kFromStarboard90, kPort15}},
      {11, {kFromPort90, kStarboard30}},
      {12, {kHeadOn, kStarboard45, kStarboard10}},
      {13, {kHeadOn, kPort10, kPort45}},
      {14, {kStarboard10, kStarboard45, kFromStarboard90}},
      {15, {kAheadSlow, kStarboard45, kFromStarboard90}},
      {16, {kPort45Slow, kFromPort90, kFromStarboard90}},
      {17, {kAheadSlow, kPort10, kStarboard45}},
      {18, {kStarboardBow135, kStarboard15, kStarboard30}},
      {19, {kPort15, kStarboard15, kStarboardBow135}},
      {20, {kAheadSlow, kStarboard15, kFromStarboard90}},
      {21, {kStarboard15, kPort15, kFromStarboard90}},
      {22, {kAheadSlow, kStarboard45, kFromStarboard90}},  // as problem 15 in most transcriptions
  };
  return table;
}

std::string imazuName(int number) { return fmt::format("imazu-{:02d}", number); }

EncounterDesign imazuProblem(int number) {
  if (number < 1 || number > kImazuProblems)
    throw InputError("", "imazu", fmt::format("no Imazu problem {} (they are 1 to {})", number, kImazuProblems));
  const ImazuProblem& p = imazuTable()[static_cast<std::size_t>(number - 1)];
  EncounterDesign d;
  d.set = "imazu";
  d.index = static_cast<std::uint64_t>(number);
  d.name = imazuName(number);
  d.bounds = encounterBounds(kImazuRange);
  d.own_start = {0.0, -kImazuRange};
  d.goal = {0.0, kImazuRange};
  d.own_speed = kImazuOwnSpeed;
  const Vec2 own_velocity = Vec2::polar(d.own_speed, d.ownHeading());
  const ColregsThresholds th = judgeThresholds(JudgeParams{});
  std::string kinds;
  for (std::size_t i = 0; i < p.ships.size(); ++i) {
    const ImazuShip& src = p.ships[i];
    DesignedShip s;
    s.name = fmt::format("TS{}", i + 1);
    s.radius = kImazuShipRadius;
    // Clockwise from north -> counter-clockwise from east; the start is one CPA time back
    // along the course from the meeting point (0, 0), so the source's X, Y are a check only.
    s.velocity = Vec2::polar(kImazuOwnSpeed * src.speed_factor, kPi / 2.0 - src.course_deg * kDeg);
    s.start = s.velocity * -kImazuCpaTime;
    s.t_cpa = kImazuCpaTime;
    s.dcpa = 0.0;
    const Ship probe{s.name, s.radius, ShipTrack::constantVelocity(s.start, s.velocity)};
    s.designed = expectedEncounterType(d.own_start, own_velocity, d.straightTime(), probe, th);
    s.note = fmt::format("{}: Table 4 (X {:.3f}, Y {:.3f} NM, course {:03.0f}), {} m/s", encounterTypeName(s.designed),
                         src.north_nm, src.east_nm, std::fmod(src.course_deg + 360.0, 360.0),
                         kImazuOwnSpeed * src.speed_factor);
    kinds += (kinds.empty() ? "" : ", ") + std::string(encounterTypeName(s.designed));
    d.ships.push_back(s);
  }
  d.description = fmt::format("Imazu problem {}: {} ship{} ({}), all meeting the own ship at (0, 0) at t = {:.0f} s",
                              number, p.ships.size(), p.ships.size() == 1 ? "" : "s", kinds, kImazuCpaTime);
  return d;
}

}  // namespace usvplan::study
