#include "server/scenario.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/error.h"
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
    at.fail("'" + line + "': " + std::string(to_string(e->code)) + " " + e->message);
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

}  // namespace

Scenario parse_yaml_scenario(std::string_view text, std::string_view source) {
  const Field root = yaml::parse(text, source);
  Scenario s;
  if (!root.present()) return s;
  try {
    root.allow_keys({"name", "description", "environment", "waypoints", "aircraft", "commands"});
    if (root["name"]) s.name = root["name"].text();

    if (const Field env = root["environment"]) {
      env.allow_keys({"isa_dev_K", "winds", "navigation", "headings"});
      if (env["navigation"]) navigation(env["navigation"], s.nav);
      if (const Field h = env["headings"]) {
        const std::string v = h.text();
        if (v != "magnetic" && v != "true") h.fail("'" + v + "' is neither magnetic nor true");
        s.headings_magnetic = v == "magnetic";
      }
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
      s.entries.push_back({t, parse_line(at, line), at.node().Mark().line + 1});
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
                      "route", "cleared_alt", "cleared_speed", "time", "navigation"});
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
        for (auto key : {"type", "lat", "lon", "heading_deg", "alt", "speed"})
          cre += " " + a[key].text();  // in this order, so the first missing one is named
        add(t, a, cre);
        if (a["squawk"]) add(t, a["squawk"], "SQUAWK " + cs + " " + a["squawk"].text());
        if (const Field r = a["route"]) {
          const auto wpts = r.items();
          if (wpts.empty()) r.fail("expected a list of waypoints");
          std::string line = "ROUTE " + cs;
          for (const Field& w : wpts) line += " " + w.text();
          add(t, r, line);
        }
        if (a["cleared_alt"]) add(t, a["cleared_alt"], "ALT " + cs + " " + a["cleared_alt"].text());
        if (a["cleared_speed"])
          add(t, a["cleared_speed"], "SPD " + cs + " " + a["cleared_speed"].text());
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

Scenario load_scenario_file(const std::filesystem::path& path, bool strict) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open scenario file");
  std::ostringstream os;
  os << in.rdbuf();
  const std::string text = os.str();
  const std::string source = path.filename().string();
  auto ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  if (ext == ".scn") {
    auto script = load_scenario(text, source, ScenarioOptions{.lenient = !strict});
    Scenario s;
    s.name = path.stem().string();
    s.entries = std::move(script.entries);
    s.warnings = std::move(script.warnings);
    s.summary = std::move(script.summary);
    s.lenient = !strict;
    s.headings_magnetic = false;  // BlueSky's headings are true
    return s;
  }
  if (ext == ".yaml" || ext == ".yml") {
    Scenario s = parse_yaml_scenario(text, source);
    if (s.name.empty()) s.name = path.stem().string();
    return s;
  }
  throw Error(path.string() + ": unknown scenario format (expected .yaml, .yml or .scn)");
}

}  // namespace tgf::server
