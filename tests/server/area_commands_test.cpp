// AREA: BlueSky's deletion area (bluesky/plugins/area.py: an aircraft that was inside and leaves
// the area is deleted; one that never was inside is not) through the real Simulation.
#include <gtest/gtest.h>

#include <string>

#include "server/command_parser.h"
#include "server/deletion_area.h"
#include "server/simulation.h"
#include "tests/server/simulation_support.h"

namespace tgf::server {
namespace {

using test::parsed;

class AreaCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    sim = test::fast_simulation(false);
  }
  Reply run(std::string_view line) { return sim->apply(parsed(line)); }
  bool exists(const std::string& cs) const {
    return test::find_flight(*sim, cs) != nullptr;
  }
  void run_for(double s) {
    const double end = sim->sim_time_s() + s;
    while (sim->sim_time_s() < end) sim->tick();
  }
  std::unique_ptr<Simulation> sim;
};

// Box 52..53 N, 4..5 E. OUT1 starts inside 3 nm from the east edge and flies east at 250 kt
// (290 kt TAS, 4.8 nm/min): gone within a minute. STAY stays inside (flying north, 25 nm from
// the edge). FAR starts outside and flies away: never inside, never deleted.
TEST_F(AreaCommands, AnAircraftLeavingTheBoxIsDeletedOthersStay) {
  ASSERT_TRUE(run("CRE OUT1 A320 52.5 4.92 090 FL100 250").ok);
  ASSERT_TRUE(run("CRE STAY A320 52.1 4.5 000 FL100 250").ok);
  ASSERT_TRUE(run("CRE FAR A320 52.5 5.5 090 FL100 250").ok);
  const Reply r = run("AREA 52 4 53 5");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.data["inside"], 2);
  run_for(15.0);
  EXPECT_TRUE(exists("OUT1"));  // 1.2 nm flown of 2.9 (290 kt TAS)
  run_for(105.0);
  EXPECT_FALSE(exists("OUT1"));
  EXPECT_TRUE(exists("STAY"));
  EXPECT_TRUE(exists("FAR"));
  EXPECT_EQ(run("POS OUT1").code, ErrorCode::unknown_callsign);
}

// The altitude limits: an aircraft climbing through the top leaves the area.
TEST_F(AreaCommands, ClimbingThroughTheTopLeavesTheArea) {
  ASSERT_TRUE(run("CRE CLB1 A320 52.5 4.5 000 9000 250").ok);
  ASSERT_TRUE(run("AREA 52 4 53 5 10000 0").ok);
  run_for(10.0);
  EXPECT_TRUE(exists("CLB1"));
  ASSERT_TRUE(run("ALT CLB1 FL150").ok);
  run_for(240.0);
  EXPECT_FALSE(exists("CLB1"));
}

// A circle, AREA OFF (no deletion) and ON again (the same circle).
TEST_F(AreaCommands, CircleOffAndOnAgain) {
  EXPECT_EQ(run("AREA ON").code, ErrorCode::rejected);  // nothing defined yet
  ASSERT_TRUE(run("CRE CIR1 A320 52.0 4.0 090 FL100 250").ok);
  ASSERT_TRUE(run("AREA 52.0 4.0 5").ok);  // 5 nm: left after ~75 s
  ASSERT_TRUE(run("AREA OFF").ok);
  run_for(120.0);
  EXPECT_TRUE(exists("CIR1"));  // off: not deleted though outside now
  ASSERT_TRUE(run("AREA ON").ok);  // outside when switched on: never inside, stays
  run_for(30.0);
  EXPECT_TRUE(exists("CIR1"));
  ASSERT_TRUE(run("HDG CIR1 270").ok);  // back through the circle and out again
  run_for(400.0);
  EXPECT_FALSE(exists("CIR1"));
}

TEST(DeletionArea, ContainsBoxCornersInEitherOrderAndCircleEdge) {
  DeletionArea box;
  box.lat1_rad = units::deg_to_rad(53);
  box.lon1_rad = units::deg_to_rad(5);
  box.lat2_rad = units::deg_to_rad(52);
  box.lon2_rad = units::deg_to_rad(4);
  EXPECT_TRUE(box.contains({units::deg_to_rad(52.5), units::deg_to_rad(4.5)}, 0.0));
  EXPECT_FALSE(box.contains({units::deg_to_rad(53.01), units::deg_to_rad(4.5)}, 0.0));
  EXPECT_FALSE(box.contains({units::deg_to_rad(52.5), units::deg_to_rad(3.99)}, 0.0));
  box.top_m = 3000.0;
  EXPECT_FALSE(box.contains({units::deg_to_rad(52.5), units::deg_to_rad(4.5)}, 3001.0));
  DeletionArea c;
  c.shape = DeletionArea::Shape::circle;
  c.lat1_rad = units::deg_to_rad(52.0);
  c.lon1_rad = units::deg_to_rad(4.0);
  c.radius_m = units::nm_to_m(10.0);
  // 1 deg of latitude at 52 N is 60.1 nm (WGS-84 meridian arc): 0.16 deg is 9.6 nm, 0.17 10.2.
  EXPECT_TRUE(c.contains({units::deg_to_rad(52.16), units::deg_to_rad(4.0)}, 0.0));
  EXPECT_FALSE(c.contains({units::deg_to_rad(52.17), units::deg_to_rad(4.0)}, 0.0));
}

}  // namespace
}  // namespace tgf::server
