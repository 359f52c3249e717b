#pragma once
/// ILS localizer error: the beam-bend ground error as a SPATIAL first-order Gauss-Markov
/// process along the approach, plus an airborne receiver bias; the angular error becomes a
/// cross-track shift of the position estimate.                   Seed 9.3 ([9:1.24]-[9:1.29]).
///
///   r_CT = r_IT B_I,  B_I = B_I,G(s) + B_I,A                                [9:1.24]-[9:1.25]
///   B_G(k+1) = exp(-beta_s ds) B_G(k) + sigma_G sqrt(1 - exp(-2 beta_s ds)) w   (exact form of
///   [9:1.26]; s = distance from the localizer antenna)
/// Bends belong to the runway [PROPOSED, digest 6.5]: IlsBeamProfile is generated once per
/// runway from (scenario seed, runway id) on a 0.02 nm grid, so every aircraft on the localizer
/// sees the same profile; B_I,A is drawn once per aircraft. No numbers survive in the seed:
/// sigma_G 0.10 deg, 1/beta_s 0.5 nm, sigma_A 0.03 deg, service range 18 nm are [PROPOSED].
/// The localizer antenna is at the far end of the runway (threshold + length along the course).
/// The shift is + to the right of the course looking inbound.
/// Units: [m], [rad]. Tests: tests/adm/nav_error_models_test.cpp (T60, T61).

#include <cstdint>
#include <string_view>
#include <vector>

#include "adm/navigation/geodesy.h"
#include "adm/navigation/nav_random.h"
#include "core/units.h"

namespace tgf::nav {

struct IlsErrorParams {
  double ground_sigma_rad = units::deg_to_rad(0.10);  ///< [PROPOSED]
  double correlation_m = units::nm_to_m(0.5);         ///< [PROPOSED] 1/beta_s
  double air_sigma_rad = units::deg_to_rad(0.03);     ///< [PROPOSED]
  double range_max_m = units::nm_to_m(18.0);          ///< [PROPOSED] service volume
};

/// One runway's beam-bend profile B_G(s), s from the localizer antenna [m] -> [rad].
class IlsBeamProfile {
 public:
  IlsBeamProfile(const IlsErrorParams& p, std::uint64_t scenario_seed, std::string_view runway_key);
  double bend_rad(double s_m) const noexcept;
  static constexpr double kGrid_m = units::nm_to_m(0.02);

 private:
  std::vector<double> b_;
};

/// ILS glide-slope error [PROPOSED: seed 9.3 models only the localizer; the glide slope gets
/// the same structure]: a spatial beam-bend profile per runway (keyed "<runway>/GS", s = distance
/// from the glide-slope antenna) plus an airborne bias per aircraft, an angular error B of the
/// indicated path, which lies d_GS (tan(gamma_GS + B) - tan(gamma_GS)) above the true one.
/// Numbers: sigma_G 0.05 deg, sigma_A 0.02 deg, 1/beta_s 0.5 nm, coverage 10 NM: ICAO Annex 10
/// Vol I 3.1.5.4 limits Cat I glide-path bends to 30 uA (95 %), about 0.14 deg at 0.0875 DDM per
/// 0.12 gamma_GS, and real bends stay well inside the limit; 3.1.5.3.1 gives the 10 NM coverage.
IlsErrorParams glide_slope_error_params();

class IlsGlideSlopeError {
 public:
  IlsGlideSlopeError(const IlsErrorParams& p, std::uint64_t scenario_seed,
                     std::uint64_t aircraft_key);
  /// Height of the indicated glide path above the true one at distance d_gs_m from the
  /// glide-slope antenna [m]; 0 behind the antenna or beyond the coverage.
  double displacement_m(const IlsBeamProfile& prof, double d_gs_m,
                        double gs_angle_rad) const noexcept;
  double airborne_rad() const { return air_; }

 private:
  IlsErrorParams p_;
  double air_ = 0;
};

class IlsLocalizerError {
 public:
  IlsLocalizerError(const IlsErrorParams& p, std::uint64_t scenario_seed,
                    std::uint64_t aircraft_key);
  /// [9:1.24]: cross-track error for in-track range r_IT [m] with a given ground bend.
  static double cross_track_m(double r_it_m, double b_i_rad) { return r_it_m * b_i_rad; }
  /// The estimate of a true position on the localizer of a runway whose antenna is at
  /// `antenna` and whose landing course is `course_rad`: unchanged beyond the service range or
  /// behind the antenna.
  LatLon estimate(const IlsBeamProfile& prof, const LatLon& antenna, double course_rad,
                  const LatLon& truth) const noexcept;
  double airborne_rad() const { return air_; }

 private:
  IlsErrorParams p_;
  double air_ = 0;
};

}  // namespace tgf::nav
