#pragma once
/// TraceWriter: the `--trace FILE` CSV, one row per aircraft per trace interval.
///
/// Columns (a contract other tools read; extend at the end, never rename):
///   time_s, callsign, type, lat_deg, lon_deg, alt_ft, cas_kt, tas_kt, mach, vs_fpm,
///   heading_deg, track_deg, bank_deg, gs_kt, mass_kg, thrust_n, cl, config, region, gear,
///   on_ground, phase
/// config is the BADA configuration flown in the last step (CR, IC, TO, AP, LD), gear the gear
/// flown (up/down), on_ground 1 on the runway (parked, take-off roll, rotation, rollout), phase
/// the adm FlightPhase (parked, takeoff_roll, rotation, initial_climb, airborne, approach, flare,
/// rollout).
/// Aviation units as a person reads a trace; headings and tracks true. Written on the
/// simulation thread at the trace interval (not per tick), buffered, flushed at each interval.

#include <cstdio>
#include <string>

#include "server/flight.h"

namespace tgf::server {

class TraceWriter {
 public:
  /// Opens (truncates) the file and writes the header; throws tgf::Error when it cannot.
  explicit TraceWriter(const std::string& path);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void write(double time_s, const Flight& flight, const dynamics::Environment& env);
  void flush();

  static const char* header();

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace tgf::server
