#include "adm/dynamics/equations_of_motion.h"

#include <algorithm>
#include <cmath>

#include "adm/dynamics/limits.h"
#include "core/units.h"

namespace tgf::dynamics {

GradientFactors gradient_factors(double sin_psi, double cos_psi, double dnorth_dh_ps,
                                 double deast_dh_ps) noexcept {
  const double c = cos_psi;
  const double s = sin_psi;
  return {dnorth_dh_ps * c + deast_dh_ps * s, -dnorth_dh_ps * s + deast_dh_ps * c};
}

GradientFactors gradient_factors(double psi_rad, double dnorth_dh_ps, double deast_dh_ps) noexcept {
  return gradient_factors(std::sin(psi_rad), std::cos(psi_rad), dnorth_dh_ps, deast_dh_ps);
}

FlightPathRates flight_path_rates(const FlightPath& x, double phi_rad, double mass_kg,
                                  const PointMassForces& f, const GradientFactors& w) noexcept {
  return flight_path_rates(
      x, PathTrig{std::sin(x.gamma_rad), std::cos(x.gamma_rad), std::sin(phi_rad), std::cos(phi_rad)},
      mass_kg, f, w);
}

FlightPathRates flight_path_rates(const FlightPath& x, const PathTrig& t, double mass_kg,
                                  const PointMassForces& f, const GradientFactors& w) noexcept {
  constexpr double g = units::kG0_mps2;
  const double m = std::max(mass_kg, limits::kMinMassDivisor_kg);
  const double v = std::max(x.tas_mps, limits::kMinTasDivisor_mps);
  const double sg = t.sin_gamma;
  const double cg = t.cos_gamma;
  // 1/cos(gamma) is singular in vertical flight (digest ch2 15.1).
  const double cg_div = std::max(cg, std::cos(limits::kMaxAbsGamma_rad));
  const double cphi = t.cos_phi;
  const double sphi = t.sin_phi;

  FlightPathRates r;
  r.tas_dot_mps2 = (f.thrust_N - f.drag_N) / m - g * sg - w.in_track_ps * x.tas_mps * sg * cg;
  r.gamma_dot_radps = (f.lift_N * cphi - m * g * cg) / (m * v) + w.in_track_ps * sg * sg;
  r.psi_dot_radps = f.lift_N * sphi / (m * v * cg_div) - w.cross_track_ps * sg / cg_div;
  return r;
}

PointMassForces airframe_forces(double tas_mps, const AeroInputs& a) noexcept {
  const double qbar_S = 0.5 * a.rho_kgpm3 * tas_mps * tas_mps * a.wing_area_m2;
  return {a.thrust_N, qbar_S * a.cl, qbar_S * a.cd};
}

FlightPathRates flight_path_rates(const FlightPath& x, double phi_rad, double mass_kg,
                                  const AeroInputs& a, const WindSample& wind) noexcept {
  return flight_path_rates(x, phi_rad, mass_kg, airframe_forces(x.tas_mps, a),
                           gradient_factors(x.psi_rad, wind.dnorth_dh_ps, wind.deast_dh_ps));
}

GroundVelocity ground_velocity(const FlightPath& x, const WindSample& wind) noexcept {
  return ground_velocity(x.tas_mps, std::sin(x.gamma_rad), std::cos(x.gamma_rad),
                         std::sin(x.psi_rad), std::cos(x.psi_rad), wind);
}

GroundVelocity ground_velocity(double tas_mps, double sin_gamma, double cos_gamma, double sin_psi,
                               double cos_psi, const WindSample& wind) noexcept {
  const double v_horizontal = tas_mps * cos_gamma;
  return {wind.north_mps + v_horizontal * cos_psi, wind.east_mps + v_horizontal * sin_psi,
          tas_mps * sin_gamma};
}

double ground_speed_mps(const GroundVelocity& v) noexcept {
  return std::hypot(v.north_mps, v.east_mps);
}

double ground_track_rad(const GroundVelocity& v) noexcept {
  if (v.north_mps == 0.0 && v.east_mps == 0.0) return 0.0;
  return units::wrap_2pi(std::atan2(v.east_mps, v.north_mps));
}

}  // namespace tgf::dynamics
