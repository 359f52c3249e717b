// The one I/O exception of adm (DESIGN: a thin start-up directory loader): reads
// config/navdata/*.yaml in name order into a NavDatabase.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"
#include "adm/navigation/nav_database.h"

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
  for (const auto& p : files) {
    db.load_yaml(read_input_file(p.string(), "nav data file"), p.string());
  }
  return db;
}

}  // namespace tgf::nav
