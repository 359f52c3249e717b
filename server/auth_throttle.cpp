#include "server/auth_throttle.h"

#include <algorithm>

namespace tgf::server {

std::chrono::milliseconds AuthThrottle::backoff(std::uint32_t failures) const {
  if (failures == 0) return std::chrono::milliseconds(0);
  auto d = config_.base;
  for (std::uint32_t i = 1; i < failures && d < config_.max; ++i) d *= 2;
  return std::min(d, config_.max);
}

AuthThrottle::Entry& AuthThrottle::entry(const std::string& address) {
  auto it = entries_.find(address);
  if (it != entries_.end()) return it->second;
  if (entries_.size() >= config_.max_addresses && !entries_.empty()) {
    auto oldest = std::min_element(entries_.begin(), entries_.end(), [](const auto& a,
                                                                        const auto& b) {
      return a.second.next < b.second.next;
    });
    entries_.erase(oldest);
  }
  return entries_[address];
}

AuthThrottle::Clock::time_point AuthThrottle::admit(const std::string& address,
                                                    Clock::time_point now) {
  std::lock_guard lock(mutex_);
  auto it = entries_.find(address);
  if (it == entries_.end() || it->second.failures == 0) return now;
  Entry& e = it->second;
  const Clock::time_point at = std::max(now, e.next);
  e.next = at + backoff(e.failures);
  return at;
}

std::uint32_t AuthThrottle::failure(const std::string& address, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  ++total_failures_;
  Entry& e = entry(address);
  if (e.failures < 64) ++e.failures;
  e.next = std::max(e.next, now + backoff(e.failures));
  return e.failures;
}

void AuthThrottle::success(const std::string& address) {
  std::lock_guard lock(mutex_);
  entries_.erase(address);
}

std::uint64_t AuthThrottle::total_failures() const {
  std::lock_guard lock(mutex_);
  return total_failures_;
}

std::size_t AuthThrottle::addresses() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

}  // namespace tgf::server
