// EntityIds alone: the block mapping of entity indices to (application, entity number)
// against a direct enumeration, its inverse, the one-application identity and bad ranges.
#include "server/entity_ids.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>
#include <utility>

#include "core/error.h"
#include "dis/entity_updater.h"

namespace tgf::server {
namespace {

TEST(EntityIds, OneApplicationKeepsTheEntityNumberAsTheIndex) {
  const EntityIds ids;
  EXPECT_EQ(ids.capacity(), 65533u);
  for (std::uint32_t i : {1u, 2u, 1000u, 65533u}) {
    EXPECT_EQ(ids.id_of(i).application, 1);
    EXPECT_EQ(ids.id_of(i).number, i);
    EXPECT_EQ(ids.index_of(1, static_cast<std::uint16_t>(i)), i);
  }
  EXPECT_EQ(ids.id_of(0).number, 0);
  EXPECT_EQ(ids.id_of(65534).number, 0);  // past the capacity
  EXPECT_EQ(ids.index_of(1, 0), 0u);
  EXPECT_EQ(ids.index_of(1, 65534), 0u);  // reserved numbers are not ours
  EXPECT_EQ(ids.index_of(2, 1), 0u);
}

TEST(EntityIds, SixteenApplicationsHoldAMillionEntitiesEachIdOnce) {
  const EntityIds ids(100, 16);
  EXPECT_EQ(ids.last_application(), 115);
  ASSERT_GE(ids.capacity(), 1'000'000u);
  // Enumerate independently: application by application, numbers 1..65533 in each.
  std::set<std::pair<int, int>> seen;
  std::uint32_t per_app[16] = {};
  std::uint32_t i = 0;
  for (int app = 100; app <= 115; ++app) {
    for (int number = 1; number <= 65533; ++number) {
    ++i;
    const auto id = ids.id_of(i);
    ASSERT_EQ(id.application, app) << i;
    ASSERT_EQ(id.number, number) << i;
    ASSERT_GE(id.number, 1);
    ASSERT_LE(id.number, 65533);
    ASSERT_EQ(ids.index_of(id.application, id.number), i);
    if (i <= 1'000'000) ++per_app[id.application - 100];
    if (i % 997 == 0) seen.insert({id.application, id.number});
    }
  }
  EXPECT_EQ(i, ids.capacity());
  // A million entities: 15 full applications and 16,995 in the last.
  for (int a = 0; a < 15; ++a) EXPECT_EQ(per_app[a], 65'533u);
  EXPECT_EQ(per_app[15], 1'000'000u - 15u * 65'533u);
  EXPECT_EQ(seen.size(), ids.capacity() / 997);
}

// Issue 12 target 5 at 250,000 aircraft (4 applications): created in one tick, their
// heartbeats fall into the 50 ticks of a 5 s period at 10 Hz by their phase
// (dis::heartbeat_phase of the entity number); every tick gets the mean within 0.5 % (the
// worst is 0.12 %: each application's numbers are a run from 1, whose phases are near-even).
TEST(EntityIds, AQuarterMillionOverFourApplicationsSpreadTheirHeartbeatsEvenly) {
  constexpr std::uint32_t kAircraft = 250'000;
  const EntityIds ids(1, 4);
  std::vector<int> bins(50, 0);
  for (std::uint32_t i = 1; i <= kAircraft; ++i)
    ++bins[static_cast<std::size_t>(dis::heartbeat_phase(ids.id_of(i).number) * 50.0)];
  const double mean = kAircraft / 50.0;
  for (std::size_t b = 0; b < bins.size(); ++b) EXPECT_NEAR(bins[b], mean, 0.005 * mean) << b;
}

TEST(EntityIds, RefusesAnEmptyOrOutOfRangeSetOfApplications) {
  EXPECT_THROW(EntityIds(0, 1), Error);
  EXPECT_THROW(EntityIds(1, 0), Error);
  EXPECT_THROW(EntityIds(65534, 2), Error);
  EXPECT_NO_THROW(EntityIds(65534, 1));
  EXPECT_NO_THROW(EntityIds(1, 65534));
}

}  // namespace
}  // namespace tgf::server
