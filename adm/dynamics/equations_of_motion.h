#pragma once
/// The 4-DOF point-mass equations of motion with altitude-varying wind.
///                                 Seed 2.6-2.7: Table 2.4, eqs. 2.86-2.92; velocity 2.74;
///                                 airframe forces 2.128-2.130.
///
/// States V (true airspeed), gamma (air-relative flight path angle, + climbing) and psi (true
/// heading, clockwise from north); bank phi (+ right wing down) is an input here:
///   V_dot     = (T - D)/m - g sin(gamma) - W_igf V sin(gamma) cos(gamma)             (2.90)
///   gamma_dot = (L cos(phi) - m g cos(gamma)) / (m V) + W_igf sin^2(gamma)            (2.91)
///   psi_dot   = L sin(phi) / (m V cos(gamma)) - W_cgf sin(gamma) / cos(gamma)         (2.92)
/// with the wind-gradient factors resolved on the HEADING (digest ch2 6.3):
///   W_igf =  dVwx/dh cos(psi) + dVwy/dh sin(psi)                                      (2.86)
///   W_cgf = -dVwx/dh sin(psi) + dVwy/dh cos(psi)                                      (2.87)
/// Flat earth, constant g = 9.80665 m/s^2, no Coriolis (seed 2.8: adequate below Mach 3).
///
/// Units: SI; V [m/s], angles [rad], forces [N], mass [kg], shears [1/s].
/// Valid: any state; 1/V and 1/cos(gamma) are guarded (adm/dynamics/limits.h), so the
/// functions never return NaN for finite input. No allocation, no exceptions.
/// Tests: tests/adm/equations_of_motion_test.cpp (digest ch2 17.4).

#include "adm/dynamics/wind_field.h"

namespace tgf::dynamics {

/// The three states integrated by RK2.
struct FlightPath {
  double tas_mps = 0.0;    ///< V, true airspeed [m/s]
  double gamma_rad = 0.0;  ///< air-relative flight path angle, + climbing [rad]
  double psi_rad = 0.0;    ///< true heading [rad]
};

struct FlightPathRates {
  double tas_dot_mps2 = 0.0;
  double gamma_dot_radps = 0.0;
  double psi_dot_radps = 0.0;  ///< the turn rate output of seed 2.9 (with wind, (2.92))
};

/// Thrust along the velocity, lift normal to it in the symmetry plane, drag opposite it [N].
struct PointMassForces {
  double thrust_N = 0.0;
  double lift_N = 0.0;
  double drag_N = 0.0;
};

/// In-track and cross-track (positive to the right of the heading) wind gradient factors.
struct GradientFactors {
  double in_track_ps = 0.0;     ///< W_igf [1/s]
  double cross_track_ps = 0.0;  ///< W_cgf [1/s]
};

/// (2.86), (2.87): the vertical shear of the north/east wind resolved on the heading psi.
GradientFactors gradient_factors(double psi_rad, double dnorth_dh_ps, double deast_dh_ps) noexcept;

/// (2.90)-(2.92) for forces already known.
FlightPathRates flight_path_rates(const FlightPath& x, double phi_rad, double mass_kg,
                                  const PointMassForces& f, const GradientFactors& w) noexcept;

/// The sines and cosines of gamma and phi that (2.90)-(2.92) use, computed once by the caller
/// (the integrator holds phi over both RK2 stages and shares gamma(k) with (2.74)). The
/// overload gives the same bits as the plain form (tests/adm/equations_of_motion_test.cpp).
struct PathTrig {
  double sin_gamma = 0.0, cos_gamma = 1.0, sin_phi = 0.0, cos_phi = 1.0;
};
FlightPathRates flight_path_rates(const FlightPath& x, const PathTrig& t, double mass_kg,
                                  const PointMassForces& f, const GradientFactors& w) noexcept;
/// (2.86), (2.87) from the heading's sine and cosine.
GradientFactors gradient_factors(double sin_psi, double cos_psi, double dnorth_dh_ps,
                                 double deast_dh_ps) noexcept;

/// Aerodynamic coefficients and air density, held while V varies (e.g. across RK2 stages).
struct AeroInputs {
  double thrust_N = 0.0;
  double cl = 0.0;            ///< lift coefficient (the longitudinal control input) [-]
  double cd = 0.0;            ///< drag coefficient at that cl and configuration [-]
  double rho_kgpm3 = 0.0;     ///< air density [kg/m^3]
  double wing_area_m2 = 0.0;  ///< S_w [m^2]
};

/// (2.128)-(2.130): L = qbar S CL, D = qbar S CD, qbar = rho V^2 / 2, T as given.
PointMassForces airframe_forces(double tas_mps, const AeroInputs& a) noexcept;

/// (2.90)-(2.92) with the forces of (2.128)-(2.130) at the V of x, and the gradient factors
/// resolved on the psi of x. The form the integrator evaluates in each RK2 stage.
FlightPathRates flight_path_rates(const FlightPath& x, double phi_rad, double mass_kg,
                                  const AeroInputs& a, const WindSample& wind) noexcept;

/// Inertial (ground-referenced) velocity, (2.74).
struct GroundVelocity {
  double north_mps = 0.0;  ///< V_x = V_wx + V cos(gamma) cos(psi)
  double east_mps = 0.0;   ///< V_y = V_wy + V cos(gamma) sin(psi)
  double up_mps = 0.0;     ///< h_dot = V sin(gamma) (the NED down component is -h_dot)
};
GroundVelocity ground_velocity(const FlightPath& x, const WindSample& wind) noexcept;
/// (2.74) from the sines and cosines of gamma and psi (the same bits as the plain form).
GroundVelocity ground_velocity(double tas_mps, double sin_gamma, double cos_gamma, double sin_psi,
                               double cos_psi, const WindSample& wind) noexcept;

/// Ground speed (2.126) [m/s] and ground track (2.127, atan2, in [0, 2 pi)) [rad]. A zero
/// ground velocity has track 0.
double ground_speed_mps(const GroundVelocity& v) noexcept;
double ground_track_rad(const GroundVelocity& v) noexcept;

}  // namespace tgf::dynamics
