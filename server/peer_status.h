#pragma once
/// PeerStatus: what a restarted partition asks a running one (`--join HOST:PORT`,
/// docs/multi-host.md): its simulated time, pause and rate, by STATUS on its control socket.
/// The shared wall clock (--start-at) alone cannot tell a restarted process about a PAUSE or
/// RATE the exercise went through; the peer's own clock can. Blocking, with a deadline; used once
/// at start-up, before the run. Tested through the real server in tests/multihost/.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace tgf::server {

struct PeerStatus {
  double time_s = 0.0;  ///< the peer's simulated time when it answered
  bool paused = false;
  double rate = 1.0;
};

/// Connects to host:port, sends AUTH `token` (when not empty), FORMAT JSON and STATUS, and reads
/// the answer; nullopt with `why` when any step fails or `timeout` passes.
std::optional<PeerStatus> query_peer_status(const std::string& host, std::uint16_t port,
                                            const std::string& token,
                                            std::chrono::milliseconds timeout, std::string& why);

}  // namespace tgf::server
