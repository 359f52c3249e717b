// The command table: complete, consistent, and the source of HELP and docs/commands.md.
#include "server/command_spec.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "server/command_parser.h"

namespace tgf::server {
namespace {

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

TEST(CommandSpec, EveryVerbHasHelpUsageAndExample) {
  ASSERT_GE(command_table().size(), 25u);
  for (const CommandSpec& c : command_table()) {
    SCOPED_TRACE(std::string(c.verb));
    EXPECT_FALSE(c.group.empty());
    EXPECT_GE(c.help.size(), 20u);
    EXPECT_EQ(c.help.back(), '.');
    EXPECT_EQ(c.help.find('\n'), std::string_view::npos);
    EXPECT_NE(c.make, nullptr);
    // The handler the scope calls is there, and only that one.
    EXPECT_EQ(c.simulation != nullptr, c.scope == Scope::simulation);
    EXPECT_EQ(c.session != nullptr, c.scope == Scope::session);
    EXPECT_EQ(c.make().index(), c.alternative);
    EXPECT_EQ(&spec_of(c.make()), &c);
    bool optional_seen = false;
    for (std::size_t i = 0; i < c.args.size(); ++i) {
      EXPECT_FALSE(optional_seen && !c.args[i].optional) << "optional arguments must be trailing";
      optional_seen = optional_seen || c.args[i].optional;
      EXPECT_TRUE(!c.args[i].repeats || i + 1 == c.args.size()) << "only the last may repeat";
      EXPECT_NE(to_string(c.args[i].type), "?");
      EXPECT_NE(c.args[i].assign, nullptr);
    }
  }
}

// The session verbs are the ones a control session answers itself; the rest go to the
// simulation.
TEST(CommandSpec, ScopeSeparatesSessionVerbsFromSimulationVerbs) {
  std::set<std::string> session;
  for (const CommandSpec& c : command_table())
    if (c.scope == Scope::session) session.insert(std::string(c.verb));
  EXPECT_EQ(session, (std::set<std::string>{"AUTH", "FORMAT", "HELP", "QUIT"}));
  EXPECT_TRUE(is_session_command(Command{Authenticate{}}));
  EXPECT_FALSE(is_session_command(Command{SetRate{}}));
}

TEST(CommandSpec, NamesAndAliasesAreUniqueAndUpperCase) {
  std::set<std::string> seen;
  for (const CommandSpec& c : command_table()) {
    std::vector<std::string_view> names(c.aliases.begin(), c.aliases.end());
    names.push_back(c.verb);
    // A verb's other forms (CRE on a runway) repeat its names; they differ in argument count.
    const CommandSpec* first = find_command(c.verb);
    if (first != &c) {
      ASSERT_NE(first, nullptr);
      EXPECT_TRUE(c.max_args() < first->min_args() || c.min_args() > first->max_args())
          << c.usage() << " overlaps " << first->usage();
      EXPECT_EQ(find_command_form(c.verb, c.min_args()), &c);
      continue;
    }
    for (std::string_view n : names) {
      EXPECT_TRUE(seen.insert(std::string(n)).second) << "duplicate name " << n;
      for (char ch : n) EXPECT_FALSE(ch >= 'a' && ch <= 'z') << n;
      EXPECT_EQ(find_command(n), &c);
    }
  }
  EXPECT_EQ(find_command("dct"), find_command("DIRECT"));
  EXPECT_EQ(find_command("NOSUCH"), nullptr);
}

// The usage line, read back with its own small grammar ([x] optional, x... repeats), names the
// declared arguments in order, so the text users read cannot drift from what the parser does.
TEST(CommandSpec, EveryUsageLineParsesToTheDeclaredArguments) {
  for (const CommandSpec& c : command_table()) {
    SCOPED_TRACE(std::string(c.usage()));
    const std::vector<std::string> w = words(c.usage());
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w[0], c.verb);
    ASSERT_EQ(w.size() - 1, c.args.size());
    for (std::size_t i = 0; i < c.args.size(); ++i) {
      std::string name = w[i + 1];
      const bool optional = name.size() > 2 && name.front() == '[' && name.back() == ']';
      if (optional) name = name.substr(1, name.size() - 2);
      const bool repeats = name.size() > 3 && name.ends_with("...");
      if (repeats) name.resize(name.size() - 3);
      EXPECT_EQ(name, c.args[i].name);
      EXPECT_EQ(optional, c.args[i].optional);
      EXPECT_EQ(repeats, c.args[i].repeats);
    }
  }
}

TEST(CommandSpec, EveryExampleParsesToItsOwnVerb) {
  for (const CommandSpec& c : command_table()) {
    SCOPED_TRACE(std::string(c.example));
    const auto w = words(c.example);
    EXPECT_EQ(find_command_form(w.at(0), w.size() - 1), &c);
    const ParseResult r = parse_command(c.example);
    EXPECT_TRUE(std::holds_alternative<Command>(r))
        << (std::holds_alternative<ParseError>(r) ? std::get<ParseError>(r).message : "");
  }
}

TEST(CommandSpec, HelpListsEveryVerbAndExplainsOne) {
  const Reply all = help_reply("");
  ASSERT_TRUE(all.ok);
  for (const CommandSpec& c : command_table()) {
    EXPECT_NE(all.message.find(fmt::format(" {} ", c.verb)), std::string::npos) << c.verb;
  }
  const Reply alt = help_reply("dct");
  ASSERT_TRUE(alt.ok);
  EXPECT_EQ(alt.message.rfind("DIRECT callsign wpt (aliases DCT, DIRTO) -- ", 0), 0u)
      << alt.message;
  EXPECT_EQ(alt.data.at("usage"), "DIRECT callsign wpt");
  const Reply none = help_reply("FLY");
  EXPECT_FALSE(none.ok);
  EXPECT_EQ(none.code, ErrorCode::unknown_verb);
}

// docs/commands.md is generated; on a mismatch the fresh text is written next to the build so
// it can be copied over: cp build/commands.md.generated docs/commands.md
TEST(CommandSpec, CheckedInDocsEqualTheGeneratedText) {
  const std::string path = std::string(TGF_SOURCE_DIR) + "/docs/commands.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "missing " << path;
  std::stringstream checked_in;
  checked_in << in.rdbuf();
  const std::string generated = commands_markdown();
  if (checked_in.str() != generated) {
    const std::string fresh = std::string(TGF_BIN_DIR) + "/../commands.md.generated";
    std::ofstream(fresh, std::ios::binary) << generated;
    FAIL() << path << " is stale; regenerate it: cp " << fresh << " " << path;
  }
  for (const CommandSpec& c : command_table()) {
    EXPECT_NE(generated.find(fmt::format("### {}\n", c.verb)), std::string::npos);
  }
}

}  // namespace
}  // namespace tgf::server
