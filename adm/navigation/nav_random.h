#pragma once
/// The deterministic random streams of the error models: one independent stream per
/// (scenario seed, aircraft or station id, model), so a run is reproducible bit for bit and an
/// aircraft's errors do not change when others are added.                  Digest T62 [PROPOSED].
///
/// Generator: xoshiro256** (Blackman & Vigna 2018, public domain reference), seeded by
/// splitmix64 of the mixed key; normals by the 256-layer ziggurat of Marsaglia & Tsang (2000,
/// J. Stat. Software 5(8)), one 64-bit draw per normal on its fast path (99 %), with the layer
/// index and the abscissa from disjoint bits as Doornik (2005) advises; written here rather
/// than std::normal_distribution, whose algorithm differs between standard libraries. It is
/// exact (rejection, Marsaglia's tail beyond r): tests/adm/nav_random_test.cpp checks it against
/// the normal CDF. It replaced Box-Muller (a log, a sqrt and a sincos per pair: ~140
/// instructions a normal against ~30), which changed every error model's random sequence.
/// No allocation; copyable value (32 bytes of state).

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
  double normal_outside_box(unsigned layer, double u, double x);
  std::uint64_t s_[4];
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
