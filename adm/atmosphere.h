#pragma once
/// ISA atmosphere with a temperature offset, and the airspeed conversions.  Seed 2.9, 2.12.
///
/// Model: ICAO Doc 7488 troposphere (0-11 km, lapse 6.5 K/km) and isothermal layer (11-20 km,
/// 216.65 K), extrapolated isothermally above 20 km and with the troposphere law below 0 m.
/// A non-standard day follows BADA 3 (user manual 3.12, section 3.1): the temperature is the
/// ISA temperature plus dT, the pressure follows ISA in pressure altitude, the tropopause stays
/// at 11 km pressure altitude, and density comes from the gas law.
///
/// Airspeeds are compressible and subsonic (BADA 3 eq. 3.1-23/24; seed 2.123-2.125): CAS is
/// referred to sea-level ISA, EAS = TAS sqrt(rho/rho0), Mach = TAS/a.
///
/// Inputs: h_m is pressure (geopotential) altitude [m]; dT_K the ISA offset [K]; speeds [m/s].
/// Accuracy: Doc 7488 tables within 0.01 %, round trips within 1e-9 (tests/adm/atmosphere_test.cpp).
/// Speed: the per-step forms avoid std::pow (a Hermite table of p(h), b^3 sqrt(b) for the
/// impact pressure, a table for its inverse); they agree with the closed forms in `reference`
/// within 5e-10 relative (p, CAS, Mach) (tests/adm/atmosphere_table_test.cpp).

namespace tgf::atmosphere {

/// Ambient conditions at one altitude.
struct Conditions {
  double T_K;        ///< static temperature [K]
  double p_Pa;       ///< static pressure [Pa]
  double rho_kgpm3;  ///< density [kg/m^3]
  double a_mps;      ///< speed of sound [m/s]
};

/// ISA temperature without offset at pressure altitude h [K].
double isa_temperature(double h_m);
/// Static pressure at pressure altitude h [Pa] (independent of dT by definition).
double pressure(double h_m);
/// All ambient conditions at pressure altitude h on a day with ISA offset dT.
Conditions conditions(double h_m, double dT_K = 0.0);

// Conversions with the conditions already at hand (the per-tick path).
double cas_to_tas(double cas_mps, const Conditions& c);
double tas_to_cas(double tas_mps, const Conditions& c);
inline double mach_to_tas(double mach, const Conditions& c) { return mach * c.a_mps; }
inline double tas_to_mach(double tas_mps, const Conditions& c) { return tas_mps / c.a_mps; }
double cas_to_mach(double cas_mps, const Conditions& c);
double mach_to_cas(double mach, const Conditions& c);
double tas_to_eas(double tas_mps, const Conditions& c);
double eas_to_tas(double eas_mps, const Conditions& c);

// Convenience forms that compute the conditions.
inline double cas_to_tas(double cas_mps, double h_m, double dT_K = 0.0) {
  return cas_to_tas(cas_mps, conditions(h_m, dT_K));
}
inline double tas_to_cas(double tas_mps, double h_m, double dT_K = 0.0) {
  return tas_to_cas(tas_mps, conditions(h_m, dT_K));
}
inline double cas_to_mach(double cas_mps, double h_m, double dT_K = 0.0) {
  return cas_to_mach(cas_mps, conditions(h_m, dT_K));
}
inline double mach_to_cas(double mach, double h_m, double dT_K = 0.0) {
  return mach_to_cas(mach, conditions(h_m, dT_K));
}
inline double mach_to_tas(double mach, double h_m, double dT_K = 0.0) {
  return mach_to_tas(mach, conditions(h_m, dT_K));
}
inline double tas_to_mach(double tas_mps, double h_m, double dT_K = 0.0) {
  return tas_to_mach(tas_mps, conditions(h_m, dT_K));
}

/// The closed forms with std::pow, as Doc 7488 and BADA 3 write them: what the tables and the
/// per-step forms above are tested against.
namespace reference {
double pressure(double h_m);
double cas_to_mach(double cas_mps, const Conditions& c);
double mach_to_cas(double mach, const Conditions& c);
}  // namespace reference

/// Geometric height above mean sea level of pressure altitude h on a day with ISA offset dT [m].
/// The hydrostatic thickness scales with T / T_ISA (dH/dh_p = (T_ISA + dT) / T_ISA, integrated
/// in closed form per layer; BADA 3 user manual 3.12 section 3.1), measured from a datum whose
/// pressure altitude is its elevation: datum_m 0 is the standard sea level; a runway's
/// elevation is the model's local QNH, where the wheels on the runway are at its elevation
/// (h = datum gives datum exactly). Geopotential to geometric with Doc 7488's r = 6,356,766 m.
double geometric_height_m(double h_m, double dT_K, double datum_m = 0.0);

/// Pressure altitude at which a CAS and a Mach number give the same TAS [m]
/// (BADA 3 eq. 3.1-27, extended into the isothermal layer). It does not depend on dT.
double crossover_altitude(double cas_mps, double mach);

}  // namespace tgf::atmosphere
