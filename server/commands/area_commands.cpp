#include "server/commands/area_commands.h"

#include <cstdio>
#include <string>

#include "core/units.h"

namespace tgf::server::commands {

using namespace units;

namespace {

// A new area: whether each aircraft is inside is taken now, so one outside is not deleted.
Reply activate(DeletionArea area, SimulationContext& ctx, const std::string& what) {
  ctx.airspace.deletion_area = area;
  ctx.airspace.deletion_area_on = true;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < ctx.traffic.size(); ++i) {
    Flight& f = ctx.traffic[i];
    const auto& p = f.aircraft.state().position;
    f.inside_area = area.contains({p.lat_rad, p.lon_rad}, p.h_m);
    inside += f.inside_area ? 1 : 0;
  }
  return Reply::success("deletion area " + what + ": " + std::to_string(inside) +
                            " aircraft inside; those leaving it are deleted",
                        {{"inside", inside}});
}

std::string limits(const DeletionArea& a) {
  std::string s;
  if (a.bottom_m) s += " from " + fmt_alt(*a.bottom_m);
  if (a.top_m) s += " up to " + fmt_alt(*a.top_m);
  return s;
}

}  // namespace

Reply set_area_box(const SetAreaBox& c, SimulationContext& ctx) {
  DeletionArea a;
  a.shape = DeletionArea::Shape::box;
  a.lat1_rad = c.lat1_rad;
  a.lon1_rad = c.lon1_rad;
  a.lat2_rad = c.lat2_rad;
  a.lon2_rad = c.lon2_rad;
  a.top_m = c.top_m;
  a.bottom_m = c.bottom_m;
  if (a.top_m && a.bottom_m && *a.top_m < *a.bottom_m) std::swap(a.top_m, a.bottom_m);  // BlueSky
  char b[128];
  std::snprintf(b, sizeof b, "box %.4f %.4f %.4f %.4f", rad_to_deg(c.lat1_rad),
                rad_to_deg(c.lon1_rad), rad_to_deg(c.lat2_rad), rad_to_deg(c.lon2_rad));
  return activate(a, ctx, b + limits(a));
}

Reply set_area_circle(const SetAreaCircle& c, SimulationContext& ctx) {
  DeletionArea a;
  a.shape = DeletionArea::Shape::circle;
  a.lat1_rad = c.lat_rad;
  a.lon1_rad = c.lon_rad;
  a.radius_m = c.radius_m;
  char b[128];
  std::snprintf(b, sizeof b, "circle %.4f %.4f radius %.1f nm", rad_to_deg(c.lat_rad),
                rad_to_deg(c.lon_rad), m_to_nm(c.radius_m));
  return activate(a, ctx, b);
}

Reply switch_area(const SwitchArea& c, SimulationContext& ctx) {
  if (c.state == Switch::off) {
    ctx.airspace.deletion_area_on = false;
    return Reply::success("deletion area off");
  }
  if (!ctx.airspace.deletion_area)
    return Reply::error(ErrorCode::rejected, "AREA ON: no area defined (AREA lat lon lat lon)");
  return activate(*ctx.airspace.deletion_area, ctx, "on again");
}

std::size_t delete_area_leavers(SimulationContext& ctx) {
  if (!ctx.airspace.deletion_area_on || !ctx.airspace.deletion_area) return 0;
  const DeletionArea& area = *ctx.airspace.deletion_area;
  std::size_t deleted = 0;
  for (std::size_t i = 0; i < ctx.traffic.size();) {
    Flight& f = ctx.traffic[i];
    const auto& p = f.aircraft.state().position;
    const bool inside = area.contains({p.lat_rad, p.lon_rad}, p.h_m);
    if (f.inside_area && !inside) {
      retire(ctx, f);
      const std::string callsign = f.callsign;
      ctx.traffic.remove(callsign);
      ++deleted;
      continue;
    }
    f.inside_area = inside;
    ++i;
  }
  return deleted;
}

}  // namespace tgf::server::commands
