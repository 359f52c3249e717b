#pragma once
#include <string>
#include <vector>

#include "server_process_support.h"

namespace tgf::itest {

/// Runs the server with `args`, expects it to exit at start-up with a non-zero code and an
/// output that contains every needle, without having started the simulation.
void expect_startup_error(const std::vector<std::string>& args, const TempDir& dir,
                          const std::vector<std::string>& needles);

}  // namespace tgf::itest
