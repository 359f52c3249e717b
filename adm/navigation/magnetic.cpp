#include "adm/navigation/magnetic.h"

#include "adm/navigation/nav_database.h"

namespace tgf::nav {

std::optional<double> variation_at(const NavDatabase& db, const LatLon& p) {
  double best_m = kVariationRange_m;
  std::optional<double> var;
  const auto consider = [&](const LatLon& at, double v) {
    const double s = geodesic_inverse(p, at).s_m;
    if (s <= best_m) {
      best_m = s;
      var = v;
    }
  };
  // A station without mag_var_deg reads 0 in the data: only a non-zero variation counts.
  for (const auto& [id, n] : db.navaids())
    if (n.mag_var_rad != 0.0) consider(n.pos, n.mag_var_rad);
  for (const auto& [id, a] : db.airports())
    if (a.mag_var_rad != 0.0) consider(a.ref, a.mag_var_rad);
  return var;
}

}  // namespace tgf::nav
