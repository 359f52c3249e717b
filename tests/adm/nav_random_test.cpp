// NavRandom::normal (the ziggurat) against the standard normal distribution itself: its CDF
// (std::erfc), its tail probabilities and moments, and independence of successive draws. The
// thresholds are at a false-alarm probability of about 1e-6 each for a correct generator; the
// streams are fixed, so a run is reproducible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "adm/navigation/nav_random.h"

using tgf::nav::NavRandom;

namespace {

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// Upper 1e-6 point of chi-square with k degrees of freedom (Wilson-Hilferty; z = 4.75).
double chi_square_limit(int k) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + 4.75 * std::sqrt(a), 3);
}

TEST(NavRandom, NormalMatchesTheNormalCdfInFineBins) {
  // 0.05-wide bins over [-5, 5] and two tails: 202 cells; every layer edge of the ziggurat
  // (x[i] from 0.2 to 3.9) falls inside this range, so a wrong box, wedge or tail shows.
  constexpr int kN = 4'000'000;
  constexpr double kW = 0.05, kLo = -5.0;
  constexpr int kBins = 200;
  std::vector<long> count(kBins + 2, 0);
  NavRandom rng(11, 22, 33);
  for (int i = 0; i < kN; ++i) {
    const double z = rng.normal();
    ASSERT_TRUE(std::isfinite(z));
    const double b = std::floor((z - kLo) / kW);
    const int cell = b < 0 ? 0 : b >= kBins ? kBins + 1 : static_cast<int>(b) + 1;
    ++count[static_cast<std::size_t>(cell)];
  }
  double chi2 = 0;
  int used = 0;
  for (int c = 0; c < kBins + 2; ++c) {
    const double lo = c == 0 ? -INFINITY : kLo + (c - 1) * kW;
    const double hi = c == kBins + 1 ? INFINITY : kLo + c * kW;
    const double p = (c == kBins + 1 ? 1.0 : normal_cdf(hi)) - (c == 0 ? 0.0 : normal_cdf(lo));
    const double e = kN * p;
    if (e < 5) continue;  // the cells far out: the tail test covers them
    const double d = static_cast<double>(count[static_cast<std::size_t>(c)]) - e;
    chi2 += d * d / e;
    ++used;
  }
  EXPECT_LT(chi2, chi_square_limit(used - 1)) << used << " cells";
}

TEST(NavRandom, NormalKolmogorovSmirnovDistance) {
  constexpr int kN = 1'000'000;
  std::vector<double> z(kN);
  NavRandom rng(5, 6, 7);
  for (double& v : z) v = rng.normal();
  std::sort(z.begin(), z.end());
  double d = 0;
  for (int i = 0; i < kN; ++i) {
    const double f = normal_cdf(z[static_cast<std::size_t>(i)]);
    d = std::max({d, f - static_cast<double>(i) / kN, static_cast<double>(i + 1) / kN - f});
  }
  // P(sqrt(n) D > 2.63) ~ 1e-6 (Kolmogorov distribution).
  EXPECT_LT(d * std::sqrt(static_cast<double>(kN)), 2.63);
}

TEST(NavRandom, NormalTailsBeyondTheBaseLayerAndSymmetry) {
  // Beyond the base layer's r = 3.654 the ziggurat draws from Marsaglia's tail algorithm.
  constexpr long kN = 8'000'000;
  NavRandom rng(99, 1, 2);
  long beyond_r = 0, beyond_4 = 0, beyond_45 = 0, negative = 0;
  for (long i = 0; i < kN; ++i) {
    const double z = rng.normal();
    const double a = std::fabs(z);
    beyond_r += a > 3.6541528853610088;
    beyond_4 += a > 4.0;
    beyond_45 += a > 4.5;
    negative += z < 0;
  }
  const auto expect_poisson = [&](long seen, double x) {
    const double mean = kN * 2.0 * normal_cdf(-x);
    EXPECT_NEAR(static_cast<double>(seen), mean, 5.0 * std::sqrt(mean)) << "beyond " << x;
  };
  expect_poisson(beyond_r, 3.6541528853610088);  // ~2,070
  expect_poisson(beyond_4, 4.0);                  // ~507
  expect_poisson(beyond_45, 4.5);                 // ~54
  EXPECT_NEAR(static_cast<double>(negative), kN / 2.0, 5.0 * std::sqrt(kN / 4.0));
}

TEST(NavRandom, NormalMomentsAndSuccessiveDrawsUncorrelated) {
  constexpr long kN = 4'000'000;
  NavRandom rng(3, 1, 4);
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0, lag = 0, prev = rng.normal();
  for (long i = 0; i < kN; ++i) {
    const double z = rng.normal();
    s1 += z;
    s2 += z * z;
    s3 += z * z * z;
    s4 += z * z * z * z;
    lag += z * prev;
    prev = z;
  }
  const double n = kN, se = 1.0 / std::sqrt(n);
  EXPECT_NEAR(s1 / n, 0.0, 5 * se);
  EXPECT_NEAR(s2 / n, 1.0, 5 * std::sqrt(2.0) * se);   // var(z^2) = 2
  EXPECT_NEAR(s3 / n, 0.0, 5 * std::sqrt(15.0) * se);  // var(z^3) = 15
  EXPECT_NEAR(s4 / n, 3.0, 5 * std::sqrt(96.0) * se);  // var(z^4) = 105 - 9
  EXPECT_NEAR(lag / n, 0.0, 5 * se);
}

TEST(NavRandom, StreamsAreReproducibleAndDistinct) {
  NavRandom a(1, 2, 3), b(1, 2, 3), c(1, 2, 4);
  int same_as_c = 0;
  for (int i = 0; i < 1000; ++i) {
    const double za = a.normal();
    EXPECT_EQ(za, b.normal());
    same_as_c += za == c.normal();
  }
  EXPECT_EQ(same_as_c, 0);
}

}  // namespace
