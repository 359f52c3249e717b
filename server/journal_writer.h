#pragma once
/// JournalWriter: writes a run's journal (journal.h) as it happens, on the simulation thread.
///
/// Every record is flushed as it is written, so a run that crashes or is killed leaves a
/// journal that replays up to its last record. Records are written only when something happens
/// (a command, a DIS freeze or resume, a paced tick whose DIS time is not the previous one plus
/// the step), so the steady tick writes nothing, and a time record allocates nothing. A write
/// error is logged once and the run goes on (the journal is then incomplete; the error says so).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "server/journal.h"

namespace tgf::server {

class JournalWriter {
 public:
  /// Creates (truncates) the file and writes the header; throws tgf::Error naming the file.
  JournalWriter(const std::filesystem::path& path, const JournalHeader& header);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  void command(std::uint64_t tick, std::string_view source, std::string_view reply,
               std::string_view command_text);
  void dis_control(std::uint64_t tick, bool freeze);
  /// A paced tick's DIS time: written only when it is not what the last time record predicts.
  void clock(std::uint64_t tick, std::int64_t offset_ns, std::int64_t step_ns) {
    if (have_time_ &&
        offset_ns == time_offset_ns_ + static_cast<std::int64_t>(tick - time_tick_) * time_step_ns_)
      return;
    write_time(tick, offset_ns, step_ns);
  }
  void end(std::uint64_t tick, std::uint64_t digest);

  const std::string& path() const { return path_; }

 private:
  void write_time(std::uint64_t tick, std::int64_t offset_ns, std::int64_t step_ns);
  void write(const char* line);

  std::string path_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
  bool have_time_ = false;
  std::uint64_t time_tick_ = 0;
  std::int64_t time_offset_ns_ = 0, time_step_ns_ = 0;
};

}  // namespace tgf::server
