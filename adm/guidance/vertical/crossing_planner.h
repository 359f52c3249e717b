#pragma once
/// Plans the crossing restrictions of a route in order (a STAR) and, each tick, gives the
/// longitudinal law its altitude target, the path's vertical-speed target and the speed
/// target; predicts which restriction will be missed and by how much.   Seed 10.3 (10.10-10.15).
///
/// Per tick, with the restricted fixes still ahead in route order and their along-track
/// distances (route manager: to-go of the active leg plus the following legs' lengths):
///   1. altitude at each fix: forward, the allowed altitude nearest to the one before (stay
///      high, climb only when a floor asks for it); backward, lowered where the next fix could
///      not be reached on its path from it;
///   2. path angle of each descent (10.10)-(10.12): idle thrust and clean drag at the start of
///      that descent and at the fix (the shallower angle) [PROPOSED], ER from the TAS there and
///      at the fix. The ground angle is the air angle
///      scaled by TAS / ground speed with the present along-track wind [PROPOSED: the seed
///      ignores wind; a 50 kt tail wind otherwise steepens the ground path by 10-17 %, the
///      whole margin];
///   3. a floor above the aircraft is climbed to at once (to the highest of the fixes that
///      follow without a ceiling between); a descent holds the present altitude until 1 nm
///      before the top of descent of the governing fix (the one whose path is lowest here),
///      then flies the frozen path with (10.14)/(10.15) as a commanded vertical speed toward
///      the fix altitude: the dual-control CVS of the longitudinal law (speed on thrust, rate on
///      C_L), which hands over to the K_h capture of the plane near the fix altitude;
///   4. speed: the next speed-restricted fix's speed from the top of descent of a path to it
///      or beyond it (digest §10.3 note), or from a level deceleration begun at
///      deceleration_distance_m; a restriction speed stays in force after its fix until the
///      next one replaces it [PROPOSED: STAR practice]; on the path the speed target is kept
///      within SP_error / 2 of the present speed so the CVS stays in dual control [PROPOSED];
///   5. prediction: the altitudes reachable at each fix at idle with speed brakes (descent) or
///      maximum climb thrust (climb), chained fix to fix; the first restriction they violate
///      by more than kMissTolerance_m is reported.
/// A restriction that cannot be met is flown as well as physics allows: the rate asked is
/// capped at the idle-with-speed-brakes rate, which the law's CVS reaches with the brakes out.
///
/// Units SI. Allocation-free and noexcept per tick. Proven by
/// tests/adm/crossing_planner_test.cpp (open loop) and tests/adm/crossing_behaviour_test.cpp
/// (closed loop with the open fleet in fast time, with and without wind).

#include <cstdint>
#include <span>

#include "adm/guidance/vertical/restriction.h"
#include "adm/performance/aircraft_type.h"

namespace tgf::vertical {

/// More restricted fixes ahead than this are planned up to this many (a STAR has fewer).
inline constexpr int kMaxPlannedFixes = 16;
/// A predicted altitude this far outside a restriction is reported as a miss [PROPOSED: the
/// 200 ft crossing tolerance of the acceptance tests; ATC's altimetry tolerance].
inline constexpr double kMissTolerance_m = 200.0 * 0.3048;
/// Smallest descent rate asked on the path, so the law stays in its CVS mode when the path is
/// briefly above the aircraft (the seed clamps h_dot_d <= 0) [PROPOSED].
inline constexpr double kMinPathRate_mps = 100.0 * 0.3048 / 60.0;
/// Shallowest path angle: a type whose idle thrust exceeds its drag still descends [PROPOSED].
inline constexpr double kMinPathAngle_rad = 0.5 * 3.14159265358979323846 / 180.0;
/// Altitude differences below this need no climb or descent (inside the law's level band
/// capture) [PROPOSED].
inline constexpr double kLevelTolerance_m = 50.0 * 0.3048;

struct PlannedFix {
  std::uint32_t id = 0;    ///< stable identity of the fix on the route (e.g. its leg index)
  double distance_m = 0;   ///< along-track ground distance still to fly to it (> 0)
  Restriction restriction;
};

struct PlannerInput {
  double h_m = 0, tas_mps = 0, cas_mps = 0, ground_speed_mps = 0, mass_kg = 0, dT_K = 0;
  /// The speed the aircraft flies in descent when no restriction speed applies (the pilot's
  /// command or its schedule): the CAS below the crossover and the Mach above it.
  double descent_cas_mps = 0, descent_mach = 0;
  /// The configuration flown now (flaps, gear): "as well as physics allows" (the rate cap of
  /// step 3 and the prediction's first leg) uses its drag, with the speed brakes out, so an
  /// aircraft that has extended flaps and gear to lose energy (seed 10.1, Figure 10.3) may also
  /// descend as steeply as they let it [PROPOSED]. The planned paths stay clean (10.10).
  perf::Config config = perf::Config::clean;
  bool gear_down = false;
  std::span<const PlannedFix> fixes;  ///< ahead, in route order
};

enum class VerticalPhase : std::uint8_t { none, climb, level_to_tod, descent_path, level };
const char* to_string(VerticalPhase p);

struct VerticalTarget {
  bool active = false;        ///< false: no restriction ahead; the pilot's targets stand
  VerticalPhase phase = VerticalPhase::none;
  double h_m = 0;             ///< altitude target for the law
  bool vs_commanded = false;  ///< fly toward h_m at vs_mps (dual-control CVS)
  double vs_mps = 0;          ///< magnitude [m/s]
  SpeedRestriction speed;     ///< kind none: the pilot's speed stands
  int governing = -1;         ///< index (in the input) of the fix whose path is flown
  double tod_distance_m = 0;  ///< from the aircraft to the top of descent (< 0: passed)
  double gamma_d_rad = 0;     ///< ground path angle of the governing fix
  double fix_altitude_m = 0;  ///< planned altitude at the governing fix
  int miss_index = -1;        ///< first restriction predicted to be missed (-1: none)
  std::uint32_t miss_id = 0;
  double miss_m = 0;          ///< by how much: > 0 above its ceiling, < 0 below its floor
};

class CrossingPlanner {
 public:
  /// Keeps references (they must outlive the planner).
  CrossingPlanner(const perf::AircraftType& type, const perf::GlobalParams& g);

  /// One tick. noexcept, allocation-free.
  VerticalTarget step(const PlannerInput& in) noexcept;
  /// Forget the frozen path and latched speed (new route, or restrictions withdrawn).
  void reset() noexcept;
  const VerticalTarget& last() const { return out_; }

 private:
  struct Forces {
    double idle_N, drag_N, drag_sb_N, climb_N, weight_N;
  };
  Forces forces(double h_m, double tas_mps, double mass_kg, double dT_K,
                perf::Config cfg = perf::Config::clean, bool gear_down = false) const noexcept;
  double fix_tas_mps(const PlannerInput& in, const Restriction& r, double h_m) const noexcept;

  const perf::AircraftType* type_;
  const perf::GlobalParams* g_;
  bool on_path_ = false;
  std::uint32_t path_id_ = 0;
  double path_gamma_ = 0;
  double path_h1_m_ = 0;
  double hold_h_m_ = 0;
  bool holding_ = false;
  bool vs_latched_ = false;
  double vs_prev_ = 0;
  SpeedRestriction speed_latched_;
  VerticalTarget out_;
};

}  // namespace tgf::vertical
