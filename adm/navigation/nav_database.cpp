#include "adm/navigation/nav_database.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/units.h"
#include "core/yaml_reader.h"

namespace tgf::nav {

const Runway* Airport::runway(std::string_view rwy) const {
  for (const auto& r : runways)
    if (r.id == rwy) return &r;
  return nullptr;
}

namespace {

LatLon position(const yaml::Field& n) {
  const double lat = n["lat"].number(-90, 90, "deg");
  if (std::abs(lat) > 89.9) n["lat"].fail("polar positions not supported");
  return {units::deg_to_rad(lat), units::deg_to_rad(n["lon"].number(-180, 180, "deg"))};
}
double number_or(const yaml::Field& n, std::string_view key, double lo, double hi,
                 std::string_view unit, double dflt) {
  return n[key].present() ? n[key].number(lo, hi, unit) : dflt;
}
std::vector<yaml::Field> list(const yaml::Field& f) {
  return f.present() ? f.items() : std::vector<yaml::Field>{};
}

}  // namespace

void NavDatabase::load_yaml(std::string_view text, std::string_view source) {
  const yaml::Field root = yaml::parse(text, source);
  if (!root.is_map()) root.fail("expected a mapping (region, navaids, fixes, airports)");
  root.allow_keys({"region", "navaids", "fixes", "airports"});
  NavDatabase next = *this;  // all or nothing
  for (const auto& n : list(root["navaids"])) {
    n.allow_keys({"id", "name", "type", "freq", "lat", "lon", "elev_ft", "mag_var_deg"});
    Navaid a;
    a.id = n["id"].nonempty_text();
    a.name = n["name"].present() ? n["name"].text() : a.id;
    a.type = n["type"].choice(kNavaidTypeNames);
    a.freq_mhz = number_or(n, "freq", 100, 1800, "MHz", 0);
    a.pos = position(n);
    a.elev_m = units::ft_to_m(number_or(n, "elev_ft", -1500, 30000, "ft", 0));
    a.mag_var_rad = units::deg_to_rad(number_or(n, "mag_var_deg", -180, 180, "deg", 0));
    next.navaids_[a.id] = a;
  }
  for (const auto& n : list(root["fixes"])) {
    n.allow_keys({"id", "lat", "lon", "source", "from", "radial_true_deg", "dme_nm"});
    Fix f;
    f.id = n["id"].nonempty_text();
    f.source = n["source"].present() ? n["source"].text() : std::string(source);
    if (n["from"].present()) {
      const std::string st = n["from"].nonempty_text();
      const auto it = next.navaids_.find(st);
      if (it == next.navaids_.end()) n["from"].fail("unknown navaid '" + st + "'");
      const double radial = units::deg_to_rad(n["radial_true_deg"].number(0, 360, "deg"));
      const double dist = units::nm_to_m(n["dme_nm"].number(0, 500, "NM"));
      f.pos = geodesic_direct(it->second.pos, radial, dist);
    } else {
      f.pos = position(n);
    }
    next.fixes_[f.id] = f;
  }
  for (const auto& n : list(root["airports"])) {
    n.allow_keys({"id", "name", "lat", "lon", "elev_ft", "mag_var_deg", "runways"});
    Airport a;
    a.id = n["id"].nonempty_text();
    a.name = n["name"].present() ? n["name"].text() : a.id;
    a.ref = position(n);
    a.elev_m = units::ft_to_m(number_or(n, "elev_ft", -1500, 20000, "ft", 0));
    a.mag_var_rad = units::deg_to_rad(number_or(n, "mag_var_deg", -180, 180, "deg", 0));
    for (const auto& r : list(n["runways"])) {
      r.allow_keys({"id", "lat", "lon", "elev_ft", "true_course_deg", "length_ft", "gs_angle_deg",
                    "tch_ft", "ils"});
      Runway w;
      w.id = r["id"].nonempty_text();
      w.threshold = position(r);
      w.elev_m = units::ft_to_m(number_or(r, "elev_ft", -1500, 20000, "ft", 0));
      w.true_course_rad = units::deg_to_rad(r["true_course_deg"].number(0, 360, "deg"));
      w.length_m = units::ft_to_m(number_or(r, "length_ft", 0, 30000, "ft", 0));
      w.gs_angle_rad = units::deg_to_rad(number_or(r, "gs_angle_deg", 1, 7, "deg", 3.0));
      w.tch_m = units::ft_to_m(number_or(r, "tch_ft", 0, 100, "ft", 50.0));
      w.ils = r["ils"].present() ? r["ils"].boolean() : true;
      if (a.runway(w.id)) r["id"].fail("runway '" + w.id + "' defined twice");
      a.runways.push_back(w);
    }
    next.airports_[a.id] = a;
  }
  *this = std::move(next);
}

void NavDatabase::define_fix(const std::string& id, const LatLon& pos) {
  if (id.empty()) throw Error("DEFWPT: empty waypoint name");
  if (!std::isfinite(pos.lat_rad) || !std::isfinite(pos.lon_rad) ||
      std::abs(pos.lat_rad) > units::deg_to_rad(89.9) || std::abs(pos.lon_rad) > 3.15)
    throw Error("DEFWPT " + id + ": position (" + std::to_string(units::rad_to_deg(pos.lat_rad)) +
                ", " + std::to_string(units::rad_to_deg(pos.lon_rad)) + ") deg is not valid");
  const auto it = fixes_.find(id);
  const bool counted = it != fixes_.end() && it->second.source == "DEFWPT";
  if (!counted && user_fixes_ >= max_user_fixes_)
    throw Error("DEFWPT " + id + ": " + std::to_string(user_fixes_) +
                " user waypoints are defined, the maximum (--max-user-waypoints); move one of "
                "them or raise the limit");
  fixes_[id] = Fix{id, {pos.lat_rad, units::wrap_pi(pos.lon_rad)}, "DEFWPT"};
  if (!counted) ++user_fixes_;
}

bool NavDatabase::add_fix(Fix f) {
  const std::string id = f.id;
  return fixes_.try_emplace(id, std::move(f)).second;
}

bool NavDatabase::add_navaid(Navaid n) {
  const std::string id = n.id;
  return navaids_.try_emplace(id, std::move(n)).second;
}

bool NavDatabase::add_airport(Airport a) {
  const std::string id = a.id;
  return airports_.try_emplace(id, std::move(a)).second;
}

bool NavDatabase::add_runway(std::string_view airport, Runway r) {
  const auto it = airports_.find(airport);
  if (it == airports_.end() || it->second.runway(r.id) != nullptr) return false;
  it->second.runways.push_back(std::move(r));
  return true;
}

const Fix* NavDatabase::fix(std::string_view id) const {
  const auto it = fixes_.find(id);
  return it == fixes_.end() ? nullptr : &it->second;
}
const Navaid* NavDatabase::navaid(std::string_view id) const {
  const auto it = navaids_.find(id);
  return it == navaids_.end() ? nullptr : &it->second;
}
const Airport* NavDatabase::airport(std::string_view id) const {
  const auto it = airports_.find(id);
  return it == airports_.end() ? nullptr : &it->second;
}

std::optional<NamedPoint> NavDatabase::point(std::string_view id) const {
  NamedPoint p;
  p.id = std::string(id);
  if (const Fix* f = fix(id)) {
    p.pos = f->pos;
    p.kind = PointKind::fix;
    return p;
  }
  if (const Navaid* a = navaid(id)) {
    p.pos = a->pos;
    p.kind = PointKind::navaid;
    p.vor_dme = a->has_vor() && a->has_dme();
    return p;
  }
  if (const Airport* a = airport(id)) {
    p.pos = a->ref;
    p.kind = PointKind::airport;
    return p;
  }
  if (const auto slash = id.find('/'); slash != std::string_view::npos) {
    if (const Airport* a = airport(id.substr(0, slash)))
      if (const Runway* r = a->runway(id.substr(slash + 1))) {
        p.pos = r->threshold;
        p.kind = PointKind::runway_threshold;
        return p;
      }
  }
  return std::nullopt;
}

}  // namespace tgf::nav
