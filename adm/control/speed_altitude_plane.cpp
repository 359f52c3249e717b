// Region classification and per-region tables.  Seed 5.2.1, Table 5.1.
#include "adm/control/speed_altitude_plane.h"

namespace tgf::control {

const char* region_name(Region r) {
  switch (r) {
    case Region::none:
      return "none";
    case Region::climb_accelerate:
      return "1 climbing & accelerating";
    case Region::level_accelerate:
      return "2 level acceleration";
    case Region::steady_descent:
      return "3 steady descent";
    case Region::descend_decelerate:
      return "4 descending & decelerating";
    case Region::level_decelerate:
      return "5 level deceleration";
    case Region::steady_climb:
      return "6 steady climb";
    case Region::level:
      return "7 steady level flight";
    case Region::descend_accelerate:
      return "25 descending & accelerating";
    case Region::climb_decelerate:
      return "55 climbing & decelerating";
    case Region::takeoff_run:
      return "12 take-off ground run";
    case Region::rotation:
      return "13 rotation";
    case Region::liftoff:
      return "14 lift-off";
    case Region::approach:
      return "9 approach";
    case Region::flare:
      return "10 landing flare";
    case Region::landing_run:
      return "11 landing ground run";
    case Region::cvs_dual:
      return "CVS dual control";
    case Region::cvs_max:
      return "CVS max thrust";
    case Region::cvs_idle:
      return "CVS idle thrust";
  }
  return "?";
}

ControlLaw law_of(Region r) {
  switch (r) {
    case Region::level:
    case Region::cvs_dual:
    case Region::none:
    case Region::approach:
    case Region::flare:
      return ControlLaw::dual;
    case Region::steady_descent:
    case Region::steady_climb:
    case Region::liftoff:
      return ControlLaw::speed_only;
    default:
      return ControlLaw::altitude_rate;
  }
}

Throttle throttle_of(Region r, bool region55_full) {
  switch (r) {
    case Region::level:
    case Region::cvs_dual:
    case Region::none:
    case Region::approach:
    case Region::flare:
      return Throttle::feedback;
    case Region::climb_accelerate:
    case Region::level_accelerate:
    case Region::steady_climb:
    case Region::cvs_max:
    case Region::takeoff_run:
    case Region::rotation:
    case Region::liftoff:
      return Throttle::full;
    case Region::climb_decelerate:
      return region55_full ? Throttle::full : Throttle::idle;
    default:
      return Throttle::idle;  // 3, 4, 5, 25, idle CVS
  }
}

bool uses_speed_ramp(Region r) {
  return r == Region::steady_descent || r == Region::steady_climb || r == Region::level ||
         r == Region::cvs_dual;
}

bool uses_kh_capture(Region r) {
  return r == Region::level || r == Region::level_accelerate || r == Region::level_decelerate;
}

PlaneBooleans plane_booleans(double e3_m, double e_speed, const PlaneScale& s) {
  PlaneBooleans b;
  b.low = e3_m > plane::kAltError_m;
  b.high = e3_m < -plane::kAltError_m;
  b.slow = e_speed > s.sp_error;
  b.fast = e_speed < -s.sp_error;
  b.low_energy = e3_m > -s.slope * e_speed;  // below the constant-energy diagonal
  return b;
}

Region classify_region(const PlaneBooleans& b) {
  if (!b.low && !b.high && !b.slow && !b.fast) return Region::level;
  if (b.low && b.slow) return Region::climb_accelerate;
  if (b.high && b.fast) return Region::descend_decelerate;
  if (b.slow && b.low_energy) return b.high ? Region::descend_accelerate : Region::level_accelerate;
  if (b.fast && !b.low_energy) return b.low ? Region::climb_decelerate : Region::level_decelerate;
  if (b.low) return Region::steady_climb;
  return Region::steady_descent;
}

}  // namespace tgf::control
