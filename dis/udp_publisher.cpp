#include "dis/udp_publisher.h"

#include <sys/socket.h>
#include <sys/uio.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <vector>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/ip/multicast.hpp>

#include "dis/pdu_header.h"

namespace tgf::dis {

namespace asio = boost::asio;
using asio::ip::udp;

struct UdpPublisher::Batch {
  std::vector<std::byte> bytes = std::vector<std::byte>(kBatchBytes);
  std::size_t used = 0;  // bytes queued
  std::array<mmsghdr, kBatchDatagrams> msgs{};
  std::array<iovec, kBatchDatagrams> iov{};
  std::size_t count = 0;     // datagrams queued
  bool open_bundle = false;  // the last datagram may take more PDUs
};

namespace {
asio::ip::address parse_address(const std::string& text, const char* field) {
  boost::system::error_code ec;
  const auto a = asio::ip::make_address(text, ec);
  if (ec) {
    throw PublisherError(std::string("DIS publisher: ") + field + " '" + text +
                         "' is not an IP address (" + ec.message() + ")");
  }
  return a;
}
}  // namespace

UdpPublisher::UdpPublisher(const UdpPublisherConfig& c, ErrorCallback on_error)
    : socket_(io_), on_error_(std::move(on_error)), batch_(std::make_unique<Batch>()) {
  const asio::ip::address dest = parse_address(c.address, "address");
  if (c.port == 0) throw PublisherError("DIS publisher: port 0 is not a destination port");
  if (c.bundle_max_bytes != 0 &&
      (c.bundle_max_bytes < kHeaderSize || c.bundle_max_bytes > kMaxPduSize)) {
    throw PublisherError("DIS publisher: bundle_max_bytes " + std::to_string(c.bundle_max_bytes) +
                         " is outside [12, 8192] (0 disables bundling)");
  }
  if (c.multicast_ttl < 1 || c.multicast_ttl > 255) {
    throw PublisherError("DIS publisher: multicast_ttl " + std::to_string(c.multicast_ttl) +
                         " is outside [1, 255]");
  }
  destination_ = udp::endpoint(dest, c.port);
  bundle_max_ = c.bundle_max_bytes;
  for (std::size_t k = 0; k < kBatchDatagrams; ++k) {
    msghdr& h = batch_->msgs[k].msg_hdr;
    h.msg_name = destination_.data();
    h.msg_namelen = static_cast<socklen_t>(destination_.size());
    h.msg_iov = &batch_->iov[k];
    h.msg_iovlen = 1;
  }

  boost::system::error_code ec;
  socket_.open(dest.is_v6() ? udp::v6() : udp::v4(), ec);
  if (ec) throw PublisherError("DIS publisher: cannot open a UDP socket: " + ec.message());
  const asio::ip::address local =
      c.local_address.empty() ? (dest.is_v6() ? asio::ip::address(asio::ip::address_v6::any())
                                              : asio::ip::address(asio::ip::address_v4::any()))
                              : parse_address(c.local_address, "local_address");
  socket_.bind(udp::endpoint(local, c.local_port), ec);
  if (ec) {
    throw PublisherError("DIS publisher: cannot bind " + local.to_string() + ":" +
                         std::to_string(c.local_port) + ": " + ec.message());
  }
  const bool limited_broadcast = dest.is_v4() && dest.to_v4() == asio::ip::address_v4::broadcast();
  if (c.broadcast || limited_broadcast) {
    socket_.set_option(asio::socket_base::broadcast(true), ec);
    if (ec) throw PublisherError("DIS publisher: cannot enable broadcast: " + ec.message());
  }
  if (dest.is_multicast()) {
    socket_.set_option(asio::ip::multicast::hops(c.multicast_ttl), ec);
    if (!ec) socket_.set_option(asio::ip::multicast::enable_loopback(c.multicast_loopback), ec);
    if (!ec && !c.multicast_interface.empty()) {
      const auto itf = parse_address(c.multicast_interface, "multicast_interface");
      if (!itf.is_v4()) {
        throw PublisherError("DIS publisher: multicast_interface '" + c.multicast_interface +
                             "' must be an IPv4 address");
      }
      socket_.set_option(asio::ip::multicast::outbound_interface(itf.to_v4()), ec);
    }
    if (ec) throw PublisherError("DIS publisher: multicast options: " + ec.message());
  }
  socket_.non_blocking(true, ec);
  if (ec)
    throw PublisherError("DIS publisher: cannot make the socket non-blocking: " + ec.message());
}

udp::endpoint UdpPublisher::local_endpoint() const {
  boost::system::error_code ec;
  return socket_.local_endpoint(ec);
}

UdpPublisher::~UdpPublisher() = default;

void UdpPublisher::send_batch() {
  Batch& b = *batch_;
  const int fd = socket_.native_handle();
  const auto now = recorder_ ? std::chrono::system_clock::now() : std::chrono::system_clock::time_point{};
  std::size_t k = 0;
  while (k < b.count) {
    ++counters_.send_calls;
    const int sent = ::sendmmsg(fd, b.msgs.data() + k, static_cast<unsigned>(b.count - k), 0);
    if (sent < 0) {
      if (errno == EINTR) continue;
      // The error is that of datagram k: it is dropped, the ones after it are tried again.
      ++counters_.send_errors;
      if (on_error_) on_error_(boost::system::error_code(errno, boost::system::system_category()));
      ++k;
      continue;
    }
    for (const std::size_t end = k + static_cast<std::size_t>(sent); k < end; ++k) {
      const iovec& v = b.iov[k];
      if (b.msgs[k].msg_len != v.iov_len) {
        ++counters_.send_errors;
        if (on_error_) on_error_(asio::error::message_size);
        continue;
      }
      ++counters_.datagrams;
      counters_.bytes += v.iov_len;
      if (recorder_)
        recorder_->write({static_cast<const std::byte*>(v.iov_base), v.iov_len}, record_src_,
                         record_dst_, now);
    }
  }
  b.count = 0;
  b.used = 0;
  b.open_bundle = false;
}

void UdpPublisher::record_to(PcapWriter* recorder) {
  const auto v4 = [](const udp::endpoint& e) {
    const auto a = e.address();
    return UdpV4Endpoint{a.is_v4() ? a.to_v4().to_uint() : 0u, e.port()};
  };
  recorder_ = recorder;
  record_src_ = v4(local_endpoint());
  record_dst_ = v4(destination_);
  if (record_src_.address == 0 && destination_.address().is_loopback())
    record_src_.address = 0x7F000001u;
}

void UdpPublisher::publish(std::span<const std::byte> pdu) {
  if (pdu.empty() || pdu.size() > kMaxPduSize) {
    ++counters_.rejected;
    return;
  }
  ++counters_.pdus;
  Batch& b = *batch_;
  const bool bundled = bundle_max_ != 0 && pdu.size() <= bundle_max_;
  if (bundled && b.open_bundle && b.iov[b.count - 1].iov_len + pdu.size() <= bundle_max_ &&
      b.used + pdu.size() <= b.bytes.size()) {
    std::memcpy(b.bytes.data() + b.used, pdu.data(), pdu.size());
    b.used += pdu.size();
    b.iov[b.count - 1].iov_len += pdu.size();
    return;
  }
  if (b.count == kBatchDatagrams || b.used + pdu.size() > b.bytes.size()) send_batch();
  std::memcpy(b.bytes.data() + b.used, pdu.data(), pdu.size());
  b.iov[b.count] = {b.bytes.data() + b.used, pdu.size()};
  b.used += pdu.size();
  ++b.count;
  b.open_bundle = bundled;
}

void UdpPublisher::flush() {
  if (batch_->count != 0) send_batch();
}

}  // namespace tgf::dis
