// BlueSky's SYN forms and MCRE as the CRE lines they make (server/bluesky_traffic_generators.h),
// checked against the geometry synthetic.py and traffic.py describe.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "core/units.h"
#include "server/bluesky_traffic_generators.h"

namespace tgf::server {
namespace {

// The CRE fields: acid, type, lat, lon, hdg, alt, spd.
std::vector<std::string> fields(const std::string& cre) {
  EXPECT_EQ(cre.rfind("CRE ", 0), 0u) << cre;
  std::vector<std::string> f;
  std::string rest = cre.substr(4);
  for (std::size_t c = rest.find(','); ; c = rest.find(',')) {
    f.push_back(rest.substr(0, c));
    if (c == std::string::npos) break;
    rest = rest.substr(c + 1);
  }
  EXPECT_EQ(f.size(), 7u) << cre;
  f.resize(7);
  return f;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// TAKEOVER 3: OT50, OT100, OT150 (m/s) placed west of 0E so that each reaches it after 5 min.
TEST(BlueSkyTrafficGenerators, TakeoverAircraftMeetAfterFiveMinutes) {
  ScenarioRandom random(1);
  const GeneratedTraffic g = generate_bluesky_traffic("SYN TAKEOVER 3", random);
  ASSERT_TRUE(g.handled);
  EXPECT_TRUE(g.reset);
  ASSERT_EQ(g.commands.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const auto f = fields(g.commands[static_cast<std::size_t>(i)]);
    const double v = 50.0 * (i + 1);
    EXPECT_EQ(f[0], "OT" + std::to_string(50 * (i + 1)));
    EXPECT_NEAR(num(f[4]), 90.0, 1e-9);
    EXPECT_NEAR(num(f[6]), units::mps_to_kt(v), 0.01);
    EXPECT_NEAR(-num(f[3]) * 111319.0 / v, 300.0, 0.01);  // seconds to 0E
  }
}

// MATRIX 2: two aircraft from each side, all heading across the centre.
TEST(BlueSkyTrafficGenerators, MatrixComesFromFourSides) {
  ScenarioRandom random(1);
  const GeneratedTraffic g = generate_bluesky_traffic("SYN,MATRIX,2", random);
  ASSERT_EQ(g.commands.size(), 8u);
  for (const std::string& c : g.commands) {
    const auto f = fields(c);
    const double lat = num(f[2]), lon = num(f[3]), hdg = num(f[4]);
    // The heading points from the aircraft's side towards the other side.
    const double bearing = std::fmod(units::rad_to_deg(std::atan2(-lon, -lat)) + 360.0, 360.0);
    const double side = std::abs(lat) > std::abs(lon) ? (lat > 0 ? 180.0 : 0.0)
                                                      : (lon > 0 ? 270.0 : 90.0);
    EXPECT_NEAR(hdg, side, 1e-9) << c;
    EXPECT_LT(std::abs(std::remainder(bearing - hdg, 360.0)), 10.0) << c;
  }
}

TEST(BlueSkyTrafficGenerators, UnmappedFormsAndBadCountsAreErrors) {
  ScenarioRandom random(1);
  EXPECT_NE(generate_bluesky_traffic("SYN SPHERE 4", random).error.find("not mapped"),
            std::string::npos);
  EXPECT_NE(generate_bluesky_traffic("SYN SUPER", random).error.find("count"), std::string::npos);
  EXPECT_NE(generate_bluesky_traffic("MCRE 0", random).error.find("count"), std::string::npos);
  EXPECT_NE(generate_bluesky_traffic("MCRE lots", random).error.find("count"), std::string::npos);
  EXPECT_FALSE(generate_bluesky_traffic("CRE KL1 A320 0 0 0 FL100 250", random).handled);
}

// MCRE n type alt spd: the given altitude and speed on every aircraft; positions differ.
TEST(BlueSkyTrafficGenerators, McreKeepsGivenValues) {
  ScenarioRandom random(42);
  const GeneratedTraffic g = generate_bluesky_traffic("MCRE 20 B738 FL200 280 EHAM", random);
  ASSERT_EQ(g.commands.size(), 20u);
  ASSERT_EQ(g.notes.size(), 1u);  // dest not used, as in BlueSky
  std::set<std::string> places;
  for (const std::string& c : g.commands) {
    const auto f = fields(c);
    EXPECT_EQ(f[1], "B738");
    EXPECT_EQ(f[5], "FL200");
    EXPECT_EQ(f[6], "280");
    const double hdg = num(f[4]);
    EXPECT_GE(hdg, 1.0);
    EXPECT_LE(hdg, 359.0);
    places.insert(f[2] + "," + f[3]);
  }
  EXPECT_EQ(places.size(), 20u);
}

TEST(BlueSkyTrafficGenerators, RandomNumbersAreInRangeAndRepeatable) {
  ScenarioRandom a(5), b(5);
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    EXPECT_EQ(u, b.uniform());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    const int k = a.integer(250, 450);
    EXPECT_EQ(k, b.integer(250, 450));
    EXPECT_GE(k, 250);
    EXPECT_LT(k, 450);
  }
}

// WALL: OWNSHIP from the west, 20 aircraft from the east 1.1 protected-zone radii (5 nm)
// apart; FLOOR: OWNSHIP 3000 ft above the 20 others, told down to 17000 ft at 10 m/s.
TEST(BlueSkyTrafficGenerators, WallAndFloorFormations) {
  ScenarioRandom random(1);
  const GeneratedTraffic wall = generate_bluesky_traffic("SYN WALL", random);
  ASSERT_EQ(wall.commands.size(), 21u);
  EXPECT_EQ(fields(wall.commands[0])[0], "OWNSHIP");
  const double spacing_deg = num(fields(wall.commands[2])[2]) - num(fields(wall.commands[1])[2]);
  EXPECT_NEAR(spacing_deg * 111319.0, 1.1 * 5.0 * 1852.0, 1.0);
  const GeneratedTraffic floor = generate_bluesky_traffic("SYN FLOOR", random);
  ASSERT_EQ(floor.commands.size(), 22u);
  EXPECT_EQ(fields(floor.commands[0])[5], "23000");
  EXPECT_EQ(floor.commands[1], "ALT OWNSHIP,17000,1969");  // 10 m/s = 1968.5 ft/min
  EXPECT_EQ(fields(floor.commands[2])[5], "20000");
}

// SIMPLED: BlueSky's random distance and speed factors dd, ds in [0.92, 1.08], from the seed:
// OWNSHIP 0.5 dd deg south at 200 ds m/s, INTRUDER 0.5 / dd deg east at 200 / ds m/s.
TEST(BlueSkyTrafficGenerators, SimpledIsSeededAndStillAConflict) {
  ScenarioRandom a(3), b(3), c(4);
  const GeneratedTraffic ga = generate_bluesky_traffic("SYN SIMPLED", a);
  EXPECT_EQ(ga.commands, generate_bluesky_traffic("SYN SIMPLED", b).commands);
  EXPECT_NE(ga.commands, generate_bluesky_traffic("SYN SIMPLED", c).commands);
  ASSERT_EQ(ga.commands.size(), 2u);
  const auto own = fields(ga.commands[0]), intr = fields(ga.commands[1]);
  const double dd = -num(own[2]) / 0.5;
  EXPECT_GE(dd, 0.92);
  EXPECT_LE(dd, 1.08);
  const double ds = num(own[6]) / units::mps_to_kt(200.0);
  EXPECT_GE(ds, 0.92 - 1e-4);
  EXPECT_LE(ds, 1.08 + 1e-4);
  EXPECT_NEAR(num(intr[3]), 0.5 / dd, 1e-5);
  EXPECT_NEAR(num(intr[6]), units::mps_to_kt(200.0) / ds, 0.02);
}

}  // namespace
}  // namespace tgf::server
