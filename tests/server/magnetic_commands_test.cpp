// Magnetic headings at the edges (issue 11/5, seed 8.1 CF, 8.3.4): with nav data that give a
// variation (-13 deg, New York) HDG, HOLD's inbound course and route CF courses are magnetic,
// POS says so and reports the magnetic heading; with headings true (a .scn, or the scenario key
// environment.headings: true) everything is true, as before. Reference: true = magnetic +
// variation (east +), so 090 M is 077 T here.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/units.h"
#include "server/scenario.h"
#include "tests/server/command_context_support.h"

namespace tgf::server {
namespace {

using units::deg_to_rad;

struct Magnetic : ::testing::Test {
  void SetUp() override {
    p.airspace.navdb.load_yaml(R"(
navaids:
  - {id: VVV, type: "VOR/DME", lat: 40.5, lon: -73.5, mag_var_deg: -13}
fixes:
  - {id: F1, lat: 40.7, lon: -73.9}
  - {id: F2, lat: 40.9, lon: -73.7}
)",
                               "t.yaml");
    ASSERT_TRUE(p.run("CRE CON1 A320 40.6 -73.6 90 10000 250").ok);
  }
  const guidance::RouteManager& m() { return p.traffic.find("CON1")->guidance.manager(); }
  double psi_target_deg() {
    return units::rad_to_deg(p.traffic.find("CON1")->aircraft.targets().lateral.psi_d_rad);
  }
  test::ContextParts p;
};

TEST_F(Magnetic, HeadingsHoldCoursesAndRouteCoursesAreMagnetic) {
  Reply r = p.run("HDG CON1 090");
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(psi_target_deg(), 77.0, 1e-9);
  EXPECT_NE(r.message.find("magnetic (077 true)"), std::string::npos) << r.message;
  r = p.run("POS CON1");
  EXPECT_EQ(r.data.at("heading_reference"), "magnetic");
  EXPECT_NEAR(r.data.at("magnetic_variation_deg").get<double>(), -13.0, 1e-9);
  EXPECT_NEAR(r.data.at("magnetic_heading_deg").get<double>(), 103.0, 1e-6);  // flying 090 T
  EXPECT_NE(r.message.find("headings magnetic var -13.0 mag_hdg 103.0"), std::string::npos)
      << r.message;

  ASSERT_TRUE(p.run("HOLD CON1 VVV 270 L").ok);
  EXPECT_NEAR(m().holding().spec().inbound_course_rad, deg_to_rad(257), 1e-9);
  ASSERT_TRUE(p.run("ROUTE CON1 F1 F2:CF090 VVV:HM=360").ok);
  EXPECT_NEAR(m().route()[1].course_rad, deg_to_rad(77), 1e-9);
  EXPECT_NEAR(m().route()[2].course_rad, deg_to_rad(347), 1e-9);
}

TEST_F(Magnetic, TrueForEverythingWhenTheScenarioSaysSo) {
  p.airspace.headings_magnetic = false;
  Reply r = p.run("HDG CON1 090");
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(psi_target_deg(), 90.0, 1e-9);
  EXPECT_EQ(r.message, "CON1 heading 090");
  r = p.run("POS CON1");
  EXPECT_EQ(r.data.at("heading_reference"), "true");
  EXPECT_NE(r.message.find("headings true"), std::string::npos);
  ASSERT_TRUE(p.run("HOLD CON1 VVV 270 L").ok);
  EXPECT_NEAR(m().holding().spec().inbound_course_rad, deg_to_rad(270), 1e-9);
  ASSERT_TRUE(p.run("ROUTE CON1 F1 F2:CF090").ok);
  EXPECT_NEAR(m().route()[1].course_rad, deg_to_rad(90), 1e-9);
}

TEST(MagneticScenario, TheKeyAndTheDefaults) {
  EXPECT_TRUE(parse_yaml_scenario("name: a\n", "a.yaml").headings_magnetic);
  EXPECT_FALSE(
      parse_yaml_scenario("environment: {headings: true}\n", "b.yaml").headings_magnetic);
  EXPECT_TRUE(
      parse_yaml_scenario("environment: {headings: magnetic}\n", "c.yaml").headings_magnetic);
  EXPECT_THROW(parse_yaml_scenario("environment: {headings: grid}\n", "d.yaml"), Error);
}

}  // namespace
}  // namespace tgf::server
