#include "server/server_config.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "core/units.h"

using namespace tgf;
using server::ServerConfig;

namespace {
ServerConfig apply(const std::string& yaml) {
  ServerConfig c = server::default_server_config();
  server::apply_server_config(yaml, "test.yaml", "/base", c);
  return c;
}
std::string config_error_of(const std::string& yaml) {
  try {
    apply(yaml);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ServerConfig, ShippedDefaultsLoad) {
  ServerConfig c = server::default_server_config();
  server::load_server_config_file(std::string(TGF_SOURCE_DIR) + "/config/server.yaml", c);
  EXPECT_DOUBLE_EQ(c.sim.dt_s, 0.1);
  EXPECT_EQ(c.control.address, "127.0.0.1");  // loopback unless the user chooses otherwise
  EXPECT_EQ(c.sim.udp.address, "127.0.0.1");
  EXPECT_EQ(c.sim.udp.port, 3000);
  EXPECT_EQ(c.sim.dis_listen_port, 0);
  EXPECT_EQ(std::filesystem::path(c.sim.dis_entity_types_file),
            std::filesystem::path(TGF_SOURCE_DIR) / "config" / "dis_entity_types.yaml");
}

TEST(ServerConfig, DisEntityTypeTableIsAPathFromTheConfigFolder) {
  EXPECT_EQ(apply("dis: {entity_types: types.yaml}\n").sim.dis_entity_types_file,
            "/base/types.yaml");
  EXPECT_EQ(apply("dis: {entity_types: /etc/tgf/types.yaml}\n").sim.dis_entity_types_file,
            "/etc/tgf/types.yaml");
  EXPECT_EQ(apply("dis: {entity_types: \"\"}\n").sim.dis_entity_types_file, "");  // generic only
}

TEST(ServerConfig, ValuesAndRelativePaths) {
  const auto c = apply(
      "dt_s: 0.5\nfleet_dir: fleet\ndis: {version: 6, destination: 239.1.2.3:3001, dr_algorithm: "
      "fpw,"
      " heartbeat_s: 2}\ncontrol: {port: 6000, token: s3cret}\ntrace: {file: t.csv, interval_s: "
      "5}\n"
      "bank_limits: {nominal_deg: 25, max_deg: 35}\n");
  EXPECT_DOUBLE_EQ(c.sim.dt_s, 0.5);
  EXPECT_EQ(c.fleet_dir, std::filesystem::path("/base/fleet"));
  EXPECT_EQ(c.sim.dis.version, dis::ProtocolVersion::v6);
  EXPECT_EQ(c.sim.udp.address, "239.1.2.3");
  EXPECT_EQ(c.sim.udp.port, 3001);
  EXPECT_EQ(c.sim.dis.dr_algorithm, dis::DrAlgorithm::fpw);
  EXPECT_DOUBLE_EQ(c.sim.dis.thresholds.heartbeat_s, 2.0);
  EXPECT_EQ(c.control.port, 6000);
  EXPECT_EQ(c.control.session.token, "s3cret");
  EXPECT_EQ(c.sim.trace_path, "/base/t.csv");
  const auto g = server::apply_bank_limits(c, perf::GlobalParams{});
  EXPECT_DOUBLE_EQ(g.bank_nom_other_rad, units::deg_to_rad(25));
  EXPECT_DOUBLE_EQ(g.bank_max_other_rad, units::deg_to_rad(35));
  EXPECT_DOUBLE_EQ(g.bank_nom_to_ld_rad, perf::GlobalParams{}.bank_nom_to_ld_rad);
}

TEST(ServerConfig, ErrorsNameLineColumnAndKey) {
  EXPECT_EQ(config_error_of("dt_s: 0.1\nbogus: 1\n").rfind("test.yaml:2:1: bogus: unknown key (allowed: dt_s, "
                                                   "threads, seed, speed,", 0),
            0u);
  EXPECT_EQ(config_error_of("dis:\n  version: 5\n"), "test.yaml:2:12: dis.version: 5 is outside [6, 7]");
  EXPECT_EQ(config_error_of("dis: {destination: nohost}\n"),
            "test.yaml:1:20: dis.destination: 'nohost' is not HOST:PORT");
  EXPECT_EQ(config_error_of("dt_s: fast\n"), "test.yaml:1:7: dt_s: 'fast' is not a number");
  EXPECT_EQ(config_error_of("control: {port: 70000}\n"),
            "test.yaml:1:17: control.port: 70000 is outside [0, 65535]");
  EXPECT_EQ(config_error_of("threads: 2.5\n"), "test.yaml:1:10: threads: '2.5' is not an integer");
  EXPECT_EQ(config_error_of("dis: [1, 2]\n"), "test.yaml:1:6: dis: expected a mapping");
  EXPECT_EQ(config_error_of("dis:\n  sight: 3\n").rfind("test.yaml:2:3: dis.sight: unknown key (allowed: "
                                                 "enabled, version, exercise, site,",
                                                 0),
            0u);
  EXPECT_NE(config_error_of("a: [\n").find("YAML"), std::string::npos);
  EXPECT_EQ(config_error_of("dis:\n  dr_algorithm: fpb\n"),
            "test.yaml:2:17: dis.dr_algorithm: 'fpb' is not allowed (allowed: fpw, rpw, rvw, fvw)");
  EXPECT_EQ(config_error_of("logging: {level: loud}\n"),
            "test.yaml:1:18: logging.level: 'loud' is not allowed (allowed: trace, debug, info, "
            "warn, error, critical, off)");
  // A complex key once escaped as yaml-cpp's exception (tests/fuzz/corpus/server_config/
  // crash-complex-key).
  EXPECT_NE(config_error_of("dis:\n?  heartbeat: 5\n").find("expected a plain key"),
            std::string::npos);
  ServerConfig c = apply("bank_limits: {nominal_deg: 40, max_deg: 30}\n");
  EXPECT_THROW(server::apply_bank_limits(c, perf::GlobalParams{}), Error);
}

TEST(ServerConfig, DuplicateKeysAreRefused) {
  EXPECT_EQ(config_error_of("dis:\n  site: 2\n  site: 3\n"), "test.yaml:3:3: dis.site: duplicate key");
  EXPECT_EQ(config_error_of("speed: 2\nspeed: 3\n"), "test.yaml:2:1: speed: duplicate key");
}

TEST(ServerConfig, BooleansTakeEverySpellingInAnyCase) {
  for (const char* t : {"false", "no", "off", "False", "NO", "Off"})
    EXPECT_FALSE(apply(std::string("dis: {enabled: ") + t + "}\n").sim.dis_enabled) << t;
  for (const char* t : {"true", "yes", "on", "TRUE", "Yes"})
    EXPECT_TRUE(apply(std::string("control: {allow_remote_without_token: ") + t + "}\n")
                    .control.allow_remote_without_token)
        << t;
  EXPECT_EQ(config_error_of("dis: {broadcast: maybe}\n"),
            "test.yaml:1:18: dis.broadcast: 'maybe' is not a boolean (allowed: true, false, yes, "
            "no, on, off)");
}

TEST(ServerConfig, AnEmptySectionChangesNothing) {
  const ServerConfig c = apply("dis:\n  # enabled: false\ncontrol:\n");
  EXPECT_TRUE(c.sim.dis_enabled);
  EXPECT_TRUE(c.control_enabled);
}

TEST(ServerConfig, AnErrorChangesNothing) {
  ServerConfig c = server::default_server_config();
  EXPECT_THROW(server::apply_server_config("dt_s: 0.5\nthreads: -1\n", "t.yaml", "/b", c), Error);
  EXPECT_DOUBLE_EQ(c.sim.dt_s, 0.1);
}

TEST(ServerConfig, EndpointParsing) {
  std::string host;
  std::uint16_t port = 0;
  server::parse_endpoint("127.0.0.1:3000", "x", host, port);
  EXPECT_EQ(host, "127.0.0.1");
  EXPECT_EQ(port, 3000);
  server::parse_endpoint("[::1]:5757", "x", host, port);
  EXPECT_EQ(host, "::1");
  EXPECT_THROW(server::parse_endpoint("127.0.0.1", "x", host, port), Error);
  EXPECT_THROW(server::parse_endpoint("127.0.0.1:99999", "x", host, port), Error);
  EXPECT_THROW(server::parse_endpoint(":80", "x", host, port), Error);
}

TEST(ServerConfig, SecuritySettingsHaveSafeDefaultsAndReadBack) {
  ServerConfig c = server::default_server_config();
  server::load_server_config_file(std::string(TGF_SOURCE_DIR) + "/config/server.yaml", c);
  EXPECT_EQ(c.sim.dis_listen_address, "127.0.0.1");
  EXPECT_FALSE(c.sim.dis_listen_allow_remote);
  EXPECT_TRUE(c.sim.dis_listen_allow_from.empty());
  EXPECT_EQ(c.control.session.idle_timeout, std::chrono::seconds(300));
  EXPECT_EQ(c.control.loopback_reserved, 1u);
  const ServerConfig s = apply(
      "dis: {listen_allow_remote: true, listen_allow_from: '10.0.0.5, 10.0.0.6'}\n"
      "control: {idle_timeout_s: 0.5, write_timeout_s: 2, loopback_reserved: 2, "
      "token_file: tok}\n");
  EXPECT_TRUE(s.sim.dis_listen_allow_remote);
  EXPECT_EQ(s.sim.dis_listen_allow_from, (std::vector<std::string>{"10.0.0.5", "10.0.0.6"}));
  EXPECT_EQ(s.control.session.idle_timeout, std::chrono::milliseconds(500));
  EXPECT_EQ(s.control.session.write_timeout, std::chrono::seconds(2));
  EXPECT_EQ(s.control.loopback_reserved, 2u);
  EXPECT_EQ(s.token_file, std::filesystem::path("/base/tok"));
  EXPECT_NE(config_error_of("control: {idle_timeout_s: -1}\n"), "");
}

namespace {
struct TokenDir {
  TokenDir() {
    path = std::filesystem::temp_directory_path() /
           ("tgf-token-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~TokenDir() { std::filesystem::remove_all(path); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return path / name;
  }
  std::filesystem::path path;
};
std::string resolve_error(ServerConfig c, const char* env) {
  try {
    server::resolve_token(c, env);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ServerConfig, RecordingWithDisOffIsRefusedNotIgnored) {
  ServerConfig c = server::default_server_config();
  c.sim.record_path = "run.pcap";
  EXPECT_NO_THROW(server::check_setting_combinations(c));
  c.sim.dis_enabled = false;
  try {
    server::check_setting_combinations(c);
    ADD_FAILURE() << "--record with --no-dis accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--no-dis"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--record"), std::string::npos) << e.what();
  }
  c.sim.record_path.clear();
  EXPECT_NO_THROW(server::check_setting_combinations(c));

  c.sim.join = "127.0.0.1:5757";  // --join without --start-at would be ignored
  EXPECT_THROW(server::check_setting_combinations(c), Error);
  c.sim.start_at = "2026-12-12T14:00:00Z";
  EXPECT_NO_THROW(server::check_setting_combinations(c));
}

TEST(ServerConfig, TokenComesFromTheOptionTheFileOrTheEnvironment) {
  TokenDir dir;
  ServerConfig c = server::default_server_config();
  server::resolve_token(c, nullptr);
  EXPECT_EQ(c.control.session.token, "");
  server::resolve_token(c, "from-the-environment");
  EXPECT_EQ(c.control.session.token, "from-the-environment");

  ServerConfig f = server::default_server_config();
  f.token_file = dir.write("tok", "from-the-file-0123\n");
  server::resolve_token(f, "from-the-environment");  // the file wins over TGF_TOKEN
  EXPECT_EQ(f.control.session.token, "from-the-file-0123");
  ServerConfig crlf = server::default_server_config();
  crlf.token_file = dir.write("crlf", "windows-line-0123\r\n");
  server::resolve_token(crlf, nullptr);
  EXPECT_EQ(crlf.control.session.token, "windows-line-0123");

  ServerConfig o = server::default_server_config();
  o.control.session.token = "from-the-option-0123";
  server::resolve_token(o, "from-the-environment");  // the option wins over TGF_TOKEN
  EXPECT_EQ(o.control.session.token, "from-the-option-0123");
  o.token_file = dir.write("tok2", "another-token-0123\n");
  EXPECT_NE(resolve_error(o, nullptr).find("give one"), std::string::npos);

  ServerConfig bad = server::default_server_config();
  for (const auto& [name, text, why] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"empty", "", "empty"},
           {"two", "line-one-0123456\nline-two-0123456\n", "more than one line"},
           {"big", std::string(5000, 'k'), "larger than 4096 bytes"}}) {
    bad.token_file = dir.write(name, text);
    const std::string e = resolve_error(bad, nullptr);
    EXPECT_NE(e.find(why), std::string::npos) << name << ": " << e;
    EXPECT_NE(e.find(bad.token_file.string()), std::string::npos) << e;  // names the file
  }
  bad.token_file = dir.path / "missing";
  EXPECT_NE(resolve_error(bad, nullptr).find("cannot open"), std::string::npos);
  bad.token_file = dir.path;  // a directory
  EXPECT_NE(resolve_error(bad, nullptr).find("not a regular file"), std::string::npos);
}
