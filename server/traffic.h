#pragma once
/// Traffic: the flights of the running simulation, their callsign index, their DIS entity
/// numbers and the aircraft models they share (one per type).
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
#include "server/flight.h"

namespace tgf::server {

class Traffic {
 public:
  /// DIS entity numbers 1..65533 (0, 65534 and 65535 are reserved): at most this many flights.
  static constexpr std::size_t kMaxFlights = 65533;

  Traffic(std::shared_ptr<const perf::TypeCatalog> types, const perf::GlobalParams& global,
          double dt_s);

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
  bool full() const { return flights_.size() >= kMaxFlights; }
  /// The next free entity number after the last one handed out (wrapping), 0 when none is free.
  /// Nothing is reserved until add().
  std::uint16_t next_entity_number();
  /// Adds a flight whose callsign is not flying and whose entity number is free.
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
  std::uint16_t last_entity_number_ = 0;
  // Entity numbers of the live flights, so CRE finds a free one in O(1) instead of scanning
  // every flight (creating 65533 aircraft took 9 s).
  std::vector<bool> entity_in_use_ = std::vector<bool>(65536, false);
};

}  // namespace tgf::server
