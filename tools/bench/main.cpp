// tgf-bench: measures the server's own tick (tgf::server::Simulation) under a synthetic,
// deterministic traffic mix (traffic_mix.h), with DIS publishing to 127.0.0.1 by default.
//
//   tgf-bench --aircraft N --duration S [--threads T] [--real-time] [--dt DT] [--seed K]
//             [--dis-dest HOST:PORT] [--no-dis] [--dis-bundle BYTES] [--fleet DIR]
//             [--plot FILE.png]
//   tgf-bench --soak --aircraft N --duration S [--soak-sample S] [...]
//
// Fast time (default): ticks back to back; the last line is `aircraft_steps_per_s=<number>`.
// --real-time: paced by Simulation::run() (Pacer); the last line is
// `lateness_p99_ms=<number> cpu_percent=<number>` (process CPU from getrusage over the run /
// wall time; 100 = one core). Both last-line formats are a contract for scripts.
// Without --dis-dest, PDUs go to a sink socket on 127.0.0.1 drained by a thread of this
// process (dis_sink.h); its CPU share is printed separately (sink_cpu_percent) and is included
// in cpu_percent. docs/performance.md has the measurements and how to reproduce them.
// --plot FILE.png draws tick compute time (and, with --real-time, lateness) over the run
// (tick_plot.h); the printed lines are the same with or without it.
// --soak: a long fast-time run with a stream of random valid commands that checks every
// aircraft, NaN and RSS instead of timing (soak.h: its lines and the last-line contract).

#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "adm/performance/fleet_loader.h"
#include "server/entity_ids.h"
#include "server/server_config.h"
#include "server/simulation.h"
#include "server/state_digest.h"
#include "resident_memory.h"
#include "dis_sink.h"
#include "soak.h"
#include "tick_plot.h"
#include "traffic_mix.h"

namespace {
using Clock = std::chrono::steady_clock;
using tgf::bench::TrafficMix;
using tgf::server::Simulation;

// Every this many seconds (simulated in fast time, wall in real time) a slice of the traffic
// gets a new ALT, HDG or SPD; the slice is sized so that each aircraft is re-commanded about
// once per kRecommandCycle_s.
constexpr double kRecommandPeriod_s = 1.0;
constexpr double kRecommandCycle_s = 30.0;
constexpr int kExitError = 2;
// The most aircraft a run takes: 1,000,000 needs 16 DIS applications (server/entity_ids.h).
constexpr std::size_t kMaxAircraft = 1'000'000;
// Classification of the final state for the mix report line.
constexpr double kLevelGamma_rad = 0.005;  // ~0.3 deg of flight path
constexpr double kTurnBank_rad = 0.035;    // ~2 deg of bank

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(std::min(k, v.size() - 1));
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

struct CommandCounts {
  std::atomic<std::uint64_t> posted{0}, rejected{0}, busy{0};
};

void post_all(Simulation& sim, std::vector<tgf::server::Command> cmds, CommandCounts& counts) {
  for (auto& c : cmds) {
    ++counts.posted;
    const bool queued = sim.commands().post(std::move(c), [&counts](tgf::server::Reply r) {
      if (!r.ok) ++counts.rejected;
    });
    if (!queued) ++counts.busy;
  }
}

std::size_t slice(std::size_t n) {
  return static_cast<std::size_t>(
      std::ceil(static_cast<double>(n) * kRecommandPeriod_s / kRecommandCycle_s));
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tgf-bench: the server's tick under a synthetic traffic mix", "tgf-bench"};
  std::size_t n = 0;
  double duration_s = 0.0, dt_s = 0.1;
  unsigned threads = 0;
  std::uint64_t seed = 1;
  bool real_time = false, no_dis = false;
  std::string dis_dest, fleet_dir = TGF_FLEET_DIR;
  std::size_t bundle = 0;
  app.add_option("--aircraft", n,
                 "Number of aircraft (over 65,533 they are spread over several DIS application "
                 "IDs, 65,533 each)")
      ->required()
      ->check(CLI::Range(std::size_t{1}, kMaxAircraft));
  app.add_option("--duration", duration_s, "Simulated seconds to run")
      ->required()
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "Worker threads (default: the hardware's)");
  app.add_flag("--real-time", real_time,
               "Pace at real time (Simulation::run) instead of fast time");
  app.add_option("--dt", dt_s, "Simulation step [s] (default 0.1)")->check(CLI::Range(0.001, 10.0));
  app.add_option("--seed", seed, "Seed of the traffic mix and the simulation (default 1)");
  app.add_option("--dis-dest", dis_dest,
                 "DIS destination HOST:PORT (default: a drained sink socket on 127.0.0.1)");
  app.add_flag("--no-dis", no_dis, "Do not publish DIS");
  app.add_option("--dis-bundle", bundle,
                 "Bundle PDUs into datagrams up to this size [bytes]; 0 = one PDU per datagram "
                 "(default, as the server)")
      ->check(CLI::Range(0, 8192));
  app.add_option("--fleet", fleet_dir, "Open-fleet aircraft directory (default config/aircraft)");
  bool soak = false;
  double soak_sample_s = 600.0;
  app.add_flag("--soak", soak,
               "Soak: random valid commands, every aircraft accounted for, no NaN, RSS sampled "
               "(fast time); the last line is `soak result=PASS|FAIL ...`");
  app.add_option("--soak-sample", soak_sample_s,
                 "Soak: simulated seconds between RSS and accounting samples (default 600)")
      ->check(CLI::PositiveNumber);
  std::string plot;
  app.add_option("--plot", plot, "Write a PNG of tick time (and lateness, --real-time) over the run");
  CLI11_PARSE(app, argc, argv);

  try {
    spdlog::set_level(spdlog::level::warn);
    if (!plot.empty()) tgf::bench::check_plot_path(plot);
    auto types = std::make_shared<tgf::perf::TypeCatalog>();
    for (auto& t : tgf::perf::load_fleet_directory(fleet_dir)) types->add(std::move(t));
    const tgf::perf::GlobalParams global;

    tgf::server::SimulationConfig cfg;
    cfg.dt_s = dt_s;
    cfg.as_fast_as_possible = !real_time;
    cfg.duration_s = duration_s;
    cfg.threads = threads;
    cfg.seed = seed;
    cfg.stats_interval_s = 0.0;  // no periodic log line: the bench reports at the end
    cfg.command_queue_capacity = std::max<std::size_t>(4096, 2 * slice(n));
    cfg.dis_enabled = !no_dis;
    // As few DIS applications as the fleet needs, from application 1 (with --no-dis too: every
    // flight has an entity ID).
    cfg.dis_applications = static_cast<std::uint32_t>(
        (n + tgf::server::EntityIds::kPerApplication - 1) / tgf::server::EntityIds::kPerApplication);
    cfg.dis_entity_types_file = TGF_DIS_ENTITY_TYPES_FILE;  // as tgf-server publishes them
    cfg.udp.bundle_max_bytes = bundle;
    std::unique_ptr<tgf::bench::DisSink> sink;
    if (!no_dis) {
      if (dis_dest.empty()) {
        sink = std::make_unique<tgf::bench::DisSink>();
        cfg.udp.address = "127.0.0.1";
        cfg.udp.port = sink->port();
      } else {
        tgf::server::parse_endpoint(dis_dest, "--dis-dest", cfg.udp.address, cfg.udp.port);
      }
    }

    Simulation sim(cfg, types, global);
    if (soak) {
      if (real_time) throw tgf::Error("--soak runs in fast time; drop --real-time");
      const int code = tgf::bench::run_soak(
          sim, *types, global,
          {.aircraft = n, .duration_s = duration_s, .sample_s = soak_sample_s, .seed = seed});
      if (sink) sink->stop();
      return code;
    }
    TrafficMix mix(*types, global, seed);
    // The empty process: the simulation, its type catalogue and worker threads, no aircraft.
    const std::size_t rss_empty = tgf::bench::resident_bytes();
    const auto t_create = Clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      for (const auto& c : mix.create(i)) {
        const auto r = sim.apply(c);
        if (!r.ok)
          throw tgf::Error("creating " + TrafficMix::callsign(i) + ": " +
                           std::string(tgf::server::to_string(r.code)) + " " + r.message);
      }
    }
    const double create_s = std::chrono::duration<double>(Clock::now() - t_create).count();
    std::printf("aircraft=%zu types=%zu threads=%u dt_s=%g duration_s=%g mode=%s dis=%s\n", n,
                types->size(), threads, dt_s, duration_s, real_time ? "real-time" : "fast",
                no_dis ? "off" : (sink ? "sink" : dis_dest.c_str()));
    const std::size_t rss_fleet = tgf::bench::resident_bytes();
    std::printf("create_s=%.3f\n", create_s);

    CommandCounts counts;
    const double cpu0 = process_cpu_s();
    const auto wall0 = Clock::now();
    double wall_s = 0.0;
    std::vector<double> tick_ms;
    std::vector<std::uint64_t> tick_datagrams;  // datagrams each tick sent (fast time)
    if (!real_time) {
      const auto ticks = static_cast<std::size_t>(std::ceil(duration_s / dt_s - 1e-9));
      tick_ms.reserve(ticks);
      tick_datagrams.reserve(ticks);
      double next_recommand_s = kRecommandPeriod_s;
      for (std::size_t k = 0; k < ticks; ++k) {
        if (sim.sim_time_s() + 1e-9 >= next_recommand_s) {
          post_all(sim, mix.recommand(slice(n)), counts);
          next_recommand_s += kRecommandPeriod_s;
        }
        const auto s = Clock::now();
        const std::uint64_t sent0 = sim.dis_counters() ? sim.dis_counters()->datagrams : 0;
        sim.tick();
        tick_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - s).count());
        tick_datagrams.push_back((sim.dis_counters() ? sim.dis_counters()->datagrams : 0) - sent0);
      }
      wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
    } else {
      // The commander plays the control sessions: it posts from its own thread, on the wall clock.
      std::mutex m;
      std::condition_variable cv;
      bool done = false;
      std::thread commander([&] {
        std::unique_lock lock(m);
        auto next = Clock::now();
        for (;;) {
          next += std::chrono::duration_cast<Clock::duration>(
              std::chrono::duration<double>(kRecommandPeriod_s));
          if (cv.wait_until(lock, next, [&] { return done; })) return;
          post_all(sim, mix.recommand(slice(n)), counts);
        }
      });
      sim.run();
      wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
      {
        std::lock_guard lock(m);
        done = true;
      }
      cv.notify_one();
      commander.join();
    }
    const double cpu_s = process_cpu_s() - cpu0;
    if (sink) sink->stop();
    // After the run, too: the DIS buffers and the route/command state grow while flying.
    const std::size_t rss_end = tgf::bench::resident_bytes();
    const auto per_aircraft = [&](std::size_t rss) {
      return (static_cast<double>(rss) - static_cast<double>(rss_empty)) / static_cast<double>(n);
    };
    std::printf("rss_empty_mb=%.1f rss_fleet_mb=%.1f rss_end_mb=%.1f "
                "bytes_per_aircraft_created=%.0f bytes_per_aircraft=%.0f\n",
                static_cast<double>(rss_empty) / 1048576.0,
                static_cast<double>(rss_fleet) / 1048576.0,
                static_cast<double>(rss_end) / 1048576.0, per_aircraft(rss_fleet),
                per_aircraft(rss_end));

    // What the traffic is doing at the end: the mix must still be a mix.
    std::size_t climbing = 0, descending = 0, turning = 0, non_finite = 0;
    for (const auto& f : sim.flights()) {
      const auto& x = f->aircraft.state();
      climbing += x.gamma_rad > kLevelGamma_rad;
      descending += x.gamma_rad < -kLevelGamma_rad;
      turning += std::abs(x.phi_rad) > kTurnBank_rad;
      non_finite += f->non_finite_steps != 0;
    }
    std::printf("climbing=%zu descending=%zu turning=%zu non_finite=%zu\n", climbing, descending,
                turning, non_finite);
    // Bit-identity check for optimisations: the same seed and run in fast time must give the
    // same digest before and after a change that claims not to touch the physics.
    const std::string digest = tgf::server::digest_hex(tgf::server::state_digest(sim.flights()));
    std::printf("state_digest=%s\n", digest.c_str());
    const auto* dis = sim.dis_counters();
    const double pdus = dis ? static_cast<double>(dis->pdus) : 0.0;
    const double bytes = dis ? static_cast<double>(dis->bytes) : 0.0;
    std::printf("recommands=%llu rejected=%llu busy=%llu\n",
                static_cast<unsigned long long>(counts.posted.load()),
                static_cast<unsigned long long>(counts.rejected.load()),
                static_cast<unsigned long long>(counts.busy.load()));
    if (dis) std::printf("send_errors=%llu\n", static_cast<unsigned long long>(dis->send_errors));
    if (sink)
      std::printf("sink_datagrams=%llu sink_cpu_percent=%.1f\n",
                  static_cast<unsigned long long>(sink->datagrams()),
                  100.0 * sink->cpu_s() / wall_s);
    if (dis)
      std::printf("dis_applications=%u send_calls=%llu datagrams=%llu\n", cfg.dis_applications,
                  static_cast<unsigned long long>(dis->send_calls),
                  static_cast<unsigned long long>(dis->datagrams));
    if (sink)
      std::printf("sink_receive_buffer=%d sink_drops=%lld sink_applications=%zu\n",
                  sink->receive_buffer(), static_cast<long long>(sink->drops()),
                  sink->applications());
    // The datagram rate per tick once every aircraft is past its first heartbeat period (the
    // first PDUs and the spread-out first heartbeats are over): even, issue 12 target 5.
    const auto settled = static_cast<std::size_t>(std::ceil(cfg.dis.thresholds.heartbeat_s / dt_s)) + 1;
    if (dis && tick_datagrams.size() > settled) {
      const auto first = tick_datagrams.begin() + static_cast<std::ptrdiff_t>(settled);
      const auto [lo, hi] = std::minmax_element(first, tick_datagrams.end());
      double sum = 0.0;
      for (auto it = first; it != tick_datagrams.end(); ++it) sum += static_cast<double>(*it);
      const double mean = sum / static_cast<double>(tick_datagrams.end() - first);
      std::printf("tick_datagrams_mean=%.1f tick_datagrams_min=%llu tick_datagrams_max=%llu "
                  "tick_datagrams_max_over_mean=%.3f\n",
                  mean, static_cast<unsigned long long>(*lo), static_cast<unsigned long long>(*hi),
                  mean > 0.0 ? static_cast<double>(*hi) / mean : 0.0);
    }
    if (!real_time) {
      const double steps = static_cast<double>(n) * static_cast<double>(tick_ms.size());
      std::printf("ticks=%zu wall_s=%.3f sim_s=%.1f\n", tick_ms.size(), wall_s, sim.sim_time_s());
      std::printf("tick_p50_ms=%.3f tick_p99_ms=%.3f tick_max_ms=%.3f\n", percentile(tick_ms, 0.50),
                  percentile(tick_ms, 0.99),
                  tick_ms.empty() ? 0.0 : *std::max_element(tick_ms.begin(), tick_ms.end()));
      std::printf("pdus_per_s=%.0f bytes_per_s=%.0f pdus_per_sim_s=%.0f\n", pdus / wall_s,
                  bytes / wall_s, pdus / sim.sim_time_s());
      // Under load from other processes, steps per CPU second is steadier than per wall second.
      std::printf("cpu_percent=%.1f aircraft_steps_per_cpu_s=%.0f\n", 100.0 * cpu_s / wall_s,
                  steps / cpu_s);
      std::printf("aircraft_steps_per_s=%.0f\n", steps / wall_s);
    } else {
      const auto s = sim.status_snapshot();
      std::printf("ticks=%llu wall_s=%.3f sim_s=%.1f\n",
                  static_cast<unsigned long long>(s.total_ticks), wall_s, sim.sim_time_s());
      std::printf("tick_p50_ms=%.3f tick_p99_ms=%.3f tick_max_ms=%.3f overruns=%llu\n",
                  s.tick_p50_ms, s.tick_p99_ms, s.tick_max_ms,
                  static_cast<unsigned long long>(s.total_overruns));
      std::printf("pdus_per_s=%.0f bytes_per_s=%.0f\n", pdus / wall_s, bytes / wall_s);
      std::printf("lateness_max_ms=%.3f slip_s=%.3f\n", s.late_max_ms, sim.pacer().slip_s());
      std::printf("lateness_p99_ms=%.3f cpu_percent=%.1f\n", s.late_p99_ms, 100.0 * cpu_s / wall_s);
    }
    std::fflush(stdout);
    if (!plot.empty()) {
      tgf::bench::TickSeries series;
      series.dt_s = dt_s;
      if (real_time) {
        sim.stats().window_samples(series.tick_ms, series.late_ms);
      } else {
        series.tick_ms.assign(tick_ms.begin(), tick_ms.end());
      }
      char title[160];
      std::snprintf(title, sizeof title, "tgf-bench: %zu aircraft, %u threads, dt %g s, %s", n,
                    threads ? threads : std::thread::hardware_concurrency(),
                    dt_s, real_time ? "real time" : "fast time (no deadline, so no lateness)");
      series.title = title;
      tgf::bench::write_tick_plot(plot, series);
      std::fprintf(stderr, "tgf-bench: wrote %s (%zu ticks)\n", plot.c_str(), series.tick_ms.size());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tgf-bench: %s\n", e.what());
    return kExitError;
  }
}
