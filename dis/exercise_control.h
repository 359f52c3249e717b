#pragma once
/// Exercise control in: Start/Resume and Stop/Freeze PDUs addressed to this simulation (or to
/// all) become "resume" / "freeze", each answered with an Acknowledge PDU.
///                                        IEEE 1278.1 §5.3.6.3-4 / §7.5.4-5; dis.md §3.
///
/// Addressing: exercise ID must equal ours; the Receiving Entity ID must name our site (or ALL
/// sites), our application (or ALL applications) and entity 0 (the simulation itself) or ALL.
/// Anything else is ignored (not ours) and counted. Requests are answered every time they come
/// (a simulation manager repeats a request until acknowledged) and acting twice is harmless.
/// No I/O: handle() takes a datagram and returns what to do plus the Acknowledge bytes; the
/// server applies the action to its clock and sends the reply. Never throws or allocates.
/// Proven by tests/dis_input/exercise_control_test.cpp and, through the real server,
/// tests/integration/exercise_control_test.cpp.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "dis/pdu_header.h"
#include "dis/records.h"
#include "dis/simulation_management_pdu.h"
#include "dis/timestamp.h"

namespace tgf::dis {

struct ExerciseControlConfig {
  std::uint8_t version = 7;
  std::uint8_t exercise_id = 1;
  std::uint16_t site = 1;
  std::uint16_t application = 1;
  /// With several applications (server/entity_ids.h): requests to any of application ..
  /// last_application are ours; 0 (or below application): application only.
  std::uint16_t last_application = 0;
};

enum class ControlAction : std::uint8_t { none, resume, freeze };

struct ControlResult {
  ControlAction action = ControlAction::none;
  std::uint32_t request_id = 0;
  std::uint8_t stop_reason = 0;      ///< Stop/Freeze reason (freeze only)
  std::uint8_t frozen_behavior = 0;  ///< Stop/Freeze frozen-behaviour bits (freeze only)
  ClockTime real_world_time;         ///< when the manager wants it to happen
  std::size_t ack_size = 0;          ///< bytes of `ack` to send back (0: no reply)
  std::array<std::byte, kAcknowledgeSize> ack{};
};

struct ExerciseControlCounters {
  std::uint64_t resumes = 0;
  std::uint64_t freezes = 0;
  std::uint64_t not_addressed = 0;  ///< other exercise or receiver
  std::uint64_t ignored_types = 0;  ///< well-formed PDUs of other types
  std::array<std::uint64_t, kDecodeStatusCount> decode_errors{};  ///< by DecodeStatus
};

class ExerciseControl {
 public:
  explicit ExerciseControl(const ExerciseControlConfig& config) : config_(config) {}

  /// Handles every PDU of a datagram; the result is the last actionable request in it.
  /// ack_timestamp is the header timestamp for the Acknowledge (see timestamp.h).
  ControlResult handle(std::span<const std::byte> datagram, std::uint32_t ack_timestamp);

  const ExerciseControlCounters& counters() const { return counters_; }

 private:
  bool addressed_to_us(std::uint8_t exercise_id, const EntityId& receiver) const;
  void acknowledge(const SimanCommon& request, AcknowledgeFlag flag, std::uint32_t timestamp,
                   ControlResult& r) const;

  ExerciseControlConfig config_;
  ExerciseControlCounters counters_;
};

}  // namespace tgf::dis
