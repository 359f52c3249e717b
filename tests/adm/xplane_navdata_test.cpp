// BlueSky's / X-Plane's text nav data, in files written for this test in those formats (the
// field layout of BlueSky's loadnavdata_txt.py); positions checked against GeographicLib.
#include "adm/navigation/xplane_navdata.h"

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/units.h"

namespace tgf::nav {
namespace {

using units::deg_to_rad;
using units::rad_to_deg;

constexpr std::string_view kNav =
    "I\n"
    "810 Version - a header line, skipped\n"
    "\n"
    "2  52.50000000  004.80000000      0   381 150    0.0 TST  TEST NDB\n"
    "3  52.54000000  004.85000000     26 11330 100   -2.0 TST  TEST VOR-DME\n"
    "12  52.54000000  004.85000000     26 11330 100    0.0 TST  TEST VOR-DME\n"
    "3  51.00000000  003.00000000     10 11420 100    1.5 ONE  LONE VOR\n"
    "12  51.00000100  003.00000000     10 11420 100    0.0 ONE  LONE DME\n"
    "4  52.30000000  004.70000000     -9 11030  18  184.1 ILS  EHAM 18R ILS-cat-I\n"
    "13  50.00000000  002.00000000     50 11500 100    0.0 TCN  A TACAN\n"
    "99\n";

TEST(XPlaneNavdata, NavaidsByTypeWithVorDmePairs) {
  NavDatabase db;
  const TextNavCounts c = read_xplane_nav(kNav, "nav.dat", db);
  EXPECT_EQ(db.navaid_count(), 3u);  // TST, ONE, TCN; the ILS is not read (as BlueSky)
  const Navaid* tst = db.navaid("TST");
  ASSERT_NE(tst, nullptr);
  EXPECT_EQ(tst->type, NavaidType::vor_dme);  // the VOR replaced the NDB of its id
  EXPECT_NEAR(rad_to_deg(tst->pos.lat_rad), 52.54, 1e-12);
  EXPECT_NEAR(tst->freq_mhz, 113.30, 1e-9);  // 11330 in 10 kHz
  EXPECT_NEAR(tst->elev_m, 26 * 0.3048, 1e-9);
  EXPECT_NEAR(rad_to_deg(tst->mag_var_rad), -2.0, 1e-12);
  EXPECT_EQ(tst->name, "TEST VOR-DME");
  EXPECT_EQ(db.navaid("ONE")->type, NavaidType::vor_dme);  // its DME stands 0.1 m away
  EXPECT_EQ(db.navaid("TCN")->type, NavaidType::vortac);
  EXPECT_EQ(c.added, 3u);
  EXPECT_EQ(c.duplicates, 1u);  // the NDB TST
  EXPECT_FALSE(db.navaid("ILS"));
}

TEST(XPlaneNavdata, FixesAndAirports) {
  NavDatabase db;
  const TextNavCounts f = read_xplane_fix(
      "I\n600 Version header\n 52.123456  004.500000 ABCDE\n-33.950000  151.180000 SOUTH\n"
      " 10.000000  010.000000 ABCDE\n99\n",
      "fix.dat", db);
  EXPECT_EQ(f.added, 2u);
  EXPECT_EQ(f.duplicates, 1u);
  EXPECT_NEAR(rad_to_deg(db.fix("ABCDE")->pos.lon_rad), 4.5, 1e-12);  // the first one kept
  EXPECT_NEAR(rad_to_deg(db.fix("SOUTH")->pos.lat_rad), -33.95, 1e-12);
  read_bluesky_airports(
      "# code,name,lat,lon,class,maxrunway, country code, elevation in ft\n"
      "XXAA, Test Field, 52.309, 4.764, Large, 12467, NL,-11 \n"
      "XXBB, Shut Field, 50.0, 5.0, Closed, , NL, \n"
      "XXCC, No Elevation, 51.5, -0.5, Small, , GB, \n",
      "airports.dat", db);
  EXPECT_EQ(db.airport_count(), 2u);
  EXPECT_NEAR(db.airport("XXAA")->elev_m, -11 * 0.3048, 1e-9);
  EXPECT_NEAR(rad_to_deg(db.airport("XXCC")->ref.lon_rad), -0.5, 1e-12);
  EXPECT_FALSE(db.airport("XXBB"));
  // The point names a CRE or route finds.
  EXPECT_EQ(db.point("XXAA")->kind, PointKind::airport);
}

TEST(XPlaneNavdata, RunwayThresholdsFromAptDat) {
  NavDatabase db;
  read_bluesky_airports("XXAA, Test Field, 52.309, 4.764, Large, 12467, NL,-11\n", "a", db);
  // Row 100: width surface shoulder smooth lights edge signs, then each end: id lat lon
  // displaced_m overrun_m markings approach tdz reil. End 18 displaced 300 m; grass (3) skipped.
  const std::string apt =
      "I\n1000 Version\n\n"
      "1 -11 0 0 XXAA Test Field\n"
      "100 45.00 1 0 0.25 1 2 1 18 52.3300000 4.7400000 300 0 3 0 1 0 "
      "36 52.3000000 4.7400000 0 0 3 0 1 0\n"
      "100 30.00 3 0 0.25 0 0 0 09 52.31 4.70 0 0 1 0 0 0 27 52.31 4.72 0 0 1 0 0 0\n"
      "1 10 0 0 XXNEW New Field\n"
      "100 45.00 2 0 0.25 1 2 1 04 40.0 -74.0 0 0 3 0 1 0 22 40.01 -73.99 0 0 3 0 1 0\n"
      "99\n";
  const TextNavCounts c = read_xplane_apt(apt, "apt.dat", db);
  EXPECT_EQ(c.added, 4u);
  const Airport* a = db.airport("XXAA");
  ASSERT_EQ(a->runways.size(), 2u);
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  double s12 = 0, az1 = 0, az2 = 0, lat = 0, lon = 0;
  g.Inverse(52.33, 4.74, 52.30, 4.74, s12, az1, az2);
  g.Direct(52.33, 4.74, az1, 300.0, lat, lon);
  const Runway* r18 = a->runway("18");
  ASSERT_NE(r18, nullptr);
  EXPECT_NEAR(rad_to_deg(r18->threshold.lat_rad), lat, 1e-9);
  EXPECT_NEAR(rad_to_deg(r18->true_course_rad), 180.0, 1e-9);
  EXPECT_NEAR(r18->length_m, s12 - 300.0, 1e-6);
  EXPECT_NEAR(rad_to_deg(a->runway("36")->true_course_rad), 0.0, 1e-9);
  EXPECT_NEAR(r18->elev_m, -11 * 0.3048, 1e-9);
  EXPECT_FALSE(a->runway("09"));  // grass
  EXPECT_EQ(db.point("XXAA/18")->kind, PointKind::runway_threshold);
  // An airport only apt.dat knows: its reference point is the first runway's midpoint.
  const Airport* n = db.airport("XXNEW");
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->name, "New Field");
  EXPECT_NEAR(rad_to_deg(n->ref.lat_rad), 40.005, 1e-4);
}

TEST(XPlaneNavdata, ABadLineNamesItAndChangesNothing) {
  NavDatabase db;
  read_xplane_fix(" 52.000000  004.000000 KEEP\n", "fix.dat", db);
  try {
    read_xplane_fix(" 52.000000  004.000000 NEWFX\n 53.00000x  004.000000 BAD\n", "fix.dat", db);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fix.dat:2: latitude '53.00000x' is not a number"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(db.fix("NEWFX"));
  EXPECT_THROW(read_xplane_nav("3  95.0 4.0 0 11330 100 0.0 BAD BAD VOR\n", "nav.dat", db), Error);
  EXPECT_THROW(read_xplane_nav("3  52.0 4.0 0\n", "nav.dat", db), Error);
  EXPECT_THROW(read_bluesky_airports("XXAA, name, north, 4.0, Large\n", "airports.dat", db),
               Error);
  EXPECT_THROW(read_xplane_apt("1 0 0 0 XXAA n\n100 45 1 0\n", "apt.dat", db), Error);
  EXPECT_EQ(db.fix_count(), 1u);
  EXPECT_EQ(db.navaid_count(), 0u);
  EXPECT_EQ(db.airport_count(), 0u);
}

TEST(XPlaneNavdata, DirectoryReadsTextFilesThenYaml) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "tgf_xplane_navdata_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "fix.dat") << " 52.000000  004.000000 ALPHA\n 53.000000  005.000000 BRAVO\n";
  std::ofstream(dir / "nav.dat") << std::string(kNav);
  std::ofstream(dir / "local.yaml") << "fixes:\n  - {id: BRAVO, lat: 10.0, lon: 20.0}\n";
  const NavDatabase db = load_navdata_directory(dir.string());
  EXPECT_NEAR(rad_to_deg(db.fix("ALPHA")->pos.lat_rad), 52.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(db.fix("BRAVO")->pos.lat_rad), 10.0, 1e-12);  // the YAML redefines it
  EXPECT_EQ(db.navaid("TST")->type, NavaidType::vor_dme);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tgf::nav
