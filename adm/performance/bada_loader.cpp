#include "adm/performance/bada_loader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/excerpt.h"
#include "core/input_file.h"
#include "core/units.h"

namespace tgf::perf {
namespace {
using namespace tgf::units;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

/// One "CD" line: its number and its whitespace-separated fields without "CD" and the closing
/// "/" of the BADA line layout.
struct DataLine {
  int number = 0;
  std::string_view text;
  std::vector<std::string_view> fields;
};

/// A data block: the "CC====== Name ===" header and the CD lines that follow it.
struct Block {
  std::string name;
  int header_line = 0;
  std::vector<DataLine> lines;
};

/// The lines of one BADA file, and the error reporting that names file, line and field.
class BadaText {
 public:
  BadaText(std::string_view text, std::string_view file_name) : file_(file_name) {
    while (!text.empty()) {
      const auto eol = text.find('\n');
      std::string_view line = text.substr(0, eol);
      text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back(line);
    }
  }

  const std::vector<std::string_view>& lines() const { return lines_; }
  int last_line() const { return std::max<int>(1, static_cast<int>(lines_.size())); }
  const std::string& file() const { return file_; }

  static DataLine data_line(int number, std::string_view line) {
    DataLine d;
    d.number = number;
    d.text = line;
    std::string_view rest = line.substr(2);
    if (const auto slash = rest.find_last_not_of(" \t");
        slash != std::string_view::npos && rest[slash] == '/') {
      rest = rest.substr(0, slash);
    }
    std::size_t i = 0;
    while (i < rest.size()) {
      while (i < rest.size() && std::isspace(static_cast<unsigned char>(rest[i]))) ++i;
      const std::size_t start = i;
      while (i < rest.size() && !std::isspace(static_cast<unsigned char>(rest[i]))) ++i;
      if (i > start) d.fields.push_back(rest.substr(start, i - start));
    }
    return d;
  }

  /// All CD lines, in order.
  std::vector<DataLine> data_lines() const {
    std::vector<DataLine> out;
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      if (starts_with(lines_[i], "CD"))
        out.push_back(data_line(static_cast<int>(i) + 1, lines_[i]));
    }
    return out;
  }

  /// The CD lines grouped under their "CC====== Name" headers.
  std::vector<Block> blocks() const {
    std::vector<Block> out;
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      const std::string_view line = lines_[i];
      if (starts_with(line, "CC======")) {
        std::string_view name = line.substr(2);
        const auto a = name.find_first_not_of("= ");
        name = a == std::string_view::npos ? std::string_view{} : name.substr(a);
        name = name.substr(0, name.find('='));
        out.push_back(Block{std::string(trim(name)), static_cast<int>(i) + 1, {}});
      } else if (starts_with(line, "CD") && !out.empty()) {
        out.back().lines.push_back(data_line(static_cast<int>(i) + 1, line));
      }
    }
    return out;
  }

  /// The "Modification_date: Mon DD YYYY" of the file header, or empty.
  std::string modification_date() const {
    for (const auto line : lines_) {
      if (!starts_with(line, "CC")) continue;
      const auto at = line.find("Modification_date");
      if (at == std::string_view::npos) continue;
      std::string_view rest = line.substr(at);
      const auto colon = rest.find(':');
      if (colon == std::string_view::npos) return {};
      rest = rest.substr(colon + 1);
      if (const auto slash = rest.find('/'); slash != std::string_view::npos) {
        rest = rest.substr(0, slash);
      }
      // Keep the three date words, collapsing the runs of blanks between them.
      std::istringstream words{std::string(trim(rest))};
      std::string w, out;
      for (int n = 0; n < 3 && words >> w; ++n) out += (n ? " " : "") + w;
      return out;
    }
    return {};
  }

  bool has_end_line() const {
    return std::any_of(lines_.begin(), lines_.end(),
                       [](std::string_view l) { return starts_with(l, "FI"); });
  }

  [[noreturn]] void fail_plain(int line, std::string_view field, std::string_view what) const {
    throw Error(file_ + ":" + std::to_string(line) + ": field " + std::string(field) + ": " +
                std::string(what));
  }

  [[noreturn]] void fail(int line, std::string_view field, std::string_view value,
                         std::string_view what) const {
    std::string msg = file_ + ":" + std::to_string(line) + ": field " + std::string(field) + ": ";
    msg += "'" + excerpt(value) + "' " + std::string(what);
    throw Error(msg);
  }

  std::string_view field(const DataLine& d, std::size_t i, std::string_view name) const {
    if (i >= d.fields.size()) {
      fail(d.number, name, trim(d.text),
           "has no field " + std::to_string(i + 1) + " (the line is too short)");
    }
    return d.fields[i];
  }

  double number(const DataLine& d, std::size_t i, std::string_view name) const {
    return parse_number(d.number, field(d, i, name), name);
  }

  /// The i-th field counted from the end of the line (0 = last).
  double number_from_end(const DataLine& d, std::size_t i, std::string_view name) const {
    if (i >= d.fields.size()) field(d, d.fields.size() + i, name);
    return parse_number(d.number, d.fields[d.fields.size() - 1 - i], name);
  }

  double parse_number(int line, std::string_view text, std::string_view name) const {
    std::string_view digits = text;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size()) {
      fail(line, name, text, "is not a number");
    }
    if (!std::isfinite(v)) fail(line, name, text, "is not a finite number");
    return v;
  }

  int integer(const DataLine& d, std::size_t i, std::string_view name) const {
    const std::string_view text = field(d, i, name);
    int v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size()) {
      fail(d.number, name, text, "is not an integer");
    }
    return v;
  }

 private:
  std::string file_;
  std::vector<std::string_view> lines_;
};

/// Checks a parsed value against a bound and reports it with its text when out of range.
struct Check {
  const BadaText& text;
  const DataLine& line;

  void positive(double v, std::size_t i, std::string_view name) const {
    if (!(v > 0.0)) text.fail(line.number, name, text.field(line, i, name), "must be > 0");
  }
  void non_negative(double v, std::size_t i, std::string_view name) const {
    if (v < 0.0) text.fail(line.number, name, text.field(line, i, name), "must be >= 0");
  }
};

/// The block `name`, which must hold one data line per entry of `line_fields` (the fields of each
/// line, for the error message when the block is missing or cut short).
const Block& require_block(const BadaText& t, const std::vector<Block>& blocks,
                           std::string_view name,
                           std::initializer_list<std::string_view> line_fields) {
  const auto it =
      std::find_if(blocks.begin(), blocks.end(), [&](const Block& b) { return b.name == name; });
  const std::string block = "block '" + std::string(name) + "'";
  if (it == blocks.end()) {
    t.fail_plain(t.last_line(), std::string(*line_fields.begin()) + " (" + block + ")",
                 "missing: the file has no 'CC====== " + std::string(name) + "' block");
  }
  if (it->lines.size() < line_fields.size()) {
    const int at = it->lines.empty() ? it->header_line : it->lines.back().number;
    const auto missing = *(line_fields.begin() + it->lines.size());
    t.fail_plain(at, std::string(missing) + " (" + block + ")",
                 "missing: the block ends after " + std::to_string(it->lines.size()) + " of its " +
                     std::to_string(line_fields.size()) + " data lines (truncated file?)");
  }
  return *it;
}

// --- OPF -------------------------------------------------------------------------------------
// BADA 3 User Manual 3.4.1 (OPF "Actype" line): engine type Jet/Turboprop/Piston (any case),
// wake category L/M/H/J.
inline constexpr EnumNames<EngineType, 3> kOpfEngineNames{{{{EngineType::jet, "JET"},
                                                            {EngineType::turboprop, "TURBOPROP"},
                                                            {EngineType::piston, "PISTON"}}}};
inline constexpr EnumNames<WakeCategory, 4> kOpfWakeNames{
    {{{WakeCategory::light, "L"}, {WakeCategory::medium, "M"}, {WakeCategory::heavy, "H"},
      {WakeCategory::super, "J"}}}};

EngineType parse_engine_type(const BadaText& t, const DataLine& d) {
  const std::string_view text = t.field(d, 3, "engine_type");
  if (const auto e = kOpfEngineNames.find(upper(text))) return *e;
  t.fail(d.number, "engine_type", text, "is not one of " + kOpfEngineNames.allowed());
}

WakeCategory parse_wake(const BadaText& t, const DataLine& d) {
  const std::string_view text = t.field(d, 4, "wake_category");
  if (const auto w = kOpfWakeNames.find(text)) return *w;
  t.fail(d.number, "wake_category", text, "is not one of " + kOpfWakeNames.allowed());
}

/// The model name of the comment line after the Actype data ("Medium twin jet with XXX engines").
std::string model_name(const BadaText& t, int actype_line) {
  const auto& lines = t.lines();
  if (actype_line >= static_cast<int>(lines.size())) return {};
  std::string_view c = lines[static_cast<std::size_t>(actype_line)];
  if (!starts_with(c, "CC")) return {};
  c = c.substr(2);
  if (const auto with = c.find(" with "); with != std::string_view::npos) c = c.substr(0, with);
  if (const auto wake = c.find(" wake"); wake != std::string_view::npos) c = c.substr(0, wake);
  if (const auto slash = c.find('/'); slash != std::string_view::npos) c = c.substr(0, slash);
  return std::string(trim(c));
}

void parse_actype(const BadaText& t, const Block& b, AircraftType& a) {
  const DataLine& d = b.lines[0];
  a.code = std::string(t.field(d, 0, "type_code"));
  a.engine_count = t.integer(d, 1, "engine_count");
  if (a.engine_count < 1 || a.engine_count > 8) {
    t.fail(d.number, "engine_count", d.fields[1], "must be 1 to 8");
  }
  a.engine_type = parse_engine_type(t, d);
  a.wake = parse_wake(t, d);
  a.name = model_name(t, d.number);
  if (a.name.empty()) a.name = a.code;
}

void parse_mass(const BadaText& t, const Block& b, AircraftType& a) {
  const DataLine& d = b.lines[0];
  const Check check{t, d};
  const double m_ref = t.number(d, 0, "m_ref"), m_min = t.number(d, 1, "m_min");
  const double m_max = t.number(d, 2, "m_max"), m_pyld = t.number(d, 3, "m_payload");
  const double gw = t.number(d, 4, "mass_gradient");
  check.positive(m_min, 1, "m_min");
  check.non_negative(m_pyld, 3, "m_payload");
  if (m_ref < m_min) t.fail(d.number, "m_ref", d.fields[0], "is below m_min");
  if (m_max < m_ref) t.fail(d.number, "m_max", d.fields[2], "is below m_ref");
  a.m_ref_kg = t_to_kg(m_ref);
  a.m_min_kg = t_to_kg(m_min);
  a.m_max_kg = t_to_kg(m_max);
  a.m_payload_kg = t_to_kg(m_pyld);
  a.gw_m_per_kg = ft_to_m(gw);  // G_w is in ft/kg
}

void parse_envelope(const BadaText& t, const Block& b, AircraftType& a) {
  const DataLine& d = b.lines[0];
  const Check check{t, d};
  const double vmo = t.number(d, 0, "VMO"), mmo = t.number(d, 1, "MMO");
  const double hmo = t.number(d, 2, "h_MO"), hmax = t.number(d, 3, "H_max");
  const double gt = t.number(d, 4, "temperature_gradient");
  check.positive(vmo, 0, "VMO");
  check.positive(hmo, 2, "h_MO");
  check.non_negative(hmax, 3, "H_max");
  if (!(mmo > 0.0 && mmo < 1.0)) t.fail(d.number, "MMO", d.fields[1], "must be in (0, 1)");
  a.vmo_cas_mps = kt_to_mps(vmo);
  a.mmo = mmo;
  a.h_mo_m = ft_to_m(hmo);
  a.h_max_m = ft_to_m(hmax);
  a.gt_m_per_K = ft_to_m(gt);
}

void parse_aero(const BadaText& t, const Block& b, AircraftType& a) {
  const DataLine& d0 = b.lines[0];
  const int ndrst = t.integer(d0, 0, "ndrst");
  if (ndrst != kConfigCount) t.fail(d0.number, "ndrst", d0.fields[0], "must be 5");
  a.wing_area_m2 = t.number(d0, 1, "wing_area");
  Check{t, d0}.positive(a.wing_area_m2, 1, "wing_area");
  a.clbo = t.number(d0, 2, "Clbo");
  a.k_buffet = t.number(d0, 3, "k_buffet");
  Check{t, d0}.non_negative(a.clbo, 2, "Clbo");
  Check{t, d0}.non_negative(a.k_buffet, 3, "k_buffet");

  static constexpr std::array<std::string_view, kConfigCount> kPhases{"CR", "IC", "TO", "AP", "LD"};
  std::array<bool, kConfigCount> seen{};
  for (int n = 0; n < kConfigCount; ++n) {
    const DataLine& d = b.lines[static_cast<std::size_t>(1 + n)];
    const std::string_view phase = t.field(d, 1, "phase");
    const auto it = std::find(kPhases.begin(), kPhases.end(), upper(phase));
    if (it == kPhases.end()) t.fail(d.number, "phase", phase, "is not CR, IC, TO, AP or LD");
    const auto i = static_cast<std::size_t>(it - kPhases.begin());
    if (seen[i]) t.fail(d.number, "phase", phase, "appears twice");
    seen[i] = true;
    if (d.fields.size() < 6) t.field(d, 6, "CD2");
    const std::string cfg = " (" + std::string(phase) + ")";
    ConfigAero& c = a.config[i];
    const double v_stall = t.number_from_end(d, 3, "Vstall" + cfg);
    c.cd0 = t.number_from_end(d, 2, "CD0" + cfg);
    c.cd2 = t.number_from_end(d, 1, "CD2" + cfg);
    const std::size_t last = d.fields.size() - 1;
    Check{t, d}.non_negative(v_stall, last - 3, "Vstall" + cfg);
    Check{t, d}.non_negative(c.cd0, last - 2, "CD0" + cfg);
    Check{t, d}.non_negative(c.cd2, last - 1, "CD2" + cfg);
    c.v_stall_cas_mps = kt_to_mps(v_stall);
    c.has_polar = c.cd0 != 0.0 || c.cd2 != 0.0;
  }
  const ConfigAero& clean = a.config[index(Config::clean)];
  const DataLine& cr_line = b.lines[1];
  if (!(clean.v_stall_cas_mps > 0.0 && clean.cd0 > 0.0 && clean.cd2 > 0.0)) {
    t.fail(cr_line.number, "clean configuration", trim(cr_line.text),
           "needs Vstall, CD0 and CD2 > 0");
  }

  // Spoiler RET/EXT, gear UP/DOWN, brakes OFF/ON: the second line of each pair holds the data.
  static constexpr std::array<std::string_view, 6> kKeys{"RET", "EXT", "UP", "DOWN", "OFF", "ON"};
  for (std::size_t k = 0; k < kKeys.size(); ++k) {
    const DataLine& d = b.lines[1 + kConfigCount + k];
    const std::string_view key = t.field(d, 1, "device");
    if (upper(key) != kKeys[k]) {
      t.fail(d.number, "device", key, "should be " + std::string(kKeys[k]));
    }
  }
  const DataLine& ext = b.lines[1 + kConfigCount + 1];
  const DataLine& down = b.lines[1 + kConfigCount + 3];
  const DataLine& on = b.lines[1 + kConfigCount + 5];
  a.spoiler_cd0 = 0.0;  // BADA 3 gives the spoiler as an increment on CD2 only
  a.spoiler_cd2 = t.number(ext, 2, "spoiler_dCD2");
  a.gear_cd0 = t.number(down, 2, "gear_dCD0");
  a.gear_cd2 = t.number(down, 3, "gear_dCD2");
  a.brakes_cd2 = t.number(on, 2, "brakes_dCD2");
  Check{t, down}.non_negative(a.gear_cd0, 2, "gear_dCD0");
}

void parse_thrust(const BadaText& t, const Block& b, AircraftType& a) {
  const DataLine& d1 = b.lines[0];
  const DataLine& d2 = b.lines[1];
  const DataLine& d3 = b.lines[2];
  std::array<double, 5> c{};
  for (std::size_t i = 0; i < 5; ++i) c[i] = t.number(d1, i, "Ctc" + std::to_string(i + 1));
  Check{t, d1}.positive(c[0], 0, "Ctc1");
  if (c[1] == 0.0) t.fail(d1.number, "Ctc2", d1.fields[1], "must not be 0");
  switch (a.engine_type) {
    case EngineType::jet:
      a.ctc = {c[0], ft_to_m(c[1]), per_ft2_to_per_m2(c[2]), c[3], c[4]};
      break;
    case EngineType::turboprop:
      a.ctc = {n_kt_to_n_mps(c[0]), ft_to_m(c[1]), c[2], c[3], c[4]};
      break;
    case EngineType::piston:
      a.ctc = {c[0], ft_to_m(c[1]), n_kt_to_n_mps(c[2]), c[3], c[4]};
      break;
  }
  a.ctdes_low = t.number(d2, 0, "Ctdes_low");
  a.ctdes_high = t.number(d2, 1, "Ctdes_high");
  a.hp_des_m = ft_to_m(t.number(d2, 2, "Hp_des"));
  a.ctdes_app = t.number(d2, 3, "Ctdes_app");
  a.ctdes_ld = t.number(d2, 4, "Ctdes_ld");
  a.v_des_ref_cas_mps = kt_to_mps(t.number(d3, 0, "V_des_ref"));
  a.m_des_ref = t.number(d3, 1, "M_des_ref");
}

void parse_fuel(const BadaText& t, const Block& b, AircraftType& a) {
  const DataLine& d1 = b.lines[0];
  const DataLine& d2 = b.lines[1];
  const DataLine& d3 = b.lines[2];
  const double cf1 = t.number(d1, 0, "Cf1"), cf2 = t.number(d1, 1, "Cf2");
  const double cf3 = t.number(d2, 0, "Cf3"), cf4 = t.number(d2, 1, "Cf4");
  const double cfcr = t.number(d3, 0, "Cfcr");
  Check{t, d1}.positive(cf1, 0, "Cf1");
  Check{t, d2}.non_negative(cf3, 0, "Cf3");
  Check{t, d3}.positive(cfcr, 0, "Cfcr");
  if (a.engine_type != EngineType::piston) {
    Check{t, d1}.positive(cf2, 1, "Cf2");
    Check{t, d2}.positive(cf4, 1, "Cf4");
  }
  switch (a.engine_type) {
    case EngineType::jet:
      a.cf1 = kg_per_min_kn_to_kgps_per_n(cf1);
      a.cf2 = kt_to_mps(cf2);
      break;
    case EngineType::turboprop:
      a.cf1 = turboprop_cf1_to_si(cf1);
      a.cf2 = kt_to_mps(cf2);
      break;
    case EngineType::piston:
      a.cf1 = kg_per_min_to_kgps(cf1);
      a.cf2 = 0.0;  // unused by the piston law
      break;
  }
  a.cf3 = kg_per_min_to_kgps(cf3);
  a.cf4 = a.engine_type == EngineType::piston ? 0.0 : ft_to_m(cf4);
  a.cfcr = cfcr;
}

void parse_ground(const BadaText& t, const Block& b, AircraftType& a) {
  const DataLine& d = b.lines[0];
  static constexpr std::array<std::string_view, 4> kNames{"TOL", "LDL", "span", "length"};
  std::array<double, 4> v{};
  for (std::size_t i = 0; i < 4; ++i) {
    v[i] = t.number(d, i, kNames[i]);
    Check{t, d}.non_negative(v[i], i, kNames[i]);
  }
  a.tol_m = v[0];
  a.ldl_m = v[1];
  a.span_m = v[2];
  a.length_m = v[3];
}

std::string read_file(const std::filesystem::path& p) {
  std::string text = read_input_file(p.string(), "BADA file");
  // BADA files are ASCII text: a NUL or other control byte means a binary or corrupt file.
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != 0x1a)
      throw Error(p.string() + ": byte " + std::to_string(i) + " is " +
                  excerpt(text.substr(i, 1)) + ": not a BADA text file");
  }
  return text;
}

/// The file in `dir` named `stem` + `ext`, matching the extension case-insensitively.
std::filesystem::path sibling(const std::filesystem::path& dir, const std::string& stem,
                              std::string_view ext) {
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().stem().string() == stem && upper(e.path().extension().string()) == ext) {
      return e.path();
    }
  }
  return {};
}
}  // namespace

AircraftType parse_opf(std::string_view text, std::string_view file_name) {
  const BadaText t(text, file_name);
  const auto blocks = t.blocks();
  AircraftType a;
  parse_actype(t, require_block(t, blocks, "Actype", {"type_code"}), a);
  parse_mass(t, require_block(t, blocks, "Mass (t)", {"m_ref"}), a);
  parse_envelope(t, require_block(t, blocks, "Flight envelope", {"VMO"}), a);
  parse_aero(t,
             require_block(t, blocks, "Aerodynamics",
                           {"ndrst", "Vstall (CR)", "Vstall (IC)", "Vstall (TO)", "Vstall (AP)",
                            "Vstall (LD)", "spoiler RET", "spoiler_dCD2", "gear UP", "gear_dCD0",
                            "brakes OFF", "brakes_dCD2"}),
             a);
  parse_thrust(t, require_block(t, blocks, "Engine Thrust", {"Ctc1", "Ctdes_low", "V_des_ref"}), a);
  parse_fuel(t, require_block(t, blocks, "Fuel Consumption", {"Cf1", "Cf3", "Cfcr"}), a);
  parse_ground(t, require_block(t, blocks, "Ground", {"TOL"}), a);
  if (!t.has_end_line()) {
    t.fail_plain(t.last_line(), "FI", "missing: the file ends without its FI line (truncated?)");
  }
  a.opf_date = t.modification_date();
  a.source = std::string(file_name);
  return a;
}

ApfData parse_apf(std::string_view text, std::string_view file_name) {
  const BadaText t(text, file_name);
  ApfData apf;
  std::array<bool, 3> seen{};
  static constexpr std::array<std::string_view, 3> kRows{"LO", "AV", "HI"};
  for (const DataLine& d : t.data_lines()) {
    const auto marker = std::find_if(d.fields.begin(), d.fields.end(), [](std::string_view f) {
      return f == "LO" || f == "AV" || f == "HI";
    });
    if (marker == d.fields.end()) {  // a company line: only the first company is read
      if (seen[0] && seen[1] && seen[2]) break;
      continue;
    }
    const auto row =
        static_cast<std::size_t>(std::find(kRows.begin(), kRows.end(), *marker) - kRows.begin());
    if (seen[row]) t.fail(d.number, "mass_row", *marker, "appears twice");
    seen[row] = true;
    const auto base = static_cast<std::size_t>(marker - d.fields.begin()) + 1;
    static constexpr std::array<std::string_view, 9> kNames{
        "V_cl1", "V_cl2", "M_cl", "V_cr1", "V_cr2", "M_cr", "M_des", "V_des2", "V_des1"};
    std::array<double, 9> v{};
    for (std::size_t i = 0; i < 9; ++i) {
      const std::string name = std::string(kNames[i]) + " (" + std::string(*marker) + ")";
      v[i] = t.number(d, base + i, name);
      Check{t, d}.positive(v[i], base + i, name);
      const bool mach = i == 2 || i == 5 || i == 6;
      if (mach && v[i] >= 100.0) t.fail(d.number, name, d.fields[base + i], "must be Mach x 100");
    }
    ProcedureSpeeds& s = apf.speeds[row];
    s.v_cl1_cas_mps = kt_to_mps(v[0]);
    s.v_cl2_cas_mps = kt_to_mps(v[1]);
    s.m_cl = v[2] / 100.0;
    s.v_cr1_cas_mps = kt_to_mps(v[3]);
    s.v_cr2_cas_mps = kt_to_mps(v[4]);
    s.m_cr = v[5] / 100.0;
    s.m_des = v[6] / 100.0;
    s.v_des2_cas_mps = kt_to_mps(v[7]);
    s.v_des1_cas_mps = kt_to_mps(v[8]);
  }
  for (std::size_t r = 0; r < 3; ++r) {
    if (!seen[r]) {
      t.fail_plain(t.last_line(), "mass_row " + std::string(kRows[r]),
                   "missing: the APF needs the LO, AV and HI rows (truncated file?)");
    }
  }
  apf.modification_date = t.modification_date();
  return apf;
}

void apply_apf(const ApfData& apf, AircraftType& type) {
  type.speeds = apf.speeds;
  type.apf_date = apf.modification_date;
}

GlobalParams parse_gpf(std::string_view text, std::string_view file_name) {
  const BadaText t(text, file_name);
  GlobalParams g;
  for (const DataLine& d : t.data_lines()) {
    const std::string name(t.field(d, 0, "parameter"));
    const std::string_view flight = t.field(d, 1, "flight (" + name + ")");
    const std::string_view phases = t.field(d, 3, "phase (" + name + ")");
    const double v = t.number_from_end(d, 0, name);
    if (flight.find("civ") == std::string_view::npos) continue;  // military values
    const auto has_phase = [&](std::string_view p) {
      std::string_view rest = phases;
      while (!rest.empty()) {
        const auto comma = rest.find(',');
        if (rest.substr(0, comma) == p) return true;
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
      }
      return false;
    };
    const auto positive = [&] {
      if (!(v > 0.0)) t.fail(d.number, name, d.fields.back(), "must be > 0");
    };
    if (name == "acc_long_max") {
      positive();
      g.acc_long_max_mps2 = ft_to_m(v);
    } else if (name == "acc_norm_max") {
      positive();
      g.acc_norm_max_mps2 = ft_to_m(v);
    } else if (name == "ang_bank_nom") {
      positive();
      (has_phase("to") ? g.bank_nom_to_ld_rad : g.bank_nom_other_rad) = deg_to_rad(v);
    } else if (name == "ang_bank_max") {
      positive();
      double& target = has_phase("to")                         ? g.bank_max_to_ld_rad
                       : has_phase("hold") && !has_phase("cr") ? g.bank_max_hold_rad
                                                               : g.bank_max_other_rad;
      target = deg_to_rad(v);
    } else if (name == "C_des_exp") {
      positive();
      g.c_des_exp = v;
    } else if (name == "C_th_to") {
      positive();
      g.c_th_to = v;
    } else if (name == "C_th_cr") {
      positive();
      g.c_tcr = v;
    } else if (name == "H_max_to") {
      g.h_max_to_m = ft_to_m(v);
    } else if (name == "H_max_ic") {
      g.h_max_ic_m = ft_to_m(v);
    } else if (name == "H_max_app") {
      g.h_max_app_m = ft_to_m(v);
    } else if (name == "H_max_ld") {
      g.h_max_ld_m = ft_to_m(v);
    } else if (name == "C_v_min") {
      positive();
      g.c_v_min = v;
    } else if (name == "C_v_min_to") {
      positive();
      g.c_v_min_to = v;
    } else if (starts_with(name, "V_cl_") || starts_with(name, "V_des_") ||
               starts_with(name, "V_hold_")) {
      const auto us = name.rfind('_');
      int n = 0;
      const auto [end, ec] = std::from_chars(name.data() + us + 1, name.data() + name.size(), n);
      const bool cl = starts_with(name, "V_cl_"), des = starts_with(name, "V_des_");
      const int count = cl ? 8 : des ? 7 : 4;
      if (ec != std::errc{} || end != name.data() + name.size() || n < 1 || n > count) {
        t.fail(d.number, "parameter", name, "is not a known speed increment");
      }
      const auto i = static_cast<std::size_t>(n - 1);
      if (cl) {
        g.v_cl_inc_mps[i] = kt_to_mps(v);
      } else if (des) {
        g.v_des_inc_mps[i] = kt_to_mps(v);
      } else if (n == 4) {
        g.m_hold = v;  // above FL340 the holding speed is a Mach number
      } else {
        g.v_hold_cas_mps[i] = kt_to_mps(v);
      }
    } else if (name == "V_taxi") {
      g.v_taxi_cas_mps = kt_to_mps(v);
    } else if (name == "C_red_piston") {
      g.c_red_piston = v;
    } else if (name == "C_red_turbo") {
      g.c_red_turboprop = v;
    } else if (name == "C_red_jet") {
      g.c_red_jet = v;
    }
    // Other parameters (apron, gate and backtrack speeds) are not used by tgf.
  }
  return g;
}

std::vector<SynonymEntry> parse_synonyms(std::string_view text, std::string_view file_name) {
  const BadaText t(text, file_name);
  std::vector<SynonymEntry> out;
  for (const DataLine& d : t.data_lines()) {
    if (d.fields.size() < 4) t.field(d, 4, "FILE");
    const std::string_view flag = d.fields[0];
    if (flag != "*" && flag != "-") t.fail(d.number, "flag", flag, "is not '*' or '-'");
    SynonymEntry e;
    e.line = d.number;
    e.code = std::string(d.fields[1]);
    e.file_code = std::string(d.fields[d.fields.size() - 2]);
    const std::string_view icao = d.fields.back();
    if (icao != "Y" && icao != "N") t.fail(d.number, "ICAO", icao, "is not Y or N");
    e.icao = icao == "Y";
    for (std::size_t i = 2; i + 2 < d.fields.size(); ++i) {
      e.description += (e.description.empty() ? "" : " ") + std::string(d.fields[i]);
    }
    out.push_back(std::move(e));
  }
  return out;
}

TypeCatalog load_bada_directory(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": not a BADA directory");
  std::vector<fs::path> opfs;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && upper(e.path().extension().string()) == ".OPF") {
      opfs.push_back(e.path());
    }
  }
  std::sort(opfs.begin(), opfs.end());
  if (opfs.empty()) throw Error(dir.string() + ": holds no BADA OPF file");

  std::vector<AircraftType> types;
  std::map<std::string, std::size_t> by_code;  // upper-case BADA code -> types index
  for (const auto& opf : opfs) {
    AircraftType a = parse_opf(read_file(opf), opf.filename().string());
    const fs::path apf = sibling(dir, opf.stem().string(), ".APF");
    if (apf.empty()) {
      throw Error(opf.string() + ": no matching APF file " + opf.stem().string() + ".APF");
    }
    apply_apf(parse_apf(read_file(apf), apf.filename().string()), a);
    a.source = opf.filename().string() + " + " + apf.filename().string();
    if (!by_code.emplace(upper(a.code), types.size()).second) {
      throw Error(opf.string() + ": field type_code: '" + a.code + "' is defined twice");
    }
    types.push_back(std::move(a));
  }

  // SYNONYM.NEW is what maps ICAO designators to the models: without it (or with no entry)
  // BADA would load and never be flown, so both are refused.
  const fs::path syn = sibling(dir, "SYNONYM", ".NEW");
  if (syn.empty()) throw Error(dir.string() + ": holds no SYNONYM.NEW file");
  {
    const std::string file = syn.filename().string();
    const auto entries = parse_synonyms(read_file(syn), file);
    if (entries.empty()) throw Error(syn.string() + ": no synonym line (CD ...)");
    std::map<std::string, std::pair<std::string, int>> seen;  // synonym -> model, line
    for (const auto& e : entries) {
      const auto where = file + ":" + std::to_string(e.line) + ": field ";
      const auto target = by_code.find(upper(e.file_code));
      if (target == by_code.end()) {
        throw Error(where + "FILE: '" + e.file_code + "' is not a model of " + dir.string());
      }
      const std::string key = upper(e.code);
      if (by_code.count(key) && by_code.at(key) != target->second) {
        throw Error(where + "CODE: '" + e.code + "' is the code of another model");
      }
      if (const auto it = seen.find(key); it != seen.end()) {
        throw Error(where + "CODE: '" + excerpt(e.code) + "' is listed twice (first at line " +
                    std::to_string(it->second.second) + ", for " + it->second.first + ")");
      }
      seen.emplace(key, std::make_pair(target->first, e.line));
      if (key != upper(types[target->second].code)) {
        types[target->second].synonyms.push_back(e.code);
      }
    }
  }

  TypeCatalog catalog;
  for (auto& a : types) catalog.add(std::move(a));
  return catalog;
}

GlobalParams load_bada_globals(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw Error(dir.string() + ": not a BADA directory");
  const auto gpf = sibling(dir, "BADA", ".GPF");
  if (gpf.empty()) throw Error(dir.string() + ": holds no BADA.GPF file");
  return parse_gpf(read_file(gpf), gpf.filename().string());
}

}  // namespace tgf::perf
