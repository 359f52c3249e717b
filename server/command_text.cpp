#include "server/command_text.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "core/units.h"
#include "server/command_spec.h"

namespace tgf::server {

namespace {

/// Fixed-point with `decimals`, trailing zeros (and a bare point) removed: "52.3", "90", "-0.5".
std::string number(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? std::string(1, '0') : s;
}

template <class T>
const T* as(const ArgValue& v) {
  return std::get_if<T>(&v);
}

std::string real(const ArgValue& v, double (*to_unit)(double), int decimals) {
  const double* x = as<double>(v);
  return x ? number(to_unit(*x), decimals) : std::string{};
}

double same(double x) {
  return x;
}

std::string speed(const SpeedTarget& s) {
  switch (s.kind) {
    case SpeedTarget::Kind::mach:
      return fmt::format("M{}", number(s.value, 10));
    case SpeedTarget::Kind::cas_mach:
      return fmt::format("{}/M{}", number(units::mps_to_kt(s.value), 6), number(s.pair_mach, 10));
    case SpeedTarget::Kind::schedule:
      return "SCHED";
    case SpeedTarget::Kind::cas:
      break;
  }
  return number(units::mps_to_kt(s.value), 6);
}

// Whole feet or flight levels, as the restriction grammar reads them.
std::string restriction(const AltitudeRestrictionArg& a) {
  const auto one = [&a](double m) {
    return a.flight_level ? fmt::format("FL{:.0f}", units::m_to_ft(m) / 100.0)
                          : fmt::format("{:.0f}", units::m_to_ft(m));
  };
  switch (a.kind) {
    case AltitudeRestrictionArg::Kind::at_or_above:
      return "A" + one(a.lo_m);
    case AltitudeRestrictionArg::Kind::at_or_below:
      return "B" + one(a.hi_m);
    case AltitudeRestrictionArg::Kind::window:
      return one(a.lo_m) + "/" + one(a.hi_m);
    case AltitudeRestrictionArg::Kind::at:
      break;
  }
  return one(a.lo_m);
}

}  // namespace

std::string format_argument(ArgType type, const ArgValue& value) {
  switch (type) {
    case ArgType::callsign:
    case ArgType::aircraft_type:
    case ArgType::waypoint:
    case ArgType::verb:
    case ArgType::token:
    case ArgType::route_token: {
      const std::string* s = as<std::string>(value);
      return s ? *s : std::string{};
    }
    case ArgType::latitude:
    case ArgType::longitude:
    case ArgType::heading:
    case ArgType::wind_direction:
      return real(value, units::rad_to_deg, 10);
    case ArgType::altitude:
      return real(value, units::m_to_ft, 6);
    case ArgType::wind_altitude:
      return as<double>(value) ? real(value, units::m_to_ft, 6) : std::string("*");
    case ArgType::vertical_speed:
    case ArgType::climb_rate:
      return real(value, units::mps_to_fpm, 6);
    case ArgType::wind_speed:
      return real(value, units::mps_to_kt, 6);
    case ArgType::rate:
      return real(value, same, 6);
    case ArgType::speed:
    case ArgType::speed_command: {
      const SpeedTarget* s = as<SpeedTarget>(value);
      return s ? speed(*s) : std::string{};
    }
    case ArgType::alt_restriction: {
      const AltitudeRestrictionArg* a = as<AltitudeRestrictionArg>(value);
      return a ? restriction(*a) : std::string{};
    }
    case ArgType::turn: {
      const TurnDirection* t = as<TurnDirection>(value);
      if (!t) return {};
      return *t == TurnDirection::shortest ? std::string{}
                                           : std::string(kTurnDirectionNames.name(*t));
    }
    case ArgType::squawk: {
      const std::uint16_t* code = as<std::uint16_t>(value);
      return code ? fmt::format("{:04o}", *code) : std::string{};
    }
    case ArgType::format: {
      const ReplyFormat* f = as<ReplyFormat>(value);
      if (!f) return {};
      return std::string(kReplyFormatNames.name(*f));
    }
    case ArgType::on_off: {
      const Switch* sw = as<Switch>(value);
      return sw ? std::string(kSwitchNames.name(*sw)) : std::string{};
    }
    case ArgType::distance:
      return real(value, units::m_to_nm, 6);
  }
  return {};
}

std::string to_text(const Command& command) {
  const CommandSpec& spec = spec_of(command);
  const Command blank = spec.make();
  std::vector<std::string> tokens;
  std::vector<ArgValue> values, defaults;
  for (const ArgSpec& arg : spec.args) {
    values.clear();
    arg.extract(command, values);
    if (arg.repeats) {
      for (const ArgValue& v : values) tokens.push_back(format_argument(arg.type, v));
      continue;
    }
    if (arg.optional) {
      defaults.clear();
      arg.extract(blank, defaults);
      if (values.front() == defaults.front()) {
        tokens.emplace_back();
        continue;
      }
    }
    tokens.push_back(format_argument(arg.type, values.front()));
  }
  while (!tokens.empty() && tokens.back().empty()) tokens.pop_back();
  const bool gap =
      std::any_of(tokens.begin(), tokens.end(), [](const std::string& t) { return t.empty(); });
  std::string line(spec.verb);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    line += (i == 0 || !gap) ? ' ' : ',';
    line += tokens[i];
  }
  return line;
}

}  // namespace tgf::server
