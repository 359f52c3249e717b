#include "server/type_standins.h"

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/input_file.h"
#include "core/yaml_reader.h"

namespace tgf::server {

namespace {

std::string fmt_line(const std::string& where, const YAML::Node& n) {
  return where + ":" + std::to_string(n.Mark().line + 1);
}

}  // namespace

std::vector<TypeStandIn> load_type_standins(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::vector<TypeStandIn> out;
  try {
    const YAML::Node root =
        yaml::parse(read_input_file(where, "type stand-in table"), where).node();
    const YAML::Node list = root["standins"];
    if (!list || !list.IsSequence()) throw Error(where + ": expected a 'standins' list");
    for (const YAML::Node& n : list) {
      TypeStandIn s;
      if (!n["type"] || !n["as"] || !n["reason"])
        throw Error(fmt_line(where, n) + ": a stand-in needs type, as and reason");
      s.type = n["type"].as<std::string>();
      s.as = n["as"].as<std::string>();
      s.reason = n["reason"].as<std::string>();
      if (s.type.empty() || s.as.empty() || s.reason.empty())
        throw Error(fmt_line(where, n) + ": type, as and reason must not be empty");
      out.push_back(std::move(s));
    }
  } catch (const YAML::Exception& e) {
    throw Error(where + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return out;
}

std::size_t apply_type_standins(perf::TypeCatalog& catalog,
                                const std::vector<TypeStandIn>& standins) {
  std::size_t added = 0;
  for (const TypeStandIn& s : standins) {
    if (s.type == kUnknownType) {
      if (catalog.find(s.as) != nullptr) catalog.set_unknown_stand_in(s.as, s.reason);
      continue;
    }
    if (catalog.find(s.type) != nullptr || catalog.find(s.as) == nullptr) continue;
    catalog.add_synonym(s.type, catalog.find(s.as)->code);
    ++added;
  }
  return added;
}

}  // namespace tgf::server
