// Prepare for approach of an aircraft cleared for an ILS: the approach guidance's inputs.
// Seed 10.2 (10.4, 10.8-10.9), 10.3.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "adm/aircraft.h"
#include "adm/control/landing.h"
#include "adm/control/terminal_constants.h"

namespace tgf {

vertical::VerticalTarget Aircraft::prepare_for_approach(const dynamics::Environment& env,
                                                        const atmosphere::Conditions& c) noexcept {
  namespace terminal = control::terminal;
  const perf::AircraftType& t = model_->type();
  const perf::GlobalParams& g = model_->global();
  const double h = x_.position.h_m, V = x_.tas_mps;
  vertical::ApproachGuidanceInput in;
  in.h_m = h;
  in.tas_mps = V;
  in.cas_mps = atmosphere::tas_to_cas(V, c);
  const dynamics::WindSample w = env.wind_at(h);
  const double vh = V * std::cos(x_.gamma_rad);
  in.ground_speed_mps = std::hypot(vh * std::cos(x_.psi_rad) + w.north_mps,
                                   vh * std::sin(x_.psi_rad) + w.east_mps);
  in.mass_kg = x_.mass_kg;
  in.dT_K = env.dT_K;
  in.thrust_N = report_.thrust_N;
  in.cl = report_.cl;
  const double q = 0.5 * c.rho_kgpm3 * V * V;
  in.drag_N = q * t.wing_area_m2 *
              perf::drag_coefficient(t, control::flap_config(flaps_), report_.cl, gear_down_,
                                     report_.spoiler_fraction);
  in.idle_thrust_N = report_.thrust_idle_N;
  in.clean_drag_N = q * t.wing_area_m2 * perf::drag_coefficient(t, control::flap_config(flaps_),
                                                                report_.cl, gear_down_, 0.0);
  in.runway_elevation_m = ils_.elevation_m;
  // (10.8)-(10.9) in the threshold's east/north frame, unless the route gives (10.7).
  vertical::LocalizerGeometry lg;
  lg.outbound_course_rad = units::wrap_2pi(ils_.course_rad + std::numbers::pi);
  lg.outer_marker_m = terminal::kOuterMarker_m;
  const double dn = (x_.position.lat_rad - ils_.lat_rad) * ils_m_per_rad_lat_;
  const double de = units::wrap_pi(x_.position.lon_rad - ils_.lon_rad) * ils_m_per_rad_lon_;
  in.x_raw_m = std::isfinite(route_to_go_m_)
                   ? route_to_go_m_
                   : vertical::vectored_distance_to_runway(de, dn, x_.psi_rad, lg).raw_m;
  in.q_distance_m = terminal::kOuterMarker_m + units::nm_to_m(3.0);
  in.q_altitude_m = control::glide_slope_altitude_m(in.q_distance_m, ils_.gs_angle_rad,
                                                    ils_.tch_m, ils_.elevation_m);
  // The coverage limit is counted from the glide-slope antenna (try_glide_slope_capture).
  in.coverage_distance_m =
      terminal::kGlideSlopeRange_m - ils_.tch_m / std::tan(ils_.gs_angle_rad);
  in.coverage_altitude_m = control::glide_slope_altitude_m(
      in.coverage_distance_m, ils_.gs_angle_rad, ils_.tch_m, ils_.elevation_m);
  in.cleared_altitude_m = targets_.h_m;
  in.q_cas_mps = control::approach_schedule_cas_mps(t, g, in.q_altitude_m - ils_.elevation_m,
                                                    x_.mass_kg);
  // e_t of (10.4): the final approach speed at the threshold (digest 10.2.1 [PROPOSED]).
  in.threshold_tas_mps = atmosphere::cas_to_tas(
      control::landing_speed_cas_mps(t, g, x_.mass_kg), ils_.elevation_m, env.dT_K);
  const double v_app =
      control::approach_schedule_cas_mps(t, g, std::max(0.0, h - ils_.elevation_m), x_.mass_kg);
  in.descent_cas_mps = targets_.speed.kind == control::SpeedCommand::cas
                           ? std::min(targets_.speed.cas_mps, v_app)
                           : v_app;
  in.config = control::flap_config(flaps_);
  in.gear_down = gear_down_;
  const vertical::ApproachGuidanceOutput out = approach_.step(in, model_->dt_s());
  approach_brakes_ = out.devices.speed_brakes;
  return out.vertical;
}

}  // namespace tgf
