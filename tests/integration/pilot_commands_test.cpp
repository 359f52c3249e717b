// Pilot commands end to end: a real tgf-server is told HDG / ALT / SPD / PAUSE / OP / WIND / RATE
// on its control socket, and the aircraft's answer is read back from the DIS it publishes
// (ESPDUs decoded with dis/, positions and velocities converted with GeographicLib). Expected
// values come from the commands and from the ICAO standard atmosphere, never from tgf's output.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

#include "core/units.h"
#include "dis/appearance.h"
#include "dis/iff_pdu.h"
#include "server_process_support.h"

namespace tgf::itest {
namespace {

using units::ft_to_m;
using units::kt_to_mps;


// Waits for the first ESPDU of `cs` and returns how many have come so far.
// The HDG tests compare the DIS (true) heading with the commanded one: headings true (the
// shipped New York nav data would make them magnetic, 13 deg apart; magnetic_commands_test).
RigOptions true_headings(RigOptions o) {
  o.scenario_yaml = "name: itest\nenvironment: {headings: true}\n";
  return o;
}

std::size_t wait_heard(ServerRig& rig, const std::string& cs) {
  EXPECT_TRUE(eventually([&] { return rig.dis.count(cs) > 0; })) << cs << " never heard on DIS";
  return rig.dis.count(cs);
}

// Sends a heading command and checks the decoded turn: every step goes the expected way, the
// total change is `expected_change_deg`, and afterwards the heading stays within 2 deg.
void expect_turn(ServerRig& rig, const std::string& cs, const std::string& command,
                 double target_deg, double expected_change_deg) {
  const std::size_t from = rig.dis.count(cs);
  ASSERT_TRUE(is_ok(rig.control->request(command))) << command;
  ASSERT_TRUE(eventually([&] {
    const auto v = rig.dis.latest(cs);
    return v && std::abs(angle_diff_deg(v->heading_deg, target_deg)) < 1.0 &&
           std::abs(v->bank_deg) < 0.5;
  })) << command
      << ": the heading never settled on " << target_deg;
  const std::size_t settled = rig.dis.count(cs);
  ASSERT_TRUE(eventually([&] { return rig.dis.count(cs) >= settled + 30; }));
  const auto h = rig.dis.history(cs);
  const double sign = expected_change_deg > 0 ? 1.0 : -1.0;
  double total = 0.0, worst_against = 0.0;
  for (std::size_t i = from + 1; i < settled; ++i) {
    const double d = angle_diff_deg(h[i - 1].heading_deg, h[i].heading_deg);
    total += d;
    worst_against = std::min(worst_against, sign * d);
  }
  EXPECT_NEAR(total, expected_change_deg, 2.0) << command << ": turned the wrong amount";
  EXPECT_GT(worst_against, -0.5) << command << ": turned against the commanded direction";
  for (std::size_t i = settled; i < h.size(); ++i)
    ASSERT_LT(std::abs(angle_diff_deg(h[i].heading_deg, target_deg)), 2.0)
        << command << ": heading left the target after settling (PDU " << i << ")";
}

TEST(PilotCommands, HdgTurnsTheShorterWayAndSettles) {
  ServerRig rig(true_headings(rig_at(20)));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  ASSERT_TRUE(is_ok(rig.control->request("CRE TURN1 A320 40.0 -73.0 90 10000 250")));
  wait_heard(rig, "TURN1");
  EXPECT_NEAR(rig.dis.latest("TURN1")->heading_deg, 90.0, 0.1);
  expect_turn(rig, "TURN1", "HDG TURN1 150", 150.0, 60.0);
  expect_turn(rig, "TURN1", "HDG TURN1 100", 100.0, -50.0);
}

TEST(PilotCommands, HdgWithLeftOrRightTurnsTheLongWayWhenTold) {
  ServerRig rig(true_headings(rig_at(20)));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  ASSERT_TRUE(is_ok(rig.control->request("CRE TURN2 A320 40.0 -73.0 90 10000 250")));
  wait_heard(rig, "TURN2");
  expect_turn(rig, "TURN2", "HDG TURN2 0 R", 0.0, 270.0);  // shortest would be left
  expect_turn(rig, "TURN2", "HDG TURN2 90 L", 90.0, -270.0);
}

TEST(PilotCommands, AltClimbsAndLevelsOffThenDescendsAtTheGivenRate) {
  ServerRig rig(rig_at(20));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  const std::string cs = "CLB1";
  ASSERT_TRUE(is_ok(rig.control->request("CRE CLB1 A320 40.0 -73.0 90 8000 250")));
  const std::size_t from = wait_heard(rig, cs);
  EXPECT_NEAR(rig.dis.latest(cs)->h_m, ft_to_m(8000), 1.0);
  const auto lights = [&] {
    return dis::AirAppearance::decode(rig.dis.latest(cs)->pdu.appearance).landing_lights;
  };
  EXPECT_TRUE(lights()) << "landing lights below 10,000 ft";

  ASSERT_TRUE(is_ok(rig.control->request("ALT CLB1 11000")));
  const double target_m = ft_to_m(11000);
  ASSERT_TRUE(eventually([&] {
    const auto v = rig.dis.latest(cs);
    return v && std::abs(v->h_m - target_m) < ft_to_m(30) && std::abs(v->v_up_mps) < 0.3;
  })) << "never levelled at 11000 ft";
  EXPECT_FALSE(lights()) << "landing lights off above 10,000 ft";
  const std::size_t level = rig.dis.count(cs);
  ASSERT_TRUE(eventually([&] { return rig.dis.count(cs) >= level + 30; }));
  auto h = rig.dis.history(cs);
  double peak = 0.0, max_climb = 0.0;
  for (std::size_t i = from; i < h.size(); ++i) {
    peak = std::max(peak, h[i].h_m);
    max_climb = std::max(max_climb, h[i].v_up_mps);
    if (i > from) {
      EXPECT_GT(h[i].h_m, h[i - 1].h_m - 0.5) << "altitude went down in a climb";
    }
  }
  EXPECT_GT(max_climb, units::fpm_to_mps(500)) << "no real climb";
  EXPECT_LT(peak, target_m + ft_to_m(100)) << "overshoot";
  for (std::size_t i = level; i < h.size(); ++i) EXPECT_NEAR(h[i].h_m, target_m, ft_to_m(50));
  // Mode C of the IFF PDU reports the same pressure altitude, in 100 ft steps.
  const auto iff = rig.dis.iff_history(cs);
  ASSERT_FALSE(iff.empty());
  const auto mode_c = dis::mode_c_altitude_ft(iff.back().parameters[4]);
  ASSERT_TRUE(mode_c);
  EXPECT_NEAR(*mode_c, 11000.0, 100.0);

  // ALT with a rate: the decoded vertical speed in the steady part is the commanded one.
  const std::size_t down = rig.dis.count(cs);
  ASSERT_TRUE(is_ok(rig.control->request("ALT CLB1 9000 1000")));
  ASSERT_TRUE(eventually([&] {
    const auto v = rig.dis.latest(cs);
    return v && std::abs(v->h_m - ft_to_m(9000)) < ft_to_m(30) && std::abs(v->v_up_mps) < 0.3;
  })) << "never levelled at 9000 ft";
  h = rig.dis.history(cs);
  std::vector<double> vs;
  for (std::size_t i = down; i < h.size(); ++i)
    if (h[i].h_m < ft_to_m(10500) && h[i].h_m > ft_to_m(9500)) vs.push_back(h[i].v_up_mps);
  // Heartbeats plus DR updates in the 1000 ft band; with rates scaled by the pace the receiver's
  // extrapolation holds, so this is mostly the 1 s heartbeat of the test config.
  ASSERT_GE(vs.size(), 6u);
  std::nth_element(vs.begin(), vs.begin() + static_cast<long>(vs.size() / 2), vs.end());
  EXPECT_NEAR(vs[vs.size() / 2], -units::fpm_to_mps(1000), units::fpm_to_mps(100));
}

TEST(PilotCommands, SpdReachesTheCommandedCasAndGroundSpeed) {
  ServerRig rig(rig_at(20));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  const std::string cs = "SPD1";
  ASSERT_TRUE(is_ok(rig.control->request("CRE SPD1 A320 40.0 -73.0 0 10000 250")));
  wait_heard(rig, cs);
  const double h_m = rig.dis.latest(cs)->h_m;
  EXPECT_NEAR(rig.dis.latest(cs)->ground_speed_mps(), isa_cas_to_tas_mps(kt_to_mps(250), h_m),
              kt_to_mps(1.0));

  ASSERT_TRUE(is_ok(rig.control->request("SPD SPD1 290")));
  const double tas_mps = isa_cas_to_tas_mps(kt_to_mps(290), h_m);
  std::string pos;
  ASSERT_TRUE(eventually(
      [&] {
        pos = rig.control->request("POS SPD1");
        const auto cas = reply_number(pos, "cas");
        const auto v = rig.dis.latest(cs);
        return cas && std::abs(*cas - 290.0) < 1.0 && v &&
               std::abs(v->ground_speed_mps() - tas_mps) < kt_to_mps(2.0);
      },
      kLongWait, 200ms))
      << "last POS: " << pos;
  EXPECT_NEAR(rig.dis.latest(cs)->h_m, h_m, ft_to_m(100)) << "speed change held the altitude";
}

TEST(PilotCommands, PauseFreezesPositionsAndOpMovesThemAgain) {
  ServerRig rig(rig_at(10));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  const std::string cs = "FRZ1";
  ASSERT_TRUE(is_ok(rig.control->request("CRE FRZ1 A320 40.0 -73.0 45 10000 250")));
  wait_heard(rig, cs);
  EXPECT_FALSE(rig.dis.latest(cs)->frozen());

  ASSERT_TRUE(is_ok(rig.control->request("PAUSE")));
  ASSERT_TRUE(eventually([&] { return rig.dis.latest(cs)->frozen(); }))
      << "no ESPDU with the Frozen bit";
  const auto first = *rig.dis.latest(cs);
  const std::size_t at = rig.dis.count(cs);
  const std::string pos_before = rig.control->request("POS FRZ1");
  // Paused, the ESPDUs come at the heartbeat (1 s here): wait for three more.
  ASSERT_TRUE(eventually([&] { return rig.dis.count(cs) >= at + 3; }))
      << "the heartbeat stopped while paused";
  const auto h = rig.dis.history(cs);
  for (std::size_t i = at - 1; i < h.size(); ++i) {
    EXPECT_TRUE(h[i].frozen()) << "PDU " << i;
    EXPECT_EQ(h[i].pdu.p_ecef_m, first.pdu.p_ecef_m) << "moved while paused, PDU " << i;
  }
  EXPECT_EQ(rig.control->request("POS FRZ1"), pos_before);
  EXPECT_NE(rig.control->request("STATUS").find(" paused "), std::string::npos);

  ASSERT_TRUE(is_ok(rig.control->request("OP")));
  ASSERT_TRUE(eventually([&] {
    const auto v = rig.dis.latest(cs);
    const double dx = v->pdu.p_ecef_m.x - first.pdu.p_ecef_m.x,
                 dy = v->pdu.p_ecef_m.y - first.pdu.p_ecef_m.y,
                 dz = v->pdu.p_ecef_m.z - first.pdu.p_ecef_m.z;
    return !v->frozen() && std::sqrt(dx * dx + dy * dy + dz * dz) > 100.0;
  })) << "did not move again after OP";
  EXPECT_NE(rig.control->request("POS FRZ1"), pos_before);
  EXPECT_NE(rig.control->request("STATUS").find(" running "), std::string::npos);
}

TEST(PilotCommands, WindChangesTheGroundTrackOfASteadyAircraft) {
  ServerRig rig(rig_at(10));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  const std::string cs = "WND1";
  ASSERT_TRUE(is_ok(rig.control->request("CRE WND1 A320 40.0 -73.0 0 10000 250")));
  wait_heard(rig, cs);
  EXPECT_NEAR(angle_diff_deg(0.0, rig.dis.latest(cs)->track_deg()), 0.0, 0.2) << "calm: track";

  ASSERT_TRUE(is_ok(rig.control->request("WIND 40.0 -73.0 * 270 50")));
  // Wind from 270 blows towards the east: ground velocity = TAS north + 50 kt east.
  const auto tas_kt = reply_number(rig.control->request("POS WND1"), "tas");
  ASSERT_TRUE(tas_kt);
  const double expected_track = units::rad_to_deg(std::atan2(50.0, *tas_kt));
  const double expected_gs = kt_to_mps(std::hypot(50.0, *tas_kt));
  ASSERT_TRUE(eventually([&] {
    const auto v = rig.dis.latest(cs);
    return std::abs(angle_diff_deg(v->track_deg(), expected_track)) < 0.3 &&
           std::abs(v->ground_speed_mps() - expected_gs) < kt_to_mps(1.5);
  })) << "track "
      << rig.dis.latest(cs)->track_deg() << " expected " << expected_track;
  EXPECT_NEAR(angle_diff_deg(0.0, rig.dis.latest(cs)->heading_deg), 0.0, 0.5)
      << "the heading is held; only the track moves";
}

// Simulated time advanced between two STATUS replies, and the wall time between them.
struct Pace {
  double sim_s, wall_s;
};
std::optional<double> status_time_s(const std::string& status) {
  if (status.rfind("OK t=", 0) != 0) return std::nullopt;
  return std::strtod(status.c_str() + 5, nullptr);
}
Pace measure_pace(ControlClient& c, std::chrono::milliseconds span) {
  const auto t1 = status_time_s(c.request("STATUS"));
  const auto w1 = Clock::now();
  std::this_thread::sleep_for(span);
  const std::string s2 = c.request("STATUS");
  const auto w2 = Clock::now();
  const auto t2 = status_time_s(s2);
  EXPECT_TRUE(t1 && t2) << s2;
  return {t2.value_or(0) - t1.value_or(0), std::chrono::duration<double>(w2 - w1).count()};
}

TEST(PilotCommands, RateChangesThePace) {
  ServerRig rig(rig_at(10));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  auto& c = *rig.control;
  ASSERT_TRUE(is_ok(c.request("CRE RTE1 A320 40.0 -73.0 0 10000 250")));
  EXPECT_EQ(c.request("RATE 0.5"), "OK rate 0.50");
  EXPECT_NE(c.request("STATUS").find(" rate=0.50 "), std::string::npos);
  // The pacer never runs ahead of the rate (a loaded machine can only make it slower), and
  // the simulation time is a whole number of 0.1 s steps: allow one step and a reply's lag.
  const Pace slow = measure_pace(c, 2000ms);
  EXPECT_GT(slow.sim_s, 0.0) << "stopped at RATE 0.5";
  EXPECT_LE(slow.sim_s, 0.5 * slow.wall_s + 0.2) << "faster than RATE 0.5";

  EXPECT_EQ(c.request("RATE 20"), "OK rate 20.00");
  const Pace fast = measure_pace(c, 1000ms);
  EXPECT_LE(fast.sim_s, 20.0 * fast.wall_s + 0.2);
  // At rate 20 one light aircraft needs 200 tiny ticks per second; even a starved process
  // manages a tenth of that, and RATE 0.5 could not produce more than 0.5 s per second.
  EXPECT_GT(fast.sim_s, 2.0 * fast.wall_s) << "RATE 20 did not speed the simulation up";
}

}  // namespace
}  // namespace tgf::itest
