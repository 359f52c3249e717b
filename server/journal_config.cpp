#include "server/journal_config.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string_view>

#include "server/file_fingerprint.h"

namespace tgf::server {
namespace {

// Keys of the run-local settings (see journal_config.h); one ending in '.' or '_' is a prefix.
// start-at, join: a replay follows its journal's clock, not the exercise's.
constexpr std::array<std::string_view, 16> kRunLocal{
    "threads",       "fast-time",      "duration",    "max_lag_s",     "dis.destination",
    "dis.broadcast", "dis.multicast_", "dis.listen_", "control.",      "control",
    "logging.",      "trace.",         "journal",     "replay-journal", "start-at",
    "join"};

std::string absolute_path(const std::string& p) {
  if (p.empty()) return p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

}  // namespace

std::string journal_key(const Setting& s) {
  if (!s.yaml.empty()) return std::string(s.yaml);
  std::string_view f = s.flag;
  while (!f.empty() && f.front() == '-') f.remove_prefix(1);
  return std::string(f);
}

bool journal_run_local(const Setting& s) {
  const std::string key = journal_key(s);
  for (std::string_view r : kRunLocal) {
    const bool prefix = r.back() == '.' || r.back() == '_';
    if (prefix ? key.rfind(r, 0) == 0 : key == r) return true;
  }
  return false;
}

JournalHeader journal_header(const ServerConfig& c) {
  JournalHeader h;
  for (const Setting& s : server_settings()) {
    if (journal_run_local(s) || !s.get) continue;
    std::string value = s.get(c);
    if (s.type == SettingType::path) value = absolute_path(value);
    h.settings.push_back({journal_key(s), std::move(value), 0});
  }
  const auto input = [&h](std::string role, const std::filesystem::path& p) {
    const std::string path = absolute_path(p.string());
    h.inputs.push_back({std::move(role), file_fingerprint(path), path, 0});
  };
  input("scenario", c.scenario);
  input("fleet", c.fleet_dir);
  input("navdata", c.sim.navdata_dir);
  input("bada", c.bada_dir);
  input("dis_entity_types", c.sim.dis_entity_types_file);
  input("type_standins", c.unknown_type == "standin"
                             ? std::filesystem::path(TGF_CONFIG_DIR) / "type_standins.yaml"
                             : std::filesystem::path());
  h.clock = c.sim.as_fast_as_possible ? JournalClock::fast : JournalClock::paced;
  return h;
}

std::vector<std::string> adopt_journal_settings(const JournalHeader& journal, ServerConfig& c) {
  std::vector<std::string> problems;
  for (const JournalSetting& js : journal.settings) {
    const Setting* found = nullptr;
    for (const Setting& s : server_settings())
      if (journal_key(s) == js.key) found = &s;
    if (!found || journal_run_local(*found)) {
      problems.push_back(
          fmt::format("line {}: setting '{}' is not one this tgf-server records", js.line, js.key));
      continue;
    }
    if (js.value.empty()) continue;  // unset (a default of the data): compared, not set
    SettingValue v;
    std::string why;
    if (!parse_setting(*found, js.value, v, why)) {
      problems.push_back(fmt::format("line {}: setting '{}': {}", js.line, js.key, why));
      continue;
    }
    found->set(c, v);
  }
  return problems;
}

std::vector<std::string> journal_differences(const Journal& journal, const JournalHeader& replay) {
  std::vector<std::string> out;
  const auto& jh = journal.header;
  for (const JournalSetting& mine : replay.settings) {
    const auto it = std::find_if(jh.settings.begin(), jh.settings.end(),
                                 [&](const JournalSetting& s) { return s.key == mine.key; });
    if (it == jh.settings.end()) {
      out.push_back(
          fmt::format("setting {}: not in the journal (this run: '{}')", mine.key, mine.value));
      continue;
    }
    const Setting* s = find_setting_yaml(mine.key);
    if (s && s->type == SettingType::path) continue;  // compared by content (the inputs)
    if (it->value != mine.value)
      out.push_back(fmt::format("setting {}: the journal (line {}) has '{}', this run '{}'",
                                mine.key, it->line, it->value, mine.value));
  }
  for (const JournalInput& mine : replay.inputs) {
    const auto it = std::find_if(jh.inputs.begin(), jh.inputs.end(),
                                 [&](const JournalInput& i) { return i.role == mine.role; });
    if (it == jh.inputs.end()) {
      out.push_back(fmt::format("input {}: not in the journal (this run: {} {})", mine.role,
                                mine.fingerprint, mine.path));
    } else if (it->fingerprint != mine.fingerprint) {
      out.push_back(fmt::format(
          "input {}: the journal (line {}) has {} ({}), this run loads {} ({}): other content",
          mine.role, it->line, it->fingerprint, it->path, mine.fingerprint,
          mine.path.empty() ? "none" : mine.path));
    }
  }
  return out;
}

}  // namespace tgf::server
