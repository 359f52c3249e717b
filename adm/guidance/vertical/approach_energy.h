#pragma once
/// Approach energy management: the energy gradients, the glide ratio, the distance remaining
/// to the runway (along a filed route, or for a vectored aircraft), the flap set and limit
/// speeds, and the prepare-for-approach state machine that raises the urgency (next flap,
/// speed brakes, gear) and retracts the speed brakes.
///                       Seed 10.1 (devices), 10.2 (eqs. 10.1-10.9, Figures 10.2-10.5).
///
/// Units SI inside (e [m^2/s^2], gradients [m/s^2], distances [m], speeds [m/s]); the seed's
/// glide ratio is nm per 1000 ft and is computed as such. Headings and courses true [rad].
/// Pure functions and a small value-type state machine: no allocation, noexcept per tick.
/// Proven by tests/adm/approach_energy_test.cpp (the digest's worked examples and Figure 10.5
/// reference cases, computed by hand from the seed's equations).

#include <cstdint>
#include <span>

#include "adm/guidance/lateral/guidance_params.h"
#include "adm/performance/aircraft_type.h"
#include "core/units.h"

namespace tgf::vertical {

// --- energy (10.1)-(10.6) --------------------------------------------------------------------
/// (5.11) e = V^2 / 2 + g h, with h the height above the runway.
double specific_energy(double tas_mps, double h_above_runway_m);
/// (10.3) eg = (T - D) / m: the energy the aircraft loses per metre flown at this thrust.
double energy_gradient(double thrust_N, double drag_N, double mass_kg);
/// (10.4) eg_n = (e_t - e_0) / x; x > 0 (a non-positive x gives -infinity: no distance left).
double needed_energy_gradient(double e_target, double e_now, double x_m);
/// (10.5) GR = x [nm] / (h above the runway [ft] / 1000); +infinity at or below the runway.
double glide_ratio(double x_m, double h_above_runway_m);
/// (10.6) eg_no_sb = eg + g dC_D,sb / C_L: the gradient with the speed brakes stowed.
double gradient_without_speed_brakes(double eg, double dcd_speed_brakes, double cl);

// --- distance remaining to the runway (10.7)-(10.9) -----------------------------------------
/// The seed caps the distance used in eg_n at 20 nm [RESTORED from "0 nm"].
inline constexpr double kDistanceCap_m = units::nm_to_m(20.0);
/// Turn radius r_t = V_G^2 / (g tan phi) (seed 8.5).
double turn_radius_m(double ground_speed_mps, double bank_rad);
/// (10.7)'s term of one fly-by course change |dpsi| [rad]: r_t (dpsi - 2 tan(dpsi / 2)), a
/// saving (<= 0). Turns sharper than flyover_cutoff_rad are flown over the fix (route manager,
/// guidance_params.h): no saving.
double fly_by_saving_m(double course_change_rad, double turn_radius_m,
                       double flyover_cutoff_rad = guidance::GuidanceParams{}.flyover_cutoff_rad);
/// (10.7) Sum of the segment lengths plus fly_by_saving_m over the course changes between them
/// (one fewer than the segments). Uncapped.
double route_distance_m(std::span<const double> segment_m, std::span<const double> course_change_rad,
                        double turn_radius_m);

/// The localizer as Figure 10.4 needs it, in a local east/north frame [m] (any origin).
struct LocalizerGeometry {
  double threshold_e_m = 0, threshold_n_m = 0;
  double outbound_course_rad = 0;  ///< from the runway outward (final course + pi)
  double outer_marker_m = 0;       ///< distance of the OM from the threshold
};
struct VectoredDistance {
  double x_m = 0;      ///< Figure 10.5's answer, capped at 20 nm
  double raw_m = 0;    ///< before the cap (the glide ratio uses it) [PROPOSED]
  bool wedge = false;  ///< inside the +-30 deg wedge: straight line to the threshold
  double d1_m = 0, d2_m = 0;
};
/// (10.8)-(10.9), Figure 10.5: present heading to the 30 deg intercept line, along it to Q
/// (3 nm outside the OM), then the localizer. A heading that never meets the line gives 20 nm.
VectoredDistance vectored_distance_to_runway(double ac_e_m, double ac_n_m, double heading_rad,
                                             const LocalizerGeometry& loc);

// --- devices (10.1) --------------------------------------------------------------------------
/// Flap set speeds V_set,i = 1.3 V_stall,LD + dV_i and limit speeds V_lim,i = V_set,i + 30 kt
/// (jets, turboprops) or + 20 kt (pistons) (seed 10.1.1; the dV_i are lost in the seed:
/// [PROPOSED] +80/+60/+40/+20 kt jets and turboprops, +30/+15/+5/+5 kt pistons, digest Table
/// 10.1). Index 1..4 = flaps1..flaps4 (BADA IC, TO, AP, LD); index 0 unused. CAS [m/s].
struct FlapSpeeds {
  double v_set[5]{};
  double v_lim[5]{};
  double v_le = 0;  ///< gear extension limit [PROPOSED: 270 / 180 / 140 kt jet / turboprop / piston]
};
FlapSpeeds flap_speeds(const perf::AircraftType& t, double mass_kg);
/// The seed's set-speed rule: the highest flap whose set speed is above the CAS.
int scheduled_flap(double cas_mps, const FlapSpeeds& s);
/// flaps0..flaps4 as the BADA configuration whose polar they fly.
perf::Config config_of_flap(int flap);
/// The speed-brake drag increment dC_D,sb: the type's spoiler increment, or [PROPOSED digest
/// 10.1.3] 0.02 for jets and turboprops and 0 (none) for pistons when the data give none.
double speed_brake_dcd(const perf::AircraftType& t);

// --- the prepare-for-approach state machine (Figures 10.2, 10.3) ----------------------------
enum class ApproachState : std::uint8_t { en_route, prepare, landing };

/// What the aircraft measures for one evaluation.
struct EnergyInputs {
  double tas_mps = 0, cas_mps = 0, h_above_runway_m = 0;
  double thrust_N = 0, drag_N = 0, mass_kg = 0, cl = 0;
  double x_raw_m = 0;         ///< distance remaining to the runway, before the 20 nm cap
  double target_tas_mps = 0;  ///< TAS of the final approach speed at the threshold
  bool expedite = false;              ///< trigger 1: ATC asked to expedite the descent
  bool restriction_missed = false;    ///< trigger 2: a crossing restriction predicted missed
  double above_glide_slope_m = 0;     ///< trigger 3 (landing): height above the glide slope
  bool outer_marker_passed = false;   ///< gear down in the landing sequence (seed 10.1.5)
  /// The aircraft can take the next flap now (below its limit speed less the margin, at a
  /// desired speed it can fly there): else Figure 10.3 goes on to the speed brakes.
  bool next_flap_available = true;
};

struct Devices {
  int flap = 0;  ///< flaps0..flaps4
  bool speed_brakes = false;
  bool gear_down = false;
};

/// [PROPOSED digest Fig 10.2 notes] evaluated at 1 Hz, one urgency step per 5 s at most; the
/// exemption is above 8000 ft with a glide ratio of at least 2.5 (the seed's prose); "well
/// above the glide slope" is 300 ft.
inline constexpr double kEvaluatePeriod_s = 1.0;
inline constexpr double kUrgencyStepMin_s = 5.0;
inline constexpr double kExemptHeight_m = units::ft_to_m(8000.0);
inline constexpr double kNormalGlideRatio = 2.5;
inline constexpr double kWellAboveGlideSlope_m = units::ft_to_m(300.0);

struct EnergyDecision {
  double eg = 0, eg_needed = 0, glide_ratio = 0;
  bool exempt = false;      ///< high and on a normal glide ratio: no action
  bool urgency = false;     ///< this evaluation raised the urgency
  bool retracted = false;   ///< this evaluation retracted the speed brakes (10.6)
};

class ApproachEnergyManager {
 public:
  ApproachEnergyManager(const perf::AircraftType& t, double mass_kg);

  /// The server's "prepare for approach" (and the landing sequence, on glide-slope capture).
  void set_state(ApproachState s) noexcept;
  ApproachState state() const { return state_; }

  /// One step of dt seconds; evaluates every kEvaluatePeriod_s. noexcept, allocation-free.
  const Devices& step(const EnergyInputs& in, double dt_s) noexcept;
  /// The flap the aircraft flies (its own flap sequence extends them): the urgency's "next
  /// flap" of Figure 10.3 is the one after it.
  void set_flap_flown(int flap) noexcept { dev_.flap = flap; }
  const Devices& devices() const { return dev_; }
  /// The speed brakes are out by the urgency procedure (trigger 4) until (10.6) retracts them.
  bool urgency_brakes() const { return urgency_brakes_; }
  const EnergyDecision& last_decision() const { return last_; }
  const FlapSpeeds& speeds() const { return speeds_; }

 private:
  EnergyDecision evaluate(const EnergyInputs& in) noexcept;

  FlapSpeeds speeds_;
  double dcd_sb_ = 0;
  ApproachState state_ = ApproachState::en_route;
  Devices dev_;
  bool urgency_brakes_ = false;  ///< brakes out by the urgency procedure (retracted by 10.6)
  double since_eval_s_ = 0, since_step_s_ = 1e9;
  EnergyDecision last_;
};

}  // namespace tgf::vertical
