// The control server over real loopback TCP (127.0.0.1, port 0): many clients, ordered replies,
// hostile input (overlong lines, binary garbage, floods, resets), tokens, limits and shutdown.
#include "server/control_server.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>
#include <thread>

#include "core/error.h"
#include "loopback_support.h"

namespace tgf::server {
namespace {

using namespace std::chrono_literals;
using testing::DrainThread;
using testing::FakeSimulation;
using testing::LoopbackClient;

ControlConfig loopback_config() {
  ControlConfig c;
  c.address = "127.0.0.1";
  c.port = 0;
  return c;
}

/// A server, its queue and a fake simulation draining it.
struct Rig {
  explicit Rig(ControlConfig config = loopback_config(), std::size_t queue_capacity = 256)
      : queue(queue_capacity), server(std::move(config), queue), drain(queue, sim) {
    server.start();
  }
  FakeSimulation sim;
  CommandQueue queue;
  ControlServer server;
  DrainThread drain;
};

bool wait_for(const std::function<bool()>& cond, std::chrono::milliseconds timeout = 5s) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (cond()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return cond();
}

TEST(ControlServer, AnswersEveryKindOfReply) {
  Rig rig;
  ASSERT_NE(rig.server.port(), 0);
  LoopbackClient c(rig.server.port());
  ASSERT_TRUE(c.connected());
  EXPECT_EQ(c.request("CRE KLM1 A320 52.3 4.76 90 FL240 280"), "OK CRE KLM1");
  EXPECT_EQ(c.request("cre klm1 A320 52.3 4.76 90 FL240 280"), "ERR DUPLICATE KLM1 exists");
  EXPECT_EQ(c.request("CRE KLM2 XX99 52.3 4.76 90 FL240 280"),
            "ERR UNKNOWN_TYPE no aircraft type 'XX99'");
  EXPECT_EQ(c.request("CRE KLM2 A320 52.3 4.76 90 FL410 280"), "ERR REJECTED above the ceiling");
  EXPECT_EQ(c.request("HDG KLM1 270"), "OK HDG KLM1 270");
  EXPECT_EQ(c.request("HDG NOBODY 270"), "ERR UNKNOWN_CALLSIGN no aircraft 'NOBODY'");
  EXPECT_EQ(c.request("FLY KLM1"), "ERR UNKNOWN_VERB no command 'FLY' (HELP lists them)");
  EXPECT_EQ(c.request("HDG KLM1 400").rfind("ERR BAD_ARG hdg: '400' is out of range", 0), 0u);
  EXPECT_EQ(c.request("HDG KLM1").rfind("ERR ARG_COUNT HDG takes 2 to 3 arguments", 0), 0u);
  EXPECT_EQ(c.request("HELP DCT").rfind("OK DIRECT callsign wpt", 0), 0u);
  EXPECT_EQ(c.request("LIST"), "OK 1 aircraft KLM1");
  EXPECT_EQ(rig.sim.aircraft_count(), 1u);  // the refused CREs changed nothing
}

TEST(ControlServer, JsonModeIsPerSession) {
  Rig rig;
  LoopbackClient json(rig.server.port()), text(rig.server.port());
  const auto ok = nlohmann::json::parse(json.request("FORMAT JSON"));
  EXPECT_TRUE(ok.at("ok").get<bool>());
  const auto list = nlohmann::json::parse(json.request("LIST"));
  EXPECT_EQ(list.at("data").at("callsigns").size(), 0u);
  const auto err = nlohmann::json::parse(json.request("HDG X 999"));
  EXPECT_FALSE(err.at("ok").get<bool>());
  EXPECT_EQ(err.at("error"), "BAD_ARG");
  EXPECT_EQ(text.request("LIST"), "OK 0 aircraft");  // the other session stays in text
  EXPECT_EQ(json.request("FORMAT TEXT"), "OK format TEXT");
}

TEST(ControlServer, PipelinedRepliesKeepLineOrder) {
  Rig rig;
  LoopbackClient c(rig.server.port());
  // Queued (sim) and immediate (parser, HELP) answers interleaved in one write.
  c.send("CRE A1 A320 0 0 0 FL100 250\nFLY\nHDG A1 90\nHELP\nHDG A1 999\nLIST\n\n  \nSTATUS\r\n");
  const std::vector<std::string> expect_prefix = {
      "OK CRE A1",   "ERR UNKNOWN_VERB", "OK HDG A1 90",  "OK commands:",
      "ERR BAD_ARG", "OK 1 aircraft A1", "OK status fake"};
  for (const std::string& p : expect_prefix) {
    const auto line = c.read_line();
    ASSERT_TRUE(line) << "missing reply for " << p;
    EXPECT_EQ(line->rfind(p, 0), 0u) << *line << " (expected " << p << ")";
  }
  EXPECT_FALSE(c.read_line(100ms));  // blank lines get no reply
}

void many_clients_at_once(int io_threads) {
  ControlConfig cfg = loopback_config();
  cfg.threads = io_threads;
  Rig rig(cfg);
  constexpr int kClients = 8, kCommands = 40;
  std::vector<std::thread> threads;
  std::atomic<int> good{0};
  for (int i = 0; i < kClients; ++i) {
    threads.emplace_back([&, i] {
      LoopbackClient c(rig.server.port());
      const std::string cs = "T" + std::to_string(i);
      if (c.request("CRE " + cs + " B744 10 10 0 FL300 M0.85") == "OK CRE " + cs) ++good;
      for (int k = 0; k < kCommands; ++k) {
        const int hdg = (i * 37 + k * 11) % 360;
        if (c.request("HDG " + cs + " " + std::to_string(hdg)) ==
            "OK HDG " + cs + " " + std::to_string(hdg)) {
          ++good;
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(good.load(), kClients * (kCommands + 1));
  EXPECT_EQ(rig.sim.aircraft_count(), static_cast<std::size_t>(kClients));
}

TEST(ControlServer, ManyClientsAtOnce) {
  many_clients_at_once(1);
}
TEST(ControlServer, ManyClientsAtOnceOnTwoIoThreads) {
  many_clients_at_once(2);
}

TEST(ControlServer, OverlongLineIsRefusedAndTheSessionGoesOn) {
  ControlConfig cfg = loopback_config();
  cfg.session.max_line_bytes = 64;
  Rig rig(cfg);
  LoopbackClient c(rig.server.port());
  c.send("HDG " + std::string(100000, 'X') + "\n");
  EXPECT_EQ(c.read_line().value_or(""), "ERR LINE_TOO_LONG line longer than 64 bytes; discarded");
  EXPECT_EQ(c.request("LIST"), "OK 0 aircraft");
}

TEST(ControlServer, BinaryGarbageGetsErrorsNeverACrash) {
  Rig rig;
  LoopbackClient c(rig.server.port());
  std::mt19937 rng(20261212);
  std::string garbage;
  for (int i = 0; i < 20000; ++i) garbage += static_cast<char>(rng() & 0xff);
  garbage += "\nSTATUS\n";
  c.send(garbage);
  int errors = 0;
  for (;;) {
    const auto line = c.read_line();
    ASSERT_TRUE(line) << "no STATUS reply after the garbage";
    if (*line == "OK status fake") break;
    EXPECT_EQ(line->rfind("ERR ", 0), 0u) << *line;
    EXPECT_EQ(line->find('\r'), std::string::npos);
    ++errors;
  }
  EXPECT_GT(errors, 10);
  EXPECT_EQ(rig.sim.aircraft_count(), 0u);
}

TEST(ControlServer, FloodBeyondTheQueueBoundIsAnsweredBusyAndNothingIsLost) {
  ControlConfig cfg = loopback_config();
  cfg.session.max_pending = 32;
  Rig rig(cfg, /*queue_capacity=*/8);
  rig.drain.pause();  // the simulation is busy: nothing drains
  LoopbackClient c(rig.server.port());
  constexpr int kLines = 200;
  std::string flood;
  for (int i = 0; i < kLines; ++i) flood += "STATUS\n";
  c.send(flood);
  // Back-pressure: with the queue stuck, the session holds at most max_pending replies and
  // stops reading; the first reply cannot go out before the simulation answers it.
  EXPECT_FALSE(c.read_line(200ms));
  EXPECT_EQ(rig.queue.size(), 8u);
  rig.drain.resume();
  int ok = 0, busy = 0;
  for (int i = 0; i < kLines; ++i) {
    const auto line = c.read_line();
    ASSERT_TRUE(line) << "reply " << i << " missing";
    if (*line == "OK status fake") {
      ++ok;
    } else {
      EXPECT_EQ(line->rfind("ERR BUSY command queue full (8 waiting)", 0), 0u) << *line;
      ++busy;
    }
    if (i < 8) {
      EXPECT_EQ(*line, "OK status fake") << "the first 8 were queued";
    }
  }
  EXPECT_EQ(ok + busy, kLines);
  EXPECT_GE(busy, 24);  // at least the 24 beyond the queue before reading paused
  EXPECT_GE(rig.queue.rejected(), static_cast<std::uint64_t>(busy));
  EXPECT_EQ(c.request("LIST"), "OK 0 aircraft");
}

TEST(ControlServer, AbruptDisconnectLeavesTheServerAndOthersWorking) {
  Rig rig;
  LoopbackClient other(rig.server.port());
  {
    LoopbackClient rude(rig.server.port());
    rude.send("CRE GONE A320 0 0 0 FL100 250\nHELP\nLIST\nPAR");  // last line unfinished
    rude.reset();
  }
  {
    LoopbackClient rude(rig.server.port());
    rude.send("STATUS\n");
    // closes without reading its reply
  }
  EXPECT_TRUE(wait_for([&] { return rig.server.session_count() == 1; }));
  EXPECT_EQ(other.request("STATUS"), "OK status fake");
  // A command accepted before the reset is still applied; only its reply is dropped.
  EXPECT_TRUE(wait_for([&] { return rig.sim.aircraft_count() == 1; }));
}

TEST(ControlServer, TokenGuardsTheSession) {
  ControlConfig cfg = loopback_config();
  cfg.session.token = "s3cret-s3cret-s3cret";
  cfg.session.auth_timeout = 300ms;
  Rig rig(cfg);
  {
    LoopbackClient c(rig.server.port());
    EXPECT_EQ(c.request("LIST"), "ERR AUTH authenticate first: AUTH <token>");
    EXPECT_EQ(c.request("HELP"), "ERR AUTH authenticate first: AUTH <token>");
    EXPECT_EQ(c.request("AUTH s3cret-s3cret-s3cret"), "OK authenticated");
    EXPECT_EQ(c.request("LIST"), "OK 0 aircraft");
  }
  {
    LoopbackClient c(rig.server.port());
    EXPECT_EQ(c.request("AUTH guess"), "ERR AUTH wrong token; closing");
    EXPECT_TRUE(c.closed_by_server());
  }
  {
    LoopbackClient c(rig.server.port());  // says nothing: closed after auth_timeout
    EXPECT_EQ(c.read_line(3s).value_or(""), "ERR AUTH no AUTH within 300 ms; closing");
    EXPECT_TRUE(c.closed_by_server(3s));
  }
  EXPECT_EQ(rig.sim.applied(), 1u);  // only the authenticated LIST reached the simulation
}

TEST(ControlServer, NoTokenNeededOnLoopbackByDefault) {
  Rig rig;
  LoopbackClient c(rig.server.port());
  EXPECT_EQ(c.request("AUTH anything"), "OK no token required");
}

TEST(ControlServer, ConfigurationErrorsAreRefusedAtConstruction) {
  CommandQueue q(4);
  ControlConfig remote = loopback_config();
  remote.address = "0.0.0.0";  // refused before any socket is opened
  try {
    ControlServer s(remote, q);
    FAIL() << "listening on 0.0.0.0 without a token was allowed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not loopback"), std::string::npos) << e.what();
  }
  ControlConfig bad = loopback_config();
  bad.address = "localhost";
  EXPECT_THROW(ControlServer(bad, q), Error);
  ControlConfig spaces = loopback_config();
  spaces.session.token = "two words";
  EXPECT_THROW(ControlServer(spaces, q), Error);
  ControlConfig threads = loopback_config();
  threads.threads = 0;
  EXPECT_THROW(ControlServer(threads, q), Error);

  ControlServer first(loopback_config(), q);
  ControlConfig same = loopback_config();
  same.port = first.port();
  try {
    ControlServer second(same, q);
    FAIL() << "two servers bound one port";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:"), std::string::npos);
  }
}

TEST(ControlServer, TooManySessionsAreTurnedAway) {
  ControlConfig cfg = loopback_config();
  cfg.max_sessions = 2;
  Rig rig(cfg);
  LoopbackClient a(rig.server.port()), b(rig.server.port());
  EXPECT_EQ(a.request("STATUS"), "OK status fake");
  EXPECT_EQ(b.request("STATUS"), "OK status fake");
  LoopbackClient c(rig.server.port());
  EXPECT_EQ(c.read_line().value_or(""), "ERR BUSY too many sessions (2); closing");
  EXPECT_TRUE(c.closed_by_server());
  EXPECT_EQ(a.request("STATUS"), "OK status fake");
}

TEST(ControlServer, IdleTimeoutClosesASilentSession) {
  ControlConfig cfg = loopback_config();
  cfg.session.idle_timeout = 500ms;
  Rig rig(cfg);
  LoopbackClient quiet(rig.server.port()), chatty(rig.server.port());
  for (int i = 0; i < 14; ++i) {  // 700 ms of traffic keeps `chatty` open past the timeout
    EXPECT_EQ(chatty.request("STATUS"), "OK status fake");
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_TRUE(quiet.closed_by_server(3s));
  EXPECT_EQ(chatty.request("STATUS"), "OK status fake");
}

// Issue 13 item 2: 64 idle clients took every slot for as long as they stayed. Now a pilot is
// turned away only until the idle timeout closes them, and STATUS's counters say so.
TEST(ControlServer, SixtyFourIdleClientsLockAPilotOutOnlyUntilTheIdleTimeout) {
  ControlConfig cfg = loopback_config();
  ASSERT_EQ(cfg.max_sessions, 64u);
  cfg.session.idle_timeout = 3s;
  Rig rig(cfg);
  std::vector<std::unique_ptr<LoopbackClient>> idle;
  for (int i = 0; i < 64; ++i) idle.push_back(std::make_unique<LoopbackClient>(rig.server.port()));
  ASSERT_TRUE(wait_for([&] { return rig.server.session_count() == 64; }));
  {
    LoopbackClient early(rig.server.port());
    EXPECT_EQ(early.read_line().value_or(""), "ERR BUSY too many sessions (64); closing");
  }
  for (auto& c : idle) EXPECT_TRUE(c->closed_by_server(20s));
  LoopbackClient pilot(rig.server.port());
  EXPECT_EQ(pilot.request("STATUS"), "OK status fake");
  const auto stats = rig.server.session_stats();
  EXPECT_EQ(stats->closed_idle.load(), 64u);
  EXPECT_EQ(stats->refused_busy.load(), 1u);
  EXPECT_EQ(stats->open.load(), 1u);
  EXPECT_EQ(stats->max_sessions.load(), 64u);
  EXPECT_EQ(stats->accepted.load(), 65u);
}

TEST(ControlServer, RemoteClientsLeaveTheReservedSlotsToLoopback) {
  ControlConfig cfg;
  cfg.max_sessions = 4;
  cfg.loopback_reserved = 1;
  EXPECT_TRUE(session_slot_free(cfg, 2, false));
  EXPECT_FALSE(session_slot_free(cfg, 3, false));  // the last slot is the operator's
  EXPECT_TRUE(session_slot_free(cfg, 3, true));
  EXPECT_FALSE(session_slot_free(cfg, 4, true));
  cfg.loopback_reserved = 0;
  EXPECT_TRUE(session_slot_free(cfg, 3, false));
  CommandQueue q(4);
  ControlConfig bad = loopback_config();
  bad.max_sessions = 2;
  bad.loopback_reserved = 2;  // nothing left for anyone else
  EXPECT_THROW(ControlServer(bad, q), Error);
}

TEST(ControlServer, ShortTokensAreRefused) {
  CommandQueue q(4);
  ControlConfig cfg = loopback_config();
  cfg.session.token = std::string(kMinTokenLength - 1, 'k');
  try {
    ControlServer s(cfg, q);
    FAIL() << "a " << cfg.session.token.size() << "-character token was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at least 16 characters (got 15)"), std::string::npos)
        << e.what();
  }
  cfg.session.token = std::string(kMinTokenLength, 'k');
  EXPECT_NO_THROW(ControlServer(cfg, q));
}

// Issue 13 item 7: AUTH could be tried 5,292 times a second. After a failure every attempt from
// the address, on any connection, waits for its back-off (100 ms, 200 ms, ...).
TEST(ControlServer, FailedAuthBacksOffPerAddress) {
  ControlConfig cfg = loopback_config();
  cfg.session.token = "0123456789abcdef";
  Rig rig(cfg);
  using Clock = std::chrono::steady_clock;
  auto attempt = [&](const std::string& token, std::string& reply) {
    LoopbackClient c(rig.server.port());
    const auto start = Clock::now();
    reply = c.request("AUTH " + token);
    return Clock::now() - start;
  };
  std::string reply;
  const auto start = Clock::now();
  attempt("wrong-wrong-wrong", reply);  // judged at F1, before any back-off
  EXPECT_EQ(reply, "ERR AUTH wrong token; closing");
  attempt("wrong-again-wrong", reply);  // judged no sooner than F1 + 100 ms = F2
  EXPECT_EQ(reply, "ERR AUTH wrong token; closing");
  attempt("0123456789abcdef", reply);  // right, but judged no sooner than F2 + 200 ms
  EXPECT_EQ(reply, "OK authenticated");
  EXPECT_GE(Clock::now() - start, 300ms);  // a lower bound: it cannot be met by a fast machine
  EXPECT_EQ(rig.server.session_stats()->auth_failures.load(), 2u);
  // A success forgets the address: the next attempt is judged at once.
  attempt("0123456789abcdef", reply);
  EXPECT_EQ(reply, "OK authenticated");
}

TEST(ControlServer, QuitClosesAfterTheReply) {
  Rig rig;
  LoopbackClient c(rig.server.port());
  c.send("STATUS\nQUIT\nSTATUS\n");
  EXPECT_EQ(c.read_line().value_or(""), "OK status fake");
  EXPECT_EQ(c.read_line().value_or(""), "OK bye");
  EXPECT_TRUE(c.closed_by_server());
}

TEST(ControlServer, StopClosesTheAcceptorAndEverySession) {
  FakeSimulation sim;
  CommandQueue q(16);
  auto server = std::make_unique<ControlServer>(loopback_config(), q);
  server->start();
  const std::uint16_t port = server->port();
  LoopbackClient a(port), b(port), c(port);
  EXPECT_TRUE(wait_for([&] { return server->session_count() == 3; }));
  a.send("STATUS\n");  // queued, never drained before the stop
  EXPECT_TRUE(wait_for([&] { return q.size() == 1; }));
  server->stop();
  server->stop();  // idempotent
  EXPECT_TRUE(a.closed_by_server());
  EXPECT_TRUE(b.closed_by_server());
  EXPECT_TRUE(c.closed_by_server());
  server.reset();
  EXPECT_EQ(q.drain(sim), 1u);  // its reply has nowhere to go and is dropped safely
  LoopbackClient late(port);
  EXPECT_FALSE(late.connected());
}

TEST(ControlServer, WriteTimeoutClosesAClientThatNeverReads) {
  ControlConfig cfg = loopback_config();
  cfg.session.write_timeout = 300ms;
  Rig rig(cfg);
  LoopbackClient c(rig.server.port());
  // HELP answers without the simulation (~400 bytes); 40000 of them far exceed what the
  // kernel buffers of a client that never reads can hold, so a write stalls.
  std::string flood;
  for (int i = 0; i < 40000; ++i) flood += "HELP\n";
  std::thread writer([&] { c.send(flood); });  // may block until the server closes
  // Closed by the write deadline, not by anything else (session_count() == 0 alone also held
  // before the session was accepted).
  EXPECT_TRUE(wait_for([&] { return rig.server.session_stats()->closed_write.load() == 1; }, 10s));
  EXPECT_TRUE(wait_for([&] { return rig.server.session_count() == 0; }, 10s));
  writer.join();
  EXPECT_EQ(rig.server.session_stats()->closed_idle.load(), 0u);
}

}  // namespace
}  // namespace tgf::server
