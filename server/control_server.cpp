#include "server/control_server.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>

#include "core/error.h"
#include "server/log_throttle.h"

namespace tgf::server {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

void validate(const ControlConfig& c) {
  if (c.threads < 1) throw Error(fmt::format("control: threads must be >= 1 (got {})", c.threads));
  if (c.max_sessions < 1) throw Error("control: max_sessions must be >= 1");
  if (c.session.max_line_bytes < 16) {
    throw Error(fmt::format("control: session.max_line_bytes must be >= 16 (got {})",
                            c.session.max_line_bytes));
  }
  if (c.loopback_reserved >= c.max_sessions) {
    throw Error(fmt::format("control: loopback_reserved ({}) must be below max_sessions ({})",
                            c.loopback_reserved, c.max_sessions));
  }
  if (c.session.max_pending < 1) throw Error("control: session.max_pending must be >= 1");
  if (c.session.max_output_bytes < 1) throw Error("control: session.max_output_bytes must be >= 1");
  if (c.session.auth_timeout.count() <= 0 || c.session.write_timeout.count() <= 0 ||
      c.session.idle_timeout.count() < 0) {
    throw Error("control: auth_timeout and write_timeout must be positive, idle_timeout >= 0");
  }
  for (char ch : c.session.token) {
    if (ch <= ' ' || ch >= 0x7f || ch == ',') {
      throw Error("control: token must be printable ASCII without spaces or commas");
    }
  }
  if (!c.session.token.empty() && c.session.token.size() < kMinTokenLength) {
    throw Error(fmt::format("control: token must be at least {} characters (got {})",
                            kMinTokenLength, c.session.token.size()));
  }
}

tcp::endpoint endpoint_of(const ControlConfig& c) {
  boost::system::error_code ec;
  const asio::ip::address addr = asio::ip::make_address(c.address, ec);
  if (ec) throw Error(fmt::format("control: address '{}' is not an IP address", c.address));
  if (!addr.is_loopback() && c.session.token.empty() && !c.allow_remote_without_token) {
    throw Error(fmt::format(
        "control: refusing to listen on {} (not loopback) without a token; set a token or "
        "allow_remote_without_token",
        c.address));
  }
  return {addr, c.port};
}

}  // namespace

ControlServer::ControlServer(ControlConfig config, CommandQueue& queue)
    : config_((validate(config), std::move(config))),
      queue_(queue),
      acceptor_(asio::make_strand(io_)) {  // its own strand: stop() and accepts never overlap
  const tcp::endpoint ep = endpoint_of(config_);
  boost::system::error_code ec;
  acceptor_.open(ep.protocol(), ec);
  // SO_REUSEADDR lets a restart bind while old connections linger in TIME_WAIT; on Linux it
  // never lets two listening sockets share a port, so a second server still fails here.
  if (!ec) acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor_.bind(ep, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw Error(fmt::format("control: cannot listen on {}:{}: {}{}", config_.address,
                            config_.port, ec.message(),
                            ec == asio::error::address_in_use ? " (another tgf-server?)" : ""));
  }
  shared_->stats.max_sessions = config_.max_sessions;
  port_ = acceptor_.local_endpoint().port();
}

ControlServer::~ControlServer() {
  stop();
  std::lock_guard lock(gate_->mutex);
  gate_->open = false;  // the simulation may still drain replies meant for our sessions
}

void ControlServer::start() {
  {
    std::lock_guard lock(mutex_);
    if (stopped_ || !threads_.empty()) return;
  }
  do_accept();
  for (int i = 0; i < config_.threads; ++i) threads_.emplace_back([this] { io_.run(); });
  spdlog::info("control: listening on {}:{} ({}, {} I/O thread{})", config_.address, port_,
               config_.session.token.empty() ? "no token" : "token required", config_.threads,
               config_.threads == 1 ? "" : "s");
}

void ControlServer::do_accept() {
  acceptor_.async_accept(asio::make_strand(io_), [this](boost::system::error_code ec,
                                                        tcp::socket socket) {
    if (!acceptor_.is_open()) return;  // stop() ran first
    if (!ec) {
      boost::system::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      const auto peer = socket.remote_endpoint(ignored);
      const bool loopback = !ignored && peer.address().is_loopback();
      auto session = std::make_shared<ControlSession>(
          std::move(socket), config_.session, queue_, gate_, shared_,
          [this](const std::shared_ptr<ControlSession>& s) { remove(s); });
      bool refuse = false;
      std::size_t open = 0;
      auto& stats = shared_->stats;
      {
        std::lock_guard lock(mutex_);
        if (stopped_) return;
        refuse = !session_slot_free(config_, sessions_.size(), loopback);
        (refuse ? refused_ : sessions_).insert(session);
        open = sessions_.size();
        stats.open = open;
      }
      if (refuse) {
        // Rate-limited: a client hammering a full server would otherwise fill the log.
        std::uint64_t held = 0;
        ++stats.refused_busy;
        if (busy_log_.allow(std::chrono::steady_clock::now(), held))
          spdlog::warn("control: refused a client: {} sessions open{}", open,
                       held ? fmt::format(" ({} refusals before it not logged)", held)
                            : std::string());
        session->refuse(Reply::error(
            ErrorCode::busy, fmt::format("too many sessions ({}); closing", config_.max_sessions)));
      } else {
        ++stats.accepted;
        session->start();
      }
    }
    do_accept();
  });
}

void ControlServer::remove(const std::shared_ptr<ControlSession>& session) {
  std::lock_guard lock(mutex_);
  sessions_.erase(session);
  refused_.erase(session);
  shared_->stats.open = sessions_.size();
}

bool session_slot_free(const ControlConfig& config, std::size_t open, bool from_loopback) {
  const std::size_t limit =
      from_loopback ? config.max_sessions : config.max_sessions - config.loopback_reserved;
  return open < limit;
}

void ControlServer::stop() {
  std::set<std::shared_ptr<ControlSession>> sessions;
  {
    std::lock_guard lock(mutex_);
    if (stopped_ && threads_.empty()) return;
    stopped_ = true;
    sessions.swap(sessions_);
    sessions.merge(refused_);
  }
  asio::post(acceptor_.get_executor(), [this] {
    boost::system::error_code ignored;
    acceptor_.close(ignored);
  });
  for (const auto& s : sessions) s->stop();
  sessions.clear();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
  if (acceptor_.is_open()) {  // never started: nothing ran the posted close
    boost::system::error_code ignored;
    acceptor_.close(ignored);
  }
}

std::size_t ControlServer::session_count() const {
  std::lock_guard lock(mutex_);
  return sessions_.size();
}

}  // namespace tgf::server
