#pragma once
/// The deterministic random streams of the error models: one independent stream per
/// (scenario seed, aircraft or station id, model), so a run is reproducible bit for bit and an
/// aircraft's errors do not change when others are added.                  Digest T62 [PROPOSED].
///
/// Generator: xoshiro256** (Blackman & Vigna 2018, public domain reference), seeded by
/// splitmix64 of the mixed key; normals by the Box-Muller transform (both written here rather
/// than std::normal_distribution, whose algorithm differs between standard libraries).
/// No allocation; copyable value (32 bytes of state + a cached normal).

#include <cstdint>
#include <string_view>

namespace tgf::nav {

/// A 64-bit key for a name (FNV-1a), to key streams by station, runway or callsign.
std::uint64_t stream_key(std::string_view name);

class NavRandom {
 public:
  NavRandom(std::uint64_t scenario_seed, std::uint64_t entity, std::uint64_t model);
  std::uint64_t next_u64();
  double uniform();  ///< (0, 1)
  double normal();   ///< N(0, 1)

 private:
  std::uint64_t s_[4];
  double cached_ = 0;
  bool has_cached_ = false;
};

/// Model ids for NavRandom (one stream each).
enum class ErrorStream : std::uint64_t {
  gps = 1,
  vor_dme = 2,
  ils = 3,
  fte = 4,
  station = 5,
  ils_glide_slope = 6,
};

}  // namespace tgf::nav
