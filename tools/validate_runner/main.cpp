/// tgf-validate [--out DIR] [--fleet DIR] [--types A320,B744,AT72,C172] [--dt S] [--list]
///
/// Flies the verification scenarios of the seed's chapter 12 (constant-CAS climb and descent,
/// Mach/CAS descent and CAS/Mach climb, level speed changes at 10,000 ft and FL300, a climb with
/// speed changes, a commanded vertical speed, a 100-degree turn) and a departure from a runway
/// (seed 5.2.2, 12.11.1) and an ILS arrival to a runway of the nav data (default KJFK/04L of
/// config/navdata; seed 5.2.3, 12.11.2) with aircraft of the open fleet,
/// in fast time, and writes one CSV time history per scenario and type into DIR (default
/// build/validation), plus DIR/index.csv (file, type, scenario, title, kind). tools/validate
/// renders the CSVs as PNG strip charts like the seed's figures (docs/validation.md). The jets also
/// fly a holding pattern (seed 8.3.3, RouteGuidance + HoldSpec) at 10,000 ft in a 50 kt wind from
/// four directions; its CSV has the same columns, east/north from the holding fix; and a STAR
/// descent with three crossing restrictions (seed 10.3, VerticalGuidance), against the distance
/// flown, with the restrictions in DIR/<stem>.restrictions.
/// Errors: one line on stderr, exit status 2.

#include <CLI/CLI.hpp>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "adm/aircraft.h"
#include "adm/atmosphere.h"
#include "adm/dynamics/wind_field.h"
#include "adm/guidance/localizer.h"
#include "adm/guidance/route_guidance.h"
#include "adm/guidance/vertical/vertical_guidance.h"
#include "adm/navigation/nav_database.h"
#include "adm/performance/fleet_loader.h"
#include "adm/performance/performance.h"
#include "core/error.h"

namespace {

using namespace tgf;
using units::ft_to_m;
using units::kt_to_mps;

constexpr int kExitError = 2;
constexpr double kMeanEarthRadius_m = 6371008.8;  // IUGG mean radius; for the plots' local axes

/// A command at a time into the scenario.
struct Event {
  double t_s;
  std::function<void(Aircraft&)> apply;
};

struct Scenario {
  std::string id;     ///< file stem
  std::string title;  ///< plot title (with the seed figure)
  std::string kind;   ///< "long" (strip charts of Mach, IAS, altitude, C_L) or "lat" (turn)
  double h0_ft;
  double v0;  ///< initial CAS [kt], or Mach when < 2
  double mass_kg;
  double duration_s;
  std::vector<Event> events;
  bool departure = false;  ///< parked on a runway (h0_ft its elevation, v0 unused), then events
};

/// Type-appropriate speeds: the jets fly the seed's MD-80 numbers; the turboprop and the piston
/// fly their own (the same as tests/adm/behaviour_test.cpp).
struct Profile {
  double climb_from_ft, climb_to_ft, climb_kt, desc_from_ft, desc_to_ft, desc_kt;
  double level_ft, fast_kt, slow_kt, vs_from_ft, vs_to_ft, vs_kt, vs_fpm;
  bool jet;
};
Profile profile_for(const perf::AircraftType& t) {
  switch (t.engine_type) {
    case perf::EngineType::jet:
      return {10000, 30000, 280, 30000, 10000, 300, 10000, 350, 250, 10000, 16000, 250, 1000, true};
    case perf::EngineType::turboprop:
      return {5000, 17000, 170, 17000, 5000, 220, 10000, 240, 180, 5000, 10000, 180, 1000, false};
    case perf::EngineType::piston:
      return {2000, 8000, 75, 8000, 3000, 110, 5000, 120, 90, 2000, 5000, 80, 500, false};
  }
  return {};
}

std::vector<Scenario> scenarios_for(const perf::AircraftType& t) {
  const Profile p = profile_for(t);
  const double m = t.m_ref_kg;
  const auto cas = [](double kt) {
    return [kt](Aircraft& a) { a.command_speed_cas(kt_to_mps(kt)); };
  };
  const auto alt = [](double ft) { return [ft](Aircraft& a) { a.command_altitude(ft_to_m(ft)); }; };
  const auto fmt = [](const char* f, double a, double b, double c = 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return std::string(buf);
  };
  std::vector<Scenario> s;
  s.push_back({"climb_cas",
               fmt("Constant-CAS climb %.0f kt, %.0f -> %.0f ft (seed Fig. 12.2)", p.climb_kt,
                   p.climb_from_ft, p.climb_to_ft),
               "long",
               p.climb_from_ft,
               p.climb_kt,
               m,
               2400,
               {{0, cas(p.climb_kt)}, {0, alt(p.climb_to_ft)}}});
  s.push_back({"descent_cas",
               fmt("Constant-CAS descent %.0f kt, %.0f -> %.0f ft (seed Fig. 12.3)", p.desc_kt,
                   p.desc_from_ft, p.desc_to_ft),
               "long",
               p.desc_from_ft,
               p.desc_kt,
               m,
               1500,
               {{0, cas(p.desc_kt)}, {0, alt(p.desc_to_ft)}}});
  s.push_back({"decel_level",
               fmt("Level deceleration %.0f -> %.0f kt at %.0f ft (seed Fig. 12.5)", p.fast_kt,
                   p.slow_kt, p.level_ft),
               "long",
               p.level_ft,
               p.fast_kt,
               m,
               400,
               {{10, cas(p.slow_kt)}}});
  s.push_back({"accel_level",
               fmt("Level acceleration %.0f -> %.0f kt at %.0f ft (seed Fig. 12.6)", p.slow_kt,
                   p.fast_kt, p.level_ft),
               "long",
               p.level_ft,
               p.slow_kt,
               m,
               400,
               {{10, cas(p.fast_kt)}}});
  s.push_back({"vs_climb",
               fmt("Commanded %.0f ft/min climb at %.0f kt to %.0f ft (seed Fig. 4.20)", p.vs_fpm,
                   p.vs_kt, p.vs_to_ft),
               "long",
               p.vs_from_ft,
               p.vs_kt,
               m,
               600,
               {{10, [p](Aircraft& a) {
                   a.command_altitude(ft_to_m(p.vs_to_ft), units::fpm_to_mps(p.vs_fpm));
                 }}}});
  s.push_back(
      {"turn_100_right",
       fmt("Right turn 000 -> 100 deg at %.0f kt, %.0f ft (seed Fig. 7.2)", p.slow_kt, p.level_ft),
       "lat",
       p.level_ft,
       p.slow_kt,
       m,
       120,
       {{5, [](Aircraft& a) {
           a.command_heading(units::deg_to_rad(100), control::TurnDirection::right);
         }}}});
  s.push_back({"turn_270_left",
               fmt("Left turn through 270 deg (000 -> 090 left) at %.0f kt, %.0f ft (seed 8.2.2.2)",
                   p.slow_kt, p.level_ft),
               "lat",
               p.level_ft,
               p.slow_kt,
               m,
               240,
               {{5, [](Aircraft& a) {
                   a.command_heading(units::deg_to_rad(90), control::TurnDirection::left);
                 }}}});
  // Seed 5.2.2 Regions 12-14, 10.1.2 Figure 10.1, 12.11.1: take-off at the reference mass from
  // a sea-level runway, cleared to 6,000 ft above it, the climb schedule from 400 ft.
  s.push_back({"departure",
               "Departure: ground roll, rotation, initial climb, flap retraction, climb to 6,000 ft "
               "(seed 5.2.2, Fig. 10.1, 12.11.1)",
               "dep",
               0,
               0,
               m,
               p.jet ? 420.0 : 600.0,
               {{0, [](Aircraft& a) { a.command_takeoff(); }}},
               true});
  if (!p.jet) return s;
  const double light = 1.1 * t.m_min_kg;
  s.push_back({"mach_cas_descent",
               "Mach/CAS descent M0.76/320 kt, FL300 -> 10,000 ft (seed Fig. 12.4)",
               "long",
               30000,
               0.76,
               m,
               1500,
               {{0, [](Aircraft& a) { a.command_speed_cas_mach(kt_to_mps(320), 0.76); }},
                {0, alt(10000)}}});
  s.push_back({"cas_mach_climb",
               "CAS/Mach climb 320 kt/M0.76, 10,000 ft -> FL300 (seed 12.2, mirror of Fig. 12.4)",
               "long",
               10000,
               320,
               m,
               2400,
               {{0, [](Aircraft& a) { a.command_speed_cas_mach(kt_to_mps(320), 0.76); }},
                {0, alt(30000)}}});
  s.push_back({"mach_080_060",
               "Deceleration M0.80 -> M0.60 at FL300, at 1.1 x minimum mass (seed Fig. 12.7)",
               "long",
               30000,
               0.80,
               light,
               500,
               {{10, [](Aircraft& a) { a.command_speed_mach(0.60); }}}});
  s.push_back({"mach_060_080",
               "Acceleration M0.60 -> M0.80 at 25,000 ft, at 1.1 x minimum mass (seed Fig. 12.8)",
               "long",
               25000,
               0.60,
               light,
               500,
               {{10, [](Aircraft& a) { a.command_speed_mach(0.80); }}}});
  s.push_back({"climb_speed_changes",
               "Climb 10,000 -> 30,000 ft with 250 -> 320 -> 280 -> 300 kt (seed Fig. 12.9)",
               "long",
               10000,
               250,
               m,
               2400,
               {{0, alt(30000)}, {30, cas(320)}, {400, cas(280)}, {700, cas(300)}}});
  return s;
}

constexpr const char* kTerminalHeader =
    "t_s,alt_ft,cas_kt,mach,vs_fpm,cl,thrust_kN,thrust_max_kN,thrust_idle_kN,region,"
    "heading_deg,bank_deg,lat_deg,lon_deg,speed_target,mass_kg,turned_deg,east_nm,north_nm,"
    "dist_nm,config,gear_down,phase\n";

/// One CSV row of the 23 columns of fly() (header kTerminalHeader): east/north from (lat0, lon0),
/// dist_nm the plot's distance axis.
void write_terminal_row(std::ostream& out, double t, const Aircraft& ac,
                        const dynamics::Environment& env, double turned_deg, double lat0,
                        double lon0, double dist_nm) {
  const auto& s = ac.state();
  const auto c = atmosphere::conditions(s.position.h_m, env.dT_K);
  const auto& r = ac.last_step();
  // Local east/north from the start (equirectangular; plots only) [nm].
  const double east_nm = units::m_to_nm(units::wrap_pi(s.position.lon_rad - lon0) * std::cos(lat0) *
                                        kMeanEarthRadius_m);
  const double north_nm = units::m_to_nm((s.position.lat_rad - lat0) * kMeanEarthRadius_m);
  char line[560];
  const double target =
      r.speed_unit == control::SpeedUnit::cas ? units::mps_to_kt(r.speed_target) : r.speed_target;
  std::snprintf(
      line, sizeof line,
      "%.2f,%.2f,%.3f,%.5f,%.1f,%.5f,%.3f,%.3f,%.3f,%d,%.4f,%.4f,%.7f,%.7f,%.5f,%.1f,%.3f,%.4f,"
      "%.4f,%.4f,%d,%d,%d\n",
      t, units::m_to_ft(s.position.h_m), units::mps_to_kt(atmosphere::tas_to_cas(s.tas_mps, c)),
      s.tas_mps / c.a_mps, units::mps_to_fpm(s.tas_mps * std::sin(s.gamma_rad)), r.cl,
      r.thrust_N / 1000, r.thrust_max_N / 1000, r.thrust_idle_N / 1000,
      control::region_number(r.region), units::rad_to_deg(s.psi_rad), units::rad_to_deg(s.phi_rad),
      units::rad_to_deg(s.position.lat_rad), units::rad_to_deg(s.position.lon_rad), target,
      s.mass_kg, turned_deg, east_nm, north_nm, dist_nm, perf::index(r.config), r.gear_down ? 1 : 0,
      static_cast<int>(ac.phase()));
  out << line;
}

void fly(const AircraftModel& model, const Scenario& sc, const std::filesystem::path& csv) {
  dynamics::Environment env;
  dynamics::AircraftState x;
  x.position = {units::deg_to_rad(40.0), units::deg_to_rad(-75.0), ft_to_m(sc.h0_ft)};
  x.mass_kg = sc.mass_kg;
  x.tas_mps = sc.v0 < 2.0 ? atmosphere::mach_to_tas(sc.v0, x.position.h_m)
                          : atmosphere::cas_to_tas(kt_to_mps(sc.v0), x.position.h_m);
  Aircraft ac = sc.departure ? Aircraft(model,
                                        RunwayPosition{x.position.lat_rad, x.position.lon_rad,
                                                       x.position.h_m, 0.0},
                                        sc.mass_kg, env)
                             : Aircraft(model, x, env);
  std::ofstream out(csv);
  if (!out) throw Error(csv.string() + ": cannot write");
  out << kTerminalHeader;
  size_t next = 0;
  const double dt = model.dt_s();
  double turned_deg = 0, prev_psi = x.psi_rad;  // signed heading change flown (+ right)
  const double lat0 = x.position.lat_rad, lon0 = x.position.lon_rad;
  double dist_m = 0;  // distance flown over the ground from the start
  const int n = static_cast<int>(sc.duration_s / dt + 0.5);
  for (int i = 0; i <= n; ++i) {
    const double t = i * dt;
    while (next < sc.events.size() && sc.events[next].t_s <= t + 1e-9) sc.events[next++].apply(ac);
    const auto& s = ac.state();
    turned_deg += units::rad_to_deg(units::wrap_pi(s.psi_rad - prev_psi));
    prev_psi = s.psi_rad;
    write_terminal_row(out, t, ac, env, turned_deg, lat0, lon0, units::m_to_nm(dist_m));
    dist_m += dt * s.tas_mps * std::cos(s.gamma_rad);  // calm air: ground speed = TAS cos(gamma)
    if (i < n && ac.step(env) != dynamics::StepStatus::ok)
      throw Error(sc.id + ": the dynamics returned a non-finite state at t = " + std::to_string(t));
  }
}

/// One CSV row of fly()'s columns, east/north from (lat0, lon0).
void write_row(std::ostream& out, double t, const Aircraft& ac, const dynamics::Environment& env,
               double turned_deg, double lat0, double lon0) {
  const auto& s = ac.state();
  const auto c = atmosphere::conditions(s.position.h_m, env.dT_K);
  const auto& r = ac.last_step();
  const double east_nm = units::m_to_nm(units::wrap_pi(s.position.lon_rad - lon0) *
                                        std::cos(lat0) * kMeanEarthRadius_m);
  const double north_nm = units::m_to_nm((s.position.lat_rad - lat0) * kMeanEarthRadius_m);
  const double target =
      r.speed_unit == control::SpeedUnit::cas ? units::mps_to_kt(r.speed_target) : r.speed_target;
  char line[480];
  std::snprintf(
      line, sizeof line,
      "%.2f,%.2f,%.3f,%.5f,%.1f,%.5f,%.3f,%.3f,%.3f,%d,%.4f,%.4f,%.7f,%.7f,%.5f,%.1f,%.3f,%.4f,"
      "%.4f\n",
      t, units::m_to_ft(s.position.h_m), units::mps_to_kt(atmosphere::tas_to_cas(s.tas_mps, c)),
      s.tas_mps / c.a_mps, units::mps_to_fpm(s.tas_mps * std::sin(s.gamma_rad)), r.cl,
      r.thrust_N / 1000, r.thrust_max_N / 1000, r.thrust_idle_N / 1000,
      control::region_number(r.region), units::rad_to_deg(s.psi_rad), units::rad_to_deg(s.phi_rad),
      units::rad_to_deg(s.position.lat_rad), units::rad_to_deg(s.position.lon_rad), target,
      s.mass_kg, turned_deg, east_nm, north_nm);
  out << line;
}

/// A hold at a fix (40N 75W), inbound 360, right turns, ICAO 1 min legs and 230 kt at 10,000 ft,
/// entered from 15 nm south-south-west on 030 at 250 kt (direct entry), in a 50 kt wind blowing
/// from `from_deg`, for 30 min.
void fly_hold(const AircraftModel& model, double from_deg, const std::filesystem::path& csv) {
  const dynamics::WindField wind =
      dynamics::WindField::constant(units::deg_to_rad(from_deg), kt_to_mps(50));
  dynamics::Environment env;
  env.wind = &wind;
  const nav::LatLon fix{units::deg_to_rad(40.0), units::deg_to_rad(-75.0)};
  const nav::LatLon start = nav::rhumb_direct(fix, units::deg_to_rad(210), units::nm_to_m(15));
  dynamics::AircraftState x;
  x.position = {start.lat_rad, start.lon_rad, ft_to_m(10000)};
  x.psi_rad = units::deg_to_rad(30);
  x.mass_kg = model.type().m_ref_kg;
  x.tas_mps = atmosphere::cas_to_tas(kt_to_mps(250), x.position.h_m);
  Aircraft ac(model, x, env);
  guidance::RouteGuidance g(guidance::NavConfig{}, "HOLD1", model.dt_s());
  guidance::HoldSpec spec;
  spec.fix.id = "HOLDX";
  spec.fix.pos = fix;
  spec.inbound_course_rad = 0;
  g.manager().hold_at(spec);
  std::ofstream out(csv);
  if (!out) throw Error(csv.string() + ": cannot write");
  out << "t_s,alt_ft,cas_kt,mach,vs_fpm,cl,thrust_kN,thrust_max_kN,thrust_idle_kN,region,"
         "heading_deg,bank_deg,lat_deg,lon_deg,speed_target,mass_kg,turned_deg,east_nm,north_nm\n";
  const double dt = model.dt_s();
  double turned_deg = 0, prev_psi = x.psi_rad;
  const int n = static_cast<int>(1800 / dt + 0.5);
  for (int i = 0; i <= n; ++i) {
    const auto& s = ac.state();
    turned_deg += units::rad_to_deg(units::wrap_pi(s.psi_rad - prev_psi));
    prev_psi = s.psi_rad;
    write_row(out, i * dt, ac, env, turned_deg, fix.lat_rad, fix.lon_rad);
    if (i == n) break;
    g.update(ac, env);
    if (ac.step(env) != dynamics::StepStatus::ok)
      throw Error("hold: the dynamics returned a non-finite state at t = " + std::to_string(i * dt));
  }
}

/// A STAR-like descent with three crossing restrictions (seed 10.3), flown as the server flies
/// ADDWPT/ROUTE restrictions (RouteGuidance + VerticalGuidance): from FL250 at 300 kt / M.78 on a
/// route north from 40N 75W through D20 (no restriction), D45 (window FL170-FL190), D75 (at or
/// below 12,000 ft, 280 kt) to D105 (at 8,000 ft, 250 kt), then level. The CSV has t_s, alt_ft,
/// cas_kt, vs_fpm, dist_nm (flown), spoiler; `restrictions` gets dist_nm,lo_ft,hi_ft per fix.
void fly_descent(const AircraftModel& model, const std::filesystem::path& csv,
                 const std::filesystem::path& restrictions) {
  const dynamics::Environment env;
  const nav::LatLon start{units::deg_to_rad(40.0), units::deg_to_rad(-75.0)};
  dynamics::AircraftState x;
  x.position = {start.lat_rad, start.lon_rad, ft_to_m(25000)};
  x.psi_rad = 0;
  x.mass_kg = model.type().m_ref_kg;
  x.tas_mps = atmosphere::cas_to_tas(
      std::min(kt_to_mps(300), atmosphere::mach_to_cas(0.78, x.position.h_m)), x.position.h_m);
  Aircraft ac(model, x, env);
  ac.command_speed_cas_mach(kt_to_mps(300), std::min(0.78, model.type().mmo));
  struct Fix {
    double d_nm;
    guidance::AltitudeConstraint kind;
    double lo_ft, hi_ft, cas_kt;
  };
  const Fix fixes[] = {{20, guidance::AltitudeConstraint::none, 0, 0, 0},
                       {45, guidance::AltitudeConstraint::window, 17000, 19000, 0},
                       {75, guidance::AltitudeConstraint::at_or_below, 0, 12000, 280},
                       {105, guidance::AltitudeConstraint::at, 8000, 8000, 250}};
  guidance::Route route;
  std::ofstream rs(restrictions);
  if (!rs) throw Error(restrictions.string() + ": cannot write");
  rs << "dist_nm,lo_ft,hi_ft\n";
  for (const Fix& f : fixes) {
    guidance::Waypoint w;
    w.id = "D" + std::to_string(static_cast<int>(f.d_nm));
    w.pos = nav::rhumb_direct(start, 0.0, units::nm_to_m(f.d_nm));
    w.constraints.altitude = f.kind;
    if (f.kind == guidance::AltitudeConstraint::at_or_below) {
      w.constraints.alt_m = ft_to_m(f.hi_ft);
    } else {
      w.constraints.alt_m = ft_to_m(f.lo_ft);
      w.constraints.alt_upper_m = ft_to_m(f.hi_ft);
    }
    if (f.cas_kt > 0) w.constraints.cas_max_mps = kt_to_mps(f.cas_kt);
    route.append_waypoint(w);
    if (f.kind != guidance::AltitudeConstraint::none)
      rs << f.d_nm << "," << (f.kind == guidance::AltitudeConstraint::at_or_below ? 0 : f.lo_ft)
         << "," << f.hi_ft << "\n";
  }
  guidance::RouteGuidance g(guidance::NavConfig{}, "DESC1", model.dt_s());
  g.manager().assign_route(std::move(route));
  g.manager().capture_automatic();
  vertical::VerticalGuidance vg(model.type(), model.global());
  std::ofstream out(csv);
  if (!out) throw Error(csv.string() + ": cannot write");
  out << "t_s,alt_ft,cas_kt,vs_fpm,dist_nm,spoiler\n";
  const double dt = model.dt_s();
  double flown_m = 0;
  for (int i = 0; i <= static_cast<int>(1800 / dt) && flown_m < units::nm_to_m(115); ++i) {
    const auto& s = ac.state();
    char line[160];
    std::snprintf(line, sizeof line, "%.1f,%.1f,%.2f,%.1f,%.3f,%.1f\n", i * dt,
                  units::m_to_ft(s.position.h_m),
                  units::mps_to_kt(atmosphere::tas_to_cas(s.tas_mps, s.position.h_m)),
                  units::mps_to_fpm(s.tas_mps * std::sin(s.gamma_rad)), units::m_to_nm(flown_m),
                  ac.last_step().spoiler_fraction);
    out << line;
    g.update(ac, env);
    vg.update(ac, g.manager(), g.last_input(), env.dT_K);
    if (ac.step(env) != dynamics::StepStatus::ok)
      throw Error("descent: the dynamics returned a non-finite state at t = " + std::to_string(i * dt));
    flown_m += ac.state().tas_mps * std::cos(ac.state().gamma_rad) * dt;
  }
}

/// The speed a pilot flies level toward the final approach fix before the glide slope: 180 kt
/// for the jets (the usual ATC "180 kt to the marker"), 160 kt for the turboprop, 90 kt for the
/// piston.
double intercept_cas_kt(const perf::AircraftType& t) {
  switch (t.engine_type) {
    case perf::EngineType::jet:
      return 180;
    case perf::EngineType::turboprop:
      return 160;
    case perf::EngineType::piston:
      return 90;
  }
  return 180;
}

/// An ILS arrival (seed 5.2.3 Regions 9-11, 12.11.2) to loc: level at 3,000 ft above the runway
/// and cas_kt, 13 nm before the threshold and 1 nm right of the final course on a 30 deg
/// intercept heading (the localizer is met about 2 nm later, outside the final approach fix,
/// and the glide slope from below about 9.4 nm out), cleared for the ILS as the server's ILS
/// verb does (Aircraft::command_ils, RouteGuidance::ils_approach), flown until
/// rollout_finished(). The CSV has fly()'s columns; dist_nm is along the course from the
/// threshold (- before it), east/north from the threshold.
void fly_arrival(const AircraftModel& model, const guidance::Localizer& loc, double cas_kt,
                 const std::filesystem::path& csv) {
  dynamics::Environment env;
  const double course = loc.course_rad;
  const nav::LatLon outer =
      nav::rhumb_direct(loc.threshold, course + std::numbers::pi, units::nm_to_m(13.0));
  const nav::LatLon p =
      nav::rhumb_direct(outer, course + 0.5 * std::numbers::pi, units::nm_to_m(1.0));
  dynamics::AircraftState x;
  x.position = {p.lat_rad, p.lon_rad, loc.elev_m + ft_to_m(3000)};
  x.psi_rad = units::wrap_2pi(course - units::deg_to_rad(30.0));
  x.mass_kg = model.type().m_ref_kg;
  x.tas_mps = atmosphere::cas_to_tas(kt_to_mps(cas_kt), x.position.h_m);
  Aircraft ac(model, x, env);
  ac.command_speed_cas(kt_to_mps(cas_kt));
  ac.command_heading(x.psi_rad);
  guidance::RouteGuidance g(guidance::NavConfig{}, "ARR1", model.dt_s());
  ac.command_ils(loc, loc.gs_angle_rad, loc.tch_m);
  g.ils_approach(loc, x.psi_rad);
  std::ofstream out(csv);
  if (!out) throw Error(csv.string() + ": cannot write");
  out << kTerminalHeader;
  const double dt = model.dt_s();
  double turned_deg = 0, prev_psi = x.psi_rad;
  const int n = static_cast<int>(1800 / dt + 0.5);
  for (int i = 0; i <= n; ++i) {
    const auto& s = ac.state();
    turned_deg += units::rad_to_deg(units::wrap_pi(s.psi_rad - prev_psi));
    prev_psi = s.psi_rad;
    write_terminal_row(out, i * dt, ac, env, turned_deg, loc.threshold.lat_rad,
                       loc.threshold.lon_rad, units::m_to_nm(ac.distance_past_threshold_m()));
    if (ac.rollout_finished()) return;
    g.update(ac, env);
    if (ac.step(env) != dynamics::StepStatus::ok)
      throw Error("arrival: the dynamics returned a non-finite state at t = " +
                  std::to_string(i * dt));
  }
  throw Error("arrival " + loc.key + ": the rollout did not finish within 1,800 s (phase " +
              to_string(ac.phase()) + ")");
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) v.push_back(item);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tgf-validate: fly the seed's chapter 12 scenarios and write CSV time histories"};
  std::string out_dir = "build/validation", fleet_dir = TGF_FLEET_DIR,
              navdata_dir = TGF_NAVDATA_DIR, runway = "KJFK/04L", types = "A320,B744,AT72,C172";
  double dt = 0.5;
  bool list = false;
  app.add_option("--out", out_dir, "output folder (created)");
  app.add_option("--fleet", fleet_dir, "open fleet folder (config/aircraft)");
  app.add_option("--types", types, "comma-separated ICAO types");
  app.add_option("--navdata", navdata_dir, "nav data folder (config/navdata) for the arrival");
  app.add_option("--runway", runway, "AIRPORT/RWY of the nav data the arrival lands on");
  app.add_option("--dt", dt, "simulation step [s] (seed: 0.5)")->check(CLI::Range(0.01, 2.0));
  app.add_flag("--list", list, "print the scenarios and exit");
  CLI11_PARSE(app, argc, argv);
  try {
    std::map<std::string, perf::AircraftType> fleet;
    for (auto& t : perf::load_fleet_directory(fleet_dir)) fleet.emplace(t.code, std::move(t));
    const perf::GlobalParams g;
    const nav::NavDatabase navdb = nav::load_navdata_directory(navdata_dir);
    const auto loc = guidance::find_localizer(navdb, runway);
    if (!loc) throw Error("--runway: '" + runway + "' is not a runway of " + navdata_dir);
    if (!loc->ils) throw Error("--runway: " + loc->key + " has no ILS (nav data)");
    std::filesystem::create_directories(out_dir);
    std::ofstream index(std::filesystem::path(out_dir) / "index.csv");
    index << "file,type,scenario,kind,title\n";
    for (const std::string& code : split(types)) {
      const auto it = fleet.find(code);
      if (it == fleet.end()) throw Error("--types: '" + code + "' is not in " + fleet_dir);
      const AircraftModel model(it->second, g, dt);
      for (const Scenario& sc : scenarios_for(it->second)) {
        const std::string stem = code + "_" + sc.id;
        if (list) {
          std::cout << stem << "  " << sc.title << "\n";
          continue;
        }
        fly(model, sc, std::filesystem::path(out_dir) / (stem + ".csv"));
        index << stem << ".csv," << code << "," << sc.id << "," << sc.kind << ",\"" << code << ": "
              << sc.title << "\"\n";
        std::cout << "wrote " << (std::filesystem::path(out_dir) / (stem + ".csv")).string()
                  << "\n";
      }
      {
        char title[200];
        std::snprintf(title, sizeof title,
                      "Arrival: ILS %s (GS %.1f deg, TCH %.0f ft), 3,000 ft, %.0f kt, 30 deg "
                      "intercept (seed 5.2.3, 12.11.2)",
                      loc->key.c_str(), units::rad_to_deg(loc->gs_angle_rad),
                      units::m_to_ft(loc->tch_m), intercept_cas_kt(it->second));
        const std::string stem = code + "_arrival";
        if (list) {
          std::cout << stem << "  " << title << "\n";
        } else {
          fly_arrival(model, *loc, intercept_cas_kt(it->second),
                      std::filesystem::path(out_dir) / (stem + ".csv"));
          index << stem << ".csv," << code << ",arrival,arr,\"" << code << ": " << title << "\"\n";
        }
      }
      if (it->second.engine_type != perf::EngineType::jet) continue;
      {
        const std::string stem = code + "_descent_restrictions";
        const char* title =
            "STAR from FL250: FL170-190 at 45 nm, 12,000 ft- 280 kt at 75, 8,000 ft 250 kt at "
            "105 (seed 10.3)";
        if (list) {
          std::cout << stem << "  " << title << "\n";
        } else {
          fly_descent(model, std::filesystem::path(out_dir) / (stem + ".csv"),
                      std::filesystem::path(out_dir) / (stem + ".restrictions"));
          index << stem << ".csv," << code << ",descent_restrictions,des,\"" << code << ": "
                << title << "\"\n";
        }
      }
      for (const double from : {0.0, 90.0, 180.0, 270.0}) {
        char id[32], title[160];
        std::snprintf(id, sizeof id, "hold_wind_%03.0f", from);
        std::snprintf(title, sizeof title,
                      "Hold inbound 360 R, 1 min, 230 kt at 10,000 ft, wind %03.0f/50 kt "
                      "(seed 8.3.3; fix at 0,0)",
                      from);
        const std::string stem = code + "_" + id;
        if (list) {
          std::cout << stem << "  " << title << "\n";
          continue;
        }
        fly_hold(model, from, std::filesystem::path(out_dir) / (stem + ".csv"));
        index << stem << ".csv," << code << "," << id << ",hold,\"" << code << ": " << title
              << "\"\n";
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "tgf-validate: " << e.what() << "\n";
    return kExitError;
  }
  return 0;
}
