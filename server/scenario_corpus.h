#pragma once
/// A corpus of BlueSky .scn files run as tgf-server runs them: each file loaded as a lenient
/// scenario (load_scenario_file), then every line applied in time order through a Simulation
/// (no DIS, no control socket) with the timeline's rules (Simulation::apply_scenario_entry:
/// nearest flyable state, type stand-ins), optionally flying the traffic up to each line's time.
/// "flying": the file creates aircraft and every CRE of it creates its aircraft, a CRE of a
/// callsign already flying excepted (BlueSky ignores it too) (and, with
/// fly_s, the traffic flew that long). Used by tgf-scn-corpus (tools/scn_corpus) and
/// tests/server/scenario_corpus_test.cpp.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "adm/performance/type_catalog.h"
#include "adm/performance/aircraft_type.h"

namespace tgf::server {

struct CorpusOptions {
  std::string navdata_dir;  ///< nav data folder (YAML and BlueSky's text files); "" = none
  double fly_s = 0.0;       ///< simulated seconds flown (lines after it apply unflown); 0 = none
  std::uint64_t seed = 1;   ///< the random traffic's seed (MCRE, SYN SIMPLED), as --seed
};

struct CorpusFile {
  std::string name;  ///< path relative to the corpus folder
  bool loaded = false;
  int created = 0, refused = 0;
  /// CREs of a callsign already flying: BlueSky creates nothing either ("already exists",
  /// traffic.py cre), so they do not count as refused.
  int duplicates = 0;
  std::string first_problem;  ///< the load error or the first refused CRE
};

struct CorpusFigures {
  int files = 0, loaded = 0, flying = 0;
  std::map<std::string, std::map<std::string, int>> skipped;  ///< kind -> verb -> lines
  std::vector<CorpusFile> per_file;
};

/// Every *.scn under `dir` (recursive, name order). Throws tgf::Error when `dir` is not a folder.
CorpusFigures run_scenario_corpus(const std::filesystem::path& dir,
                                  std::shared_ptr<const perf::TypeCatalog> types,
                                  const perf::GlobalParams& global, const CorpusOptions& options);

/// "files=N loaded=N flying=N", then one "skipped KIND TOTAL: VERB=n ..." line per kind (the
/// 25 most frequent verbs).
std::string corpus_report(const CorpusFigures& f);

}  // namespace tgf::server
