#include "adm/navigation/ils_error.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"

namespace tgf::nav {

IlsBeamProfile::IlsBeamProfile(const IlsErrorParams& p, std::uint64_t scenario_seed,
                               std::string_view runway_key) {
  if (!(p.ground_sigma_rad >= 0) || !(p.correlation_m > 0) || !(p.range_max_m > 0))
    throw Error("ILS error: sigma_G " + std::to_string(p.ground_sigma_rad) + " rad, correlation " +
                std::to_string(p.correlation_m) + " m or range " + std::to_string(p.range_max_m) +
                " m out of range");
  NavRandom rng(scenario_seed, stream_key(runway_key),
                static_cast<std::uint64_t>(ErrorStream::ils));
  const std::size_t n = static_cast<std::size_t>(p.range_max_m / kGrid_m) + 3;
  b_.resize(n);
  const double a = std::exp(-kGrid_m / p.correlation_m);
  const double g = p.ground_sigma_rad * std::sqrt(1 - a * a);
  b_[0] = p.ground_sigma_rad * rng.normal();  // stationary start
  for (std::size_t i = 1; i < n; ++i) b_[i] = a * b_[i - 1] + g * rng.normal();
}

double IlsBeamProfile::bend_rad(double s_m) const noexcept {
  const double x = std::max(0.0, s_m) / kGrid_m;
  const std::size_t i = std::min(static_cast<std::size_t>(x), b_.size() - 2);
  const double f = std::min(1.0, x - static_cast<double>(i));
  return b_[i] + f * (b_[i + 1] - b_[i]);
}

IlsLocalizerError::IlsLocalizerError(const IlsErrorParams& p, std::uint64_t scenario_seed,
                                     std::uint64_t aircraft_key)
    : p_(p) {
  NavRandom rng(scenario_seed, aircraft_key, static_cast<std::uint64_t>(ErrorStream::ils));
  air_ = p.air_sigma_rad * rng.normal();
}

LatLon IlsLocalizerError::estimate(const IlsBeamProfile& prof, const LatLon& antenna,
                                   double course_rad, const LatLon& truth) const noexcept {
  const Line l = rhumb_inverse(antenna, truth);
  // Inbound aircraft are on the reciprocal side of the antenna: along = distance out from it.
  const double along = l.s_m * std::cos(l.azi_rad - (course_rad + std::numbers::pi));
  if (along <= 0 || along > p_.range_max_m) return truth;
  const double r_ct = cross_track_m(along, prof.bend_rad(along) + air_);
  return rhumb_direct(truth, course_rad + 0.5 * std::numbers::pi, r_ct);
}

IlsErrorParams glide_slope_error_params() {
  IlsErrorParams p;
  p.ground_sigma_rad = units::deg_to_rad(0.05);
  p.correlation_m = units::nm_to_m(0.5);
  p.air_sigma_rad = units::deg_to_rad(0.02);
  p.range_max_m = units::nm_to_m(10.0);
  return p;
}

IlsGlideSlopeError::IlsGlideSlopeError(const IlsErrorParams& p, std::uint64_t scenario_seed,
                                       std::uint64_t aircraft_key)
    : p_(p) {
  NavRandom rng(scenario_seed, aircraft_key,
                static_cast<std::uint64_t>(ErrorStream::ils_glide_slope));
  air_ = p.air_sigma_rad * rng.normal();
}

double IlsGlideSlopeError::displacement_m(const IlsBeamProfile& prof, double d_gs_m,
                                          double gs) const noexcept {
  if (!(d_gs_m > 0) || d_gs_m > p_.range_max_m) return 0.0;
  const double b = prof.bend_rad(d_gs_m) + air_;
  return d_gs_m * (std::tan(gs + b) - std::tan(gs));
}

}  // namespace tgf::nav
