#pragma once
// Pictures of a simulation run (own track coloured by speed over ground, ships' tracks with
// time ticks, closest approaches, collisions) and a self-contained HTML replay page.
// See docs/pictures.md.
#include <optional>
#include <string>
#include <vector>

#include "usvplan/report/canvas.hpp"
#include "usvplan/scenario/scenario.hpp"
#include "usvplan/sim/simulator.hpp"

namespace usvplan {

/// Draws the run over the scenario's map. An empty file name means "don't write that format".
void drawSimulationPictures(const Scenario&, const SimResult&, const std::string& svg, const std::string& png);
/// The same with explicit picture options.
void drawSimulationPictures(const Scenario&, const SimResult&, const std::string& svg, const std::string& png,
                            const PictureOptions& options);
/// One self-contained HTML file (inline CSS/JS, data as JSON, no network) replaying the run.
void writeReplayHtml(const Scenario&, const SimResult&, const std::string& file);

// --- what the pictures and the replay read from a run (shared, so both show the same) ---

/// The run's end: the last trajectory time, else a finite sailing time, else 0.
double runDuration(const SimResult& r);
/// Own position at time t, linear between trajectory samples; nullopt when t is outside the
/// trajectory or not finite.
std::optional<Vec2> ownPositionAt(const std::vector<TrajectorySample>& trajectory, double t);
/// Speed over ground of each trajectory step i -> i+1 (size n-1), from the sampled positions:
/// what the vessel made good, current included. NaN for a step with no elapsed time.
std::vector<double> speedOverGround(const std::vector<TrajectorySample>& trajectory);
struct ShipSample {
  double t{0};
  Vec2 position;
  double heading{0};  ///< rad, from the velocity (the last one held when the ship stops)
};
/// A ship every `dt` s over [0, t_end] (and at t_end).
std::vector<ShipSample> shipSamples(const Ship& ship, double t_end, double dt);
/// The scenario's ship of that name, or nullptr.
const Ship* findShip(const Scenario& s, const std::string& name);

}  // namespace usvplan
