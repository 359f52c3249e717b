#pragma once
/// A smooth function of one variable tabulated for the per-step atmosphere: piecewise cubic
/// Hermite interpolation between equally spaced nodes where the function and its derivative
/// are given. Error per interval <= step^4 / 384 max|f''''| (de Boor, A Practical Guide to
/// Splines, ch. 4); each table's bound is measured against its closed form in
/// tests/adm/atmosphere_table_test.cpp. Evaluation: one subtraction, one multiply, a
/// truncation, three fused multiply-adds; no allocation after construction.

#include <array>
#include <cstddef>

namespace tgf::atmosphere {

template <std::size_t N>
class HermiteTable {
 public:
  /// Tabulates f on [lo, lo + N step] from f(x) and f'(x) at the N + 1 nodes.
  template <class F, class DF>
  HermiteTable(double lo, double step, F&& f, DF&& df)
      : lo_(lo), inv_step_(1.0 / step), hi_(lo + static_cast<double>(N) * step) {
    double fa = f(lo), ma = step * df(lo);
    for (std::size_t i = 0; i < N; ++i) {
      const double x = lo + static_cast<double>(i + 1) * step;
      const double fb = f(x), mb = step * df(x);
      // f(lo_i + u step) = c0 + u (c1 + u (c2 + u c3)), u in [0, 1]
      c_[i] = {fa, ma, 3.0 * (fb - fa) - 2.0 * ma - mb, 2.0 * (fa - fb) + ma + mb};
      fa = fb;
      ma = mb;
    }
  }

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  /// True when x lies in [lo, hi) (false for NaN).
  bool covers(double x) const { return x >= lo_ && x < hi_; }
  /// The interpolant at x; x must be covered.
  double operator()(double x) const {
    const double t = (x - lo_) * inv_step_;
    std::size_t i = static_cast<std::size_t>(t);
    if (i >= N) i = N - 1;  // x just below hi_ can round up to t == N
    const double u = t - static_cast<double>(i);
    const Cubic& c = c_[i];
    return c.c0 + u * (c.c1 + u * (c.c2 + u * c.c3));
  }

 private:
  struct Cubic {
    double c0, c1, c2, c3;
  };
  double lo_, inv_step_, hi_;
  std::array<Cubic, N> c_{};
};

}  // namespace tgf::atmosphere
