#pragma once
/// A route: ARINC 424 legs (path and terminator) with fly-by / fly-over waypoints and the
/// altitude and speed constraints of each waypoint.                   Seed 8.1 (Figures 8.1-8.4).
///
/// Legs (seed 8.1; ARINC 424 names):
///   IF  initial fix: a point that starts the route (no path into it);
///   TF  track to fix: the rhumb line from the previous leg's terminator (needs a previous leg);
///   DF  direct to fix: from wherever the aircraft is, straight to the fix;
///   CF  course to fix: the rhumb line through the fix on a given TRUE course (the caller
///       converts a magnetic course; tgf has no magnetic-variation model yet, seed gap G9);
///   RF  radius to fix: the arc round a centre, in a turn direction, ending at the fix's azimuth
///       from the centre; the radius is |centre - fix| (rhumb distance).
///   HM  hold to manual termination: the path to the fix as a TF (a DF when it is the first
///       leg), then a holding pattern there (holding_pattern.h; inbound course course_rad, NaN:
///       the course flown into the fix; turn; hold_leg_time_s / hold_leg_distance_m, 0: ICAO
///       default) until RouteManager::exit_hold(), which continues with the next leg at the fix.
/// Constraints are kept per waypoint for the vertical guidance (a later issue); lateral guidance
/// ignores them.
///
/// Routes are built between ticks (commands, scenario load): append() validates and throws
/// tgf::Error naming the waypoint and the field. Consecutive fixes closer than kMinLegLength_m
/// are merged (the later fix's fly-over flag is kept, seed 8.4.5 pitfall).
/// Units: SI, angles [rad] true. Tests: tests/adm/guidance_laws_test.cpp (Route.*).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "adm/navigation/geodesy.h"
#include "core/units.h"

namespace tgf::guidance {

enum class LegType : std::uint8_t { IF, TF, DF, CF, RF, HM };
const char* to_string(LegType t);

enum class AltitudeConstraint : std::uint8_t { none, at, at_or_above, at_or_below, window };
const char* to_string(AltitudeConstraint a);

/// Vertical and speed restrictions at a waypoint (carried now; flown by the vertical guidance).
struct Constraints {
  AltitudeConstraint altitude = AltitudeConstraint::none;
  double alt_m = 0;        ///< at / at or above / at or below; window: the lower limit
  double alt_upper_m = 0;  ///< window: the upper limit (> alt_m)
  bool flight_level = false;  ///< the altitudes are flight levels (standard pressure altitude)
  std::optional<double> cas_max_mps;  ///< speed at the waypoint, CAS
  std::optional<double> mach_max;     ///< speed at the waypoint, Mach (at most one of the two)
};

struct Waypoint {
  std::string id;
  nav::LatLon pos;
  bool fly_over = false;    ///< pass over the fix before turning (else fly-by)
  bool is_vor_dme = false;  ///< a VOR/DME station (chapter 9 station selection)
  Constraints constraints;
};

struct Leg {
  LegType type = LegType::TF;
  Waypoint fix;           ///< the terminator
  double course_rad = 0;  ///< CF: true course into the fix; HM: inbound course (NaN: as flown)
  nav::LatLon center;     ///< RF: turn centre
  int turn = +1;          ///< RF, HM: +1 right (clockwise), -1 left
  double radius_m = 0;    ///< RF: computed on append
  double hold_leg_time_s = 0;      ///< HM: inbound leg time (0: ICAO default by altitude)
  double hold_leg_distance_m = 0;  ///< HM: outbound leg distance instead of time (0: timed)
};

inline constexpr double kMinLegLength_m =
    units::nm_to_m(0.01);                     ///< [PROPOSED] 0.01 nm (seed 8.4.5)
inline constexpr std::size_t kMaxLegs = 256;  ///< [PROPOSED] capacity per route

class Route {
 public:
  Route() = default;
  /// Appends a leg; throws tgf::Error (waypoint id, field, value) when it is not flyable: a TF
  /// without a previous leg, a non-finite position or course, an RF with no radius, too many legs.
  /// Returns false when the leg was merged into the previous one (zero length).
  bool append(Leg leg);
  /// A TF (or IF if the route is empty) to a waypoint: the common ADDWPT case.
  bool append_waypoint(const Waypoint& w);
  void clear() {
    legs_.clear();
    initial_fix_capture_ = false;
  }
  /// The route asks for the initial-fix capture (seed 12.7: fly through the first fix) rather
  /// than the automatic one; route text ":IF" on the first waypoint.
  void set_initial_fix_capture(bool on) { initial_fix_capture_ = on; }
  bool initial_fix_capture() const { return initial_fix_capture_; }

  std::size_t size() const { return legs_.size(); }
  bool empty() const { return legs_.empty(); }
  const Leg& operator[](std::size_t i) const { return legs_[i]; }
  const std::vector<Leg>& legs() const { return legs_; }
  /// Index of the first leg ending at waypoint id, or nullopt.
  std::optional<std::size_t> find(const std::string& id) const;
  /// Replaces the crossing restriction of leg i's terminator (CROSS); i < size().
  void set_constraints(std::size_t i, const Constraints& c) { legs_[i].fix.constraints = c; }

 private:
  std::vector<Leg> legs_;
  bool initial_fix_capture_ = false;
};

}  // namespace tgf::guidance
