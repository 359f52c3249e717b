#pragma once
/// Sends DIS PDUs over UDP (Boost.Asio) to a unicast, broadcast or multicast address.
///                                                      dis.md §3 "Transport" and "Bundling".
///
/// One PDU per datagram by default, because Wireshark dissects only the first PDU of a bundle;
/// with bundle_max_bytes > 0, PDUs are concatenated up to that size (<= 8192, the DIS maximum;
/// ~1400 keeps a datagram inside one Ethernet frame).
/// Batched sends (issue 12): publish() copies the PDU into a send batch made at construction
/// (up to kBatchDatagrams datagrams, kBatchBytes bytes); the batch goes out in sendmmsg calls
/// when it is full and at flush(), so a tick costs one system call per kBatchDatagrams
/// datagrams instead of one per PDU. Call flush() at the end of every tick.
/// The socket is non-blocking: a full send buffer or any other send error drops that datagram,
/// is counted and reported to the error callback (the server logs it, rate-limited), and is
/// never fatal. Construction validates the configuration and throws PublisherError with the
/// field and value. publish() and flush() do not allocate, lock or throw.
/// Proven by tests/dis/udp_publisher_test.cpp (loopback, 127.0.0.1 only) and tests/dis_alloc
/// (no allocation).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "core/error.h"
#include "dis/pcap_writer.h"

namespace tgf::dis {

/// A bad publisher configuration. A tgf::Error (the one exception type of tgf, core/error.h), so
/// the server's start-up handler reports it like any other configuration error.
struct PublisherError : tgf::Error {
  using tgf::Error::Error;
};

struct UdpPublisherConfig {
  std::string address = "127.0.0.1";  ///< destination: unicast, broadcast or multicast group
  std::uint16_t port = 3000;          ///< destination port (DIS de-facto default)
  bool broadcast = false;             ///< allow broadcast (forced on for 255.255.255.255)
  int multicast_ttl = 1;              ///< hops for multicast [1, 255]
  std::string multicast_interface;    ///< IPv4 address of the outgoing interface ("" = default)
  bool multicast_loopback = true;     ///< local tools see our multicast
  std::size_t bundle_max_bytes = 0;   ///< 0: one PDU per datagram; else [12, 8192]
  std::string local_address;          ///< bind address ("" = any)
  std::uint16_t local_port = 0;       ///< bind port (0 = ephemeral)
};

struct PublisherCounters {
  std::uint64_t pdus = 0;         ///< PDUs accepted
  std::uint64_t datagrams = 0;    ///< datagrams sent
  std::uint64_t bytes = 0;        ///< bytes sent
  std::uint64_t send_errors = 0;  ///< datagrams dropped by a send error
  std::uint64_t rejected = 0;     ///< PDUs refused (empty or larger than 8192 bytes)
  std::uint64_t send_calls = 0;   ///< sendmmsg system calls made
};

class UdpPublisher {
 public:
  /// Datagrams per sendmmsg call at most (the kernel's UIO_MAXIOV limit on its vector).
  static constexpr std::size_t kBatchDatagrams = 1024;
  /// Bytes the send batch holds (1024 unbundled ESPDUs, or 1024 bundles of 1,400 bytes fit).
  static constexpr std::size_t kBatchBytes = std::size_t{1} << 21;

  /// Called on each failed send with the error (keep it cheap; rate-limit logging there).
  using ErrorCallback = std::function<void(const boost::system::error_code&)>;

  explicit UdpPublisher(const UdpPublisherConfig& config, ErrorCallback on_error = {});
  ~UdpPublisher();
  UdpPublisher(const UdpPublisher&) = delete;
  UdpPublisher& operator=(const UdpPublisher&) = delete;

  /// Queues one complete PDU (into the open bundle when bundling); sends the batch when full.
  void publish(std::span<const std::byte> pdu);
  /// Sends every queued datagram. Call at the end of every tick.
  void flush();

  const PublisherCounters& counters() const { return counters_; }
  /// Records every datagram sent from now on into `recorder` (not owned; nullptr stops). The
  /// addresses in the capture are the socket's local IPv4 endpoint and the destination (a socket
  /// bound to any address records 127.0.0.1 toward a loopback destination, else 0.0.0.0).
  void record_to(PcapWriter* recorder);
  boost::asio::ip::udp::endpoint destination() const { return destination_; }
  boost::asio::ip::udp::endpoint local_endpoint() const;

 private:
  struct Batch;  // the sendmmsg vectors and the bytes they point at (udp_publisher.cpp)
  void send_batch();

  boost::asio::io_context io_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint destination_;
  ErrorCallback on_error_;
  std::size_t bundle_max_ = 0;
  std::unique_ptr<Batch> batch_;
  PublisherCounters counters_;
  PcapWriter* recorder_ = nullptr;
  UdpV4Endpoint record_src_{}, record_dst_{};
};

}  // namespace tgf::dis
