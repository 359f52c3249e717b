// Random-input fuzzing (fixed seeds, so a failure reproduces) of the line splitter, the command
// parser and the scenario reader. Runs under ASan+UBSan in tools/test (label sanitize).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/command_text.h"
#include "server/line_splitter.h"
#include "server/scenario_script.h"

namespace tgf::server {
namespace {

const std::string kTooLong = "<too long>";

/// The splitter's contract written as the simplest byte-at-a-time loop over the whole stream.
std::vector<std::string> reference_split(std::string_view bytes, std::size_t max) {
  std::vector<std::string> out;
  std::string cur;
  bool after_cr = false, discarding = false;
  for (char b : bytes) {
    if (after_cr) {
      after_cr = false;
      if (b == '\n' || b == '\0') continue;
    }
    if (b == '\r' || b == '\n') {
      if (!discarding) out.push_back(cur);
      discarding = false;
      cur.clear();
      after_cr = b == '\r';
      continue;
    }
    if (discarding) continue;
    cur += b;
    if (cur.size() > max) {
      out.push_back(kTooLong);
      cur.clear();
      discarding = true;
    }
  }
  return out;
}

std::string random_bytes(std::mt19937& rng, std::size_t n) {
  static const char kSpecial[] = {'\r', '\n', '\0', ' ', ','};
  std::string s(n, '\0');
  for (char& c : s) {
    const unsigned r = rng() % 8;
    c = r == 0 ? kSpecial[rng() % sizeof kSpecial] : static_cast<char>(rng() & 0xff);
  }
  return s;
}

TEST(ProtocolFuzz, SplitterMatchesTheReferenceForAnyChunking) {
  std::mt19937 rng(1278);
  for (int round = 0; round < 2000; ++round) {
    const std::size_t max = 1 + rng() % 40;
    const std::string stream = random_bytes(rng, rng() % 600);
    const auto expected = reference_split(stream, max);
    LineSplitter s(max);
    std::vector<std::string> got;
    std::string_view rest = stream;
    while (!rest.empty()) {
      std::string_view chunk = rest.substr(0, 1 + rng() % 64);
      rest.remove_prefix(chunk.size());
      for (;;) {
        const auto r = s.next(chunk);
        if (r.status == LineSplitter::Status::need_more) break;
        ASSERT_LE(r.line.size(), max);
        got.push_back(r.status == LineSplitter::Status::complete ? std::string(r.line) : kTooLong);
      }
      ASSERT_LE(s.buffered(), max);
    }
    ASSERT_EQ(got, expected) << "round " << round << " max " << max;
  }
}

/// Mutates a valid example: drop, duplicate or swap words, flip characters, inject numbers.
std::string mutate(std::mt19937& rng, std::string line) {
  static const std::vector<std::string> kPieces = {"",
                                                   ",",
                                                   ",,",
                                                   " ",
                                                   "-",
                                                   "+",
                                                   ".",
                                                   "*",
                                                   "FL",
                                                   "M",
                                                   "N",
                                                   "S",
                                                   "E",
                                                   "W",
                                                   "L",
                                                   "R",
                                                   "999999999999999999999",
                                                   "-0",
                                                   "1e308",
                                                   "nan",
                                                   "inf",
                                                   "0x1p3",
                                                   "360",
                                                   "360.0001",
                                                   "90",
                                                   "-90",
                                                   "180",
                                                   "-180.0000001",
                                                   "7777",
                                                   "8",
                                                   "M0",
                                                   "M1.01",
                                                   "65000",
                                                   "65001",
                                                   "\t"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t pos = line.empty() ? 0 : rng() % line.size();
    switch (rng() % 4) {
      case 0:
        line.insert(pos, kPieces[rng() % kPieces.size()]);
        break;
      case 1:
        if (!line.empty()) line.erase(pos, 1 + rng() % 4);
        break;
      case 2:
        if (!line.empty()) line[pos] = static_cast<char>(32 + rng() % 95);
        break;
      default:
        line += " " + kPieces[rng() % kPieces.size()];
        break;
    }
  }
  return line;
}

/// What every accepted command must satisfy, whatever the input was.
void check_accepted(const Command& c) {
  constexpr double kPi = std::numbers::pi;
  auto lat_lon = [&](double lat, double lon) {
    EXPECT_TRUE(std::isfinite(lat) && std::abs(lat) <= kPi / 2 + 1e-12) << lat;
    EXPECT_TRUE(std::isfinite(lon) && std::abs(lon) <= kPi + 1e-12) << lon;
  };
  auto heading = [&](double h) { EXPECT_TRUE(h >= 0.0 && h < 2 * kPi) << h; };
  auto altitude = [&](double a) { EXPECT_TRUE(std::isfinite(a) && a > -700 && a < 20000) << a; };
  auto speed = [&](const SpeedTarget& s) {
    if (s.kind == SpeedTarget::Kind::schedule) return;  // SPD SCHED: no value
    EXPECT_TRUE(std::isfinite(s.value) && s.value > 0.0);
    EXPECT_TRUE(s.kind != SpeedTarget::Kind::cas_mach || (s.pair_mach > 0.0 && s.pair_mach <= 1.0));
    EXPECT_TRUE(!s.is_mach() || s.value <= 1.0) << s.value;
  };
  if (const auto* x = std::get_if<CreateAircraft>(&c)) {
    lat_lon(x->lat_rad, x->lon_rad);
    heading(x->hdg_rad);
    altitude(x->alt_m);
    speed(x->speed);
    EXPECT_FALSE(x->callsign.empty());
  } else if (const auto* h = std::get_if<SetHeading>(&c)) {
    heading(h->hdg_rad);
  } else if (const auto* a = std::get_if<SetAltitude>(&c)) {
    altitude(a->alt_m);
    EXPECT_TRUE(!a->rate_mps || *a->rate_mps > 0.0);
  } else if (const auto* w = std::get_if<SetWind>(&c)) {
    lat_lon(w->lat_rad, w->lon_rad);
    heading(w->from_rad);
    EXPECT_TRUE(w->speed_mps >= 0.0 && std::isfinite(w->speed_mps));
  } else if (const auto* d = std::get_if<DefineWaypoint>(&c)) {
    lat_lon(d->lat_rad, d->lon_rad);
  } else if (const auto* s = std::get_if<SetSpeed>(&c)) {
    speed(s->speed);
  } else if (const auto* q = std::get_if<SetSquawk>(&c)) {
    EXPECT_LE(q->code, 07777);
  } else if (const auto* r = std::get_if<SetRate>(&c)) {
    EXPECT_TRUE(r->factor > 0.0 && r->factor <= 1000.0);
  }
}

void check_error(const ParseError& e) {
  EXPECT_TRUE(e.code == ErrorCode::unknown_verb || e.code == ErrorCode::bad_arg ||
              e.code == ErrorCode::arg_count || e.code == ErrorCode::bad_line)
      << to_string(e.code);
  EXPECT_FALSE(e.message.empty());
  EXPECT_EQ(e.message.find_first_of("\r\n"), std::string::npos);
  EXPECT_LT(e.message.size(), 1024u);
}

TEST(ProtocolFuzz, ParserNeverCrashesAndWhatItAcceptsIsInRange) {
  std::mt19937 rng(7700);
  std::vector<std::string> examples;
  for (const CommandSpec& c : command_table()) examples.emplace_back(c.example);
  int accepted = 0;
  for (int i = 0; i < 60000; ++i) {
    const std::string line = (i % 3 == 0) ? random_bytes(rng, rng() % 80)
                                          : mutate(rng, examples[rng() % examples.size()]);
    const ParseResult r = parse_command(line);
    if (const auto* c = std::get_if<Command>(&r)) {
      ++accepted;
      check_accepted(*c);
      // The canonical text of whatever was accepted parses again, to the same text.
      const std::string text = to_text(*c);
      const ParseResult again = parse_command(text);
      ASSERT_TRUE(std::holds_alternative<Command>(again)) << "'" << line << "' -> '" << text << "'";
      EXPECT_EQ(to_text(std::get<Command>(again)), text) << "'" << line << "'";
    } else {
      check_error(std::get<ParseError>(r));
    }
    if (::testing::Test::HasFailure()) {
      FAIL() << "input #" << i << ": '" << line << "'";
    }
  }
  EXPECT_GT(accepted, 1000);  // the mutations still reach the argument parsers' good paths
}

TEST(ProtocolFuzz, ScenarioReaderNeverThrowsFromParse) {
  std::mt19937 rng(1995);
  for (int i = 0; i < 2000; ++i) {
    std::string text;
    for (int l = 0; l < 10; ++l) {
      text +=
          (rng() % 2 ? "00:0" + std::to_string(rng() % 10) + ":1" + std::to_string(rng() % 6) + ">"
                     : std::string{}) +
          (rng() % 2 ? mutate(rng, "HDG KLM1 90") : random_bytes(rng, rng() % 40)) + "\n";
    }
    const ScenarioScript s = parse_scenario(text, "fuzz.scn");
    for (const std::string& e : s.errors) ASSERT_EQ(e.rfind("fuzz.scn:", 0), 0u) << e;
    for (std::size_t k = 1; k < s.entries.size(); ++k) {
      ASSERT_LE(s.entries[k - 1].time_s, s.entries[k].time_s);
    }
  }
}

}  // namespace
}  // namespace tgf::server
