#pragma once
/// The command journal of a tgf-server run (`--journal FILE`) and its reader
/// (`--replay-journal FILE`): everything needed to run it again tick for tick (issue 14 item 3;
/// docs/reproducing-incidents.md has the user's side).
///
/// Text, one record a line, `#` comments and blank lines ignored. Format version 1:
///
///   tgf-journal 1                          first line: the format and its version
///   setting <key> <value>                  every setting that affects the state or the DIS
///                                          output (key: the YAML path, else the flag name)
///   input <role> <fingerprint> <path>      scenario, fleet, navdata, bada, dis_entity_types,
///                                          type_standins: content identity (file_fingerprint.h)
///   clock paced|fast                       where the run's DIS time came from: the wall clock
///                                          (paced) or the simulated time (fast)
///   cmd <tick> <source> <reply> <command>  a command applied before the step of tick <tick>
///                                          (0 = the first tick; the scenario's t = 0 lines are
///                                          tick 0), source scenario|control|api, reply OK or
///                                          the error code it got, the command as to_text
///   dis <tick> freeze|resume               a DIS Stop/Freeze or Start/Resume that took effect
///   time <tick> <offset_ns> <step_ns>      paced runs: tick <tick> had DIS time <offset_ns>
///                                          after the run's start; each later tick <step_ns>
///                                          more, until the next time record
///   end <tick> state_digest=<16 hex>       the clean stop: ticks run and state_digest.h
///
/// Records are in the order they took effect (ticks never decrease); the header lines come
/// before the first record and `end`, when there, is the last line. A run that did not stop
/// cleanly has no `end`. read_journal() refuses a bad line with "FILE:LINE: why" and changes
/// nothing. Tested in tests/server/journal_test.cpp and tests/integration/journal_test.cpp.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/command.h"

namespace tgf::server {

inline constexpr int kJournalVersion = 1;

enum class JournalClock : std::uint8_t { paced, fast };

struct JournalSetting {
  std::string key, value;
  std::size_t line = 0;  ///< in the journal read (0: not read from a file)
};

struct JournalInput {
  std::string role, fingerprint, path;
  std::size_t line = 0;
};

/// What a run records before its first record: what the replay must load the same.
struct JournalHeader {
  std::vector<JournalSetting> settings;
  std::vector<JournalInput> inputs;
  JournalClock clock = JournalClock::fast;
};

struct JournalRecord {
  enum class Kind : std::uint8_t { command, dis_freeze, dis_resume, time };
  Kind kind = Kind::command;
  std::uint64_t tick = 0;
  std::size_t line = 0;
  // command
  std::string source, reply, text;
  Command command;
  // time
  std::int64_t offset_ns = 0, step_ns = 0;
};

struct JournalEnd {
  std::uint64_t tick = 0;
  std::uint64_t digest = 0;
  std::size_t line = 0;
};

struct Journal {
  std::string name;  ///< the file, as messages name it
  JournalHeader header;
  std::vector<JournalRecord> records;
  std::optional<JournalEnd> end;
};

/// Parses a journal's text; `name` prefixes every message ("name:LINE: why", tgf::Error).
Journal parse_journal(std::string_view text, const std::string& name);
/// Reads and parses a journal file (tgf::Error: cannot be read, or parse_journal's).
Journal read_journal(const std::filesystem::path& path);

/// The record lines, exactly as the writer (journal_writer.h) and the reader agree on them.
std::string journal_header_text(const JournalHeader& header);
std::string journal_command_line(std::uint64_t tick, std::string_view source,
                                 std::string_view reply, std::string_view command_text);
std::string journal_dis_line(std::uint64_t tick, bool freeze);
std::string journal_time_line(std::uint64_t tick, std::int64_t offset_ns, std::int64_t step_ns);
std::string journal_end_line(std::uint64_t tick, std::uint64_t digest);

}  // namespace tgf::server
