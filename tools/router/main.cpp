// tgf-router: one control endpoint for the tgf-server processes of a partitioned exercise
// (docs/multi-host.md). The i-th --server is the process started with --partition i/N.
//   tgf-router --listen 127.0.0.1:5000 --server 10.0.0.11:5000 --server 10.0.0.12:5000 ...
// A thread per client session (a test bed has a handful of pilot positions); each session has
// its own connection to every partition, so one slow client never holds up another.

#include <CLI/CLI.hpp>
#include <boost/asio/ip/address.hpp>

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "server/control_server.h"
#include "server/line_splitter.h"
#include "server/server_config.h"
#include "router.h"

namespace {

std::atomic<bool> g_stop{false};
std::atomic<unsigned> g_sessions{0};
extern "C" void on_signal(int) { g_stop.store(true); }

struct Limits {
  std::size_t max_line_bytes = 1024;  // as tgf-server's control.max_line_bytes default
  std::chrono::milliseconds idle{300'000};
};

bool write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::send(fd, s.data() + done, s.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void serve(int fd, const tgf::router::RouterConfig& config, Limits limits) {
  tgf::router::RouterSession session(config);
  tgf::server::LineSplitter splitter(limits.max_line_bytes);
  char buf[4096];
  bool open = true;
  while (open && !g_stop.load()) {
    pollfd p{fd, POLLIN, 0};
    const int w = ::poll(&p, 1, static_cast<int>(limits.idle.count()));
    if (w == 0) break;  // idle
    if (w < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    std::string_view in(buf, static_cast<std::size_t>(n));
    while (open && !in.empty()) {
      const auto r = splitter.next(in);
      std::string reply;
      if (r.status == tgf::server::LineSplitter::Status::complete) {
        reply = session.handle(r.line);
      } else if (r.status == tgf::server::LineSplitter::Status::too_long) {
        reply = "ERR LINE_TOO_LONG line longer than " + std::to_string(limits.max_line_bytes) +
                " bytes; discarded";
      }
      if (!reply.empty() && !write_all(fd, reply + "\n")) open = false;
      if (session.quitting()) open = false;
    }
  }
  ::shutdown(fd, SHUT_RDWR);
  ::close(fd);
  --g_sessions;
}

int listen_on(const tgf::router::Endpoint& e) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICHOST | AI_NUMERICSERV | AI_PASSIVE;
  addrinfo* a = nullptr;
  if (const int rc = ::getaddrinfo(e.host.c_str(), std::to_string(e.port).c_str(), &hints, &a))
    throw tgf::Error("--listen " + e.text() + ": " + ::gai_strerror(rc));
  const int fd = ::socket(a->ai_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
  // No SO_REUSEADDR, as tgf-server: a second router on the same port fails clearly.
  if (fd < 0 || ::bind(fd, a->ai_addr, a->ai_addrlen) < 0 || ::listen(fd, 16) < 0) {
    const std::string why = std::strerror(errno);
    ::freeaddrinfo(a);
    throw tgf::Error("--listen " + e.text() + ": " + why);
  }
  ::freeaddrinfo(a);
  return fd;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tgf-router: one control endpoint for the --partition K/N tgf-server processes "
               "of an exercise (docs/multi-host.md)"};
  std::string listen = "127.0.0.1:5000", token, token_file;
  std::vector<std::string> servers;
  int timeout_ms = 2000, idle_s = 300;
  unsigned max_sessions = 16;
  app.add_option("--listen", listen, "HOST:PORT the pilots connect to (default 127.0.0.1:5000)");
  app.add_option("--server", servers,
                 "HOST:PORT of a partition's control socket, in partition order (the i-th runs "
                 "--partition i/N)")
      ->required();
  app.add_option("--token", token, "The exercise's control token (as tgf-server's)");
  app.add_option("--token-file", token_file, "File whose first line is the token")
      ->check(CLI::ExistingFile);
  app.add_option("--timeout-ms", timeout_ms, "Longest wait for a partition to connect or answer")
      ->check(CLI::Range(50, 60'000));
  app.add_option("--idle-timeout", idle_s, "Close a client session silent this long [s]")
      ->check(CLI::Range(1, 86'400));
  app.add_option("--max-sessions", max_sessions, "Client sessions at once")
      ->check(CLI::Range(1, 256));
  CLI11_PARSE(app, argc, argv);
  for (int i = 1; i < argc; ++i)  // as tgf-server: the token leaves /proc/PID/cmdline
    if (std::string_view(argv[i]) == "--token" && i + 1 < argc)
      for (char* c = argv[++i]; *c; ++c) *c = 'x';

  try {
    tgf::router::RouterConfig config;
    config.timeout = std::chrono::milliseconds(timeout_ms);
    for (const auto& s : servers) {
      tgf::router::Endpoint e;
      tgf::server::parse_endpoint(s, "--server", e.host, e.port);
      config.servers.push_back(std::move(e));
    }
    // The same token rules as tgf-server (--token, --token-file, TGF_TOKEN; 16+ characters).
    tgf::server::ServerConfig probe;
    probe.control.session.token = token;
    probe.token_file = token_file;
    tgf::server::resolve_token(probe, std::getenv("TGF_TOKEN"));
    config.token = probe.control.session.token;
    tgf::router::Endpoint at;
    tgf::server::parse_endpoint(listen, "--listen", at.host, at.port);
    // As tgf-server's control socket: off loopback only with a token.
    if (!config.token.empty() && config.token.size() < tgf::server::kMinTokenLength)
      throw tgf::Error("the token has " + std::to_string(config.token.size()) +
                       " characters; at least " +
                       std::to_string(tgf::server::kMinTokenLength) + " are required");
    boost::system::error_code ec;
    const auto addr = boost::asio::ip::make_address(at.host, ec);
    if (ec || (!addr.is_loopback() && config.token.empty()))
      throw tgf::Error("--listen " + at.text() +
                       (ec ? ": not an IP address" : ": not loopback, so a token is required "
                                                     "(--token-file FILE or TGF_TOKEN)"));
    const int lfd = listen_on(at);

    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
    sockaddr_storage bound{};
    socklen_t len = sizeof bound;
    if (::getsockname(lfd, reinterpret_cast<sockaddr*>(&bound), &len) == 0)  // --listen H:0
      at.port = ntohs(bound.ss_family == AF_INET6
                          ? reinterpret_cast<const sockaddr_in6*>(&bound)->sin6_port
                          : reinterpret_cast<const sockaddr_in*>(&bound)->sin_port);
    std::cerr << "tgf-router: listening on " << at.text() << " for " << config.servers.size()
              << " partitions" << (config.token.empty() ? "" : " (token required)") << "\n";
    const Limits limits{.max_line_bytes = 1024, .idle = std::chrono::seconds(idle_s)};
    while (!g_stop.load()) {
      pollfd p{lfd, POLLIN, 0};
      if (::poll(&p, 1, 200) <= 0) continue;
      const int fd = ::accept4(lfd, nullptr, nullptr, SOCK_CLOEXEC);
      if (fd < 0) continue;
      if (g_sessions.load() >= max_sessions) {
        write_all(fd, "ERR BUSY " + std::to_string(max_sessions) +
                          " sessions are open (--max-sessions); closing\n");
        ::close(fd);
        continue;
      }
      ++g_sessions;
      std::thread(serve, fd, std::cref(config), limits).detach();
    }
    ::close(lfd);
    std::cerr << "tgf-router: stopped\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tgf-router: " << e.what() << "\n";
    return 2;
  }
}
