#pragma once
/// OutputErrorLog: how a failing output (the --trace CSV, the --record pcap) is reported. The
/// first write error is logged at once as a warning; later ones at most once a minute
/// [PROPOSED: nginx and BIND rate-limit repeated errors the same way], each line with the
/// totals so far; the counts themselves are in STATUS. Never throws.

#include <chrono>
#include <cstdint>
#include <string>

namespace tgf::server {

class OutputErrorLog {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::seconds kInterval{60};

  /// `what` names the output in the log ("--trace run.csv"); `unit` what is lost ("rows").
  OutputErrorLog(std::string what, std::string unit);

  /// The output's totals now; logs when the error count grew and the interval has passed (or
  /// at the first error). Returns whether it logged.
  bool update(std::uint64_t errors, std::uint64_t lost, int last_errno, Clock::time_point now);
  /// At the end of a run: one last line if errors were not reported yet.
  void final_report(std::uint64_t errors, std::uint64_t lost, int last_errno);

 private:
  void log(std::uint64_t errors, std::uint64_t lost, int last_errno) const;

  std::string what_, unit_;
  std::uint64_t reported_ = 0;
  Clock::time_point last_log_{};
};

}  // namespace tgf::server
