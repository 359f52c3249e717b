#pragma once
/// The speed-altitude plane: regions, their Booleans, control law and throttle.
///                                               Seed 5.2.1, Table 5.1, Figures 5.4-5.7.
///
/// The plane's axes are the altitude error e3 = h_c - h and the speed error e_s = V_c - V
/// (CAS [m/s] or Mach, whichever governs), both to the COMMAND. A box of +-h_error by
/// +-SP_error around the origin is steady level flight (Region 7); the box diagonal through
/// (+SP_error, -h_error) and (-SP_error, +h_error) stands for the constant-energy line (seed
/// Figure 5.6): below it the aircraft is LOWENERGY. The seed's region flow chart is lost; the
/// decision table of spec/ch3-6-longitudinal.md §7.5 (a complete partition) is used.
/// Commanded-vertical-speed manoeuvres (CVS, the seed's former Region 8) bypass the plane.
///
/// Units: e3 [m]; e_s [m/s] (CAS) or [-] (Mach); slope m = h_error / SP_error [m per unit].
/// Proven by tests/adm/speed_altitude_plane_test.cpp (the digest's Table §14 D18 in IAS and
/// Mach form, the throttle table §14 D19).

#include <cstdint>

#include "adm/control/control_constants.h"

namespace tgf::control {

/// Longitudinal regions, numbered as the seed numbers them (Regions 1-7, 25, 55) plus the
/// three CVS manoeuvres.
enum class Region : std::uint8_t {
  none = 0,
  climb_accelerate = 1,     ///< LOW and SLOW
  level_accelerate = 2,     ///< SLOW, LOWENERGY, in the altitude band
  steady_descent = 3,       ///< HIGH, not LOWENERGY, not FAST
  descend_decelerate = 4,   ///< HIGH and FAST
  level_decelerate = 5,     ///< FAST, not LOWENERGY, in the altitude band
  steady_climb = 6,         ///< LOW, LOWENERGY, not SLOW
  level = 7,                ///< inside the box: steady level flight
  descend_accelerate = 25,  ///< HIGH, SLOW, LOWENERGY (energy trade, idle)
  climb_decelerate = 55,    ///< LOW, FAST, not LOWENERGY (energy trade)
  takeoff_run = 12,         ///< take-off ground run (5.47), open loop
  rotation = 13,            ///< C_L ramp to C_LR (5.48-5.52)
  liftoff = 14,             ///< speed-only law on V_R at take-off thrust, to 400 ft
  approach = 9,             ///< on the glide slope: dual law (5.53)/(5.54)
  flare = 10,               ///< landing flare from 100 ft: dual law on the flare rate
  landing_run = 11,         ///< landing ground run (5.55): C_L 0, idle, spoiler, brakes
  cvs_dual = 80,            ///< commanded vertical speed, thrust holds speed
  cvs_max = 81,             ///< commanded vertical speed at maximum climb thrust
  cvs_idle = 82,            ///< commanded vertical speed at idle
};
const char* region_name(Region r);
inline int region_number(Region r) {
  return static_cast<int>(r);
}

/// Which law a region flies (seed 5.2.1 region list; L§6.2).
enum class ControlLaw : std::uint8_t { dual, speed_only, altitude_rate };
/// Where the thrust comes from in a region.
enum class Throttle : std::uint8_t { feedback, full, idle };

ControlLaw law_of(Region r);
Throttle throttle_of(Region r, bool region55_full = plane::kRegion55FullThrottle);
/// True in the regions whose desired speed is the ramp (5.36)/(5.37): 3, 6, 7, dual CVS.
bool uses_speed_ramp(Region r);
/// True in the regions whose desired altitude rate is K_h e3 with the K_h logic: 2, 5, 7.
bool uses_kh_capture(Region r);
inline bool is_cvs(Region r) {
  return r == Region::cvs_dual || r == Region::cvs_max || r == Region::cvs_idle;
}

/// Speed bound and energy-line slope of the plane for the governing speed.
struct PlaneScale {
  double sp_error;  ///< SP_error [m/s] or [-]
  double slope;     ///< m = h_error / SP_error [m per m/s] or [m per Mach]
};
inline constexpr PlaneScale kCasPlane{plane::kCasError_mps,
                                      plane::kAltError_m / plane::kCasError_mps};
inline constexpr PlaneScale kMachPlane{plane::kMachError, plane::kAltError_m / plane::kMachError};

/// Table 5.1.
struct PlaneBooleans {
  bool low, high, slow, fast, low_energy;
};
PlaneBooleans plane_booleans(double e3_m, double e_speed, const PlaneScale& s);
/// The decision table of L§7.5, top to bottom.
Region classify_region(const PlaneBooleans& b);
inline Region classify_region(double e3_m, double e_speed, const PlaneScale& s) {
  return classify_region(plane_booleans(e3_m, e_speed, s));
}

}  // namespace tgf::control
