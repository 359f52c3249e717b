// Prepare for approach: descent below the glide slope before its coverage, the energy devices.
// Seed 10.2 (10.1-10.9), 10.3, 10.1.3.
#include "adm/guidance/vertical/approach_guidance.h"

#include <algorithm>
#include <array>
#include <span>

#include "adm/atmosphere.h"

namespace tgf::vertical {

ApproachGuidance::ApproachGuidance(const perf::AircraftType& type, const perf::GlobalParams& g,
                                   double mass_kg)
    : type_(&type), energy_(type, mass_kg), planner_(type, g) {}

void ApproachGuidance::begin(double mass_kg) noexcept {
  energy_ = ApproachEnergyManager(*type_, mass_kg);  // no allocation: a value type
  energy_.set_state(ApproachState::prepare);
  planner_.reset();
  dev_ = {};
  active_ = true;
  high_ = descending_ = fix_brakes_ = false;
}

void ApproachGuidance::end() noexcept {
  energy_.set_state(ApproachState::en_route);
  planner_.reset();
  dev_ = {};
  active_ = false;
  high_ = descending_ = fix_brakes_ = false;
}

void ApproachGuidance::land() noexcept {
  energy_.set_state(ApproachState::landing);
  planner_.reset();
  active_ = false;
  high_ = descending_ = fix_brakes_ = false;
}

const Devices& ApproachGuidance::landing_step(const EnergyInputs& in, int flap_flown,
                                              double dt_s) noexcept {
  energy_.set_flap_flown(flap_flown);
  dev_ = energy_.step(in, dt_s);
  return dev_;
}

ApproachGuidanceOutput ApproachGuidance::step(const ApproachGuidanceInput& in,
                                              double dt_s) noexcept {
  if (!active_) return {};
  x_raw_m_ = in.x_raw_m;
  ApproachGuidanceOutput out;
  double fix_distance_m = 0.0, fix_tas_mps = 0.0;
  const bool high = in.cleared_altitude_m > in.coverage_altitude_m + kHighMargin_m;
  if (high != high_) planner_.reset();
  high_ = high;
  if (high) {
    std::array<PlannedFix, 1> q{};
    q[0].id = 1;
    q[0].distance_m = std::max(in.x_raw_m - std::max(in.coverage_distance_m, in.q_distance_m), 1.0);
    q[0].restriction.altitude = AltitudeRestriction::at_or_below(in.q_altitude_m);
    q[0].restriction.speed = SpeedRestriction::cas(in.q_cas_mps);
    PlannerInput p;
    p.h_m = in.h_m;
    p.tas_mps = in.tas_mps;
    p.cas_mps = in.cas_mps;
    p.ground_speed_mps = in.ground_speed_mps;
    p.mass_kg = in.mass_kg;
    p.dT_K = in.dT_K;
    p.descent_cas_mps = in.descent_cas_mps;
    p.descent_mach = in.descent_mach;
    p.config = in.config;
    p.gear_down = in.gear_down;
    p.fixes = std::span<const PlannedFix>(q.data(), q.size());
    out.vertical = planner_.step(p);
    // Trigger 2: (10.4) toward the fix against (10.3) clean at idle.
    const double d = q[0].distance_m;
    fix_distance_m = d;
    fix_tas_mps = atmosphere::cas_to_tas(in.q_cas_mps, in.q_altitude_m, in.dT_K);
    const double e_fix = specific_energy(fix_tas_mps, in.q_altitude_m);
    const double eg_needed = needed_energy_gradient(e_fix, specific_energy(in.tas_mps, in.h_m), d);
    const double eg_clean =
        energy_gradient(in.idle_thrust_N, in.clean_drag_N, std::max(in.mass_kg, 1.0));
    descending_ = in.h_m > in.q_altitude_m + kHighMargin_m;
    if (!descending_ || eg_needed > (1.0 - kSpeedBrakeMargin) * eg_clean)
      fix_brakes_ = false;
    else if (eg_needed < eg_clean)
      fix_brakes_ = true;
  } else {
    descending_ = fix_brakes_ = false;
  }
  EnergyInputs e;
  e.tas_mps = in.tas_mps;
  e.cas_mps = in.cas_mps;
  e.h_above_runway_m = in.h_m - in.runway_elevation_m;
  e.x_raw_m = in.x_raw_m;
  e.target_tas_mps = in.threshold_tas_mps;
  if (descending_) {
    // High: the target point of (10.4) is the restriction (the seed's example target is the
    // outer marker; the threshold, the digest's proposal, once it is met) [PROPOSED].
    e.h_above_runway_m = in.h_m - in.q_altitude_m;
    e.x_raw_m = fix_distance_m;
    e.target_tas_mps = fix_tas_mps;
  }
  // eg (10.3) as the ability to lose energy: at idle thrust, whatever thrust the law flies now
  // (a level segment at approach thrust can shed energy by closing the throttles) [PROPOSED].
  e.thrust_N = std::min(in.idle_thrust_N, in.thrust_N);
  e.drag_N = in.drag_N;
  e.mass_kg = in.mass_kg;
  e.cl = in.cl;
  e.restriction_missed = fix_brakes_ || (out.vertical.active && out.vertical.miss_index >= 0);
  out.devices = energy_.step(e, dt_s);
  dev_ = out.devices;
  return out;
}

}  // namespace tgf::vertical
