#pragma once
/// Traffic: the flights of the running simulation, their callsign index, their DIS entity
/// IDs (over several application IDs, server/entity_ids.h) and the aircraft models they share
/// (one per type).
///
/// Changes only between ticks, on the simulation thread (commands); during a tick the workers
/// step the flights in place. Removing a flight moves the last one into its slot (O(1)); the
/// free entity numbers are a bitmap, so creating an aircraft never scans the traffic.
/// Tested alone in tests/server/traffic_test.cpp.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "adm/aircraft.h"
#include "adm/performance/type_catalog.h"
#include "server/entity_ids.h"
#include "server/flight.h"

namespace tgf::server {

class Traffic {
 public:
  /// At most ids.capacity() flights (65,533 per DIS application).
  Traffic(std::shared_ptr<const perf::TypeCatalog> types, const perf::GlobalParams& global,
          double dt_s, EntityIds ids = {});

  const perf::TypeCatalog& types() const { return *types_; }
  const perf::GlobalParams& global() const { return global_; }
  /// The model of a type, built on first use and shared by every flight of that type.
  const AircraftModel& model_for(const perf::AircraftType& type);
  /// The navigation configuration of a flight (default error-model parameters with these
  /// choices), built on first use and shared by every flight that makes the same choices.
  std::shared_ptr<const guidance::NavConfig> nav_config(std::uint64_t scenario_seed,
                                                        guidance::NavSource source,
                                                        nav::FteKind fte, bool ils_error);

  Flight* find(const std::string& callsign);
  const Flight* find(const std::string& callsign) const;
  bool full() const { return flights_.size() >= ids_.capacity(); }
  const EntityIds& entity_ids() const { return ids_; }
  /// The next free entity ID after the last one handed out (by entity index, wrapping), number
  /// 0 when none is free. Nothing is reserved until add().
  EntityIds::Id next_entity_id();
  /// The entity index (1..capacity) of a flight's DIS ID, 0 when it is not one of ours.
  std::uint32_t entity_index(const Flight& f) const;
  /// Adds a flight whose callsign is not flying and whose entity ID is ours and free.
  Flight& add(std::unique_ptr<Flight> flight);
  /// Removes a flight (the last one takes its place); false when there is no such callsign.
  bool remove(const std::string& callsign);

  std::size_t size() const { return flights_.size(); }
  const std::vector<std::unique_ptr<Flight>>& flights() const { return flights_; }
  Flight& operator[](std::size_t i) { return *flights_[i]; }

 private:
  std::shared_ptr<const perf::TypeCatalog> types_;
  perf::GlobalParams global_;
  double dt_s_;
  std::map<const perf::AircraftType*, std::unique_ptr<AircraftModel>> models_;
  std::map<std::tuple<std::uint64_t, guidance::NavSource, nav::FteKind, bool>,
           std::shared_ptr<const guidance::NavConfig>>
      nav_configs_;
  std::vector<std::unique_ptr<Flight>> flights_;
  std::unordered_map<std::string, std::size_t> index_;  // callsign -> flights_ index
  EntityIds ids_;
  std::uint32_t last_entity_index_ = 0;
  // Entity indices of the live flights, so CRE finds a free one in O(1) instead of scanning
  // every flight (creating 65533 aircraft took 9 s).
  std::vector<bool> entity_in_use_;
};

}  // namespace tgf::server
