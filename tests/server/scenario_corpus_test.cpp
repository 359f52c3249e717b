// Every .scn file of a corpus folder, run as tgf-server runs it (server/scenario_corpus.h, the
// code of tgf-scn-corpus), printing
//   files=N loaded=N flying=N
// and the table of skipped verbs. The folder is tests/data/bluesky (one file per BlueSky
// construct, with the nav data of tests/data/bluesky/navdata in BlueSky's formats), or the one in
// the environment variable TGF_SCN_CORPUS (e.g. BlueSky's own scenario/ folder, with
// TGF_SCN_NAVDATA naming its nav data), in which case nothing but the load is asserted. Then
// each construct's meaning, file by file, on a real Simulation.
#include <GeographicLib/Geodesic.hpp>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>

#include "core/error.h"
#include "server/bluesky_dialect.h"
#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/scenario.h"
#include "server/scenario_corpus.h"
#include "server/scenario_script.h"
#include "server/simulation.h"
#include "server/type_standins.h"
#include "adm/performance/performance.h"
#include "core/units.h"
#include "tests/server/command_context_support.h"

namespace tgf::server {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(TGF_SOURCE_DIR) / "tests" / "data" / "bluesky";

// The shipped fleet with the stand-ins of config/type_standins.yaml, as tgf-server flies it.
std::shared_ptr<const perf::TypeCatalog> fleet_with_standins() {
  static const std::shared_ptr<const perf::TypeCatalog> fleet = [] {
    auto types = std::make_shared<perf::TypeCatalog>(*test::shipped_fleet());
    apply_type_standins(*types, load_type_standins(TGF_SOURCE_DIR "/config/type_standins.yaml"));
    return std::shared_ptr<const perf::TypeCatalog>(types);
  }();
  return fleet;
}

TEST(ScenarioCorpus, EveryFileLoadsAndFlies) {
  const char* env = std::getenv("TGF_SCN_CORPUS");
  const char* nav = std::getenv("TGF_SCN_NAVDATA");
  const bool foreign = env && *env;
  const fs::path dir = foreign ? fs::path(env) : kCorpus;
  const CorpusOptions options{
      .navdata_dir = nav && *nav ? std::string(nav) : (kCorpus / "navdata").string(),
      .fly_s = foreign ? 0.0 : 30.0};
  const CorpusFigures f =
      run_scenario_corpus(dir, fleet_with_standins(), perf::GlobalParams{}, options);
  std::cout << corpus_report(f);
  if (foreign) {
    EXPECT_GT(f.files, 0);
    return;  // a foreign corpus: the figures are the result
  }
  EXPECT_EQ(f.files, 14);
  EXPECT_EQ(f.loaded, f.files);
  for (const CorpusFile& file : f.per_file)
    EXPECT_TRUE(file.created > 0 && file.refused == 0) << file.name << ": " << file.first_problem;
  EXPECT_EQ(f.flying, f.files);
  EXPECT_EQ(f.skipped.at("display").at("PAN"), 1);
  EXPECT_EQ(f.skipped.at("conflict-resolution").at("RMETHH"), 1);
  EXPECT_EQ(f.skipped.count("bad-argument"), 0u);
}

fs::path corpus(std::string_view name) { return kCorpus / name; }

// A Simulation (no DIS) on the fleet with stand-ins and the corpus's nav data, the file loaded
// as tgf-server loads it: its t = 0 lines have run.
std::unique_ptr<Simulation> simulate(std::string_view name) {
  SimulationConfig c;
  c.as_fast_as_possible = true;
  c.dis_enabled = false;
  c.stats_interval_s = 0.0;
  c.threads = 1;
  c.navdata_dir = (kCorpus / "navdata").string();
  auto sim = std::make_unique<Simulation>(c, fleet_with_standins(), perf::GlobalParams{});
  sim->load(load_scenario_file(corpus(name)));
  return sim;
}

nlohmann::json pos(Simulation& sim, std::string_view callsign) {
  auto parsed = parse_command(fmt::format("POS {}", callsign));
  const Reply r = sim.apply(std::get<Command>(parsed));
  EXPECT_TRUE(r.ok) << callsign << ": " << r.message;
  return r.ok ? r.data : nlohmann::json::object();
}

double azimuth_deg(double lat1, double lon1, double lat2, double lon2) {
  double s12 = 0, az1 = 0, az2 = 0;
  GeographicLib::Geodesic::WGS84().Inverse(lat1, lon1, lat2, lon2, s12, az1, az2);
  return az1 < 0 ? az1 + 360.0 : az1;
}

// BlueSky's PosArg: a fix, a navaid, an airport or a runway; '*' is the runway's course
// (Position.refhdg) or 0; on a runway at 0 ft and 0 kt the aircraft stands on it.
TEST(ScenarioCorpus, CreAtNamedPositions) {
  const auto sim = simulate("named_positions.scn");
  const auto artip = pos(*sim, "KL201");
  EXPECT_NEAR(artip["lat_deg"].get<double>(), 52.5145, 1e-9);
  EXPECT_NEAR(artip["lon_deg"].get<double>(), 5.5719, 1e-9);
  EXPECT_NEAR(artip["heading_deg"].get<double>(), 280.0, 1e-6);
  const auto spy = pos(*sim, "KL202");  // the VOR-DME, not the NDB of the same id listed first
  EXPECT_NEAR(spy["lat_deg"].get<double>(), 52.54028, 1e-9);
  EXPECT_NEAR(spy["heading_deg"].get<double>(), 0.0, 1e-6);
  const auto rw = pos(*sim, "KL203");  // over the 18L threshold on its course, airborne
  EXPECT_NEAR(rw["lat_deg"].get<double>(), 52.321, 1e-9);
  EXPECT_NEAR(rw["heading_deg"].get<double>(), azimuth_deg(52.321, 4.780, 52.290, 4.777), 1e-6);
  EXPECT_NEAR(rw["alt_ft"].get<double>(), 2000.0, 1e-6);
  const auto eheh = pos(*sim, "KL204");  // "EHEH, RWY03" at 0 ft, 0 kt: parked on 03
  EXPECT_EQ(eheh["runway"], "EHEH/03");
  EXPECT_TRUE(eheh["on_ground"].get<bool>());
  EXPECT_NEAR(eheh["heading_deg"].get<double>(), azimuth_deg(51.44, 5.36, 51.46, 5.388), 1e-6);
  EXPECT_EQ(pos(*sim, "KL205")["runway"], "EHAM/36R");
  const auto apt = pos(*sim, "KL206");  // the airport's reference point
  EXPECT_NEAR(apt["lat_deg"].get<double>(), 52.309, 1e-9);
  EXPECT_NEAR(apt["heading_deg"].get<double>(), 90.0, 1e-6);
}

TEST(ScenarioCorpus, CallsignsMapOntoTgfCallsigns) {
  const auto sim = simulate("callsigns.scn");
  EXPECT_EQ(sim->aircraft_count(), 4u);
  EXPECT_EQ(pos(*sim, "PHOPN")["type"], "C172");
  EXPECT_EQ(pos(*sim, "X1AB")["type"], "A320");
  const std::string h = bluesky_callsign("B738H18RARTIP"), l = bluesky_callsign("B738L18RARTIP");
  EXPECT_EQ(h.size(), 8u);
  EXPECT_TRUE(h.starts_with("B738H"));
  EXPECT_NE(h, l);
  EXPECT_EQ(pos(*sim, l)["type"], "B738");
  while (sim->sim_time_s() < 1.05) sim->tick();  // the t = 1 lines name them as the CRE did
  EXPECT_NEAR(pos(*sim, "PHOPN")["selected_alt_ft"].get<double>(), 4000.0, 1e-6);
  EXPECT_NEAR(pos(*sim, h)["selected_alt_ft"].get<double>(), 12000.0, 1e-6);
}

TEST(ScenarioCorpus, OutOfEnvelopeCreAtTheNearestFlyableState) {
  const auto sim = simulate("envelope.scn");
  ASSERT_EQ(sim->aircraft_count(), 4u);
  const auto& a320 = *fleet_with_standins()->find("A320");
  const double ceiling_ft = units::m_to_ft(perf::max_altitude_m(a320, a320.m_ref_kg, 0.0));
  EXPECT_NEAR(pos(*sim, "KL301")["alt_ft"].get<double>(), ceiling_ft, 1e-6);
  const double vmo_kt = units::mps_to_kt(perf::max_speed_cas_mps(a320, units::ft_to_m(10000), 0));
  EXPECT_NEAR(pos(*sim, "KL302")["cas_kt"].get<double>(), vmo_kt, 0.5);
  EXPECT_GT(pos(*sim, "KL303")["cas_kt"].get<double>(), 100.0);  // BlueSky's 0 kt: V_min,LD
  EXPECT_LE(pos(*sim, "KL304")["mach"].get<double>(), 0.82 + 1e-6);  // A320 M_MO (EASA TCDS)
  // --strict refuses as the control socket does: the load stops at the first line.
  SimulationConfig c;
  c.as_fast_as_possible = true;
  c.dis_enabled = false;
  c.stats_interval_s = 0.0;
  c.threads = 1;
  Simulation strict(c, fleet_with_standins(), perf::GlobalParams{});
  EXPECT_THROW(strict.load(load_scenario_file(corpus("envelope.scn"), true)), Error);
}

TEST(ScenarioCorpus, UnknownTypeFliesAsTheStandIn) {
  const auto sim = simulate("unknown_type.scn");
  EXPECT_EQ(pos(*sim, "KL401")["type"], "B744");
  // The control socket (and a YAML scenario) keeps refusing the designator.
  auto cre = parse_command("CRE KL402 ZZ99 52 4 90 FL200 250");
  EXPECT_EQ(sim->apply(std::get<Command>(cre)).code, ErrorCode::unknown_type);
}

double heading_of(test::ContextParts& p, std::string_view callsign) {
  const Reply r = p.run(fmt::format("POS {}", callsign));
  EXPECT_TRUE(r.ok) << r.message;
  return r.data.at("heading_deg").get<double>();
}

void run_all(test::ContextParts& p, const Scenario& s) {
  for (const ScenarioEntry& e : s.entries) {
    const Reply r = spec_of(e.command).simulation(e.command, p.ctx);
    EXPECT_TRUE(r.ok) << "line " << e.line << ": " << r.message;
  }
}

// BlueSky wraps headings (txt2hdg: % 360) and reads 326.8T as 326.8 deg true.
TEST(ScenarioCorpus, HeadingsMeanWhatBlueSkyMeans) {
  test::ContextParts p;
  run_all(p, load_scenario_file(corpus("headings.scn")));
  EXPECT_NEAR(heading_of(p, "KL103"), 270.0, 1e-6);
  EXPECT_NEAR(heading_of(p, "KL104"), 90.0, 1e-6);
  EXPECT_NEAR(heading_of(p, "KL105"), 326.8, 1e-6);
}

TEST(ScenarioCorpus, LatLonWaypointsAndDms) {
  const Scenario s = load_scenario_file(corpus("latlon_waypoints.scn"));
  ASSERT_EQ(s.entries.size(), 5u);  // CRE, DEFWPT WP1, DEFWPT BSK1 + ADDWPT, ADDWPT
  const auto& wp1 = std::get<DefineWaypoint>(s.entries[1].command);
  EXPECT_NEAR(wp1.lat_rad * 180.0 / std::numbers::pi, 52.5, 1e-9);
  EXPECT_NEAR(wp1.lon_rad * 180.0 / std::numbers::pi, 4.5, 1e-9);
  const auto& gen = std::get<DefineWaypoint>(s.entries[2].command);
  EXPECT_NEAR(gen.lon_rad * 180.0 / std::numbers::pi, 5.0, 1e-9);
  EXPECT_EQ(std::get<AddWaypoint>(s.entries[3].command).waypoint, gen.name);
  test::ContextParts p;
  run_all(p, s);
}

TEST(ScenarioCorpus, QuitEndsTheScriptAndTimeStampsReadAsBlueSky) {
  const Scenario q = load_scenario_file(corpus("quit.scn"));
  ASSERT_EQ(q.entries.size(), 1u);  // the DEL after QUIT is never run
  const Scenario t = load_scenario_file(corpus("timestamps.scn"));
  ASSERT_EQ(t.entries.size(), 2u);
  EXPECT_DOUBLE_EQ(t.entries[1].time_s, 30.0);  // 0:00:30:00 is 30 s
  const Scenario w = load_scenario_file(corpus("wind_layers.scn"));
  EXPECT_EQ(w.entries.size(), 4u);  // one WIND per layer, then the CRE
  const Scenario g = load_scenario_file(corpus("line_grammar.scn"));
  ASSERT_EQ(g.entries.size(), 3u);
  EXPECT_DOUBLE_EQ(g.entries[1].time_s, 5.0);
}

}  // namespace
}  // namespace tgf::server
