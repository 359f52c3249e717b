#include "server/scenario.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/units.h"

using namespace tgf;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    server::parse_yaml_scenario(yaml, "s.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Scenario, ShippedDefaultScenarioParses) {
  const auto s =
      server::load_scenario_file(std::string(TGF_SOURCE_DIR) + "/config/scenarios/default.yaml");
  EXPECT_EQ(s.name, "default-kjfk");
  int creates = 0, on_runway = 0, takeoffs = 0;
  for (const auto& e : s.entries) {
    creates += std::holds_alternative<server::CreateAircraft>(e.command) ||
               std::holds_alternative<server::CreateOnRunway>(e.command);
    on_runway += std::holds_alternative<server::CreateOnRunway>(e.command);
    // The departures take off in the first minutes (a new user sees them on the scope).
    if (std::holds_alternative<server::TakeOff>(e.command)) {
      ++takeoffs;
      EXPECT_LE(e.time_s, 120.0);
    }
  }
  EXPECT_EQ(creates, 17);
  EXPECT_EQ(on_runway, 3);
  EXPECT_EQ(takeoffs, 3);
  EXPECT_EQ(s.winds.size(), 3u);
}

TEST(Scenario, YamlRunwayAircraftParkAndTakeOffAtTheirTime) {
  const auto s = server::parse_yaml_scenario(R"(
aircraft:
  - {callsign: DAL12, type: B738, runway: KJFK/22R, time: 10, takeoff: "00:01:00",
     cleared_alt: 8000, heading_after_takeoff: 180}
)",
                                             "t.yaml");
  ASSERT_EQ(s.entries.size(), 4u);
  const auto* cre = std::get_if<server::CreateOnRunway>(&s.entries[0].command);
  ASSERT_NE(cre, nullptr);
  EXPECT_EQ(cre->runway, "KJFK/22R");
  EXPECT_EQ(s.entries[0].time_s, 10.0);
  EXPECT_TRUE(std::holds_alternative<server::SetAltitude>(s.entries[1].command));
  EXPECT_TRUE(std::holds_alternative<server::SetHeading>(s.entries[2].command));
  EXPECT_TRUE(std::holds_alternative<server::TakeOff>(s.entries[3].command));
  EXPECT_EQ(s.entries[3].time_s, 60.0);
  // A position with a runway, or a take-off time without one, is an error naming the key.
  EXPECT_NE(error_of("aircraft: [{callsign: A1, type: B738, runway: KJFK/22R, alt: 3000}]")
                .find("alt"),
            std::string::npos);
  EXPECT_NE(error_of("aircraft: [{callsign: A1, type: B738, lat: 40, lon: -73, heading_deg: 0, "
                     "alt: 3000, speed: 250, takeoff: 60}]")
                .find("only for an aircraft created on a 'runway'"),
            std::string::npos);
  EXPECT_NE(error_of("aircraft: [{callsign: A1, type: B738, runway: KJFK/22R, time: 60, "
                     "takeoff: 30}]")
                .find("before"),
            std::string::npos);
}

TEST(Scenario, YamlAircraftBecomeCommandsInTimeOrder) {
  const auto s = server::parse_yaml_scenario(R"(
name: t
environment:
  isa_dev_K: 10
  winds: [{alt_ft: 0, dir_deg: 270, speed_kt: 20}]
  navigation: {source: gps, fte: piloted}
waypoints: [{name: ALPHA, lat: 40.9, lon: -73.2}]
aircraft:
  - {callsign: ab12, type: A320, lat: 40.9, lon: -73.4, heading_deg: 90, alt: FL100, speed: 250,
     squawk: 1234, route: [ALPHA], cleared_alt: FL150, navigation: {fte: none}}
commands:
  - {time: "00:01:00", command: "HDG AB12 180"}
  - {time: 30, command: "SPD AB12 280"}
)",
                                             "t.yaml");
  EXPECT_DOUBLE_EQ(s.isa_dev_K, 10.0);
  EXPECT_EQ(s.nav.source, guidance::NavSource::gps);
  EXPECT_EQ(s.nav.fte, nav::FteKind::piloted);
  ASSERT_EQ(s.nav_overrides.count("AB12"), 1u);
  EXPECT_EQ(s.nav_overrides.at("AB12").source, guidance::NavSource::gps);
  EXPECT_EQ(s.nav_overrides.at("AB12").fte, nav::FteKind::none);
  ASSERT_EQ(s.entries.size(), 7u);  // DEFWPT, CRE, SQUAWK, ROUTE, ALT, SPD, HDG
  EXPECT_TRUE(std::holds_alternative<server::DefineWaypoint>(s.entries[0].command));
  const auto& cre = std::get<server::CreateAircraft>(s.entries[1].command);
  EXPECT_EQ(cre.callsign, "AB12");
  EXPECT_NEAR(cre.alt_m, units::ft_to_m(10000), 1e-9);
  EXPECT_DOUBLE_EQ(s.entries[5].time_s, 30.0);
  EXPECT_DOUBLE_EQ(s.entries[6].time_s, 60.0);
}

// Route entries are ROUTE tokens: leg options reach ROUTE whole (issue 11/6).
TEST(Scenario, YamlRouteEntriesCarryLegOptions) {
  const auto s = server::parse_yaml_scenario(R"(
aircraft:
  - {callsign: AB12, type: A320, lat: 40.9, lon: -73.4, heading_deg: 90, alt: FL100, speed: 250,
     route: [ALPHA, "BRAVO:FO", "CHARLIE:CF090", "DELTA:HM=270;L;1.5"]}
)",
                                             "t.yaml");
  ASSERT_EQ(s.entries.size(), 2u);
  const auto& r = std::get<server::AssignRoute>(s.entries[1].command);
  EXPECT_EQ(r.waypoints,
            (std::vector<std::string>{"ALPHA", "BRAVO:FO", "CHARLIE:CF090", "DELTA:HM=270;L;1.5"}));
}

TEST(Scenario, ErrorsNameFileLineAndField) {
  EXPECT_EQ(error_of("name: x\nwaypoint: []\n"),
            "s.yaml:2:1: waypoint: unknown key (allowed: name, description, environment, "
            "waypoints, aircraft, commands)");
  const auto bad_lat = error_of(
      "aircraft:\n  - {callsign: A1, type: A320, lat: 91, lon: 0, heading_deg: 0, alt: 1000, "
      "speed: 200}\n");
  EXPECT_NE(bad_lat.find("s.yaml:2"), std::string::npos) << bad_lat;
  EXPECT_NE(bad_lat.find("BAD_ARG lat"), std::string::npos) << bad_lat;
  EXPECT_EQ(error_of("aircraft:\n  - {callsign: A1, type: A320}\n"),
            "s.yaml:2:5: aircraft[0].lat: missing");
  EXPECT_EQ(error_of("environment: {winds: [{alt_ft: 0, dir_deg: 400, speed_kt: 5}]}\n"),
            "s.yaml:1:44: environment.winds[0].dir_deg: 400 is outside [0, 360] deg");
  EXPECT_EQ(error_of("commands: [{time: soon, command: 'HDG A 1'}]\n"),
            "s.yaml:1:19: commands[0].time: 'soon' is neither HH:MM:SS[.ss] nor seconds >= 0");
  EXPECT_EQ(error_of("environment: {navigation: {source: radar}}\n"),
            "s.yaml:1:36: environment.navigation.source: 'radar' is not allowed (allowed: "
            "perfect, gps, vor_dme)");
  EXPECT_EQ(error_of("aircraft:\n  - {callsign: A1, callsign: A2}\n"),
            "s.yaml:2:20: aircraft[0].callsign: duplicate key");
  EXPECT_NE(error_of("commands: [{time: 1, command: 'HELP'}]\n").find("session commands"),
            std::string::npos);
  EXPECT_NE(error_of("a: [\n").find("YAML"), std::string::npos);
  EXPECT_THROW(server::load_scenario_file("/nonexistent/x.yaml"), Error);
}
