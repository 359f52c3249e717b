#include "adm/atmosphere.h"

#include <algorithm>
#include <cmath>

#include "adm/atmosphere_table.h"
#include "core/units.h"

namespace tgf::atmosphere {
namespace {
using namespace tgf::units;

constexpr double kT11_K = kT0_K - kLapse_Kpm * kTropopause_m;          // 216.65 K
constexpr double kExponent = kG0_mps2 / (kLapse_Kpm * kRAir_JpkgK);    // 5.25588
constexpr double kMu = (kKappa - 1.0) / kKappa;                        // 2/7
// p0 (T11/T0)^exponent (2.140 at 11 km), as a literal so it is constant-initialised: a
// dynamically initialised global could still be 0 when another file's static initialiser
// calls pressure(). tests/adm/atmosphere_test.cpp (ContinuousAtTheTropopause) recomputes it.
constexpr double kP11_Pa = 22632.040095007799;

// Impact pressure ratio (p_t - p)/p of a flow at Mach M: (1 + (kappa-1)/2 M^2)^(1/mu) - 1.
double impact_ratio(double mach) {
  return std::pow(1.0 + 0.5 * (kKappa - 1.0) * mach * mach, 1.0 / kMu) - 1.0;
}
// Inverse of impact_ratio.
double mach_from_impact_ratio(double qc_over_p) {
  return std::sqrt(2.0 / (kKappa - 1.0) * (std::pow(qc_over_p + 1.0, kMu) - 1.0));
}

// The per-step forms. The exponent 1/mu = 3.5 splits into b^3 sqrt(b); p(h) and the inverse's
// (1 + r)^mu come from Hermite tables of the closed forms (atmosphere_table.h), and fall back
// to them outside the tables. Relative errors, measured over the whole tables against the
// reference forms (tests/adm/atmosphere_table_test.cpp): p 1.6e-10, Mach/CAS 2e-10.
double impact_ratio_fast(double mach) {
  const double b = 1.0 + 0.5 * (kKappa - 1.0) * mach * mach;
  return b * b * b * std::sqrt(b) - 1.0;
}

// Pressure table: -1 km .. 25 km in 100 m steps (8 KB); 11 km is a node (the lapse rate changes there,
// so p'' jumps and no cubic may span it).
constexpr double kPressureTableLo_m = -1000.0;
constexpr double kPressureTableStep_m = 100.0;
constexpr std::size_t kPressureTableSize = 260;  // up to 25 km
static_assert(kPressureTableLo_m + kPressureTableStep_m * 120 == kTropopause_m);

const HermiteTable<kPressureTableSize>& pressure_table() {
  // A function-local static: initialised on first use, so a static initialiser elsewhere that
  // calls pressure() finds it built (after that, one guard-byte test per call).
  static const HermiteTable<kPressureTableSize> table(
      kPressureTableLo_m, kPressureTableStep_m, [](double h) { return reference::pressure(h); },
      [](double h) {  // hydrostatic: dp/dh = -g0 p / (R T)
        return -kG0_mps2 * reference::pressure(h) / (kRAir_JpkgK * isa_temperature(h));
      });
  return table;
}

// ((1 + r)^mu - 1) / r, smooth through r = 0 (value mu, slope mu (mu - 1) / 2), so the
// table's relative error carries over to (1 + r)^mu - 1 even at taxi speeds. Its fourth
// derivative is largest near r = 0 (the singularity at r = -1), which sets the step. r up to 2
// (8 KB) covers Mach 1.35 for mach_to_cas and 350 kt CAS up to FL450 for cas_to_mach.
constexpr double kRootTableStep = 1.0 / 128.0;
constexpr std::size_t kRootTableSize = 256;
double root_ratio(double r) {
  return r == 0.0 ? kMu : std::expm1(kMu * std::log1p(r)) / r;
}
double root_ratio_slope(double r) {
  return r == 0.0 ? 0.5 * kMu * (kMu - 1.0)
                  : (kMu * std::exp((kMu - 1.0) * std::log1p(r)) - root_ratio(r)) / r;
}
const HermiteTable<kRootTableSize>& root_table() {
  static const HermiteTable<kRootTableSize> table(0.0, kRootTableStep, root_ratio,
                                                  root_ratio_slope);
  return table;
}

double mach_from_impact_ratio_fast(double qc_over_p) {
  const auto& table = root_table();
  if (!table.covers(qc_over_p)) return mach_from_impact_ratio(qc_over_p);
  return std::sqrt(2.0 / (kKappa - 1.0) * (qc_over_p * table(qc_over_p)));
}
}  // namespace

namespace reference {
double pressure(double h_m) {
  if (h_m < kTropopause_m) return kP0_Pa * std::pow(isa_temperature(h_m) / kT0_K, kExponent);
  return kP11_Pa * std::exp(-kG0_mps2 * (h_m - kTropopause_m) / (kRAir_JpkgK * kT11_K));
}
double cas_to_mach(double cas_mps, const Conditions& c) {
  const double qc = kP0_Pa * impact_ratio(cas_mps / kA0_mps);
  return mach_from_impact_ratio(qc / c.p_Pa);
}
double mach_to_cas(double mach, const Conditions& c) {
  const double qc = c.p_Pa * impact_ratio(mach);
  return kA0_mps * mach_from_impact_ratio(qc / kP0_Pa);
}
}  // namespace reference

double isa_temperature(double h_m) {
  return h_m < kTropopause_m ? kT0_K - kLapse_Kpm * h_m : kT11_K;
}

double pressure(double h_m) {
  const auto& table = pressure_table();
  return table.covers(h_m) ? table(h_m) : reference::pressure(h_m);
}

Conditions conditions(double h_m, double dT_K) {
  Conditions c{};
  c.T_K = isa_temperature(h_m) + dT_K;
  c.p_Pa = pressure(h_m);
  c.rho_kgpm3 = c.p_Pa / (kRAir_JpkgK * c.T_K);
  c.a_mps = std::sqrt(kKappa * kRAir_JpkgK * c.T_K);
  return c;
}

// CAS is the speed that gives the actual impact pressure in sea-level ISA air (seed 2.123).
double cas_to_mach(double cas_mps, const Conditions& c) {
  const double qc = kP0_Pa * impact_ratio_fast(cas_mps / kA0_mps);
  return mach_from_impact_ratio_fast(qc / c.p_Pa);
}

double mach_to_cas(double mach, const Conditions& c) {
  const double qc = c.p_Pa * impact_ratio_fast(mach);
  return kA0_mps * mach_from_impact_ratio_fast(qc / kP0_Pa);
}

double cas_to_tas(double cas_mps, const Conditions& c) { return cas_to_mach(cas_mps, c) * c.a_mps; }
double tas_to_cas(double tas_mps, const Conditions& c) { return mach_to_cas(tas_mps / c.a_mps, c); }

double tas_to_eas(double tas_mps, const Conditions& c) {
  return tas_mps * std::sqrt(c.rho_kgpm3 / kRho0_kgpm3);
}
double eas_to_tas(double eas_mps, const Conditions& c) {
  return eas_mps / std::sqrt(c.rho_kgpm3 / kRho0_kgpm3);
}

double crossover_altitude(double cas_mps, double mach) {
  // Pressure ratio where the CAS and the Mach number give the same impact pressure.
  const double delta = impact_ratio_fast(cas_mps / kA0_mps) / impact_ratio_fast(mach);
  const double delta11 = kP11_Pa / kP0_Pa;
  if (delta >= delta11) {
    const double theta = std::pow(delta, 1.0 / kExponent);
    return kT0_K * (1.0 - theta) / kLapse_Kpm;
  }
  return kTropopause_m - kRAir_JpkgK * kT11_K / kG0_mps2 * std::log(delta / delta11);
}

namespace {
// Geopotential thickness from sea level to pressure altitude h with the ISA offset dT:
// h + dT/L ln(T0 / T_ISA(h)) in the troposphere, then (T11 + dT) / T11 per metre above.
double true_geopotential_m(double h_m, double dT_K) {
  const double hl = std::min(h_m, kTropopause_m);
  double H = hl + dT_K / kLapse_Kpm * std::log(kT0_K / (kT0_K - kLapse_Kpm * hl));
  if (h_m > kTropopause_m) H += (h_m - kTropopause_m) * (kT11_K + dT_K) / kT11_K;
  return H;
}
// Doc 7488 geopotential to geometric height: z = r H / (r - H).
constexpr double kGeopotentialRadius_m = 6356766.0;
double to_geometric_m(double H_m) {
  return kGeopotentialRadius_m * H_m / (kGeopotentialRadius_m - H_m);
}
}  // namespace

double geometric_height_m(double h_m, double dT_K, double datum_m) {
  if (h_m == datum_m) return datum_m;
  return datum_m + to_geometric_m(true_geopotential_m(h_m, dT_K)) -
         to_geometric_m(true_geopotential_m(datum_m, dT_K));
}

}  // namespace tgf::atmosphere
