#pragma once
/// The lateral guidance manager: route following, automatic / vectored / direct / initial-fix
/// route capture, heading hold and end of route.                Seed 8.3 (Figures 8.20, 8.28-8.29).
///
/// Per tick, step() takes the guidance input (ESTIMATED position, true heading, ground track and
/// ground speed, the FTE offset) and returns the target of the lateral control law
/// (control::LateralCommand: a heading with a turn direction, or a bank).
///   route following (8.3.1): TF/CF tracking law [8:1.3]-[8:1.6]; DF course law; RF arc law; a
///     fly-by transition at constant nominal bank starts when the distance to go reaches
///     l_offset [8:1.13] (capped at the leg length) and ends within 5 deg of the next leg's
///     course; fly-over (and course changes > 150 deg, [PROPOSED]) ends on the 0.1 nm halo or
///     abeam the fix, the next leg's tracking law then rejoins.
///   automatic capture (8.3.2.1): capture segment (criteria #1-#3), dynamic fix 3 r_t ahead,
///     DF to it, merge when |delta| <= l_turn [8:1.15]; the segment advances when its distance
///     to go reaches the fly-by l_offset [PROPOSED, digest 4.3.2].
///   merge (8.2.3.2, digest 3.6.2 variant): at l_turn a capture turns at the nominal bank toward
///     the segment until the heading is within 5 deg of its wind-corrected course (or the path is
///     crossed); the tracking law then removes what is left. (The tracking law alone commands only
///     90 deg delta/r_t of the intercept away at l_turn, so the bank comes off early and the
///     aircraft's heading loop lag carries it through the path.)
///   vectored (8.3.2.3): hold the vector; each step re-select the segment and merge at l_turn;
///     intercept_warning() when the vector will not intercept (Figure 8.29 + parallel rule).
///   direct (8.3.2.2): DF to a route fix, then the route from there; initial-fix capture is the
///     DF to the first fix flown through (fly-over).
///   hold (8.3.3): DF to a fix, ICAO entry, racetrack (holding_pattern.h); DIRECT to a fix not
///     on the route holds there; an HM leg holds at its fix until exit_hold().
///   end of route [PROPOSED]: hold the present heading and raise route_complete().
/// Control-socket verbs (wired by the server): ADDWPT -> add_waypoint, DIRECT/DCT ->
///   direct_to / direct_to_off_route, CAPTURE -> capture_automatic, INTERCEPT ->
///   capture_vectored(now) (the held vector; returns the InterceptReport), a route line ->
///   assign_route(parse_route()) then a capture, HOLD -> hold_at, HDG -> hold_heading; status() answers the query. ILS/APP
///   goes through RouteGuidance::ils_approach (a CF localizer leg + capture_vectored).
/// Server API for issue 11 (route text and holds): ROUTE tokens go whole to parse_route()
///   (route_text.h: restrictions, FO/IF/DF/CF/RF/HM; fix-radial-distance via lookup_waypoint(),
///   which ADDWPT/DIRECT/HOLD lookups should use too); ADDWPT [alt] [spd] ->
///   parse_altitude_restriction / parse_speed_restriction into Waypoint::constraints;
///   HOLD fix [crs] [L|R] [leg] -> HoldSpec{fix, crs or NaN, turn, leg_time_s or leg_distance_m}
///   + hold_at(); POS -> holding().state() (to_string(entry / phase), laps, leg times, the
///   speed_limit the aircraft should fly unless a SPD was given); leaving: DCT, a new ROUTE,
///   HDG, HOLD at once, exit_hold() at the fix.
/// Commands are called between ticks and may allocate (route storage); step() is noexcept and
/// allocation-free. Tests: tests/adm/route_capture_test.cpp (seed 12.5-12.8),
/// tests/adm/route_following_test.cpp (transitions, cross-track error, RF, CF, FTE),
/// tests/adm/holding_pattern_test.cpp, tests/guidance_alloc (no allocation).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adm/control/lateral_control.h"
#include "adm/guidance/lateral/guidance_laws.h"
#include "adm/guidance/lateral/holding_pattern.h"
#include "adm/guidance/lateral/route.h"
#include "adm/guidance/lateral/route_capture.h"

namespace tgf::guidance {

enum class GuidanceMode : std::uint8_t {
  heading_hold,
  route_following,
  automatic_capture,
  vectored_capture,
  hold,
};
const char* to_string(GuidanceMode m);

/// The answer to INTERCEPT: will the present vector intercept, onto which leg, and where.
struct InterceptReport {
  bool will_intercept = false;
  int leg = -1;           ///< route leg whose path is intercepted (-1: no route)
  nav::LatLon point;      ///< where the vector crosses that path (if it does)
  double distance_m = 0;  ///< along the vector to that point
};

/// The query of the active leg.
struct GuidanceStatus {
  GuidanceMode mode = GuidanceMode::heading_hold;
  int leg = -1;              ///< active (or capture) leg, -1 none
  std::string_view fix_id;   ///< its terminator (valid until the route changes)
  double cross_track_m = 0;  ///< + right of the active path (0 when not on a path)
  double to_go_m = 0;        ///< along-track distance to the terminator
  bool transition = false;   ///< in a fly-by turn
  bool route_complete = false;
  bool intercept_warning = false;
};

class RouteManager {
 public:
  explicit RouteManager(const GuidanceParams& p = {});

  // --- commands (between ticks) -----------------------------------------------------------
  /// Replaces the route. The mode is unchanged unless it used the old route, which drops to
  /// heading hold on the present heading. Follow with a capture command (capture_initial_fix()
  /// when r.initial_fix_capture(), route text ":IF").
  void assign_route(Route r);
  /// Appends a TF (or IF) leg, mode unchanged; false when merged with the last fix (zero length).
  bool append_waypoint(const Waypoint& w);
  /// Appends any leg (an ILS clearance's localizer CF), mode and active leg unchanged; false
  /// when merged with the last fix. Throws tgf::Error as Route::append.
  bool append_leg(Leg l);
  /// ADDWPT as the control socket means it: append_waypoint(), and when that made the first leg
  /// of an empty route while the aircraft holds a heading that is NOT an ATC vector (no
  /// hold_heading() since the last route command: a new aircraft, the end of a route), fly to it
  /// at once (BlueSky). An aircraft on a vector keeps it until CAPTURE, INTERCEPT or DIRECT
  /// (seed 12.6: the vectored capture "cannot change the heading").
  bool add_waypoint(const Waypoint& w);
  void clear_route();
  /// CROSS: replaces the restriction at the terminator of leg `leg` (no other change); false
  /// when there is no such leg.
  bool set_constraints(int leg, const Constraints& c);
  /// Heading hold on an ATC vector (HDG). Also the mode after clear_route and at the end of the
  /// route, on the present heading, but those are not vectors (see vectored()).
  void hold_heading(double psi_rad, control::TurnDirection dir = control::TurnDirection::shortest);
  /// True while holding a heading given by hold_heading() (an ATC vector).
  bool vectored() const { return mode_ == GuidanceMode::heading_hold && vectored_; }
  /// CAPTURE: automatic route capture. Throws tgf::Error when the route has no segment.
  void capture_automatic();
  /// INTERCEPT: fly psi_rad and merge onto the route when the geometry allows. The report is
  /// computed from `now`; the warning is re-evaluated every step.
  InterceptReport capture_vectored(const GuidanceInput& now, double psi_rad,
                                   control::TurnDirection dir = control::TurnDirection::shortest);
  /// INTERCEPT with no heading: the vector held now (the heading-hold target, or the present
  /// heading when following or capturing).
  InterceptReport capture_vectored(const GuidanceInput& now);
  /// The heading a vectored capture holds (after capture_vectored()), or the heading hold's.
  double vector_rad() const { return hold_psi_rad_; }
  /// DIRECT to a fix of the route by id: DF to it, then the route from there. false when the
  /// id is not on the route (the caller then uses direct_to_off_route).
  bool direct_to(const std::string& id);
  /// DIRECT to a fix that is not on the route (resolved by the caller from the nav database):
  /// seed 8.3.3, a DF to it and a hold there (right turns, 1 min legs, inbound on the course
  /// flown to the fix). The route is kept for a later capture.
  void direct_to_off_route(const Waypoint& w);
  /// HOLD at a fix (holding_pattern.h). Throws tgf::Error on a bad turn, leg time or distance.
  /// DCT, a new route, HDG or a new HOLD leave it at once.
  void hold_at(const HoldSpec& s);
  /// Leave the hold at the next passage of the fix: an HM leg continues with the route's next
  /// leg, any other hold holds the inbound course (heading hold). false when not holding.
  bool exit_hold();
  /// The hold flown or last flown (a default, never-started pattern before the first hold).
  const HoldingPattern& holding() const;
  /// Initial-fix capture (seed 12.7): DF through the first fix, then route following.
  void capture_initial_fix();

  // --- per tick ---------------------------------------------------------------------------
  control::LateralCommand step(const GuidanceInput& in) noexcept;

  // --- queries ----------------------------------------------------------------------------
  GuidanceStatus status() const;
  const Route& route() const { return route_; }
  GuidanceMode mode() const { return mode_; }
  /// True while route following tracks a path: the caller advances the FTE model only then.
  bool fte_active() const {
    return mode_ == GuidanceMode::route_following && !transition_ && !merging_;
  }
  const GuidanceParams& params() const { return p_; }

 private:
  void rebuild_candidates();
  void start_leg(int i, const GuidanceInput& in) noexcept;
  void begin_merge(const GuidanceInput& in) noexcept;
  void advance(const GuidanceInput& in) noexcept;
  double initial_course(int i, const GuidanceInput& in) const noexcept;
  control::LateralCommand follow(const GuidanceInput& in, int depth) noexcept;
  control::LateralCommand heading_cmd(double psi) const noexcept;
  bool has_next(int i) const { return i + 1 < static_cast<int>(route_.size()); }

  GuidanceParams p_;
  Route route_;
  std::vector<CaptureCandidate> cand_;  // cand_[i]: path into leg i

  GuidanceMode mode_ = GuidanceMode::heading_hold;
  double hold_psi_rad_ = 0;
  control::TurnDirection hold_dir_ = control::TurnDirection::shortest;
  bool hold_present_ = true;  // take the present heading at the next step
  bool vectored_ = false;     // the heading hold is an ATC vector (hold_heading())

  int leg_ = -1;
  Segment active_;
  bool df_override_ = false;    // fly the active leg as DF (direct-to)
  bool force_flyover_ = false;  // initial-fix capture
  bool transition_ = false;
  int transition_dir_ = 1;
  bool merging_ = false;  // merge-to-route turn of a capture (8.2.3.2)
  int merge_dir_ = 1, merge_side_ = 1;
  double rf_prev_ = 0, rf_end_az_ = 0;
  bool rf_have_prev_ = false;

  // The hold's state (432 bytes) exists only for an aircraft that was told to hold or given a
  // route with an HM leg: allocated by those commands, so entering an HM leg in a tick does not.
  std::unique_ptr<HoldingPattern> hold_;
  HoldingPattern& hold_storage();
  int hm_leg_ = -1;  // the HM leg being held (-1: a commanded hold)
  int cap_ = -1;  // capture candidate
  DynamicFix dyn_;
  bool dyn_valid_ = false;

  bool route_complete_ = false;
  bool warning_ = false;
  double last_delta_m_ = 0, last_to_go_m_ = 0;
};

}  // namespace tgf::guidance
