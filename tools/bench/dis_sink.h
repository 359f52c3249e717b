#pragma once
/// DisSink: a UDP socket on 127.0.0.1 that tgf-bench publishes to and a thread that drains it
/// (recvmmsg, 64 datagrams per call), so the kernel does not drop the benchmark's PDUs and the
/// sender sees the cost of a live receiver. It counts what it received and the CPU its thread
/// used (getrusage RUSAGE_THREAD), so the report can separate the sink from the server.
/// It asks for a 32 MiB receive buffer (SO_RCVBUFFORCE when allowed, else SO_RCVBUF, which the
/// kernel caps at net.core.rmem_max), reports what it got, and counts the datagrams the kernel
/// dropped at its socket (SO_MEMINFO, issue 12 target 5: the sink must receive every datagram).
/// Throws tgf::Error when the socket cannot be opened.

#include <atomic>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <thread>

namespace tgf::bench {

class DisSink {
 public:
  DisSink();
  ~DisSink();
  DisSink(const DisSink&) = delete;
  DisSink& operator=(const DisSink&) = delete;

  std::uint16_t port() const { return port_; }
  /// Stops the thread (after draining what is queued); the counters are final afterwards.
  void stop();

  std::uint64_t datagrams() const { return datagrams_.load(); }
  std::uint64_t bytes() const { return bytes_.load(); }
  double cpu_s() const { return cpu_s_.load(); }
  /// The receive buffer the kernel granted [bytes] (as getsockopt reports it).
  int receive_buffer() const { return rcvbuf_; }
  /// Datagrams the kernel dropped at the socket (full buffer), -1 when the kernel cannot say.
  std::int64_t drops() const;
  /// How many DIS application IDs the Entity State PDUs heard came from (after stop()).
  std::size_t applications() const { return applications_.count(); }

 private:
  void drain();

  int fd_ = -1;
  std::uint16_t port_ = 0;
  int rcvbuf_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> datagrams_{0}, bytes_{0};
  std::atomic<double> cpu_s_{0.0};
  std::bitset<65536> applications_;  // written by the drain thread only
  std::thread thread_;
};

}  // namespace tgf::bench
