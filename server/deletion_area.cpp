#include "server/deletion_area.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tgf::server {

bool DeletionArea::contains(const nav::LatLon& p, double h_m) const noexcept {
  if (top_m && h_m > *top_m) return false;
  if (bottom_m && h_m < *bottom_m) return false;
  if (shape == Shape::circle)
    return nav::geodesic_inverse({lat1_rad, lon1_rad}, p).s_m <= radius_m;
  const double lat_lo = std::min(lat1_rad, lat2_rad), lat_hi = std::max(lat1_rad, lat2_rad);
  if (p.lat_rad < lat_lo || p.lat_rad > lat_hi) return false;
  // Longitudes as BlueSky's box: from the smaller to the larger (no antimeridian wrap).
  const double lon_lo = std::min(lon1_rad, lon2_rad), lon_hi = std::max(lon1_rad, lon2_rad);
  return p.lon_rad >= lon_lo && p.lon_rad <= lon_hi;
}

}  // namespace tgf::server
