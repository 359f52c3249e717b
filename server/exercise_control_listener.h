#pragma once
/// ExerciseControlListener: the UDP socket on which a simulation manager's Start/Resume and
/// Stop/Freeze PDUs arrive (dis/exercise_control.h decodes them and builds the Acknowledge).
///
/// Non-blocking: the simulation thread calls receive() at the start of each tick until it
/// returns nothing. Each datagram is acknowledged at once, to its sender. Besides the control
/// server, the only part of the server that knows sockets. Tested alone in
/// tests/server/exercise_control_listener_test.cpp (over loopback).
///
/// Security (issue 13 item 7): exercise control carries no credential, so the socket is on
/// loopback by default and any other address is refused unless allow_remote is set; with an
/// allow-list only those senders are heard (the others are dropped unanswered and counted). The
/// port is bound exclusively: a second listener on it fails instead of sharing the datagrams.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dis/exercise_control.h"
#include "dis/timestamp.h"

namespace tgf::server {

struct ExerciseControlListenerConfig {
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;  ///< 0: an ephemeral port (local_port() tells which)
  bool allow_remote = false;                 ///< permit a non-loopback address
  std::vector<std::string> allowed_senders;  ///< IP addresses heard; empty: every sender
  dis::ExerciseControlConfig control;  ///< who we are: version, exercise, site, application
  dis::TimeReference time_reference = dis::TimeReference::absolute;  ///< of the Acknowledge
};

class ExerciseControlListener {
 public:
  /// A request that named this simulation.
  struct Request {
    dis::ControlAction action = dis::ControlAction::none;  ///< freeze or resume
    std::string from;                                      ///< the sender's address
  };

  /// Binds the socket; throws tgf::Error naming the address or port.
  explicit ExerciseControlListener(const ExerciseControlListenerConfig& config);
  ~ExerciseControlListener();
  ExerciseControlListener(const ExerciseControlListener&) = delete;
  ExerciseControlListener& operator=(const ExerciseControlListener&) = delete;

  /// Reads the datagrams waiting, acknowledging each, until one asks for a freeze or a resume
  /// (returned) or none is left (nullopt). Never blocks.
  std::optional<Request> receive();

  std::uint16_t local_port() const;
  const dis::ExerciseControlCounters& counters() const { return control_.counters(); }
  /// Datagrams dropped because their sender is not on the allow-list.
  std::uint64_t refused_senders() const { return refused_senders_; }
  /// The last sender refused ("" if none).
  std::string last_refused_sender() const;

 private:
  struct Socket;  // the Boost.Asio socket and its io_context
  std::unique_ptr<Socket> socket_;
  dis::ExerciseControl control_;
  dis::TimeReference time_reference_;
  std::array<std::byte, 8192> buffer_{};
  std::uint64_t refused_senders_ = 0;
};

}  // namespace tgf::server
