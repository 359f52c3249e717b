// Simulation::tick() makes no heap allocation once warm (DESIGN.md "How data flows": per tick
// nothing allocates): with aircraft created through Simulation::apply, maneuvering, publishing
// DIS to 127.0.0.1 through the worker pool, both running and paused (frozen heartbeats).
// tests/support/alloc_counter.cpp counts this binary's heap allocations.
#include <gtest/gtest.h>

#include "tests/support/alloc_counter.h"

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <thread>

#include "adm/performance/fleet_loader.h"
#include "core/units.h"
#include "server/simulation.h"

namespace {
using tgf::test::g_allocations;
}  // namespace

namespace tgf::server {
namespace {

using units::deg_to_rad;
using units::ft_to_m;
using units::kt_to_mps;

void expect_ok(const Reply& r, const std::string& what) {
  EXPECT_TRUE(r.ok) << what << ": " << r.message;
}

TEST(SimulationTick, WarmTicksAllocateNothingRunningAndPaused) {
  auto types = std::make_shared<perf::TypeCatalog>();
  for (auto& t : perf::load_fleet_directory(TGF_SOURCE_DIR "/config/aircraft"))
    types->add(std::move(t));

  // A local sink, so every send goes somewhere on 127.0.0.1 (it is never read; the kernel drops
  // what does not fit, which the sender does not see).
  boost::asio::io_context io;
  boost::asio::ip::udp::socket sink(
      io, {boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(0)});

  SimulationConfig c;
  c.threads = 2;  // the worker pool takes part (more aircraft than one chunk)
  c.dis_enabled = true;
  c.udp.address = "127.0.0.1";
  c.udp.port = sink.local_endpoint().port();
  c.dis.thresholds.heartbeat_s = 0.02;  // paced clock: frozen heartbeats while paused
  c.stats_interval_s = 0.0;
  Simulation sim(c, types, perf::GlobalParams{});

  const char* kTypes[] = {"A320", "B738", "B744", "AT72", "C172", "CRJ9"};
  const double kAlt_ft[] = {10000, 14000, 33000, 12000, 3000, 18000};
  const double kCas_kt[] = {250, 280, 280, 200, 100, 270};
  constexpr int kAircraft = 150;
  // Routes with crossing restrictions: the vertical guidance plans them every tick (issue 11).
  expect_ok(sim.apply(DefineWaypoint{"VA1", deg_to_rad(40.5), deg_to_rad(-73.0)}), "DEFWPT");
  expect_ok(sim.apply(DefineWaypoint{"VA2", deg_to_rad(41.0), deg_to_rad(-72.5)}), "DEFWPT");
  const long creating0 = g_allocations.load();
  expect_ok(sim.apply(DefineWaypoint{"ALCFIX", deg_to_rad(40.5), deg_to_rad(-73.0)}), "DEFWPT");
  for (int i = 0; i < kAircraft; ++i) {
    const int k = i % 6;
    CreateAircraft cre{.callsign = "ALC" + std::to_string(i),
                       .type = kTypes[k],
                       .lat_rad = deg_to_rad(40.0 + 0.01 * i),
                       .lon_rad = deg_to_rad(-73.0),
                       .hdg_rad = deg_to_rad(3.0 * i),
                       .alt_m = ft_to_m(kAlt_ft[k]),
                       .speed = SpeedTarget::cas_mps(kt_to_mps(kCas_kt[k]))};
    expect_ok(sim.apply(cre), cre.callsign);
    // Something to do for most of them: turn, climb or descend, change speed, ident.
    if (i % 3 == 0)
      expect_ok(sim.apply(SetHeading{cre.callsign, deg_to_rad(3.0 * i + 90.0),
                                     i % 2 ? TurnDirection::left : TurnDirection::right}),
                "HDG");
    if (i % 3 == 1)
      expect_ok(sim.apply(SetAltitude{cre.callsign, cre.alt_m + ft_to_m(i % 2 ? 1000 : -1000),
                                      std::nullopt}),
                "ALT");
    if (i % 4 == 2)
      expect_ok(sim.apply(SetSpeed{cre.callsign, SpeedTarget::cas_mps(kt_to_mps(kCas_kt[k] - 10))}),
                "SPD");
    if (i % 5 == 0) expect_ok(sim.apply(Ident{cre.callsign}), "IDENT");
    if (i % 7 == 3)
      expect_ok(sim.apply(AssignRoute{cre.callsign, {"VA1/A3000", "VA2/FL100/FL340"}}),
                "ROUTE");
    if (i % 7 == 4)  // a hold: entry, racetrack and the holding speed (RouteGuidance)
      expect_ok(sim.apply(HoldAtFix{cre.callsign, "ALCFIX", std::nullopt, std::nullopt,
                                    std::nullopt}),
                "HOLD");
    expect_ok(sim.apply(SetSquawk{cre.callsign, static_cast<std::uint16_t>(01000 + i)}), "SQ");
  }
  expect_ok(sim.apply(SetWind{0, 0, std::nullopt, deg_to_rad(270), kt_to_mps(30)}), "WIND");
  ASSERT_EQ(sim.aircraft_count(), static_cast<std::size_t>(kAircraft));
  ASSERT_GT(g_allocations.load(), creating0) << "the counter does not see allocations";

  sim.tick();  // warm-up: buffers reserved for this many aircraft
  const auto pdus0 = sim.dis_counters()->pdus;
  const long running0 = g_allocations.load();
  for (int k = 0; k < 200; ++k) sim.tick();
  const long running = g_allocations.load() - running0;
  const auto pdus1 = sim.dis_counters()->pdus;
  EXPECT_EQ(running, 0) << "allocations in 200 running ticks of " << kAircraft << " aircraft";
  EXPECT_GT(pdus1 - pdus0, static_cast<std::uint64_t>(kAircraft)) << "nothing was published";
  EXPECT_EQ(sim.dis_counters()->send_errors, 0u);
  EXPECT_NEAR(sim.sim_time_s(), 201 * c.dt_s, 1e-9);

  expect_ok(sim.apply(Pause{}), "PAUSE");
  sim.tick();  // warm-up of the paused path
  const long paused0 = g_allocations.load();
  for (int k = 0; k < 50; ++k) {
    sim.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // lets the heartbeat fall due
  }
  const long paused = g_allocations.load() - paused0;
  EXPECT_EQ(paused, 0) << "allocations in 50 paused ticks";
  EXPECT_GT(sim.dis_counters()->pdus, pdus1) << "no frozen heartbeats were published";
  EXPECT_NEAR(sim.sim_time_s(), 201 * c.dt_s, 1e-9) << "time moved while paused";

  expect_ok(sim.apply(Resume{}), "OP");
  const long resumed0 = g_allocations.load();
  for (int k = 0; k < 50; ++k) sim.tick();
  EXPECT_EQ(g_allocations.load() - resumed0, 0) << "allocations after OP";
}

}  // namespace
}  // namespace tgf::server
