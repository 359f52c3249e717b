// to_text(): canonical lines that parse back to the same command.
#include "server/command_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "server/command_parser.h"
#include "server/command_spec.h"
#include "tests/server/simulation_support.h"

namespace tgf::server {
namespace {

using test::parsed;

TEST(CommandText, CanonicalLines) {
  EXPECT_EQ(to_text(parsed("cre klm1,a320,N52.3,W004.5,90,FL240,280")),
            "CRE KLM1 A320 52.3 -4.5 90 24000 280");
  EXPECT_EQ(to_text(parsed("turn KLM1 360 left")), "HDG KLM1 0 L");
  EXPECT_EQ(to_text(parsed("ALT KLM1 FL100 -1500")), "ALT KLM1 10000 1500");
  EXPECT_EQ(to_text(parsed("SPD KLM1 M78")), "SPD KLM1 M0.78");
  EXPECT_EQ(to_text(parsed("VS KLM1 -800")), "VS KLM1 -800");
  EXPECT_EQ(to_text(parsed("SQ KLM1 0042")), "SQUAWK KLM1 0042");
  EXPECT_EQ(to_text(parsed("DEFWPT SPY 522030N 0045100E")), "DEFWPT SPY 52.3416666667 4.85");
  EXPECT_EQ(to_text(parsed("ADDWPT KLM1 SPY,,250")), "ADDWPT KLM1,SPY,,250");
  EXPECT_EQ(to_text(parsed("ADDWPT KLM1 SPY FL50")), "ADDWPT KLM1 SPY FL50");
  EXPECT_EQ(to_text(parsed("ADDWPT KLM1 SPY 5000+ 210")), "ADDWPT KLM1 SPY A5000 210");
  EXPECT_EQ(to_text(parsed("ADDWPT KLM1 SPY fl100/fl140 M.78")), "ADDWPT KLM1 SPY FL100/FL140 M0.78");
  EXPECT_EQ(to_text(parsed("CROSS KLM1 SPY 5000-")), "CROSS KLM1 SPY B5000");
  EXPECT_EQ(to_text(parsed("SPD KLM1 280/M.78")), "SPD KLM1 280/M0.78");
  EXPECT_EQ(to_text(parsed("SPD KLM1 sched")), "SPD KLM1 SCHED");
  EXPECT_EQ(to_text(parsed("ADDWPT KLM1,SPY")), "ADDWPT KLM1 SPY");
  EXPECT_EQ(to_text(parsed("HDG KLM1 90")), "HDG KLM1 90");
  EXPECT_EQ(to_text(parsed("ROUTE KLM1 SPY EEL KJFK/04L")), "ROUTE KLM1 SPY EEL KJFK/04L");
  EXPECT_EQ(to_text(parsed("help")), "HELP");
  EXPECT_EQ(to_text(parsed("help alt")), "HELP ALT");
  EXPECT_EQ(to_text(parsed("format json")), "FORMAT JSON");
  EXPECT_EQ(to_text(parsed("WIND 52 4 FL100 270 35")), "WIND 52 4 10000 270 35");
  EXPECT_EQ(to_text(parsed("WIND 52 4 * 270 35")), "WIND 52 4 * 270 35");
  EXPECT_EQ(to_text(parsed("DCT KLM1 EEL")), "DIRECT KLM1 EEL");
  EXPECT_EQ(to_text(parsed("FREEZE")), "PAUSE");
  EXPECT_EQ(to_text(parsed("HOLD KLM1 SPY")), "HOLD KLM1 SPY");
  EXPECT_EQ(to_text(parsed("HOLD KLM1 SPY,,L")), "HOLD KLM1,SPY,,L");
  EXPECT_EQ(to_text(parsed("HOLD KLM1 SPY 270 R 1.5")), "HOLD KLM1 SPY 270 R 1.5");
  EXPECT_EQ(to_text(parsed("RESUME")), "OP");
  EXPECT_EQ(to_text(parsed("DTMULT 2.5")), "RATE 2.5");
}

// Every value the example's line gave comes back from its canonical line (within the
// decimals to_text keeps), argument by argument, read through the table's own extractors.
void expect_same_values(const CommandSpec& spec, const Command& a, const Command& b,
                        const std::string& line) {
  for (const ArgSpec& arg : spec.args) {
    std::vector<ArgValue> va, vb;
    arg.extract(a, va);
    arg.extract(b, vb);
    ASSERT_EQ(va.size(), vb.size()) << line << ": " << arg.name;
    for (std::size_t i = 0; i < va.size(); ++i) {
      const double* x = std::get_if<double>(&va[i]);
      const double* y = std::get_if<double>(&vb[i]);
      if (x && y) {
        EXPECT_NEAR(*x, *y, 1e-9 * std::max(1.0, std::abs(*x))) << line << ": " << arg.name;
      } else if (const auto* s = std::get_if<SpeedTarget>(&va[i])) {
        const auto* t = std::get_if<SpeedTarget>(&vb[i]);
        ASSERT_NE(t, nullptr) << line << ": " << arg.name;
        EXPECT_EQ(s->kind, t->kind) << line;
        EXPECT_NEAR(s->value, t->value, 1e-9 * std::max(1.0, s->value)) << line;
      } else {
        EXPECT_TRUE(va[i] == vb[i]) << line << ": " << arg.name;
      }
    }
  }
}

TEST(CommandText, EveryExampleRoundTrips) {
  for (const CommandSpec& c : command_table()) {
    // The verb's own form comes back (CRE: the position or the runway form).
    const Command original = parsed(c.example);
    const std::string once = to_text(original);
    const Command again = parsed(once);
    EXPECT_EQ(&spec_of(again), &c) << once;
    expect_same_values(c, original, again, once);
    EXPECT_EQ(to_text(again), once) << c.example;
  }
}

// An omitted optional argument before a given one keeps its place with commas.
TEST(CommandText, GapsKeepTheirPlace) {
  const Command c = parsed("ADDWPT KLM1,SPY,,M.78");
  EXPECT_EQ(to_text(c), "ADDWPT KLM1,SPY,,M0.78");
  expect_same_values(spec_of(c), c, parsed(to_text(c)), to_text(c));
}

TEST(CommandText, FormatArgumentCoversEveryType) {
  EXPECT_EQ(format_argument(ArgType::squawk, ArgValue{std::uint16_t{07700}}), "7700");
  EXPECT_EQ(format_argument(ArgType::wind_altitude, ArgValue{}), "*");
  EXPECT_EQ(format_argument(ArgType::turn, ArgValue{TurnDirection::right}), "R");
  EXPECT_EQ(format_argument(ArgType::speed, ArgValue{SpeedTarget::mach(0.78)}), "M0.78");
  EXPECT_EQ(format_argument(ArgType::altitude, ArgValue{}), "");
}

}  // namespace
}  // namespace tgf::server
