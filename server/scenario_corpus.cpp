#include "server/scenario_corpus.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <utility>

#include "core/error.h"
#include "core/input_file.h"
#include "server/scenario.h"
#include "server/scenario_script.h"
#include "server/simulation.h"

namespace tgf::server {

namespace {

namespace fs = std::filesystem;

bool is_create(const Command& c) {
  return std::holds_alternative<CreateAircraft>(c) || std::holds_alternative<CreateOnRunway>(c) ||
         std::holds_alternative<CreateAtPoint>(c);
}

std::vector<fs::path> scenario_files(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": not a folder");
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (e.is_regular_file() && ext == ".scn") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

CorpusFigures run_scenario_corpus(const fs::path& dir,
                                  std::shared_ptr<const perf::TypeCatalog> types,
                                  const perf::GlobalParams& global, const CorpusOptions& options) {
  CorpusFigures f;
  SimulationConfig config;
  config.as_fast_as_possible = true;
  config.dis_enabled = false;
  config.stats_interval_s = 0.0;
  config.threads = 1;
  config.navdata_dir = options.navdata_dir;
  for (const fs::path& path : scenario_files(dir)) {
    ++f.files;
    CorpusFile file;
    file.name = fs::relative(path, dir).string();
    Scenario s;
    int bad_cre = 0;  // CRE lines that do not parse: aircraft the file wanted and did not get
    try {
      s = load_scenario_file(path, false, options.seed);
      // The skipped-verb table: the same reader, its counts (load_scenario_file keeps only
      // the summary text).
      const ScenarioScript script = parse_scenario(
          read_input_file(path.string(), "scenario file"), path.filename().string(),
          {.lenient = true});
      for (const auto& [kind, verbs] : script.skipped)
        for (const auto& [verb, n] : verbs) {
          f.skipped[kind][verb] += n;
          if (kind == "bad-argument" && verb == "CRE") bad_cre += n;
        }
      if (bad_cre > 0) {
        for (const std::string& w : script.warnings)
          if (w.find(": CRE: ") != std::string::npos &&
              (w.find("BAD_ARG") != std::string::npos || w.find("ARG_COUNT") != std::string::npos)) {
            file.first_problem = w;
            break;
          }
      }
    } catch (const Error& e) {
      file.first_problem = e.what();
      f.per_file.push_back(std::move(file));
      continue;
    }
    file.loaded = true;
    ++f.loaded;
    file.refused = bad_cre;
    Simulation sim(config, types, global);
    std::vector<ScenarioEntry> entries = std::move(s.entries);
    s.entries.clear();
    sim.load(s);  // the environment (wind, headings true, CRE speeds) without the lines
    bool flown = true;
    for (const ScenarioEntry& e : entries) {
      // Fly up to the line's time (not while a HOLD pauses: the script resumes it, or not).
      while (flown && e.time_s <= options.fly_s && sim.sim_time_s() + 1e-9 < e.time_s) {
        if (sim.paused()) {
          flown = false;
          break;
        }
        sim.tick();
      }
      const Reply r = sim.apply_scenario_entry(e);
      if (!is_create(e.command)) continue;
      if (r.ok) {
        ++file.created;
      } else if (r.code == ErrorCode::duplicate) {
        ++file.duplicates;  // BlueSky creates nothing either (traffic.py cre)
      } else {
        ++file.refused;
        if (file.first_problem.empty())
          file.first_problem = fmt::format("{}{} {}", scenario_entry_where(file.name, e),
                                           to_string(r.code), r.message);
      }
    }
    while (sim.sim_time_s() + 1e-9 < options.fly_s && !sim.paused()) sim.tick();
    if (file.created > 0 && file.refused == 0) ++f.flying;
    f.per_file.push_back(std::move(file));
  }
  return f;
}

std::string corpus_report(const CorpusFigures& f) {
  std::string out = fmt::format("files={} loaded={} flying={}\n", f.files, f.loaded, f.flying);
  for (const auto& [kind, verbs] : f.skipped) {
    std::vector<std::pair<int, std::string>> by_count;
    int total = 0;
    for (const auto& [verb, n] : verbs) {
      by_count.emplace_back(-n, verb);
      total += n;
    }
    std::sort(by_count.begin(), by_count.end());
    out += fmt::format("  skipped {} {}:", kind, total);
    for (std::size_t i = 0; i < by_count.size() && i < 25; ++i)
      out += fmt::format(" {}={}", by_count[i].second, -by_count[i].first);
    out += "\n";
  }
  return out;
}

}  // namespace tgf::server
