// Magnetic <-> true conversion (adm/navigation/magnetic.h), against hand values.

#include <gtest/gtest.h>

#include "adm/navigation/magnetic.h"
#include "adm/navigation/nav_database.h"
#include "core/units.h"

namespace tgf {
namespace {

// Magnetic <-> true (item 5): true = magnetic + variation (+ east), wrapped to [0, 360).
TEST(Magnetic, ConversionsBothWaysAndWrap) {
  using nav::magnetic_to_true_rad;
  using nav::true_to_magnetic_rad;
  const double d = units::deg_to_rad(1.0);
  EXPECT_NEAR(magnetic_to_true_rad(90 * d, -13 * d), 77 * d, 1e-12);
  EXPECT_NEAR(magnetic_to_true_rad(5 * d, -13 * d), 352 * d, 1e-12);
  EXPECT_NEAR(magnetic_to_true_rad(355 * d, 10 * d), 5 * d, 1e-12);
  EXPECT_NEAR(true_to_magnetic_rad(77 * d, -13 * d), 90 * d, 1e-12);
  EXPECT_NEAR(true_to_magnetic_rad(5 * d, 10 * d), 355 * d, 1e-12);
  for (double a = 0; a < 360; a += 17)
    EXPECT_NEAR(true_to_magnetic_rad(magnetic_to_true_rad(a * d, 7.5 * d), 7.5 * d), a * d, 1e-12);
}

// The variation at a position: the nearest navaid or airport within 300 nm (distances on the
// WGS-84 geodesic: 40.5N 73.5W to 40.5N 70.0W is 160 nm, to 52N 4E thousands).
TEST(Magnetic, VariationOfTheNearestStationWithinRange) {
  nav::NavDatabase db;
  db.load_yaml(R"(
navaids:
  - {id: AAA, type: "VOR/DME", lat: 40.5, lon: -73.5, mag_var_deg: -13}
  - {id: BBB, type: "VOR/DME", lat: 40.5, lon: -70.0, mag_var_deg: -15}
airports:
  - {id: KCCC, lat: 41.5, lon: -73.5, mag_var_deg: -12, runways: []}
  - {id: KDDD, lat: 40.5, lon: -73.45, runways: []}
)",
               "t.yaml");
  const double d = units::deg_to_rad(1.0);
  const auto at = [&](double lat, double lon) {
    return nav::variation_at(db, {lat * d, lon * d});
  };
  EXPECT_NEAR(*at(40.5, -73.4), -13 * d, 1e-12);  // KDDD is nearer but gives no variation
  EXPECT_NEAR(*at(40.5, -70.5), -15 * d, 1e-12);
  EXPECT_NEAR(*at(41.4, -73.5), -12 * d, 1e-12);  // the airport is nearer than AAA
  EXPECT_FALSE(at(52.0, 4.0).has_value());       // nothing within 300 nm
  EXPECT_FALSE(nav::variation_at(nav::NavDatabase{}, {0.7, -1.2}).has_value());
}

}  // namespace
}  // namespace tgf
