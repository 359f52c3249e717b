#include "server/shared_clock.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace tgf::server {
namespace {

// Days from 1970-01-01 to a proleptic Gregorian date (H. Hinnant, "chrono-Compatible Low-Level
// Date Algorithms", days_from_civil): no time zone, no locale, unlike mktime/timegm.
long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

bool digits(std::string_view s, std::size_t at, std::size_t n, unsigned& v) {
  if (at + n > s.size()) return false;
  const auto r = std::from_chars(s.data() + at, s.data() + at + n, v);
  return r.ec == std::errc() && r.ptr == s.data() + at + n;
}

bool parse_fraction(std::string_view s, double& out) {
  if (s.empty()) return true;
  if (s.front() != '.' || s.size() < 2 || s.size() > 10) return false;
  unsigned v = 0;
  if (!digits(s, 1, s.size() - 1, v)) return false;
  out = v / std::pow(10.0, static_cast<double>(s.size() - 1));
  return true;
}

}  // namespace

bool parse_start_at(std::string_view text, std::chrono::system_clock::time_point& out,
                    std::string& why) {
  using namespace std::chrono;
  why = "'" + std::string(text) +
        "' is not a UTC time (2026-12-12T14:00:00Z, optionally .fff before the Z) or Unix "
        "seconds";
  double seconds = 0.0;
  if (!text.empty() && text.find('T') == std::string_view::npos) {  // Unix seconds
    const auto dot = text.find('.');
    unsigned long long whole = 0;
    const std::string_view w = text.substr(0, dot);
    const auto r = std::from_chars(w.data(), w.data() + w.size(), whole);
    double frac = 0.0;
    if (w.empty() || r.ec != std::errc() || r.ptr != w.data() + w.size() ||
        (dot != std::string_view::npos && !parse_fraction(text.substr(dot), frac)))
      return false;
    seconds = static_cast<double>(whole) + frac;
  } else {  // YYYY-MM-DDTHH:MM:SS[.fff]Z
    unsigned y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0;
    if (text.size() < 20 || text.back() != 'Z' || !digits(text, 0, 4, y) || text[4] != '-' ||
        !digits(text, 5, 2, mo) || text[7] != '-' || !digits(text, 8, 2, d) || text[10] != 'T' ||
        !digits(text, 11, 2, h) || text[13] != ':' || !digits(text, 14, 2, mi) ||
        text[16] != ':' || !digits(text, 17, 2, s))
      return false;
    double frac = 0.0;
    if (!parse_fraction(text.substr(19, text.size() - 20), frac)) return false;
    static constexpr unsigned kDays[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    if (mo < 1 || mo > 12 || d < 1 || d > kDays[mo - 1] || (mo == 2 && d == 29 && !leap) ||
        h > 23 || mi > 59 || s > 59 || y < 1970)
      return false;
    seconds = static_cast<double>(days_from_civil(y, mo, d)) * 86400.0 + h * 3600.0 +
              mi * 60.0 + s + frac;
  }
  if (seconds > 4102444800.0) return false;  // after 2100: a typo, not an exercise
  out = system_clock::time_point(
      duration_cast<system_clock::duration>(duration<double>(seconds)));
  why.clear();
  return true;
}

std::string utc_text(std::chrono::system_clock::time_point t) {
  using namespace std::chrono;
  const auto ms = duration_cast<milliseconds>(t.time_since_epoch()).count();
  const std::time_t secs = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char b[96];  // room for any int fields: -Wformat-truncation
  std::snprintf(b, sizeof b, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<int>(ms % 1000));
  return b;
}

}  // namespace tgf::server
