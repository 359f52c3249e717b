#pragma once
/// RESET (BlueSky's reset, as far as the traffic goes; command_spec.cpp has its declaration).
/// Tested in tests/server/area_commands_test.cpp and tests/server/bluesky_script_verbs_test.cpp.

#include "server/command.h"
#include "server/commands/command_context.h"
#include "server/reply.h"

namespace tgf::server::commands {

Reply reset_simulation(const ResetSimulation& c, SimulationContext& ctx);

}  // namespace tgf::server::commands
