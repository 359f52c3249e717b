#include "dis/pcap_writer.h"

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "dis/byte_order.h"

namespace tgf::dis {

namespace {

constexpr std::size_t kFileBufferBytes = 1u << 20;
constexpr std::uint8_t kIpProtoUdp = 17;
constexpr std::uint8_t kIpTtl = 64;

// pcap headers are in the writer's byte order; we write little-endian on every host, which
// readers recognise from the magic (d4 c3 b2 a1 on disk).
void store_le32(std::byte* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = std::byte((v >> (8 * i)) & 0xFFu);
}
void store_le16(std::byte* p, std::uint16_t v) {
  p[0] = std::byte(v & 0xFFu);
  p[1] = std::byte(v >> 8);
}

std::uint32_t sum16(std::span<const std::byte> bytes, std::uint32_t acc) {
  std::size_t i = 0;
  for (; i + 1 < bytes.size(); i += 2) acc += be::load_u16(bytes.data() + i);
  if (i < bytes.size()) acc += std::to_integer<std::uint32_t>(bytes[i]) << 8;
  return acc;
}
std::uint16_t fold(std::uint32_t acc) {
  while (acc >> 16) acc = (acc & 0xFFFFu) + (acc >> 16);
  return static_cast<std::uint16_t>(~acc & 0xFFFFu);
}

}  // namespace

std::uint16_t ipv4_header_checksum(std::span<const std::byte> header) {
  return fold(sum16(header, 0));
}

std::uint16_t udp_checksum(std::uint32_t src, std::uint32_t dst,
                           std::span<const std::byte> udp_header,
                           std::span<const std::byte> payload) {
  std::uint32_t acc = (src >> 16) + (src & 0xFFFFu) + (dst >> 16) + (dst & 0xFFFFu);
  acc += kIpProtoUdp;
  acc += static_cast<std::uint32_t>(udp_header.size() + payload.size());
  acc = sum16(udp_header, acc);
  // A payload of odd length is padded with a zero byte for the sum; the header is even.
  acc = sum16(payload, acc);
  const std::uint16_t c = fold(acc);
  return c == 0 ? 0xFFFFu : c;
}

PcapWriter::PcapWriter(const std::string& path)
    : path_(path), file_(std::make_unique<OutputFile>(path, "pcap", kFileBufferBytes)) {
  std::array<std::byte, 24> g{};
  store_le32(g.data(), kPcapMagicMicro);
  store_le16(g.data() + 4, 2);
  store_le16(g.data() + 6, 4);
  // thiszone and sigfigs stay 0 (stamps are UTC).
  store_le32(g.data() + 16, kPcapSnaplen);
  store_le32(g.data() + 20, kLinktypeEthernet);
  if (!file_->append(g) || !file_->flush())
    throw Error("pcap " + path + ": cannot write: " + std::string(std::strerror(file_->last_error())));
  // The Ethernet header never changes: placeholder MACs, EtherType IPv4.
  std::byte* eth = head_.data() + 16;
  const std::uint8_t dst_mac[6] = {0x02, 0, 0, 0, 0, 0x02}, src_mac[6] = {0x02, 0, 0, 0, 0, 0x01};
  for (int i = 0; i < 6; ++i) {
    eth[i] = std::byte{dst_mac[i]};
    eth[6 + i] = std::byte{src_mac[i]};
  }
  be::store_u16(eth + 12, 0x0800);
}

PcapWriter::~PcapWriter() = default;

bool PcapWriter::write(std::span<const std::byte> payload, UdpV4Endpoint src, UdpV4Endpoint dst,
                       std::chrono::system_clock::time_point t) {
  const std::size_t kept = payload.size() < kMaxUdpPayload ? payload.size() : kMaxUdpPayload;
  const auto data = payload.first(kept);
  const std::size_t frame = kEthernetHeaderBytes + kIpv4HeaderBytes + kUdpHeaderBytes;
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count();
  std::byte* rec = head_.data();
  store_le32(rec, static_cast<std::uint32_t>(us / 1'000'000));
  store_le32(rec + 4, static_cast<std::uint32_t>(us % 1'000'000));
  store_le32(rec + 8, static_cast<std::uint32_t>(frame + kept));
  // orig_len: what went on the wire (a payload beyond UDP's limit could not have been sent whole).
  store_le32(rec + 12, static_cast<std::uint32_t>(frame + payload.size()));

  std::byte* ip = rec + 16 + kEthernetHeaderBytes;
  const auto ip_total = static_cast<std::uint16_t>(kIpv4HeaderBytes + kUdpHeaderBytes + kept);
  ip[0] = std::byte{0x45};  // version 4, 5 words
  ip[1] = std::byte{0};
  be::store_u16(ip + 2, ip_total);
  be::store_u16(ip + 4, ip_id_++);
  be::store_u16(ip + 6, 0x4000);  // don't fragment
  ip[8] = std::byte{kIpTtl};
  ip[9] = std::byte{kIpProtoUdp};
  be::store_u16(ip + 10, 0);
  be::store_u32(ip + 12, src.address);
  be::store_u32(ip + 16, dst.address);
  be::store_u16(ip + 10, ipv4_header_checksum({ip, kIpv4HeaderBytes}));

  std::byte* udp = ip + kIpv4HeaderBytes;
  be::store_u16(udp, src.port);
  be::store_u16(udp + 2, dst.port);
  be::store_u16(udp + 4, static_cast<std::uint16_t>(kUdpHeaderBytes + kept));
  be::store_u16(udp + 6, 0);
  be::store_u16(udp + 6, udp_checksum(src.address, dst.address, {udp, kUdpHeaderBytes}, data));

  ++records_;
  return file_->append(head_, data);
}

bool PcapWriter::flush() { return file_->flush(); }

}  // namespace tgf::dis
