#include "server/commands/command_context.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "adm/atmosphere.h"
#include "adm/control/flap_schedule.h"
#include "adm/performance/performance.h"
#include "core/units.h"
#include "dis/timestamp.h"

namespace tgf::server::commands {

using namespace units;

void retire(SimulationContext& ctx, Flight& f) {
  if (!ctx.dis.enabled()) return;
  ctx.dis.deactivate(f, ctx.airspace.env, ctx.run.frame_context(),
                     ctx.run.dis_time_s(std::chrono::steady_clock::now()),
                     dis::seconds_past_utc_hour(std::chrono::system_clock::now()));
}

Flight* find_flight(SimulationContext& ctx, const std::string& callsign, Reply& error) {
  Flight* f = ctx.traffic.find(callsign);
  if (!f) error = Reply::error(ErrorCode::unknown_callsign, "no aircraft " + callsign);
  return f;
}

std::string fmt_alt(double h_m) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f ft", m_to_ft(h_m));
  return b;
}

std::string fmt_kt(double v_mps) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f kt", mps_to_kt(v_mps));
  return b;
}

std::string fmt_speed(const SpeedTarget& s) {
  char b[48];
  switch (s.kind) {
    case SpeedTarget::Kind::cas:
      break;
    case SpeedTarget::Kind::mach:
      std::snprintf(b, sizeof b, "M%.3f", s.value);
      return b;
    case SpeedTarget::Kind::cas_mach:
      std::snprintf(b, sizeof b, "%.0f kt CAS / M%.3f", mps_to_kt(s.value), s.pair_mach);
      return b;
    case SpeedTarget::Kind::schedule:
      return "schedule";
  }
  return fmt_kt(s.value) + " CAS";
}

std::optional<std::string> speed_outside_envelope(const perf::AircraftType& t,
                                                  const perf::GlobalParams& g, const SpeedTarget& s,
                                                  double h_m, double mass_kg, double dT_K) {
  if (s.kind == SpeedTarget::Kind::schedule) return std::nullopt;  // inside by construction
  const auto c = atmosphere::conditions(h_m, dT_K);
  // A pair flies its CAS below the crossover and its Mach above: the lower of the two here.
  const double cas = s.is_mach() ? atmosphere::mach_to_cas(s.value, c)
                     : s.kind == SpeedTarget::Kind::cas_mach
                         ? std::min(s.value, atmosphere::mach_to_cas(s.pair_mach, c))
                         : s.value;
  // The lowest speed of the configurations the aircraft may select (seed 10.1; the same
  // function as Aircraft::min_command_cas_mps()): flaps come out for a slower command.
  const double vmin = control::min_selectable_speed_cas_mps(t, g, mass_kg, h_m, dT_K);
  const double vmax = perf::max_speed_cas_mps(t, h_m, dT_K);
  if (cas < vmin)
    return fmt_speed(s) + " is outside the " + t.code + " envelope at " + fmt_alt(h_m) +
           ": below V_min,LD " + fmt_kt(vmin) +
           " CAS, the landing-configuration minimum speed (1.3 V_stall,LD at this mass)";
  if (cas > vmax * (1.0 + 1e-9))
    return fmt_speed(s) + " is outside the " + t.code + " envelope at " + fmt_alt(h_m) +
           ": above V_MO/M_MO " + fmt_kt(vmax) + " CAS";
  return std::nullopt;
}

}  // namespace tgf::server::commands
