#include "server/command_text.h"

#include <fmt/format.h>

#include "core/units.h"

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

std::string deg(double rad) {
  return number(units::rad_to_deg(rad), 10);
}
std::string ft(double m) {
  return number(units::m_to_ft(m), 6);
}
std::string fpm(double mps) {
  return number(units::mps_to_fpm(mps), 6);
}
std::string speed(const SpeedTarget& s) {
  return s.is_mach() ? fmt::format("M{}", number(s.value, 10))
                     : number(units::mps_to_kt(s.value), 6);
}

struct Writer {
  std::string operator()(const CreateAircraft& c) const {
    return fmt::format("CRE {} {} {} {} {} {} {}", c.callsign, c.type, deg(c.lat_rad),
                       deg(c.lon_rad), deg(c.hdg_rad), ft(c.alt_m), speed(c.speed));
  }
  std::string operator()(const DeleteAircraft& c) const {
    return fmt::format("DEL {}", c.callsign);
  }
  std::string operator()(const QueryPosition& c) const { return fmt::format("POS {}", c.callsign); }
  std::string operator()(const SetHeading& c) const {
    const char* turn = c.turn == TurnDirection::left    ? " L"
                       : c.turn == TurnDirection::right ? " R"
                                                        : "";
    return fmt::format("HDG {} {}{}", c.callsign, deg(c.hdg_rad), turn);
  }
  std::string operator()(const SetAltitude& c) const {
    std::string s = fmt::format("ALT {} {}", c.callsign, ft(c.alt_m));
    if (c.rate_mps) s += fmt::format(" {}", fpm(*c.rate_mps));
    return s;
  }
  std::string operator()(const SetSpeed& c) const {
    return fmt::format("SPD {} {}", c.callsign, speed(c.speed));
  }
  std::string operator()(const SetVerticalSpeed& c) const {
    return fmt::format("VS {} {}", c.callsign, fpm(c.vs_mps));
  }
  std::string operator()(const SetSquawk& c) const {
    return fmt::format("SQUAWK {} {:04o}", c.callsign, c.code);
  }
  std::string operator()(const Ident& c) const { return fmt::format("IDENT {}", c.callsign); }
  std::string operator()(const DefineWaypoint& c) const {
    return fmt::format("DEFWPT {} {} {}", c.name, deg(c.lat_rad), deg(c.lon_rad));
  }
  std::string operator()(const AddWaypoint& c) const {
    std::string s = fmt::format("ADDWPT {},{}", c.callsign, c.waypoint);
    if (c.alt_m || c.speed) s += fmt::format(",{}", c.alt_m ? ft(*c.alt_m) : std::string{});
    if (c.speed) s += fmt::format(",{}", speed(*c.speed));
    return s;
  }
  std::string operator()(const AssignRoute& c) const {
    std::string s = fmt::format("ROUTE {}", c.callsign);
    for (const std::string& w : c.waypoints) s += fmt::format(" {}", w);
    return s;
  }
  std::string operator()(const DirectTo& c) const {
    return fmt::format("DIRECT {} {}", c.callsign, c.waypoint);
  }
  std::string operator()(const CaptureRoute& c) const {
    return fmt::format("CAPTURE {}", c.callsign);
  }
  std::string operator()(const InterceptRoute& c) const {
    return fmt::format("INTERCEPT {}", c.callsign);
  }
  std::string operator()(const FlyIls& c) const {
    return fmt::format("ILS {} {}", c.callsign, c.runway);
  }
  std::string operator()(const HoldAtFix& c) const {
    std::string s = fmt::format("HOLD {},{}", c.callsign, c.fix);
    const char* turn = !c.turn ? "" : *c.turn == TurnDirection::left ? "L" : "R";
    if (c.inbound_rad || c.turn || c.leg)
      s += fmt::format(",{}", c.inbound_rad ? deg(*c.inbound_rad) : std::string{});
    if (c.turn || c.leg) s += fmt::format(",{}", turn);
    if (c.leg) s += fmt::format(",{}", *c.leg);
    return s;
  }
  std::string operator()(const SetWind& c) const {
    return fmt::format("WIND {} {} {} {} {}", deg(c.lat_rad), deg(c.lon_rad),
                       c.alt_m ? ft(*c.alt_m) : std::string("*"), deg(c.from_rad),
                       number(units::mps_to_kt(c.speed_mps), 6));
  }
  std::string operator()(const Pause&) const { return "PAUSE"; }
  std::string operator()(const Resume&) const { return "OP"; }
  std::string operator()(const SetRate& c) const {
    return fmt::format("RATE {}", number(c.factor, 6));
  }
  std::string operator()(const ListAircraft&) const { return "LIST"; }
  std::string operator()(const QueryStatus&) const { return "STATUS"; }
  std::string operator()(const Help& c) const {
    return c.verb.empty() ? std::string("HELP") : fmt::format("HELP {}", c.verb);
  }
  std::string operator()(const SetFormat& c) const {
    return c.format == ReplyFormat::json ? "FORMAT JSON" : "FORMAT TEXT";
  }
  std::string operator()(const Authenticate& c) const { return fmt::format("AUTH {}", c.token); }
  std::string operator()(const Quit&) const { return "QUIT"; }
};

}  // namespace

std::string to_text(const Command& command) {
  return std::visit(Writer{}, command);
}

}  // namespace tgf::server
