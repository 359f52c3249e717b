// The partition rule (server/partition.h) and the --start-at parser (server/shared_clock.h),
// against independent references: the FNV-1a test vectors of its authors, a partition table
// computed with a separate Python implementation, and Unix times from Python's calendar.timegm.

#include <gtest/gtest.h>

#include <array>
#include <string>

#include "server/command_parser.h"
#include "server/partition.h"
#include "server/shared_clock.h"

namespace tgf::server {
namespace {

TEST(Partition, CallsignHashIsFnv1a64) {
  // The FNV-1a 64-bit test vectors (L. C. Noll, "FNV hash", isthe.com/chongo/tech/comp/fnv).
  EXPECT_EQ(callsign_hash(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(callsign_hash("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(callsign_hash("foobar"), 0x85944171f73967e8ull);
}

TEST(Partition, DefaultScenarioSharesMatchAnIndependentImplementation) {
  // 1 + FNV-1a-64 mod 3 of the default scenario's callsigns, computed by a Python FNV-1a.
  const std::array<std::pair<const char*, unsigned>, 17> expected{{
      {"DAL401", 2}, {"AAL212", 2}, {"BAW117", 3}, {"UAE203", 2}, {"JBU618", 2}, {"DAL889", 2},
      {"EDV515", 3}, {"RPA440", 1}, {"FDX52", 3}, {"PDT301", 3}, {"EJA77", 1}, {"N172SP", 1},
      {"DAL12", 3}, {"JBU105", 3}, {"PDT455", 3}, {"JBU932", 3}, {"DAL1440", 1}}};
  for (const auto& [cs, k] : expected) {
    EXPECT_EQ(partition_of(cs, 3), k) << cs;
    EXPECT_TRUE((Partition{k, 3}.owns(cs))) << cs;
    EXPECT_FALSE((Partition{k % 3 + 1, 3}.owns(cs))) << cs;
    EXPECT_EQ(partition_of(cs, 1), 1u);
    EXPECT_TRUE(Partition{}.owns(cs));
  }
}

TEST(Partition, SharesAreEvenForManyCallsigns) {
  // 30,000 airline-like callsigns over 3 and 7 partitions: a chi-square test against the
  // uniform share at the 0.1 % level (critical values 13.82 for 2 and 22.46 for 6 degrees).
  for (const unsigned n : {3u, 7u}) {
    std::vector<double> count(n, 0.0);
    const char* airlines[] = {"DAL", "AAL", "UAL", "BAW", "DLH", "AFR", "KLM", "SWA", "JBU", "EZY"};
    for (const char* a : airlines)
      for (int i = 1; i <= 3000; ++i) count[partition_of(a + std::to_string(i), n) - 1] += 1.0;
    const double expected = 30000.0 / n;
    double chi2 = 0;
    for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_LT(chi2, n == 3 ? 13.82 : 22.46) << n << " partitions";
  }
}

TEST(Partition, ParsesKOfN) {
  Partition p;
  std::string why;
  ASSERT_TRUE(parse_partition("2/3", p, why));
  EXPECT_EQ(p.index, 2u);
  EXPECT_EQ(p.count, 3u);
  EXPECT_EQ(p.text(), "2/3");
  ASSERT_TRUE(parse_partition("1/1", p, why));
  for (const char* bad : {"0/3", "4/3", "3", "/3", "2/", "a/b", "2/3 ", "-1/3", "1/257", ""}) {
    Partition q{9, 9};
    EXPECT_FALSE(parse_partition(bad, q, why)) << bad;
    EXPECT_NE(why.find("K/N"), std::string::npos) << why;
    EXPECT_EQ(q.index, 9u) << "a refused value changes nothing";
  }
}

TEST(Partition, CommandsWithACallsignAndWithout) {
  const auto callsign = [](const char* line) {
    auto r = parse_command(line);
    const auto* c = std::get_if<Command>(&r);
    EXPECT_NE(c, nullptr) << line;
    const std::string* cs = c ? command_callsign(*c) : nullptr;
    return cs ? *cs : std::string("-");
  };
  EXPECT_EQ(callsign("CRE TST1 A320 40.6 -73.7 90 FL100 250"), "TST1");
  EXPECT_EQ(callsign("CRE TST2 A320 KJFK/31L"), "TST2");
  EXPECT_EQ(callsign("HDG DAL401 270"), "DAL401");
  EXPECT_EQ(callsign("DAL401 ALT FL100"), "DAL401");  // BlueSky order
  EXPECT_EQ(callsign("POS AAL212"), "AAL212");
  EXPECT_EQ(callsign("DEL AAL212"), "AAL212");
  for (const char* whole : {"LIST", "STATUS", "PAUSE", "OP", "RATE 2", "WIND 40 -73 * 270 20",
                            "DEFWPT ABC 40 -73"})
    EXPECT_EQ(callsign(whole), "-") << whole;
}

double unix_s(const std::chrono::system_clock::time_point& t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

TEST(SharedClock, ParsesUtcAndUnixSeconds) {
  std::chrono::system_clock::time_point t;
  std::string why;
  // Unix times from Python's calendar.timegm.
  ASSERT_TRUE(parse_start_at("1970-01-01T00:00:00Z", t, why)) << why;
  EXPECT_EQ(unix_s(t), 0.0);
  ASSERT_TRUE(parse_start_at("2000-03-01T00:00:00Z", t, why)) << why;
  EXPECT_EQ(unix_s(t), 951868800.0);
  ASSERT_TRUE(parse_start_at("2024-02-29T23:59:59Z", t, why)) << why;
  EXPECT_EQ(unix_s(t), 1709251199.0);
  ASSERT_TRUE(parse_start_at("2026-12-12T14:00:00.250Z", t, why)) << why;
  EXPECT_DOUBLE_EQ(unix_s(t), 1797084000.25);
  ASSERT_TRUE(parse_start_at("1797084000.5", t, why)) << why;
  EXPECT_DOUBLE_EQ(unix_s(t), 1797084000.5);
  EXPECT_EQ(utc_text(t), "2026-12-12T14:00:00.500Z");
  for (const char* bad : {"", "2026-02-29T00:00:00Z", "2026-13-01T00:00:00Z",
                          "2026-12-12T24:00:00Z", "2026-12-12T14:00:00", "2026-12-12 14:00:00Z",
                          "14:00", "-5", "1e9", "2026-12-12T14:00:00.Z", "99999999999"}) {
    EXPECT_FALSE(parse_start_at(bad, t, why)) << bad;
    EXPECT_NE(why.find("UTC"), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace tgf::server
