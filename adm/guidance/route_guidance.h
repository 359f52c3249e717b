#pragma once
/// One aircraft's navigation and lateral route guidance: the navigation model turns the TRUE
/// position into the ESTIMATED one (perfect, GPS or VOR/DME), the flight technical error is
/// added while route following, the route manager computes the lateral target, and the target
/// goes to the aircraft's control laws through Aircraft::set_lateral().
///                                        Seed 8.3 (data flow of the manager), 9 (navigation), 11.
///
/// Per tick, before Aircraft::step(): update(ac, env). The dynamics keep the true position (it
/// goes on the wire); only guidance sees the estimate (seed 9 intro). Order (digest 4): estimate,
/// FTE (only while route following tracks a path), manager, set_lateral.
/// In heading hold the aircraft's own heading target is left alone (HDG commands go straight to
/// Aircraft::command_heading), except once when the route ends or is cleared, when the present
/// heading is commanded. A pilot HDG command should also call manager().hold_heading() so that
/// route capture stops.
/// Errors are seeded per aircraft from (scenario seed, callsign) and switchable per scenario and
/// per aircraft through NavConfig; each model has its own random stream, so a model that is off
/// is neither built nor stepped. update() never throws or allocates.
/// ILS (seed 9.3, 11.3, 10.2.2.2): with a localizer set (ils_approach(), or set_localizer() for a
/// route that ends at a runway threshold, see localizer.h) the aircraft is "on the localizer"
/// while the active or capture leg is the route's last, the localizer's CF leg, and it is inside
/// the coverage. There the position estimate comes from the ILS localizer model (beam bends of
/// the runway + the aircraft's receiver bias; the truth when NavConfig::ils_error is off) instead
/// of GPS/VOR, and the FTE is the ILS bearing wander (11.3), d_s = distance to the threshold.
/// With ils_error on the glide slope is perturbed too: each update on the localizer feeds the
/// ILS glide-slope displacement (nav::IlsGlideSlopeError, the runway's glide-slope bends + the
/// aircraft's receiver bias) to Aircraft::set_glide_slope_error (0 elsewhere).
/// Cleared for the ILS while following a route that ends on the localizer (the last leg, before
/// it is active), each update feeds the distance to the threshold along the route (seed 10.7,
/// vertical/route_distance.h; r_t from the ground speed and the nominal bank) to
/// Aircraft::set_route_distance_to_runway; otherwise NaN (the vectored distance, 10.8-10.9).
/// When the localizer leg ends at the threshold the runway course is held (the aircraft's
/// landing sequence flies the flare and rollout).
/// Holds (seed 8.3.3; holding_pattern.h): while the manager holds, the aircraft flies at most the
/// hold's speed (commanded in the HoldSpec, else the ICAO limit at its altitude, re-evaluated as
/// it changes); a speed command given during the hold releases it, and on leaving the hold the
/// speed request from before is restored (when the hold had changed it and no SPD came).
/// Tests: tests/adm/route_guidance_test.cpp (the real Aircraft on a route, with errors on/off),
/// tests/adm/localizer_test.cpp (localizer intercept, tracking and error statistics).

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "adm/aircraft.h"
#include "adm/guidance/lateral/route_manager.h"
#include "adm/guidance/localizer.h"
#include "adm/navigation/flight_technical_error.h"
#include "adm/navigation/gps_error.h"
#include "adm/navigation/ils_error.h"
#include "adm/navigation/vor_dme_error.h"
#include "core/enum_names.h"

namespace tgf::guidance {

enum class NavSource : std::uint8_t { perfect, gps, vor_dme };
inline constexpr EnumNames<NavSource, 3> kNavSourceNames{
    {{{NavSource::perfect, "perfect"}, {NavSource::gps, "gps"}, {NavSource::vor_dme, "vor_dme"}}}};
constexpr const auto& enum_names(NavSource) { return kNavSourceNames; }
constexpr std::string_view to_string(NavSource n) { return kNavSourceNames.name(n); }

struct NavConfig {
  NavSource source = NavSource::perfect;
  nav::FteKind fte = nav::FteKind::none;
  bool ils_error = false;  ///< on the localizer: ILS beam bends + receiver bias (else the truth)
  std::uint64_t scenario_seed = 1;
  nav::GpsErrorParams gps;
  nav::VorDmeErrorParams vor_dme;
  nav::FteParams fte_params;
  nav::IlsErrorParams ils;
  nav::IlsErrorParams ils_glide_slope = nav::glide_slope_error_params();
  LocalizerCoverage coverage;
};

class RouteGuidance {
 public:
  /// Throws tgf::Error on invalid error-model parameters.
  RouteGuidance(const NavConfig& cfg, std::string_view callsign, double dt_s,
                const GuidanceParams& gp = {});
  /// The same with a configuration shared by many aircraft (cfg not null): the server's flights
  /// share one per scenario and nav choice rather than holding 300 bytes each.
  RouteGuidance(std::shared_ptr<const NavConfig> cfg, std::string_view callsign, double dt_s,
                const GuidanceParams& gp = {});

  RouteManager& manager() { return manager_; }
  const RouteManager& manager() const { return manager_; }

  /// ILS command: the route becomes the localizer leg alone and the aircraft holds psi_rad (its
  /// intercept vector) until it merges onto the localizer (vectored capture, seed 8.3.2.3).
  /// Allocates (the runway's beam profile); call between ticks.
  InterceptReport ils_approach(const Localizer& loc, double psi_rad);
  /// The localizer the present route ends on (after end_on_localizer), or nullopt to drop it.
  /// Call after every route change (a route not ending on it simply never reaches it).
  void set_localizer(std::optional<Localizer> loc);
  const std::optional<Localizer>& localizer() const { return loc_; }
  /// Seed 10.7: along the route from the last update's position to the localizer's threshold
  /// while following (or capturing) a route whose last leg is the localizer and is not yet
  /// active; NaN otherwise. Allocation-free.
  double route_distance_to_localizer_m() const noexcept;
  /// True when the last update navigated on the localizer (ILS estimate and ILS FTE).
  bool on_localizer() const { return on_loc_; }

  /// One tick: estimate, FTE, guidance, Aircraft::set_lateral. noexcept, allocation-free.
  void update(Aircraft& ac, const dynamics::Environment& env) noexcept;

  /// The guidance input of the last update (estimated position, kinematics, FTE).
  const GuidanceInput& last_input() const { return in_; }
  /// The input a command between ticks should judge by: the kinematics of the aircraft's
  /// present state, the last estimated position (the true one before the first update).
  GuidanceInput present_input(const Aircraft& ac, const dynamics::Environment& env) const;
  /// The speed the hold has the aircraft fly (CAS [m/s]; 0: none, or released by a SPD).
  double holding_speed_cas_mps() const { return hold_cas_mps_; }
  const NavConfig& config() const { return *cfg_; }
  /// Ticks whose guidance target was not finite and was dropped (the aircraft kept its last).
  long faults() const { return faults_; }

 private:
  bool localizer_leg_active() const noexcept;
  void kinematics(const Aircraft& ac, const dynamics::Environment& env,
                  GuidanceInput& in) const noexcept;
  void holding_speed(Aircraft& ac, GuidanceMode mode) noexcept;

  std::shared_ptr<const NavConfig> cfg_;  ///< never null
  RouteManager manager_;
  // Only the error models cfg_ switches on exist (the others are validated and dropped at
  // construction): together they are 970 bytes, and most aircraft fly with none of them.
  std::unique_ptr<nav::GpsError> gps_;             ///< source gps
  std::unique_ptr<nav::VorDmeError> vor_;          ///< source vor_dme
  std::unique_ptr<nav::FlightTechnicalError> fte_;  ///< fte != none
  std::unique_ptr<nav::IlsLocalizerError> ils_;    ///< ils_error
  std::unique_ptr<nav::IlsGlideSlopeError> gs_;    ///< ils_error
  std::optional<Localizer> loc_;
  std::optional<nav::IlsBeamProfile> beam_;
  std::optional<nav::IlsBeamProfile> gs_beam_;  ///< the runway's glide-slope bends
  bool on_loc_ = false;
  GuidanceInput in_;
  GuidanceMode prev_mode_ = GuidanceMode::heading_hold;
  long faults_ = 0;
  bool updated_ = false;
  // Holding speed (seed 8.3.3, ICAO Doc 8168): what the hold commanded, and the speed request
  // it replaced (restored on leaving the hold unless a SPD came in between).
  double hold_cas_mps_ = 0, hold_mach_ = 0;
  bool hold_speed_released_ = false;
  control::SpeedRequest before_hold_;
};

}  // namespace tgf::guidance
