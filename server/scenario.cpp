#include "server/scenario.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/excerpt.h"
#include "core/input_file.h"
#include "core/units.h"
#include "core/yaml_reader.h"
#include "server/command_parser.h"

namespace tgf::server {
namespace {

using yaml::Field;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Parses one control-language line produced from YAML fields, reporting at the YAML field.
Command parse_line(const Field& at, const std::string& line) {
  auto r = parse_command(line);
  if (auto* e = std::get_if<ParseError>(&r))
    at.fail("'" + excerpt(line) + "': " + std::string(to_string(e->code)) + " " +
            excerpt(e->message, 4 * kExcerptChars));
  auto c = std::get<Command>(std::move(r));
  if (is_session_command(c)) at.fail("session commands are not allowed here");
  return c;
}

double time_of(const Field& f) {
  const std::string text = f.text();
  double t = 0.0;
  if (!parse_scenario_time(text, t)) {
    const auto v = yaml::parse_number(text);
    if (!v || *v < 0.0) f.fail("'" + text + "' is neither HH:MM:SS[.ss] nor seconds >= 0");
    t = *v;
  }
  return t;
}

// navigation: {source: perfect|gps|vor_dme, fte: none|piloted|fms, ils: <boolean>}
void navigation(const Field& n, NavChoice& choice) {
  n.allow_keys({"source", "fte", "ils"});
  if (n["ils"]) choice.ils_error = n["ils"].boolean();
  if (n["source"]) choice.source = n["source"].choice(guidance::kNavSourceNames);
  if (n["fte"]) choice.fte = n["fte"].choice(nav::kFteKindNames);
}

// A route entry: a waypoint token (JFK090020/A5000/210, route_text.h), or a mapping
// {fix: JFK090020, alt: A5000, spd: 210} written as that token.
std::string route_token(const Field& w) {
  if (!w.is_map()) return w.text();
  w.allow_keys({"fix", "alt", "spd"});
  std::string tok = w["fix"].nonempty_text();
  if (w["alt"] || w["spd"]) tok += "/" + (w["alt"] ? w["alt"].text() : std::string());
  if (w["spd"]) tok += "/" + w["spd"].text();
  return tok;
}

}  // namespace

Scenario parse_yaml_scenario(std::string_view text, std::string_view source) {
  const Field root = yaml::parse(text, source);
  Scenario s;
  if (!root.present()) return s;
  try {
    root.allow_keys({"name", "description", "environment", "waypoints", "aircraft", "commands"});
    if (root["name"]) s.name = root["name"].text();

    if (const Field env = root["environment"]) {
      env.allow_keys({"isa_dev_K", "winds", "navigation", "speed_limit_250kt", "cre_speed",
                      "headings"});
      if (env["speed_limit_250kt"]) s.speed_limit_250kt = env["speed_limit_250kt"].boolean();
      if (env["cre_speed"]) s.cre_speed = env["cre_speed"].choice(kCreSpeedNames);
      if (env["navigation"]) navigation(env["navigation"], s.nav);
      if (env["headings"])
        s.headings_magnetic =
            env["headings"].choice(kHeadingReferenceNames) == HeadingReference::magnetic;
      if (env["isa_dev_K"]) s.isa_dev_K = env["isa_dev_K"].number(-60.0, 60.0, "K");
      if (const Field winds = env["winds"]) {
        std::set<double> seen;
        for (const Field& w : winds.items()) {
          w.allow_keys({"alt_ft", "dir_deg", "speed_kt"});
          dynamics::WindLayer layer;
          layer.alt_m = units::ft_to_m(w["alt_ft"].number(-kInf, kInf, "ft"));
          layer.from_rad = units::deg_to_rad(w["dir_deg"].number(0.0, 360.0, "deg"));
          layer.speed_mps = units::kt_to_mps(w["speed_kt"].number(0.0, 300.0, "kt"));
          if (!seen.insert(layer.alt_m).second)
            w["alt_ft"].fail("two layers at the same altitude");
          s.winds.push_back(layer);
        }
      }
    }

    auto add = [&](double t, const Field& at, const std::string& line) {
      const YAML::Mark m = at.node().IsDefined() ? at.node().Mark() : YAML::Mark();
      s.entries.push_back({t, parse_line(at, line), m.line + 1, m.column + 1, at.path(), {}});
    };

    if (const Field wpts = root["waypoints"]) {
      for (const Field& w : wpts.items()) {
        w.allow_keys({"name", "lat", "lon"});
        std::string line = "DEFWPT";
        for (auto key : {"name", "lat", "lon"}) line += " " + w[key].text();
        add(0.0, w, line);
      }
    }

    if (const Field acs = root["aircraft"]) {
      for (const Field& a : acs.items()) {
        a.allow_keys({"callsign", "type", "lat", "lon", "heading_deg", "alt", "speed", "squawk",
                      "route", "cleared_alt", "cleared_speed", "time", "navigation", "runway",
                      "takeoff", "heading_after_takeoff"});
        const double t = a["time"] ? time_of(a["time"]) : 0.0;
        const std::string cs = a["callsign"].text();
        if (a["navigation"]) {
          NavChoice nav = s.nav;
          navigation(a["navigation"], nav);
          std::string key = cs;
          for (auto& ch : key) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
          s.nav_overrides[key] = nav;
        }
        std::string cre = "CRE " + cs;
        if (const Field rwy = a["runway"]) {  // parked on the runway, instead of a position
          for (auto key : {"lat", "lon", "heading_deg", "alt", "speed"})
            if (a[key]) a[key].fail("not with 'runway' (the aircraft is parked on the runway)");
          cre += " " + a["type"].text() + " " + rwy.text();
        } else {
          for (auto key : {"takeoff", "heading_after_takeoff"})
            if (a[key]) a[key].fail("only for an aircraft created on a 'runway'");
          for (auto key : {"type", "lat", "lon", "heading_deg", "alt", "speed"})
            cre += " " + a[key].text();  // in this order, so the first missing one is named
        }
        add(t, a, cre);
        if (a["squawk"]) add(t, a["squawk"], "SQUAWK " + cs + " " + a["squawk"].text());
        if (const Field r = a["route"]) {
          const auto wpts = r.items();
          if (wpts.empty()) r.fail("expected a list of waypoints");
          std::string line = "ROUTE " + cs;
          for (const Field& w : wpts) line += " " + route_token(w);
          add(t, r, line);
        }
        if (a["cleared_alt"]) add(t, a["cleared_alt"], "ALT " + cs + " " + a["cleared_alt"].text());
        if (a["cleared_speed"])
          add(t, a["cleared_speed"], "SPD " + cs + " " + a["cleared_speed"].text());
        if (a["heading_after_takeoff"])
          add(t, a["heading_after_takeoff"], "HDG " + cs + " " + a["heading_after_takeoff"].text());
        // The take-off clearance at its own scenario time (not before the creation).
        if (const Field to = a["takeoff"]) {
          const double t_to = time_of(to);
          if (t_to < t) to.fail("the take-off time is before the aircraft's 'time'");
          add(t_to, to, "TAKEOFF " + cs);
        }
      }
    }

    if (const Field cmds = root["commands"]) {
      for (const Field& c : cmds.items()) {
        c.allow_keys({"time", "command"});
        const double t = time_of(c["time"]);
        add(t, c["command"], c["command"].text());
      }
    }
  } catch (const YAML::Exception& e) {
    throw Error(std::string(source) + ":" + std::to_string(e.mark.line + 1) + ":" +
                std::to_string(e.mark.column + 1) + ": YAML: " + e.msg);
  }
  std::stable_sort(
      s.entries.begin(), s.entries.end(),
      [](const ScenarioEntry& a, const ScenarioEntry& b) { return a.time_s < b.time_s; });
  return s;
}

Scenario load_scenario_file(const std::filesystem::path& path, bool strict, std::uint64_t seed,
                            double pace) {
  const std::string text = read_input_file(path.string(), "scenario file");
  const std::string source = path.filename().string();
  auto ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  if (ext == ".scn") {
    ScenarioOptions options{.lenient = !strict, .seed = seed, .pace = pace};
    // PCALL and IC name files as BlueSky does, relative to its scenario folder: tgf looks beside
    // the loaded file and then in its parent folders (a file in scenario/EHAM/ calling
    // EHAM/SID18LBERGI finds scenario/EHAM/SID18LBERGI.scn).
    const std::filesystem::path base = path.parent_path();
    options.read_file = [base](std::string_view name,
                               std::string_view) -> std::optional<ScenarioFile> {
      std::filesystem::path p{std::string(name)};
      if (!p.has_extension()) p += ".scn";
      std::vector<std::filesystem::path> candidates;
      if (p.is_absolute()) {
        candidates.push_back(p);
      } else {
        std::filesystem::path dir = base.empty() ? std::filesystem::path(".") : base;
        for (int up = 0; up < 4; ++up) {  // [PROPOSED] the corpus nests folders 3 deep
          candidates.push_back(dir / p);
          if (!dir.has_parent_path() || dir.parent_path() == dir) break;
          dir = dir.parent_path();
        }
      }
      for (const auto& c : candidates) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(c, ec)) continue;
        try {
          return ScenarioFile{read_input_file(c.string(), "scenario file"),
                              c.filename().string()};
        } catch (const Error&) {
          return std::nullopt;
        }
      }
      return std::nullopt;
    };
    auto script = load_scenario(text, source, options);
    Scenario s;
    s.name = path.stem().string();
    s.entries = std::move(script.entries);
    s.warnings = std::move(script.warnings);
    s.summary = std::move(script.summary);
    s.lenient = !strict;
    s.cre_speed = CreSpeed::selected;  // BlueSky's CRE: the speed is the selected speed
    s.source = source;
    s.headings_magnetic = false;  // BlueSky's headings are true
    return s;
  }
  if (ext == ".yaml" || ext == ".yml") {
    Scenario s = parse_yaml_scenario(text, source);
    if (s.name.empty()) s.name = path.stem().string();
    s.source = source;
    return s;
  }
  throw Error(path.string() + ": unknown scenario format (expected .yaml, .yml or .scn)");
}

}  // namespace tgf::server
