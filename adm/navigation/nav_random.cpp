#include "adm/navigation/nav_random.h"

#include <cmath>
#include <numbers>

namespace tgf::nav {

namespace {
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}
}  // namespace

std::uint64_t stream_key(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

NavRandom::NavRandom(std::uint64_t scenario_seed, std::uint64_t entity, std::uint64_t model) {
  std::uint64_t x = scenario_seed;
  x = splitmix64(x) ^ entity;
  x = splitmix64(x) ^ model;
  for (auto& s : s_) s = splitmix64(x);
}

std::uint64_t NavRandom::next_u64() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double NavRandom::uniform() {
  return (static_cast<double>(next_u64() >> 11) + 0.5) * 0x1.0p-53;
}

namespace {
// Marsaglia & Tsang (2000), 256 layers: the base layer's right edge r and the common area v of
// every layer (the base one includes the tail beyond r) under f(x) = exp(-x^2 / 2).
constexpr double kZigR = 3.6541528853610088;
constexpr int kZigLayers = 256;

double unnormalised_pdf(double x) { return std::exp(-0.5 * x * x); }

// x[0] = v / f(r) (the base layer as a rectangle), x[1] = r, then f(x[i+1]) = f(x[i]) + v / x[i]
// up to x[256] = 0; f[i] = f(x[i]).
struct ZigguratTables {
  double x[kZigLayers + 1];
  double f[kZigLayers + 1];
};

ZigguratTables make_ziggurat_tables() {
  ZigguratTables t{};
  const double fr = unnormalised_pdf(kZigR);
  const double v = kZigR * fr + std::sqrt(std::numbers::pi / 2) * std::erfc(kZigR / std::sqrt(2.0));
  t.x[0] = v / fr;
  t.x[1] = kZigR;
  for (int i = 1; i < kZigLayers - 1; ++i) {
    t.x[i + 1] = std::sqrt(-2.0 * std::log(unnormalised_pdf(t.x[i]) + v / t.x[i]));
  }
  t.x[kZigLayers] = 0.0;
  for (int i = 0; i <= kZigLayers; ++i) t.f[i] = unnormalised_pdf(t.x[i]);
  return t;
}

// Built at static initialisation, not on first use: a function-local static would take its
// guard (a lock) in the first tick that draws a normal.
const ZigguratTables kZiggurat = make_ziggurat_tables();
const ZigguratTables& ziggurat() { return kZiggurat; }
}  // namespace

double NavRandom::normal() {
  const std::uint64_t bits = next_u64();
  const unsigned layer = static_cast<unsigned>(bits & 0xffu);
  // The top 53 bits as a signed fraction in [-1, 1): disjoint from the layer's 8 low bits.
  const double u = static_cast<double>(static_cast<std::int64_t>(bits) >> 11) * 0x1.0p-52;
  const ZigguratTables& t = ziggurat();
  const double x = u * t.x[layer];
  if (std::fabs(x) < t.x[layer + 1]) return x;  // inside the layer's box under the curve
  return normal_outside_box(layer, u, x);
}

double NavRandom::normal_outside_box(unsigned layer, double u, double x) {
  const ZigguratTables& t = ziggurat();
  for (;;) {
    if (layer == 0) {  // the tail beyond r (Marsaglia 1964)
      double tx = 0, ty = 0;
      do {
        tx = std::log(uniform()) / kZigR;
        ty = std::log(uniform());
      } while (-2.0 * ty < tx * tx);
      return u < 0 ? tx - kZigR : kZigR - tx;
    }
    // The wedge between the box and the next layer: accept under the curve.
    if (t.f[layer + 1] + (t.f[layer] - t.f[layer + 1]) * uniform() < unnormalised_pdf(x)) return x;
    const std::uint64_t bits = next_u64();
    layer = static_cast<unsigned>(bits & 0xffu);
    u = static_cast<double>(static_cast<std::int64_t>(bits) >> 11) * 0x1.0p-52;
    x = u * t.x[layer];
    if (std::fabs(x) < t.x[layer + 1]) return x;
  }
}

}  // namespace tgf::nav
