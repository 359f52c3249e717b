#pragma once
/// BlueSky's conditional commands ATALT, ATSPD, ATDIST, ATWPT (server/pending_condition.h;
/// command_spec.cpp has their declarations). The command is checked when given (it must parse,
/// in BlueSky's form: `KL204 SPD 250` as well as `SPD KL204 250`), runs once when the condition
/// holds, and is dropped with its aircraft. Tested in tests/server/conditional_commands_test.cpp.

#include <vector>

#include "server/command.h"
#include "server/commands/command_context.h"
#include "server/reply.h"

namespace tgf::server::commands {

Reply at_altitude(const AtAltitude& c, SimulationContext& ctx);
Reply at_speed(const AtSpeed& c, SimulationContext& ctx);
Reply at_distance(const AtDistance& c, SimulationContext& ctx);
Reply at_waypoint(const AtWaypoint& c, SimulationContext& ctx);

/// The check, between ticks: each condition that holds now is removed from its aircraft and
/// its command appended to `due` (with its aircraft's callsign and the command text, for the
/// log), to be applied by the caller after the check. No allocation unless one holds.
struct DueCommand {
  std::string callsign, text;
  Command command;
};
void collect_due_conditions(SimulationContext& ctx, std::vector<DueCommand>& due);

}  // namespace tgf::server::commands
