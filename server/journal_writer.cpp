#include "server/journal_writer.h"

#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace tgf::server {

JournalWriter::JournalWriter(const std::filesystem::path& path, const JournalHeader& header)
    : path_(path.string()) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) throw Error(path_ + ": cannot create the journal: " + std::strerror(errno));
  write(journal_header_text(header).c_str());
  if (failed_) {
    std::fclose(file_);
    throw Error(path_ + ": cannot write the journal");
  }
}

JournalWriter::~JournalWriter() {
  if (file_) std::fclose(file_);
}

void JournalWriter::command(std::uint64_t tick, std::string_view source, std::string_view reply,
                            std::string_view command_text) {
  write(journal_command_line(tick, source, reply, command_text).c_str());
}

void JournalWriter::dis_control(std::uint64_t tick, bool freeze) {
  write(journal_dis_line(tick, freeze).c_str());
}

void JournalWriter::write_time(std::uint64_t tick, std::int64_t offset_ns, std::int64_t step_ns) {
  // On the tick's path (a re-anchored paced tick): formatted on the stack, no allocation.
  char line[96];
  std::snprintf(line, sizeof line, "time %llu %lld %lld\n", static_cast<unsigned long long>(tick),
                static_cast<long long>(offset_ns), static_cast<long long>(step_ns));
  write(line);
  have_time_ = true;
  time_tick_ = tick;
  time_offset_ns_ = offset_ns;
  time_step_ns_ = step_ns;
}

void JournalWriter::end(std::uint64_t tick, std::uint64_t digest) {
  write(journal_end_line(tick, digest).c_str());
}

void JournalWriter::write(const char* line) {
  if (failed_) return;
  if (std::fputs(line, file_) < 0 || std::fflush(file_) != 0) {
    failed_ = true;
    spdlog::error("journal {}: write failed ({}); it ends before this point", path_,
                  std::strerror(errno));
  }
}

}  // namespace tgf::server
