// Gain design of the longitudinal laws.  Seed 4.4 and 6.3-6.4; spec/ch3-6-longitudinal.md §5,
// §11, §13, §14 B. The reference values come from the digest's independent re-implementation
// (§13: MD-80-like illustrative data in ft/slug units, NOT BADA), converted to SI here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "adm/atmosphere.h"
#include "adm/control/longitudinal_gains.h"
#include "core/units.h"
#include "tests/adm/md80_support.h"

namespace tgf::control {
namespace {

using units::fpm_to_mps;
using units::kt_to_mps;
using units::lbf_to_n;

using test::md80_like;

std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return v;
}
template <class M>
std::vector<std::complex<double>> eig(const M& A) {
  Eigen::EigenSolver<M> es(A);
  std::vector<std::complex<double>> v;
  for (int i = 0; i < A.rows(); ++i) v.push_back(es.eigenvalues()[i]);
  return sorted(v);
}
std::vector<std::complex<double>> pair_and(double z, double w, std::vector<double> reals) {
  std::vector<std::complex<double>> v{{-z * w, w * std::sqrt(1 - z * z)},
                                      {-z * w, -w * std::sqrt(1 - z * z)}};
  for (double r : reals) v.emplace_back(r, 0.0);
  return sorted(v);
}
void expect_poles(const std::vector<std::complex<double>>& got,
                  const std::vector<std::complex<double>>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_LT(std::abs(got[i] - want[i]), tol) << i;
}

constexpr double kRel = 1e-3;  // SI vs the digest's ft/slug/32.174 arithmetic, 5 digits printed
#define EXPECT_REL(a, b) EXPECT_NEAR((a), (b), kRel* std::abs(b))

// L§13: reference condition and linear model.
TEST(LongitudinalGains, ReferenceConditionMatchesDigestCrossCheck_Sec13) {
  const LongitudinalGains g = design_longitudinal_gains(md80_like(), ModalTargets{});
  const LinearModel& lm = g.reference;
  EXPECT_REL(lm.cl, 0.67566);
  EXPECT_REL(lm.tas_mps, 287.06 * units::kFt_m);
  EXPECT_REL(lm.a11, -0.0139343);
  EXPECT_REL(lm.a21, 7.80909e-4 / units::kFt_m);
  EXPECT_REL(lm.b11, -2.96001 * units::kFt_m);
  EXPECT_REL(lm.b21, 0.165885);
  EXPECT_REL(lm.b12, 4.02175e-4 * units::kFt_m / units::kLbf_N);  // 1/slug -> 1/kg
  EXPECT_REL(lm.c_cas, 1.0);                                      // CAS = TAS at sea level ISA
  // Phugoid facts (3.206), (3.209): omega = sqrt(2) g / V, zeta = 1 / (sqrt(2) L/D).
  const double w0 = std::sqrt(-lm.a12 * lm.a21);
  EXPECT_NEAR(w0, std::sqrt(2.0) * units::kG0_mps2 / lm.tas_mps, 1e-9 * w0);
  const double ld = lm.cl / (0.021 + 0.046 * lm.cl * lm.cl);
  EXPECT_NEAR(-lm.a11 / (2 * w0), 1.0 / (std::sqrt(2.0) * ld), 1e-9);
}

TEST(LongitudinalGains, GainsMatchDigestCrossCheck_Sec13) {
  const LongitudinalGains g = design_longitudinal_gains(md80_like(), ModalTargets{});
  const double fpm = fpm_to_mps(1.0), kt = kt_to_mps(1.0);
  EXPECT_REL(g.hdot.kp_hdot, 3.1013e-4 / fpm);
  EXPECT_REL(g.hdot.ki_hdot, 7.8707e-5 / fpm);
  EXPECT_NEAR(g.hdot.integrator_pole, 0.0, 1e-9);  // N = 0 at max L/D
  EXPECT_REL(g.speed_cas.kp, -0.19149 / kt);
  EXPECT_REL(g.speed_cas.ki, -0.039529 / kt);
  EXPECT_REL(g.speed_cas.kb_hdot, 3.6758e-4 / fpm);
  EXPECT_REL(g.speed_mach.kp, -126.67);
  EXPECT_REL(g.speed_mach.ki, -26.147);
  EXPECT_REL(g.speed_mach.kb_hdot, 3.6758e-4 / fpm);
  EXPECT_REL(g.dual_cas.kp_hdot, 2.9519e-4 / fpm);
  EXPECT_REL(g.dual_cas.ki_hdot, 4.1917e-5 / fpm);
  EXPECT_REL(g.dual_cas.kp_thrust, lbf_to_n(3116.7) / kt);
  EXPECT_REL(g.dual_cas.ki_thrust, lbf_to_n(876.04) / kt);
  EXPECT_REL(g.dual_mach.kp_hdot, 2.9519e-4 / fpm);
  EXPECT_REL(g.dual_mach.kp_thrust, lbf_to_n(2.0617e6));
  EXPECT_REL(g.dual_mach.ki_thrust, lbf_to_n(5.7948e5));
}

// §14 B8: two solutions, mirror images at N = 0; the chosen one has the smaller k_pT.
TEST(LongitudinalGains, DualSolverReturnsBothSolutionsAndPicksLowestThrottleGain_Sec4_4_3) {
  const LongitudinalGains g = design_longitudinal_gains(md80_like(), ModalTargets{});
  const LinearModel& lm = g.reference;
  DualGains sol[2];
  ASSERT_EQ(design_dual(lm, lm.c_cas, 0.9, 0.5, -0.2, -0.5, sol), 2);
  EXPECT_LT(sol[0].kp_thrust, sol[1].kp_thrust);
  const double fpm = fpm_to_mps(1.0), kt = kt_to_mps(1.0);
  EXPECT_REL(sol[1].kp_hdot, 2.5994e-4 / fpm);
  EXPECT_REL(sol[1].ki_hdot, 7.3063e-5 / fpm);
  EXPECT_REL(sol[1].kp_thrust, lbf_to_n(3539.4) / kt);
  EXPECT_REL(sol[1].ki_thrust, lbf_to_n(502.59) / kt);
  // Mirror images: X = beta kp_hdot of one equals P = tau kp_T of the other.
  const double beta = lm.b21 * lm.c4, tau = lm.b12 * lm.c_cas;
  EXPECT_NEAR(beta * sol[0].kp_hdot, tau * sol[1].kp_thrust, 1e-9);
  EXPECT_NEAR(beta * sol[0].ki_hdot, tau * sol[1].ki_thrust, 1e-9);
}

// §14 B7: pole-placement round trip for every controller, within 1e-6.
TEST(LongitudinalGains, ClosedLoopEigenvaluesEqualTargets_Sec14B7) {
  for (double w : {0.5, 0.4, 0.25}) {
    ModalTargets t;
    t.omega_n_radps = w;
    const LongitudinalGains g = design_longitudinal_gains(md80_like(), t);
    const LinearModel& lm = g.reference;
    expect_poles(eig(closed_loop_altitude_rate(lm, g.hdot)),
                 pair_and(0.9, w, {g.hdot.integrator_pole}), 1e-6);
    expect_poles(eig(closed_loop_speed_only(lm, lm.c_cas, g.speed_cas)), pair_and(0.9, w, {-0.5}),
                 1e-6);
    expect_poles(eig(closed_loop_speed_only(lm, lm.c_mach, g.speed_mach)), pair_and(0.9, w, {-0.5}),
                 1e-6);
    expect_poles(eig(closed_loop_dual(lm, lm.c_cas, g.dual_cas)), pair_and(0.9, w, {-0.2, -0.5}),
                 1e-6);
    expect_poles(eig(closed_loop_dual(lm, lm.c_mach, g.dual_mach)), pair_and(0.9, w, {-0.2, -0.5}),
                 1e-6);
  }
}

// Off the bucket (N != 0) the altitude-rate loop's real pole is -c4 N ki / wn^2 (§14 B7).
TEST(LongitudinalGains, AltitudeRateIntegratorPoleFollowsNOffTheBucket_Sec5_1) {
  const auto sl = atmosphere::conditions(0.0);
  const double m = units::lb_to_kg(80000.0), S = md80_like().wing_area_m2;
  for (double cl : {0.4, 0.9}) {
    const double V = std::sqrt(2 * m * units::kG0_mps2 / (sl.rho_kgpm3 * S * cl));
    const LinearModel lm =
        linearise_level_trim(cl, V, sl.rho_kgpm3, sl.a_mps, m, S, 0.021, 0.046, 1);
    AltitudeRateGains a;
    ASSERT_TRUE(design_altitude_rate(lm, 0.9, 0.5, a));
    const double N = lm.a21 * lm.b11 - lm.a11 * lm.b21;
    EXPECT_NEAR(a.integrator_pole, -lm.c4 * N * a.ki_hdot / 0.25, 1e-12);
    // Front side (cl < cl*): N > 0, stable real pole; back side: slightly unstable (Fig. 6.4).
    EXPECT_EQ(a.integrator_pole < 0, cl < 0.67566);
    expect_poles(eig(closed_loop_altitude_rate(lm, a)), pair_and(0.9, 0.5, {a.integrator_pole}),
                 1e-6);
  }
}

// §14 B9 sign pattern (seed 4.4.2: "note the negative value").
TEST(LongitudinalGains, SignPattern_Sec14B9) {
  const LongitudinalGains g = design_longitudinal_gains(md80_like(), ModalTargets{});
  EXPECT_GT(g.hdot.kp_hdot, 0);
  EXPECT_LT(g.speed_cas.kp, 0);
  EXPECT_LT(g.speed_cas.ki, 0);
  EXPECT_LT(g.speed_mach.kp, 0);
  EXPECT_LT(g.speed_mach.ki, 0);
  EXPECT_GT(g.speed_cas.kb_hdot, 0);
  for (const DualGains& d : {g.dual_cas, g.dual_mach}) {
    EXPECT_GT(d.kp_hdot, 0);
    EXPECT_GT(d.ki_hdot, 0);
    EXPECT_GT(d.kp_thrust, 0);
    EXPECT_GT(d.ki_thrust, 0);
  }
  // "k_p14 always positive and on the order of 1e-4" per ft/min (seed 4.4.3).
  const double kp_fpm = g.dual_cas.kp_hdot * fpm_to_mps(1.0);
  EXPECT_GT(kp_fpm, 1e-5);
  EXPECT_LT(kp_fpm, 1e-3);
}

// §14 B10/B12: one gain set over the clean envelope, thrust gains scaled with mass.
TEST(LongitudinalGains, SingleGainSetStableOverCleanEnvelope_Sec6_4) {
  const perf::AircraftType t = md80_like();
  const LongitudinalGains g = design_longitudinal_gains(t, ModalTargets{});
  int cases = 0;
  double min_zeta = 1.0;
  for (double h_ft = 0; h_ft <= 37000; h_ft += 4000) {
    const auto c = atmosphere::conditions(units::ft_to_m(h_ft));
    for (double m_lb = 80000; m_lb <= 160000; m_lb += 20000) {
      const double m = units::lb_to_kg(m_lb);
      for (double cl = 0.25; cl <= 1.3; cl += 0.05) {
        const double V = std::sqrt(2 * m * units::kG0_mps2 / (c.rho_kgpm3 * t.wing_area_m2 * cl));
        if (V / c.a_mps > 0.9) continue;
        const double dv = 1e-3 * V;
        const double cas_slope =
            (atmosphere::tas_to_cas(V + dv, c) - atmosphere::tas_to_cas(V - dv, c)) / (2 * dv);
        const LinearModel lm = linearise_level_trim(cl, V, c.rho_kgpm3, c.a_mps, m, t.wing_area_m2,
                                                    0.021, 0.046, cas_slope);
        const double scale = thrust_gain_scale(g, m);
        for (const auto& ev : eig(closed_loop_dual(lm, lm.c_cas, g.dual_cas, scale))) {
          ASSERT_LT(ev.real(), 0.0) << h_ft << " ft " << m_lb << " lb cl " << cl;
          if (std::abs(ev.imag()) > 1e-9) min_zeta = std::min(min_zeta, -ev.real() / std::abs(ev));
        }
        for (const auto& ev : eig(closed_loop_speed_only(lm, lm.c_mach, g.speed_mach))) {
          ASSERT_LT(ev.real(), 0.0) << h_ft << " ft " << m_lb << " lb cl " << cl;
          if (std::abs(ev.imag()) > 1e-9) min_zeta = std::min(min_zeta, -ev.real() / std::abs(ev));
        }
        ++cases;
      }
    }
  }
  EXPECT_GT(cases, 300);
  EXPECT_GE(min_zeta, 0.3);  // §11.1 hard floor [PROPOSED]
}

TEST(LongitudinalGains, MassScalingKeepsDualPoles_Sec14B12) {
  const LongitudinalGains g = design_longitudinal_gains(md80_like(), ModalTargets{});
  LinearModel heavy = g.reference;
  heavy.b12 /= 2.0;  // same (C_L, V) at twice the mass: only dV/dT changes (3.212)
  heavy.mass_kg *= 2.0;
  expect_poles(
      eig(closed_loop_dual(heavy, heavy.c_cas, g.dual_cas, thrust_gain_scale(g, heavy.mass_kg))),
      pair_and(0.9, 0.5, {-0.2, -0.5}), 1e-6);
}

TEST(LongitudinalGains, RejectsInvalidTypeWithNamedField) {
  perf::AircraftType t = md80_like();
  t.wing_area_m2 = 0;
  try {
    design_longitudinal_gains(t, ModalTargets{});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wing_area_m2"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("MD80-like"), std::string::npos);
  }
}

}  // namespace
}  // namespace tgf::control
