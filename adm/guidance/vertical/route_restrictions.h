#pragma once
/// The crossing planner's input from a route: the restricted fixes ahead of the active leg and
/// their along-track distances (the active leg's distance to go plus the lengths of the legs
/// after it), and the route's parsed constraints as vertical restrictions.     Seed 8.1, 10.3.
///
/// Leg lengths: geodesic between terminators (an RF leg by its arc). Units SI.
/// Proven by tests/adm/crossing_planner_test.cpp.

#include <cstddef>
#include <span>

#include "adm/guidance/lateral/route.h"
#include "adm/guidance/vertical/crossing_planner.h"

namespace tgf::vertical {

/// guidance::Constraints (at / at or above / at or below, a CAS limit) as a Restriction.
Restriction from_constraints(const guidance::Constraints& c);

/// Length of leg i >= 1 of the route: geodesic from the previous terminator (an RF by its arc).
double leg_length_m(const guidance::Route& route, std::size_t i);

/// Writes the fixes with a restriction from leg `active_leg` on (its terminator is to_go_m
/// ahead) into out, in route order, ids = leg indices; returns how many (<= out.size()).
/// active_leg < 0 or beyond the route gives 0. Allocation-free.
int restricted_fixes_ahead(const guidance::Route& route, int active_leg, double to_go_m,
                           std::span<PlannedFix> out);

}  // namespace tgf::vertical
