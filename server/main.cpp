// tgf-server: flies the scenario's traffic with the ADM in real (or fast) time, publishes it as
// DIS over UDP and takes pilot commands on the control socket. `tgf-server --help` lists the
// options; README.md "Running the server" explains them.

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "adm/performance/bada_loader.h"
#include "adm/performance/fleet_loader.h"
#include "server/control_server.h"
#include "server/scenario.h"
#include "server/server_config.h"
#include "server/server_settings.h"
#include "server/simulation.h"
#include "server/type_standins.h"

namespace {
tgf::server::Simulation* g_simulation = nullptr;
extern "C" void on_signal(int) {
  if (g_simulation) g_simulation->stop();  // one relaxed atomic store: async-signal-safe
}

std::shared_ptr<tgf::perf::TypeCatalog> load_types(const tgf::server::ServerConfig& c,
                                                   bool standins) {
  auto catalog = std::make_shared<tgf::perf::TypeCatalog>();
  if (!c.bada_dir.empty()) {
    *catalog = tgf::perf::load_bada_directory(c.bada_dir);
    spdlog::info("BADA: {} models from {}", catalog->size(), c.bada_dir.string());
  }
  if (!c.fleet_dir.empty()) {
    std::size_t added = 0, shadowed = 0;
    for (auto& t : tgf::perf::load_fleet_directory(c.fleet_dir)) {
      // With a BADA directory, BADA's models (and its synonyms) win over the open fleet.
      bool taken = catalog->find(t.code) != nullptr;
      for (const auto& s : t.synonyms) taken = taken || catalog->find(s) != nullptr;
      if (taken) {
        ++shadowed;
        continue;
      }
      catalog->add(std::move(t));
      ++added;
    }
    spdlog::info("open fleet: {} types from {}{}", added, c.fleet_dir.string(),
                 shadowed ? fmt::format(" ({} shadowed by BADA)", shadowed) : std::string());
  }
  if (catalog->empty()) throw tgf::Error("no aircraft types: give --fleet or --bada");
  if (standins) {
    const auto table = std::filesystem::path(TGF_CONFIG_DIR) / "type_standins.yaml";
    const std::size_t n = tgf::server::apply_type_standins(
        *catalog, tgf::server::load_type_standins(table));
    spdlog::info("type stand-ins: {} designators flown with the nearest type of their class ({})",
                 n, table.string());
  }
  return catalog;
}

void setup_logging(const tgf::server::ServerConfig& c) {
  std::vector<spdlog::sink_ptr> sinks{std::make_shared<spdlog::sinks::stderr_color_sink_mt>()};
  if (!c.log_file.empty()) {
    // spdlog would create missing directories: a mistyped path is an error, not a new folder.
    const auto dir = c.log_file.has_parent_path() ? c.log_file.parent_path()
                                                  : std::filesystem::path(".");
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
      throw tgf::Error("logging.file: " + c.log_file.string() + ": the directory " +
                       dir.string() + " does not exist");
  }
  if (!c.log_file.empty())
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(c.log_file.string(), true));
  auto logger = std::make_shared<spdlog::logger>("tgf", sinks.begin(), sinks.end());
  const auto level = spdlog::level::from_str(c.log_level);
  if (level == spdlog::level::off && c.log_level != "off")
    throw tgf::Error("log-level: '" + c.log_level +
                     "' is not trace, debug, info, warn, error or off");
  logger->set_level(level);
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace tgf::server;
  ServerConfig cfg = default_server_config();

  CLI::App app{
      "tgf-server: real-time ATC target generator (FAA TGF aircraft dynamics model, DIS output)"};
  std::string config_file;
  bool print_yaml = false, print_markdown = false;
  app.add_option("--config", config_file, "Server config (YAML); defaults: config/server.yaml")
      ->check(CLI::ExistingFile);
  // Every other option comes from the settings table (server/server_settings.cpp); the values
  // are applied after the config file, so the command line wins.
  std::vector<std::pair<const Setting*, SettingValue>> given;
  for (const Setting& s : server_settings()) {
    if (s.flag.empty()) continue;
    const std::string flag(s.flag), help = setting_cli_help(s);
    if (s.type == SettingType::flag || s.type == SettingType::boolean) {
      app.add_flag_callback(flag, [&given, &s] { given.emplace_back(&s, s.flag_value); }, help);
      continue;
    }
    app.add_option_function<std::string>(
           flag,
           [&given, &s](const std::string& text) {
             SettingValue v;
             std::string why;
             if (parse_setting(s, text, v, why)) given.emplace_back(&s, std::move(v));
           },
           help)
        ->type_name(std::string(s.value_name))
        ->check(CLI::Validator(
            [&s](std::string& text) {
              SettingValue v;
              std::string why;
              return parse_setting(s, text, v, why) ? std::string() : why;
            },
            ""));
  }
  app.add_flag("--print-config-yaml", print_yaml,
               "Print config/server.yaml as generated from the settings table, and exit");
  app.add_flag("--print-options-markdown", print_markdown,
               "Print README's option table as generated from the settings table, and exit");
  CLI11_PARSE(app, argc, argv);
  if (print_yaml || print_markdown) {
    std::cout << (print_yaml ? server_yaml_text() : options_markdown());
    return 0;
  }

  try {
    const std::filesystem::path config_dir = TGF_CONFIG_DIR;
    load_server_config_file(
        config_file.empty() ? config_dir / "server.yaml" : std::filesystem::path(config_file), cfg);
    for (const auto& [setting, value] : given) setting->set(cfg, value);
    if (cfg.scenario.empty()) cfg.scenario = config_dir / "scenarios" / "default.yaml";
    if (cfg.sim.as_fast_as_possible && !cfg.sim.duration_s)
      std::cerr << "tgf-server: --fast-time without --duration runs until stopped\n";

    setup_logging(cfg);
    auto types = load_types(cfg, cfg.unknown_type == "standin");
    const auto global =
        apply_bank_limits(cfg, cfg.bada_dir.empty() ? tgf::perf::GlobalParams{}
                                                    : tgf::perf::load_bada_globals(cfg.bada_dir));
    Simulation sim(cfg.sim, types, global);
    sim.load(load_scenario_file(cfg.scenario, cfg.strict_scenario));
    sim.set_resumable(cfg.control_enabled);

    std::unique_ptr<ControlServer> control;
    if (cfg.control_enabled) {
      control = std::make_unique<ControlServer>(cfg.control, sim.commands());
      control->start();
      spdlog::info("control socket on {}:{}{}", cfg.control.address, control->port(),
                   cfg.control.session.token.empty() ? "" : " (token required)");
    }
    if (cfg.sim.dis_enabled)
      spdlog::info("DIS v{} exercise {} site {} application {} to {}:{}",
                   static_cast<int>(cfg.sim.dis.version), cfg.sim.dis.exercise_id, cfg.sim.dis.site,
                   cfg.sim.dis.application, cfg.sim.udp.address, cfg.sim.udp.port);
    spdlog::info("running: dt={}s {}", cfg.sim.dt_s,
                 cfg.sim.as_fast_as_possible ? std::string("as fast as possible")
                                             : fmt::format("at {}x real time", cfg.sim.speed));

    g_simulation = &sim;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    sim.run();  // returns on a signal or at --duration; sends the deactivated PDUs
    g_simulation = nullptr;
    if (control) control->stop();
    spdlog::info("tgf-server: clean stop");
    return 0;
  } catch (const tgf::Error& e) {
    std::cerr << "tgf-server: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tgf-server: " << e.what() << "\n";
    return 2;
  }
}
