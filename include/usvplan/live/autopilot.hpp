#pragma once
// One decision as the autopilot hears it: an APB with the heading to steer, the proprietary
// $PUSVS with the speed and turn-rate demand, and the same decision as one JSON line for
// programs (docs/live.md documents all three). The live loop fills an AutopilotCommand from
// the planner's LocalDecision and the route; this file only says it in the three forms.
#include <string>

#include "usvplan/data/geo.hpp"
#include "usvplan/live/nmea.hpp"
#include "usvplan/vessel/model.hpp"

namespace usvplan::live {

struct AutopilotCommand {
  UtcSeconds utc{0};         ///< time of the fix the decision answers
  DemandMode mode{DemandMode::Autonomous};
  VesselCommand command;     ///< the planner's demand: u (m/s), r (rad/s, counter-clockwise positive)
  double heading_to_steer{0};  ///< degrees true, [0, 360)
  double bearing_origin_to_destination{0};  ///< degrees true: the route leg's bearing
  double bearing_to_destination{0};         ///< degrees true, from the present position
  std::string destination_id;               ///< the waypoint's name (APB cuts it to 10 characters)
  double cross_track_error{0};              ///< m, + = the vessel is right of the leg
  bool arrival_circle_entered{false};
  bool perpendicular_passed{false};
  std::string note;          ///< the planner's note ("give-way TS1"); JSON only
};

struct AutopilotLines {
  std::string apb;           ///< "$INAPB,…*hh\r\n"
  std::string speed_demand;  ///< "$PUSVS,…*hh\r\n"
  std::string json;          ///< one line ending "\n"
  /// apb + speed_demand: the NMEA datagram.
  std::string nmea() const { return apb + speed_demand; }
};

/// The APB fields of a command: valid unless the mode is Void, mode indicator A (N when Void).
ApbFields apbFields(const AutopilotCommand& c);
/// The $PUSVS of a command: speed = u, turn rate = yawRateToTurnRate(r).
SpeedDemand speedDemand(const AutopilotCommand& c);
/// The JSON line: {"class":"USVPLAN.CMD","time":…,"utc":"…","mode":"A",…}; numbers in their
/// shortest exact form, so the line holds the decision bit for bit.
std::string commandJson(const AutopilotCommand& c);
/// All three. Throws usvplan::Error for a non-finite number (a planner bug, not an input).
AutopilotLines encodeAutopilot(const AutopilotCommand& c, std::string_view talker = "IN");

}  // namespace usvplan::live
