#pragma once
/// ServerConfig: everything tgf-server is told at start-up, from the YAML server config
/// (the settings table, server_settings.h; config/server.yaml is generated from it) and then the command line,
/// which wins. Validation errors throw tgf::Error naming the file, line and field.
/// Tested in tests/server/server_config_test.cpp.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "server/control_server.h"
#include "server/simulation.h"

namespace tgf::server {

struct ServerConfig {
  SimulationConfig sim;
  ControlConfig control;
  bool control_enabled = true;
  std::filesystem::path scenario;   ///< empty: the built-in default scenario
  bool strict_scenario = false;     ///< a .scn line tgf cannot honour stops the load
  std::string unknown_type = "standin";  ///< standin | refuse (config/type_standins.yaml)
  std::filesystem::path fleet_dir;  ///< open-fleet YAML directory
  std::filesystem::path bada_dir;   ///< optional BADA 3 directory (types added to the fleet)
  /// Bank limits of the lateral law per flight phase (seed 7; BADA GPF values unless set) [rad].
  std::optional<double> bank_nominal_rad, bank_max_rad, bank_nominal_to_ld_rad, bank_max_to_ld_rad;
  /// The control token's file (first line), instead of control.token; empty: none.
  std::filesystem::path token_file;
  std::string log_level = "info";
  std::filesystem::path log_file;  ///< empty: console only
  std::filesystem::path journal_file;         ///< --journal: record the run (journal.h)
  std::filesystem::path replay_journal_file;  ///< --replay-journal: repeat a journaled run
};

/// The built-in defaults, with paths inside the source tree's config/ folder.
ServerConfig default_server_config();
/// Applies a YAML server config over `config`. Relative paths are taken from `base_dir`.
void apply_server_config(std::string_view yaml_text, std::string_view source,
                         const std::filesystem::path& base_dir, ServerConfig& config);
/// The global parameters with the config's bank-limit overrides applied; throws tgf::Error when
/// a nominal bank exceeds its maximum.
perf::GlobalParams apply_bank_limits(const ServerConfig& config, perf::GlobalParams g);
/// Settles the control token: control.token (--token), else control.token_file's first line,
/// else `env_token` (TGF_TOKEN) when given and not empty. Both a token and a token file is an
/// error; a token file that is not a small regular file of one line is an error naming it.
void resolve_token(ServerConfig& config, const char* env_token);
/// Refuses settings that contradict each other, which would otherwise be silently ignored
/// (a pcap of the DIS datagrams sent while DIS is off); throws tgf::Error naming both.
void check_setting_combinations(const ServerConfig& config);
/// Reads and applies a YAML config file.
void load_server_config_file(const std::filesystem::path& path, ServerConfig& config);
/// Splits HOST:PORT; false with `why` ("port '99999' is not 0..65535") when it is not one.
bool split_endpoint(std::string_view text, std::string& host, std::uint16_t& port,
                    std::string& why);
/// Parses HOST:PORT (IPv4, hostname-free, or [v6]:port); throws tgf::Error naming `field`.
void parse_endpoint(std::string_view text, std::string_view field, std::string& host,
                    std::uint16_t& port);

}  // namespace tgf::server
