// The BADA 3 loader: the SI values it reads from EUROCONTROL's demo OPF/APF/GPF/SYNONYM files
// (checked against an independent word-by-word reading of the same files and independent unit
// factors), every synonym, and malformed inputs, each of which must give a tgf::Error naming
// file, line and field. These tests parse untrusted text: they also run under ASan/UBSan.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include "core/error.h"
#include "adm/performance/bada_loader.h"
#include "adm/performance/type_catalog.h"
#include "bada_fixture_support.h"
#include "tests/adm/reference_units.h"

namespace {
using namespace tgf;
using tgf::test::bada_dir;
using tgf::test::cd_lines;
using tgf::test::kBadaClasses;
using tgf::test::line_of;
using tgf::test::read_text;
using ::testing::HasSubstr;

using test::kFt;  // independent of units.h (reference_units.h)
using test::kKt;

double num(const std::string& s) {
  return std::stod(s);
}

// Relative closeness for converted values.
void expect_close(double ours, double expected, const std::string& what) {
  EXPECT_NEAR(ours, expected, 1e-12 * std::max(1.0, std::abs(expected))) << what;
}

TEST(BadaLoader, OpfValuesOfTheSixClassesInSi) {
  TGF_REQUIRE_BADA_DIR();
  for (const auto& code : kBadaClasses) {
    SCOPED_TRACE(code);
    const std::string text = read_text(bada_dir() / (code + ".OPF"));
    const perf::AircraftType a = perf::parse_opf(text, code + ".OPF");
    const auto cd = cd_lines(text);
    ASSERT_EQ(cd.size(), 22u);  // actype, mass, envelope, 12 aero, 3 thrust, 3 fuel, ground
    EXPECT_EQ(a.code, cd[0][0]);
    EXPECT_EQ(a.engine_count, std::stoi(cd[0][1]));
    const std::string engine = cd[0][3];
    const perf::EngineType et = engine == "Jet"         ? perf::EngineType::jet
                                : engine == "Turboprop" ? perf::EngineType::turboprop
                                                        : perf::EngineType::piston;
    EXPECT_EQ(a.engine_type, et);
    EXPECT_FALSE(a.opf_date.empty());
    // Mass (t) and its gradient (ft/kg).
    expect_close(a.m_ref_kg, num(cd[1][0]) * 1000, "m_ref");
    expect_close(a.m_min_kg, num(cd[1][1]) * 1000, "m_min");
    expect_close(a.m_max_kg, num(cd[1][2]) * 1000, "m_max");
    expect_close(a.m_payload_kg, num(cd[1][3]) * 1000, "m_payload");
    expect_close(a.gw_m_per_kg, num(cd[1][4]) * kFt, "G_w");
    // Envelope: KCAS, Mach, ft, ft, ft/K.
    expect_close(a.vmo_cas_mps, num(cd[2][0]) * kKt, "VMO");
    expect_close(a.mmo, num(cd[2][1]), "MMO");
    expect_close(a.h_mo_m, num(cd[2][2]) * kFt, "h_MO");
    expect_close(a.h_max_m, num(cd[2][3]) * kFt, "H_max");
    expect_close(a.gt_m_per_K, num(cd[2][4]) * kFt, "G_t");
    // Aerodynamics.
    expect_close(a.wing_area_m2, num(cd[3][1]), "S");
    expect_close(a.clbo, num(cd[3][2]), "Clbo");
    expect_close(a.k_buffet, num(cd[3][3]), "k");
    for (std::size_t n = 0; n < 5; ++n) {
      const auto& l = cd[4 + n];  // n, phase, name, Vstall, CD0, CD2, unused
      const auto& c = a.config[n];
      expect_close(c.v_stall_cas_mps, num(l[l.size() - 4]) * kKt, "Vstall " + l[1]);
      expect_close(c.cd0, num(l[l.size() - 3]), "CD0 " + l[1]);
      expect_close(c.cd2, num(l[l.size() - 2]), "CD2 " + l[1]);
      EXPECT_EQ(c.has_polar, num(l[l.size() - 3]) != 0 || num(l[l.size() - 2]) != 0);
    }
    expect_close(a.spoiler_cd2, num(cd[10][2]), "spoiler");
    expect_close(a.gear_cd0, num(cd[12][2]), "gear CD0");
    expect_close(a.brakes_cd2, num(cd[14][2]), "brakes");
    // Thrust: per engine type (aircraft_type.h gives the SI units).
    const double c1 = num(cd[15][0]), c2 = num(cd[15][1]), c3 = num(cd[15][2]);
    expect_close(a.ctc[1], c2 * kFt, "Ctc2");
    if (et == perf::EngineType::jet) {
      expect_close(a.ctc[0], c1, "Ctc1");
      expect_close(a.ctc[2], c3 / (kFt * kFt), "Ctc3");
    } else if (et == perf::EngineType::turboprop) {
      expect_close(a.ctc[0], c1 * kKt, "Ctc1");
      expect_close(a.ctc[2], c3, "Ctc3");
    } else {
      expect_close(a.ctc[0], c1, "Ctc1");
      expect_close(a.ctc[2], c3 * kKt, "Ctc3");
    }
    expect_close(a.ctc[3], num(cd[15][3]), "Ctc4");
    expect_close(a.ctc[4], num(cd[15][4]), "Ctc5");
    expect_close(a.ctdes_low, num(cd[16][0]), "Ctdes_low");
    expect_close(a.ctdes_high, num(cd[16][1]), "Ctdes_high");
    expect_close(a.hp_des_m, num(cd[16][2]) * kFt, "Hp_des");
    expect_close(a.ctdes_app, num(cd[16][3]), "Ctdes_app");
    expect_close(a.ctdes_ld, num(cd[16][4]), "Ctdes_ld");
    expect_close(a.v_des_ref_cas_mps, num(cd[17][0]) * kKt, "V_des_ref");
    // Fuel: kg/(min kN) and kt (jet); per 1000 kt (turboprop); kg/min (piston).
    const double f1 = num(cd[18][0]), f2 = num(cd[18][1]);
    if (et == perf::EngineType::jet) {
      expect_close(a.cf1, f1 / 60.0 / 1000.0, "Cf1");
      expect_close(a.cf2, f2 * kKt, "Cf2");
    } else if (et == perf::EngineType::turboprop) {
      expect_close(a.cf1, f1 / 60.0 / 1000.0 / (1000.0 * kKt), "Cf1");
      expect_close(a.cf2, f2 * kKt, "Cf2");
    } else {
      expect_close(a.cf1, f1 / 60.0, "Cf1");
    }
    expect_close(a.cf3, num(cd[19][0]) / 60.0, "Cf3");
    if (et != perf::EngineType::piston) expect_close(a.cf4, num(cd[19][1]) * kFt, "Cf4");
    expect_close(a.cfcr, num(cd[20][0]), "Cfcr");
    expect_close(a.tol_m, num(cd[21][0]), "TOL");
    expect_close(a.ldl_m, num(cd[21][1]), "LDL");
    expect_close(a.span_m, num(cd[21][2]), "span");
    expect_close(a.length_m, num(cd[21][3]), "length");
  }
}

TEST(BadaLoader, ApfRowsInSi) {
  TGF_REQUIRE_BADA_DIR();
  for (const auto& code : kBadaClasses) {
    SCOPED_TRACE(code);
    const std::string text = read_text(bada_dir() / (code + ".APF"));
    const perf::ApfData apf = perf::parse_apf(text, code + ".APF");
    EXPECT_FALSE(apf.modification_date.empty());
    const auto cd = cd_lines(text);
    ASSERT_EQ(cd.size(), 4u);  // company line, LO, AV, HI
    for (std::size_t r = 0; r < 3; ++r) {
      const auto& l = cd[1 + r];
      const auto at = static_cast<std::size_t>(
          std::find(l.begin(), l.end(), std::array{"LO", "AV", "HI"}[r]) - l.begin());
      ASSERT_LT(at + 9, l.size());
      const perf::ProcedureSpeeds& s = apf.speeds[r];
      expect_close(s.v_cl1_cas_mps, num(l[at + 1]) * kKt, "V_cl1");
      expect_close(s.v_cl2_cas_mps, num(l[at + 2]) * kKt, "V_cl2");
      expect_close(s.m_cl, num(l[at + 3]) / 100, "M_cl");
      expect_close(s.v_cr1_cas_mps, num(l[at + 4]) * kKt, "V_cr1");
      expect_close(s.v_cr2_cas_mps, num(l[at + 5]) * kKt, "V_cr2");
      expect_close(s.m_cr, num(l[at + 6]) / 100, "M_cr");
      expect_close(s.m_des, num(l[at + 7]) / 100, "M_des");
      expect_close(s.v_des2_cas_mps, num(l[at + 8]) * kKt, "V_des2");
      expect_close(s.v_des1_cas_mps, num(l[at + 9]) * kKt, "V_des1");
    }
  }
}

TEST(BadaLoader, ApfReadsTheFirstCompanyOnly) {
  TGF_REQUIRE_BADA_DIR();
  const std::string text = read_text(bada_dir() / "J2M___.APF");
  const perf::ApfData first = perf::parse_apf(text, "J2M___.APF");
  // A second company with other speeds, after the first one's three rows.
  std::string two = text;
  const auto end = two.find("CC===:", two.find("CD    100              HI"));
  two.insert(
      end,
      "CD  *** **    Other Company\n"
      "CD    100              LO  200 200 60          200 200 60  60 200 200   0 0 0 J2M___ /\n"
      "CD    100              AV  200 200 60          200 200 60  60 200 200   0 0 0 J2M___ /\n"
      "CD    100              HI  200 200 60          200 200 60  60 200 200   0 0 0 J2M___ /\n");
  const perf::ApfData read = perf::parse_apf(two, "J2M___.APF");
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(read.speeds[r].v_cl1_cas_mps, first.speeds[r].v_cl1_cas_mps);
    EXPECT_EQ(read.speeds[r].m_des, first.speeds[r].m_des);
  }
}

TEST(BadaLoader, GpfCivilValuesInSi) {
  TGF_REQUIRE_BADA_DIR();
  const std::string text = read_text(bada_dir() / "BADA.GPF");
  const perf::GlobalParams g = perf::parse_gpf(text, "BADA.GPF");
  // name -> value of the civil lines (the bank angles by their phases).
  std::map<std::string, double> v;
  for (const auto& l : cd_lines(text)) {
    if (l[1].find("civ") == std::string::npos) continue;
    std::string key = l[0];
    if (key.rfind("ang_bank", 0) == 0) key += "/" + l[3];
    v[key] = num(l.back());
  }
  const double deg = std::acos(-1.0) / 180.0;
  expect_close(g.acc_long_max_mps2, v.at("acc_long_max") * kFt, "acc_long_max");
  expect_close(g.acc_norm_max_mps2, v.at("acc_norm_max") * kFt, "acc_norm_max");
  expect_close(g.bank_nom_to_ld_rad, v.at("ang_bank_nom/to,lnd") * deg, "bank nom to,lnd");
  expect_close(g.bank_nom_other_rad, v.at("ang_bank_nom/ic,cl,cr,des,hold,app") * deg, "bank");
  expect_close(g.bank_max_to_ld_rad, v.at("ang_bank_max/to,lnd") * deg, "bank max to,lnd");
  expect_close(g.bank_max_hold_rad, v.at("ang_bank_max/hold") * deg, "bank max hold");
  expect_close(g.bank_max_other_rad, v.at("ang_bank_max/ic,cl,cr,des,app") * deg, "bank max");
  expect_close(g.c_des_exp, v.at("C_des_exp"), "C_des_exp");
  expect_close(g.c_th_to, v.at("C_th_to"), "C_th_to");
  expect_close(g.c_tcr, v.at("C_th_cr"), "C_th_cr");
  expect_close(g.h_max_to_m, v.at("H_max_to") * kFt, "H_max_to");
  expect_close(g.h_max_ic_m, v.at("H_max_ic") * kFt, "H_max_ic");
  expect_close(g.h_max_app_m, v.at("H_max_app") * kFt, "H_max_app");
  expect_close(g.h_max_ld_m, v.at("H_max_ld") * kFt, "H_max_ld");
  expect_close(g.c_v_min, v.at("C_v_min"), "C_v_min");
  expect_close(g.c_v_min_to, v.at("C_v_min_to"), "C_v_min_to");
  for (int i = 1; i <= 8; ++i) {
    expect_close(g.v_cl_inc_mps[static_cast<std::size_t>(i - 1)],
                 v.at("V_cl_" + std::to_string(i)) * kKt, "V_cl_" + std::to_string(i));
  }
  for (int i = 1; i <= 7; ++i) {
    expect_close(g.v_des_inc_mps[static_cast<std::size_t>(i - 1)],
                 v.at("V_des_" + std::to_string(i)) * kKt, "V_des_" + std::to_string(i));
  }
  for (int i = 1; i <= 3; ++i) {
    expect_close(g.v_hold_cas_mps[static_cast<std::size_t>(i - 1)],
                 v.at("V_hold_" + std::to_string(i)) * kKt, "V_hold_" + std::to_string(i));
  }
  expect_close(g.m_hold, v.at("V_hold_4"), "V_hold_4 (Mach)");
  expect_close(g.v_taxi_cas_mps, v.at("V_taxi") * kKt, "V_taxi");
  expect_close(g.c_red_piston, v.at("C_red_piston"), "C_red_piston");
  expect_close(g.c_red_turboprop, v.at("C_red_turbo"), "C_red_turbo");
  expect_close(g.c_red_jet, v.at("C_red_jet"), "C_red_jet");
}

TEST(BadaLoader, DirectoryCatalogResolvesEverySynonym) {
  TGF_REQUIRE_BADA_DIR();
  const perf::TypeCatalog cat = perf::load_bada_directory(bada_dir());
  EXPECT_EQ(cat.codes(),
            (std::vector<std::string>{"BZJT__", "GA____", "J2H___", "J2M___", "J4H___", "TP2M__"}));
  const std::string text = read_text(bada_dir() / "SYNONYM.NEW");
  const auto entries = perf::parse_synonyms(text, "SYNONYM.NEW");
  const auto cd = cd_lines(text);
  ASSERT_EQ(entries.size(), cd.size());
  ASSERT_GT(cd.size(), 100u);
  for (const auto& l : cd) {  // '*'/'-', code, description..., file, Y/N
    const std::string& synonym = l[1];
    const std::string& file = l[l.size() - 2];
    const perf::AircraftType* t = cat.find(synonym);
    ASSERT_NE(t, nullptr) << synonym;
    EXPECT_EQ(t->code, file) << synonym;
    // Case-insensitive, and the shared handle is the same object.
    std::string lower = synonym;
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_EQ(cat.find(lower), t) << lower;
    EXPECT_EQ(cat.find_shared(synonym).get(), t);
  }
  EXPECT_EQ(cat.keys().size(), cat.size() + cd.size());
  const perf::AircraftType* a320 = cat.find("A320");
  ASSERT_NE(a320, nullptr);
  EXPECT_NE(std::find(a320->synonyms.begin(), a320->synonyms.end(), "A320"), a320->synonyms.end());
  EXPECT_EQ(a320->apf_date.empty(), false);
  EXPECT_EQ(cat.find("B999"), nullptr);
  EXPECT_EQ(cat.find(""), nullptr);

  const perf::GlobalParams g = perf::load_bada_globals(bada_dir());
  EXPECT_GT(g.c_v_min, 1.0);
}

// --- malformed inputs ------------------------------------------------------------------------
std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The error message names the file, the line and the field (and optionally a value).
void expect_error(const std::function<void()>& f, const std::string& file, int line,
                  const std::string& field, const std::string& value = "") {
  try {
    f();
    ADD_FAILURE() << "no error for " << file << " field " << field;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
    if (!value.empty()) {
      EXPECT_NE(msg.find("'" + value + "'"), std::string::npos) << msg;
    }
  }
}

TEST(BadaLoader, MalformedOpfNamesFileLineAndField) {
  TGF_REQUIRE_BADA_DIR();
  const std::string good = read_text(bada_dir() / "J2M___.OPF");
  const std::string f = "J2M___.OPF";

  // Non-numeric field.
  const std::string bad_mass = replace_once(good, ".34820E+02", ".348x0E+02");
  expect_error([&] { perf::parse_opf(bad_mass, f); }, f, line_of(good, ".34820E+02"), "m_min",
               ".348x0E+02");
  // Wrong engine type.
  const std::string rocket = replace_once(good, "Jet   ", "Rocket");
  expect_error([&] { perf::parse_opf(rocket, f); }, f, line_of(good, "2 engines"), "engine_type",
               "Rocket");
  // Missing block: the flight envelope header and its data line removed.
  std::string no_env = good;
  const auto env = no_env.find("CC====== Flight envelope");
  const auto aero = no_env.find("CC====== Aerodynamics");
  no_env.erase(env, aero - env);
  const int last = static_cast<int>(std::count(no_env.begin(), no_env.end(), '\n'));
  expect_error([&] { perf::parse_opf(no_env, f); }, f, last, "VMO (block 'Flight envelope')");
  // Truncated file: cut in the middle of the aerodynamic configurations.
  const std::string truncated = good.substr(0, good.find("CD 4 AP"));
  expect_error([&] { perf::parse_opf(truncated, f); }, f, line_of(good, "CD 3 TO"),
               "Vstall (AP) (block 'Aerodynamics')");
  // Truncated after the last block: the FI end line is missing.
  const std::string no_end = good.substr(0, good.find("FI "));
  expect_error([&] { perf::parse_opf(no_end, f); }, f,
               static_cast<int>(std::count(no_end.begin(), no_end.end(), '\n')), "FI");
  // A line too short for its fields.
  const std::string short_line =
      replace_once(good, ".13899E+06   .45045E+05   .10941E-09   .95270E+01   .73089E-02",
                   ".13899E+06   .45045E+05");
  expect_error([&] { perf::parse_opf(short_line, f); }, f, line_of(good, ".13899E+06"), "Ctc3");
  // Out-of-range values.
  const std::string neg_mass = replace_once(good, ".34820E+02", "-.3482E+02");
  expect_error([&] { perf::parse_opf(neg_mass, f); }, f, line_of(good, ".34820E+02"), "m_min",
               "-.3482E+02");
  const std::string mach = replace_once(good, ".82000E+00", ".18200E+01");
  expect_error([&] { perf::parse_opf(mach, f); }, f, line_of(good, ".82000E+00"), "MMO");
  const std::string phase = replace_once(good, "CD 4 AP", "CD 4 XX");
  expect_error([&] { perf::parse_opf(phase, f); }, f, line_of(good, "CD 4 AP"), "phase", "XX");
  // Garbage and empty text do not crash.
  EXPECT_THROW(perf::parse_opf("", f), Error);
  EXPECT_THROW(perf::parse_opf(std::string(300, '\0'), f), Error);
  EXPECT_THROW(perf::parse_opf("CD\nCC====== Actype\nCD\n", f), Error);
}

TEST(BadaLoader, MalformedApfGpfSynonymNameFileLineAndField) {
  TGF_REQUIRE_BADA_DIR();
  const std::string apf = read_text(bada_dir() / "J2M___.APF");
  const std::string hi_line = "CD    100              HI";
  const std::string no_hi = apf.substr(0, apf.find(hi_line));
  expect_error([&] { perf::parse_apf(no_hi, "J2M___.APF"); }, "J2M___.APF",
               static_cast<int>(std::count(no_hi.begin(), no_hi.end(), '\n')), "mass_row HI");
  const std::string bad_speed = replace_once(apf, "AV  290", "AV  2x0");
  expect_error([&] { perf::parse_apf(bad_speed, "J2M___.APF"); }, "J2M___.APF",
               line_of(apf, "AV  290"), "V_cl1 (AV)", "2x0");

  const std::string gpf = read_text(bada_dir() / "BADA.GPF");
  const std::string bad_gpf = replace_once(gpf, ".13000E+01", "1.3O");
  expect_error([&] { perf::parse_gpf(bad_gpf, "BADA.GPF"); }, "BADA.GPF",
               line_of(gpf, ".13000E+01"), "C_v_min", "1.3O");

  const std::string syn = read_text(bada_dir() / "SYNONYM.NEW");
  const std::string bad_flag = replace_once(syn, "CD * A320", "CD ? A320");
  expect_error([&] { perf::parse_synonyms(bad_flag, "SYNONYM.NEW"); }, "SYNONYM.NEW",
               line_of(syn, "CD * A320"), "flag", "?");
}

// A copy of the demo folder in the temporary directory (never in the repo), to damage.
class BadaDirCopy : public ::testing::Test {
 protected:
  void SetUp() override {
    TGF_REQUIRE_BADA_DIR();
    dir_ = std::filesystem::temp_directory_path() /
           ("tgf-bada-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    for (const auto& e : std::filesystem::directory_iterator(bada_dir())) {
      const auto ext = e.path().extension().string();
      if (ext == ".OPF" || ext == ".APF" || ext == ".GPF" || ext == ".NEW") {
        std::filesystem::copy_file(e.path(), dir_ / e.path().filename());
        std::filesystem::permissions(dir_ / e.path().filename(),
                                     std::filesystem::perms::owner_write,
                                     std::filesystem::perm_options::add);
      }
    }
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  std::filesystem::path dir_;
};

TEST_F(BadaDirCopy, UnknownSynonymTargetNamesFileLineAndField) {
  const std::string syn = read_text(dir_ / "SYNONYM.NEW");
  const std::string a320 = "CD * A320   AIRBUS              A320-231                 J2M___";
  write("SYNONYM.NEW", replace_once(syn, a320, a320.substr(0, a320.size() - 6) + "ZZZ___"));
  expect_error([&] { perf::load_bada_directory(dir_); }, "SYNONYM.NEW", line_of(syn, a320), "FILE",
               "ZZZ___");
}

// An empty, missing or binary SYNONYM.NEW was ignored (BADA loaded, never flown) and a
// duplicate synonym accepted (issue 13): each is refused with the reason.
TEST_F(BadaDirCopy, IncompleteOrBinarySynonymFilesAreRefused) {
  const std::string syn = read_text(dir_ / "SYNONYM.NEW");
  const auto error = [&] {
    try {
      perf::load_bada_directory(dir_);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  std::filesystem::remove(dir_ / "SYNONYM.NEW");
  EXPECT_THAT(error(), HasSubstr(": holds no SYNONYM.NEW file"));
  write("SYNONYM.NEW", "");
  EXPECT_THAT(error(), HasSubstr("SYNONYM.NEW: no synonym line (CD ...)"));
  write("SYNONYM.NEW", std::string("CD * A320\0\x01", 11));
  EXPECT_THAT(error(), HasSubstr("SYNONYM.NEW: byte 9 is \\x00: not a BADA text file"));
  const std::string a320 = "CD * A320   AIRBUS              A320-231                 J2M___";
  const auto at = syn.find(a320);
  ASSERT_NE(at, std::string::npos);
  write("SYNONYM.NEW", syn + syn.substr(at, syn.find('\n', at) + 1 - at));  // the line again
  EXPECT_THAT(error(), HasSubstr("field CODE: 'A320' is listed twice (first at line " +
                                 std::to_string(line_of(syn, a320)) + ", for J2M___)"));
  write("SYNONYM.NEW", syn);
  EXPECT_EQ(error(), "(no error)");
}

TEST_F(BadaDirCopy, MissingApfAndMissingFolderAreErrors) {
  std::filesystem::remove(dir_ / "GA____.APF");
  try {
    perf::load_bada_directory(dir_);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("GA____.APF"), std::string::npos) << e.what();
  }
  EXPECT_THROW(perf::load_bada_directory(dir_ / "nope"), Error);
  std::filesystem::remove(dir_ / "BADA.GPF");
  EXPECT_THROW(perf::load_bada_globals(dir_), Error);
}

TEST_F(BadaDirCopy, MalformedOpfInTheFolderIsReportedWithItsFileName) {
  const std::string opf = read_text(dir_ / "TP2M__.OPF");
  write("TP2M__.OPF", replace_once(opf, "Turboprop", "Turbofan "));
  expect_error([&] { perf::load_bada_directory(dir_); }, "TP2M__.OPF", line_of(opf, "Turboprop"),
               "engine_type", "Turbofan");
}

// --- the catalog -----------------------------------------------------------------------------
perf::AircraftType type(const std::string& code, std::vector<std::string> synonyms = {}) {
  perf::AircraftType t;
  t.code = code;
  t.synonyms = std::move(synonyms);
  return t;
}

TEST(TypeCatalog, FindsByCodeAndSynonymIgnoringCase) {
  perf::TypeCatalog cat;
  const perf::AircraftType& a = cat.add(type("A320", {"A20N"}));
  cat.add(type("B738"));
  cat.add_synonym("b737", "b738");
  cat.add_synonym("B737", "B738");  // same pair again: no-op
  EXPECT_EQ(cat.find("a320"), &a);
  EXPECT_EQ(cat.find("a20n"), &a);
  EXPECT_EQ(cat.find("B737")->code, "B738");
  EXPECT_EQ(cat.find("C172"), nullptr);
  EXPECT_EQ(cat.codes(), (std::vector<std::string>{"A320", "B738"}));
  EXPECT_EQ(cat.size(), 2u);
  // Copies share the same immutable types.
  const perf::TypeCatalog copy = cat;
  EXPECT_EQ(copy.find("A320"), &a);
}

TEST(TypeCatalog, RejectsDuplicatesUnknownTargetsAndEmptyNames) {
  perf::TypeCatalog cat;
  cat.add(type("A320", {"A20N"}));
  EXPECT_THROW(cat.add(type("a320")), Error);
  EXPECT_THROW(cat.add(type("A321", {"A20N"})), Error);
  EXPECT_THROW(cat.add(type("")), Error);
  EXPECT_THROW(cat.add_synonym("B737", "B738"), Error);
  EXPECT_THROW(cat.add_synonym("", "A320"), Error);
  cat.add(type("B738"));
  EXPECT_THROW(cat.add_synonym("A20N", "B738"), Error);
  EXPECT_EQ(cat.find("A321"), nullptr);  // the failed add left nothing behind
}

}  // namespace
