// Landing regions 9-11.  Seed 5.2.3 (5.53)-(5.55), 10.1.6; L§8.4.
#include "adm/control/landing.h"

#include <algorithm>
#include <cmath>

#include "adm/control/control_constants.h"
#include "adm/control/terminal_constants.h"

namespace tgf::control {

using namespace terminal;

double glide_slope_altitude_m(double d_m, double gs, double tch_m, double elev_m) {
  return elev_m + tch_m + d_m * std::tan(gs);
}

double glide_slope_rate_mps(double h_gs_m, double h_m, double vg_mps, double gs) {
  return capture::kKhNominal_per_s * (h_gs_m - h_m) - vg_mps * std::tan(gs);
}

double flare_rate_mps(double height_m) {
  const double H = std::clamp(units::m_to_ft(height_m), 0.0, units::m_to_ft(kFlareHeight_m));
  return units::ft_to_m(kFlareC2_per_ft_s * H * H - kFlareC1_per_s * H - kFlareC0_ft_s);
}

double flare_rate_mps(double height_m, double hf_m, double r_gs_mps, double c0) {
  const double u = hf_m > 0.0 ? std::clamp(height_m / hf_m, 0.0, 1.0) : 0.0;
  return -(c0 + (std::max(r_gs_mps, c0) - c0) * (2.0 * u - u * u));
}

namespace {
// G(rho) = int_0^1 du / (rho + (1 - rho)(2u - u^2)) = atanh(a) / a, a = sqrt(1 - rho).
double flare_stretch(double vg_mps, double gs) {
  const double r = std::max(0.0, vg_mps) * std::tan(gs);
  const double rho = std::clamp(kFlareTouchdownRate_mps / std::max(r, 1e-9), 1e-6, 1.0);
  const double a = std::sqrt(1.0 - rho);
  return a < 1e-6 ? 1.0 : std::atanh(a) / a;
}
}  // namespace

double flare_height_m(double vg_mps, double gs, double tch_m) {
  const double gpip = tch_m / std::tan(gs);
  const double fl = std::max(kTouchdownAim_m - gpip, kMinFlareFloat_m);
  const double stretch = flare_stretch(vg_mps, gs) - 1.0;
  if (stretch <= 0.0) return kMinFlareHeight_m;
  return std::clamp(fl * std::tan(gs) / stretch, kMinFlareHeight_m, kFlareHeight_m);
}

double flare_touchdown_distance_m(double vg_mps, double gs, double tch_m, double hf_m) {
  return (tch_m + hf_m * (flare_stretch(vg_mps, gs) - 1.0)) / std::tan(gs);
}

double landing_speed_cas_mps(const perf::AircraftType& t, const perf::GlobalParams& g,
                             double mass_kg) {
  return g.c_v_min * perf::stall_speed_cas_mps(t, perf::Config::landing, mass_kg);
}

bool rollout_finished(double cas_mps, double v_ld_cas_mps) {
  return cas_mps <= v_ld_cas_mps - kRolloutEndMargin_mps;
}

double brake_force_N(double mass_kg) {
  return kBrakeWeightShare * mass_kg * units::kG0_mps2;
}

}  // namespace tgf::control
