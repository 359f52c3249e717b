#include "adm/guidance/route_guidance.h"

#include <cmath>
#include <limits>

#include "adm/guidance/lateral/route_stations.h"
#include "adm/guidance/vertical/approach_energy.h"
#include "adm/guidance/vertical/route_distance.h"
#include "core/error.h"

namespace tgf::guidance {

namespace {
// A model that is switched off is still built once, so bad parameters are refused whatever the
// switches say; only the models in use are kept.
template <class Model, class... Args>
std::unique_ptr<Model> model_if(bool on, Args&&... args) {
  if (on) return std::make_unique<Model>(std::forward<Args>(args)...);
  [[maybe_unused]] const Model validated(std::forward<Args>(args)...);
  return nullptr;
}
}  // namespace

RouteGuidance::RouteGuidance(const NavConfig& cfg, std::string_view callsign, double dt_s,
                             const GuidanceParams& gp)
    : RouteGuidance(std::make_shared<const NavConfig>(cfg), callsign, dt_s, gp) {}

RouteGuidance::RouteGuidance(std::shared_ptr<const NavConfig> shared, std::string_view callsign,
                             double dt_s, const GuidanceParams& gp)
    : cfg_(std::move(shared)),
      manager_([&] {
        GuidanceParams q = gp;
        q.dt_s = dt_s;
        return q;
      }()) {
  if (!cfg_) throw Error("route guidance: no navigation configuration");
  const NavConfig& cfg = *cfg_;
  const std::uint64_t key = nav::stream_key(callsign);
  gps_ = model_if<nav::GpsError>(
      cfg.source == NavSource::gps, cfg.gps, dt_s,
      nav::NavRandom(cfg.scenario_seed, key, static_cast<std::uint64_t>(nav::ErrorStream::gps)));
  vor_ = model_if<nav::VorDmeError>(cfg.source == NavSource::vor_dme, cfg.vor_dme,
                                    cfg.scenario_seed, key);
  fte_ = model_if<nav::FlightTechnicalError>(
      cfg.fte != nav::FteKind::none, cfg.fte, cfg.fte_params, dt_s,
      nav::NavRandom(cfg.scenario_seed, key, static_cast<std::uint64_t>(nav::ErrorStream::fte)));
  ils_ = model_if<nav::IlsLocalizerError>(cfg.ils_error, cfg.ils, cfg.scenario_seed, key);
  gs_ = model_if<nav::IlsGlideSlopeError>(cfg.ils_error, cfg.ils_glide_slope, cfg.scenario_seed,
                                          key);
}

void RouteGuidance::set_localizer(std::optional<Localizer> loc) {
  if (loc && (!beam_ || !loc_ || loc_->key != loc->key)) {
    beam_.emplace(cfg_->ils, cfg_->scenario_seed, loc->key);  // the runway's bends, same for all
    gs_beam_.emplace(cfg_->ils_glide_slope, cfg_->scenario_seed, loc->key + "/GS");
  }
  loc_ = std::move(loc);
  if (!loc_) {
    beam_.reset();
    gs_beam_.reset();
  }
}

InterceptReport RouteGuidance::ils_approach(const Localizer& loc, double psi_rad) {
  Route r;
  r.append(loc.leg());
  set_localizer(loc);
  manager_.assign_route(std::move(r));
  GuidanceInput now = in_;
  if (in_.gs_mps <= 0) now.track_rad = psi_rad;  // before the first update
  return manager_.capture_vectored(now, psi_rad);
}

bool RouteGuidance::localizer_leg_active() const noexcept {
  if (!loc_ || manager_.route().empty()) return false;
  const GuidanceMode m = manager_.mode();
  if (m != GuidanceMode::route_following && m != GuidanceMode::vectored_capture &&
      m != GuidanceMode::automatic_capture)
    return false;
  const int last = static_cast<int>(manager_.route().size()) - 1;
  const Leg& l = manager_.route()[static_cast<std::size_t>(last)];
  return manager_.status().leg == last && l.type == LegType::CF && l.fix.id == loc_->key;
}

double RouteGuidance::route_distance_to_localizer_m() const noexcept {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  if (!loc_ || manager_.route().size() < 2) return kNone;
  const GuidanceMode m = manager_.mode();
  if (m != GuidanceMode::route_following && m != GuidanceMode::automatic_capture) return kNone;
  const int last = static_cast<int>(manager_.route().size()) - 1;
  const Leg& l = manager_.route()[static_cast<std::size_t>(last)];
  if (l.type != LegType::CF || l.fix.id != loc_->key) return kNone;
  const GuidanceStatus st = manager_.status();
  if (st.route_complete || st.leg < 0 || st.leg >= last) return kNone;
  const double r_t = vertical::turn_radius_m(in_.gs_mps, manager_.params().bank_nominal_rad);
  return vertical::route_distance_to_threshold_m(manager_.route(), st.leg, st.to_go_m, in_.pos,
                                                 r_t, manager_.params().flyover_cutoff_rad);
}

void RouteGuidance::kinematics(const Aircraft& ac, const dynamics::Environment& env,
                               GuidanceInput& in) const noexcept {
  const dynamics::AircraftState& x = ac.state();
  const dynamics::WindSample w = env.wind_at(x.position.h_m);
  const double v_h = x.tas_mps * std::cos(x.gamma_rad);
  const double vn = v_h * std::cos(x.psi_rad) + w.north_mps;
  const double ve = v_h * std::sin(x.psi_rad) + w.east_mps;
  in.heading_rad = x.psi_rad;
  in.tas_mps = v_h;
  in.alt_m = x.position.h_m;
  in.gs_mps = std::hypot(vn, ve);
  in.track_rad = in.gs_mps > 0 ? units::wrap_2pi(std::atan2(ve, vn)) : x.psi_rad;
}

GuidanceInput RouteGuidance::present_input(const Aircraft& ac,
                                           const dynamics::Environment& env) const {
  GuidanceInput now = in_;
  kinematics(ac, env, now);
  if (!updated_) now.pos = {ac.state().position.lat_rad, ac.state().position.lon_rad};
  return now;
}

void RouteGuidance::holding_speed(Aircraft& ac, GuidanceMode mode) noexcept {
  const bool holding = mode == GuidanceMode::hold && manager_.holding().phase() != HoldPhase::exited;
  const control::SpeedRequest& now = ac.targets().speed;
  const bool ours = (hold_cas_mps_ > 0 && now.kind == control::SpeedCommand::cas &&
                     now.cas_mps == hold_cas_mps_) ||
                    (hold_mach_ > 0 && now.kind == control::SpeedCommand::mach &&
                     now.mach == hold_mach_);
  if ((hold_cas_mps_ > 0 || hold_mach_ > 0) && !ours) {  // a SPD during the hold
    hold_speed_released_ = true;
    hold_cas_mps_ = hold_mach_ = 0;
  }
  try {
    if (!holding) {
      if (prev_mode_ == GuidanceMode::hold && (hold_cas_mps_ > 0 || hold_mach_ > 0)) {
        switch (before_hold_.kind) {  // back to the speed flown before the hold
          case control::SpeedCommand::cas:
            ac.command_speed_cas(before_hold_.cas_mps);
            break;
          case control::SpeedCommand::mach:
            ac.command_speed_mach(before_hold_.mach);
            break;
          case control::SpeedCommand::cas_mach:
            ac.command_speed_cas_mach(before_hold_.cas_mps, before_hold_.mach);
            break;
          case control::SpeedCommand::schedule:
            ac.command_speed_schedule();
            break;
        }
      }
      hold_cas_mps_ = hold_mach_ = 0;
      hold_speed_released_ = false;
      return;
    }
    if (hold_speed_released_) return;
    const HoldSpec& s = manager_.holding().spec();
    const HoldingSpeed lim = s.speed_cas_mps > 0 ? HoldingSpeed{s.speed_cas_mps, 0}
                                                 : icao_holding_speed(ac.state().position.h_m);
    const StepReport& r = ac.last_step();  // the speed flown (resolved, in its unit)
    if (hold_cas_mps_ == 0 && hold_mach_ == 0) before_hold_ = now;
    if (lim.cas_mps > 0) {
      const bool faster = r.speed_unit == control::SpeedUnit::mach ||
                          r.speed_target > lim.cas_mps + 0.01 || hold_cas_mps_ > 0;
      if (faster && hold_cas_mps_ != lim.cas_mps) {
        ac.command_speed_cas(lim.cas_mps);
        hold_cas_mps_ = lim.cas_mps;
        hold_mach_ = 0;
      }
    } else if (lim.mach > 0) {
      const bool faster = (r.speed_unit == control::SpeedUnit::mach &&
                           r.speed_target > lim.mach + 1e-4) ||
                          hold_mach_ > 0;
      if (faster && hold_mach_ != lim.mach) {
        ac.command_speed_mach(lim.mach);
        hold_mach_ = lim.mach;
        hold_cas_mps_ = 0;
      }
    }
  } catch (...) {  // a speed the type cannot fly here: keep the one it flies
    hold_speed_released_ = true;
  }
}

void RouteGuidance::update(Aircraft& ac, const dynamics::Environment& env) noexcept {
  const dynamics::AircraftState& x = ac.state();
  const nav::LatLon truth{x.position.lat_rad, x.position.lon_rad};
  kinematics(ac, env, in_);
  updated_ = true;
  switch (cfg_->source) {
    case NavSource::perfect:
      in_.pos = truth;
      break;
    case NavSource::gps:
      gps_->step();
      in_.pos = gps_->estimate(truth);
      break;
    case NavSource::vor_dme: {
      const GuidanceStatus st = manager_.status();
      const RouteStations stations(manager_.route());
      vor_->update(stations, st.mode == GuidanceMode::route_following ? st.leg : -1, st.to_go_m);
      in_.pos = vor_->estimate(stations, truth);
      break;
    }
  }
  // Seed 9.3: on the localizer the ILS replaces the en-route source (one tick behind the
  // manager's leg selection, which it feeds).
  const bool was_on_loc = on_loc_;
  on_loc_ = localizer_leg_active() && loc_->in_coverage(truth, cfg_->coverage);
  if (on_loc_) {
    in_.pos =
        cfg_->ils_error ? ils_->estimate(*beam_, loc_->antenna, loc_->course_rad, truth) : truth;
    // 11.3: d_s = rhumb distance still to go to the localizer fix (the threshold).
    in_.fte_m = manager_.fte_active() && fte_
                    ? fte_->step_ils(nav::rhumb_inverse(in_.pos, loc_->threshold).s_m)
                    : 0.0;
    double gs_error = 0.0;
    if (cfg_->ils_error && gs_beam_) {
      // d_GS: along the course from the glide-slope antenna (TCH / tan(gamma) past the
      // threshold) back to the aircraft.
      const nav::Line l = nav::rhumb_inverse(loc_->threshold, truth);
      const double past = l.s_m * std::cos(l.azi_rad - loc_->course_rad);
      const double d_gs = loc_->tch_m / std::tan(loc_->gs_angle_rad) - past;
      gs_error = gs_->displacement_m(*gs_beam_, d_gs, loc_->gs_angle_rad);
    }
    ac.set_glide_slope_error(gs_error);
  } else {
    ac.set_glide_slope_error(0.0);
    in_.fte_m = manager_.fte_active() && fte_ ? fte_->step_en_route() : 0.0;
  }

  control::LateralCommand cmd = manager_.step(in_);
  const GuidanceMode mode = manager_.mode();
  if (was_on_loc && mode == GuidanceMode::heading_hold && manager_.status().route_complete) {
    // Past the threshold: hold the runway course, not the (crabbed) present heading.
    manager_.hold_heading(loc_->course_rad);
    cmd = control::LateralCommand{};
    cmd.psi_d_rad = loc_->course_rad;
    on_loc_ = false;
  }
  const bool finite = std::isfinite(cmd.psi_d_rad) && std::isfinite(cmd.phi_d_rad);
  if (finite && (mode != GuidanceMode::heading_hold || prev_mode_ != GuidanceMode::heading_hold))
    ac.set_lateral(cmd);  // cannot throw: the target is finite
  else if (!finite)
    ++faults_;
  holding_speed(ac, mode);
  ac.set_route_distance_to_runway(ac.ils_armed() ? route_distance_to_localizer_m()
                                                 : std::numeric_limits<double>::quiet_NaN());
  prev_mode_ = mode;
}

}  // namespace tgf::guidance
