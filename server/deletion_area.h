#pragma once
/// DeletionArea: BlueSky's deletion area (its area plugin, bluesky/plugins/area.py, read, not
/// copied): a lat/lon box or a circle, optionally between a bottom and a top altitude. An aircraft
/// that was inside at one check and is outside at the next is deleted (as DEL deletes it: a
/// final, deactivated PDU); one that never was inside is left alone. BlueSky checks once a
/// simulated second; so does tgf (Simulation, between ticks). Tested in
/// tests/server/area_commands_test.cpp.

#include <optional>

#include "adm/navigation/geodesy.h"

namespace tgf::server {

struct DeletionArea {
  enum class Shape { box, circle };
  Shape shape = Shape::box;
  // box: the corners as given (either order); circle: the centre and radius.
  double lat1_rad = 0.0, lon1_rad = 0.0, lat2_rad = 0.0, lon2_rad = 0.0;
  double radius_m = 0.0;
  std::optional<double> top_m, bottom_m;  ///< none: no limit

  /// True when (lat, lon, h) is inside (the boundary counts as inside).
  bool contains(const nav::LatLon& p, double h_m) const noexcept;
};

/// The interval the deletion area is checked at [s]: BlueSky's area plugin's update interval.
inline constexpr double kDeletionAreaInterval_s = 1.0;

}  // namespace tgf::server
