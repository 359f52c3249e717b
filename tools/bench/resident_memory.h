#pragma once
/// Resident set size of this process (/proc/self/statm), for tgf-bench's memory lines and the
/// soak's RSS samples.

#include <cstddef>

namespace tgf::bench {

/// Resident bytes now (0 when /proc/self/statm cannot be read).
std::size_t resident_bytes();

inline double resident_mb() { return static_cast<double>(resident_bytes()) / (1024.0 * 1024.0); }

}  // namespace tgf::bench
