// Crossing restrictions of a route, planned in order.  Seed 10.3, eqs. (10.10)-(10.15).
#include "adm/guidance/vertical/crossing_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "adm/atmosphere.h"
#include "adm/control/control_constants.h"
#include "adm/guidance/vertical/descent_path.h"
#include "adm/performance/performance.h"

namespace tgf::vertical {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

const char* to_string(VerticalPhase p) {
  switch (p) {
    case VerticalPhase::none:
      return "none";
    case VerticalPhase::climb:
      return "climb";
    case VerticalPhase::level_to_tod:
      return "level to TOD";
    case VerticalPhase::descent_path:
      return "descent path";
    case VerticalPhase::level:
      return "level";
  }
  return "?";
}

CrossingPlanner::CrossingPlanner(const perf::AircraftType& type, const perf::GlobalParams& g)
    : type_(&type), g_(&g) {}

void CrossingPlanner::reset() noexcept {
  on_path_ = false;
  holding_ = false;
  vs_latched_ = false;
  vs_prev_ = 0.0;
  speed_latched_ = {};
  out_ = {};
}

CrossingPlanner::Forces CrossingPlanner::forces(double h_m, double tas_mps, double mass_kg,
                                                double dT_K, perf::Config cfg,
                                                bool gear_down) const noexcept {
  const perf::AircraftType& t = *type_;
  const atmosphere::Conditions c = atmosphere::conditions(h_m, dT_K);
  const double v = std::max(tas_mps, 1.0);
  const double cl = perf::lift_coefficient(t, mass_kg, v, c.rho_kgpm3);
  Forces f{};
  f.drag_N = perf::drag_N(t, perf::drag_coefficient(t, cfg, cl, gear_down, 0.0), v, c.rho_kgpm3);
  f.drag_sb_N =
      perf::drag_N(t, perf::drag_coefficient(t, cfg, cl, gear_down, 1.0), v, c.rho_kgpm3);
  f.idle_N = perf::descent_thrust_N(t, *g_, h_m, v, dT_K, perf::Config::clean);
  f.climb_N = perf::max_climb_thrust_N(t, h_m, v, dT_K);
  f.weight_N = mass_kg * units::kG0_mps2;
  return f;
}

double CrossingPlanner::fix_tas_mps(const PlannerInput& in, const Restriction& r,
                                    double h_m) const noexcept {
  const atmosphere::Conditions c = atmosphere::conditions(h_m, in.dT_K);
  double cas = in.descent_cas_mps > 0.0 ? in.descent_cas_mps : in.cas_mps;
  if (r.speed.kind == SpeedKind::cas) {
    cas = r.speed.value;
  } else if (r.speed.kind == SpeedKind::mach) {
    cas = atmosphere::mach_to_cas(r.speed.value, c);
  } else if (in.descent_mach > 0.0) {
    cas = std::min(cas, atmosphere::mach_to_cas(in.descent_mach, c));
  }
  return atmosphere::cas_to_tas(cas, c);
}

VerticalTarget CrossingPlanner::step(const PlannerInput& in) noexcept {
  const int n = std::min(static_cast<int>(in.fixes.size()), kMaxPlannedFixes);
  if (n == 0) {
    reset();
    return out_;
  }
  VerticalTarget out;
  out.active = true;
  const double h = in.h_m;
  // Ground angle = air angle x TAS / ground speed, with the present along-track wind.
  const double wind_scale =
      in.ground_speed_mps > 1.0 && in.tas_mps > 1.0 ? in.tas_mps / in.ground_speed_mps : 1.0;
  const auto ground = [&](double gamma_air) {
    return std::atan(std::tan(gamma_air) * wind_scale);
  };

  // 1. Altitudes at the fixes: forward (stay high, climb only to a floor) ...
  double tgt[kMaxPlannedFixes]{}, gam[kMaxPlannedFixes]{}, v2[kMaxPlannedFixes]{};
  double href = h;
  for (int i = 0; i < n; ++i) {
    const AltitudeRestriction& a = in.fixes[i].restriction.altitude;
    tgt[i] = a.kind == AltitudeKind::none ? href : a.nearest_allowed(href);
    href = tgt[i];
  }
  // 2. ... path angles (10.10)-(10.12) chained from descent start to fix ...
  double h1 = h, vt1 = in.tas_mps;
  for (int i = 0; i < n; ++i) {
    v2[i] = fix_tas_mps(in, in.fixes[i].restriction, tgt[i]);
    const Forces f1 = forces(h1, vt1, in.mass_kg, in.dT_K);
    const Forces f2 = forces(std::min(tgt[i], h1), v2[i], in.mass_kg, in.dT_K);
    const double er = std::max(0.0, energy_ratio(vt1, h1, v2[i], std::min(tgt[i], h1 - 1.0)));
    // The seed takes T and D at the TOD; the shallower of the angles at the two ends is used
    // [PROPOSED]: a turboprop's idle thrust rises as it slows and descends, so its idle angle
    // at the fix is shallower than at the top and the TOD angle alone is not flyable.
    const double g_idle = std::max(flight_path_angle_rad(f1.idle_N, f1.drag_N, f1.weight_N, er),
                                   flight_path_angle_rad(f2.idle_N, f2.drag_N, f2.weight_N, er));
    const double g = std::min(desired_path_angle_rad(g_idle), -kMinPathAngle_rad);
    gam[i] = ground(g);
    h1 = tgt[i];
    vt1 = v2[i];
  }
  // ... and backward: lower a fix's altitude where the next one is out of reach from it.
  for (int i = n - 2; i >= 0; --i) {
    const double dd = std::max(0.0, in.fixes[i + 1].distance_m - in.fixes[i].distance_m);
    const double lim = tgt[i + 1] + dd * std::abs(std::tan(gam[i + 1]));
    if (tgt[i] > lim) {
      const AltitudeRestriction& a = in.fixes[i].restriction.altitude;
      tgt[i] = a.has_floor() ? std::max(lim, a.lo_m) : lim;
    }
  }

  // 3. Climb at once, or descend on the governing fix's path, or stay level.
  // The governing fix: the lowest path here (the paths' lower envelope). The fix being flown
  // keeps it unless another path is lower by kPathSwitch_m, so near a crossing of two paths
  // the target does not alternate [PROPOSED].
  constexpr double kPathSwitch_m = 15.0;
  int gov = -1, current = -1;
  double best = kInf, current_hp = kInf;
  for (int i = 0; i < n; ++i) {
    if (!(tgt[i] < h - kLevelTolerance_m)) continue;
    const bool flown = on_path_ && in.fixes[i].id == path_id_;
    const double gi = flown ? path_gamma_ : gam[i];
    const double hp = path_altitude_m(tgt[i], std::max(0.0, in.fixes[i].distance_m), gi);
    if (flown) {
      current = i;
      current_hp = hp;
    }
    if (hp < best) {
      best = hp;
      gov = i;
    }
  }
  if (current >= 0 && current_hp <= best + kPathSwitch_m) gov = current;
  const Forces here = forces(h, in.tas_mps, in.mass_kg, in.dT_K);
  // As well as physics allows now: the drag of the configuration flown (see PlannerInput).
  const Forces now = forces(h, in.tas_mps, in.mass_kg, in.dT_K, in.config, in.gear_down);
  if (tgt[0] > h + kLevelTolerance_m) {
    double hc = tgt[0];
    for (int k = 1; k < n && !in.fixes[k - 1].restriction.altitude.has_ceiling(); ++k) {
      if (tgt[k] < hc) break;
      hc = tgt[k];
    }
    out.phase = VerticalPhase::climb;
    out.h_m = hc;
    out.fix_altitude_m = tgt[0];
    out.governing = 0;
    on_path_ = false;
    holding_ = false;
    vs_latched_ = false;
  } else if (gov >= 0) {
    const PlannedFix& fx = in.fixes[gov];
    // The fixes before the governing one keep their floors until they are passed.
    double floor = -kInf;
    for (int i = 0; i < gov; ++i)
      if (in.fixes[i].restriction.altitude.has_floor())
        floor = std::max(floor, in.fixes[i].restriction.altitude.lo_m);
    const double h_fix = std::max(tgt[gov], floor);
    if (on_path_ && fx.id != path_id_) on_path_ = false;
    const double gi = on_path_ ? path_gamma_ : gam[gov];
    const double d = std::max(0.0, fx.distance_m);
    const double d_tod = tod_distance_m(h, tgt[gov], gi);  // (10.13)
    out.governing = gov;
    out.gamma_d_rad = gi;
    out.fix_altitude_m = h_fix;
    if (!on_path_ && d <= d_tod + kTodLead_m) {
      on_path_ = true;
      path_id_ = fx.id;
      path_gamma_ = gi;
      path_h1_m_ = h;
      vs_latched_ = false;
    }
    // From the aircraft to the top of descent; once on the path, to where the frozen path
    // meets the altitude it started from (< 0: passed).
    out.tod_distance_m = d - tod_distance_m(on_path_ ? path_h1_m_ : h, tgt[gov], gi);
    if (!on_path_) {
      if (!holding_) {
        // A bound of the first fix within the level band (a floor just reached) is captured.
        hold_h_m_ = gov > 0 && std::abs(tgt[0] - h) <= kLevelTolerance_m ? tgt[0] : h;
        holding_ = true;
      }
      out.phase = VerticalPhase::level_to_tod;
      out.h_m = hold_h_m_;
    } else {
      holding_ = false;
      const double hd = std::max(path_altitude_m(tgt[gov], d, path_gamma_), floor);
      double hdot = path_rate_mps(control::capture::kKhNominal_per_s, hd, h, in.ground_speed_mps,
                                  path_gamma_);
      // As well as physics allows: no steeper than idle with speed brakes (10.10, no margin).
      const double er = std::max(0.0, energy_ratio(in.tas_mps, h, v2[gov], tgt[gov]));
      const double g_sb = flight_path_angle_rad(now.idle_N, now.drag_sb_N, now.weight_N, er);
      const double max_rate = std::max(kMinPathRate_mps, -in.tas_mps * std::sin(g_sb));
      hdot = std::clamp(hdot, -max_rate, -kMinPathRate_mps);
      double vs = -hdot;
      // Near the fix altitude the law's K_h capture takes over (K_h,nom |e3| <= vs): the rate
      // is frozen from then on so the capture is not restarted by a changing command.
      if (!vs_latched_ && control::capture::kKhNominal_per_s * std::abs(h_fix - h) <= vs_prev_ &&
          vs_prev_ > 0.0)
        vs_latched_ = true;
      if (vs_latched_) vs = vs_prev_;
      vs_prev_ = vs;
      out.phase = VerticalPhase::descent_path;
      out.h_m = h_fix;
      out.vs_commanded = true;
      out.vs_mps = vs;
    }
  } else {
    on_path_ = false;
    vs_latched_ = false;
    out.phase = VerticalPhase::level;
    out.governing = 0;
    out.fix_altitude_m = tgt[0];
    if (std::abs(tgt[0] - h) > 1e-9 && in.fixes[0].restriction.altitude.kind != AltitudeKind::none) {
      out.h_m = tgt[0];  // a bound within the level band: capture it
      holding_ = false;
    } else {
      if (!holding_) {
        hold_h_m_ = h;
        holding_ = true;
      }
      out.h_m = hold_h_m_;
    }
  }
  if (out.phase != VerticalPhase::descent_path) vs_prev_ = 0.0;

  // 4. Speed: the next speed-restricted fix's speed, from the top of descent of a path to it
  // or beyond it, or from the start of a level deceleration in time for it.
  for (int i = 0; i < n; ++i) {
    const SpeedRestriction& s = in.fixes[i].restriction.speed;
    if (s.kind == SpeedKind::none) continue;
    const atmosphere::Conditions c_here = atmosphere::conditions(h, in.dT_K);
    const double a_idle = (here.idle_N - here.drag_N) / std::max(in.mass_kg, 1.0);
    const double cas =
        s.kind == SpeedKind::cas ? s.value : atmosphere::mach_to_cas(s.value, c_here);
    const bool from_tod = out.phase == VerticalPhase::descent_path && out.governing >= i;
    const bool decelerate =
        in.fixes[i].distance_m <=
        deceleration_distance_m(in.tas_mps, atmosphere::cas_to_tas(cas, c_here), a_idle);
    if (from_tod || decelerate) speed_latched_ = s;
    break;
  }
  out.speed = speed_latched_;
  if (out.phase == VerticalPhase::descent_path && out.speed.kind != SpeedKind::none) {
    // On the path the law flies a dual-control CVS, which it leaves for the plane when the
    // speed error exceeds SP_error: the restriction speed is approached through a target kept
    // within SP_error / 2 of the present speed (the seed's ramped inputs, 12.4) [PROPOSED].
    if (out.speed.kind == SpeedKind::cas) {
      const double lead = 0.5 * control::plane::kCasError_mps;
      out.speed.value = std::clamp(out.speed.value, in.cas_mps - lead, in.cas_mps + lead);
    } else {
      const double mach = in.tas_mps / atmosphere::conditions(h, in.dT_K).a_mps;
      const double lead = 0.5 * control::plane::kMachError;
      out.speed.value = std::clamp(out.speed.value, mach - lead, mach + lead);
    }
  }

  // 5. Prediction: the altitudes physics allows at each fix, chained.
  double hp = h, vp = in.tas_mps, d_prev = 0.0;
  for (int i = 0; i < n; ++i) {
    const double dd = std::max(0.0, in.fixes[i].distance_m - d_prev);
    double ach = tgt[i];
    if (tgt[i] < hp || tgt[i] > hp) {
      const Forces f = i == 0 ? now : forces(hp, vp, in.mass_kg, in.dT_K);
      const double er = std::max(0.0, energy_ratio(vp, hp, v2[i], tgt[i]));
      if (tgt[i] < hp) {
        const double g = ground(flight_path_angle_rad(f.idle_N, f.drag_sb_N, f.weight_N, er));
        ach = std::max(tgt[i], hp + dd * std::tan(std::min(g, 0.0)));
      } else {
        const double g = ground(flight_path_angle_rad(f.climb_N, f.drag_N, f.weight_N, er));
        ach = std::min(tgt[i], hp + dd * std::tan(std::max(g, 0.0)));
      }
    }
    const AltitudeRestriction& a = in.fixes[i].restriction.altitude;
    if (a.kind != AltitudeKind::none && out.miss_index < 0 && a.violation_m(ach) > kMissTolerance_m) {
      out.miss_index = i;
      out.miss_id = in.fixes[i].id;
      out.miss_m = ach - a.nearest_allowed(ach);
    }
    hp = ach;
    vp = v2[i];
    d_prev = in.fixes[i].distance_m;
  }
  out_ = out;
  return out_;
}

}  // namespace tgf::vertical
