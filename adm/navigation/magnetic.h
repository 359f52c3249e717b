#pragma once
/// Magnetic <-> true for headings, courses and radials: true = magnetic + variation, the
/// variation (declination) + east, as the nav data give it (mag_var_deg of a navaid or an
/// airport; nav_database.h).                       Seed 8.1 (CF), 8.3.4; digest gap G9; issue 11/5.
/// ATC headings, VOR radials and published holding courses are magnetic; tgf flies true
/// ("Headings true" inside), so the edges convert with these. Units: [rad], results in [0, 2 pi).
/// variation_at(): the variation a pseudo-pilot reads off the chart at a position: that of the
/// nearest navaid or airport of the nav data within kVariationRange_m that gives one (the data
/// read an absent mag_var_deg as 0, so a zero variation does not count); none (true = magnetic)
/// when no such station is that near. [PROPOSED: the nav data carry station declinations, not a field model
/// such as the WMM; 300 nm is about an en-route chart's extent, over which the declination of
/// the data's region changes by a few degrees at most.]
/// Tests: tests/adm/magnetic_test.cpp.

#include <optional>

#include "adm/navigation/geodesy.h"
#include "core/units.h"

namespace tgf::nav {

class NavDatabase;

inline double magnetic_to_true_rad(double magnetic_rad, double variation_rad) {
  return units::wrap_2pi(magnetic_rad + variation_rad);
}
inline double true_to_magnetic_rad(double true_rad, double variation_rad) {
  return units::wrap_2pi(true_rad - variation_rad);
}

inline constexpr double kVariationRange_m = 300 * units::kNm_m;

/// The variation of the nearest navaid or airport within kVariationRange_m of p [rad], or
/// nullopt when there is none that near.
std::optional<double> variation_at(const NavDatabase& db, const LatLon& p);

}  // namespace tgf::nav
