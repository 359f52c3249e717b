#include "server/output_error_log.h"

#include <spdlog/spdlog.h>

#include <cstring>

namespace tgf::server {

OutputErrorLog::OutputErrorLog(std::string what, std::string unit)
    : what_(std::move(what)), unit_(std::move(unit)) {}

void OutputErrorLog::log(std::uint64_t errors, std::uint64_t lost, int last_errno) const {
  spdlog::warn("{}: write failed: {} ({} write error{}, {} {} lost so far; the file ends at its "
               "last whole record)",
               what_, last_errno ? std::strerror(last_errno) : "unknown error", errors,
               errors == 1 ? "" : "s", lost, unit_);
}

bool OutputErrorLog::update(std::uint64_t errors, std::uint64_t lost, int last_errno,
                            Clock::time_point now) {
  if (errors <= reported_) return false;
  if (reported_ > 0 && now - last_log_ < kInterval) return false;
  log(errors, lost, last_errno);
  reported_ = errors;
  last_log_ = now;
  return true;
}

void OutputErrorLog::final_report(std::uint64_t errors, std::uint64_t lost, int last_errno) {
  if (errors <= reported_) return;
  log(errors, lost, last_errno);
  reported_ = errors;
}

}  // namespace tgf::server
