#pragma once
/// ControlServer: the control socket's acceptor and threads; the only file that knows them.
///
/// After Boost.Asio's server3 (STYLE.md anchor 2): owns one io_context run by `threads`
/// threads, accepts TCP clients, gives each a strand (make_strand) and a ControlSession, keeps
/// the set of live sessions (http/server's connection_manager) so stop() closes the acceptor and
/// every session and the threads return by themselves. Commands go to the CommandQueue that the
/// simulation drains (command_queue.h).
///
/// Security: loopback (127.0.0.1) by default. Listening on any other address without a token
/// is refused at construction (tgf::Error) unless allow_remote_without_token is set; with a
/// token (at least kMinTokenLength characters) every session must send `AUTH <token>` first,
/// failed attempts are logged and backed off per address (auth_throttle.h). Beyond
/// max_sessions a new client gets `ERR BUSY` and is closed; loopback_reserved of those slots
/// only a loopback client gets, so remote clients cannot lock the local operator out (issue 13
/// item 2, after Redis's protected mode). The port is bound exclusively: a second server on it
/// fails. Tested in tests/server/control_server_test.cpp (127.0.0.1 only).

#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "server/command_queue.h"
#include "server/control_session.h"
#include "server/log_throttle.h"

namespace tgf::server {

/// Default TCP port of the control socket. [PROPOSED] (DIS uses 3000; this stays clear of it.)
inline constexpr std::uint16_t kDefaultControlPort = 5757;
/// Shortest token accepted. [PROPOSED] 16: NIST SP 800-63B 5.1.1 asks at least 8 characters of
/// a memorised secret; a shared token sits in a file or the environment and is not memorised,
/// so twice that (16 random printable characters are about 100 bits).
inline constexpr std::size_t kMinTokenLength = 16;

struct ControlConfig {
  std::string address = "127.0.0.1";         ///< IPv4 or IPv6 address to listen on
  std::uint16_t port = kDefaultControlPort;  ///< 0: any free port (see ControlServer::port())
  bool allow_remote_without_token = false;   ///< permit a non-loopback address with no token
  std::size_t max_sessions = 64;             ///< clients at once
  std::size_t loopback_reserved = 1;  ///< of max_sessions, slots only loopback clients get
  int threads = 1;                           ///< I/O threads
  SessionLimits session;                     ///< per-session limits, token included
};

/// Whether a new client finds a slot: `open` sessions are served, the client is or is not on
/// loopback. Remote clients get max_sessions - loopback_reserved slots, loopback ones all.
bool session_slot_free(const ControlConfig& config, std::size_t open, bool from_loopback);

class ControlServer {
 public:
  /// Validates the configuration, binds and listens (nothing runs until start()).
  /// Throws tgf::Error naming the field (bad address, remote without token, port in use...).
  ControlServer(ControlConfig config, CommandQueue& queue);
  /// stop()s. The queue may still hold commands from sessions; their replies are dropped.
  ~ControlServer();
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  /// Starts accepting and the I/O threads.
  void start();
  /// Closes the acceptor and every session, then joins the threads. Idempotent; any thread
  /// except the server's own.
  void stop();

  /// The port actually bound (useful with port 0).
  std::uint16_t port() const { return port_; }
  /// Sessions served now (clients being turned away with ERR BUSY excluded).
  std::size_t session_count() const;
  const ControlConfig& config() const { return config_; }
  /// The counters STATUS reports (open sessions, refusals, timeouts, failed AUTHs).
  std::shared_ptr<const SessionStats> session_stats() const {
    return {shared_, &shared_->stats};
  }

 private:
  void do_accept();
  void remove(const std::shared_ptr<ControlSession>& session);

  const ControlConfig config_;
  CommandQueue& queue_;
  std::shared_ptr<DeliveryGate> gate_ = std::make_shared<DeliveryGate>();
  std::shared_ptr<SessionShared> shared_ = std::make_shared<SessionShared>();
  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::uint16_t port_ = 0;
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::set<std::shared_ptr<ControlSession>> sessions_;  ///< served; guarded by mutex_
  std::set<std::shared_ptr<ControlSession>> refused_;   ///< being turned away; guarded by mutex_
  bool stopped_ = false;                                ///< guarded by mutex_
  LogThrottle busy_log_{std::chrono::seconds(1)};       ///< accept handler only (one strand)
};

}  // namespace tgf::server
