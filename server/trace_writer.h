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
/// The file is a dis::OutputFile: a regular file only (--trace /dev/full is refused at start),
/// written in whole rows; a failed write (full disk, EFBIG) is counted (write_errors(), in
/// STATUS) and the file is cut back to its last whole row. The caller logs the errors.

#include <memory>
#include <string>

#include "dis/output_file.h"
#include "server/flight.h"

namespace tgf::server {

class TraceWriter {
 public:
  /// Opens (truncates) the file and writes the header; throws tgf::Error when it cannot or when
  /// `path` exists and is not a regular file.
  explicit TraceWriter(const std::string& path);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void write(double time_s, const Flight& flight, const dynamics::Environment& env);
  /// False when the buffered rows could not be written.
  bool flush();

  std::uint64_t write_errors() const { return file_->write_errors(); }
  std::uint64_t rows_lost() const { return file_->records_lost(); }
  int last_error() const { return file_->last_error(); }
  const std::string& path() const { return path_; }

  static const char* header();

 private:
  std::string path_;
  std::unique_ptr<dis::OutputFile> file_;
};

}  // namespace tgf::server
