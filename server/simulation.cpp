#include "server/simulation.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>
#include <type_traits>

#include "core/error.h"
#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/command_text.h"
#include "server/commands/area_commands.h"
#include "server/commands/autopilot_commands.h"
#include "server/commands/conditional_commands.h"
#include "server/commands/fms_commands.h"
#include "server/commands/traffic_commands.h"
#include "server/commands/vertical_report.h"
#include "server/peer_status.h"
#include "server/server_settings.h"
#include "server/shared_clock.h"
#include "server/state_digest.h"
#include "dis/timestamp.h"

namespace tgf::server {
namespace {
// Flights per work item handed to a worker (dynamic balance; large enough to amortise the
// atomic fetch, small enough to even out route-capture or turn costs).
constexpr std::size_t kChunk = 64;
// Longest wall time a queued command waits between two slow ticks. [PROPOSED] 20 ms: a fifth of
// the 100 ms answer time issue 13 asks for, and 50 cheap wake-ups a second.
constexpr std::chrono::milliseconds kCommandSlice{20};

// Journal time records hold steady_clock offsets in ns; they convert back exactly only if that
// is the clock's own unit.
static_assert(std::is_same_v<Simulation::Clock::duration, std::chrono::nanoseconds>);

Pacer::Config pacer_config(const SimulationConfig& c) {
  return {.dt_s = c.dt_s,
          .speed = c.speed,
          .as_fast_as_possible = c.as_fast_as_possible,
          .max_lag_s = c.max_lag_s};
}

// The pacing settings must be in the settings table's ranges (server_settings.cpp), so this API
// and the command line cannot disagree on them. (Others, e.g. the heartbeat, may go below what a
// user may set: the tests use that to run fast.)
const SimulationConfig& validated(const SimulationConfig& c) {
  ServerConfig probe;
  probe.sim = c;
  for (const Setting& s : server_settings()) {
    if (s.name != "dt" && s.name != "speed" && s.name != "duration" &&
        s.name != "trace-interval" && s.name != "max-lag")
      continue;
    const std::string text = s.get(probe);
    if (text.empty()) continue;  // an optional setting that is off
    SettingValue value;
    std::string why;
    if (!parse_setting(s, text, value, why)) throw Error(std::string(s.name) + ": " + why);
  }
  return c;
}
}  // namespace

Simulation::Simulation(const SimulationConfig& config,
                       std::shared_ptr<const perf::TypeCatalog> types,
                       const perf::GlobalParams& global)
    : config_(validated(config)),
      traffic_(std::move(types), global, config.dt_s,
               EntityIds(config.dis.application, config.dis_applications)),
      queue_(config.command_queue_capacity),
      pool_(config.threads),
      tallies_(pool_.size()),
      dis_({.enabled = config.dis_enabled, .udp = config.udp, .record_path = config.record_path},
           pool_.size()),
      run_(pacer_config(config), Clock::now()) {
  std::string why;
  if (!config_.partition.empty() && !parse_partition(config_.partition, partition_, why))
    throw Error("partition: " + why);
  // One DIS site per partition, the application ID range left to the process (IEEE 1278.3
  // practice: a unique site/application per simulation application of the exercise).
  const unsigned site = config_.dis.site + partition_.index - 1;
  if (site > 65534)
    throw Error("partition " + partition_.text() + ": site " + std::to_string(config_.dis.site) +
                " + " + std::to_string(partition_.index - 1) + " is above 65534");
  config_.dis.site = static_cast<std::uint16_t>(site);
  if (!config_.start_at.empty()) {
    std::chrono::system_clock::time_point t;
    if (!parse_start_at(config_.start_at, t, why)) throw Error("start-at: " + why);
    if (config_.as_fast_as_possible)
      throw Error("start-at with --fast-time: a shared clock needs a paced run");
    start_at_ = run_.start_at = t;
  }
  if (config_.dis_listen_port != 0) {
    listener_ = std::make_unique<ExerciseControlListener>(ExerciseControlListenerConfig{
        .address = config_.dis_listen_address,
        .port = config_.dis_listen_port,
        .allow_remote = config_.dis_listen_allow_remote,
        .allowed_senders = config_.dis_listen_allow_from,
        .control = {.version = static_cast<std::uint8_t>(config_.dis.version),
                    .exercise_id = config_.dis.exercise_id,
                    .site = config_.dis.site,
                    .application = config_.dis.application,
                    .last_application = traffic_.entity_ids().last_application()},
        .time_reference = config_.dis.time_reference});
  }
  if (!config_.trace_path.empty()) {
    trace_ = std::make_unique<TraceWriter>(config_.trace_path);
    trace_log_.emplace("--trace " + config_.trace_path, "rows");
  }
  if (dis_.recorder()) record_log_.emplace("--record " + dis_.recorder()->path(), "datagrams");
  if (!config_.navdata_dir.empty()) {
    auto& db = airspace_.navdb;
    db = nav::load_navdata_directory(config_.navdata_dir);
    spdlog::info("nav data: {} fixes, {} navaids, {} airports from {}", db.fix_count(),
                 db.navaid_count(), db.airport_count(), config_.navdata_dir);
  }
  airspace_.navdb.set_max_user_fixes(config_.max_user_waypoints);
  if (!config_.dis_entity_types_file.empty())
    dis_.set_entity_types(DisEntityTypes::load_file(config_.dis_entity_types_file));
  run_.start_wall = run_.last_stats_wall = Clock::now();
}

Simulation::~Simulation() = default;

void Simulation::load(const Scenario& scenario) {
  scenario_name_ = scenario.source.empty() ? scenario.name : scenario.source;
  airspace_.env.dT_K = scenario.isa_dev_K;
  airspace_.nav = scenario.nav;
  airspace_.nav_overrides = scenario.nav_overrides;
  airspace_.speed_limit_250kt = scenario.speed_limit_250kt;
  airspace_.cre_speed = scenario.cre_speed;
  airspace_.headings_magnetic = scenario.headings_magnetic;
  airspace_.wind_layers = scenario.winds;
  airspace_.wind = airspace_.wind_layers.empty() ? dynamics::WindField{}
                                                 : dynamics::WindField(airspace_.wind_layers);
  for (const auto& w : scenario.warnings) spdlog::warn("scenario: {}", w);
  if (!scenario.summary.empty()) spdlog::info("scenario: {}", scenario.summary);
  // A replay takes every command from its journal, the t = 0 lines included.
  timeline_ = replay_ ? std::vector<ScenarioEntry>{} : scenario.entries;
  timeline_next_ = 0;
  scenario_lenient_ = scenario.lenient;
  source_ = "scenario";
  // Entries at t = 0 run now, so a scenario that cannot start fails at load with its line.
  std::size_t others = 0;  // the aircraft of the other partitions
  while (timeline_next_ < timeline_.size() && timeline_[timeline_next_].time_s <= 0.0) {
    const auto& e = timeline_[timeline_next_++];
    if (!owns(e.command)) {
      others += std::holds_alternative<CreateAircraft>(e.command) ||
                std::holds_alternative<CreateOnRunway>(e.command) ||
                std::holds_alternative<CreateAtPoint>(e.command);
      continue;
    }
    const Reply r = apply_scenario_entry(e);
    if (r.ok) continue;
    const std::string what = scenario_entry_where(scenario_name_, e) +
                             std::string(to_string(r.code)) + " " + r.message;
    if (!scenario.lenient) throw Error(what);
    spdlog::warn("scenario {} (not run; the load goes on as in BlueSky)", what);
  }
  source_ = "api";
  spdlog::info("scenario '{}': {} aircraft, {} timed commands{}", scenario.name, traffic_.size(),
               timeline_.size() - timeline_next_,
               partition_.count > 1 ? fmt::format(" (partition {}: {} aircraft of the scenario are "
                                                  "the other partitions')",
                                                  partition_.text(), others)
                                    : std::string());
}

void Simulation::apply_due_scenario_commands() {
  while (timeline_next_ < timeline_.size() &&
         timeline_[timeline_next_].time_s <= run_.sim_time_s + 1e-9) {
    const auto& e = timeline_[timeline_next_++];
    if (!owns(e.command)) continue;  // another partition's aircraft
    const Reply r = apply_scenario_entry(e);
    if (!r.ok)
      spdlog::warn("scenario {}at t={:.2f}s: {} {}", scenario_entry_where(scenario_name_, e),
                   run_.sim_time_s, to_string(r.code), r.message);
  }
}

void Simulation::set_replay(Journal journal) {
  run_.as_fast_as_possible = journal.header.clock == JournalClock::fast;
  replay_ = std::move(journal);
  replay_next_ = 0;
  replay_time_ = nullptr;
}

void Simulation::apply_due_journal_records() {
  const auto& records = replay_->records;
  while (replay_next_ < records.size() && records[replay_next_].tick <= ticks_) {
    const JournalRecord& r = records[replay_next_++];
    switch (r.kind) {
      case JournalRecord::Kind::command: {
        const Reply reply = apply(r.command);
        const std::string_view got = reply.ok ? "OK" : to_string(reply.code);
        if (got != r.reply) {
          replay_diverged_ = true;
          spdlog::error("{}:{}: replay diverges at tick {}: '{}' was answered {}, now {} {}",
                        replay_->name, r.line, ticks_, r.text, r.reply, got, reply.message);
        }
        break;
      }
      case JournalRecord::Kind::dis_freeze:
        run_.dis_frozen = true;
        break;
      case JournalRecord::Kind::dis_resume:
        run_.dis_frozen = false;
        run_.pacer.reanchor(Clock::now());
        break;
      case JournalRecord::Kind::time:
        replay_time_ = &r;
        break;
    }
  }
}

void Simulation::poll_exercise_control() {
  if (!listener_) return;
  const auto now = Clock::now();
  while (const auto r = listener_->receive()) {
    const bool freeze = r->action == dis::ControlAction::freeze;
    if (freeze && !run_.dis_frozen) {
      run_.dis_frozen = true;
      if (journal_) journal_->dis_control(ticks_, true);
    } else if (r->action == dis::ControlAction::resume && run_.dis_frozen) {
      run_.dis_frozen = false;
      run_.pacer.reanchor(now);
      if (journal_) journal_->dis_control(ticks_, false);
    } else {
      continue;  // no change
    }
    std::uint64_t held = 0;
    if (control_log_.allow(now, held))
      spdlog::info("DIS {} from {}: simulation {}{}", freeze ? "Stop/Freeze" : "Start/Resume",
                   r->from, freeze ? "frozen" : "running",
                   held ? fmt::format(" ({} freeze/resume changes before it not logged)", held)
                        : std::string());
  }
  // Datagrams that did nothing for a reason the sender should hear about: bad ones and those
  // from senders not on the allow-list (issue 13 item 7: counted, now also reported).
  const auto& c = listener_->counters();
  std::uint64_t bad = 0;
  for (auto n : c.decode_errors) bad += n;
  const std::uint64_t refused = listener_->refused_senders();
  if (bad == reported_bad_ && refused == reported_refused_) return;
  std::uint64_t held = 0;
  if (!reject_log_.allow(now, held)) return;
  spdlog::warn("DIS exercise control: {} datagram(s) not decoded, {} from senders not allowed{} "
               "since the last report",
               bad - reported_bad_, refused - reported_refused_,
               refused != reported_refused_
                   ? fmt::format(" (last {})", listener_->last_refused_sender())
                   : std::string());
  reported_bad_ = bad;
  reported_refused_ = refused;
}

void Simulation::step_and_encode(std::size_t begin, std::size_t end, unsigned worker) {
  const bool stepping = !run_.stopped();
  const auto& env = airspace_.env;
  for (std::size_t i = begin; i < end; ++i) {
    Flight& f = traffic_[i];
    if (stepping) {
      f.guidance.update(f.aircraft, env);
      f.vertical.update(f.aircraft, f.guidance.manager(), f.guidance.last_input(), env.dT_K);
      if (f.aircraft.step(env) != dynamics::StepStatus::ok) {
        ++f.non_finite_steps;
        ++tallies_[worker].non_finite;
      }
      if (f.vertical.new_miss()) ++tallies_[worker].new_misses;
      f.engage_after_takeoff();
    }
    if (publishing_) dis_.encode(worker, f, env, tick_frame_, tick_dis_time_s_, tick_past_hour_s_);
  }
}

void Simulation::tick() {
  if (replay_) {
    apply_due_journal_records();
  } else {
    poll_exercise_control();
    source_ = "control";
    queue_.drain(*this);
    source_ = "scenario";
    apply_due_scenario_commands();
    source_ = "api";
  }
  dis_.reserve(traffic_.size());
  // One DIS time for the whole tick. In a paced run it is when the tick was due, not when it
  // ran: the state is the due instant's, and stamping it later made every aircraft's
  // dead-reckoning error grow with the lateness (speed x lateness; 250 m/s x 4 ms = the 1 m
  // threshold), so an overloaded tick sent an ESPDU for every aircraft, which overloaded the
  // next tick in turn (tgf-bench at 65533 aircraft: 670k PDUs/s instead of 40k; see
  // docs/performance.md).
  const auto now = Clock::now();
  const auto stamp = tick_due_ ? std::min(*tick_due_, now) : now;
  if (replay_time_) {
    // The journaled run's DIS time of this tick, bit for bit (journal.h "time").
    const std::int64_t offset =
        replay_time_->offset_ns +
        static_cast<std::int64_t>(ticks_ - replay_time_->tick) * replay_time_->step_ns;
    tick_dis_time_s_ = std::chrono::duration<double>(std::chrono::nanoseconds(offset)).count();
  } else {
    tick_dis_time_s_ = run_.dis_time_s(stamp);
    if (journal_ && !run_.as_fast_as_possible)
      journal_->clock(ticks_, (stamp - run_.start_wall).count(),
                      static_cast<std::int64_t>(1e9 * run_.pacer.dt_s() / run_.pacer.speed()));
  }
  tick_past_hour_s_ = dis::seconds_past_utc_hour(
      std::chrono::system_clock::now() -
      std::chrono::duration_cast<std::chrono::system_clock::duration>(now - stamp));
  tick_frame_ = run_.frame_context();
  pool_.parallel_for(traffic_.size(), kChunk, [this](std::size_t b, std::size_t e, unsigned w) {
    step_and_encode(b, e, w);
  });
  report_new_misses();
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
  remove_landed();
  fms_between_ticks();
  report_output_errors(now);
  ++ticks_;
}

void Simulation::remove_landed() {
  // Seed 5.2.3 (5.55): at the end of its landing roll an aircraft leaves the simulation, as
  // DEL removes it (final Entity State PDU deactivated). No allocation unless one leaves.
  for (std::size_t i = 0; i < traffic_.size();) {
    Flight& f = traffic_[i];
    if (!f.aircraft.rollout_finished()) {
      ++i;
      continue;
    }
    const Touchdown& td = f.aircraft.touchdown();
    const auto& loc = f.guidance.localizer();
    spdlog::info("t={:.1f}s {} landed on {}: touchdown {:.0f} m past the threshold at {:.1f} "
                 "ft/s, left the runway {:.0f} m past the threshold; removed",
                 run_.sim_time_s, f.callsign, loc ? loc->key : std::string("the runway"),
                 td.distance_past_threshold_m, units::m_to_ft(td.sink_rate_mps),
                 f.aircraft.distance_past_threshold_m());
    SimulationContext ctx = context();
    commands::retire(ctx, f);
    const std::string callsign = f.callsign;
    traffic_.remove(callsign);
  }
}

void Simulation::fms_between_ticks() {
  SimulationContext ctx = context();
  commands::engage_destination_approaches(ctx);
  // ATALT/ATSPD/ATDIST: collected first (a DEL among them changes the traffic), then run
  // through their handlers, not apply(): a replay repeats the condition, not the journal.
  due_conditions_.clear();
  commands::collect_due_conditions(ctx, due_conditions_);
  for (const commands::DueCommand& d : due_conditions_) {
    const Reply r = spec_of(d.command).simulation(d.command, ctx);
    if (r.ok)
      spdlog::info("t={:.1f}s {} condition reached: {}: {}", run_.sim_time_s, d.callsign, d.text,
                   r.message);
    else
      spdlog::warn("t={:.1f}s {} condition reached: {}: {} {}", run_.sim_time_s, d.callsign,
                   d.text, to_string(r.code), r.message);
  }
  // BlueSky's deletion area is checked once a simulated second (deletion_area.h).
  if (!airspace_.deletion_area_on || run_.sim_time_s + 1e-9 < next_area_check_s_) return;
  next_area_check_s_ = run_.sim_time_s + kDeletionAreaInterval_s;
  const std::size_t before = traffic_.size();
  if (commands::delete_area_leavers(ctx) > 0)
    spdlog::info("t={:.1f}s deletion area: {} aircraft left it and were deleted",
                 run_.sim_time_s, before - traffic_.size());
}

void Simulation::report_new_misses() {
  std::uint64_t n = 0;
  for (auto& t : tallies_) n += std::exchange(t.new_misses, 0);
  if (n == 0) return;  // the scan runs only on a tick that predicted a new miss
  for (auto& f : traffic_.flights()) {
    if (!f->vertical.new_miss()) continue;
    spdlog::warn("t={:.1f}s {}: {}", run_.sim_time_s, f->callsign,
                 commands::restriction_miss_text(*f));
    f->vertical.clear_new_miss();
  }
}

void Simulation::report_output_errors(Clock::time_point now) {
  if (trace_) {
    run_.trace_write_errors = trace_->write_errors();
    trace_log_->update(trace_->write_errors(), trace_->rows_lost(), trace_->last_error(), now);
  }
  if (const dis::PcapWriter* rec = dis_.recorder()) {
    run_.record_write_errors = rec->write_errors();
    record_log_->update(rec->write_errors(), rec->records_lost(), rec->last_error(), now);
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
  if (start_at_ && !replay_) join_shared_clock();  // a replay follows its journal's clock
  while (!stop_requested_.load(std::memory_order_relaxed)) {
    if (config_.duration_s && run_.sim_time_s + 1e-9 >= *config_.duration_s) break;
    if (replay_) {
      if (replay_->end && ticks_ >= replay_->end->tick) break;
      if (run_.stopped() && replay_next_ >= replay_->records.size() && !replay_->end) {
        spdlog::warn("replay: paused at t={:.1f}s after the journal's last record, which has no "
                     "end (the run did not stop cleanly): stopping",
                     run_.sim_time_s);
        break;
      }
    } else if (run_.as_fast_as_possible && run_.stopped()) {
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
      std::this_thread::sleep_for(kCommandSlice);
    } else {
      pause_reported_ = false;
    }
    if (pacer.waits()) {
      // Sleep towards the deadline in short slices, applying the commands queued meanwhile at
      // each slice: at a slow pace (RATE 0.01: a tick every 10 s) queries and RATE/PAUSE/OP are
      // still answered within a slice of wall time (issue 13 item 3). Every command is still
      // applied between two steps, in order, as at a tick's start, so the tick semantics hold:
      // a state change takes effect at the next step, a query sees the last step's state.
      for (auto now = Clock::now(); now < pacer.deadline(); now = Clock::now()) {
        if (stop_requested_.load(std::memory_order_relaxed)) break;
        std::this_thread::sleep_until(std::min(pacer.deadline(), now + kCommandSlice));
        if (replay_) continue;  // a replay takes every command from its journal
        poll_exercise_control();
        source_ = "control";
        queue_.drain(*this);
        source_ = "api";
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
  final_digest_ = state_digest(traffic_.flights());
  if (journal_) journal_->end(ticks_, final_digest_);
  if (replay_) check_replay_end();
  deactivate_all();
  // The last rows and datagrams reach the files now, so their errors are reported too.
  if (trace_) {
    trace_->flush();
    trace_log_->final_report(trace_->write_errors(), trace_->rows_lost(), trace_->last_error());
  }
  if (dis::PcapWriter* rec = dis_.recorder()) {
    rec->flush();
    record_log_->final_report(rec->write_errors(), rec->records_lost(), rec->last_error());
  }
  report_output_errors(Clock::now());
  spdlog::info("stopped at t={:.1f}s after {} steps; {} aircraft deactivated", run_.sim_time_s,
               run_.steps, traffic_.size());
}

void Simulation::join_shared_clock() {
  const auto now = Clock::now();
  const auto zero = now + std::chrono::duration_cast<Clock::duration>(
                              *start_at_ - std::chrono::system_clock::now());
  const double dt = config_.dt_s, speed = run_.pacer.speed();
  // With --join, the exercise's time is a running partition's: it knows the PAUSEs and RATEs
  // the exercise went through, which the wall clock does not.
  std::optional<PeerStatus> peer;
  if (!config_.join.empty()) {
    std::string host, why;
    std::uint16_t port = 0;
    split_endpoint(config_.join, host, port, why);
    peer = query_peer_status(host, port, config_.join_token, std::chrono::seconds(2), why);
    if (peer)
      spdlog::info("--join {}: the exercise is at t={:.1f}s, {}, rate {:.2f}", config_.join,
                   peer->time_s, peer->paused ? "paused" : "running", peer->rate);
    else
      spdlog::warn("--join {}: {}; following the wall clock (--start-at) alone", config_.join,
                   why);
  }
  // A peer still waiting for t = 0 says nothing the wall clock does not.
  if (peer && zero > now && peer->time_s < dt) peer.reset();
  const auto asked = Clock::now();
  const auto behind_s = [&] {
    const double exercise_s =
        peer ? peer->time_s + (peer->paused ? 0.0
                                            : std::chrono::duration<double>(Clock::now() - asked)
                                                      .count() *
                                                  peer->rate)
             : std::chrono::duration<double>(Clock::now() - zero).count() * speed;
    return exercise_s - run_.sim_time_s;
  };
  if (zero > now && !peer) {
    spdlog::info("--start-at {}: t = 0 in {:.1f} s", utc_text(*start_at_),
                 std::chrono::duration<double>(zero - now).count());
  } else if (behind_s() >= dt) {
    // A late start (a restart after a failure): the same scenario, seed and partition replayed
    // from t = 0 reach the state the process would have now; nothing is published meanwhile,
    // so receivers see the aircraft again only at their present state. Commands given to the
    // failed process since t = 0 are not known here and are not repeated.
    spdlog::info("--start-at {} was {:.1f} s ago: catching up from t={:.1f}s in fast time, no "
                 "DIS until on the shared clock",
                 utc_text(*start_at_), std::chrono::duration<double>(now - zero).count(),
                 run_.sim_time_s);
    publishing_ = false;
    double last_gap = behind_s();
    auto check = Clock::now();
    while (!stop_requested_.load(std::memory_order_relaxed) && !run_.stopped() &&
           behind_s() >= dt) {
      if (config_.duration_s && run_.sim_time_s + 1e-9 >= *config_.duration_s) break;
      tick();
      if (Clock::now() - check < std::chrono::seconds(1)) continue;
      // [PROPOSED] one wall second without gaining on the clock: this host cannot catch up.
      if (behind_s() >= last_gap) {
        spdlog::warn("catching up: not gaining on the shared clock ({:.1f} s behind); going on "
                     "from t={:.1f}s behind it",
                     behind_s(), run_.sim_time_s);
        break;
      }
      last_gap = behind_s();
      check = Clock::now();
    }
    publishing_ = true;
    spdlog::info("caught up: t={:.1f}s after {:.1f} s of wall time; on the shared clock",
                 run_.sim_time_s, std::chrono::duration<double>(Clock::now() - now).count());
  }
  // Tick k is due at t = 0's wall time + k dt / speed, on every process of the exercise; the
  // relative DIS timestamps count from the shared t = 0 too.
  run_.start_wall = zero;
  if (peer) {  // in step with the peer from now on, paused as it is
    run_.paused = peer->paused;
    run_.pacer.set_speed(peer->rate, Clock::now());
    return;
  }
  const std::chrono::duration<double> done_s(static_cast<double>(run_.steps) * dt / speed);
  run_.pacer.reanchor(zero + std::chrono::duration_cast<Clock::duration>(done_s));
}

bool Simulation::owns(const Command& command) const {
  const std::string* callsign = command_callsign(command);
  return !callsign || partition_.owns(*callsign);
}

SimulationContext Simulation::context() {
  return {.traffic = traffic_,
          .airspace = airspace_,
          .run = run_,
          .dis = dis_,
          .seed = config_.seed,
          .dis_settings = config_.dis};
}

void Simulation::check_replay_end() {
  const auto& name = replay_->name;
  if (!replay_->end) {
    spdlog::warn("replay: {} has no end record (the run did not stop cleanly); stopped at tick "
                 "{}, state_digest={}",
                 name, ticks_, digest_hex(final_digest_));
    return;
  }
  const JournalEnd& end = *replay_->end;
  if (ticks_ != end.tick) {
    replay_diverged_ = true;
    spdlog::error("replay: stopped at tick {} before the journal's end at tick {} ({}:{})",
                  ticks_, end.tick, name, end.line);
  } else if (final_digest_ != end.digest) {
    replay_diverged_ = true;
    spdlog::error("replay: state_digest={} at tick {}, the journal's is {} ({}:{}): diverged",
                  digest_hex(final_digest_), ticks_, digest_hex(end.digest), name, end.line);
  } else {
    spdlog::info("replay: tick {} state_digest={} as in {}", ticks_, digest_hex(final_digest_),
                 name);
  }
}

Reply Simulation::apply_scenario_entry(const ScenarioEntry& e) {
  const Reply r = apply(e.command);
  if (r.ok || !scenario_lenient_) return r;
  const SimulationContext ctx = context();
  if (r.code == ErrorCode::unknown_type) {
    // BlueSky flies an unknown type with a stand-in model and says so (perfoap.py).
    const perf::AircraftType* as = traffic_.types().unknown_stand_in();
    std::optional<Command> retyped;
    std::visit(
        [&](const auto& c) {
          using C = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<C, CreateAircraft> || std::is_same_v<C, CreateOnRunway> ||
                        std::is_same_v<C, CreateAtPoint>) {
            if (as == nullptr) return;
            C copy = c;
            copy.type = as->code;
            retyped = Command{std::move(copy)};
          }
        },
        e.command);
    if (!retyped) return r;
    spdlog::warn("scenario {}unknown type flown as {} ({})", scenario_entry_where(scenario_name_, e),
                 as->code, traffic_.types().unknown_stand_in_reason());
    ScenarioEntry again = e;
    again.command = std::move(*retyped);
    return apply_scenario_entry(again);  // now a known type: at most the envelope below
  }
  if (r.code == ErrorCode::duplicate) {
    // BlueSky's traffic.cre: a callsign that exists is "already exists", nothing is done.
    Reply same = r;
    same.message += " (as in BlueSky: the line creates nothing, the first keeps flying)";
    return same;
  }
  if (r.code == ErrorCode::rejected && std::holds_alternative<SetSpeed>(e.command)) {
    // BlueSky's perf limits hold an airborne aircraft at its minimum speed (SPD acid 0).
    const std::optional<SetSpeed> slowest =
        commands::slowest_flyable_speed(std::get<SetSpeed>(e.command), ctx);
    if (!slowest) return r;
    const Reply again = apply(Command{*slowest});
    if (again.ok)
      spdlog::warn("scenario {}{}: flown at {}, the slowest the {} may fly (BlueSky holds "
                   "it at its minimum speed)", scenario_entry_where(scenario_name_, e), r.message,
                   commands::fmt_speed(slowest->speed), slowest->callsign);
    return again.ok ? again : r;
  }
  if (r.code != ErrorCode::rejected) return r;
  Reply unresolved;
  const std::optional<CreateAircraft> cre = commands::resolved_create(e.command, ctx, unresolved);
  if (!cre) return r;
  const std::optional<commands::FlyableCreate> fit = commands::nearest_flyable(*cre, ctx);
  if (!fit) return r;
  const Reply again = apply(Command{fit->create});
  if (again.ok)
    spdlog::warn("scenario {}{} (BlueSky creates it outside the envelope; tgf cannot fly it "
                 "there)", scenario_entry_where(scenario_name_, e), fit->why);
  return again.ok ? again : r;
}

Reply Simulation::apply(const Command& command) {
  if (!owns(command)) {
    const std::string& callsign = *command_callsign(command);
    return Reply::error(ErrorCode::wrong_partition,
                        callsign + " belongs to partition " +
                            std::to_string(partition_of(callsign, partition_.count)) + "/" +
                            std::to_string(partition_.count) + ", not to this one (" +
                            partition_.text() + "): send it there or through tgf-router");
  }
  const CommandSpec& spec = spec_of(command);
  if (spec.scope != Scope::simulation)
    return Reply::error(ErrorCode::not_allowed,
                        std::string(spec.verb) + " is a session command; it is not for the "
                                                 "simulation");
  SimulationContext ctx = context();
  if (!journal_) return spec.simulation(command, ctx);
  // Journaled, the command is applied as its journal line reads (to_text's precision: 1e-10
  // degree, 1e-6 ft or kt), so that the replay, which parses the line, applies the very same
  // values. A line that does not parse back is applied as given and refused by the replay.
  const std::string text = to_text(command);
  auto reparsed = parse_command(text);
  const Command* applied = std::get_if<Command>(&reparsed);
  if (!applied)
    spdlog::warn("journal: '{}' does not parse back ({}); a replay will refuse its line", text,
                 std::get<ParseError>(reparsed).message);
  const Reply r = spec.simulation(applied ? *applied : command, ctx);
  journal_->command(ticks_, source_, r.ok ? std::string_view("OK") : to_string(r.code), text);
  return r;
}

void Simulation::deactivate_all() {
  const auto now = Clock::now();
  dis_.deactivate_all(traffic_.flights(), airspace_.env, run_.frame_context(),
                      run_.dis_time_s(now),
                      dis::seconds_past_utc_hour(std::chrono::system_clock::now()));
}

}  // namespace tgf::server
