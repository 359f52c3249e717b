#pragma once
/// The nav-aid database: fixes, VOR/DME stations, airports and runway thresholds, from YAML text
/// (config/navdata/*.yaml, format in config/navdata/README.md), from a scenario, or defined at
/// run time (DEFWPT).                                           Seed 8.1 (fixes), 9.1 (VOR/DME).
///
/// Positions are WGS-84 geodetic; a fix may instead be given as a TRUE radial and DME distance
/// from a station of the database, solved as a geodesic (GeographicLib::Geodesic, the physical
/// DME range; adm/navigation/geodesy.h). Elevations are stored in metres, courses true [rad].
/// Loading validates every field and throws tgf::Error "<source>:<line>:<column>: <key>: <why>"
/// (core/yaml_reader.h; unknown keys list the allowed ones); a failed
/// load leaves the database unchanged. Lookups never throw. Built at start-up or between ticks;
/// guidance copies what it needs into its route (guidance::waypoint_from, adm/guidance/lateral/
/// nav_waypoint.h), so the database is not read per tick. Tests: tests/adm/nav_database_test.cpp
/// (including the shipped sample region).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/enum_names.h"
#include "adm/navigation/geodesy.h"

namespace tgf::nav {

enum class NavaidType : std::uint8_t { vor, vor_dme, vortac, dme, ndb };
inline constexpr EnumNames<NavaidType, 5> kNavaidTypeNames{
    {{{NavaidType::vor, "VOR"}, {NavaidType::vor_dme, "VOR/DME"}, {NavaidType::vortac, "VORTAC"},
      {NavaidType::dme, "DME"}, {NavaidType::ndb, "NDB"}}}};
constexpr const auto& enum_names(NavaidType) { return kNavaidTypeNames; }
constexpr std::string_view to_string(NavaidType t) { return kNavaidTypeNames.name(t); }

struct Navaid {
  std::string id, name;
  NavaidType type = NavaidType::vor_dme;
  double freq_mhz = 0;  ///< VOR/DME in MHz, NDB in kHz as written
  LatLon pos;
  double elev_m = 0;
  double mag_var_rad = 0;  ///< station declination, + east
  bool has_dme() const { return type != NavaidType::vor && type != NavaidType::ndb; }
  bool has_vor() const { return type != NavaidType::dme && type != NavaidType::ndb; }
};

struct Fix {
  std::string id;
  LatLon pos;
  std::string source;
};

struct Runway {
  std::string id;  ///< "04L"
  LatLon threshold;
  double elev_m = 0;           ///< threshold elevation
  double true_course_rad = 0;  ///< landing direction
  double length_m = 0;
  double gs_angle_rad = units::deg_to_rad(3.0);  ///< glide slope (gs_angle_deg; ICAO 3 deg)
  double tch_m = units::ft_to_m(50.0);           ///< threshold crossing height (tch_ft; 50 ft)
  bool ils = true;                               ///< the end has an ILS (ils: true|false)
};

struct Airport {
  std::string id, name;
  LatLon ref;  ///< aerodrome reference point
  double elev_m = 0;
  double mag_var_rad = 0;
  std::vector<Runway> runways;
  const Runway* runway(std::string_view rwy) const;
};

/// What an id of the database names (NavDatabase::point).
enum class PointKind : std::uint8_t { fix, navaid, airport, runway_threshold };

/// A position found by id: a fix, a navaid, an airport's reference point or a runway threshold.
struct NamedPoint {
  std::string id;
  LatLon pos;
  PointKind kind = PointKind::fix;
  bool vor_dme = false;  ///< a navaid with both a VOR and a DME (chapter 9 station selection)
};

/// The default cap on DEFWPT fixes: 10,000 [PROPOSED]. A TRACON's nav data has a few
/// thousand named points; 121,840 DEFWPT grew the heap by 18 MB with no limit (issue 13).
inline constexpr std::size_t kDefaultMaxUserFixes = 10000;

class NavDatabase {
 public:
  /// Parses one YAML document and merges it (a later definition of an id replaces the earlier
  /// one). `source` names the text in error messages (a file name).
  void load_yaml(std::string_view text, std::string_view source);
  /// DEFWPT: defines (or redefines) a user fix; throws tgf::Error on a non-finite or polar
  /// position or an empty id.
  /// A new user fix beyond max_user_fixes() is refused (tgf::Error naming the cap); moving an
  /// existing user fix always works.
  void define_fix(const std::string& id, const LatLon& pos);
  /// The number of fixes DEFWPT may define (not counting the nav data's own).
  void set_max_user_fixes(std::size_t n) { max_user_fixes_ = n; }
  std::size_t max_user_fixes() const { return max_user_fixes_; }
  std::size_t user_fix_count() const { return user_fixes_; }

  /// Bulk nav data (adm/navigation/xplane_navdata.h): adds an entry unless its id is taken
  /// (the first definition of a duplicated id wins); false when it was taken. No validation
  /// beyond the reader's.
  bool add_fix(Fix f);
  bool add_navaid(Navaid n);
  bool add_airport(Airport a);
  /// Adds a runway end to a known airport; false when the airport is unknown or has the end.
  bool add_runway(std::string_view airport, Runway r);

  const Fix* fix(std::string_view id) const;
  const Navaid* navaid(std::string_view id) const;
  const Airport* airport(std::string_view id) const;
  /// The point an id names: a fix, else a navaid (vor_dme when it has both), else an airport's
  /// reference point, else "AIRPORT/RWY" for a runway threshold.
  std::optional<NamedPoint> point(std::string_view id) const;

  std::size_t fix_count() const { return fixes_.size(); }
  std::size_t navaid_count() const { return navaids_.size(); }
  std::size_t airport_count() const { return airports_.size(); }
  const std::map<std::string, Navaid, std::less<>>& navaids() const { return navaids_; }
  const std::map<std::string, Fix, std::less<>>& fixes() const { return fixes_; }
  const std::map<std::string, Airport, std::less<>>& airports() const { return airports_; }

 private:
  std::map<std::string, Fix, std::less<>> fixes_;
  std::map<std::string, Navaid, std::less<>> navaids_;
  std::map<std::string, Airport, std::less<>> airports_;
  std::size_t max_user_fixes_ = kDefaultMaxUserFixes, user_fixes_ = 0;
};

/// Start-up helper (the one I/O exception of adm): loads a directory's nav data in BlueSky's
/// and X-Plane's text formats first (nav.dat, fix.dat, airports.dat, apt.dat, where present;
/// adm/navigation/xplane_navdata.h), then every *.yaml file in name order, so tgf's own files
/// redefine what they name. Throws tgf::Error naming the file on a read or parse error.
NavDatabase load_navdata_directory(const std::string& dir);

}  // namespace tgf::nav
