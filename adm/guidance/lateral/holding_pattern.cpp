#include "adm/guidance/lateral/holding_pattern.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"

namespace tgf::guidance {

using units::deg_to_rad;
using units::wrap_2pi;
using units::wrap_pi;
constexpr double kPi = std::numbers::pi;
// A turn whose target lies up to this much behind the heading has passed it (not a new turn).
constexpr double kPassedTurn_rad = 0.5;

const char* to_string(HoldPhase p) {
  switch (p) {
    case HoldPhase::to_fix:
      return "to_fix";
    case HoldPhase::entry_turn:
      return "entry_turn";
    case HoldPhase::entry_leg:
      return "entry_leg";
    case HoldPhase::turn_outbound:
      return "turn_outbound";
    case HoldPhase::outbound:
      return "outbound";
    case HoldPhase::turn_inbound:
      return "turn_inbound";
    case HoldPhase::inbound:
      return "inbound";
    case HoldPhase::exited:
      return "exited";
  }
  return "?";
}

const char* to_string(HoldEntry e) {
  switch (e) {
    case HoldEntry::direct:
      return "direct";
    case HoldEntry::teardrop:
      return "teardrop";
    case HoldEntry::parallel:
      return "parallel";
  }
  return "?";
}

double default_leg_time_s(double alt_m) { return alt_m <= units::ft_to_m(14000.0) ? 60.0 : 90.0; }

HoldingSpeed icao_holding_speed(double alt_m) {
  HoldingSpeed s;
  if (alt_m <= units::ft_to_m(14000.0))
    s.cas_mps = units::kt_to_mps(230.0);
  else if (alt_m <= units::ft_to_m(20000.0))
    s.cas_mps = units::kt_to_mps(240.0);
  else
    s.cas_mps = units::kt_to_mps(265.0);
  if (alt_m > units::ft_to_m(34000.0)) s.mach = 0.83;
  return s;
}

HoldEntry select_entry(double psi_rad, double inbound_course_rad, int turn) {
  const double h = units::rad_to_deg(turn * wrap_pi(psi_rad - inbound_course_rad));
  constexpr double kFlex = 5.0;  // Doc 8168 zone of flexibility, spent on the direct entry
  if (h >= -70.0 - kFlex && h <= 110.0 + kFlex) return HoldEntry::direct;
  return h > 0 ? HoldEntry::teardrop : HoldEntry::parallel;
}

void HoldingPattern::start(const HoldSpec& s) {
  if (s.turn != 1 && s.turn != -1)
    throw Error("HOLD " + s.fix.id + ": turn must be +1 (right) or -1 (left), got " +
                std::to_string(s.turn));
  if (!(s.leg_time_s >= 0 && s.leg_time_s <= 600))
    throw Error("HOLD " + s.fix.id + ": leg time " + std::to_string(s.leg_time_s) +
                " s outside [0, 600] (0: the ICAO default)");
  if (!(s.leg_distance_m >= 0 && s.leg_distance_m <= units::nm_to_m(50.0)))
    throw Error("HOLD " + s.fix.id + ": leg distance " +
                std::to_string(units::m_to_nm(s.leg_distance_m)) + " nm outside [0, 50]");
  if (!(s.speed_cas_mps >= 0 && s.speed_cas_mps < units::kt_to_mps(500.0)))
    throw Error("HOLD " + s.fix.id + ": holding speed " +
                std::to_string(units::mps_to_kt(s.speed_cas_mps)) + " kt outside [0, 500)");
  if (std::isinf(s.inbound_course_rad))
    throw Error("HOLD " + s.fix.id + ": inbound course is not finite");
  begin(s.fix, s.inbound_course_rad, s.turn, s.leg_time_s, s.leg_distance_m, s.speed_cas_mps);
}

void HoldingPattern::begin(const Waypoint& fix, double inbound_course_rad, int turn,
                           double leg_time_s, double leg_distance_m,
                           double speed_cas_mps) noexcept {
  spec_.fix.id.assign(fix.id);  // reuses the reserved capacity
  spec_.fix.pos = fix.pos;
  spec_.fix.fly_over = fix.fly_over;
  spec_.fix.is_vor_dme = fix.is_vor_dme;
  spec_.inbound_course_rad = inbound_course_rad;
  spec_.turn = turn;
  spec_.leg_time_s = leg_time_s;
  spec_.leg_distance_m = leg_distance_m;
  spec_.speed_cas_mps = speed_cas_mps;
  phase_ = HoldPhase::to_fix;
  entry_ = HoldEntry::direct;
  laps_ = 0;
  timer_s_ = 0;
  delta_m_ = 0;
  correction_m_ = 0;
  inbound_timer_s_ = -1;
  last_inbound_s_ = last_outbound_s_ = 0;
  inbound_gs_mps_ = 0;
  exit_ = false;
}

HoldState HoldingPattern::state() const {
  HoldState s;
  s.entry = entry_;
  s.phase = phase_;
  s.laps = laps_;
  s.inbound_course_rad = spec_.inbound_course_rad;
  s.turn = spec_.turn;
  s.leg_time_s = spec_.leg_distance_m > 0 ? 0.0
                 : spec_.leg_time_s > 0   ? spec_.leg_time_s
                                          : default_leg_time_s(alt_m_);
  s.leg_distance_m = spec_.leg_distance_m;
  s.last_inbound_s = last_inbound_s_;
  s.last_outbound_s = last_outbound_s_;
  s.exit_pending = exit_ && phase_ != HoldPhase::exited;
  s.speed_limit = icao_holding_speed(alt_m_);
  if (spec_.speed_cas_mps > 0) s.speed_limit = HoldingSpeed{spec_.speed_cas_mps, 0.0};
  return s;
}

control::LateralCommand HoldingPattern::heading(double psi, int dir) const noexcept {
  control::LateralCommand c;
  c.mode = control::LateralMode::heading;
  c.psi_d_rad = wrap_2pi(psi);
  c.direction = dir > 0   ? control::TurnDirection::right
                : dir < 0 ? control::TurnDirection::left
                          : control::TurnDirection::shortest;
  return c;
}

control::LateralCommand HoldingPattern::track_segment(const Segment& s, const GuidanceInput& in,
                                                      double r_t_m,
                                                      const GuidanceParams& p) noexcept {
  const CrossAlong ca = cross_along(s, in.pos);
  delta_m_ = ca.delta_m;
  const double trk = tracking_track_rad(s.course_rad, ca.delta_m, 0.0, r_t_m, p);
  return heading(wind_corrected_heading(trk, in, p), 0);
}

double HoldingPattern::behind_fix_m(const nav::LatLon& pos) const noexcept {
  return -nav::rhumb_vector_ne_m(spec_.fix.pos, pos).dot(inbound_.u_ne);
}

void HoldingPattern::plan_outbound(const GuidanceInput& in, const GuidanceParams& p) noexcept {
  const double c = spec_.inbound_course_rad;
  const double v = in.tas_mps > 0 ? in.tas_mps : in.gs_mps;
  const double r_air = nav::turn_radius_m(std::max(v, 1.0), p.bank_nominal_rad);
  const Eigen::Vector2d g{in.gs_mps * std::cos(in.track_rad), in.gs_mps * std::sin(in.track_rad)};
  const Eigen::Vector2d a{v * std::cos(in.heading_rad), v * std::sin(in.heading_rad)};
  const Eigen::Vector2d w = g - a;
  const double w_a = w.dot(inbound_.u_ne), w_c = w.dot(inbound_.n_ne);
  const double g_in = std::sqrt(std::max(v * v - w_c * w_c, 1.0)) + w_a;
  inbound_gs_mps_ = std::max(g_in, 1.0);
  const double t_turn = kPi * v / (units::kG0_mps2 * std::tan(p.bank_nominal_rad));
  if (spec_.leg_distance_m > 0) {
    d_end_m_ = spec_.leg_distance_m;
  } else {
    const double t_in = spec_.leg_time_s > 0 ? spec_.leg_time_s : default_leg_time_s(in.alt_m);
    d_end_m_ = std::max(g_in * t_in + w_a * t_turn + correction_m_, 0.2 * g_in * t_in);
  }
  // The inbound turn drifts w_c T_turn across: offset the outbound line so that it rolls out on
  // the inbound course.
  const double offset = std::max(2 * r_air + spec_.turn * w_c * t_turn, 0.5 * r_air);
  const nav::LatLon q = nav::rhumb_direct(spec_.fix.pos, c + spec_.turn * 0.5 * kPi, offset);
  const nav::LatLon end = nav::rhumb_direct(q, c + kPi, d_end_m_);
  // The outbound turn of theta rolls out at R: (r_t sin theta, r_t (1 - cos theta)) along the
  // inbound course and to the holding side of the fix (2 r_t abeam for 180 deg), drifted by the
  // wind for theta / pi T_turn. The leg runs from R to the end point (its course takes out the
  // turn's drift), theta being the turn to that course (three fixed-point passes); it slants at
  // most as if the end were r_t behind R along the outbound course [PROPOSED], and runs on past
  // the end (the leg ends by its distance behind the fix).
  const double w_abs = w.norm(), w_azi = std::atan2(w.y(), w.x());
  double theta = kPi, course = c + kPi;
  nav::LatLon r = spec_.fix.pos;
  double along = r_air, across = 0;
  for (int pass = 0; pass < 3; ++pass) {
    const nav::LatLon abeam = nav::rhumb_direct(spec_.fix.pos, c + spec_.turn * 0.5 * kPi,
                                                r_air * (1 - std::cos(theta)));
    r = nav::rhumb_direct(abeam, c, r_air * std::sin(theta));
    if (w_abs * t_turn > 1.0) r = nav::rhumb_direct(r, w_azi, w_abs * t_turn * theta / kPi);
    const nav::Line re = nav::rhumb_inverse(r, end);
    along = std::max(re.s_m * std::cos(re.azi_rad - (c + kPi)), r_air);
    across = re.s_m * std::sin(re.azi_rad - (c + kPi));
    course = c + kPi + std::atan2(across, along);
    theta = std::clamp(wrap_2pi(spec_.turn * (course - c)), 0.5 * kPi, 1.5 * kPi);
  }
  outbound_ = make_segment(r, nav::rhumb_direct(r, course, std::hypot(along, across) +
                                                               units::nm_to_m(10.0)));
  phase_ = HoldPhase::turn_outbound;
}

control::LateralCommand HoldingPattern::step(const GuidanceInput& in, double r_t_m, double dt_s,
                                             const GuidanceParams& p) noexcept {
  alt_m_ = in.alt_m;
  const int t = spec_.turn;
  const double inbound_hdg = wind_corrected_heading(spec_.inbound_course_rad, in, p);
  auto turned = [&](double target) {
    return std::abs(wrap_pi(target - in.heading_rad)) < p.transition_end_rad;
  };
  const double t_leg = spec_.leg_time_s > 0 ? spec_.leg_time_s : default_leg_time_s(in.alt_m);
  switch (phase_) {
    case HoldPhase::to_fix: {
      const DirectTo d = direct_to(spec_.fix.pos, in, r_t_m, p);
      if (std::isnan(spec_.inbound_course_rad)) spec_.inbound_course_rad = d.bearing_rad;
      if (!d.captured) return heading(wind_corrected_heading(d.bearing_rad, in, p), 0);
      const double v = in.tas_mps > 0 ? in.tas_mps : in.gs_mps;
      const double len = std::max(spec_.leg_distance_m, v * t_leg) + 4 * r_t_m;
      inbound_ = make_segment_through(spec_.fix.pos, spec_.inbound_course_rad, len);
      entry_ = select_entry(in.heading_rad, spec_.inbound_course_rad, t);
      timer_s_ = 0;
      switch (entry_) {
        case HoldEntry::direct:
          plan_outbound(in, p);
          break;
        case HoldEntry::teardrop:
          target_rad_ = spec_.inbound_course_rad + kPi - t * deg_to_rad(30);
          inbound_dir_ = t;
          phase_ = HoldPhase::entry_turn;
          break;
        case HoldEntry::parallel:
          target_rad_ = spec_.inbound_course_rad + kPi;
          inbound_dir_ = -t;  // back through the holding side
          phase_ = HoldPhase::entry_turn;
          break;
      }
      return step(in, r_t_m, dt_s, p);
    }
    case HoldPhase::entry_turn: {
      const double hdg = wind_corrected_heading(target_rad_, in, p);
      if (turned(hdg)) {
        phase_ = HoldPhase::entry_leg;
        timer_s_ = 0;
      }
      return heading(hdg, 0);
    }
    case HoldPhase::entry_leg:
      timer_s_ += dt_s;
      if (spec_.leg_distance_m > 0 ? behind_fix_m(in.pos) >= spec_.leg_distance_m
                                   : timer_s_ >= t_leg) {
        phase_ = HoldPhase::turn_inbound;
        inbound_timer_s_ = -1;
        return heading(inbound_hdg, inbound_dir_);
      }
      return heading(wind_corrected_heading(target_rad_, in, p), 0);
    case HoldPhase::turn_outbound: {
      // The turn ends on the (wind-corrected) course of the outbound leg, earlier or later
      // than the reciprocal of the inbound course when the wind drifts the turn across, so the
      // leg never starts with a turn against the pattern's direction (Doc 8168's outbound
      // heading corrected for the drift).
      const double to_end = wind_corrected_heading(outbound_.course_rad, in, p);
      const double rest = wrap_2pi(t * (to_end - in.heading_rad));
      if (rest < p.transition_end_rad || rest > 2 * kPi - kPassedTurn_rad) {
        phase_ = HoldPhase::outbound;
        timer_s_ = 0;
        return step(in, r_t_m, dt_s, p);
      }
      return heading(to_end, t);
    }
    case HoldPhase::outbound:
      timer_s_ += dt_s;
      if (behind_fix_m(in.pos) >= d_end_m_) {
        last_outbound_s_ = timer_s_;
        phase_ = HoldPhase::turn_inbound;
        inbound_dir_ = t;
        inbound_timer_s_ = -1;
        return heading(inbound_hdg, t);
      }
      return track_segment(outbound_, in, r_t_m, p);
    case HoldPhase::turn_inbound:
      // Hand over to the tracking law once the turn has brought the aircraft within the 45 deg
      // intercept of the inbound course (the law then flies the rest of the turn).
      if (std::abs(wrap_pi(inbound_hdg - in.heading_rad)) < p.max_intercept_rad) {
        phase_ = HoldPhase::inbound;
        return step(in, r_t_m, dt_s, p);
      }
      return heading(inbound_hdg, inbound_dir_);
    case HoldPhase::inbound: {
      if (inbound_timer_s_ >= 0)
        inbound_timer_s_ += dt_s;
      else if (turned(inbound_hdg))
        inbound_timer_s_ = 0;
      const CrossAlong ca = cross_along(inbound_, in.pos);
      if (ca.to_go_m <= 0) {
        ++laps_;
        const bool racetrack = inbound_dir_ == t && last_outbound_s_ > 0;
        if (inbound_timer_s_ > 0) {
          last_inbound_s_ = inbound_timer_s_;
          if (racetrack && spec_.leg_distance_m <= 0)  // integral correction of the timing
            correction_m_ = std::clamp(correction_m_ + inbound_gs_mps_ * (t_leg - last_inbound_s_),
                                       -units::nm_to_m(1.0), units::nm_to_m(1.0));
        }
        if (exit_) {
          phase_ = HoldPhase::exited;
          return heading(inbound_hdg, 0);
        }
        plan_outbound(in, p);
        return step(in, r_t_m, dt_s, p);
      }
      return track_segment(inbound_, in, r_t_m, p);
    }
    case HoldPhase::exited:
      return heading(inbound_hdg, 0);
  }
  return heading(in.heading_rad, 0);
}

}  // namespace tgf::guidance
