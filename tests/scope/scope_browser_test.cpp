// The scope page in a real browser: headless Chromium (driven over WebDriver by chromedriver)
// loads tgf-scope's page while tgf-server flies the default scenario; every aircraft the
// server LISTs is drawn with its callsign and flight level (the page's DOM mirror of what it
// drew, compared with the server's own POS replies); a screenshot is taken (build/scope.png;
// docs/img/scope.png when TGF_UPDATE_SCREENSHOT=1); a click on an aircraft puts its callsign in
// the command line, a heading typed there is answered OK, and the aircraft turns. Skipped only
// when no browser can start. 127.0.0.1 only.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "../integration/server_process_support.h"
#include "scope_support.h"

namespace tgf::scope_test {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

constexpr int kWidth = 1400, kHeight = 900;

json page_targets(WebDriver& wd) {
  return wd.script(
      "return [...document.querySelectorAll('#target-list li')].map(li => ({callsign: "
      "li.dataset.callsign, fl: li.dataset.fl, heading: Number(li.dataset.heading), on: "
      "li.dataset.onScreen === 'true', x: Number(li.dataset.x), y: Number(li.dataset.y), text: "
      "li.textContent}));");
}
const json* by_callsign(const json& ts, const std::string& c) {
  for (const auto& t : ts)
    if (t.at("callsign") == c) return &t;
  return nullptr;
}
std::string pad3(int v) {
  std::ostringstream o;
  o.width(3);
  o.fill('0');
  o << v;
  return o.str();
}

TEST(ScopeBrowser, ShowsEveryAircraftAndTurnsOneFromItsCommandLine) {
  itest::TempDir dir;
  WebDriver wd(dir.path(), kWidth, kHeight);
  if (!wd.ok()) GTEST_SKIP() << "no browser could start: " << wd.why();

  const std::uint16_t control = free_tcp_port();
  ScopeProcess scope({"--control", "127.0.0.1:" + std::to_string(control), "--navdata",
                      TGF_SOURCE_DIR "/config/navdata"},
                     dir.path());
  ASSERT_TRUE(scope.failure.empty()) << scope.failure;
  const auto config = dir.write("server.yaml", "dis:\n  heartbeat_s: 1.0\nlogging:\n  stats_interval_s: 0\n");
  itest::ServerProcess server(
      {"--config", config.string(), "--fleet", TGF_SOURCE_DIR "/config/aircraft", "--navdata",
       TGF_SOURCE_DIR "/config/navdata", "--scenario", TGF_SOURCE_DIR "/config/scenarios/default.yaml",
       "--control", "127.0.0.1:" + std::to_string(control), "--dis-dest",
       "127.0.0.1:" + std::to_string(scope.dis_port), "--threads", "1", "--speed", "1"},
      dir.path() / "server.log");
  ASSERT_TRUE(server.control_port()) << server.log();
  itest::ControlClient ctl(control);
  ASSERT_TRUE(ctl.connected());
  const std::string list = ctl.request("LIST");
  ASSERT_EQ(list.rfind("OK 17 aircraft", 0), 0u) << list;
  std::vector<std::string> callsigns;
  {
    std::istringstream in(list.substr(std::string("OK 17 aircraft").size()));
    for (std::string c; in >> c;) callsigns.push_back(c);
  }
  ASSERT_EQ(callsigns.size(), 17u);

  wd.navigate("http://127.0.0.1:" + std::to_string(scope.http_port) + "/");
  json ts;
  ASSERT_TRUE(itest::eventually([&] {
    ts = page_targets(wd);
    for (const auto& c : callsigns) {
      const json* t = by_callsign(ts, c);
      if (!t || t->at("fl") == "" || !t->at("on")) return false;
    }
    return true;
  }, 60s, 250ms)) << ts.dump(1);

  // Flight levels: the page's (Mode C, 100 ft steps) against the server's POS altitude.
  ts = page_targets(wd);
  for (const auto& c : callsigns) {
    SCOPED_TRACE(c);
    const std::string pos = ctl.request("POS " + c);
    const auto alt = itest::reply_number(pos, "alt");
    ASSERT_TRUE(alt) << pos;
    const json& t = *by_callsign(ts, c);
    const int fl = std::stoi(t.at("fl").get<std::string>());
    EXPECT_NEAR(fl * 100.0, *alt, 250.0) << pos;
    const std::string text = t.at("text");
    EXPECT_EQ(text.rfind(c, 0), 0u) << text;                      // line 1: callsign
    EXPECT_NE(text.find("| " + pad3(fl)), std::string::npos) << text;  // line 2: FL
  }
  const json state = wd.script("return {frames: window.tgfScope.frames, connected: window.tgfScope.connected};");
  EXPECT_GT(state.at("frames").get<int>(), 2);
  EXPECT_TRUE(state.at("connected").get<bool>());

  const auto png = wd.screenshot_png();
  ASSERT_GT(png.size(), 20000u);
  EXPECT_EQ(std::string(png.begin() + 1, png.begin() + 4), "PNG");
  const auto be32 = [&](std::size_t o) { return (png[o] << 24) | (png[o + 1] << 16) | (png[o + 2] << 8) | png[o + 3]; };
  EXPECT_EQ(be32(16), kWidth);
  {
    std::ofstream(TGF_BIN_DIR "/../scope.png", std::ios::binary)
        .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    if (const char* u = std::getenv("TGF_UPDATE_SCREENSHOT"); u && std::string(u) == "1")
      std::ofstream(TGF_SOURCE_DIR "/docs/img/scope.png", std::ios::binary)
          .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  }

  // PDT301 flies heading 200 with no scheduled command: click it, turn it left to 110.
  const std::string who = "PDT301";
  const json now_ts = page_targets(wd);
  const json* t = by_callsign(now_ts, who);
  ASSERT_NE(t, nullptr);
  const double h0 = t->at("heading").get<double>();
  wd.click(static_cast<int>(std::lround(t->at("x").get<double>())), static_cast<int>(std::lround(t->at("y").get<double>())));
  const std::string input = wd.element("#cmd");
  EXPECT_EQ(wd.script("return document.getElementById('cmd').value;"), who + " ");
  wd.type(input, "HDG 110\xEE\x80\x87");  // U+E007: WebDriver's Enter key
  json replies;
  ASSERT_TRUE(itest::eventually([&] {
    replies = wd.script("return window.tgfScope.replies;");
    return !replies.empty();
  }, 30s, 100ms));
  EXPECT_EQ(replies[0].at("command"), who + " HDG 110");
  EXPECT_EQ(replies[0].at("ok"), true) << replies.dump();
  EXPECT_EQ(replies[0].at("reply").get<std::string>().rfind("OK", 0), 0u) << replies.dump();
  EXPECT_NE(wd.script("return document.getElementById('replies').textContent;").get<std::string>().find("OK"),
            std::string::npos);
  double h = h0;
  EXPECT_TRUE(itest::eventually([&] {
    const json later = page_targets(wd);
    const json* x = by_callsign(later, who);
    if (x) h = x->at("heading").get<double>();
    return itest::angle_diff_deg(h0, h) < -30.0;
  }, 60s, 250ms)) << who << " heading " << h0 << " -> " << h;
}

}  // namespace
}  // namespace tgf::scope_test
