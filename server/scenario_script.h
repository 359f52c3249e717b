#pragma once
/// Scenario script: BlueSky's .scn timeline -> (time, Command) entries.       BlueSky README.
///
/// Each line is `H:MM:SS.ss>COMMAND` (BlueSky's readscn: hours, minutes and seconds, seconds a
/// decimal; further ':' fields are ignored as BlueSky does), a `#` comment, or blank. As in
/// BlueSky: CR, LF or CRLF end a line, a trailing `\` continues it, `#` starts a comment
/// anywhere, `;` separates commands on one line, QUIT/EXIT end the script. Each command goes
/// through the BlueSky dialect (bluesky_dialect.h) and then through the same parser as
/// the control socket (command_parser.h), so a scenario line and a typed line mean the same. Session
/// commands (HELP, FORMAT, AUTH, QUIT) are refused. Entries are sorted by time; lines with the
/// same time keep their file order. Every error names the source and the line:
///   "arrivals.scn:12: BAD_ARG lat: '91' is out of range [-90, 90] degrees. Usage: CRE ..."
/// BlueSky's script verbs SCHEDULE, DELAY, PCALL/CALL (with %0..%9), IC and RESET are carried
/// out while reading (bluesky_script_verbs.h); the called files come from options.read_file.
/// SYN's traffic-generating forms and MCRE become the CRE lines they make, at the line's time
/// (bluesky_traffic_generators.h, seeded by options.seed).
/// With skip_unknown_verbs, lines whose verb tgf lacks (BlueSky's PAN, ZOOM, ASAS...) become
/// warnings instead, so BlueSky scenarios load. No I/O: the caller reads the file.
/// Tested in tests/server/scenario_script_test.cpp.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/command.h"

namespace tgf::server {

struct ScenarioEntry {
  double time_s = 0.0;  ///< simulation time at which to apply the command [s]
  Command command;
  int line = 0;  ///< 1-based line in the source
  int column = 0;     ///< 1-based column of the field in a YAML scenario (0: not known)
  std::string field;  ///< what the command came from: the YAML field path or the .scn verb
  /// The file the line is in when a PCALL, CALL or IC read it (empty: the scenario's own file).
  std::string source;
};

/// "SOURCE:LINE:COLUMN: FIELD: " (column and field when known): where an entry's command came
/// from, as errors and warnings about it begin. SOURCE is the entry's own file when it has
/// one (a called file's line), else `source`.
std::string scenario_entry_where(std::string_view source, const ScenarioEntry& e);

/// A scenario file another one calls (PCALL) or loads (IC): its text and the name messages give.
struct ScenarioFile {
  std::string text;
  std::string source;
};

struct ScenarioOptions {
  bool skip_unknown_verbs = false;  ///< unknown verbs become warnings rather than errors
  /// BlueSky's loading: every line tgf cannot honour (bad argument, unknown verb, verb not
  /// mapped) is a warning and the load goes on. tgf-server uses it unless --strict.
  bool lenient = false;
  /// Reads the file a PCALL/CALL or IC names (`name` as written, `from` the calling file's
  /// source); nullopt when there is none. Unset: such lines are warned bad lines.
  std::function<std::optional<ScenarioFile>(std::string_view name, std::string_view from)>
      read_file = nullptr;
  /// The seed of BlueSky's random traffic (MCRE, SYN SIMPLED: bluesky_traffic_generators.h);
  /// tgf-server gives its --seed, so a run is reproducible.
  std::uint64_t seed = 1;
  /// The server's pace (--speed): the rate FF goes back to when the script set none.
  double pace = 1.0;
};

struct ScenarioScript {
  std::vector<ScenarioEntry> entries;  ///< sorted by time_s (stable)
  std::vector<std::string> errors;     ///< "source:line: message"; empty when the file is good
  std::vector<std::string> warnings;   ///< skipped lines ("source:line: ...")
  /// "source: N lines read, M commands run, skipped: display 3 (PAN 2, ZOOM 1), ..."
  std::string summary;
  /// Skipped commands: kind ("display", "conflict-resolution", "traffic-not-mapped",
  /// "bad-argument", "unknown", ...) -> verb -> count.
  std::map<std::string, std::map<std::string, int>> skipped;
};

/// Parses a whole script; never throws. `source` names it in messages (a file name).
ScenarioScript parse_scenario(std::string_view text, std::string_view source,
                              const ScenarioOptions& options = {});

/// As parse_scenario, but throws tgf::Error listing every error when there is one.
ScenarioScript load_scenario(std::string_view text, std::string_view source,
                             const ScenarioOptions& options = {});

/// Parses a `H:MM:SS[.ss]` time stamp [s] as BlueSky does (fields beyond the third ignored);
/// false when a field is not a number or is negative.
bool parse_scenario_time(std::string_view text, double& time_s);

}  // namespace tgf::server
