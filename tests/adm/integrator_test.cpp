// Integrator: the Heun/Euler facts of digest ch2 17.6, and whole flights checked against
// independent references: steady flight, a coordinated turn's radius measured on the WGS-84
// ellipsoid with GeographicLib geodesics, constant-wind drift as a GeographicLib rhumb line,
// fuel balance, pole and antimeridian crossings, random states inside the envelope.
#include "adm/dynamics/integrator.h"

#include <gtest/gtest.h>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/Rhumb.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "adm/atmosphere.h"
#include "adm/dynamics/equations_of_motion.h"
#include "adm/dynamics/heun.h"
#include "core/earth.h"
#include "core/error.h"
#include "adm/performance/performance.h"
#include "core/units.h"
#include "twin_jet_support.h"

namespace {

using namespace tgf;
using namespace tgf::dynamics;
using units::deg_to_rad;
using units::rad_to_deg;

AircraftState cruise_state(double lat_deg, double lon_deg, double h_m, double tas_mps,
                           double psi_deg) {
  AircraftState x;
  x.tas_mps = tas_mps;
  x.psi_rad = deg_to_rad(psi_deg);
  x.position = {deg_to_rad(lat_deg), deg_to_rad(lon_deg), h_m};
  x.mass_kg = 60000.0;
  return x;
}

// Digest ch2 17.6: x' = -x, x0 = 1, dt = 0.5: Heun 0.625, Euler 0.5.
TEST(Integrator, HeunAndEulerOnExponentialDecay_17_6) {
  auto f = [](double x) { return -x; };
  EXPECT_DOUBLE_EQ(heun_step(1.0, 0.5, f), 0.625);
  EXPECT_DOUBLE_EQ(euler_step(1.0, 0.5, f), 0.5);
  const Eigen::Vector3d v = heun_step(Eigen::Vector3d(1.0, 2.0, -4.0), 0.5,
                                      [](const Eigen::Vector3d& s) { return Eigen::Vector3d(-s); });
  EXPECT_DOUBLE_EQ(v[0], 0.625);
  EXPECT_DOUBLE_EQ(v[1], 1.25);
  EXPECT_DOUBLE_EQ(v[2], -2.5);
  // Second order: halving dt cuts the one-step error by about 8.
  const double e1 = std::abs(heun_step(1.0, 0.2, f) - std::exp(-0.2));
  const double e2 = std::abs(heun_step(1.0, 0.1, f) - std::exp(-0.1));
  EXPECT_NEAR(e1 / e2, 8.0, 0.3);
}

// Digest ch2 17.6: mu(k+1) = mu(k) + dt V_x / (R_mu + h) with step-start values; same for
// longitude (2.114), altitude and mass (2.147). Radii from the WGS-84 formulas written out here.
TEST(Integrator, EulerPositionAltitudeAndMassUseStepStartValues_17_6) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 0.5);
  AircraftState x = cruise_state(45.0, -73.0, 9000.0, 230.0, 30.0);
  x.gamma_rad = deg_to_rad(2.0);
  x.phi_rad = deg_to_rad(20.0);
  const WindField wind = WindField::constant(deg_to_rad(250.0), 35.0);
  const Environment env{&wind, 0.0};
  Controls u = test::trim(type, x);
  u.thrust_N *= 1.2;
  u.phi_des_rad = deg_to_rad(25.0);
  const AircraftState x0 = x;
  ASSERT_EQ(integ.step(env, u, x), StepStatus::ok);

  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double s = std::sin(x0.position.lat_rad);
  const double w = std::sqrt(1.0 - e2 * s * s);
  const double r_mu = a * (1.0 - e2) / (w * w * w);
  const double n_mu = a / w;
  const double vh = x0.tas_mps * std::cos(x0.gamma_rad);
  const double v_north = -35.0 * std::cos(deg_to_rad(250.0)) + vh * std::cos(x0.psi_rad);
  const double v_east = -35.0 * std::sin(deg_to_rad(250.0)) + vh * std::sin(x0.psi_rad);
  const double h = x0.position.h_m;
  EXPECT_NEAR(x.position.lat_rad, x0.position.lat_rad + 0.5 * v_north / (r_mu + h), 1e-15);
  EXPECT_NEAR(x.position.lon_rad,
              x0.position.lon_rad + 0.5 * v_east / ((n_mu + h) * std::cos(x0.position.lat_rad)),
              1e-15);
  EXPECT_NEAR(x.position.h_m, h + 0.5 * x0.tas_mps * std::sin(x0.gamma_rad), 1e-9);
  const double f_kgps =
      perf::fuel_flow_kgps(type, u.thrust_mode, u.config, u.thrust_N, x0.tas_mps, x0.position.h_m);
  EXPECT_GT(f_kgps, 0.0);
  EXPECT_NEAR(x.mass_kg, x0.mass_kg - 0.5 * f_kgps, 1e-9);
  // The roll update is the exact solution from (p, phi)(k) toward phi_des(k).
  double p = x0.p_radps, phi = x0.phi_rad;
  integ.roll().step(p, phi, u.phi_des_rad);
  EXPECT_DOUBLE_EQ(x.p_radps, p);
  EXPECT_DOUBLE_EQ(x.phi_rad, phi);
  // More thrust than trim: faster.
  EXPECT_GT(x.tas_mps, x0.tas_mps);
}

// Steady level flight at a FIXED trim C_L and thrust holds altitude and speed for 10 minutes.
// Fuel burn would change the weight and excite the phugoid, so this type burns none.
TEST(Integrator, SteadyLevelFlightAtFixedTrimHoldsForTenMinutes) {
  perf::AircraftType type = test::twin_jet();
  type.cf1 = type.cf3 = 0.0;  // no fuel flow
  const Integrator integ(type, 0.5);
  AircraftState x = cruise_state(-30.0, 100.0, 11000.0, 240.0, 200.0);
  const AircraftState x0 = x;
  const Controls u = test::trim(type, x);
  for (int k = 0; k < 1200; ++k) ASSERT_EQ(integ.step(Environment{}, u, x), StepStatus::ok);
  EXPECT_EQ(x.mass_kg, x0.mass_kg);
  EXPECT_NEAR(x.position.h_m, x0.position.h_m, 1e-6);  // [m]
  EXPECT_NEAR(x.tas_mps, x0.tas_mps, 1e-9);            // [m/s]
  EXPECT_NEAR(x.gamma_rad, 0.0, 1e-12);
  EXPECT_NEAR(x.psi_rad, x0.psi_rad, 1e-12);
}

// Steady level flight, re-trimmed each tick for the fuel burnt (as a perfect autopilot would),
// holds altitude and speed for 10 minutes: the step keeps the equilibrium of (2.90)-(2.92).
TEST(Integrator, SteadyLevelFlightHoldsAltitudeAndSpeedForTenMinutes) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 0.5);
  AircraftState x = cruise_state(40.0, 10.0, 10000.0, 230.0, 75.0);
  const AircraftState x0 = x;
  const Environment env{};
  for (int k = 0; k < 1200; ++k) ASSERT_EQ(integ.step(env, test::trim(type, x), x), StepStatus::ok);
  EXPECT_NEAR(x.position.h_m, x0.position.h_m, 1e-6);  // [m]
  EXPECT_NEAR(x.tas_mps, x0.tas_mps, 1e-9);            // [m/s]
  EXPECT_NEAR(x.gamma_rad, 0.0, 1e-12);
  EXPECT_NEAR(x.psi_rad, x0.psi_rad, 1e-12);
  EXPECT_LT(x.mass_kg, x0.mass_kg - 100.0);  // it did burn fuel
  // 600 s at 230 m/s along a rhumb line (heading constant, no wind): 138 km at 10 km, about
  // R / (R + h) of it on the ellipsoid (1e-4 relative). The azimuth is off by the first-order
  // Euler error of the longitude (6e-5 deg here; see ConstantWindDrifts... for its convergence).
  double s12, azi12;
  GeographicLib::Rhumb::WGS84().Inverse(
      rad_to_deg(x0.position.lat_rad), rad_to_deg(x0.position.lon_rad),
      rad_to_deg(x.position.lat_rad), rad_to_deg(x.position.lon_rad), s12, azi12);
  EXPECT_NEAR(azi12, 75.0, 2e-4);
  EXPECT_NEAR(s12, 230.0 * 600.0 * 6371e3 / (6371e3 + 10000.0), 230.0 * 600.0 * 1e-4);
}

// A steady coordinated level turn flies a circle of radius V^2 / (g tan(phi)) (digest ch2 4.4).
// Measured at sea level (so the track lies on the ellipsoid) over one full circle: the centre
// is fitted in a GeographicLib local tangent plane, then every distance from it is a geodesic.
// At the equator: psi is the heading from LOCAL north and (2.92) has no transport-rate term
// (seed 2.8, flat-earth dynamics), so away from the equator the circle drifts by about
// tan(lat) V / (R_earth omega) of its radius per radian turned (16 m per turn at 52 N here).
// The Euler polygon's circumradius exceeds R by (omega dt)^2 / 24 = 7e-6 R; allowed 1e-5 R.
TEST(Integrator, CoordinatedTurnRadiusIsVSquaredOverGTanPhi) {
  const auto& type = test::twin_jet();
  const double dt = 0.5;
  const Integrator integ(type, dt);
  const double v = 180.0, phi = deg_to_rad(25.0);
  AircraftState x = cruise_state(0.0, 4.0, 0.0, v, 10.0);
  x.phi_rad = phi;  // on the roll fixed point: p = 0, phi = phi_des
  const double radius_m = v * v / (units::kG0_mps2 * std::tan(phi));
  const double period_s = 2.0 * std::numbers::pi * v / (units::kG0_mps2 * std::tan(phi));
  const int steps = static_cast<int>(period_s / dt) + 1;

  const GeographicLib::LocalCartesian plane(0.0, 4.0, 0.0);
  std::vector<std::array<double, 2>> pts;  // lat, lon [deg]
  Eigen::MatrixXd A(steps, 3);
  Eigen::VectorXd b(steps);
  const Environment env{};
  for (int k = 0; k < steps; ++k) {
    ASSERT_EQ(integ.step(env, test::trim(type, x), x), StepStatus::ok);
    const double lat = rad_to_deg(x.position.lat_rad), lon = rad_to_deg(x.position.lon_rad);
    double e, n, u;
    plane.Forward(lat, lon, x.position.h_m, e, n, u);
    A(k, 0) = e;
    A(k, 1) = n;
    A(k, 2) = 1.0;
    b(k) = e * e + n * n;  // Kasa circle fit: e^2 + n^2 = 2 ce e + 2 cn n + c
    pts.push_back({lat, lon});
  }
  EXPECT_NEAR(x.position.h_m, 0.0, 1e-6);
  EXPECT_NEAR(rad_to_deg(x.phi_rad), 25.0, 1e-12);
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  double clat, clon, ch;
  plane.Reverse(c[0] / 2.0, c[1] / 2.0, 0.0, clat, clon, ch);
  const auto& geod = GeographicLib::Geodesic::WGS84();
  double sum = 0.0, max_dev = 0.0;
  for (const auto& p : pts) {
    double s12;
    geod.Inverse(clat, clon, p[0], p[1], s12);
    sum += s12;
    max_dev = std::max(max_dev, std::abs(s12 - radius_m));
  }
  const double mean_m = sum / static_cast<double>(pts.size());
  EXPECT_NEAR(mean_m, radius_m, 1e-5 * radius_m) << "expected " << radius_m << " m";
  EXPECT_LT(max_dev, 0.1);  // [m], every point of the circle
}

// A constant wind drifts the ground track by the wind vector: after t the aircraft is at
// (air velocity + wind) t along a rhumb line (constant north/east velocity), measured with
// GeographicLib::Rhumb on the ellipsoid. Sea level, so the path lies on the ellipsoid. The
// remaining error is the first-order Euler error of (2.147) (0.2 m over 122 km at dt = 0.5 s),
// and it halves with dt.
struct DriftError {
  double distance_m, azimuth_deg, heading_deg, height_m;
};
DriftError wind_drift_error(double dt) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, dt);
  const double v = 200.0, psi_deg = 30.0, from_deg = 300.0, wind_mps = 40.0;
  const WindField wind = WindField::constant(deg_to_rad(from_deg), wind_mps);
  const Environment env{&wind, 0.0};
  AircraftState x = cruise_state(35.0, 139.0, 0.0, v, psi_deg);
  const double t = 600.0;
  const int steps = static_cast<int>(std::lround(t / dt));
  for (int k = 0; k < steps; ++k) {
    if (integ.step(env, test::trim(type, x), x) != StepStatus::ok) return {1e9, 1e9, 1e9, 1e9};
  }
  const double vn = v * std::cos(deg_to_rad(psi_deg)) - wind_mps * std::cos(deg_to_rad(from_deg));
  const double ve = v * std::sin(deg_to_rad(psi_deg)) - wind_mps * std::sin(deg_to_rad(from_deg));
  double s12, azi12;
  GeographicLib::Rhumb::WGS84().Inverse(35.0, 139.0, rad_to_deg(x.position.lat_rad),
                                        rad_to_deg(x.position.lon_rad), s12, azi12);
  return {s12 - std::hypot(vn, ve) * t, azi12 - rad_to_deg(std::atan2(ve, vn)),
          rad_to_deg(x.psi_rad) - psi_deg, x.position.h_m};
}

TEST(Integrator, ConstantWindDriftsTheTrackByTheWindVector) {
  const DriftError e = wind_drift_error(0.5);
  EXPECT_LT(std::abs(e.distance_m), 0.5);  // over ~122 km
  EXPECT_LT(std::abs(e.azimuth_deg), 2e-4);
  EXPECT_NEAR(e.heading_deg, 0.0, 1e-9);  // the heading does not change; only the track drifts
  EXPECT_NEAR(e.height_m, 0.0, 1e-6);
  const DriftError half = wind_drift_error(0.25);
  EXPECT_NEAR(e.distance_m / half.distance_m, 2.0, 0.1);  // first order in dt
  EXPECT_NEAR(e.azimuth_deg / half.azimuth_deg, 2.0, 0.1);
}

// The mass lost equals the fuel flow integrated over the flight (BADA fuel law through
// perf::fuel_flow_kgps, evaluated here from the step-start state of every step).
TEST(Integrator, MassLostEqualsIntegratedFuelFlow) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 0.5);
  AircraftState x = cruise_state(48.0, 2.0, 1500.0, 150.0, 270.0);
  x.gamma_rad = deg_to_rad(4.0);
  const Environment env{};
  const double m0 = x.mass_kg;
  double burnt_kg = 0.0;
  for (int k = 0; k < 1200; ++k) {
    Controls u = test::trim(type, x);
    u.thrust_mode = k < 600 ? perf::ThrustMode::climb : perf::ThrustMode::cruise;
    u.thrust_N *= 1.05;
    burnt_kg += 0.5 * perf::fuel_flow_kgps(type, u.thrust_mode, u.config, u.thrust_N, x.tas_mps,
                                           x.position.h_m);
    ASSERT_EQ(integ.step(env, u, x), StepStatus::ok);
  }
  EXPECT_GT(burnt_kg, 500.0);
  EXPECT_NEAR(m0 - x.mass_kg, burnt_kg, 1e-9 * m0);
}

TEST(Integrator, FuelBurnStopsAtMinimumMass) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 10.0);
  AircraftState x = cruise_state(0.0, 0.0, 3000.0, 200.0, 0.0);
  x.mass_kg = type.m_min_kg + 1.0;
  Controls u = test::trim(type, x);
  ASSERT_EQ(integ.step(Environment{}, u, x), StepStatus::ok);
  EXPECT_EQ(x.mass_kg, type.m_min_kg);
  ASSERT_EQ(integ.step(Environment{}, u, x), StepStatus::ok);
  EXPECT_EQ(x.mass_kg, type.m_min_kg);
}

// Heading wraps to [0, 2 pi) and longitude to (-pi, pi] when flying east across 180 deg.
TEST(Integrator, CrossesTheAntimeridianAndWrapsHeading) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 0.5);
  AircraftState x = cruise_state(-20.0, 179.95, 0.0, 250.0, 90.0);
  x.psi_rad = deg_to_rad(359.99);  // a hair left of north ...
  x.phi_rad = deg_to_rad(15.0);    // ... turning right through north
  const Environment env{};
  double prev_lat = -20.0, prev_lon = 179.95;
  double max_jump_m = 0.0;
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(integ.step(env, test::trim(type, x), x), StepStatus::ok);
    ASSERT_GE(x.psi_rad, 0.0);
    ASSERT_LT(x.psi_rad, 2.0 * std::numbers::pi);
    ASSERT_GT(x.position.lon_rad, -std::numbers::pi);
    ASSERT_LE(x.position.lon_rad, std::numbers::pi);
    double s12;
    const double lat = rad_to_deg(x.position.lat_rad), lon = rad_to_deg(x.position.lon_rad);
    GeographicLib::Geodesic::WGS84().Inverse(prev_lat, prev_lon, lat, lon, s12);
    max_jump_m = std::max(max_jump_m, std::abs(s12 - 125.0));
    prev_lat = lat;
    prev_lon = lon;
  }
  EXPECT_LT(rad_to_deg(x.position.lon_rad), 0.0);  // now in the western hemisphere
  EXPECT_LT(max_jump_m, 0.05);                     // every step 250 m/s * 0.5 s along the surface
}

// Over the pole: the flight continues down the far meridian with the heading turned by pi.
TEST(Integrator, FliesOverThePoleWithoutNaN) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 0.5);
  AircraftState x = cruise_state(89.995, 30.0, 0.0, 250.0, 0.0);
  const Environment env{};
  double prev_lat = 89.995, prev_lon = 30.0;
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(integ.step(env, test::trim(type, x), x), StepStatus::ok);
    const double lat = rad_to_deg(x.position.lat_rad), lon = rad_to_deg(x.position.lon_rad);
    ASSERT_LE(lat, 90.0);
    double s12;
    GeographicLib::Geodesic::WGS84().Inverse(prev_lat, prev_lon, lat, lon, s12);
    EXPECT_NEAR(s12, 125.0, 0.01) << "step " << k;
    prev_lat = lat;
    prev_lon = lon;
  }
  EXPECT_NEAR(rad_to_deg(x.position.lon_rad), -150.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(x.psi_rad), 180.0, 1e-9);
  EXPECT_LT(rad_to_deg(x.position.lat_rad), 89.99);
}

bool all_finite(const AircraftState& x) {
  return std::isfinite(x.tas_mps) && std::isfinite(x.gamma_rad) && std::isfinite(x.psi_rad) &&
         std::isfinite(x.p_radps) && std::isfinite(x.phi_rad) &&
         std::isfinite(x.position.lat_rad) && std::isfinite(x.position.lon_rad) &&
         std::isfinite(x.position.h_m) && std::isfinite(x.mass_kg);
}

// Random states and controls inside the envelope, and its singular corners (V = 0, vertical
// flight, the poles, the antimeridian), never produce NaN or infinity. Fixed seed.
TEST(Integrator, RandomStatesAndControlsStayFinite) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 0.5);
  std::mt19937_64 rng(20261212);
  auto uni = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const WindField wind({{0.0, deg_to_rad(200.0), 5.0},
                        {3000.0, deg_to_rad(250.0), 30.0},
                        {9000.0, deg_to_rad(280.0), 70.0},
                        {12000.0, deg_to_rad(270.0), 40.0}});
  int steps = 0;
  for (int a = 0; a < 200; ++a) {
    AircraftState x;
    x.tas_mps = uni(40.0, 280.0);
    x.gamma_rad = deg_to_rad(uni(-15.0, 15.0));
    x.psi_rad = uni(0.0, 2.0 * std::numbers::pi);
    x.p_radps = deg_to_rad(uni(-10.0, 10.0));
    x.phi_rad = deg_to_rad(uni(-35.0, 35.0));
    x.position = {deg_to_rad(uni(-90.0, 90.0)), deg_to_rad(uni(-180.0, 180.0)),
                  uni(-300.0, 13000.0)};
    x.mass_kg = uni(type.m_min_kg, type.m_max_kg);
    switch (a % 8) {  // the singular corners of digest ch2 15.1
      case 0:
        x.tas_mps = 0.0;
        break;
      case 1:
        x.gamma_rad = deg_to_rad(89.99);
        break;
      case 2:
        x.position.lat_rad = std::numbers::pi / 2.0;
        break;
      case 3:
        x.position.lat_rad = -std::numbers::pi / 2.0;
        break;
      case 4:
        x.position.lon_rad = std::numbers::pi;
        break;
      case 5:
        x.position.h_m = 25000.0;
        break;  // above the modelled ISA
      default:
        break;
    }
    const Environment env{&wind, uni(-20.0, 25.0)};
    for (int k = 0; k < 50; ++k) {
      Controls u;
      u.thrust_N = uni(0.0, 250e3);
      u.cl = uni(-0.2, 1.6);
      u.phi_des_rad = deg_to_rad(uni(-35.0, 35.0));
      u.config = static_cast<perf::Config>(static_cast<int>(uni(0.0, 4.999)));
      u.gear_down = uni(0.0, 1.0) < 0.3;
      u.spoiler_fraction = uni(0.0, 1.0) < 0.7 ? 0.0 : uni(0.0, 1.0);
      u.thrust_mode = static_cast<perf::ThrustMode>(static_cast<int>(uni(0.0, 2.999)));
      ASSERT_EQ(integ.step(env, u, x), StepStatus::ok) << "aircraft " << a << " step " << k;
      ASSERT_TRUE(all_finite(x)) << "aircraft " << a << " step " << k;
      ASSERT_GE(x.tas_mps, 0.0);
      ASSERT_LE(std::abs(x.gamma_rad), limits::kMaxAbsGamma_rad);
      ASSERT_LE(std::abs(x.position.lat_rad), std::numbers::pi / 2.0);
      ++steps;
    }
  }
  EXPECT_EQ(steps, 10000);
}

// The step shares sin/cos between the RK2 stages and (2.74) (issue 12): it must give the bits
// of the textbook form, heun_step over flight_path_rates(AeroInputs) and ground_velocity(), in
// calm air, in constant wind and with shear.
TEST(Integrator, SharedTrigonometryGivesTheBitsOfTheTextbookStep) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 0.1);
  std::mt19937_64 rng(20261212);
  auto uni = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const WindField sheared({{0.0, deg_to_rad(200.0), 5.0}, {9000.0, deg_to_rad(280.0), 70.0}});
  const WindField constant = WindField::constant(deg_to_rad(250.0), 20.0);
  const WindField* winds[] = {nullptr, &constant, &sheared};
  for (int a = 0; a < 3000; ++a) {
    AircraftState x;
    x.tas_mps = uni(60.0, 260.0);
    x.gamma_rad = deg_to_rad(uni(-8.0, 8.0));
    x.psi_rad = uni(0.0, 2.0 * std::numbers::pi);
    x.p_radps = deg_to_rad(uni(-5.0, 5.0));
    x.phi_rad = deg_to_rad(uni(-30.0, 30.0));
    x.position = {deg_to_rad(uni(-80.0, 80.0)), deg_to_rad(uni(-179.0, 179.0)),
                  uni(0.0, 12000.0)};
    x.mass_kg = uni(type.m_min_kg, type.m_max_kg);
    const Environment env{winds[a % 3], uni(-20.0, 20.0)};
    Controls u;
    u.thrust_N = uni(0.0, 150e3);
    u.cl = uni(0.0, 1.2);
    u.phi_des_rad = deg_to_rad(uni(-30.0, 30.0));

    // The textbook form.
    const atmosphere::Conditions air = atmosphere::conditions(x.position.h_m, env.dT_K);
    const WindSample w = env.wind_at(x.position.h_m);
    const AeroInputs aero{u.thrust_N, u.cl,
                          perf::drag_coefficient(type, u.config, u.cl, u.gear_down, 0.0),
                          air.rho_kgpm3, type.wing_area_m2};
    const Eigen::Vector3d x1 = heun_step(
        Eigen::Vector3d(x.tas_mps, x.gamma_rad, x.psi_rad), 0.1, [&](const Eigen::Vector3d& s) {
          const FlightPathRates r =
              flight_path_rates(FlightPath{s[0], s[1], s[2]}, x.phi_rad, x.mass_kg, aero, w);
          return Eigen::Vector3d(r.tas_dot_mps2, r.gamma_dot_radps, r.psi_dot_radps);
        });
    const GroundVelocity v = ground_velocity(FlightPath{x.tas_mps, x.gamma_rad, x.psi_rad}, w);
    const earth::GeodeticRates g = earth::geodetic_rates(x.position, v.north_mps, v.east_mps);

    AircraftState n = x;
    ASSERT_EQ(integ.step(env, u, n), StepStatus::ok);
    ASSERT_EQ(n.tas_mps, x1[0]) << a;
    ASSERT_EQ(n.gamma_rad, x1[1]) << a;
    ASSERT_EQ(n.psi_rad, units::wrap_2pi(x1[2])) << a;
    ASSERT_EQ(n.position.lat_rad, x.position.lat_rad + 0.1 * g.lat_rate_radps) << a;
    ASSERT_EQ(n.position.lon_rad, units::wrap_pi(x.position.lon_rad + 0.1 * g.lon_rate_radps));
    ASSERT_EQ(n.position.h_m, x.position.h_m + 0.1 * v.up_mps) << a;
    // and the overload with the conditions at hand
    AircraftState n2 = x;
    ASSERT_EQ(integ.step(env, u, n2, air), StepStatus::ok);
    ASSERT_EQ(std::memcmp(&n, &n2, sizeof n), 0) << a;
  }
}

TEST(Integrator, NonFiniteControlsLeaveTheStateUnchanged) {
  const auto& type = test::twin_jet();
  const Integrator integ(type, 0.5);
  AircraftState x = cruise_state(10.0, 20.0, 5000.0, 200.0, 45.0);
  const AircraftState before = x;
  Controls u = test::trim(type, x);
  u.thrust_N = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(integ.step(Environment{}, u, x), StepStatus::non_finite);
  EXPECT_EQ(std::memcmp(&x, &before, sizeof x), 0);
}

// The usage example of adm/dynamics/integrator.h, compiled.
TEST(Integrator, HeaderUsageExample) {
  const auto& type = test::twin_jet();
  const WindField wind = WindField::constant(deg_to_rad(270.0), 20.0);
  AircraftState state = cruise_state(45.0, 5.0, 9000.0, 220.0, 90.0);
  long non_finite_count = 0;

  const dynamics::Integrator integ(type, 0.5);  // validates the type, throws tgf::Error
  dynamics::Environment env{&wind, /*dT_K=*/0.0};
  dynamics::Controls u{.thrust_N = 40e3, .cl = 0.45, .phi_des_rad = 0.3};
  if (integ.step(env, u, state) != dynamics::StepStatus::ok) ++non_finite_count;

  EXPECT_EQ(non_finite_count, 0);
  EXPECT_GT(state.phi_rad, 0.0);
}

TEST(Integrator, RejectsBadTypeOrStepNamingTheField) {
  perf::AircraftType t = test::twin_jet();
  EXPECT_THROW(Integrator(t, 0.0), Error);
  EXPECT_THROW(Integrator(t, -0.5), Error);
  EXPECT_THROW(Integrator(t, std::numeric_limits<double>::quiet_NaN()), Error);
  t.roll_zeta = -1.0;
  try {
    Integrator bad(t, 0.5);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("roll_zeta"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("TWINJET"), std::string::npos) << e.what();
  }
  t = test::twin_jet();
  t.wing_area_m2 = 0.0;
  try {
    Integrator bad(t, 0.5);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wing_area_m2"), std::string::npos) << e.what();
  }
}

}  // namespace
