#pragma once
/// Reply: the one answer line to one command, as text (`OK ...` / `ERR <code> <message>`) or JSON.
///
/// Error codes are classed (STYLE.md item 11, after BlueSky's stack): the parser's
/// (UNKNOWN_VERB, BAD_ARG, ARG_COUNT), the session's (BAD_LINE, LINE_TOO_LONG, AUTH, BUSY) and the
/// simulation handler's (UNKNOWN_CALLSIGN, UNKNOWN_TYPE, UNKNOWN_WAYPOINT, DUPLICATE, REJECTED).
/// Every ERR means the command changed nothing. The text form is one line: the message never
/// holds a newline (encode() replaces control characters). The JSON form is one compact object:
///   {"ok":true,"message":"...","data":{...}}   {"ok":false,"error":"BAD_ARG","message":"..."}
/// Tested in tests/server/reply_test.cpp (JSON read back with nlohmann-json).

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "server/command.h"

namespace tgf::server {

enum class ErrorCode {
  unknown_verb,      ///< UNKNOWN_VERB: no such command
  bad_arg,           ///< BAD_ARG: an argument does not parse or is out of range (usage appended)
  arg_count,         ///< ARG_COUNT: too few or too many arguments (usage appended)
  bad_line,          ///< BAD_LINE: the line holds bytes that are not printable text
  line_too_long,     ///< LINE_TOO_LONG: the line exceeds the session's cap; it is discarded
  auth,              ///< AUTH: authentication required or wrong token
  busy,              ///< BUSY: the command queue is full (policy reject_new); nothing was queued
  not_allowed,       ///< NOT_ALLOWED: valid command in the wrong place (e.g. HELP in a scenario)
  unknown_callsign,  ///< UNKNOWN_CALLSIGN: no aircraft with that callsign (handler)
  unknown_type,      ///< UNKNOWN_TYPE: no aircraft type with that code (handler)
  unknown_waypoint,  ///< UNKNOWN_WAYPOINT: no waypoint with that name (handler)
  duplicate,         ///< DUPLICATE: an aircraft with that callsign exists (handler)
  rejected,          ///< REJECTED: well formed but impossible (above the ceiling...) (handler)
  wrong_partition,   ///< WRONG_PARTITION: the callsign belongs to another --partition process
  unreachable,       ///< UNREACHABLE: tgf-router could not reach a partition's server
  internal,          ///< INTERNAL: the handler failed unexpectedly; the command did nothing
};

/// "UNKNOWN_VERB", "BAD_ARG", ... as they appear on the wire.
std::string_view to_string(ErrorCode code);

struct Reply {
  bool ok = true;
  ErrorCode code = ErrorCode::internal;  ///< meaningful only when !ok
  std::string message;                   ///< one line of human-readable text
  nlohmann::json data;                   ///< structured details for JSON clients (may be null)

  static Reply success(std::string message, nlohmann::json data = nullptr) {
    return {true, ErrorCode::internal, std::move(message), std::move(data)};
  }
  static Reply error(ErrorCode code, std::string message) {
    return {false, code, std::move(message), nullptr};
  }
};

/// The reply as one line in the given format, without the line terminator.
std::string encode(const Reply& reply, ReplyFormat format);

}  // namespace tgf::server
