#include "server/exercise_control_listener.h"

#include <algorithm>
#include <chrono>
#include <span>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "core/error.h"

namespace tgf::server {

namespace ip = boost::asio::ip;

namespace {
// An IPv4 peer seen through an IPv6 socket compares as the IPv4 address.
ip::address plain(const ip::address& a) {
  if (a.is_v6() && a.to_v6().is_v4_mapped())
    return ip::make_address_v4(ip::v4_mapped, a.to_v6());
  return a;
}
}  // namespace

struct ExerciseControlListener::Socket {
  boost::asio::io_context io;
  ip::udp::socket socket{io};
  std::vector<ip::address> allowed;
  ip::address last_refused;
};

ExerciseControlListener::ExerciseControlListener(const ExerciseControlListenerConfig& config)
    : socket_(std::make_unique<Socket>()),
      control_(config.control),
      time_reference_(config.time_reference) {
  boost::system::error_code ec;
  const auto addr = ip::make_address(config.address, ec);
  if (ec) throw Error("dis-listen address '" + config.address + "': " + ec.message());
  if (!addr.is_loopback() && !config.allow_remote) {
    throw Error("dis-listen: refusing to listen on " + config.address +
                " (not loopback): DIS exercise control carries no credential; set "
                "dis.listen_allow_remote (--dis-listen-allow-remote), best with an allow-list "
                "(dis.listen_allow_from)");
  }
  for (const auto& a : config.allowed_senders) {
    const auto sender = ip::make_address(a, ec);
    if (ec) throw Error("dis-listen allow-list: '" + a + "' is not an IP address");
    socket_->allowed.push_back(plain(sender));
  }
  auto& s = socket_->socket;
  s.open(addr.is_v6() ? ip::udp::v6() : ip::udp::v4());
  // No SO_REUSEADDR: on a UDP socket it would let a second server bind the same port and take
  // a share of the requests silently.
  s.bind({addr, config.port}, ec);
  if (ec) {
    throw Error("dis-listen " + config.address + ":" + std::to_string(config.port) + ": " +
                ec.message() +
                (ec == boost::asio::error::address_in_use ? " (another tgf-server?)" : ""));
  }
  s.non_blocking(true);
}

ExerciseControlListener::~ExerciseControlListener() = default;

std::optional<ExerciseControlListener::Request> ExerciseControlListener::receive() {
  auto& s = socket_->socket;
  const auto& allowed = socket_->allowed;
  for (;;) {
    ip::udp::endpoint from;
    boost::system::error_code ec;
    const std::size_t n = s.receive_from(boost::asio::buffer(buffer_), from, 0, ec);
    if (ec) return std::nullopt;  // would_block: nothing more now
    if (!allowed.empty() &&
        std::find(allowed.begin(), allowed.end(), plain(from.address())) == allowed.end()) {
      ++refused_senders_;
      socket_->last_refused = from.address();  // no allocation per datagram
      continue;
    }
    const double past_hour = dis::seconds_past_utc_hour(std::chrono::system_clock::now());
    const auto r = control_.handle(std::span<const std::byte>(buffer_.data(), n),
                                   dis::encode_timestamp(past_hour, time_reference_));
    if (r.ack_size) s.send_to(boost::asio::buffer(r.ack.data(), r.ack_size), from, 0, ec);
    if (r.action != dis::ControlAction::none) return Request{r.action, from.address().to_string()};
  }
}

std::string ExerciseControlListener::last_refused_sender() const {
  return refused_senders_ ? socket_->last_refused.to_string() : std::string();
}

std::uint16_t ExerciseControlListener::local_port() const {
  boost::system::error_code ec;
  const auto ep = socket_->socket.local_endpoint(ec);
  return ec ? 0 : ep.port();
}

}  // namespace tgf::server
