#pragma once
/// SimulationContext: what a simulation verb's handler may read and change, and nothing more:
/// the traffic, the airspace, the run state and the DIS output (for DEL's final PDUs), plus
/// what a new flight is given (seed, DIS settings). Simulation::apply builds one per command;
/// a test builds one from the parts alone (tests/server/*_commands_test.cpp), so a verb can be
/// tested without a whole simulation.
///
/// Handlers run on the simulation thread between ticks. Each checks everything before its
/// first change, so an ERR reply means nothing changed; a tgf::Error thrown by a handler is
/// answered REJECTED (see command_spec.cpp's dispatch).

#include <cstdint>
#include <optional>
#include <string>

#include "dis/entity_updater.h"
#include "server/airspace.h"
#include "server/command.h"
#include "server/dis_output.h"
#include "server/reply.h"
#include "server/run_state.h"
#include "server/traffic.h"

namespace tgf::server {

struct SimulationContext {
  Traffic& traffic;
  Airspace& airspace;
  RunState& run;
  DisOutput& dis;
  std::uint64_t seed;                  ///< base seed of the per-aircraft random processes
  const dis::DisSettings& dis_settings;  ///< what a new flight publishes with
};

namespace commands {

/// Sends a flight's final, deactivated PDUs (before it is removed, or at shutdown).
void retire(SimulationContext& ctx, Flight& f);

/// The flight called `callsign`, or the UNKNOWN_CALLSIGN reply in `error`.
Flight* find_flight(SimulationContext& ctx, const std::string& callsign, Reply& error);

/// "24000 ft", "280 kt", "280 kt CAS" or "M0.780": the units the pilot typed.
std::string fmt_alt(double h_m);
std::string fmt_kt(double v_mps);
std::string fmt_speed(const SpeedTarget& s);

/// Why a speed is outside [V_min,LD, V_MO/M_MO] of a type at altitude h (the checks of CRE and
/// SPD; V_min,LD is the minimum of the configuration the aircraft may select,
/// control::min_selectable_speed_cas_mps), or nullopt when it is inside.
std::optional<std::string> speed_outside_envelope(const perf::AircraftType& t,
                                                  const perf::GlobalParams& g, const SpeedTarget& s,
                                                  double h_m, double mass_kg, double dT_K);

}  // namespace commands
}  // namespace tgf::server
