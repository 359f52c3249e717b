#include "server/dis_entity_types.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/excerpt.h"
#include "core/input_file.h"
#include "core/yaml_reader.h"
#include "dis/entity_type.h"

namespace tgf::server {
namespace {

constexpr std::array<std::string_view, 7> kFields{"kind",        "domain",   "country", "category",
                                                  "subcategory", "specific", "extra"};

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

[[noreturn]] void fail(std::string_view source, const YAML::Mark& m, std::string_view key,
                       const std::string& why) {
  std::ostringstream os;
  os << source;
  if (m.line >= 0) os << ':' << m.line + 1 << ':' << m.column + 1;
  os << ": " << key << ": " << why;
  throw Error(os.str());
}

std::string allowed_fields() {
  std::string s;
  for (auto f : kFields) s += (s.empty() ? "" : ", ") + std::string(f);
  return s;
}

unsigned field(std::string_view source, const YAML::Node& entry, std::string_view key,
               std::string_view name, unsigned max) {
  const YAML::Node n = entry[std::string(name)];
  const std::string where = std::string(key) + "." + std::string(name);
  if (!n) fail(source, entry.Mark(), where, "missing (allowed: " + allowed_fields() + ")");
  if (!n.IsScalar()) fail(source, n.Mark(), where, "expected an integer");
  const std::string t = n.Scalar();
  unsigned v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || v > max)
    fail(source, n.Mark(), where, "'" + excerpt(t) + "' is not an integer in 0.." + std::to_string(max));
  return v;
}

}  // namespace

DisEntityTypes DisEntityTypes::parse(std::string_view text, std::string_view source) {
  // The shared reader: duplicate keys and a second document are refused there.
  const YAML::Node root = yaml::parse(text, source).node();
  DisEntityTypes table;
  if (root.IsNull()) return table;
  if (!root.IsMap()) fail(source, root.Mark(), "table", "expected a mapping ICAO: {kind, ...}");
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) fail(source, kv.first.Mark(), "table", "expected a designator");
    const std::string key = kv.first.Scalar();
    bool ok = !key.empty();
    for (char c : key) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!ok) fail(source, kv.first.Mark(), excerpt(key), "not a type designator (letters, digits, _)");
    const YAML::Node& e = kv.second;
    if (!e.IsMap()) fail(source, e.Mark(), key, "expected {" + allowed_fields() + "}");
    for (const auto& f : e) {
      const std::string name = f.first.IsScalar() ? f.first.Scalar() : std::string();
      bool known = false;
      for (auto k : kFields) known = known || k == name;
      if (!known)
        fail(source, f.first.Mark(), key + "." + name,
             "unknown field (allowed: " + allowed_fields() + ")");
    }
    dis::EntityType t;
    t.kind = static_cast<std::uint8_t>(field(source, e, key, "kind", 255));
    t.domain = static_cast<std::uint8_t>(field(source, e, key, "domain", 255));
    t.country = static_cast<std::uint16_t>(field(source, e, key, "country", 65535));
    t.category = static_cast<std::uint8_t>(field(source, e, key, "category", 255));
    t.subcategory = static_cast<std::uint8_t>(field(source, e, key, "subcategory", 255));
    t.specific = static_cast<std::uint8_t>(field(source, e, key, "specific", 255));
    t.extra = static_cast<std::uint8_t>(field(source, e, key, "extra", 255));
    if (!table.by_designator_.emplace(upper(key), t).second)
      fail(source, kv.first.Mark(), key, "listed twice");
  }
  return table;
}

DisEntityTypes DisEntityTypes::load_file(const std::filesystem::path& path) {
  return parse(read_input_file(path.string(), "DIS entity type table"), path.string());
}

const dis::EntityType* DisEntityTypes::find(std::string_view designator) const {
  const auto it = by_designator_.find(upper(designator));
  return it == by_designator_.end() ? nullptr : &it->second;
}

dis::EntityType DisEntityTypes::of(const perf::AircraftType& type) const {
  if (const dis::EntityType* t = find(type.code)) return *t;
  return generic_entity_type(type);
}

dis::EntityType generic_entity_type(const perf::AircraftType& t) {
  const auto prop = t.engine_type == perf::EngineType::jet         ? dis::Propulsion::jet
                    : t.engine_type == perf::EngineType::turboprop ? dis::Propulsion::turboprop
                                                                   : dis::Propulsion::piston;
  dis::WakeClass wake = dis::WakeClass::medium;
  switch (t.wake) {
    case perf::WakeCategory::light:
      wake = dis::WakeClass::light;
      break;
    case perf::WakeCategory::medium:
      wake = dis::WakeClass::medium;
      break;
    case perf::WakeCategory::heavy:
      wake = dis::WakeClass::heavy;
      break;
    case perf::WakeCategory::super:
      wake = dis::WakeClass::super;
      break;
  }
  return dis::generic_entity_type(prop, t.engine_count, wake, t.m_max_kg);
}

}  // namespace tgf::server
