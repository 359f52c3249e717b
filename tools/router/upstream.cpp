#include "upstream.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tgf::router {

using Clock = std::chrono::steady_clock;

std::string Endpoint::text() const {
  return (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
         std::to_string(port);
}

Upstream::Upstream(Endpoint endpoint, std::string token, std::chrono::milliseconds timeout)
    : endpoint_(std::move(endpoint)), token_(std::move(token)), timeout_(timeout) {}

Upstream::~Upstream() {
  if (fd_ >= 0) ::close(fd_);
}

void Upstream::drop(std::string why) {
  error_ = std::move(why);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
}

namespace {
int wait_fd(int fd, short events, Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  if (left <= 0) return 0;
  pollfd p{fd, events, 0};
  int r;
  do {
    r = ::poll(&p, 1, static_cast<int>(left));
  } while (r < 0 && errno == EINTR);
  return r;
}
}  // namespace

bool Upstream::connect_now() {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(endpoint_.port);
  if (const int rc = ::getaddrinfo(endpoint_.host.c_str(), port.c_str(), &hints, &found)) {
    drop(std::string("cannot resolve: ") + ::gai_strerror(rc));
    return false;
  }
  const auto deadline = Clock::now() + timeout_;
  std::string why = "no address";
  for (addrinfo* a = found; a; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) continue;
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc < 0 && errno == EINPROGRESS) {
      if (wait_fd(fd, POLLOUT, deadline) <= 0) {
        why = "no connection within " + std::to_string(timeout_.count()) + " ms";
        ::close(fd);
        continue;
      }
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      rc = err ? -1 : 0;
      errno = err;
    }
    if (rc < 0) {
      why = std::strerror(errno);
      ::close(fd);
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    fd_ = fd;
    break;
  }
  ::freeaddrinfo(found);
  if (fd_ < 0) {
    drop("cannot connect: " + why);
    return false;
  }
  // The session set-up; each answer must be OK (a wrong token is the operator's error to see).
  for (const std::string& line :
       {token_.empty() ? std::string() : "AUTH " + token_, std::string("FORMAT JSON")}) {
    if (line.empty()) continue;
    if (!write_all(line + "\n")) return false;
    const auto reply = read_line(Clock::now() + timeout_);
    if (!reply) return false;
    if (reply->rfind("OK", 0) != 0 && reply->find("\"ok\":true") == std::string::npos) {
      drop("refused the router's " + line.substr(0, line.find(' ')) + ": " + *reply);
      return false;
    }
  }
  return true;
}

bool Upstream::write_all(const std::string& bytes) {
  const auto deadline = Clock::now() + timeout_;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      if (wait_fd(fd_, POLLOUT, deadline) > 0) continue;
      drop("send: no progress within " + std::to_string(timeout_.count()) + " ms");
      return false;
    }
    drop(std::string("send failed: ") + std::strerror(errno));
    return false;
  }
  return true;
}

std::optional<std::string> Upstream::read_line(Clock::time_point deadline) {
  for (;;) {
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    if (buffer_.size() > (1u << 24)) {  // 16 MiB without a line end: not a tgf-server
      drop("reply line too long");
      return std::nullopt;
    }
    const int w = wait_fd(fd_, POLLIN, deadline);
    if (w <= 0) {
      drop("no reply within " + std::to_string(timeout_.count()) + " ms");
      return std::nullopt;
    }
    char chunk[8192];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n == 0) {
      drop("the server closed the connection");
      return std::nullopt;
    }
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      drop(std::string("receive failed: ") + std::strerror(errno));
      return std::nullopt;
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

bool Upstream::send(const std::string& line) {
  if (fd_ < 0 && !connect_now()) return false;
  return write_all(line + "\n");
}

std::optional<server::Reply> Upstream::receive() {
  if (fd_ < 0) return std::nullopt;  // send() failed and said why
  const auto line = read_line(Clock::now() + timeout_);
  if (!line) return std::nullopt;
  auto reply = reply_from_json(*line);
  if (!reply) drop("not a JSON reply: " + line->substr(0, 120));
  return reply;
}

std::optional<server::Reply> reply_from_json(const std::string& line) {
  const auto j = nlohmann::json::parse(line, nullptr, false);
  if (!j.is_object() || !j.contains("ok") || !j["ok"].is_boolean()) return std::nullopt;
  server::Reply r;
  r.ok = j["ok"].get<bool>();
  if (j.contains("message") && j["message"].is_string())
    r.message = j["message"].get<std::string>();
  if (j.contains("data")) r.data = j["data"];
  if (!r.ok) {
    const std::string code = j.value("error", std::string());
    r.code = server::ErrorCode::internal;
    for (int c = 0; c <= static_cast<int>(server::ErrorCode::internal); ++c)
      if (server::to_string(static_cast<server::ErrorCode>(c)) == code)
        r.code = static_cast<server::ErrorCode>(c);
  }
  return r;
}

}  // namespace tgf::router
