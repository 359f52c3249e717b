#include "server_process_support.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <GeographicLib/Geocentric.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/units.h"
#include "dis/appearance.h"
#include "dis/datagram.h"
#include "dis/orientation.h"

namespace tgf::itest {
namespace {

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

// Binds a UDP socket on 127.0.0.1:0 and returns it with its port.
int bound_udp_socket(std::uint16_t& port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error("socket: " + std::string(std::strerror(errno)));
  sockaddr_in a = loopback(0);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    throw std::runtime_error("bind 127.0.0.1:0: " + std::string(std::strerror(errno)));
  }
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  port = ntohs(a.sin_port);
  return fd;
}

ExitStatus decode_wait_status(int status) {
  ExitStatus s;
  if (WIFEXITED(status)) {
    s.exited = true;
    s.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    s.signal = WTERMSIG(status);
  }
  return s;
}
}  // namespace

bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout,
                std::chrono::milliseconds poll) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (condition()) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(poll);
  }
}

// --- TempDir ---------------------------------------------------------------------------------

TempDir::TempDir() {
  std::string templ = (std::filesystem::temp_directory_path() / "tgf-itest-XXXXXX").string();
  if (!::mkdtemp(templ.data())) throw std::runtime_error("mkdtemp: " + templ);
  path_ = templ;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const {
  const auto p = path_ / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// --- ServerProcess ---------------------------------------------------------------------------

ServerProcess::ServerProcess(const std::vector<std::string>& args, std::filesystem::path log_file,
                             const std::vector<int>& blocked_signals)
    : log_file_(std::move(log_file)) {
  const std::string exe = TGF_BIN_DIR "/tgf-server";
  // Everything the child needs is prepared before fork: after it only async-signal-safe calls.
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int log_fd = ::open(log_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot open " + log_file_.string());
  const pid_t parent = ::getpid();
  // Blocked in this thread across the fork, so the child has them blocked from its first
  // instruction (the mask is kept across exec); this thread's mask is restored after.
  sigset_t blocked, before;
  sigemptyset(&blocked);
  for (int sig : blocked_signals) sigaddset(&blocked, sig);
  ::pthread_sigmask(SIG_BLOCK, &blocked, &before);
  pid_ = ::fork();
  if (pid_ != 0) ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the test binary
    if (::getppid() != parent) ::_exit(127);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(log_fd);
  if (pid_ < 0) throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
}

ServerProcess::~ServerProcess() {
  if (status_) return;
  terminate();
  if (!wait_exit(20s)) {
    ::kill(pid_, SIGKILL);
    int st = 0;
    ::waitpid(pid_, &st, 0);
  }
}

std::string ServerProcess::log() const {
  std::ifstream in(log_file_, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

bool ServerProcess::wait_for_log(const std::string& needle, std::chrono::milliseconds timeout) {
  return eventually([&] { return log().find(needle) != std::string::npos; }, timeout);
}

std::optional<std::uint16_t> ServerProcess::control_port(std::chrono::milliseconds timeout) {
  static const std::string kKey = "control socket on 127.0.0.1:";
  std::optional<std::uint16_t> port;
  eventually(
      [&] {
        const std::string text = log();
        const auto at = text.find(kKey);
        // Only a whole line: a read may catch the log mid-write.
        if (at != std::string::npos && text.find('\n', at) != std::string::npos) {
          port = static_cast<std::uint16_t>(
              std::strtoul(text.c_str() + at + kKey.size(), nullptr, 10));
          return true;
        }
        return !running();
      },
      timeout);
  return port;
}

void ServerProcess::terminate() { send_signal(SIGTERM); }

void ServerProcess::send_signal(int sig) {
  if (!status_ && pid_ > 0) ::kill(pid_, sig);
}

bool ServerProcess::running() {
  if (status_) return false;
  int st = 0;
  const pid_t r = ::waitpid(pid_, &st, WNOHANG);
  if (r == pid_) {
    status_ = decode_wait_status(st);
    return false;
  }
  return true;
}

std::optional<ExitStatus> ServerProcess::wait_exit(std::chrono::milliseconds timeout) {
  eventually([&] { return !running(); }, timeout, 10ms);
  return status_;
}

RunResult run_server(const std::vector<std::string>& args, const TempDir& dir,
                     std::chrono::milliseconds timeout) {
  static int counter = 0;
  const auto log_file = dir.path() / ("run-" + std::to_string(++counter) + ".log");
  RunResult r;
  {
    ServerProcess p(args, log_file);
    r.status = p.wait_exit(timeout);
    r.output = p.log();
  }  // a server that did not end is terminated here
  return r;
}

// --- ControlClient ---------------------------------------------------------------------------

ControlClient::ControlClient(std::uint16_t port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a = loopback(port);
  if (fd_ >= 0 && ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

ControlClient::~ControlClient() {
  if (fd_ >= 0) ::close(fd_);
}

void ControlClient::send_line(const std::string& line) {
  const std::string bytes = line + "\n";
  std::size_t sent = 0;
  while (fd_ >= 0 && sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

std::optional<std::string> ControlClient::read_line(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (fd_ < 0 || left.count() <= 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char chunk[4096];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n <= 0) return std::nullopt;
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

std::string ControlClient::request(const std::string& line) {
  send_line(line);
  return read_line().value_or("<no reply>");
}

bool ControlClient::closed_by_server(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (fd_ >= 0 && Clock::now() < deadline) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    char chunk[4096];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n <= 0) return true;
  }
  return false;
}

// --- DisReceiver -----------------------------------------------------------------------------

double EntityView::ground_speed_mps() const {
  return std::hypot(v_north_mps, v_east_mps);
}
double EntityView::track_deg() const {
  const double t = units::rad_to_deg(std::atan2(v_east_mps, v_north_mps));
  return t < 0.0 ? t + 360.0 : t;
}
bool EntityView::frozen() const {
  return dis::AirAppearance::decode(pdu.appearance).frozen;
}
bool EntityView::deactivated() const {
  return dis::AirAppearance::decode(pdu.appearance).deactivated;
}

DisReceiver::DisReceiver() {
  fd_ = bound_udp_socket(port_);
  const int big = 4 << 20;  // room for bursts while the test thread is busy
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  thread_ = std::thread([this] { run(); });
}

DisReceiver::~DisReceiver() {
  stop_ = true;
  thread_.join();
  ::close(fd_);
}

std::string DisReceiver::endpoint() const {
  return "127.0.0.1:" + std::to_string(port_);
}

void DisReceiver::run() {
  std::vector<std::byte> buf(65536);
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    if (n > 0) handle(buf.data(), static_cast<std::size_t>(n));
  }
}

void DisReceiver::handle(const std::byte* data, std::size_t size) {
  dis::DatagramReader reader({data, size});
  std::span<const std::byte> pdu;
  dis::DecodeStatus status{};
  const auto now = Clock::now();
  while (reader.next(pdu, status)) {
    if (status != dis::DecodeStatus::ok) {
      ++decode_errors_;
      return;
    }
    const auto type = static_cast<dis::PduType>(dis::peek_pdu_type(pdu));
    if (type == dis::PduType::entity_state) {
      EntityView v;
      if (dis::decode(pdu, v.pdu) != dis::DecodeStatus::ok) {
        ++decode_errors_;
        continue;
      }
      v.received = now;
      v.marking = v.pdu.marking_text();
      std::vector<double> M(9);
      GeographicLib::Geocentric::WGS84().Reverse(v.pdu.p_ecef_m.x, v.pdu.p_ecef_m.y,
                                                 v.pdu.p_ecef_m.z, v.lat_deg, v.lon_deg, v.h_m, M);
      // M rotates local east-north-up components into ECEF ones; its transpose goes back.
      const double vx = v.pdu.v_ecef_mps.x, vy = v.pdu.v_ecef_mps.y, vz = v.pdu.v_ecef_mps.z;
      const double pace = pace_.load();
      v.v_east_mps = (M[0] * vx + M[3] * vy + M[6] * vz) / pace;
      v.v_north_mps = (M[1] * vx + M[4] * vy + M[7] * vz) / pace;
      v.v_up_mps = (M[2] * vx + M[5] * vy + M[8] * vz) / pace;
      const auto att = dis::orientation_reverse(
          units::deg_to_rad(v.lat_deg), units::deg_to_rad(v.lon_deg),
          {v.pdu.orientation_rad.x, v.pdu.orientation_rad.y, v.pdu.orientation_rad.z});
      v.heading_deg = units::rad_to_deg(att.heading_rad);
      v.pitch_deg = units::rad_to_deg(att.pitch_rad);
      v.bank_deg = units::rad_to_deg(att.bank_rad);
      std::lock_guard lock(mutex_);
      marking_of_[entity_key(v.pdu.entity_id)] = v.marking;
      espdus_[v.marking].push_back(std::move(v));
    } else if (type == dis::PduType::iff) {
      dis::IffPdu iff;
      if (dis::decode(pdu, iff) != dis::DecodeStatus::ok) {
        ++decode_errors_;
        continue;
      }
      std::lock_guard lock(mutex_);
      iff_[entity_key(iff.emitter)].push_back(iff);
    }
  }
}

std::vector<EntityView> DisReceiver::history(const std::string& marking) const {
  std::lock_guard lock(mutex_);
  auto it = espdus_.find(marking);
  return it == espdus_.end() ? std::vector<EntityView>{} : it->second;
}

std::optional<EntityView> DisReceiver::latest(const std::string& marking) const {
  std::lock_guard lock(mutex_);
  auto it = espdus_.find(marking);
  if (it == espdus_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::size_t DisReceiver::count(const std::string& marking) const {
  std::lock_guard lock(mutex_);
  auto it = espdus_.find(marking);
  return it == espdus_.end() ? 0 : it->second.size();
}

std::vector<dis::IffPdu> DisReceiver::iff_history(const std::string& marking) const {
  std::lock_guard lock(mutex_);
  std::vector<dis::IffPdu> out;
  for (const auto& [entity, m] : marking_of_) {
    if (m != marking) continue;
    if (auto it = iff_.find(entity); it != iff_.end()) out = it->second;
  }
  return out;
}

std::vector<std::string> DisReceiver::markings() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [m, v] : espdus_) out.push_back(m);
  return out;
}

// --- UdpSocket -------------------------------------------------------------------------------

UdpSocket::UdpSocket() : fd_(bound_udp_socket(port_)) {}
UdpSocket::~UdpSocket() {
  ::close(fd_);
}

void UdpSocket::send_to(std::uint16_t port, const std::byte* data, std::size_t size) {
  sockaddr_in a = loopback(port);
  ::sendto(fd_, data, size, 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
}

std::optional<std::vector<std::byte>> UdpSocket::receive(std::chrono::milliseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
  std::vector<std::byte> buf(65536);
  const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
  if (n < 0) return std::nullopt;
  buf.resize(static_cast<std::size_t>(n));
  return buf;
}

std::uint16_t free_udp_port() {
  std::uint16_t port = 0;
  ::close(bound_udp_socket(port));
  return port;
}

// --- ServerRig -----------------------------------------------------------------------------

std::vector<std::string> ServerRig::base_args(const TempDir& dir, const DisReceiver& dis,
                                              const std::filesystem::path& scenario) {
  const auto config =
      dir.write("server.yaml", "dis:\n  heartbeat_s: 1.0\nlogging:\n  stats_interval_s: 0\n");
  return {"--config",   config.string(),   "--fleet",   TGF_SOURCE_DIR "/config/aircraft",
          "--scenario", scenario.string(), "--control", "127.0.0.1:0",
          "--dis-dest", dis.endpoint(),    "--threads", "1"};
}

ServerRig::ServerRig(const RigOptions& o) {
  dis.set_pace(o.speed);
  auto args = base_args(dir, dis, dir.write("scenario.yaml", o.scenario_yaml));
  args.insert(args.end(), {"--speed", std::to_string(o.speed)});
  args.insert(args.end(), o.extra_args.begin(), o.extra_args.end());
  server = std::make_unique<ServerProcess>(args, dir.path() / "server.log");
  const auto port = server->control_port();
  if (!port) {
    failure = "tgf-server did not open its control socket; log:\n" + server->log();
    return;
  }
  if (!o.connect) return;
  control = std::make_unique<ControlClient>(*port);
  if (!control->connected()) failure = "cannot connect to 127.0.0.1:" + std::to_string(*port);
}

// --- reference formulas and reply helpers ----------------------------------------------------

double isa_cas_to_tas_mps(double cas_mps, double h_m) {
  // ICAO Doc 7488/3 (standard atmosphere) and the compressible-flow airspeed relations.
  constexpr double T0 = 288.15, p0 = 101325.0, rho0 = 1.225, L = 0.0065, g0 = 9.80665,
                   R = 287.05287, k = 1.4;
  const double T = T0 - L * h_m;
  const double p = p0 * std::pow(T / T0, g0 / (L * R));
  const double rho = p / (R * T);
  const double qc =
      p0 *
      (std::pow(1.0 + (k - 1.0) / (2.0 * k) * rho0 / p0 * cas_mps * cas_mps, k / (k - 1.0)) - 1.0);
  return std::sqrt(2.0 * k / (k - 1.0) * p / rho * (std::pow(1.0 + qc / p, (k - 1.0) / k) - 1.0));
}

double angle_diff_deg(double a_deg, double b_deg) {
  double d = std::fmod(b_deg - a_deg, 360.0);
  if (d <= -180.0) d += 360.0;
  if (d > 180.0) d -= 360.0;
  return d;
}

std::optional<double> reply_number(const std::string& reply, const std::string& key) {
  const std::string k = " " + key + " ";
  const auto at = reply.find(k);
  if (at == std::string::npos) return std::nullopt;
  const char* start = reply.c_str() + at + k.size();
  char* end = nullptr;
  const double v = std::strtod(start, &end);
  if (end == start) return std::nullopt;
  return v;
}

}  // namespace tgf::itest
