#pragma once
/// PendingCondition: one ATALT / ATSPD / ATDIST / ATWPT condition of an aircraft (BlueSky's
/// bluesky/traffic/conditional.py, read, not copied): it holds when the sign of
/// target - actual changes (or reaches 0) between two checks; then its command runs once and
/// the condition is gone. Checked between ticks (Simulation); deleted with its aircraft.

#include <cstdint>
#include <string>

#include "adm/navigation/geodesy.h"
#include "server/command.h"

namespace tgf::server {

struct PendingCondition {
  enum class Kind : std::uint8_t { altitude, cas, mach, distance, waypoint };
  Kind kind = Kind::altitude;
  double target = 0.0;         ///< [m], CAS [m/s], Mach [-], [m] or the waypoint's leg + 0.5
  nav::LatLon point;           ///< distance: the reference position
  double last_difference = 0;  ///< target - actual at the last check
  Command command;             ///< what runs when it holds
  std::string text;            ///< the command as given (for the log)
  std::string waypoint;        ///< waypoint: its id (the leg index is found again after a new route)
};

}  // namespace tgf::server
