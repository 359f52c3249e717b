#include "server/trace_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "adm/dynamics/derived_state.h"
#include "core/error.h"
#include "core/units.h"

namespace tgf::server {

const char* TraceWriter::header() {
  return "time_s,callsign,type,lat_deg,lon_deg,alt_ft,cas_kt,tas_kt,mach,vs_fpm,heading_deg,"
         "track_deg,bank_deg,gs_kt,mass_kg,thrust_n,cl,config,region,gear,on_ground,phase,"
         "speed_brakes";
}

TraceWriter::TraceWriter(const std::string& path)
    : path_(path), file_(std::make_unique<dis::OutputFile>(path, "--trace")) {
  if (!file_->append(std::string(header()) + "\n") || !file_->flush())
    throw Error("--trace " + path + ": cannot write: " + std::strerror(file_->last_error()));
}

TraceWriter::~TraceWriter() = default;

void TraceWriter::write(double time_s, const Flight& f, const dynamics::Environment& env) {
  using namespace units;
  const Aircraft& ac = f.aircraft;
  const auto& x = ac.state();
  const auto& r = ac.last_step();
  const dynamics::Controls u = ac.last_controls();
  const auto d = dynamics::derive(ac.model().type(), env, u, x);
  char row[1024];
  const int n = std::snprintf(
      row, sizeof row,
      "%.2f,%s,%s,%.7f,%.7f,%.1f,%.2f,%.2f,%.4f,%.0f,%.2f,%.2f,%.2f,%.2f,%.1f,%.0f,%.4f,%s,%s,%s,%d,"
      "%s,%d\n",
      time_s, f.callsign.c_str(), ac.model().type().code.c_str(), rad_to_deg(x.position.lat_rad),
      rad_to_deg(x.position.lon_rad), m_to_ft(x.position.h_m), mps_to_kt(d.cas_mps),
      mps_to_kt(x.tas_mps), d.mach, mps_to_fpm(d.vertical_speed_mps), rad_to_deg(x.psi_rad),
      rad_to_deg(d.track_rad), rad_to_deg(x.phi_rad), mps_to_kt(d.ground_speed_mps), x.mass_kg,
      r.thrust_N, r.cl, perf::bada_code(u.config), control::region_name(r.region),
      u.gear_down ? "down" : "up", ac.on_ground() ? 1 : 0, to_string(ac.phase()),
      // in flight (the landing roll's spoiler is not a speed brake), seed 10.1.3
      u.spoiler_fraction > 0.0 && !ac.on_ground() ? 1 : 0);
  // A row longer than the buffer (it cannot be: callsigns and codes are short) is not cut.
  if (n > 0 && static_cast<std::size_t>(n) < sizeof row)
    file_->append(std::string_view(row, static_cast<std::size_t>(n)));
}

bool TraceWriter::flush() { return file_->flush(); }

}  // namespace tgf::server
