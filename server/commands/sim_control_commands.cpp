#include "server/commands/sim_control_commands.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "core/units.h"

namespace tgf::server::commands {

using namespace units;

Reply status(const QueryStatus&, SimulationContext& ctx) {
  const RunState& run = ctx.run;
  const auto s = run.status_snapshot(ctx.traffic.size(), std::chrono::steady_clock::now());
  char b[480];
  std::snprintf(b, sizeof b,
                "t=%.1fs %s rate=%.2f%s aircraft=%zu tick p50=%.2fms p99=%.2fms max=%.2fms "
                "late p99=%.2fms max=%.2fms overruns=%llu slip=%.2fs pdus/s=%.0f bytes/s=%.0f "
                "send_errors=%llu trace_errors=%llu record_errors=%llu",
                run.sim_time_s, run.stopped() ? "paused" : "running", run.pacer.speed(),
                run.as_fast_as_possible ? " (as fast as possible)" : "", s.aircraft,
                s.tick_p50_ms, s.tick_p99_ms, s.tick_max_ms, s.late_p99_ms, s.late_max_ms,
                static_cast<unsigned long long>(s.total_overruns), s.slip_s, s.pdus_per_s,
                s.bytes_per_s, static_cast<unsigned long long>(ctx.dis.send_errors()),
                static_cast<unsigned long long>(run.trace_write_errors),
                static_cast<unsigned long long>(run.record_write_errors));
  std::string text = b;
  std::optional<double> offset_s;
  if (run.start_at) {
    // How far this process's simulated time is from the shared clock's (--start-at): between
    // -dt and 0 when in step (the time of the last tick); every process of the exercise shows
    // the same value after a PAUSE or RATE given to all of them.
    const double wall_s =
        std::chrono::duration<double>(std::chrono::system_clock::now() - *run.start_at).count();
    offset_s = run.sim_time_s - wall_s * run.pacer.speed();
    char o[64];
    std::snprintf(o, sizeof o, " clock_offset=%+.3fs", *offset_s);
    text += o;
  }
  nlohmann::json sessions;
  if (const SessionStats* ss = run.sessions.get()) {
    const auto n = [](const std::atomic<std::uint64_t>& a) {
      return static_cast<unsigned long long>(a.load(std::memory_order_relaxed));
    };
    char t[200];
    std::snprintf(t, sizeof t,
                  " sessions=%llu/%llu refused_busy=%llu closed_idle=%llu closed_write=%llu "
                  "auth_failures=%llu",
                  n(ss->open), n(ss->max_sessions), n(ss->refused_busy), n(ss->closed_idle),
                  n(ss->closed_write), n(ss->auth_failures));
    text += t;
    sessions = {{"open", n(ss->open)},
                {"max", n(ss->max_sessions)},
                {"accepted", n(ss->accepted)},
                {"refused_busy", n(ss->refused_busy)},
                {"closed_idle", n(ss->closed_idle)},
                {"closed_write", n(ss->closed_write)},
                {"auth_failures", n(ss->auth_failures)}};
  }
  Reply reply = Reply::success(std::move(text), {{"time_s", run.sim_time_s},
                            {"paused", run.stopped()},
                            {"rate", run.pacer.speed()},
                            {"aircraft", s.aircraft},
                            {"tick_p50_ms", s.tick_p50_ms},
                            {"tick_p99_ms", s.tick_p99_ms},
                            {"tick_max_ms", s.tick_max_ms},
                            {"late_p99_ms", s.late_p99_ms},
                            {"late_max_ms", s.late_max_ms},
                            {"overruns", s.total_overruns},
                            {"slip_s", s.slip_s},
                            {"pdus_per_s", s.pdus_per_s},
                            {"bytes_per_s", s.bytes_per_s},
                            {"send_errors", ctx.dis.send_errors()},
                            {"trace_errors", run.trace_write_errors},
                            {"record_errors", run.record_write_errors}});
  if (!sessions.is_null()) reply.data["sessions"] = std::move(sessions);
  if (offset_s) reply.data["clock_offset_s"] = *offset_s;
  return reply;
}

Reply wind(const SetWind& c, SimulationContext& ctx) {
  Airspace& air = ctx.airspace;
  // The seed's wind varies with altitude only (seed 2.7): the position names where a forecast
  // was taken and is not used to vary the field horizontally.
  std::vector<dynamics::WindLayer> layers;
  if (c.alt_m) {
    for (const auto& l : air.wind_layers)
      if (std::abs(l.alt_m - *c.alt_m) > 0.5) layers.push_back(l);
    layers.push_back({*c.alt_m, c.from_rad, c.speed_mps});
  } else {
    layers.push_back({0.0, c.from_rad, c.speed_mps});
  }
  dynamics::WindField field(layers);  // checks the layers: a tgf::Error is REJECTED
  air.wind = std::move(field);
  air.wind_layers = std::move(layers);
  char b[120];
  std::snprintf(b, sizeof b, "wind %03.0f/%.0f kt %s (%zu layer%s)", rad_to_deg(c.from_rad),
                mps_to_kt(c.speed_mps),
                c.alt_m ? ("at " + fmt_alt(*c.alt_m)).c_str() : "at all altitudes",
                air.wind_layers.size(), air.wind_layers.size() == 1 ? "" : "s");
  return Reply::success(b);
}

Reply pause(const Pause&, SimulationContext& ctx) {
  ctx.run.paused = true;
  return Reply::success("paused at t=" + std::to_string(ctx.run.sim_time_s) + " s");
}

Reply resume(const Resume&, SimulationContext& ctx) {
  RunState& run = ctx.run;
  if (run.paused) run.pacer.reanchor(std::chrono::steady_clock::now());
  run.paused = false;
  return Reply::success(run.dis_frozen ? "resumed (still frozen by DIS Stop/Freeze)" : "running");
}

Reply rate(const SetRate& c, SimulationContext& ctx) {
  ctx.run.pacer.set_speed(c.factor, std::chrono::steady_clock::now());
  char b[48];
  std::snprintf(b, sizeof b, "rate %.2f", c.factor);
  return Reply::success(b);
}

}  // namespace tgf::server::commands
