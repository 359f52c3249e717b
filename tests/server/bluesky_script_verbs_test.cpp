// BlueSky's script verbs (bluesky_script_verbs.h; BlueSky's bluesky/stack/simstack.py):
// SCHEDULE, DELAY, PCALL with REL/ABS and %0.. parameters, IC and RESET, checked on the
// timeline the reader builds: which command runs when.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include <fmt/format.h>

#include "server/bluesky_script_verbs.h"
#include "server/command_parser.h"
#include "server/command_text.h"
#include "server/scenario_script.h"

namespace tgf::server {
namespace {

ScenarioOptions with_files(const std::map<std::string, std::string>& files) {
  ScenarioOptions o;
  o.lenient = true;
  o.read_file = [files](std::string_view name, std::string_view) -> std::optional<ScenarioFile> {
    std::string n(name);
    if (n.size() < 4 || n.substr(n.size() - 4) != ".scn") n += ".scn";
    const auto it = files.find(n);
    if (it == files.end()) return std::nullopt;
    return ScenarioFile{it->second, n};
  };
  return o;
}

// "t line" with the line as tgf writes the command back (command_text.h).
std::string at(double t, std::string_view line) {
  const ParseResult r = parse_command(line);
  if (const auto* e = std::get_if<ParseError>(&r)) ADD_FAILURE() << line << ": " << e->message;
  return fmt::format("{:g} {}", t, to_text(std::get<Command>(r)));
}

// "t line" of every entry, in timeline order.
std::vector<std::string> timeline(const ScenarioScript& s) {
  std::vector<std::string> out;
  for (const auto& e : s.entries) out.push_back(fmt::format("{:g} {}", e.time_s, to_text(e.command)));
  return out;
}

TEST(BlueSkyScriptVerbs, ParsesTimesAsTxt2tim) {
  double t = 0;
  ASSERT_TRUE(parse_bluesky_time("90", t));
  EXPECT_DOUBLE_EQ(t, 90.0);
  ASSERT_TRUE(parse_bluesky_time("01:30.5", t));
  EXPECT_DOUBLE_EQ(t, 90.5);
  ASSERT_TRUE(parse_bluesky_time("1:00:10", t));
  EXPECT_DOUBLE_EQ(t, 3610.0);
  EXPECT_FALSE(parse_bluesky_time("abc", t));
  EXPECT_FALSE(parse_bluesky_time("-5", t));
  // As BlueSky's merge: %1 is replaced inside %10 too (str.replace in order).
  EXPECT_EQ(substitute_parameters("CRE %0 %1 %10", {"KL1", "B744"}), "CRE KL1 B744 B7440");
}

TEST(BlueSkyScriptVerbs, ScheduleAndDelayPlaceTheCommandInTime) {
  const ScenarioScript s = parse_scenario(
      "00:00:00.00>CRE KL1 A320 52 4 90 FL200 250\n"
      "00:00:10.00>SCHEDULE 00:01:00 ALT KL1 FL150\n"
      "00:00:10.00>DELAY 30 SPD KL1 220\n"
      "00:02:00.00>SCHEDULE 60 HDG KL1 180\n",  // a past time runs at the line's time
      "s.scn", with_files({}));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  const auto tl = timeline(s);
  ASSERT_EQ(tl.size(), 4u);
  EXPECT_EQ(tl[1], at(40, "SPD KL1 220"));
  EXPECT_EQ(tl[2], at(60, "ALT KL1 FL150"));
  EXPECT_EQ(tl[3], at(120, "HDG KL1 180"));
}

// A procedure template called twice with parameters, relative to each call's time; one call
// ABS (the template's own times); a missing file is a warned line; the acid-first CALL form.
TEST(BlueSkyScriptVerbs, PcallMergesATemplateWithParametersAtRelativeTimes) {
  const std::map<std::string, std::string> files{
      {"proc/arrival.scn",
       "00:00:00.00>CRE %0 %1 52.0 4.0 090 FL100 250\n"
       "00:00:30.00>%0 ALT FL80\n"},
  };
  const ScenarioScript s = parse_scenario(
      "00:00:00.00>PCALL proc/arrival KL11 A320\n"
      "00:01:00.00>PCALL proc/arrival.scn REL KL22 B738\n"
      "00:02:00.00>PCALL proc/arrival ABS KL33 A320\n"
      "00:02:00.00>PCALL proc/nothere KL44\n"
      "00:03:00.00>CALL KL55 proc/arrival B738\n",
      "main.scn", with_files(files));
  const auto tl = timeline(s);
  ASSERT_EQ(tl.size(), 8u) << s.summary;
  EXPECT_EQ(tl[0], at(0, "CRE KL11 A320 52 4 90 FL100 250"));
  EXPECT_EQ(tl[1], at(30, "ALT KL11 FL80"));
  EXPECT_EQ(tl[2], at(60, "CRE KL22 B738 52 4 90 FL100 250"));
  EXPECT_EQ(tl[3], at(90, "ALT KL22 FL80"));
  EXPECT_EQ(tl[4], at(120, "CRE KL33 A320 52 4 90 FL100 250"));  // ABS: 0 and 30 are past: now
  EXPECT_EQ(tl[5], at(120, "ALT KL33 FL80"));
  EXPECT_EQ(tl[6], at(180, "CRE KL55 B738 52 4 90 FL100 250"));
  EXPECT_EQ(tl[7], at(210, "ALT KL55 FL80"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("main.scn:4: PCALL: no scenario file 'proc/nothere'"),
            std::string::npos)
      << s.warnings[0];
}

// A message about a called file's line (a refusal when it runs, a bad argument) names that
// file and its line, not the file that called it (BlueSky's merge reads the lines from there).
TEST(BlueSkyScriptVerbs, MessagesNameTheFileTheLineIsIn) {
  const std::map<std::string, std::string> files{
      {"proc/arrival.scn",
       "# template\n"
       "00:00:00.00>CRE %0 A320 52.0 4.0 090 FL100 250\n"
       "00:00:10.00>ALT %0 nonsense\n"},
      {"other.scn", "00:00:00.00>CRE NEW1 A320 52 4 90 FL100 250\n"}};
  const ScenarioScript s = parse_scenario(
      "00:00:00.00>CRE KL1 A320 52 4 90 FL200 250\n"
      "00:00:00.00>PCALL proc/arrival KL11\n"
      "00:01:00.00>IC other\n",
      "main.scn", with_files(files));
  ASSERT_EQ(s.entries.size(), 4u) << s.summary;
  EXPECT_EQ(scenario_entry_where("main.scn", s.entries[0]), "main.scn:1: CRE: ");
  EXPECT_EQ(scenario_entry_where("main.scn", s.entries[1]), "proc/arrival.scn:2: CRE: ");
  EXPECT_EQ(scenario_entry_where("main.scn", s.entries[2]), "main.scn:3: IC: ");
  EXPECT_EQ(scenario_entry_where("main.scn", s.entries[3]), "other.scn:1: CRE: ");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].rfind("proc/arrival.scn:3: ALT: ", 0), 0u) << s.warnings[0];
}

TEST(BlueSkyScriptVerbs, PcallOfItselfStopsAtTheNestingLimit) {
  const std::map<std::string, std::string> files{{"loop.scn", "00:00:00.00>PCALL loop\n"}};
  const ScenarioScript s = parse_scenario("00:00:00.00>PCALL loop\n", "m.scn", with_files(files));
  EXPECT_TRUE(s.entries.empty());
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("nested deeper than 16"), std::string::npos) << s.warnings[0];
}

// IC: RESET at its time, the script's later lines dropped, the loaded file's lines from then.
TEST(BlueSkyScriptVerbs, IcResetsAndLoadsTheOtherFile) {
  const std::map<std::string, std::string> files{
      {"other.scn",
       "00:00:00.00>CRE NEW1 A320 52 4 90 FL100 250\n"
       "00:00:20.00>ALT NEW1 FL80\n"}};
  const ScenarioScript s = parse_scenario(
      "00:00:00.00>CRE OLD1 A320 52 4 90 FL100 250\n"
      "00:01:00.00>SCHEDULE 00:05:00 ALT OLD1 FL50\n"
      "00:01:40.00>IC other\n"
      "00:02:00.00>ALT OLD1 FL90\n",
      "ic.scn", with_files(files));
  const auto tl = timeline(s);
  ASSERT_EQ(tl.size(), 4u) << s.summary;
  EXPECT_EQ(tl[0], at(0, "CRE OLD1 A320 52 4 90 FL100 250"));
  EXPECT_EQ(tl[1], at(100, "RESET"));
  EXPECT_EQ(tl[2], at(100, "CRE NEW1 A320 52 4 90 FL100 250"));
  EXPECT_EQ(tl[3], at(120, "ALT NEW1 FL80"));
}

// An IC naming a file that is not there is a bad line: nothing is reset or dropped.
TEST(BlueSkyScriptVerbs, IcOfAMissingFileResetsNothing) {
  const ScenarioScript s = parse_scenario(
      "00:00:00.00>CRE OLD1 A320 52 4 90 FL100 250\n"
      "00:01:40.00>IC nothere\n"
      "00:02:00.00>ALT OLD1 FL90\n",
      "ic.scn", with_files({}));
  const auto tl = timeline(s);
  ASSERT_EQ(tl.size(), 2u) << s.summary;
  EXPECT_EQ(tl[0], at(0, "CRE OLD1 A320 52 4 90 FL100 250"));
  EXPECT_EQ(tl[1], at(120, "ALT OLD1 FL90"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("no scenario file 'nothere'"), std::string::npos) << s.warnings[0];
}

TEST(BlueSkyScriptVerbs, MalformedScriptVerbsAreWarnedBadLines) {
  const ScenarioScript s = parse_scenario(
      "00:00:00.00>SCHEDULE soon ALT KL1 FL100\n"
      "00:00:00.00>DELAY 10\n"
      "00:00:00.00>PCALL\n"
      "00:00:00.00>IC\n",
      "bad.scn", with_files({}));
  EXPECT_TRUE(s.entries.empty());
  ASSERT_EQ(s.warnings.size(), 4u);
  EXPECT_NE(s.warnings[0].find("SCHEDULE: 'soon' is not a time"), std::string::npos);
  EXPECT_EQ(s.skipped.at("bad-argument").at("DELAY"), 1);
  // Without --strict's leniency they are errors.
  ScenarioOptions strict = with_files({});
  strict.lenient = false;
  EXPECT_EQ(parse_scenario("00:00:00.00>DELAY 10\n", "b.scn", strict).errors.size(), 1u);
}

}  // namespace
}  // namespace tgf::server
