// tgf-scn-corpus DIR [--navdata DIR] [--fleet DIR] [--unknown-type standin|refuse] [--fly S]
//                [--seed K] [--list]
// Runs every .scn under DIR as tgf-server loads it (BlueSky's lenient load, the type
// stand-ins, the nearest flyable state; server/scenario_corpus.h) and prints
//   files=N loaded=N flying=N
// and the skipped-verb table; --list adds one line per file that does not fly, with the first
// reason. Exit status 0 when every file loads, 1 otherwise, 2 on a usage or set-up error.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "adm/performance/fleet_loader.h"
#include "adm/performance/type_catalog.h"
#include "core/error.h"
#include "server/scenario_corpus.h"
#include "server/type_standins.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path config = TGF_CONFIG_DIR;
  std::string dir, fleet = (config / "aircraft").string(), unknown = "standin";
  tgf::server::CorpusOptions options;
  options.navdata_dir = (config / "navdata").string();
  bool list = false;
  CLI::App app{"Run a folder of BlueSky .scn scenarios as tgf-server loads them"};
  app.add_option("dir", dir, "Folder of .scn files (searched recursively)")->required();
  app.add_option("--navdata", options.navdata_dir,
                 "Nav data folder: tgf YAML and BlueSky's nav.dat, fix.dat, airports.dat, apt.dat");
  app.add_option("--fleet", fleet, "Open fleet folder");
  app.add_option("--unknown-type", unknown, "standin (config/type_standins.yaml) or refuse")
      ->check(CLI::IsMember({"standin", "refuse"}));
  app.add_option("--fly", options.fly_s, "Simulated seconds to fly each file (0: none)")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--seed", options.seed, "Seed of the random traffic (MCRE, SYN SIMPLED)");
  app.add_flag("--list", list, "One line per file that does not fly, with the first reason");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::off);  // a file's warnings are its figures here
  try {
    auto types = std::make_shared<tgf::perf::TypeCatalog>();
    for (auto& t : tgf::perf::load_fleet_directory(fleet)) types->add(std::move(t));
    if (unknown == "standin")
      tgf::server::apply_type_standins(
          *types, tgf::server::load_type_standins(config / "type_standins.yaml"));
    const tgf::server::CorpusFigures f =
        tgf::server::run_scenario_corpus(dir, types, tgf::perf::GlobalParams{}, options);
    std::fputs(tgf::server::corpus_report(f).c_str(), stdout);
    if (list)
      for (const auto& file : f.per_file)
        if (!file.loaded || file.created == 0 || file.refused > 0)
          std::printf("  not flying: %s (created %d, refused %d)%s%s\n", file.name.c_str(),
                      file.created, file.refused, file.first_problem.empty() ? "" : ": ",
                      file.first_problem.c_str());
    return f.loaded == f.files ? 0 : 1;
  } catch (const tgf::Error& e) {
    std::fprintf(stderr, "tgf-scn-corpus: %s\n", e.what());
    return 2;
  }
}
