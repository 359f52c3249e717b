#include "resident_memory.h"

#include <unistd.h>

#include <fstream>

namespace tgf::bench {

std::size_t resident_bytes() {
  std::ifstream in("/proc/self/statm");
  unsigned long pages_total = 0, pages_resident = 0;
  if (!(in >> pages_total >> pages_resident)) return 0;
  return static_cast<std::size_t>(pages_resident) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

}  // namespace tgf::bench
