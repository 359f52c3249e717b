#pragma once
/// One aircraft's vertical route guidance: each tick, the crossing restrictions of its route
/// ahead of the active leg go to the CrossingPlanner and its answer to Aircraft::set_vertical.
///                                                                  Seed 10.3 (10.10-10.15).
///
/// Per tick, after RouteGuidance::update (which gives the active leg, its distance to go and
/// the ground speed): restricted_fixes_ahead() into a fixed buffer, the planner's input from
/// the aircraft state and its own descent speed, CrossingPlanner::step, set_vertical. Engaged
/// only while the lateral guidance follows (or automatically captures) the route: vectors and
/// holds fly the pilot's targets.
/// ATC clearances [PROPOSED: FAA 7110.65 4-5-7.h / AIM 5-4-1 "descend via"; an altitude or
/// vertical-speed assignment cancels the published altitude restrictions, a speed assignment
/// the published speeds]: suspend_altitudes() (the server calls it on ALT and VS) and
/// suspend_speeds() (SPD) stand until resume() (any route command: ADDWPT, ROUTE, CROSS,
/// DIRECT), which also forgets the frozen path (the route may have changed).
/// When the last restriction is passed (or the route left) the aircraft keeps the altitude
/// the guidance was flying to: it becomes the pilot's selected altitude, so a STAR flown from
/// FL350 does not climb back to the altitude selected before it.
/// A predicted miss (CrossingPlanner: by more than kMissTolerance_m) raises new_miss() once per
/// fix, so the caller can log it outside the tick.
///
/// Units SI. update() is noexcept and allocation-free. Proven by
/// tests/server/vertical_commands_test.cpp (the real route manager and aircraft of a flight,
/// fast time, fed by ADDWPT / ROUTE / CROSS) and tests/server_alloc/tick_alloc_test.cpp.

#include <array>
#include <cstdint>
#include <memory>

#include "adm/aircraft.h"
#include "adm/guidance/lateral/guidance_laws.h"
#include "adm/guidance/lateral/route_manager.h"
#include "adm/guidance/vertical/crossing_planner.h"

namespace tgf::vertical {

class VerticalGuidance {
 public:
  /// Keeps references (they must outlive it).
  VerticalGuidance(const perf::AircraftType& type, const perf::GlobalParams& g);

  /// One tick, after the lateral guidance's update of the same tick. noexcept, no allocation.
  void update(Aircraft& ac, const guidance::RouteManager& m, const guidance::GuidanceInput& in,
              double dT_K) noexcept;

  void suspend_altitudes() { altitudes_ = false; }
  void suspend_speeds() { speeds_ = false; }
  /// A route command: restrictions flown again, planned afresh. May allocate (the fix storage).
  void resume();
  bool altitudes_suspended() const { return !altitudes_; }
  bool speeds_suspended() const { return !speeds_; }

  /// The planner's last answer (inactive when nothing is flown).
  const VerticalTarget& target() const { return target_; }
  /// The restricted fixes ahead at the last update (ids are route leg indices). Kept once a
  /// route command has called resume() (0 before: the planner then works in a per-thread
  /// buffer, so an aircraft that never had a route carries no fix storage).
  int fix_count() const { return fixes_ ? n_ : 0; }
  const PlannedFix& fix(int i) const { return (*fixes_)[static_cast<std::size_t>(i)]; }
  /// True from the update that first predicts a miss at a fix until clear_new_miss() (the
  /// caller logs it then, outside the tick).
  bool new_miss() const { return new_miss_; }
  void clear_new_miss() { new_miss_ = false; }

 private:
  CrossingPlanner planner_;
  const perf::AircraftType* type_;
  std::unique_ptr<std::array<PlannedFix, kMaxPlannedFixes>> fixes_;  ///< from the first resume()
  int n_ = 0;
  VerticalTarget target_;
  bool altitudes_ = true, speeds_ = true;
  bool was_active_ = false;
  double last_h_m_ = 0.0;
  bool new_miss_ = false;
  std::int64_t reported_miss_ = -1;
};

}  // namespace tgf::vertical
