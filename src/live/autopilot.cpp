#include "usvplan/live/autopilot.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "usvplan/core/error.hpp"
#include "usvplan/live/units.hpp"

namespace usvplan::live {

ApbFields apbFields(const AutopilotCommand& c) {
  const bool valid = c.mode != DemandMode::Void;
  return {.valid = valid, .cross_track_error_m = c.cross_track_error, .arrival_circle_entered = c.arrival_circle_entered,
          .perpendicular_passed = c.perpendicular_passed, .bearing_origin_to_destination = c.bearing_origin_to_destination,
          .destination_id = c.destination_id, .bearing_to_destination = c.bearing_to_destination,
          .heading_to_steer = c.heading_to_steer, .mode = valid ? 'A' : 'N'};
}

SpeedDemand speedDemand(const AutopilotCommand& c) {
  return {c.command.u, yawRateToTurnRate(c.command.r), c.mode, c.utc};
}

std::string commandJson(const AutopilotCommand& c) {
  for (const double v : {c.utc, c.command.u, c.command.r, c.heading_to_steer, c.bearing_origin_to_destination,
                         c.bearing_to_destination, c.cross_track_error})
    if (!std::isfinite(v)) throw Error("autopilot command: a number is not finite");
  nlohmann::ordered_json j;
  j["class"] = "USVPLAN.CMD";
  j["time"] = c.utc;
  j["utc"] = formatUtcTime(c.utc);
  j["mode"] = std::string(1, static_cast<char>(c.mode));
  j["heading_to_steer"] = c.heading_to_steer;
  j["speed"] = c.command.u;
  j["turn_rate"] = yawRateToTurnRate(c.command.r);
  j["r"] = c.command.r;
  j["destination"] = c.destination_id;
  j["bearing_origin_to_destination"] = c.bearing_origin_to_destination;
  j["bearing_to_destination"] = c.bearing_to_destination;
  j["cross_track_error"] = c.cross_track_error;
  j["arrived"] = c.arrival_circle_entered;
  j["perpendicular_passed"] = c.perpendicular_passed;
  j["note"] = c.note;
  // Invalid UTF-8 in a note is replaced, never thrown about.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

AutopilotLines encodeAutopilot(const AutopilotCommand& c, std::string_view talker) {
  return {encodeApb(apbFields(c), talker), encodeSpeedDemand(speedDemand(c)), commandJson(c)};
}

}  // namespace usvplan::live
