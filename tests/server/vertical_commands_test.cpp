// The vertical verbs end to end on the parts: ADDWPT / ROUTE / CROSS restrictions, SPD pairs and
// SCHED, flown closed loop in fast time by the flight's real route manager, vertical guidance
// and aircraft, stepped as Simulation::step_and_encode steps them (issue 11 items 1, 2, 4).
// References: the restriction itself (met within 200 ft and 10 kt at the fix, issue 11's
// acceptance), seed 10.3 (level to the top of descent, then the path; a floor above climbed to
// at once), and bad input refused with nothing changed.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "adm/atmosphere.h"
#include "adm/navigation/geodesy.h"
#include "core/error.h"
#include "server/command_parser.h"
#include "server/commands/vertical_report.h"
#include "server/scenario.h"
#include "tests/server/command_context_support.h"

namespace tgf::server {
namespace {

using units::ft_to_m;
using units::kt_to_mps;
using units::m_to_ft;
using units::m_to_nm;
using units::mps_to_kt;

struct Crossing {
  double h_ft = 0, cas_kt = 0, miss_nm = 1e9;
};

// A southbound STAR-like route on the 4 E meridian; the aircraft starts at 55 N.
constexpr double kStartLat = 55.0, kLon = 4.0;
double lat_at(double nm) { return kStartLat - nm / 60.0; }

class VerticalCommands : public ::testing::Test {
 protected:
  void define(const std::string& name, double nm) {
    ASSERT_TRUE(p.run("DEFWPT " + name + " " + std::to_string(lat_at(nm)) + " " +
                      std::to_string(kLon))
                    .ok);
  }
  void create(const std::string& cs, const std::string& type, const std::string& alt,
              const std::string& spd) {
    const Reply r = p.run("CRE " + cs + " " + type + " " + std::to_string(kStartLat) + " " +
                          std::to_string(kLon) + " 180 " + alt + " " + spd);
    ASSERT_TRUE(r.ok) << r.message;
  }
  void tail_wind(double kt) {  // from the north: a tail wind on the southbound route
    p.airspace.wind = dynamics::WindField::constant(0.0, kt_to_mps(kt));
  }
  Flight& flight(const std::string& cs) { return *p.traffic.find(cs); }

  /// Steps every flight for `seconds` as the simulation does; records, per fix name, the
  /// altitude and CAS of `cs` at its closest approach.
  void fly(double seconds, const std::string& cs, const std::vector<std::string>& fixes) {
    const int n = static_cast<int>(seconds / 0.1);
    for (int i = 0; i < n; ++i) {
      for (auto& fp : p.traffic.flights()) {
        Flight& f = *fp;
        f.guidance.update(f.aircraft, p.airspace.env);
        f.vertical.update(f.aircraft, f.guidance.manager(), f.guidance.last_input(),
                          p.airspace.env.dT_K);
        f.aircraft.step(p.airspace.env);
      }
      const auto& x = flight(cs).aircraft.state();
      hdot_fpm_.push_back(units::mps_to_fpm(x.tas_mps * std::sin(x.gamma_rad)));
      for (const auto& name : fixes) {
        const auto pt = p.airspace.navdb.point(name);
        if (!pt) continue;
        const double d = nav::geodesic_inverse({x.position.lat_rad, x.position.lon_rad},
                                               pt->pos)
                             .s_m;
        Crossing& c = crossed_[name];
        if (m_to_nm(d) < c.miss_nm) {
          c.miss_nm = m_to_nm(d);
          c.h_ft = m_to_ft(x.position.h_m);
          c.cas_kt = mps_to_kt(atmosphere::tas_to_cas(x.tas_mps, x.position.h_m));
        }
      }
    }
  }
  /// Descents entered (vertical speed below -300 ft/min after being above -50 ft/min).
  int descents() const {
    int n = 0;
    bool down = false;
    for (double v : hdot_fpm_) {
      if (!down && v < -300) {
        down = true;
        ++n;
      } else if (down && v > -50) {
        down = false;
      }
    }
    return n;
  }
  std::string pos(const std::string& cs) { return p.run("POS " + cs).message; }

  test::ContextParts p;
  std::map<std::string, Crossing> crossed_;
  std::vector<double> hdot_fpm_;
};

ParseError parse_error(const std::string& line) {
  ParseResult r = parse_command(line);
  const auto* e = std::get_if<ParseError>(&r);
  if (!e) ADD_FAILURE() << line << " was accepted";
  return e ? *e : ParseError{ErrorCode::rejected, "accepted"};
}

TEST_F(VerticalCommands, AddwptAltitudeAndSpeedFormsBecomeTheFixRestriction) {
  create("KLM1", "A320", "FL240", "280");
  struct Form {
    const char* alt;
    const char* spd;
    guidance::AltitudeConstraint kind;
    double lo_ft, hi_ft;
  };
  using K = guidance::AltitudeConstraint;
  const Form forms[] = {{"5000", "210", K::at, 5000, 0},
                        {"A5000", "", K::at_or_above, 5000, 0},
                        {"5000+", "", K::at_or_above, 5000, 0},
                        {"B25000", "M.78", K::at_or_below, 25000, 0},
                        {"25000-", "M0.78", K::at_or_below, 25000, 0},
                        {"FL100/FL140", "250", K::window, 10000, 14000},
                        {"FL120", "", K::at, 12000, 0}};
  std::size_t n = 0;
  for (const Form& f : forms) {
    const std::string name = "W" + std::to_string(n);
    define(name, 20.0 + 10.0 * static_cast<double>(n));
    const std::string line = "ADDWPT KLM1 " + name + " " + f.alt + " " + f.spd;
    const Reply r = p.run(line);
    ASSERT_TRUE(r.ok) << line << ": " << r.message;
    const auto& route = flight("KLM1").guidance.manager().route();
    ASSERT_EQ(route.size(), ++n);
    const auto& c = route[n - 1].fix.constraints;
    EXPECT_EQ(c.altitude, f.kind) << line;
    EXPECT_NEAR(m_to_ft(c.alt_m), f.lo_ft, 0.01) << line;
    if (f.kind == K::window) {
      EXPECT_NEAR(m_to_ft(c.alt_upper_m), f.hi_ft, 0.01) << line;
    }
    const std::string spd = f.spd;
    if (spd == "210" || spd == "250") {
      ASSERT_TRUE(c.cas_max_mps) << line;
      EXPECT_NEAR(mps_to_kt(*c.cas_max_mps), std::stod(spd), 1e-9);
    } else if (!spd.empty()) {
      ASSERT_TRUE(c.mach_max) << line;
      EXPECT_NEAR(*c.mach_max, 0.78, 1e-12);
    } else {
      EXPECT_FALSE(c.cas_max_mps || c.mach_max) << line;
    }
  }
}

TEST_F(VerticalCommands, MalformedFormsAreBadArgumentsAndChangeNothing) {
  for (const char* line : {"ADDWPT KLM1 SPY X5000", "ADDWPT KLM1 SPY FL140/FL100/FL90",
                           "ADDWPT KLM1 SPY 5000*", "ADDWPT KLM1 SPY FL140/FL100", "ADDWPT KLM1 SPY 5000 M.7.8",
                           "CROSS KLM1 SPY ABOVE", "SPD KLM1 280/300",
                           "SPD KLM1 M.78/280", "SPD KLM1 SCHEDULE", "ROUTE KLM1 SPY/A5000/210!"})
    EXPECT_EQ(parse_error(line).code, ErrorCode::bad_arg) << line;
  EXPECT_EQ(parse_error("CROSS KLM1 SPY").code, ErrorCode::arg_count);
}

TEST_F(VerticalCommands, BadFixesAndUnflyableRestrictionsAreRefusedAndChangeNothing) {
  create("KLM1", "A320", "FL240", "280");
  define("SPY", 40);
  define("EEL", 80);
  define("OFF", 120);
  EXPECT_EQ(p.run("ADDWPT KLM1 NOWHERE 5000").code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(p.run("ADDWPT KLM1 SPY FL450").code, ErrorCode::rejected);      // above the ceiling
  EXPECT_EQ(p.run("ADDWPT KLM1 SPY FL300 M.95").code, ErrorCode::rejected);  // beyond M_MO
  EXPECT_EQ(flight("KLM1").guidance.manager().route().size(), 0u);
  ASSERT_TRUE(p.run("ROUTE KLM1 SPY EEL").ok);
  EXPECT_EQ(p.run("ROUTE KLM1 SPY/A5000 NOWHERE/5000").code, ErrorCode::unknown_waypoint);
  // 900 kt is outside the route grammar's speeds (route_text.h): a malformed token.
  EXPECT_EQ(p.run("ROUTE KLM1 SPY/A5000/900 EEL").code, ErrorCode::bad_arg);
  EXPECT_EQ(p.run("CROSS KLM1 NOWHERE 5000").code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(p.run("CROSS KLM1 OFF 5000").code, ErrorCode::rejected);  // not on the route
  EXPECT_EQ(p.run("CROSS KLM2 SPY 5000").code, ErrorCode::unknown_callsign);
  const auto& route = flight("KLM1").guidance.manager().route();
  ASSERT_EQ(route.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_EQ(route[i].fix.constraints.altitude, guidance::AltitudeConstraint::none);
  const Reply r = p.run("CROSS KLM1 EEL A9000 250");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "KLM1 cross EEL at or above 9000 ft 250 kt CAS");
  EXPECT_EQ(route[1].fix.constraints.altitude, guidance::AltitudeConstraint::at_or_above);
}

TEST_F(VerticalCommands, SpdPairAndScheduleReachTheAircraft) {
  create("KLM1", "A320", "FL240", "280");
  auto& ac = flight("KLM1").aircraft;
  EXPECT_EQ(ac.targets().speed.kind, control::SpeedCommand::schedule)
      << "a new aircraft flies its schedule (CRE's speed is its initial speed)";
  ASSERT_TRUE(p.run("SPD KLM1 280/M.78").ok);
  EXPECT_EQ(ac.targets().speed.kind, control::SpeedCommand::cas_mach);
  EXPECT_NEAR(mps_to_kt(ac.targets().speed.cas_mps), 280, 1e-9);
  EXPECT_NEAR(ac.targets().speed.mach, 0.78, 1e-12);
  EXPECT_EQ(p.run("SPD KLM1 280/M.95").code, ErrorCode::rejected) << "beyond M_MO";
  EXPECT_EQ(ac.targets().speed.kind, control::SpeedCommand::cas_mach) << "unchanged";
  const Reply r = p.run("SPD KLM1 SCHED");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.message, "KLM1 speed schedule");
  EXPECT_EQ(ac.targets().speed.kind, control::SpeedCommand::schedule);
}

TEST_F(VerticalCommands, CreSpeedSelectedKeepsBlueSkysMeaning) {
  p.airspace.cre_speed = CreSpeed::selected;
  create("KLM1", "A320", "FL240", "M.74");
  EXPECT_EQ(flight("KLM1").aircraft.targets().speed.kind, control::SpeedCommand::mach);
}

// Seed 10.3: level to the computed top of descent, then the path; met at the fix for a twin jet,
// a four-engine jet and a turboprop, calm and with a 50 kt tail wind, through the real route.
TEST_F(VerticalCommands, AddwptRestrictionIsFlownFromTheTopOfDescent) {
  struct Case {
    const char* type;
    const char* alt;
    const char* spd;
    double fix_nm, fix_ft, fix_kt;
  };
  const Case cases[] = {{"A320", "FL350", "M.78", 150, 11000, 250},
                        {"B744", "FL350", "M.84", 160, 11000, 250},
                        {"AT72", "20000", "220", 90, 8000, 180}};
  for (const Case& c : cases) {
    for (double tail : {0.0, 50.0}) {
      SCOPED_TRACE(std::string(c.type) + " tail " + std::to_string(tail));
      crossed_.clear();
      hdot_fpm_.clear();
      tail_wind(tail);
      const std::string cs = "T" + std::string(c.type);
      if (p.traffic.find(cs)) {
        ASSERT_TRUE(p.run("DEL " + cs).ok);
      }
      create(cs, c.type, c.alt, c.spd);
      define("FIXA", c.fix_nm);
      const std::string add = "ADDWPT " + cs + " FIXA " +
                              std::to_string(static_cast<int>(c.fix_ft)) + " " +
                              std::to_string(static_cast<int>(c.fix_kt));
      ASSERT_TRUE(p.run(add).ok) << add;
      fly(1.0, cs, {});
      const std::string first = pos(cs);
      EXPECT_NE(first.find("vnav level to TOD restr FIXA at " +
                           std::to_string(static_cast<int>(c.fix_ft)) + " ft"),
                std::string::npos)
          << first;
      EXPECT_EQ(first.find("will miss"), std::string::npos) << first;
      const double tod_nm = m_to_nm(flight(cs).vertical.target().tod_distance_m);
      EXPECT_GT(tod_nm, 5.0) << "not at once";
      // Level until near the top of descent: at 80 % of the way there, still at altitude.
      const double gs = flight(cs).guidance.last_input().gs_mps;
      const double h0 = flight(cs).aircraft.state().position.h_m;
      fly(0.8 * units::nm_to_m(tod_nm) / gs, cs, {"FIXA"});
      EXPECT_NEAR(flight(cs).aircraft.state().position.h_m, h0, ft_to_m(100)) << "not at once";
      fly(4 * 3600, cs, {"FIXA"});
      const Crossing& x = crossed_["FIXA"];
      EXPECT_LT(x.miss_nm, 0.3);
      EXPECT_NEAR(x.h_ft, c.fix_ft, 200.0);
      EXPECT_NEAR(x.cas_kt, c.fix_kt, 10.0);
      EXPECT_EQ(descents(), 1) << "no level-off/descent oscillation";
      // After the last restriction it keeps the altitude it crossed at (no climb back).
      EXPECT_NEAR(m_to_ft(flight(cs).aircraft.targets().h_m), c.fix_ft, 1.0);
    }
  }
}

// A STAR-like arrival from FL350 written as ROUTE tokens: three restrictions, the last the
// final approach fix at its published 3,000 ft and 180 kt.
TEST_F(VerticalCommands, StarFromFl350ReachesTheFinalApproachFixAtAltitudeAndSpeed) {
  for (double tail : {0.0, 50.0}) {
    SCOPED_TRACE("tail " + std::to_string(tail));
    crossed_.clear();
    hdot_fpm_.clear();
    tail_wind(tail);
    if (p.traffic.find("ARR1")) {
      ASSERT_TRUE(p.run("DEL ARR1").ok);
    }
    create("ARR1", "A320", "FL350", "M.78");
    define("STA", 5);
    define("ALFA", 110);
    define("BRAVO", 170);
    define("FAF", 225);
    const Reply r = p.run("ROUTE ARR1 STA ALFA/FL240- BRAVO/11000/13000/250 FAF/3000/180");
    ASSERT_TRUE(r.ok) << r.message;
    fly(4 * 3600, "ARR1", {"ALFA", "BRAVO", "FAF"});
    EXPECT_LE(crossed_["ALFA"].h_ft, 24000 + 200.0);
    EXPECT_GE(crossed_["BRAVO"].h_ft, 11000 - 200.0);
    EXPECT_LE(crossed_["BRAVO"].h_ft, 13000 + 200.0);
    EXPECT_LE(crossed_["BRAVO"].cas_kt, 250 + 10.0);
    EXPECT_LT(crossed_["FAF"].miss_nm, 0.3);
    EXPECT_NEAR(crossed_["FAF"].h_ft, 3000, 200.0);
    EXPECT_NEAR(crossed_["FAF"].cas_kt, 180, 10.0);
    EXPECT_LE(descents(), 3);
  }
}

// CROSS on a fix ahead; a restriction above the aircraft is climbed to at once (seed 10.3).
TEST_F(VerticalCommands, CrossAboveIsClimbedToAtOnce) {
  create("KLM1", "B738", "10000", "280");
  define("STA", 5);
  define("SPY", 80);
  ASSERT_TRUE(p.run("ROUTE KLM1 STA SPY").ok);
  ASSERT_TRUE(p.run("CROSS KLM1 SPY A16000").ok);
  fly(30, "KLM1", {});
  EXPECT_GT(flight("KLM1").aircraft.state().position.h_m, ft_to_m(10300)) << "climbs at once";
  EXPECT_NE(pos("KLM1").find("vnav climb restr SPY at or above 16000 ft"), std::string::npos)
      << pos("KLM1");
  fly(3600, "KLM1", {"SPY"});
  EXPECT_GE(crossed_["SPY"].h_ft, 16000 - 200.0);
}

// FL350 to 10,000 ft in 25 nm cannot be flown: POS says it will be missed and by how much, the
// flight reports it once for the log, and it descends as steeply as it can.
TEST_F(VerticalCommands, UnmeetableRestrictionIsReportedWithTheAmount) {
  create("KLM1", "A320", "FL350", "M.78");
  define("SPY", 25);
  ASSERT_TRUE(p.run("ADDWPT KLM1 SPY 10000").ok);
  fly(1.0, "KLM1", {});
  const std::string s = pos("KLM1");
  EXPECT_NE(s.find("will miss SPY at 10000 ft by "), std::string::npos) << s;
  EXPECT_NE(s.find("(above it)"), std::string::npos) << s;
  const Flight& f = flight("KLM1");
  EXPECT_TRUE(f.vertical.new_miss());
  EXPECT_GT(m_to_ft(f.vertical.target().miss_m), 5000.0);
  EXPECT_NE(commands::restriction_miss_text(f).find("will miss SPY"), std::string::npos);
  const auto j = p.run("POS KLM1").data;
  EXPECT_EQ(j.at("miss_fix"), "SPY");
  fly(600, "KLM1", {"SPY"});
  EXPECT_LT(crossed_["SPY"].h_ft, 35000 - 5000.0) << "descended as steeply as it could";
}

// ALT cancels the route's altitude restrictions (ATC's assignment) until a route command.
TEST_F(VerticalCommands, AltCancelsTheRouteAltitudesUntilTheNextRouteCommand) {
  create("KLM1", "A320", "FL350", "M.78");
  define("STA", 5);
  define("SPY", 150);
  ASSERT_TRUE(p.run("ROUTE KLM1 STA SPY/11000").ok);
  fly(1, "KLM1", {});
  ASSERT_TRUE(flight("KLM1").vertical.target().active);
  const Reply r = p.run("ALT KLM1 FL300");
  ASSERT_TRUE(r.ok);
  EXPECT_NE(r.message.find("route altitude restrictions cancelled"), std::string::npos);
  fly(600, "KLM1", {});
  EXPECT_NEAR(m_to_ft(flight("KLM1").aircraft.state().position.h_m), 30000, 200);
  ASSERT_TRUE(p.run("CROSS KLM1 SPY 11000").ok);
  fly(1, "KLM1", {});
  EXPECT_TRUE(flight("KLM1").vertical.target().active);
  EXPECT_FALSE(flight("KLM1").vertical.altitudes_suspended());
}

// YAML route entries carry restrictions as ROUTE tokens or as {fix, alt, spd}; the environment
// chooses the 250 kt rule and what CRE's speed means.
TEST(VerticalScenario, RouteEntriesAndEnvironmentKeys) {
  const Scenario s = parse_yaml_scenario(R"(
environment: {speed_limit_250kt: false, cre_speed: selected}
aircraft:
  - {callsign: KLM1, type: A320, lat: 52, lon: 4, heading_deg: 90, alt: FL350, speed: M.78,
     route: [SPY, {fix: EEL, alt: A5000, spd: 210}, {fix: TOPPA, spd: M.70}, PAM/FL100/FL140]}
)",
                                         "t.yaml");
  EXPECT_FALSE(s.speed_limit_250kt);
  EXPECT_EQ(s.cre_speed, CreSpeed::selected);
  ASSERT_EQ(s.entries.size(), 2u);
  const auto& r = std::get<AssignRoute>(s.entries[1].command);
  EXPECT_EQ(r.waypoints,
            (std::vector<std::string>{"SPY", "EEL/A5000/210", "TOPPA//M.70", "PAM/FL100/FL140"}));
  EXPECT_THROW(parse_yaml_scenario(R"(
aircraft:
  - {callsign: KLM1, type: A320, lat: 52, lon: 4, heading_deg: 90, alt: FL350, speed: M.78,
     route: [{fix: EEL, altitude: 5000}]}
)",
                                   "t.yaml"),
               Error);
  EXPECT_EQ(parse_yaml_scenario("name: x\n", "t.yaml").cre_speed, CreSpeed::initial);
}

}  // namespace
}  // namespace tgf::server
