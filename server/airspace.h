#pragma once
/// Airspace: what the flights fly through: the ISA temperature offset and the wind field (the
/// dynamics' Environment), the nav database (fixes, navaids, airports; DEFWPT adds to it) and
/// the navigation-error choices of the scenario. Changed only between ticks (load, commands).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "adm/dynamics/environment.h"
#include "adm/dynamics/wind_field.h"
#include "adm/navigation/magnetic.h"
#include "adm/navigation/nav_database.h"
#include "server/deletion_area.h"
#include "server/scenario.h"

namespace tgf::server {

struct Airspace {
  Airspace() { env.wind = &wind; }
  Airspace(const Airspace&) = delete;  // env points at wind
  Airspace& operator=(const Airspace&) = delete;

  /// The navigation choice for a new flight: its scenario override, else the default.
  const NavChoice& nav_for(const std::string& callsign) const {
    const auto it = nav_overrides.find(callsign);
    return it == nav_overrides.end() ? nav : it->second;
  }

  dynamics::WindField wind;
  std::vector<dynamics::WindLayer> wind_layers;  ///< the layers `wind` was built from
  dynamics::Environment env;                     ///< ISA offset; points at `wind`
  nav::NavDatabase navdb;
  /// AREA: the deletion area (deletion_area.h) and whether it is on (AREA OFF keeps it for ON).
  std::optional<DeletionArea> deletion_area;
  bool deletion_area_on = false;
  NavChoice nav;
  std::map<std::string, NavChoice> nav_overrides;
  bool speed_limit_250kt = true;             ///< the scenario's rule for new flights' schedules
  CreSpeed cre_speed = CreSpeed::initial;    ///< what CRE's speed means (scenario.h)
  /// Headings of HDG, HOLD inbound courses and route CF / HM courses are magnetic (turned true
  /// with nav::variation_at() where the aircraft or the fix is), or true (seed 8.1, 8.3.4).
  bool headings_magnetic = true;
  /// The variation at p when headings are magnetic and the nav data give one there, else 0.
  double variation_rad(const nav::LatLon& p) const {
    return headings_magnetic ? nav::variation_at(navdb, p).value_or(0.0) : 0.0;
  }
};

}  // namespace tgf::server
