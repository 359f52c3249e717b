#include "startup_error_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tgf::itest {

void expect_startup_error(const std::vector<std::string>& args, const TempDir& dir,
                          const std::vector<std::string>& needles) {
  const auto r = run_server(args, dir);
  ASSERT_TRUE(r.status) << "still running: " << r.output;
  ASSERT_TRUE(r.status->exited) << "killed by signal " << r.status->signal << ": " << r.output;
  EXPECT_NE(r.status->code, 0) << r.output;
  for (const auto& n : needles) EXPECT_THAT(r.output, ::testing::HasSubstr(n));
  EXPECT_THAT(r.output, ::testing::Not(::testing::HasSubstr("running: dt=")))
      << "it started the simulation anyway";
}

}  // namespace tgf::itest
