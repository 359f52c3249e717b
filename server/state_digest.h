#pragma once
/// state_digest: FNV-1a over the bits of every flight's dynamic state, in traffic order.
///
/// The one fingerprint of "the same run": tgf-bench prints it (bit-identity of optimisations),
/// tgf-server logs it on its last line at a clean stop, and a journal replay compares it with
/// the journal's (journal.h). Equal digests mean every flight's speed, flight path, heading,
/// roll rate, bank, position and mass are bit-identical.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "server/flight.h"

namespace tgf::server {

std::uint64_t state_digest(const std::vector<std::unique_ptr<Flight>>& flights);
/// The digest as 16 lower-case hex digits, as every output prints it.
std::string digest_hex(std::uint64_t digest);

}  // namespace tgf::server
