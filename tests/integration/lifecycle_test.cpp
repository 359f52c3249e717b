// The life of a tgf-server process: a .scn script runs on time (read back from the CSV trace),
// shutdown (SIGTERM, or --duration in real time) deactivates every aircraft on the wire and
// exits 0, and bad start-up input makes it exit non-zero naming what was wrong.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "server_process_support.h"
#include "startup_error_support.h"

namespace tgf::itest {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    rows.push_back(std::move(cells));
  }
  return rows;
}

// The arguments every stand-alone run needs: our fleet and a config without periodic logging.
std::vector<std::string> server_args(const TempDir& dir, const std::filesystem::path& scenario) {
  const auto config = dir.write("server.yaml", "logging:\n  stats_interval_s: 0\n");
  return {"--config",   config.string(),  "--fleet", TGF_SOURCE_DIR "/config/aircraft",
          "--scenario", scenario.string()};
}

TEST(Lifecycle, ScnScriptRunsOnTime) {
  TempDir dir;
  const auto scn = dir.write("timed.scn",
                             "# a BlueSky script: verbs tgf lacks are skipped with a warning\n"
                             "00:00:00.00>PAN KJFK\n"
                             "00:00:05.00>CRE SCN1 A320 40.0 -73.0 90 8000 250\n"
                             "00:00:10.00>ALT SCN1 12000\n");
  auto args = server_args(dir, scn);
  const auto trace = dir.path() / "trace.csv";
  args.insert(args.end(), {"--fast-time", "--duration", "30", "--trace", trace.string(),
                           "--no-control", "--no-dis"});
  const auto r = run_server(args, dir);
  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_EQ(r.status->code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("PAN"));  // the skipped line is reported

  const auto rows = read_csv(trace);
  ASSERT_GT(rows.size(), 2u);
  ASSERT_EQ(rows[0][0], "time_s");
  ASSERT_EQ(rows[0][5], "alt_ft");
  ASSERT_EQ(rows[0][9], "vs_fpm");
  std::vector<std::vector<std::string>> scn1;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].size() > 9 && rows[i][1] == "SCN1") scn1.push_back(rows[i]);
  ASSERT_FALSE(scn1.empty()) << "SCN1 never appeared in the trace";
  const double first_t = std::stod(scn1.front()[0]);
  EXPECT_GE(first_t, 5.0) << "created before 00:00:05";
  EXPECT_LE(first_t, 6.5) << "not created at 00:00:05 (trace every 1 s)";
  double last_t = 0.0, alt_at_end = 0.0;
  for (const auto& row : scn1) {
    const double t = std::stod(row[0]), alt = std::stod(row[5]), vs = std::stod(row[9]);
    if (t <= 10.0) {
      EXPECT_NEAR(alt, 8000.0, 1.0) << "climbing before 00:00:10 (t=" << t << ")";
      EXPECT_NEAR(vs, 0.0, 20.0) << "t=" << t;
    }
    if (t >= 15.0) {
      EXPECT_GT(vs, 500.0) << "not climbing after 00:00:10 (t=" << t << ")";
    }
    last_t = t;
    alt_at_end = alt;
  }
  EXPECT_NEAR(last_t, 30.0, 1.0);
  EXPECT_GT(alt_at_end, 8300.0);
}

TEST(Lifecycle, YamlScenarioAircraftAndCommandsRunOnTime) {
  TempDir dir;
  const auto yaml =
      dir.write("timed.yaml",
                "environment: {headings: true}\n"  // the trace's heading is true
                "aircraft:\n"
                "  - {callsign: YML1, type: B738, lat: 40, lon: -73, heading_deg: 90, "
                "alt: FL200, speed: 280, time: \"00:00:03\"}\n"
                "commands:\n"
                "  - {time: \"00:00:08\", command: \"HDG YML1 180\"}\n");
  auto args = server_args(dir, yaml);
  const auto trace = dir.path() / "trace.csv";
  args.insert(args.end(), {"--fast-time", "--duration", "120", "--trace", trace.string(),
                           "--no-control", "--no-dis"});
  const auto r = run_server(args, dir);
  ASSERT_TRUE(r.status && r.status->exited && r.status->code == 0) << r.output;
  const auto rows = read_csv(trace);
  ASSERT_EQ(rows[0][10], "heading_deg");
  bool seen = false;
  double last_hdg = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].size() <= 10 || rows[i][1] != "YML1") continue;
    const double t = std::stod(rows[i][0]), hdg = std::stod(rows[i][10]);
    if (!seen) {
      EXPECT_GE(t, 3.0) << "created before 00:00:03";
      EXPECT_LE(t, 4.5) << "not created at 00:00:03";
    }
    seen = true;
    if (t <= 8.0) {
      EXPECT_NEAR(hdg, 90.0, 0.01) << "turning before 00:00:08 (t=" << t << ")";
    }
    if (t >= 14.0 && t <= 20.0) {
      EXPECT_GT(hdg, 92.0) << "not turning right after 00:00:08 (t=" << t << ")";
    }
    last_hdg = hdg;
  }
  ASSERT_TRUE(seen) << "YML1 never appeared in the trace";
  EXPECT_NEAR(last_hdg, 180.0, 1.0) << "did not settle on the commanded heading";
}

TEST(Lifecycle, DisVersionExerciseAndSiteOptionsReachTheWire) {
  RigOptions o;
  o.scenario_yaml =
      "aircraft:\n  - {callsign: V6A, type: A320, lat: 40, lon: -73, heading_deg: 0, alt: 9000, "
      "speed: 250, squawk: 4321}\n";
  o.extra_args = {"--dis-version", "6", "--exercise", "5", "--site", "11", "--app", "22"};
  o.connect = false;
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  ASSERT_TRUE(eventually([&] {
    return rig.dis.count("V6A") > 0 && !rig.dis.iff_history("V6A").empty();
  })) << rig.server->log();
  const auto v = *rig.dis.latest("V6A");
  EXPECT_EQ(v.pdu.version, 6);
  EXPECT_EQ(v.pdu.exercise_id, 5);
  EXPECT_EQ(v.pdu.entity_id.site, 11);
  EXPECT_EQ(v.pdu.entity_id.application, 22);
  const auto iff = rig.dis.iff_history("V6A").back();
  EXPECT_EQ(iff.version, 6);
  EXPECT_EQ(iff.emitter, v.pdu.entity_id);
  EXPECT_EQ(iff.parameters[2] & 0x0FFF, 04321);
  EXPECT_FALSE(iff.mode_s.has_value()) << "v6 has no standard Mode S layer";
}

// The SISO-REF-010 type each shipped fleet type went out with before the mapping moved from the
// aircraft files to the server's table (config/aircraft/*.yaml at commit a787565): unchanged on
// the wire, heard by an independent decoder of the real server's datagrams.
TEST(Lifecycle, EveryShippedTypeKeepsItsEntityTypeOnTheWire) {
  const std::map<std::string, dis::EntityType> expected{
      {"A320", {1, 2, 71, 87, 32, 1, 8}},  {"AT72", {1, 2, 71, 87, 22, 1, 0}},
      {"B738", {1, 2, 225, 87, 32, 5, 8}}, {"B744", {1, 2, 225, 88, 34, 1, 0}},
      {"B77W", {1, 2, 225, 88, 32, 2, 0}}, {"C172", {1, 2, 225, 85, 11, 1, 0}},
      {"C550", {1, 2, 225, 86, 32, 0, 0}}, {"CRJ9", {1, 2, 39, 87, 32, 3, 0}},
      {"DH8D", {1, 2, 39, 87, 22, 1, 0}},  {"E75L", {1, 2, 29, 87, 32, 1, 0}},
      {"MD82", {1, 2, 225, 87, 32, 2, 0}},
  };
  RigOptions o;
  o.scenario_yaml = "aircraft:\n";
  int i = 0;
  for (const auto& [code, type] : expected) {
    const int kt = code == "C172" ? 100 : code == "AT72" || code == "DH8D" ? 200 : 250;
    o.scenario_yaml += "  - {callsign: ET" + code + ", type: " + code +
                       ", lat: 40, lon: " + std::to_string(-73.0 + 0.1 * i++) +
                       ", heading_deg: 0, alt: 5000, speed: " + std::to_string(kt) + "}\n";
  }
  o.connect = false;
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  ASSERT_TRUE(eventually([&] {
    for (const auto& [code, type] : expected)
      if (rig.dis.count("ET" + code) == 0) return false;
    return true;
  })) << rig.server->log();
  for (const auto& [code, type] : expected) {
    const auto v = *rig.dis.latest("ET" + code);
    EXPECT_EQ(v.pdu.entity_type, type) << code;
    EXPECT_EQ(v.pdu.alt_entity_type, type) << code;
  }
}

// Every marking heard must end with a deactivated ESPDU.
void expect_all_deactivated(const DisReceiver& dis, const std::vector<std::string>& callsigns) {
  for (const auto& cs : callsigns) {
    EXPECT_TRUE(eventually(
        [&] {
          const auto v = dis.latest(cs);
          return v && v->deactivated();
        },
        10s))
        << cs << " was not deactivated on the wire";
  }
}

constexpr const char* kThreeAircraft =
    "name: three\n"
    "aircraft:\n"
    "  - {callsign: SD1, type: A320, lat: 40.0, lon: -73.0, heading_deg: 90, alt: 10000, "
    "speed: 250}\n"
    "  - {callsign: SD2, type: B738, lat: 40.1, lon: -73.0, heading_deg: 180, alt: FL200, "
    "speed: 290}\n"
    "  - {callsign: SD3, type: C172, lat: 40.2, lon: -73.0, heading_deg: 270, alt: 3000, "
    "speed: 100}\n";

TEST(Lifecycle, SigtermDeactivatesEveryAircraftAndExitsZero) {
  RigOptions o;
  o.scenario_yaml = kThreeAircraft;
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  const std::vector<std::string> all{"SD1", "SD2", "SD3"};
  ASSERT_TRUE(eventually([&] {
    for (const auto& cs : all)
      if (rig.dis.count(cs) == 0) return false;
    return true;
  })) << "not every aircraft was heard";
  for (const auto& cs : all) EXPECT_FALSE(rig.dis.latest(cs)->deactivated()) << cs;
  rig.server->terminate();
  const auto st = rig.server->wait_exit();
  ASSERT_TRUE(st && st->exited) << rig.server->log();
  EXPECT_EQ(st->code, 0) << rig.server->log();
  expect_all_deactivated(rig.dis, all);
  EXPECT_THAT(rig.server->log(),
              AllOf(HasSubstr("3 aircraft deactivated"), HasSubstr("clean stop")));
  EXPECT_EQ(rig.dis.decode_errors(), 0u);
}

TEST(Lifecycle, DurationEndsARealTimeRunAndDeactivatesEveryAircraft) {
  RigOptions o;
  o.scenario_yaml = kThreeAircraft;
  o.extra_args = {"--duration", "4"};  // at 10x: under a second of wall time
  o.connect = false;
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  const auto st = rig.server->wait_exit();
  ASSERT_TRUE(st && st->exited) << rig.server->log();
  EXPECT_EQ(st->code, 0) << rig.server->log();
  expect_all_deactivated(rig.dis, {"SD1", "SD2", "SD3"});
  EXPECT_THAT(rig.server->log(), HasSubstr("stopped at t=4.0s"));
}

// A start-up that must fail: exit status non-zero (not a signal) and every `needles` in the
// output.

TEST(Lifecycle, MalformedScenarioFileIsAStartUpError) {
  TempDir dir;
  const auto bad = dir.write("broken.yaml", "name: broken\naircraft:\n  - {callsign: X1, type\n");
  auto args = server_args(dir, bad);
  args.insert(args.end(), {"--no-control", "--no-dis"});
  expect_startup_error(args, dir, {"broken.yaml", "YAML"});
}

TEST(Lifecycle, UnknownKeyInScenarioIsAStartUpError) {
  TempDir dir;
  const auto bad = dir.write("typo.yaml", "name: typo\nairplanes: []\n");
  auto args = server_args(dir, bad);
  args.insert(args.end(), {"--no-control", "--no-dis"});
  expect_startup_error(args, dir, {"typo.yaml", "airplanes"});
}

TEST(Lifecycle, UnknownAircraftTypeInScenarioIsAStartUpError) {
  TempDir dir;
  const auto bad = dir.write("unknown-type.yaml",
                             "aircraft:\n"
                             "  - {callsign: OK1, type: A320, lat: 40, lon: -73, heading_deg: 0, "
                             "alt: 9000, speed: 250}\n"
                             "  - {callsign: BAD1, type: ZZZZ, lat: 40, lon: -73, heading_deg: 0, "
                             "alt: 9000, speed: 250}\n");
  auto args = server_args(dir, bad);
  args.insert(args.end(), {"--no-control", "--no-dis"});
  expect_startup_error(args, dir, {"unknown-type", ":3", "UNKNOWN_TYPE", "ZZZZ"});
}

TEST(Lifecycle, AircraftAboveItsCeilingInScenarioIsAStartUpError) {
  TempDir dir;
  const auto bad = dir.write("too-high.scn", "00:00:00>CRE HI1 C172 40 -73 0 FL300 100\n");
  auto args = server_args(dir, bad);
  args.insert(args.end(), {"--no-control", "--no-dis", "--strict"});
  expect_startup_error(args, dir, {"too-high", ":1", "REJECTED", "ceiling"});
}

// Without --strict a .scn loads as BlueSky loads it: the CRE above the ceiling is created at
// the nearest flyable state with a warning naming the line and the limit, the rest of the
// script runs, and a HOLD in a fast-time run without a control socket ends the run with a
// message instead of waiting forever.
TEST(Lifecycle, ScnLoadsAsBlueSkyDoesWithoutStrict) {
  TempDir dir;
  const auto scn = dir.write("lenient.scn",
                             "00:00:00>CRE HI1 C172 40 -73 0 FL300 100\n"
                             "00:00:00>CRE OK1 A320 40 -73 0 FL200 250\n"
                             "00:00:10>HOLD\n");
  auto args = server_args(dir, scn);
  args.insert(args.end(), {"--fast-time", "--duration", "600", "--no-control", "--no-dis"});
  const auto r = run_server(args, dir);
  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_EQ(r.status->code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("lenient.scn:1: CRE: 30000 ft is above the C172 ceiling"));
  EXPECT_THAT(r.output, HasSubstr("created at the ceiling"));
  EXPECT_THAT(r.output, HasSubstr("nothing can resume it"));
  EXPECT_THAT(r.output, HasSubstr("stopped at t=10.0s"));
}

TEST(Lifecycle, BadDisDestinationIsAStartUpError) {
  TempDir dir;
  const auto scn = dir.write("empty.yaml", "name: empty\n");
  // Each message names the option or the value that is wrong.
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
      {"127.0.0.1:99999", {"--dis-dest", "99999"}},
      {"127.0.0.1", {"--dis-dest", "HOST:PORT"}},
      {"not an address:3000", {"DIS", "'not an address' is not an IP address"}}};
  for (const auto& [dest, needles] : cases) {
    SCOPED_TRACE(dest);
    auto args = server_args(dir, scn);
    args.insert(args.end(), {"--no-control", "--dis-dest", dest});
    expect_startup_error(args, dir, needles);
  }
}

TEST(Lifecycle, NonLoopbackControlWithoutATokenIsAStartUpError) {
  TempDir dir;
  const auto scn = dir.write("empty.yaml", "name: empty\n");
  auto args = server_args(dir, scn);
  args.insert(args.end(), {"--no-dis", "--control", "0.0.0.0:0"});
  expect_startup_error(args, dir, {"0.0.0.0", "not loopback", "token"});
}

TEST(Lifecycle, UnknownServerConfigKeyIsAStartUpError) {
  TempDir dir;
  const auto scn = dir.write("empty.yaml", "name: empty\n");
  const auto config = dir.write("bad-config.yaml", "dis:\n  heartbeat: 5\n");
  expect_startup_error({"--config", config.string(), "--fleet", TGF_SOURCE_DIR "/config/aircraft",
                        "--scenario", scn.string(), "--no-dis", "--no-control"},
                       dir, {"bad-config.yaml", "heartbeat"});
}

}  // namespace
}  // namespace tgf::itest
