#include "server/reply.h"

namespace tgf::server {

std::string_view to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::unknown_verb:
      return "UNKNOWN_VERB";
    case ErrorCode::bad_arg:
      return "BAD_ARG";
    case ErrorCode::arg_count:
      return "ARG_COUNT";
    case ErrorCode::bad_line:
      return "BAD_LINE";
    case ErrorCode::line_too_long:
      return "LINE_TOO_LONG";
    case ErrorCode::auth:
      return "AUTH";
    case ErrorCode::busy:
      return "BUSY";
    case ErrorCode::not_allowed:
      return "NOT_ALLOWED";
    case ErrorCode::unknown_callsign:
      return "UNKNOWN_CALLSIGN";
    case ErrorCode::unknown_type:
      return "UNKNOWN_TYPE";
    case ErrorCode::unknown_waypoint:
      return "UNKNOWN_WAYPOINT";
    case ErrorCode::duplicate:
      return "DUPLICATE";
    case ErrorCode::rejected:
      return "REJECTED";
    case ErrorCode::wrong_partition:
      return "WRONG_PARTITION";
    case ErrorCode::unreachable:
      return "UNREACHABLE";
    case ErrorCode::internal:
      return "INTERNAL";
  }
  return "INTERNAL";
}

namespace {

/// One line of printable text: control characters (CR, LF, ...) become spaces, so a message can
/// never split the reply or forge a second one.
std::string one_line(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) c = ' ';
  }
  return out;
}

}  // namespace

std::string encode(const Reply& reply, ReplyFormat format) {
  if (format == ReplyFormat::json) {
    nlohmann::json j;
    j["ok"] = reply.ok;
    if (!reply.ok) j["error"] = to_string(reply.code);
    j["message"] = reply.message;
    if (!reply.data.is_null()) j["data"] = reply.data;
    // dump() escapes control characters; replace invalid UTF-8 rather than throw.
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  std::string line = reply.ok ? "OK" : "ERR ";
  if (!reply.ok) line += to_string(reply.code);
  if (!reply.message.empty()) {
    line += ' ';
    line += one_line(reply.message);
  }
  return line;
}

}  // namespace tgf::server
