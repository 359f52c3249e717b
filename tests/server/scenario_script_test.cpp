// Scenario scripts in BlueSky's .scn form: times, comments, order, and errors naming the line.
#include "server/scenario_script.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.h"

namespace tgf::server {
namespace {

// In the shape of BlueSky's scenario/*.scn files (README: "HH:MM:SS.hh>COMMAND").
constexpr std::string_view kScript = R"(# arrivals into EHAM
00:00:00.00>CRE KLM123,A320,52.3,4.76,90,FL240,280

0:00:00.00>DEFWPT SPY 52.54 4.85
00:01:30.50>HDG KLM123 270
   # indented comment
00:00:45>ALT KLM123 FL100
01:00:00.00>DEL KLM123
)";

TEST(ScenarioScript, ParsesTimesCommandsAndSortsStably) {
  const ScenarioScript s = parse_scenario(kScript, "arrivals.scn");
  ASSERT_TRUE(s.errors.empty()) << s.errors.front();
  ASSERT_EQ(s.entries.size(), 5u);
  EXPECT_EQ(s.entries[0].line, 2);
  EXPECT_TRUE(std::holds_alternative<CreateAircraft>(s.entries[0].command));
  EXPECT_EQ(s.entries[1].line, 4);  // same time: file order kept
  EXPECT_TRUE(std::holds_alternative<DefineWaypoint>(s.entries[1].command));
  EXPECT_DOUBLE_EQ(s.entries[2].time_s, 45.0);
  EXPECT_TRUE(std::holds_alternative<SetAltitude>(s.entries[2].command));
  EXPECT_DOUBLE_EQ(s.entries[3].time_s, 90.5);
  EXPECT_NEAR(std::get<SetHeading>(s.entries[3].command).hdg_rad, 1.5 * std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(s.entries[4].time_s, 3600.0);
}

TEST(ScenarioScript, TimeStamps) {
  double t = 0;
  EXPECT_TRUE(parse_scenario_time("12:34:56.78", t));
  EXPECT_NEAR(t, 12 * 3600 + 34 * 60 + 56.78, 1e-9);
  EXPECT_TRUE(parse_scenario_time("100:00:00", t));
  EXPECT_DOUBLE_EQ(t, 360000.0);
  // BlueSky's readscn: int(h) * 3600 + int(m) * 60 + float(s); fields after the third ignored.
  EXPECT_TRUE(parse_scenario_time("00:60:00", t));
  EXPECT_DOUBLE_EQ(t, 3600.0);
  EXPECT_TRUE(parse_scenario_time("00:00:75.5", t));
  EXPECT_DOUBLE_EQ(t, 75.5);
  EXPECT_TRUE(parse_scenario_time("0:0:0", t));
  EXPECT_DOUBLE_EQ(t, 0.0);
  EXPECT_TRUE(parse_scenario_time("0:01:02:99", t));
  EXPECT_DOUBLE_EQ(t, 62.0);
  EXPECT_FALSE(parse_scenario_time("00:00", t));
  EXPECT_FALSE(parse_scenario_time("00:00:", t));
  EXPECT_FALSE(parse_scenario_time("-1:00:00", t));
  EXPECT_FALSE(parse_scenario_time("00:00:00.x", t));
}

TEST(ScenarioScript, EveryErrorNamesSourceAndLine) {
  const ScenarioScript s = parse_scenario(
      "00:00:00>CRE KLM1 A320 91 4 90 FL100 250\n"
      "HDG KLM1 90\n"
      "00:0x:00>HDG KLM1 90\n"
      "00:00:10>HELP\n"
      "00:00:10>FOO EHAM\n"
      "00:00:11>HDG KLM1 90\n",
      "bad.scn");
  ASSERT_EQ(s.errors.size(), 5u);
  EXPECT_EQ(s.errors[0].rfind("bad.scn:1: CRE: BAD_ARG lat: '91' is out of range", 0), 0u)
      << s.errors[0];
  EXPECT_EQ(s.errors[1], "bad.scn:2: expected HH:MM:SS.ss>COMMAND");
  EXPECT_EQ(s.errors[2].rfind("bad.scn:3: bad time '00:0x:00'", 0), 0u) << s.errors[2];
  EXPECT_EQ(s.errors[3].rfind("bad.scn:4: NOT_ALLOWED", 0), 0u) << s.errors[3];
  EXPECT_EQ(s.errors[4].rfind("bad.scn:5: UNKNOWN_VERB no command 'FOO'", 0), 0u) << s.errors[4];
  ASSERT_EQ(s.entries.size(), 1u);
  EXPECT_EQ(s.entries[0].line, 6);
  EXPECT_THROW(load_scenario("HDG X 90\n", "x.scn"), Error);
  try {
    load_scenario("00:00:00>HDG X 400\n", "x.scn");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.scn:1: BAD_ARG hdg:"), std::string::npos) << e.what();
  }
}

TEST(ScenarioScript, UnknownBlueSkyVerbsCanBeSkippedWithAWarning) {
  const ScenarioScript s = parse_scenario("00:00:00>PAN EHAM\n00:00:00>ZOOM 4\n00:00:01>OP\r\n",
                                          "bs.scn", {.skip_unknown_verbs = true});
  EXPECT_TRUE(s.errors.empty());
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.warnings[0], "bs.scn:1: skipped PAN (display): only changes BlueSky's display");
  ASSERT_EQ(s.entries.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Resume>(s.entries[0].command));
  EXPECT_EQ(s.summary, "bs.scn: 3 lines read, 1 commands run, skipped: display 2 (PAN 1, ZOOM 1)");
}

// BlueSky's readscn line grammar: CR-only ends, '\\' continuation, inline '#', ';' commands.
TEST(ScenarioScript, BlueSkyLineGrammar) {
  const ScenarioScript s = parse_scenario(
      "00:00:00>CRE KLM1 A320 52 4 90 FL100 250 # created here\r"
      "00:00:01>HDG KLM1 \\\r\n"
      "   180\n"
      "00:00:02>ALT KLM1 FL120; SPD KLM1 260 ;\n"
      "00:00:03>QUIT\n"
      "00:00:04>DEL KLM1\n",
      "g.scn", {.lenient = true});
  ASSERT_TRUE(s.errors.empty()) << s.errors.front();
  ASSERT_EQ(s.entries.size(), 4u);
  EXPECT_EQ(s.entries[1].line, 2);
  EXPECT_NEAR(std::get<SetHeading>(s.entries[1].command).hdg_rad, std::numbers::pi, 1e-12);
  EXPECT_TRUE(std::holds_alternative<SetAltitude>(s.entries[2].command));
  EXPECT_TRUE(std::holds_alternative<SetSpeed>(s.entries[3].command));
  EXPECT_EQ(s.entries[3].line, 4);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_EQ(s.warnings.back().rfind("g.scn:5: QUIT: the script ends here", 0), 0u);
}

// A line BlueSky would run but tgf cannot honour: a warning naming file:line and the verb, and
// the load goes on; without `lenient` (tgf-server --strict) it is an error.
TEST(ScenarioScript, LenientLoadWarnsAndGoesOn) {
  constexpr std::string_view kText =
      "00:00:00>CRE KLM1 A320 52 4 90 FL100 250\n"
      "00:00:00>KLM1 SWTOC ON\n"
      "00:00:00>HDG KLM1 abc\n"
      "00:00:00>RMETHH SPD\n"
      "00:00:05>KLM1 ALT FL150\n";
  const ScenarioScript lenient = parse_scenario(kText, "l.scn", {.lenient = true});
  EXPECT_TRUE(lenient.errors.empty());
  ASSERT_EQ(lenient.entries.size(), 2u);
  ASSERT_EQ(lenient.warnings.size(), 3u);
  EXPECT_EQ(lenient.warnings[0].rfind("l.scn:2: skipped SWTOC (traffic-not-mapped)", 0), 0u)
      << lenient.warnings[0];
  EXPECT_EQ(lenient.warnings[1].rfind("l.scn:3: HDG: BAD_ARG hdg:", 0), 0u) << lenient.warnings[1];
  EXPECT_EQ(lenient.warnings[2].rfind("l.scn:4: skipped RMETHH (conflict-resolution)", 0), 0u)
      << lenient.warnings[2];
  EXPECT_EQ(lenient.summary,
            "l.scn: 5 lines read, 2 commands run, skipped: bad-argument 1 (HDG 1); "
            "conflict-resolution 1 (RMETHH 1); traffic-not-mapped 1 (SWTOC 1)");
  const ScenarioScript strict = parse_scenario(kText, "l.scn");
  EXPECT_EQ(strict.errors.size(), 2u);  // SWTOC and the bad heading
}

}  // namespace
}  // namespace tgf::server
