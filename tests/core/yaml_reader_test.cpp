// The YAML helper every loader uses: one error format "file:line:column: key: message
// (allowed: ...)", duplicate keys refused, one boolean spelling set, ranges named.
#include "core/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"

namespace tgf::yaml {
namespace {

using ::testing::HasSubstr;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(YamlReader, ErrorNamesFileLineColumnKeyAndTheAllowedKeys) {
  const Field root = parse("a: 1\nsection:\n  speed: 2\n  sped: 3\n", "f.yaml");
  EXPECT_EQ(error_of([&] { root["section"].allow_keys({"speed", "dt"}); }),
            "f.yaml:4:3: section.sped: unknown key (allowed: speed, dt)");
  EXPECT_EQ(error_of([&] { root.allow_keys({"section"}); }),
            "f.yaml:1:1: a: unknown key (allowed: section)");
}

TEST(YamlReader, DuplicateKeysAreRefusedAtEveryLevel) {
  EXPECT_EQ(error_of([] { parse("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3:1: a: duplicate key");
  EXPECT_EQ(error_of([] { parse("s:\n  - {x: 1, x: 2}\n", "d.yaml"); }),
            "d.yaml:2:12: s[0].x: duplicate key");
  // The same key in two different mappings is fine.
  EXPECT_NO_THROW(parse("a: {x: 1}\nb: {x: 1}\n", "d.yaml"));
}

TEST(YamlReader, BooleansAcceptOneSetOfSpellingsInAnyCase) {
  for (const char* t : {"true", "True", "YES", "yes", "on", "On"})
    EXPECT_EQ(parse_bool(t), true) << t;
  for (const char* t : {"false", "FALSE", "no", "No", "off", "OFF"})
    EXPECT_EQ(parse_bool(t), false) << t;
  for (const char* t : {"1", "0", "y", "n", "", "truth", "enabled"})
    EXPECT_FALSE(parse_bool(t)) << t;
  const Field root = parse("x: maybe\n", "b.yaml");
  EXPECT_EQ(error_of([&] { root["x"].boolean(); }),
            "b.yaml:1:4: x: 'maybe' is not a boolean (allowed: true, false, yes, no, on, off)");
}

TEST(YamlReader, NumbersAreFiniteDecimalsAndRangesAreNamed) {
  EXPECT_EQ(parse_number("-1.5"), -1.5);
  EXPECT_EQ(parse_number("+2"), 2.0);
  EXPECT_EQ(parse_number("3e2"), 300.0);
  for (const char* t : {"", "+", "+-1", "1.5kt", "0x10", "inf", "nan", " 1", "1,5"})
    EXPECT_FALSE(parse_number(t)) << t;
  const Field root = parse("v: 3500\nw: fast\nz: 0\n", "n.yaml");
  EXPECT_EQ(root["v"].number(0, 1e4), 3500.0);
  EXPECT_EQ(error_of([&] { root["v"].number(50, 450, "kt"); }),
            "n.yaml:1:4: v: 3500 is outside [50, 450] kt");
  EXPECT_EQ(error_of([&] { root["w"].number(0, 1); }), "n.yaml:2:4: w: 'fast' is not a number");
  EXPECT_THAT(error_of([&] { root["z"].number(0.01, 1000); }),
              HasSubstr("z: 0 is outside [0.01, 1000]"));
  EXPECT_EQ(root["z"].number(0, 1), 0.0);  // bounds are inclusive
}

TEST(YamlReader, IntegersHaveNoFraction) {
  EXPECT_EQ(parse_integer("+7"), 7);
  EXPECT_EQ(parse_integer("-3"), -3);
  for (const char* t : {"1.0", "1e3", "", "99999999999999999999"})
    EXPECT_FALSE(parse_integer(t)) << t;
  const Field root = parse("n: 9\nm: 2.5\n", "i.yaml");
  EXPECT_EQ(error_of([&] { root["n"].integer(1, 8); }), "i.yaml:1:4: n: 9 is outside [1, 8]");
  EXPECT_EQ(error_of([&] { root["m"].integer(1, 8); }), "i.yaml:2:4: m: '2.5' is not an integer");
}

TEST(YamlReader, MissingValuesAndKindsArePlacedAtTheParent) {
  const Field root = parse("top:\n  a: ~\n  l: [1, 2]\n", "m.yaml");
  EXPECT_EQ(error_of([&] { root["top"]["b"].text(); }), "m.yaml:2:3: top.b: missing");
  EXPECT_EQ(error_of([&] { root["top"]["a"].text(); }), "m.yaml:2:6: top.a: missing value");
  EXPECT_EQ(error_of([&] { root["top"]["l"].text(); }),
            "m.yaml:3:6: top.l: expected a single value");
  EXPECT_EQ(error_of([&] { root["top"].items(); }), "m.yaml:2:3: top: expected a list");
  EXPECT_EQ(error_of([&] { root["top"]["l"].allow_keys({"x"}); }),
            "m.yaml:3:6: top.l: expected a mapping");
  EXPECT_EQ(error_of([&] { root["top"].exact_keys({"a", "l", "c"}); }),
            "m.yaml:2:3: top.c: missing");
  const auto items = root["top"]["l"].items();
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[1].path(), "top.l[1]");
  EXPECT_EQ(items[1].integer(0, 5), 2);
}

TEST(YamlReader, ChoicesListTheAllowedNames) {
  enum class Wake { light, heavy };
  constexpr EnumNames<Wake, 2> names{{{{Wake::light, "light"}, {Wake::heavy, "heavy"}}}};
  const Field root = parse("wake: heavy\nbad: enormous\n", "c.yaml");
  EXPECT_EQ(root["wake"].choice(names), Wake::heavy);
  EXPECT_EQ(error_of([&] { root["bad"].choice(names); }),
            "c.yaml:2:6: bad: 'enormous' is not allowed (allowed: light, heavy)");
}

TEST(YamlReader, SyntaxErrorsNameTheFileLineAndColumn) {
  EXPECT_THAT(error_of([] { parse("a: [\n", "s.yaml"); }),
              HasSubstr("s.yaml:2:1: YAML syntax error"));
  EXPECT_THAT(error_of([] { parse("a: b: c\n", "s.yaml"); }), HasSubstr("s.yaml:1:"));
}

TEST(YamlReader, EmptyDocumentsAndRangeTexts) {
  EXPECT_FALSE(parse("", "e.yaml").present());
  EXPECT_FALSE(parse("# only a comment\n", "e.yaml").present());
  EXPECT_EQ(range_text(0, std::numeric_limits<double>::infinity(), "s"), "at least 0 s");
  EXPECT_EQ(range_text(0.01, 1000), "[0.01, 1000]");
}

TEST(YamlReader, ASecondDocumentIsRefused) {
  // yaml-cpp's Load kept the first document and silently dropped the rest (issue 13).
  EXPECT_EQ(error_of([] { parse("a: 1\n---\na: 2\n", "m.yaml"); }),
            "m.yaml:3:1: a second YAML document ('---'): a file holds one document");
  EXPECT_THAT(error_of([] { parse("a: 1\n---\n", "m.yaml"); }),
              HasSubstr("a second YAML document"));
  // One document introduced by '---' (and ended by '...') is one document.
  EXPECT_EQ(parse("---\na: 1\n...\n", "m.yaml")["a"].integer(0, 5), 1);
}

TEST(YamlReader, QuotedValuesAreEscapedAndCut) {
  // Raw binary and whole 1 MB fields were echoed into messages (issue 13).
  const std::string big = "n: " + std::string(1 << 20, '7') + "x\n";
  const std::string msg = error_of([&] { parse(big, "b.yaml")["n"].number(0, 1); });
  EXPECT_LT(msg.size(), 200u) << msg.size();
  EXPECT_THAT(msg, HasSubstr("b.yaml:1:4: n: '7777"));
  EXPECT_THAT(msg, HasSubstr("... (1048577 bytes)' is not a number"));
  const Field root = parse("flag: \"on\\x01\\u00e9\"\n", "b.yaml");
  EXPECT_EQ(error_of([&] { root["flag"].boolean(); }),
            "b.yaml:1:7: flag: 'on\\x01\\xc3\\xa9' is not a boolean (allowed: true, false, yes, "
            "no, on, off)");
}

}  // namespace
}  // namespace tgf::yaml
