#include "server/bluesky_dialect.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>

#include <fmt/format.h>

#include "server/argument.h"
#include "server/command_parser.h"
#include "server/command_spec.h"

namespace tgf::server {

namespace {

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return u;
}

// BlueSky verbs tgf has no command for, by what they do in BlueSky (its stack and plugins).
constexpr auto kDisplayVerbs = std::to_array<std::string_view>({
    "PAN", "ZOOM",  "TRAIL",   "TRAILS", "SYMBOL",  "SWRAD",   "POLY",
    "POLYALT",  "POLYGON", "POLYLINE", "BOX",  "CIRCLE", "LINE",    "COLOR",   "COLOUR",
    "LABEL",    "SSD",     "SHOWPZ",  "FILTERALT", "ECHO", "SCEN",  "PLOT",    "DATALOG",
    "CRELOG",   "LOG",     "SAVEIC",  "GETWIND", "DOC",  "CD",     "PLUGIN",  "PLUGINS",
    "IMPL",     "SEED",    "SHOWTRAF", "MAP",   "FIXED", "SHOWWPT", "SHOWAPT", "SHOWLABEL",
    "DEFFIX",   "NAVDISP", "ND",      "BATCH",  "TIME",  "DATE",   "CALC",    "MCRE_LOG",
    "BENCHMARK", "DUMPRTE", "LISTRTE", "MAGVAR", "DIST", "CONST",  "SCREEN",  "INSEDIT",
    "SAVE",     "MOVIE"});
constexpr auto kConflictVerbs = std::to_array<std::string_view>({
    "ASAS", "CDMETHOD", "RESO", "RESOOFF", "NORESO", "RMETHH", "RMETHV",
    "PRIORULES", "ZONER",  "ZONEDH",  "DTLOOK",  "DTNOLOOK", "RFACH",  "RFACV",  "ASA_ASAS",
    "RSZONER",  "RSZONEDH", "CDMETHOD", "SWASAS", "DTASAS", "CD",    "MVP",    "SSDCONF"});
constexpr auto kTrafficVerbs = std::to_array<std::string_view>({
    "DEST", "ORIG",  "LNAV",  "VNAV",   "AREA",    "SYN",      "PCALL",  "BEFORE",
    "CALL",     "IC",      "AFTER",   "AT",     "ATALT",  "ATSPD",   "ATDIST",   "SCHEDULE",
    "DELAY",    "TRAFGEN", "MCRE",    "CRUISESPD", "RTF", "FF",      "FF_SNAP",  "RESET",
    "SWTOC",    "SWTOD",   "RTA",     "SETMASS", "DRONE", "TXI",     "DT",       "NOISE",
    "MOVE",     "DELRTE",  "DELWPT",  "BANK",    "THR",   "TAXI",    "ENG",      "APTYPE",
    "GETWIND",  "INSWPT",  "DIRECTTO", "LISTWPT", "SWTOC", "ADSBCOVERAGE", "TURBULENCE",
    "NAVDB",    "RELATIVE", "LEGS",    "ROUTETO", "WAYPOINT", "METRICS", "GROUP", "UNGROUP",
    "CLOSE",    "PRIO",    "ALTDESC", "TIMESTEP", "SPDAP", "ALTAP", "HDGAP"});

template <std::size_t N>
bool in(const std::array<std::string_view, N>& list, std::string_view v) {
  return std::find(list.begin(), list.end(), v) != list.end();
}

bool is_number(std::string_view s, double& v) {
  if (s.empty()) return false;
  const std::string t(s.front() == '+' ? s.substr(1) : s);
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(v) &&
         t.find_first_of("xXnN") == std::string::npos;  // no hex, inf or nan
}

std::string plain(double v) {
  std::string s = fmt::format("{:.9f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// A number with an exponent written as a plain decimal; other text unchanged.
std::string expand_exponent(std::string_view s) {
  double v = 0.0;
  if (s.find_first_of("eE") != std::string_view::npos && is_number(s, v)) return plain(v);
  return std::string(s);
}

// BlueSky's DMS form (txt2lat/txt2lon): [N|S|E|W]deg'min'sec["], or a signed deg'min'sec.
bool dms(std::string_view s, double& deg) {
  if (s.find('\'') == std::string_view::npos) return false;
  std::string u = upper(s);
  while (!u.empty() && (u.back() == '"' || u.back() == '\'')) u.pop_back();
  double sign = 1.0;
  if (!u.empty() && (u.front() == 'N' || u.front() == 'S' || u.front() == 'E' ||
                     u.front() == 'W')) {
    if (u.front() == 'S' || u.front() == 'W') sign = -1.0;
    u.erase(0, 1);
  }
  if (!u.empty() && u.front() == '-') {
    sign = -sign;
    u.erase(0, 1);
  }
  double parts[3] = {0.0, 0.0, 0.0};
  std::size_t n = 0, start = 0;
  while (start <= u.size() && n < 3) {
    const std::size_t q = u.find('\'', start);
    const std::string_view field =
        std::string_view(u).substr(start, q == std::string::npos ? std::string::npos : q - start);
    if (!is_number(field, parts[n]) || parts[n] < 0.0) return false;
    ++n;
    if (q == std::string::npos) break;
    start = q + 1;
  }
  if (start < u.size() && n == 3 && u.find('\'', start) != std::string::npos) return false;
  if (parts[1] >= 60.0 || parts[2] >= 60.0) return false;
  deg = sign * (parts[0] + parts[1] / 60.0 + parts[2] / 3600.0);
  return true;
}

std::string coordinate(std::string_view s) {
  double deg = 0.0;
  if (dms(s, deg)) return plain(deg);
  return expand_exponent(s);
}

// BlueSky's islat(): a latitude given as a number, a hemisphere form or DMS.
bool looks_like_lat(std::string_view s) {
  if (s.empty()) return false;
  double v = 0.0;
  if (is_number(s, v) || dms(s, v)) return true;
  const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(s.front())));
  return (c == 'N' || c == 'S') && s.size() > 1 &&
         (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.');
}

std::string heading(std::string_view s, std::vector<std::string>& notes) {
  std::string t(s);
  if (!t.empty() && (t.back() == 'T' || t.back() == 't')) t.pop_back();  // 326.8T: true
  double v = 0.0;
  if (!is_number(t, v)) return std::string(s);
  if (v < 0.0 || v > 360.0) {
    const double w = std::fmod(std::fmod(v, 360.0) + 360.0, 360.0);
    notes.push_back(fmt::format("heading {} read as {} (BlueSky wraps headings)", s, plain(w)));
    v = w;
  }
  return plain(v);
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += ',';  // commas keep an omitted (empty) argument omitted
    out += words[i];
  }
  return out;
}

// BlueSky's runway names: "RW18L", "RWY18L" -> "18L".
std::string runway_name(std::string_view rw) {
  std::string r = upper(rw).substr(2);
  if (r.starts_with("Y")) r.erase(0, 1);
  return r;
}

// A named position: "EHAM/RW18L" -> "EHAM/18L"; a fix, navaid or airport unchanged.
std::string named_position(std::string_view pos) {
  std::string p = upper(pos);
  if (const auto rw = p.find("/RW"); rw != std::string::npos)
    p = p.substr(0, rw) + "/" + runway_name(std::string_view(p).substr(rw + 1));
  return p;
}

// Arguments after the verb, rewritten by the tgf argument type they fill.
void normalise_arguments(const CommandSpec& spec, std::vector<std::string>& args,
                         std::vector<std::string>& notes) {
  for (std::size_t i = 0; i < args.size() && !spec.args.empty(); ++i) {
    const ArgType type = spec.args[std::min(i, spec.args.size() - 1)].type;
    std::string& a = args[i];
    if (a.empty()) continue;
    switch (type) {
      case ArgType::latitude:
      case ArgType::longitude:
        a = coordinate(a);
        break;
      case ArgType::heading:
      case ArgType::wind_direction:
        a = heading(expand_exponent(a), notes);
        break;
      case ArgType::altitude:
      case ArgType::wind_altitude:
      case ArgType::speed:
      case ArgType::speed_command:
      case ArgType::alt_restriction:
      case ArgType::vertical_speed:
      case ArgType::climb_rate:
      case ArgType::wind_speed:
      case ArgType::rate:
        a = expand_exponent(a);
        break;
      case ArgType::callsign:
        a = bluesky_callsign(a);
        break;
      case ArgType::aircraft_type:
        a = upper(a);
        break;
      case ArgType::waypoint:
        a = named_position(a);
        break;
      default:
        break;
    }
  }
}

// BlueSky's CRE acid,type,pos,[hdg,alt,spd] (traffic.py cre: hdg the position's reference
// heading, alt 0, spd 0 when left out; pos a lat,lon pair, a fix, navaid, airport, runway or
// aircraft). Returns the tgf line, or nullopt to leave CRE to the generic path (lat/lon form).
std::optional<DialectResult> translate_cre(std::vector<std::string> args,
                                           std::vector<std::string>& notes) {
  if (args.size() < 3) return std::nullopt;
  std::vector<std::string> rest;
  std::string pos;
  const bool latlon = looks_like_lat(args[2]) && args.size() >= 4;
  if (latlon) {
    rest.assign(args.begin() + 4, args.end());
  } else if (args.size() >= 4 && upper(args[3]).starts_with("RW") &&
             args[2].find('/') == std::string::npos) {  // EHEH RWY03: airport and runway
    pos = upper(args[2]) + "/" + runway_name(args[3]);
    rest.assign(args.begin() + 4, args.end());
  } else {
    pos = named_position(args[2]);
    rest.assign(args.begin() + 3, args.end());
  }
  if (rest.size() > 3) return std::nullopt;  // let the parser say what is wrong
  const bool state_given = !rest.empty();
  rest.resize(3);
  std::string& hdg = rest[0];
  std::string& alt = rest[1];
  std::string& spd = rest[2];
  if (alt.empty()) alt = "0";
  if (spd.empty()) spd = "0";
  double v = 0.0;
  const bool on_ground = is_number(expand_exponent(alt), v) && v <= 0.0;
  const std::string acid = bluesky_callsign(args[0]);
  std::string type = upper(args[1]);
  if (type == "*" || type.empty()) {  // traffic.py cre(): actype="B744" when not given
    notes.push_back("type * is BlueSky's default type, B744");
    type = "B744";
  }
  DialectResult r;
  if (!latlon && pos.find('/') != std::string::npos && on_ground) {
    // On a runway at 0 ft: tgf's runway form, parked at the threshold on the runway course.
    if (!(hdg.empty() || hdg == "*"))
      notes.push_back(fmt::format("heading {} ignored: on the runway, on its course", hdg));
    if (state_given)
      notes.push_back("on the runway at 0 ft: parked at the threshold, ready for TAKEOFF "
                      "(BlueSky accelerates it on a SPD)");
    r.lines.push_back(fmt::format("CRE {},{},{}", acid, type, pos));
    r.notes = std::move(notes);
    return r;
  }
  // BlueSky's casormach: Mach only in (0.1, 2) (casmach_threshold 2.0), else CAS in kt; so 0
  // or 20 are 0 or 20 kt, below every type's minimum and below the lowest CAS tgf reads.
  if (is_number(expand_exponent(spd), v) && (v <= 0.1 || (v >= 2.0 && v < kLimits.min_cas_kt))) {
    notes.push_back(fmt::format("speed {} is {} kt CAS in BlueSky; read as {} kt, below every "
                                "type's minimum (created at the nearest flyable speed)",
                                spd, plain(v), plain(kLimits.min_cas_kt)));
    spd = plain(kLimits.min_cas_kt);
  }
  // Above the highest altitude tgf reads (BlueSky takes any number: 65616.8 ft is 20 km): the
  // highest, then the type's ceiling (nearest flyable state).
  if (is_number(expand_exponent(alt), v) && v > kLimits.max_alt_ft) {
    notes.push_back(fmt::format("altitude {} ft is above the {} ft tgf reads; read as {} ft "
                                "(created at the type's ceiling)",
                                plain(v), plain(kLimits.max_alt_ft), plain(kLimits.max_alt_ft)));
    alt = plain(kLimits.max_alt_ft);
  }
  if (latlon && hdg.empty()) hdg = "0";  // BlueSky's default: the unset reference heading
  if (hdg == "*") {
    if (latlon) {
      notes.push_back("heading * at a lat/lon is 0 (BlueSky's reference heading is unset)");
      hdg = "0";
    } else {
      hdg.clear();  // the position's reference heading: a runway's course, else 0
    }
  }
  std::vector<std::string> line{acid, type};
  if (latlon) {  // tgf's first form: callsign type lat lon hdg alt spd
    line.insert(line.end(), {args[2], args[3], hdg, alt, spd});
  } else {  // tgf's form at a point: callsign type point alt spd [hdg]
    line.insert(line.end(), {pos, alt, spd, hdg});
  }
  const CommandSpec* spec = find_command_form("CRE", line.size());
  normalise_arguments(*spec, line, notes);
  r.lines.push_back("CRE " + join(line));
  r.notes = std::move(notes);
  return r;
}

}  // namespace

std::string_view to_string(SkipKind kind) {
  switch (kind) {
    case SkipKind::none:
      return "none";
    case SkipKind::display:
      return "display";
    case SkipKind::conflict_resolution:
      return "conflict-resolution";
    case SkipKind::traffic:
      return "traffic-not-mapped";
    case SkipKind::unknown:
      return "unknown";
  }
  return "unknown";
}

SkipKind bluesky_verb_kind(std::string_view v) {
  if (find_command(v) != nullptr) return SkipKind::none;
  if (in(kConflictVerbs, v)) return SkipKind::conflict_resolution;
  if (in(kTrafficVerbs, v)) return SkipKind::traffic;
  if (in(kDisplayVerbs, v)) return SkipKind::display;
  return SkipKind::none;
}

std::string bluesky_callsign(std::string_view callsign) {
  std::string c;
  for (const char ch : upper(callsign))
    if (std::isalnum(static_cast<unsigned char>(ch))) c += ch;  // PH-OPN -> PHOPN
  if (c.empty()) return upper(callsign);  // nothing to keep: the parser says why
  if (std::isdigit(static_cast<unsigned char>(c.front()))) c.insert(c.begin(), 'X');
  const std::size_t max = kLimits.max_callsign_chars;
  if (c.size() <= max) return c;
  // Too long: the first max - 3 characters and three base-36 digits of a hash (FNV-1a) of
  // the whole name, so callsigns that share their first characters stay apart.
  std::uint32_t h = 2166136261u;
  for (const char ch : upper(callsign)) h = (h ^ static_cast<unsigned char>(ch)) * 16777619u;
  constexpr std::string_view digits = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  std::string out = c.substr(0, max - 3);
  for (int i = 0; i < 3; ++i, h /= 36) out += digits[h % 36];
  return out;
}

DialectResult translate_bluesky(std::string_view command, int& waypoint_counter) {
  DialectResult r;
  std::vector<std::string> words;
  for (std::string_view w : split_arguments(command)) {
    std::string s(w);
    // BlueSky's argument regex drops surrounding quotes.
    if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
      s = s.substr(1, s.size() - 2);
    words.push_back(std::move(s));
  }
  if (words.empty() || words[0].empty()) {
    r.skip = SkipKind::unknown;
    return r;
  }
  std::string verb = upper(words[0]);
  const bool first_is_verb = find_command(verb) != nullptr || bluesky_verb_kind(verb) != SkipKind::none ||
                             verb == "QUIT" || verb == "EXIT";
  if (!first_is_verb && words.size() >= 2) {
    // BlueSky's aircraft-first order: "KL204 DEST EHAM" means "DEST KL204 EHAM".
    const std::string second = upper(words[1]);
    if (find_command(second) != nullptr || bluesky_verb_kind(second) != SkipKind::none) {
      std::swap(words[0], words[1]);
      verb = second;
    }
  }
  r.verb = verb;
  if (verb == "CRUISESPD" && words.size() == 3) {
    // route.py cruisespd: the speed the autopilot flies after the turn in progress, held to
    // the performance limits. tgf: a SPD now (a lenient load holds it to the slowest speed).
    r.notes.push_back("CRUISESPD flown as SPD from now (BlueSky applies it after a turn)");
    words[0] = "SPD";
    verb = "SPD";
  } else if (verb == "AT" && words.size() >= 5 &&
             (upper(words[3]) == "DO" || upper(words[3]) == "STACK")) {
    // route.py at: `AT acid wp DO/STACK cmd` runs cmd when the waypoint is passed: tgf's
    // ATWPT. As BlueSky, a command without the aircraft first or second gets it first.
    std::vector<std::string> w{"ATWPT", words[1], words[2]};
    const std::string acid = upper(words[1]);
    if (upper(words[4]) != acid && (words.size() < 6 || upper(words[5]) != acid))
      w.push_back(words[1]);
    w.insert(w.end(), words.begin() + 4, words.end());
    words = std::move(w);
    verb = "ATWPT";
  } else if (verb == "AT" && (words.size() == 4 || words.size() == 5)) {
    // route.py at: `AT acid wp alt/spd` and `AT acid wp ALT alt` set the restriction at a
    // route waypoint: tgf's CROSS. BlueSky's alt/spd form stores the speed as the altitude
    // (a slip in route.py); tgf flies both as written.
    const std::string a = upper(words[3]);
    const std::size_t slash = a.find('/');
    if (words.size() == 4 && slash != std::string::npos && a.find('/', slash + 1) == std::string::npos &&
        a.find("--") == std::string::npos && slash > 0 && slash + 1 < a.size()) {
      words = {"CROSS", words[1], words[2], a.substr(0, slash), a.substr(slash + 1)};
      verb = "CROSS";
    } else if (words.size() == 5 && a == "ALT") {
      words = {"CROSS", words[1], words[2], words[4]};
      verb = "CROSS";
    }
  }
  if (verb == "QUIT" || verb == "EXIT") {
    r.quit = true;
    return r;
  }
  if (const SkipKind k = bluesky_verb_kind(verb); k != SkipKind::none) {
    r.skip = k;
    return r;
  }
  // BlueSky's bare HOLD pauses the simulation; with arguments it is tgf's holding pattern.
  const CommandSpec* spec = find_command(verb == "HOLD" && words.size() == 1 ? "PAUSE" : verb);
  if (spec == nullptr) {
    r.skip = SkipKind::unknown;
    return r;
  }
  std::vector<std::string> args(words.begin() + 1, words.end());
  if (spec->verb == "CRE") {
    if (std::optional<DialectResult> cre = translate_cre(args, r.notes)) {
      cre->verb = verb;
      return *std::move(cre);
    }
  }
  spec = find_command_form(spec->verb, args.size());  // CRE's position or runway form
  if (spec->verb == "PAUSE" || spec->verb == "OP") {
    args.clear();  // BlueSky's OP takes no arguments
  } else if (spec->verb == "DEFWPT" && args.size() == 4) {
    r.notes.push_back(fmt::format("DEFWPT type '{}' ignored (tgf waypoints have no type)",
                                  args[3]));
    args.resize(3);
  } else if (spec->verb == "ADDWPT" && args.size() >= 2) {
    if (args.size() >= 3 && looks_like_lat(args[1])) {
      const std::string name = fmt::format("BSK{}", ++waypoint_counter);
      r.lines.push_back(fmt::format("DEFWPT {} {} {}", name, coordinate(args[1]),
                                    coordinate(args[2])));
      args.erase(args.begin() + 1, args.begin() + 3);
      args.insert(args.begin() + 1, name);
    } else if (args.size() >= 3 && upper(args[2]).starts_with("RW") &&
               args[1].find('/') == std::string::npos) {
      args[1] = upper(args[1]) + "/" + runway_name(args[2]);
      args.erase(args.begin() + 2);
    }
    if (args.size() > 4) {
      bool given = false;
      for (std::size_t i = 4; i < args.size(); ++i) given = given || !args[i].empty();
      if (given)
        r.notes.push_back("ADDWPT afterwp/beforewp not honoured: the waypoint is appended");
      args.resize(4);
    }
    while (!args.empty() && args.back().empty()) args.pop_back();
  } else if (spec->verb == "WIND" && args.size() >= 4) {
    // BlueSky: WIND lat lon [alt] dir spd [alt dir spd ...]; without altitude, every altitude.
    std::vector<std::string> layers(args.begin() + 2, args.end());
    if (layers.size() == 2) layers.insert(layers.begin(), "*");
    if (layers.size() % 3 != 0) {
      r.lines.push_back(fmt::format("WIND {}", join(args)));  // let the parser say why
      return r;
    }
    for (std::size_t i = 0; i < layers.size(); i += 3) {
      std::vector<std::string> one{args[0], args[1], layers[i].empty() ? "*" : layers[i],
                                   layers[i + 1], layers[i + 2]};
      normalise_arguments(*spec, one, r.notes);
      r.lines.push_back(fmt::format("WIND {}", join(one)));
    }
    return r;
  }
  normalise_arguments(*spec, args, r.notes);
  double v = 0.0;
  if (spec->verb == "SPD" && args.size() == 2 && is_number(args[1], v) &&
      (v <= 0.1 || (v >= 2.0 && v < kLimits.min_cas_kt))) {
    // BlueSky's txt2spd: Mach only in (0.1, 2), so 0 is 0 kt CAS; its performance limits hold
    // an airborne aircraft at its minimum speed. tgf: the lowest CAS it reads, then (a
    // lenient load) the slowest speed the aircraft may fly.
    r.notes.push_back(fmt::format("speed {} is {} kt CAS in BlueSky; flown at the slowest "
                                  "speed the aircraft may fly",
                                  args[1], plain(v)));
    args[1] = plain(kLimits.min_cas_kt);
  }
  std::string line(spec->verb);
  if (!args.empty()) line += " " + join(args);
  r.lines.push_back(std::move(line));
  return r;
}

}  // namespace tgf::server
