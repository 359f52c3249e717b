// The ILS approach and landing of an aircraft: glide-slope capture, Regions 9-11, go-around.
// Seed 5.2.3 (5.53)-(5.55), 10.1.1, 10.1.4-10.1.6, 12.11.2; L§8.4.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "adm/aircraft.h"
#include "adm/control/landing.h"
#include "adm/control/takeoff.h"
#include "adm/control/terminal_constants.h"
#include "adm/guidance/localizer.h"
#include "core/error.h"

namespace tgf {
namespace {

using control::SpeedCommand;
namespace terminal = control::terminal;

[[noreturn]] void reject_landing(const perf::AircraftType& t, const std::string& what) {
  throw Error("aircraft " + t.code + ": " + what);
}

bool on_approach(FlightPhase p) {
  return p == FlightPhase::approach || p == FlightPhase::flare;
}

}  // namespace

void Aircraft::command_ils(const guidance::Localizer& loc, double gs_angle_rad, double tch_m) {
  const perf::AircraftType& t = model_->type();
  if (flight_phase_ != FlightPhase::airborne)
    reject_landing(t, std::string("ILS: not airborne in the speed-altitude plane (phase ") +
                          to_string(flight_phase_) + ")");
  if (!std::isfinite(gs_angle_rad) || gs_angle_rad < units::deg_to_rad(1.0) ||
      gs_angle_rad > units::deg_to_rad(7.0))
    reject_landing(t, "ILS: glide-slope angle " + std::to_string(units::rad_to_deg(gs_angle_rad)) +
                          " deg outside 1 .. 7 deg");
  if (!std::isfinite(tch_m) || tch_m < 0.0 || tch_m > units::ft_to_m(100.0))
    reject_landing(t, "ILS: threshold crossing height " + std::to_string(units::m_to_ft(tch_m)) +
                          " ft outside 0 .. 100 ft");
  if (!std::isfinite(loc.threshold.lat_rad) || !std::isfinite(loc.threshold.lon_rad) ||
      !std::isfinite(loc.elev_m) || !std::isfinite(loc.course_rad))
    reject_landing(t, "ILS " + loc.key + ": runway position not finite");
  ils_ = {loc.threshold.lat_rad, loc.threshold.lon_rad, loc.elev_m, units::wrap_2pi(loc.course_rad),
          loc.length_m,         gs_angle_rad,           tch_m};
  ils_m_per_rad_lat_ = earth::meridian_radius_m(ils_.lat_rad);
  ils_m_per_rad_lon_ = earth::prime_vertical_radius_m(ils_.lat_rad) * std::cos(ils_.lat_rad);
  runway_elevation_m_ = ils_.elevation_m;
  datum_.change_to(ils_.elevation_m, x_.position.h_m);
  runway_course_rad_ = ils_.course_rad;
  ils_armed_ = true;
  approach_.begin(x_.mass_kg);  // prepare for approach (10.2)
  device_timer_s_ = terminal::kFlapStepInterval_s;  // the first flap step may come at once
  touchdown_ = Touchdown{};
}

void Aircraft::command_go_around(std::optional<double> missed_approach_altitude_m) {
  const perf::AircraftType& t = model_->type();
  if (flight_phase_ == FlightPhase::rollout)
    reject_landing(t, "go-around: on the landing roll");
  if (!ils_armed_ && !on_approach(flight_phase_))
    reject_landing(t, "go-around: not on an ILS approach");
  const double h =
      missed_approach_altitude_m.value_or(ils_.elevation_m + terminal::kMissedApproachHeight_m);
  if (!std::isfinite(h) || h < ils_.elevation_m + terminal::kInitialClimbHeight_m ||
      h > t.h_mo_m)
    throw Error("aircraft " + t.code + ": missed-approach altitude_m = " + std::to_string(h) +
                ": must be at least 400 ft above the runway and <= h_MO");
  begin_go_around(h);
}

void Aircraft::begin_go_around(double h_m) {
  ils_armed_ = false;
  approach_.end();
  approach_brakes_ = false;
  const bool was_on_slope = on_approach(flight_phase_);
  flight_phase_ = FlightPhase::airborne;
  targets_.h_m = h_m;
  targets_.vs_commanded = false;
  targets_.vs_mps = 0.0;
  phase_ = control::SchedulePhase::climb;
  if (was_on_slope) {
    // Missed approach: go-around thrust, gear up, flaps retracting by the take-off schedule
    // (10.1.2) on the climb schedule, runway course (the caller may re-vector once airborne).
    go_around_ = true;
    departure_ = flaps_ > 0;
    targets_.speed = {SpeedCommand::schedule, 0.0, 0.0};
    set_lateral({control::LateralMode::heading, runway_course_rad_,
                 control::TurnDirection::shortest, 0.0});
    lon_.region = control::Region::none;  // the plane enters bumpless from the dual law
  }
}

void Aircraft::break_off_approach() {
  // Before capture the prepare-for-approach descent (10.2) may already have left the cleared
  // altitude and speed behind: a vector-off levels and holds the present state either way.
  const bool preparing = ils_armed_ && approach_.active();
  ils_armed_ = false;
  approach_.end();
  approach_brakes_ = false;
  route_to_go_m_ = std::numeric_limits<double>::quiet_NaN();
  if (!on_approach(flight_phase_) && !preparing) return;
  // A vector-off: level where the aircraft is (not below the manoeuvre height), the present
  // CAS held as a commanded speed so the en-route device logic keeps the configuration.
  const double cas = atmosphere::tas_to_cas(x_.tas_mps, x_.position.h_m, dT_K_);
  flight_phase_ = FlightPhase::airborne;
  targets_.h_m = std::max(x_.position.h_m, ils_.elevation_m + terminal::kInitialClimbHeight_m);
  targets_.vs_commanded = false;
  targets_.vs_mps = 0.0;
  targets_.speed = {SpeedCommand::cas, cas, 0.0};
  phase_ = targets_.h_m > x_.position.h_m ? control::SchedulePhase::climb
                                          : control::SchedulePhase::cruise;
  lon_.region = control::Region::none;  // the plane enters bumpless from the dual law
}

void Aircraft::ils_geometry(double& along_m, double& cross_m) const noexcept {
  const double dn = (x_.position.lat_rad - ils_.lat_rad) * ils_m_per_rad_lat_;
  const double de = units::wrap_pi(x_.position.lon_rad - ils_.lon_rad) * ils_m_per_rad_lon_;
  const double c = std::cos(ils_.course_rad), s = std::sin(ils_.course_rad);
  along_m = dn * c + de * s;
  cross_m = -dn * s + de * c;
}

double Aircraft::distance_past_threshold_m() const {
  double along = 0, cross = 0;
  ils_geometry(along, cross);
  return along;
}

double Aircraft::glide_slope_deviation_m() const {
  const double h_gs = control::glide_slope_altitude_m(-distance_past_threshold_m(),
                                                      ils_.gs_angle_rad, ils_.tch_m,
                                                      ils_.elevation_m);
  return x_.position.h_m - h_gs;
}

bool Aircraft::rollout_finished() const {
  if (flight_phase_ != FlightPhase::rollout) return false;
  const double cas = atmosphere::tas_to_cas(x_.tas_mps, x_.position.h_m, dT_K_);
  return control::rollout_finished(cas, v_ld_mps_);
}

bool Aircraft::try_glide_slope_capture(const dynamics::Environment& env) noexcept {
  double along = 0, cross = 0;
  ils_geometry(along, cross);
  const double d = -along;  // to go to the threshold
  if (d <= 0.0) return false;
  // Localizer established: inside half scale seen from the antenna, heading near the course.
  const double off = std::atan2(std::abs(cross), d + ils_.length_m);
  if (off > terminal::kLocalizerEstablished_rad ||
      std::abs(units::wrap_pi(x_.psi_rad - ils_.course_rad)) > terminal::kLocalizerHeadingWindow_rad)
    return false;
  const double h_gs =
      control::glide_slope_altitude_m(d, ils_.gs_angle_rad, ils_.tch_m, ils_.elevation_m) +
      gs_error_m_;
  const double d_antenna = d + ils_.tch_m / std::tan(ils_.gs_angle_rad);
  // From below or level the slope comes down to the aircraft (captured a lead time early, as
  // the descent takes a few seconds to establish); from above, inside the coverage.
  const double lead = terminal::kGlideSlopeCaptureLead_s * std::max(0.0, x_.tas_mps) *
                      std::tan(ils_.gs_angle_rad);
  if (x_.position.h_m < h_gs - lead || d_antenna > terminal::kGlideSlopeRange_m) return false;
  // Prepare for approach from high (10.2): met from below, unless already inside Q.
  if (approach_.descending() && x_.position.h_m > h_gs &&
      d > terminal::kOuterMarker_m + units::nm_to_m(3.0))
    return false;
  const perf::AircraftType& t = model_->type();
  const atmosphere::Conditions c = atmosphere::conditions(x_.position.h_m, env.dT_K);
  flight_phase_ = FlightPhase::approach;
  ils_armed_ = false;
  approach_.land();  // the energy management goes on in the landing sequence (10.1.3)
  approach_brakes_ = false;
  route_to_go_m_ = std::numeric_limits<double>::quiet_NaN();
  go_around_ = false;
  departure_ = false;
  v_ld_mps_ = control::landing_speed_cas_mps(t, model_->global(), x_.mass_kg);
  targets_.speed = {SpeedCommand::schedule, 0.0, 0.0};  // the clearance releases the speed
  phase_ = control::SchedulePhase::descent;
  lon_.speed_desired = atmosphere::tas_to_cas(x_.tas_mps, c);
  lon_.ramp_unit = control::SpeedUnit::cas;
  lon_.speed_brakes = false;
  device_timer_s_ = terminal::kFlapStepInterval_s;
  return true;
}

// Regions 9 and 10 (5.53)/(5.54) and the flare: the dual law (5.32) on the desired altitude
// rate, thrust holding the approach speed; flaps and gear by the approach schedule.
dynamics::StepStatus Aircraft::approach_step(const dynamics::Environment& env) noexcept {
  const perf::AircraftType& t = model_->type();
  const perf::GlobalParams& g = model_->global();
  const double dt = model_->dt_s();
  dT_K_ = env.dT_K;
  const double h = x_.position.h_m, V = x_.tas_mps;
  const atmosphere::Conditions c = atmosphere::conditions(h, env.dT_K);
  const double cas = atmosphere::tas_to_cas(V, c);
  double along = 0, cross = 0;
  ils_geometry(along, cross);
  const double d = -along;
  const double H = h - ils_.elevation_m;
  const dynamics::WindSample w = env.wind_at(h);
  const double vh = V * std::cos(x_.gamma_rad);
  const double vg = (vh * std::cos(x_.psi_rad) + w.north_mps) * std::cos(ils_.course_rad) +
                    (vh * std::sin(x_.psi_rad) + w.east_mps) * std::sin(ils_.course_rad);

  // The flare law is flown on the height kFlareLead ahead (H + lead h_dot): the aircraft's
  // altitude rate follows its command that much late, and the ideal profile is what it flies.
  const double hdot = V * std::sin(x_.gamma_rad);
  const double H_lead = H + terminal::kFlareLead_s * std::min(hdot, 0.0);
  if (flight_phase_ == FlightPhase::approach &&
      H_lead <= control::flare_height_m(vg, ils_.gs_angle_rad, ils_.tch_m)) {
    flight_phase_ = FlightPhase::flare;
    flare_h_m_ = std::max(H_lead, 0.0);
    flare_rate_mps_ = std::max(0.0, vg) * std::tan(ils_.gs_angle_rad);
  }
  const bool flare = flight_phase_ == FlightPhase::flare;
  const control::Region region = flare ? control::Region::flare : control::Region::approach;

  // Devices (10.1.1): the set speeds extend the flaps one step per update, never retracting.
  // The energy management of the landing sequence (seed 10.1.3, Figures 10.2/10.3 toward the
  // threshold, ApproachGuidance::landing_step) raises the urgency when the energy gradient at
  // idle cannot lose the energy left before the threshold (e_t: V_LD there): the next flap
  // below its limit speed, else the speed brakes (trigger 4), else the gear below V_LE; it
  // deploys the speed brakes while well above the glide slope (trigger 3) and retracts them by
  // (10.6). Below the landing gate (kLandingGateHeight) the aircraft configures for landing at
  // the limit speeds. The gear also comes down past the outer marker (10.1.5) and in the
  // landing configuration.
  const auto vmin = control::config_min_speeds(t, g, x_.mass_kg, h, c);
  const control::FlapSpeeds fs = control::flap_speeds(t, x_.mass_kg);
  const double v_le = control::gear_limit_cas_mps(t);
  vertical::EnergyInputs e;
  e.tas_mps = V;
  e.cas_mps = cas;
  e.h_above_runway_m = H;
  // eg (10.3) at idle whatever the law flies now, as before the capture [PROPOSED].
  e.thrust_N = std::min(report_.thrust_idle_N, report_.thrust_N);
  e.drag_N = 0.5 * c.rho_kgpm3 * V * V * t.wing_area_m2 *
             perf::drag_coefficient(t, control::flap_config(flaps_), report_.cl, gear_down_,
                                    report_.spoiler_fraction);
  e.mass_kg = x_.mass_kg;
  e.cl = report_.cl;
  e.x_raw_m = std::max(d, 0.0);
  e.target_tas_mps = atmosphere::cas_to_tas(v_ld_mps_, ils_.elevation_m, env.dT_K);
  e.above_glide_slope_m =  // the indicated glide path, as the crew sees it
      h - control::glide_slope_altitude_m(d, ils_.gs_angle_rad, ils_.tch_m, ils_.elevation_m) -
      gs_error_m_;
  // Desired speed: the approach schedule at the height above the runway (Tables 5.2/5.3), a
  // speed commanded on the slope down to the stabilised height, V_LD in the flare. The schedule
  // never raises the desired speed after capture: it only brings it down to V_LD.
  double v_target = control::approach_schedule_cas_mps(t, g, std::max(0.0, H), x_.mass_kg);
  const bool commanded =
      targets_.speed.kind == SpeedCommand::cas && H > terminal::kStabilisedHeight_m;
  if (commanded)
    v_target = targets_.speed.cas_mps;
  else
    v_target = std::min(v_target, lon_.speed_desired);
  if (flare) v_target = v_ld_mps_;
  e.outer_marker_passed = d <= terminal::kOuterMarker_m;
  // The next setting only where it can fly the desired speed (Tables 10.1/10.2: never above
  // its limit speed); else the urgency procedure goes on to the speed brakes (Figure 10.3).
  const double next_limit = flaps_ < control::kFlapSettings - 1
                                ? fs.limit_cas_mps[flaps_ + 1] - terminal::kLimitSpeedMargin_mps
                                : 0.0;
  const bool below_limit = cas <= next_limit;
  e.next_flap_available = below_limit && v_target <= next_limit;
  const vertical::Devices& dev = approach_.landing_step(e, flaps_, dt);
  const bool urgent = dev.flap > flaps_ && !flare;  // Figure 10.3: the next flap asked for
  const bool gate = H <= terminal::kLandingGateHeight_m;
  bool brakes = dev.speed_brakes;
  device_timer_s_ += dt;
  if (flaps_ < control::kFlapSettings - 1) {
    const bool want = control::scheduled_flaps(cas, fs) > flaps_ || (gate && below_limit) ||
                      (urgent && e.next_flap_available);
    if (want && device_timer_s_ >= terminal::kFlapStepInterval_s) {
      ++flaps_;
      device_timer_s_ = 0.0;
    }
  }
  if ((dev.gear_down || gate || d <= terminal::kOuterMarker_m ||
       flaps_ == control::kFlapSettings - 1) &&
      cas <= v_le)
    gear_down_ = true;
  // Stowed below the stabilised height and in the flare: a stabilised approach is configured
  // and on speed by then [PROPOSED: Flight Safety Foundation ALAR briefing note 7.1, 1,000 ft].
  if (flare || H <= terminal::kStabilisedHeight_m) brakes = false;
  approach_brakes_ = brakes;
  const perf::Config cfg = control::flap_config(flaps_);

  // Inside the flown configuration's speeds: its minimum speed, and its limit speed (less a
  // margin so the speed law's overshoot stays below it).
  v_target = std::max(
      vmin[flaps_], std::min(v_target, fs.limit_cas_mps[flaps_] - terminal::kLimitSpeedMargin_mps));
  const double ramp = terminal::kApproachSpeedRamp_mps2 * dt;
  lon_.speed_desired = std::clamp(v_target, lon_.speed_desired - ramp, lon_.speed_desired + ramp);

  double hd = 0.0;
  if (flare) {
    hd = control::flare_rate_mps(std::max(H_lead, 0.0), flare_h_m_, flare_rate_mps_);
  } else {
    const double h_gs =
        control::glide_slope_altitude_m(d, ils_.gs_angle_rad, ils_.tch_m, ils_.elevation_m) +
        gs_error_m_;
    hd = control::glide_slope_rate_mps(h_gs, h, vg, ils_.gs_angle_rad);
  }

  control::LongitudinalInputs in = measure(env, c, lon_.cl_prev);
  // The flight idle floor on the approach is the clean configuration's descent thrust: BADA's
  // C_Tdes,app / C_Tdes,ld thrust is its reference approach profile's, not the engines' idle,
  // and would hold the aircraft well above V_LD on a 3 deg slope [PROPOSED].
  in.thrust_idle_N = std::min(
      perf::descent_thrust_N(t, g, h, V, env.dT_K, perf::Config::clean), in.thrust_max_N);
  control::LongitudinalMeasures m;
  m.hdot_mps = V * std::sin(x_.gamma_rad);
  m.speed = cas;
  const control::Region prev = lon_.region;
  // The trim C_L the integrator carries follows the dynamic pressure (constant lift at 1/V^2):
  // the strong deceleration of the flap extension on the slope would otherwise drop the
  // aircraft below the glide slope while the PI catches up [PROPOSED].
  if (prev == region && lon_.tas_prev_mps > 0.0 && V > 0.0)
    lon_.cl_integrator *= (lon_.tas_prev_mps * lon_.tas_prev_mps) / (V * V);
  // Region 10's heightened control sensitivity (seed 5.2.3): the altitude-rate error counts
  // kFlareGainFactor times in the C_L law.
  const double hd_law =
      flare ? m.hdot_mps + terminal::kFlareGainFactor * (hd - m.hdot_mps) : hd;
  const double cl_law = control::lift_coefficient_law(model_->gains(), region, prev, hd_law, m,
                                                      control::SpeedUnit::cas, dt, lon_);
  const control::ThrustDemand td =
      control::thrust_law(model_->gains(), model_->longitudinal_params(), region, prev, m, in,
                          control::SpeedUnit::cas, dt, lon_);
  const control::LimitedControls u =
      control::apply_limits(model_->longitudinal_params(), in, cl_law, td, dt, lon_);
  lon_.region = region;
  lon_.cl_prev = u.cl;
  lon_.thrust_prev_N = u.thrust_N;
  lon_.tas_prev_mps = V;
  lon_.speed_prev = cas;
  lon_.hdot_desired_mps = hd;
  lon_.speed_brakes = brakes;

  const double phi_des = control::lateral_step(model_->lateral_params(),
                                               control::bank_limits(g, flare), targets_.lateral,
                                               x_.psi_rad, lat_);
  dynamics::Controls uc;
  uc.thrust_N = u.thrust_N;
  uc.cl = u.cl;
  uc.phi_des_rad = phi_des;
  uc.config = cfg;
  uc.gear_down = gear_down_;
  uc.spoiler_fraction = brakes ? 1.0 : 0.0;
  uc.thrust_mode = perf::ThrustMode::cruise;
  const dynamics::AircraftState before = x_;
  const dynamics::StepStatus st = model_->integrator().step(env, uc, x_);
  report_ = {region,   control::SpeedUnit::cas, lon_.speed_desired, u.cl, u.thrust_N, uc.spoiler_fraction,
             phi_des,  in.thrust_max_N,         in.thrust_idle_N,   hd,   st,         cfg,
             gear_down_};
  if (st == dynamics::StepStatus::ok && x_.position.h_m <= ils_.elevation_m) {
    // Touchdown: the wheels on the runway, Region 11 from the next step.
    touchdown_.valid = true;
    touchdown_.sink_rate_mps = -before.tas_mps * std::sin(before.gamma_rad);
    touchdown_.cas_mps = cas;
    double a = 0, x = 0;
    ils_geometry(a, x);
    touchdown_.distance_past_threshold_m = a;
    x_.position.h_m = ils_.elevation_m;
    x_.gamma_rad = 0.0;
    x_.phi_rad = x_.p_radps = 0.0;
    flight_phase_ = FlightPhase::rollout;
  }
  return st;
}

// Region 11 (5.55), 10.1.4, 10.1.6: C_L 0, idle thrust, spoiler, rolling friction and wheel
// brakes 0.3 W along the runway course; no feedback. The ground speed is the airspeed.
dynamics::StepStatus Aircraft::rollout_step(const dynamics::Environment& env) noexcept {
  const perf::AircraftType& t = model_->type();
  const double dt = model_->dt_s();
  dT_K_ = env.dT_K;
  const double h = x_.position.h_m, V = x_.tas_mps;
  const atmosphere::Conditions c = atmosphere::conditions(h, env.dT_K);
  const perf::Config cfg = control::flap_config(flaps_);
  const double idle =
      perf::descent_thrust_N(t, model_->global(), h, V, env.dT_K, perf::Config::clean);
  const double thrust_max = perf::max_climb_thrust_N(t, h, V, env.dT_K);
  const double thrust = std::min(idle, thrust_max);
  const control::GroundForces f =
      control::ground_forces(t, x_.mass_kg, V, c, thrust, 0.0, cfg, gear_down_, 1.0,
                             terminal::kRollingFriction, control::brake_force_N(x_.mass_kg));
  const double fuel = perf::fuel_flow_kgps(t, perf::ThrustMode::descent, cfg, thrust, V, h);
  const earth::GeodeticRates r = earth::geodetic_rates(
      x_.position, V * std::cos(runway_course_rad_), V * std::sin(runway_course_rad_));
  dynamics::AircraftState n = x_;
  n.position.lat_rad += dt * r.lat_rate_radps;
  n.position.lon_rad += dt * r.lon_rate_radps;
  n.position.h_m = ils_.elevation_m;
  n.tas_mps = std::max(0.0, V + dt * f.accel_mps2);
  n.gamma_rad = 0.0;
  n.phi_rad = n.p_radps = 0.0;
  n.psi_rad = runway_course_rad_;
  const double m_floor = t.m_min_kg > 0.0 ? std::min(x_.mass_kg, t.m_min_kg) : 0.0;
  n.mass_kg = std::max(x_.mass_kg - dt * fuel, m_floor);
  dynamics::StepStatus st = dynamics::StepStatus::ok;
  if (!std::isfinite(n.tas_mps) || !std::isfinite(n.position.lat_rad) ||
      !std::isfinite(n.position.lon_rad) || !std::isfinite(n.mass_kg))
    st = dynamics::StepStatus::non_finite;
  else
    x_ = n;
  targets_.lateral = {control::LateralMode::heading, runway_course_rad_,
                      control::TurnDirection::shortest, 0.0};
  report_ = {control::Region::landing_run, control::SpeedUnit::cas, 0.0, 0.0, thrust, 1.0, 0.0,
             thrust_max, idle, 0.0, st, cfg, gear_down_};
  return st;
}

}  // namespace tgf
