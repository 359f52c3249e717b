#pragma once
// The digest's §13 illustrative MD-80-like airframe (ft/slug data converted to SI), not BADA:
// the reference the longitudinal gain and step tests were computed for (spec ch3-6 §13).
#include "adm/performance/aircraft_type.h"
#include "core/units.h"

namespace tgf::test {

inline perf::AircraftType md80_like() {
  perf::AircraftType t;
  t.code = "MD80-like";
  t.engine_type = perf::EngineType::jet;
  t.wing_area_m2 = 1209.0 * units::kFt_m * units::kFt_m;
  t.m_min_kg = units::lb_to_kg(80000.0);
  t.config[perf::index(perf::Config::clean)] = {units::kt_to_mps(130), 0.021, 0.046, true};
  return t;
}

}  // namespace tgf::test
