#pragma once
/// AREA: BlueSky's deletion area (server/deletion_area.h; command_spec.cpp has the three
/// forms: a box, a circle, ON/OFF). Tested in tests/server/area_commands_test.cpp.

#include "server/command.h"
#include "server/commands/command_context.h"
#include "server/reply.h"

namespace tgf::server::commands {

Reply set_area_box(const SetAreaBox& c, SimulationContext& ctx);
Reply set_area_circle(const SetAreaCircle& c, SimulationContext& ctx);
Reply switch_area(const SwitchArea& c, SimulationContext& ctx);

/// The check (every kDeletionAreaInterval_s, between ticks): each aircraft that was inside the
/// area at the last check and is outside now is deleted as DEL deletes it. Returns their count.
/// No allocation unless one leaves.
std::size_t delete_area_leavers(SimulationContext& ctx);

}  // namespace tgf::server::commands
