#pragma once
/// The traffic verbs (command_spec.cpp has their declarations): CRE (at a position or on a runway), TAKEOFF,
/// DEL, POS, LIST.
/// Tested in tests/server/traffic_commands_test.cpp.

#include "server/command.h"
#include "server/commands/command_context.h"
#include "server/reply.h"

namespace tgf::server::commands {

Reply create(const CreateAircraft& c, SimulationContext& ctx);
/// CRE callsign type AIRPORT/RWY: parked at the threshold (adm RunwayPosition).
Reply create_on_runway(const CreateOnRunway& c, SimulationContext& ctx);
/// TAKEOFF / CTO: Aircraft::command_takeoff; REJECTED unless parked on a runway.
Reply takeoff(const TakeOff& c, SimulationContext& ctx);
Reply remove(const DeleteAircraft& c, SimulationContext& ctx);
Reply position(const QueryPosition& c, SimulationContext& ctx);
Reply list(const ListAircraft& c, SimulationContext& ctx);

}  // namespace tgf::server::commands
