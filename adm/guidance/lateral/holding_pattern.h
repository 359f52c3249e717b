#pragma once
/// A holding pattern in the ATC sense: direct-to the holding fix, the entry (direct, teardrop or
/// parallel) chosen from the heading at the fix, then the racetrack (turn outbound, outbound
/// leg, turn inbound, track the inbound course to the fix) until told otherwise.
///                                  Seed 8.3.3 (defers to the AIM); ICAO Doc 8168 Vol I; AIM 5-3-8.
///
/// The seed gives no numbers; these are ICAO Doc 8168 (PANS-OPS) Vol I conventions:
///   - right turns unless specified; the inbound leg lasts 1 min at or below 14,000 ft and
///     1.5 min above, or the outbound leg ends at a given distance from the fix (DME hold);
///   - entry from the heading h at the fix relative to the inbound course C, measured in the turn
///     direction, h = turn * wrap(psi - C): direct for -70 <= h <= 110 deg (sector 3), teardrop
///     ("offset", outbound 30 deg off the reciprocal toward the holding side) for h > 110 (sector
///     2), parallel (outbound on the non-holding side, then the turn back through the holding
///     side) for h < -70 (sector 1). Doc 8168 allows 5 deg either side of a sector boundary;
///     [PROPOSED] tgf spends that zone on the direct entry (-75 <= h <= 115), the entry that
///     stays closest to the racetrack;
///   - holding speeds (IAS, normal conditions, Doc 8168 Vol I holding speeds table): 230 kt to
///     14,000 ft inclusive, 240 kt above to 20,000 ft, 265 kt above to 34,000 ft, M0.83 above.
///     Guidance does not fly speeds: speed_limit() is exposed for the aircraft / server to apply
///     unless a holding speed was commanded (HoldSpec::speed_cas_mps).
/// Wind (Doc 8168: "outbound heading and timing corrected for wind, to achieve a 1 min inbound
/// leg"): the outbound leg ends at the point E on the line parallel to the inbound course
/// 2 r_t - w_h T_turn to the holding side (r_t at the true airspeed and nominal bank, w_h the
/// wind toward the holding side: the inbound turn then rolls out on the inbound course; at least
/// r_t / 2). The outbound leg is the line from R (2 r_t to the holding side of the fix, drifted
/// by the wind over the outbound turn) to E, slanting at most as if E were r_t behind R; the
/// outbound turn rolls out on its wind-corrected course and it is tracked [8:1.3]-[8:1.5] with
/// the wind correction [8:1.2] (the drift of the outbound turn is taken out by the leg's
/// heading, not by a turn back against the pattern's direction). It ends when the aircraft is
/// d_end behind the fix, along the inbound course:
///   d_end = leg distance, or  G_in T_in + w_a T_turn + c
/// with the wind w = ground velocity - air velocity (measured), w_a its component along the
/// inbound course, G_in = sqrt(V^2 - w_c^2) + w_a the inbound ground speed, T_turn = pi V /
/// (g tan phi_nom) the 180 deg turn, and c an integral correction from the measured inbound leg
/// times ([PROPOSED]; it removes the roll-in/out lag, gain 1 per lap, |c| <= 1 nm). The inbound
/// leg time is measured from the roll-out (heading within 5 deg of the wind-corrected inbound
/// course) to the fix.
/// Turns are heading captures with the turn direction latched (7.3, Figure 8.11). Exit: any
/// other RouteManager command (DCT, ROUTE, HDG, a new HOLD) leaves at once; exit_at_fix() leaves
/// at the next passage of the fix (expect-further-clearance / the end of an HM leg).
/// Units: SI, angles true [rad] (the caller converts magnetic courses).
/// Tests: tests/adm/holding_pattern_test.cpp. step() is allocation-free and never throws.

#include <cstdint>

#include "adm/control/lateral_control.h"
#include "adm/guidance/lateral/guidance_laws.h"
#include "adm/guidance/lateral/route.h"

namespace tgf::guidance {

struct HoldSpec {
  Waypoint fix;                   ///< the holding fix (a fix-radial-distance resolved upstream)
  double inbound_course_rad = 0;  ///< true; NaN: the bearing to the fix when the hold starts
  int turn = +1;                  ///< +1 right, -1 left
  double leg_time_s = 0;          ///< inbound leg time; 0: default_leg_time_s() at the fix
  double leg_distance_m = 0;      ///< > 0: the outbound leg ends this far behind the fix instead
  double speed_cas_mps = 0;       ///< commanded holding speed; 0: the ICAO limit applies
};

enum class HoldPhase : std::uint8_t {
  to_fix,
  entry_turn,
  entry_leg,
  turn_outbound,
  outbound,
  turn_inbound,
  inbound,
  exited,  ///< left at the fix after exit_at_fix()
};
enum class HoldEntry : std::uint8_t { direct, teardrop, parallel };
const char* to_string(HoldPhase p);
const char* to_string(HoldEntry e);

/// ICAO leg time: 60 s at or below 14,000 ft, 90 s above.
double default_leg_time_s(double alt_m);
/// ICAO holding speed limit at an altitude: a CAS, and above 34,000 ft a Mach (else 0).
struct HoldingSpeed {
  double cas_mps = 0;
  double mach = 0;
};
HoldingSpeed icao_holding_speed(double alt_m);
/// The entry for heading psi at the fix (the sectors above, with the 5 deg flexibility).
HoldEntry select_entry(double psi_rad, double inbound_course_rad, int turn);

/// What POS prints.
struct HoldState {
  HoldEntry entry = HoldEntry::direct;
  HoldPhase phase = HoldPhase::to_fix;
  int laps = 0;                   ///< fix passages on the inbound course
  double inbound_course_rad = 0;  ///< NaN until resolved
  int turn = 1;
  double leg_time_s = 0;          ///< resolved inbound leg time (0 while a distance hold)
  double leg_distance_m = 0;
  double last_inbound_s = 0;      ///< measured duration of the last inbound leg (0: none yet)
  double last_outbound_s = 0;     ///< duration of the last outbound leg
  bool exit_pending = false;
  HoldingSpeed speed_limit;       ///< commanded, or ICAO at the present altitude
};

class HoldingPattern {
 public:
  /// Throws tgf::Error when the turn is not +-1, the leg time is not in [0, 600] s, the leg
  /// distance not in [0, 50] nm, the speed negative or the course infinite (NaN allowed).
  void start(const HoldSpec& s);
  /// start() without the checks, for values already validated (an HM leg of a Route):
  /// noexcept and allocation-free for fix ids up to kFixIdReserve characters.
  void begin(const Waypoint& fix, double inbound_course_rad, int turn, double leg_time_s,
             double leg_distance_m, double speed_cas_mps) noexcept;
  static constexpr std::size_t kFixIdReserve = 32;
  HoldingPattern() { spec_.fix.id.reserve(kFixIdReserve); }
  control::LateralCommand step(const GuidanceInput& in, double r_t_m, double dt_s,
                               const GuidanceParams& p) noexcept;
  /// Leave at the next passage of the fix (phase() becomes exited there).
  void exit_at_fix() { exit_ = true; }

  HoldPhase phase() const { return phase_; }
  HoldEntry entry() const { return entry_; }
  int laps() const { return laps_; }
  const HoldSpec& spec() const { return spec_; }
  double cross_track_m() const { return delta_m_; }
  HoldState state() const;

 private:
  control::LateralCommand heading(double psi, int dir) const noexcept;
  control::LateralCommand track_segment(const Segment& s, const GuidanceInput& in, double r_t_m,
                                        const GuidanceParams& p) noexcept;
  /// The outbound leg's end (d_end behind the fix on the wind-offset line) and the turn to it.
  void plan_outbound(const GuidanceInput& in, const GuidanceParams& p) noexcept;
  double behind_fix_m(const nav::LatLon& pos) const noexcept;

  HoldSpec spec_;
  Segment inbound_, outbound_;
  HoldPhase phase_ = HoldPhase::to_fix;
  HoldEntry entry_ = HoldEntry::direct;
  double target_rad_ = 0, timer_s_ = 0, delta_m_ = 0, alt_m_ = 0;
  double d_end_m_ = 0, correction_m_ = 0, inbound_gs_mps_ = 0;
  double inbound_timer_s_ = -1, last_inbound_s_ = 0, last_outbound_s_ = 0;
  int dir_ = 0, inbound_dir_ = 1, laps_ = 0;
  bool exit_ = false;
};

}  // namespace tgf::guidance
