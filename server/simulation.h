#pragma once
/// Simulation: the traffic, its clock and its outputs; the simulation thread's whole job.
/// It composes the parts, each tested alone: Traffic (traffic.h: flights, callsigns, entity
/// numbers, models), Airspace (airspace.h), DisOutput (dis_output.h: frame adapter, worker
/// buffers, send, deactivation), ExerciseControlListener (exercise_control_listener.h), RunState
/// (run_state.h: clock, pause, pacer, statistics); this file is the tick and the run loop.
///
/// One tick (DESIGN.md "How data flows"):
///   apply queued pilot commands and due scenario commands (the only place state changes
///   from outside) -> step every flight in parallel on the worker pool (control -> dynamics,
///   then the DIS dead-reckoning check and PDU encoding into the worker's own buffer) ->
///   send the PDUs -> statistics, trace, periodic log -> wait for the next deadline, applying
///   the commands that arrive meanwhile every 20 ms (a slow pace still answers at once).
/// At the end every aircraft is deactivated on the wire, paced (DisOutput::deactivate_all).
/// Paused (PAUSE, or a DIS Stop/Freeze) the flights are not stepped, the simulation time stands
/// still, and the ESPDUs go on at the heartbeat with the Frozen appearance bit.
/// Per tick nothing allocates, locks or logs on the worker threads; buffers grow only when
/// aircraft are added, between ticks.
/// Journal (journal.h): with set_journal() every command the simulation applies, every DIS
/// freeze/resume and every paced tick's DIS time that the step does not predict is recorded
/// with its tick; with set_replay() the run takes them from a journal instead of the scenario's
/// timeline, the control socket and the DIS input, and so repeats the journaled run tick for
/// tick (the same state_digest, the same PDUs apart from their timestamps), paced or not.
/// Tested end to end in tests/integration/ (the real tgf-server over loopback).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adm/performance/type_catalog.h"
#include "dis/udp_publisher.h"
#include "server/airspace.h"
#include "server/command_handler.h"
#include "server/command_queue.h"
#include "server/commands/command_context.h"
#include "server/commands/conditional_commands.h"
#include "server/dis_output.h"
#include "server/exercise_control_listener.h"
#include "server/flight.h"
#include "server/journal.h"
#include "server/journal_writer.h"
#include "server/log_throttle.h"
#include "server/pacer.h"
#include "server/run_state.h"
#include "server/scenario.h"
#include "server/tick_stats.h"
#include "server/output_error_log.h"
#include "server/partition.h"
#include "server/trace_writer.h"
#include "server/traffic.h"
#include "server/worker_pool.h"

namespace tgf::server {

struct SimulationConfig {
  double dt_s = 0.1;                 ///< simulation step [s]
  double speed = 1.0;                ///< simulated seconds per wall-clock second
  bool as_fast_as_possible = false;  ///< fast time with no pacing at all
  std::optional<double> duration_s;  ///< stop after this much simulated time [s]
  double max_lag_s = 1.0;            ///< lateness before the schedule is re-anchored [s]
  unsigned threads = 0;              ///< worker threads, 0 = the hardware's
  std::uint64_t seed = 1;            ///< base seed of every per-aircraft random process
  bool dis_enabled = true;
  dis::DisSettings dis;               ///< version, exercise, site, application, DR rules
  /// Entities are published under applications dis.application .. + dis_applications - 1
  /// (65,533 entities each; server/entity_ids.h).
  std::uint32_t dis_applications = 1;
  dis::UdpPublisherConfig udp;        ///< destination, bundling
  std::uint16_t dis_listen_port = 0;  ///< exercise-control input port, 0 = off
  std::string dis_listen_address = "127.0.0.1";
  bool dis_listen_allow_remote = false;           ///< permit a non-loopback listen address
  std::vector<std::string> dis_listen_allow_from;  ///< senders heard; empty: every sender
  double stats_interval_s = 10.0;  ///< periodic log line [s of wall time], 0 = off
  std::string trace_path;          ///< CSV trace file, empty = off
  std::string record_path;         ///< pcap of every DIS datagram sent, empty = off
  double trace_interval_s = 1.0;   ///< simulated seconds between trace rows
  std::size_t command_queue_capacity = 4096;
  std::string navdata_dir;  ///< nav data YAML folder (fixes, navaids, airports), "" = none
  /// User waypoints (DEFWPT) the run may hold: a bound on the memory a client can make it
  /// take, as routes are bounded at guidance::kMaxLegs legs (nav::kDefaultMaxUserFixes).
  std::size_t max_user_waypoints = nav::kDefaultMaxUserFixes;
  /// DIS entity types by ICAO designator (YAML, server/dis_entity_types.h), "" = generic only
  std::string dis_entity_types_file;
  /// "K/N": fly only the callsigns of share K of N (partition.h) and publish as DIS site
  /// dis.site + K - 1; "" or "1/1": everything (docs/multi-host.md).
  std::string partition;
  /// Wall time (UTC, "2026-12-12T14:00:00Z" or Unix seconds) of simulated t = 0, shared by
  /// every process of an exercise; a later start catches up in fast time. "" = at start.
  std::string start_at;
  /// --join HOST:PORT: a running partition whose STATUS gives a late start the exercise's time,
  /// pause and rate (peer_status.h); "" = the wall clock alone. join_token: its AUTH token.
  std::string join, join_token;
};

class Simulation final : public CommandHandler {
 public:
  using Clock = std::chrono::steady_clock;

  /// Validates the configuration (throws tgf::Error naming the field) and opens the DIS socket.
  Simulation(const SimulationConfig& config, std::shared_ptr<const perf::TypeCatalog> types,
             const perf::GlobalParams& global);
  ~Simulation() override;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Loads a scenario: environment, waypoints, initial aircraft and the timed commands. Throws
  /// tgf::Error naming the scenario and the entry when an aircraft cannot be created.
  void load(const Scenario& scenario);

  /// Runs ticks until stop() or the configured duration; then deactivates every aircraft on
  /// the wire. Simulation thread only.
  void run();
  /// Asks run() to return after the current tick. Any thread, signal-safe (one atomic store).
  void stop() { stop_requested_.store(true, std::memory_order_relaxed); }

  /// Whether something outside the scenario (the control socket) can resume a PAUSE. When it
  /// cannot, an as-fast-as-possible run that a PAUSE/HOLD stops ends with a message instead of
  /// waiting forever; when it can, the run waits for OP without spinning (default: true).
  void set_resumable(bool resumable) { resumable_ = resumable; }
  /// The control server's session counters, which STATUS then reports. Before run().
  void set_session_stats(std::shared_ptr<const SessionStats> stats) {
    run_.sessions = std::move(stats);
  }

  /// Records this run into `journal` (before load(), so the scenario's t = 0 lines are in it).
  void set_journal(std::unique_ptr<JournalWriter> journal) { journal_ = std::move(journal); }
  /// Repeats `journal` (before load(): the scenario then gives its environment and waypoints,
  /// the journal every command). The DIS time follows the journal's clock; run() stops at the
  /// journal's end and compares the state digest with it.
  void set_replay(Journal journal);

  /// One tick without pacing (for benchmarks and tests): commands, step, publish, stats.
  void tick();
  /// Sends the final deactivated PDUs for every aircraft.
  void deactivate_all();
  /// Logs each restriction a flight newly will miss (once per fix; after the parallel step).
  void report_new_misses();

  CommandQueue& commands() { return queue_; }
  /// Applies one command through its table entry's handler (command_spec.h); a session verb
  /// is answered NOT_ALLOWED (a control session answers those itself).
  Reply apply(const Command& command) override;

  /// A scenario line as the timeline applies it: applied; in a lenient scenario (the loaded
  /// one's, a .scn without --strict) a CRE of an unknown type is applied again with the
  /// catalog's unknown-type stand-in, and one outside its type's envelope at the nearest
  /// flyable state (commands::nearest_flyable), each with a warning. The control socket and
  /// YAML scenarios keep refusing both.
  Reply apply_scenario_entry(const ScenarioEntry& e);

  double sim_time_s() const { return run_.sim_time_s; }
  bool paused() const { return run_.stopped(); }
  std::size_t aircraft_count() const { return traffic_.size(); }
  const std::vector<std::unique_ptr<Flight>>& flights() const { return traffic_.flights(); }
  const Pacer& pacer() const { return run_.pacer; }
  const TickStats& stats() const { return run_.stats; }
  StatsSnapshot status_snapshot() const;
  const dis::PublisherCounters* dis_counters() const { return dis_.counters(); }
  std::uint64_t steps() const { return run_.steps; }
  /// Ticks run (paused ones too): the journal's tick numbers.
  std::uint64_t ticks() const { return ticks_; }
  /// The state digest (state_digest.h) when run() returned, before the final deactivation.
  std::uint64_t final_digest() const { return final_digest_; }
  /// A replay that did not end as its journal: an answer other than the journal's, another
  /// state digest or tick count at the end, or an early stop. False when not replaying.
  bool replay_diverged() const { return replay_diverged_; }

 private:
  // Per-worker tallies, each on its own cache line.
  struct alignas(64) WorkerTally {
    std::uint64_t non_finite = 0;
    std::uint64_t new_misses = 0;  ///< flights whose planner newly predicts a missed restriction
  };

  /// What the verbs' handlers see (server/commands/command_context.h).
  SimulationContext context();
  void apply_due_scenario_commands();
  void apply_due_journal_records();
  void check_replay_end();
  /// Where the running command came from, for the journal: "scenario", "control" or "api".
  const char* source_ = "api";
  void step_and_encode(std::size_t begin, std::size_t end, unsigned worker);
  /// Removes the aircraft whose landing roll is over (Aircraft::rollout_finished).
  void remove_landed();
  /// Between ticks: DEST approaches cleared on their final, the deletion area's check (AREA).
  void fms_between_ticks();
  double next_area_check_s_ = 0.0;
  std::vector<commands::DueCommand> due_conditions_;  ///< reused between ticks
  void poll_exercise_control();
  void periodic_outputs(Clock::time_point now);
  /// Counts the trace's and the recording's write errors into run_ and logs them (rate-limited).
  void report_output_errors(Clock::time_point now);
  /// --start-at: waits for the shared t = 0, or catches up to the shared clock in fast time
  /// without publishing; then anchors the pacer and the DIS time on it (shared_clock.h).
  void join_shared_clock();
  /// Whether this process flies the command's aircraft (always for whole-simulation commands).
  bool owns(const Command& command) const;

  SimulationConfig config_;
  Partition partition_;
  std::optional<std::chrono::system_clock::time_point> start_at_;
  bool publishing_ = true;  ///< false while catching up: no DIS until on the shared clock
  Traffic traffic_;
  Airspace airspace_;

  CommandQueue queue_;
  std::vector<ScenarioEntry> timeline_;
  std::size_t timeline_next_ = 0;
  bool scenario_lenient_ = false;  ///< a .scn loaded as BlueSky loads it (not --strict)
  std::string scenario_name_;

  WorkerPool pool_;
  std::vector<WorkerTally> tallies_;
  DisOutput dis_;
  std::unique_ptr<ExerciseControlListener> listener_;
  // At most one freeze/resume line and one bad-datagram report per period (log_throttle.h).
  // [PROPOSED] 1 s and 10 s: a human reads at that pace; counts say what was held back.
  LogThrottle control_log_{std::chrono::seconds(1)}, reject_log_{std::chrono::seconds(10)};
  std::uint64_t reported_bad_ = 0, reported_refused_ = 0;

  RunState run_;
  std::unique_ptr<TraceWriter> trace_;
  std::optional<OutputErrorLog> trace_log_, record_log_;
  double next_trace_s_ = 0.0;
  // When the running tick was due (set by run() around tick()): its PDUs describe the state at
  // that instant, so lateness does not show up as dead-reckoning error (see simulation.cpp).
  std::optional<Clock::time_point> tick_due_;
  double tick_dis_time_s_ = 0.0, tick_past_hour_s_ = 0.0;  // the running tick's DIS stamps
  FrameContext tick_frame_;                                // the running tick's frame context
  std::atomic<bool> stop_requested_{false};
  bool resumable_ = true;
  bool pause_reported_ = false;  ///< the fast-time pause message was logged

  std::uint64_t ticks_ = 0;
  std::uint64_t final_digest_ = 0;
  std::unique_ptr<JournalWriter> journal_;
  std::optional<Journal> replay_;
  std::size_t replay_next_ = 0;                     ///< the next journal record to apply
  const JournalRecord* replay_time_ = nullptr;      ///< the last time record applied
  bool replay_diverged_ = false;
};

}  // namespace tgf::server
