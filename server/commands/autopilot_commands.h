#pragma once
/// The autopilot and transponder verbs (command_spec.cpp has their declarations): HDG, ALT,
/// SPD, VS, SQUAWK, IDENT. Tested in tests/server/autopilot_commands_test.cpp.

#include <optional>

#include "server/command.h"
#include "server/commands/command_context.h"
#include "server/reply.h"

namespace tgf::server::commands {

Reply heading(const SetHeading& c, SimulationContext& ctx);
Reply altitude(const SetAltitude& c, SimulationContext& ctx);
Reply speed(const SetSpeed& c, SimulationContext& ctx);
Reply vertical_speed(const SetVerticalSpeed& c, SimulationContext& ctx);
Reply squawk(const SetSquawk& c, SimulationContext& ctx);
Reply ident(const Ident& c, SimulationContext& ctx);

/// A SPD below the aircraft's slowest selectable speed (V_min,LD at its altitude and at the
/// selected one, whichever is higher) as a SPD of that speed in kt CAS; nullopt when the speed
/// is not below it or the aircraft does not exist. A lenient .scn's `SPD acid 0` (BlueSky's
/// 0 kt, which its performance limits hold at the minimum speed).
std::optional<SetSpeed> slowest_flyable_speed(const SetSpeed& c, const SimulationContext& ctx);

}  // namespace tgf::server::commands
