#include "server/server_settings.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/units.h"
#include "core/yaml_reader.h"
#include "server/pacer.h"

namespace tgf::server {
namespace {

using T = SettingType;
using V = SettingValue;

std::string num_text(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}
std::string int_text(std::int64_t v) { return std::to_string(v); }
std::string bool_text(bool v) { return v ? "true" : "false"; }
std::string endpoint_text(const std::string& host, std::uint16_t port) {
  return (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
         std::to_string(port);
}

double num(const V& v) { return std::get<double>(v); }
std::int64_t whole(const V& v) { return std::get<std::int64_t>(v); }
bool yes(const V& v) { return std::get<bool>(v); }
const std::string& str(const V& v) { return std::get<std::string>(v); }
template <class U>
U as(const V& v) {
  return static_cast<U>(whole(v));
}
void endpoint(const V& v, std::string& host, std::uint16_t& port) {
  std::string why;
  split_endpoint(str(v), host, port, why);  // validated by parse_setting
}
std::chrono::milliseconds millis(double s) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(std::llround(s * 1000.0)));
}
std::string seconds_text(std::chrono::milliseconds ms) {
  return num_text(static_cast<double>(ms.count()) / 1000.0);
}
std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream is(text);
  while (std::getline(is, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}
std::string join_list(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
}
std::string optional_deg(const std::optional<double>& rad) {
  return rad ? num_text(units::rad_to_deg(*rad)) : std::string();
}

constexpr std::array<std::string_view, 2> kUnknownTypeModes{"standin", "refuse"};
constexpr std::array<std::string_view, 7> kLogLevels{"trace", "debug", "info",    "warn",
                                                     "error", "critical", "off"};
constexpr auto kDrAlgorithms = dis::kDrAlgorithmNames.names();
constexpr auto kTimeReferences = dis::kTimeReferenceNames.names();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Integers must convert exactly both ways: 2^53 - 1.
constexpr double kMaxSeed = 9007199254740991.0;

// The settings, in the order of config/server.yaml; command-line-only ones last.
const std::array kSettings = std::to_array<Setting>({
    {.name = "dt", .yaml = "dt_s", .flag = "--dt", .value_name = "S", .type = T::number,
     .lo = 1e-3, .hi = 10.0, .help = "Simulation step [s]",
     .set = [](ServerConfig& c, const V& v) { c.sim.dt_s = num(v); },
     .get = [](const ServerConfig& c) { return num_text(c.sim.dt_s); }},
    {.name = "threads", .yaml = "threads", .flag = "--threads", .value_name = "N",
     .type = T::integer, .lo = 0, .hi = 1024, .help = "Worker threads; 0 = the hardware's",
     .set = [](ServerConfig& c, const V& v) { c.sim.threads = as<unsigned>(v); },
     .get = [](const ServerConfig& c) { return int_text(c.sim.threads); }},
    {.name = "seed", .yaml = "seed", .flag = "--seed", .value_name = "K", .type = T::integer,
     .lo = 0, .hi = kMaxSeed, .help = "Base seed of every per-aircraft random process",
     .set = [](ServerConfig& c, const V& v) { c.sim.seed = as<std::uint64_t>(v); },
     .get = [](const ServerConfig& c) { return std::to_string(c.sim.seed); }},
    {.name = "speed", .yaml = "speed", .flag = "--speed", .value_name = "X", .type = T::number,
     .lo = kMinPace, .hi = kMaxPace,
     .help = "Pace: simulated seconds per wall-clock second (RATE changes it at run time)",
     .set = [](ServerConfig& c, const V& v) { c.sim.speed = num(v); },
     .get = [](const ServerConfig& c) { return num_text(c.sim.speed); }},
    {.name = "max-lag", .yaml = "max_lag_s", .type = T::number, .lo = 1e-3, .hi = 3600.0,
     .help = "Lateness after which the schedule is re-anchored (reported as slip) [s]",
     .set = [](ServerConfig& c, const V& v) { c.sim.max_lag_s = num(v); },
     .get = [](const ServerConfig& c) { return num_text(c.sim.max_lag_s); }},
    {.name = "fleet", .yaml = "fleet_dir", .flag = "--fleet", .value_name = "DIR",
     .type = T::path, .help = "Open-fleet aircraft directory",
     .shown_default = "config/aircraft", .example = "aircraft",
     .set = [](ServerConfig& c, const V& v) { c.fleet_dir = str(v); },
     .get = [](const ServerConfig& c) { return c.fleet_dir.string(); }},
    {.name = "navdata", .yaml = "navdata_dir", .flag = "--navdata", .value_name = "DIR",
     .type = T::path,
     .help = "Nav data directory: fixes, VOR/DMEs, airports, in tgf's YAML and in BlueSky's "
             "nav.dat/fix.dat/airports.dat/apt.dat (config/navdata/README.md)",
     .shown_default = "config/navdata", .example = "navdata",
     .set = [](ServerConfig& c, const V& v) { c.sim.navdata_dir = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.navdata_dir; }},
    {.name = "max-user-waypoints", .yaml = "max_user_waypoints", .flag = "--max-user-waypoints",
     .value_name = "N", .type = T::integer, .lo = 0, .hi = 1000000,
     .help = "Waypoints DEFWPT (and a scenario's waypoints) may define; past it DEFWPT is refused",
     .set = [](ServerConfig& c, const V& v) { c.sim.max_user_waypoints = as<std::size_t>(v); },
     .get = [](const ServerConfig& c) {
       return int_text(static_cast<std::int64_t>(c.sim.max_user_waypoints));
     }},
    {.name = "bada", .yaml = "bada_dir", .flag = "--bada", .value_name = "DIR", .type = T::path,
     .help = "A licensed BADA 3 directory (OPF/APF/GPF/SYNONYM.NEW); its types win",
     .shown_default = "none", .example = "/path/to/BADA_3",
     .set = [](ServerConfig& c, const V& v) { c.bada_dir = str(v); },
     .get = [](const ServerConfig& c) { return c.bada_dir.string(); }},
    {.name = "scenario", .yaml = "scenario", .flag = "--scenario", .value_name = "FILE",
     .type = T::path, .help = "Scenario: YAML (.yaml/.yml) or BlueSky script (.scn)",
     .shown_default = "config/scenarios/default.yaml", .example = "scenarios/default.yaml",
     .set = [](ServerConfig& c, const V& v) { c.scenario = str(v); },
     .get = [](const ServerConfig& c) { return c.scenario.string(); }},
    {.name = "strict", .yaml = "scenario_strict", .flag = "--strict", .type = T::boolean,
     .help = "A .scn line tgf cannot honour stops the load (default: a warning, as BlueSky)",
     .flag_value = true,
     .set = [](ServerConfig& c, const V& v) { c.strict_scenario = yes(v); },
     .get = [](const ServerConfig& c) { return bool_text(c.strict_scenario); }},
    {.name = "unknown-type", .yaml = "unknown_type", .flag = "--unknown-type",
     .value_name = "MODE", .type = T::choice, .choices = kUnknownTypeModes,
     .help = "standin: a designator without a model flies as the stand-in of "
             "config/type_standins.yaml; refuse: CRE refuses it",
     .set = [](ServerConfig& c, const V& v) { c.unknown_type = str(v); },
     .get = [](const ServerConfig& c) { return c.unknown_type; }},

    {.name = "bank nominal", .yaml = "bank_limits.nominal_deg", .type = T::number, .lo = 1.0,
     .hi = 70.0,
     .help = "Nominal bank in climb, cruise, descent and approach (seed 7) [deg]",
     .shown_default = "BADA GPF: 30", .example = "30",
     .set = [](ServerConfig& c, const V& v) { c.bank_nominal_rad = units::deg_to_rad(num(v)); },
     .get = [](const ServerConfig& c) { return optional_deg(c.bank_nominal_rad); }},
    {.name = "bank max", .yaml = "bank_limits.max_deg", .type = T::number, .lo = 1.0, .hi = 70.0,
     .help = "Maximum bank in climb, cruise, descent and approach [deg]",
     .shown_default = "BADA GPF: 45", .example = "45",
     .set = [](ServerConfig& c, const V& v) { c.bank_max_rad = units::deg_to_rad(num(v)); },
     .get = [](const ServerConfig& c) { return optional_deg(c.bank_max_rad); }},
    {.name = "bank nominal take-off/landing", .yaml = "bank_limits.takeoff_landing_nominal_deg",
     .type = T::number, .lo = 1.0, .hi = 70.0, .help = "Nominal bank at take-off and landing [deg]",
     .shown_default = "BADA GPF: 15", .example = "15",
     .set = [](ServerConfig& c,
               const V& v) { c.bank_nominal_to_ld_rad = units::deg_to_rad(num(v)); },
     .get = [](const ServerConfig& c) { return optional_deg(c.bank_nominal_to_ld_rad); }},
    {.name = "bank max take-off/landing", .yaml = "bank_limits.takeoff_landing_max_deg",
     .type = T::number, .lo = 1.0, .hi = 70.0, .help = "Maximum bank at take-off and landing [deg]",
     .shown_default = "BADA GPF: 25", .example = "25",
     .set = [](ServerConfig& c, const V& v) { c.bank_max_to_ld_rad = units::deg_to_rad(num(v)); },
     .get = [](const ServerConfig& c) { return optional_deg(c.bank_max_to_ld_rad); }},

    {.name = "dis", .yaml = "dis.enabled", .flag = "--no-dis", .type = T::boolean,
     .help = "Publish DIS (the flag turns it off)", .flag_value = false,
     .set = [](ServerConfig& c, const V& v) { c.sim.dis_enabled = yes(v); },
     .get = [](const ServerConfig& c) { return bool_text(c.sim.dis_enabled); }},
    {.name = "dis-version", .yaml = "dis.version", .flag = "--dis-version", .value_name = "6|7",
     .type = T::integer, .lo = 6, .hi = 7, .help = "DIS protocol version",
     .set = [](ServerConfig& c,
               const V& v) {
       c.sim.dis.version = whole(v) == 6 ? dis::ProtocolVersion::v6 : dis::ProtocolVersion::v7;
     },
     .get = [](const ServerConfig& c) { return int_text(static_cast<int>(c.sim.dis.version)); }},
    {.name = "exercise", .yaml = "dis.exercise", .flag = "--exercise", .value_name = "ID",
     .type = T::integer, .lo = 1, .hi = 255, .help = "DIS exercise ID",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis.exercise_id = as<std::uint8_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(c.sim.dis.exercise_id); }},
    {.name = "site", .yaml = "dis.site", .flag = "--site", .value_name = "ID", .type = T::integer,
     .lo = 1, .hi = 65534, .help = "DIS site ID",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis.site = as<std::uint16_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(c.sim.dis.site); }},
    {.name = "app", .yaml = "dis.application", .flag = "--app", .value_name = "ID",
     .type = T::integer, .lo = 1, .hi = 65534, .help = "DIS application ID",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis.application = as<std::uint16_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(c.sim.dis.application); }},
    {.name = "dis-applications", .yaml = "dis.applications", .flag = "--dis-applications",
     .value_name = "N", .type = T::integer, .lo = 1, .hi = 64,
     .help = "DIS application IDs the entities are spread over, from dis.application on "
             "(65,533 entities each; 64 hold 4.19 million)",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis_applications = as<std::uint32_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(c.sim.dis_applications); }},
    {.name = "dis-dest", .yaml = "dis.destination", .flag = "--dis-dest",
     .value_name = "HOST:PORT", .type = T::endpoint,
     .help = "DIS destination: unicast, broadcast (with dis.broadcast) or multicast group",
     .set = [](ServerConfig& c, const V& v) { endpoint(v, c.sim.udp.address, c.sim.udp.port); },
     .get = [](const ServerConfig& c) { return endpoint_text(c.sim.udp.address, c.sim.udp.port); }},
    {.name = "broadcast", .yaml = "dis.broadcast", .type = T::boolean,
     .help = "Allow a broadcast destination",
     .set = [](ServerConfig& c, const V& v) { c.sim.udp.broadcast = yes(v); },
     .get = [](const ServerConfig& c) { return bool_text(c.sim.udp.broadcast); }},
    {.name = "multicast TTL", .yaml = "dis.multicast_ttl", .type = T::integer, .lo = 1,
     .hi = 255, .help = "Multicast time to live",
     .set = [](ServerConfig& c, const V& v) { c.sim.udp.multicast_ttl = as<int>(v); },
     .get = [](const ServerConfig& c) { return int_text(c.sim.udp.multicast_ttl); }},
    {.name = "multicast interface", .yaml = "dis.multicast_interface", .type = T::text,
     .help = "Local address of the multicast interface; empty = the system's choice",
     .set = [](ServerConfig& c, const V& v) { c.sim.udp.multicast_interface = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.udp.multicast_interface; }},
    {.name = "dis-bundle", .yaml = "dis.bundle_max_bytes", .flag = "--dis-bundle",
     .value_name = "BYTES", .type = T::integer, .lo = 0, .hi = 8192,
     .help = "Bundle PDUs into datagrams up to this size; 0 = one PDU per datagram (Wireshark "
             "dissects only the first)",
     .set = [](ServerConfig& c, const V& v) { c.sim.udp.bundle_max_bytes = as<std::size_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(static_cast<std::int64_t>(c.sim.udp.bundle_max_bytes)); }},
    {.name = "dead reckoning", .yaml = "dis.dr_algorithm", .type = T::choice,
     .choices = kDrAlgorithms, .help = "Dead-reckoning algorithm announced and applied",
     .set = [](ServerConfig& c,
               const V& v) { c.sim.dis.dr_algorithm = *from_string<dis::DrAlgorithm>(str(v)); },
     .get = [](const ServerConfig& c) { return std::string(to_string(c.sim.dis.dr_algorithm)); }},
    {.name = "position threshold", .yaml = "dis.position_threshold_m", .type = T::number,
     .lo = 0.01, .hi = 1e5, .help = "Dead-reckoning position error that sends an ESPDU [m]",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis.thresholds.position_m = num(v); },
     .get = [](const ServerConfig& c) { return num_text(c.sim.dis.thresholds.position_m); }},
    {.name = "orientation threshold", .yaml = "dis.orientation_threshold_deg", .type = T::number,
     .lo = 0.01, .hi = 180.0, .help = "Dead-reckoning orientation error that sends an ESPDU [deg]",
     .set = [](ServerConfig& c,
               const V& v) { c.sim.dis.thresholds.orientation_rad = units::deg_to_rad(num(v)); },
     .get = [](const ServerConfig& c) {
       return num_text(units::rad_to_deg(c.sim.dis.thresholds.orientation_rad));
     }},
    {.name = "heartbeat", .yaml = "dis.heartbeat_s", .type = T::number, .lo = 0.1, .hi = 3600.0,
     .help = "Longest interval between two ESPDUs of an entity [s]",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis.thresholds.heartbeat_s = num(v); },
     .get = [](const ServerConfig& c) { return num_text(c.sim.dis.thresholds.heartbeat_s); }},
    {.name = "time reference", .yaml = "dis.time_reference", .type = T::choice,
     .choices = kTimeReferences,
     .help = "PDU timestamps: absolute (host clock synchronised to UTC) or relative",
     .set = [](ServerConfig& c,
               const V& v) { c.sim.dis.time_reference = *from_string<dis::TimeReference>(str(v)); },
     .get = [](const ServerConfig& c) { return std::string(to_string(c.sim.dis.time_reference)); }},
    {.name = "dis-listen", .yaml = "dis.listen_port", .flag = "--dis-listen", .value_name = "PORT",
     .type = T::integer, .lo = 0, .hi = 65535,
     .help = "UDP port for DIS exercise control in (Start/Resume, Stop/Freeze, answered with "
             "Acknowledge); 0 = off",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis_listen_port = as<std::uint16_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(c.sim.dis_listen_port); }},
    {.name = "dis-listen address", .yaml = "dis.listen_address", .type = T::text,
     .help = "Local address of the exercise-control port; loopback unless dis.listen_allow_remote",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis_listen_address = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.dis_listen_address; }},
    {.name = "dis-listen-allow-remote", .yaml = "dis.listen_allow_remote",
     .flag = "--dis-listen-allow-remote", .type = T::boolean,
     .help = "Allow a non-loopback exercise-control address (DIS carries no credential: "
             "prefer an allow-list)",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis_listen_allow_remote = yes(v); },
     .get = [](const ServerConfig& c) { return bool_text(c.sim.dis_listen_allow_remote); }},
    {.name = "dis-listen-allow-from", .yaml = "dis.listen_allow_from",
     .flag = "--dis-listen-allow-from", .value_name = "ADDRS", .type = T::text,
     .help = "Comma-separated IP addresses whose exercise control is heard; empty = any sender",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis_listen_allow_from = split_list(str(v)); },
     .get = [](const ServerConfig& c) { return join_list(c.sim.dis_listen_allow_from); }},
    {.name = "dis entity types", .yaml = "dis.entity_types", .type = T::path,
     .help = "SISO-REF-010 entity type of each ICAO designator (tools/fleet/derive.py writes it)",
     .shown_default = "config/dis_entity_types.yaml", .example = "dis_entity_types.yaml",
     .set = [](ServerConfig& c, const V& v) { c.sim.dis_entity_types_file = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.dis_entity_types_file; }},

    {.name = "control", .yaml = "control.enabled", .flag = "--no-control", .type = T::boolean,
     .help = "Open the control socket (the flag turns it off)", .flag_value = false,
     .set = [](ServerConfig& c, const V& v) { c.control_enabled = yes(v); },
     .get = [](const ServerConfig& c) { return bool_text(c.control_enabled); }},
    {.name = "control address", .yaml = "control.address", .type = T::text,
     .help = "Control socket address; loopback unless you choose otherwise",
     .set = [](ServerConfig& c, const V& v) { c.control.address = str(v); },
     .get = [](const ServerConfig& c) { return c.control.address; }},
    {.name = "control port", .yaml = "control.port", .type = T::integer, .lo = 0, .hi = 65535,
     .help = "Control socket port; 0 = any free port",
     .set = [](ServerConfig& c, const V& v) { c.control.port = as<std::uint16_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(c.control.port); }},
    {.name = "token", .yaml = "control.token", .flag = "--token", .value_name = "T",
     .type = T::text,
     .help = "Shared token clients must send first (AUTH token); required for any non-loopback "
             "address",
     .set = [](ServerConfig& c, const V& v) { c.control.session.token = str(v); },
     .get = [](const ServerConfig& c) { return c.control.session.token; }},
    {.name = "token-file", .yaml = "control.token_file", .flag = "--token-file",
     .value_name = "FILE", .type = T::path,
     .help = "Read the token from this file's first line (unlike --token, not shown in "
             "/proc/PID/cmdline); TGF_TOKEN in the environment is the other way",
     .shown_default = "none", .example = "control.token",
     .set = [](ServerConfig& c, const V& v) { c.token_file = str(v); },
     .get = [](const ServerConfig& c) { return c.token_file.string(); }},
    {.name = "allow-remote-without-token", .yaml = "control.allow_remote_without_token",
     .flag = "--allow-remote-without-token", .type = T::boolean,
     .help = "Allow a non-loopback control address without a token (not recommended)",
     .set = [](ServerConfig& c, const V& v) { c.control.allow_remote_without_token = yes(v); },
     .get = [](const ServerConfig& c) { return bool_text(c.control.allow_remote_without_token); }},
    {.name = "max sessions", .yaml = "control.max_sessions", .type = T::integer, .lo = 1,
     .hi = 10000, .help = "Control connections served at once",
     .set = [](ServerConfig& c, const V& v) { c.control.max_sessions = as<std::size_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(static_cast<std::int64_t>(c.control.max_sessions)); }},
    {.name = "loopback reserved sessions", .yaml = "control.loopback_reserved", .type = T::integer,
     .lo = 0, .hi = 9999,
     .help = "Of max_sessions, slots only a loopback client gets (the local operator's)",
     .set = [](ServerConfig& c, const V& v) { c.control.loopback_reserved = as<std::size_t>(v); },
     .get = [](const ServerConfig& c) { return int_text(static_cast<std::int64_t>(c.control.loopback_reserved)); }},
    {.name = "idle-timeout", .yaml = "control.idle_timeout_s", .flag = "--idle-timeout",
     .value_name = "SECONDS", .type = T::number, .lo = 0.0, .hi = 86400.0,
     .help = "Close a control session that sends nothing for this long; 0 = never",
     .set = [](ServerConfig& c, const V& v) { c.control.session.idle_timeout = millis(num(v)); },
     .get = [](const ServerConfig& c) { return seconds_text(c.control.session.idle_timeout); }},
    {.name = "write timeout", .yaml = "control.write_timeout_s", .type = T::number, .lo = 0.1,
     .hi = 3600.0,
     .help = "Close a control session whose replies wait this long to be read [s]",
     .set = [](ServerConfig& c, const V& v) { c.control.session.write_timeout = millis(num(v)); },
     .get = [](const ServerConfig& c) { return seconds_text(c.control.session.write_timeout); }},

    {.name = "log-level", .yaml = "logging.level", .flag = "--log-level", .value_name = "LEVEL",
     .type = T::choice, .choices = kLogLevels, .help = "Log level",
     .set = [](ServerConfig& c, const V& v) { c.log_level = str(v); },
     .get = [](const ServerConfig& c) { return c.log_level; }},
    {.name = "log-file", .yaml = "logging.file", .flag = "--log-file", .value_name = "FILE",
     .type = T::path, .help = "Also log to this file; empty = console only",
     .set = [](ServerConfig& c, const V& v) { c.log_file = str(v); },
     .get = [](const ServerConfig& c) { return c.log_file.string(); }},
    {.name = "stats-interval", .yaml = "logging.stats_interval_s", .flag = "--stats-interval",
     .value_name = "S", .type = T::number, .lo = 0.0, .hi = 86400.0,
     .help = "Seconds between status log lines; 0 = off",
     .set = [](ServerConfig& c, const V& v) { c.sim.stats_interval_s = num(v); },
     .get = [](const ServerConfig& c) { return num_text(c.sim.stats_interval_s); }},

    {.name = "trace", .yaml = "trace.file", .flag = "--trace", .value_name = "FILE",
     .type = T::path, .help = "Write a CSV trace (one row per aircraft per interval)",
     .shown_default = "none", .example = "trace.csv",
     .set = [](ServerConfig& c, const V& v) { c.sim.trace_path = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.trace_path; }},
    {.name = "record", .yaml = "trace.record_pcap", .flag = "--record", .value_name = "FILE",
     .type = T::path, .help = "Record every DIS datagram sent as a pcap (Wireshark, tgf-replay)",
     .shown_default = "none", .example = "run.pcap",
     .set = [](ServerConfig& c, const V& v) { c.sim.record_path = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.record_path; }},
    {.name = "journal", .yaml = "trace.journal", .flag = "--journal", .value_name = "FILE",
     .type = T::path,
     .help = "Record the run's configuration and every command with its tick, for "
             "--replay-journal (docs/reproducing-incidents.md)",
     .shown_default = "none", .example = "run.journal",
     .set = [](ServerConfig& c, const V& v) { c.journal_file = str(v); },
     .get = [](const ServerConfig& c) { return c.journal_file.string(); }},
    {.name = "trace-interval", .yaml = "trace.interval_s", .flag = "--trace-interval",
     .value_name = "S", .type = T::number, .lo = 1e-3, .hi = 86400.0,
     .help = "Simulated seconds between trace rows",
     .set = [](ServerConfig& c, const V& v) { c.sim.trace_interval_s = num(v); },
     .get = [](const ServerConfig& c) { return num_text(c.sim.trace_interval_s); }},

    {.name = "fast-time", .flag = "--fast-time", .type = T::flag,
     .help = "Run as fast as possible (no pacing); use with --duration. Paused (PAUSE, a .scn "
             "HOLD) it waits for OP on the control socket, or ends with --no-control",
     .set = [](ServerConfig& c, const V&) { c.sim.as_fast_as_possible = true; },
     .get = [](const ServerConfig& c) { return bool_text(c.sim.as_fast_as_possible); }},
    {.name = "duration", .flag = "--duration", .value_name = "S", .type = T::number, .lo = 0.0,
     .hi = kInf, .help = "Stop cleanly after this many simulated seconds (also in real time)",
     .shown_default = "run until stopped",
     .set = [](ServerConfig& c, const V& v) { c.sim.duration_s = num(v); },
     .get = [](const ServerConfig& c) {
       return c.sim.duration_s ? num_text(*c.sim.duration_s) : std::string();
     }},
    {.name = "control endpoint", .flag = "--control", .value_name = "HOST:PORT",
     .type = T::endpoint, .help = "Control socket (control.address and control.port)",
     .set = [](ServerConfig& c, const V& v) { endpoint(v, c.control.address, c.control.port); },
     .get = [](const ServerConfig& c) { return endpoint_text(c.control.address, c.control.port); }},
    {.name = "replay-journal", .flag = "--replay-journal", .value_name = "FILE",
     .type = T::path,
     .help = "Repeat a --journal run tick for tick with its configuration (paced, or with "
             "--fast-time); no control socket or DIS input. Exit 1 if it diverges",
     .shown_default = "off",
     .set = [](ServerConfig& c, const V& v) { c.replay_journal_file = str(v); },
     .get = [](const ServerConfig& c) { return c.replay_journal_file.string(); }},
    {.name = "partition", .flag = "--partition", .value_name = "K/N", .type = T::text,
     .help = "Fly share K of N of the scenario's callsigns (1 + FNV-1a-64(callsign) mod N) as "
             "DIS site dis.site + K - 1; CRE of another share's callsign is refused "
             "(docs/multi-host.md)",
     .shown_default = "1/1 (everything)",
     .set = [](ServerConfig& c, const V& v) { c.sim.partition = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.partition; }},
    {.name = "start-at", .flag = "--start-at", .value_name = "UTC",
     .type = T::text,
     .help = "Wall time of simulated t = 0 shared by an exercise's processes "
             "(2026-12-12T14:00:00Z or Unix seconds): waits for it, or catches up in fast time "
             "when later (docs/multi-host.md)",
     .shown_default = "at start",
     .set = [](ServerConfig& c, const V& v) { c.sim.start_at = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.start_at; }},
    {.name = "join", .flag = "--join", .value_name = "HOST:PORT", .type = T::endpoint,
     .help = "With --start-at, a late start takes the exercise's time, pause and rate from this "
             "running partition's control socket (STATUS), not from the wall clock alone",
     .shown_default = "off",
     .set = [](ServerConfig& c, const V& v) { c.sim.join = str(v); },
     .get = [](const ServerConfig& c) { return c.sim.join; }},
});

std::string section_of(std::string_view yaml) {
  const auto dot = yaml.find('.');
  return dot == std::string_view::npos ? std::string() : std::string(yaml.substr(0, dot));
}
std::string_view key_of(std::string_view yaml) {
  const auto dot = yaml.find('.');
  return dot == std::string_view::npos ? yaml : yaml.substr(dot + 1);
}
// A YAML scalar that reads back as the same text.
std::string yaml_scalar(const std::string& t) {
  const bool quote = t.empty() || t.find_first_of("#{}[],&*!|>'\"%@`\\") != std::string::npos ||
                     t.find(": ") != std::string::npos || t.back() == ':' || t.front() == ' ' ||
                     t.back() == ' ';
  if (!quote) return t;
  std::string out = "\"";
  for (char c : t) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::span<const Setting> server_settings() { return kSettings; }

const Setting* find_setting_yaml(std::string_view yaml_path) {
  for (const Setting& s : kSettings)
    if (!s.yaml.empty() && s.yaml == yaml_path) return &s;
  return nullptr;
}

std::string setting_range(const Setting& s) {
  switch (s.type) {
    case T::number:
      return yaml::range_text(s.lo, s.hi);
    case T::integer:
      return "[" + int_text(static_cast<std::int64_t>(s.lo)) + ", " +
             int_text(static_cast<std::int64_t>(s.hi)) + "]";
    case T::choice:
      return yaml::join_names(s.choices);
    case T::boolean:
      return std::string(yaml::kBoolAllowed);
    case T::endpoint:
      return "HOST:PORT";
    case T::flag:
    case T::text:
    case T::path:
      return "";
  }
  return "";
}

bool parse_setting(const Setting& s, std::string_view text, SettingValue& out, std::string& why) {
  const std::string quoted = "'" + std::string(text) + "'";
  switch (s.type) {
    case T::flag:
      out = true;
      return true;
    case T::boolean:
      if (const auto b = yaml::parse_bool(text)) {
        out = *b;
        return true;
      }
      why = quoted + " is not a boolean (allowed: " + std::string(yaml::kBoolAllowed) + ")";
      return false;
    case T::integer:
      if (const auto i = yaml::parse_integer(text)) {
        if (static_cast<double>(*i) < s.lo || static_cast<double>(*i) > s.hi) {
          why = std::string(text) + " is outside " + setting_range(s);
          return false;
        }
        out = *i;
        return true;
      }
      why = quoted + " is not an integer";
      return false;
    case T::number:
      if (const auto d = yaml::parse_number(text)) {
        if (*d < s.lo || *d > s.hi) {
          why = std::string(text) + " is outside " + setting_range(s);
          return false;
        }
        out = *d;
        return true;
      }
      why = quoted + " is not a number";
      return false;
    case T::choice:
      if (std::find(s.choices.begin(), s.choices.end(), text) == s.choices.end()) {
        why = quoted + " is not allowed (allowed: " + setting_range(s) + ")";
        return false;
      }
      out = std::string(text);
      return true;
    case T::endpoint: {
      std::string host;
      std::uint16_t port = 0;
      if (!split_endpoint(text, host, port, why)) return false;
      out = std::string(text);
      return true;
    }
    case T::text:
    case T::path:
      out = std::string(text);
      return true;
  }
  return false;
}

std::string setting_default(const Setting& s) {
  if (!s.shown_default.empty()) return std::string(s.shown_default);
  std::string v = s.get(default_server_config());
  if (s.type == T::flag) return "off";
  return v.empty() ? "empty" : v;
}

std::string setting_cli_help(const Setting& s) {
  std::string out(s.help);
  const std::string range = s.type == T::boolean || s.type == T::endpoint ? "" : setting_range(s);
  std::string extra;
  if (!range.empty()) extra = range;
  if (!s.yaml.empty()) extra += std::string(extra.empty() ? "" : "; ") + "config " + std::string(s.yaml);
  if (s.type != T::boolean && s.type != T::flag)
    extra += std::string(extra.empty() ? "" : "; ") + "default " + setting_default(s);
  return extra.empty() ? out : out + " (" + extra + ")";
}

std::string server_yaml_text() {
  std::ostringstream os;
  os << "# tgf-server defaults. Every key is optional; the command line wins over this file.\n"
        "# Relative paths are taken from this file's folder. Booleans: true/false, yes/no, on/off.\n"
        "# Generated from server/server_settings.cpp (tgf-server --print-config-yaml); edit the\n"
        "# table there, then regenerate: tests/server/server_settings_test.cpp checks this file.\n";
  const ServerConfig defaults = default_server_config();
  std::string section = "-";
  bool commented_section = false;
  for (const Setting& s : kSettings) {
    if (s.yaml.empty()) continue;
    const std::string sec = section_of(s.yaml);
    if (sec != section) {
      section = sec;
      if (!sec.empty()) {
        // A section whose settings are all off by default is shown commented out.
        commented_section = true;
        for (const Setting& o : kSettings)
          if (section_of(o.yaml) == sec && !o.yaml.empty())
            commented_section = commented_section && !o.example.empty() && o.get(defaults).empty();
        os << '\n' << (commented_section ? "# " : "") << sec << ":\n";
      }
    }
    const std::string indent = sec.empty() ? "" : "  ";
    const std::string current = s.get(defaults);
    const bool off = current.empty() && !s.example.empty();  // shown as a commented example
    // Off by default: the example; a shipped folder: relative to this file; else the default.
    const std::string value = off || (s.type == T::path && !s.example.empty())
                                  ? std::string(s.example)
                                  : current;
    const bool section_off = !sec.empty() && commented_section;
    std::string line = (section_off ? "# " + indent : indent + (off ? "# " : "")) +
                       std::string(key_of(s.yaml)) + ": " + yaml_scalar(value);
    std::string comment = std::string(s.help);
    const std::string range = s.type == T::boolean ? "" : setting_range(s);
    if (!range.empty()) comment += "; " + range;
    if (!s.flag.empty()) comment += "; " + std::string(s.flag);
    if (line.size() < 34) line.resize(34, ' ');
    if (line.size() + 3 + comment.size() <= 100) {
      os << line << " # " << comment << '\n';
    } else {  // too long for one line: the comment goes above
      os << (section_off ? "# " + indent : indent) << "# " << comment << '\n';
      while (!line.empty() && line.back() == ' ') line.pop_back();
      os << line << '\n';
    }
  }
  return os.str();
}

std::string options_markdown() {
  std::ostringstream os;
  os << "<!-- Generated from server/server_settings.cpp (tgf-server --print-options-markdown); "
        "checked by tests/server/server_settings_test.cpp. -->\n"
        "| option | config key | meaning | accepts | default |\n"
        "| --- | --- | --- | --- | --- |\n"
        "| `--config FILE` | | server config (YAML); the command line wins over it | | "
        "`config/server.yaml` |\n";
  auto cell = [](std::string t) {
    std::string out;
    for (char c : t) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  for (const Setting& s : kSettings) {
    if (s.flag.empty()) continue;
    std::string option = std::string(s.flag);
    if (s.type != T::boolean && s.type != T::flag) option += " " + std::string(s.value_name);
    const std::string range = s.type == T::boolean ? "" : setting_range(s);
    std::string dflt = s.type == T::flag || s.type == T::boolean ? "" : setting_default(s);
    os << "| `" << cell(option) << "` | " << (s.yaml.empty() ? "" : "`" + std::string(s.yaml) + "`")
       << " | " << cell(std::string(s.help)) << " | " << cell(range) << " | "
       << (dflt.empty() ? "" : "`" + cell(dflt) + "`") << " |\n";
  }
  return os.str();
}

}  // namespace tgf::server
