#pragma once
/// What POS and the log say about the vertical route guidance of a flight (seed 10.3): the
/// restriction ahead, the phase (climb, level to the top of descent, descent path, level), the
/// top of descent, and a restriction predicted to be missed and by how much.
/// Tested in tests/server/vertical_commands_test.cpp.

#include <string>

#include <nlohmann/json.hpp>

#include "server/flight.h"

namespace tgf::server::commands {

/// " vnav <phase> restr SPY at or above 5000 ft 210 kt in 23.4 nm tod 12.3 nm[ will miss ...]",
/// or "" when no restriction is flown.
std::string vertical_status_text(const Flight& f);
/// The same as JSON fields (vnav_phase, restriction_fix, restriction, restriction_nm, tod_nm,
/// miss_fix, miss_ft), or an empty object.
nlohmann::json vertical_status_json(const Flight& f);
/// "will miss SPY at or below 5000 ft by 1200 ft (above it)": the planner's present miss.
std::string restriction_miss_text(const Flight& f);

}  // namespace tgf::server::commands
