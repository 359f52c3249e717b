#pragma once
/// BlueSky's flight-management verbs mapped onto tgf's route and vertical guidance
/// (command_spec.cpp has their declarations; docs/bluesky.md the deviations): DEST, ORIG, LNAV,
/// VNAV. Reference: BlueSky's bluesky/traffic/autopilot.py (setdest, setorig, setLNAV,
/// setVNAV), read, not copied. Tested in tests/server/fms_commands_test.cpp.
///
/// DEST to an airport: the route is extended by a final approach fix on the extended centre
/// line of the chosen ILS runway (crossed at the glide-slope altitude) and the runway threshold,
/// flown on the localizer; the ILS clearance follows 30 nm along the route from the threshold
/// (or when the localizer leg becomes active), as ILS clears a flight on a route (seed 10.7), so
/// the aircraft lands and leaves the traffic at the end of its roll (seed 5.2.3). The runway is
/// the ILS runway with the largest headwind; in calm air (or a tie) the one whose landing course
/// is closest to the course from the route's last point (or the aircraft) to the airport.

#include "server/command.h"
#include "server/commands/command_context.h"
#include "server/reply.h"

namespace tgf::server::commands {

Reply set_destination(const SetDestination& c, SimulationContext& ctx);
Reply set_origin(const SetOrigin& c, SimulationContext& ctx);
Reply set_lnav(const SetLnav& c, SimulationContext& ctx);
Reply set_vnav(const SetVnav& c, SimulationContext& ctx);

/// Between ticks: gives the ILS clearance to each aircraft whose DEST approach reached its
/// localizer leg (Flight::approach_on_final). No allocation unless one is cleared.
void engage_destination_approaches(SimulationContext& ctx);

}  // namespace tgf::server::commands
