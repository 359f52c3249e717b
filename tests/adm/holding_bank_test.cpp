// The bank of the real aircraft in a hold (seed 8.3.3, 7.3): between the planned turns, at the
// turn -> leg hand-overs, the bank stays near the level of the legs and never reverses against
// the pattern's turn direction (a once-per-lap full opposite bank showed in the validation
// plot, docs/validation.md). Real Aircraft + RouteGuidance, 10,000 ft, 230 kt, 50 kt winds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "adm/aircraft.h"
#include "adm/dynamics/wind_field.h"
#include "adm/guidance/route_guidance.h"
#include "fleet_support.h"

namespace tgf {
namespace {

using units::deg_to_rad;
using units::rad_to_deg;

struct BankCase {
  double from_deg;
  int turn;
};
class HoldBank : public ::testing::TestWithParam<BankCase> {};

TEST_P(HoldBank, NoOppositeBankAtTheHandOvers) {
  const BankCase k = GetParam();
  const perf::AircraftType* t = test::fleet_type("A320");
  ASSERT_NE(t, nullptr);
  const double dt = 0.5;
  AircraftModel model(*t, test::global_params(), dt);
  const dynamics::WindField wind =
      dynamics::WindField::constant(deg_to_rad(k.from_deg), units::kt_to_mps(50));
  dynamics::Environment env;
  env.wind = &wind;
  const nav::LatLon fix{deg_to_rad(40.0), deg_to_rad(-75.0)};
  const nav::LatLon start = nav::rhumb_direct(fix, deg_to_rad(180), units::nm_to_m(12));
  dynamics::AircraftState x;
  x.position = {start.lat_rad, start.lon_rad, units::ft_to_m(10000)};
  x.psi_rad = 0.0;
  x.mass_kg = t->m_ref_kg;
  x.tas_mps = atmosphere::cas_to_tas(units::kt_to_mps(230), x.position.h_m);
  Aircraft ac(model, x, env);
  guidance::RouteGuidance g(guidance::NavConfig{}, "HOLD1", dt);
  guidance::HoldSpec spec;
  spec.fix.id = "HOLDX";
  spec.fix.pos = fix;
  spec.inbound_course_rad = 0;
  spec.turn = k.turn;
  g.manager().hold_at(spec);
  const double bank_nom = rad_to_deg(guidance::GuidanceParams{}.bank_nominal_rad);
  double worst_opposite = 0, worst_leg = 0, worst_outbound = 0, outbound_s = 0;
  int laps_seen = 0;
  for (int i = 0; i < static_cast<int>(1800 / dt); ++i) {
    g.update(ac, env);
    ASSERT_EQ(ac.step(env), dynamics::StepStatus::ok);
    const auto st = g.manager().holding().state();
    const double phi = rad_to_deg(ac.state().phi_rad);
    if (std::getenv("TGF_HOLD_TRACE") && i % 4 == 0)
      std::printf("t %.0f %s bank %.1f hdg %.1f\n", i * dt, guidance::to_string(st.phase), phi,
                  rad_to_deg(ac.state().psi_rad));
    laps_seen = st.laps;
    if (st.laps < 1) continue;  // the entry
    // + in the pattern's turn direction
    const double signed_bank = k.turn * phi;
    worst_opposite = std::max(worst_opposite, -signed_bank);
    if (st.phase == guidance::HoldPhase::outbound || st.phase == guidance::HoldPhase::inbound)
      worst_leg = std::max(worst_leg, std::abs(phi));
    outbound_s = st.phase == guidance::HoldPhase::outbound ? outbound_s + dt : 0.0;
    if (outbound_s > 10.0) worst_outbound = std::max(worst_outbound, std::abs(phi));
  }
  std::printf("wind %03.0f turn %+d: laps %d, worst opposite bank %.1f deg, worst leg bank %.1f "
              "deg (nominal %.0f), outbound after its first 10 s %.1f deg\n",
              k.from_deg, k.turn, laps_seen, worst_opposite, worst_leg, bank_nom, worst_outbound);
  EXPECT_GE(laps_seen, 4);
  // Against the turn direction only the wind's small corrections: 5 deg.
  EXPECT_LE(worst_opposite, 5.0);
  // On the legs (the inbound turn's last 45 deg is flown by the inbound tracking law) the bank
  // stays within the hold's bank + 5 deg.
  EXPECT_LE(worst_leg, bank_nom + 5.0);
  // The outbound leg is a straight line: once the turn has rolled out (10 s), only the tracking
  // law's small corrections, within 8 deg (the excursion was a 30 deg turn back onto a line
  // parallel to the inbound course; 6 deg is seen with the tail wind of the short leg).
  EXPECT_LE(worst_outbound, 8.0);
}

INSTANTIATE_TEST_SUITE_P(FourWinds, HoldBank,
                         ::testing::Values(BankCase{0, 1}, BankCase{90, 1}, BankCase{180, 1},
                                           BankCase{270, 1}, BankCase{90, -1},
                                           BankCase{270, -1}),
                         [](const ::testing::TestParamInfo<BankCase>& p) {
                           return "From" + std::to_string(static_cast<int>(p.param.from_deg)) +
                                  (p.param.turn > 0 ? "Right" : "Left");
                         });

}  // namespace
}  // namespace tgf
