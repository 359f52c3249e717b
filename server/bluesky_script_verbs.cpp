#include "server/bluesky_script_verbs.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace tgf::server {

namespace {

bool separator(char c) { return c == ' ' || c == '\t' || c == ','; }

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return u;
}

// The next word of `rest` (BlueSky separates arguments by commas and blanks); rest advances.
std::string_view next_word(std::string_view& rest) {
  while (!rest.empty() && separator(rest.front())) rest.remove_prefix(1);
  std::size_t n = 0;
  while (n < rest.size() && !separator(rest[n])) ++n;
  const std::string_view w = rest.substr(0, n);
  rest.remove_prefix(n);
  return w;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && separator(s.front())) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool number(std::string_view s, double& v) {
  if (s.empty()) return false;
  const std::string t(s);
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(v) &&
         t.find_first_of("xXnNiI") == std::string::npos;
}

}  // namespace

bool parse_bluesky_time(std::string_view text, double& s) {
  // txt2tim: SS.hh, MM:SS.hh, HH:MM:SS.hh (empty leading fields allowed).
  std::vector<std::string_view> f;
  while (true) {
    const std::size_t c = text.find(':');
    f.push_back(text.substr(0, c));
    if (c == std::string_view::npos) break;
    text.remove_prefix(c + 1);
  }
  if (f.size() > 3) return false;
  double sec = 0.0;
  if (!number(f.back(), sec) || sec < 0.0) return false;
  const double scale[] = {60.0, 3600.0};
  for (std::size_t i = 1; i < f.size(); ++i) {
    const std::string_view field = f[f.size() - 1 - i];
    if (field.empty()) continue;
    if (!std::all_of(field.begin(), field.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) ||
        field.size() > 6)
      return false;
    sec += scale[i - 1] * std::atof(std::string(field).c_str());
  }
  s = sec;
  return true;
}

ScriptVerb parse_script_verb(std::string_view command) {
  ScriptVerb v;
  std::string_view rest = command;
  const std::string verb = upper(next_word(rest));
  v.verb = verb;
  if (verb == "SCHEDULE" || verb == "DELAY") {
    v.kind = verb == "SCHEDULE" ? ScriptVerb::Kind::schedule : ScriptVerb::Kind::delay;
    const std::string_view t = next_word(rest);
    v.command = std::string(trimmed(rest));
    if (!parse_bluesky_time(t, v.time_s))
      v.error = "'" + std::string(t) + "' is not a time (seconds or [HH:]MM:SS.ss)";
    else if (v.command.empty())
      v.error = "no command to run";
    return v;
  }
  if (verb == "PCALL" || verb == "CALL") {
    v.kind = ScriptVerb::Kind::pcall;
    v.file = std::string(next_word(rest));
    for (std::string_view w = next_word(rest); !w.empty(); w = next_word(rest))
      v.args.emplace_back(w);
    if (!v.args.empty() && (upper(v.args.front()) == "ABS" || upper(v.args.front()) == "REL")) {
      v.absolute = upper(v.args.front()) == "ABS";
      v.args.erase(v.args.begin());
    }
    if (v.file.empty()) v.error = "no file to call";
    return v;
  }
  if (verb == "IC" || verb == "LOAD" || verb == "OPEN") {
    v.kind = ScriptVerb::Kind::ic;
    v.file = std::string(next_word(rest));
    if (v.file.empty()) v.error = "no file to load (BlueSky's file dialog has no place here)";
    return v;
  }
  if (verb == "RESET") {
    v.kind = ScriptVerb::Kind::reset;
    return v;
  }
  return v;
}

bool remember_shape(std::string_view command, ShapeBook& shapes) {
  std::string_view rest = command;
  const std::string verb = upper(next_word(rest));
  if (verb != "BOX" && verb != "CIRCLE") return false;
  const std::string name = upper(next_word(rest));
  std::vector<std::string> a;
  for (std::string_view w = next_word(rest); !w.empty(); w = next_word(rest)) a.emplace_back(w);
  if (name.empty() || (verb == "BOX" && a.size() < 4) || (verb == "CIRCLE" && a.size() < 3))
    return false;
  std::string args;
  const std::size_t n = verb == "BOX" ? std::min<std::size_t>(a.size(), 6) : 3;
  for (std::size_t i = 0; i < n; ++i) args += (i ? " " : "") + a[i];
  if (verb == "CIRCLE" && a.size() > 3) args += " #";  // altitudes given, dropped
  shapes[name] = args;
  return true;
}

std::string area_of_shape(std::string_view command, const ShapeBook& shapes, std::string& note) {
  note.clear();
  std::string_view rest = command;
  const std::string verb = upper(next_word(rest));
  const std::string name = upper(next_word(rest));
  if (verb != "AREA" || name.empty() || !next_word(rest).empty()) return std::string(command);
  const auto it = shapes.find(name);
  if (it == shapes.end()) return std::string(command);
  std::string args = it->second;
  if (args.ends_with(" #")) {
    args.resize(args.size() - 2);
    note = "the circle's altitude limits are not honoured (tgf's circular AREA has none)";
  }
  return "AREA " + args;
}

std::string substitute_parameters(std::string_view line, const std::vector<std::string>& args) {
  std::string out(line);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string key = "%" + std::to_string(i);
    for (std::size_t at = out.find(key); at != std::string::npos;
         at = out.find(key, at + args[i].size())) {
      out.replace(at, key.size(), args[i]);
    }
  }
  return out;
}

}  // namespace tgf::server
