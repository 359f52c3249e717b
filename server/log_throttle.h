#pragma once
/// LogThrottle: lets at most one log line through per period and counts those held back, so a
/// flood of events (DIS freeze/resume requests, bad datagrams, failed AUTHs) cannot flood the
/// log (issue 13 item 7: 20,000 freeze/resume datagrams once logged 812 lines in 1.2 s). The
/// caller names the held-back count in the next line it logs. No allocation, no clock of its
/// own (the caller passes `now`). Tested in tests/server/log_throttle_test.cpp.

#include <chrono>
#include <cstdint>

namespace tgf::server {

class LogThrottle {
 public:
  using Clock = std::chrono::steady_clock;

  explicit LogThrottle(Clock::duration period) : period_(period) {}

  /// True when a line may be logged at `now`; then `held_back` is how many were refused since
  /// the last line let through (and the count restarts). False counts one more held back.
  bool allow(Clock::time_point now, std::uint64_t& held_back) {
    if (seen_ && now - last_ < period_) {
      ++held_back_;
      return false;
    }
    seen_ = true;
    last_ = now;
    held_back = held_back_;
    held_back_ = 0;
    return true;
  }

 private:
  Clock::duration period_;
  Clock::time_point last_{};
  bool seen_ = false;
  std::uint64_t held_back_ = 0;
};

}  // namespace tgf::server
