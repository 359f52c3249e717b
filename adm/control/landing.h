#pragma once
/// The laws of the landing regions: glide slope (9), flare (10), ground run (11).
///                                   Seed 5.2.3 (5.53)-(5.55), 10.1.4, 10.1.6; L§8.4, V§10.A.
///
///   Region 9:  h_GS = h_rwy + TCH + d tan(gamma_GS), d the distance to the threshold along the
///              runway (the antenna sits TCH / tan(gamma_GS) past it) (5.53);
///              h_dot_d = K_h (h_GS - h) - V_G tan(gamma_GS), K_h = 7 1/min (5.54).
///   Region 10: from 100 ft, h_dot_d = 0.001 H^2 - 0.2 H - 1 ft/s (H in ft above the runway),
///              tangent to the 3 deg slope at 100 ft, 1 ft/s at touchdown [REC]; speed V_LD.
///   Region 11: C_L = 0, idle thrust, spoiler drag, wheel brakes 0.3 W (10.1.6); the aircraft
///              leaves the simulation when V_IAS <= V_LD - 20 kt (5.55).
/// V_LD = 1.3 V_stall,LD(m): the bottom row of Tables 5.2/5.3 (control/speed_schedule.h).
/// The Aircraft phases approach, flare and rollout fly them (adm/aircraft.h).
///
/// Units SI (heights [m], rates [m/s], speeds [m/s], angles [rad]). Pure, allocation-free.
/// Proven by tests/adm/landing_test.cpp.

#include "adm/control/terminal_constants.h"
#include "adm/performance/performance.h"

namespace tgf::control {

/// (5.53): the glide-slope altitude at distance d [m] before the threshold (d < 0: past it).
double glide_slope_altitude_m(double dist_to_threshold_m, double gs_angle_rad, double tch_m,
                              double runway_elevation_m);
/// (5.54): the desired altitude rate on the glide slope at ground speed V_G.
double glide_slope_rate_mps(double h_gs_m, double h_m, double ground_speed_mps,
                            double gs_angle_rad);
/// Region 10: the flare's desired altitude rate at height H above the runway (H clamped to
/// [0, 100 ft]).
double flare_rate_mps(double height_m);
/// The seed's flare law for this aircraft [PROPOSED generalisation]: the same quadratic with
/// the seed's three constraints, tangent to the aircraft's own glide path (rate r_gs =
/// V_G tan(gamma_GS)) with zero slope at the flare height H_f, touchdown at c0:
///   h_dot_d = -(c0 + (r_gs - c0)(2u - u^2)),  u = H / H_f clamped to [0, 1].
/// H_f = 100 ft, r_gs = 11 ft/s and c0 = 1 ft/s is flare_rate_mps(H) exactly; tgf flies
/// c0 = kFlareTouchdownRate (terminal_constants.h says why).
double flare_rate_mps(double height_m, double flare_height_m, double glide_rate_mps,
                      double touchdown_rate_mps = terminal::kFlareTouchdownRate_mps);
/// Where Region 10 begins [PROPOSED]. From H_f the law above covers (H_f / tan gamma) G along
/// the runway, G = atanh(a) / a, a = sqrt(1 - c0 / r_gs) (c0 = kFlareTouchdownRate); the glide path
/// meets the runway TCH / tan gamma past the threshold, so the wheels touch down at
///   x_td = TCH / tan gamma + (H_f / tan gamma)(G - 1).
/// H_f puts x_td at kTouchdownAim (at least kMinFlareFloat past the glide path's runway point),
/// within [kMinFlareHeight, 100 ft]. The seed's flare from 100 ft at 126 kt floats to about
/// 850 m past the threshold, the far edge of the touchdown zone.
double flare_height_m(double ground_speed_mps, double gs_angle_rad, double tch_m);
/// x_td above for a flare from flare_height_m [m past the threshold].
double flare_touchdown_distance_m(double ground_speed_mps, double gs_angle_rad, double tch_m,
                                  double flare_height_m);
/// V_LD = C_v_min V_stall,LD(m) (CAS).
double landing_speed_cas_mps(const perf::AircraftType& t, const perf::GlobalParams& g,
                             double mass_kg);
/// (5.55): the ground run is over (remove the aircraft) at V_IAS <= V_LD - 20 kt.
bool rollout_finished(double cas_mps, double v_ld_cas_mps);
/// 10.1.6: the wheel-brake retarding force 0.3 W [N].
double brake_force_N(double mass_kg);

}  // namespace tgf::control
