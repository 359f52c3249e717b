#pragma once
/// One simulated aircraft: its type's shared model, its state, the pilot's targets and the
/// controller memory; step() runs guidance targets -> control laws -> dynamics.
///                                                                Seed 2 (dynamics), 4-7 (control).
///
/// AircraftModel is built once per type and step size at load (it designs the longitudinal
/// gains, seed 6, and the discrete roll model, seed 2.14) and is shared read-only by every
/// aircraft of the type. Aircraft is a small value (about 1.2 KB) that the server steps in parallel.
///
/// Commands (called between ticks by the server, never during step()) validate their input and
/// throw tgf::Error with the field and value when it is outside what the type can fly; a
/// rejected command changes nothing. The pilot API follows the control protocol:
///   command_altitude(h, optional vs)  selected altitude, optionally at a vertical speed
///   command_vertical_speed(vs)        fly the current altitude change at this rate (0: off)
///   command_speed_cas / _mach / _cas_mach / _schedule
///   command_heading(psi, TurnDirection)
/// Route guidance (seed 8, adm/guidance/route_guidance.h) steers through set_lateral(): a
/// heading (or bank) target each tick, the same seam the heading command uses.
///
/// Per step: ISA conditions at h (dT from the environment); speed target (speed_schedule.h);
/// thrust limits and drag from the performance model; longitudinal_step (C_L, thrust, speed
/// brakes); lateral_step (phi_des); dynamics::Integrator::step. No allocation, no throw.
/// Devices (seed 10.1, control/flap_schedule.h): the aircraft flies the BADA configuration
/// its flaps select, with that configuration's polar, stall speed (C_L limit, minimum speed)
/// and idle thrust, and the gear increment when the gear is down. En route a commanded speed
/// (not the schedule) below the current configuration's minimum extends the flaps one setting per
/// step (never above that setting's limit speed), and a faster one retracts them; the gear is
/// down in the landing configuration below V_LE [PROPOSED]. The speed target is limited to
/// [V_min(config), min(V_MO/M_MO, V_lim(config))]. Commands below the minimum speed of every
/// configuration (the landing one, 1.3 V_stall,LD) are refused.
/// Take-off (seed 5.2.2 Regions 12-14, control/takeoff.h): an aircraft built on a runway
/// (RunwayPosition) is parked at the threshold on the runway course; command_takeoff() starts
/// the ground roll at take-off thrust in the take-off configuration with the gear down; from
/// V_R - 20 kt it rotates (C_L ramp), at V_R it lifts off and flies Region 14 (speed-only law
/// on V_R ramping to V_R + 10 kt at take-off thrust, runway course) to 400 ft above the runway,
/// where the gear comes up and the speed-altitude plane takes over toward the cleared altitude
/// (default 6,000 ft above the runway) on the climb schedule, thrust limited to 90 % of the
/// take-off thrust and the flaps retracting
/// one setting at a time (10.1.2, flap_schedule.h), accelerating to retract them, until clean.
/// Take-off thrust is BADA's C_th,TO x maximum climb thrust (5.47). The TO/LD bank limits
/// apply in Region 14 and in flight below H_max,TO (400 ft) above the runway elevation (above
/// sea level for an aircraft created in flight). Until phase() == airborne the lateral target is
/// the runway course (a heading set earlier is replaced): the caller engages a route or heading
/// (set_lateral / RouteGuidance) once the aircraft is airborne.
/// ILS approach and landing (seed 5.2.3 Regions 9-11, 10.1.1, 10.1.4-10.1.6, 12.11.2;
/// control/landing.h): command_ils() clears the aircraft for the approach and landing on a
/// runway (glide-slope angle and TCH per runway). It stays in the speed-altitude plane on the
/// pilot's targets (an altitude command keeps the clearance) until the localizer is established
/// (within half scale, kLocalizerEstablished, heading within 30 deg of the course) and it
/// reaches the glide slope from below or level (or is already above it inside the glide-slope
/// coverage); then phase approach, Region 9: the dual law on (5.54) with the approach speed
/// schedule of Tables 5.2/5.3 read at the height above the runway (a speed commanded on the
/// glide slope holds down to 1,000 ft, kStabilisedHeight; the schedule never raises the desired
/// speed after capture), always inside the flown configuration's minimum and limit speeds
/// (Tables 10.1/10.2), flaps by the set speeds (10.1.1, never retracting, one step per update)
/// and the gear down past the outer marker (10.1.5) or in the landing configuration; the
/// approach energy management goes on in its landing state (vertical/approach_guidance.h:
/// speed brakes by 10.1.3 triggers 3 and 4 (stowed below 1,000 ft), the urgency's next flap
/// where it can be flown, else the speed brakes, then the gear). Phase
/// flare, Region 10, from the flare height (control::flare_height_m: the seed's quadratic
/// tangent to the aircraft's glide path, started where it touches down at the aiming point,
/// at most 100 ft), on V_LD; touchdown when the wheels reach the runway; phase rollout, Region 11:
/// C_L 0, idle, spoiler, wheel brakes 0.3 W along the runway course, until rollout_finished()
/// (5.55: the caller removes the aircraft). set_glide_slope_error() is the navigation seam (the ILS
/// glide-slope error of nav/ils_error.h, fed by RouteGuidance). The lateral target stays the
/// caller's (RouteGuidance flies the localizer) until the rollout.
/// command_go_around() (or an altitude command on the glide slope, which is its missed-approach
/// altitude) aborts: phase airborne, go-around thrust (C_th,TO x maximum climb) until the flaps
/// are clean, gear up, flaps retracting by the take-off schedule, runway course, climb schedule
/// to the missed-approach altitude (default kMissedApproachHeight above the runway).
///
/// Example: tests/examples/aircraft_example_test.cpp (one model per type, then command and step).
/// Tests: tests/adm/aircraft_test.cpp, tests/adm/behaviour_test.cpp (seed ch. 12 scenarios).

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "adm/altimeter_datum.h"
#include "adm/control/flap_schedule.h"
#include "adm/control/lateral_control.h"
#include "adm/control/longitudinal_control.h"
#include "adm/control/longitudinal_gains.h"
#include "adm/control/speed_schedule.h"
#include "adm/dynamics/integrator.h"
#include "adm/guidance/vertical/approach_guidance.h"
#include "adm/guidance/vertical/crossing_planner.h"
#include "adm/guidance/vertical/speed_limit.h"
#include "adm/performance/aircraft_type.h"

namespace tgf {

namespace guidance {
struct Localizer;
}

/// Everything the aircraft of one type share at one step size.
class AircraftModel {
 public:
  /// Keeps references to type and g (they must outlive the model). Throws tgf::Error naming
  /// the type and field when the data give no valid integrator or gain design.
  AircraftModel(const perf::AircraftType& type, const perf::GlobalParams& g, double dt_s);
  // A temporary type or g would dangle.
  AircraftModel(perf::AircraftType&&, const perf::GlobalParams&, double) = delete;
  AircraftModel(const perf::AircraftType&, perf::GlobalParams&&, double) = delete;

  const perf::AircraftType& type() const { return *type_; }
  const perf::GlobalParams& global() const { return *global_; }
  double dt_s() const { return integrator_.dt_s(); }
  const dynamics::Integrator& integrator() const { return integrator_; }
  const control::LongitudinalGains& gains() const { return gains_; }
  const control::LongitudinalParams& longitudinal_params() const { return lon_params_; }
  const control::LateralParams& lateral_params() const { return lat_params_; }
  /// Highest C_L the laws may use in a configuration (stall margin applied).
  double cl_limit(perf::Config c) const { return cl_limit_[perf::index(c)]; }
  /// perf::vmo_mmo_crossover_m(type), computed once for the per-step envelope.
  double vmo_crossover_m() const { return vmo_crossover_m_; }

 private:
  const perf::AircraftType* type_;
  const perf::GlobalParams* global_;
  dynamics::Integrator integrator_;
  control::LongitudinalGains gains_;
  control::LongitudinalParams lon_params_;
  control::LateralParams lat_params_;
  std::array<double, perf::kConfigCount> cl_limit_{};
  double vmo_crossover_m_ = 0.0;
};

/// Where the aircraft flies in the terminal sequence (seed 5.2.2-5.2.3).
enum class FlightPhase : std::uint8_t {
  parked,         ///< on the runway at rest, waiting for the take-off clearance
  takeoff_roll,   ///< Region 12
  rotation,       ///< Region 13
  initial_climb,  ///< Region 14, lift-off to 400 ft above the runway
  airborne,       ///< the speed-altitude plane (and CVS)
  approach,       ///< Region 9, on the glide slope
  flare,          ///< Region 10, from the flare height (at most 100 ft) to touchdown
  rollout,        ///< Region 11, the landing ground run
};
/// One lower-case word per phase (the trace column), e.g. "takeoff_roll".
const char* to_string(FlightPhase p);

/// A runway threshold to take off from: position, elevation (the aircraft's h there) and the
/// true runway course.
struct RunwayPosition {
  double lat_rad = 0, lon_rad = 0, elevation_m = 0, course_rad = 0;
};

/// The runway of an ILS clearance: threshold, elevation, landing course (true), length, and its
/// glide slope (angle, threshold crossing height).
struct IlsRunway {
  double lat_rad = 0, lon_rad = 0, elevation_m = 0, course_rad = 0, length_m = 0;
  double gs_angle_rad = 0, tch_m = 0;
};

/// Where and how the wheels met the runway (valid once the aircraft has landed).
struct Touchdown {
  bool valid = false;
  double distance_past_threshold_m = 0;
  double sink_rate_mps = 0;  ///< -h_dot at touchdown (> 0 descending)
  double cas_mps = 0;
};

/// What the pilot (or the scenario) asked for.
struct PilotTargets {
  double h_m = 0;               ///< selected altitude
  bool vs_commanded = false;    ///< fly the altitude change at vs_mps
  double vs_mps = 0;            ///< commanded vertical speed magnitude
  control::SpeedRequest speed;  ///< CAS, Mach, CAS/Mach pair or schedule
  control::LateralCommand lateral;
};

/// What the last step did (for telemetry, validation plots and tests).
struct StepReport {
  control::Region region = control::Region::none;
  control::SpeedUnit speed_unit = control::SpeedUnit::cas;
  double speed_target = 0;  ///< resolved, envelope-limited target (CAS [m/s] or Mach)
  double cl = 0, thrust_N = 0, spoiler_fraction = 0, phi_des_rad = 0;
  double thrust_max_N = 0, thrust_idle_N = 0;
  double hdot_desired_mps = 0;
  dynamics::StepStatus status = dynamics::StepStatus::ok;
  perf::Config config = perf::Config::clean;  ///< the configuration flown
  bool gear_down = false;                     ///< the gear flown
};

class Aircraft {
 public:
  /// Starts in trimmed flight at the state's speed, flight path and altitude, holding them:
  /// the targets are the current altitude, CAS and heading. Throws tgf::Error when the state
  /// is not finite or outside (0, 2 V_MO) airspeed / positive mass.
  Aircraft(const AircraftModel& model, const dynamics::AircraftState& initial,
           const dynamics::Environment& env);
  /// Parked at rest on the runway threshold, take-off flaps and gear down, ready for
  /// command_takeoff(). Throws tgf::Error when the mass is outside [m_min, m_max] (where the type
  /// gives them) or a value is not finite.
  Aircraft(const AircraftModel& model, const RunwayPosition& runway, double mass_kg,
           const dynamics::Environment& env);

  /// Take-off clearance: starts the roll. Until the aircraft is airborne (400 ft) an altitude
  /// command sets the cleared altitude (its vertical speed is ignored) and a speed command is
  /// kept for the climb-out. cleared_altitude_m (pressure altitude) defaults to
  /// kDefaultClearedHeight above the runway. Throws tgf::Error (nothing changes) when the
  /// aircraft is not parked on a runway or the altitude is not above the runway and <= h_MO.
  void command_takeoff(std::optional<double> cleared_altitude_m = std::nullopt);
  FlightPhase phase() const { return flight_phase_; }
  bool on_ground() const {
    return flight_phase_ == FlightPhase::parked || flight_phase_ == FlightPhase::takeoff_roll ||
           flight_phase_ == FlightPhase::rotation || flight_phase_ == FlightPhase::rollout;
  }
  /// V_R of this aircraft (CAS [m/s]), fixed when it is placed on the runway.
  double rotation_speed_cas_mps() const { return v_r_mps_; }
  double runway_elevation_m() const { return runway_elevation_m_; }
  /// The altimeter datum for the present height (altimeter_datum.h): the departure runway, moving
  /// to the ILS runway after an ILS clearance, sea level for an aircraft created airborne.
  double altimeter_datum_m() const { return datum_.at(x_.position.h_m); }

  /// Cleared for the ILS approach and landing on loc's runway (glide slope gs_angle_rad, threshold
  /// crossing height tch_m). Throws tgf::Error (nothing changes) when the aircraft is not
  /// airborne in the speed-altitude plane or on an approach, or the angle is outside 1..7 deg or
  /// the TCH outside 0..100 ft.
  void command_ils(const guidance::Localizer& loc, double gs_angle_rad, double tch_m);
  /// Missed approach to missed_approach_altitude_m (default kMissedApproachHeight above the
  /// runway). Throws tgf::Error (nothing changes) when no ILS approach is flown (cleared or on
  /// the glide slope), on the landing roll, or the altitude is not 400 ft above the runway..h_MO.
  void command_go_around(std::optional<double> missed_approach_altitude_m = std::nullopt);
  /// True while an ILS clearance is armed (glide slope not yet captured).
  bool ils_armed() const { return ils_armed_; }
  /// The runway of the last ILS clearance.
  const IlsRunway& ils_runway() const { return ils_; }
  /// (5.55): on the landing roll at V_IAS <= V_LD - 20 kt: the caller removes the aircraft.
  bool rollout_finished() const;
  const Touchdown& touchdown() const { return touchdown_; }
  /// Along the ILS runway's course from its threshold to the aircraft [m] (+ past it).
  double distance_past_threshold_m() const;
  /// Height above the true glide path of the ILS runway [m] (+ above).
  double glide_slope_deviation_m() const;
  /// V_LD of the approach (CAS [m/s]), fixed at glide-slope capture (0 before).
  double landing_speed_cas_mps() const { return v_ld_mps_; }
  /// Prepare for approach (seed 10.2, vertical/approach_guidance.h): from the ILS clearance to
  /// glide-slope capture, a high aircraft descends to the glide slope's altitude at Q and slows
  /// to the approach speed there, and the energy gradients choose flaps, speed brakes and gear.
  const vertical::ApproachGuidance& approach_guidance() const { return approach_; }
  /// Guidance seam for the distance along a filed route to the threshold (10.7) [m]; NaN (the
  /// default, and after each glide-slope capture) for the vectored distance of 10.8-10.9.
  /// RouteGuidance::update feeds it each tick (NaN unless a route leads to the localizer).
  void set_route_distance_to_runway(double x_m) noexcept { route_to_go_m_ = x_m; }
  /// The speed brakes of the approach energy management are out (seed 10.1.3: triggers 2 and
  /// 4 before the glide slope, 3 and 4 on it).
  bool approach_speed_brakes() const { return approach_brakes_; }
  /// Navigation seam: the indicated glide path lies this much above the true one [m] (0: none).
  void set_glide_slope_error(double error_m) noexcept {
    gs_error_m_ = std::isfinite(error_m) ? error_m : 0.0;
  }

  void command_altitude(double h_m, std::optional<double> vs_mps = std::nullopt);
  void command_vertical_speed(double vs_mps);
  void command_speed_cas(double cas_mps);
  void command_speed_mach(double mach);
  void command_speed_cas_mach(double cas_mps, double mach);
  void command_speed_schedule();
  /// On an ILS clearance (armed or on the glide slope) a heading breaks the approach off
  /// (break_off_approach). Throws tgf::Error on the landing roll or a non-finite heading.
  void command_heading(double psi_rad,
                       control::TurnDirection dir = control::TurnDirection::shortest);
  /// The guidance seam: any lateral target (heading with direction, or bank).
  void set_lateral(const control::LateralCommand& c);
  /// The vertical guidance seam (seed 10.3): while v.active its altitude, path vertical speed
  /// and restriction speed replace the pilot's; the caller feeds vertical::CrossingPlanner's
  /// answer each tick with the route's restricted fixes, and an inactive target (the default)
  /// returns to the pilot's targets, which are kept. Throws tgf::Error on a non-finite or
  /// out-of-envelope target (nothing changes).
  void set_vertical(const vertical::VerticalTarget& v);
  const vertical::VerticalTarget& vertical_target() const { return vertical_; }
  /// The 250 kt below 10,000 ft rule of the speed schedule (on by default; speed_limit.h).
  void set_speed_limit_rule(const vertical::SpeedLimitRule& r) { speed_rule_ = r; }

  /// Advances the aircraft by the model's dt. Never throws, never allocates.
  dynamics::StepStatus step(const dynamics::Environment& env) noexcept;

  const dynamics::AircraftState& state() const { return x_; }
  const PilotTargets& targets() const { return targets_; }
  const StepReport& last_step() const { return report_; }
  /// The controls the last step flew (for derived outputs: trace, POS, DIS).
  dynamics::Controls last_controls() const {
    dynamics::Controls u;
    u.thrust_N = report_.thrust_N;
    u.cl = report_.cl;
    u.phi_des_rad = report_.phi_des_rad;
    u.spoiler_fraction = report_.spoiler_fraction;
    u.config = report_.config;
    u.gear_down = report_.gear_down;
    return u;
  }
  const control::LongitudinalState& longitudinal_state() const { return lon_; }
  /// The configuration the flaps select now (flown from the next step) and the gear.
  perf::Config config() const { return control::flap_config(flaps_); }
  bool gear_down() const { return gear_down_; }
  /// The lowest CAS a command may ask for now: the landing configuration's minimum speed at the
  /// current mass and altitude (control::min_selectable_speed_cas_mps).
  double min_command_cas_mps() const;
  const AircraftModel& model() const { return *model_; }

 private:
  control::LongitudinalInputs measure(const dynamics::Environment& env,
                                      const atmosphere::Conditions& c, double cl_prev) const;
  // The same with the CAS at hand (cas_mps == tas_to_cas(V, c)).
  control::LongitudinalInputs measure(const dynamics::Environment& env,
                                      const atmosphere::Conditions& c, double cl_prev,
                                      double cas_mps) const;
  void reject_below_minimum(double cas_mps) const;
  dynamics::StepStatus ground_step(const dynamics::Environment& env) noexcept;
  dynamics::StepStatus initial_climb_step(const dynamics::Environment& env) noexcept;
  dynamics::StepStatus approach_step(const dynamics::Environment& env) noexcept;
  dynamics::StepStatus rollout_step(const dynamics::Environment& env) noexcept;
  /// Prepare for approach this step: the approach guidance's answer (inactive when not high).
  vertical::VerticalTarget prepare_for_approach(const dynamics::Environment& env,
                                                const atmosphere::Conditions& c) noexcept;
  /// Along-track (+ past the threshold) and cross-track (+ right) of the ILS runway [m].
  void ils_geometry(double& along_m, double& cross_m) const noexcept;
  /// Captures the glide slope when the clearance's conditions hold (true: now in approach).
  bool try_glide_slope_capture(const dynamics::Environment& env) noexcept;
  void begin_go_around(double missed_approach_altitude_m);
  /// A heading vector on the approach: the ILS clearance ends (armed or captured); on the
  /// glide slope the aircraft levels at its altitude (at least kInitialClimbHeight above the
  /// runway) and holds its CAS in the present configuration.
  void break_off_approach();
  /// The devices for this step and the speed target inside the configuration's envelope.
  control::ResolvedSpeed update_devices(const control::ResolvedSpeed& wanted,
                                        const atmosphere::Conditions& c, double cas_mps);

  const AircraftModel* model_;
  dynamics::AircraftState x_;
  PilotTargets targets_;
  control::SchedulePhase phase_ = control::SchedulePhase::cruise;
  control::LongitudinalState lon_;
  control::LateralState lat_;
  StepReport report_;
  vertical::VerticalTarget vertical_;
  vertical::SpeedLimitRule speed_rule_;
  int flaps_ = 0;  ///< flaps0..4 (control::flap_config)
  bool gear_down_ = false;
  double dT_K_ = 0.0;  ///< ISA offset of the last step (command checks between steps)
  FlightPhase flight_phase_ = FlightPhase::airborne;
  bool departure_ = false;  ///< climbing out: flaps retract by the take-off schedule
  double runway_elevation_m_ = 0.0;
  AltimeterDatum datum_;
  double runway_course_rad_ = 0.0;
  double v_r_mps_ = 0.0, cl_r_ = 0.0;  ///< V_R (CAS) and C_LR (5.48)
  double cleared_altitude_m_ = 0.0;
  IlsRunway ils_;
  double ils_m_per_rad_lat_ = 0.0, ils_m_per_rad_lon_ = 0.0;  ///< local scale at the threshold
  bool ils_armed_ = false;
  bool go_around_ = false;  ///< missed approach: go-around thrust until the flaps are clean
  double gs_error_m_ = 0.0;
  double v_ld_mps_ = 0.0;
  double flare_h_m_ = 0.0;       ///< flare height H_f, fixed where the flare starts
  double flare_rate_mps_ = 0.0;  ///< the glide-path rate V_G tan(gamma) the flare starts from
  double device_timer_s_ = 0.0;  ///< time since the last flap step on the approach
  vertical::ApproachGuidance approach_;
  double route_to_go_m_ = std::numeric_limits<double>::quiet_NaN();
  bool approach_brakes_ = false;
  Touchdown touchdown_;
};

}  // namespace tgf
