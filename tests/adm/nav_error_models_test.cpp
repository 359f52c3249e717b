// Navigation and flight-technical error models (seed 9, 11, Appendix B; digest T51-T62,
// AT-11-01..06): discretisation identities against Eigen's matrix exponential, the digest's
// worked Phi/Gamma, long-run sigma and correlation time of every Gauss-Markov model within 10 %,
// the VOR/DME geometry and station selection, the ILS conversion and beam-bend statistics, and
// determinism.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "core/error.h"
#include "adm/guidance/lateral/route_stations.h"
#include "adm/navigation/flight_technical_error.h"
#include "adm/navigation/gps_error.h"
#include "adm/navigation/ils_error.h"
#include "adm/navigation/vor_dme_error.h"
#include "core/units.h"
#include "lateral_sim_support.h"

namespace tgf {
namespace {

using namespace nav;
using units::deg_to_rad;
using units::m_to_nm;
using units::nm_to_m;

constexpr double kStatTol = 0.10;  // the brief: sigma and correlation time within 10 %

TEST(GaussMarkov2, DiscretisationMatchesMatrixExponentialAndStationaryCovariance_T58) {
  const FteParams fte;
  for (const GaussMarkov2Params& p :
       {GpsErrorParams{}.north, GpsErrorParams{}.up, fte.piloted, fte.fms, fte.ils})
    for (double dt : {0.1, 0.5, 1.0}) {
      NavRandom rng(1, 2, 3);
      const GaussMarkov2 g(p, dt, rng);
      const double w0 = p.omega0();
      Eigen::Matrix2d a;
      a << 0, 1, -w0 * w0, -2 * p.beta * w0;
      const Eigen::Matrix2d phi_ref = (a * dt).exp();
      Eigen::Matrix2d phi, gam, q, pinf;
      phi << g.phi(0, 0), g.phi(0, 1), g.phi(1, 0), g.phi(1, 1);
      gam << g.gamma(0, 0), g.gamma(0, 1), g.gamma(1, 0), g.gamma(1, 1);
      q << g.q(0, 0), g.q(0, 1), g.q(1, 0), g.q(1, 1);
      pinf << p.sigma_p * p.sigma_p, 0, 0, p.sigma_v * p.sigma_v;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          EXPECT_NEAR(phi(i, j), phi_ref(i, j), 1e-9 * (1 + std::abs(phi_ref(i, j))));
          const double scale = pinf(i == j ? i : 0, i == j ? i : 0) + pinf(1, 1);
          EXPECT_NEAR((gam * gam.transpose())(i, j), q(i, j), 1e-9 * scale);
          EXPECT_NEAR(q(i, j), (pinf - phi * pinf * phi.transpose())(i, j), 1e-9 * scale);
        }
    }
}

TEST(GaussMarkov2, DigestWorkedPhiAndGammaForGpsNorthAtHalfSecond) {
  NavRandom rng(1, 2, 3);
  const GaussMarkov2 g(GpsErrorParams{}.north, 0.5, rng);
  EXPECT_NEAR(g.phi(0, 0), 0.99998126, 1e-8);
  EXPECT_NEAR(g.phi(0, 1), 0.49831518, 1e-8);
  EXPECT_NEAR(g.phi(1, 0), -7.488e-5, 1e-8);
  EXPECT_NEAR(g.phi(1, 1), 0.99326204, 1e-8);
  EXPECT_NEAR(g.gamma(0, 0), 0.006369, 2e-6);
  EXPECT_NEAR(g.gamma(0, 1), 0.0109942, 2e-7);
  EXPECT_NEAR(g.gamma(1, 1), 0.043977, 2e-6);
}

TEST(GaussMarkov2, RejectsParametersWithoutARealSolution) {
  NavRandom rng(1, 2, 3);
  EXPECT_THROW(GaussMarkov2({1, 1, 1.0}, 1, rng), Error);
  EXPECT_THROW(GaussMarkov2({0, 1, 0.5}, 1, rng), Error);
  EXPECT_THROW(GaussMarkov2({1, 1, 0.5}, 0, rng), Error);
  EXPECT_THROW(GaussMarkov2({1, std::nan(""), 0.5}, 1, rng), Error);
}

// Sample sigma and the first zero crossing of the sample autocorrelation ("correlation time")
// against the theory of the process parameters.
struct Stats {
  double sigma, zero_s;
};
Stats stats(const std::vector<double>& x, double dt) {
  double m = 0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  double var = 0;
  for (double v : x) var += (v - m) * (v - m);
  var /= static_cast<double>(x.size());
  const std::size_t step = std::max<std::size_t>(1, static_cast<std::size_t>(2.0 / dt));
  double prev = 1;
  for (std::size_t lag = step; lag < x.size() / 10; lag += step) {
    double c = 0;
    for (std::size_t i = 0; i + lag < x.size(); i += 4) c += (x[i] - m) * (x[i + lag] - m);
    c /= (static_cast<double>((x.size() - lag) / 4) * var);
    if (c <= 0) {
      const double f = prev / (prev - c);
      return {std::sqrt(var),
              (static_cast<double>(lag - step) + f * static_cast<double>(step)) * dt};
    }
    prev = c;
  }
  return {std::sqrt(var), -1};
}
double theory_zero_s(const GaussMarkov2Params& p) {
  const double w0 = p.omega0(), w1 = w0 * std::sqrt(1 - p.beta * p.beta), a = p.beta * w0;
  return (std::numbers::pi - std::atan(w1 / a)) / w1;  // R(tau) = 0
}

TEST(GpsError, EachAxisReproducesSigmaAndCorrelationTime_T57) {
  const GpsErrorParams p;
  GpsError gps(p, 1.0, NavRandom(7, stream_key("AAL1"), 1));
  const std::size_t n = 2'000'000;
  std::vector<double> north(n), east(n), up(n);
  for (std::size_t i = 0; i < n; ++i) {
    gps.step();
    north[i] = gps.north_m();
    east[i] = gps.east_m();
    up[i] = gps.up_m();
  }
  const std::pair<const std::vector<double>*, GaussMarkov2Params> axes[] = {
      {&north, p.north}, {&east, p.east}, {&up, p.up}};
  for (const auto& [series, ax] : axes) {
    const Stats s = stats(*series, 1.0);
    EXPECT_NEAR(s.sigma, ax.sigma_p, kStatTol * ax.sigma_p);
    EXPECT_NEAR(s.zero_s, theory_zero_s(ax), kStatTol * theory_zero_s(ax));
  }
  // The theory itself: ~0.55 at 100 s, ~-0.13 at 300 s for the north axis (digest T57).
  EXPECT_NEAR(gauss_markov2_autocorrelation(p.north, 100), 0.55, 0.02);
  EXPECT_NEAR(gauss_markov2_autocorrelation(p.north, 300), -0.13, 0.03);
  // The estimate moves the truth by the error, north and east.
  const LatLon t = test::origin_offset(0, 0);
  const Eigen::Vector2d d = rhumb_vector_ne_m(t, gps.estimate(t));
  EXPECT_NEAR(d.x(), gps.north_m(), 0.01);
  EXPECT_NEAR(d.y(), gps.east_m(), 0.01);
}

TEST(GpsError, DeterministicPerAircraftAndOffWhenScaledToZero_T62) {
  GpsError a(GpsErrorParams{}, 0.5, NavRandom(42, stream_key("DAL22"), 1));
  GpsError b(GpsErrorParams{}, 0.5, NavRandom(42, stream_key("DAL22"), 1));
  GpsError c(GpsErrorParams{}, 0.5, NavRandom(42, stream_key("UAL9"), 1));
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    a.step();
    b.step();
    c.step();
    EXPECT_EQ(a.north_m(), b.north_m());
    differs = differs || a.north_m() != c.north_m();
  }
  EXPECT_TRUE(differs);
  GpsErrorParams off;
  off.scale = 0;
  GpsError z(off, 0.5, NavRandom(42, 1, 1));
  z.step();
  EXPECT_EQ(z.north_m(), 0.0);
  off.scale = -1;
  EXPECT_THROW(GpsError(off, 0.5, NavRandom(1, 1, 1)), Error);
}

TEST(FlightTechnicalError, PilotedAndFmsSigmaAndCorrelationTime_AT_11_02_to_04) {
  const FteParams p;
  for (FteKind k : {FteKind::piloted, FteKind::fms}) {
    FlightTechnicalError f(k, p, 1.0, NavRandom(3, stream_key("N123"), 4));
    std::vector<double> x(1'500'000);
    for (double& v : x) v = f.step_en_route();
    const GaussMarkov2Params& g = k == FteKind::piloted ? p.piloted : p.fms;
    const Stats s = stats(x, 1.0);
    SCOPED_TRACE(static_cast<int>(k));
    EXPECT_NEAR(s.sigma, g.sigma_p, kStatTol * g.sigma_p);
    EXPECT_NEAR(s.zero_s, theory_zero_s(g), kStatTol * theory_zero_s(g));
  }
  // Piloted damped period 2 pi / w1 ~ 7.3 min (digest 11.A), inside the seed's 4-8 min.
  const double w1 = p.piloted.omega0() * std::sqrt(1 - 0.25);
  EXPECT_NEAR(2 * std::numbers::pi / w1 / 60, 7.3, 0.1);
  FlightTechnicalError none(FteKind::none, p, 1.0, NavRandom(3, 1, 4));
  EXPECT_EQ(none.step_en_route(), 0.0);
}

TEST(FlightTechnicalError, IlsOffsetScalesWithDistanceToLocalizer_AT_11_05) {
  const FteParams p;
  for (double d_nm : {10.0, 2.0}) {
    FlightTechnicalError f(FteKind::fms, p, 1.0, NavRandom(5, 6, 4));
    double s2 = 0;
    const int n = 1'000'000;
    for (int i = 0; i < n; ++i) {
      const double r = f.step_ils(nm_to_m(d_nm));
      s2 += r * r;
    }
    const double expect_nm = d_nm * std::sin(deg_to_rad(0.3));  // 0.052 and 0.010 nm
    EXPECT_NEAR(m_to_nm(std::sqrt(s2 / n)), expect_nm, kStatTol * expect_nm);
  }
}

TEST(VorDmeError, LinearModelBearingAndRangeErrors_T51_T52) {
  // [9:1.15] in the station's flat frame, checked in the radial's local frame at the aircraft
  // (the radial's azimuth there is 090 + the meridian convergence, 0.7 deg at 50 nm, 40.6 N).
  const LatLon s = test::origin_offset(0, 0);
  const LatLon truth = geodesic_direct(s, deg_to_rad(90), nm_to_m(50));
  double s12 = 0, az1 = 0, az2 = 0;
  GeographicLib::Geodesic::WGS84().Inverse(
      units::rad_to_deg(s.lat_rad), units::rad_to_deg(s.lon_rad), units::rad_to_deg(truth.lat_rad),
      units::rad_to_deg(truth.lon_rad), s12, az1, az2);
  const Eigen::Vector2d radial{std::cos(deg_to_rad(az2)), std::sin(deg_to_rad(az2))};
  const Eigen::Vector2d clockwise{-radial.y(), radial.x()};
  // +1 deg: the estimate moves rho dB = 0.873 nm clockwise (south for an aircraft east of the
  // station: Dx = -0.873 nm, T51); the along-radial part is second order (rho dB^2/2).
  Eigen::Vector2d d = rhumb_vector_ne_m(truth, VorDmeError::estimate(s, truth, 0, deg_to_rad(1)));
  EXPECT_NEAR(m_to_nm(d.dot(clockwise)), 0.873, 0.002);
  EXPECT_NEAR(m_to_nm(d.dot(radial)), -50 * (1 - std::cos(deg_to_rad(1))), 0.002);
  EXPECT_NEAR(m_to_nm(d.x()), -0.873, 0.01);
  // +0.25 nm range error: 0.25 nm outward along the radial (T52: Dy = +0.25 nm).
  d = rhumb_vector_ne_m(truth, VorDmeError::estimate(s, truth, nm_to_m(0.25), 0));
  EXPECT_NEAR(m_to_nm(d.dot(radial)), 0.25, 0.0005);
  EXPECT_NEAR(m_to_nm(d.dot(clockwise)), 0.0, 0.0005);
}

guidance::Waypoint vor(const char* id, const LatLon& p) {
  guidance::Waypoint w = test::wpt(id, p);
  w.is_vor_dme = true;
  return w;
}

TEST(VorDmeError, BothEndsSwitchAtHalfwayAndBiasesAreSharedPerStation_T54) {
  const LatLon n = test::origin_offset(0, 0);
  const LatLon s = test::origin_offset(-40, 0);
  guidance::Route r;
  r.append_waypoint(vor("NNN", n));
  r.append_waypoint(vor("SSS", s));
  VorDmeError a({}, 9, stream_key("A1")), b({}, 9, stream_key("B2"));
  const guidance::RouteStations rs(r);
  a.update(rs, 1, nm_to_m(30));
  EXPECT_EQ(a.station(), 0);
  a.update(rs, 1, nm_to_m(20.5));
  EXPECT_EQ(a.station(), 0);
  a.update(rs, 1, nm_to_m(19.5));
  EXPECT_EQ(a.station(), 1);
  // Ground biases belong to the station (same for every aircraft); airborne ones to the aircraft.
  EXPECT_EQ(station_bias({}, 9, "SSS").bearing_rad, station_bias({}, 9, "SSS").bearing_rad);
  EXPECT_NE(station_bias({}, 9, "SSS").bearing_rad, station_bias({}, 9, "NNN").bearing_rad);
  EXPECT_NE(a.airborne_bearing_rad(), b.airborne_bearing_rad());
  // The estimate is the truth when there is no station.
  VorDmeError c({}, 9, 1);
  const LatLon t = test::origin_offset(-10, 3);
  c.update(rs, 0, 0);
  EXPECT_EQ(c.estimate(rs, t).lat_rad, t.lat_rad);
}

TEST(VorDmeError, SegmentWithoutStationUsesTheAlignedNextStation_T55_Fig12_24) {
  const LatLon vs = test::origin_offset(0, 0);
  const LatLon i1 = nav::rhumb_direct(vs, deg_to_rad(45), nm_to_m(20));
  const LatLon i2 = nav::rhumb_direct(i1, 0.0, nm_to_m(20));
  const LatLon vn = nav::rhumb_direct(i1, 0.0, nm_to_m(40));
  guidance::Route r;
  r.append_waypoint(vor("VS", vs));
  r.append_waypoint(test::wpt("INT1", i1));
  r.append_waypoint(test::wpt("INT2", i2));
  r.append_waypoint(vor("VN", vn));
  VorDmeError e({}, 1, 2);
  const guidance::RouteStations rs(r);
  e.update(rs, 1, nm_to_m(10));
  EXPECT_EQ(e.station(), 0);  // first segment: its only VOR/DME
  e.update(rs, 2, nm_to_m(10));
  EXPECT_EQ(e.station(), 3);  // middle: on the northern station's radial
  e.update(rs, 3, nm_to_m(10));
  EXPECT_EQ(e.station(), 3);
}

TEST(VorDmeError, AirborneBiasStatisticsOverManyAircraft) {
  const VorDmeErrorParams p;
  double s2 = 0, z2 = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const VorDmeError e(p, 11, static_cast<std::uint64_t>(i));
    s2 += e.airborne_bearing_rad() * e.airborne_bearing_rad();
    z2 += e.airborne_range_z() * e.airborne_range_z();
  }
  EXPECT_NEAR(std::sqrt(s2 / n), p.vor_air_sigma_rad, 0.03 * p.vor_air_sigma_rad);
  EXPECT_NEAR(std::sqrt(z2 / n), 1.0, 0.03);
}

TEST(IlsLocalizerError, ConversionAndSideOfTheShift_T60) {
  EXPECT_NEAR(m_to_nm(IlsLocalizerError::cross_track_m(nm_to_m(10), deg_to_rad(0.1))), 0.01745,
              1e-5);
  IlsErrorParams p;
  p.ground_sigma_rad = 0;  // airborne bias only
  const IlsBeamProfile flat(p, 1, "KJFK/04L");
  const IlsLocalizerError e(p, 1, 77);
  const LatLon antenna = test::origin_offset(0, 0);
  const double course = deg_to_rad(31);
  const LatLon truth = rhumb_direct(antenna, course + std::numbers::pi, nm_to_m(10));
  const Eigen::Vector2d d = rhumb_vector_ne_m(truth, e.estimate(flat, antenna, course, truth));
  const double right = d.dot(Eigen::Vector2d{std::cos(course + std::numbers::pi / 2),
                                             std::sin(course + std::numbers::pi / 2)});
  EXPECT_NEAR(right, nm_to_m(10) * e.airborne_rad(), 0.01);
  // Beyond the 18 nm service volume the estimate is the truth.
  const LatLon far = rhumb_direct(antenna, course + std::numbers::pi, nm_to_m(25));
  EXPECT_EQ(e.estimate(flat, antenna, course, far).lat_rad, far.lat_rad);
}

TEST(IlsLocalizerError, BeamBendsAreSpatialWithTheirSigmaAndCorrelationDistance_T61) {
  const IlsErrorParams p;
  const int n = 4000;
  double s2 = 0, c = 0;
  const double s0 = nm_to_m(5), lag = p.correlation_m;
  for (int i = 0; i < n; ++i) {
    const IlsBeamProfile prof(p, 2, "RWY" + std::to_string(i));
    const double a = prof.bend_rad(s0), b = prof.bend_rad(s0 + lag);
    s2 += a * a;
    c += a * b;
    EXPECT_EQ(prof.bend_rad(s0), prof.bend_rad(s0));  // a fixed point sees a fixed bend
  }
  EXPECT_NEAR(std::sqrt(s2 / n), p.ground_sigma_rad, 0.05 * p.ground_sigma_rad);
  EXPECT_NEAR(c / s2, std::exp(-1.0), kStatTol * std::exp(-1.0));
  // The same runway gives the same profile to every aircraft.
  EXPECT_EQ(IlsBeamProfile(p, 2, "KJFK/04L").bend_rad(s0),
            IlsBeamProfile(p, 2, "KJFK/04L").bend_rad(s0));
}

// The glide-slope error [PROPOSED, glide_slope_error_params]: the indicated path lies
// d (tan(gamma + B) - tan(gamma)) above the true one. With the ground bends off (sigma 0) only
// the receiver bias B_A is left, so the displacement must be exactly that geometry; nothing
// behind the antenna or beyond the 10 NM coverage.
TEST(IlsGlideSlopeError, DisplacementGeometryAndCoverage) {
  IlsErrorParams p = glide_slope_error_params();
  EXPECT_NEAR(units::rad_to_deg(p.ground_sigma_rad), 0.05, 1e-12);
  EXPECT_NEAR(units::m_to_nm(p.range_max_m), 10.0, 1e-12);
  p.ground_sigma_rad = 0.0;  // a flat profile: only the receiver bias
  const IlsBeamProfile flat(p, 3, "KJFK/04L/GS");
  const IlsGlideSlopeError e(p, 3, 42);
  const double gs = units::deg_to_rad(3.0), b = e.airborne_rad();
  EXPECT_NE(b, 0.0);
  EXPECT_LT(std::abs(b), 5 * p.air_sigma_rad);
  const double d = units::nm_to_m(5.0);
  EXPECT_NEAR(e.displacement_m(flat, d, gs), d * (std::tan(gs + b) - std::tan(gs)), 1e-9);
  EXPECT_EQ(e.displacement_m(flat, -10.0, gs), 0.0);
  EXPECT_EQ(e.displacement_m(flat, units::nm_to_m(10.5), gs), 0.0);
  // Independent of the localizer's receiver draw (its own stream): another aircraft differs.
  EXPECT_NE(IlsGlideSlopeError(p, 3, 43).airborne_rad(), b);
  EXPECT_EQ(IlsGlideSlopeError(p, 3, 42).airborne_rad(), b);
}

}  // namespace
}  // namespace tgf
