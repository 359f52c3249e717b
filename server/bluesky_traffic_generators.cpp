#include "server/bluesky_traffic_generators.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include <fmt/format.h>

#include "core/units.h"

namespace tgf::server {

namespace {

using units::mps_to_kt;

// synthetic.py's metres per degree of latitude (and of longitude: BlueSky's flat geometry).
constexpr double kMPerDeg = 111319.0;
// BlueSky's protected-zone radius, settings.asas_pzr = 5 nm (asas/detection.py): the spacing
// of the WALL, MATRIX and FLOOR formations.
constexpr double kRpz_m = 5.0 * units::kNm_m;
// [PROPOSED] MCRE's count is bounded so that a typo cannot stall the reader; the simulation's
// own capacity (--max-aircraft) refuses what is beyond it.
constexpr int kMaxMcre = 100000;

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return u;
}

std::vector<std::string> words_of(std::string_view s) {
  std::vector<std::string> out;
  std::string w;
  for (const char c : s) {
    if (c == ' ' || c == '\t' || c == ',') {
      if (!w.empty()) out.push_back(std::move(w));
      w.clear();
    } else {
      w += c;
    }
  }
  if (!w.empty()) out.push_back(std::move(w));
  return out;
}

bool count_arg(const std::vector<std::string>& w, std::size_t i, int& n) {
  if (i >= w.size()) return false;
  char* end = nullptr;
  const long v = std::strtol(w[i].c_str(), &end, 10);
  if (end != w[i].c_str() + w[i].size() || v < 1 || v > kMaxMcre) return false;
  n = static_cast<int>(v);
  return true;
}

double wrap_heading(double deg) { return std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0); }

// A CRE line of BlueSky's (kt CAS, ft, deg true); speeds given to cre() in m/s (synthetic.py).
std::string cre(std::string_view acid, std::string_view type, double lat, double lon,
                double hdg_deg, double alt_ft, double spd_mps) {
  return fmt::format("CRE {},{},{:.6f},{:.6f},{:.2f},{:.0f},{:.2f}", acid, type, lat, lon,
                     wrap_heading(hdg_deg), alt_ft, mps_to_kt(spd_mps));
}

void syn(const std::vector<std::string>& w, ScenarioRandom& random, GeneratedTraffic& g) {
  const std::string form = w.size() > 1 ? upper(w[1]) : "";
  int n = 0;
  const double hseplat = kRpz_m / kMPerDeg;
  g.reset = true;
  if (form == "SIMPLE") {
    g.commands.push_back(cre("OWNSHIP", "GENERIC", -0.5, 0.0, 0.0, 5000.0, 200.0));
    g.commands.push_back(cre("INTRUDER", "GENERIC", 0.0, 0.5, 270.0, 5000.0, 200.0));
  } else if (form == "SIMPLED") {
    const double ds = 0.92 + 0.16 * random.uniform(), dd = 0.92 + 0.16 * random.uniform();
    g.commands.push_back(cre("OWNSHIP", "GENERIC", -0.5 * dd, 0.0, 0.0, 20000.0, 200.0 * ds));
    g.commands.push_back(cre("INTRUDER", "GENERIC", 0.0, 0.5 / dd, 270.0, 20000.0, 200.0 / ds));
  } else if (form == "SUPER" && count_arg(w, 2, n)) {
    for (int i = 0; i < n; ++i) {
      const double angle = 2.0 * std::numbers::pi / n * i;
      g.commands.push_back(cre(fmt::format("SUP{}", i), "SUPER", -0.5 * std::cos(angle),
                               0.5 * std::sin(angle), 360.0 - 360.0 / n * i, 20000.0, 200.0));
    }
  } else if (form == "WALL") {
    g.commands.push_back(cre("OWNSHIP", "WALL", 0.0, -0.6, 90.0, 20000.0, 200.0));
    for (int i = 0; i < 20; ++i)
      g.commands.push_back(cre(fmt::format("OTHER{}", i), "WALL", (i - 10) * hseplat * 1.1, 0.6,
                               270.0, 20000.0, 200.0));
    g.notes.push_back("WALL: the 20-aircraft wall of BlueSky's documentation (its code stops "
                      "after the first, a misplaced return)");
  } else if (form == "MATRIX" && count_arg(w, 2, n)) {
    const double sep = hseplat * 1.1, vel = 200.0, extra = vel * 1.1 * 5.0 * 60.0 / kMPerDeg;
    const double edge = sep * (n - 1.0) / 2.0 + extra;
    for (int i = 0; i < n; ++i) {
      const double off = (i - (n - 1.0) / 2.0) * sep;
      g.commands.push_back(cre(fmt::format("NORTH{}", i), "MATRIX", edge, off, 180.0, 20000.0, vel));
      g.commands.push_back(cre(fmt::format("SOUTH{}", i), "MATRIX", -edge, off, 0.0, 20000.0, vel));
      g.commands.push_back(cre(fmt::format("EAST{}", i), "MATRIX", off, edge, 270.0, 20000.0, vel));
      g.commands.push_back(cre(fmt::format("WEST{}", i), "MATRIX", off, -edge, 90.0, 20000.0, vel));
    }
  } else if (form == "FLOOR") {
    const double sep = hseplat * 1.1;
    g.commands.push_back(cre("OWNSHIP", "FLOOR", -1.0, 0.0, 90.0, 23000.0, 200.0));
    // BlueSky selects 20000 - 3000 (its ft figures, stored as metres) at 10 m/s down.
    g.commands.push_back(
        fmt::format("ALT OWNSHIP,17000,{:.0f}", units::mps_to_fpm(10.0)));
    for (int i = 0; i < 20; ++i)
      g.commands.push_back(
          cre(fmt::format("OTH{}", i), "FLOOR", -1.0, (i - 10) * sep, 90.0, 20000.0, 200.0));
    g.notes.push_back("FLOOR: OWNSHIP descends to 17000 ft (BlueSky's code selects 17000 m, "
                      "its 17000 ft figure stored as metres)");
  } else if (form == "TAKEOVER" && count_arg(w, 2, n)) {
    for (int v = 50; v <= 50 * n; v += 50)
      g.commands.push_back(cre(fmt::format("OT{}", v), "OT", 0.0, -v * 5.0 * 60.0 / kMPerDeg,
                               90.0, 20000.0, v));
  } else {
    g.reset = false;
    g.error = form.empty() ? "SYN without a form (BlueSky lists its forms)"
              : (form == "SUPER" || form == "MATRIX" || form == "TAKEOVER")
                  ? fmt::format("SYN {} needs a count of aircraft (1 to {})", form, kMaxMcre)
                  : fmt::format("SYN {} is not mapped (tgf maps SIMPLE, SIMPLED, SUPER, WALL, "
                                "MATRIX, FLOOR, TAKEOVER)",
                                form);
  }
}

void mcre(const std::vector<std::string>& w, ScenarioRandom& random, GeneratedTraffic& g) {
  int n = 0;
  if (!count_arg(w, 1, n)) {
    g.error = fmt::format("MCRE needs a count of aircraft (1 to {})", kMaxMcre);
    return;
  }
  auto given = [&](std::size_t i) { return i < w.size() && w[i] != "*" ? w[i] : std::string(); };
  std::string type = upper(given(2));
  if (type.empty()) type = "B744";  // traffic.py mcre(): actype="B744"
  const std::string alt = given(3), spd = given(4);
  if (!given(5).empty())
    g.notes.push_back(fmt::format("MCRE destination {} not used (BlueSky's mcre() ignores it)",
                                  w[5]));
  // traffic.py: the letters once per call; then per aircraft lat, lon, heading, alt, speed.
  const char a = static_cast<char>('A' + random.integer(0, 26));
  const char b = static_cast<char>('A' + random.integer(0, 26));
  for (int i = 0; i < n; ++i) {
    const double lat = -1.0 + 2.0 * random.uniform(), lon = -1.0 + 2.0 * random.uniform();
    const int hdg = random.integer(1, 360);
    const int alt_ft = random.integer(2000, 39000), spd_kt = random.integer(250, 450);
    g.commands.push_back(fmt::format("CRE {}{}{:05d},{},{:.6f},{:.6f},{},{},{}", a, b, i, type, lat,
                                     lon, hdg, alt.empty() ? std::to_string(alt_ft) : alt,
                                     spd.empty() ? std::to_string(spd_kt) : spd));
  }
}

}  // namespace

double ScenarioRandom::uniform() {
  // splitmix64 of (seed, draw): the same numbers on every platform and library.
  std::uint64_t z = seed_ + 0x9E3779B97F4A7C15ull * ++draws_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

int ScenarioRandom::integer(int lo, int hi) {
  const int n = hi - lo;
  return lo + std::min(n - 1, static_cast<int>(uniform() * n));
}

GeneratedTraffic generate_bluesky_traffic(std::string_view command, ScenarioRandom& random) {
  GeneratedTraffic g;
  const std::vector<std::string> w = words_of(command);
  if (w.empty()) return g;
  const std::string verb = upper(w[0]);
  if (verb == "SYN" || verb == "SYNTHETIC") {
    g.handled = true;
    g.verb = "SYN";
    syn(w, random, g);
  } else if (verb == "MCRE") {
    g.handled = true;
    g.verb = "MCRE";
    mcre(w, random, g);
  }
  return g;
}

}  // namespace tgf::server
