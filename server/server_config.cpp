#include "server/server_config.h"

#include <charconv>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "core/yaml_reader.h"
#include "server/server_settings.h"

namespace tgf::server {

ServerConfig default_server_config() {
  ServerConfig c;
  const std::filesystem::path config_dir = TGF_CONFIG_DIR;
  c.fleet_dir = config_dir / "aircraft";
  c.sim.navdata_dir = (config_dir / "navdata").string();
  c.sim.dis_entity_types_file = (config_dir / "dis_entity_types.yaml").string();
  return c;
}

bool split_endpoint(std::string_view text, std::string& host, std::uint16_t& port,
                    std::string& why) {
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size()) {
    why = "'" + std::string(text) + "' is not HOST:PORT";
    return false;
  }
  std::string_view h = text.substr(0, colon);
  if (h.size() >= 2 && h.front() == '[' && h.back() == ']') h = h.substr(1, h.size() - 2);
  const auto p = text.substr(colon + 1);
  unsigned v = 0;
  auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), v);
  if (ec != std::errc() || ptr != p.data() + p.size() || v > 65535) {
    why = "port '" + std::string(p) + "' is not 0..65535";
    return false;
  }
  host = std::string(h);
  port = static_cast<std::uint16_t>(v);
  return true;
}

void parse_endpoint(std::string_view text, std::string_view field, std::string& host,
                    std::uint16_t& port) {
  std::string why;
  if (!split_endpoint(text, host, port, why)) throw Error(std::string(field) + ": " + why);
}

void apply_server_config(std::string_view text, std::string_view source,
                         const std::filesystem::path& base_dir, ServerConfig& c) {
  const yaml::Field root = yaml::parse(text, source);
  if (!root.present()) return;
  // The allowed keys come from the settings table: top-level settings and sections.
  std::vector<std::string_view> top;
  std::set<std::string_view, std::less<>> sections;
  for (const Setting& s : server_settings()) {
    if (s.yaml.empty()) continue;
    const auto dot = s.yaml.find('.');
    const std::string_view head = s.yaml.substr(0, dot);
    if (dot == std::string_view::npos || sections.insert(head).second) top.push_back(head);
  }
  ServerConfig next = c;  // all or nothing
  auto apply = [&](const Setting& s, const yaml::Field& f) {
    std::string text_value = f.text();
    SettingValue v;
    std::string why;
    if (!parse_setting(s, text_value, v, why)) f.fail(why);
    if (s.type == SettingType::path) {
      const std::filesystem::path p = text_value;
      v = p.empty() || p.is_absolute() ? p.string() : (base_dir / p).string();
    }
    s.set(next, v);
  };
  root.allow_keys(top);
  for (const auto& [key, field] : root.entries()) {
    if (!sections.contains(key)) {
      apply(*find_setting_yaml(key), field);
      continue;
    }
    if (!field.present()) continue;  // a section with every key commented out
    std::vector<std::string_view> keys;
    const std::string prefix = key + ".";
    for (const Setting& s : server_settings())
      if (s.yaml.starts_with(prefix)) keys.push_back(s.yaml.substr(prefix.size()));
    field.allow_keys(keys);
    for (const auto& [sub, value] : field.entries()) apply(*find_setting_yaml(prefix + sub), value);
  }
  c = std::move(next);
}

perf::GlobalParams apply_bank_limits(const ServerConfig& c, perf::GlobalParams g) {
  if (c.bank_nominal_rad) g.bank_nom_other_rad = *c.bank_nominal_rad;
  if (c.bank_max_rad) g.bank_max_other_rad = *c.bank_max_rad;
  if (c.bank_nominal_to_ld_rad) g.bank_nom_to_ld_rad = *c.bank_nominal_to_ld_rad;
  if (c.bank_max_to_ld_rad) g.bank_max_to_ld_rad = *c.bank_max_to_ld_rad;
  if (g.bank_nom_other_rad > g.bank_max_other_rad || g.bank_nom_to_ld_rad > g.bank_max_to_ld_rad)
    throw Error("bank_limits: a nominal bank angle exceeds its maximum");
  return g;
}

namespace {
// A token file holds one line; anything longer than this is not one. [PROPOSED] 4 KiB.
constexpr std::uintmax_t kMaxTokenFileBytes = 4096;

std::string read_token_file(const std::filesystem::path& path) {
  const std::string where = "control.token_file " + path.string() + ": ";
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw Error(where + "cannot open it");
  if (!std::filesystem::is_regular_file(status)) throw Error(where + "not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxTokenFileBytes)
    throw Error(where + "larger than " + std::to_string(kMaxTokenFileBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(where + "cannot open it");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // One line, its terminator optional (LF or CRLF).
  if (!text.empty() && text.back() == '\n') text.pop_back();
  if (!text.empty() && text.back() == '\r') text.pop_back();
  if (text.empty()) throw Error(where + "empty");
  if (text.find_first_of("\r\n") != std::string::npos)
    throw Error(where + "more than one line (the token is the whole first line)");
  return text;
}
}  // namespace

void resolve_token(ServerConfig& config, const char* env_token) {
  std::string& token = config.control.session.token;
  if (!config.token_file.empty()) {
    if (!token.empty())
      throw Error("control: both a token (control.token, --token) and a token file "
                  "(control.token_file, --token-file); give one");
    token = read_token_file(config.token_file);
  } else if (token.empty() && env_token && *env_token) {
    token = env_token;
  }
}

void check_setting_combinations(const ServerConfig& config) {
  if (!config.sim.dis_enabled && !config.sim.record_path.empty())
    throw Error("trace.record_pcap (--record) records the DIS datagrams sent, but DIS is off "
                "(dis.enabled false, --no-dis): give one of them");
  if (!config.sim.join.empty() && config.sim.start_at.empty())
    throw Error("--join takes the exercise's time from a running partition of a shared clock, "
                "but no --start-at is given: give both, or neither");
}

void load_server_config_file(const std::filesystem::path& path, ServerConfig& config) {
  apply_server_config(read_input_file(path.string(), "server config"), path.filename().string(),
                      path.parent_path(), config);
}

}  // namespace tgf::server
