#include "adm/dynamics/integrator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Core>

#include "adm/atmosphere.h"
#include "adm/dynamics/equations_of_motion.h"
#include "adm/dynamics/limits.h"
#include "core/earth.h"
#include "core/error.h"
#include "adm/performance/performance.h"
#include "core/units.h"

namespace tgf::dynamics {

namespace {

inline constexpr double kMaxDt_s = 10.0;

// Checks what the step relies on (dt and the wing area) before any member is built.
double validated_dt(const perf::AircraftType& type, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= kMaxDt_s)) {
    throw Error("integrator for type '" + type.code + "': dt = " + std::to_string(dt_s) +
                " s, must be in (0, 10] s");
  }
  if (!(std::isfinite(type.wing_area_m2) && type.wing_area_m2 > 0.0)) {
    throw Error("integrator for type '" + type.code + "': wing_area_m2 = " +
                std::to_string(type.wing_area_m2) + ", must be finite and > 0");
  }
  return dt_s;
}

RollModel validated_roll(const perf::AircraftType& type, double dt_s) {
  try {
    return RollModel(type.roll_omega_n_radps, type.roll_zeta, dt_s);
  } catch (const Error& e) {
    throw Error("type '" + type.code +
                "' (roll_omega_n_radps = " + std::to_string(type.roll_omega_n_radps) +
                ", roll_zeta = " + std::to_string(type.roll_zeta) + "): " + e.what());
  }
}

bool finite(const AircraftState& x) {
  return std::isfinite(x.tas_mps) && std::isfinite(x.gamma_rad) && std::isfinite(x.psi_rad) &&
         std::isfinite(x.p_radps) && std::isfinite(x.phi_rad) &&
         std::isfinite(x.position.lat_rad) && std::isfinite(x.position.lon_rad) &&
         std::isfinite(x.position.h_m) && std::isfinite(x.mass_kg);
}

}  // namespace

Integrator::Integrator(const perf::AircraftType& type, double dt_s)
    : type_(&type), dt_s_(validated_dt(type, dt_s)), roll_(validated_roll(type, dt_s)) {}

StepStatus Integrator::step(const Environment& env, const Controls& u,
                            AircraftState& x) const noexcept {
  return step(env, u, x, atmosphere::conditions(x.position.h_m, env.dT_K));
}

StepStatus Integrator::step(const Environment& env, const Controls& u, AircraftState& x,
                            const atmosphere::Conditions& air) const noexcept {
  const perf::AircraftType& type = *type_;
  const double dt = dt_s_;
  AircraftState n = x;

  // 1. Step-start environment and inputs.
  const double h_m = x.position.h_m;
  const WindSample wind = env.wind_at(h_m);
  const AeroInputs aero{
      u.thrust_N, u.cl,
      perf::drag_coefficient(type, u.config, u.cl, u.gear_down, u.spoiler_fraction), air.rho_kgpm3,
      type.wing_area_m2};
  const double fuel_kgps =
      perf::fuel_flow_kgps(type, u.thrust_mode, u.config, u.thrust_N, x.tas_mps, h_m);

  // 2-3. Heun on (V, gamma, psi) with the inputs above and phi(k), m(k) held: heun_step's
  // arithmetic (2.144)-(2.146) written out, so that phi's sine and cosine are taken once, stage
  // 0 shares those of gamma(k) and psi(k) with the ground velocity of step 5, and psi's are
  // taken only when there is a shear to resolve (the same bits as flight_path_rates(AeroInputs)).
  const double sin_phi = std::sin(x.phi_rad), cos_phi = std::cos(x.phi_rad);
  const double sin_gamma0 = std::sin(x.gamma_rad), cos_gamma0 = std::cos(x.gamma_rad);
  const double sin_psi0 = std::sin(x.psi_rad), cos_psi0 = std::cos(x.psi_rad);
  const bool sheared = wind.dnorth_dh_ps != 0.0 || wind.deast_dh_ps != 0.0;
  const auto path_rates = [&](const Eigen::Vector3d& s, double sin_gamma, double cos_gamma,
                         double sin_psi, double cos_psi) {
    const GradientFactors w =
        sheared ? gradient_factors(sin_psi, cos_psi, wind.dnorth_dh_ps, wind.deast_dh_ps)
                : GradientFactors{};
    const FlightPathRates r =
        flight_path_rates(FlightPath{s[0], s[1], s[2]}, PathTrig{sin_gamma, cos_gamma, sin_phi, cos_phi},
                          x.mass_kg, airframe_forces(s[0], aero), w);
    return Eigen::Vector3d(r.tas_dot_mps2, r.gamma_dot_radps, r.psi_dot_radps);
  };
  const Eigen::Vector3d x0(x.tas_mps, x.gamma_rad, x.psi_rad);
  const Eigen::Vector3d k0 = dt * path_rates(x0, sin_gamma0, cos_gamma0, sin_psi0, cos_psi0);
  const Eigen::Vector3d s1 = x0 + k0;
  const Eigen::Vector3d k1 =
      dt * path_rates(s1, std::sin(s1[1]), std::cos(s1[1]), sheared ? std::sin(s1[2]) : 0.0,
                 sheared ? std::cos(s1[2]) : 1.0);
  const Eigen::Vector3d x1 = x0 + 0.5 * (k0 + k1);

  // 4. Exact roll update.
  roll_.step(n.p_radps, n.phi_rad, u.phi_des_rad);

  // 5. Euler on position and mass with step-start values (2.147), rates (2.114).
  const GroundVelocity v =
      ground_velocity(x.tas_mps, sin_gamma0, cos_gamma0, sin_psi0, cos_psi0, wind);
  const earth::GeodeticRates rates = earth::geodetic_rates(x.position, v.north_mps, v.east_mps);
  n.position.lat_rad = x.position.lat_rad + dt * rates.lat_rate_radps;
  n.position.lon_rad = x.position.lon_rad + dt * rates.lon_rate_radps;
  n.position.h_m = h_m + dt * v.up_mps;
  const double mass_floor_kg =
      std::min(x.mass_kg, type.m_min_kg > 0.0 ? type.m_min_kg : limits::kMinMassFallback_kg);
  n.mass_kg = std::max(x.mass_kg - dt * fuel_kgps, mass_floor_kg);

  // 6. Limits and wraps.
  n.tas_mps = std::max(x1[0], 0.0);
  n.gamma_rad = std::clamp(x1[1], -limits::kMaxAbsGamma_rad, limits::kMaxAbsGamma_rad);
  double psi = x1[2];
  constexpr double half_pi = 0.5 * std::numbers::pi;
  if (n.position.lat_rad > half_pi || n.position.lat_rad < -half_pi) {
    // Over the pole: reflect the latitude, continue on the opposite meridian, heading reversed.
    const double pole = n.position.lat_rad > 0.0 ? half_pi : -half_pi;
    n.position.lat_rad = 2.0 * pole - n.position.lat_rad;
    n.position.lon_rad += std::numbers::pi;
    psi += std::numbers::pi;
  }
  n.psi_rad = units::wrap_2pi(psi);
  n.position.lon_rad = units::wrap_pi(n.position.lon_rad);

  if (!finite(n)) return StepStatus::non_finite;
  x = n;
  return StepStatus::ok;
}

}  // namespace tgf::dynamics
