#pragma once
/// One aircraft type in BADA 3 terms, in SI units.                     Seed 2.10, 2.11; BADA 3.
///
/// A read-only description shared by every aircraft of the type. It is filled either from
/// BADA 3 files (bada_loader.h: OPF + APF + GPF) or from tgf's open fleet YAML
/// (fleet_loader.h); both loaders convert BADA's units (ft, kt, t, kg/min, ...) to SI here,
/// so that every formula in performance.h works in SI.
///
/// Coefficient units after conversion (BADA 3.12 user manual, section 3.7 and 3.9):
///   jet:       T_max = ctc1 (1 - h/ctc2 + ctc3 h^2)        ctc1 [N], ctc2 [m], ctc3 [1/m^2]
///   turboprop: T_max = ctc1/V (1 - h/ctc2) + ctc3          ctc1 [N m/s], ctc2 [m], ctc3 [N]
///   piston:    T_max = ctc1 (1 - h/ctc2) + ctc3/V          ctc1 [N], ctc2 [m], ctc3 [N m/s]
///   all:       ctc4 [K], ctc5 [1/K]   (temperature correction)
///   jet:       eta = cf1 (1 + V/cf2)                       cf1 [kg/(s N)], cf2 [m/s]
///   turboprop: eta = cf1 (1 - V/cf2) V                     cf1 [kg/(s N m/s)], cf2 [m/s]
///   piston:    f_nom = cf1                                 cf1 [kg/s]
///   jet/tprop: f_min = cf3 (1 - h/cf4)                     cf3 [kg/s], cf4 [m]
///   piston:    f_min = cf3                                 cf3 [kg/s]
/// h is pressure altitude [m], V true airspeed [m/s].

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/units.h"

namespace tgf::perf {

enum class EngineType { jet, turboprop, piston };
inline constexpr EnumNames<EngineType, 3> kEngineTypeNames{{{{EngineType::jet, "jet"},
                                                             {EngineType::turboprop, "turboprop"},
                                                             {EngineType::piston, "piston"}}}};
constexpr const auto& enum_names(EngineType) { return kEngineTypeNames; }
constexpr std::string_view to_string(EngineType e) { return kEngineTypeNames.name(e); }
enum class WakeCategory { light, medium, heavy, super };
inline constexpr EnumNames<WakeCategory, 4> kWakeCategoryNames{
    {{{WakeCategory::light, "light"}, {WakeCategory::medium, "medium"},
      {WakeCategory::heavy, "heavy"}, {WakeCategory::super, "super"}}}};
constexpr const auto& enum_names(WakeCategory) { return kWakeCategoryNames; }
constexpr std::string_view to_string(WakeCategory w) { return kWakeCategoryNames.name(w); }

/// The five BADA / seed configurations, in BADA's order (CR, IC, TO, AP, LD).   Seed 2.10.
enum class Config : std::uint8_t { clean, initial_climb, takeoff, approach, landing };
inline constexpr int kConfigCount = 5;
inline constexpr int index(Config c) {
  return static_cast<int>(c);
}
/// BADA's two-letter name of a configuration ("CR", "IC", "TO", "AP", "LD"): trace, POS.
inline constexpr const char* bada_code(Config c) {
  constexpr const char* kCodes[kConfigCount] = {"CR", "IC", "TO", "AP", "LD"};
  return kCodes[index(c)];
}

/// Drag polar and stall speed of one configuration.
struct ConfigAero {
  double v_stall_cas_mps = 0.0;  ///< stall speed at the reference mass, CAS [m/s]
  double cd0 = 0.0;              ///< parasitic drag coefficient [-]
  double cd2 = 0.0;              ///< induced drag factor [-]
  /// False when the source gives no polar for this configuration (BADA: all zero); the
  /// performance model then uses the clean polar, as BADA does.
  bool has_polar = false;
};

/// Airline procedure speeds for one mass level (BADA APF row).                     BADA 3.5.
struct ProcedureSpeeds {
  double v_cl1_cas_mps = 0.0, v_cl2_cas_mps = 0.0, m_cl = 0.0;     ///< climb
  double v_cr1_cas_mps = 0.0, v_cr2_cas_mps = 0.0, m_cr = 0.0;     ///< cruise
  double m_des = 0.0, v_des2_cas_mps = 0.0, v_des1_cas_mps = 0.0;  ///< descent (APF order)
};

struct AircraftType {
  // --- identity -----------------------------------------------------------------------------
  std::string code;                   ///< ICAO designator or BADA code ("A320", "J2M___")
  std::string name;                   ///< human-readable model ("Airbus A320-214")
  std::vector<std::string> synonyms;  ///< other ICAO designators flown with this model
  EngineType engine_type = EngineType::jet;
  int engine_count = 2;
  WakeCategory wake = WakeCategory::medium;
  std::string source;    ///< where the data came from (file name, BADA revision)
  std::string opf_date;  ///< BADA OPF "Modification_date" ("Jan 09 2009"), or empty
  std::string apf_date;  ///< BADA APF "Modification_date", or empty

  // --- mass [kg] ----------------------------------------------------------------------------
  double m_ref_kg = 0.0;
  double m_min_kg = 0.0;
  double m_max_kg = 0.0;
  double m_payload_kg = 0.0;  ///< maximum payload
  double gw_m_per_kg = 0.0;   ///< G_w: gain of maximum altitude per kg below m_max [m/kg]

  // --- flight envelope ----------------------------------------------------------------------
  double vmo_cas_mps = 0.0;  ///< maximum operating speed, CAS [m/s]
  double mmo = 0.0;          ///< maximum operating Mach number [-]
  double h_mo_m = 0.0;       ///< maximum operating altitude [m]
  double h_max_m = 0.0;      ///< maximum altitude at m_max, ISA [m] (0: use h_mo_m)
  double gt_m_per_K = 0.0;   ///< G_t: maximum altitude per K of ISA offset [m/K] (<= 0)

  // --- aerodynamics -------------------------------------------------------------------------
  double wing_area_m2 = 0.0;
  double clbo = 0.0;      ///< buffet onset lift coefficient at M = 0 [-]
  double k_buffet = 0.0;  ///< buffet onset gradient [-]
  std::array<ConfigAero, kConfigCount> config{};
  double gear_cd0 = 0.0;     ///< landing gear drag increment [-]
  double gear_cd2 = 0.0;     ///< landing gear increment on the induced factor [-]
  double spoiler_cd0 = 0.0;  ///< spoiler / speed-brake drag increment on CD0 [-]
  double spoiler_cd2 = 0.0;  ///< spoiler increment on the induced factor [-]
  double brakes_cd2 = 0.0;   ///< BADA "brakes on" increment on CD2 [-]

  // --- engine: thrust (units in the file comment) -------------------------------------------
  std::array<double, 5> ctc{};     ///< C_Tc1..C_Tc5
  double ctdes_low = 0.0;          ///< descent thrust fraction below hp_des [-]
  double ctdes_high = 0.0;         ///< descent thrust fraction above hp_des [-]
  double hp_des_m = 0.0;           ///< transition altitude of the descent thrust [m]
  double ctdes_app = 0.0;          ///< approach thrust fraction [-]
  double ctdes_ld = 0.0;           ///< landing thrust fraction [-]
  double v_des_ref_cas_mps = 0.0;  ///< reference descent CAS [m/s]
  double m_des_ref = 0.0;          ///< reference descent Mach [-]

  // --- engine: fuel (units in the file comment) ---------------------------------------------
  double cf1 = 0.0, cf2 = 0.0, cf3 = 0.0, cf4 = 0.0;
  double cfcr = 1.0;  ///< cruise fuel-flow correction [-]

  // --- ground -------------------------------------------------------------------------------
  double tol_m = 0.0;  ///< take-off length [m]
  double ldl_m = 0.0;  ///< landing length [m]
  double span_m = 0.0;
  double length_m = 0.0;

  // --- procedures (BADA APF): low, average and high mass rows -------------------------------
  std::array<ProcedureSpeeds, 3> speeds{};
  const ProcedureSpeeds& average_speeds() const { return speeds[1]; }

  // --- tgf additions (not in BADA) ----------------------------------------------------------
  double roll_omega_n_radps = 2.0;  ///< closed-loop roll natural frequency (seed 2.15) [rad/s]
  double roll_zeta = 1.0;           ///< closed-loop roll damping ratio (seed 2.15) [-]
  double cl0_display = 0.2;         ///< C'_L0 for the angle-of-attack display (seed 2.57) [-]
  double cla_display = 10.0;        ///< C'_Lalpha for the display (seed 2.57) [1/rad]
  /// Engine spool time k_lag of seed 5.56: the time to spool from zero to maximum thrust, so the
  /// thrust changes by at most T_max dt / k_lag per step (a rate limit, not a first-order lag) [s]
  double spool_time_s = 2.0;
  double cruise_level_m = 0.0;      ///< typical cruise pressure altitude (0: not given) [m]
  bool transponder = true;          ///< carries a Mode S / Mode C transponder
};

/// BADA Global Parameters File values (BADA.GPF; the same numbers are published in the BADA 3
/// user manual, section 5). Defaults are the civil values of the manual.
struct GlobalParams {
  double acc_long_max_mps2 = units::ft_to_m(2.0);
  double acc_norm_max_mps2 = units::ft_to_m(5.0);
  double bank_nom_to_ld_rad = units::deg_to_rad(15.0);
  double bank_nom_other_rad = units::deg_to_rad(30.0);
  double bank_max_to_ld_rad = units::deg_to_rad(25.0);
  double bank_max_hold_rad = units::deg_to_rad(35.0);
  double bank_max_other_rad = units::deg_to_rad(45.0);
  double c_des_exp = 1.6;
  double c_th_to = 1.2;
  double c_tcr = 0.95;
  double h_max_to_m = units::ft_to_m(400.0);
  double h_max_ic_m = units::ft_to_m(2000.0);
  double h_max_app_m = units::ft_to_m(8000.0);
  double h_max_ld_m = units::ft_to_m(3000.0);
  double c_v_min = 1.3;
  double c_v_min_to = 1.2;
  /// Climb speed increments V_cl,1..8 and descent increments V_des,1..7, CAS [m/s].
  std::array<double, 8> v_cl_inc_mps{
      units::kt_to_mps(5),  units::kt_to_mps(10), units::kt_to_mps(30), units::kt_to_mps(60),
      units::kt_to_mps(80), units::kt_to_mps(20), units::kt_to_mps(30), units::kt_to_mps(35)};
  std::array<double, 7> v_des_inc_mps{
      units::kt_to_mps(5), units::kt_to_mps(10), units::kt_to_mps(20), units::kt_to_mps(50),
      units::kt_to_mps(5), units::kt_to_mps(10), units::kt_to_mps(20)};
  double c_red_piston = 0.0;
  double c_red_turboprop = 0.25;
  double c_red_jet = 0.15;
  std::array<double, 4> v_hold_cas_mps{units::kt_to_mps(230), units::kt_to_mps(240),
                                       units::kt_to_mps(265), 0.0};
  double m_hold = 0.83;
  double v_taxi_cas_mps = units::kt_to_mps(15);
};

}  // namespace tgf::perf
