// Exercise control: Start/Resume and Stop/Freeze addressed to us (or to all) give resume /
// freeze and an Acknowledge (flag 3/4, able to comply, request ID echoed, addressed back to the
// requester); anything not addressed to us is ignored and counted; bad PDUs are counted.

#include "dis/exercise_control.h"

#include <gtest/gtest.h>

#include <vector>

namespace tgf::dis {
namespace {

const ExerciseControlConfig kUs{7, 4, 17, 3101};

std::vector<std::byte> start(EntityId to, std::uint8_t exercise, std::uint32_t request) {
  StartResumePdu p;
  p.exercise_id = exercise;
  p.originating = {50, 60, 0};
  p.receiving = to;
  p.request_id = request;
  p.real_world_time = {490000, 12345};
  std::vector<std::byte> b(kStartResumeSize);
  b.resize(encode(p, b));
  return b;
}

std::vector<std::byte> stop(EntityId to, std::uint32_t request) {
  StopFreezePdu p;
  p.exercise_id = 4;
  p.originating = {50, 60, 0};
  p.receiving = to;
  p.request_id = request;
  p.reason = 1;  // recess
  p.frozen_behavior = frozen_behavior::kTransmitUpdates;
  std::vector<std::byte> b(kStopFreezeSize);
  b.resize(encode(p, b));
  return b;
}

void expect_ack(const ControlResult& r, AcknowledgeFlag flag, std::uint32_t request) {
  ASSERT_EQ(r.ack_size, kAcknowledgeSize);
  AcknowledgePdu a;
  ASSERT_EQ(decode(std::span(r.ack).first(r.ack_size), a), DecodeStatus::ok);
  EXPECT_EQ(a.flag, static_cast<std::uint16_t>(flag));
  EXPECT_EQ(a.response, static_cast<std::uint16_t>(AcknowledgeResponse::able_to_comply));
  EXPECT_EQ(a.request_id, request);
  EXPECT_EQ(a.originating, (EntityId{17, 3101, 0}));
  EXPECT_EQ(a.receiving, (EntityId{50, 60, 0}));
  EXPECT_EQ(a.exercise_id, 4);
  EXPECT_EQ(a.version, 7);
  EXPECT_EQ(a.timestamp, 0x1234u);
}

TEST(ExerciseControl, FreezeAndResumeAddressedToUsAreAcknowledged) {
  ExerciseControl c(kUs);
  ControlResult r = c.handle(stop({17, 3101, 0}, 77), 0x1234);
  EXPECT_EQ(r.action, ControlAction::freeze);
  EXPECT_EQ(r.stop_reason, 1);
  EXPECT_EQ(r.frozen_behavior, frozen_behavior::kTransmitUpdates);
  expect_ack(r, AcknowledgeFlag::stop_freeze, 77);
  r = c.handle(start({17, 3101, 0}, 4, 78), 0x1234);
  EXPECT_EQ(r.action, ControlAction::resume);
  EXPECT_EQ(r.real_world_time, (ClockTime{490000, 12345}));
  expect_ack(r, AcknowledgeFlag::start_resume, 78);
  EXPECT_EQ(c.counters().freezes, 1u);
  EXPECT_EQ(c.counters().resumes, 1u);
}

TEST(ExerciseControl, AllSitesAllApplicationsAndAllEntitiesMatch) {
  ExerciseControl c(kUs);
  EXPECT_EQ(c.handle(stop({kAllSites, kAllApplications, kAllEntities}, 1), 0).action,
            ControlAction::freeze);
  EXPECT_EQ(c.handle(stop({17, kAllApplications, 0}, 2), 0).action, ControlAction::freeze);
  EXPECT_EQ(c.handle(stop({kAllSites, 3101, kAllEntities}, 3), 0).action, ControlAction::freeze);
}

TEST(ExerciseControl, OthersAreIgnoredAndCounted) {
  ExerciseControl c(kUs);
  EXPECT_EQ(c.handle(stop({18, 3101, 0}, 1), 0).action, ControlAction::none);      // other site
  EXPECT_EQ(c.handle(stop({17, 3102, 0}, 1), 0).action, ControlAction::none);      // other app
  EXPECT_EQ(c.handle(stop({17, 3101, 5}, 1), 0).action, ControlAction::none);      // an entity
  EXPECT_EQ(c.handle(start({17, 3101, 0}, 5, 1), 0).action, ControlAction::none);  // exercise 5
  EXPECT_EQ(c.counters().not_addressed, 4u);
  const ControlResult r = c.handle(stop({18, 3101, 0}, 1), 0);
  EXPECT_EQ(r.ack_size, 0u);
}

// Several applications (--dis-applications): a request to any of them freezes the simulation;
// the acknowledgement comes from the simulation's own application.
TEST(ExerciseControl, EveryApplicationOfTheRangeIsUs) {
  ExerciseControlConfig us = kUs;
  us.last_application = 3104;
  ExerciseControl c(us);
  for (const std::uint16_t app : {std::uint16_t{3101}, std::uint16_t{3102}, std::uint16_t{3104}}) {
    const ControlResult r = c.handle(stop({17, app, 0}, 7), 0x1234);
    EXPECT_EQ(r.action, ControlAction::freeze) << app;
    expect_ack(r, AcknowledgeFlag::stop_freeze, 7);
  }
  EXPECT_EQ(c.handle(stop({17, 3105, 0}, 1), 0).action, ControlAction::none);
  EXPECT_EQ(c.handle(stop({17, 3100, 0}, 1), 0).action, ControlAction::none);
}

TEST(ExerciseControl, RepeatedRequestIsAcknowledgedEachTime) {
  ExerciseControl c(kUs);
  for (int i = 0; i < 3; ++i) {
    const ControlResult r = c.handle(stop({17, 3101, 0}, 99), 0x1234);
    EXPECT_EQ(r.action, ControlAction::freeze);
    expect_ack(r, AcknowledgeFlag::stop_freeze, 99);
  }
}

TEST(ExerciseControl, BundleKeepsTheLastRequestAndBadPdusAreCounted) {
  ExerciseControl c(kUs);
  auto gram = stop({17, 3101, 0}, 1);
  const auto s = start({17, 3101, 0}, 4, 2);
  gram.insert(gram.end(), s.begin(), s.end());
  ControlResult r = c.handle(gram, 0);
  EXPECT_EQ(r.action, ControlAction::resume);
  EXPECT_EQ(r.request_id, 2u);
  auto bad = stop({17, 3101, 0}, 1);
  bad[0] = std::byte{9};
  r = c.handle(bad, 0);
  EXPECT_EQ(r.action, ControlAction::none);
  EXPECT_EQ(c.counters().decode_errors[static_cast<int>(DecodeStatus::bad_version)], 1u);
  std::vector<std::byte> tiny(5);
  (void)c.handle(tiny, 0);
  EXPECT_EQ(c.counters().decode_errors[static_cast<int>(DecodeStatus::too_short)], 1u);
}

}  // namespace
}  // namespace tgf::dis
