// to_text(): canonical lines that parse back to the same command.
#include "server/command_text.h"

#include <gtest/gtest.h>

#include "server/command_parser.h"
#include "server/command_spec.h"

namespace tgf::server {
namespace {

Command parsed(std::string_view line) {
  ParseResult r = parse_command(line);
  EXPECT_TRUE(std::holds_alternative<Command>(r))
      << line << " -> "
      << (std::holds_alternative<ParseError>(r) ? std::get<ParseError>(r).message : "");
  return std::holds_alternative<Command>(r) ? std::get<Command>(r) : Command{Quit{}};
}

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
  EXPECT_EQ(to_text(parsed("ADDWPT KLM1 SPY FL50")), "ADDWPT KLM1,SPY,5000");
  EXPECT_EQ(to_text(parsed("ADDWPT KLM1 SPY")), "ADDWPT KLM1,SPY");
  EXPECT_EQ(to_text(parsed("WIND 52 4 * 270 35")), "WIND 52 4 * 270 35");
  EXPECT_EQ(to_text(parsed("DCT KLM1 EEL")), "DIRECT KLM1 EEL");
  EXPECT_EQ(to_text(parsed("FREEZE")), "PAUSE");
  EXPECT_EQ(to_text(parsed("HOLD KLM1 SPY")), "HOLD KLM1,SPY");
  EXPECT_EQ(to_text(parsed("HOLD KLM1 SPY,,L")), "HOLD KLM1,SPY,,L");
  EXPECT_EQ(to_text(parsed("HOLD KLM1 SPY 270 R 1.5")), "HOLD KLM1,SPY,270,R,1.5");
  EXPECT_EQ(to_text(parsed("RESUME")), "OP");
  EXPECT_EQ(to_text(parsed("DTMULT 2.5")), "RATE 2.5");
}

TEST(CommandText, EveryExampleRoundTrips) {
  for (const CommandSpec& c : command_table()) {
    const std::string once = to_text(parsed(c.example));
    EXPECT_EQ(to_text(parsed(once)), once) << c.example;
    EXPECT_EQ(find_command(once.substr(0, once.find_first_of(" ,"))), &c) << once;
  }
}

}  // namespace
}  // namespace tgf::server
