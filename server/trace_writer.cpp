#include "server/trace_writer.h"

#include <cerrno>
#include <cstring>

#include "adm/dynamics/derived_state.h"
#include "core/error.h"
#include "core/units.h"

namespace tgf::server {

const char* TraceWriter::header() {
  return "time_s,callsign,type,lat_deg,lon_deg,alt_ft,cas_kt,tas_kt,mach,vs_fpm,heading_deg,"
         "track_deg,bank_deg,gs_kt,mass_kg,thrust_n,cl,config,region,gear,on_ground,phase";
}

TraceWriter::TraceWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error("--trace " + path + ": cannot open for writing: " + std::strerror(errno));
  std::fprintf(file_, "%s\n", header());
}

TraceWriter::~TraceWriter() {
  if (file_) std::fclose(file_);
}

void TraceWriter::write(double time_s, const Flight& f, const dynamics::Environment& env) {
  using namespace units;
  const Aircraft& ac = f.aircraft;
  const auto& x = ac.state();
  const auto& r = ac.last_step();
  const dynamics::Controls u = ac.last_controls();
  const auto d = dynamics::derive(ac.model().type(), env, u, x);
  std::fprintf(
      file_,
      "%.2f,%s,%s,%.7f,%.7f,%.1f,%.2f,%.2f,%.4f,%.0f,%.2f,%.2f,%.2f,%.2f,%.1f,%.0f,%.4f,%s,%s,%s,%d,"
      "%s\n",
      time_s, f.callsign.c_str(), ac.model().type().code.c_str(), rad_to_deg(x.position.lat_rad),
      rad_to_deg(x.position.lon_rad), m_to_ft(x.position.h_m), mps_to_kt(d.cas_mps),
      mps_to_kt(x.tas_mps), d.mach, mps_to_fpm(d.vertical_speed_mps), rad_to_deg(x.psi_rad),
      rad_to_deg(d.track_rad), rad_to_deg(x.phi_rad), mps_to_kt(d.ground_speed_mps), x.mass_kg,
      r.thrust_N, r.cl, perf::bada_code(u.config), control::region_name(r.region),
      u.gear_down ? "down" : "up", ac.on_ground() ? 1 : 0, to_string(ac.phase()));
}

void TraceWriter::flush() {
  std::fflush(file_);
}

}  // namespace tgf::server
