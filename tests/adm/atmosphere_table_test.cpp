/// The per-step atmosphere (tables and b^3 sqrt(b), adm/atmosphere_table.h) against the closed
/// forms with std::pow (atmosphere::reference), over every altitude, Mach number, CAS and ISA
/// offset the model flies. Issue 12 asks for 1e-6 relative; the tables are sized for far less
/// (measured: p 1.6e-10, CAS/Mach 2.0e-10), so that the conversions' round trips stay within the
/// 1e-9 of tests/adm/atmosphere_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "adm/atmosphere.h"
#include "core/units.h"

namespace {

namespace atm = tgf::atmosphere;

constexpr double kPressureRelTol = 5e-10;
constexpr double kSpeedRelTol = 5e-10;

double rel(double a, double b) { return std::abs(a / b - 1.0); }

TEST(AtmosphereTable, PressureWithin5e10OfTheClosedFormFromMinus1To30km) {
  double worst = 0.0, worst_h = 0.0;
  // 0.37 m steps: about 80 points per table interval, nodes and the tropopause included.
  for (double h = -1000.0; h <= 30000.0; h += 0.37) {
    const double e = rel(atm::pressure(h), atm::reference::pressure(h));
    if (e > worst) worst = e, worst_h = h;
  }
  for (double h : {-1000.0, 0.0, 10999.999999, 11000.0, 11000.000001, 24999.9999999, 25000.0}) {
    const double e = rel(atm::pressure(h), atm::reference::pressure(h));
    if (e > worst) worst = e, worst_h = h;
  }
  RecordProperty("max_rel_error", std::to_string(worst));
  EXPECT_LT(worst, kPressureRelTol) << "at h = " << worst_h << " m";
}

TEST(AtmosphereTable, PressureIsContinuousAndFallsMonotonically) {
  double prev = atm::pressure(-1000.0);
  for (double h = -999.0; h <= 26000.0; h += 1.0) {
    const double p = atm::pressure(h);
    ASSERT_LT(p, prev) << h;
    prev = p;
  }
  EXPECT_EQ(atm::pressure(50000.0), atm::reference::pressure(50000.0));  // outside: closed form
  EXPECT_EQ(atm::pressure(-2000.0), atm::reference::pressure(-2000.0));
}

TEST(AtmosphereTable, MachAndCasWithin5e10OfTheClosedForms) {
  double worst_m = 0.0, worst_c = 0.0;
  for (double h = -500.0; h <= 20000.0; h += 97.0) {
    for (double dT : {-30.0, 0.0, 25.0}) {
      const atm::Conditions c = atm::conditions(h, dT);
      atm::Conditions c_ref = c;
      c_ref.p_Pa = atm::reference::pressure(h);
      // CAS from taxi speed to well past V_MO; Mach from 0.005 to 1.2.
      for (double cas = 0.5; cas <= 250.0; cas *= 1.013) {
        worst_m = std::max(worst_m, rel(atm::cas_to_mach(cas, c), atm::reference::cas_to_mach(cas, c)));
      }
      for (double mach = 0.005; mach <= 1.2; mach *= 1.011) {
        worst_c = std::max(worst_c, rel(atm::mach_to_cas(mach, c), atm::reference::mach_to_cas(mach, c)));
        // and the whole chain against the closed forms throughout (table pressure included)
        EXPECT_LT(rel(atm::tas_to_cas(mach * c.a_mps, c),
                      atm::reference::mach_to_cas(mach, c_ref)),
                  kPressureRelTol);
      }
    }
  }
  RecordProperty("cas_to_mach_max_rel_error", std::to_string(worst_m));
  RecordProperty("mach_to_cas_max_rel_error", std::to_string(worst_c));
  EXPECT_LT(worst_m, kSpeedRelTol);
  EXPECT_LT(worst_c, kSpeedRelTol);
}

TEST(AtmosphereTable, OutsideTheTableTheClosedFormAnswers) {
  // qc/p beyond the table (r >= 2): the closed form's (1 + r)^mu; only b^3 sqrt(b) for the
  // impact pressure differs from the reference's pow, by round-off.
  const atm::Conditions sl = atm::conditions(0.0), c = atm::conditions(15000.0);
  EXPECT_NEAR(atm::mach_to_cas(1.6, sl) / atm::reference::mach_to_cas(1.6, sl), 1.0, 1e-14);
  EXPECT_NEAR(atm::cas_to_mach(600.0, c) / atm::reference::cas_to_mach(600.0, c), 1.0, 1e-14);
  EXPECT_EQ(atm::mach_to_cas(0.0, c), 0.0);
  EXPECT_TRUE(std::isnan(atm::cas_to_mach(std::nan(""), c)));
}

}  // namespace
