#include "server/commands/vertical_report.h"

#include <cmath>
#include <cstdio>

#include "core/units.h"

namespace tgf::server::commands {
namespace {
using namespace units;

std::string fix_name(const Flight& f, std::uint32_t leg) {
  const auto& r = f.guidance.manager().route();
  return leg < r.size() ? r[leg].fix.id : std::string("?");
}

std::string altitude_text(const vertical::AltitudeRestriction& a) {
  char b[64];
  switch (a.kind) {
    case vertical::AltitudeKind::none:
      return {};
    case vertical::AltitudeKind::at:
      std::snprintf(b, sizeof b, "at %.0f ft", m_to_ft(a.lo_m));
      break;
    case vertical::AltitudeKind::at_or_above:
      std::snprintf(b, sizeof b, "at or above %.0f ft", m_to_ft(a.lo_m));
      break;
    case vertical::AltitudeKind::at_or_below:
      std::snprintf(b, sizeof b, "at or below %.0f ft", m_to_ft(a.hi_m));
      break;
    case vertical::AltitudeKind::window:
      std::snprintf(b, sizeof b, "between %.0f and %.0f ft", m_to_ft(a.lo_m), m_to_ft(a.hi_m));
      break;
  }
  return b;
}

std::string restriction_text(const vertical::Restriction& r) {
  std::string s = altitude_text(r.altitude);
  char b[32] = "";
  if (r.speed.kind == vertical::SpeedKind::cas)
    std::snprintf(b, sizeof b, "%.0f kt", mps_to_kt(r.speed.value));
  else if (r.speed.kind == vertical::SpeedKind::mach)
    std::snprintf(b, sizeof b, "M%.2f", r.speed.value);
  if (*b) s += (s.empty() ? "" : " ") + std::string(b);
  return s;
}

const vertical::PlannedFix* miss_fix(const vertical::VerticalGuidance& v) {
  const int i = v.target().miss_index;
  return v.target().active && i >= 0 && i < v.fix_count() ? &v.fix(i) : nullptr;
}
}  // namespace

std::string restriction_miss_text(const Flight& f) {
  const auto* m = miss_fix(f.vertical);
  if (!m) return {};
  const double miss_ft = m_to_ft(f.vertical.target().miss_m);
  char b[64];
  std::snprintf(b, sizeof b, " by %.0f ft (%s it)", std::abs(miss_ft),
                miss_ft > 0 ? "above" : "below");
  return "will miss " + fix_name(f, m->id) + " " + altitude_text(m->restriction.altitude) + b;
}

std::string vertical_status_text(const Flight& f) {
  const auto& v = f.vertical;
  const auto& t = v.target();
  if (!t.active || v.fix_count() == 0) return {};
  const vertical::PlannedFix& next = v.fix(0);
  std::string s = std::string(" vnav ") + vertical::to_string(t.phase) + " restr " +
                  fix_name(f, next.id) + " " + restriction_text(next.restriction);
  char b[96];
  std::snprintf(b, sizeof b, " in %.1f nm", m_to_nm(next.distance_m));
  s += b;
  if (t.phase == vertical::VerticalPhase::level_to_tod ||
      t.phase == vertical::VerticalPhase::descent_path) {
    if (t.tod_distance_m > 0)
      std::snprintf(b, sizeof b, " tod %.1f nm", m_to_nm(t.tod_distance_m));
    else
      std::snprintf(b, sizeof b, " tod passed");
    s += b;
  }
  const std::string miss = restriction_miss_text(f);
  if (!miss.empty()) s += " " + miss;
  return s;
}

nlohmann::json vertical_status_json(const Flight& f) {
  const auto& v = f.vertical;
  const auto& t = v.target();
  nlohmann::json j = nlohmann::json::object();
  if (!t.active || v.fix_count() == 0) return j;
  const vertical::PlannedFix& next = v.fix(0);
  j["vnav_phase"] = vertical::to_string(t.phase);
  j["restriction_fix"] = fix_name(f, next.id);
  j["restriction"] = restriction_text(next.restriction);
  j["restriction_nm"] = m_to_nm(next.distance_m);
  if (t.phase == vertical::VerticalPhase::level_to_tod ||
      t.phase == vertical::VerticalPhase::descent_path)
    j["tod_nm"] = m_to_nm(t.tod_distance_m);
  if (const auto* m = miss_fix(v)) {
    j["miss_fix"] = fix_name(f, m->id);
    j["miss_ft"] = m_to_ft(t.miss_m);
  }
  return j;
}

}  // namespace tgf::server::commands
