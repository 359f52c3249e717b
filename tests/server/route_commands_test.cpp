// The route verbs on the parts alone: waypoints defined by DEFWPT, refusals that change
// nothing (a Mach constraint beyond M_MO, unknown waypoints, no route to capture).
#include "server/commands/route_commands.h"

#include <gtest/gtest.h>

#include "tests/server/command_context_support.h"

namespace tgf::server {
namespace {

class RouteCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(p.run("CRE KLM123 A320 52.3 4.76 90 FL240 280").ok);
    for (const char* w : {"DEFWPT SPY 52.54 4.85", "DEFWPT EEL 53.16 6.67", "DEFWPT TOPPA 53.3 7.5"})
      ASSERT_TRUE(p.run(w).ok) << w;
  }
  const guidance::RouteManager& route() { return p.traffic.find("KLM123")->guidance.manager(); }
  test::ContextParts p;
};

TEST_F(RouteCommands, ARunwayNameIsNotAUserWaypoint) {
  EXPECT_EQ(p.run("DEFWPT EHAM/18R 52.3 4.7").code, ErrorCode::rejected);
}

TEST_F(RouteCommands, DefwptPastTheCapIsRefusedAndDefinesNothing) {
  p.airspace.navdb.set_max_user_fixes(4);  // SPY, EEL and TOPPA are defined
  ASSERT_TRUE(p.run("DEFWPT FOURTH 52.0 4.0").ok);
  const Reply r = p.run("DEFWPT FIFTH 52.1 4.1");
  EXPECT_EQ(r.code, ErrorCode::rejected);
  EXPECT_EQ(r.message,
            "DEFWPT FIFTH: 4 user waypoints are defined, the maximum (--max-user-waypoints); "
            "move one of them or raise the limit");
  EXPECT_EQ(p.run("ADDWPT KLM123 FIFTH").code, ErrorCode::unknown_waypoint);
  EXPECT_TRUE(p.run("DEFWPT SPY 52.6 4.9").ok) << "moving a defined waypoint stays allowed";
}

TEST_F(RouteCommands, AMachConstraintIsKeptAndOneOutsideTheEnvelopeRefused) {
  EXPECT_EQ(p.run("ADDWPT KLM123 SPY FL100 M0.99").code, ErrorCode::rejected);
  EXPECT_EQ(route().route().size(), 0u);
  ASSERT_TRUE(p.run("ADDWPT KLM123 SPY FL300 M0.7").ok);
  ASSERT_EQ(route().route().size(), 1u);
  EXPECT_EQ(route().route()[0].fix.constraints.mach_max, 0.7);
  ASSERT_TRUE(p.run("ADDWPT KLM123 EEL FL100 250").ok);
  EXPECT_EQ(route().route().size(), 2u);
}

TEST_F(RouteCommands, UnknownWaypointsAndMissingRoutesAreRefused) {
  EXPECT_EQ(p.run("ROUTE KLM123 SPY NOWHERE").code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(route().route().size(), 0u);
  EXPECT_EQ(p.run("CAPTURE KLM123").code, ErrorCode::rejected);
  EXPECT_EQ(p.run("INTERCEPT KLM123").code, ErrorCode::rejected);
  EXPECT_EQ(p.run("DIRECT KLM123 NOWHERE").code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(p.run("ILS KLM123 KJFK/04L").code, ErrorCode::unknown_waypoint);  // no nav data here
}

TEST_F(RouteCommands, RouteThenDirectToAWaypointOnIt) {
  ASSERT_TRUE(p.run("ROUTE KLM123 SPY EEL TOPPA").ok);
  EXPECT_EQ(route().route().size(), 3u);
  const Reply r = p.run("DIRECT KLM123 EEL");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "KLM123 direct EEL");
}

// Every leg of the route library through ROUTE (issue 11/6): fly-over, CF, RF, HM (';' between
// its fields on the socket), initial-fix capture and a fix-radial-distance; a malformed leg is a
// clear BAD_ARG naming the token, and the route stays as it was.
TEST_F(RouteCommands, RouteTakesEveryLegForm) {
  using guidance::LegType;
  ASSERT_TRUE(p.run("DEFWPT CTR 53.0 6.0").ok);
  Reply r = p.run("ROUTE KLM123 SPY:FO EEL:CF090 TOPPA:RFR@CTR SPY:HM=270;L;1.5");
  ASSERT_TRUE(r.ok) << r.message;
  const auto& rt = route().route();
  ASSERT_EQ(rt.size(), 4u);
  EXPECT_TRUE(rt[0].fix.fly_over);
  EXPECT_EQ(rt[1].type, LegType::CF);
  EXPECT_NEAR(rt[1].course_rad, units::deg_to_rad(90), 1e-9);  // no variation here: true
  EXPECT_EQ(rt[2].type, LegType::RF);
  EXPECT_EQ(rt[2].turn, 1);
  EXPECT_EQ(rt[3].type, LegType::HM);
  EXPECT_EQ(rt[3].turn, -1);
  EXPECT_NEAR(rt[3].hold_leg_time_s, 90, 1e-9);
  EXPECT_EQ(route().mode(), guidance::GuidanceMode::automatic_capture);

  r = p.run("ROUTE KLM123 spy:if EEL SPY090030");  // lower case is upper-cased; FRD from a fix
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(route().route().initial_fix_capture());
  EXPECT_EQ(route().route()[2].fix.id, "SPY090030");
  EXPECT_EQ(route().status().fix_id, "SPY");  // IF: direct through the first fix

  for (const char* bad : {"ROUTE KLM123 SPY EEL:XX", "ROUTE KLM123 SPY EEL:CF400",
                          "ROUTE KLM123 SPY EEL:RFR@NOWHERE", "ROUTE KLM123 SPY:RFR@CTR",
                          "ROUTE KLM123 SPY EEL:HM=270;X", "ROUTE KLM123 SPY EEL:HM=270;L;99"}) {
    r = p.run(bad);
    EXPECT_FALSE(r.ok) << bad;
    EXPECT_NE(r.message.find("token"), std::string::npos) << r.message;
    EXPECT_EQ(route().route().size(), 3u) << bad;  // the SPY:IF route is kept
  }
  EXPECT_EQ(p.run("ROUTE KLM123 SPY EEL:XX").code, ErrorCode::bad_arg);
  EXPECT_EQ(p.run("ROUTE KLM123 SPY NOWHERE:FO").code, ErrorCode::unknown_waypoint);
}

}  // namespace
}  // namespace tgf::server
