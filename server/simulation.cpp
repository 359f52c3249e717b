#include "server/simulation.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "core/error.h"
#include "server/command_spec.h"
#include "dis/timestamp.h"

namespace tgf::server {
namespace {
// Flights per work item handed to a worker (dynamic balance; large enough to amortise the
// atomic fetch, small enough to even out route-capture or turn costs).
constexpr std::size_t kChunk = 64;

Pacer::Config pacer_config(const SimulationConfig& c) {
  return {.dt_s = c.dt_s,
          .speed = c.speed,
          .as_fast_as_possible = c.as_fast_as_possible,
          .max_lag_s = c.max_lag_s};
}

const SimulationConfig& validated(const SimulationConfig& c) {
  if (!(c.dt_s > 0.0 && c.dt_s <= 10.0))
    throw Error("dt: " + std::to_string(c.dt_s) + " s is outside (0, 10] s");
  if (!(c.speed > 0.0 && c.speed <= 1000.0))
    throw Error("speed: " + std::to_string(c.speed) + " is outside (0, 1000]");
  if (c.duration_s && !(*c.duration_s >= 0.0)) throw Error("duration: must be >= 0 s");
  if (!(c.trace_interval_s > 0.0)) throw Error("trace-interval: must be > 0 s");
  if (!(c.max_lag_s > 0.0)) throw Error("max-lag: must be > 0 s");
  return c;
}
}  // namespace

Simulation::Simulation(const SimulationConfig& config,
                       std::shared_ptr<const perf::TypeCatalog> types,
                       const perf::GlobalParams& global)
    : config_(validated(config)),
      traffic_(std::move(types), global, config.dt_s),
      queue_(config.command_queue_capacity),
      pool_(config.threads),
      tallies_(pool_.size()),
      dis_({.enabled = config.dis_enabled, .udp = config.udp, .record_path = config.record_path},
           pool_.size()),
      run_(pacer_config(config), Clock::now()) {
  if (config_.dis_listen_port != 0) {
    listener_ = std::make_unique<ExerciseControlListener>(ExerciseControlListenerConfig{
        .address = config_.dis_listen_address,
        .port = config_.dis_listen_port,
        .control = {.version = static_cast<std::uint8_t>(config_.dis.version),
                    .exercise_id = config_.dis.exercise_id,
                    .site = config_.dis.site,
                    .application = config_.dis.application},
        .time_reference = config_.dis.time_reference});
  }
  if (!config_.trace_path.empty()) trace_ = std::make_unique<TraceWriter>(config_.trace_path);
  if (!config_.navdata_dir.empty()) {
    auto& db = airspace_.navdb;
    db = nav::load_navdata_directory(config_.navdata_dir);
    spdlog::info("nav data: {} fixes, {} navaids, {} airports from {}", db.fix_count(),
                 db.navaid_count(), db.airport_count(), config_.navdata_dir);
  }
  if (!config_.dis_entity_types_file.empty())
    dis_.set_entity_types(DisEntityTypes::load_file(config_.dis_entity_types_file));
  run_.start_wall = run_.last_stats_wall = Clock::now();
}

Simulation::~Simulation() = default;

void Simulation::load(const Scenario& scenario) {
  scenario_name_ = scenario.name;
  airspace_.env.dT_K = scenario.isa_dev_K;
  airspace_.nav = scenario.nav;
  airspace_.nav_overrides = scenario.nav_overrides;
  airspace_.headings_magnetic = scenario.headings_magnetic;
  airspace_.wind_layers = scenario.winds;
  airspace_.wind = airspace_.wind_layers.empty() ? dynamics::WindField{}
                                                 : dynamics::WindField(airspace_.wind_layers);
  for (const auto& w : scenario.warnings) spdlog::warn("scenario: {}", w);
  if (!scenario.summary.empty()) spdlog::info("scenario: {}", scenario.summary);
  timeline_ = scenario.entries;
  timeline_next_ = 0;
  // Entries at t = 0 run now, so a scenario that cannot start fails at load with its line.
  while (timeline_next_ < timeline_.size() && timeline_[timeline_next_].time_s <= 0.0) {
    const auto& e = timeline_[timeline_next_++];
    const Reply r = apply(e.command);
    if (r.ok) continue;
    const std::string what = scenario.name + ":" + std::to_string(e.line) + ": " +
                             std::string(to_string(r.code)) + " " + r.message;
    if (!scenario.lenient) throw Error(what);
    spdlog::warn("scenario {} (not run; the load goes on as in BlueSky)", what);
  }
  spdlog::info("scenario '{}': {} aircraft, {} timed commands", scenario.name, traffic_.size(),
               timeline_.size() - timeline_next_);
}

void Simulation::apply_due_scenario_commands() {
  while (timeline_next_ < timeline_.size() &&
         timeline_[timeline_next_].time_s <= run_.sim_time_s + 1e-9) {
    const auto& e = timeline_[timeline_next_++];
    const Reply r = apply(e.command);
    if (!r.ok)
      spdlog::warn("scenario {}:{} at t={:.2f}s: {} {}", scenario_name_, e.line, run_.sim_time_s,
                   to_string(r.code), r.message);
  }
}

void Simulation::poll_exercise_control() {
  if (!listener_) return;
  while (const auto r = listener_->receive()) {
    if (r->action == dis::ControlAction::freeze && !run_.dis_frozen) {
      run_.dis_frozen = true;
      spdlog::info("DIS Stop/Freeze from {}: simulation frozen", r->from);
    } else if (r->action == dis::ControlAction::resume && run_.dis_frozen) {
      run_.dis_frozen = false;
      run_.pacer.reanchor(Clock::now());
      spdlog::info("DIS Start/Resume from {}: simulation running", r->from);
    }
  }
}

void Simulation::step_and_encode(std::size_t begin, std::size_t end, unsigned worker) {
  const bool stepping = !run_.stopped();
  const auto& env = airspace_.env;
  for (std::size_t i = begin; i < end; ++i) {
    Flight& f = traffic_[i];
    if (stepping) {
      f.guidance.update(f.aircraft, env);
      if (f.aircraft.step(env) != dynamics::StepStatus::ok) {
        ++f.non_finite_steps;
        ++tallies_[worker].non_finite;
      }
    }
    dis_.encode(worker, f, env, tick_frame_, tick_dis_time_s_, tick_past_hour_s_);
  }
}

void Simulation::tick() {
  poll_exercise_control();
  queue_.drain(*this);
  apply_due_scenario_commands();
  dis_.reserve(traffic_.size());
  // One DIS time for the whole tick. In a paced run it is when the tick was due, not when it
  // ran: the state is the due instant's, and stamping it later made every aircraft's
  // dead-reckoning error grow with the lateness (speed x lateness; 250 m/s x 4 ms = the 1 m
  // threshold), so an overloaded tick sent an ESPDU for every aircraft, which overloaded the
  // next tick in turn (tgf-bench at 65533 aircraft: 670k PDUs/s instead of 40k; see
  // docs/performance.md).
  const auto now = Clock::now();
  const auto stamp = tick_due_ ? std::min(*tick_due_, now) : now;
  tick_dis_time_s_ = run_.dis_time_s(stamp);
  tick_past_hour_s_ = dis::seconds_past_utc_hour(
      std::chrono::system_clock::now() -
      std::chrono::duration_cast<std::chrono::system_clock::duration>(now - stamp));
  tick_frame_ = run_.frame_context();
  pool_.parallel_for(traffic_.size(), kChunk, [this](std::size_t b, std::size_t e, unsigned w) {
    step_and_encode(b, e, w);
  });
  const TrafficDelta sent = dis_.send();
  run_.stats.record_traffic(sent.pdus, sent.bytes, sent.send_errors);
  if (!run_.stopped()) {
    ++run_.steps;
    run_.sim_time_s = static_cast<double>(run_.steps) * config_.dt_s;
  }
  if (trace_ && run_.sim_time_s + 1e-9 >= next_trace_s_) {
    for (const auto& f : traffic_.flights()) trace_->write(run_.sim_time_s, *f, airspace_.env);
    trace_->flush();
    next_trace_s_ += config_.trace_interval_s;
    if (next_trace_s_ <= run_.sim_time_s) next_trace_s_ = run_.sim_time_s + config_.trace_interval_s;
  }
}

StatsSnapshot Simulation::status_snapshot() const {
  return run_.status_snapshot(traffic_.size(), Clock::now());
}

void Simulation::periodic_outputs(Clock::time_point now) {
  if (config_.stats_interval_s <= 0.0) return;
  const double window = std::chrono::duration<double>(now - run_.last_stats_wall).count();
  if (window < config_.stats_interval_s) return;
  auto s = run_.stats.snapshot(window, traffic_.size());
  std::uint64_t non_finite = 0;
  for (auto& t : tallies_) non_finite += std::exchange(t.non_finite, 0);
  spdlog::info(
      "t={:.1f}s aircraft={} tick p50={:.2f}ms p99={:.2f}ms max={:.2f}ms late p99={:.2f}ms "
      "max={:.2f}ms overruns={} slip={:.2f}s pdus/s={:.0f} bytes/s={:.0f} send_errors={}{}",
      run_.sim_time_s, s.aircraft, s.tick_p50_ms, s.tick_p99_ms, s.tick_max_ms, s.late_p99_ms,
      s.late_max_ms, s.overruns, run_.pacer.slip_s(), s.pdus_per_s, s.bytes_per_s, s.send_errors,
      non_finite ? fmt::format(" non_finite_steps={}", non_finite) : std::string());
  run_.last_stats_wall = now;
}

void Simulation::run() {
  auto& pacer = run_.pacer;
  pacer.reanchor(Clock::now());
  run_.start_wall = run_.last_stats_wall = Clock::now();
  while (!stop_requested_.load(std::memory_order_relaxed)) {
    if (config_.duration_s && run_.sim_time_s + 1e-9 >= *config_.duration_s) break;
    if (run_.as_fast_as_possible && run_.stopped()) {
      // Paused as fast as possible: simulated time stands still, so neither --duration nor a
      // later scenario line can end the pause. Without a control socket nothing can: stop.
      // With one, wait for OP in short sleeps (each tick drains the command queue).
      if (!resumable_ && run_.paused) {
        spdlog::warn("paused at t={:.1f}s (PAUSE/HOLD) in an as-fast-as-possible run without "
                     "a control socket: nothing can resume it, stopping the run",
                     run_.sim_time_s);
        break;
      }
      if (!pause_reported_) {
        spdlog::warn("paused at t={:.1f}s (PAUSE/HOLD): as fast as possible, simulated time "
                     "stands still until OP on the control socket",
                     run_.sim_time_s);
        pause_reported_ = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } else {
      pause_reported_ = false;
    }
    if (pacer.waits()) {
      // Sleep towards the deadline in short slices so stop() and commands are answered quickly.
      for (auto now = Clock::now(); now < pacer.deadline(); now = Clock::now()) {
        if (stop_requested_.load(std::memory_order_relaxed)) break;
        std::this_thread::sleep_until(
            std::min(pacer.deadline(), now + std::chrono::milliseconds(20)));
      }
      if (stop_requested_.load(std::memory_order_relaxed)) break;
    }
    const auto start = Clock::now();
    tick_due_ = pacer.waits() ? pacer.deadline() : start;
    const double late_s = pacer.start_tick(start);
    tick();
    tick_due_.reset();
    const auto end = Clock::now();
    const double compute_s = std::chrono::duration<double>(end - start).count();
    run_.stats.record_tick(compute_s, late_s, compute_s > config_.dt_s / pacer.speed());
    periodic_outputs(end);
  }
  deactivate_all();
  spdlog::info("stopped at t={:.1f}s after {} steps; {} aircraft deactivated", run_.sim_time_s,
               run_.steps, traffic_.size());
}

SimulationContext Simulation::context() {
  return {.traffic = traffic_,
          .airspace = airspace_,
          .run = run_,
          .dis = dis_,
          .seed = config_.seed,
          .dis_settings = config_.dis};
}

Reply Simulation::apply(const Command& command) {
  const CommandSpec& spec = spec_of(command);
  if (spec.scope != Scope::simulation)
    return Reply::error(ErrorCode::not_allowed,
                        std::string(spec.verb) + " is a session command; it is not for the "
                                                 "simulation");
  SimulationContext ctx = context();
  return spec.simulation(command, ctx);
}

void Simulation::deactivate_all() {
  SimulationContext ctx = context();
  for (const auto& f : traffic_.flights()) commands::retire(ctx, *f);
}

}  // namespace tgf::server
