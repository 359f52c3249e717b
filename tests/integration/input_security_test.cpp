// The security of tgf-server's inputs (issue 13 item 7), through the real binary on 127.0.0.1:
// the token from a file or TGF_TOKEN and never left readable in /proc/PID/cmdline, short tokens
// refused, exercise control on loopback unless explicitly opened, and every port bound
// exclusively (a second server on the same port fails clearly instead of sharing it).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "server_process_support.h"
#include "startup_error_support.h"

namespace tgf::itest {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

constexpr const char* kToken = "file-token-7c1e4b9a";

std::string cmdline_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// A start-up that must fail: it exits non-zero (not by a signal) with every needle in its log.

TEST(InputSecurity, TokenFromAFileGuardsTheSession) {
  TempDir dir;
  RigOptions o;
  o.extra_args = {"--token-file", dir.write("token", std::string(kToken) + "\n").string()};
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  EXPECT_THAT(rig.server->log(), HasSubstr("(token required)"));
  EXPECT_THAT(rig.control->request("LIST"), StartsWith("ERR AUTH "));
  EXPECT_EQ(rig.control->request(std::string("AUTH ") + kToken), "OK authenticated");
  EXPECT_EQ(rig.control->request("LIST"), "OK 0 aircraft");
  EXPECT_THAT(cmdline_of(rig.server->pid()), Not(HasSubstr(kToken)));
}

TEST(InputSecurity, TokenFromTheEnvironment) {
  ::setenv("TGF_TOKEN", kToken, 1);  // inherited by the child; removed at once after the fork
  ServerRig rig;
  ::unsetenv("TGF_TOKEN");
  ASSERT_TRUE(rig.ok()) << rig.failure;
  EXPECT_THAT(rig.control->request("STATUS"), StartsWith("ERR AUTH "));
  EXPECT_EQ(rig.control->request(std::string("AUTH ") + kToken), "OK authenticated");
  EXPECT_THAT(rig.control->request("STATUS"), StartsWith("OK t="));
}

TEST(InputSecurity, TokenOnTheCommandLineIsBlankedInProcCmdline) {
  RigOptions o;
  o.extra_args = {"--token", kToken};
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  const std::string cmdline = cmdline_of(rig.server->pid());
  EXPECT_THAT(cmdline, AllOf(HasSubstr("--token"), Not(HasSubstr(kToken))));
  EXPECT_THAT(rig.server->log(), HasSubstr("prefer --token-file FILE or TGF_TOKEN"));
  EXPECT_EQ(rig.control->request(std::string("AUTH ") + kToken), "OK authenticated");
}

TEST(InputSecurity, AShortTokenIsAStartUpError) {
  TempDir dir;
  DisReceiver dis;
  auto args = ServerRig::base_args(dir, dis, dir.write("s.yaml", "name: s\n"));
  args.insert(args.end(), {"--token", "short"});
  expect_startup_error(args, dir, {"token must be at least 16 characters (got 5)"});
}

TEST(InputSecurity, StatusReportsTheSessions) {
  ServerRig rig;
  ASSERT_TRUE(rig.ok()) << rig.failure;
  ControlClient second(*rig.server->control_port());
  ASSERT_THAT(second.request("STATUS"), StartsWith("OK "));
  EXPECT_THAT(rig.control->request("STATUS"), HasSubstr(" sessions=2/64 refused_busy=0"));
}

TEST(InputSecurity, ASecondServerOnTheSameControlPortFails) {
  ServerRig first;
  ASSERT_TRUE(first.ok()) << first.failure;
  const std::uint16_t port = *first.server->control_port();
  TempDir dir;
  DisReceiver dis;
  auto args = ServerRig::base_args(dir, dis, dir.write("s.yaml", "name: s\n"));
  const auto control = std::find(args.begin(), args.end(), "--control");
  ASSERT_NE(control, args.end());
  *std::next(control) = "127.0.0.1:" + std::to_string(port);  // the first server's port
  expect_startup_error(args, dir, {"cannot listen on 127.0.0.1:" + std::to_string(port),
                                   "another tgf-server?"});
  EXPECT_THAT(first.control->request("STATUS"), StartsWith("OK "));  // the first one goes on
}

TEST(InputSecurity, ExerciseControlIsLoopbackUnlessExplicitlyOpened) {
  TempDir dir;
  DisReceiver dis;
  const auto scn = dir.write("s.yaml", "name: s\n");
  const std::string listen = std::to_string(free_udp_port());
  const auto cfg = dir.write("remote.yaml", "dis: {listen_address: 0.0.0.0}\n");
  const std::vector<std::string> remote{"--config",   cfg.string(), "--fleet",
                                        TGF_SOURCE_DIR "/config/aircraft",
                                        "--scenario", scn.string(),  "--no-control",
                                        "--no-dis",   "--dis-listen", listen};
  expect_startup_error(remote, dir, {"refusing to listen on 0.0.0.0", "--dis-listen-allow-remote"});

  // A second server on the first one's exercise-control port fails instead of sharing it.
  RigOptions o;
  o.extra_args = {"--dis-listen", listen};
  ServerRig first(o);
  ASSERT_TRUE(first.ok()) << first.failure;
  auto second = ServerRig::base_args(dir, dis, scn);
  second.insert(second.end(), {"--dis-listen", listen});
  expect_startup_error(second, dir, {"dis-listen 127.0.0.1:" + listen, "another tgf-server?"});
}

}  // namespace
}  // namespace tgf::itest
