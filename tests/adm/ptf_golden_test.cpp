// The BADA 3 performance model against EUROCONTROL's own tables: the demo PTF (per flight level:
// cruise, climb, descent at three masses) and PTD (every model term per flight level) files of
// the six demo classes, shipped in tests/data/bada3-dummy; and the tgf-perf binary's text
// against the PTF text, line by line.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "adm/performance/bada_loader.h"
#include "adm/performance/performance.h"
#include "adm/performance/ptf_table.h"
#include "bada_fixture_support.h"
#include "tests/adm/reference_units.h"

namespace {
using namespace tgf;
using tgf::test::bada_dir;
using tgf::test::kBadaClasses;

// Independent unit factors (ICAO Annex 5), not units.h.
using test::kFt;  // independent of units.h (reference_units.h)
using test::kKt;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> out;
  std::istringstream in(s);
  for (double v; in >> v;) out.push_back(v);
  return out;
}

/// One data row of a PTF file, as EUROCONTROL printed it.
struct FileRow {
  int fl = 0;
  std::vector<double> cruise, climb, descent;  // 4 (or 0 below FL30), 5, 3 values
};

struct FilePtf {
  std::vector<FileRow> rows;
  std::array<double, 3> mass_kg{};
  double max_alt_ft = 0;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

// The number after `key` in `line`, or NaN.
double after(const std::string& line, const std::string& key) {
  const auto at = line.find(key);
  if (at == std::string::npos) return std::nan("");
  const auto v = numbers(line.substr(at + key.size()));
  return v.empty() ? std::nan("") : v[0];
}

FilePtf parse_file_ptf(const std::string& text) {
  FilePtf f;
  for (const auto& l : split_lines(text)) {
    const std::array<const char*, 3> keys{"low     -", "nominal -", "high    -"};
    for (std::size_t i = 0; i < 3; ++i) {
      if (const double v = after(l, keys[i]); !std::isnan(v)) f.mass_kg[i] = v;
    }
    if (const double v = after(l, "Max Alt. [ft]:"); !std::isnan(v)) f.max_alt_ft = v;
    const auto parts = split(l, '|');
    if (parts.size() != 4) continue;
    const auto fl = numbers(parts[0]);
    if (fl.size() != 1) continue;  // a separator or title line
    f.rows.push_back(
        {static_cast<int>(fl[0]), numbers(parts[1]), numbers(parts[2]), numbers(parts[3])});
  }
  return f;
}

// "Nov 17 2020"
bool is_date(const std::string& s) {
  const auto up = [](char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; };
  const auto low = [](char c) { return std::islower(static_cast<unsigned char>(c)) != 0; };
  const auto dig = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  return s.size() == 11 && up(s[0]) && low(s[1]) && low(s[2]) && s[3] == ' ' && dig(s[4]) &&
         dig(s[5]) && s[6] == ' ' && dig(s[7]) && dig(s[8]) && dig(s[9]) && dig(s[10]);
}

struct Model {
  perf::TypeCatalog catalog;
  perf::GlobalParams globals;
};

const Model& demo_model() {
  static const Model m{perf::load_bada_directory(bada_dir()), perf::load_bada_globals(bada_dir())};
  return m;
}

// A climb rate the model cannot reach is NaN in the table and 0 in the file.
void expect_rocd(double ours, double file, const std::string& where) {
  if (std::isnan(ours)) {
    EXPECT_EQ(file, 0.0) << where;
  } else {
    EXPECT_NEAR(ours, file, 2.0) << where;
  }
}

TEST(PtfGolden, EveryRowAndColumnOfTheSixDemoTables) {
  TGF_REQUIRE_BADA_DIR();
  int values = 0;
  for (const auto& code : kBadaClasses) {
    SCOPED_TRACE(code);
    const FilePtf file = parse_file_ptf(test::read_text(bada_dir() / (code + ".PTF")));
    const perf::AircraftType* t = demo_model().catalog.find(code);
    ASSERT_NE(t, nullptr);
    const perf::PtfTable ours = perf::make_ptf_table(*t, demo_model().globals, 0.0);
    ASSERT_GT(file.rows.size(), 10u);
    ASSERT_EQ(ours.rows.size(), file.rows.size());
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(ours.mass_kg[i], file.mass_kg[i]);
    EXPECT_EQ(ours.max_alt_ft, file.max_alt_ft);
    for (std::size_t r = 0; r < file.rows.size(); ++r) {
      const FileRow& f = file.rows[r];
      const perf::PtfRow& o = ours.rows[r];
      const std::string where = code + " FL" + std::to_string(f.fl);
      ASSERT_EQ(o.fl, f.fl) << where;
      ASSERT_EQ(o.has_cruise, !f.cruise.empty()) << where;
      ASSERT_EQ(f.climb.size(), 5u) << where;
      ASSERT_EQ(f.descent.size(), 3u) << where;
      if (o.has_cruise) {
        ASSERT_EQ(f.cruise.size(), 4u) << where;
        EXPECT_NEAR(o.cruise_tas_kt, f.cruise[0], 1.0) << where;
        for (std::size_t m = 0; m < 3; ++m) {
          EXPECT_NEAR(o.cruise_fuel_kgpm[m], f.cruise[1 + m], 0.15) << where << " mass " << m;
        }
        values += 4;
      }
      EXPECT_NEAR(o.climb_tas_kt, f.climb[0], 1.0) << where;
      for (std::size_t m = 0; m < 3; ++m) expect_rocd(o.climb_rocd_fpm[m], f.climb[1 + m], where);
      EXPECT_NEAR(o.climb_fuel_kgpm, f.climb[4], 0.15) << where;
      EXPECT_NEAR(o.descent_tas_kt, f.descent[0], 1.0) << where;
      EXPECT_NEAR(o.descent_rocd_fpm, f.descent[1], 2.0) << where;
      EXPECT_NEAR(o.descent_fuel_kgpm, f.descent[2], 0.15) << where;
      values += 8;
    }
  }
  RecordProperty("values_compared", values);
  EXPECT_GT(values, 1000);
}

// --- PTD: the model terms (thrust, drag, fuel, ESF, reduced power, ROCD) per point ------------
struct PtdRow {
  std::vector<double> v;  // FL T p rho a TAS CAS M mass Thrust Drag Fuel ESF ROC TDC PWC|gamma
};

std::map<std::string, std::vector<PtdRow>> parse_ptd(const std::string& text) {
  std::map<std::string, std::vector<PtdRow>> out;
  std::string section;
  for (const auto& l : split_lines(text)) {
    if (l.find("mass CLIMBS") != std::string::npos ||
        l.find("mass DESCENTS") != std::string::npos) {
      section = l.substr(0, l.find_last_not_of(' ') + 1);
      continue;
    }
    const auto v = numbers(l);
    if (!section.empty() && v.size() == 16) out[section].push_back({v});
  }
  return out;
}

TEST(PtfGolden, PtdThrustDragFuelEnergyShareOfEveryPoint) {
  TGF_REQUIRE_BADA_DIR();
  int points = 0;
  for (const auto& code : kBadaClasses) {
    SCOPED_TRACE(code);
    const auto ptd = parse_ptd(test::read_text(bada_dir() / (code + ".PTD")));
    const perf::AircraftType& t = *demo_model().catalog.find(code);
    const auto& g = demo_model().globals;
    const std::array<std::string, 4> sections{"Low mass CLIMBS", "Medium mass CLIMBS",
                                              "High mass CLIMBS", "Medium mass DESCENTS"};
    for (const auto& s : sections) {
      ASSERT_TRUE(ptd.count(s)) << s;
      ASSERT_GT(ptd.at(s).size(), 10u) << s;
      for (const PtdRow& row : ptd.at(s)) {
        const auto& v = row.v;
        const double h_m = v[0] * 100.0 * kFt;
        const bool descent = s.find("DESCENTS") != std::string::npos;
        const perf::PerformancePoint p = descent ? perf::descent_point(t, g, h_m, v[8], 0.0)
                                                 : perf::climb_point(t, g, h_m, v[8], 0.0);
        const std::string where = s + " FL" + std::to_string(static_cast<int>(v[0]));
        EXPECT_NEAR(p.p_Pa, v[2], 0.51) << where;
        EXPECT_NEAR(p.tas_mps / kKt, v[5], 0.0051) << where;
        EXPECT_NEAR(p.cas_mps / kKt, v[6], 0.0051) << where;
        EXPECT_NEAR(p.mach, v[7], 0.0051) << where;
        EXPECT_NEAR(p.thrust_N, v[9], 0.51) << where;
        EXPECT_NEAR(p.drag_N, v[10], 0.51) << where;
        EXPECT_NEAR(p.fuel_kgps * 60.0, v[11], 0.051) << where;
        EXPECT_NEAR(p.esf, v[12], 0.0051) << where;
        const double rocd_fpm = p.rocd_mps / kFt * 60.0;
        EXPECT_NEAR(descent ? -rocd_fpm : rocd_fpm, v[13], 0.51) << where;
        if (!descent) {
          EXPECT_NEAR((p.thrust_N - p.drag_N) * p.c_pow_red, v[14], 0.51) << where;
          EXPECT_NEAR(p.c_pow_red, v[15], 0.0051) << where;
        }
        ++points;
      }
    }
  }
  RecordProperty("points_compared", points);
  EXPECT_GT(points, 400);
}

// --- the tgf-perf binary: the same text as EUROCONTROL's files, apart from the date ----------
struct ToolRun {
  int status = -1;
  std::string out;
};

ToolRun run(const std::string& args) {
  std::string cmd = "'";
  cmd.append(TGF_BIN_DIR).append("/tgf-perf' ").append(args);
  ToolRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string quoted(const std::filesystem::path& p) {
  std::ostringstream q;  // (not operator+: GCC 12 gives a -Wrestrict false positive)
  q << '\'' << p.string() << '\'';
  return q.str();
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool is_number(const std::string& w, double& v) {
  std::size_t used = 0;
  try {
    v = std::stod(w, &used);
  } catch (...) {
    return false;
  }
  return used == w.size();
}

// Same layout: equal length, '|' at the same places, the same words, and numbers that differ
// by at most one unit of their last printed digit (a value at a rounding edge).
::testing::AssertionResult same_layout(const std::string& ours, const std::string& file) {
  if (ours.size() != file.size()) return ::testing::AssertionFailure() << "length differs";
  for (std::size_t i = 0; i < ours.size(); ++i) {
    if ((ours[i] == '|') != (file[i] == '|')) return ::testing::AssertionFailure() << "'|' moved";
  }
  const auto a = words(ours), b = words(file);
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "word count differs";
  for (std::size_t i = 0; i < a.size(); ++i) {
    double x = 0, y = 0;
    if (is_number(a[i], x) && is_number(b[i], y)) {
      const auto dot = b[i].find('.');
      const double unit =
          dot == std::string::npos ? 1.0 : std::pow(10.0, -double(b[i].size() - dot - 1));
      if (std::abs(x - y) > unit * 1.0001)
        return ::testing::AssertionFailure() << a[i] << " vs " << b[i];
    } else if (a[i] != b[i]) {
      return ::testing::AssertionFailure() << "'" << a[i] << "' vs '" << b[i] << "'";
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(PtfGolden, TgfPerfPrintsTheLayoutOfTheDemoFilesLineByLine) {
  TGF_REQUIRE_BADA_DIR();
  int identical = 0, lines = 0;
  for (const auto& code : kBadaClasses) {
    SCOPED_TRACE(code);
    const ToolRun r = run(code + " --bada " + quoted(bada_dir()));
    ASSERT_EQ(r.status, 0);
    const auto ours = split_lines(r.out);
    const auto file = split_lines(test::read_text(bada_dir() / (code + ".PTF")));
    ASSERT_EQ(ours.size(), file.size());
    // Line 1 carries the date the table was made: same text up to it, and a date of the same form.
    EXPECT_EQ(ours[0].substr(0, 61), file[0].substr(0, 61));
    EXPECT_TRUE(is_date(ours[0].substr(61))) << ours[0];
    int differing = 0;
    for (std::size_t i = 1; i < file.size(); ++i) {
      ++lines;
      if (ours[i] == file[i]) {
        ++identical;
        continue;
      }
      ++differing;
      EXPECT_TRUE(same_layout(ours[i], file[i]))
          << "line " << i + 1 << "\nours: " << ours[i] << "\nfile: " << file[i];
    }
    // A value computed within 1e-6 of a rounding edge may print one unit apart (BZJT__ FL5
    // descent: 588.5006 ft/min here, printed 588 by EUROCONTROL); nothing else may differ.
    EXPECT_LE(differing, 1);
  }
  RecordProperty("identical_lines", identical);
  RecordProperty("lines", lines);
}

TEST(PtfGolden, TgfPerfFindsSynonymsAndRejectsBadInputWithExitStatus2) {
  TGF_REQUIRE_BADA_DIR();
  const ToolRun a320 = run("a320 --bada " + quoted(bada_dir()));
  EXPECT_EQ(a320.status, 0);
  EXPECT_NE(a320.out.find("AC/Type: J2M___"), std::string::npos);

  const ToolRun unknown = run("ZZ99 --bada " + quoted(bada_dir()) + " 2>&1 >/dev/null");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_EQ(std::count(unknown.out.begin(), unknown.out.end(), '\n'), 1) << unknown.out;
  EXPECT_NE(unknown.out.find("ZZ99"), std::string::npos);

  const ToolRun bad_dir = run("A320 --bada /nonexistent/bada 2>&1 >/dev/null");
  EXPECT_EQ(bad_dir.status, 2);
  EXPECT_EQ(std::count(bad_dir.out.begin(), bad_dir.out.end(), '\n'), 1) << bad_dir.out;
  EXPECT_NE(bad_dir.out.find("/nonexistent/bada"), std::string::npos);

  const ToolRun isa20 = run("J2M___ --bada " + quoted(bada_dir()) + " --isa-dev 20");
  EXPECT_EQ(isa20.status, 0);
  EXPECT_NE(isa20.out.find("Temperature:  ISA+20"), std::string::npos);
}

}  // namespace
