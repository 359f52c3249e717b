#include "dis/exercise_control.h"

#include "dis/datagram.h"

namespace tgf::dis {

bool ExerciseControl::addressed_to_us(std::uint8_t exercise_id, const EntityId& r) const {
  if (exercise_id != config_.exercise_id) return false;
  const bool site = r.site == config_.site || r.site == kAllSites;
  const bool app = r.application == kAllApplications || r.application == config_.application ||
                   (r.application > config_.application && r.application <= config_.last_application);
  const bool entity = r.entity == kNoEntity || r.entity == kAllEntities;
  return site && app && entity;
}

void ExerciseControl::acknowledge(const SimanCommon& request, AcknowledgeFlag flag,
                                  std::uint32_t timestamp, ControlResult& r) const {
  AcknowledgePdu ack;
  ack.version = config_.version;
  ack.exercise_id = config_.exercise_id;
  ack.timestamp = timestamp;
  ack.pdu_status = 0;
  ack.originating = EntityId{config_.site, config_.application, kNoEntity};
  ack.receiving = request.originating;
  ack.request_id = request.request_id;
  ack.flag = static_cast<std::uint16_t>(flag);
  ack.response = static_cast<std::uint16_t>(AcknowledgeResponse::able_to_comply);
  r.ack_size = encode(ack, r.ack);
}

ControlResult ExerciseControl::handle(std::span<const std::byte> datagram,
                                      std::uint32_t ack_timestamp) {
  ControlResult result;
  DatagramReader reader(datagram);
  std::span<const std::byte> pdu;
  DecodeStatus status = DecodeStatus::ok;
  auto count_error = [&](DecodeStatus s) { ++counters_.decode_errors[static_cast<int>(s)]; };
  while (reader.next(pdu, status)) {
    if (status != DecodeStatus::ok) {
      count_error(status);
      break;
    }
    const auto type = static_cast<PduType>(peek_pdu_type(pdu));
    if (type == PduType::start_resume) {
      StartResumePdu req;
      if (const auto s = decode(pdu, req); s != DecodeStatus::ok) {
        count_error(s);
        continue;
      }
      if (!addressed_to_us(req.exercise_id, req.receiving)) {
        ++counters_.not_addressed;
        continue;
      }
      ++counters_.resumes;
      result = ControlResult{};
      result.action = ControlAction::resume;
      result.request_id = req.request_id;
      result.real_world_time = req.real_world_time;
      acknowledge(req, AcknowledgeFlag::start_resume, ack_timestamp, result);
    } else if (type == PduType::stop_freeze) {
      StopFreezePdu req;
      if (const auto s = decode(pdu, req); s != DecodeStatus::ok) {
        count_error(s);
        continue;
      }
      if (!addressed_to_us(req.exercise_id, req.receiving)) {
        ++counters_.not_addressed;
        continue;
      }
      ++counters_.freezes;
      result = ControlResult{};
      result.action = ControlAction::freeze;
      result.request_id = req.request_id;
      result.stop_reason = req.reason;
      result.frozen_behavior = req.frozen_behavior;
      result.real_world_time = req.real_world_time;
      acknowledge(req, AcknowledgeFlag::stop_freeze, ack_timestamp, result);
    } else {
      PduHeader h;
      if (const auto s = decode_header(pdu, h); s != DecodeStatus::ok) {
        count_error(s);
        continue;
      }
      ++counters_.ignored_types;
    }
  }
  return result;
}

}  // namespace tgf::dis
