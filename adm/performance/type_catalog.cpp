#include "adm/performance/type_catalog.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"

namespace tgf::perf {
namespace {
std::string upper(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}
}  // namespace

const AircraftType& TypeCatalog::add(AircraftType type) {
  if (type.code.empty()) throw Error("type catalog: an aircraft type needs a code");
  std::vector<std::string> keys{upper(type.code)};
  for (const auto& s : type.synonyms) {
    if (s.empty()) throw Error("type catalog: type " + type.code + " has an empty synonym");
    keys.push_back(upper(s));
  }
  for (const auto& k : keys) {
    if (auto it = index_.find(k); it != index_.end()) {
      throw Error("type catalog: '" + k + "' of type " + type.code + " already names type " +
                  types_[it->second]->code);
    }
  }
  const std::size_t i = types_.size();
  types_.push_back(std::make_shared<const AircraftType>(std::move(type)));
  for (auto& k : keys) index_.emplace(std::move(k), i);
  return *types_.back();
}

void TypeCatalog::add_synonym(std::string_view name, std::string_view code) {
  if (name.empty()) throw Error("type catalog: empty synonym for type " + std::string(code));
  const auto target = index_.find(upper(code));
  if (target == index_.end()) {
    throw Error("type catalog: synonym " + std::string(name) + " names unknown type '" +
                std::string(code) + "'");
  }
  const std::string key = upper(name);
  if (auto it = index_.find(key); it != index_.end()) {
    if (it->second == target->second) return;
    throw Error("type catalog: synonym " + key + " for type " + types_[target->second]->code +
                " already names type " + types_[it->second]->code);
  }
  index_.emplace(key, target->second);
}

void TypeCatalog::set_unknown_stand_in(std::string_view code, std::string reason) {
  const AircraftType* t = find(code);
  if (!t) throw Error("unknown-type stand-in: no aircraft type '" + std::string(code) + "'");
  unknown_code_ = t->code;
  unknown_reason_ = std::move(reason);
}

const AircraftType* TypeCatalog::unknown_stand_in() const {
  return unknown_code_.empty() ? nullptr : find(unknown_code_);
}

const AircraftType* TypeCatalog::find(std::string_view name) const {
  const auto it = index_.find(upper(name));
  return it == index_.end() ? nullptr : types_[it->second].get();
}

std::shared_ptr<const AircraftType> TypeCatalog::find_shared(std::string_view name) const {
  const auto it = index_.find(upper(name));
  return it == index_.end() ? nullptr : types_[it->second];
}

std::vector<std::string> TypeCatalog::codes() const {
  std::vector<std::string> out;
  out.reserve(types_.size());
  for (const auto& t : types_) out.push_back(t->code);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<std::string, std::string>> TypeCatalog::keys() const {
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(index_.size());
  for (const auto& [k, i] : index_) out.emplace_back(k, types_[i]->code);
  return out;
}

}  // namespace tgf::perf
