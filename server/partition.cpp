#include "server/partition.h"

#include <charconv>

namespace tgf::server {

std::uint64_t callsign_hash(std::string_view callsign) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : callsign) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

unsigned partition_of(std::string_view callsign, unsigned count) {
  if (count <= 1) return 1;
  return 1u + static_cast<unsigned>(callsign_hash(callsign) % count);
}

std::string Partition::text() const { return std::to_string(index) + "/" + std::to_string(count); }

bool parse_partition(std::string_view text, Partition& out, std::string& why) {
  const auto slash = text.find('/');
  unsigned k = 0, n = 0;
  const auto number = [](std::string_view s, unsigned& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
  };
  if (slash == std::string_view::npos || !number(text.substr(0, slash), k) ||
      !number(text.substr(slash + 1), n) || n < 1 || n > kMaxPartitions || k < 1 || k > n) {
    why = "'" + std::string(text) + "' is not K/N with 1 <= K <= N <= " +
          std::to_string(kMaxPartitions) + " (e.g. 2/3)";
    return false;
  }
  out = {k, n};
  return true;
}

const std::string* command_callsign(const Command& command) {
  return std::visit(
      [](const auto& c) -> const std::string* {
        if constexpr (requires { c.callsign; }) return &c.callsign;
        else return nullptr;
      },
      command);
}

}  // namespace tgf::server
