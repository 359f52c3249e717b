#include "router.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <thread>

#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/commands/session_commands.h"
#include "server/partition.h"

namespace tgf::router {

using server::ErrorCode;
using server::Reply;

RouterSession::RouterSession(const RouterConfig& config)
    : config_(config), authenticated_(config.token.empty()) {
  for (const Endpoint& e : config_.servers)
    upstreams_.push_back(std::make_unique<Upstream>(e, config_.token, config_.timeout));
}

std::string RouterSession::partition_name(std::size_t i) const {
  return "partition " + std::to_string(i + 1) + "/" + std::to_string(config_.servers.size()) +
         " (" + config_.servers[i].text() + ")";
}

std::string RouterSession::handle(std::string_view line) {
  if (server::is_blank(line)) return {};
  auto parsed = server::parse_command(line);
  if (auto* err = std::get_if<server::ParseError>(&parsed)) return encode(err->reply(), format_);
  const server::Command& command = std::get<server::Command>(parsed);
  if (!authenticated_ && !std::holds_alternative<server::Authenticate>(command) &&
      !std::holds_alternative<server::Quit>(command))
    return encode(Reply::error(ErrorCode::auth, "authenticate first: AUTH <token>"), format_);
  const server::CommandSpec& spec = server::spec_of(command);
  if (spec.scope == server::Scope::session) {
    server::SessionContext ctx{format_, authenticated_, quitting_, config_.token};
    Reply r = spec.session(command, ctx);
    if (std::holds_alternative<server::Authenticate>(command) && !authenticated_)
      std::this_thread::sleep_for(std::chrono::seconds(1));  // a guess costs a second
    return encode(r, format_);
  }
  const std::string text(line);
  const bool by_callsign = server::command_callsign(command) != nullptr;
  return encode(by_callsign ? route(command, text) : fan_out(command, text), format_);
}

Reply RouterSession::route(const server::Command& command, const std::string& line) {
  const std::string& callsign = *server::command_callsign(command);
  const std::size_t i =
      server::partition_of(callsign, static_cast<unsigned>(config_.servers.size())) - 1;
  Upstream& up = *upstreams_[i];
  std::optional<Reply> r;
  if (up.send(line)) r = up.receive();
  if (r) return *r;
  return Reply::error(ErrorCode::unreachable,
                      partition_name(i) + ", which flies " + callsign + ", is unreachable: " +
                          up.error());
}

Reply RouterSession::fan_out(const server::Command& command, const std::string& line) {
  const std::size_t n = upstreams_.size();
  std::vector<bool> sent(n);
  for (std::size_t i = 0; i < n; ++i) sent[i] = upstreams_[i]->send(line);
  std::vector<std::optional<Reply>> replies(n);
  for (std::size_t i = 0; i < n; ++i)
    if (sent[i]) replies[i] = upstreams_[i]->receive();

  std::string unreachable, refused, done;
  std::optional<ErrorCode> refused_code;
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) {
    nlohmann::json p = {{"partition", i + 1}, {"server", config_.servers[i].text()}};
    if (!replies[i]) {
      unreachable += (unreachable.empty() ? "" : "; ") + partition_name(i) + ": " +
                     upstreams_[i]->error();
      p["unreachable"] = upstreams_[i]->error();
    } else if (!replies[i]->ok) {
      if (!refused_code) refused_code = replies[i]->code;
      refused += (refused.empty() ? "" : "; ") + partition_name(i) + ": " +
                 std::string(to_string(replies[i]->code)) + " " + replies[i]->message;
      p["error"] = to_string(replies[i]->code);
      p["message"] = replies[i]->message;
    } else {
      done += (done.empty() ? "" : ",") + std::to_string(i + 1);
      p["message"] = replies[i]->message;
      if (!replies[i]->data.is_null()) p["data"] = replies[i]->data;
    }
    parts.push_back(std::move(p));
  }

  // The merged answer of the partitions that answered OK.
  Reply merged = Reply::success("", {{"partitions", parts}});
  if (std::holds_alternative<server::ListAircraft>(command)) {
    std::size_t count = 0;
    std::string names;
    nlohmann::json all = nlohmann::json::array();
    for (std::size_t i = 0; i < n; ++i) {
      if (!replies[i] || !replies[i]->ok) continue;
      const auto& d = replies[i]->data;
      if (!d.is_object() || !d.contains("aircraft") || !d["aircraft"].is_array()) continue;
      for (auto a : d["aircraft"]) {
        a["partition"] = i + 1;
        if (a.contains("callsign") && a["callsign"].is_string())
          names += " " + a["callsign"].get<std::string>();
        all.push_back(std::move(a));
        ++count;
      }
    }
    merged.message = std::to_string(count) + " aircraft" + names;
    merged.data["aircraft"] = std::move(all);
  } else if (std::holds_alternative<server::QueryStatus>(command)) {
    std::size_t aircraft = 0;
    double lo = 0, hi = 0;
    bool first = true, paused = false;
    double rate = 0;
    std::string lines;
    for (std::size_t i = 0; i < n; ++i) {
      if (!replies[i] || !replies[i]->ok) continue;
      const auto& d = replies[i]->data;
      const double t = d.value("time_s", 0.0);
      aircraft += d.value("aircraft", std::size_t{0});
      paused = paused || d.value("paused", false);
      if (first) rate = d.value("rate", 0.0);
      lo = first ? t : std::min(lo, t);
      hi = first ? t : std::max(hi, t);
      first = false;
      lines += " | " + std::to_string(i + 1) + "/" + std::to_string(n) + " " + replies[i]->message;
    }
    char head[160];
    std::snprintf(head, sizeof head, "t=%.1fs %s rate=%.2f aircraft=%zu partitions=%zu/%zu "
                  "time_spread=%.2fs", lo, paused ? "paused" : "running", rate, aircraft,
                  static_cast<std::size_t>(std::count(done.begin(), done.end(), ',') +
                                           (done.empty() ? 0 : 1)),
                  n, hi - lo);
    merged.message = head + lines;
    merged.data["time_s"] = lo;
    merged.data["time_spread_s"] = hi - lo;
    merged.data["paused"] = paused;
    merged.data["rate"] = rate;
    merged.data["aircraft"] = aircraft;
  } else {
    for (std::size_t i = 0; i < n; ++i)
      if (replies[i] && replies[i]->ok) {
        merged.message = replies[i]->message;
        break;
      }
    merged.message += " (partitions " + (done.empty() ? std::string("none") : done) + " of " +
                      std::to_string(n) + ")";
  }

  if (!unreachable.empty()) {
    Reply r = Reply::error(ErrorCode::unreachable,
                           unreachable + (done.empty() ? "; no partition answered"
                                                       : "; done by partitions " + done + ": " +
                                                             merged.message));
    r.data = merged.data;
    return r;
  }
  if (refused_code) {
    Reply r = Reply::error(*refused_code, refused + (done.empty() ? "" : "; done by partitions " +
                                                                             done));
    r.data = merged.data;
    return r;
  }
  return merged;
}

}  // namespace tgf::router
