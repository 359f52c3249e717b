// tgf-pilot's one-shot mode against a real ControlServer on 127.0.0.1: output and exit codes.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "loopback_support.h"
#include "server/control_server.h"

namespace tgf::server {
namespace {

using testing::DrainThread;
using testing::FakeSimulation;

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

RunResult run(const std::string& command) {
  RunResult r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class PilotOneShot : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(std::filesystem::exists(pilot_)) << pilot_ << " not built"; }
  ControlServer& start(ControlConfig cfg = {}) {
    cfg.address = "127.0.0.1";
    cfg.port = 0;
    server_ = std::make_unique<ControlServer>(cfg, queue_);
    server_->start();
    port_ = " --port " + std::to_string(server_->port());
    return *server_;
  }
  const std::string pilot_ = std::string(TGF_BIN_DIR) + "/tgf-pilot";
  FakeSimulation sim_;
  CommandQueue queue_{64};
  DrainThread drain_{queue_, sim_};
  std::unique_ptr<ControlServer> server_;
  std::string port_;
};

TEST_F(PilotOneShot, CommandsAllOkExitZero) {
  start();
  const RunResult r = run(pilot_ + port_ + " -c 'CRE KLM1 A320 52.3 4.76 90 FL240 280'" +
                          " -c 'HDG KLM1 270' -c LIST");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "OK CRE KLM1\nOK HDG KLM1 270\nOK 1 aircraft KLM1\n");
}

TEST_F(PilotOneShot, AnyErrExitsOneAndTheRestStillRuns) {
  start();
  const RunResult r = run(pilot_ + port_ + " -c 'HDG NOBODY 90' -c STATUS");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(r.output, "ERR UNKNOWN_CALLSIGN no aircraft 'NOBODY'\nOK status fake\n");
}

TEST_F(PilotOneShot, JsonErrorsCountAsErrors) {
  start();
  const RunResult r = run(pilot_ + port_ + " -c 'FORMAT JSON' -c 'HDG X 999'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto nl = r.output.find('\n');
  ASSERT_NE(nl, std::string::npos) << r.output;
  const auto err = nlohmann::json::parse(r.output.substr(nl + 1));
  EXPECT_EQ(err.at("error"), "BAD_ARG");
}

TEST_F(PilotOneShot, StdinLinesSkipCommentsAndBlanks) {
  start();
  const RunResult r =
      run("printf 'CRE A1 B744 0 0 0 FL300 M0.85\\n# a comment\\n\\nLIST\\n' | " + pilot_ + port_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "OK CRE A1\nOK 1 aircraft A1\n");
}

TEST_F(PilotOneShot, TokenIsSentFirst) {
  ControlConfig cfg;
  cfg.session.token = "s3cret-s3cret-s3cret";
  start(cfg);
  const RunResult good = run(pilot_ + port_ + " --token s3cret-s3cret-s3cret -c STATUS");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_EQ(good.output, "OK status fake\n");
  const RunResult bad = run(pilot_ + port_ + " --token nope -c STATUS");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("ERR AUTH wrong token"), std::string::npos) << bad.output;
  const RunResult none = run(pilot_ + port_ + " -c STATUS");
  EXPECT_EQ(none.exit_code, 1) << none.output;
  EXPECT_EQ(none.output, "ERR AUTH authenticate first: AUTH <token>\n");
}

// Interactive mode needs a terminal: util-linux `script` gives it a pseudo-terminal, feeds it
// the lines and then end-of-file (Ctrl-D), which ends the console.
TEST_F(PilotOneShot, InteractiveConsoleOnAPseudoTerminal) {
  start();
  const std::string home = std::string(TGF_BIN_DIR) + "/pilot-home";
  std::filesystem::create_directories(home);
  // libedit discards what was typed before its first prompt, so the input waits a moment.
  const RunResult r =
      run("(sleep 1; printf 'STATUS\\nhdg nobody 90\\n'; sleep 1; printf '\\004') | HOME=" + home +
          " script -qec '" + pilot_ + port_ + "' /dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tgf-pilot connected to 127.0.0.1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("OK status fake"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ERR UNKNOWN_CALLSIGN no aircraft 'NOBODY'"), std::string::npos)
      << r.output;
  EXPECT_TRUE(std::filesystem::exists(home + "/.tgf_pilot_history"));
}

TEST_F(PilotOneShot, NoServerExitsTwo) {
  start();
  const std::string port = port_;
  server_->stop();
  const RunResult r = run(pilot_ + port + " -c STATUS");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot connect to 127.0.0.1"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tgf::server
