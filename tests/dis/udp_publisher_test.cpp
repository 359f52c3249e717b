// UdpPublisher over loopback (127.0.0.1 only): one PDU per datagram, bundling up to a size,
// send errors counted and reported (never thrown), configuration validated at construction.

#include "dis/udp_publisher.h"

#include <gtest/gtest.h>

#include <boost/asio/ip/address.hpp>
#include <vector>

#include "dis/datagram.h"
#include "dis/entity_state_pdu.h"
#include "test_support.h"

namespace tgf::dis {
namespace {

std::vector<std::byte> espdu(std::uint16_t entity) {
  EntityStatePdu e;
  e.entity_id = {1, 1, entity};
  std::vector<std::byte> b(kEntityStateMaxSize);
  b.resize(encode(e, b));
  return b;
}

// Reads every datagram waiting on the receiver (non-blocking after a short wait).
std::vector<std::vector<std::byte>> drain(test::LoopbackReceiver& rx, std::size_t expect) {
  std::vector<std::vector<std::byte>> grams;
  std::vector<std::byte> buf(9000);
  for (std::size_t i = 0; i < expect; ++i) {
    boost::asio::ip::udp::endpoint from;
    const std::size_t n = rx.socket.receive_from(boost::asio::buffer(buf.data(), buf.size()), from);
    grams.emplace_back(buf.begin(), buf.begin() + static_cast<long>(n));
  }
  rx.socket.non_blocking(true);
  boost::system::error_code ec;
  boost::asio::ip::udp::endpoint from;
  while (rx.socket.receive_from(boost::asio::buffer(buf.data(), buf.size()), from, 0, ec) > 0 &&
         !ec) {
    ADD_FAILURE() << "unexpected extra datagram";
  }
  return grams;
}

TEST(UdpPublisher, OnePduPerDatagramByDefault) {
  test::LoopbackReceiver rx;
  UdpPublisherConfig c;
  c.port = rx.port();
  UdpPublisher pub(c);
  for (std::uint16_t k = 1; k <= 5; ++k) pub.publish(espdu(k));
  pub.flush();
  const auto grams = drain(rx, 5);
  ASSERT_EQ(grams.size(), 5u);
  for (std::uint16_t k = 1; k <= 5; ++k) EXPECT_EQ(grams[k - 1], espdu(k));
  EXPECT_EQ(pub.counters().pdus, 5u);
  EXPECT_EQ(pub.counters().datagrams, 5u);
  EXPECT_EQ(pub.counters().bytes, 5u * 144u);
  EXPECT_EQ(pub.counters().send_errors, 0u);
}

TEST(UdpPublisher, BundlesUpToTheConfiguredSize) {
  test::LoopbackReceiver rx;
  UdpPublisherConfig c;
  c.port = rx.port();
  c.bundle_max_bytes = 1400;  // 9 ESPDUs of 144 bytes
  UdpPublisher pub(c);
  for (std::uint16_t k = 1; k <= 20; ++k) pub.publish(espdu(k));
  pub.flush();
  const auto grams = drain(rx, 3);
  ASSERT_EQ(grams.size(), 3u);
  EXPECT_EQ(grams[0].size(), 9u * 144u);
  EXPECT_EQ(grams[1].size(), 9u * 144u);
  EXPECT_EQ(grams[2].size(), 2u * 144u);
  std::uint16_t next = 1;
  for (const auto& g : grams) {
    DatagramReader r(g);
    std::span<const std::byte> pdu;
    DecodeStatus s;
    while (r.next(pdu, s)) {
      ASSERT_EQ(s, DecodeStatus::ok);
      EntityStatePdu e;
      ASSERT_EQ(decode(pdu, e), DecodeStatus::ok);
      EXPECT_EQ(e.entity_id.entity, next++);
    }
  }
  EXPECT_EQ(next, 21);
}

// Batched sends: 2,500 PDUs queued then flushed go out in order, every one, in 3 sendmmsg calls
// (1,024 datagrams each at most), not 2,500 (the receiver's buffer holds them all).
TEST(UdpPublisher, SendsQueuedDatagramsInBatchesOfAtMostTheKernelVector) {
  test::LoopbackReceiver rx;
  rx.socket.set_option(boost::asio::socket_base::receive_buffer_size(4 << 20));
  UdpPublisherConfig c;
  c.port = rx.port();
  UdpPublisher pub(c);
  constexpr std::uint16_t kN = 2500;
  for (std::uint16_t k = 1; k <= kN; ++k) pub.publish(espdu(k));
  // 2 full batches went out when the third began; the rest waits for flush().
  EXPECT_EQ(pub.counters().datagrams, 2u * UdpPublisher::kBatchDatagrams);
  pub.flush();
  EXPECT_EQ(pub.counters().send_calls, 3u);
  EXPECT_EQ(pub.counters().datagrams, kN);
  const auto grams = drain(rx, kN);
  ASSERT_EQ(grams.size(), kN);
  for (std::uint16_t k = 1; k <= kN; ++k) ASSERT_EQ(grams[k - 1], espdu(k)) << k;
  pub.flush();  // nothing queued: no call
  EXPECT_EQ(pub.counters().send_calls, 3u);
}

// Bundling with a PDU larger than the bundle: it goes alone, in order between the bundles.
TEST(UdpPublisher, APduLargerThanTheBundleGoesAloneInOrder) {
  test::LoopbackReceiver rx;
  UdpPublisherConfig c;
  c.port = rx.port();
  c.bundle_max_bytes = 300;  // two ESPDUs of 144 bytes
  UdpPublisher pub(c);
  std::vector<std::byte> big = espdu(100);
  big.resize(400);  // a 400-byte datagram of its own (the Length field says 144: not decoded)
  for (std::uint16_t k = 1; k <= 3; ++k) pub.publish(espdu(k));
  pub.publish(big);
  pub.publish(espdu(4));
  pub.flush();
  const auto grams = drain(rx, 4);
  ASSERT_EQ(grams.size(), 4u);
  EXPECT_EQ(grams[0].size(), 288u);
  EXPECT_EQ(grams[1], espdu(3));
  EXPECT_EQ(grams[2], big);
  EXPECT_EQ(grams[3], espdu(4));
  EXPECT_EQ(pub.counters().send_calls, 1u);
}

TEST(UdpPublisher, SendErrorsAreCountedAndReportedNeverThrown) {
  // 127.255.255.255 is loopback's broadcast address: without SO_BROADCAST the kernel refuses
  // with EACCES and nothing leaves the host — a real failing socket.
  UdpPublisherConfig c;
  c.address = "127.255.255.255";
  c.port = 3999;
  int reported = 0;
  boost::system::error_code last;
  UdpPublisher pub(c, [&](const boost::system::error_code& ec) {
    ++reported;
    last = ec;
  });
  for (int k = 0; k < 10; ++k) EXPECT_NO_THROW(pub.publish(espdu(1)));
  EXPECT_NO_THROW(pub.flush());
  EXPECT_EQ(pub.counters().send_errors, 10u);
  EXPECT_EQ(pub.counters().datagrams, 0u);
  EXPECT_EQ(reported, 10);
  EXPECT_TRUE(last);
  // Refused PDUs: empty or larger than 8192 bytes.
  pub.publish({});
  std::vector<std::byte> huge(8193);
  pub.publish(huge);
  EXPECT_EQ(pub.counters().rejected, 2u);
}

TEST(UdpPublisher, InvalidConfigurationThrowsNamingTheField) {
  auto expect_error = [](UdpPublisherConfig c, const std::string& what) {
    try {
      UdpPublisher p(c);
      ADD_FAILURE() << "no error for " << what;
    } catch (const PublisherError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  UdpPublisherConfig c;
  c.address = "not-an-address";
  expect_error(c, "address 'not-an-address'");
  c = {};
  c.port = 0;
  expect_error(c, "port 0");
  c = {};
  c.bundle_max_bytes = 9000;
  expect_error(c, "bundle_max_bytes 9000");
  c = {};
  c.address = "239.1.2.3";
  c.multicast_ttl = 0;
  expect_error(c, "multicast_ttl 0");
  c = {};
  c.address = "239.1.2.3";
  c.multicast_interface = "bogus";
  expect_error(c, "multicast_interface 'bogus'");
}

TEST(UdpPublisher, MulticastAndBroadcastSocketsConfigure) {
  // Construction only (tests send to 127.0.0.1 only): the options are accepted.
  UdpPublisherConfig m;
  m.address = "239.1.2.3";
  m.multicast_ttl = 4;
  m.multicast_interface = "127.0.0.1";
  EXPECT_NO_THROW(UdpPublisher{m});
  UdpPublisherConfig b;
  b.address = "255.255.255.255";
  EXPECT_NO_THROW(UdpPublisher{b});
}

}  // namespace
}  // namespace tgf::dis
