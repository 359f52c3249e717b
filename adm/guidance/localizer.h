#pragma once
/// The ILS localizer of a runway as guidance flies it: the final approach course (the runway's
/// true landing course through its threshold), the antenna, the coverage volume, and the route
/// leg that flies it (a CF leg to the AIRPORT/RWY threshold on the runway course).
///                       Seed 9.3 (localizer error, [9:1.24]), 10.2.2.2 (30 deg intercept), 11.3.
///
/// Coverage [PROPOSED, the seed gives none; the brief's reading of the ICAO Annex 10 service
/// volume scaled to the 18 nm range of the error model]: within +-35 deg of the inbound course
/// out to 10 nm from the antenna, within +-10 deg out to 18 nm; angles and ranges are taken at the
/// antenna (the far end of the runway, threshold + runway length along the course).
/// Outside the coverage the aircraft navigates on its en-route source; inside it (and on the
/// localizer leg) RouteGuidance uses the ILS localizer error model (adm/navigation/ils_error.h).
/// Lookups never throw; building the leg throws tgf::Error only on a non-finite course.
/// Units: SI, [rad] true. Tests: tests/adm/localizer_test.cpp.

#include <optional>
#include <string>
#include <string_view>

#include "adm/guidance/lateral/route.h"
#include "adm/navigation/geodesy.h"
#include "core/units.h"

namespace tgf::nav {
class NavDatabase;
}

namespace tgf::guidance {

/// [PROPOSED] coverage volume of every localizer (one named block, see the card).
struct LocalizerCoverage {
  double wide_half_angle_rad = units::deg_to_rad(35.0);
  double wide_range_m = units::nm_to_m(10.0);
  double narrow_half_angle_rad = units::deg_to_rad(10.0);
  double narrow_range_m = units::nm_to_m(18.0);
};

struct Localizer {
  std::string key;  ///< "KJFK/04L": the threshold's waypoint id, also the beam-profile seed
  nav::LatLon threshold;
  double course_rad = 0;  ///< inbound (landing) true course
  double length_m = 0;    ///< runway length: the antenna is this far beyond the threshold
  double elev_m = 0;      ///< threshold elevation
  nav::LatLon antenna;    ///< computed by make_localizer
  /// The runway's glide slope (nav data gs_angle_deg, tch_ft; ICAO defaults 3 deg, 50 ft) and
  /// whether the runway end has an ILS at all (nav data `ils: false`: no approach to it).
  double gs_angle_rad = units::deg_to_rad(3.0);
  double tch_m = units::ft_to_m(50.0);
  bool ils = true;

  /// Angle off the inbound course seen from the antenna [rad, 0..pi] and range from it [m].
  struct Polar {
    double off_course_rad, range_m;
  };
  Polar polar(const nav::LatLon& p) const noexcept;
  bool in_coverage(const nav::LatLon& p, const LocalizerCoverage& c = {}) const noexcept;
  /// The localizer leg: CF to the threshold (fly-over) on the inbound course.
  Leg leg() const;
};

Localizer make_localizer(std::string key, const nav::LatLon& threshold, double course_rad,
                         double length_m, double elev_m = 0);
/// The localizer of an "AIRPORT/RWY" id of the database, or nullopt (not a runway).
std::optional<Localizer> find_localizer(const nav::NavDatabase& db, std::string_view id);
/// A route that ends at a runway threshold flies the localizer: its last leg becomes the CF on
/// the runway course (the seed's FAF -> localizer segment). Returns the route unchanged when
/// its last fix is not `loc`'s threshold.
Route end_on_localizer(const Route& r, const Localizer& loc);

}  // namespace tgf::guidance
