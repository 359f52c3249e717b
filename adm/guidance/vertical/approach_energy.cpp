// Approach energy management.  Seed 10.1, 10.2 (eqs. 10.1-10.9, Figures 10.2-10.5).
#include "adm/guidance/vertical/approach_energy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "adm/performance/performance.h"

namespace tgf::vertical {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * std::numbers::pi;
double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}
}  // namespace

double specific_energy(double tas_mps, double h_above_runway_m) {
  return 0.5 * tas_mps * tas_mps + units::kG0_mps2 * h_above_runway_m;
}

double energy_gradient(double thrust_N, double drag_N, double mass_kg) {
  return (thrust_N - drag_N) / mass_kg;
}

double needed_energy_gradient(double e_target, double e_now, double x_m) {
  if (!(x_m > 0.0)) return -kInf;
  return (e_target - e_now) / x_m;
}

double glide_ratio(double x_m, double h_above_runway_m) {
  if (!(h_above_runway_m > 0.0)) return kInf;
  return units::m_to_nm(x_m) / (units::m_to_ft(h_above_runway_m) / 1000.0);
}

double gradient_without_speed_brakes(double eg, double dcd_speed_brakes, double cl) {
  if (!(cl > 0.0)) return eg;
  return eg + units::kG0_mps2 * dcd_speed_brakes / cl;
}

double turn_radius_m(double ground_speed_mps, double bank_rad) {
  return ground_speed_mps * ground_speed_mps / (units::kG0_mps2 * std::tan(bank_rad));
}

double fly_by_saving_m(double course_change_rad, double turn_radius_m,
                       double flyover_cutoff_rad) {
  const double a = std::abs(course_change_rad);
  if (!(a <= flyover_cutoff_rad)) return 0.0;
  return turn_radius_m * (a - 2.0 * std::tan(0.5 * a));
}

double route_distance_m(std::span<const double> segment_m, std::span<const double> course_change_rad,
                        double turn_radius_m) {
  double d = 0.0;
  for (const double s : segment_m) d += s;
  const std::size_t turns = std::min(course_change_rad.size(), segment_m.size() > 0 ? segment_m.size() - 1 : 0);
  for (std::size_t i = 0; i < turns; ++i)
    d += fly_by_saving_m(course_change_rad[i], turn_radius_m);
  return d;
}

VectoredDistance vectored_distance_to_runway(double ac_e_m, double ac_n_m, double heading_rad,
                                             const LocalizerGeometry& loc) {
  VectoredDistance r;
  const double dq = loc.outer_marker_m + units::nm_to_m(3.0);  // Q: 3 nm outside the OM
  const double qe = loc.threshold_e_m + std::sin(loc.outbound_course_rad) * dq;
  const double qn = loc.threshold_n_m + std::cos(loc.outbound_course_rad) * dq;
  const double pe = ac_e_m - qe, pn = ac_n_m - qn;
  const double P = std::hypot(pe, pn);
  const double psi_p = wrap_2pi(std::atan2(pe, pn));
  const double dpsi = wrap_2pi(psi_p - loc.outbound_course_rad);
  const double k30 = units::deg_to_rad(30.0), k180 = std::numbers::pi, k330 = units::deg_to_rad(330.0);
  double psi_int;
  if (dpsi >= k30 && dpsi <= k180) {
    psi_int = loc.outbound_course_rad + k30;
  } else if (dpsi > k180 && dpsi <= k330) {
    psi_int = loc.outbound_course_rad - k30;
  } else {
    r.wedge = true;
    r.raw_m = std::hypot(ac_e_m - loc.threshold_e_m, ac_n_m - loc.threshold_n_m);
    r.x_m = std::min(r.raw_m, kDistanceCap_m);
    return r;
  }
  const double den = std::sin(psi_int - heading_rad);
  if (std::abs(den) < 1e-6) {  // parallel to the intercept line [PROPOSED, digest]
    r.raw_m = r.x_m = kDistanceCap_m;
    return r;
  }
  r.d1_m = P * std::sin(psi_p - psi_int) / den;  // (10.8)
  r.d2_m = P * std::sin(psi_p - heading_rad) / den;
  if (r.d1_m < 0.0 || r.d2_m < 0.0) {
    r.raw_m = r.x_m = kDistanceCap_m;
    return r;
  }
  r.raw_m = r.d1_m + r.d2_m + dq;  // (10.9)
  r.x_m = std::min(r.raw_m, kDistanceCap_m);
  return r;
}

FlapSpeeds flap_speeds(const perf::AircraftType& t, double mass_kg) {
  const bool piston = t.engine_type == perf::EngineType::piston;
  double vs = perf::stall_speed_cas_mps(t, perf::Config::landing, mass_kg);
  if (!(vs > 0.0)) vs = perf::stall_speed_cas_mps(t, perf::Config::clean, mass_kg);
  constexpr double kJet[5] = {0, 80, 60, 40, 20}, kPiston[5] = {0, 30, 15, 5, 5};
  FlapSpeeds s;
  for (int i = 1; i <= 4; ++i) {
    s.v_set[i] = 1.3 * vs + units::kt_to_mps(piston ? kPiston[i] : kJet[i]);
    s.v_lim[i] = s.v_set[i] + units::kt_to_mps(piston ? 20.0 : 30.0);
  }
  switch (t.engine_type) {
    case perf::EngineType::jet:
      s.v_le = units::kt_to_mps(270);
      break;
    case perf::EngineType::turboprop:
      s.v_le = units::kt_to_mps(180);
      break;
    case perf::EngineType::piston:
      s.v_le = units::kt_to_mps(140);
      break;
  }
  return s;
}

int scheduled_flap(double cas_mps, const FlapSpeeds& s) {
  int cfg = 0;
  for (int i = 1; i <= 4; ++i)
    if (cas_mps < s.v_set[i]) cfg = i;
  return cfg;
}

perf::Config config_of_flap(int flap) {
  return static_cast<perf::Config>(std::clamp(flap, 0, perf::kConfigCount - 1));
}

double speed_brake_dcd(const perf::AircraftType& t) {
  if (t.spoiler_cd0 > 0.0) return t.spoiler_cd0;
  return t.engine_type == perf::EngineType::piston ? 0.0 : 0.02;
}

ApproachEnergyManager::ApproachEnergyManager(const perf::AircraftType& t, double mass_kg)
    : speeds_(flap_speeds(t, mass_kg)), dcd_sb_(speed_brake_dcd(t)) {}

void ApproachEnergyManager::set_state(ApproachState s) noexcept {
  if (s == ApproachState::en_route) {
    dev_ = {};
    urgency_brakes_ = false;
  }
  state_ = s;
  since_eval_s_ = kEvaluatePeriod_s;  // evaluate at the next step
}

EnergyDecision ApproachEnergyManager::evaluate(const EnergyInputs& in) noexcept {
  EnergyDecision d;
  const double x = std::min(in.x_raw_m, kDistanceCap_m);
  d.glide_ratio = glide_ratio(in.x_raw_m, in.h_above_runway_m);  // uncapped [PROPOSED]
  d.eg = energy_gradient(in.thrust_N, in.drag_N, std::max(in.mass_kg, 1.0));
  d.eg_needed = needed_energy_gradient(specific_energy(in.target_tas_mps, 0.0),
                                       specific_energy(in.tas_mps, in.h_above_runway_m), x);
  if (in.h_above_runway_m >= kExemptHeight_m && d.glide_ratio >= kNormalGlideRatio) {
    d.exempt = true;
    return d;
  }
  if (d.eg < d.eg_needed) {  // already loses energy fast enough
    if (urgency_brakes_ && gradient_without_speed_brakes(d.eg, dcd_sb_, in.cl) < d.eg_needed) {
      urgency_brakes_ = false;  // (10.6)
      d.retracted = true;
    }
    return d;
  }
  if (since_step_s_ < kUrgencyStepMin_s) return d;
  // Figure 10.3: next flap (below its limit speed), then speed brakes, then gear.
  const int next = dev_.flap + 1;
  if (next <= 4 && in.cas_mps <= speeds_.v_lim[next] && in.next_flap_available) {
    dev_.flap = next;
  } else if (!dev_.speed_brakes && dcd_sb_ > 0.0) {
    urgency_brakes_ = true;
  } else if (!dev_.gear_down && in.cas_mps <= speeds_.v_le) {
    dev_.gear_down = true;
  } else {
    return d;  // nothing more available
  }
  d.urgency = true;
  since_step_s_ = 0.0;
  return d;
}

const Devices& ApproachEnergyManager::step(const EnergyInputs& in, double dt_s) noexcept {
  since_step_s_ += dt_s;
  since_eval_s_ += dt_s;
  const bool approach = state_ != ApproachState::en_route;
  if (approach) {
    dev_.flap = std::max(dev_.flap, scheduled_flap(in.cas_mps, speeds_));  // never retract
    if (state_ == ApproachState::landing && in.outer_marker_passed) dev_.gear_down = true;
    if (since_eval_s_ >= kEvaluatePeriod_s) {
      since_eval_s_ = 0.0;
      last_ = evaluate(in);
    }
  }
  // Speed brakes (seed 10.1.3): triggers 1 and 2 at any time, 3 in the landing sequence,
  // 4 the urgency procedure; without any of them they are stowed.
  const bool above_gs =
      state_ == ApproachState::landing && in.above_glide_slope_m > kWellAboveGlideSlope_m;
  dev_.speed_brakes =
      dcd_sb_ > 0.0 && (in.expedite || in.restriction_missed || above_gs || urgency_brakes_);
  return dev_;
}

}  // namespace tgf::vertical
