#pragma once
/// The prepare-for-approach state of an aircraft cleared for an ILS: it descends and slows
/// within the distance it has so that it meets the glide slope from below at the approach
/// speed, and it judges by the energy gradients when flaps, speed brakes and gear are needed.
///                                   Seed 10.2 (prepare for approach, 10.1-10.9), 10.3, 10.1.3.
///
/// The aircraft (Aircraft::command_ils .. glide-slope capture) steps it each tick with its
/// state and the distance remaining to the runway (10.7 along a route, fed by RouteGuidance,
/// else 10.8-10.9 for a vectored aircraft); from the capture to the flare landing_step() goes on
/// with the energy manager in its landing state. Two parts:
///   - the descent: when the cleared altitude is above the glide slope at its coverage limit
///     (kGlideSlopeRange_m; lower, the aircraft meets the slope from below or level at its
///     cleared altitude, as a pilot on a vector does), the aircraft is "high": the coverage
///     limit becomes a crossing restriction at or below the glide slope's altitude at the point
///     Q of Figure 10.4 (3 nm outside the outer marker, where the seed's vectored aircraft is
///     established) at the approach speed there, flown by the CrossingPlanner of 10.3 (top of
///     descent, geometric path, dual control, no level-off/descent alternation); the aircraft
///     then flies level into the slope and captures it from below near Q. [PROPOSED: the seed's
///     prose "may descend and decelerate within the constraints it has been given" names no
///     altitude; the glide slope at Q is the one from which the seed's regulation vectored
///     approach captures it from below, and a slope captured from above dives.]
///   - the devices (ApproachEnergyManager): flaps by the set speeds, the urgency of Figures
///     10.2/10.3 (next flap below its limit speed, speed brakes, gear) and the retraction of
///     10.6; speed brakes also by trigger 2 of 10.1.3: the restriction "cannot otherwise be
///     met" when the energy gradient it needs, (e_fix - e) / d (10.4 toward the fix), is
///     steeper than the clean idle one, (T_idle - D_clean) / m (10.3); they go in again once it
///     is kSpeedBrakeMargin shallower [PROPOSED hysteresis], and the planner's miss prediction
///     (beyond what the brakes can do) keeps them out.
/// Units SI, noexcept and allocation-free per tick. Proven by
/// tests/adm/approach_energy_flight_test.cpp (the real aircraft cleared for an ILS from high
/// and fast, vectored and straight in).

#include "adm/guidance/vertical/approach_energy.h"
#include "adm/guidance/vertical/crossing_planner.h"

namespace tgf::vertical {

struct ApproachGuidanceInput {
  double h_m = 0, tas_mps = 0, cas_mps = 0, ground_speed_mps = 0, mass_kg = 0, dT_K = 0;
  double thrust_N = 0, drag_N = 0, cl = 0;  ///< of the last step (eg, 10.3)
  double idle_thrust_N = 0, clean_drag_N = 0;  ///< idle, and the drag without speed brakes
  double runway_elevation_m = 0;
  double x_raw_m = 0;             ///< distance remaining to the threshold (10.7 / 10.8-10.9)
  double q_distance_m = 0;        ///< Q from the threshold (outer marker + 3 nm)
  double q_altitude_m = 0;        ///< the glide slope's altitude at Q
  double coverage_distance_m = 0; ///< the glide slope's coverage limit from the threshold
  double coverage_altitude_m = 0; ///< the glide slope's altitude there
  double cleared_altitude_m = 0;  ///< the pilot's selected altitude
  double q_cas_mps = 0;           ///< the approach speed at Q (Table 5.2/5.3)
  double threshold_tas_mps = 0;   ///< TAS of the final approach speed at the threshold (10.4)
  double descent_cas_mps = 0, descent_mach = 0;  ///< the descent speed before the restriction
  perf::Config config = perf::Config::clean;     ///< flaps flown (PlannerInput::config)
  bool gear_down = false;
};

struct ApproachGuidanceOutput {
  VerticalTarget vertical;  ///< inactive: not high, the pilot's targets stand
  Devices devices;          ///< flap floor, speed brakes, gear (seed 10.1)
};

/// Above the glide slope's altitude at the coverage limit by more than this, the aircraft is
/// high [PROPOSED: the crossing planner's level band, 100 ft].
inline constexpr double kHighMargin_m = units::ft_to_m(100.0);
/// Trigger 2's brakes go in when the needed gradient is this share shallower than the clean
/// idle one [PROPOSED: a hysteresis wider than one evaluation's change].
inline constexpr double kSpeedBrakeMargin = 0.15;

class ApproachGuidance {
 public:
  /// Keeps references (they must outlive it).
  ApproachGuidance(const perf::AircraftType& type, const perf::GlobalParams& g, double mass_kg);

  /// The ILS clearance: prepare for approach with the flap speeds of this mass.
  void begin(double mass_kg) noexcept;
  /// Go-around, vector-off or a new clearance: back to en route.
  void end() noexcept;
  /// Glide slope captured: the prepare-for-approach descent ends and the energy management
  /// goes on in the landing sequence (state landing: seed 10.1.3 trigger 3, and the urgency
  /// of Figures 10.2/10.3 toward the threshold), stepped by landing_step().
  void land() noexcept;
  /// One step of the landing sequence (after land()): in.above_glide_slope_m for trigger 3,
  /// flap_flown the aircraft's flap. Returns the devices it asks for. noexcept, no allocation.
  const Devices& landing_step(const EnergyInputs& in, int flap_flown, double dt_s) noexcept;
  bool active() const { return active_; }

  ApproachGuidanceOutput step(const ApproachGuidanceInput& in, double dt_s) noexcept;

  const ApproachEnergyManager& energy() const { return energy_; }
  const Devices& devices() const { return dev_; }
  /// True while the aircraft is high and still above the restriction's altitude before it
  /// (the glide slope is then to be met from below).
  bool descending() const { return descending_; }
  /// The distance remaining of the last step [m] (before the 20 nm cap).
  double distance_remaining_m() const { return x_raw_m_; }

 private:
  const perf::AircraftType* type_;
  ApproachEnergyManager energy_;
  CrossingPlanner planner_;
  Devices dev_;
  double x_raw_m_ = 0.0;
  bool active_ = false, high_ = false, descending_ = false, fix_brakes_ = false;
};

}  // namespace tgf::vertical
