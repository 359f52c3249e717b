#include "dis_sink.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <linux/sock_diag.h>
#include <sys/time.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.h"

namespace tgf::bench {
namespace {
constexpr unsigned kBatch = 64;
constexpr std::size_t kMaxDatagram = 8192;
// 32 MiB: 250,000 aircraft send about 1.3 MB a tick; the kernel caps SO_RCVBUF at rmem_max.
constexpr int kReceiveBuffer = 32 << 20;

double thread_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

DisSink::DisSink() {
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw Error(std::string("DIS sink: socket: ") + std::strerror(errno));
  int rcv = kReceiveBuffer;
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &rcv, sizeof rcv) != 0)
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcv, sizeof rcv);
  socklen_t rl = sizeof rcvbuf_;
  ::getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf_, &rl);
  timeval tv{.tv_sec = 0, .tv_usec = 50'000};  // wake up to notice stop()
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw Error("DIS sink: bind 127.0.0.1: " + why);
  }
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { drain(); });
}

DisSink::~DisSink() {
  stop();
  if (fd_ >= 0) ::close(fd_);
}

void DisSink::stop() {
  if (!thread_.joinable()) return;
  stop_.store(true);
  thread_.join();
}

std::int64_t DisSink::drops() const {
  std::array<std::uint32_t, SK_MEMINFO_VARS> info{};
  socklen_t len = sizeof info;
  if (::getsockopt(fd_, SOL_SOCKET, SO_MEMINFO, info.data(), &len) != 0 ||
      len < sizeof(std::uint32_t) * (SK_MEMINFO_DROPS + 1))
    return -1;
  return info[SK_MEMINFO_DROPS];
}

void DisSink::drain() {
  static thread_local std::array<std::array<char, kMaxDatagram>, kBatch> data;
  std::array<iovec, kBatch> iov{};
  std::array<mmsghdr, kBatch> msgs{};
  for (unsigned k = 0; k < kBatch; ++k) {
    iov[k] = {data[k].data(), kMaxDatagram};
    msgs[k].msg_hdr.msg_iov = &iov[k];
    msgs[k].msg_hdr.msg_iovlen = 1;
  }
  for (;;) {
    const int n = ::recvmmsg(fd_, msgs.data(), kBatch, MSG_WAITFORONE, nullptr);
    if (n > 0) {
      std::uint64_t b = 0;
      for (int k = 0; k < n; ++k) {
        b += msgs[k].msg_len;
        // The first PDU's entity ID: header (12 bytes), site u16, application u16 (dis.md 2).
        const auto* d = reinterpret_cast<const unsigned char*>(data[k].data());
        if (msgs[k].msg_len >= 16 && d[2] == 1) applications_.set((std::size_t{d[14]} << 8) | d[15]);
      }
      datagrams_.fetch_add(static_cast<std::uint64_t>(n), std::memory_order_relaxed);
      bytes_.fetch_add(b, std::memory_order_relaxed);
      continue;
    }
    if (stop_.load()) break;  // timed out (or failed) with the stop flag up: done
  }
  cpu_s_.store(thread_cpu_s());
}

}  // namespace tgf::bench
