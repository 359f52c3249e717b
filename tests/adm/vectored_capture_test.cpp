// Issue 11 item 7, seed 12.6 ("it cannot change the heading"): the real A320 (open fleet,
// adm/aircraft) 10 nm west of a northbound route on a 045 vector is given three waypoints and then
// INTERCEPT, as the control socket does it (commands a few seconds apart, ticks in between).
// Cross-track truth from GeographicLib (lateral_sim_support.h).
// Thresholds: heading within 1 deg of the vector until the merge (12.6); after the merge
// |XTE| < 0.1 nm within N s, N = dpsi / omega + 3 tau: the merge turn (intercept angle dpsi at the
// 30 deg nominal bank, omega = g tan 30 / V_TAS) then three time constants of the tracking law
// [8:1.3]-[8:1.5] linearised, tau = 2 r_t / (pi V_G), r_t = V_G^2 / (g tan 30) (about 20 + 50 s
// here); overshoot past the leg below 0.05 nm (digest AT-12-12's "no overshoot" [P]); and
// then the leg tracked within 0.02 nm, as an aircraft that starts on it does.
// The second case is the server's flow before this fix: the first ADDWPT started a DIRECT to it
// and the capture then flew the leg as that DIRECT (a line from the merge point to the next fix,
// 0.3-0.65 nm off the leg for minutes).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "adm/dynamics/wind_field.h"
#include "adm/guidance/route_guidance.h"
#include "core/units.h"
#include "fleet_support.h"
#include "lateral_sim_support.h"

namespace tgf {
namespace {

using guidance::GuidanceMode;
using guidance::NavConfig;
using guidance::RouteGuidance;
using units::deg_to_rad;
using units::m_to_nm;
using units::nm_to_m;
using units::rad_to_deg;

nav::LatLon pos_of(const Aircraft& ac) {
  return {ac.state().position.lat_rad, ac.state().position.lon_rad};
}

struct CaptureRun {
  double max_hdg_dev_deg = 0;  // |heading - 045| from INTERCEPT to the merge
  double merge_t_s = -1;
  double settle_t_s = -1;       // first time after the merge from which |XTE| < 0.1 nm for good
  double worst_after_nm = 0;    // largest |XTE| once 0.1 nm was first reached
  double overshoot_nm = 0;      // largest excursion past the leg (east of it)
  double final_nm = 0;
  double tracked_nm = 0;        // largest |XTE| from merge + 2N on
  double n_s = 0;               // N of the header
  bool intercept_ok = false;
};

// Route W1 (4 nm south of abeam) -> W2 -> W3 due north along the 0 E meridian offset; the
// aircraft starts 10 nm west of it on heading 045 at 250 kt CAS, 10 000 ft.
CaptureRun fly(double wind_from_deg, double wind_kt, bool direct_first) {
  CaptureRun r;
  const perf::AircraftType* type = test::fleet_type("A320");
  if (!type) return r;
  AircraftModel model(*type, test::global_params(), 0.5);
  dynamics::WindField wind;
  dynamics::Environment env;
  if (wind_kt > 0) {
    wind = dynamics::WindField::constant(deg_to_rad(wind_from_deg), units::kt_to_mps(wind_kt));
    env.wind = &wind;
  }
  const nav::LatLon w1 = test::origin_offset(-4, 0);
  const nav::LatLon w2 = test::origin_offset(20, 0);
  const nav::LatLon w3 = test::origin_offset(40, 0);
  dynamics::AircraftState x =
      test::level_state(units::ft_to_m(10000), units::kt_to_mps(250), type->m_ref_kg);
  const nav::LatLon start = test::origin_offset(0, -10);
  x.position.lat_rad = start.lat_rad;
  x.position.lon_rad = start.lon_rad;
  x.psi_rad = deg_to_rad(45);
  Aircraft ac(model, x, env);
  ac.command_heading(deg_to_rad(45));
  RouteGuidance g(NavConfig{}, "A320X", 0.5);
  guidance::RouteManager& m = g.manager();
  m.hold_heading(deg_to_rad(45));  // the vector (HDG 045)
  double t = 0;
  auto tick = [&](double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / 0.5 + 0.5); ++i) {
      g.update(ac, env);
      ac.step(env);
      t += 0.5;
    }
  };
  tick(30);  // settled on the vector
  // The control socket's ADDWPT x3 (seconds apart), then INTERCEPT with no heading.
  const char* ids[] = {"W1", "W2", "W3"};
  const nav::LatLon ps[] = {w1, w2, w3};
  for (int i = 0; i < 3; ++i) {
    if (direct_first) {
      m.append_waypoint(test::wpt(ids[i], ps[i]));
      if (i == 0) m.direct_to("W1");
    } else {
      m.add_waypoint(test::wpt(ids[i], ps[i]));
    }
    tick(3);
  }
  const auto rep = direct_first ? m.capture_vectored(g.last_input(), deg_to_rad(45))
                                : m.capture_vectored(g.last_input());
  r.intercept_ok = rep.will_intercept;
  const double t0 = t;
  double last_side = 0;
  while (t < t0 + 900) {
    tick(0.5);
    const auto st = m.status();
    const auto d = test::rhumb_line_distance(w1, 0.0, pos_of(ac));
    const double xte_nm = m_to_nm(d.cross_m);  // + right of the northbound leg (east)
    if (r.merge_t_s < 0 && st.mode == GuidanceMode::route_following) {
      r.merge_t_s = t - t0;
      const double tas = ac.state().tas_mps, gs = g.last_input().gs_mps;
      const double dpsi = std::abs(units::wrap_pi(g.last_input().track_rad));
      const double omega = units::kG0_mps2 * std::tan(deg_to_rad(30)) / tas;
      const double tau = 2 * nav::turn_radius_m(gs, deg_to_rad(30)) / (std::numbers::pi * gs);
      r.n_s = dpsi / omega + 3 * tau;
    }
    if (r.merge_t_s >= 0 && t - t0 > r.merge_t_s + 2 * r.n_s)
      r.tracked_nm = std::max(r.tracked_nm, std::abs(xte_nm));
    if (r.merge_t_s < 0)
      r.max_hdg_dev_deg = std::max(
          r.max_hdg_dev_deg,
          std::abs(rad_to_deg(units::wrap_pi(ac.state().psi_rad - deg_to_rad(45)))));
    else {
      r.overshoot_nm = std::max(r.overshoot_nm, xte_nm);
      if (std::abs(xte_nm) >= 0.1) r.settle_t_s = -1;
      else if (r.settle_t_s < 0) r.settle_t_s = t - t0;
      if (r.settle_t_s >= 0) r.worst_after_nm = std::max(r.worst_after_nm, std::abs(xte_nm));
    }
    last_side = xte_nm;
  }
  r.final_nm = last_side;
  return r;
}

TEST(VectorThenIntercept, A320KeepsItsVectorUntilTheRouteThenSettles_Seed12_6) {
  ASSERT_TRUE(test::fleet_type("A320")) << "open fleet A320 not found";
  // Calm, then 50 kt crosswinds from the west and the east (the northbound leg).
  for (const auto& [from, kt] : {std::pair{0.0, 0.0}, {270.0, 50.0}, {90.0, 50.0}}) {
    for (bool direct_first : {false, true}) {
      const CaptureRun r = fly(from, kt, direct_first);
      SCOPED_TRACE(testing::Message() << "wind " << kt << " kt from " << from
                                      << (direct_first ? ", DIRECT first" : ", on a vector"));
      std::printf(
          "wind %.0f kt from %.0f%s: hdg dev %.2f deg until merge at %.0f s, |XTE| < 0.1 nm "
          "from %.0f s (N %.0f s after the merge), overshoot %.3f nm, tracked %.3f nm\n",
          kt, from, direct_first ? " DIRECT first" : "", r.max_hdg_dev_deg, r.merge_t_s,
          r.settle_t_s, r.n_s, r.overshoot_nm, r.tracked_nm);
      EXPECT_TRUE(r.intercept_ok);
      if (!direct_first) {
        EXPECT_LT(r.max_hdg_dev_deg, 1.0);
      }
      ASSERT_GT(r.merge_t_s, 0);
      ASSERT_GE(r.settle_t_s, 0);
      EXPECT_LE(r.settle_t_s - r.merge_t_s, r.n_s);
      EXPECT_LT(r.overshoot_nm, 0.05);
      EXPECT_LT(r.tracked_nm, 0.02);
    }
  }
}

}  // namespace
}  // namespace tgf
