#pragma once
/// RunState: the simulation's clock and run control: simulated time and steps, PAUSE and DIS
/// freeze, the pacer (RATE) and the tick statistics (STATUS). Owned by Simulation; the
/// simulation-control verbs (server/commands/) change it between ticks.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

#include "server/dis_output.h"
#include "server/pacer.h"
#include "server/session_stats.h"
#include "server/tick_stats.h"

namespace tgf::server {

struct RunState {
  using Clock = std::chrono::steady_clock;

  RunState(const Pacer::Config& pacer_config, Clock::time_point now)
      : pacer(pacer_config, now),
        as_fast_as_possible(pacer_config.as_fast_as_possible),
        start_wall(now),
        last_stats_wall(now) {}

  /// Paused by PAUSE or frozen by a DIS Stop/Freeze: flights are not stepped.
  bool stopped() const { return paused || dis_frozen; }

  /// Receivers extrapolate on their own clock: in paced runs that is the wall clock (so the
  /// heartbeat continues while paused); as fast as possible, only simulated time means anything.
  double dis_time_s(Clock::time_point now) const {
    if (as_fast_as_possible) return sim_time_s;
    return std::chrono::duration<double>(now - start_wall).count();
  }

  FrameContext frame_context() const {
    return {.rate_scale = as_fast_as_possible ? 1.0 : pacer.speed(),
            .frozen = stopped(),
            .sim_time_s = sim_time_s};
  }

  /// The statistics since the last periodic log line, without clearing them.
  StatsSnapshot status_snapshot(std::size_t aircraft, Clock::time_point now) const {
    const double window = std::chrono::duration<double>(now - last_stats_wall).count();
    auto s = stats.peek(window, aircraft);
    s.slip_s = pacer.slip_s();
    return s;
  }

  Pacer pacer;
  TickStats stats;
  bool as_fast_as_possible = false;
  double sim_time_s = 0.0;
  std::uint64_t steps = 0;
  bool paused = false;      ///< PAUSE
  bool dis_frozen = false;  ///< DIS Stop/Freeze
  /// Failed writes of the --trace CSV and the --record pcap (STATUS reports them).
  std::uint64_t trace_write_errors = 0, record_write_errors = 0;
  Clock::time_point start_wall, last_stats_wall;
  /// --start-at: the shared wall time of t = 0 (STATUS reports the offset from it).
  std::optional<std::chrono::system_clock::time_point> start_at;
  /// The control server's session counters for STATUS (null: no control socket).
  std::shared_ptr<const SessionStats> sessions;
};

}  // namespace tgf::server
