// Vertical route guidance: the route's restrictions ahead to the planner, its answer to the
// aircraft.  Seed 10.3.
#include "adm/guidance/vertical/vertical_guidance.h"

#include <cmath>
#include <span>

#include "adm/atmosphere.h"
#include "adm/guidance/vertical/route_restrictions.h"

namespace tgf::vertical {

VerticalGuidance::VerticalGuidance(const perf::AircraftType& type, const perf::GlobalParams& g)
    : planner_(type, g), type_(&type) {}

void VerticalGuidance::resume() {
  if (!fixes_) fixes_ = std::make_unique<std::array<PlannedFix, kMaxPlannedFixes>>();
  altitudes_ = speeds_ = true;
  planner_.reset();
  reported_miss_ = -1;
}

void VerticalGuidance::update(Aircraft& ac, const guidance::RouteManager& m,
                              const guidance::GuidanceInput& in, double dT_K) noexcept {
  const guidance::GuidanceMode mode = m.mode();
  const bool on_route = (mode == guidance::GuidanceMode::route_following ||
                         mode == guidance::GuidanceMode::automatic_capture) &&
                        ac.phase() == FlightPhase::airborne;
  // Without fix storage (no route command yet) the fixes go to this thread's buffer: same plan.
  thread_local std::array<PlannedFix, kMaxPlannedFixes> scratch;
  std::array<PlannedFix, kMaxPlannedFixes>& fixes = fixes_ ? *fixes_ : scratch;
  n_ = 0;
  if (on_route) {
    const guidance::GuidanceStatus st = m.status();
    if (!st.route_complete)
      n_ = restricted_fixes_ahead(m.route(), st.leg, st.to_go_m, std::span<PlannedFix>(fixes));
  }
  for (int i = 0; i < n_; ++i) {
    Restriction& r = fixes[static_cast<std::size_t>(i)].restriction;
    if (!altitudes_) r.altitude = {};
    if (!speeds_) r.speed = {};
  }
  const dynamics::AircraftState& x = ac.state();
  const atmosphere::Conditions c = atmosphere::conditions(x.position.h_m, dT_K);
  PlannerInput pin;
  pin.h_m = x.position.h_m;
  pin.tas_mps = x.tas_mps;
  pin.cas_mps = atmosphere::tas_to_cas(x.tas_mps, c);
  pin.ground_speed_mps = in.gs_mps;
  pin.mass_kg = x.mass_kg;
  pin.dT_K = dT_K;
  // The descent speed when no restriction gives one: the pilot's, else the type's schedule.
  const control::SpeedRequest& s = ac.targets().speed;
  switch (s.kind) {
    case control::SpeedCommand::cas:
      pin.descent_cas_mps = s.cas_mps;
      break;
    case control::SpeedCommand::mach:
      pin.descent_mach = s.mach;
      break;
    case control::SpeedCommand::cas_mach:
      pin.descent_cas_mps = s.cas_mps;
      pin.descent_mach = s.mach;
      break;
    case control::SpeedCommand::schedule:
      pin.descent_cas_mps = type_->average_speeds().v_des2_cas_mps;
      pin.descent_mach = type_->average_speeds().m_des;
      break;
  }
  pin.config = ac.config();
  pin.gear_down = ac.gear_down();
  pin.fixes = std::span<const PlannedFix>(fixes.data(), static_cast<std::size_t>(n_));
  VerticalTarget v = n_ > 0 ? planner_.step(pin) : VerticalTarget{};
  if (n_ == 0) planner_.reset();
  if (v.active && !altitudes_) {
    // Speeds only: the pilot's altitude and rate stand.
    v.h_m = ac.targets().h_m;
    v.vs_commanded = ac.targets().vs_commanded;
    v.vs_mps = ac.targets().vs_mps;
    v.phase = VerticalPhase::none;
    v.miss_index = -1;
  }
  const bool finite = std::isfinite(v.h_m) && std::isfinite(v.vs_mps) &&
                      std::isfinite(v.speed.value) && v.h_m >= 0.0 && v.h_m <= type_->h_mo_m &&
                      (!v.vs_commanded || (v.vs_mps > 0.0 && v.vs_mps <= units::fpm_to_mps(8000.0)));
  if (!finite) v = VerticalTarget{};
  if (was_active_ && !v.active && altitudes_ && std::isfinite(last_h_m_)) {
    // Passed the last restriction (or left the route): keep the altitude flown to.
    try {
      ac.command_altitude(last_h_m_);
    } catch (...) {  // cannot happen: last_h_m_ passed set_vertical's range check
    }
  }
  try {
    ac.set_vertical(v);  // checked above: does not throw
  } catch (...) {
    v = VerticalTarget{};
  }
  if (v.active) last_h_m_ = v.h_m;
  was_active_ = v.active;
  if (v.active && v.miss_index >= 0) {
    const std::int64_t key = static_cast<std::int64_t>(v.miss_id);
    if (key != reported_miss_) {
      reported_miss_ = key;
      new_miss_ = true;
    }
  }
  target_ = v;
}

}  // namespace tgf::vertical
