#pragma once
// The 22 Imazu problems (Imazu 1987), the standard set of one- to three-ship encounters, as
// Sawada, Sato and Majima (2021, J. Mar. Sci. Technol. 26:509-524, Table 4) give them: own ship
// at (X, Y) = (-6, 0) NM heading 000 towards (6, 0) NM; each target ship on a straight course
// through the origin at a speed that brings it there when the own ship arrives (the same speed
// as the own ship, 0.7 of it for a ship being overtaken). X is north, Y east, courses clockwise
// from north (the ship-manoeuvring frame). docs/encounters.md holds the table, the sources and
// where transcriptions of it disagree.
//
// Scaled to this project: 6 NM -> 1000 m and a common CPA time of 100 s, so the own ship sails
// (0, -1000) -> (0, 1000) at 10 m/s and meets every ship at (0, 0) at t = 100 s.
#include <vector>

#include "usvplan/study/encounters.hpp"

namespace usvplan::study {

/// One target ship of a problem, in the source's frame and units.
struct ImazuShip {
  double north_nm{0};     ///< X, NM: start north of the meeting point
  double east_nm{0};      ///< Y, NM: start east of the meeting point
  double course_deg{0};   ///< psi, deg clockwise from north
  double speed_factor{1};  ///< speed / own ship's speed (0.7 for a ship the own ship overtakes)
};

struct ImazuProblem {
  int number{0};
  std::vector<ImazuShip> ships;
};

inline constexpr int kImazuProblems = 22;
inline constexpr double kImazuCpaTime = 100;     ///< s, when every ship would meet the own ship
inline constexpr double kImazuOwnSpeed = 10;     ///< m/s
inline constexpr double kImazuRange = 1000;      ///< m: the source's 6 NM
inline constexpr double kImazuShipRadius = 5;    ///< m, every target ship's hull radius

/// The 22 problems in order (problem n at index n - 1).
const std::vector<ImazuProblem>& imazuTable();

/// Problem `number` (1..22) as a design: positions from each ship's course and speed, so that
/// it reaches (0, 0) at kImazuCpaTime. Throws InputError for another number.
EncounterDesign imazuProblem(int number);

/// "imazu-07": the scenario name and the file name's stem under scenarios/imazu/.
std::string imazuName(int number);

}  // namespace usvplan::study
