#pragma once
/// Flight: one aircraft in the running simulation: the ADM aircraft, its identity on the
/// scope (callsign, type, transponder) and its DIS publishing state.
///
/// The simulation keeps flights in a vector that changes only between ticks; during a tick each
/// worker thread touches only its own flights (step, DIS update), so a Flight needs no lock.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adm/aircraft.h"
#include "adm/guidance/route_guidance.h"
#include "adm/guidance/vertical/vertical_guidance.h"
#include "dis/entity_updater.h"
#include "server/pending_condition.h"

namespace tgf::server {

struct Flight {
  Flight(std::string callsign_, const AircraftModel& model, const dynamics::AircraftState& initial,
         const dynamics::Environment& env, const dis::DisSettings& dis_settings,
         std::uint16_t entity_number_, const dis::EntityType& entity_type,
         std::shared_ptr<const guidance::NavConfig> nav)
      : callsign(std::move(callsign_)),
        aircraft(model, initial, env),
        guidance(std::move(nav), callsign, model.dt_s()),
        vertical(model.type(), model.global()),
        dis(dis_settings, entity_number_, entity_type, callsign),
        entity_number(entity_number_) {}
  /// Parked at a runway threshold (CRE callsign type AIRPORT/RWY), waiting for TAKEOFF.
  Flight(std::string callsign_, const AircraftModel& model, const RunwayPosition& rwy,
         std::string runway_key, double mass_kg, const dynamics::Environment& env,
         const dis::DisSettings& dis_settings, std::uint16_t entity_number_,
         const dis::EntityType& entity_type, std::shared_ptr<const guidance::NavConfig> nav)
      : callsign(std::move(callsign_)),
        aircraft(model, rwy, mass_kg, env),
        guidance(std::move(nav), callsign, model.dt_s()),
        vertical(model.type(), model.global()),
        dis(dis_settings, entity_number_, entity_type, callsign),
        entity_number(entity_number_),
        runway(std::move(runway_key)) {}

  /// Between ticks, after Aircraft::step(): a heading given before the take-off is engaged once
  /// the aircraft is airborne (the adm contract, aircraft.h), unless a route took over since.
  void engage_after_takeoff() noexcept {
    if (!heading_after_takeoff || aircraft.phase() != FlightPhase::airborne) return;
    if (guidance.manager().mode() == guidance::GuidanceMode::heading_hold)
      aircraft.set_lateral(*heading_after_takeoff);  // finite: checked by command_heading
    heading_after_takeoff.reset();
  }

  std::string callsign;
  Aircraft aircraft;
  guidance::RouteGuidance guidance;  ///< navigation errors + lateral route guidance (seed 8, 9)
  vertical::VerticalGuidance vertical;  ///< the route's crossing restrictions flown (seed 10.3)
  dis::EntityUpdater dis;
  std::uint16_t entity_number;
  dis::Transponder transponder;
  double ident_until_s = -1.0;  ///< simulation time at which the IDENT (SPI) pulse ends
  std::uint64_t non_finite_steps = 0;
  std::string runway;  ///< "KJFK/22R" for an aircraft created on a runway, else empty
  /// ORIG and DEST as given (BlueSky's FMS bookkeeping; POS reports them).
  std::string origin, destination;
  /// DEST to an airport: the ILS clearance is given 30 nm along the route from the threshold
  /// or when the route's localizer leg becomes active (Simulation::engage_destination_approaches,
  /// between ticks).
  bool approach_on_final = false;
  /// ATALT/ATSPD/ATDIST conditions pending on this aircraft (conditional_commands.h).
  std::vector<PendingCondition> conditions;
  /// Inside the deletion area at its last check (AREA: leaving it deletes the aircraft).
  bool inside_area = false;
  /// A heading commanded before the aircraft was airborne (HDG while parked or climbing out).
  std::optional<control::LateralCommand> heading_after_takeoff;
};

}  // namespace tgf::server
