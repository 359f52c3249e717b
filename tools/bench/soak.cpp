#include "soak.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/units.h"
#include "server/command_parser.h"
#include "resident_memory.h"
#include "traffic_mix.h"

namespace tgf::bench {
namespace {

using Clock = std::chrono::steady_clock;

// A slice of the traffic gets a new ALT, HDG or SPD each simulated second, so that each
// aircraft is re-commanded about every 30 s (as tgf-bench does).
constexpr double kRecommandCycle_s = 30.0;
constexpr std::size_t kSoakWaypoints = 100;

bool finite_state(const server::Flight& f) {
  const auto& x = f.aircraft.state();
  for (double v : {x.tas_mps, x.gamma_rad, x.psi_rad, x.p_radps, x.phi_rad, x.position.lat_rad,
                   x.position.lon_rad, x.position.h_m, x.mass_kg})
    if (!std::isfinite(v)) return false;
  return f.non_finite_steps == 0;
}

// splitmix64, as the traffic mix: the same seed gives the same soak.
struct Random {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
};

}  // namespace

int run_soak(server::Simulation& sim, const perf::TypeCatalog& types,
             const perf::GlobalParams& global, const SoakOptions& o) {
  TrafficMix mix(types, global, o.seed);
  std::vector<std::string> callsigns;
  for (std::size_t i = 0; i < o.aircraft; ++i) {
    for (const auto& c : mix.create(i)) {
      const auto r = sim.apply(c);
      if (!r.ok)
        throw Error("creating " + TrafficMix::callsign(i) + ": " +
                    std::string(server::to_string(r.code)) + " " + r.message);
    }
    callsigns.push_back(TrafficMix::callsign(i));
  }
  const double rss_start = resident_mb();
  double rss_max = rss_start, rss_end = rss_start;
  std::printf("soak aircraft=%zu duration_s=%g sample_s=%g seed=%llu rss_start_mb=%.1f\n",
              o.aircraft, o.duration_s, o.sample_s, static_cast<unsigned long long>(o.seed),
              rss_start);
  std::fflush(stdout);

  Random rnd{o.seed ^ 0x5eed5eed5eedull};
  std::uint64_t commands = 0, rejected = 0, must_fail = 0;
  std::size_t worst_missing = 0, worst_non_finite = 0;
  const auto apply = [&](const server::Command& c, bool must_succeed) {
    ++commands;
    const auto r = sim.apply(c);
    if (r.ok) return;
    ++rejected;
    if (must_succeed) {
      ++must_fail;
      std::printf("soak refused at t=%.1fs: %s %s\n", sim.sim_time_s(),
                  std::string(server::to_string(r.code)).c_str(), r.message.c_str());
    }
  };
  const auto apply_text = [&](const std::string& line, bool must_succeed) {
    auto p = server::parse_command(line);
    if (const auto* e = std::get_if<server::ParseError>(&p)) {
      ++commands;
      ++rejected;
      ++must_fail;
      std::printf("soak: '%s' does not parse: %s\n", line.c_str(), e->message.c_str());
      return;
    }
    apply(std::get<server::Command>(p), must_succeed);
  };
  const auto check = [&](double t) {
    std::set<std::string> present;
    std::size_t non_finite = 0;
    for (const auto& f : sim.flights()) {
      present.insert(f->callsign);
      non_finite += !finite_state(*f);
    }
    std::size_t missing = 0;
    for (const auto& cs : callsigns) missing += present.count(cs) == 0;
    rss_end = resident_mb();
    rss_max = std::max(rss_max, rss_end);
    worst_missing = std::max(worst_missing, missing);
    worst_non_finite = std::max(worst_non_finite, non_finite);
    std::printf("soak t=%.0fs rss_mb=%.1f aircraft=%zu missing=%zu non_finite=%zu commands=%llu "
                "rejected=%llu\n",
                t, rss_end, sim.aircraft_count(), missing, non_finite,
                static_cast<unsigned long long>(commands), static_cast<unsigned long long>(rejected));
    std::fflush(stdout);
  };

  const std::size_t slice = static_cast<std::size_t>(
      std::ceil(static_cast<double>(o.aircraft) / kRecommandCycle_s));
  const auto wall0 = Clock::now();
  double next_second = 1.0, next_minute = 60.0, next_sample = o.sample_s;
  while (sim.sim_time_s() + 1e-9 < o.duration_s) {
    sim.tick();
    const double t = sim.sim_time_s();
    if (t + 1e-9 >= next_second) {
      next_second += 1.0;
      for (const auto& c : mix.recommand(slice)) apply(c, false);  // a SPD may be off-envelope
      const std::string& cs = callsigns[rnd.below(callsigns.size())];
      apply_text("POS " + cs, true);
      // A waypoint near a random aircraft (within about 0.5 deg), then DIRECT another there.
      if (sim.flights().empty()) continue;
      const server::Flight* f = sim.flights()[rnd.below(sim.flights().size())].get();
      const auto& p = f->aircraft.state().position;
      const double lat = std::clamp(units::rad_to_deg(p.lat_rad) + rnd.uniform() - 0.5, -80.0, 80.0);
      const double lon = units::rad_to_deg(units::wrap_pi(p.lon_rad)) + rnd.uniform() - 0.5;
      char line[96];
      const std::string wpt = "SOAK" + std::to_string(rnd.below(kSoakWaypoints));
      std::snprintf(line, sizeof line, "DEFWPT %s %.5f %.5f", wpt.c_str(), lat,
                    std::clamp(lon, -179.9, 179.9));
      apply_text(line, true);
      if (rnd.below(4) == 0) apply_text("DIRECT " + f->callsign + " " + wpt, false);
    }
    if (t + 1e-9 >= next_minute) {
      next_minute += 60.0;
      apply_text("STATUS", true);
      apply_text("LIST", true);
    }
    if (t + 1e-9 >= next_sample) {
      next_sample += o.sample_s;
      check(t);
    }
  }
  check(sim.sim_time_s());
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  const bool pass = worst_missing == 0 && worst_non_finite == 0 && must_fail == 0;
  std::printf("soak result=%s aircraft=%zu sim_h=%.2f wall_s=%.1f rss_start_mb=%.1f "
              "rss_max_mb=%.1f rss_end_mb=%.1f rss_growth_mb=%.1f accounted=%zu/%zu "
              "non_finite=%zu commands=%llu rejected=%llu\n",
              pass ? "PASS" : "FAIL", o.aircraft, sim.sim_time_s() / 3600.0, wall_s, rss_start,
              rss_max, rss_end, rss_end - rss_start, o.aircraft - worst_missing, o.aircraft,
              worst_non_finite, static_cast<unsigned long long>(commands),
              static_cast<unsigned long long>(rejected));
  std::fflush(stdout);
  return pass ? 0 : 1;
}

}  // namespace tgf::bench
