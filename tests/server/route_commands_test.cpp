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

}  // namespace
}  // namespace tgf::server
