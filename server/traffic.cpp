#include "server/traffic.h"

#include "core/error.h"

namespace tgf::server {

Traffic::Traffic(std::shared_ptr<const perf::TypeCatalog> types, const perf::GlobalParams& global,
                 double dt_s)
    : types_(std::move(types)), global_(global), dt_s_(dt_s) {
  if (!types_) throw Error("traffic: no aircraft type catalogue");
}

const AircraftModel& Traffic::model_for(const perf::AircraftType& type) {
  auto& m = models_[&type];
  if (!m) m = std::make_unique<AircraftModel>(type, global_, dt_s_);
  return *m;
}

std::shared_ptr<const guidance::NavConfig> Traffic::nav_config(std::uint64_t scenario_seed,
                                                              guidance::NavSource source,
                                                              nav::FteKind fte, bool ils_error) {
  auto& c = nav_configs_[{scenario_seed, source, fte, ils_error}];
  if (!c) {
    guidance::NavConfig nav;
    nav.scenario_seed = scenario_seed;
    nav.source = source;
    nav.fte = fte;
    nav.ils_error = ils_error;
    c = std::make_shared<const guidance::NavConfig>(nav);
  }
  return c;
}

Flight* Traffic::find(const std::string& callsign) {
  auto it = index_.find(callsign);
  return it == index_.end() ? nullptr : flights_[it->second].get();
}

const Flight* Traffic::find(const std::string& callsign) const {
  auto it = index_.find(callsign);
  return it == index_.end() ? nullptr : flights_[it->second].get();
}

std::uint16_t Traffic::next_entity_number() {
  for (std::size_t tries = 0; tries < kMaxFlights; ++tries) {
    last_entity_number_ = static_cast<std::uint16_t>(last_entity_number_ % kMaxFlights + 1);
    if (!entity_in_use_[last_entity_number_]) return last_entity_number_;
  }
  return 0;
}

Flight& Traffic::add(std::unique_ptr<Flight> flight) {
  if (!flight) throw Error("traffic: no flight to add");
  if (find(flight->callsign)) throw Error("traffic: " + flight->callsign + " is already flying");
  const std::uint16_t n = flight->entity_number;
  if (n == 0 || n > kMaxFlights || entity_in_use_[n])
    throw Error("traffic: entity number " + std::to_string(n) + " is not free");
  index_[flight->callsign] = flights_.size();
  entity_in_use_[n] = true;
  flights_.push_back(std::move(flight));
  return *flights_.back();
}

bool Traffic::remove(const std::string& callsign) {
  auto it = index_.find(callsign);
  if (it == index_.end()) return false;
  const std::size_t i = it->second;
  entity_in_use_[flights_[i]->entity_number] = false;
  index_.erase(it);
  if (i + 1 != flights_.size()) {
    flights_[i] = std::move(flights_.back());
    index_[flights_[i]->callsign] = i;
  }
  flights_.pop_back();
  return true;
}

}  // namespace tgf::server
