#pragma once
/// Type stand-ins: designators the fleet has no model for, flown with the nearest type of
/// their class (config/type_standins.yaml, each with its reason). Start-up reader.
/// Tested in tests/server/type_standins_test.cpp.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "adm/performance/type_catalog.h"

namespace tgf::server {

struct TypeStandIn {
  std::string type;    ///< designator without a model ("B747")
  std::string as;      ///< the catalog type that flies it ("B744")
  std::string reason;  ///< why this stand-in
};

/// The entry whose `type` is "*" names the type every other unknown designator flies as
/// (TypeCatalog::set_unknown_stand_in).
inline constexpr std::string_view kUnknownType = "*";

/// Reads the table; throws tgf::Error naming the file on a malformed entry.
std::vector<TypeStandIn> load_type_standins(const std::filesystem::path& path);

/// Makes each stand-in's designator a synonym of its type where the catalog has the type and
/// does not already name the designator (a real model wins), and sets the catalog's
/// unknown-type stand-in from the "*" entry. Returns how many synonyms were added.
std::size_t apply_type_standins(perf::TypeCatalog& catalog,
                                const std::vector<TypeStandIn>& standins);

}  // namespace tgf::server
