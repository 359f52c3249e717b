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

double flare_start_height_m(double vg_mps, double gs) {
  // c2 H^2 - c1 H - c0 = -r (ft/s): the lower root, when it lies below 100 ft.
  const double r = units::m_to_ft(std::max(0.0, vg_mps) * std::tan(gs));
  const double disc = kFlareC1_per_s * kFlareC1_per_s - 4.0 * kFlareC2_per_ft_s * (r - kFlareC0_ft_s);
  const double h100 = units::m_to_ft(kFlareHeight_m);
  if (disc <= 0.0) return kFlareHeight_m;
  const double h = (kFlareC1_per_s - std::sqrt(disc)) / (2.0 * kFlareC2_per_ft_s);
  return units::ft_to_m(std::clamp(h, 0.0, h100));
}

double flare_rate_scale(double vg_mps, double gs) {
  const double r = std::max(0.0, vg_mps) * std::tan(gs);
  return std::max(1.0, r / -flare_rate_mps(kFlareHeight_m));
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
