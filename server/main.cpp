// tgf-server: flies the scenario's traffic with the ADM in real (or fast) time, publishes it as
// DIS over UDP and takes pilot commands on the control socket. `tgf-server --help` lists the
// options; README.md "Running the server" explains them.

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <signal.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"
#include "adm/performance/bada_loader.h"
#include "adm/performance/fleet_loader.h"
#include "server/control_server.h"
#include "server/journal.h"
#include "server/journal_config.h"
#include "server/journal_writer.h"
#include "server/scenario.h"
#include "server/server_config.h"
#include "server/server_settings.h"
#include "server/simulation.h"
#include "server/state_digest.h"
#include "server/type_standins.h"

namespace {
// Every terminating signal that can be caught ends the run the clean way (issue 13 item 6):
// the run stops after its tick and every aircraft is deactivated on the wire; during loading
// the load phase under way finishes and the run stops before its first tick.
constexpr std::array kStopSignals{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
std::atomic<tgf::server::Simulation*> g_simulation{nullptr};
std::atomic<int> g_signal{0};  // the handler may run on any thread: an atomic, not sig_atomic_t
static_assert(std::atomic<tgf::server::Simulation*>::is_always_lock_free &&
              std::atomic<int>::is_always_lock_free);
extern "C" void on_signal(int sig) {
  g_signal.store(sig);
  // Lock-free atomic load and one relaxed atomic store: async-signal-safe.
  if (auto* sim = g_simulation.load()) sim->stop();
}

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigset_t set;
  sigemptyset(&set);
  for (int sig : kStopSignals) {
    sigaction(sig, &sa, nullptr);
    sigaddset(&set, sig);
  }
  // A parent may have blocked them (the mask is inherited across exec): a signal pending since
  // then is handled now, and none is held back for the rest of the run.
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGHUP: return "SIGHUP";
    case SIGINT: return "SIGINT";
    case SIGQUIT: return "SIGQUIT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

/// Blanks the value of --token in argv, so /proc/PID/cmdline and ps no longer show it (as the
/// MySQL client does with its password); true when there was one. Only a short window after
/// exec remains: --token-file and TGF_TOKEN have none.
bool blank_token_argument(int argc, char** argv) {
  bool found = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    char* value = nullptr;
    if (a == "--token" && i + 1 < argc) value = argv[++i];
    else if (a.starts_with("--token=")) value = argv[i] + 8;
    if (!value) continue;
    for (char* c = value; *c; ++c) *c = 'x';
    found = true;
  }
  return found;
}

/// Clears g_simulation when the simulation goes, however main leaves its scope.
struct SignalTarget {
  explicit SignalTarget(tgf::server::Simulation& sim) {
    g_simulation.store(&sim);
    if (g_signal) sim.stop();  // came before the simulation existed
  }
  ~SignalTarget() { g_simulation.store(nullptr); }
  SignalTarget(const SignalTarget&) = delete;
  SignalTarget& operator=(const SignalTarget&) = delete;
};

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

/// --replay-journal: reads the journal and takes its configuration (the command line still
/// wins, and what it changes is reported); throws tgf::Error listing every difference.
tgf::server::Journal replay_configuration(
    tgf::server::ServerConfig& cfg,
    const std::vector<std::pair<const tgf::server::Setting*, tgf::server::SettingValue>>& given) {
  using namespace tgf::server;
  if (!cfg.journal_file.empty())
    throw tgf::Error("--journal with --replay-journal: a replay repeats its journal, it does "
                     "not write another");
  Journal journal = read_journal(cfg.replay_journal_file);
  auto problems = adopt_journal_settings(journal.header, cfg);
  for (const auto& [setting, value] : given) setting->set(cfg, value);
  for (auto& d : journal_differences(journal, journal_header(cfg))) problems.push_back(d);
  if (!problems.empty()) {
    std::string what = journal.name + ": this run does not match the journaled run:";
    for (const auto& p : problems) what += "\n  " + p;
    throw tgf::Error(what);
  }
  // Nothing from outside may change a replay: every command comes from the journal.
  cfg.control_enabled = false;
  cfg.sim.dis_listen_port = 0;
  return journal;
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
  install_stop_signals();
  CLI11_PARSE(app, argc, argv);
  const bool token_on_command_line = blank_token_argument(argc, argv);
  if (print_yaml || print_markdown) {
    std::cout << (print_yaml ? server_yaml_text() : options_markdown());
    return 0;
  }

  try {
    const std::filesystem::path config_dir = TGF_CONFIG_DIR;
    load_server_config_file(
        config_file.empty() ? config_dir / "server.yaml" : std::filesystem::path(config_file), cfg);
    for (const auto& [setting, value] : given) setting->set(cfg, value);
    resolve_token(cfg, std::getenv("TGF_TOKEN"));
    check_setting_combinations(cfg);
    cfg.sim.join_token = cfg.control.session.token;  // the exercise's token, for --join
    if (cfg.scenario.empty()) cfg.scenario = config_dir / "scenarios" / "default.yaml";
    std::optional<Journal> replay;
    if (!cfg.replay_journal_file.empty()) replay = replay_configuration(cfg, given);
    if (cfg.sim.as_fast_as_possible && !cfg.sim.duration_s)
      std::cerr << "tgf-server: --fast-time without --duration runs until stopped\n";

    setup_logging(cfg);
    if (token_on_command_line)
      spdlog::warn("--token on the command line is visible to other users until blanked; "
                   "prefer --token-file FILE or TGF_TOKEN");
    auto types = load_types(cfg, cfg.unknown_type == "standin");
    const auto global =
        apply_bank_limits(cfg, cfg.bada_dir.empty() ? tgf::perf::GlobalParams{}
                                                    : tgf::perf::load_bada_globals(cfg.bada_dir));
    Simulation sim(cfg.sim, types, global);
    const SignalTarget signal_target(sim);
    if (!cfg.journal_file.empty()) {
      sim.set_journal(std::make_unique<JournalWriter>(cfg.journal_file, journal_header(cfg)));
      spdlog::info("journal: {}", cfg.journal_file.string());
    }
    if (replay) {
      spdlog::info("replay: {}: {} records{}, {} clock; control socket and DIS input off",
                   replay->name, replay->records.size(),
                   replay->end ? fmt::format(" to tick {}", replay->end->tick)
                               : std::string(" (no end record)"),
                   replay->header.clock == JournalClock::paced ? "paced" : "fast");
      sim.set_replay(std::move(*replay));
    }
    if (!g_signal) sim.load(load_scenario_file(cfg.scenario, cfg.strict_scenario, cfg.sim.seed,
                                                 cfg.sim.speed));
    sim.set_resumable(cfg.control_enabled);

    std::unique_ptr<ControlServer> control;
    if (cfg.control_enabled && !g_signal) {
      control = std::make_unique<ControlServer>(cfg.control, sim.commands());
      control->start();
      sim.set_session_stats(control->session_stats());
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

    if (g_signal)
      spdlog::warn("{} during loading: stopping before the first tick", signal_name(g_signal));
    sim.run();  // returns on a signal or at --duration; sends the deactivated PDUs
    if (g_signal) spdlog::info("stopped by {}", signal_name(g_signal));
    if (control) control->stop();
    // The last line: scripts and the journal replay read the digest from it.
    spdlog::info("tgf-server: clean stop state_digest={}", digest_hex(sim.final_digest()));
    return sim.replay_diverged() ? 1 : 0;
  } catch (const tgf::Error& e) {
    std::cerr << "tgf-server: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tgf-server: " << e.what() << "\n";
    return 2;
  }
}
