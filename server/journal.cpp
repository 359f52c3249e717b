#include "server/journal.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/reply.h"

namespace tgf::server {
namespace {

constexpr std::string_view kMagic = "tgf-journal";

/// The first space-separated word of `rest`, and `rest` moved past it and its space.
std::string_view word(std::string_view& rest) {
  const auto sp = rest.find(' ');
  const std::string_view w = rest.substr(0, sp);
  rest = sp == std::string_view::npos ? std::string_view() : rest.substr(sp + 1);
  return w;
}

template <class Int>
bool to_int(std::string_view s, Int& out) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

bool known_reply(std::string_view r) {
  if (r == "OK") return true;
  for (int c = 0; c <= static_cast<int>(ErrorCode::internal); ++c)
    if (to_string(static_cast<ErrorCode>(c)) == r) return true;
  return false;
}

bool valid_key(std::string_view k) {
  if (k.empty()) return false;
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-'))
      return false;
  return true;
}

class Parser {
 public:
  explicit Parser(const std::string& name) { journal_.name = name; }

  void line(std::string_view text, std::size_t n) {
    line_ = n;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (text.empty() || text.front() == '#') return;
    std::string_view rest = text;
    const std::string_view kind = word(rest);
    if (!seen_magic_) {
      if (kind != kMagic)
        fail(fmt::format("not a tgf journal: the first line must be '{} {}'", kMagic,
                         kJournalVersion));
      int version = 0;
      if (!to_int(rest, version)) fail(fmt::format("'{}': the version is not a number", rest));
      if (version != kJournalVersion)
        fail(fmt::format("journal format version {} is not supported (this tgf-server reads {})",
                         version, kJournalVersion));
      seen_magic_ = true;
      return;
    }
    if (journal_.end) fail("nothing may follow the 'end' record");
    if (kind == "setting") return setting(rest);
    if (kind == "input") return input(rest);
    if (kind == "clock") return clock(rest);
    if (kind == "cmd") return command(rest);
    if (kind == "dis") return dis(rest);
    if (kind == "time") return time(rest);
    if (kind == "end") return end(rest);
    fail(fmt::format("unknown record '{}' (setting, input, clock, cmd, dis, time or end)", kind));
  }

  Journal finish() {
    if (!seen_magic_) fail("empty journal: no 'tgf-journal' line");
    if (!seen_clock_) fail("no 'clock paced|fast' line");
    return std::move(journal_);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(line_ ? fmt::format("{}:{}: {}", journal_.name, line_, why)
                      : fmt::format("{}: {}", journal_.name, why));
  }
  void header_only(std::string_view kind) const {
    if (!journal_.records.empty())
      fail(fmt::format("'{}' after the first record: header lines come first", kind));
  }
  std::uint64_t tick(std::string_view s) {
    std::uint64_t t = 0;
    if (!to_int(s, t)) fail(fmt::format("tick '{}' is not a whole number", s));
    if (t < last_tick_)
      fail(fmt::format("tick {} is before the previous record's tick {}", t, last_tick_));
    last_tick_ = t;
    return t;
  }
  void begin_record() {
    if (!seen_clock_) fail("a record before the 'clock' line");
  }

  void setting(std::string_view rest) {
    header_only("setting");
    const std::string_view key = word(rest);
    if (!valid_key(key)) fail(fmt::format("setting key '{}' is not a setting name", key));
    for (const auto& s : journal_.header.settings)
      if (s.key == key) fail(fmt::format("setting '{}' given twice (line {})", key, s.line));
    journal_.header.settings.push_back({std::string(key), std::string(rest), line_});
  }
  void input(std::string_view rest) {
    header_only("input");
    const std::string_view role = word(rest), fp = word(rest);
    if (!valid_key(role)) fail(fmt::format("input role '{}' is not a name", role));
    if (fp != "none" && fp.rfind("fnv1a64:", 0) != 0)
      fail(fmt::format("input '{}': fingerprint '{}' is not 'none' or 'fnv1a64:...'", role, fp));
    journal_.header.inputs.push_back(
        {std::string(role), std::string(fp), std::string(rest), line_});
  }
  void clock(std::string_view rest) {
    header_only("clock");
    if (seen_clock_) fail("a second 'clock' line");
    if (rest == "paced")
      journal_.header.clock = JournalClock::paced;
    else if (rest == "fast")
      journal_.header.clock = JournalClock::fast;
    else
      fail(fmt::format("clock '{}' is not paced or fast", rest));
    seen_clock_ = true;
  }
  void command(std::string_view rest) {
    begin_record();
    JournalRecord r;
    r.line = line_;
    r.tick = tick(word(rest));
    r.source = word(rest);
    if (r.source != "scenario" && r.source != "control" && r.source != "api")
      fail(fmt::format("source '{}' is not scenario, control or api", r.source));
    r.reply = word(rest);
    if (!known_reply(r.reply)) fail(fmt::format("reply '{}' is not OK or an error code", r.reply));
    r.text = rest;
    auto parsed = parse_command(rest);
    if (const auto* e = std::get_if<ParseError>(&parsed))
      fail(fmt::format("command '{}': {} {}", rest, to_string(e->code), e->message));
    r.command = std::get<Command>(std::move(parsed));
    if (spec_of(r.command).scope != Scope::simulation)
      fail(
          fmt::format("'{}' is a session command; a journal holds only what the simulation "
                      "applied",
                      spec_of(r.command).verb));
    journal_.records.push_back(std::move(r));
  }
  void dis(std::string_view rest) {
    begin_record();
    JournalRecord r;
    r.line = line_;
    r.tick = tick(word(rest));
    if (rest == "freeze")
      r.kind = JournalRecord::Kind::dis_freeze;
    else if (rest == "resume")
      r.kind = JournalRecord::Kind::dis_resume;
    else
      fail(fmt::format("dis '{}' is not freeze or resume", rest));
    journal_.records.push_back(std::move(r));
  }
  void time(std::string_view rest) {
    begin_record();
    if (journal_.header.clock != JournalClock::paced)
      fail("a 'time' record in a journal whose clock is fast");
    JournalRecord r;
    r.kind = JournalRecord::Kind::time;
    r.line = line_;
    r.tick = tick(word(rest));
    const std::string_view offset = word(rest), step = rest;
    if (!to_int(offset, r.offset_ns)) fail(fmt::format("offset '{}' is not in ns", offset));
    if (!to_int(step, r.step_ns) || r.step_ns <= 0)
      fail(fmt::format("step '{}' is not a positive number of ns", step));
    journal_.records.push_back(std::move(r));
  }
  void end(std::string_view rest) {
    begin_record();
    JournalEnd e;
    e.line = line_;
    e.tick = tick(word(rest));
    constexpr std::string_view kDigest = "state_digest=";
    const std::string_view d = rest.rfind(kDigest, 0) == 0 ? rest.substr(kDigest.size()) : "";
    const auto [p, ec] = std::from_chars(d.data(), d.data() + d.size(), e.digest, 16);
    if (d.size() != 16 || ec != std::errc() || p != d.data() + d.size())
      fail(fmt::format("'{}' is not state_digest=<16 hex digits>", rest));
    journal_.end = e;
  }

  Journal journal_;
  std::size_t line_ = 0;
  bool seen_magic_ = false, seen_clock_ = false;
  std::uint64_t last_tick_ = 0;
};

}  // namespace

Journal parse_journal(std::string_view text, const std::string& name) {
  Parser p(name);
  std::size_t n = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    p.line(text.substr(0, nl), ++n);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
  }
  return p.finish();
}

Journal read_journal(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open the journal");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path.string() + ": read error");
  return parse_journal(text.str(), path.string());
}

std::string journal_header_text(const JournalHeader& h) {
  std::string out = fmt::format("{} {}\n# tgf-server journal; docs/reproducing-incidents.md\n",
                                kMagic, kJournalVersion);
  for (const auto& s : h.settings) out += fmt::format("setting {} {}\n", s.key, s.value);
  for (const auto& i : h.inputs)
    out += fmt::format("input {} {} {}\n", i.role, i.fingerprint, i.path);
  out += fmt::format("clock {}\n", h.clock == JournalClock::paced ? "paced" : "fast");
  return out;
}

std::string journal_command_line(std::uint64_t tick, std::string_view source,
                                 std::string_view reply, std::string_view command_text) {
  return fmt::format("cmd {} {} {} {}\n", tick, source, reply, command_text);
}

std::string journal_dis_line(std::uint64_t tick, bool freeze) {
  return fmt::format("dis {} {}\n", tick, freeze ? "freeze" : "resume");
}

std::string journal_time_line(std::uint64_t tick, std::int64_t offset_ns, std::int64_t step_ns) {
  return fmt::format("time {} {} {}\n", tick, offset_ns, step_ns);
}

std::string journal_end_line(std::uint64_t tick, std::uint64_t digest) {
  return fmt::format("end {} state_digest={:016x}\n", tick, digest);
}

}  // namespace tgf::server
