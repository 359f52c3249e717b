#include "server/commands/reset_command.h"

#include <string>

namespace tgf::server::commands {

Reply reset_simulation(const ResetSimulation&, SimulationContext& ctx) {
  const std::size_t n = ctx.traffic.size();
  while (ctx.traffic.size() > 0) {
    Flight& f = ctx.traffic[ctx.traffic.size() - 1];
    retire(ctx, f);
    const std::string callsign = f.callsign;
    ctx.traffic.remove(callsign);
  }
  ctx.airspace.wind = dynamics::WindField{};
  ctx.airspace.wind_layers.clear();
  ctx.airspace.deletion_area.reset();
  ctx.airspace.deletion_area_on = false;
  return Reply::success("reset: " + std::to_string(n) + " aircraft deleted, wind calm, no area");
}

}  // namespace tgf::server::commands
