// DisOutput alone: the frame adapter (rates scaled by the pace, Frozen bit, IDENT pulse), the
// per-worker buffers sent in one go, and the final deactivated PDUs, into a loopback receiver.
#include "server/dis_output.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "adm/atmosphere.h"
#include "core/earth.h"
#include "dis/appearance.h"
#include "dis/entity_state_pdu.h"
#include "tests/server/flight_support.h"

namespace tgf::server {
namespace {

namespace ip = boost::asio::ip;

/// Entity State PDUs arriving on a loopback socket.
class Receiver {
 public:
  Receiver() : socket_(io_, {ip::make_address("127.0.0.1"), 0}) { socket_.non_blocking(true); }
  std::uint16_t port() const { return socket_.local_endpoint().port(); }
  /// Every ESPDU received until `n` have come or 2 s have passed.
  std::vector<dis::EntityStatePdu> espdus(std::size_t n) {
    std::vector<dis::EntityStatePdu> out;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (out.size() < n && std::chrono::steady_clock::now() < deadline) {
      boost::system::error_code ec;
      const std::size_t got = socket_.receive(boost::asio::buffer(buf_), 0, ec);
      if (ec) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      dis::EntityStatePdu pdu;
      if (dis::decode(std::span<const std::byte>(buf_.data(), got), pdu) == dis::DecodeStatus::ok)
        out.push_back(pdu);
    }
    return out;
  }

 private:
  boost::asio::io_context io_;
  ip::udp::socket socket_;
  std::array<std::byte, 2048> buf_{};
};

class DisOutputTest : public ::testing::Test {
 protected:
  DisOutputConfig to_receiver(bool enabled) const {
    DisOutputConfig c;
    c.enabled = enabled;
    c.udp.address = "127.0.0.1";
    c.udp.port = receiver.port();
    return c;
  }
  dynamics::Environment env;
  Traffic traffic{test::shipped_fleet(), perf::GlobalParams{}, 0.1};
  mutable Receiver receiver;
};

TEST_F(DisOutputTest, FrameRatesFollowThePaceAndFlagsFollowTheRunState) {
  auto f = test::cruising_a320(traffic, "KLM1", 1, env);
  const dis::EntityFrame real = frame_of(*f, env, {.rate_scale = 1.0});
  const dis::EntityFrame fast = frame_of(*f, env, {.rate_scale = 4.0, .frozen = true});
  EXPECT_NEAR(real.v_ned_mps.norm(), 128.6, 0.5);  // 250 kt TAS, no wind
  EXPECT_NEAR(fast.v_ned_mps.norm(), 4.0 * real.v_ned_mps.norm(), 1e-9);
  EXPECT_FALSE(real.appearance.frozen);
  EXPECT_TRUE(fast.appearance.frozen);
  EXPECT_FALSE(real.appearance.landing_lights);  // FL240 is above 10,000 ft
  f->ident_until_s = 18.0;
  EXPECT_TRUE(frame_of(*f, env, {.sim_time_s = 10.0}).transponder.ident);
  EXPECT_FALSE(frame_of(*f, env, {.sim_time_s = 18.0}).transponder.ident);
}

// frame_of hands the updater the sines and cosines derive_motion took for the state's heading
// and bank (and the pitch's): they must be the bits std::sin/cos give for the frame's attitude,
// in a climbing turn where none of the angles is 0.
TEST_F(DisOutputTest, FrameAttitudeTrigIsTheTrigOfTheFrameAttitude) {
  auto f = test::cruising_a320(traffic, "KLM2", 1, env);
  f->aircraft.command_heading(f->aircraft.state().psi_rad + 1.5, control::TurnDirection::right);
  f->aircraft.command_altitude(f->aircraft.state().position.h_m + 2000.0);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    f->aircraft.step(env);
    const dis::EntityFrame fr = frame_of(*f, env, {});
    ASSERT_TRUE(fr.has_attitude_trig);
    const dis::AttitudeTrig want = dis::attitude_trig(fr.attitude);
    EXPECT_EQ(fr.attitude_trig.sin_heading, want.sin_heading);
    EXPECT_EQ(fr.attitude_trig.cos_heading, want.cos_heading);
    EXPECT_EQ(fr.attitude_trig.sin_pitch, want.sin_pitch);
    EXPECT_EQ(fr.attitude_trig.cos_pitch, want.cos_pitch);
    EXPECT_EQ(fr.attitude_trig.sin_bank, want.sin_bank);
    EXPECT_EQ(fr.attitude_trig.cos_bank, want.cos_bank);
    // The updater's ECEF attitude is then the one it would build from the angles.
    dis::EntityFrame plain = fr;
    plain.has_attitude_trig = false;
    EXPECT_EQ(dis::EntityUpdater::kinematics(fr).R_ecef_to_body,
              dis::EntityUpdater::kinematics(plain).R_ecef_to_body);
    checked += std::abs(fr.attitude.bank_rad) > 0.1 && std::abs(fr.attitude.pitch_rad) > 0.01;
  }
  EXPECT_GT(checked, 10);  // the turn and the climb were flown
}

TEST_F(DisOutputTest, SendsWhatEachWorkerEncodedThenTheDeactivation) {
  DisOutput out(to_receiver(true), 2);
  ASSERT_TRUE(out.enabled());
  auto a = test::cruising_a320(traffic, "KLM1", 11, env);
  auto b = test::cruising_a320(traffic, "KLM2", 12, env);
  out.reserve(2);
  out.encode(0, *a, env, {}, 0.0, 0.0);  // first update of each: an ESPDU (and IFF) at once
  out.encode(1, *b, env, {}, 0.0, 0.0);
  const TrafficDelta sent = out.send();
  EXPECT_GE(sent.pdus, 2u);
  EXPECT_EQ(sent.send_errors, 0u);
  auto got = receiver.espdus(2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].entity_id.entity, 11);  // worker 0's buffer first
  EXPECT_EQ(got[1].entity_id.entity, 12);
  for (const auto& p : got) EXPECT_FALSE(dis::AirAppearance::decode(p.appearance).deactivated);

  // Buffers were cleared by send(): nothing new is due at the same instant.
  out.encode(0, *a, env, {}, 0.0, 0.0);
  EXPECT_EQ(out.send().pdus, 0u);

  // The final PDU goes three times (UDP may lose one), one copy now and one per next tick.
  out.deactivate(*a, env, {}, 0.5, 0.5);
  EXPECT_EQ(out.pending_deactivations(), 2u);
  got = receiver.espdus(1);
  for (int tick = 0; tick < 3; ++tick) {
    const auto more = out.send().pdus;
    EXPECT_EQ(more > 0, tick < 2) << "tick " << tick;
    for (const auto& p : receiver.espdus(tick < 2 ? 1 : 0)) got.push_back(p);
  }
  EXPECT_EQ(out.pending_deactivations(), 0u);
  EXPECT_TRUE(receiver.espdus(1).empty());
  ASSERT_EQ(got.size(), 3u);
  for (const auto& p : got) {
    EXPECT_EQ(p.entity_id.entity, 11);
    EXPECT_TRUE(dis::AirAppearance::decode(p.appearance).deactivated);
  }
  ASSERT_NE(out.counters(), nullptr);
  EXPECT_GE(out.counters()->pdus, 5u);
}

TEST_F(DisOutputTest, DeactivateAllSendsEveryCopyRoundByRoundIncludingPendingOnes) {
  DisOutput out(to_receiver(true), 1);
  std::vector<std::unique_ptr<Flight>> flights;
  for (std::uint16_t i = 0; i < 5; ++i)
    flights.push_back(test::cruising_a320(traffic, "KLM" + std::to_string(i), 21 + i, env));
  auto deleted = test::cruising_a320(traffic, "DEL1", 40, env);
  out.deactivate(*deleted, env, {}, 0.0, 0.0);  // copy 1 of 3 now, two pending
  ASSERT_EQ(receiver.espdus(1).size(), 1u);
  const auto start = std::chrono::steady_clock::now();
  out.deactivate_all(flights, env, {}, 1.0, 1.0, /*rate_per_s=*/100.0);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(took, 14.0 / 100.0 - 1e-3);  // 15 sends spread at 100/s: the last one 0.14 s in
  EXPECT_EQ(out.pending_deactivations(), 0u);
  const auto got = receiver.espdus(2 + 15);
  ASSERT_EQ(got.size(), 17u);
  EXPECT_EQ(got[0].entity_id.entity, 40);  // the DEL's pending copies first
  EXPECT_EQ(got[1].entity_id.entity, 40);
  for (std::size_t k = 0; k < 15; ++k) {  // copy-major: 21..25, 21..25, 21..25
    EXPECT_EQ(got[2 + k].entity_id.entity, 21 + k % 5) << k;
    EXPECT_TRUE(dis::AirAppearance::decode(got[2 + k].appearance).deactivated) << k;
  }
}

// Independent reference for the geometric height: the hypsometric equation integrated
// numerically from the sea-level standard pressure up to the pressure of h (ISA in pressure
// altitude, T = T_ISA + dT; BADA 3 section 3.1), with gravity falling as (r/(r+z))^2 (Doc 7488).
double hypsometric_height_m(double h_m, double dT_K) {
  constexpr double r = 6356766.0, R = 287.05287, g0 = 9.80665;
  const int n = 20000;
  double z = 0.0;
  for (int i = 0; i < n; ++i) {
    const double hm = (i + 0.5) * h_m / n;  // pressure-altitude midpoint of the slice
    const double T = atmosphere::conditions(hm, dT_K).T_K;
    const double dlnp =
        std::log(atmosphere::pressure(i * h_m / n) / atmosphere::pressure((i + 1) * h_m / n));
    const double g = g0 * (r / (r + z)) * (r / (r + z));
    z += R * T / g * dlnp;
  }
  return z;
}

// Issue 10: the ESPDU location is the real height on a non-standard day (about 720 ft above a
// pressure altitude of 10,000 ft at ISA +20 K: the "4 % per 10 K" altimeter rule), IFF Mode C
// keeps the pressure altitude.
TEST_F(DisOutputTest, EspduHeightIsGeometricOnAHotDayModeCStaysPressureAltitude) {
  DisOutput out(to_receiver(true), 1);
  dynamics::Environment hot{nullptr, 20.0};
  auto a = test::cruising_a320(traffic, "HOT1", 31, hot);
  const double hp = a->aircraft.state().position.h_m;
  const dis::EntityFrame f = frame_of(*a, hot, {});
  EXPECT_DOUBLE_EQ(f.pressure_alt_m, hp);  // Mode C
  out.reserve(1);
  out.encode(0, *a, hot, {}, 0.0, 0.0);
  out.send();
  const auto got = receiver.espdus(1);
  ASSERT_EQ(got.size(), 1u);
  const earth::Geodetic g =
      earth::reverse(Eigen::Vector3d(got[0].p_ecef_m.x, got[0].p_ecef_m.y, got[0].p_ecef_m.z));
  const double ref = hypsometric_height_m(hp, 20.0);
  EXPECT_NEAR(g.h_m, ref, 0.5);
  EXPECT_GT(g.h_m - hp, 0.06 * hp);  // FL240 at ISA +20: about 8 % higher than pressure altitude
  // A cold day puts the aircraft below its pressure altitude; ISA leaves only the small
  // geopotential-to-geometric term.
  EXPECT_NEAR(frame_of(*a, {nullptr, -20.0}, {}).position.h_m, hypsometric_height_m(hp, -20.0),
              0.5);
  EXPECT_LT(frame_of(*a, {nullptr, -20.0}, {}).position.h_m, hp);
  EXPECT_NEAR(frame_of(*a, env, {}).position.h_m, hypsometric_height_m(hp, 0.0), 0.5);
  // At 10,000 ft (pressure) and ISA +20 about 720 ft high (independent check of the closed form).
  EXPECT_NEAR(units::m_to_ft(atmosphere::geometric_height_m(units::ft_to_m(10000), 20.0)) - 10000,
              units::m_to_ft(hypsometric_height_m(units::ft_to_m(10000), 20.0)) - 10000, 2.0);
}

TEST_F(DisOutputTest, DisabledOutputSendsNothing) {
  DisOutput out(to_receiver(false), 1);
  EXPECT_FALSE(out.enabled());
  auto a = test::cruising_a320(traffic, "KLM1", 1, env);
  out.reserve(1);
  out.encode(0, *a, env, {}, 0.0, 0.0);
  EXPECT_EQ(out.send().pdus, 0u);
  out.deactivate(*a, env, {}, 0.0, 0.0);
  EXPECT_EQ(out.pending_deactivations(), 0u);
  EXPECT_EQ(out.counters(), nullptr);
  EXPECT_TRUE(receiver.espdus(1).empty());
}

}  // namespace
}  // namespace tgf::server
