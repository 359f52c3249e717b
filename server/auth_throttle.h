#pragma once
/// AuthThrottle: exponential back-off of AUTH attempts per client address (issue 13 item 7:
/// 5,292 guesses a second were possible). An address with no failure is judged at once; after
/// n failures in a row each further attempt from it, on any connection, is judged no sooner than
/// base x 2^(n-1) (capped) after the previous one, so opening many connections does not help.
/// A success forgets the address. At most max_addresses are remembered; beyond it the one whose
/// back-off ends first is forgotten. Thread-safe (the control server's I/O threads share one);
/// no clock of its own (callers pass `now`). Tested in tests/server/auth_throttle_test.cpp.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace tgf::server {

/// [PROPOSED] back-off after the first failure, its cap and the addresses remembered: 100 ms
/// doubling to 30 s means 10 guesses in the first 51 s and then 2 a minute (OpenSSH's
/// PerSourcePenalties start at a few seconds for a bad login; a shared-token server is never
/// asked more than once a second by a pilot who typed it right).
struct AuthThrottleConfig {
  std::chrono::milliseconds base{100};
  std::chrono::milliseconds max{30'000};
  std::size_t max_addresses = 4096;
};

class AuthThrottle {
 public:
  using Clock = std::chrono::steady_clock;

  explicit AuthThrottle(AuthThrottleConfig config = {}) : config_(config) {}

  /// When an attempt from `address` arriving at `now` may be judged (now, or later while the
  /// address is backing off); reserves that instant, so the next attempt waits one more step.
  Clock::time_point admit(const std::string& address, Clock::time_point now);
  /// A failed attempt judged at `now`: the failures in a row from `address` so far.
  std::uint32_t failure(const std::string& address, Clock::time_point now);
  /// A successful attempt: the address is forgotten.
  void success(const std::string& address);
  /// The back-off after `failures` failures in a row (0 for none).
  std::chrono::milliseconds backoff(std::uint32_t failures) const;

  std::uint64_t total_failures() const;
  std::size_t addresses() const;

 private:
  struct Entry {
    std::uint32_t failures = 0;
    Clock::time_point next{};  ///< no attempt judged before this
  };
  Entry& entry(const std::string& address);  // mutex_ held

  const AuthThrottleConfig config_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;  ///< guarded by mutex_
  std::uint64_t total_failures_ = 0;      ///< guarded by mutex_
};

}  // namespace tgf::server
