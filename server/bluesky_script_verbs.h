#pragma once
/// BlueSky's script verbs: the ones a .scn reader carries out while reading, because they make
/// more script lines (reference: BlueSky's bluesky/stack/simstack.py: schedule, delay, pcall,
/// merge, ic; read, not copied):
///   SCHEDULE time cmd        cmd at the absolute simulation time (now, if that is past)
///   DELAY dt cmd             cmd dt seconds after the line's time
///   PCALL file [REL|ABS] [arg ...], CALL: the file's lines merged, their times relative to the
///                            line's (REL, the default) or absolute (ABS; times already past
///                            run at the line's time); %0, %1, ... in its commands become the
///                            arguments. BlueSky's own code swaps REL and ABS (simstack.py
///                            `isrelative = ... == 'ABS'`); tgf follows its documentation.
///   IC file                  RESET, then the file's lines from the line's time on
///   RESET                    every aircraft deleted, the wind calm, no deletion area; the
///                            script's lines after its time are dropped (BlueSky clears its
///                            stack; lines of its time were stacked already and still run)
///   BOX name lat lon lat lon [top bottom], CIRCLE name lat lon radius_nm: still skipped as
///                            display, but remembered, so that `AREA name` is that box or circle
///                            (the deletion area, command AREA; a circle's altitudes are dropped)
/// Times take BlueSky's forms (seconds, or [H:]MM:SS[.ss]). Pure: scenario_script.cpp reads the
/// files through ScenarioOptions::read_file. Tested in tests/server/bluesky_script_verbs_test.cpp.

#include <string>
#include <string_view>
#include <vector>

#include <map>

namespace tgf::server {

struct ScriptVerb {
  enum class Kind { none, schedule, delay, pcall, ic, reset };
  Kind kind = Kind::none;
  std::string verb;            ///< upper case, as found (CALL for CALL)
  double time_s = 0.0;         ///< SCHEDULE: absolute time; DELAY: the delay [s]
  std::string command;         ///< SCHEDULE, DELAY: the command to run
  std::string file;            ///< PCALL, IC
  bool absolute = false;       ///< PCALL ABS
  std::vector<std::string> args;  ///< PCALL: %0, %1, ...
  std::string error;           ///< set when the line is malformed (the verb is known)
};

/// Recognises a script verb at the start of `command` (one command, no time stamp); kind none
/// when it is another verb.
ScriptVerb parse_script_verb(std::string_view command);

/// The shapes BOX and CIRCLE defined so far: name (upper case) -> the AREA arguments.
using ShapeBook = std::map<std::string, std::string>;

/// Remembers a BOX or CIRCLE command's shape; false when `command` is neither (or malformed).
bool remember_shape(std::string_view command, ShapeBook& shapes);

/// `AREA name` of a remembered shape as the AREA command of its box or circle; the command
/// unchanged otherwise. `note` tells what was dropped (a circle's altitudes), else empty.
std::string area_of_shape(std::string_view command, const ShapeBook& shapes, std::string& note);

/// `line` with %0, %1, ... replaced by args[0], args[1], ... (BlueSky's merge: in order, so
/// %1 is replaced before %10 would be).
std::string substitute_parameters(std::string_view line, const std::vector<std::string>& args);

/// BlueSky's 'time' argument: seconds (a decimal) or [H:]MM:SS[.ss]; false when not a time.
bool parse_bluesky_time(std::string_view text, double& s);

}  // namespace tgf::server
