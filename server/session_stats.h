#pragma once
/// SessionStats: what the control server tells STATUS about its sessions (issue 13 item 2).
/// Written by the control server's I/O threads, read by the simulation thread's STATUS: relaxed
/// atomics, each counter alone (STATUS shows a near-instant picture, not a transaction).

#include <atomic>
#include <cstdint>

namespace tgf::server {

struct SessionStats {
  std::atomic<std::uint64_t> open{0};            ///< sessions open now (refused ones excluded)
  std::atomic<std::uint64_t> max_sessions{0};    ///< the configured limit
  std::atomic<std::uint64_t> accepted{0};        ///< sessions served since start
  std::atomic<std::uint64_t> refused_busy{0};    ///< clients turned away: every slot taken
  std::atomic<std::uint64_t> closed_idle{0};     ///< closed by the idle timeout
  std::atomic<std::uint64_t> closed_write{0};    ///< closed by the write deadline
  std::atomic<std::uint64_t> auth_failures{0};   ///< wrong tokens and AUTH timeouts
};

}  // namespace tgf::server
