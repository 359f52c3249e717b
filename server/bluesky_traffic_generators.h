#pragma once
/// BlueSky's traffic generators as BlueSky command lines, expanded while a .scn is read.
/// Reference: bluesky/plugins/synthetic.py (SYN) and bluesky/traffic/traffic.py (mcre), read,
/// not copied. Pure: the randomness is a counter-based generator on the scenario's seed, so a
/// script read twice with the same seed makes the same traffic.
///   SYN SIMPLE | SIMPLED | SUPER n | WALL | MATRIX n | FLOOR | TAKEOVER n
///       BlueSky's conflict geometries round 0N 0E; each starts with BlueSky's sim.reset()
///       (`reset`). Types (GENERIC, SUPER, WALL, ...) are BlueSky's own names: unknown types,
///       flown as the unknown-type stand-in. Speeds are passed to BlueSky's cre() as numbers
///       that its vcasormach reads as CAS in m/s (200 -> 389 kt), as BlueSky flies them.
///       WALL creates the 20 aircraft its documentation names (BlueSky's code returns after
///       the first, a misplaced `return`). SPHERE, FUNNEL, ROW, COL: `error`, not mapped.
///   MCRE n [type|*] [alt|*] [spd|*] [dest|*]
///       n aircraft at random in BlueSky's reference area (lat, lon in [-1, 1] deg), heading
///       1..359 deg, altitude 2000..38999 ft and speed 250..449 kt CAS unless given; callsigns
///       two random letters and the index (AB00000, ...), as BlueSky's. BlueSky's mcre() does
///       not use dest; neither does tgf (a note says so).
/// Tested in tests/server/bluesky_traffic_generators_test.cpp.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tgf::server {

/// The scenario's random numbers: draw k of seed s is a fixed function of (s, k).
class ScenarioRandom {
 public:
  explicit ScenarioRandom(std::uint64_t seed) : seed_(seed) {}
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform integer in [lo, hi) (numpy's randint).
  int integer(int lo, int hi);

 private:
  std::uint64_t seed_;
  std::uint64_t draws_ = 0;
};

struct GeneratedTraffic {
  bool handled = false;  ///< the command is SYN or MCRE
  std::string verb;      ///< SYN or MCRE
  bool reset = false;    ///< BlueSky's sim.reset() first (SYN)
  std::vector<std::string> commands;  ///< BlueSky command lines (CRE, ALT) to read
  std::vector<std::string> notes;     ///< where tgf's meaning differs
  std::string error;                  ///< malformed, or a form tgf does not map
};

/// Expands SYN's traffic-generating forms and MCRE; handled false for any other command.
GeneratedTraffic generate_bluesky_traffic(std::string_view command, ScenarioRandom& random);

}  // namespace tgf::server
