#pragma once
/// Nav data in the text formats BlueSky reads (its resources/navdata folder; X-Plane's
/// nav.dat, fix.dat and apt.dat, and BlueSky's own airports.dat), merged into a NavDatabase.
/// Reference: BlueSky's bluesky/navdatabase/loadnavdata_txt.py (the fields it reads), read,
/// not copied. Pure text readers: the caller reads the file (nav_directory_loader.cpp).
///
///   nav.dat       "type lat lon elev_ft freq ? var id description": types 2 NDB (freq kHz),
///                 3 VOR (freq in 10 kHz: 11120 = 111.20 MHz), 12 DME, 13 TACAN; other types
///                 (ILS parts, markers) and lines not starting with a number are skipped, as
///                 BlueSky does. A VOR whose description says VOR-DME/VORTAC, or a DME/TACAN
///                 within 1 km of a VOR of its id, makes one VOR/DME (VORTAC) station.
///   fix.dat       "lat lon id", from the first line whose latitude has the decimal point at
///                 its third (or, signed, fourth) character, as BlueSky selects them.
///   airports.dat  "id, name, lat, lon, Large|Medium|Small|Closed, max rwy ft, country[, elev ft]":
///                 the reference point and elevation; Closed airports skipped.
///   apt.dat       X-Plane's airport file (BlueSky keeps it in apt.zip: unzip it into the
///                 folder): row 1 "1 elev_ft ? ? ICAO name" starts an airport, row 100 (a land
///                 runway) gives both ends "id lat lon displaced_m ...": the threshold is the end
///                 moved along the runway by its displacement, the course the geodesic azimuth
///                 to the other end, the length from the threshold to the other end. Only
///                 asphalt and concrete (surface 1, 2), as BlueSky. An airport not in
///                 airports.dat gets the midpoint of its first runway as reference point.
///
/// One position per id: a duplicated id keeps its first definition (X-Plane's files repeat
/// names across regions; BlueSky picks the one nearest to the previous position: tgf does not),
/// except that in nav.dat a VOR replaces an NDB of its id (SPY: Spijkerboor VOR-DME rather
/// than the Saint Paul Island NDB listed first).
/// A line of a kind the reader takes whose numbers do not read throws tgf::Error
/// "<source>:<line>: <why>" and leaves the database unchanged.
/// Tested in tests/adm/xplane_navdata_test.cpp.

#include <cstddef>
#include <string_view>

#include "adm/navigation/nav_database.h"

namespace tgf::nav {

/// What a reader added and what it left out.
struct TextNavCounts {
  std::size_t added = 0;
  std::size_t duplicates = 0;  ///< ids already defined: the first definition kept
};

TextNavCounts read_xplane_nav(std::string_view text, std::string_view source, NavDatabase& db);
TextNavCounts read_xplane_fix(std::string_view text, std::string_view source, NavDatabase& db);
TextNavCounts read_bluesky_airports(std::string_view text, std::string_view source,
                                    NavDatabase& db);
/// Counts runway ends; airports it adds itself are not counted.
TextNavCounts read_xplane_apt(std::string_view text, std::string_view source, NavDatabase& db);

}  // namespace tgf::nav
