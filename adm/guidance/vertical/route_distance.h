#pragma once
/// The distance remaining to the runway threshold along a filed route that ends on the
/// runway's localizer: the active leg's distance to go, the legs after it (the last from the
/// route's last fix to the threshold), shortened by the fly-by turns between them.
///                                                                       Seed 10.7 (eq. 10.7).
///
/// Course changes: at each fly-by terminator, the course the leg arrives on against the course
/// the next leg leaves on (TF/DF geodesic, CF its course, RF the tangent); a fly-over fix adds no
/// saving [PROPOSED: 10.7 sums fly-by turns; a fly-over turn is flown past the fix]. Units SI,
/// courses true. Allocation-free. Proven by tests/adm/route_distance_test.cpp.

#include "adm/guidance/lateral/guidance_params.h"
#include "adm/guidance/lateral/route.h"

namespace tgf::vertical {

/// (10.7) from the aircraft at `from` on leg `active_leg` (its terminator to_go_m ahead) to the
/// route's last terminator; turn_radius_m = r_t (approach_energy.h turn_radius_m); turns
/// sharper than flyover_cutoff_rad are flown over the fix (no saving). Never less than the
/// geodesic from `from` to the last terminator. NaN when active_leg is not a leg of the route.
double route_distance_to_threshold_m(const guidance::Route& route, int active_leg,
                                     double to_go_m, const nav::LatLon& from,
                                     double turn_radius_m,
                                     double flyover_cutoff_rad = guidance::GuidanceParams{}.flyover_cutoff_rad);

}  // namespace tgf::vertical
