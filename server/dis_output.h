#pragma once
/// DisOutput: the simulation's DIS side: the flight -> EntityFrame adapter, the per-worker PDU
/// buffers, the send after each tick and the final deactivated PDUs.
///
/// During a tick each worker encodes its flights' PDUs into its own buffer (encode(); the
/// buffers are reserved between ticks, so nothing allocates); after the tick send() hands them
/// to the publisher in worker order. Disabled (dis_enabled = false) every call is a no-op.
/// Tested alone in tests/server/dis_output_test.cpp (into a loopback receiver).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "adm/dynamics/environment.h"
#include "dis/deactivation_schedule.h"
#include "dis/entity_updater.h"
#include "dis/pcap_writer.h"
#include "dis/udp_publisher.h"
#include "server/dis_entity_types.h"
#include "server/flight.h"

namespace tgf::server {

/// What the frame adapter needs from the simulation besides the flight and its environment.
struct FrameContext {
  /// Simulated seconds per wall second as the receivers see it: rates on the wire are scaled
  /// by it (accelerations by its square). 1 when running as fast as possible.
  double rate_scale = 1.0;
  bool frozen = false;      ///< paused or DIS-frozen: the Frozen appearance bit
  double sim_time_s = 0.0;  ///< for the IDENT (SPI) pulse
};

/// The Entity State frame of a flight (dis/entity_updater.h), from its state and last controls.
dis::EntityFrame frame_of(const Flight& f, const dynamics::Environment& env,
                          const FrameContext& ctx);

struct DisOutputConfig {
  bool enabled = true;
  dis::UdpPublisherConfig udp{};  ///< destination, bundling
  std::string record_path;        ///< pcap file of every datagram sent ("" = none)
};

/// PDUs, bytes and send errors of one send().
struct TrafficDelta {
  std::uint64_t pdus = 0, bytes = 0, send_errors = 0;
};

class DisOutput {
 public:
  /// Opens the publisher's socket when enabled (throws dis::PublisherError); `workers` buffers.
  DisOutput(const DisOutputConfig& config, unsigned workers);
  ~DisOutput();
  DisOutput(const DisOutput&) = delete;
  DisOutput& operator=(const DisOutput&) = delete;

  bool enabled() const { return publisher_ != nullptr; }
  /// Between ticks: room in every worker's buffer for one tick of `flights` flights.
  void reserve(std::size_t flights);
  /// Worker `worker`, during a tick: the flight's PDUs due at DIS time `t` (dead reckoning,
  /// heartbeat) into that worker's buffer. No allocation once reserve() was called.
  void encode(unsigned worker, Flight& f, const dynamics::Environment& env,
              const FrameContext& ctx, double t, double past_hour_s);
  /// After the tick: sends every buffered PDU and clears the buffers.
  TrafficDelta send();
  /// The flight's final, deactivated PDUs (sent a few times, dis.md 3; DEL): the first copy at
  /// once, the others one per following send(), so a DEL of many flights is spread over ticks.
  /// Between ticks (allocates the pending copy).
  void deactivate(Flight& f, const dynamics::Environment& env, const FrameContext& ctx, double t,
                  double past_hour_s);
  /// At the end of a run: the copies still pending from deactivate(), then every flight's final
  /// PDUs, the copies in dis::DeactivationSchedule order (copy-major) and spread in wall time at
  /// `rate_per_s` entity sends per second, so receivers' socket buffers keep up (issue 13).
  /// Blocks for the schedule's duration (2,000 flights: 1.5 s at the default rate).
  void deactivate_all(const std::vector<std::unique_ptr<Flight>>& flights,
                      const dynamics::Environment& env, const FrameContext& ctx, double t,
                      double past_hour_s, double rate_per_s = dis::kDeactivationRatePerS);
  /// Copies of final PDUs that deactivate() has still to send.
  std::size_t pending_deactivations() const;

  /// The SISO-REF-010 type a new flight of this aircraft type is published with: the table's
  /// (config/dis_entity_types.yaml), else the generic type of its class (dis_entity_types.h).
  dis::EntityType entity_type(const perf::AircraftType& type) const {
    return entity_types_.of(type);
  }
  /// Start-up: the entity type table (empty until set: generic types only).
  void set_entity_types(DisEntityTypes table) { entity_types_ = std::move(table); }

  const dis::PublisherCounters* counters() const;
  std::uint64_t send_errors() const { return send_errors_; }
  /// The --record pcap writer (null without --record).
  dis::PcapWriter* recorder() { return recorder_.get(); }
  const dis::PcapWriter* recorder() const { return recorder_.get(); }

 private:
  // Each worker appends to its own buffer every flight; a cache line of its own keeps one
  // worker's vector ends and scratch from sharing a line with the next worker's.
  struct alignas(64) WorkerBuffer {
    std::vector<std::byte> bytes;                           // encoded PDUs back to back
    std::vector<std::pair<std::size_t, std::size_t>> pdus;  // (offset, size)
    dis::EntityPdus scratch;
  };

  /// A deactivated flight's final PDUs and how many more times send() sends them.
  struct PendingDeactivation {
    dis::EntityPdus pdus;
    int copies_left = 0;
  };
  void publish(const dis::EntityPdus& pdus);

  std::vector<WorkerBuffer> buffers_;
  std::vector<PendingDeactivation> pending_;
  std::unique_ptr<dis::PcapWriter> recorder_;  // declared first: the publisher points at it
  std::unique_ptr<dis::UdpPublisher> publisher_;
  DisEntityTypes entity_types_;
  std::uint64_t send_errors_ = 0;
  std::chrono::steady_clock::time_point last_error_log_{};
};

}  // namespace tgf::server
