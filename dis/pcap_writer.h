#pragma once
/// PcapWriter: records UDP/IPv4 datagrams as a classic libpcap capture file that Wireshark,
/// tshark and tcpreplay open directly.          Format: the libpcap file format (pcap-savefile(5)).
///
/// File: the 24-byte global header (magic 0xa1b2c3d4 written in host order, microsecond
/// stamps, version 2.4, snaplen 65535, LINKTYPE_ETHERNET = 1), then per datagram a 16-byte
/// record header and an Ethernet II + IPv4 + UDP frame carrying the real addresses and ports.
/// The MAC addresses are locally administered placeholders (02:00:00:00:00:01 -> :02): a socket
/// does not see them. The IPv4 header checksum and the UDP checksum (RFC 768 pseudo-header) are
/// computed, so tshark flags nothing. A payload longer than a UDP datagram can be (65507 bytes)
/// is cut and its original length kept in the record (orig_len), as a capture would.
///
/// Use from a sender (tgf-server --record, wired by the caller): construct once at start-up
///   dis::PcapWriter rec(path);                     // throws tgf::Error naming the file
/// then after each datagram handed to the socket
///   rec.write(datagram, {local_v4, local_port}, {dest_v4, dest_port});   // system_clock::now()
/// write() does not allocate, lock or throw: the frame is built in a member buffer and goes
/// through an OutputFile (dis/output_file.h: one 1 MiB buffer allocated at open, only a regular
/// file, written in whole records); a failed write is counted in write_errors() and the file is
/// cut back to its last whole record, so a full disk never leaves a partial record. Not
/// thread-safe: one writer per sending thread. flush() at a clean stop (the destructor does).
/// Proven by tests/pcap/ (tshark decodes every recorded PDU as DIS; reader round trip) and
/// tests/pcap_alloc (write and flush allocate nothing).

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "dis/output_file.h"

namespace tgf::dis {

/// An IPv4 address (host order, 127.0.0.1 = 0x7F000001) and a UDP port.
struct UdpV4Endpoint {
  std::uint32_t address = 0;
  std::uint16_t port = 0;
};

inline constexpr std::uint32_t kPcapMagicMicro = 0xa1b2c3d4u;
inline constexpr std::uint32_t kPcapMagicNano = 0xa1b23c4du;
inline constexpr std::uint32_t kLinktypeEthernet = 1;
inline constexpr std::uint32_t kLinktypeRaw = 101;  ///< raw IPv4/IPv6, no link header
inline constexpr std::uint32_t kLinktypeIpv4 = 228;
inline constexpr std::uint32_t kPcapSnaplen = 65535;
inline constexpr std::size_t kEthernetHeaderBytes = 14, kIpv4HeaderBytes = 20, kUdpHeaderBytes = 8;
inline constexpr std::size_t kMaxUdpPayload = 65535 - kIpv4HeaderBytes - kUdpHeaderBytes;

class PcapWriter {
 public:
  /// Creates (truncates) `path` and writes the global header. Throws tgf::Error on failure and
  /// when `path` exists and is not a regular file.
  explicit PcapWriter(const std::string& path);
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  /// Records one datagram sent from `src` to `dst` at wall time `t`. False on a write error.
  bool write(std::span<const std::byte> payload, UdpV4Endpoint src, UdpV4Endpoint dst,
             std::chrono::system_clock::time_point t);
  bool write(std::span<const std::byte> payload, UdpV4Endpoint src, UdpV4Endpoint dst) {
    return write(payload, src, dst, std::chrono::system_clock::now());
  }
  /// Pushes stdio's buffer to the file. False on error.
  bool flush();

  /// Records handed to write() (the file holds records() - records_lost()).
  std::uint64_t records() const { return records_; }
  std::uint64_t records_lost() const { return file_->records_lost(); }
  std::uint64_t write_errors() const { return file_->write_errors(); }
  int last_error() const { return file_->last_error(); }  ///< errno of the last failure
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<OutputFile> file_;
  std::array<std::byte, 16 + kEthernetHeaderBytes + kIpv4HeaderBytes + kUdpHeaderBytes> head_{};
  std::uint16_t ip_id_ = 0;
  std::uint64_t records_ = 0;
};

/// The Internet checksum (RFC 1071) of an IPv4 header (checksum field zero while summing).
std::uint16_t ipv4_header_checksum(std::span<const std::byte> header);
/// The UDP checksum over the IPv4 pseudo-header, the UDP header (checksum zero) and the payload;
/// 0 is sent as 0xFFFF (RFC 768).
std::uint16_t udp_checksum(std::uint32_t src, std::uint32_t dst, std::span<const std::byte> udp_header,
                           std::span<const std::byte> payload);

}  // namespace tgf::dis
