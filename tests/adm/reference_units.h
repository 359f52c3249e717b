#pragma once
// Unit factors for tests that check tgf's own conversions against independent ones
// (ICAO Annex 5 / NIST SP 811), so they deliberately do not come from core/units.h.
namespace tgf::test {
inline constexpr double kFt = 0.3048;            ///< international foot [m]
inline constexpr double kKt = 1852.0 / 3600.0;  ///< knot [m/s]
}  // namespace tgf::test
