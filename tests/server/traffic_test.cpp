// Traffic alone: flights in and out, the callsign index after the swap-remove, entity numbers
// (1..65533, never one in use, reused only after the others were handed out; spread over several
// application IDs), shared models.
#include "server/traffic.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/server/flight_support.h"

namespace tgf::server {
namespace {

class TrafficTest : public ::testing::Test {
 protected:
  Flight& add(const std::string& callsign) {
    return traffic.add(
        test::cruising_a320(traffic, callsign, traffic.next_entity_id().number, env));
  }
  dynamics::Environment env;
  Traffic traffic{test::shipped_fleet(), perf::GlobalParams{}, 0.1};
};

TEST_F(TrafficTest, FindsFlightsByCallsignAndKeepsTheIndexAcrossRemoval) {
  add("AAA1");
  add("BBB2");
  add("CCC3");
  ASSERT_EQ(traffic.size(), 3u);
  // Removing the first moves the last into its slot: every callsign must still be found.
  EXPECT_TRUE(traffic.remove("AAA1"));
  EXPECT_EQ(traffic.size(), 2u);
  EXPECT_EQ(traffic.find("AAA1"), nullptr);
  ASSERT_NE(traffic.find("BBB2"), nullptr);
  ASSERT_NE(traffic.find("CCC3"), nullptr);
  EXPECT_EQ(traffic.find("BBB2")->callsign, "BBB2");
  EXPECT_EQ(traffic.find("CCC3")->callsign, "CCC3");
  EXPECT_EQ(&traffic[0], traffic.find("CCC3"));
  EXPECT_FALSE(traffic.remove("AAA1"));
  EXPECT_TRUE(traffic.remove("CCC3"));
  EXPECT_TRUE(traffic.remove("BBB2"));
  EXPECT_EQ(traffic.size(), 0u);
}

TEST_F(TrafficTest, EntityNumbersAreUniqueAndFreedNumbersComeBackAfterTheWrap) {
  EXPECT_EQ(add("AAA1").entity_number, 1);
  EXPECT_EQ(add("BBB2").entity_number, 2);
  EXPECT_EQ(add("CCC3").entity_number, 3);
  ASSERT_TRUE(traffic.remove("BBB2"));
  // Numbers go on after the last one handed out (a receiver may still show the deleted one)...
  EXPECT_EQ(traffic.next_entity_id().number, 4);
  for (int n = 5; n <= 65533; ++n) ASSERT_EQ(traffic.next_entity_id().number, n);
  // ...then wrap to 1, skip the live ones (1 and 3) and reuse the freed 2.
  EXPECT_EQ(traffic.next_entity_id().number, 2);
  EXPECT_EQ(traffic.next_entity_id().number, 4);
  EXPECT_EQ(traffic.next_entity_id().application, 1);
}

TEST_F(TrafficTest, RefusesADuplicateCallsignOrANumberInUseAndChangesNothing) {
  add("AAA1");
  EXPECT_THROW(traffic.add(test::cruising_a320(traffic, "AAA1", 7, env)), Error);
  EXPECT_THROW(traffic.add(test::cruising_a320(traffic, "ZZZ9", 1, env)), Error);
  EXPECT_THROW(traffic.add(test::cruising_a320(traffic, "ZZZ9", 0, env)), Error);
  EXPECT_EQ(traffic.size(), 1u);
  EXPECT_EQ(traffic.find("ZZZ9"), nullptr);
}

// Several applications (issue 12 target 4): IDs fill 7, then 8, then 9, every ID is unique, and
// the traffic holds 3 x 65,533 flights; an ID outside the range is refused.
TEST(TrafficApplications, SpreadsIdsOverTheRangeAndRefusesForeignOnes) {
  dynamics::Environment env;
  Traffic traffic{test::shipped_fleet(), perf::GlobalParams{}, 0.1, EntityIds(7, 3)};
  EXPECT_EQ(traffic.entity_ids().capacity(), 3u * 65533u);
  auto add = [&](const std::string& callsign) -> Flight& {
    const EntityIds::Id id = traffic.next_entity_id();
    dis::DisSettings s;
    s.application = id.application;
    return traffic.add(test::cruising_a320(traffic, callsign, id.number, env, s));
  };
  for (int i = 0; i < 3; ++i) add("F" + std::to_string(i));  // 7:1, 7:2, 7:3
  // Skip ahead to the end of application 7 (handed out, not added), then add across into 8.
  for (std::uint32_t k = 4; k <= 65533; ++k) ASSERT_EQ(traffic.next_entity_id().number, k);
  const Flight& g = add("G1");
  EXPECT_EQ(g.dis.entity_id().application, 8);
  EXPECT_EQ(g.dis.entity_id().entity, 1);
  EXPECT_EQ(traffic.entity_index(g), 65534u);
  dis::DisSettings foreign;
  foreign.application = 10;
  EXPECT_THROW(traffic.add(test::cruising_a320(traffic, "X1", 3, env, foreign)), Error);
  foreign.application = 8;  // 8:1 is taken
  EXPECT_THROW(traffic.add(test::cruising_a320(traffic, "X1", 1, env, foreign)), Error);
  foreign.application = 7;  // 7:2 is taken, 7:9 is free
  EXPECT_THROW(traffic.add(test::cruising_a320(traffic, "X1", 2, env, foreign)), Error);
  EXPECT_NO_THROW(traffic.add(test::cruising_a320(traffic, "X1", 9, env, foreign)));
  EXPECT_EQ(traffic.size(), 5u);
  // Removing frees the ID of the right application: 8:1 comes back after the wrap, once
  // every other free ID was handed out.
  ASSERT_TRUE(traffic.remove("G1"));
  std::size_t handed = 0;
  EntityIds::Id id;
  do {
    id = traffic.next_entity_id();
    ++handed;
  } while (!(id.application == 8 && id.number == 1) && handed <= traffic.entity_ids().capacity());
  EXPECT_EQ(handed, traffic.entity_ids().capacity() - 4);
}

TEST_F(TrafficTest, FlightsOfOneTypeShareOneModel) {
  const Flight& a = add("AAA1");
  const Flight& b = add("BBB2");
  EXPECT_EQ(&a.aircraft.model(), &b.aircraft.model());
  const perf::AircraftType* b744 = traffic.types().find("B744");
  ASSERT_NE(b744, nullptr);
  EXPECT_NE(&traffic.model_for(*b744), &a.aircraft.model());
  EXPECT_EQ(&traffic.model_for(*b744), &traffic.model_for(*b744));
}

// Flights making the same navigation choices share one NavConfig (300 bytes each otherwise);
// a different seed or choice gets its own, with exactly those choices and default parameters.
TEST_F(TrafficTest, NavConfigIsSharedPerSeedAndChoice) {
  using guidance::NavSource;
  const auto a = traffic.nav_config(7, NavSource::gps, nav::FteKind::none, false);
  const auto b = traffic.nav_config(7, NavSource::gps, nav::FteKind::none, false);
  EXPECT_EQ(a.get(), b.get());
  const auto c = traffic.nav_config(8, NavSource::gps, nav::FteKind::none, false);
  const auto d = traffic.nav_config(7, NavSource::vor_dme, nav::FteKind::none, false);
  const auto e = traffic.nav_config(7, NavSource::gps, nav::FteKind::none, true);
  for (const auto* other : {c.get(), d.get(), e.get()}) EXPECT_NE(other, a.get());
  EXPECT_EQ(a->scenario_seed, 7u);
  EXPECT_EQ(a->source, NavSource::gps);
  EXPECT_EQ(d->source, NavSource::vor_dme);
  EXPECT_TRUE(e->ils_error);
  const guidance::NavConfig defaults;
  EXPECT_EQ(a->gps.north.sigma_p, defaults.gps.north.sigma_p);
  EXPECT_EQ(a->gps.scale, defaults.gps.scale);
}

// Issue 12 target 2 (docs/performance.md, "Memory per aircraft"): a Flight was 5200 bytes, 2688
// after moving the cold state out, 3168 with the approach energy management's state (issue 11:
// vertical::ApproachGuidance, 464 bytes, held in Aircraft; cold outside an approach, to move
// out with the rest of the terminal-area state). This guards against inline storage creeping
// back (a reserved buffer or an error model held by value); raise it only with a reason in that
// table.
TEST(FlightSize, StaysWithinTheMeasuredBudget) {
  EXPECT_LE(sizeof(Flight), 3200u);
}

}  // namespace
}  // namespace tgf::server
