#include "adm/performance/performance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "adm/atmosphere.h"
#include "core/units.h"

namespace tgf::perf {
namespace {
using namespace tgf::units;

// BADA 3.12 compares speeds and altitudes with this margin (pyBADA uses the same 1e-6).
constexpr double kEps = 1e-6;
constexpr double kMu = (kKappa - 1.0) / kKappa;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

double clamp_tas_for_thrust(double tas_mps) {
  return std::max(tas_mps, kThrustLawMinTas_mps);
}

// Low-speed buffet applies at and above this pressure altitude (BADA 3.12 section 3.6.1).
constexpr double kBuffetFloor_m = units::ft_to_m(15000.0);
// Speed-schedule band edges [ft] (BADA 3.12 section 4.1-4.3).
constexpr double ft(double v) {
  return units::ft_to_m(v);
}

const ProcedureSpeeds& procedure(const AircraftType& t) {
  return t.average_speeds();
}

// Each lower band of a take-off / landing schedule is capped by the band above it (BADA 4.1).
template <std::size_t N>
void cap_descending(std::array<double, N>& v) {
  for (std::size_t i = 1; i < N; ++i) v[i] = std::min(v[i], v[i - 1]);
}

ScheduledSpeed mach_or_cas(double h_m, double dT_K, double cas_mps, double mach,
                           double crossover_m) {
  if (h_m >= crossover_m) {
    return {atmosphere::mach_to_cas(mach, h_m, dT_K), mach, true};
  }
  return {cas_mps, mach, false};
}
}  // namespace

// --- aerodynamic forces ----------------------------------------------------------------------
double lift_coefficient(const AircraftType& t, double mass_kg, double tas_mps, double rho_kgpm3,
                        double load_factor) {
  return 2.0 * mass_kg * kG0_mps2 * load_factor / (rho_kgpm3 * tas_mps * tas_mps * t.wing_area_m2);
}

double drag_N(const AircraftType& t, double cd, double tas_mps, double rho_kgpm3) {
  return 0.5 * rho_kgpm3 * tas_mps * tas_mps * t.wing_area_m2 * cd;
}

bool has_high_lift_polars(const AircraftType& t) {
  return t.config[index(Config::approach)].has_polar ||
         t.config[index(Config::landing)].has_polar || t.gear_cd0 != 0.0;
}

// --- thrust ----------------------------------------------------------------------------------
double max_climb_thrust_N(const AircraftType& t, double h_m, double tas_mps, double dT_K) {
  const auto& c = t.ctc;
  double thrust_isa = 0.0;
  switch (t.engine_type) {
    case EngineType::jet:
      thrust_isa = c[0] * (1.0 - h_m / c[1] + c[2] * h_m * h_m);
      break;
    case EngineType::turboprop:
      thrust_isa = c[0] / clamp_tas_for_thrust(tas_mps) * (1.0 - h_m / c[1]) + c[2];
      break;
    case EngineType::piston:
      thrust_isa = c[0] * (1.0 - h_m / c[1]) + c[2] / clamp_tas_for_thrust(tas_mps);
      break;
  }
  const double ctc5 = std::max(c[4], 0.0);
  const double loss = std::clamp(ctc5 * (dT_K - c[3]), 0.0, 0.4);
  return std::max(thrust_isa * (1.0 - loss), 0.0);
}

double max_cruise_thrust_N(const AircraftType& t, const GlobalParams& g, double h_m, double tas_mps,
                           double dT_K) {
  return g.c_tcr * max_climb_thrust_N(t, h_m, tas_mps, dT_K);
}

double descent_thrust_altitude_m(const AircraftType& t, const GlobalParams& g) {
  const auto& ap = t.config[index(Config::approach)];
  const auto& ld = t.config[index(Config::landing)];
  const bool complete =
      ap.cd0 != 0.0 && ap.cd2 != 0.0 && ld.cd0 != 0.0 && ld.cd2 != 0.0 && t.gear_cd0 != 0.0;
  return complete ? std::max(t.hp_des_m, g.h_max_app_m) : t.hp_des_m;
}

double descent_thrust_N(const AircraftType& t, const GlobalParams& g, double h_m, double tas_mps,
                        double dT_K, Config cfg) {
  const double t_max = max_climb_thrust_N(t, h_m, tas_mps, dT_K);
  if (h_m > descent_thrust_altitude_m(t, g)) return t.ctdes_high * t_max;
  switch (cfg) {
    case Config::approach:
      return t.ctdes_app * t_max;
    case Config::landing:
      return t.ctdes_ld * t_max;
    default:
      return t.ctdes_low * t_max;
  }
}

// --- aerodynamics ----------------------------------------------------------------------------
double drag_coefficient(const AircraftType& t, Config cfg, double cl, bool gear_down,
                        double spoiler_fraction) {
  const ConfigAero* polar = &t.config[index(Config::clean)];
  if (has_high_lift_polars(t) && (cfg == Config::approach || cfg == Config::landing)) {
    polar = &t.config[index(cfg)];
  }
  double cd0 = polar->cd0;
  double cd2 = polar->cd2;
  if (gear_down) {
    cd0 += t.gear_cd0;
    cd2 += t.gear_cd2;
  }
  const double s = std::clamp(spoiler_fraction, 0.0, 1.0);
  cd0 += s * t.spoiler_cd0;
  cd2 += s * t.spoiler_cd2;
  return cd0 + cd2 * cl * cl;
}

// --- fuel ------------------------------------------------------------------------------------
double nominal_fuel_flow_kgps(const AircraftType& t, double thrust_N, double tas_mps) {
  switch (t.engine_type) {
    case EngineType::jet:
      return std::max(t.cf1 * (1.0 + tas_mps / t.cf2) * thrust_N, 0.0);
    case EngineType::turboprop:
      return std::max(t.cf1 * (1.0 - tas_mps / t.cf2) * tas_mps * thrust_N, 0.0);
    case EngineType::piston:
      return t.cf1;
  }
  return 0.0;
}

double minimum_fuel_flow_kgps(const AircraftType& t, double h_m) {
  if (t.engine_type == EngineType::piston) return t.cf3;
  return std::max(t.cf3 * (1.0 - h_m / t.cf4), 0.0);
}

double fuel_flow_kgps(const AircraftType& t, ThrustMode mode, Config cfg, double thrust_N,
                      double tas_mps, double h_m) {
  switch (mode) {
    case ThrustMode::climb:
      return std::max(nominal_fuel_flow_kgps(t, thrust_N, tas_mps), minimum_fuel_flow_kgps(t, h_m));
    case ThrustMode::cruise:
      return nominal_fuel_flow_kgps(t, thrust_N, tas_mps) * t.cfcr;
    case ThrustMode::descent:
      if (t.engine_type != EngineType::piston &&
          (cfg == Config::approach || cfg == Config::landing)) {
        return std::max(nominal_fuel_flow_kgps(t, thrust_N, tas_mps),
                        minimum_fuel_flow_kgps(t, h_m));
      }
      return minimum_fuel_flow_kgps(t, h_m);
  }
  return 0.0;
}

// --- envelope --------------------------------------------------------------------------------
double stall_speed_cas_mps(const AircraftType& t, Config cfg, double mass_kg) {
  return t.config[index(cfg)].v_stall_cas_mps * std::sqrt(mass_kg / t.m_ref_kg);
}

double low_speed_buffet_mach(const AircraftType& t, double mass_kg, double p_Pa,
                             double load_factor) {
  const double k = t.k_buffet;
  const double c = t.clbo;
  if (k <= 0.0 || c <= 0.0) return kNaN;
  const double a = mass_kg * kG0_mps2 / (t.wing_area_m2 * p_Pa * (0.7 / load_factor));
  // f(M) = k M^3 - c M^2 + a: f(0) = a > 0, f falls to its minimum at M* = 2c/(3k) and rises
  // after it, so a positive root exists iff f(M*) <= 0 and the smallest lies in (0, M*].
  // In closed form (the trigonometric solution of the cubic, F. Vieta; R. W. D. Nickalls, Math.
  // Gazette 77, 1993): M = s + 2 s cos(phi/3 - 2 pi/3) with s = c/(3k) = M*/2 and
  // cos(phi) = 1 - 2x, x = a/(4 k s^3) = f's depth ratio. x > 1: no root. With
  // phi = 2 asin(sqrt(x)) and A = phi/3, M = 2 s sin(A/2) (sin(A/2) + sqrt(3) cos(A/2)): no
  // cancellation at small x, and one asin and one sincos instead of a Newton iteration.
  const double s = c / (3.0 * k);
  const double x = a / (4.0 * k * s * s * s);
  if (!(x <= 1.0)) return kNaN;
  const double half_a = std::asin(std::sqrt(x)) / 3.0;
  const double sh = std::sin(half_a), ch = std::cos(half_a);
  return 2.0 * s * sh * (sh + std::numbers::sqrt3 * ch);
}

double min_speed_cas_mps(const AircraftType& t, const GlobalParams& g, Config cfg, double mass_kg,
                         double h_m, double dT_K) {
  // The conditions matter only where the buffet limit applies: skip their cost below it.
  if (h_m < kBuffetFloor_m || t.engine_type == EngineType::piston)
    return min_speed_cas_mps(t, g, cfg, mass_kg, h_m, atmosphere::Conditions{});
  return min_speed_cas_mps(t, g, cfg, mass_kg, h_m, atmosphere::conditions(h_m, dT_K));
}

double min_speed_cas_mps(const AircraftType& t, const GlobalParams& g, Config cfg, double mass_kg,
                         double h_m, const atmosphere::Conditions& c) {
  const double coef = cfg == Config::takeoff ? g.c_v_min_to : g.c_v_min;
  const double v_min = coef * stall_speed_cas_mps(t, cfg, mass_kg);
  if (h_m < kBuffetFloor_m || t.engine_type == EngineType::piston) return v_min;
  const double m_buffet = low_speed_buffet_mach(t, mass_kg, c.p_Pa);
  if (std::isnan(m_buffet)) return v_min;
  return std::max(v_min, atmosphere::mach_to_cas(m_buffet, c));
}

double vmo_mmo_crossover_m(const AircraftType& t) {
  return atmosphere::crossover_altitude(t.vmo_cas_mps, t.mmo);
}

double max_speed_cas_mps(const AircraftType& t, double h_m, double dT_K) {
  if (h_m >= vmo_mmo_crossover_m(t)) return atmosphere::mach_to_cas(t.mmo, h_m, dT_K);
  return t.vmo_cas_mps;
}

double max_speed_cas_mps(const AircraftType& t, double h_m, const atmosphere::Conditions& c,
                         double crossover_m) {
  if (h_m >= crossover_m) return atmosphere::mach_to_cas(t.mmo, c);
  return t.vmo_cas_mps;
}

double max_altitude_m(const AircraftType& t, double mass_kg, double dT_K) {
  if (t.h_max_m == 0.0) return t.h_mo_m;
  const double gt = std::min(t.gt_m_per_K, 0.0);
  const double gw = std::max(t.gw_m_per_kg, 0.0);
  const double h = t.h_max_m + gt * std::max(dT_K - t.ctc[3], 0.0) + gw * (t.m_max_kg - mass_kg);
  return std::min(t.h_mo_m, h);
}

double reduced_climb_power(const AircraftType& t, const GlobalParams& g, double mass_kg, double h_m,
                           double dT_K) {
  if (h_m + kEps >= 0.8 * max_altitude_m(t, mass_kg, dT_K)) return 1.0;
  double c_red = g.c_red_jet;
  if (t.engine_type == EngineType::turboprop) c_red = g.c_red_turboprop;
  if (t.engine_type == EngineType::piston) c_red = g.c_red_piston;
  return 1.0 - c_red * (t.m_max_kg - mass_kg) / (t.m_max_kg - t.m_min_kg);
}

// --- total-energy model ----------------------------------------------------------------------
double energy_share_factor(SpeedHold hold, bool climbing, double h_m, double mach, double dT_K) {
  switch (hold) {
    case SpeedHold::tas:
      return 1.0;
    case SpeedHold::accelerating:
      return climbing ? 0.3 : 1.7;
    case SpeedHold::decelerating:
      return climbing ? 1.7 : 0.3;
    case SpeedHold::mach:
    case SpeedHold::cas:
      break;
  }
  const bool above_tropopause = h_m > kTropopause_m;
  const double temp_K = atmosphere::isa_temperature(h_m) + dT_K;
  // kappa R beta_T M^2 / (2 g0) (T - dT)/T with beta_T = -kLapse (temperature falls).
  const double lapse_term = above_tropopause ? 0.0
                                             : kKappa * kRAir_JpkgK * (-kLapse_Kpm) * mach * mach /
                                                   (2.0 * kG0_mps2) * (temp_K - dT_K) / temp_K;
  if (hold == SpeedHold::mach) return 1.0 / (1.0 + lapse_term);
  const double base = 1.0 + 0.5 * (kKappa - 1.0) * mach * mach;
  const double cas_term = std::pow(base, -1.0 / (kKappa - 1.0)) * (std::pow(base, 1.0 / kMu) - 1.0);
  return 1.0 / (1.0 + lapse_term + cas_term);
}

double total_energy_rocd_mps(double thrust_N, double drag_N, double tas_mps, double mass_kg,
                             double esf, double h_m, double dT_K, double c_pow_red) {
  const double temp_K = atmosphere::isa_temperature(h_m) + dT_K;
  return (temp_K - dT_K) / temp_K * (thrust_N - drag_N) * tas_mps * esf * c_pow_red /
         (mass_kg * kG0_mps2);
}

// --- speed schedules -------------------------------------------------------------------------
ScheduledSpeed climb_speed(const AircraftType& t, const GlobalParams& g, double h_m, double mass_kg,
                           double dT_K) {
  const ProcedureSpeeds& p = procedure(t);
  const double v1 = std::min(p.v_cl1_cas_mps, kt_to_mps(250.0));
  const double v_to = g.c_v_min * stall_speed_cas_mps(t, Config::takeoff, mass_kg);
  const auto& inc = g.v_cl_inc_mps;
  double cas = 0.0;
  if (t.engine_type == EngineType::jet) {
    std::array<double, 6> v{
        v1, v_to + inc[4], v_to + inc[3], v_to + inc[2], v_to + inc[1], v_to + inc[0]};
    cap_descending(v);
    if (h_m < ft(1500)) {
      cas = v[5];
    } else if (h_m < ft(3000)) {
      cas = v[4];
    } else if (h_m < ft(4000)) {
      cas = v[3];
    } else if (h_m < ft(5000)) {
      cas = v[2];
    } else if (h_m < ft(6000)) {
      cas = v[1];
    } else if (h_m < ft(10000)) {
      cas = v[0];
    } else {
      cas = p.v_cl2_cas_mps;
    }
  } else {
    std::array<double, 4> v{v1, v_to + inc[7], v_to + inc[6], v_to + inc[5]};
    cap_descending(v);
    if (h_m < ft(500)) {
      cas = v[3];
    } else if (h_m < ft(1000)) {
      cas = v[2];
    } else if (h_m < ft(1500)) {
      cas = v[1];
    } else if (h_m < ft(10000)) {
      cas = v[0];
    } else {
      cas = p.v_cl2_cas_mps;
    }
  }
  if (h_m < ft(10000)) return {cas, p.m_cl, false};
  // The crossover only where it can govern (a pow and a log: not for every step below it).
  return mach_or_cas(h_m, dT_K, cas, p.m_cl,
                     atmosphere::crossover_altitude(p.v_cl2_cas_mps, p.m_cl));
}

ScheduledSpeed cruise_speed(const AircraftType& t, double h_m, double /*mass_kg*/, double dT_K) {
  const ProcedureSpeeds& p = procedure(t);
  const bool jet = t.engine_type == EngineType::jet;
  double cas = 0.0;
  if (h_m < ft(3000)) {
    cas = std::min(p.v_cr1_cas_mps, kt_to_mps(jet ? 170.0 : 150.0));
  } else if (h_m < ft(6000)) {
    cas = std::min(p.v_cr1_cas_mps, kt_to_mps(jet ? 220.0 : 180.0));
  } else if (h_m < ft(jet ? 14000 : 10000)) {
    cas = std::min(p.v_cr1_cas_mps, kt_to_mps(250.0));
  } else {
    return mach_or_cas(h_m, dT_K, p.v_cr2_cas_mps, p.m_cr,
                       atmosphere::crossover_altitude(p.v_cr2_cas_mps, p.m_cr));
  }
  return {cas, p.m_cr, false};
}

ScheduledSpeed descent_speed(const AircraftType& t, const GlobalParams& g, double h_m,
                             double mass_kg, double dT_K) {
  const ProcedureSpeeds& p = procedure(t);
  const double v_ld = g.c_v_min * stall_speed_cas_mps(t, Config::landing, mass_kg);
  const auto& inc = g.v_des_inc_mps;
  double cas = 0.0;
  if (h_m >= ft(10000))
    return mach_or_cas(h_m, dT_K, p.v_des2_cas_mps, p.m_des,
                       atmosphere::crossover_altitude(p.v_des2_cas_mps, p.m_des));
  if (t.engine_type != EngineType::piston) {
    std::array<double, 5> v{std::min(p.v_des1_cas_mps, kt_to_mps(220.0)), v_ld + inc[3],
                            v_ld + inc[2], v_ld + inc[1], v_ld + inc[0]};
    cap_descending(v);
    if (h_m < ft(1000)) {
      cas = v[4];
    } else if (h_m < ft(1500)) {
      cas = v[3];
    } else if (h_m < ft(2000)) {
      cas = v[2];
    } else if (h_m < ft(3000)) {
      cas = v[1];
    } else if (h_m < ft(6000)) {
      cas = v[0];
    } else {
      cas = std::min(p.v_des1_cas_mps, kt_to_mps(250.0));
    }
  } else {
    std::array<double, 4> v{p.v_des1_cas_mps, v_ld + inc[6], v_ld + inc[5], v_ld + inc[4]};
    cap_descending(v);
    if (h_m < ft(500)) {
      cas = v[3];
    } else if (h_m < ft(1000)) {
      cas = v[2];
    } else if (h_m < ft(1500)) {
      cas = v[1];
    } else {
      cas = v[0];
    }
  }
  return {cas, p.m_des, false};
}

// --- configuration ---------------------------------------------------------------------------
Config climb_config(const GlobalParams& g, double h_agl_m) {
  if (h_agl_m <= g.h_max_to_m) return Config::takeoff;
  if (h_agl_m <= g.h_max_ic_m) return Config::initial_climb;
  return Config::clean;
}

Config descent_config(const AircraftType& t, const GlobalParams& g, double h_m, double cas_mps,
                      double mass_kg, double dT_K, double h_runway_m) {
  const double h_agl = h_m - h_runway_m;
  const double v_margin = kt_to_mps(10.0);
  const double vmin_cr = min_speed_cas_mps(t, g, Config::clean, mass_kg, h_m, dT_K);
  const double vmin_ap = min_speed_cas_mps(t, g, Config::approach, mass_kg, h_m, dT_K);
  if (h_agl + kEps < g.h_max_ld_m && cas_mps + kEps < vmin_ap + v_margin) return Config::landing;
  const bool slow_for_clean = cas_mps - kEps < vmin_cr + v_margin;
  if (slow_for_clean && h_agl + kEps < g.h_max_app_m) return Config::approach;
  return Config::clean;
}

}  // namespace tgf::perf
