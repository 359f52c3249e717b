#include "server/control_session.h"

#include <algorithm>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/commands/session_commands.h"

namespace tgf::server {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

ControlSession::ControlSession(asio::ip::tcp::socket socket, const SessionLimits& limits,
                               CommandQueue& queue, std::shared_ptr<DeliveryGate> gate,
                               std::shared_ptr<SessionShared> shared, OnClosed on_closed)
    : socket_(std::move(socket)),
      timer_(socket_.get_executor()),
      limits_(limits),
      queue_(queue),
      gate_(std::move(gate)),
      shared_(std::move(shared)),
      on_closed_(std::move(on_closed)),
      splitter_(limits.max_line_bytes),
      authenticated_(limits.token.empty()) {
  boost::system::error_code ec;
  const auto ep = socket_.remote_endpoint(ec);
  peer_ = ec ? std::string("unknown") : ep.address().to_string();
}

void ControlSession::start() {
  asio::post(socket_.get_executor(), [self = shared_from_this()] {
    self->started_ = self->last_input_ = Clock::now();
    self->arm_timer();
    self->do_read();
  });
}

void ControlSession::stop() {
  asio::post(socket_.get_executor(), [self = shared_from_this()] { self->close(); });
}

void ControlSession::refuse(Reply reply) {
  asio::post(socket_.get_executor(), [self = shared_from_this(), reply = std::move(reply)] {
    self->started_ = self->last_input_ = Clock::now();
    self->quitting_ = true;
    self->answer_now(reply);
  });
}

bool ControlSession::can_read() const {
  return !closed_ && !quitting_ && !deferred_auth_ && slots_.size() < limits_.max_pending &&
         out_.size() < limits_.max_output_bytes;
}

void ControlSession::do_read() {
  if (processing_) return;  // process_input() is on the stack and will carry on
  if (!unprocessed_.empty()) process_input();
  if (reading_ || !can_read() || !unprocessed_.empty()) return;
  reading_ = true;
  socket_.async_read_some(asio::buffer(read_buf_),
                          [self = shared_from_this()](boost::system::error_code ec, std::size_t n) {
                            self->reading_ = false;
                            if (ec) {  // EOF, reset, or closed by us: nothing new starts
                              self->close();
                              return;
                            }
                            self->last_input_ = Clock::now();
                            self->unprocessed_ = std::string_view(self->read_buf_.data(), n);
                            self->do_read();
                          });
}

void ControlSession::process_input() {
  processing_ = true;
  while (!unprocessed_.empty() && can_read()) {
    const LineSplitter::Result r = splitter_.next(unprocessed_);
    if (r.status == LineSplitter::Status::complete) {
      handle_line(r.line);
    } else if (r.status == LineSplitter::Status::too_long) {
      answer_now(Reply::error(
          ErrorCode::line_too_long,
          fmt::format("line longer than {} bytes; discarded", limits_.max_line_bytes)));
    }
  }
  processing_ = false;
}

void ControlSession::handle_line(std::string_view line) {
  if (is_blank(line)) return;
  ParseResult parsed = parse_command(line);
  if (auto* err = std::get_if<ParseError>(&parsed)) {
    answer_now(err->reply());
    return;
  }
  handle_command(std::get<Command>(std::move(parsed)));
}

void ControlSession::handle_command(Command&& command) {
  // Before authentication only AUTH and QUIT are answered.
  if (!authenticated_ && !std::holds_alternative<Authenticate>(command) &&
      !std::holds_alternative<Quit>(command)) {
    answer_now(Reply::error(ErrorCode::auth, "authenticate first: AUTH <token>"));
    return;
  }
  const CommandSpec& spec = spec_of(command);
  if (spec.scope == Scope::session) {
    if (std::holds_alternative<Authenticate>(command) && !limits_.token.empty()) {
      const auto now = Clock::now();
      const auto at = shared_->throttle.admit(peer_, now);
      if (at > now) {  // this address failed before: judged after its back-off
        deferred_auth_ = std::move(command);
        auth_at_ = at;
        arm_timer();
        return;
      }
    }
    answer_session_command(command);
    return;
  }
  const std::uint64_t id = front_id_ + slots_.size();
  slots_.emplace_back();
  const ReplyFormat format = format_;
  std::weak_ptr<ControlSession> weak = shared_from_this();
  auto on_reply = [weak, gate = gate_, id, format](Reply reply) {
    std::lock_guard lock(gate->mutex);
    if (!gate->open) return;
    if (auto self = weak.lock()) {
      asio::post(self->socket_.get_executor(),
                 [self, id, format, reply = std::move(reply)] { self->fill(id, format, reply); });
    }
  };
  if (!queue_.post(std::move(command), std::move(on_reply))) {
    fill(id, format, busy_reply(queue_));
  }
}

void ControlSession::answer_session_command(const Command& command) {
  const bool was_authenticated = authenticated_;
  SessionContext ctx{format_, authenticated_, quitting_, limits_.token};
  answer_now(spec_of(command).session(command, ctx));
  if (std::holds_alternative<Authenticate>(command) && !limits_.token.empty()) {
    if (authenticated_) {
      shared_->throttle.success(peer_);
    } else {
      const std::uint32_t n = shared_->throttle.failure(peer_, Clock::now());
      ++shared_->stats.auth_failures;
      // One line per failure: the back-off bounds them to a few per address and minute.
      spdlog::warn("control: wrong AUTH token from {} ({} in a row; its next attempt waits {} ms)",
                   peer_, n, shared_->throttle.backoff(n).count());
    }
  }
  if (authenticated_ != was_authenticated) arm_timer();  // the AUTH deadline is gone
}

void ControlSession::answer_now(const Reply& reply) {
  const std::uint64_t id = front_id_ + slots_.size();
  slots_.emplace_back();
  fill(id, format_, reply);
}

void ControlSession::fill(std::uint64_t id, ReplyFormat format, const Reply& reply) {
  if (closed_ || id < front_id_ || id - front_id_ >= slots_.size()) return;
  Slot& slot = slots_[id - front_id_];
  slot.line = encode(reply, format);
  slot.line += '\n';
  slot.ready = true;
  flush();
}

void ControlSession::flush() {
  while (!slots_.empty() && slots_.front().ready) {
    out_ += slots_.front().line;
    slots_.pop_front();
    ++front_id_;
  }
  do_write();
  do_read();  // resumes a paused reader once there is room again
}

void ControlSession::do_write() {
  if (writing_ || closed_) return;
  if (out_.empty()) {
    if (quitting_ && slots_.empty()) close();
    return;
  }
  writing_ = true;
  writing_buf_.swap(out_);
  out_.clear();
  write_started_ = Clock::now();
  arm_timer();
  asio::async_write(socket_, asio::buffer(writing_buf_),
                    [self = shared_from_this()](boost::system::error_code ec, std::size_t) {
                      self->writing_ = false;
                      if (ec) {
                        self->close();
                        return;
                      }
                      self->writing_buf_.clear();
                      self->arm_timer();
                      self->flush();
                    });
}

void ControlSession::arm_timer() {
  if (closed_) return;
  auto deadline = Clock::time_point::max();
  const bool awaiting_auth = !authenticated_ && !quitting_ && !deferred_auth_;
  if (awaiting_auth) deadline = std::min(deadline, started_ + limits_.auth_timeout);
  if (deferred_auth_) deadline = std::min(deadline, auth_at_);
  if (writing_) deadline = std::min(deadline, write_started_ + limits_.write_timeout);
  if (limits_.idle_timeout.count() > 0) {
    deadline = std::min(deadline, last_input_ + limits_.idle_timeout);
  }
  timer_.expires_at(deadline);
  timer_.async_wait([self = shared_from_this()](boost::system::error_code ec) {
    if (!ec) self->on_timer();
  });
}

void ControlSession::on_timer() {
  if (closed_) return;
  const auto now = Clock::now();
  if (deferred_auth_ && now >= auth_at_) {  // its back-off is over: judge it now
    const Command command = std::move(*deferred_auth_);
    deferred_auth_.reset();
    answer_session_command(command);
    arm_timer();
    do_read();
    return;
  }
  // An AUTH sent in time but held back by its back-off is not late.
  const bool auth_late = !authenticated_ && !quitting_ && !deferred_auth_ &&
                         now >= started_ + limits_.auth_timeout;
  const bool write_late = writing_ && now >= write_started_ + limits_.write_timeout;
  const bool idle = limits_.idle_timeout.count() > 0 && !deferred_auth_ &&
                    now >= last_input_ + limits_.idle_timeout;
  if (write_late) {
    ++shared_->stats.closed_write;
  } else if (auth_late) {
    ++shared_->stats.auth_failures;
  } else if (idle) {
    ++shared_->stats.closed_idle;
  }
  if (auth_late && !write_late) {
    quitting_ = true;  // say why, then close (the write deadline still applies)
    answer_now(Reply::error(ErrorCode::auth, fmt::format("no AUTH within {} ms; closing",
                                                         limits_.auth_timeout.count())));
    arm_timer();
    return;
  }
  if (auth_late || write_late || idle) {
    close();
    return;
  }
  arm_timer();
}

void ControlSession::close() {
  if (closed_) return;
  closed_ = true;
  boost::system::error_code ignored;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
  timer_.cancel();
  if (on_closed_) on_closed_(shared_from_this());
}

}  // namespace tgf::server
