#pragma once
// Sailing times from one point to many (the missions' matrix, docs/missions.md): one
// time-aware search on astar-time's lattice per departure point gives its times to all the
// others, instead of one full plan per pair. The times are the lattice's (an estimate a little
// above the polished planners'), which is what choosing an order needs.
#include <vector>

#include "usvplan/core/vec2.hpp"
#include "usvplan/scenario/scenario.hpp"

namespace usvplan {

struct SailingTimeLattice {
  double resolution{10};  ///< m, cell size
  int directions{16};     ///< moves per cell: 8, 16 or 32
};

/// Sailing time (eq. 6, s) from `from` to each of `to`, departing at t0; +inf where none is
/// sailable. Throws InputError for a lattice the map cannot take (resolution, directions).
std::vector<double> sailingTimesFrom(const Scenario& scenario, Vec2 from, double t0, const std::vector<Vec2>& to,
                                     const SailingTimeLattice& lattice = {});

}  // namespace usvplan
