// A departure end to end: a real tgf-server creates "CRE DAL12 B738 KJFK/22R" on its control
// socket, is cleared "TAKEOFF DAL12", and its DIS track is decoded (GeographicLib geocentric
// reverse, never tgf's own conversion). The runway is config/navdata/new_york.yaml's KJFK 22R
// (threshold 40.65035 N 73.76306 W, 13 ft, true course 211.1 deg). On the wire (SISO-REF-010
// air platform appearance, reference/dis.md 2.2): bit 25 landing gear extended and bit 31 weight
// on wheels while on the runway, both clear once the gear is up; the height rises from the
// runway's. Bad input (unknown airport or runway, TAKEOFF of an airborne aircraft) is a clear
// ERR that changes nothing.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <GeographicLib/Rhumb.hpp>

#include <cmath>
#include <string>

#include "core/units.h"
#include "dis/appearance.h"
#include "server_process_support.h"

namespace tgf::itest {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kThrLat = 40.65035, kThrLon = -73.76306, kElevFt = 13.0, kCourseDeg = 211.1;

bool gear_down(const EntityView& v) {
  return (v.pdu.appearance & dis::appearance_bit::kLandingGearExtended) != 0;
}
bool on_wheels(const EntityView& v) {
  return (v.pdu.appearance & dis::appearance_bit::kWeightOnWheels) != 0;
}

TEST(Departure, CreatedOnTheRunwayTakesOffAndClimbsAwayOnTheWire) {
  ServerRig rig(rig_at(20));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  auto& c = *rig.control;

  EXPECT_THAT(c.request("CRE DAL12 B738 KXXX/22R"), StartsWith("ERR UNKNOWN_WAYPOINT no airport KXXX"));
  EXPECT_THAT(c.request("CRE DAL12 B738 KJFK/99"), StartsWith("ERR UNKNOWN_WAYPOINT KJFK has no runway 99"));
  EXPECT_THAT(c.request("LIST"), StartsWith("OK 0 aircraft"));
  ASSERT_THAT(c.request("CRE DAL12 B738 KJFK/22R"), StartsWith("OK DAL12 created"));
  ASSERT_THAT(c.request("CRE AIR1 A320 40.9 -73.2 90 FL200 280"), StartsWith("OK"));
  EXPECT_THAT(c.request("TAKEOFF AIR1"), StartsWith("ERR REJECTED AIR1 is not parked on a runway"));
  EXPECT_THAT(c.request("POS AIR1"), HasSubstr(" sel_alt 20000 ft "));  // nothing changed
  EXPECT_THAT(c.request("POS AIR1"), HasSubstr(" phase airborne "));
  EXPECT_THAT(c.request("POS DAL12"), HasSubstr(" phase parked config TO gear down"));

  // Parked: on the threshold, at the runway elevation, gear down, weight on wheels, at rest.
  ASSERT_TRUE(eventually([&] { return rig.dis.count("DAL12") > 0; }));
  const auto parked = *rig.dis.latest("DAL12");
  const GeographicLib::Rhumb& rh = GeographicLib::Rhumb::WGS84();
  double s12 = 0, azi = 0;
  rh.Inverse(kThrLat, kThrLon, parked.lat_deg, parked.lon_deg, s12, azi);
  EXPECT_LT(s12, 1.0);
  EXPECT_NEAR(parked.h_m, units::ft_to_m(kElevFt), 0.05);
  EXPECT_NEAR(parked.heading_deg, kCourseDeg, 0.01);
  EXPECT_TRUE(gear_down(parked));
  EXPECT_TRUE(on_wheels(parked));
  EXPECT_NEAR(parked.ground_speed_mps(), 0.0, 1e-3);

  ASSERT_THAT(c.request("TAKEOFF DAL12 8000"),
              StartsWith("OK DAL12 cleared for take-off runway KJFK/22R, climb to 8000 ft"));
  EXPECT_THAT(c.request("TAKEOFF DAL12"), StartsWith("ERR REJECTED DAL12 is not parked"));

  // The roll is on the runway (heading on the course, height the runway's) with the gear down.
  ASSERT_TRUE(eventually([&] {
    const auto v = rig.dis.latest("DAL12");
    return v && v->ground_speed_mps() > 30.0;
  }));
  const auto rolling = *rig.dis.latest("DAL12");
  EXPECT_TRUE(gear_down(rolling));
  EXPECT_TRUE(on_wheels(rolling));
  EXPECT_NEAR(rolling.h_m, units::ft_to_m(kElevFt), 0.05);
  EXPECT_NEAR(angle_diff_deg(rolling.track_deg(), kCourseDeg), 0.0, 0.5);

  // Gear up (400 ft above the runway): both bits clear, and the height keeps rising.
  ASSERT_TRUE(eventually([&] {
    const auto v = rig.dis.latest("DAL12");
    return v && !gear_down(*v);
  })) << c.request("POS DAL12");
  const auto gear_up = *rig.dis.latest("DAL12");
  EXPECT_FALSE(on_wheels(gear_up));
  EXPECT_GT(gear_up.h_m, units::ft_to_m(400.0) - 15.0);
  ASSERT_TRUE(eventually([&] {
    const auto v = rig.dis.latest("DAL12");
    return v && v->h_m > units::ft_to_m(2000.0);
  })) << c.request("POS DAL12");
  // Every ESPDU after lift-off is higher than the runway, and the wheels left it once.
  int wheel_changes = 0;
  bool prev = true;
  for (const auto& v : rig.dis.history("DAL12")) {
    if (on_wheels(v) != prev) ++wheel_changes;
    prev = on_wheels(v);
    if (!on_wheels(v)) {
      EXPECT_GT(v.h_m, units::ft_to_m(kElevFt) - 0.05);
    }
  }
  EXPECT_EQ(wheel_changes, 1);
  EXPECT_THAT(c.request("POS DAL12"), HasSubstr(" phase airborne "));
  EXPECT_EQ(rig.dis.decode_errors(), 0u);
}

}  // namespace
}  // namespace tgf::itest
