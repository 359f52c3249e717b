#include "tests/server/flight_support.h"

#include "adm/performance/fleet_loader.h"
#include "core/error.h"
#include "core/units.h"
#include "dis/entity_type.h"

namespace tgf::server::test {

std::shared_ptr<const perf::TypeCatalog> shipped_fleet() {
  static const std::shared_ptr<const perf::TypeCatalog> fleet = [] {
    auto types = std::make_shared<perf::TypeCatalog>();
    for (auto& t : perf::load_fleet_directory(TGF_SOURCE_DIR "/config/aircraft"))
      types->add(std::move(t));
    return types;
  }();
  return fleet;
}

std::unique_ptr<Flight> cruising_a320(Traffic& traffic, const std::string& callsign,
                                      std::uint16_t entity, const dynamics::Environment& env,
                                      const dis::DisSettings& dis) {
  const perf::AircraftType* type = traffic.types().find("A320");
  if (!type) throw Error("the shipped fleet has no A320");
  dynamics::AircraftState x;
  x.tas_mps = units::kt_to_mps(250.0);
  x.psi_rad = units::deg_to_rad(90.0);
  x.position = {units::deg_to_rad(52.3), units::deg_to_rad(4.76), units::fl_to_m(240.0)};
  x.mass_kg = type->m_ref_kg;
  const dis::EntityType et = dis::generic_entity_type(dis::Propulsion::jet, 2,
                                                      dis::WakeClass::medium, type->m_max_kg);
  return std::make_unique<Flight>(callsign, traffic.model_for(*type), x, env, dis, entity, et,
                                  std::make_shared<const guidance::NavConfig>());
}

}  // namespace tgf::server::test
