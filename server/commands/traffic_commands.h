#pragma once
/// The traffic verbs (command_spec.cpp has their declarations): CRE (at a position or on a runway), TAKEOFF,
/// DEL, POS, LIST.
/// Tested in tests/server/traffic_commands_test.cpp.

#include <optional>
#include <string>

#include "server/command.h"
#include "server/commands/command_context.h"
#include "server/reply.h"

namespace tgf::server::commands {

Reply create(const CreateAircraft& c, SimulationContext& ctx);
/// CRE callsign type AIRPORT/RWY: parked at the threshold (adm RunwayPosition).
Reply create_on_runway(const CreateOnRunway& c, SimulationContext& ctx);
/// CRE callsign type POINT alt spd [hdg]: the first form at the point's position.
Reply create_at_point(const CreateAtPoint& c, SimulationContext& ctx);
/// The CRE a command means with its point resolved (CreateAircraft as given; CreateAtPoint
/// at the point's position), or nullopt with `error` set (unknown point, not a CRE).
std::optional<CreateAircraft> resolved_create(const Command& c, const SimulationContext& ctx,
                                              Reply& error);
/// BlueSky creates an aircraft outside its type's envelope; a lenient .scn load creates it at
/// the nearest flyable state instead: the altitude capped at the ceiling, the speed held to
/// [V_min,LD, V_MO/M_MO] at that altitude. Returns the adjusted CRE and the limits it was held
/// to ("above the A320 ceiling of 39800 ft"), or nullopt when the CRE is inside (or its type
/// unknown). Only tgf-server's lenient scenario load calls it; the control socket refuses.
struct FlyableCreate {
  CreateAircraft create;
  std::string why;
};
std::optional<FlyableCreate> nearest_flyable(const CreateAircraft& c,
                                             const SimulationContext& ctx);
/// TAKEOFF / CTO: Aircraft::command_takeoff; REJECTED unless parked on a runway.
Reply takeoff(const TakeOff& c, SimulationContext& ctx);
Reply remove(const DeleteAircraft& c, SimulationContext& ctx);
Reply position(const QueryPosition& c, SimulationContext& ctx);
Reply list(const ListAircraft& c, SimulationContext& ctx);

}  // namespace tgf::server::commands
