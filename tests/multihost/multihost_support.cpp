#include "multihost_support.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dis/appearance.h"
#include "dis/datagram.h"
#include "dis/entity_state_pdu.h"

namespace tgf::mhtest {

bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return condition();
}

// --- NetLab -----------------------------------------------------------------------------------

NetLab::NetLab(const std::vector<std::string>& hosts) : hosts_(hosts) {
  prefix_ = "tgfmh" + std::to_string(::getpid() % 100000);
  if (::geteuid() != 0) {
    failure_ = "not root (network namespaces need CAP_SYS_ADMIN)";
    return;
  }
  if (std::system("ip -V >/dev/null 2>&1") != 0) {
    failure_ = "iproute2's ip is not installed";
    return;
  }
  const std::string hub = prefix_ + "-hub";
  if (!run("ip netns add " + hub)) return;
  created_.push_back(hub);
  if (!run("ip -n " + hub + " link add br0 type bridge mcast_snooping 0") ||
      !run("ip -n " + hub + " link set br0 up"))
    return;
  for (std::size_t i = 0; i < hosts_.size(); ++i) {
    const std::string n = ns(hosts_[i]), hub_end = "h" + std::to_string(i), host_end = "eth0";
    if (!run("ip netns add " + n)) return;
    created_.push_back(n);
    if (!run("ip -n " + hub + " link add " + hub_end + " type veth peer name " + host_end +
             " netns " + n) ||
        !run("ip -n " + hub + " link set " + hub_end + " master br0 up") ||
        !run("ip -n " + n + " addr add " + address(hosts_[i]) + "/24 dev eth0") ||
        !run("ip -n " + n + " link set eth0 up") || !run("ip -n " + n + " link set lo up") ||
        !run("ip -n " + n + " route add 224.0.0.0/4 dev eth0"))
      return;
  }
}

NetLab::~NetLab() {
  for (auto it = created_.rbegin(); it != created_.rend(); ++it)
    run("ip netns del " + *it);
}

bool NetLab::run(const std::string& command) {
  if (std::system((command + " >/dev/null 2>&1").c_str()) == 0) return true;
  if (failure_.empty()) failure_ = "'" + command + "' failed";
  return false;
}

std::string NetLab::ns(const std::string& host) const { return prefix_ + "-" + host; }

std::string NetLab::address(const std::string& host) const {
  for (std::size_t i = 0; i < hosts_.size(); ++i)
    if (hosts_[i] == host) return "10.77.0." + std::to_string(11 + i);
  throw std::runtime_error("no host " + host);
}

bool in_namespace(const std::string& ns, const std::function<void()>& fn) {
  bool ok = true;
  std::thread t([&] {
    if (!ns.empty()) {
      const int fd = ::open(("/run/netns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0 || ::setns(fd, CLONE_NEWNET) != 0) {
        ok = false;
        if (fd >= 0) ::close(fd);
        return;
      }
      ::close(fd);
    }
    fn();
  });
  t.join();
  return ok;
}

// --- Process ----------------------------------------------------------------------------------

Process::Process(const std::string& exe, const std::vector<std::string>& args, std::string ns,
                 std::filesystem::path log_file)
    : log_file_(std::move(log_file)) {
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int log_fd = ::open(log_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot open " + log_file_.string());
  const int ns_fd = ns.empty() ? -1 : ::open(("/run/netns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
  if (!ns.empty() && ns_fd < 0) throw std::runtime_error("no namespace " + ns);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    if (ns_fd >= 0 && ::setns(ns_fd, CLONE_NEWNET) != 0) ::_exit(126);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(log_fd);
  if (ns_fd >= 0) ::close(ns_fd);
  if (pid_ < 0) throw std::runtime_error("fork failed");
}

Process::~Process() {
  if (reaped_ || pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  if (!eventually([&] { return !running(); }, 20s)) kill_now();
}

void Process::kill_now() {
  if (reaped_) return;
  ::kill(pid_, SIGKILL);
  int st = 0;
  ::waitpid(pid_, &st, 0);
  reaped_ = true;
}

bool Process::running() {
  if (reaped_) return false;
  int st = 0;
  if (::waitpid(pid_, &st, WNOHANG) == pid_) reaped_ = true;
  return !reaped_;
}

std::string Process::log() const {
  std::ifstream in(log_file_, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

bool Process::wait_for_log(const std::string& needle, std::chrono::milliseconds timeout) {
  return eventually(
      [&] { return log().find(needle) != std::string::npos || !running(); }, timeout) &&
         log().find(needle) != std::string::npos;
}

// --- LineClient -------------------------------------------------------------------------------

LineClient::LineClient(const std::string& ns, const std::string& host, std::uint16_t port) {
  in_namespace(ns, [&] {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, host.c_str(), &a.sin_addr);
    if (fd >= 0 && ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
      fd_ = fd;
    } else if (fd >= 0) {
      ::close(fd);
    }
  });
}

LineClient::~LineClient() {
  if (fd_ >= 0) ::close(fd_);
}

std::string LineClient::request(const std::string& line, std::chrono::milliseconds timeout) {
  if (fd_ < 0) return "<not connected>";
  const std::string out = line + "\n";
  if (::send(fd_, out.data(), out.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(out.size()))
    return "<send failed>";
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      std::string r = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return r;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        end - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0)
      return "<no reply>";
    char b[8192];
    const ssize_t n = ::recv(fd_, b, sizeof b, 0);
    if (n <= 0) return "<closed>";
    buffer_.append(b, static_cast<std::size_t>(n));
  }
}

// --- DisListener ------------------------------------------------------------------------------

DisListener::DisListener(const std::string& ns, std::uint16_t port, const std::string& group,
                         const std::string& interface_address) {
  in_namespace(ns, [&] {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return;
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    const int big = 4 << 20;
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd);
      return;
    }
    if (!group.empty()) {
      ip_mreq m{};
      ::inet_pton(AF_INET, group.c_str(), &m.imr_multiaddr);
      ::inet_pton(AF_INET, interface_address.c_str(), &m.imr_interface);
      if (::setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) {
        ::close(fd);
        return;
      }
    }
    fd_ = fd;
  });
  if (fd_ >= 0) thread_ = std::thread([this] { run(); });
}

DisListener::~DisListener() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (fd_ >= 0) ::close(fd_);
}

std::map<EntityKey, Heard> DisListener::entities() const {
  std::lock_guard lock(mutex_);
  return heard_;
}

void DisListener::run() {
  std::vector<std::byte> buf(65536);
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    if (n <= 0) continue;
    dis::DatagramReader reader({buf.data(), static_cast<std::size_t>(n)});
    std::span<const std::byte> pdu;
    dis::DecodeStatus status{};
    while (reader.next(pdu, status)) {
      if (status != dis::DecodeStatus::ok) {
        ++decode_errors_;
        break;
      }
      if (static_cast<dis::PduType>(dis::peek_pdu_type(pdu)) != dis::PduType::entity_state)
        continue;
      dis::EntityStatePdu es;
      if (dis::decode(pdu, es) != dis::DecodeStatus::ok) {
        ++decode_errors_;
        continue;
      }
      const auto app = dis::AirAppearance::decode(es.appearance);
      std::lock_guard lock(mutex_);
      Heard& h = heard_[{es.entity_id.site, es.entity_id.application, es.entity_id.entity}];
      const std::string marking = es.marking_text();
      if (h.marking.empty()) h.marking = marking;
      else if (("|" + h.marking + "|").find("|" + marking + "|") == std::string::npos)
        h.marking += "|" + marking;  // two aircraft under one entity ID: a collision
      ++h.pdus;
      h.ever_deactivated = h.ever_deactivated || app.deactivated;
      h.deactivated = app.deactivated;
      h.frozen = app.frozen;
      h.last = std::chrono::steady_clock::now();
    }
  }
}

}  // namespace tgf::mhtest
