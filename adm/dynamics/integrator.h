#pragma once
/// One integration step of an aircraft's state.                       Seed 2.13-2.14,
/// eqs. 2.143-2.165.
///
/// RK2 (Heun, 2.144-2.146) for V, gamma, psi on (2.90)-(2.92); the exact discrete roll solution
/// (2.165) for p, phi; Euler (2.147) for latitude, longitude, altitude and mass.
///
/// Per-step order and frozen inputs (digest ch2 11.4; the seed leaves them open, and bit-exact
/// regressions depend on them):
///   1. At the step start: ISA conditions (dT applied) and the wind sample at h(k); the drag
///      coefficient of the controls' configuration at their C_L; the fuel flow at T, V(k), h(k).
///   2. Across both RK2 stages T, C_L, C_D, rho, m(k), phi(k) and the wind SHEARS at h(k) are
///      held; V, gamma, psi vary, so L, D and the gradient factors W_igf, W_cgf (resolved on the
///      stage heading) follow the stage state.
///   3. RK2 gives V, gamma, psi at k+1.
///   4. The roll solution gives p, phi at k+1 from phi_des(k).
///   5. Euler moves latitude, longitude, altitude with the step-START ground velocity (2.74)
///      (V(k), gamma(k), psi(k), wind at h(k)) through (2.114), and mass with -f(k).
///   6. psi is wrapped to [0, 2 pi), longitude to (-pi, pi]; a step across a pole comes out on
///      the far meridian with the heading turned by pi; gamma is kept within
///      +-limits::kMaxAbsGamma_rad, V >= 0, mass >= the type's m_min.
/// Heading frame: psi is measured from LOCAL true north and (2.92) has no transport-rate term
/// (seed 2.8: flat-earth dynamics). A constant heading therefore flies a rhumb line, not a great
/// circle, and a steady turn away from the equator drifts by about tan(lat) V / (R omega) of its
/// radius per radian turned (16 m per turn for 7 km at 52 N). Guidance closes the loop on both.
/// step() never allocates, throws, locks or logs. If any result is not finite (e.g. a NaN
/// control), the state is left as it was and the status says so, for the caller to count.
///
/// One Integrator per aircraft type and step size, shared read-only by its aircraft.
/// Example: tests/examples/integrator_example_test.cpp.
///
/// Tests: tests/adm/integrator_test.cpp (steady flight, turn radius, wind drift, fuel balance,
/// random envelope, no allocation).

#include "adm/atmosphere.h"
#include "adm/dynamics/aircraft_state.h"
#include "adm/dynamics/controls.h"
#include "adm/dynamics/environment.h"
#include "adm/dynamics/roll_model.h"
#include "adm/performance/aircraft_type.h"

namespace tgf::dynamics {

enum class StepStatus {
  ok,          ///< the state advanced by dt
  non_finite,  ///< a result was NaN or infinite; the state is unchanged
};

class Integrator {
 public:
  /// Keeps a reference to type (it must outlive the integrator). Throws tgf::Error naming the
  /// type and field when dt is not in (0, 10] s, the wing area is not positive, or the roll
  /// mode (roll_omega_n_radps, roll_zeta) is invalid.
  Integrator(const perf::AircraftType& type, double dt_s);

  /// Advances x by dt with controls u held over the step.
  StepStatus step(const Environment& env, const Controls& u, AircraftState& x) const noexcept;
  /// The same with the step-start conditions at hand (air == atmosphere::conditions(x h, env dT)):
  /// the same bits, without computing them again.
  StepStatus step(const Environment& env, const Controls& u, AircraftState& x,
                  const atmosphere::Conditions& air) const noexcept;

  double dt_s() const { return dt_s_; }
  const RollModel& roll() const { return roll_; }
  const perf::AircraftType& type() const { return *type_; }

 private:
  const perf::AircraftType* type_;
  double dt_s_;
  RollModel roll_;
};

}  // namespace tgf::dynamics
