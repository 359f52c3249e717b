#include "adm/dynamics/derived_state.h"

#include <cmath>

#include "adm/atmosphere.h"
#include "adm/dynamics/equations_of_motion.h"
#include "core/earth.h"
#include "adm/performance/performance.h"

namespace tgf::dynamics {

namespace {
DerivedMotion motion(const perf::AircraftType& type, const atmosphere::Conditions& air,
                     const WindSample& wind, const Controls& u, const AircraftState& x) {
  DerivedMotion m;
  const FlightPath path{x.tas_mps, x.gamma_rad, x.psi_rad};
  // One sine and cosine per angle for (2.74) and (2.92): the same bits as the plain forms.
  const double sin_gamma = std::sin(x.gamma_rad), cos_gamma = std::cos(x.gamma_rad);
  const double sin_psi = std::sin(x.psi_rad), cos_psi = std::cos(x.psi_rad);
  const GroundVelocity v = ground_velocity(x.tas_mps, sin_gamma, cos_gamma, sin_psi, cos_psi, wind);
  m.ground_speed_mps = ground_speed_mps(v);
  m.track_rad = ground_track_rad(v);
  m.vertical_speed_mps = v.up_mps;
  m.v_ned_mps = Eigen::Vector3d(v.north_mps, v.east_mps, -v.up_mps);
  // Only psi_dot is used here, and it depends on lift alone: no drag coefficient needed.
  const AeroInputs aero{u.thrust_N, u.cl, 0.0, air.rho_kgpm3, type.wing_area_m2};
  const PathTrig trig{sin_gamma, cos_gamma, std::sin(x.phi_rad), std::cos(x.phi_rad)};
  m.sin_psi = sin_psi;
  m.cos_psi = cos_psi;
  m.sin_phi = trig.sin_phi;
  m.cos_phi = trig.cos_phi;
  m.turn_rate_radps =
      flight_path_rates(path, trig, x.mass_kg, airframe_forces(x.tas_mps, aero),
                        gradient_factors(sin_psi, cos_psi, wind.dnorth_dh_ps, wind.deast_dh_ps))
          .psi_dot_radps;
  return m;
}
}  // namespace

DerivedMotion derive_motion(const perf::AircraftType& type, const Environment& env,
                            const Controls& u, const AircraftState& x) noexcept {
  const double h_m = x.position.h_m;
  return motion(type, atmosphere::conditions(h_m, env.dT_K), env.wind_at(h_m), u, x);
}

DerivedState derive(const perf::AircraftType& type, const Environment& env, const Controls& u,
                    const AircraftState& x) noexcept {
  DerivedState d;
  const double h_m = x.position.h_m;
  const atmosphere::Conditions air = atmosphere::conditions(h_m, env.dT_K);

  d.mach = atmosphere::tas_to_mach(x.tas_mps, air);
  d.cas_mps = atmosphere::tas_to_cas(x.tas_mps, air);
  d.eas_mps = atmosphere::tas_to_eas(x.tas_mps, air);

  const DerivedMotion m = motion(type, air, env.wind_at(h_m), u, x);
  d.ground_speed_mps = m.ground_speed_mps;
  d.track_rad = m.track_rad;
  d.vertical_speed_mps = m.vertical_speed_mps;
  d.turn_rate_radps = m.turn_rate_radps;
  d.v_ned_mps = m.v_ned_mps;

  d.fuel_flow_kgps =
      perf::fuel_flow_kgps(type, u.thrust_mode, u.config, u.thrust_N, x.tas_mps, h_m);
  d.alpha_rad = type.cla_display != 0.0 ? (u.cl - type.cl0_display) / type.cla_display : 0.0;

  d.p_ecef_m = earth::forward(x.position);
  d.v_ecef_mps = earth::R_ned_to_ecef(x.position.lat_rad, x.position.lon_rad) * d.v_ned_mps;
  return d;
}

}  // namespace tgf::dynamics
