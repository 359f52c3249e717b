#pragma once
/// Partition: which share of a scenario's traffic this tgf-server flies when several processes
/// fly one DIS exercise together (`--partition K/N`, docs/multi-host.md).
///
/// Every process loads the same scenario and keeps the aircraft whose callsign falls in its
/// share: partition_of(callsign, N) = 1 + FNV-1a-64(callsign) mod N, on the callsign's bytes as
/// typed (callsigns are upper case on every path in). The rule is stable (no process state,
/// no random seed, the same on every host and build), so N processes started with the same
/// files fly exactly the aircraft one process would, each with its own per-callsign random
/// streams (nav_random.h), and a router (tools/router/) can find a callsign's owner alone.
/// Tested in tests/multihost/partition_test.cpp.

#include <cstdint>
#include <string>
#include <string_view>

#include "server/command.h"

namespace tgf::server {

/// FNV-1a, 64 bits (offset basis 0xcbf29ce484222325, prime 0x100000001b3; Fowler, Noll, Vo).
std::uint64_t callsign_hash(std::string_view callsign);
/// The partition (1..count) that owns `callsign`; 1 when count <= 1.
unsigned partition_of(std::string_view callsign, unsigned count);

struct Partition {
  unsigned index = 1;  ///< K, 1..count
  unsigned count = 1;  ///< N; 1: one process flies everything
  bool owns(std::string_view callsign) const {
    return count <= 1 || partition_of(callsign, count) == index;
  }
  /// "2/3"
  std::string text() const;
};

/// Parses "K/N" (1 <= K <= N <= kMaxPartitions); false with `why` when it is not one.
bool parse_partition(std::string_view text, Partition& out, std::string& why);
/// Sites are 16-bit and each partition takes one: far more than a test bed has hosts.
inline constexpr unsigned kMaxPartitions = 256;

/// The callsign a command acts on or creates (CRE, HDG, POS, ...); nullptr for the commands
/// that concern the whole simulation (WIND, DEFWPT, PAUSE, LIST, ...) and the session verbs.
const std::string* command_callsign(const Command& command);

}  // namespace tgf::server
