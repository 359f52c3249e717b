// The ILS verb end to end: a real tgf-server is cleared "ILS callsign KJFK/04L" on a 30 deg
// intercept vector (seed 10.2.2.2) and its DIS track is checked against the runway of
// config/navdata/new_york.yaml (threshold 40.62200 N 73.78560 W, true course 31.1 deg, 12,079
// ft): it captures the localizer, tracks the extended centreline (0.05 nm, the B738 closed-loop
// tests reach 0.02 nm; positions from GeographicLib::Rhumb, never from tgf's guidance), lands
// and at the end of its roll leaves the traffic: its last ESPDU is deactivated, on the runway,
// LIST no longer shows it and the log says where it left the runway (seed 5.2.3, (5.55)).
// Also the scenario's navigation.ils switch (a route ending at the threshold: localizer only).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <GeographicLib/Rhumb.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/units.h"
#include "server_process_support.h"

namespace tgf::itest {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

constexpr double kIlsThrLat = 40.62200, kIlsThrLon = -73.78560, kIlsCourseDeg = 31.1;

struct Centreline {
  double cross_nm, along_nm;  ///< + right of the inbound course; + past the threshold
};
Centreline centreline(double lat, double lon) {
  const GeographicLib::Rhumb& rh = GeographicLib::Rhumb::WGS84();
  double s12 = 0, azi = 0;
  rh.Inverse(kIlsThrLat, kIlsThrLon, lat, lon, s12, azi);
  const double a = units::deg_to_rad(azi - kIlsCourseDeg);
  return {units::m_to_nm(s12 * std::sin(a)), units::m_to_nm(s12 * std::cos(a))};
}

TEST(IlsApproach, InterceptsTracksTheLocalizerAndHoldsTheRunwayHeading) {
  ServerRig rig(rig_at(20));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  auto& c = *rig.control;
  // 16 nm out on the extended centreline, 2 nm left of it, heading course + 30.
  const GeographicLib::Rhumb& rh = GeographicLib::Rhumb::WGS84();
  double lat0 = 0, lon0 = 0, lat = 0, lon = 0;
  rh.Direct(kIlsThrLat, kIlsThrLon, kIlsCourseDeg + 180, units::nm_to_m(16), lat0, lon0);
  rh.Direct(lat0, lon0, kIlsCourseDeg - 90, units::nm_to_m(2), lat, lon);
  char cre[128];
  std::snprintf(cre, sizeof cre, "CRE LOC1 B738 %.6f %.6f %.1f 3000 220", lat, lon,
                kIlsCourseDeg + 30);
  ASSERT_THAT(c.request(cre), StartsWith("OK"));
  ASSERT_TRUE(eventually([&] { return rig.dis.count("LOC1") > 0; }));

  EXPECT_THAT(c.request("ILS NOPE KJFK/04L"), StartsWith("ERR UNKNOWN_CALLSIGN "));
  EXPECT_THAT(c.request("ILS LOC1 KJFK/99X"), StartsWith("ERR UNKNOWN_WAYPOINT "));
  EXPECT_THAT(c.request("ILS LOC1 KJFK"), StartsWith("ERR UNKNOWN_WAYPOINT "));  // not a runway
  EXPECT_THAT(c.request("ILS LOC1 KJFK/13R"), StartsWith("ERR REJECTED "));  // ils: false
  EXPECT_THAT(c.request("GOAROUND LOC1"), StartsWith("ERR REJECTED "));     // not on an ILS
  EXPECT_THAT(c.request("ILS LOC1"), StartsWith("ERR ARG_COUNT "));
  EXPECT_THAT(c.request("POS LOC1"), HasSubstr(" nav heading_hold"));  // nothing changed
  EXPECT_THAT(
      c.request("ILS LOC1 KJFK/04L"),
      AllOf(StartsWith("OK LOC1 cleared ILS KJFK/04L course 031"), HasSubstr("intercepts")));

  ASSERT_TRUE(eventually([&] {
    const auto p = c.request("POS LOC1");
    return p.find(" nav route_following to KJFK/04L") != std::string::npos &&
           p.find(" on localizer KJFK/04L") != std::string::npos;
  })) << c.request("POS LOC1");

  // Established: from 6 nm to 1 nm out, on the centreline and on the course.
  double worst_nm = 0, worst_hdg = 0;
  int samples = 0;
  ASSERT_TRUE(eventually(
      [&] {
        const auto v = rig.dis.latest("LOC1");
        if (!v) return false;
        const Centreline d = centreline(v->lat_deg, v->lon_deg);
        if (d.along_nm > -6 && d.along_nm < -1) {
          worst_nm = std::max(worst_nm, std::abs(d.cross_nm));
          worst_hdg = std::max(worst_hdg, std::abs(angle_diff_deg(v->heading_deg, kIlsCourseDeg)));
          ++samples;
        }
        return v->deactivated();  // landed, rolled out and removed
      },
      std::chrono::seconds(240), std::chrono::milliseconds(5)));
  std::printf("ILS KJFK/04L: %d samples 6..1 nm, worst %.4f nm, worst heading %.2f deg\n", samples,
              worst_nm, worst_hdg);
  EXPECT_GT(samples, 10);
  EXPECT_LT(worst_nm, 0.05);
  EXPECT_LT(worst_hdg, 2.0);

  // The final, deactivated ESPDU: on the runway (past the threshold, short of its far end),
  // on the runway course, slower than on the approach.
  const auto last = rig.dis.latest("LOC1");
  ASSERT_TRUE(last && last->deactivated());
  const Centreline end = centreline(last->lat_deg, last->lon_deg);
  std::printf("LOC1 removed %.2f nm past the threshold, %.3f nm off the centreline, %.1f kt\n",
              end.along_nm, end.cross_nm, units::mps_to_kt(last->ground_speed_mps()));
  EXPECT_GT(end.along_nm, 0.0);
  EXPECT_LT(end.along_nm, units::m_to_nm(units::ft_to_m(12079)));
  EXPECT_LT(std::abs(end.cross_nm), 0.05);
  EXPECT_LT(std::abs(angle_diff_deg(last->heading_deg, kIlsCourseDeg)), 1.0);
  EXPECT_THAT(c.request("POS LOC1"), StartsWith("ERR UNKNOWN_CALLSIGN "));
  EXPECT_THAT(c.request("LIST"), Not(HasSubstr("LOC1")));
  EXPECT_TRUE(rig.server->wait_for_log("LOC1 landed on KJFK/04L")) << rig.server->log();
  EXPECT_EQ(rig.dis.decode_errors(), 0u);
}

// A scenario route ending at the runway threshold flies its localizer, with the ILS error on for
// the scenario and off for one aircraft (navigation.ils); fast time, read back from the trace.
TEST(IlsApproach, ScenarioRouteEndingAtTheThresholdFliesTheLocalizer) {
  const GeographicLib::Rhumb& rh = GeographicLib::Rhumb::WGS84();
  double flat = 0, flon = 0, a0 = 0, o0 = 0, alat = 0, alon = 0;
  rh.Direct(kIlsThrLat, kIlsThrLon, kIlsCourseDeg + 180, units::nm_to_m(12), flat, flon);  // FINAL
  rh.Direct(kIlsThrLat, kIlsThrLon, kIlsCourseDeg + 180, units::nm_to_m(16), a0, o0);
  rh.Direct(a0, o0, kIlsCourseDeg + 90, units::nm_to_m(1.5), alat, alon);  // 1.5 nm right
  char yaml[1024];
  std::snprintf(yaml, sizeof yaml,
                "name: ils\n"
                "environment:\n  navigation: {source: gps, ils: true}\n"
                "waypoints:\n  - {name: FINAL, lat: %.6f, lon: %.6f}\n"
                "aircraft:\n"
                "  - {callsign: ILSON, type: B738, lat: %.6f, lon: %.6f, heading_deg: %.1f, "
                "alt: 3000, speed: 220, route: [FINAL, KJFK/04L]}\n"
                "  - {callsign: ILSOFF, type: B738, lat: %.6f, lon: %.6f, heading_deg: %.1f, "
                "alt: 3000, speed: 220, route: [FINAL, KJFK/04L], navigation: {ils: false}}\n",
                flat, flon, alat, alon, kIlsCourseDeg, alat, alon, kIlsCourseDeg);
  TempDir dir;
  const auto scenario = dir.write("ils.yaml", yaml);
  const auto config = dir.write("server.yaml", "logging:\n  stats_interval_s: 0\n");
  const auto trace = dir.path() / "trace.csv";
  const RunResult r =
      run_server({"--config", config.string(), "--fleet", TGF_SOURCE_DIR "/config/aircraft",
                  "--scenario", scenario.string(), "--fast-time", "--duration", "360", "--trace",
                  trace.string(), "--no-control", "--no-dis"},
                 dir);
  ASSERT_TRUE(r.status && r.status->exited && r.status->code == 0) << r.output;

  std::ifstream in(trace);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  ASSERT_EQ(line.rfind("time_s,callsign,type,lat_deg,lon_deg,", 0), 0u) << line;
  std::map<std::string, double> worst_nm, last_along_nm, last_hdg;
  std::map<std::string, int> samples;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() < 11) continue;
    const Centreline d = centreline(std::stod(f[3]), std::stod(f[4]));
    if (d.along_nm > -6 && d.along_nm < -1) {
      worst_nm[f[1]] = std::max(worst_nm[f[1]], std::abs(d.cross_nm));
      ++samples[f[1]];
    }
    last_along_nm[f[1]] = d.along_nm;
    last_hdg[f[1]] = std::stod(f[10]);
  }
  for (const std::string cs : {"ILSON", "ILSOFF"}) {
    SCOPED_TRACE(cs);
    std::printf("%s: %d samples 6..1 nm, worst %.4f nm, end %.1f nm past, heading %.2f\n",
                cs.c_str(), samples[cs], worst_nm[cs], last_along_nm[cs], last_hdg[cs]);
    EXPECT_GT(samples[cs], 10);
    EXPECT_LT(worst_nm[cs], 0.05);
    EXPECT_GT(last_along_nm[cs], 1.0) << "never passed the threshold";
    EXPECT_LT(std::abs(angle_diff_deg(last_hdg[cs], kIlsCourseDeg)), 1.0);
  }
}

}  // namespace
}  // namespace tgf::itest
