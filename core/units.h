#pragma once
/// Units and physical constants: the one place where aviation units meet SI.
///
/// Inside tgf every quantity is SI (m, s, kg, N, rad, K, Pa). Feet, knots, flight levels,
/// ft/min, nautical miles and degrees exist only at the edges (files, commands, tables, DIS
/// angles excepted: DIS is SI). Names carry the unit where a reader could doubt it.
///
/// Sources: ICAO Annex 5 / NIST SP 811 for the exact unit definitions; ICAO Doc 7488 (ISA) and
/// the BADA 3 user manual (rev. 3.12, EEC 14/04/24-44) for the constants.

#include <cmath>
#include <numbers>

namespace tgf::units {

// --- exact unit definitions ------------------------------------------------------------------
inline constexpr double kFt_m = 0.3048;            ///< international foot [m]
inline constexpr double kNm_m = 1852.0;            ///< nautical mile [m]
inline constexpr double kKt_mps = kNm_m / 3600.0;  ///< knot [m/s]
inline constexpr double kFpm_mps = kFt_m / 60.0;   ///< foot per minute [m/s]
inline constexpr double kLb_kg = 0.45359237;       ///< pound (mass) [kg]
inline constexpr double kLbf_N = 4.4482216152605;  ///< pound-force [N]
inline constexpr double kDeg_rad = std::numbers::pi / 180.0;
inline constexpr double kKgPerMin_kgps = 1.0 / 60.0;

inline constexpr double ft_to_m(double ft) {
  return ft * kFt_m;
}
inline constexpr double m_to_ft(double m) {
  return m / kFt_m;
}
inline constexpr double fl_to_m(double fl) {
  return fl * 100.0 * kFt_m;
}
inline constexpr double m_to_fl(double m) {
  return m / (100.0 * kFt_m);
}
inline constexpr double kt_to_mps(double kt) {
  return kt * kKt_mps;
}
inline constexpr double mps_to_kt(double mps) {
  return mps / kKt_mps;
}
inline constexpr double fpm_to_mps(double fpm) {
  return fpm * kFpm_mps;
}
inline constexpr double mps_to_fpm(double mps) {
  return mps / kFpm_mps;
}
inline constexpr double nm_to_m(double nm) {
  return nm * kNm_m;
}
inline constexpr double m_to_nm(double m) {
  return m / kNm_m;
}
inline constexpr double deg_to_rad(double deg) {
  return deg * kDeg_rad;
}
inline constexpr double rad_to_deg(double rad) {
  return rad / kDeg_rad;
}
inline constexpr double kg_per_min_to_kgps(double v) {
  return v * kKgPerMin_kgps;
}
inline constexpr double kgps_to_kg_per_min(double v) {
  return v / kKgPerMin_kgps;
}
inline constexpr double t_to_kg(double tonnes) {
  return tonnes * 1000.0;
}
inline constexpr double lb_to_kg(double lb) {
  return lb * kLb_kg;
}
inline constexpr double kg_to_lb(double kg) {
  return kg / kLb_kg;
}
inline constexpr double lbf_to_n(double lbf) {
  return lbf * kLbf_N;
}
inline constexpr double n_to_lbf(double n) {
  return n / kLbf_N;
}

// --- compound units of the BADA 3 coefficient files (BADA 3.12 manual, sections 3.7, 3.9) ------
inline constexpr double kKn_N = 1000.0;  ///< kilonewton [N]
/// A coefficient per foot [1/ft] to per metre [1/m] (a gradient in ft/K or ft/kg uses ft_to_m).
inline constexpr double per_ft_to_per_m(double v) {
  return v / kFt_m;
}
/// A coefficient per square foot (C_Tc3 of a jet) to per square metre [1/m^2].
inline constexpr double per_ft2_to_per_m2(double v) {
  return v / (kFt_m * kFt_m);
}
/// Thrust-specific fuel consumption kg/(min kN) to kg/(s N).
inline constexpr double kg_per_min_kn_to_kgps_per_n(double v) {
  return v * kKgPerMin_kgps / kKn_N;
}
/// Force times speed N kt (C_Tc1 of a turboprop, C_Tc3 of a piston) to N m/s.
inline constexpr double n_kt_to_n_mps(double v) {
  return v * kKt_mps;
}
/// Turboprop C_f1 to kg/(s N m/s): BADA writes eta = C_f1 (1 - V/C_f2) (V/1000) with eta in
/// kg/(min kN) and V in kt, so C_f1 is in kg/(min kN) per 1000 kt.
inline constexpr double turboprop_cf1_to_si(double v) {
  return kg_per_min_kn_to_kgps_per_n(v) / (1000.0 * kKt_mps);
}

// --- physical constants (ISA, ICAO Doc 7488; the same values BADA 3 uses) --------------------
inline constexpr double kG0_mps2 = 9.80665;            ///< standard gravity [m/s^2]
inline constexpr double kRAir_JpkgK = 287.05287;       ///< gas constant of air [J/(kg K)]
inline constexpr double kKappa = 1.4;                  ///< ratio of specific heats of air [-]
inline constexpr double kT0_K = 288.15;                ///< ISA sea-level temperature [K]
inline constexpr double kP0_Pa = 101325.0;             ///< ISA sea-level pressure [Pa]
inline constexpr double kRho0_kgpm3 = 1.225;           ///< ISA sea-level density [kg/m^3]
inline constexpr double kLapse_Kpm = 0.0065;           ///< troposphere lapse rate (T falls) [K/m]
inline constexpr double kTropopause_m = 11000.0;       ///< base of the isothermal layer [m]
inline constexpr double kIsaTop_m = 20000.0;           ///< top of the modelled ISA (seed 2.12) [m]
inline constexpr double kA0_mps = 340.29398802608899;  ///< sqrt(kappa R T0) [m/s] (340.294)

// --- angles ----------------------------------------------------------------------------------
// The wraps take almost every angle within one turn of the range: those skip fmod (~100
// instructions) by a subtraction that is exact where it is used (a in [2 pi, 4 pi): Sterbenz), so
// every result has fmod's bits (tests/core/units_test.cpp, WrapFastPathsHaveTheBitsOfFmod).
/// Wraps an angle to [0, 2 pi) (headings, tracks).
inline double wrap_2pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  if (a >= 0.0) {
    if (a < two_pi) return a;
    if (a < 2.0 * two_pi) return a - two_pi;
  } else if (a > -two_pi) {
    a += two_pi;
    return a >= two_pi ? 0.0 : a;
  }
  a = std::fmod(a, two_pi);
  if (a < 0.0) a += two_pi;
  return a >= two_pi ? 0.0 : a;
}
/// Wraps an angle to (-pi, pi] (longitudes, heading differences).
inline double wrap_pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double b = a + std::numbers::pi;
  if (b > 0.0) {
    if (b < two_pi) return b - std::numbers::pi;
    if (b < 2.0 * two_pi) {
      const double r = b - two_pi;
      return (r <= 0.0 ? r + two_pi : r) - std::numbers::pi;
    }
  } else if (b > -two_pi) {
    return (b + two_pi) - std::numbers::pi;
  }
  a = std::fmod(b, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - std::numbers::pi;
}

}  // namespace tgf::units
