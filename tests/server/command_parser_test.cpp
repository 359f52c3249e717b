// Command parser: every verb's good path (values in SI from the unit definitions), the
// separators and orders it accepts, and each class of error.
#include "server/command_parser.h"

#include <gtest/gtest.h>

#include <numbers>

namespace tgf::server {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;
constexpr double kKt = 1852.0 / 3600.0;
constexpr double kFpm = 0.3048 / 60.0;
constexpr double kTol = 1e-9;

template <class T>
T parse_as(std::string_view line) {
  ParseResult r = parse_command(line);
  if (auto* e = std::get_if<ParseError>(&r)) {
    ADD_FAILURE() << line << " -> " << to_string(e->code) << " " << e->message;
    return T{};
  }
  const Command& c = std::get<Command>(r);
  if (!std::holds_alternative<T>(c)) {
    ADD_FAILURE() << line << " parsed to alternative " << c.index();
    return T{};
  }
  return std::get<T>(c);
}

ParseError error_of(std::string_view line) {
  ParseResult r = parse_command(line);
  if (!std::holds_alternative<ParseError>(r)) {
    ADD_FAILURE() << line << " was accepted";
    return {};
  }
  return std::get<ParseError>(r);
}

TEST(CommandParser, Create) {
  const auto c = parse_as<CreateAircraft>("CRE klm123 A320 52.3 4.76 90 FL240 280");
  EXPECT_EQ(c.callsign, "KLM123");
  EXPECT_EQ(c.type, "A320");
  EXPECT_NEAR(c.lat_rad, 52.3 * kDeg, kTol);
  EXPECT_NEAR(c.lon_rad, 4.76 * kDeg, kTol);
  EXPECT_NEAR(c.hdg_rad, 90 * kDeg, kTol);
  EXPECT_NEAR(c.alt_m, 24000 * kFt, kTol);
  EXPECT_NEAR(c.speed.value, 280 * kKt, kTol);
  EXPECT_FALSE(c.speed.is_mach());
  const auto m = parse_as<CreateAircraft>("cre BAW1,B744,N51.47,W000.45,270,35000,M0.84");
  EXPECT_NEAR(m.lon_rad, -0.45 * kDeg, kTol);
  EXPECT_NEAR(m.alt_m, 35000 * kFt, kTol);
  EXPECT_EQ(m.speed, SpeedTarget::mach(0.84));
}

TEST(CommandParser, DeletePosListStatus) {
  EXPECT_EQ(parse_as<DeleteAircraft>("DEL KLM123").callsign, "KLM123");
  EXPECT_EQ(parse_as<DeleteAircraft>("delete klm123").callsign, "KLM123");
  EXPECT_EQ(parse_as<QueryPosition>("POS KLM123").callsign, "KLM123");
  parse_as<ListAircraft>("LIST");
  parse_as<QueryStatus>("status");
}

TEST(CommandParser, Heading) {
  const auto h = parse_as<SetHeading>("HDG KLM123 270");
  EXPECT_NEAR(h.hdg_rad, 270 * kDeg, kTol);
  EXPECT_EQ(h.turn, TurnDirection::shortest);
  EXPECT_EQ(parse_as<SetHeading>("HEADING KLM123 270 L").turn, TurnDirection::left);
  EXPECT_EQ(parse_as<SetHeading>("turn KLM123 010 right").turn, TurnDirection::right);
  EXPECT_NEAR(parse_as<SetHeading>("HDG KLM123 360").hdg_rad, 0.0, kTol);
}

TEST(CommandParser, AltitudeSpeedVerticalSpeed) {
  const auto a = parse_as<SetAltitude>("ALT KLM123 FL100");
  EXPECT_NEAR(a.alt_m, 3048.0, kTol);
  EXPECT_FALSE(a.rate_mps.has_value());
  const auto b = parse_as<SetAltitude>("ALT KLM123 5000 -1500");
  ASSERT_TRUE(b.rate_mps.has_value());
  EXPECT_NEAR(*b.rate_mps, 1500 * kFpm, kTol);
  EXPECT_EQ(parse_as<SetSpeed>("SPD KLM123 M.78").speed, SpeedTarget::mach(0.78));
  EXPECT_NEAR(parse_as<SetSpeed>("SPEED KLM123 250").speed.value, 250 * kKt, kTol);
  EXPECT_NEAR(parse_as<SetVerticalSpeed>("VS KLM123 -1800").vs_mps, -1800 * kFpm, kTol);
}

TEST(CommandParser, SquawkIdent) {
  EXPECT_EQ(parse_as<SetSquawk>("SQUAWK KLM123 7421").code, 07421);
  EXPECT_EQ(parse_as<SetSquawk>("SQ KLM123 0000").code, 0);
  EXPECT_EQ(parse_as<Ident>("IDENT KLM123").callsign, "KLM123");
}

TEST(CommandParser, Waypoints) {
  const auto d = parse_as<DefineWaypoint>("DEFWPT spy 522030N 0045100E");
  EXPECT_EQ(d.name, "SPY");
  EXPECT_NEAR(d.lat_rad, (52 + 20 / 60.0 + 30 / 3600.0) * kDeg, kTol);
  EXPECT_NEAR(d.lon_rad, (4 + 51 / 60.0) * kDeg, kTol);
  const auto a = parse_as<AddWaypoint>("ADDWPT KLM123 SPY");
  EXPECT_EQ(a.waypoint, "SPY");
  EXPECT_FALSE(a.alt || a.speed);
  const auto b = parse_as<AddWaypoint>("ADDWPT KLM123 SPY FL100 250");
  ASSERT_TRUE(b.alt && b.speed);
  EXPECT_EQ(b.alt->kind, AltitudeRestrictionArg::Kind::at);
  EXPECT_NEAR(b.alt->lo_m, 3048.0, kTol);
  const auto b2 = parse_as<AddWaypoint>("ADDWPT KLM123 SPY fl100/fl140 m.78");
  ASSERT_TRUE(b2.alt && b2.speed);
  EXPECT_EQ(b2.alt->kind, AltitudeRestrictionArg::Kind::window);
  EXPECT_NEAR(b2.alt->hi_m, 14000 * kFt, kTol);
  EXPECT_EQ(*b2.speed, SpeedTarget::mach(0.78));
  EXPECT_EQ(parse_as<AddWaypoint>("ADDWPT KLM123 SPY 5000-").alt->kind,
            AltitudeRestrictionArg::Kind::at_or_below);
  EXPECT_EQ(parse_as<AddWaypoint>("ADDWPT KLM123 SPY A5000").alt->kind,
            AltitudeRestrictionArg::Kind::at_or_above);
  const auto x = parse_as<CrossFix>("CROSS KLM123 SPY B12000 250");
  EXPECT_EQ(x.fix, "SPY");
  EXPECT_NEAR(x.alt.hi_m, 12000 * kFt, kTol);
  EXPECT_EQ(parse_as<SetSpeed>("SPD KLM123 280/M.78").speed,
            SpeedTarget::cas_mach(280 * kKt, 0.78));
  EXPECT_EQ(parse_as<SetSpeed>("SPD KLM123 sched").speed, SpeedTarget::schedule());
  EXPECT_EQ(parse_as<AssignRoute>("ROUTE KLM123 jfk090020/A5000/210 SPY").waypoints.front(),
            "JFK090020/A5000/210");
  EXPECT_NEAR(b.speed->value, 250 * kKt, kTol);
  const auto c = parse_as<AddWaypoint>("ADDWPT KLM123,SPY,,250");  // BlueSky: empty = omitted
  EXPECT_FALSE(c.alt.has_value());
  ASSERT_TRUE(c.speed.has_value());
  const auto r = parse_as<AssignRoute>("ROUTE KLM123 SPY EEL toppa");
  // ROUTE's tokens are route text (route_text.h: ':' options, '/' restrictions), upper-cased.
  EXPECT_EQ(r.waypoints, (std::vector<std::string>{"SPY", "EEL", "TOPPA"}));
  EXPECT_EQ(parse_as<AssignRoute>("ROUTE KLM123 SPY:FO EEL:HM=270;L;1.5").waypoints,
            (std::vector<std::string>{"SPY:FO", "EEL:HM=270;L;1.5"}));
  EXPECT_EQ(parse_as<AssignRoute>("RTE KLM123 SPY").waypoints.size(), 1u);
  EXPECT_EQ(parse_as<DirectTo>("DIRECT KLM123 EEL").waypoint, "EEL");
  EXPECT_EQ(parse_as<DirectTo>("DCT KLM123 EEL").waypoint, "EEL");
  EXPECT_EQ(parse_as<CaptureRoute>("CAPTURE KLM123").callsign, "KLM123");
  EXPECT_EQ(parse_as<InterceptRoute>("INTERCEPT KLM123").callsign, "KLM123");
  // Runway thresholds are AIRPORT/RWY: the ILS verb and route waypoints.
  const auto ils = parse_as<FlyIls>("ILS KLM123 kjfk/04l");
  EXPECT_EQ(ils.callsign, "KLM123");
  EXPECT_EQ(ils.runway, "KJFK/04L");
  EXPECT_EQ(parse_as<FlyIls>("APP KLM123 KJFK/04L").runway, "KJFK/04L");
  EXPECT_EQ(parse_as<AssignRoute>("ROUTE KLM123 SPY KJFK/04L").waypoints.back(), "KJFK/04L");
  for (const char* bad :
       {"ILS KLM123 KJFK/", "ILS KLM123 /04L", "ILS KLM123 KJFK/04L/X", "ILS KLM123 KJFK/0-4"})
    EXPECT_EQ(error_of(bad).code, ErrorCode::bad_arg) << bad;
  EXPECT_EQ(error_of("ILS KLM123").code, ErrorCode::arg_count);
}

TEST(CommandParser, WindAndSimulation) {
  const auto w = parse_as<SetWind>("WIND 52.3 4.76 * 270 35");
  EXPECT_FALSE(w.alt_m.has_value());
  EXPECT_NEAR(w.from_rad, 270 * kDeg, kTol);
  EXPECT_NEAR(w.speed_mps, 35 * kKt, kTol);
  const auto w2 = parse_as<SetWind>("WIND 52.3,4.76,FL300,250,120");
  ASSERT_TRUE(w2.alt_m.has_value());
  EXPECT_NEAR(*w2.alt_m, 30000 * kFt, kTol);
  parse_as<Pause>("PAUSE");
  parse_as<Pause>("FREEZE");
  // On the socket HOLD is the holding pattern; bare, it is refused with its usage (PAUSE
  // pauses; a .scn file's bare HOLD is translated to PAUSE by the BlueSky dialect).
  const auto h = parse_as<HoldAtFix>("HOLD KLM1 SPY,,L");
  EXPECT_EQ(h.fix, "SPY");
  EXPECT_FALSE(h.inbound_rad.has_value());
  EXPECT_EQ(h.turn, TurnDirection::left);
  EXPECT_FALSE(h.leg.has_value());
  const auto h2 = parse_as<HoldAtFix>("HOLD KLM1 JFK090020 270 R 5NM");
  EXPECT_NEAR(*h2.inbound_rad, 270 * kDeg, kTol);
  EXPECT_EQ(*h2.leg, "5NM");
  const auto bare = parse_command("HOLD");
  ASSERT_TRUE(std::holds_alternative<ParseError>(bare));
  EXPECT_EQ(std::get<ParseError>(bare).code, ErrorCode::arg_count);
  parse_as<Resume>("OP");
  parse_as<Resume>("resume");
  EXPECT_DOUBLE_EQ(parse_as<SetRate>("RATE 4").factor, 4.0);
  EXPECT_DOUBLE_EQ(parse_as<SetRate>("DTMULT 0.5").factor, 0.5);
}

TEST(CommandParser, SessionCommands) {
  EXPECT_EQ(parse_as<Help>("HELP").verb, "");
  EXPECT_EQ(parse_as<Help>("help alt").verb, "ALT");
  EXPECT_EQ(parse_as<SetFormat>("FORMAT json").format, ReplyFormat::json);
  EXPECT_EQ(parse_as<Authenticate>("AUTH Tok3n").token, "Tok3n");
  parse_as<Quit>("QUIT");
  EXPECT_TRUE(is_session_command(Command{Help{}}));
  EXPECT_FALSE(is_session_command(Command{Pause{}}));
}

TEST(CommandParser, SeparatorsAndBlueSkyAircraftFirstOrder) {
  EXPECT_NEAR(parse_as<SetHeading>("  HDG\tKLM123 ,  90  ").hdg_rad, 90 * kDeg, kTol);
  EXPECT_NEAR(parse_as<SetHeading>("KLM123 HDG 90").hdg_rad, 90 * kDeg, kTol);
  EXPECT_EQ(parse_as<SetHeading>("KLM123 HDG 90").callsign, "KLM123");
  EXPECT_EQ(split_arguments("A,,B"), (std::vector<std::string_view>{"A", "", "B"}));
  EXPECT_EQ(split_arguments("A, ,B ,"), (std::vector<std::string_view>{"A", "", "B", ""}));
  EXPECT_EQ(split_arguments("  A   B "), (std::vector<std::string_view>{"A", "B"}));
}

TEST(CommandParser, UnknownVerb) {
  const ParseError e = error_of("FLY KLM123 90");
  EXPECT_EQ(e.code, ErrorCode::unknown_verb);
  EXPECT_NE(e.message.find("'FLY'"), std::string::npos);
  EXPECT_EQ(error_of("").code, ErrorCode::unknown_verb);
  EXPECT_EQ(error_of(",").code, ErrorCode::unknown_verb);
}

TEST(CommandParser, ArgumentCountWithUsage) {
  ParseError e = error_of("HDG KLM123");
  EXPECT_EQ(e.code, ErrorCode::arg_count);
  EXPECT_EQ(e.message,
            "HDG takes 2 to 3 arguments, but 1 was given. Usage: HDG callsign hdg [L|R]");
  e = error_of("DEL A B");
  EXPECT_EQ(e.message, "DEL takes 1 argument, but 2 were given. Usage: DEL callsign");
  e = error_of("ROUTE KLM123");
  EXPECT_EQ(e.message,
            "ROUTE takes at least 2 arguments, but 1 was given. Usage: ROUTE callsign wpt...");
  EXPECT_EQ(error_of("LIST X").code, ErrorCode::arg_count);
  EXPECT_EQ(error_of("CRE A B 1 2 3 4").code, ErrorCode::arg_count);
}

TEST(CommandParser, BadArgumentNamesItAndGivesUsage) {
  ParseError e = error_of("CRE KLM123 A320 91 4 90 FL100 250");
  EXPECT_EQ(e.code, ErrorCode::bad_arg);
  EXPECT_EQ(e.message,
            "lat: '91' is out of range [-90, 90] degrees. Usage: CRE callsign type lat lon hdg alt "
            "spd");
  EXPECT_EQ(error_of("CRE KLM123 A320 52 181 90 FL100 250").message.substr(0, 4), "lon:");
  EXPECT_EQ(error_of("HDG KLM123 361").message.substr(0, 4), "hdg:");
  EXPECT_EQ(error_of("HDG KLM123 90 UP").message.substr(0, 4), "L|R:");
  EXPECT_EQ(error_of("ALT KLM123 FL999").message.substr(0, 4), "alt:");
  EXPECT_EQ(error_of("SPD KLM123 M2").message.substr(0, 4), "spd:");
  EXPECT_EQ(error_of("SQUAWK KLM123 7800").message.substr(0, 5), "code:");
  EXPECT_EQ(error_of("VS KLM123 up").message.substr(0, 7), "vs_fpm:");
  EXPECT_EQ(error_of("RATE 0").message.substr(0, 2), "x:");
  EXPECT_EQ(error_of("FORMAT XML").code, ErrorCode::bad_arg);
  EXPECT_EQ(error_of("DEL 1ABC").message.substr(0, 9), "callsign:");
  e = error_of("HDG KLM123,,L");  // a required argument left empty
  EXPECT_EQ(e.code, ErrorCode::bad_arg);
  EXPECT_EQ(e.message.substr(0, 12), "hdg: missing");
}

TEST(CommandParser, NonTextBytesAreBadLine) {
  ParseError e = error_of(std::string("HDG KLM123 9\x01", 13));
  EXPECT_EQ(e.code, ErrorCode::bad_line);
  EXPECT_EQ(e.message, "byte 0x01 at column 13 is not text");
  EXPECT_EQ(error_of("HDG \xc3\xa9").code, ErrorCode::bad_line);
  EXPECT_EQ(error_of(std::string("\0", 1)).code, ErrorCode::bad_line);
}

}  // namespace
}  // namespace tgf::server
