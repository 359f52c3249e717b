#pragma once
/// Command -> its canonical text line, the inverse of parse_command().
///
/// For journals and saved scenarios (BlueSky's SAVEIC records every command; peers.md 1.1).
/// Generated from the command table (command_spec.h): the canonical verb, then each argument
/// read back from the member it fills (ArgSpec::extract) and written by format_argument().
/// An optional argument whose member holds the value of a default-constructed command is
/// omitted; trailing omitted ones are dropped, and when an omitted one must keep its place the
/// arguments are separated by commas ("ADDWPT KLM1,SPY,,250"), else by spaces. Values are in
/// feet, knots CAS or `M` Mach, degrees, ft/min and octal squawks, with enough decimals to stay
/// within 1e-10 degree, 1e-6 ft, 1e-6 kt. parse_command(to_text(c)) gives c back within those
/// tolerances, and to_text of that is the same line again (tests/server/command_text_test.cpp,
/// and the parser fuzz test). A new verb needs nothing here; a new ArgType needs its case in
/// format_argument() (the switch is exhaustive, so the build says so).

#include <string>

#include "server/argument.h"
#include "server/command.h"

namespace tgf::server {

std::string to_text(const Command& command);

/// The text of one parsed value of `type` that parse_argument() reads back as the same value
/// ("" for monostate, except a wind altitude's, which is '*').
std::string format_argument(ArgType type, const ArgValue& value);

}  // namespace tgf::server
