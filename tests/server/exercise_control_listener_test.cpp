// ExerciseControlListener alone, over loopback: a Stop/Freeze and a Start/Resume addressed to
// this simulation come out of receive() in order, each acknowledged to its sender; a PDU for
// another exercise is acknowledged by nobody and yields nothing.
#include "server/exercise_control_listener.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "core/error.h"
#include "dis/simulation_management_pdu.h"

namespace tgf::server {
namespace {

namespace ip = boost::asio::ip;
using namespace std::chrono_literals;

class ExerciseControlListenerTest : public ::testing::Test {
 protected:
  template <class Pdu>
  void send(Pdu pdu) {
    std::array<std::byte, 64> bytes{};
    const std::size_t n = dis::encode(pdu, bytes);
    ASSERT_GT(n, 0u);
    manager.send_to(boost::asio::buffer(bytes.data(), n),
                    {ip::make_address("127.0.0.1"), listener.local_port()});
  }
  /// receive() until it yields a request or 2 s pass (the datagram crosses loopback).
  std::optional<ExerciseControlListener::Request> next() {
    const auto deadline = std::chrono::steady_clock::now() + 2s;
    while (std::chrono::steady_clock::now() < deadline) {
      if (auto r = listener.receive()) return r;
      std::this_thread::sleep_for(1ms);
    }
    return std::nullopt;
  }
  std::optional<dis::AcknowledgePdu> ack() {
    std::array<std::byte, 256> buf{};
    const auto deadline = std::chrono::steady_clock::now() + 2s;
    while (std::chrono::steady_clock::now() < deadline) {
      boost::system::error_code ec;
      const std::size_t n = manager.receive(boost::asio::buffer(buf), 0, ec);
      dis::AcknowledgePdu a;
      if (!ec && dis::decode(std::span<const std::byte>(buf.data(), n), a) == dis::DecodeStatus::ok)
        return a;
      std::this_thread::sleep_for(1ms);
    }
    return std::nullopt;
  }

  static ExerciseControlListenerConfig loopback() {
    ExerciseControlListenerConfig c;
    c.address = "127.0.0.1";
    return c;
  }
  ExerciseControlListener listener{loopback()};
  boost::asio::io_context io;
  ip::udp::socket manager{io, {ip::make_address("127.0.0.1"), 0}};
};

TEST_F(ExerciseControlListenerTest, FreezeThenResumeEachAcknowledged) {
  manager.non_blocking(true);
  ASSERT_NE(listener.local_port(), 0);
  EXPECT_FALSE(listener.receive());  // nothing waiting
  dis::StopFreezePdu stop;
  stop.receiving = {1, 1, 0};  // site 1, application 1, the simulation itself
  stop.request_id = 41;
  send(stop);
  const auto r1 = next();
  ASSERT_TRUE(r1);
  EXPECT_EQ(r1->action, dis::ControlAction::freeze);
  EXPECT_EQ(r1->from, "127.0.0.1");
  auto a1 = ack();
  ASSERT_TRUE(a1);
  EXPECT_EQ(a1->request_id, 41u);

  dis::StartResumePdu start;
  start.receiving = {1, 1, 0};
  start.request_id = 42;
  send(start);
  const auto r2 = next();
  ASSERT_TRUE(r2);
  EXPECT_EQ(r2->action, dis::ControlAction::resume);
  auto a2 = ack();
  ASSERT_TRUE(a2);
  EXPECT_EQ(a2->request_id, 42u);
  EXPECT_EQ(listener.counters().freezes, 1u);
  EXPECT_EQ(listener.counters().resumes, 1u);
}

TEST_F(ExerciseControlListenerTest, AnotherExercisesRequestYieldsNothing) {
  manager.non_blocking(true);
  dis::StopFreezePdu stop;
  stop.exercise_id = 9;  // ours is 1
  stop.receiving = {1, 1, 0};
  send(stop);
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(listener.receive());
  EXPECT_EQ(listener.counters().not_addressed, 1u);
  EXPECT_FALSE(ack());
}

// Issue 13 item 7: an unauthenticated Stop/Freeze from any host froze the simulation.
TEST(ExerciseControlListener, ANonLoopbackAddressNeedsAnExplicitOption) {
  ExerciseControlListenerConfig c;
  EXPECT_EQ(c.address, "127.0.0.1");  // the default
  c.address = "0.0.0.0";
  try {
    ExerciseControlListener l{c};
    FAIL() << "listened on 0.0.0.0 without dis.listen_allow_remote";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not loopback"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--dis-listen-allow-remote"), std::string::npos);
  }
}

TEST(ExerciseControlListener, ASecondListenerOnThePortFails) {
  ExerciseControlListener first{ExerciseControlListenerConfig{}};
  ExerciseControlListenerConfig same;
  same.port = first.local_port();
  try {
    ExerciseControlListener second{same};
    FAIL() << "two listeners bound UDP port " << same.port;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another tgf-server?"), std::string::npos) << e.what();
  }
}

TEST_F(ExerciseControlListenerTest, SendersOffTheAllowListAreDroppedUnanswered) {
  ExerciseControlListenerConfig c = loopback();
  c.allowed_senders = {"127.0.0.2"};  // not the manager (127.0.0.1)
  ExerciseControlListener guarded{c};
  manager.non_blocking(true);
  dis::StopFreezePdu stop;
  stop.receiving = {1, 1, 0};
  std::array<std::byte, 64> bytes{};
  const std::size_t n = dis::encode(stop, bytes);
  for (int i = 0; i < 3; ++i)
    manager.send_to(boost::asio::buffer(bytes.data(), n),
                    {ip::make_address("127.0.0.1"), guarded.local_port()});
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (guarded.refused_senders() < 3 && std::chrono::steady_clock::now() < deadline) {
    EXPECT_FALSE(guarded.receive());
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(guarded.refused_senders(), 3u);
  EXPECT_EQ(guarded.last_refused_sender(), "127.0.0.1");
  EXPECT_EQ(guarded.counters().freezes, 0u);
  EXPECT_FALSE(ack());

  ExerciseControlListenerConfig ours = loopback();
  ours.allowed_senders = {"127.0.0.1"};
  ExerciseControlListener open{ours};
  manager.send_to(boost::asio::buffer(bytes.data(), n),
                  {ip::make_address("127.0.0.1"), open.local_port()});
  std::optional<ExerciseControlListener::Request> r;
  for (auto until = std::chrono::steady_clock::now() + 2s;
       !r && std::chrono::steady_clock::now() < until;)
    r = open.receive();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->action, dis::ControlAction::freeze);
  EXPECT_EQ(open.refused_senders(), 0u);

  ExerciseControlListenerConfig bad = loopback();
  bad.allowed_senders = {"host.example"};
  EXPECT_THROW(ExerciseControlListener{bad}, Error);
}

TEST(ExerciseControlListener, ABadAddressIsAClearError) {
  ExerciseControlListenerConfig c;
  c.address = "not-an-address";
  EXPECT_THROW(ExerciseControlListener{c}, Error);
}

}  // namespace
}  // namespace tgf::server
