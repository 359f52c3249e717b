#pragma once
/// The outputs computed from an aircraft's state.                  Seed 2.9, eqs. 2.57, 2.74,
///                                                     2.92, 2.98, 2.108, 2.123-2.127; 2.11.
///
/// Airspeeds (2.123)-(2.125) from the ISA conditions at the state's altitude (dT applied); ground
/// speed and track (2.126)-(2.127) from the ground velocity (2.74); turn rate (2.92) with the
/// controls' lift; vertical speed h_dot; fuel flow (BADA 3.9, perf::fuel_flow_kgps); the
/// angle-of-attack display (2.57) alpha = (C_L - C'_L0) / C'_Lalpha; ECEF position (2.108) and
/// NED / ECEF velocity (2.98) through core/earth.h.
///
/// Units: SI, angles [rad], speeds [m/s], positions [m], fuel flow [kg/s].
/// Tests: tests/adm/derived_state_test.cpp.

#include <Eigen/Core>

#include "adm/dynamics/aircraft_state.h"
#include "adm/dynamics/controls.h"
#include "adm/dynamics/environment.h"
#include "adm/performance/aircraft_type.h"

namespace tgf::dynamics {

struct DerivedState {
  double cas_mps = 0.0;             ///< calibrated (the seed's "indicated") airspeed [m/s]
  double mach = 0.0;                ///< Mach number [-]
  double eas_mps = 0.0;             ///< equivalent airspeed [m/s]
  double ground_speed_mps = 0.0;    ///< V_GS [m/s]
  double track_rad = 0.0;           ///< ground track, true, [0, 2 pi) [rad]
  double turn_rate_radps = 0.0;     ///< psi_dot, + turning right [rad/s]
  double vertical_speed_mps = 0.0;  ///< h_dot, + climbing [m/s]
  double fuel_flow_kgps = 0.0;      ///< [kg/s]
  double alpha_rad = 0.0;           ///< angle of attack, display only [rad]
  Eigen::Vector3d p_ecef_m = Eigen::Vector3d::Zero();    ///< DIS world position [m]
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();   ///< ground velocity, NED [m/s]
  Eigen::Vector3d v_ecef_mps = Eigen::Vector3d::Zero();  ///< ground velocity, ECEF [m/s]
};

/// Derived outputs of state x flown with controls u in env. Pure, allocation-free, no throw.
DerivedState derive(const perf::AircraftType& type, const Environment& env, const Controls& u,
                    const AircraftState& x) noexcept;

/// The motion subset of DerivedState that the per-tick DIS output needs (ground velocity, ground
/// speed, track, turn rate, vertical speed), without the airspeeds, fuel flow and ECEF terms.
/// derive() computes these fields through the same code, so they are bit-identical to its.
struct DerivedMotion {
  double ground_speed_mps = 0.0;                        ///< V_GS [m/s]
  double track_rad = 0.0;                               ///< ground track, true, [0, 2 pi) [rad]
  double turn_rate_radps = 0.0;                         ///< psi_dot, + turning right [rad/s]
  double vertical_speed_mps = 0.0;                      ///< h_dot, + climbing [m/s]
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();  ///< ground velocity, NED [m/s]
  /// std::sin / std::cos of the state's psi and phi, taken for the terms above (the DIS
  /// attitude shares them).
  double sin_psi = 0.0, cos_psi = 1.0, sin_phi = 0.0, cos_phi = 1.0;
};
DerivedMotion derive_motion(const perf::AircraftType& type, const Environment& env,
                            const Controls& u, const AircraftState& x) noexcept;

}  // namespace tgf::dynamics
