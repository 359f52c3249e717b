#pragma once
/// The catalog of aircraft types: every AircraftType the process knows, shared and immutable,
/// found by ICAO designator, BADA code or synonym.                        DESIGN.md, issue 2.
///
/// Types come from BADA 3 files (bada_loader.h) and from the open fleet (fleet_loader.h); the
/// server, the tools and the scenario loader look them up here. Keys are case-insensitive
/// ("a320" finds "A320"); a synonym is another key for an existing type (SYNONYM.NEW maps
/// "A320" to "J2M___"). Pointers returned by find() stay valid as long as the catalog or any
/// copy of it lives, because the types are held by shared_ptr and never modified.
/// Tests: tests/adm/bada_loader_test.cpp (catalog of the demo BADA directory, every synonym).

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "adm/performance/aircraft_type.h"

namespace tgf::perf {

class TypeCatalog {
 public:
  /// Adds a type under its code and every name in its synonyms list. Throws tgf::Error when the
  /// code is empty or any of these keys is already taken by another type.
  const AircraftType& add(AircraftType type);
  /// Makes `name` another key for the type found by `code`. Throws tgf::Error when `code` is
  /// unknown or `name` is empty or already names another type; re-adding the same pair is a no-op.
  void add_synonym(std::string_view name, std::string_view code);

  /// The type with this code or synonym (case-insensitive), or nullptr.
  const AircraftType* find(std::string_view name) const;
  /// Shared ownership of a type, for holders that outlive the catalog; nullptr when unknown.
  std::shared_ptr<const AircraftType> find_shared(std::string_view name) const;

  /// The type a designator the catalog does not know flies as in a BlueSky .scn (the "*"
  /// entry of config/type_standins.yaml: BlueSky's rule), with the reason; find() never
  /// returns it, so the control socket and YAML scenarios still refuse the designator.
  /// Throws tgf::Error when `code` is unknown.
  void set_unknown_stand_in(std::string_view code, std::string reason);
  /// nullptr when unknown designators are refused (--unknown-type refuse, the default here).
  const AircraftType* unknown_stand_in() const;
  const std::string& unknown_stand_in_reason() const { return unknown_reason_; }

  /// The codes of the types (not the synonyms), sorted.
  std::vector<std::string> codes() const;
  /// Every key (codes and synonyms), sorted, each with the code of its type.
  std::vector<std::pair<std::string, std::string>> keys() const;
  std::size_t size() const { return types_.size(); }
  bool empty() const { return types_.empty(); }

 private:
  std::vector<std::shared_ptr<const AircraftType>> types_;
  std::map<std::string, std::size_t, std::less<>> index_;  // upper-case key -> types_ index
  std::string unknown_code_, unknown_reason_;
};

}  // namespace tgf::perf
