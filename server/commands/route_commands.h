#pragma once
/// The route verbs (seed 8.3; command_spec.cpp has their declarations): DEFWPT, ADDWPT, ROUTE,
/// DIRECT, CROSS, CAPTURE, INTERCEPT, ILS, GOAROUND, HOLD. The
/// crossing restrictions of ADDWPT, ROUTE and CROSS are flown by the flight's
/// vertical::VerticalGuidance. Tested in tests/server/route_commands_test.cpp.

#include "server/command.h"
#include "server/commands/command_context.h"
#include "server/reply.h"

namespace tgf::server::commands {

Reply define_waypoint(const DefineWaypoint& c, SimulationContext& ctx);
Reply add_waypoint(const AddWaypoint& c, SimulationContext& ctx);
Reply assign_route(const AssignRoute& c, SimulationContext& ctx);
Reply direct_to(const DirectTo& c, SimulationContext& ctx);
Reply cross_fix(const CrossFix& c, SimulationContext& ctx);
Reply capture_route(const CaptureRoute& c, SimulationContext& ctx);
Reply intercept_route(const InterceptRoute& c, SimulationContext& ctx);
Reply fly_ils(const FlyIls& c, SimulationContext& ctx);
Reply go_around(const GoAround& c, SimulationContext& ctx);
Reply hold_at(const HoldAtFix& c, SimulationContext& ctx);

}  // namespace tgf::server::commands
