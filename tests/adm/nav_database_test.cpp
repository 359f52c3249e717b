// The nav-aid database: YAML parsing with file/line/field errors, radial/DME fixes against an
// independent GeographicLib solution, DEFWPT, waypoint lookup, and the shipped sample region.

#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <cmath>

#include "core/error.h"
#include "adm/guidance/lateral/nav_waypoint.h"
#include "adm/navigation/nav_database.h"
#include "core/units.h"

namespace tgf {
namespace {

using nav::NavDatabase;
using units::deg_to_rad;
using units::rad_to_deg;

constexpr const char* kDoc = R"(
navaids:
  - {id: AAA, type: "VOR/DME", freq: 115.9, lat: 40.5, lon: -73.5, elev_ft: 20}
  - {id: BBB, type: "VOR", lat: 41.0, lon: -74.0}
fixes:
  - {id: F1, lat: 40.7, lon: -73.9}
  - {id: F2, from: AAA, radial_true_deg: 45, dme_nm: 12.5}
airports:
  - id: KXXX
    lat: 40.6
    lon: -73.7
    elev_ft: 13
    runways:
      - {id: "09", lat: 40.6, lon: -73.71, elev_ft: 12, true_course_deg: 90, length_ft: 8000}
)";

TEST(NavDatabase, ParsesEveryKindOfEntryInSI) {
  NavDatabase db;
  db.load_yaml(kDoc, "test.yaml");
  EXPECT_EQ(db.navaid_count(), 2u);
  EXPECT_EQ(db.fix_count(), 2u);
  ASSERT_NE(db.navaid("AAA"), nullptr);
  EXPECT_NEAR(db.navaid("AAA")->elev_m, 20 * 0.3048, 1e-12);
  EXPECT_TRUE(db.navaid("AAA")->has_dme());
  EXPECT_FALSE(db.navaid("BBB")->has_dme());
  const nav::Runway* r = db.airport("KXXX")->runway("09");
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(r->length_m, 8000 * 0.3048, 1e-9);
  EXPECT_NEAR(r->true_course_rad, deg_to_rad(90), 1e-15);
  // Radial/DME fix against GeographicLib directly, in degrees.
  double lat = 0, lon = 0;
  GeographicLib::Geodesic::WGS84().Direct(40.5, -73.5, 45.0, 12.5 * 1852.0, lat, lon);
  EXPECT_NEAR(rad_to_deg(db.fix("F2")->pos.lat_rad), lat, 1e-12);
  EXPECT_NEAR(rad_to_deg(db.fix("F2")->pos.lon_rad), lon, 1e-12);
  // Point lookup: fix, VOR/DME, airport, runway threshold, unknown.
  EXPECT_EQ(db.point("F1")->kind, nav::PointKind::fix);
  EXPECT_EQ(db.point("AAA")->kind, nav::PointKind::navaid);
  EXPECT_TRUE(db.point("AAA")->vor_dme);
  EXPECT_FALSE(db.point("BBB")->vor_dme);  // VOR without DME
  EXPECT_EQ(db.point("KXXX")->kind, nav::PointKind::airport);
  EXPECT_NEAR(rad_to_deg(db.point("KXXX")->pos.lat_rad), 40.6, 1e-12);
  EXPECT_EQ(db.point("KXXX/09")->kind, nav::PointKind::runway_threshold);
  EXPECT_NEAR(rad_to_deg(db.point("KXXX/09")->pos.lon_rad), -73.71, 1e-12);
  EXPECT_FALSE(db.point("NOPE").has_value());
  EXPECT_FALSE(db.point("KXXX/27").has_value());
  // Guidance's waypoints: only a VOR/DME is a station (seed 9.1), only a runway threshold is
  // flown over (the route ends on it).
  EXPECT_FALSE(guidance::find_waypoint(db, "F1")->is_vor_dme);
  EXPECT_FALSE(guidance::find_waypoint(db, "F1")->fly_over);
  EXPECT_TRUE(guidance::find_waypoint(db, "AAA")->is_vor_dme);
  EXPECT_FALSE(guidance::find_waypoint(db, "BBB")->is_vor_dme);
  EXPECT_FALSE(guidance::find_waypoint(db, "KXXX")->fly_over);
  EXPECT_TRUE(guidance::find_waypoint(db, "KXXX/09")->fly_over);
  EXPECT_EQ(guidance::find_waypoint(db, "KXXX/09")->id, "KXXX/09");
  EXPECT_FALSE(guidance::find_waypoint(db, "NOPE").has_value());
}

std::string error_of(const std::string& doc) {
  NavDatabase db;
  try {
    db.load_yaml(doc, "bad.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(NavDatabase, BadInputNamesFileLineFieldAndValueAndChangesNothing) {
  EXPECT_EQ(error_of("fixes:\n  - {id: X, lat: 95, lon: 0}\n"),
            "bad.yaml:2:18: fixes[0].lat: 95 is outside [-90, 90] deg");
  EXPECT_EQ(error_of("fixes:\n  - {id: X, lat: abc, lon: 0}\n"),
            "bad.yaml:2:18: fixes[0].lat: 'abc' is not a number");
  EXPECT_EQ(error_of("fixes:\n  - {id: X, lon: 0}\n"), "bad.yaml:2:5: fixes[0].lat: missing");
  EXPECT_NE(error_of("fixes:\n  - {id: X, from: NOWHERE, radial_true_deg: 1, dme_nm: 1}\n")
                .find("fixes[0].from: unknown navaid 'NOWHERE'"),
            std::string::npos);
  EXPECT_EQ(error_of("navaids:\n  - {id: V, type: TACAN, lat: 1, lon: 1}\n"),
            "bad.yaml:2:19: navaids[0].type: 'TACAN' is not allowed (allowed: VOR, VOR/DME, "
            "VORTAC, DME, NDB)");
  EXPECT_NE(error_of("fixes: [\n").find("bad.yaml:"), std::string::npos);  // YAML syntax
  EXPECT_NE(error_of("- 1\n- 2\n").find("mapping"), std::string::npos);
  EXPECT_EQ(error_of("navaids:\n  - {id: V, name: [1, 2], type: VOR, lat: 1, lon: 1}\n")
                .rfind("bad.yaml:2:", 0),
            0u);  // a list where a name belongs: still a tgf::Error with the line
  // All or nothing: a bad second entry leaves the first one out too.
  NavDatabase db;
  db.load_yaml(kDoc, "ok.yaml");
  EXPECT_THROW(db.load_yaml("fixes:\n  - {id: NEW, lat: 1, lon: 1}\n  - {id: Y, lat: 1}\n", "b"),
               Error);
  EXPECT_EQ(db.fix("NEW"), nullptr);
  EXPECT_EQ(db.fix_count(), 2u);
}

// Runway glide-slope keys (issue 10): gs_angle_deg, tch_ft, ils; ICAO defaults 3 deg / 50 ft.
TEST(NavDatabase, RunwayGlideSlopeKeys) {
  NavDatabase db;
  db.load_yaml(
      "airports:\n  - id: KYYY\n    lat: 40\n    lon: -73\n    runways:\n"
      "      - {id: \"01\", lat: 40, lon: -73, true_course_deg: 10, gs_angle_deg: 3.5, tch_ft: 55}\n"
      "      - {id: \"19\", lat: 40.1, lon: -73, true_course_deg: 190, ils: false}\n",
      "gs.yaml");
  const nav::Airport* a = db.airport("KYYY");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(a->runway("01"), nullptr);
  EXPECT_NEAR(units::rad_to_deg(a->runway("01")->gs_angle_rad), 3.5, 1e-12);
  EXPECT_NEAR(units::m_to_ft(a->runway("01")->tch_m), 55.0, 1e-9);
  EXPECT_TRUE(a->runway("01")->ils);
  EXPECT_NEAR(units::rad_to_deg(a->runway("19")->gs_angle_rad), 3.0, 1e-12);
  EXPECT_NEAR(units::m_to_ft(a->runway("19")->tch_m), 50.0, 1e-9);
  EXPECT_FALSE(a->runway("19")->ils);
  const std::string head = "airports:\n  - id: KZ\n    lat: 40\n    lon: -73\n    runways:\n"
                           "      - {id: \"01\", lat: 40, lon: -73, true_course_deg: 10, ";
  EXPECT_THROW(db.load_yaml(head + "gs_angle_deg: 9}\n", "bad.yaml"), Error);
  EXPECT_THROW(db.load_yaml(head + "tch_ft: 300}\n", "bad.yaml"), Error);
  EXPECT_THROW(db.load_yaml(head + "ils: maybe}\n", "bad.yaml"), Error);
  EXPECT_NE(db.airport("KYYY"), nullptr);  // a refused file changes nothing
}

TEST(NavDatabase, UnknownAndDuplicateKeysAreRefused) {
  EXPECT_EQ(error_of("fixes:\n  - {id: X, lat: 1, lon: 1, altitude: 3}\n"),
            "bad.yaml:2:29: fixes[0].altitude: unknown key (allowed: id, lat, lon, source, from, "
            "radial_true_deg, dme_nm)");
  EXPECT_EQ(error_of("fixes:\n  - {id: X, lat: 1, lon: 1, lat: 2}\n"),
            "bad.yaml:2:29: fixes[0].lat: duplicate key");
  EXPECT_EQ(error_of("fixs: []\n").rfind("bad.yaml:1:1: fixs: unknown key (allowed: region,", 0),
            0u);
}

TEST(NavDatabase, DefwptDefinesAndRedefinesAndRejectsBadPositions) {
  NavDatabase db;
  db.define_fix("MYFIX", {deg_to_rad(40), deg_to_rad(-73)});
  db.define_fix("MYFIX", {deg_to_rad(41), deg_to_rad(-73)});
  EXPECT_NEAR(rad_to_deg(db.point("MYFIX")->pos.lat_rad), 41.0, 1e-12);
  EXPECT_THROW(db.define_fix("", {0, 0}), Error);
  EXPECT_THROW(db.define_fix("P", {deg_to_rad(90), 0}), Error);
  EXPECT_THROW(db.define_fix("N", {std::nan(""), 0}), Error);
}

TEST(NavDatabase, UserFixesAreCappedAndMovingOneIsAlwaysAllowed) {
  // 121,840 DEFWPT grew the heap by 18 MB with no limit (issue 13).
  NavDatabase db;
  EXPECT_EQ(db.max_user_fixes(), nav::kDefaultMaxUserFixes);
  db.set_max_user_fixes(2);
  db.define_fix("ONE", {deg_to_rad(40), deg_to_rad(-73)});
  db.define_fix("TWO", {deg_to_rad(40), deg_to_rad(-72)});
  try {
    db.define_fix("THREE", {deg_to_rad(40), deg_to_rad(-71)});
    ADD_FAILURE() << "the third user fix was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "DEFWPT THREE: 2 user waypoints are defined, the maximum (--max-user-waypoints); "
              "move one of them or raise the limit");
  }
  EXPECT_FALSE(db.point("THREE"));
  db.define_fix("TWO", {deg_to_rad(41), deg_to_rad(-72)});  // moving one is not a new one
  EXPECT_NEAR(rad_to_deg(db.point("TWO")->pos.lat_rad), 41.0, 1e-12);
  EXPECT_EQ(db.user_fix_count(), 2u);
  db.set_max_user_fixes(0);
  EXPECT_THROW(db.define_fix("FOUR", {0, 0}), Error);
}

TEST(NavDatabase, SampleRegionLoadsAndIsSelfConsistent) {
  const NavDatabase db =
      nav::load_navdata_directory(std::string(TGF_SOURCE_DIR) + "/config/navdata");
  EXPECT_GE(db.navaid_count(), 3u);
  EXPECT_LE(db.navaid_count(), 5u);
  EXPECT_GE(db.fix_count(), 24u);
  ASSERT_NE(db.airport("KJFK"), nullptr);
  ASSERT_NE(db.airport("KEWR"), nullptr);
  const auto& g = GeographicLib::Geodesic::WGS84();
  for (const char* apt : {"KJFK", "KEWR"}) {
    const nav::Airport& a = *db.airport(apt);
    EXPECT_GE(a.runways.size(), 2u);
    for (const auto& r : a.runways) {
      // Data-integrity checks (they catch typos in the file, not survey error): every
      // threshold lies within 4 km of the reference point, and the opposite end (reciprocal
      // id) is one runway length away along the true course.
      double s = 0, az1 = 0, az2 = 0;
      g.Inverse(rad_to_deg(a.ref.lat_rad), rad_to_deg(a.ref.lon_rad),
                rad_to_deg(r.threshold.lat_rad), rad_to_deg(r.threshold.lon_rad), s);
      EXPECT_LT(s, 4000.0) << apt << " " << r.id;
      const int num = std::stoi(r.id);
      std::string opp = std::to_string((num + 18 - 1) % 36 + 1);
      if (opp.size() == 1) opp = "0" + opp;
      if (r.id.size() == 3) opp += r.id[2] == 'L' ? 'R' : r.id[2] == 'R' ? 'L' : 'C';
      const nav::Runway* o = a.runway(opp);
      ASSERT_NE(o, nullptr) << apt << " " << r.id << " has no " << opp;
      g.Inverse(rad_to_deg(r.threshold.lat_rad), rad_to_deg(r.threshold.lon_rad),
                rad_to_deg(o->threshold.lat_rad), rad_to_deg(o->threshold.lon_rad), s, az1, az2);
      EXPECT_NEAR(s, r.length_m, 0.01 * r.length_m) << apt << " " << r.id;
      EXPECT_NEAR(units::wrap_pi(deg_to_rad(az1) - r.true_course_rad), 0.0, deg_to_rad(0.5));
      // The runway's magnetic number and its true course agree with the 13 W variation.
      const double mag_deg = rad_to_deg(units::wrap_2pi(r.true_course_rad - a.mag_var_rad));
      EXPECT_NEAR(units::wrap_pi(deg_to_rad(mag_deg - num * 10.0)), 0.0, deg_to_rad(6));
    }
  }
  // Stations and fixes are in the region (within 60 nm of KJFK).
  for (const auto& [id, n] : db.navaids()) {
    const double d = nav::geodesic_inverse(db.airport("KJFK")->ref, n.pos).s_m;
    EXPECT_LT(units::m_to_nm(d), 60.0) << id;
  }
}

}  // namespace
}  // namespace tgf
