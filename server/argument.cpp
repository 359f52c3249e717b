#include "server/argument.h"

#include <fmt/format.h>
#include <cctype>
#include <charconv>
#include <cmath>

#include "adm/guidance/lateral/route_text.h"
#include "core/error.h"
#include "core/units.h"

namespace tgf::server {

namespace {

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string quoted(std::string_view s) {
  return fmt::format("'{}'", s);
}

/// A plain decimal number: optional sign, digits, optional fraction. No exponent, inf or nan.
bool parse_number(std::string_view s, double& out) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  bool digit = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digit = true;
    } else if (!(c == '.' || (c == '-' && i == 0))) {
      return false;
    }
  }
  if (!digit) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && end == s.data() + s.size() && std::isfinite(out);
}

/// A number within [lo, hi], with a message naming the range and unit on failure.
bool number_in(std::string_view text, double lo, double hi, std::string_view unit, double& out,
               std::string& why) {
  if (!parse_number(text, out)) {
    why = quoted(text) + " is not a number";
    return false;
  }
  if (!(out >= lo && out <= hi)) {
    why = fmt::format("{} is out of range [{}, {}] {}", quoted(text), lo, hi, unit);
    return false;
  }
  return true;
}

bool name_arg(std::string_view text, std::size_t max_chars, bool first_letter, bool underscore,
              std::string_view what, ArgValue& out, std::string& why) {
  const std::string u = upper(text);
  if (u.size() > max_chars) {
    why = fmt::format("{} is longer than {} characters", quoted(text), max_chars);
    return false;
  }
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto c = static_cast<unsigned char>(u[i]);
    const bool ok = std::isupper(c) || (std::isdigit(c) && !(first_letter && i == 0)) ||
                    (underscore && c == '_' && i > 0);
    if (!ok) {
      why = fmt::format(
          "{} is not a valid {} ({})", quoted(text), what,
          first_letter ? "a letter, then letters and digits" : "letters, digits and '_'");
      return false;
    }
  }
  out = u;
  return true;
}

/// Latitude or longitude in degrees: signed decimal, or unsigned with a hemisphere letter in
/// front or behind, as decimal degrees, DDMM(.m) or DDMMSS(.s) (see argument.h).
bool coordinate_deg(std::string_view text, bool is_lat, double& deg, std::string& why) {
  const std::string u = upper(text);
  std::string_view body = u;
  char hemi = 0;
  auto is_hemi = [](char c) { return c == 'N' || c == 'S' || c == 'E' || c == 'W'; };
  if (!body.empty() && is_hemi(body.front())) {
    hemi = body.front();
    body.remove_prefix(1);
  } else if (!body.empty() && is_hemi(body.back())) {
    hemi = body.back();
    body.remove_suffix(1);
  }
  const double limit = is_lat ? 90.0 : 180.0;
  const std::string_view unit = "degrees";
  if (hemi == 0) return number_in(text, -limit, limit, unit, deg, why);

  if ((is_lat && (hemi == 'E' || hemi == 'W')) || (!is_lat && (hemi == 'N' || hemi == 'S'))) {
    why = fmt::format("{}: hemisphere {} does not fit a {}", quoted(text), hemi,
                      is_lat ? "latitude" : "longitude");
    return false;
  }
  double value = 0.0;
  if (body.empty() || body.front() == '-' || body.front() == '+' || !parse_number(body, value)) {
    why = quoted(text) + " is not a coordinate (e.g. N52.3, 5218N, 521830N, W074.5, 0743015W)";
    return false;
  }
  const std::size_t int_digits = std::min(body.find('.'), body.size());
  const std::size_t deg_digits = is_lat ? 2 : 3;
  double minutes = 0.0, seconds = 0.0;
  if (int_digits <= 3) {
    deg = value;
  } else if (int_digits == deg_digits + 2) {  // DDMM(.m)
    deg = std::floor(value / 100.0);
    minutes = value - deg * 100.0;
  } else if (int_digits == deg_digits + 4) {  // DDMMSS(.s)
    deg = std::floor(value / 10000.0);
    minutes = std::floor((value - deg * 10000.0) / 100.0);
    seconds = value - deg * 10000.0 - minutes * 100.0;
  } else {
    why = fmt::format("{}: {} digits before the point fit no form ({})", quoted(text), int_digits,
                      is_lat ? "1-3 degrees, 4 DDMM, 6 DDMMSS" : "1-3 degrees, 5 DDDMM, 7 DDDMMSS");
    return false;
  }
  if (minutes >= 60.0 || seconds >= 60.0) {
    why = quoted(text) + ": minutes and seconds must be below 60";
    return false;
  }
  deg += minutes / 60.0 + seconds / 3600.0;
  if (deg > limit) {
    why = fmt::format("{} is out of range [0, {}] degrees", quoted(text), limit);
    return false;
  }
  if (hemi == 'S' || hemi == 'W') deg = -deg;
  return true;
}

bool altitude_m(std::string_view text, double& alt_m, std::string& why) {
  const std::string u = upper(text);
  std::string_view s = u;
  double v = 0.0;
  if (s.starts_with("FL") || s.starts_with("F")) {
    s.remove_prefix(s.starts_with("FL") ? 2 : 1);
    if (!parse_number(s, v)) {
      why = quoted(text) + " is not a flight level (e.g. FL240)";
      return false;
    }
    const double max_fl = kLimits.max_alt_ft / 100.0;
    if (!(v >= 0.0 && v <= max_fl)) {
      why = fmt::format("{} is out of range [FL0, FL{}]", quoted(text), max_fl);
      return false;
    }
    alt_m = units::fl_to_m(v);
    return true;
  }
  if (!parse_number(s, v)) {
    why = quoted(text) + " is not an altitude (feet, or FLnnn)";
    return false;
  }
  if (!number_in(s, kLimits.min_alt_ft, kLimits.max_alt_ft, "ft", v, why)) return false;
  alt_m = units::ft_to_m(v);
  return true;
}

bool speed(std::string_view text, SpeedTarget& out, std::string& why) {
  const std::string u = upper(text);
  std::string_view s = u;
  double v = 0.0;
  const bool mach_prefix = s.starts_with("M");
  if (mach_prefix) s.remove_prefix(1);
  if (!parse_number(s, v) || s.front() == '-') {
    why = quoted(text) + " is not a speed (knots CAS, or Mach as M0.78)";
    return false;
  }
  // M78 means Mach 0.78 (controller habit); a bare number below 1 is Mach (BlueSky habit).
  if (mach_prefix && s.find('.') == std::string_view::npos && s.size() == 2) v /= 100.0;
  if (mach_prefix || v < 1.0) {
    if (!(v >= kLimits.min_mach && v <= kLimits.max_mach)) {
      why = fmt::format("{} is out of range [M{:.2f}, M{:.2f}]", quoted(text), kLimits.min_mach,
                        kLimits.max_mach);
      return false;
    }
    out = SpeedTarget::mach(v);
    return true;
  }
  if (!(v >= kLimits.min_cas_kt && v <= kLimits.max_cas_kt)) {
    why = fmt::format("{} is out of range [{}, {}] kt", quoted(text), kLimits.min_cas_kt,
                      kLimits.max_cas_kt);
    return false;
  }
  out = SpeedTarget::cas_mps(units::kt_to_mps(v));
  return true;
}

bool alt_restriction(std::string_view text, AltitudeRestrictionArg& out, std::string& why) {
  double h = 0.0;
  std::string plain_why;
  if (altitude_m(text, h, plain_why)) {  // 5000, FL100, F100: at
    out = {AltitudeRestrictionArg::Kind::at, h, h, upper(text).starts_with("F")};
    return true;
  }
  guidance::Constraints c;
  try {
    guidance::parse_altitude_restriction(upper(text), c);
  } catch (const Error& e) {
    why = quoted(text) + " is not a crossing altitude (5000, A5000 or 5000+, B5000 or 5000-, " +
          "FL100/FL140): " + e.what();
    return false;
  }
  using K = AltitudeRestrictionArg::Kind;
  switch (c.altitude) {
    case guidance::AltitudeConstraint::none:
      why = quoted(text) + " is not a crossing altitude";
      return false;
    case guidance::AltitudeConstraint::at:
      out = {K::at, c.alt_m, c.alt_m, c.flight_level};
      break;
    case guidance::AltitudeConstraint::at_or_above:
      out = {K::at_or_above, c.alt_m, 0.0, c.flight_level};
      break;
    case guidance::AltitudeConstraint::at_or_below:
      out = {K::at_or_below, 0.0, c.alt_m, c.flight_level};
      break;
    case guidance::AltitudeConstraint::window:
      out = {K::window, c.alt_m, c.alt_upper_m, c.flight_level};
      break;
  }
  const double lo = units::ft_to_m(kLimits.min_alt_ft), hi = units::ft_to_m(kLimits.max_alt_ft);
  for (double v : {out.lo_m, out.hi_m}) {
    if (v != 0.0 && !(v >= lo && v <= hi)) {
      why = fmt::format("{} is out of range [{}, {}] ft", quoted(text), kLimits.min_alt_ft,
                        kLimits.max_alt_ft);
      return false;
    }
  }
  return true;
}

bool speed_command(std::string_view text, SpeedTarget& out, std::string& why) {
  const std::string u = upper(text);
  if (u == "SCHED") {
    out = SpeedTarget::schedule();
    return true;
  }
  const auto slash = u.find('/');
  if (slash == std::string::npos) return speed(text, out, why);
  SpeedTarget cas, mach;
  if (!speed(u.substr(0, slash), cas, why) || !speed(u.substr(slash + 1), mach, why)) {
    why += " (a CAS/Mach pair is 280/M.78)";
    return false;
  }
  if (cas.is_mach() || !mach.is_mach()) {
    why = quoted(text) + " is not a CAS/Mach pair (kt CAS first, then the Mach: 280/M.78)";
    return false;
  }
  out = SpeedTarget::cas_mach(cas.value, mach.value);
  return true;
}

bool route_token(std::string_view text, ArgValue& out, std::string& why) {
  const std::string u = upper(text);
  if (u.size() > kLimits.max_route_token_chars) {
    why = fmt::format("{} is longer than {} characters", quoted(text),
                      kLimits.max_route_token_chars);
    return false;
  }
  for (const char ch : u) {
    const auto c = static_cast<unsigned char>(ch);
    if (!(std::isupper(c) || std::isdigit(c) || std::string_view("_/:.+-=@;").find(ch) !=
                                                    std::string_view::npos)) {
      why = quoted(text) + " is not a route token (a waypoint with /restrictions and :options, "
                           "e.g. JFK090020/A5000/210)";
      return false;
    }
  }
  if (!std::isupper(static_cast<unsigned char>(u[0])) &&
      !std::isdigit(static_cast<unsigned char>(u[0]))) {
    why = quoted(text) + " does not start with a waypoint name";
    return false;
  }
  out = u;
  return true;
}

bool heading_rad(std::string_view text, double& out, std::string& why) {
  double deg = 0.0;
  if (!number_in(text, 0.0, 360.0, "degrees", deg, why)) return false;
  out = units::wrap_2pi(units::deg_to_rad(deg));
  return true;
}

}  // namespace

std::string_view to_string(ArgType type) {
  switch (type) {
    case ArgType::callsign:
      return "callsign";
    case ArgType::aircraft_type:
      return "type";
    case ArgType::waypoint:
      return "wpt";
    case ArgType::latitude:
      return "lat";
    case ArgType::longitude:
      return "lon";
    case ArgType::heading:
      return "hdg";
    case ArgType::altitude:
      return "alt";
    case ArgType::wind_altitude:
      return "alt|*";
    case ArgType::speed:
      return "spd";
    case ArgType::vertical_speed:
      return "vs_fpm";
    case ArgType::climb_rate:
      return "rate_fpm";
    case ArgType::turn:
      return "L|R";
    case ArgType::squawk:
      return "code";
    case ArgType::wind_direction:
      return "dir";
    case ArgType::wind_speed:
      return "spd_kt";
    case ArgType::rate:
      return "x";
    case ArgType::verb:
      return "verb";
    case ArgType::format:
      return "TEXT|JSON";
    case ArgType::token:
      return "token";
    case ArgType::alt_restriction:
      return "alt";
    case ArgType::speed_command:
      return "spd";
    case ArgType::route_token:
      return "wpt";
    case ArgType::on_off:
      return "ON|OFF";
    case ArgType::distance:
      return "dist_nm";
  }
  return "?";
}

bool parse_argument(ArgType type, std::string_view text, ArgValue& out, std::string& why) {
  double v = 0.0;
  switch (type) {
    case ArgType::callsign:
      return name_arg(text, kLimits.max_callsign_chars, true, false, "callsign", out, why);
    case ArgType::aircraft_type:
      return name_arg(text, kLimits.max_type_chars, false, true, "aircraft type", out, why);
    case ArgType::waypoint:
      // A runway threshold of the nav data is "AIRPORT/RWY" (KJFK/04L): two names, one '/'.
      if (const auto slash = text.find('/'); slash != std::string_view::npos &&
                                             text.find('/', slash + 1) == std::string_view::npos &&
                                             slash > 0 && slash + 1 < text.size()) {
        ArgValue a, r;
        if (!name_arg(text.substr(0, slash), kLimits.max_waypoint_chars, false, true,
                      "airport name", a, why) ||
            !name_arg(text.substr(slash + 1), kLimits.max_waypoint_chars, false, true,
                      "runway name", r, why))
          return false;
        out = std::get<std::string>(a) + "/" + std::get<std::string>(r);
        return true;
      }
      return name_arg(text, kLimits.max_waypoint_chars, false, true, "waypoint name", out, why);
    case ArgType::verb:
      return name_arg(text, 16, true, false, "command name", out, why);
    case ArgType::latitude:
    case ArgType::longitude:
      if (!coordinate_deg(text, type == ArgType::latitude, v, why)) return false;
      out = units::deg_to_rad(v);
      return true;
    case ArgType::heading:
    case ArgType::wind_direction:
      if (!heading_rad(text, v, why)) return false;
      out = v;
      return true;
    case ArgType::wind_altitude:
      if (text == "*") {
        out = AllAltitudes{};
        return true;
      }
      [[fallthrough]];
    case ArgType::altitude:
      if (!altitude_m(text, v, why)) return false;
      out = v;
      return true;
    case ArgType::speed: {
      SpeedTarget s;
      if (!speed(text, s, why)) return false;
      out = s;
      return true;
    }
    case ArgType::vertical_speed:
      if (!number_in(text, -kLimits.max_vs_fpm, kLimits.max_vs_fpm, "ft/min", v, why)) return false;
      out = units::fpm_to_mps(v);
      return true;
    case ArgType::climb_rate:
      if (!number_in(text, -kLimits.max_vs_fpm, kLimits.max_vs_fpm, "ft/min", v, why)) return false;
      if (std::abs(v) < kLimits.min_climb_fpm) {
        why = fmt::format("{}: a climb or descent rate must be at least {} ft/min", quoted(text),
                          kLimits.min_climb_fpm);
        return false;
      }
      out = units::fpm_to_mps(std::abs(v));
      return true;
    case ArgType::turn: {
      if (const auto turn = from_string<TurnDirection>(upper(text))) {
        out = *turn;
        return true;
      }
      why = quoted(text) + " is not a turn direction (" + kTurnDirectionNames.allowed() + ")";
      return false;
    }
    case ArgType::squawk: {
      std::uint16_t code = 0;
      bool ok = text.size() == 4;
      for (char c : text) {
        ok = ok && c >= '0' && c <= '7';
        code = static_cast<std::uint16_t>(code * 8 + (c - '0'));
      }
      if (!ok) {
        why = quoted(text) + " is not a squawk code (four digits 0-7)";
        return false;
      }
      out = code;
      return true;
    }
    case ArgType::wind_speed:
      if (!number_in(text, 0.0, kLimits.max_wind_kt, "kt", v, why)) return false;
      out = units::kt_to_mps(v);
      return true;
    case ArgType::rate:
      if (parse_number(text, v) && v == 0.0) {
        why = "'0' is not a rate (use PAUSE to stop the clock)";
        return false;
      }
      if (!number_in(text, kLimits.min_rate, kLimits.max_rate, "x real time", v, why)) {
        return false;
      }
      out = v;
      return true;
    case ArgType::on_off: {
      if (const auto sw = from_string<Switch>(upper(text))) {
        out = *sw;
        return true;
      }
      why = quoted(text) + " is not a switch (" + kSwitchNames.allowed() + ")";
      return false;
    }
    case ArgType::distance:
      if (!number_in(text, 0.0, kLimits.max_distance_nm, "nm", v, why)) return false;
      if (v <= 0.0) {
        why = quoted(text) + " is not a distance (more than 0 nm)";
        return false;
      }
      out = units::nm_to_m(v);
      return true;
    case ArgType::format: {
      if (const auto format = from_string<ReplyFormat>(upper(text))) {
        out = *format;
        return true;
      }
      why = quoted(text) + " is not a format (" + kReplyFormatNames.allowed() + ")";
      return false;
    }
    case ArgType::token:
      if (text.size() > kLimits.max_token_chars) {
        why = fmt::format("token is longer than {} characters", kLimits.max_token_chars);
        return false;
      }
      out = std::string(text);
      return true;
    case ArgType::alt_restriction: {
      AltitudeRestrictionArg a;
      if (!alt_restriction(text, a, why)) return false;
      out = a;
      return true;
    }
    case ArgType::speed_command: {
      SpeedTarget s;
      if (!speed_command(text, s, why)) return false;
      out = s;
      return true;
    }
    case ArgType::route_token:
      return route_token(text, out, why);
  }
  why = "unknown argument type";
  return false;
}

}  // namespace tgf::server
