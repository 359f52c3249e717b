// Issue 13 item 1 as a test: 2,000 aircraft created at once and flown at real time (10 Hz) for
// 12 s, DIS to a receiver with the default 212,992-byte socket buffer on 127.0.0.1. After the
// creation tick (every first PDU at once, which such a receiver cannot hold) every tick sends the
// mean number of datagrams within 5 % (heartbeats spread by their phase, no DR sends: the
// aircraft fly straight and level); the receiver hears every entity's heartbeat, and at the
// clean stop (Simulation::deactivate_all, the server's end of run) the deactivation of every
// one. Before the spread, 2,000 aircraft put up to 6,291 datagrams into one 100 ms bucket and
// such a receiver heard 1,015 of 1,586 deactivations.

#include <gtest/gtest.h>

#include <linux/sock_diag.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "adm/performance/fleet_loader.h"
#include "core/units.h"
#include "dis/appearance.h"
#include "dis/datagram.h"
#include "dis/entity_state_pdu.h"
#include "server/command.h"
#include "server/simulation.h"

namespace tgf::server {
namespace {

using namespace std::chrono_literals;

// A UDP socket on 127.0.0.1 with the kernel's default receive buffer (SO_RCVBUF 106,496, which
// the kernel doubles to 212,992, whatever rmem_default says), drained by its own thread as a
// plain receiver would.
class DefaultReceiver {
 public:
  DefaultReceiver() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    int half = 106'496;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &half, sizeof half);
    timeval tv{.tv_sec = 0, .tv_usec = 20'000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { run(); });
  }
  ~DefaultReceiver() {
    stop_ = true;
    thread_.join();
    ::close(fd_);
  }
  std::uint16_t port() const { return port_; }
  int receive_buffer() const {
    int v = 0;
    socklen_t l = sizeof v;
    ::getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &v, &l);
    return v;
  }
  std::int64_t drops() const {
    std::array<std::uint32_t, SK_MEMINFO_VARS> m{};
    socklen_t l = sizeof m;
    if (::getsockopt(fd_, SOL_SOCKET, SO_MEMINFO, m.data(), &l) != 0) return -1;
    return m[SK_MEMINFO_DROPS];
  }
  /// From now on, entities heard (application, entity) are collected.
  void start_counting() { counting_ = true; }
  std::size_t heard() const {
    std::lock_guard l(m_);
    return heard_.size();
  }
  std::size_t deactivated() const {
    std::lock_guard l(m_);
    return deactivated_.size();
  }
  std::set<std::uint16_t> applications() const {
    std::lock_guard l(m_);
    std::set<std::uint16_t> a;
    for (const auto& [app, n] : heard_) a.insert(app);
    return a;
  }

 private:
  void run() {
    std::array<std::byte, 9000> buf{};
    while (!stop_) {
      const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
      if (n <= 0 || !counting_) continue;
      dis::DatagramReader r({buf.data(), static_cast<std::size_t>(n)});
      std::span<const std::byte> pdu;
      dis::DecodeStatus s{};
      while (r.next(pdu, s) && s == dis::DecodeStatus::ok) {
        if (dis::peek_pdu_type(pdu) != static_cast<std::uint8_t>(dis::PduType::entity_state)) continue;
        dis::EntityStatePdu e;
        if (dis::decode(pdu, e) != dis::DecodeStatus::ok) continue;
        const std::pair<std::uint16_t, std::uint16_t> id{e.entity_id.application, e.entity_id.entity};
        std::lock_guard l(m_);
        heard_.insert(id);
        if (dis::AirAppearance::decode(e.appearance).deactivated) deactivated_.insert(id);
      }
    }
  }
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false}, counting_{false};
  mutable std::mutex m_;
  std::set<std::pair<std::uint16_t, std::uint16_t>> heard_, deactivated_;
  std::thread thread_;
};

TEST(DefaultReceiver, HearsEveryHeartbeatAndEveryDeactivationOfTwoThousandAircraft) {
  constexpr int kAircraft = 2000, kTicks = 120;  // 12 s at 10 Hz: two heartbeat periods and more
  constexpr double kDt = 0.1;
  DefaultReceiver rx;
  ASSERT_EQ(rx.receive_buffer(), 212'992);

  auto types = std::make_shared<perf::TypeCatalog>();
  for (auto& t : perf::load_fleet_directory(TGF_SOURCE_DIR "/config/aircraft"))
    types->add(std::move(t));
  SimulationConfig cfg;
  cfg.dt_s = kDt;
  cfg.as_fast_as_possible = true;  // the test paces the ticks itself, on the wall clock
  cfg.threads = 1;
  cfg.stats_interval_s = 0.0;
  cfg.udp.address = "127.0.0.1";
  cfg.udp.port = rx.port();
  // Heartbeats only: thresholds no straight-and-level flight reaches, so the rate per tick is the
  // heartbeat schedule's (DR-threshold sends stay immediate: tests/dis/heartbeat_spread_test).
  cfg.dis.thresholds.position_m = 1.0e4;
  cfg.dis.thresholds.orientation_rad = 3.0;
  Simulation sim(cfg, types, perf::GlobalParams{});

  // Straight and level at FL300 in still air, 2 nm apart.
  for (int i = 0; i < kAircraft; ++i) {
    CreateAircraft c;
    c.callsign = "RX" + std::to_string(i);
    c.type = "A320";
    c.lat_rad = units::deg_to_rad(40.0 + 0.033 * (i / 50));
    c.lon_rad = units::deg_to_rad(-80.0 + 0.044 * (i % 50));
    c.hdg_rad = units::deg_to_rad(90.0);
    c.alt_m = units::fl_to_m(300);
    c.speed = SpeedTarget::mach(0.78);
    const Reply r = sim.apply(Command{c});
    ASSERT_TRUE(r.ok) << r.message;
  }
  ASSERT_EQ(sim.flights().size(), static_cast<std::size_t>(kAircraft));

  std::vector<std::uint64_t> per_tick;
  std::int64_t drops_after_creation = -1;
  auto next = std::chrono::steady_clock::now();
  for (int k = 0; k < kTicks; ++k) {
    const std::uint64_t before = sim.dis_counters()->datagrams;
    sim.tick();
    per_tick.push_back(sim.dis_counters()->datagrams - before);
    if (k == 0) {
      std::this_thread::sleep_for(300ms);  // the creation burst: lost or not, it is not counted
      rx.start_counting();
      drops_after_creation = rx.drops();
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(kDt));
    std::this_thread::sleep_until(next);
  }
  EXPECT_EQ(sim.dis_counters()->send_errors, 0u);
  EXPECT_EQ(per_tick[0], 2u * kAircraft) << "the first ESPDU and IFF PDU of each";
  // Heartbeat datagrams per tick: ESPDU + IFF of each aircraft once per 5 s, 80 a tick.
  const double mean = 2.0 * kAircraft * kDt / cfg.dis.thresholds.heartbeat_s;
  const auto [lo, hi] = std::minmax_element(per_tick.begin() + 1, per_tick.end());
  EXPECT_GE(static_cast<double>(*lo), 0.95 * mean) << "tick " << (lo - per_tick.begin());
  EXPECT_LE(static_cast<double>(*hi), 1.05 * mean) << "tick " << (hi - per_tick.begin());
  EXPECT_TRUE([&] {
    const auto deadline = std::chrono::steady_clock::now() + 2s;
    while (rx.heard() < kAircraft && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(20ms);
    return rx.heard() == kAircraft;
  }()) << "heard " << rx.heard() << " of " << kAircraft << " entities; drops " << rx.drops();
  const std::int64_t drops_in_run = rx.drops();
  // The spread heartbeats (80 datagrams a tick) never fill the 256 datagrams the buffer holds.
  EXPECT_EQ(drops_in_run, drops_after_creation) << "the receiver dropped heartbeats";

  sim.deactivate_all();  // the clean stop: three copies of each, spread (dis/deactivation_schedule.h)
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (rx.deactivated() < kAircraft && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  EXPECT_EQ(rx.deactivated(), static_cast<std::size_t>(kAircraft))
      << "drops " << rx.drops() << " (before the stop " << drops_in_run << ")";
  RecordProperty("drops_creation_burst", std::to_string(drops_after_creation));
  RecordProperty("drops_creation_burst_and_run", std::to_string(drops_in_run));
  RecordProperty("drops_total", std::to_string(rx.drops()));
}

}  // namespace
}  // namespace tgf::server
