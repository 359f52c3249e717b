#pragma once
/// ControlSession: one control-socket client (socket, capped line buffer, ordered replies).
///
/// After Boost.Asio's server3 `connection` and the timeouts example (STYLE.md anchor 2). Runs
/// entirely on the strand that is its socket's executor, so it needs no mutex; the thread model
/// is the server's business. Per line: split (line_splitter.h), parse (command_parser.h), then
/// answer session commands (HELP, FORMAT, AUTH, QUIT) at once and post the others to the
/// CommandQueue; the simulation's reply comes back through deliver(). Replies go out in the
/// order of the lines, one line each, in the session's format (TEXT or JSON).
///
/// Protection against bad clients:
///   - a line longer than max_line_bytes is answered ERR LINE_TOO_LONG and discarded;
///   - non-text bytes are answered ERR BAD_LINE;
///   - at most max_pending replies outstanding (queued in the simulation or not yet written) and
///     max_output_bytes of unsent replies: beyond either the session stops reading (TCP
///     back-pressure: a flooding client waits, nothing is dropped, memory stays bounded);
///   - the shared CommandQueue full: ERR BUSY (its reject_new policy);
///   - with a token: only AUTH and QUIT before authentication, a wrong token closes the
///     session (logged), and no AUTH within auth_timeout closes it; an AUTH from an address
///     with failures behind it is judged only after its back-off (auth_throttle.h), reading
///     paused meanwhile;
///   - a write that does not finish within write_timeout (a client that never reads) closes it;
///   - idle_timeout (default 300 s; 0: none) closes a session that sends nothing.
/// Lifetime: shared_ptr (enable_shared_from_this); every pending operation holds `self`, and
/// after close() nothing new starts, so the object goes away once the last handler returns.
/// Tested in tests/server/control_server_test.cpp over real loopback sockets.

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "server/auth_throttle.h"
#include "server/command_queue.h"
#include "server/line_splitter.h"
#include "server/reply.h"
#include "server/session_stats.h"

namespace tgf::server {

/// Per-session limits and settings (part of ControlConfig).
struct SessionLimits {
  std::size_t max_line_bytes = 1024;                ///< longest accepted line [bytes]
  std::size_t max_pending = 64;                     ///< replies outstanding before reading pauses
  std::size_t max_output_bytes = 1 << 16;           ///< unsent reply bytes before reading pauses
  std::chrono::milliseconds auth_timeout{10'000};   ///< time to send AUTH when a token is set
  std::chrono::milliseconds write_timeout{10'000};  ///< longest a write may take
  /// Close after this long without input; 0: never. [PROPOSED] 300 s (issue 13 item 2: "a few
  /// minutes"; a pilot position sends at least a query that often, idle clients free the slot).
  std::chrono::milliseconds idle_timeout{300'000};
  std::string token;  ///< shared secret; empty: no AUTH needed
};

/// What every session of one server shares: the AUTH back-off per address and the counters
/// STATUS reports.
struct SessionShared {
  AuthThrottle throttle;
  SessionStats stats;
};

/// Lets replies reach sessions only while the server (and its io_context) exists: the
/// simulation thread may drain the queue after the server is gone.
struct DeliveryGate {
  std::mutex mutex;
  bool open = true;
};

class ControlSession : public std::enable_shared_from_this<ControlSession> {
 public:
  using OnClosed = std::function<void(const std::shared_ptr<ControlSession>&)>;

  /// @param socket connected socket whose executor is this session's strand
  ControlSession(boost::asio::ip::tcp::socket socket, const SessionLimits& limits,
                 CommandQueue& queue, std::shared_ptr<DeliveryGate> gate,
                 std::shared_ptr<SessionShared> shared, OnClosed on_closed);
  ControlSession(const ControlSession&) = delete;
  ControlSession& operator=(const ControlSession&) = delete;

  /// Starts reading. Call once, after construction.
  void start();
  /// Closes the session from any thread (posts to the strand).
  void stop();
  /// Sends one reply line unprompted, then closes (e.g. "too many sessions"). Any thread.
  void refuse(Reply reply);

 private:
  struct Slot {
    bool ready = false;
    std::string line;  ///< encoded reply with its "\n"
  };

  void do_read();
  void process_input();
  void handle_line(std::string_view line);
  void handle_command(Command&& command);
  void answer_session_command(const Command& command);
  void answer_now(const Reply& reply);
  void fill(std::uint64_t id, ReplyFormat format, const Reply& reply);
  void flush();
  void do_write();
  bool can_read() const;
  void arm_timer();
  void on_timer();
  void close();

  boost::asio::ip::tcp::socket socket_;
  boost::asio::steady_timer timer_;
  const SessionLimits& limits_;
  CommandQueue& queue_;
  std::shared_ptr<DeliveryGate> gate_;
  std::shared_ptr<SessionShared> shared_;
  OnClosed on_closed_;
  std::string peer_;  ///< the client's IP address

  LineSplitter splitter_;
  std::array<char, 4096> read_buf_{};
  std::string_view unprocessed_;  ///< read but not yet split (reading paused mid-buffer)
  bool reading_ = false;          ///< an async read is in flight
  bool processing_ = false;       ///< inside process_input() (no re-entry from flush())

  std::deque<Slot> slots_;      ///< replies in line order, oldest first
  std::uint64_t front_id_ = 0;  ///< id of slots_.front()
  std::string out_;             ///< replies ready to write
  std::string writing_buf_;     ///< the buffer of the write in flight
  bool writing_ = false;

  ReplyFormat format_ = ReplyFormat::text;
  bool authenticated_ = false;
  bool quitting_ = false;  ///< QUIT seen: close once the replies are written
  bool closed_ = false;
  std::optional<Command> deferred_auth_;  ///< an AUTH waiting for its address's back-off
  std::chrono::steady_clock::time_point started_, last_input_, write_started_, auth_at_;
};

}  // namespace tgf::server
