// The DIS send path (issue 12 target 4): one tick's PDUs through UdpPublisher (batched
// sendmmsg, one PDU per datagram or bundled to 1,400 bytes) against the one-sendto-per-PDU
// baseline it replaced, to a 127.0.0.1 sink drained by its own thread (SO_RCVBUF as large as
// the kernel allows). Items are PDUs; the counters give datagrams and system calls per tick.
#include <benchmark/benchmark.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

#include "dis/entity_state_pdu.h"
#include "dis/udp_publisher.h"

namespace {

using namespace tgf::dis;

class Sink {
 public:
  Sink() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    int big = 32 << 20;
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
    timeval tv{.tv_sec = 0, .tv_usec = 20'000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    addr_.sin_family = AF_INET;
    addr_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof addr_;
    ::bind(fd_, reinterpret_cast<sockaddr*>(&addr_), sizeof addr_);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr_), &len);
    thread_ = std::thread([this] {
      std::array<std::byte, 9000> buf{};
      while (!stop_) (void)::recv(fd_, buf.data(), buf.size(), 0);
    });
  }
  ~Sink() {
    stop_ = true;
    thread_.join();
    ::close(fd_);
  }
  std::uint16_t port() const { return ntohs(addr_.sin_port); }
  const sockaddr_in& address() const { return addr_; }

 private:
  int fd_ = -1;
  sockaddr_in addr_{};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

std::vector<std::vector<std::byte>> tick_of_espdus(std::size_t n) {
  std::vector<std::vector<std::byte>> pdus(n);
  for (std::size_t k = 0; k < n; ++k) {
    EntityStatePdu e;
    e.entity_id = {1, 1, static_cast<std::uint16_t>(k % 65533 + 1)};
    pdus[k].resize(kEntityStateMaxSize);
    pdus[k].resize(encode(e, pdus[k]));
  }
  return pdus;
}

// Arg 0: PDUs per tick; arg 1: bundle_max_bytes (0 = one PDU per datagram).
void BM_DisSendTickBatched(benchmark::State& state) {
  Sink sink;
  UdpPublisherConfig c;
  c.port = sink.port();
  c.bundle_max_bytes = static_cast<std::size_t>(state.range(1));
  UdpPublisher pub(c);
  const auto pdus = tick_of_espdus(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    for (const auto& p : pdus) pub.publish(p);
    pub.flush();
  }
  const auto& k = pub.counters();
  state.SetItemsProcessed(static_cast<std::int64_t>(k.pdus));
  state.counters["datagrams_per_tick"] =
      static_cast<double>(k.datagrams) / static_cast<double>(state.iterations());
  state.counters["syscalls_per_tick"] =
      static_cast<double>(k.send_calls) / static_cast<double>(state.iterations());
  state.counters["send_errors"] = static_cast<double>(k.send_errors);
}
BENCHMARK(BM_DisSendTickBatched)
    ->Args({5000, 0})
    ->Args({5000, 1400})
    ->Args({50000, 0})
    ->Unit(benchmark::kMillisecond);

// The path before batching: one sendto per PDU.
void BM_DisSendTickOneSendtoPerPdu(benchmark::State& state) {
  Sink sink;
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  const auto pdus = tick_of_espdus(static_cast<std::size_t>(state.range(0)));
  const sockaddr_in to = sink.address();
  std::int64_t errors = 0;
  for (auto _ : state) {
    for (const auto& p : pdus) {
      if (::sendto(fd, p.data(), p.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&to),
                   sizeof to) < 0)
        ++errors;
    }
  }
  ::close(fd);
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["syscalls_per_tick"] = static_cast<double>(state.range(0));
  state.counters["send_errors"] = static_cast<double>(errors);
}
BENCHMARK(BM_DisSendTickOneSendtoPerPdu)->Arg(5000)->Arg(50000)->Unit(benchmark::kMillisecond);

}  // namespace
