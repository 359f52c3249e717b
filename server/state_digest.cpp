#include "server/state_digest.h"

#include <fmt/format.h>

#include <cstring>

namespace tgf::server {

std::uint64_t state_digest(const std::vector<std::unique_ptr<Flight>>& flights) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  const auto mix = [&h](double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int b = 0; b < 8; ++b) {
      h ^= (bits >> (8 * b)) & 0xFFu;
      h *= 0x100000001b3ull;
    }
  };
  for (const auto& f : flights) {
    const auto& x = f->aircraft.state();
    for (double v : {x.tas_mps, x.gamma_rad, x.psi_rad, x.p_radps, x.phi_rad, x.position.lat_rad,
                     x.position.lon_rad, x.position.h_m, x.mass_kg})
      mix(v);
  }
  return h;
}

std::string digest_hex(std::uint64_t digest) {
  return fmt::format("{:016x}", digest);
}

}  // namespace tgf::server
