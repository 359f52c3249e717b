// One aircraft: targets -> control laws -> dynamics.  Seed 2, 4-7.
#include "adm/aircraft.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "adm/control/takeoff.h"
#include "adm/control/terminal_constants.h"
#include "core/error.h"

namespace tgf {
namespace {

using control::SpeedCommand;

perf::ThrustMode thrust_mode_of(control::Region r, bool region55_full) {
  switch (control::throttle_of(r, region55_full)) {
    case control::Throttle::full:
      return perf::ThrustMode::climb;
    case control::Throttle::idle:
      return perf::ThrustMode::descent;
    case control::Throttle::feedback:
      break;
  }
  return perf::ThrustMode::cruise;
}

[[noreturn]] void reject(const perf::AircraftType& t, const char* field, double value,
                         const std::string& why) {
  throw Error("aircraft " + t.code + ": " + field + " = " + std::to_string(value) + ": " + why);
}

}  // namespace

const char* to_string(FlightPhase p) {
  switch (p) {
    case FlightPhase::parked:
      return "parked";
    case FlightPhase::takeoff_roll:
      return "takeoff_roll";
    case FlightPhase::rotation:
      return "rotation";
    case FlightPhase::initial_climb:
      return "initial_climb";
    case FlightPhase::airborne:
      return "airborne";
    case FlightPhase::approach:
      return "approach";
    case FlightPhase::flare:
      return "flare";
    case FlightPhase::rollout:
      return "rollout";
  }
  return "airborne";
}

AircraftModel::AircraftModel(const perf::AircraftType& type, const perf::GlobalParams& g,
                             double dt_s)
    : type_(&type),
      global_(&g),
      integrator_(type, dt_s),
      gains_(control::design_longitudinal_gains(type,
                                                control::default_modal_targets(type.engine_type))) {
  lon_params_.spool_time_s = control::spool_time_s(type.engine_type);
  vmo_crossover_m_ = perf::vmo_mmo_crossover_m(type);
  // C_L,max(config) = 2 m_ref g / (rho0 S V_stall,ref^2) (L§12.3); configurations without a
  // stall speed use the clean one.
  const double vs_clean = type.config[perf::index(perf::Config::clean)].v_stall_cas_mps;
  if (!(vs_clean > 0.0) || !(type.m_ref_kg > 0.0))
    throw Error("aircraft type '" + type.code +
                "': clean stall speed and reference mass must be > 0 for the C_L limit");
  for (int i = 0; i < perf::kConfigCount; ++i) {
    const double vs =
        type.config[i].v_stall_cas_mps > 0.0 ? type.config[i].v_stall_cas_mps : vs_clean;
    const double cl_max =
        2.0 * type.m_ref_kg * units::kG0_mps2 / (units::kRho0_kgpm3 * type.wing_area_m2 * vs * vs);
    cl_limit_[i] = cl_max / (control::limits::kStallMargin * control::limits::kStallMargin);
  }
}

Aircraft::Aircraft(const AircraftModel& model, const dynamics::AircraftState& initial,
                   const dynamics::Environment& env)
    : model_(&model), x_(initial), approach_(model.type(), model.global(), initial.mass_kg) {
  const perf::AircraftType& t = model.type();
  if (!std::isfinite(initial.tas_mps) || initial.tas_mps <= 0.0 ||
      initial.tas_mps > 2.0 * atmosphere::cas_to_tas(t.vmo_cas_mps, initial.position.h_m, env.dT_K))
    reject(t, "initial tas_mps", initial.tas_mps, "not a flyable airspeed");
  if (!std::isfinite(initial.mass_kg) || initial.mass_kg <= 0.0)
    reject(t, "initial mass_kg", initial.mass_kg, "must be > 0");
  if (!std::isfinite(initial.gamma_rad) || std::abs(initial.gamma_rad) > 0.5)
    reject(t, "initial gamma_rad", initial.gamma_rad, "must be within +-0.5 rad");
  if (!std::isfinite(initial.position.h_m) || !std::isfinite(initial.psi_rad))
    reject(t, "initial altitude/heading", initial.position.h_m, "must be finite");

  const atmosphere::Conditions c = atmosphere::conditions(x_.position.h_m, env.dT_K);
  dT_K_ = env.dT_K;
  // The configuration the initial speed needs (the least extended one it is flyable in).
  const double cas0 = atmosphere::tas_to_cas(x_.tas_mps, c);
  const auto v_min = control::config_min_speeds(t, model.global(), x_.mass_kg, x_.position.h_m, c);
  const double v_lowest = *std::min_element(v_min.begin(), v_min.end());
  while (flaps_ < control::kFlapSettings - 1 && cas0 < v_min[flaps_] && v_lowest < v_min[flaps_])
    ++flaps_;
  gear_down_ = flaps_ == control::kFlapSettings - 1;
  // Trim (L§12.2): lift balances the weight component, thrust the drag and weight component.
  const double q = 0.5 * c.rho_kgpm3 * x_.tas_mps * x_.tas_mps;
  const double w = x_.mass_kg * units::kG0_mps2;
  const double cl = w * std::cos(x_.gamma_rad) / (q * t.wing_area_m2);
  const double drag = q * t.wing_area_m2 *
                      perf::drag_coefficient(t, control::flap_config(flaps_), cl, gear_down_, 0.0);
  control::LongitudinalInputs in = measure(env, c, cl);
  const double thrust = std::clamp(drag + w * std::sin(x_.gamma_rad),
                                   std::min(in.thrust_idle_N, in.thrust_max_N), in.thrust_max_N);

  targets_.h_m = x_.position.h_m;
  targets_.speed = {SpeedCommand::cas, in.cas_mps, in.mach};
  targets_.lateral.psi_d_rad = x_.psi_rad;
  control::LongitudinalTarget lt{targets_.h_m, control::SpeedUnit::cas, in.cas_mps, false, 0.0};
  control::initialise_longitudinal(lon_, in, cl, thrust, lt);
  report_.cl = cl;
  report_.thrust_N = thrust;
  report_.config = control::flap_config(flaps_);
  report_.gear_down = gear_down_;
}

Aircraft::Aircraft(const AircraftModel& model, const RunwayPosition& rwy, double mass_kg,
                   const dynamics::Environment& env)
    : model_(&model), approach_(model.type(), model.global(), mass_kg) {
  const perf::AircraftType& t = model.type();
  if (!std::isfinite(mass_kg) || mass_kg <= 0.0 || (t.m_min_kg > 0.0 && mass_kg < t.m_min_kg) ||
      (t.m_max_kg > 0.0 && mass_kg > t.m_max_kg))
    reject(t, "take-off mass_kg", mass_kg, "outside the type's m_min .. m_max");
  if (!std::isfinite(rwy.lat_rad) || !std::isfinite(rwy.lon_rad) ||
      !std::isfinite(rwy.elevation_m) || !std::isfinite(rwy.course_rad))
    reject(t, "runway position", rwy.elevation_m, "must be finite");
  x_.position = {rwy.lat_rad, rwy.lon_rad, rwy.elevation_m};
  x_.psi_rad = units::wrap_2pi(rwy.course_rad);
  x_.mass_kg = mass_kg;
  dT_K_ = env.dT_K;
  flight_phase_ = FlightPhase::parked;
  runway_elevation_m_ = rwy.elevation_m;
  datum_.set(rwy.elevation_m);
  runway_course_rad_ = x_.psi_rad;
  flaps_ = control::flap_setting(perf::Config::takeoff);  // 10.1.2: take-off flaps, gear down
  gear_down_ = true;
  v_r_mps_ = control::rotation_speed_cas_mps(t, model.global(), mass_kg);
  cl_r_ = control::rotation_lift_coefficient(t, mass_kg, v_r_mps_);
  cleared_altitude_m_ = rwy.elevation_m + control::terminal::kDefaultClearedHeight_m;
  targets_.h_m = rwy.elevation_m;
  targets_.speed = {SpeedCommand::schedule, 0.0, 0.0};
  targets_.lateral.psi_d_rad = x_.psi_rad;
  report_.config = control::flap_config(flaps_);
  report_.gear_down = gear_down_;
}

void Aircraft::command_takeoff(std::optional<double> cleared_altitude_m) {
  const perf::AircraftType& t = model_->type();
  if (flight_phase_ != FlightPhase::parked)
    throw Error("aircraft " + t.code + ": take-off: not parked on a runway (phase " +
                to_string(flight_phase_) + ")");
  // Without one, the altitude cleared while parked (command_altitude), else the default.
  const double h = cleared_altitude_m.value_or(cleared_altitude_m_);
  if (!std::isfinite(h) || h <= runway_elevation_m_ + control::terminal::kInitialClimbHeight_m ||
      h > t.h_mo_m)
    reject(t, "cleared altitude_m", h, "must be above 400 ft over the runway and <= h_MO");
  cleared_altitude_m_ = h;
  flight_phase_ = FlightPhase::takeoff_roll;
}

double Aircraft::min_command_cas_mps() const {
  return control::min_selectable_speed_cas_mps(model_->type(), model_->global(), x_.mass_kg,
                                               x_.position.h_m, dT_K_);
}

void Aircraft::command_altitude(double h_m, std::optional<double> vs_mps) {
  const perf::AircraftType& t = model_->type();
  if (!std::isfinite(h_m) || h_m < 0.0 || h_m > t.h_mo_m)
    reject(t, "altitude_m", h_m, "outside 0 .. the maximum operating altitude");
  if (vs_mps && (!std::isfinite(*vs_mps) || std::abs(*vs_mps) > units::fpm_to_mps(8000.0)))
    reject(t, "vertical_speed_mps", *vs_mps, "outside +-8000 ft/min");
  if (flight_phase_ == FlightPhase::rollout) reject(t, "altitude_m", h_m, "on the landing roll");
  if (flight_phase_ == FlightPhase::approach || flight_phase_ == FlightPhase::flare) {
    // A new altitude aborts the landing (seed 5.2.3): the missed approach to it.
    command_go_around(h_m);
    return;
  }
  if (flight_phase_ != FlightPhase::airborne) {  // before 400 ft: the cleared altitude
    cleared_altitude_m_ = h_m;
    return;
  }
  targets_.h_m = h_m;
  targets_.vs_commanded = vs_mps.has_value() && *vs_mps != 0.0;
  targets_.vs_mps = vs_mps ? std::abs(*vs_mps) : 0.0;
}

void Aircraft::command_vertical_speed(double vs_mps) {
  if (!std::isfinite(vs_mps) || std::abs(vs_mps) > units::fpm_to_mps(8000.0))
    reject(model_->type(), "vertical_speed_mps", vs_mps, "outside +-8000 ft/min");
  targets_.vs_commanded = vs_mps != 0.0;
  targets_.vs_mps = std::abs(vs_mps);
}

void Aircraft::command_speed_cas(double cas_mps) {
  const perf::AircraftType& t = model_->type();
  if (!std::isfinite(cas_mps) || cas_mps <= 0.0 || cas_mps > t.vmo_cas_mps)
    reject(t, "cas_mps", cas_mps, "outside 0 .. V_MO");
  reject_below_minimum(cas_mps);
  targets_.speed = {SpeedCommand::cas, cas_mps, 0.0};
}

void Aircraft::command_speed_mach(double mach) {
  const perf::AircraftType& t = model_->type();
  if (!std::isfinite(mach) || mach <= 0.0 || mach > t.mmo)
    reject(t, "mach", mach, "outside 0 .. M_MO");
  targets_.speed = {SpeedCommand::mach, 0.0, mach};
}

void Aircraft::command_speed_cas_mach(double cas_mps, double mach) {
  const perf::AircraftType& t = model_->type();
  if (!std::isfinite(cas_mps) || cas_mps <= 0.0 || cas_mps > t.vmo_cas_mps)
    reject(t, "cas_mps", cas_mps, "outside 0 .. V_MO");
  if (!std::isfinite(mach) || mach <= 0.0 || mach > t.mmo)
    reject(t, "mach", mach, "outside 0 .. M_MO");
  reject_below_minimum(cas_mps);
  targets_.speed = {SpeedCommand::cas_mach, cas_mps, mach};
}

void Aircraft::reject_below_minimum(double cas_mps) const {
  const double v_min = min_command_cas_mps();
  if (cas_mps < v_min)
    reject(model_->type(), "cas_mps", cas_mps,
           "below V_min,LD, the landing-configuration minimum speed at this mass and altitude (" +
               std::to_string(v_min) + " m/s = " + std::to_string(units::mps_to_kt(v_min)) +
               " kt)");
}

void Aircraft::command_speed_schedule() {
  targets_.speed = {SpeedCommand::schedule, 0.0, 0.0};
}

void Aircraft::command_heading(double psi_rad, control::TurnDirection dir) {
  if (!std::isfinite(psi_rad)) reject(model_->type(), "heading_rad", psi_rad, "not finite");
  if (flight_phase_ == FlightPhase::rollout)
    reject(model_->type(), "heading_rad", psi_rad, "on the landing roll");
  break_off_approach();  // an ATC vector cancels the ILS clearance (localizer and glide slope)
  set_lateral({control::LateralMode::heading, units::wrap_2pi(psi_rad), dir, 0.0});
}

void Aircraft::set_vertical(const vertical::VerticalTarget& v) {
  const perf::AircraftType& t = model_->type();
  if (v.active) {
    if (!std::isfinite(v.h_m) || v.h_m < 0.0 || v.h_m > t.h_mo_m)
      reject(t, "vertical target altitude_m", v.h_m, "outside 0 .. the maximum operating altitude");
    if (v.vs_commanded && (!std::isfinite(v.vs_mps) || v.vs_mps <= 0.0 ||
                           v.vs_mps > units::fpm_to_mps(8000.0)))
      reject(t, "vertical target vs_mps", v.vs_mps, "outside 0 .. 8000 ft/min");
    if (v.speed.kind != vertical::SpeedKind::none && !(std::isfinite(v.speed.value) && v.speed.value > 0.0))
      reject(t, "vertical target speed", v.speed.value, "not a speed");
  }
  vertical_ = v;
}

void Aircraft::set_lateral(const control::LateralCommand& c) {
  if (!std::isfinite(c.psi_d_rad) || !std::isfinite(c.phi_d_rad))
    reject(model_->type(), "lateral target", c.psi_d_rad, "not finite");
  const bool new_heading =
      c.mode == control::LateralMode::heading &&
      (c.psi_d_rad != targets_.lateral.psi_d_rad || c.direction != targets_.lateral.direction ||
       targets_.lateral.mode != control::LateralMode::heading);
  targets_.lateral = c;
  if (new_heading) lat_.on_new_heading(c.direction);
}

control::LongitudinalInputs Aircraft::measure(const dynamics::Environment& env,
                                              const atmosphere::Conditions& c,
                                              double cl_prev) const {
  return measure(env, c, cl_prev, atmosphere::tas_to_cas(x_.tas_mps, c));
}

control::LongitudinalInputs Aircraft::measure(const dynamics::Environment& env,
                                              const atmosphere::Conditions& c, double cl_prev,
                                              double cas_mps) const {
  const perf::AircraftType& t = model_->type();
  const double h = x_.position.h_m, V = x_.tas_mps;
  control::LongitudinalInputs in;
  in.h_m = h;
  in.tas_mps = V;
  in.gamma_rad = x_.gamma_rad;
  in.mass_kg = x_.mass_kg;
  in.cas_mps = cas_mps;
  in.mach = atmosphere::tas_to_mach(V, c);
  in.thrust_max_N = perf::max_climb_thrust_N(t, h, V, env.dT_K);
  const perf::Config cfg = control::flap_config(flaps_);
  in.thrust_idle_N = perf::descent_thrust_N(t, model_->global(), h, V, env.dT_K, cfg);
  const double q = 0.5 * c.rho_kgpm3 * V * V;
  in.drag_N = q * t.wing_area_m2 *
              perf::drag_coefficient(t, cfg, cl_prev, gear_down_,
                                     lon_.speed_brakes || approach_brakes_ ? 1.0 : 0.0);
  in.cl_max = model_->cl_limit(cfg);
  return in;
}

dynamics::StepStatus Aircraft::step(const dynamics::Environment& env) noexcept {
  switch (flight_phase_) {
    case FlightPhase::parked:
      dT_K_ = env.dT_K;
      return dynamics::StepStatus::ok;
    case FlightPhase::takeoff_roll:
    case FlightPhase::rotation:
      return ground_step(env);
    case FlightPhase::initial_climb:
      return initial_climb_step(env);
    case FlightPhase::approach:
    case FlightPhase::flare:
      return approach_step(env);
    case FlightPhase::rollout:
      return rollout_step(env);
    default:
      break;
  }
  if (ils_armed_ && try_glide_slope_capture(env)) return approach_step(env);
  const perf::AircraftType& t = model_->type();
  const perf::GlobalParams& g = model_->global();
  const double dt = model_->dt_s();
  const atmosphere::Conditions c = atmosphere::conditions(x_.position.h_m, env.dT_K);
  dT_K_ = env.dT_K;

  // The vertical guidance's targets replace the pilot's while it is active (seed 10.3); cleared
  // for an ILS, the approach guidance's (prepare for approach, 10.2).
  vertical::VerticalTarget prepare;
  if (ils_armed_)
    prepare = prepare_for_approach(env, c);
  else
    approach_brakes_ = false;
  const vertical::VerticalTarget& vt = vertical_.active ? vertical_ : prepare;
  const bool vg = vt.active;
  const double h_c = vg ? vt.h_m : targets_.h_m;
  control::SpeedRequest req = targets_.speed;
  if (ils_armed_ && approach_.active()) {
    // 10.2: the approach schedule (Tables 5.2/5.3), a slower commanded CAS standing.
    const double v_app = control::approach_schedule_cas_mps(
        t, g, std::max(0.0, x_.position.h_m - ils_.elevation_m), x_.mass_kg);
    if (req.kind != SpeedCommand::cas || req.cas_mps > v_app) req = {SpeedCommand::cas, v_app, 0.0};
  }
  if (vg && vt.speed.kind == vertical::SpeedKind::cas)
    req = {SpeedCommand::cas, vt.speed.value, 0.0};
  else if (vg && vt.speed.kind == vertical::SpeedKind::mach)
    req = {SpeedCommand::mach, 0.0, vt.speed.value};
  // Schedule phase, latched inside the altitude band so a level-off keeps its speed.
  const double e3 = h_c - x_.position.h_m;
  if (e3 > control::plane::kAltError_m)
    phase_ = control::SchedulePhase::climb;
  else if (e3 < -control::plane::kAltError_m)
    phase_ = control::SchedulePhase::descent;
  if (req.kind == SpeedCommand::schedule)
    req = vertical::schedule_request(t, g, speed_rule_, phase_, x_.position.h_m, x_.mass_kg,
                                     env.dT_K);
  const control::ResolvedSpeed wanted = control::requested_speed(
      t, g, req, phase_, x_.position.h_m, x_.mass_kg, env.dT_K, c);
  const double cas = atmosphere::tas_to_cas(x_.tas_mps, c);
  const control::ResolvedSpeed spd = update_devices(wanted, c, cas);
  const perf::Config cfg = control::flap_config(flaps_);
  control::LongitudinalInputs in = measure(env, c, lon_.cl_prev, cas);
  if (go_around_ && departure_)
    in.thrust_max_N *= g.c_th_to;  // go-around thrust until the flaps are clean [PROPOSED]
  else if (departure_)             // V§10.A.4: 90 % of the take-off (maximum) thrust until clean
    in.thrust_max_N *= control::terminal::kClimbOutThrustShare * g.c_th_to;

  const control::LongitudinalTarget lt{h_c, spd.unit, spd.value,
                                       vg ? vt.vs_commanded : targets_.vs_commanded,
                                       vg ? vt.vs_mps : targets_.vs_mps};
  const control::LongitudinalOutput lo =
      control::longitudinal_step(model_->gains(), model_->longitudinal_params(), lt, in, dt, lon_);
  // The take-off/landing bank limits below BADA's H_max,TO (400 ft, the seed's manoeuvre height
  // of 5.2.2) above the runway (sea level for an aircraft that has none).
  const bool low = x_.position.h_m - runway_elevation_m_ < g.h_max_to_m;
  const double phi_des = control::lateral_step(
      model_->lateral_params(), control::bank_limits(g, low), targets_.lateral, x_.psi_rad, lat_);

  dynamics::Controls u;
  u.thrust_N = lo.thrust_N;
  u.cl = lo.cl;
  u.phi_des_rad = phi_des;
  u.config = cfg;
  u.gear_down = gear_down_;
  u.spoiler_fraction = approach_brakes_ ? 1.0 : lo.spoiler_fraction;
  u.thrust_mode = thrust_mode_of(lo.region, model_->longitudinal_params().region55_full);
  const dynamics::StepStatus st = model_->integrator().step(env, u, x_, c);

  report_ = {lo.region,
             spd.unit,
             spd.value,
             lo.cl,
             lo.thrust_N,
             u.spoiler_fraction,
             phi_des,
             in.thrust_max_N,
             in.thrust_idle_N,
             lon_.hdot_desired_mps,
             st,
             cfg,
             gear_down_};
  return st;
}

control::ResolvedSpeed Aircraft::update_devices(const control::ResolvedSpeed& wanted,
                                                const atmosphere::Conditions& c, double cas) {
  const perf::AircraftType& t = model_->type();
  const perf::GlobalParams& g = model_->global();
  const double m = x_.mass_kg, h = x_.position.h_m;
  const double v_min_clean = perf::min_speed_cas_mps(t, g, perf::Config::clean, m, h, c);
  const double want =
      wanted.unit == control::SpeedUnit::cas ? wanted.value : atmosphere::mach_to_cas(wanted.value, c);
  double v_min = v_min_clean;
  double v_lim = std::numeric_limits<double>::infinity();
  const bool commanded = targets_.speed.kind != SpeedCommand::schedule;
  if (departure_) {  // 10.1.2: retract one setting at a time at the set speeds, never extend
    const auto vmin = control::config_min_speeds(t, g, m, h, c);
    const control::FlapSpeeds fs = control::flap_speeds(t, m);
    flaps_ = control::takeoff_flaps(flaps_, cas, h - runway_elevation_m_, vmin);
    departure_ = flaps_ > 0;
    if (!departure_) go_around_ = false;
    gear_down_ = false;
    // accelerate to retract (12.11.1): at least the climb-out speed of this setting
    v_min = departure_ ? std::max(vmin[flaps_], control::climb_out_speed_cas_mps(flaps_, vmin))
                       : vmin[flaps_];
    v_lim = fs.limit_cas_mps[flaps_];
  } else if (ils_armed_ && approach_.active()) {
    // Prepare for approach (10.1.1, Figure 10.3): the flaps the energy management selects (set
    // speeds, urgency), one setting per flap interval below its limit speed less the margin
    // the approach sequence keeps, never retracting; the gear by the urgency or in the landing
    // configuration, below V_LE.
    const auto vmin = control::config_min_speeds(t, g, m, h, c);
    const control::FlapSpeeds fs = control::flap_speeds(t, m);
    const vertical::Devices& dev = approach_.devices();
    device_timer_s_ += model_->dt_s();
    if (flaps_ < std::min(dev.flap, control::kFlapSettings - 1) &&
        device_timer_s_ >= control::terminal::kFlapStepInterval_s &&
        cas <= fs.limit_cas_mps[static_cast<std::size_t>(flaps_ + 1)] -
                   control::terminal::kLimitSpeedMargin_mps) {
      ++flaps_;
      device_timer_s_ = 0.0;
    }
    if ((dev.gear_down || flaps_ == control::kFlapSettings - 1) &&
        cas <= control::gear_limit_cas_mps(t))
      gear_down_ = true;
    v_min = vmin[static_cast<std::size_t>(flaps_)];
    v_lim = fs.limit_cas_mps[static_cast<std::size_t>(flaps_)] -
            control::terminal::kLimitSpeedMargin_mps;
  } else if (flaps_ > 0 || (commanded && want < v_min_clean)) {
    const auto vmin = control::config_min_speeds(t, g, m, h, c);
    const control::FlapSpeeds fs = control::flap_speeds(t, m);
    // Only a commanded speed extends flaps en route; the schedule flies clean (its low-altitude
    // rows below the clean minimum are the approach sequence's, Table 10.1) and retracts them.
    const double want_eff =
        commanded ? want : std::max(want, vmin[0] + control::terminal::kFlapRetractMargin_mps);
    flaps_ = control::en_route_flaps(flaps_, want_eff, cas, vmin, fs);
    v_min = vmin[flaps_];
    v_lim = fs.limit_cas_mps[flaps_];
    if (flaps_ != control::kFlapSettings - 1)
      gear_down_ = false;
    else if (cas <= control::gear_limit_cas_mps(t))
      gear_down_ = true;
  } else {
    gear_down_ = false;
  }
  const double v_max =
      std::max(v_min, std::min(perf::max_speed_cas_mps(t, h, c, model_->vmo_crossover_m()), v_lim));
  return control::limit_to_envelope(wanted, v_min, v_max, c);
}

}  // namespace tgf

namespace tgf {

// Regions 12 and 13 (5.47-5.52): along the runway course, wheels on the runway.
dynamics::StepStatus Aircraft::ground_step(const dynamics::Environment& env) noexcept {
  const perf::AircraftType& t = model_->type();
  const double dt = model_->dt_s();
  dT_K_ = env.dT_K;
  const double h = x_.position.h_m, V = x_.tas_mps;
  const atmosphere::Conditions c = atmosphere::conditions(h, env.dT_K);
  const double cas = atmosphere::tas_to_cas(V, c);
  if (flight_phase_ == FlightPhase::takeoff_roll &&
      cas >= v_r_mps_ - control::terminal::kRotationLead_mps)
    flight_phase_ = FlightPhase::rotation;
  const bool rotating = flight_phase_ == FlightPhase::rotation;
  const double cl = rotating ? control::rotation_lift(cas, v_r_mps_, cl_r_) : 0.0;
  const perf::Config cfg = control::flap_config(flaps_);
  const double thrust_max = perf::max_climb_thrust_N(t, h, V, env.dT_K);
  const double thrust = model_->global().c_th_to * thrust_max;  // C_T,TO (5.47)
  const control::GroundForces f = control::ground_forces(
      t, x_.mass_kg, V, c, thrust, cl, cfg, gear_down_, 0.0, control::terminal::kRollingFriction,
      0.0);
  const double fuel = perf::fuel_flow_kgps(t, perf::ThrustMode::climb, cfg, thrust, V, h);
  const earth::GeodeticRates r = earth::geodetic_rates(
      x_.position, V * std::cos(runway_course_rad_), V * std::sin(runway_course_rad_));
  dynamics::AircraftState n = x_;
  n.position.lat_rad += dt * r.lat_rate_radps;
  n.position.lon_rad += dt * r.lon_rate_radps;
  n.tas_mps = std::max(0.0, V + dt * f.accel_mps2);
  n.gamma_rad = 0.0;
  n.phi_rad = n.p_radps = 0.0;
  n.psi_rad = runway_course_rad_;
  const double m_floor = t.m_min_kg > 0.0 ? std::min(x_.mass_kg, t.m_min_kg) : 0.0;
  n.mass_kg = std::max(x_.mass_kg - dt * fuel, m_floor);
  if (!std::isfinite(n.tas_mps) || !std::isfinite(n.position.lat_rad) ||
      !std::isfinite(n.position.lon_rad) || !std::isfinite(n.mass_kg)) {
    report_.status = dynamics::StepStatus::non_finite;
    return report_.status;
  }
  x_ = n;
  const control::Region region = rotating ? control::Region::rotation : control::Region::takeoff_run;
  if (rotating && atmosphere::tas_to_cas(x_.tas_mps, c) >= v_r_mps_) {
    // Region 14 (L§8.3): airborne at C_LR; the speed-only law starts from it (bumpless).
    flight_phase_ = FlightPhase::initial_climb;
    lon_ = control::LongitudinalState{};
    lon_.region = control::Region::none;
    lon_.cl_prev = cl;
    lon_.thrust_prev_N = thrust;
    lon_.speed_desired = v_r_mps_;
    lon_.tas_prev_mps = x_.tas_mps;
  }
  report_ = {region, control::SpeedUnit::cas, v_r_mps_, cl, thrust, 0.0, 0.0, thrust_max,
             thrust_max, 0.0, dynamics::StepStatus::ok, cfg, gear_down_};
  return report_.status;
}

// Region 14 (L§8.3): take-off thrust and flaps, the speed-only IAS law on V_R, runway course.
dynamics::StepStatus Aircraft::initial_climb_step(const dynamics::Environment& env) noexcept {
  const perf::GlobalParams& g = model_->global();
  const double dt = model_->dt_s();
  dT_K_ = env.dT_K;
  const atmosphere::Conditions c = atmosphere::conditions(x_.position.h_m, env.dT_K);
  const control::LongitudinalInputs in = measure(env, c, lon_.cl_prev);
  control::LongitudinalMeasures m;
  m.hdot_mps = in.tas_mps * std::sin(in.gamma_rad);
  m.speed = in.cas_mps;
  // The initial climb holds the climb-out speed V_R + dV_2 (holding V_R itself pulls the
  // excess take-off thrust into a 20 deg climb that the plane cannot hold at 400 ft).
  // It ramps there from V_R (seed 12.11.1: "special ramping of the speed input", climb and
  // acceleration together); a step would trade the lift-off's climb for speed.
  const double v_climb_out = v_r_mps_ + control::terminal::kInitialClimbSpeedIncrement_mps;
  lon_.speed_desired =
      std::clamp(lon_.speed_desired + control::terminal::kInitialClimbSpeedRamp_mps2 * dt, v_r_mps_,
                 v_climb_out);
  const control::Region prev = lon_.region;
  const double cl_law = control::lift_coefficient_law(model_->gains(), control::Region::liftoff,
                                                      prev, 0.0, m, control::SpeedUnit::cas, dt,
                                                      lon_);
  const double thrust_target = g.c_th_to * in.thrust_max_N;  // C_T,TO (5.47)
  control::LongitudinalInputs lim = in;  // take-off thrust is the ceiling in Region 14
  lim.thrust_max_N = thrust_target;
  const control::LimitedControls u =
      control::apply_limits(model_->longitudinal_params(), lim, cl_law, {thrust_target, false},
                            dt, lon_);
  lon_.region = control::Region::liftoff;
  lon_.cl_prev = u.cl;
  lon_.thrust_prev_N = u.thrust_N;
  lon_.tas_prev_mps = in.tas_mps;
  lon_.speed_prev = in.cas_mps;
  lon_.hdot_desired_mps = 0.0;

  targets_.lateral = {control::LateralMode::heading, runway_course_rad_,
                      control::TurnDirection::shortest, 0.0};
  const double phi_des = control::lateral_step(model_->lateral_params(),
                                               control::bank_limits(g, true), targets_.lateral,
                                               x_.psi_rad, lat_);
  dynamics::Controls uc;
  uc.thrust_N = u.thrust_N;
  uc.cl = u.cl;
  uc.phi_des_rad = phi_des;
  uc.config = control::flap_config(flaps_);
  uc.gear_down = gear_down_;
  uc.thrust_mode = perf::ThrustMode::climb;
  const dynamics::StepStatus st = model_->integrator().step(env, uc, x_);
  report_ = {control::Region::liftoff,
             control::SpeedUnit::cas,
             v_climb_out,
             u.cl,
             u.thrust_N,
             0.0,
             phi_des,
             in.thrust_max_N,
             in.thrust_idle_N,
             0.0,
             st,
             uc.config,
             gear_down_};
  if (x_.position.h_m - runway_elevation_m_ >= control::terminal::kInitialClimbHeight_m) {
    // 400 ft: gear up (10.1.5), the plane toward the cleared altitude on the climb schedule.
    flight_phase_ = FlightPhase::airborne;
    departure_ = true;
    gear_down_ = false;
    targets_.h_m = cleared_altitude_m_;  // a speed commanded since the clearance stays
    targets_.vs_commanded = false;
    phase_ = control::SchedulePhase::climb;
    lon_.speed_desired = in.cas_mps;
    lon_.h_c_prev_m = targets_.h_m;
  }
  return st;
}

}  // namespace tgf
