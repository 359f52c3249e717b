#include "server/scenario_script.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "core/error.h"
#include "core/excerpt.h"
#include "server/bluesky_dialect.h"
#include "server/bluesky_script_verbs.h"
#include "server/bluesky_traffic_generators.h"
#include "server/argument.h"
#include "server/command_parser.h"
#include "server/reply.h"

namespace tgf::server {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

}  // namespace

std::string scenario_entry_where(std::string_view source, const ScenarioEntry& e) {
  std::string out = fmt::format("{}:{}", e.source.empty() ? source : e.source, e.line);
  if (e.column > 0) out += fmt::format(":{}", e.column);
  out += ": ";
  if (!e.field.empty()) out += e.field + ": ";
  return out;
}

bool parse_scenario_time(std::string_view text, double& time_s) {
  text = trim(text);
  std::string_view fields[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t c = text.find(':');
    if (c == std::string_view::npos && i < 2) return false;
    fields[i] = trim(text.substr(0, c));
    text = c == std::string_view::npos ? std::string_view{} : text.substr(c + 1);
  }
  if (!all_digits(fields[0]) || fields[0].size() > 6 || !all_digits(fields[1]) ||
      fields[1].size() > 6) {
    return false;
  }
  const std::string_view ss = fields[2];
  const std::size_t dot = ss.find('.');
  const std::string_view whole = ss.substr(0, dot);
  const std::string_view frac = dot == std::string_view::npos ? std::string_view{} : ss.substr(dot + 1);
  if ((whole.empty() && frac.empty()) || whole.size() > 6 || (!whole.empty() && !all_digits(whole)) ||
      (!frac.empty() && !all_digits(frac))) {
    return false;
  }
  int h = 0, m = 0, s = 0;
  std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), h);
  std::from_chars(fields[1].data(), fields[1].data() + fields[1].size(), m);
  std::from_chars(whole.data(), whole.data() + whole.size(), s);
  double f = 0.0;
  if (!frac.empty()) {
    const std::string digits(frac.substr(0, 9));
    f = std::stod(digits) / std::pow(10.0, static_cast<double>(digits.size()));
  }
  time_s = h * 3600.0 + m * 60.0 + s + f;
  return true;
}

namespace {

struct SourceLine {
  int line_no = 0;
  std::string text;
};

// BlueSky's readscn: CR, LF or CRLF end lines; '\\' at the end continues; '#' comments.
std::vector<SourceLine> logical_lines(std::string_view text) {
  std::vector<SourceLine> out;
  std::string pending;
  int pending_line = 0, line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const std::size_t end = text.find_first_of("\r\n");
    std::string_view raw = text.substr(0, end);
    if (end == std::string_view::npos) {
      text = {};
    } else {
      const bool crlf = text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n';
      text.remove_prefix(end + (crlf ? 2 : 1));
    }
    std::string_view line = trim(raw);
    if (pending.empty() && (line.empty() || line.front() == '#')) continue;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = trim(line.substr(0, hash));
    if (pending.empty()) pending_line = line_no;
    if (!line.empty() && line.back() == '\\') {
      pending += std::string(trim(line.substr(0, line.size() - 1))) + " ";
      continue;
    }
    pending += std::string(line);
    if (!trim(pending).empty()) out.push_back({pending_line, pending});
    pending.clear();
  }
  if (!trim(pending).empty()) out.push_back({pending_line, pending});
  return out;
}

}  // namespace

namespace {

// [PROPOSED] PCALL/IC nesting: BlueSky has no limit (a file calling itself recurses until
// Python's stack overflows); 16 levels are far more than any scenario uses.
constexpr int kMaxCallDepth = 16;

// Reads one file's lines into the script; PCALL and IC read other files through it.
class Reader {
 public:
  Reader(const ScenarioOptions& options, ScenarioScript& script)
      : options_(options),
        script_(script),
        random_(options.seed),
        last_rate_(fmt::format("{}", options.pace)) {}

  // `offset`: added to the file's times; `not_before`: earlier times run then (PCALL's
  // merge); `args`: %0.. substitutions.
  void read(std::string_view text, std::string_view source, double offset, double not_before,
            const std::vector<std::string>& args, int depth) {
    const std::vector<SourceLine> lines = logical_lines(text);
    lines_read_ += lines.size();
    const int generation = generation_;
    for (const SourceLine& src : lines) {
      const int line_no = src.line_no;
      const std::string_view line = trim(src.text);
      const std::size_t gt = line.find('>');
      if (gt == std::string_view::npos) {
        report(source, line_no, "bad-line", "-", "expected HH:MM:SS.ss>COMMAND", true);
        continue;
      }
      double t = 0.0;
      if (!parse_scenario_time(line.substr(0, gt), t)) {
        report(source, line_no, "bad-line", "-",
               fmt::format("bad time '{}' (expected HH:MM:SS or HH:MM:SS.ss)", line.substr(0, gt)),
               true);
        continue;
      }
      t = std::max(t + offset, not_before);
      // An IC, RESET or SYN dropped the lines after its time; BlueSky had already stacked
      // those at its time (simstack.checkscen), so they still run.
      if (generation != generation_ && t > cut_s_ + 1e-9) continue;
      const std::string rest_text =
          args.empty() ? std::string(line.substr(gt + 1)) : substitute_parameters(line.substr(gt + 1), args);
      std::string_view rest = rest_text;
      while (true) {
        const std::size_t semi = rest.find(';');
        const std::string_view one = trim(rest.substr(0, semi));
        rest = semi == std::string_view::npos ? std::string_view{} : rest.substr(semi + 1);
        if (!one.empty()) command(one, t, source, line_no, depth);
        if (semi == std::string_view::npos) break;
      }
    }
  }

  std::size_t lines_read() const { return lines_read_; }
  int run() const { return run_; }

 private:
  void report(std::string_view source, int line_no, std::string_view kind, std::string_view verb,
              std::string_view message, bool error) {
    if (!kind.empty()) ++script_.skipped[std::string(kind)][std::string(verb)];
    const std::string m = fmt::format("{}:{}: {}", source, line_no, message);
    if (error && !options_.lenient) {
      script_.errors.push_back(m);
    } else {
      script_.warnings.push_back(m);
    }
  }

  // The file an entry names in later messages: its own when a PCALL/CALL/IC read it.
  static std::string called_source(std::string_view source, int depth) {
    return depth > 0 ? std::string(source) : std::string{};
  }

  // Drops what the script would run after t (BlueSky's reset clears its stack).
  void drop_after(double t) {
    ++generation_;
    cut_s_ = t;
    std::erase_if(script_.entries, [t](const ScenarioEntry& e) { return e.time_s > t + 1e-9; });
  }

  // Reads a called or loaded file; false (reported) when it cannot.
  struct CalledFile {
    ScenarioFile file;
    std::vector<std::string> args;
  };
  // The file a PCALL/CALL/IC names, or nullopt with the line reported.
  std::optional<CalledFile> find_called(const ScriptVerb& v, std::string_view source, int line_no,
                                        int depth) {
    if (depth >= kMaxCallDepth) {
      report(source, line_no, "bad-argument", v.verb,
             fmt::format("{}: calls nested deeper than {} files", v.verb, kMaxCallDepth), true);
      return std::nullopt;
    }
    std::optional<ScenarioFile> file;
    std::vector<std::string> args = v.args;
    if (options_.read_file) file = options_.read_file(v.file, source);
    if (!file && options_.read_file && !args.empty()) {
      // BlueSky's procedure call "CALL KL204 myproc" means "CALL myproc KL204".
      file = options_.read_file(args.front(), source);
      if (file) args.front() = v.file;
    }
    if (!file) {
      report(source, line_no, "bad-argument", v.verb,
             fmt::format("{}: no scenario file '{}'", v.verb, v.file), true);
      return std::nullopt;
    }
    return CalledFile{std::move(*file), std::move(args)};
  }

  void call(const CalledFile& c, double t, double not_before, int depth) {
    read(c.file.text, c.file.source, t, not_before, c.args, depth + 1);
  }

  // BlueSky's FF [time] (simulation.py fastforward): run, as fast as it can, for `time`
  // seconds or for good. tgf: OP and RATE at its highest; after the time, RATE back to the
  // script's last RATE (1 when it set none). Under --fast-time RATE changes nothing.
  bool fast_forward(std::string_view one, double t, std::string_view source, int line_no,
                    int depth) {
    std::vector<std::string_view> w;
    for (std::string_view r = one; !r.empty();) {
      const std::size_t n = r.find_first_of(" ,\t");
      if (n != 0) w.push_back(r.substr(0, n));
      r = n == std::string_view::npos ? std::string_view{} : r.substr(n + 1);
    }
    std::string verb(w.empty() ? std::string_view{} : w[0]);
    std::transform(verb.begin(), verb.end(), verb.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    if (verb != "FF" && verb != "FWD") return false;
    double dt = 0.0;
    if (w.size() > 2 || (w.size() == 2 && (!parse_bluesky_time(w[1], dt) || dt <= 0.0))) {
      report(source, line_no, "bad-argument", verb,
             fmt::format("{}: expected FF [time] (seconds or [HH:]MM:SS)", verb), true);
      return true;
    }
    const std::string back = last_rate_;
    command("OP", t, source, line_no, depth);
    command(fmt::format("RATE {}", kLimits.max_rate), t, source, line_no, depth);
    if (w.size() == 2) command("RATE " + back, t + dt, source, line_no, depth);
    last_rate_ = back;  // the fast-forward is not the script's own rate
    return true;
  }

  void command(std::string_view one, double t, std::string_view source, int line_no, int depth) {
    if (quit_s_ && t > *quit_s_) return;  // after QUIT: never run in BlueSky either
    const ScriptVerb sv = parse_script_verb(one);
    if (sv.kind != ScriptVerb::Kind::none) {
      if (!sv.error.empty()) {
        report(source, line_no, "bad-argument", sv.verb, fmt::format("{}: {}", sv.verb, sv.error),
               true);
        return;
      }
      switch (sv.kind) {
        case ScriptVerb::Kind::schedule:
          command(sv.command, std::max(sv.time_s, t), source, line_no, depth);
          return;
        case ScriptVerb::Kind::delay:
          command(sv.command, t + sv.time_s, source, line_no, depth);
          return;
        case ScriptVerb::Kind::pcall:
          if (const auto c = find_called(sv, source, line_no, depth))
            call(*c, sv.absolute ? 0.0 : t, t, depth);
          return;
        case ScriptVerb::Kind::ic:
        case ScriptVerb::Kind::reset: {
          // An IC whose file is missing is a bad line that resets nothing.
          std::optional<CalledFile> c;
          if (sv.kind == ScriptVerb::Kind::ic && !(c = find_called(sv, source, line_no, depth)))
            return;
          drop_after(t);
          script_.entries.push_back({t, Command{ResetSimulation{}}, line_no, 0, sv.verb,
                                     called_source(source, depth)});
          ++run_;
          if (c) call(*c, t, t, depth);
          return;
        }
        case ScriptVerb::Kind::none:
          break;
      }
    }
    if (fast_forward(one, t, source, line_no, depth)) return;
    if (GeneratedTraffic g = generate_bluesky_traffic(one, random_); g.handled) {
      if (!g.error.empty()) {
        report(source, line_no, "traffic-not-mapped", g.verb, fmt::format("{}: {}", g.verb, g.error),
               true);
        return;
      }
      for (const std::string& n : g.notes)
        script_.warnings.push_back(fmt::format("{}:{}: {}: {}", source, line_no, g.verb, n));
      if (g.reset) {  // BlueSky's sim.reset(), as RESET: traffic deleted, later lines dropped
        drop_after(t);
        script_.entries.push_back({t, Command{ResetSimulation{}}, line_no, 0, g.verb,
                                   called_source(source, depth)});
        ++run_;
      }
      for (const std::string& c : g.commands) command(c, t, source, line_no, depth);
      return;
    }
    remember_shape(one, shapes_);  // BOX, CIRCLE: display verbs, but AREA may name them
    std::string shape_note;
    const std::string area = area_of_shape(one, shapes_, shape_note);
    if (!shape_note.empty())
      script_.warnings.push_back(fmt::format("{}:{}: AREA: {}", source, line_no, shape_note));
    DialectResult d = translate_bluesky(area, waypoint_counter_);
    if (d.quit) {
      quit_s_ = t;
      script_.warnings.push_back(fmt::format(
          "{}:{}: {}: the script ends here (later lines are not run); the run itself ends "
          "at --duration", source, line_no, d.verb));
    } else if (d.skip == SkipKind::unknown) {
      const std::string verb = d.verb.empty() ? excerpt(one.substr(0, 32)) : d.verb;
      if (options_.skip_unknown_verbs || options_.lenient) {
        ++script_.skipped["unknown"][verb];
        script_.warnings.push_back(fmt::format(
            "{}:{}: skipped: UNKNOWN_VERB no command '{}' (HELP lists them)", source, line_no,
            verb));
      } else {
        report(source, line_no, "unknown", verb,
               fmt::format("UNKNOWN_VERB no command '{}' (HELP lists them)", verb), true);
      }
    } else if (d.skip != SkipKind::none) {
      const std::string_view why = d.skip == SkipKind::display ? "only changes BlueSky's display"
                                   : d.skip == SkipKind::conflict_resolution
                                       ? "conflict resolution is not a traffic generator's job"
                                       : "changes traffic in BlueSky; not mapped onto tgf yet";
      ++script_.skipped[std::string(to_string(d.skip))][d.verb];
      const std::string m = fmt::format("{}:{}: skipped {} ({}): {}", source, line_no, d.verb,
                                        to_string(d.skip), why);
      if (d.skip == SkipKind::traffic && !options_.lenient && !options_.skip_unknown_verbs) {
        script_.errors.push_back(m);
      } else {
        script_.warnings.push_back(m);
      }
    } else {
      for (const std::string& n : d.notes)
        script_.warnings.push_back(fmt::format("{}:{}: {}: {}", source, line_no, d.verb, n));
      for (const std::string& tl : d.lines) {
        ParseResult parsed = parse_command(tl);
        if (auto* err = std::get_if<ParseError>(&parsed)) {
          report(source, line_no, "bad-argument", d.verb,
                 fmt::format("{}: {} {}", d.verb, to_string(err->code), err->message), true);
          continue;
        }
        Command& cmd = std::get<Command>(parsed);
        if (is_session_command(cmd)) {
          report(source, line_no, "session", d.verb,
                 "NOT_ALLOWED session commands (HELP, FORMAT, AUTH) have no place in a "
                 "scenario",
                 true);
          continue;
        }
        if (const auto* rate = std::get_if<SetRate>(&cmd)) last_rate_ = fmt::format("{}", rate->factor);
        script_.entries.push_back(
            {t, std::move(cmd), line_no, 0, d.verb, called_source(source, depth)});
        ++run_;
      }
    }
  }

  const ScenarioOptions& options_;
  ScenarioScript& script_;
  int run_ = 0, waypoint_counter_ = 0, generation_ = 0;
  double cut_s_ = 0.0;  // the time of the last IC, RESET or SYN (generation_ counts them)
  std::size_t lines_read_ = 0;
  std::optional<double> quit_s_;
  ShapeBook shapes_;
  ScenarioRandom random_;
  std::string last_rate_;  // the script's last RATE/RTF/DTMULT factor, else the pace (FF goes back)
};

}  // namespace

ScenarioScript parse_scenario(std::string_view text, std::string_view source,
                              const ScenarioOptions& options) {
  ScenarioScript script;
  Reader reader(options, script);
  reader.read(text, source, 0.0, 0.0, {}, 0);
  const auto& skipped = script.skipped;
  std::stable_sort(
      script.entries.begin(), script.entries.end(),
      [](const ScenarioEntry& a, const ScenarioEntry& b) { return a.time_s < b.time_s; });
  std::string summary =
      fmt::format("{}: {} lines read, {} commands run", source, reader.lines_read(), reader.run());
  if (!skipped.empty()) {
    summary += ", skipped:";
    bool first_kind = true;
    for (const auto& [kind, verbs] : skipped) {
      int total = 0;
      std::string detail;
      for (const auto& [verb, n] : verbs) {
        total += n;
        detail += fmt::format("{}{} {}", detail.empty() ? "" : ", ", verb, n);
      }
      summary += fmt::format("{} {} {} ({})", first_kind ? "" : ";", kind, total, detail);
      first_kind = false;
    }
  }
  script.summary = std::move(summary);
  return script;
}

ScenarioScript load_scenario(std::string_view text, std::string_view source,
                             const ScenarioOptions& options) {
  ScenarioScript script = parse_scenario(text, source, options);
  if (!script.errors.empty()) {
    std::string all = fmt::format("{}: {} error(s) in scenario", source, script.errors.size());
    for (const std::string& e : script.errors) all += "\n  " + e;
    throw Error(all);
  }
  return script;
}

}  // namespace tgf::server
