#pragma once
// The real Simulation for the verb tests that drive it by command lines (ILS, FMS, AREA and
// the conditional commands): fast time, one thread, DIS off, the shipped fleet.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <string_view>
#include <variant>

#include "server/command_parser.h"
#include "server/simulation.h"
#include "tests/server/flight_support.h"

namespace tgf::server::test {

/// The command a line parses to (a parse error fails the test that gave it).
inline Command parsed(std::string_view line) {
  ParseResult r = parse_command(line);
  if (const auto* e = std::get_if<ParseError>(&r)) ADD_FAILURE() << line << ": " << e->message;
  return std::get<Command>(r);
}

/// A fast-time Simulation; `with_navdata` loads config/navdata (KJFK and the New York fixes).
inline std::unique_ptr<Simulation> fast_simulation(bool with_navdata) {
  SimulationConfig c;
  c.as_fast_as_possible = true;
  c.threads = 1;
  c.dis_enabled = false;
  c.stats_interval_s = 0.0;
  if (with_navdata) c.navdata_dir = TGF_SOURCE_DIR "/config/navdata";
  return std::make_unique<Simulation>(c, shipped_fleet(), perf::GlobalParams{});
}

/// The flight with this callsign, or nullptr.
inline const Flight* find_flight(const Simulation& sim, const std::string& callsign) {
  for (const auto& f : sim.flights())
    if (f->callsign == callsign) return f.get();
  return nullptr;
}

}  // namespace tgf::server::test
