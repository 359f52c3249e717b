#include "adm/guidance/lateral/route_manager.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace tgf::guidance {

using control::LateralCommand;
using control::LateralMode;
using control::TurnDirection;
using units::wrap_2pi;
using units::wrap_pi;
constexpr double kPi = std::numbers::pi;

const char* to_string(GuidanceMode m) {
  switch (m) {
    case GuidanceMode::heading_hold:
      return "heading_hold";
    case GuidanceMode::route_following:
      return "route_following";
    case GuidanceMode::automatic_capture:
      return "automatic_capture";
    case GuidanceMode::vectored_capture:
      return "vectored_capture";
    case GuidanceMode::hold:
      return "hold";
  }
  return "?";
}

RouteManager::RouteManager(const GuidanceParams& p) : p_(p) {
  if (!(p_.bank_nominal_rad > 0 && p_.bank_nominal_rad < 1.2) || !(p_.lag_factor > 0) ||
      !(p_.halo_m > 0) || !(p_.dynamic_fix_radii > 0) || !(p_.bank_max_rad > 0) || !(p_.dt_s > 0))
    throw Error("route manager: guidance parameters out of range (bank_nominal " +
                std::to_string(p_.bank_nominal_rad) + " rad, lag " + std::to_string(p_.lag_factor) +
                ", halo " + std::to_string(p_.halo_m) + " m)");
}

namespace {
// What holding() shows before the first hold; built at start-up, so no query allocates.
const HoldingPattern kNeverHeld;
}  // namespace

const HoldingPattern& RouteManager::holding() const { return hold_ ? *hold_ : kNeverHeld; }

HoldingPattern& RouteManager::hold_storage() {
  if (!hold_) hold_ = std::make_unique<HoldingPattern>();
  return *hold_;
}

void RouteManager::rebuild_candidates() {
  // Sized to the route on each route command (between ticks), not to kMaxLegs up front: that
  // reservation was 24.5 KB of heap per aircraft, most aircraft flying no route at all.
  cand_.clear();
  cand_.reserve(route_.size());
  for (std::size_t i = 0; i < route_.size(); ++i) {
    CaptureCandidate c;
    c.leg = static_cast<int>(i);
    const Leg& l = route_[i];
    if (i > 0 && (l.type == LegType::TF || l.type == LegType::RF || l.type == LegType::HM)) {
      c.seg = make_segment(route_[i - 1].fix.pos, l.fix.pos);  // RF: its chord
      c.capturable = c.seg.length_m > kMinLegLength_m;
    } else if (l.type == LegType::CF) {
      const double back = i > 0 ? nav::rhumb_inverse(route_[i - 1].fix.pos, l.fix.pos).s_m
                                : units::nm_to_m(20.0);  // [PROPOSED] virtual trailing point
      c.seg = make_segment_through(l.fix.pos, l.course_rad, std::max(back, kMinLegLength_m * 2));
      c.capturable = true;
    }
    cand_.push_back(c);
    if (l.type == LegType::HM) hold_storage();  // advance() begins the hold in a tick
  }
}

void RouteManager::assign_route(Route r) {
  const bool used = mode_ != GuidanceMode::heading_hold;
  route_ = std::move(r);
  rebuild_candidates();
  route_complete_ = false;
  leg_ = -1;
  if (used) {
    mode_ = GuidanceMode::heading_hold;
    vectored_ = false;
    hold_present_ = true;
  }
}

bool RouteManager::append_waypoint(const Waypoint& w) {
  const bool added = route_.append_waypoint(w);
  rebuild_candidates();
  route_complete_ = false;
  return added;
}

bool RouteManager::append_leg(Leg l) {
  const bool added = route_.append(std::move(l));
  rebuild_candidates();
  route_complete_ = false;
  return added;
}

bool RouteManager::set_constraints(int leg, const Constraints& c) {
  if (leg < 0 || static_cast<std::size_t>(leg) >= route_.size()) return false;
  route_.set_constraints(static_cast<std::size_t>(leg), c);
  return true;
}

bool RouteManager::add_waypoint(const Waypoint& w) {
  const bool first = route_.empty();
  const bool added = append_waypoint(w);
  if (first && mode_ == GuidanceMode::heading_hold && !vectored_) direct_to(w.id);
  return added;
}

void RouteManager::clear_route() {
  route_.clear();
  cand_.clear();
  leg_ = -1;
  if (mode_ != GuidanceMode::heading_hold) {
    mode_ = GuidanceMode::heading_hold;
    vectored_ = false;
    hold_present_ = true;
  }
}

void RouteManager::hold_heading(double psi_rad, TurnDirection dir) {
  mode_ = GuidanceMode::heading_hold;
  hold_psi_rad_ = wrap_2pi(psi_rad);
  hold_dir_ = dir;
  hold_present_ = false;
  vectored_ = true;
  warning_ = false;
}

void RouteManager::capture_automatic() {
  bool any = false;
  for (const auto& c : cand_) any = any || c.capturable;
  if (!any) throw Error("CAPTURE: the route has no segment to capture (needs two fixes)");
  mode_ = GuidanceMode::automatic_capture;
  df_override_ = false;  // a capture joins the route's paths, not a DIRECT flown before it
  force_flyover_ = false;
  cap_ = -1;
  dyn_valid_ = false;
  route_complete_ = false;
  warning_ = false;
}

InterceptReport RouteManager::capture_vectored(const GuidanceInput& now) {
  const double psi =
      mode_ == GuidanceMode::heading_hold && !hold_present_ ? hold_psi_rad_ : now.heading_rad;
  const TurnDirection dir = mode_ == GuidanceMode::heading_hold ? hold_dir_ : TurnDirection::shortest;
  return capture_vectored(now, psi, dir);
}

InterceptReport RouteManager::capture_vectored(const GuidanceInput& now, double psi_rad,
                                               TurnDirection dir) {
  bool any = false;
  for (const auto& c : cand_) any = any || c.capturable;
  if (!any) throw Error("INTERCEPT: the route has no segment to intercept (needs two fixes)");
  mode_ = GuidanceMode::vectored_capture;
  df_override_ = false;
  force_flyover_ = false;
  hold_psi_rad_ = wrap_2pi(psi_rad);
  hold_dir_ = dir;
  hold_present_ = false;
  route_complete_ = false;

  InterceptReport rep;
  const int s = select_capture_segment(cand_, now.pos, now.track_rad);
  rep.leg = cand_[s].leg;
  const CrossAlong ca = cross_along(cand_[s].seg, now.pos);
  warning_ = will_not_intercept(cand_[s].seg.course_rad, hold_psi_rad_, ca.delta_m, p_);
  // Crossing of the vector with the segment's line in the aircraft's NE plane.
  const Eigen::Vector2d v{std::cos(hold_psi_rad_), std::sin(hold_psi_rad_)};
  const Eigen::Vector2d u = cand_[s].seg.u_ne;
  const double den = v.x() * u.y() - v.y() * u.x();
  if (!warning_ && std::abs(den) > 1e-9) {
    const Eigen::Vector2d a = ca.r_trail_ne;  // aircraft -> trailing fix
    const double t = (a.x() * u.y() - a.y() * u.x()) / den;
    rep.will_intercept = t > 0;
    rep.distance_m = t;
    rep.point = nav::rhumb_direct(now.pos, hold_psi_rad_, t);
  }
  return rep;
}

bool RouteManager::direct_to(const std::string& id) {
  const auto i = route_.find(id);
  if (!i) return false;
  mode_ = GuidanceMode::route_following;
  leg_ = static_cast<int>(*i);
  df_override_ = true;
  force_flyover_ = false;
  transition_ = false;
  merging_ = false;
  route_complete_ = false;
  warning_ = false;
  active_.length_m = -1;  // trailing point = the aircraft at the next step
  return true;
}

void RouteManager::direct_to_off_route(const Waypoint& w) {
  HoldSpec s;
  s.fix = w;
  s.inbound_course_rad = std::nan("");
  hold_at(s);
}

bool RouteManager::exit_hold() {
  if (mode_ != GuidanceMode::hold) return false;
  hold_storage().exit_at_fix();
  return true;
}

void RouteManager::hold_at(const HoldSpec& s) {
  hold_storage().start(s);
  hm_leg_ = -1;
  mode_ = GuidanceMode::hold;
  route_complete_ = false;
  warning_ = false;
  transition_ = false;
  merging_ = false;
}

void RouteManager::capture_initial_fix() {
  if (route_.empty()) throw Error("initial-fix capture: the route is empty");
  direct_to(route_[0].fix.id);
  leg_ = 0;
  force_flyover_ = true;
}

LateralCommand RouteManager::heading_cmd(double psi) const noexcept {
  LateralCommand c;
  c.mode = LateralMode::heading;
  c.psi_d_rad = wrap_2pi(psi);
  return c;
}

void RouteManager::start_leg(int i, const GuidanceInput& in) noexcept {
  mode_ = GuidanceMode::route_following;
  leg_ = i;
  transition_ = false;
  merging_ = false;
  rf_have_prev_ = false;
  const Leg& l = route_[i];
  const LegType t = df_override_ ? LegType::DF : l.type;
  if (t == LegType::CF) {
    const double r_t = nav::turn_radius_m(in.gs_mps, p_.bank_nominal_rad);
    const double back =
        std::max(nav::rhumb_inverse(in.pos, l.fix.pos).s_m, 3 * r_t) + p_.cf_virtual_margin_m;
    active_ = make_segment_through(l.fix.pos, l.course_rad, back);
  } else if (t == LegType::TF || (t == LegType::HM && i > 0)) {
    active_ = cand_[i].seg;
  } else {
    if (t == LegType::RF) rf_end_az_ = nav::rhumb_inverse(l.center, l.fix.pos).azi_rad;
    active_ = make_segment(in.pos, l.fix.pos);
  }
}

void RouteManager::begin_merge(const GuidanceInput& in) noexcept {
  const LegType t = route_[leg_].type;
  if (t != LegType::TF && t != LegType::CF) return;
  const CrossAlong ca = cross_along(active_, in.pos);
  const double err = wrap_pi(wind_corrected_heading(active_.course_rad, in, p_) - in.heading_rad);
  if (std::abs(err) < p_.transition_end_rad || std::abs(ca.delta_m) < p_.halo_m) return;
  merging_ = true;
  merge_dir_ = err >= 0 ? 1 : -1;
  merge_side_ = ca.delta_m >= 0 ? 1 : -1;
}

void RouteManager::advance(const GuidanceInput& in) noexcept {
  df_override_ = false;
  force_flyover_ = false;
  if (leg_ >= 0 && route_[leg_].type == LegType::HM && hm_leg_ != leg_) {
    const Leg& l = route_[leg_];
    double course = l.course_rad;
    if (std::isnan(course)) course = leg_ > 0 ? cand_[leg_].seg.course_rad : in.track_rad;
    hold_->begin(l.fix, course, l.turn, l.hold_leg_time_s, l.hold_leg_distance_m, 0.0);
    mode_ = GuidanceMode::hold;
    hm_leg_ = leg_;
    transition_ = merging_ = false;
    return;
  }
  hm_leg_ = -1;
  if (!has_next(leg_)) {
    mode_ = GuidanceMode::heading_hold;
    vectored_ = false;
    hold_psi_rad_ = in.heading_rad;
    hold_dir_ = TurnDirection::shortest;
    hold_present_ = false;
    route_complete_ = true;
    transition_ = false;
    merging_ = false;
    return;
  }
  start_leg(leg_ + 1, in);
}

double RouteManager::initial_course(int i, const GuidanceInput& in) const noexcept {
  const Leg& l = route_[i];
  const nav::LatLon prev = i > 0 ? route_[i - 1].fix.pos : in.pos;
  switch (l.type) {
    case LegType::TF:
      return cand_[i].seg.course_rad;
    case LegType::HM:
      if (i > 0) return cand_[i].seg.course_rad;
      return nav::rhumb_inverse(prev, l.fix.pos).azi_rad;
    case LegType::CF:
      return l.course_rad;
    case LegType::RF:
      return wrap_2pi(nav::rhumb_inverse(l.center, prev).azi_rad + l.turn * 0.5 * kPi);
    case LegType::IF:
    case LegType::DF:
      return nav::rhumb_inverse(prev, l.fix.pos).azi_rad;
  }
  return 0;
}

LateralCommand RouteManager::follow(const GuidanceInput& in, int depth) noexcept {
  if (mode_ != GuidanceMode::route_following) return heading_cmd(hold_psi_rad_);
  const double r_t = nav::turn_radius_m(in.gs_mps, p_.bank_nominal_rad);
  const Leg& l = route_[leg_];

  if (transition_) {
    const double next_hdg = wind_corrected_heading(initial_course(leg_ + 1, in), in, p_);
    if (std::abs(wrap_pi(next_hdg - in.heading_rad)) < p_.transition_end_rad) {
      advance(in);
      return depth < 2 ? follow(in, depth + 1) : heading_cmd(next_hdg);
    }
    LateralCommand c;
    c.mode = LateralMode::bank;
    c.phi_d_rad = transition_dir_ * p_.bank_nominal_rad;
    return c;
  }

  if (merging_) {
    const CrossAlong ca = cross_along(active_, in.pos);
    last_delta_m_ = ca.delta_m;
    last_to_go_m_ = ca.to_go_m;
    const double err =
        wrap_pi(wind_corrected_heading(active_.course_rad, in, p_) - in.heading_rad);
    if (std::abs(err) >= p_.transition_end_rad && err * merge_dir_ > 0 &&
        ca.delta_m * merge_side_ > 0) {
      LateralCommand c;
      c.mode = LateralMode::bank;
      c.phi_d_rad = merge_dir_ * p_.bank_nominal_rad;
      return c;
    }
    merging_ = false;
  }

  LegType t = df_override_ ? LegType::DF : l.type;
  if (t == LegType::IF || (t == LegType::HM && leg_ == 0)) t = LegType::DF;
  if (t == LegType::HM) t = LegType::TF;
  const bool fly_over = l.fix.fly_over || force_flyover_ || l.type == LegType::HM;
  auto try_transition = [&](double course_now, double to_go, double leg_len) {
    if (fly_over || !has_next(leg_)) return false;
    const double next = initial_course(leg_ + 1, in);
    const double chg = course_change_rad(course_now, next);
    if (chg > p_.flyover_cutoff_rad || chg < 1e-3) return false;
    double l_off = transition_distance_m(chg, r_t, p_.lag_factor);
    if (leg_len > 0) l_off = std::min(l_off, leg_len);
    if (to_go > l_off) return false;
    transition_ = true;
    transition_dir_ = wrap_pi(next - course_now) >= 0 ? 1 : -1;
    return true;
  };
  auto small_change_next = [&](double course_now) {
    return !fly_over && has_next(leg_) &&
           course_change_rad(course_now, initial_course(leg_ + 1, in)) < 1e-3;
  };

  switch (t) {
    case LegType::DF: {
      if (active_.length_m < 0) active_ = make_segment(in.pos, l.fix.pos);
      const DirectTo d = guidance::direct_to(l.fix.pos, in, r_t, p_);
      last_delta_m_ = 0;
      last_to_go_m_ = d.range_m;
      if (try_transition(d.bearing_rad, d.range_m, -1)) return follow(in, depth);
      if (d.captured || (small_change_next(d.bearing_rad) && d.range_m < 2 * p_.halo_m)) {
        advance(in);
        return depth < 2 ? follow(in, depth + 1) : heading_cmd(d.bearing_rad);
      }
      return heading_cmd(wind_corrected_heading(d.bearing_rad, in, p_));
    }
    case LegType::TF:
    case LegType::CF: {
      const CrossAlong ca = cross_along(active_, in.pos);
      last_delta_m_ = ca.delta_m;
      last_to_go_m_ = ca.to_go_m;
      if (try_transition(active_.course_rad, ca.to_go_m, active_.length_m))
        return follow(in, depth);
      if (ca.to_go_m <= 0 || ca.r_lead_ne.norm() <= p_.halo_m) {
        advance(in);
        if (depth < 2) return follow(in, depth + 1);
      }
      const double trk = tracking_track_rad(active_.course_rad, ca.delta_m, in.fte_m, r_t, p_);
      return heading_cmd(wind_corrected_heading(trk, in, p_));
    }
    case LegType::RF: {
      const ArcCommand a = arc_law(l.center, l.radius_m, l.turn, in, r_t, p_);
      const double s = wrap_pi(rf_end_az_ - a.azimuth_rad) * l.turn;
      last_delta_m_ = a.delta_m;
      last_to_go_m_ = std::abs(s) * l.radius_m;
      const bool crossed = rf_have_prev_ && rf_prev_ > 0 && s <= 0 && rf_prev_ < 0.5 * kPi;
      rf_prev_ = s;
      rf_have_prev_ = true;
      if (crossed) {
        advance(in);
        if (depth < 2) return follow(in, depth + 1);
      }
      if (!a.bank) return heading_cmd(a.psi_d_rad);
      LateralCommand c;
      c.mode = LateralMode::bank;
      c.phi_d_rad = a.phi_d_rad;
      return c;
    }
    case LegType::IF:
    case LegType::HM:  // mapped to DF / TF above
      break;
  }
  return heading_cmd(in.heading_rad);
}

LateralCommand RouteManager::step(const GuidanceInput& in) noexcept {
  if (hold_present_) {
    hold_psi_rad_ = wrap_2pi(in.heading_rad);
    hold_dir_ = TurnDirection::shortest;
    hold_present_ = false;
  }
  const double r_t = nav::turn_radius_m(in.gs_mps, p_.bank_nominal_rad);
  switch (mode_) {
    case GuidanceMode::heading_hold: {
      LateralCommand c = heading_cmd(hold_psi_rad_);
      c.direction = hold_dir_;
      return c;
    }
    case GuidanceMode::route_following: {
      if (leg_ >= 0 && active_.length_m < 0 && !df_override_) start_leg(leg_, in);
      return follow(in, 0);
    }
    case GuidanceMode::hold: {
      const LateralCommand c = hold_->step(in, r_t, p_.dt_s, p_);
      if (hold_->phase() != HoldPhase::exited) return c;
      if (hm_leg_ >= 0 && hm_leg_ < static_cast<int>(route_.size())) {  // HM: on with the route
        mode_ = GuidanceMode::route_following;
        leg_ = hm_leg_;
        advance(in);
        return mode_ == GuidanceMode::route_following ? follow(in, 1) : heading_cmd(hold_psi_rad_);
      }
      hold_heading(hold_->spec().inbound_course_rad);  // expect further clearance: a vector
      hold_psi_rad_ = wrap_2pi(c.psi_d_rad);
      return c;
    }
    case GuidanceMode::vectored_capture: {
      const int s = select_capture_segment(cand_, in.pos, in.track_rad);
      const CrossAlong ca = cross_along(cand_[s].seg, in.pos);
      cap_ = s;
      last_delta_m_ = ca.delta_m;
      last_to_go_m_ = ca.to_go_m;
      warning_ = will_not_intercept(cand_[s].seg.course_rad, hold_psi_rad_, ca.delta_m, p_);
      const double ang = course_change_rad(in.track_rad, cand_[s].seg.course_rad);
      if (std::abs(ca.delta_m) <= merge_distance_m(ang, r_t, p_.lag_factor)) {
        warning_ = false;
        start_leg(cand_[s].leg, in);
        begin_merge(in);
        return follow(in, 0);
      }
      LateralCommand c = heading_cmd(hold_psi_rad_);
      c.direction = hold_dir_;
      return c;
    }
    case GuidanceMode::automatic_capture: {
      if (cap_ < 0) cap_ = select_capture_segment(cand_, in.pos, in.track_rad);
      if (!dyn_valid_) {
        dyn_ = dynamic_fix(cand_, cap_, in.pos, r_t, p_.dynamic_fix_radii);
        cap_ = dyn_.index;
        dyn_valid_ = true;
      }
      const Segment& seg = cand_[cap_].seg;
      const CrossAlong ca = cross_along(seg, in.pos);
      last_delta_m_ = ca.delta_m;
      last_to_go_m_ = ca.to_go_m;
      const double ang = course_change_rad(in.track_rad, seg.course_rad);
      if (std::abs(ca.delta_m) <= merge_distance_m(ang, r_t, p_.lag_factor)) {
        start_leg(cand_[cap_].leg, in);
        begin_merge(in);
        return follow(in, 0);
      }
      // Advance when route following would already be turning onto the next segment.
      const int leg = cand_[cap_].leg;
      if (has_next(leg) && !dyn_.is_leading_fix && cap_ + 1 < static_cast<int>(cand_.size()) &&
          cand_[cap_ + 1].capturable) {
        const double chg = course_change_rad(seg.course_rad, cand_[cap_ + 1].seg.course_rad);
        if (ca.to_go_m <= transition_distance_m(chg, r_t, p_.lag_factor)) {
          cap_ = cap_ + 1;
          dyn_ = dynamic_fix(cand_, cap_, in.pos, r_t, p_.dynamic_fix_radii);
          cap_ = dyn_.index;
        }
      }
      const DirectTo d = guidance::direct_to(dyn_.pos, in, r_t, p_);
      if (d.captured) {  // reached the dynamic fix without merging: join the segment there
        start_leg(cand_[cap_].leg, in);
        return follow(in, 0);
      }
      return heading_cmd(wind_corrected_heading(d.bearing_rad, in, p_));
    }
  }
  return heading_cmd(in.heading_rad);
}

GuidanceStatus RouteManager::status() const {
  GuidanceStatus s;
  s.mode = mode_;
  s.route_complete = route_complete_;
  s.intercept_warning = warning_;
  s.transition = transition_;
  int leg = -1;
  if (mode_ == GuidanceMode::route_following)
    leg = leg_;
  else if ((mode_ == GuidanceMode::automatic_capture || mode_ == GuidanceMode::vectored_capture) &&
           cap_ >= 0)
    leg = cand_[cap_].leg;
  s.leg = leg;
  if (mode_ == GuidanceMode::hold) {
    s.fix_id = hold_->spec().fix.id;
    s.cross_track_m = hold_->cross_track_m();
  }
  if (leg >= 0 && leg < static_cast<int>(route_.size())) {
    s.fix_id = route_[leg].fix.id;
    s.cross_track_m = last_delta_m_;
    s.to_go_m = last_to_go_m_;
  }
  return s;
}

}  // namespace tgf::guidance
