/// Open fleet YAML -> AircraftType (see fleet_loader.h and config/aircraft/README.md).

#include "adm/performance/fleet_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/excerpt.h"
#include "core/input_file.h"
#include "core/units.h"
#include "core/yaml_reader.h"

namespace tgf::perf {
namespace {

constexpr std::string_view kFormat = "tgf-aircraft-1";

/// Walks one parsed file with a path of field names for the messages; every accessor is the
/// shared YAML helper's (core/yaml_reader.h), which checks presence, type and range and throws
/// tgf::Error "<file>:<line>:<column>: <path>: <reason> (allowed: ...)".
class Reader {
 public:
  explicit Reader(std::string_view file) : file_(file) {}

  yaml::Field at(const YAML::Node& node, const std::string& path) const {
    return yaml::Field(file_, node, path, node.IsDefined() ? node.Mark() : YAML::Mark::null_mark());
  }
  yaml::Field field(const YAML::Node& map, const std::string& path, std::string_view key) const {
    return at(map, path)[key];
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& reason) const {
    at(node, path).fail(reason);
  }

  /// The mapping at `node`; checks that its keys are exactly `keys` (no unknown, none missing;
  /// duplicates are refused when the file is parsed).
  void expect_map(const YAML::Node& node, const std::string& path,
                  std::initializer_list<std::string_view> keys) const {
    at(node, path).exact_keys(keys);
  }

  YAML::Node child(const YAML::Node& map, const std::string& path, std::string_view key) const {
    const yaml::Field f = field(map, path, key);
    if (!f.present()) f.fail(f.node().IsDefined() ? "missing value" : "missing");
    return f.node();
  }

  std::string scalar(const YAML::Node& map, const std::string& path, std::string_view key) const {
    return field(map, path, key).text();
  }

  /// A finite number in [lo, hi] (file units, named in `unit` for the message).
  double number(const YAML::Node& map, const std::string& path, std::string_view key, double lo,
                double hi, std::string_view unit = "") const {
    return field(map, path, key).number(lo, hi, unit);
  }

  long integer(const YAML::Node& map, const std::string& path, std::string_view key, long lo,
               long hi) const {
    return static_cast<long>(field(map, path, key).integer(lo, hi));
  }

  bool boolean(const YAML::Node& map, const std::string& path, std::string_view key) const {
    return field(map, path, key).boolean();
  }

  /// One of the names of an enum's table.
  template <class E, std::size_t N>
  E choice(const YAML::Node& map, const std::string& path, std::string_view key,
           const EnumNames<E, N>& names) const {
    return field(map, path, key).choice(names);
  }

  static std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }

 private:
  std::string file_;
};

/// An ICAO aircraft type designator: 2 to 4 characters, capital letters and digits, starting with
/// a letter (ICAO Doc 8643 part 1).
bool is_designator(std::string_view s) {
  if (s.size() < 2 || s.size() > 4 || !(s[0] >= 'A' && s[0] <= 'Z')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); });
}

using units::fl_to_m;
using units::ft_to_m;
using units::kt_to_mps;

void read_procedures(const Reader& r, const YAML::Node& top, AircraftType& t, double vmo_kt,
                     double mmo, double hmo_ft) {
  const std::string p = "procedures";
  YAML::Node n = r.child(top, "", p);
  r.expect_map(n, p, {"climb", "cruise", "descent", "cruise_level_fl"});
  auto leg = [&](std::string_view name, std::initializer_list<std::string_view> keys) {
    YAML::Node l = r.child(n, p, name);
    const std::string lp = Reader::join(p, name);
    r.expect_map(l, lp, keys);
    return std::pair{l, lp};
  };
  ProcedureSpeeds s;
  {
    auto [l, lp] = leg("climb", {"v1_kt", "v2_kt", "mach"});
    s.v_cl1_cas_mps = kt_to_mps(r.number(l, lp, "v1_kt", 40.0, vmo_kt, "kt (up to VMO)"));
    s.v_cl2_cas_mps = kt_to_mps(r.number(l, lp, "v2_kt", 40.0, vmo_kt, "kt (up to VMO)"));
    s.m_cl = r.number(l, lp, "mach", 0.1, mmo, "(up to MMO)");
  }
  {
    auto [l, lp] = leg("cruise", {"v1_kt", "v2_kt", "mach"});
    s.v_cr1_cas_mps = kt_to_mps(r.number(l, lp, "v1_kt", 40.0, vmo_kt, "kt (up to VMO)"));
    s.v_cr2_cas_mps = kt_to_mps(r.number(l, lp, "v2_kt", 40.0, vmo_kt, "kt (up to VMO)"));
    s.m_cr = r.number(l, lp, "mach", 0.1, mmo, "(up to MMO)");
  }
  {
    auto [l, lp] = leg("descent", {"mach", "v2_kt", "v1_kt"});
    s.m_des = r.number(l, lp, "mach", 0.1, mmo, "(up to MMO)");
    s.v_des2_cas_mps = kt_to_mps(r.number(l, lp, "v2_kt", 40.0, vmo_kt, "kt (up to VMO)"));
    s.v_des1_cas_mps = kt_to_mps(r.number(l, lp, "v1_kt", 40.0, vmo_kt, "kt (up to VMO)"));
  }
  t.speeds = {s, s, s};
  t.cruise_level_m =
      fl_to_m(r.number(n, p, "cruise_level_fl", 5.0, hmo_ft / 100.0, "FL (up to h_MO)"));
}

void read_engine(const Reader& r, const YAML::Node& top, AircraftType& t) {
  const std::string p = "engine";
  YAML::Node e = r.child(top, "", p);
  r.expect_map(e, p,
               {"type", "count", "spool_time_s", "max_climb_thrust", "descent_thrust", "fuel"});
  t.engine_type = r.choice(e, p, "type", kEngineTypeNames);
  t.engine_count = static_cast<int>(r.integer(e, p, "count", 1, 8));
  t.spool_time_s = r.number(e, p, "spool_time_s", 0.1, 60.0, "s");

  // Max climb thrust in BADA units (BADA 3.12 manual 3.7), converted to aircraft_type.h's SI.
  const std::string tp = p + ".max_climb_thrust";
  YAML::Node th = r.child(e, p, "max_climb_thrust");
  switch (t.engine_type) {
    case EngineType::jet:
      r.expect_map(th, tp, {"ctc1_N", "ctc2_ft", "ctc3_per_ft2", "ctc4_K", "ctc5_per_K"});
      t.ctc[0] = r.number(th, tp, "ctc1_N", 1.0e3, 5.0e6, "N");
      t.ctc[1] = ft_to_m(r.number(th, tp, "ctc2_ft", 1.0e4, 1.0e7, "ft"));
      t.ctc[2] =
          units::per_ft2_to_per_m2(r.number(th, tp, "ctc3_per_ft2", -1.0e-8, 1.0e-8, "1/ft^2"));
      break;
    case EngineType::turboprop:
      r.expect_map(th, tp, {"ctc1_N_kt", "ctc2_ft", "ctc3_N", "ctc4_K", "ctc5_per_K"});
      t.ctc[0] = units::n_kt_to_n_mps(r.number(th, tp, "ctc1_N_kt", 1.0e4, 1.0e9, "N kt"));
      t.ctc[1] = ft_to_m(r.number(th, tp, "ctc2_ft", 1.0e4, 1.0e7, "ft"));
      t.ctc[2] = r.number(th, tp, "ctc3_N", -1.0e5, 1.0e5, "N");
      break;
    case EngineType::piston:
      r.expect_map(th, tp, {"ctc1_N", "ctc2_ft", "ctc3_N_kt", "ctc4_K", "ctc5_per_K"});
      t.ctc[0] = r.number(th, tp, "ctc1_N", 10.0, 1.0e5, "N");
      t.ctc[1] = ft_to_m(r.number(th, tp, "ctc2_ft", 1.0e4, 1.0e7, "ft"));
      t.ctc[2] = units::n_kt_to_n_mps(r.number(th, tp, "ctc3_N_kt", -1.0e7, 1.0e7, "N kt"));
      break;
  }
  t.ctc[3] = r.number(th, tp, "ctc4_K", -50.0, 50.0, "K");
  t.ctc[4] = r.number(th, tp, "ctc5_per_K", 0.0, 0.1, "1/K");

  const std::string dp = p + ".descent_thrust";
  YAML::Node d = r.child(e, p, "descent_thrust");
  r.expect_map(
      d, dp,
      {"ctdes_low", "ctdes_high", "hp_des_ft", "ctdes_app", "ctdes_ld", "vdes_ref_kt", "mdes_ref"});
  t.ctdes_low = r.number(d, dp, "ctdes_low", -0.2, 1.0);
  t.ctdes_high = r.number(d, dp, "ctdes_high", -0.2, 1.0);
  t.hp_des_m = ft_to_m(r.number(d, dp, "hp_des_ft", 0.0, 60000.0, "ft"));
  t.ctdes_app = r.number(d, dp, "ctdes_app", -0.2, 1.0);
  t.ctdes_ld = r.number(d, dp, "ctdes_ld", -0.2, 1.0);
  t.v_des_ref_cas_mps = kt_to_mps(r.number(d, dp, "vdes_ref_kt", 40.0, 450.0, "kt"));
  t.m_des_ref = r.number(d, dp, "mdes_ref", 0.0, 0.99);

  // Fuel coefficients (BADA 3.12 manual 3.9) to kg/s-based SI.
  const std::string fp = p + ".fuel";
  YAML::Node f = r.child(e, p, "fuel");
  switch (t.engine_type) {
    case EngineType::jet:
      r.expect_map(f, fp, {"cf1_kg_per_min_kN", "cf2_kt", "cf3_kg_per_min", "cf4_ft", "cfcr"});
      t.cf1 = units::kg_per_min_kn_to_kgps_per_n(
          r.number(f, fp, "cf1_kg_per_min_kN", 0.01, 10.0, "kg/(min kN)"));
      t.cf2 = kt_to_mps(r.number(f, fp, "cf2_kt", 10.0, 1.0e6, "kt"));
      t.cf4 = ft_to_m(r.number(f, fp, "cf4_ft", 1.0e3, 1.0e10, "ft"));
      break;
    case EngineType::turboprop:
      // BADA's turboprop law eta = C_f1 (1 - V/C_f2) (V/1000), V in kt.
      r.expect_map(f, fp,
                   {"cf1_kg_per_min_kN_per_1000kt", "cf2_kt", "cf3_kg_per_min", "cf4_ft", "cfcr"});
      t.cf1 = units::turboprop_cf1_to_si(
          r.number(f, fp, "cf1_kg_per_min_kN_per_1000kt", 0.01, 100.0, "kg/(min kN) per 1000 kt"));
      t.cf2 = kt_to_mps(r.number(f, fp, "cf2_kt", 10.0, 1.0e6, "kt"));
      t.cf4 = ft_to_m(r.number(f, fp, "cf4_ft", 1.0e3, 1.0e10, "ft"));
      break;
    case EngineType::piston:
      r.expect_map(f, fp, {"cf1_kg_per_min", "cf3_kg_per_min", "cfcr"});
      t.cf1 = units::kg_per_min_to_kgps(r.number(f, fp, "cf1_kg_per_min", 0.001, 50.0, "kg/min"));
      t.cf2 = 0.0;
      t.cf4 = 0.0;
      break;
  }
  t.cf3 = units::kg_per_min_to_kgps(r.number(f, fp, "cf3_kg_per_min", 0.0, 500.0, "kg/min"));
  t.cfcr = r.number(f, fp, "cfcr", 0.5, 1.5);
}

void read_aero(const Reader& r, const YAML::Node& top, AircraftType& t, double vmo_kt) {
  const std::string p = "aerodynamics";
  YAML::Node a = r.child(top, "", p);
  r.expect_map(a, p,
               {"wing_area_m2", "clbo", "k_buffet", "configurations", "gear_cd0", "spoiler_cd0",
                "spoiler_cd2", "brakes_cd2"});
  t.wing_area_m2 = r.number(a, p, "wing_area_m2", 5.0, 1500.0, "m^2");
  t.clbo = r.number(a, p, "clbo", 0.0, 3.5);
  t.k_buffet = r.number(a, p, "k_buffet", 0.0, 5.0);
  t.gear_cd0 = r.number(a, p, "gear_cd0", 0.0, 0.1);
  t.spoiler_cd0 = r.number(a, p, "spoiler_cd0", 0.0, 0.1);
  t.spoiler_cd2 = r.number(a, p, "spoiler_cd2", 0.0, 0.1);
  t.brakes_cd2 = r.number(a, p, "brakes_cd2", 0.0, 0.1);

  const std::string cp = p + ".configurations";
  YAML::Node cs = r.child(a, p, "configurations");
  static constexpr std::array<std::string_view, kConfigCount> kNames{"CR", "IC", "TO", "AP", "LD"};
  r.expect_map(cs, cp, {kNames[0], kNames[1], kNames[2], kNames[3], kNames[4]});
  double v_prev_kt = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kConfigCount; ++i) {
    YAML::Node c = r.child(cs, cp, kNames[i]);
    const std::string ccp = Reader::join(cp, kNames[i]);
    r.expect_map(c, ccp, {"vstall_kt", "cd0", "cd2"});
    const double v_kt = r.number(c, ccp, "vstall_kt", 20.0, 250.0, "kt");
    // Flaps lower the stall speed: CR >= IC >= TO >= AP >= LD (BADA 3.12 manual 3.6.1).
    if (v_kt > v_prev_kt) {
      r.fail(c["vstall_kt"], Reader::join(ccp, "vstall_kt"),
             c["vstall_kt"].Scalar() +
                 " kt exceeds the stall speed of the previous "
                 "(less extended) configuration");
    }
    if (i == 0 && v_kt >= vmo_kt) {
      r.fail(c["vstall_kt"], Reader::join(ccp, "vstall_kt"),
             "clean stall speed " + c["vstall_kt"].Scalar() + " kt is not below VMO");
    }
    v_prev_kt = v_kt;
    ConfigAero& ca = t.config[static_cast<std::size_t>(i)];
    ca.v_stall_cas_mps = kt_to_mps(v_kt);
    ca.cd0 = r.number(c, ccp, "cd0", 0.005, 0.3);
    ca.cd2 = r.number(c, ccp, "cd2", 0.005, 0.3);
    ca.has_polar = true;
  }
}

}  // namespace

AircraftType parse_fleet_type(std::string_view yaml_text, std::string_view file_name) {
  const YAML::Node top = yaml::parse(yaml_text, file_name).node();
  const Reader r(file_name);
  if (!top.IsMap()) r.fail(top, "<top>", "expected a mapping of fields (is the file empty?)");
  r.expect_map(top, "",
               {"format", "icao", "name", "synonyms", "wake", "transponder", "mass", "envelope",
                "aerodynamics", "engine", "ground", "procedures", "roll", "alpha_display"});
  try {
    AircraftType t;
    t.source = std::string(file_name) + " (tgf open fleet)";
    if (r.scalar(top, "", "format") != kFormat) {
      r.fail(top["format"], "format",
             "'" + top["format"].Scalar() + "' is not " + std::string(kFormat));
    }
    t.code = r.scalar(top, "", "icao");
    if (!is_designator(t.code)) {
      r.fail(top["icao"], "icao", "'" + excerpt(t.code) + "' is not an ICAO type designator");
    }
    t.name = r.scalar(top, "", "name");
    if (t.name.empty()) r.fail(top["name"], "name", "empty");
    {
      YAML::Node syn = r.child(top, "", "synonyms");
      if (!syn.IsSequence()) r.fail(syn, "synonyms", "expected a list of ICAO designators");
      std::set<std::string> seen{t.code};
      for (std::size_t i = 0; i < syn.size(); ++i) {
        const std::string path = "synonyms[" + std::to_string(i) + "]";
        if (!syn[i].IsScalar() || !is_designator(syn[i].Scalar())) {
          r.fail(syn[i], path,
                 "'" + (syn[i].IsScalar() ? syn[i].Scalar() : std::string("?")) +
                     "' is not an ICAO type designator");
        }
        if (!seen.insert(syn[i].Scalar()).second) {
          r.fail(syn[i], path, "'" + excerpt(syn[i].Scalar()) + "' is listed twice (or is the icao code)");
        }
        t.synonyms.push_back(syn[i].Scalar());
      }
    }
    t.wake = r.choice(top, "", "wake", kWakeCategoryNames);
    t.transponder = r.boolean(top, "", "transponder");

    // --- mass ------------------------------------------------------------------------------
    YAML::Node m = r.child(top, "", "mass");
    r.expect_map(m, "mass", {"max_kg", "min_kg", "ref_kg", "max_payload_kg", "gw_ft_per_kg"});
    t.m_max_kg = r.number(m, "mass", "max_kg", 300.0, 1.0e6, "kg");
    t.m_min_kg = r.number(m, "mass", "min_kg", 200.0, t.m_max_kg, "kg (up to max_kg)");
    t.m_ref_kg = r.number(m, "mass", "ref_kg", t.m_min_kg, t.m_max_kg, "kg (min_kg to max_kg)");
    if (t.m_min_kg >= t.m_max_kg) r.fail(m["min_kg"], "mass.min_kg", "must be below max_kg");
    t.m_payload_kg = r.number(m, "mass", "max_payload_kg", 0.0, t.m_max_kg - t.m_min_kg,
                              "kg (up to max_kg - min_kg)");
    t.gw_m_per_kg = ft_to_m(r.number(m, "mass", "gw_ft_per_kg", 0.0, 100.0, "ft/kg"));

    // --- envelope --------------------------------------------------------------------------
    YAML::Node e = r.child(top, "", "envelope");
    r.expect_map(
        e, "envelope",
        {"vmo_kt", "mmo", "max_operating_altitude_ft", "max_altitude_mtow_ft", "gt_ft_per_K"});
    const double vmo_kt = r.number(e, "envelope", "vmo_kt", 50.0, 450.0, "kt");
    t.vmo_cas_mps = kt_to_mps(vmo_kt);
    t.mmo = r.number(e, "envelope", "mmo", 0.1, 0.99);
    const double hmo_ft =
        r.number(e, "envelope", "max_operating_altitude_ft", 1000.0, 65000.0, "ft");
    t.h_mo_m = ft_to_m(hmo_ft);
    t.h_max_m = ft_to_m(r.number(e, "envelope", "max_altitude_mtow_ft", 0.0, hmo_ft,
                                 "ft (up to max_operating_altitude_ft)"));
    t.gt_m_per_K = ft_to_m(r.number(e, "envelope", "gt_ft_per_K", -2000.0, 0.0, "ft/K"));

    read_aero(r, top, t, vmo_kt);
    read_engine(r, top, t);

    // --- ground ----------------------------------------------------------------------------
    YAML::Node g = r.child(top, "", "ground");
    r.expect_map(g, "ground", {"takeoff_length_m", "landing_length_m", "span_m", "length_m"});
    t.tol_m = r.number(g, "ground", "takeoff_length_m", 50.0, 6000.0, "m");
    t.ldl_m = r.number(g, "ground", "landing_length_m", 50.0, 6000.0, "m");
    t.span_m = r.number(g, "ground", "span_m", 3.0, 120.0, "m");
    t.length_m = r.number(g, "ground", "length_m", 3.0, 120.0, "m");

    read_procedures(r, top, t, vmo_kt, t.mmo, hmo_ft);

    // --- tgf additions ---------------------------------------------------------------------
    YAML::Node ro = r.child(top, "", "roll");
    r.expect_map(ro, "roll", {"omega_n_rad_s", "zeta"});
    t.roll_omega_n_radps = r.number(ro, "roll", "omega_n_rad_s", 0.2, 10.0, "rad/s");
    t.roll_zeta = r.number(ro, "roll", "zeta", 0.1, 5.0);
    YAML::Node ad = r.child(top, "", "alpha_display");
    r.expect_map(ad, "alpha_display", {"cl0", "cla_per_rad"});
    t.cl0_display = r.number(ad, "alpha_display", "cl0", -1.0, 2.0);
    t.cla_display = r.number(ad, "alpha_display", "cla_per_rad", 0.5, 20.0, "1/rad");
    return t;
  } catch (const YAML::Exception& e) {
    // yaml-cpp reports structural surprises (e.g. indexing a scalar) with its own exception.
    std::ostringstream os;
    os << file_name << ':' << e.mark.line + 1 << ": " << e.msg;
    throw Error(os.str());
  }
}

std::vector<AircraftType> load_fleet_directory(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw Error(dir.string() + ": fleet directory not found");
  }
  std::vector<fs::path> files;
  try {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
        files.push_back(entry.path());
      }
    }
  } catch (const fs::filesystem_error& e) {
    throw Error(dir.string() + ": cannot list the fleet directory: " + e.code().message());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error(dir.string() + ": no *.yaml aircraft file");

  std::vector<AircraftType> fleet;
  std::map<std::string, std::string> owner;  // designator or synonym -> file that claims it
  for (const auto& path : files) {
    AircraftType t = parse_fleet_type(read_input_file(path.string(), "fleet file"), path.string());
    if (path.stem().string() != t.code) {
      throw Error(path.string() + ": icao: '" + t.code +
                  "' does not match the file name (expected " + t.code + ".yaml)");
    }
    std::vector<std::string> keys{t.code};
    keys.insert(keys.end(), t.synonyms.begin(), t.synonyms.end());
    for (const auto& k : keys) {
      auto [it, fresh] = owner.emplace(k, path.string());
      if (!fresh) {
        throw Error(path.string() + ": designator '" + k + "' is already used by " + it->second);
      }
    }
    fleet.push_back(std::move(t));
  }
  std::sort(fleet.begin(), fleet.end(),
            [](const AircraftType& a, const AircraftType& b) { return a.code < b.code; });
  return fleet;
}

}  // namespace tgf::perf
