#include "server/peer_status.h"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <nlohmann/json.hpp>

namespace tgf::server {

std::optional<PeerStatus> query_peer_status(const std::string& host, std::uint16_t port,
                                            const std::string& token,
                                            std::chrono::milliseconds timeout, std::string& why) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found)) {
    why = std::string("cannot resolve: ") + ::gai_strerror(rc);
    return std::nullopt;
  }
  int fd = -1;
  for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, 0);
    if (fd < 0) continue;
    // Linux bounds a blocking connect by the send timeout.
    const auto ms = timeout.count();
    const timeval tv{.tv_sec = static_cast<time_t>(ms / 1000),
                     .tv_usec = static_cast<suseconds_t>((ms % 1000) * 1000)};
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      why = std::string("cannot connect: ") + std::strerror(errno);
      ::close(fd);
      fd = -1;
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0) return std::nullopt;
  std::string buffer;
  const auto request = [&](const std::string& line) -> std::optional<nlohmann::json> {
    const std::string out = line + "\n";
    if (::send(fd, out.data(), out.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(out.size())) {
      why = "send failed";
      return std::nullopt;
    }
    for (;;) {
      if (const auto nl = buffer.find('\n'); nl != std::string::npos) {
        const std::string reply = buffer.substr(0, nl);
        buffer.erase(0, nl + 1);
        auto j = nlohmann::json::parse(reply, nullptr, false);
        if (j.is_object() && j.value("ok", false)) return j;
        if (reply.rfind("OK", 0) == 0) return nlohmann::json::object();  // before FORMAT JSON
        why = "'" + line.substr(0, line.find(' ')) + "' answered " + reply.substr(0, 200);
        return std::nullopt;
      }
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      pollfd p{fd, POLLIN, 0};
      if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) {
        why = "no answer within " + std::to_string(timeout.count()) + " ms";
        return std::nullopt;
      }
      char chunk[4096];
      const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
      if (n <= 0) {
        why = "the peer closed the connection";
        return std::nullopt;
      }
      buffer.append(chunk, static_cast<std::size_t>(n));
    }
  };
  std::optional<PeerStatus> status;
  if ((token.empty() || request("AUTH " + token)) && request("FORMAT JSON")) {
    if (const auto j = request("STATUS"); j && j->contains("data")) {
      const auto& d = (*j)["data"];
      status = PeerStatus{.time_s = d.value("time_s", 0.0),
                          .paused = d.value("paused", false),
                          .rate = d.value("rate", 1.0)};
    } else if (j) {
      why = "STATUS has no data";
    }
  }
  ::close(fd);
  return status;
}

}  // namespace tgf::server
