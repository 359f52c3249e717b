// Walks the command table and applies every verb's example: simulation verbs to a small
// Simulation (through Simulation::apply, the path the queue takes), after creating the aircraft
// and waypoints the examples name; session verbs to a session's state. Every example must
// answer OK, so a verb whose dispatch is missing (NOT_ALLOWED) or broken (INTERNAL) fails here.
#include <gtest/gtest.h>

#include <string>

#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/commands/session_commands.h"
#include "server/simulation.h"
#include "tests/server/flight_support.h"
#include "tests/server/simulation_support.h"

namespace tgf::server {
namespace {

using test::parsed;

/// A fresh simulation in fast time without DIS, with the nav data (KJFK/04L for ILS), KLM123
/// (unless the example creates it), the route waypoints and a route to capture.
std::unique_ptr<Simulation> prepared_for(const CommandSpec& spec) {
  SimulationConfig c;
  c.as_fast_as_possible = true;
  c.threads = 1;
  c.dis_enabled = false;
  c.stats_interval_s = 0.0;
  c.navdata_dir = TGF_SOURCE_DIR "/config/navdata";
  auto sim = std::make_unique<Simulation>(c, test::shipped_fleet(), perf::GlobalParams{});
  std::vector<std::string> setup = {"DEFWPT SPY 52.54 4.85", "DEFWPT EEL 53.16 6.67",
                                    "DEFWPT TOPPA 53.3 7.5"};
  if (spec.verb != "CRE") {
    setup.push_back("CRE KLM123 A320 52.3 4.76 90 FL240 280");
    setup.push_back("ROUTE KLM123 SPY EEL TOPPA");
  }
  if (spec.verb == "GOAROUND") setup.push_back("ILS KLM123 KJFK/04L");  // on an approach
  if (spec.verb == "TAKEOFF") setup.push_back("CRE DAL12 B738 KJFK/22R");  // parked on a runway
  for (const auto& line : setup) {
    const Reply r = sim->apply(parsed(line));
    EXPECT_TRUE(r.ok) << line << ": " << r.message;
  }
  return sim;
}

TEST(CommandTable, EverySimulationExampleAnswersOkOnASmallSimulation) {
  int applied = 0;
  for (const CommandSpec& spec : command_table()) {
    if (spec.scope != Scope::simulation) continue;
    SCOPED_TRACE(std::string(spec.example));
    auto sim = prepared_for(spec);
    const Reply r = sim->apply(parsed(spec.example));
    EXPECT_NE(r.code == ErrorCode::not_allowed && !r.ok, true) << r.message;
    EXPECT_NE(r.code == ErrorCode::internal && !r.ok, true) << r.message;
    EXPECT_TRUE(r.ok) << to_string(r.code) << " " << r.message;
    ++applied;
  }
  EXPECT_GE(applied, 21);
}

TEST(CommandTable, EverySessionExampleAnswersOkOnASession) {
  int applied = 0;
  for (const CommandSpec& spec : command_table()) {
    if (spec.scope != Scope::session) continue;
    SCOPED_TRACE(std::string(spec.example));
    ReplyFormat format = ReplyFormat::text;
    bool authenticated = false, quitting = false;
    SessionContext ctx{format, authenticated, quitting, "3f9c1a7e5b2d8c4a"};  // AUTH's example token
    const Reply r = spec.session(parsed(spec.example), ctx);
    EXPECT_TRUE(r.ok) << to_string(r.code) << " " << r.message;
    ++applied;
  }
  EXPECT_EQ(applied, 4);
}

TEST(CommandTable, ASessionVerbThatReachesTheSimulationIsNotAllowed) {
  auto sim = prepared_for(*find_command("HELP"));
  const Reply r = sim->apply(parsed("HELP"));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.code, ErrorCode::not_allowed);
}

}  // namespace
}  // namespace tgf::server
