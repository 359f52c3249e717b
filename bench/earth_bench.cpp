/// Micro-benchmarks of the per-tick earth and atmosphere calls: forward (eq. 2.108), Borkowski
/// reverse (2.115-2.122), NED->ECEF rotation (2.98), atmosphere::conditions() and a CAS->TAS
/// conversion. Each iteration walks a fixed table of 1024 aircraft-like points (seeded), so the
/// compiler cannot fold the inputs and the caches see a realistic spread.
/// Run: build/bin/tgf_microbench --benchmark_filter='Earth|Atmosphere'

#include <benchmark/benchmark.h>

#include <array>
#include <random>

#include "adm/atmosphere.h"
#include "core/earth.h"
#include "core/units.h"

namespace {

constexpr std::size_t kPoints = 1024;

struct Samples {
  std::array<tgf::earth::Geodetic, kPoints> geodetic;
  std::array<Eigen::Vector3d, kPoints> ecef_m;
  std::array<double, kPoints> dT_K;
  std::array<double, kPoints> cas_mps;
};

const Samples& samples() {
  static const Samples s = [] {
    Samples out{};
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-180.0, 180.0);
    std::uniform_real_distribution<double> h(0.0, 15000.0), dT(-20.0, 20.0), cas(120.0, 340.0);
    for (std::size_t i = 0; i < kPoints; ++i) {
      out.geodetic[i] = {tgf::units::deg_to_rad(lat(rng)), tgf::units::deg_to_rad(lon(rng)),
                         h(rng)};
      out.ecef_m[i] = tgf::earth::forward(out.geodetic[i]);
      out.dT_K[i] = dT(rng);
      out.cas_mps[i] = tgf::units::kt_to_mps(cas(rng));
    }
    return out;
  }();
  return s;
}

void BM_EarthForward(benchmark::State& state) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tgf::earth::forward(s.geodetic[i]));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EarthForward);

void BM_EarthReverse(benchmark::State& state) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tgf::earth::reverse(s.ecef_m[i]));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EarthReverse);

void BM_EarthRNedToEcef(benchmark::State& state) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        tgf::earth::R_ned_to_ecef(s.geodetic[i].lat_rad, s.geodetic[i].lon_rad));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EarthRNedToEcef);

void BM_AtmosphereConditions(benchmark::State& state) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tgf::atmosphere::conditions(s.geodetic[i].h_m, s.dT_K[i]));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AtmosphereConditions);

void BM_AtmosphereCasToTas(benchmark::State& state) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto c = tgf::atmosphere::conditions(s.geodetic[i].h_m, s.dT_K[i]);
    benchmark::DoNotOptimize(tgf::atmosphere::cas_to_tas(s.cas_mps[i], c));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AtmosphereCasToTas);

// The closed forms with std::pow that the per-step forms above replace (issue 12): the pair
// gives the gain of the tables (atmosphere_table.h).
void BM_AtmosphereReferencePressure(benchmark::State& state) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tgf::atmosphere::reference::pressure(s.geodetic[i].h_m));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AtmosphereReferencePressure);

void BM_AtmospherePressure(benchmark::State& state) {
  const Samples& s = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tgf::atmosphere::pressure(s.geodetic[i].h_m));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AtmospherePressure);

void BM_AtmosphereReferenceMachToCas(benchmark::State& state) {
  const Samples& s = samples();
  const auto c = tgf::atmosphere::conditions(9000.0);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tgf::atmosphere::reference::mach_to_cas(s.cas_mps[i] / 400.0, c));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AtmosphereReferenceMachToCas);

void BM_AtmosphereMachToCas(benchmark::State& state) {
  const Samples& s = samples();
  const auto c = tgf::atmosphere::conditions(9000.0);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tgf::atmosphere::mach_to_cas(s.cas_mps[i] / 400.0, c));
    i = (i + 1) % kPoints;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AtmosphereMachToCas);

}  // namespace
