#include "adm/guidance/lateral/route_text.h"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "adm/navigation/magnetic.h"
#include "adm/guidance/lateral/nav_waypoint.h"
#include "core/error.h"
#include "core/units.h"

namespace tgf::guidance {

namespace {

std::vector<std::string_view> split(std::string_view s, char sep, bool skip_empty) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i <= s.size()) {
    const std::size_t j = std::min(s.find(sep, i), s.size());
    if (!(skip_empty && j == i)) out.push_back(s.substr(i, j - i));
    i = j + 1;
  }
  return out;
}

bool number(std::string_view s, double& v) {
  if (s.empty() || s[0] == '+' || s[0] == '-') return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

bool digits_only(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

constexpr double kMinFt = -1500, kMaxFt = 60000;  // [PROPOSED] plausible restriction altitudes
constexpr double kMaxFl = 600;

/// One altitude ("5000", "A5000", "5000+", "B5000", "5000-", "FL100", "AFL100", "FL100+", ...).
struct Alt {
  AltitudeConstraint kind = AltitudeConstraint::at;
  double m = 0;
  bool fl = false;
};
Alt parse_one_altitude(std::string_view o) {
  const std::string text(o);
  auto bad = [&](const std::string& why) {
    return Error("altitude '" + text + "': " + why +
                 " (forms: 5000, A5000 or 5000+, B5000 or 5000-, FL100, FL100/FL140)");
  };
  Alt a;
  bool prefix = false;
  if (!o.empty() && (o[0] == 'A' || o[0] == 'B')) {
    a.kind = o[0] == 'A' ? AltitudeConstraint::at_or_above : AltitudeConstraint::at_or_below;
    o.remove_prefix(1);
    prefix = true;
  }
  if (o.size() >= 2 && o.substr(0, 2) == "FL") {
    a.fl = true;
    o.remove_prefix(2);
  }
  if (!o.empty() && (o.back() == '+' || o.back() == '-')) {
    if (prefix) throw bad("give A/B or +/-, not both");
    a.kind = o.back() == '+' ? AltitudeConstraint::at_or_above : AltitudeConstraint::at_or_below;
    o.remove_suffix(1);
  }
  if (!digits_only(o)) throw bad(o.empty() ? "no number" : "'" + std::string(o) + "' is not a number");
  double v = 0;
  number(o, v);
  if (a.fl) {
    if (o.size() > 3 || v > kMaxFl) throw bad("flight level above FL600 or not 3 digits");
    a.m = units::fl_to_m(v);
  } else {
    if (v < kMinFt || v > kMaxFt) throw bad("outside [-1500, 60000] ft");
    a.m = units::ft_to_m(v);
  }
  return a;
}

bool looks_like_upper_altitude(std::string_view s) {
  if (s.size() >= 2 && s.substr(0, 2) == "FL") return true;
  double v = 0;
  return digits_only(s) && number(s, v) && v >= 1000;
}

void set_altitudes(std::string_view lo_text, std::string_view hi_text, Constraints& c) {
  const Alt lo = parse_one_altitude(lo_text);
  if (hi_text.empty()) {
    c.altitude = lo.kind;
    c.alt_m = lo.m;
    c.alt_upper_m = 0;
    c.flight_level = lo.fl;
    return;
  }
  const Alt hi = parse_one_altitude(hi_text);
  const std::string both = std::string(lo_text) + "/" + std::string(hi_text);
  if (lo.kind != AltitudeConstraint::at || hi.kind != AltitudeConstraint::at)
    throw Error("altitude window '" + both + "': both limits are plain altitudes (FL100/FL140)");
  if (lo.fl != hi.fl)
    throw Error("altitude window '" + both + "': both limits in feet or both flight levels");
  if (!(hi.m > lo.m))
    throw Error("altitude window '" + both + "': the lower limit comes first and is below the upper");
  c.altitude = AltitudeConstraint::window;
  c.alt_m = lo.m;
  c.alt_upper_m = hi.m;
  c.flight_level = lo.fl;
}

double parse_course_deg(std::string_view s, const std::string& what) {
  double v = 0;
  if (!digits_only(s) || !number(s, v) || v < 0 || v > 360)
    throw Error(what + ": '" + std::string(s) + "' is not a course in degrees [0, 360]");
  return units::deg_to_rad(v == 360 ? 0.0 : v);
}

}  // namespace

std::optional<Waypoint> lookup_waypoint(std::string_view id, const nav::NavDatabase& db) {
  if (auto w = find_waypoint(db, id)) return w;
  if (id.size() < 7 || !digits_only(id.substr(id.size() - 6))) return std::nullopt;
  const std::string_view base = id.substr(0, id.size() - 6);
  double radial = 0, dist = 0;
  number(id.substr(id.size() - 6, 3), radial);
  number(id.substr(id.size() - 3), dist);
  if (radial > 360) return std::nullopt;
  const auto b = find_waypoint(db, base);
  if (!b) return std::nullopt;
  double course = units::deg_to_rad(radial);
  const nav::Navaid* v = db.fix(base) ? nullptr : db.navaid(base);
  if (v) course = nav::magnetic_to_true_rad(course, v->mag_var_rad);
  Waypoint w;
  w.id = std::string(id);
  w.pos = nav::geodesic_direct(b->pos, course, units::nm_to_m(dist));
  return w;
}

void parse_altitude_restriction(std::string_view text, Constraints& c) {
  const std::vector<std::string_view> parts = split(text, '/', false);
  if (parts.size() > 2)
    throw Error("altitude '" + std::string(text) + "': at most two limits (FL100/FL140)");
  set_altitudes(parts[0], parts.size() == 2 ? parts[1] : std::string_view{}, c);
}

void parse_speed_restriction(std::string_view text, Constraints& c) {
  const std::string t(text);
  if (!text.empty() && text[0] == 'M') {
    std::string_view m = text.substr(1);
    if (!m.empty() && m[0] == '0') m.remove_prefix(1);
    double v = 0;
    if (m.size() < 2 || m[0] != '.' || !digits_only(m.substr(1)) || !number(m, v) ||
        !(v > 0.1 && v < 0.99))
      throw Error("speed '" + t + "': not a Mach number M.78 / M0.78 in (0.1, 0.99)");
    c.mach_max = v;
    c.cas_max_mps.reset();
    return;
  }
  double v = 0;
  if (!digits_only(text) || !number(text, v) || v < 50 || v > 450)
    throw Error("speed '" + t + "': not a CAS in kt [50, 450] (or a Mach M.78)");
  c.cas_max_mps = units::kt_to_mps(v);
  c.mach_max.reset();
}

Route parse_route(std::string_view text, const nav::NavDatabase& db, CourseReference courses) {
  std::string norm(text);
  for (char& c : norm)
    if (c == '\t' || c == '\r' || c == '\n') c = ' ';
  Route r;
  int n = 0;
  for (const std::string_view tok : split(norm, ' ', true)) {
    ++n;
    if (tok == "DCT") continue;
    const auto where = [&](const std::string& field, const std::string& why) {
      return Error("route: token " + std::to_string(n) + " '" + std::string(tok) + "': " + field +
                   ": " + why);
    };
    const std::vector<std::string_view> opts = split(tok, ':', false);
    const std::vector<std::string_view> parts = split(opts[0], '/', false);
    // The fix: the longest "/"-joined prefix the nav database knows (AIRPORT/RWY has a "/").
    std::size_t k = parts.size();
    std::optional<Waypoint> w;
    for (; k >= 1 && !w; --k) {
      const std::string_view id = opts[0].substr(0, static_cast<std::size_t>(
                                                        parts[k - 1].data() + parts[k - 1].size() -
                                                        opts[0].data()));
      w = lookup_waypoint(id, db);
      if (w) break;
    }
    if (!w) throw where("waypoint", "'" + std::string(parts[0]) + "' is not in the nav database");
    Waypoint wp = *w;
    // Restrictions: alt [/ alt] [/ speed].
    std::vector<std::string_view> rest(parts.begin() + static_cast<std::ptrdiff_t>(k),
                                       parts.end());
    try {
      std::string_view alt_lo, alt_hi, spd;
      switch (rest.size()) {
        case 0:
          break;
        case 1:
          if (rest[0].empty()) throw Error("empty restriction after '/'");
          alt_lo = rest[0];
          break;
        case 2:
          alt_lo = rest[0];
          if (looks_like_upper_altitude(rest[1])) {
            alt_hi = rest[1];
            if (alt_lo.empty()) throw Error("an altitude window needs its lower limit");
          } else {
            spd = rest[1];
            if (spd.empty()) throw Error("empty speed after '/'");
          }
          break;
        case 3:
          alt_lo = rest[0];
          alt_hi = rest[1];
          spd = rest[2];
          if (alt_lo.empty() || alt_hi.empty() || spd.empty())
            throw Error("alt/alt/speed with an empty part");
          break;
        default:
          throw Error("more than alt/alt/speed after the fix");
      }
      if (!alt_lo.empty()) set_altitudes(alt_lo, alt_hi, wp.constraints);
      if (!spd.empty()) parse_speed_restriction(spd, wp.constraints);
    } catch (const Error& e) {
      throw where("restriction", e.what());
    }
    Leg leg;
    leg.type = r.empty() ? LegType::IF : LegType::TF;
    bool typed = false, initial_fix = false;
    for (std::size_t i = 1; i < opts.size(); ++i) {
      std::string_view o = opts[i];
      auto set_type = [&](LegType t) {
        if (typed) throw where("option", "two leg types on one fix");
        typed = true;
        leg.type = t;
      };
      if (o == "FO") {
        wp.fly_over = true;
        continue;
      }
      if (o == "IF") {
        if (!r.empty()) throw where("option", "IF (initial-fix capture) is for the first fix");
        initial_fix = true;
        continue;
      }
      if (o == "DF") {
        set_type(LegType::DF);
        continue;
      }
      if (o.size() >= 2 && o.substr(0, 2) == "CF") {
        set_type(LegType::CF);
        try {
          leg.course_rad = parse_course_deg(o.substr(2), "CF course");
          if (courses == CourseReference::magnetic)
            leg.course_rad = nav::magnetic_to_true_rad(
                leg.course_rad, nav::variation_at(db, wp.pos).value_or(0.0));
        } catch (const Error& e) {
          throw where("option", e.what());
        }
        continue;
      }
      if (o.size() >= 2 && o.substr(0, 2) == "RF") {
        set_type(LegType::RF);
        if (o.size() < 5 || (o[2] != 'L' && o[2] != 'R') || o[3] != '@')
          throw where("option", "'" + std::string(o) + "' is not RFL@centre or RFR@centre");
        leg.turn = o[2] == 'R' ? 1 : -1;
        const auto ctr = lookup_waypoint(o.substr(4), db);
        if (!ctr)
          throw where("option", "RF centre '" + std::string(o.substr(4)) +
                                    "' is not in the nav database");
        leg.center = ctr->pos;
        continue;
      }
      if (o.size() >= 2 && o.substr(0, 2) == "HM") {
        set_type(LegType::HM);
        leg.course_rad = std::nan("");
        leg.turn = 1;
        std::string_view args = o.substr(2);
        if (args.empty()) continue;
        if (args[0] != '=') throw where("option", "'" + std::string(o) + "': HM[=course,L|R,leg]");
        // ',' as in files, or ';' (the control socket splits arguments at commas).
        const char sep = args.find(';') != std::string_view::npos ? ';' : ',';
        const std::vector<std::string_view> f = split(args.substr(1), sep, false);
        try {
          if (f.size() > 3) throw Error("more than course,turn,leg");
          if (!f[0].empty()) {
            leg.course_rad = parse_course_deg(f[0], "HM inbound course");
            if (courses == CourseReference::magnetic)
              leg.course_rad = nav::magnetic_to_true_rad(
                  leg.course_rad, nav::variation_at(db, wp.pos).value_or(0.0));
          }
          if (f.size() >= 2) {
            if (f[1] != "L" && f[1] != "R")
              throw Error("HM turn '" + std::string(f[1]) + "' is not L or R");
            leg.turn = f[1] == "R" ? 1 : -1;
          }
          if (f.size() == 3) {
            std::string_view lg = f[2];
            double v = 0;
            if (lg.size() > 2 && lg.substr(lg.size() - 2) == "NM") {
              if (!number(lg.substr(0, lg.size() - 2), v) || !(v > 0 && v <= 50))
                throw Error("HM leg '" + std::string(lg) + "' is not a distance in (0, 50] NM");
              leg.hold_leg_distance_m = units::nm_to_m(v);
            } else {
              if (!number(lg, v) || !(v > 0 && v <= 10))
                throw Error("HM leg '" + std::string(lg) +
                            "' is not minutes in (0, 10] (1.5) or a distance (5NM)");
              leg.hold_leg_time_s = 60 * v;
            }
          }
        } catch (const Error& e) {
          throw where("option", e.what());
        }
        continue;
      }
      // The older option forms: S<kt>, A<ft>[+-], FL<nnn>[+-].
      double v = 0;
      if (o.size() > 1 && o[0] == 'S') {
        if (!number(o.substr(1), v) || v <= 0 || v > 700)
          throw where("speed", "'" + std::string(o) + "' is not S<knots> in (0, 700]");
        wp.constraints.cas_max_mps = units::kt_to_mps(v);
        wp.constraints.mach_max.reset();
        continue;
      }
      const bool fl = o.size() > 2 && o.substr(0, 2) == "FL";
      if (fl || (o.size() > 1 && o[0] == 'A')) {
        AltitudeConstraint kind = AltitudeConstraint::at;
        std::string_view num = o.substr(fl ? 2 : 1);
        if (!num.empty() && (num.back() == '+' || num.back() == '-')) {
          kind =
              num.back() == '+' ? AltitudeConstraint::at_or_above : AltitudeConstraint::at_or_below;
          num.remove_suffix(1);
        }
        if (!number(num, v) || v < (fl ? 0 : kMinFt) || v > (fl ? kMaxFl : kMaxFt))
          throw where("altitude", "'" + std::string(o) + "' is not A<feet>[+-] or FL<level>[+-]");
        wp.constraints.altitude = kind;
        wp.constraints.alt_m = fl ? units::fl_to_m(v) : units::ft_to_m(v);
        wp.constraints.flight_level = fl;
        continue;
      }
      throw where("option", "unknown option '" + std::string(o) +
                                "' (FO, IF, DF, CFddd, RFL@ctr / RFR@ctr, HM[=crs,L|R,leg], "
                                "A<ft>[+-], FL<nnn>[+-], S<kt>)");
    }
    if (leg.type == LegType::TF && r.empty()) leg.type = LegType::IF;
    if (leg.type == LegType::RF && r.empty())
      throw where("option", "an RF leg needs a previous fix (its arc starts there)");
    leg.fix = wp;
    try {
      r.append(std::move(leg));
    } catch (const Error& e) {
      throw where("leg", e.what());
    }
    if (initial_fix) r.set_initial_fix_capture(true);
  }
  if (r.empty()) throw Error("route: no waypoint in '" + std::string(text) + "'");
  return r;
}

}  // namespace tgf::guidance
