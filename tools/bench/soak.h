#pragma once
/// tgf-bench --soak: a long fast-time run that checks, rather than measures (issue 13).
///
/// N aircraft of the traffic mix fly for the given simulated time; every simulated second a
/// stream of random valid commands is applied as a pilot would type them: the mix's ALT, HDG
/// and SPD re-commands, POS of a random aircraft, DEFWPT of one of 100 soak waypoints at a
/// random place near the traffic and DIRECT of a random aircraft to one, and every simulated
/// minute STATUS and LIST. Every simulated `sample_s` the resident set size is read
/// (/proc/self/statm) and every aircraft is checked: still there, its state finite. The last
/// line is the summary, a contract for scripts:
///   soak result=PASS|FAIL aircraft=N sim_h=H wall_s=W rss_start_mb=A rss_max_mb=B
///   rss_end_mb=C rss_growth_mb=D accounted=K/N non_finite=M commands=X rejected=Y
/// FAIL when an aircraft is missing or not finite, or a command that must succeed (STATUS,
/// LIST, POS, DEFWPT) was refused; the process then exits 1.

#include <cstdint>
#include <memory>

#include "adm/performance/type_catalog.h"
#include "server/simulation.h"

namespace tgf::bench {

struct SoakOptions {
  std::size_t aircraft = 10000;
  double duration_s = 24 * 3600.0;
  double sample_s = 600.0;  ///< RSS and accounting every this many simulated seconds
  std::uint64_t seed = 1;
};

/// Runs the soak on `sim` (created empty, fast time) and prints its lines; returns the exit
/// code (0 PASS, 1 FAIL).
int run_soak(server::Simulation& sim, const perf::TypeCatalog& types,
             const perf::GlobalParams& global, const SoakOptions& options);

}  // namespace tgf::bench
