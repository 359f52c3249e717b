#include "adm/guidance/localizer.h"

#include <cmath>
#include <numbers>

#include "adm/navigation/nav_database.h"

namespace tgf::guidance {

Localizer::Polar Localizer::polar(const nav::LatLon& p) const noexcept {
  const nav::Line l = nav::rhumb_inverse(antenna, p);
  // An inbound aircraft is on the reciprocal side of the antenna.
  const double off = std::abs(units::wrap_pi(l.azi_rad - (course_rad + std::numbers::pi)));
  return {off, l.s_m};
}

bool Localizer::in_coverage(const nav::LatLon& p, const LocalizerCoverage& c) const noexcept {
  const Polar q = polar(p);
  return (q.range_m <= c.wide_range_m && q.off_course_rad <= c.wide_half_angle_rad) ||
         (q.range_m <= c.narrow_range_m && q.off_course_rad <= c.narrow_half_angle_rad);
}

Leg Localizer::leg() const {
  Leg l;
  l.type = LegType::CF;
  l.fix.id = key;
  l.fix.pos = threshold;
  l.fix.fly_over = true;
  l.course_rad = course_rad;
  return l;
}

Localizer make_localizer(std::string key, const nav::LatLon& threshold, double course_rad,
                         double length_m, double elev_m) {
  Localizer loc;
  loc.key = std::move(key);
  loc.threshold = threshold;
  loc.course_rad = units::wrap_2pi(course_rad);
  loc.length_m = std::max(0.0, length_m);
  loc.elev_m = elev_m;
  loc.antenna = nav::rhumb_direct(threshold, loc.course_rad, loc.length_m);
  return loc;
}

std::optional<Localizer> find_localizer(const nav::NavDatabase& db, std::string_view id) {
  const auto slash = id.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const nav::Airport* a = db.airport(id.substr(0, slash));
  if (!a) return std::nullopt;
  const nav::Runway* r = a->runway(id.substr(slash + 1));
  if (!r) return std::nullopt;
  Localizer loc =
      make_localizer(std::string(id), r->threshold, r->true_course_rad, r->length_m, r->elev_m);
  loc.gs_angle_rad = r->gs_angle_rad;
  loc.tch_m = r->tch_m;
  loc.ils = r->ils;
  return loc;
}

Route end_on_localizer(const Route& r, const Localizer& loc) {
  if (r.empty() || r.legs().back().fix.id != loc.key) return r;
  Route out;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) out.append(r[i]);
  Leg l = loc.leg();
  l.fix.constraints = r.legs().back().fix.constraints;
  out.append(std::move(l));
  return out;
}

}  // namespace tgf::guidance
