#pragma once
/// Upstream: the router's connection to one partition's tgf-server (POSIX TCP, blocking with
/// deadlines). Connects on first use (AUTH with the shared token, then FORMAT JSON, so replies
/// carry their data), and after any failure drops the connection, so the next request connects
/// again: a restarted partition is picked up without restarting the router. Requests are split
/// in send() and receive() so a fan-out writes to every partition before waiting for any.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "server/reply.h"

namespace tgf::router {

struct Endpoint {
  std::string host;
  std::uint16_t port = 0;
  std::string text() const;
};

class Upstream {
 public:
  Upstream(Endpoint endpoint, std::string token, std::chrono::milliseconds timeout);
  ~Upstream();
  Upstream(const Upstream&) = delete;
  Upstream& operator=(const Upstream&) = delete;

  /// Sends one line (connecting first if needed); false with error() set on failure.
  bool send(const std::string& line);
  /// The reply to the line sent, or nullopt with error() set (the connection is dropped).
  std::optional<server::Reply> receive();
  const std::string& error() const { return error_; }
  const Endpoint& endpoint() const { return endpoint_; }

 private:
  bool connect_now();
  bool write_all(const std::string& bytes);
  std::optional<std::string> read_line(std::chrono::steady_clock::time_point deadline);
  void drop(std::string why);

  Endpoint endpoint_;
  std::string token_;
  std::chrono::milliseconds timeout_;
  int fd_ = -1;
  std::string buffer_;
  std::string error_;
};

/// A JSON reply line of tgf-server as a Reply; nullopt when it is not one.
std::optional<server::Reply> reply_from_json(const std::string& line);

}  // namespace tgf::router
