// A whole route in one line: waypoint lookup, fly-over and constraints in SI, and errors that
// name the token and the field.

#include <gtest/gtest.h>

#include "core/error.h"
#include "adm/guidance/lateral/route_text.h"
#include "core/units.h"

#include <GeographicLib/Geodesic.hpp>
#include <cmath>

namespace tgf {
namespace {

nav::NavDatabase db() {
  nav::NavDatabase d;
  d.load_yaml(R"(
navaids:
  - {id: VVV, type: "VOR/DME", lat: 40.5, lon: -73.5, mag_var_deg: -13}
fixes:
  - {id: F1, lat: 40.7, lon: -73.9}
  - {id: F2, lat: 40.9, lon: -73.7}
airports:
  - id: KXXX
    lat: 40.6
    lon: -73.7
    runways:
      - {id: "09", lat: 40.6, lon: -73.71, true_course_deg: 90}
)",
              "t.yaml");
  return d;
}

TEST(RouteText, ParsesWaypointsFlagsAndConstraints) {
  const guidance::Route r =
      guidance::parse_route("KXXX/09 F1:A3000+ DCT VVV:FO:S250  F2:FL120-\tF1:A5000", db());
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].type, guidance::LegType::IF);
  EXPECT_EQ(r[1].type, guidance::LegType::TF);
  EXPECT_TRUE(r[0].fix.fly_over);  // a runway threshold
  EXPECT_EQ(r[1].fix.constraints.altitude, guidance::AltitudeConstraint::at_or_above);
  EXPECT_NEAR(r[1].fix.constraints.alt_m, 3000 * 0.3048, 1e-9);
  EXPECT_TRUE(r[2].fix.fly_over);
  EXPECT_TRUE(r[2].fix.is_vor_dme);
  EXPECT_NEAR(*r[2].fix.constraints.cas_max_mps, 250 * 1852.0 / 3600, 1e-9);
  EXPECT_EQ(r[3].fix.constraints.altitude, guidance::AltitudeConstraint::at_or_below);
  EXPECT_NEAR(r[3].fix.constraints.alt_m, 12000 * 0.3048, 1e-9);
  EXPECT_EQ(r[4].fix.constraints.altitude, guidance::AltitudeConstraint::at);
}

std::string error_of(const char* text) {
  try {
    guidance::parse_route(text, db());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RouteText, ErrorsNameTokenAndField) {
  EXPECT_EQ(error_of("F1 NOPE"),
            "route: token 2 'NOPE': waypoint: 'NOPE' is not in the nav database");
  EXPECT_NE(error_of("F1:X").find("token 1 'F1:X': option: unknown option 'X'"), std::string::npos);
  EXPECT_NE(error_of("F1:A12x").find("altitude"), std::string::npos);
  EXPECT_NE(error_of("F1:FL900").find("altitude"), std::string::npos);
  EXPECT_NE(error_of("F1:S0").find("speed"), std::string::npos);
  EXPECT_NE(error_of("F1:").find("option"), std::string::npos);
  EXPECT_NE(error_of("   ").find("no waypoint"), std::string::npos);
}

using guidance::AltitudeConstraint;
using guidance::LegType;

const double kFt = 0.3048;
const double kKt = 1852.0 / 3600.0;

// Issue 11 Interfaces: the restriction forms of ROUTE tokens (and ADDWPT / YAML through
// parse_altitude_restriction / parse_speed_restriction).
TEST(RouteText, RestrictionFormsOfIssue11) {
  const guidance::Route r = guidance::parse_route(
      "VVV090010/A5000/210 F1/5000 F2/A5000 F1/5000+ F2/B5000 F1/5000- F2/FL100/FL140 "
      "F1/FL100/FL140/M.78 F2//M0.78 KXXX/09/3000/180 F1/8000/12000 F2/AFL120 F1/FL090-",
      db());
  ASSERT_EQ(r.size(), 13u);
  const auto& c0 = r[0].fix.constraints;
  EXPECT_EQ(r[0].fix.id, "VVV090010");
  EXPECT_EQ(c0.altitude, AltitudeConstraint::at_or_above);
  EXPECT_NEAR(c0.alt_m, 5000 * kFt, 1e-9);
  EXPECT_FALSE(c0.flight_level);
  EXPECT_NEAR(*c0.cas_max_mps, 210 * kKt, 1e-9);
  EXPECT_FALSE(c0.mach_max);
  EXPECT_EQ(r[1].fix.constraints.altitude, AltitudeConstraint::at);
  EXPECT_EQ(r[2].fix.constraints.altitude, AltitudeConstraint::at_or_above);
  EXPECT_EQ(r[3].fix.constraints.altitude, AltitudeConstraint::at_or_above);
  EXPECT_EQ(r[4].fix.constraints.altitude, AltitudeConstraint::at_or_below);
  EXPECT_EQ(r[5].fix.constraints.altitude, AltitudeConstraint::at_or_below);
  EXPECT_NEAR(r[5].fix.constraints.alt_m, 5000 * kFt, 1e-9);
  const auto& w = r[6].fix.constraints;
  EXPECT_EQ(w.altitude, AltitudeConstraint::window);
  EXPECT_TRUE(w.flight_level);
  EXPECT_NEAR(w.alt_m, 10000 * kFt, 1e-9);
  EXPECT_NEAR(w.alt_upper_m, 14000 * kFt, 1e-9);
  EXPECT_FALSE(w.cas_max_mps);
  EXPECT_EQ(r[7].fix.constraints.altitude, AltitudeConstraint::window);
  EXPECT_NEAR(*r[7].fix.constraints.mach_max, 0.78, 1e-12);
  EXPECT_EQ(r[8].fix.constraints.altitude, AltitudeConstraint::none);
  EXPECT_NEAR(*r[8].fix.constraints.mach_max, 0.78, 1e-12);
  EXPECT_EQ(r[9].fix.id, "KXXX/09");  // the runway id keeps its '/'
  EXPECT_NEAR(r[9].fix.constraints.alt_m, 3000 * kFt, 1e-9);
  EXPECT_NEAR(*r[9].fix.constraints.cas_max_mps, 180 * kKt, 1e-9);
  EXPECT_EQ(r[10].fix.constraints.altitude, AltitudeConstraint::window);  // feet window
  EXPECT_NEAR(r[10].fix.constraints.alt_upper_m, 12000 * kFt, 1e-9);
  EXPECT_EQ(r[11].fix.constraints.altitude, AltitudeConstraint::at_or_above);
  EXPECT_TRUE(r[11].fix.constraints.flight_level);
  EXPECT_EQ(r[12].fix.constraints.altitude, AltitudeConstraint::at_or_below);
  EXPECT_NEAR(r[12].fix.constraints.alt_m, 9000 * kFt, 1e-9);

  guidance::Constraints c;
  guidance::parse_altitude_restriction("B7000", c);
  EXPECT_EQ(c.altitude, AltitudeConstraint::at_or_below);
  guidance::parse_altitude_restriction("FL100/FL140", c);
  EXPECT_EQ(c.altitude, AltitudeConstraint::window);
  guidance::parse_speed_restriction("M0.80", c);
  EXPECT_NEAR(*c.mach_max, 0.80, 1e-12);
  guidance::parse_speed_restriction("250", c);
  EXPECT_NEAR(*c.cas_max_mps, 250 * kKt, 1e-9);
  EXPECT_FALSE(c.mach_max);  // one speed at a time
}

TEST(RouteText, LegFormsFlyOverCfRfInitialFixAndHm) {
  const guidance::Route r = guidance::parse_route(
      "F1:IF VVV:FO F2:CF270 F1:RFR@VVV F2:RFL@KXXX/09 VVV:HM F1:HM=270,L,1.5 F2:HM=,R,5NM "
      "VVV:HM=090 F1:DF F2/A3000:FO:CF045",
      db());
  ASSERT_EQ(r.size(), 11u);
  EXPECT_TRUE(r.initial_fix_capture());
  EXPECT_EQ(r[0].type, LegType::IF);
  EXPECT_TRUE(r[1].fix.fly_over);
  EXPECT_EQ(r[1].type, LegType::TF);
  EXPECT_EQ(r[2].type, LegType::CF);
  EXPECT_NEAR(r[2].course_rad, units::deg_to_rad(270), 1e-12);
  EXPECT_EQ(r[3].type, LegType::RF);
  EXPECT_EQ(r[3].turn, 1);
  EXPECT_GT(r[3].radius_m, 0);
  EXPECT_EQ(r[4].type, LegType::RF);
  EXPECT_EQ(r[4].turn, -1);
  EXPECT_EQ(r[5].type, LegType::HM);
  EXPECT_TRUE(std::isnan(r[5].course_rad));
  EXPECT_EQ(r[5].turn, 1);
  EXPECT_EQ(r[5].hold_leg_time_s, 0);
  EXPECT_NEAR(r[6].course_rad, units::deg_to_rad(270), 1e-12);
  EXPECT_EQ(r[6].turn, -1);
  EXPECT_NEAR(r[6].hold_leg_time_s, 90, 1e-12);
  EXPECT_TRUE(std::isnan(r[7].course_rad));
  EXPECT_NEAR(r[7].hold_leg_distance_m, 5 * 1852.0, 1e-9);
  EXPECT_NEAR(r[8].course_rad, units::deg_to_rad(90), 1e-12);
  EXPECT_EQ(r[9].type, LegType::DF);
  EXPECT_EQ(r[10].type, LegType::CF);
  EXPECT_TRUE(r[10].fix.fly_over);
  EXPECT_EQ(r[10].fix.constraints.altitude, AltitudeConstraint::at_or_above);
  EXPECT_FALSE(guidance::parse_route("F1 F2", db()).initial_fix_capture());
}

TEST(RouteText, EveryMalformedFormIsAClearError) {
  struct Bad {
    const char* text;
    const char* says;
  };
  const Bad bad[] = {
      {"F1/", "empty restriction"},
      {"F1/5000x", "'5000x' is not a number"},
      {"F1/A5000+", "not both"},
      {"F1/A", "no number"},
      {"F1/FL", "no number"},
      {"F1/FL1000", "FL600"},
      {"F1/70000", "outside [-1500, 60000]"},
      {"F1/FL140/FL100", "lower limit comes first"},
      {"F1/FL100/12000", "both limits in feet or both flight levels"},
      {"F1/AFL100/FL140", "both limits are plain"},
      {"F1//FL140", "needs its lower limit"},
      {"F1/5000/", "empty speed"},
      {"F1/5000/20", "CAS in kt [50, 450]"},
      {"F1/5000/500", "CAS in kt [50, 450]"},
      {"F1/5000/M1.2", "Mach"},
      {"F1/5000/M.", "Mach"},
      {"F1/5000/M78", "Mach"},
      {"F1/5000/21O", "CAS"},
      {"F1/FL100/FL140/", "empty part"},
      {"F1/1/2/3/4", "more than alt/alt/speed"},
      {"F1 F2:IF", "for the first fix"},
      {"F1:CF", "not a course"},
      {"F1:CF400", "not a course"},
      {"F1:CFx", "not a course"},
      {"F1 F2:RF", "RFL@centre"},
      {"F1 F2:RFX@VVV", "RFL@centre"},
      {"F1 F2:RFR@NOPE", "RF centre 'NOPE'"},
      {"F1:RFR@VVV", "needs a previous fix"},
      {"F1 F2:HM=400", "HM inbound course"},
      {"F1 F2:HM=270,X", "not L or R"},
      {"F1 F2:HM=270,L,0", "minutes in (0, 10]"},
      {"F1 F2:HM=270,L,99NM", "distance in (0, 50] NM"},
      {"F1 F2:HM=270,L,1,2", "more than course,turn,leg"},
      {"F1 F2:HMX", "HM[=course,L|R,leg]"},
      {"F1 F2:DF:CF090", "two leg types"},
      {"NOPE/5000", "'NOPE' is not in the nav database"},
  };
  for (const Bad& b : bad) {
    const std::string e = error_of(b.text);
    EXPECT_NE(e.find(b.says), std::string::npos) << b.text << " -> " << e;
    EXPECT_NE(e.find("route: token"), std::string::npos) << b.text << " -> " << e;
  }
  guidance::Constraints c;
  EXPECT_THROW(guidance::parse_altitude_restriction("FL100/FL140/FL180", c), Error);
  EXPECT_THROW(guidance::parse_altitude_restriction("", c), Error);
  EXPECT_THROW(guidance::parse_speed_restriction("", c), Error);
  EXPECT_THROW(guidance::parse_speed_restriction("M0.995", c), Error);
  EXPECT_EQ(c.altitude, AltitudeConstraint::none);  // nothing changed on error
  EXPECT_FALSE(c.cas_max_mps || c.mach_max);
}

// Fix-radial-distance (ICAO FRD): VVV090010 is VVV's magnetic radial 090 at 10 nm; with the
// station's 13 deg W variation that is the true bearing 077 (GeographicLib Direct, independent).
TEST(RouteText, FixRadialDistanceIsMagneticFromANavaid) {
  const auto w = guidance::lookup_waypoint("VVV090010", db());
  ASSERT_TRUE(w);
  EXPECT_EQ(w->id, "VVV090010");
  double lat = 0, lon = 0;
  GeographicLib::Geodesic::WGS84().Direct(40.5, -73.5, 77.0, 10 * 1852.0, lat, lon);
  EXPECT_NEAR(units::rad_to_deg(w->pos.lat_rad), lat, 1e-9);
  EXPECT_NEAR(units::rad_to_deg(w->pos.lon_rad), lon, 1e-9);
  const auto f = guidance::lookup_waypoint("F1180005", db());  // from a fix: true
  ASSERT_TRUE(f);
  GeographicLib::Geodesic::WGS84().Direct(40.7, -73.9, 180.0, 5 * 1852.0, lat, lon);
  EXPECT_NEAR(units::rad_to_deg(f->pos.lat_rad), lat, 1e-9);
  EXPECT_FALSE(guidance::lookup_waypoint("VVV400010", db()));  // no radial 400
  EXPECT_FALSE(guidance::lookup_waypoint("XXX090010", db()));
  EXPECT_FALSE(guidance::lookup_waypoint("VVV09001", db()));
}

// Magnetic courses (issue 11/5): CF and HM courses turned true with the variation of the nearest
// station (VVV, -13 deg: 090 M is 077 T); ';' separates HM fields as ',' does (the socket splits
// at commas); the default stays true.
TEST(RouteText, MagneticCoursesAndSemicolonHmFields) {
  const auto m = guidance::parse_route("F1 F2:CF090 VVV:HM=090;L;1.5", db(),
                                       guidance::CourseReference::magnetic);
  EXPECT_NEAR(m[1].course_rad, units::deg_to_rad(77), 1e-12);
  EXPECT_NEAR(m[2].course_rad, units::deg_to_rad(77), 1e-12);
  EXPECT_EQ(m[2].turn, -1);
  EXPECT_NEAR(m[2].hold_leg_time_s, 90, 1e-12);
  const auto t = guidance::parse_route("F1 F2:CF090 VVV:HM=090;L;1.5", db());
  EXPECT_NEAR(t[1].course_rad, units::deg_to_rad(90), 1e-12);
  EXPECT_NEAR(t[2].course_rad, units::deg_to_rad(90), 1e-12);
  EXPECT_THROW(guidance::parse_route("F1 VVV:HM=090;L,1.5", db()), Error);
}

}  // namespace
}  // namespace tgf
