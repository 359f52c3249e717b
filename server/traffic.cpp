#include "server/traffic.h"

#include "core/error.h"

namespace tgf::server {

Traffic::Traffic(std::shared_ptr<const perf::TypeCatalog> types, const perf::GlobalParams& global,
                 double dt_s, EntityIds ids)
    : types_(std::move(types)),
      global_(global),
      dt_s_(dt_s),
      ids_(ids),
      entity_in_use_(ids.capacity() + 1, false) {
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

EntityIds::Id Traffic::next_entity_id() {
  const auto capacity = static_cast<std::uint32_t>(ids_.capacity());
  for (std::uint32_t tries = 0; tries < capacity; ++tries) {
    last_entity_index_ = last_entity_index_ % capacity + 1;
    if (!entity_in_use_[last_entity_index_]) return ids_.id_of(last_entity_index_);
  }
  return {};
}

std::uint32_t Traffic::entity_index(const Flight& f) const {
  return ids_.index_of(f.dis.entity_id().application, f.entity_number);
}

Flight& Traffic::add(std::unique_ptr<Flight> flight) {
  if (!flight) throw Error("traffic: no flight to add");
  if (find(flight->callsign)) throw Error("traffic: " + flight->callsign + " is already flying");
  const std::uint32_t n = entity_index(*flight);
  if (n == 0 || entity_in_use_[n])
    throw Error("traffic: entity " + std::to_string(flight->dis.entity_id().application) + ":" +
                std::to_string(flight->entity_number) + " is not free");
  index_[flight->callsign] = flights_.size();
  entity_in_use_[n] = true;
  flights_.push_back(std::move(flight));
  return *flights_.back();
}

bool Traffic::remove(const std::string& callsign) {
  auto it = index_.find(callsign);
  if (it == index_.end()) return false;
  const std::size_t i = it->second;
  entity_in_use_[entity_index(*flights_[i])] = false;
  index_.erase(it);
  if (i + 1 != flights_.size()) {
    flights_[i] = std::move(flights_.back());
    index_[flights_[i]->callsign] = i;
  }
  flights_.pop_back();
  return true;
}

}  // namespace tgf::server
