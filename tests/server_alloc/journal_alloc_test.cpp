// A journaled simulation's ticks allocate nothing either (DESIGN.md: per tick nothing
// allocates): driven by tick() without the pacer, every paced tick's DIS time differs from the
// predicted one, so each tick writes a journal time record (the worst case of a re-anchoring
// run); running and paused. tests/support/alloc_counter.cpp counts this binary's allocations.
#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/support/alloc_counter.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "adm/performance/fleet_loader.h"
#include "server/command_parser.h"
#include "server/journal_writer.h"
#include "server/simulation.h"

namespace tgf::server {
namespace {

using tgf::test::g_allocations;

TEST(JournaledTick, TicksThatWriteTimeRecordsAllocateNothing) {
  auto types = std::make_shared<perf::TypeCatalog>();
  for (auto& t : perf::load_fleet_directory(TGF_SOURCE_DIR "/config/aircraft"))
    types->add(std::move(t));
  SimulationConfig c;
  c.threads = 1;
  c.dis_enabled = false;
  c.stats_interval_s = 0.0;  // paced clock (not as fast as possible): time records
  Simulation sim(c, types, perf::GlobalParams{});
  const auto file = std::filesystem::temp_directory_path() /
                    ("tgf_journal_alloc_" + std::to_string(::getpid()) + ".journal");
  JournalHeader h;
  h.clock = JournalClock::paced;
  sim.set_journal(std::make_unique<JournalWriter>(file, h));
  for (const char* line : {"CRE ALC1 A320 40.0 -73.0 90 FL100 250", "HDG ALC1 180 R",
                           "CRE ALC2 B738 40.1 -73.1 270 FL200 280", "ALT ALC2 FL150"}) {
    auto parsed = parse_command(line);
    ASSERT_TRUE(std::holds_alternative<Command>(parsed)) << line;
    ASSERT_TRUE(sim.apply(std::get<Command>(parsed)).ok) << line;
  }
  sim.tick();  // warm-up
  const long before = g_allocations.load();
  for (int k = 0; k < 100; ++k) {
    sim.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the clock moves off the step
  }
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in 100 journaled ticks";

  std::ifstream in(file);
  std::ostringstream read;
  read << in.rdbuf();
  const std::string text = read.str();
  std::filesystem::remove(file);
  std::size_t times = 0;
  for (auto at = text.find("\ntime "); at != std::string::npos; at = text.find("\ntime ", at + 1))
    ++times;
  EXPECT_GE(times, 90u) << "the test did not exercise the time records";
}

}  // namespace
}  // namespace tgf::server
