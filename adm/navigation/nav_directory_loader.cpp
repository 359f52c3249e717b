// The one I/O exception of adm (DESIGN: a thin start-up directory loader): reads a nav data
// folder's BlueSky/X-Plane text files, then its *.yaml files in name order, into a NavDatabase.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"
#include "adm/navigation/nav_database.h"
#include "adm/navigation/xplane_navdata.h"

namespace tgf::nav {

NavDatabase load_navdata_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error("navdata: '" + dir + "' is not a directory");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  NavDatabase db;
  // BlueSky's resources/navdata names (loadnavdata_txt.py); apt.dat unzipped from its apt.zip.
  using Reader = TextNavCounts (*)(std::string_view, std::string_view, NavDatabase&);
  const std::pair<const char*, Reader> text_files[] = {{"nav.dat", &read_xplane_nav},
                                                       {"fix.dat", &read_xplane_fix},
                                                       {"airports.dat", &read_bluesky_airports},
                                                       {"apt.dat", &read_xplane_apt}};
  for (const auto& [name, reader] : text_files) {
    const fs::path p = fs::path(dir) / name;
    if (!fs::is_regular_file(p, ec)) continue;
    reader(read_input_file(p.string(), "nav data file"), p.string(), db);
  }
  for (const auto& p : files) {
    db.load_yaml(read_input_file(p.string(), "nav data file"), p.string());
  }
  return db;
}

}  // namespace tgf::nav
