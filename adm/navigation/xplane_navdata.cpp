#include "adm/navigation/xplane_navdata.h"

#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/units.h"

namespace tgf::nav {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  if (sep == ' ') {
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      const std::size_t b = i;
      while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
      if (i > b) out.push_back(s.substr(b, i - b));
    }
    return out;
  }
  std::size_t b = 0;
  while (true) {
    const std::size_t e = s.find(sep, b);
    out.push_back(trim(s.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b)));
    if (e == std::string_view::npos) break;
    b = e + 1;
  }
  return out;
}

// Calls f(line_no, line) for every line (LF or CRLF), trimmed.
template <class F>
void each_line(std::string_view text, F&& f) {
  int n = 0;
  while (!text.empty()) {
    ++n;
    const std::size_t e = text.find('\n');
    f(n, trim(text.substr(0, e)));
    if (e == std::string_view::npos) break;
    text.remove_prefix(e + 1);
  }
}

struct Where {
  std::string_view source;
  int line;
};

double number(std::string_view s, std::string_view what, const Where& w) {
  double v = 0.0;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v))
    throw Error(std::string(w.source) + ":" + std::to_string(w.line) + ": " + std::string(what) +
                " '" + std::string(s) + "' is not a number");
  return v;
}

LatLon position(std::string_view lat, std::string_view lon, const Where& w) {
  const double la = number(lat, "latitude", w), lo = number(lon, "longitude", w);
  if (std::abs(la) > 90.0 || std::abs(lo) > 180.0)
    throw Error(std::string(w.source) + ":" + std::to_string(w.line) + ": position (" +
                std::string(lat) + ", " + std::string(lon) + ") is outside [-90, 90] x [-180, 180]");
  return {units::deg_to_rad(la), units::wrap_pi(units::deg_to_rad(lo))};
}

bool is_digits(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

TextNavCounts merge(NavDatabase& db, const NavDatabase& parsed) {
  TextNavCounts c;
  for (const auto& [id, f] : parsed.fixes()) (db.add_fix(f) ? c.added : c.duplicates)++;
  for (const auto& [id, a] : parsed.airports()) (db.add_airport(a) ? c.added : c.duplicates)++;
  return c;
}

}  // namespace

TextNavCounts read_xplane_nav(std::string_view text, std::string_view source, NavDatabase& db) {
  // Parsed whole before anything is merged: a bad line changes nothing.
  std::map<std::string, Navaid, std::less<>> parsed;
  std::size_t duplicates = 0;
  each_line(text, [&](int n, std::string_view line) {
    if (line.empty() || line.front() == '#') return;
    const std::vector<std::string_view> f = split(line, ' ');
    if (!is_digits(f[0]) || f[0].size() > 2) return;  // BlueSky's types are below 20
    const int type = std::stoi(std::string(f[0]));
    if (type != 2 && type != 3 && type != 12 && type != 13) return;  // BlueSky's four kinds
    const Where w{source, n};
    if (f.size() < 8)
      throw Error(std::string(source) + ":" + std::to_string(n) + ": a type " + std::string(f[0]) +
                  " line needs 8 fields (type lat lon elev freq range var id), found " +
                  std::to_string(f.size()));
    Navaid a;
    a.id = std::string(f[7]);
    a.pos = position(f[1], f[2], w);
    a.elev_m = units::ft_to_m(number(f[3], "elevation", w));
    const double freq = number(f[4], "frequency", w);
    a.freq_mhz = type == 2 ? freq : freq / 100.0;  // NDB kHz as written; VOR/DME in 10 kHz
    const std::size_t at = line.find(f[7], static_cast<std::size_t>(f[7].data() - line.data()));
    a.name = std::string(trim(line.substr(at + f[7].size())));
    const bool vortac = a.name.find("VORTAC") != std::string::npos;
    const bool vordme = a.name.find("VOR-DME") != std::string::npos ||
                        a.name.find("VOR/DME") != std::string::npos;
    if (type == 2) {
      a.type = NavaidType::ndb;
      a.mag_var_rad = units::deg_to_rad(number(f[6], "variation", w));
    } else if (type == 3) {
      a.type = vortac ? NavaidType::vortac : vordme ? NavaidType::vor_dme : NavaidType::vor;
      a.mag_var_rad = units::deg_to_rad(number(f[6], "variation", w));
    } else {
      a.type = type == 13 ? NavaidType::vortac : NavaidType::dme;
    }
    if (const auto it = parsed.find(a.id); it != parsed.end()) {
      Navaid& old = it->second;
      // The DME of a VOR is its own line: one VOR/DME (VORTAC with a TACAN) when they stand
      // together (within 1 km [PROPOSED]: X-Plane gives co-located parts the same position).
      const bool together = geodesic_inverse(old.pos, a.pos).s_m < 1000.0;
      if (together && old.type == NavaidType::vor && type >= 12) {
        old.type = type == 13 ? NavaidType::vortac : NavaidType::vor_dme;
      } else if (!together && old.type == NavaidType::ndb && type == 3) {
        old = std::move(a);  // a VOR wins over an NDB of its id: the likelier route point
        ++duplicates;
      } else if (!together) {
        ++duplicates;
      }
      return;
    }
    const std::string id = a.id;
    parsed.emplace(id, std::move(a));
  });
  TextNavCounts c;
  for (const auto& [id, a] : parsed) (db.add_navaid(a) ? c.added : c.duplicates)++;
  c.duplicates += duplicates;
  return c;
}

TextNavCounts read_xplane_fix(std::string_view text, std::string_view source, NavDatabase& db) {
  NavDatabase parsed;
  std::size_t duplicates = 0;
  each_line(text, [&](int n, std::string_view line) {
    if (line.size() < 3 || line.front() == '#') return;
    // BlueSky's test for a data line: "52.1..." or "-45.1...".
    if (!((line[0] == '-' && line.size() > 3 && line[3] == '.') || line[2] == '.')) return;
    const std::vector<std::string_view> f = split(line, ' ');
    if (f.size() < 3)
      throw Error(std::string(source) + ":" + std::to_string(n) +
                  ": a fix line needs 3 fields (lat lon id), found " + std::to_string(f.size()));
    Fix x{std::string(f[2]), position(f[0], f[1], Where{source, n}), std::string(source)};
    if (!parsed.add_fix(std::move(x))) ++duplicates;
  });
  TextNavCounts c = merge(db, parsed);
  c.duplicates += duplicates;
  return c;
}

TextNavCounts read_bluesky_airports(std::string_view text, std::string_view source,
                                    NavDatabase& db) {
  NavDatabase parsed;
  std::size_t duplicates = 0;
  each_line(text, [&](int n, std::string_view line) {
    if (line.empty() || line.front() == '#') return;
    const std::vector<std::string_view> f = split(line, ',');
    if (f.size() < 5)
      throw Error(std::string(source) + ":" + std::to_string(n) +
                  ": an airport line needs at least 5 comma-separated fields (id, name, lat, "
                  "lon, type), found " + std::to_string(f.size()));
    if (f[0].empty() || f[4] == "Closed") return;  // as BlueSky
    const Where w{source, n};
    Airport a;
    a.id = std::string(f[0]);
    a.name = std::string(f[1]);
    a.ref = position(f[2], f[3], w);
    if (f.size() > 7 && !f[7].empty()) a.elev_m = units::ft_to_m(number(f[7], "elevation", w));
    if (!parsed.add_airport(std::move(a))) ++duplicates;
  });
  TextNavCounts c = merge(db, parsed);
  c.duplicates += duplicates;
  return c;
}

TextNavCounts read_xplane_apt(std::string_view text, std::string_view source, NavDatabase& db) {
  struct End {
    std::string id;
    LatLon threshold;
    double course_rad, length_m;
  };
  struct Apt {
    std::string id, name;
    double elev_m = 0.0;
    std::vector<End> ends;
    LatLon first_mid;
  };
  std::vector<Apt> apts;
  each_line(text, [&](int n, std::string_view line) {
    const std::vector<std::string_view> f = split(line, ' ');
    if (f.empty()) return;
    const Where w{source, n};
    if (f[0] == "1") {  // land airport header: 1 elev_ft deprecated deprecated ICAO name...
      if (f.size() < 5)
        throw Error(std::string(source) + ":" + std::to_string(n) +
                    ": an airport row (1) needs 5 fields (1 elev ? ? ICAO), found " +
                    std::to_string(f.size()));
      Apt a;
      a.id = std::string(f[4]);
      a.elev_m = units::ft_to_m(number(f[1], "elevation", w));
      const std::size_t at = line.find(f[4], static_cast<std::size_t>(f[4].data() - line.data()));
      a.name = std::string(trim(line.substr(at + f[4].size())));
      apts.push_back(std::move(a));
      return;
    }
    if (f[0] != "100" || apts.empty()) return;
    if (f.size() < 21)
      throw Error(std::string(source) + ":" + std::to_string(n) +
                  ": a runway row (100) needs 21 fields, found " + std::to_string(f.size()));
    if (number(f[2], "surface", w) > 2.0) return;  // asphalt and concrete only, as BlueSky
    const LatLon e0 = position(f[9], f[10], w), e1 = position(f[18], f[19], w);
    const double d0 = number(f[11], "displaced threshold", w);
    const double d1 = number(f[20], "displaced threshold", w);
    const Line l01 = geodesic_inverse(e0, e1), l10 = geodesic_inverse(e1, e0);
    Apt& a = apts.back();
    if (a.ends.empty()) a.first_mid = geodesic_direct(e0, l01.azi_rad, l01.s_m / 2.0);
    a.ends.push_back({std::string(f[8]), geodesic_direct(e0, l01.azi_rad, d0), l01.azi_rad,
                      l01.s_m - d0});
    a.ends.push_back({std::string(f[17]), geodesic_direct(e1, l10.azi_rad, d1), l10.azi_rad,
                      l10.s_m - d1});
  });
  TextNavCounts c;
  for (Apt& a : apts) {
    if (a.ends.empty()) continue;
    if (!db.airport(a.id)) {
      Airport x;
      x.id = a.id;
      x.name = a.name;
      x.ref = a.first_mid;
      x.elev_m = a.elev_m;
      db.add_airport(std::move(x));
    }
    for (End& e : a.ends) {
      Runway r;
      r.id = e.id;
      r.threshold = e.threshold;
      r.elev_m = a.elev_m;  // apt.dat gives the field elevation, not the threshold's
      r.true_course_rad = e.course_rad;
      r.length_m = e.length_m;
      (db.add_runway(a.id, std::move(r)) ? c.added : c.duplicates)++;
    }
  }
  return c;
}

}  // namespace tgf::nav
