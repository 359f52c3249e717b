#pragma once
/// The shared clock of a multi-process exercise (`--start-at`, docs/multi-host.md): every
/// tgf-server of the exercise is given the same wall time for simulated t = 0, so tick k of each
/// is due at start_at + k * dt / speed on hosts whose clocks are synchronised (NTP/PTP), and their
/// timestamps and timed scenario commands agree within a tick. Simulation::run() waits for it,
/// or, started later (a restart after a failure), catches up from t = 0 in fast time without
/// publishing before it joins the schedule. Tested in tests/multihost/shared_clock_test.cpp.

#include <chrono>
#include <string>
#include <string_view>

namespace tgf::server {

/// Parses "2026-12-12T14:00:00Z" (UTC, optional fraction ".250") or Unix seconds ("1797084000",
/// "1797084000.5"); false with `why` when it is neither.
bool parse_start_at(std::string_view text, std::chrono::system_clock::time_point& out,
                    std::string& why);
/// "2026-12-12T14:00:00.000Z"
std::string utc_text(std::chrono::system_clock::time_point t);

}  // namespace tgf::server
