#pragma once
/// RouterSession: one client session of tgf-router (docs/multi-host.md). It answers each line
/// as a tgf-server session would, with N partition servers behind it:
///   - session verbs (AUTH, FORMAT, HELP, QUIT) and lines that do not parse: answered here, by
///     the server's own parser and session handlers, with the same shared token;
///   - a verb with a callsign (CRE, HDG, POS, DEL, ...): forwarded to the partition that owns
///     the callsign (partition.h), its reply passed back;
///   - a verb for the whole simulation (LIST, STATUS, PAUSE, OP, RATE, WIND, DEFWPT): sent to
///     every partition, then the replies merged into one (LIST: every aircraft; STATUS: the sum
///     of the aircraft, the spread of the partitions' times and each one's line).
/// A partition that cannot be reached answers ERR UNREACHABLE naming it, within the timeout,
/// and the others still do the command (their part is in the message). The server list is in
/// partition order: the i-th --server runs --partition i/N. No I/O here beyond the Upstreams.
/// Tested in tests/multihost/.

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "server/command.h"
#include "server/reply.h"
#include "upstream.h"

namespace tgf::router {

struct RouterConfig {
  std::vector<Endpoint> servers;                ///< partition i+1 of servers.size()
  std::string token;                            ///< the exercise's control token ("" = none)
  std::chrono::milliseconds timeout{2000};      ///< per connect and per reply
};

class RouterSession {
 public:
  explicit RouterSession(const RouterConfig& config);
  /// The reply line (without terminator) to one client line; empty for a blank line.
  std::string handle(std::string_view line);
  /// QUIT was answered: close after writing the reply.
  bool quitting() const { return quitting_; }

 private:
  server::Reply route(const server::Command& command, const std::string& line);
  server::Reply fan_out(const server::Command& command, const std::string& line);
  std::string partition_name(std::size_t i) const;

  const RouterConfig& config_;
  std::vector<std::unique_ptr<Upstream>> upstreams_;
  server::ReplyFormat format_ = server::ReplyFormat::text;
  bool authenticated_;
  bool quitting_ = false;
};

}  // namespace tgf::router
