// units::wrap_2pi and wrap_pi skip fmod for angles within one turn of the range; their results
// must be the bits of the plain fmod forms for every input.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/units.h"

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double fmod_wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a >= kTwoPi ? 0.0 : a;
}
double fmod_wrap_pi(double a) {
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

std::vector<double> edge_values() {
  std::vector<double> v;
  const double inf = std::numeric_limits<double>::infinity();
  // The four doubles on each side of x.
  const auto push_neighbours = [&v, inf](double x) {
    double up = x, down = x;
    for (int i = 0; i < 4; ++i) {
      up = std::nextafter(up, inf);
      down = std::nextafter(down, -inf);
      v.push_back(up);
      v.push_back(down);
    }
  };
  for (const double base : {0.0, std::numbers::pi, kTwoPi, 2 * kTwoPi, 3 * kTwoPi, 100 * kTwoPi}) {
    for (const double s : {1.0, -1.0}) {
      v.push_back(s * base);
      push_neighbours(s * base);
    }
  }
  // pi - the double next to pi and its neighbours, where a + pi rounds onto 0 or 2 pi.
  for (const double x : {std::numbers::pi, -std::numbers::pi, 3 * std::numbers::pi,
                         -3 * std::numbers::pi})
    push_neighbours(x);
  v.push_back(-0.0);
  v.push_back(1e-300);
  v.push_back(-1e-300);
  v.push_back(1e300);
  v.push_back(-1e300);
  return v;
}

TEST(Units, WrapFastPathsHaveTheBitsOfFmod) {
  std::vector<double> values = edge_values();
  std::mt19937_64 rng(20261212);
  for (const double span : {1e-6, 1.0, kTwoPi, 2 * kTwoPi, 3 * kTwoPi, 1e4}) {
    std::uniform_real_distribution<double> d(-span, span);
    for (int i = 0; i < 200000; ++i) values.push_back(d(rng));
  }
  for (const double a : values) {
    ASSERT_EQ(bits(tgf::units::wrap_2pi(a)), bits(fmod_wrap_2pi(a))) << std::hexfloat << a;
    ASSERT_EQ(bits(tgf::units::wrap_pi(a)), bits(fmod_wrap_pi(a))) << std::hexfloat << a;
  }
}

TEST(Units, WrapRangesAndNotANumber) {
  for (const double a : edge_values()) {
    const double w = tgf::units::wrap_2pi(a);
    EXPECT_TRUE(w >= 0.0 && w < kTwoPi) << std::hexfloat << a << " -> " << w;
    const double p = tgf::units::wrap_pi(a);
    EXPECT_TRUE(p > -std::numbers::pi - 1e-15 && p <= std::numbers::pi + 1e-15)
        << std::hexfloat << a << " -> " << p;
  }
  EXPECT_TRUE(std::isnan(tgf::units::wrap_2pi(std::nan(""))));
  EXPECT_TRUE(std::isnan(tgf::units::wrap_pi(std::nan(""))));
  EXPECT_TRUE(std::isnan(tgf::units::wrap_2pi(std::numeric_limits<double>::infinity())));
}

}  // namespace
