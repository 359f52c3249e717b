// The environment and simulation-control verbs on the parts alone.
#include "server/commands/sim_control_commands.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "tests/server/command_context_support.h"

namespace tgf::server {
namespace {

TEST(SimControlCommands, PauseAndResumeTheRunState) {
  test::ContextParts p;
  ASSERT_TRUE(p.run("PAUSE").ok);
  EXPECT_TRUE(p.run_state.paused);
  EXPECT_TRUE(p.run("STATUS").data.at("paused").get<bool>());
  const Reply op = p.run("OP");
  ASSERT_TRUE(op.ok);
  EXPECT_EQ(op.message, "running");
  EXPECT_FALSE(p.run_state.stopped());
  p.run_state.dis_frozen = true;  // a DIS Stop/Freeze outranks OP
  EXPECT_EQ(p.run("OP").message, "resumed (still frozen by DIS Stop/Freeze)");
  EXPECT_TRUE(p.run_state.stopped());
}

TEST(SimControlCommands, StatusCountsTraceAndRecordWriteErrors) {
  test::ContextParts p;
  EXPECT_NE(p.run("STATUS").message.find(" trace_errors=0 record_errors=0"), std::string::npos);
  p.run_state.trace_write_errors = 3;  // what Simulation counts from its TraceWriter
  p.run_state.record_write_errors = 5;
  const Reply r = p.run("STATUS");
  EXPECT_NE(r.message.find(" trace_errors=3 record_errors=5"), std::string::npos) << r.message;
  EXPECT_EQ(r.data.at("trace_errors").get<int>(), 3);
  EXPECT_EQ(r.data.at("record_errors").get<int>(), 5);
}

TEST(SimControlCommands, RateSetsThePace) {
  test::ContextParts p;
  ASSERT_TRUE(p.run("RATE 2").ok);
  EXPECT_EQ(p.run_state.pacer.speed(), 2.0);
  EXPECT_EQ(p.run("STATUS").data.at("rate").get<double>(), 2.0);
}

TEST(SimControlCommands, WindAtOneAltitudeReplacesOnlyThatLayer) {
  test::ContextParts p;
  ASSERT_TRUE(p.run("WIND 52.3 4.76 FL100 270 40").ok);
  ASSERT_TRUE(p.run("WIND 52.3 4.76 FL300 250 90").ok);
  ASSERT_TRUE(p.run("WIND 52.3 4.76 FL100 280 30").ok);
  ASSERT_EQ(p.airspace.wind_layers.size(), 2u);
  ASSERT_TRUE(p.run("WIND 52.3 4.76 * 270 35").ok);  // one wind at every altitude
  ASSERT_EQ(p.airspace.wind_layers.size(), 1u);
  EXPECT_NEAR(p.airspace.wind_layers[0].speed_mps, units::kt_to_mps(35.0), 1e-9);
}

}  // namespace
}  // namespace tgf::server
