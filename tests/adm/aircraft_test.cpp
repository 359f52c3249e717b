// The Aircraft composition: trim start, command validation, the guidance seam, state budget.
// Seed 4-7; spec/ch3-6-longitudinal.md §12.2 (trim), DESIGN.md (commands between ticks).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <string>

#include "adm/atmosphere.h"
#include "core/error.h"
#include "fleet_support.h"

namespace tgf {
namespace {

using units::ft_to_m;
using units::kt_to_mps;

class AircraftTest : public ::testing::Test {
 protected:
  void SetUp() override {
    type_ = test::fleet_type("A320");
    if (!type_)
      GTEST_FAIL() << "open fleet type A320 missing from " << TGF_SOURCE_DIR << "/config/aircraft";
    model_ = std::make_unique<AircraftModel>(*type_, test::global_params(), 0.5);
  }
  Aircraft make() const {
    return Aircraft(*model_, test::level_state(ft_to_m(10000), kt_to_mps(250), type_->m_ref_kg),
                    env_);
  }
  const perf::AircraftType* type_ = nullptr;
  std::unique_ptr<AircraftModel> model_;
  dynamics::Environment env_;
};

// L§12.2: an airborne start is trimmed, so with no command the aircraft holds its state.
TEST_F(AircraftTest, TrimmedStartHoldsAltitudeSpeedAndHeading_Sec12_2) {
  Aircraft ac = make();
  double t = 0, worst_h = 0, worst_v = 0, worst_psi = 0;
  test::fly(ac, env_, 600, t, [&](const test::Sample& s) {
    worst_h = std::max(worst_h, std::abs(s.h_m - ft_to_m(10000)));
    worst_v = std::max(worst_v, std::abs(s.cas_mps - kt_to_mps(250)));
    worst_psi = std::max(worst_psi, std::abs(units::wrap_pi(s.psi_rad)));
  });
  EXPECT_LT(units::m_to_ft(worst_h), 5.0);
  EXPECT_LT(units::mps_to_kt(worst_v), 0.5);
  EXPECT_LT(worst_psi, 1e-9);
  EXPECT_EQ(ac.last_step().region, control::Region::level);
}

TEST_F(AircraftTest, RejectedCommandsNameTheFieldAndChangeNothing) {
  Aircraft ac = make();
  const PilotTargets before = ac.targets();
  auto expect_reject = [&](auto&& f, const char* field) {
    try {
      f();
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("A320"), std::string::npos) << e.what();
    }
  };
  expect_reject([&] { ac.command_altitude(type_->h_mo_m + 100); }, "altitude_m");
  expect_reject([&] { ac.command_altitude(NAN); }, "altitude_m");
  expect_reject([&] { ac.command_altitude(3000, units::fpm_to_mps(20000)); }, "vertical_speed");
  expect_reject([&] { ac.command_speed_cas(type_->vmo_cas_mps + 1); }, "cas_mps");
  expect_reject([&] { ac.command_speed_cas(-1); }, "cas_mps");
  expect_reject([&] { ac.command_speed_mach(type_->mmo + 0.01); }, "mach");
  expect_reject([&] { ac.command_heading(INFINITY); }, "heading");
  EXPECT_EQ(ac.targets().h_m, before.h_m);
  EXPECT_EQ(ac.targets().speed.cas_mps, before.speed.cas_mps);
  EXPECT_EQ(ac.targets().vs_commanded, before.vs_commanded);
  EXPECT_EQ(ac.targets().lateral.psi_d_rad, before.lateral.psi_d_rad);
}

TEST_F(AircraftTest, RejectsUnflyableInitialState) {
  dynamics::AircraftState x = test::level_state(ft_to_m(10000), kt_to_mps(250), type_->m_ref_kg);
  x.tas_mps = NAN;
  EXPECT_THROW(Aircraft(*model_, x, env_), Error);
  x = test::level_state(ft_to_m(10000), kt_to_mps(250), 0.0);
  EXPECT_THROW(Aircraft(*model_, x, env_), Error);
}

// The route-guidance seam: a bank target flies a steady turn at that bank.
TEST_F(AircraftTest, GuidanceBankTargetIsFlown_Sec7_1) {
  Aircraft ac = make();
  ac.set_lateral(
      {control::LateralMode::bank, 0.0, control::TurnDirection::shortest, units::deg_to_rad(20)});
  double t = 0;
  test::fly(ac, env_, 30, t, [](const test::Sample&) {});
  EXPECT_NEAR(units::rad_to_deg(ac.state().phi_rad), 20.0, 0.05);
}

// DESIGN.md: the per-aircraft state stays small (budget about 2 KB; 1.25 KB with the
// approach guidance's energy manager and crossing planner, seed 10.2).
TEST(AircraftBudget, PerAircraftStateIsSmall) {
  EXPECT_LE(sizeof(Aircraft), 1280u);
  EXPECT_LE(sizeof(control::LongitudinalState), 256u);
}

}  // namespace
}  // namespace tgf

namespace tgf {
namespace {

// Seed 6.3-6.4 for every type of the open fleet: a valid design at the type's own reference
// condition, the sign pattern of §14 B9, the closed-loop poles on target (1e-6), and an
// AircraftModel that builds.
TEST(FleetGains, EveryFleetTypeGetsAValidDesign_Sec6_3) {
  const auto types = test::fleet_types();
  if (types.empty())
    GTEST_FAIL() << "open fleet missing from " << TGF_SOURCE_DIR << "/config/aircraft";
  EXPECT_GE(types.size(), 11u);
  for (const perf::AircraftType* t : types) {
    SCOPED_TRACE(t->code);
    const AircraftModel model(*t, test::global_params(), 0.5);
    const control::LongitudinalGains& g = model.gains();
    EXPECT_GT(g.hdot.kp_hdot, 0);
    EXPECT_LT(g.speed_cas.kp, 0);
    EXPECT_LT(g.speed_mach.ki, 0);
    EXPECT_GT(g.speed_cas.kb_hdot, 0);
    EXPECT_GT(g.dual_cas.kp_thrust, 0);
    EXPECT_GT(g.dual_mach.ki_thrust, 0);
    const auto& lm = g.reference;
    Eigen::EigenSolver<Eigen::Matrix4d> es(control::closed_loop_dual(lm, lm.c_cas, g.dual_cas));
    for (int i = 0; i < 4; ++i) {
      const auto ev = es.eigenvalues()[i];
      const double z = g.targets.zeta, w = g.targets.omega_n_radps;
      const bool pair = std::abs(std::abs(ev) - w) < 1e-6 && std::abs(-ev.real() / w - z) < 1e-6;
      const bool p1 = std::abs(ev - std::complex<double>(g.targets.p1_dual_radps, 0)) < 1e-6;
      const bool p2 = std::abs(ev - std::complex<double>(g.targets.p2_dual_radps, 0)) < 1e-6;
      EXPECT_TRUE(pair || p1 || p2) << ev;
    }
    EXPECT_GT(model.cl_limit(perf::Config::clean), 0.5);
  }
}

}  // namespace
}  // namespace tgf
