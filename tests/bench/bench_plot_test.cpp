// tgf-bench --plot: a PNG of the run (checked by its signature and IHDR size), the same
// last line as without it, and a clear error, before any run and creating nothing, for a path
// that cannot be written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct PlotRun {
  int status = -1;
  std::string out;
};
PlotRun plot_bench(const std::string& args) {
  PlotRun r;
  FILE* p = ::popen((std::string(TGF_BIN_DIR) + "/tgf-bench " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}
std::string last_stdout_line(const std::string& out) {
  std::string last;
  std::size_t pos = 0;
  while (pos < out.size()) {
    const auto nl = out.find('\n', pos);
    const std::string line = out.substr(pos, nl - pos);
    if (line.rfind("tgf-bench:", 0) != 0 && !line.empty()) last = line;
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  return last;
}
std::vector<unsigned char> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
unsigned be32(const std::vector<unsigned char>& b, std::size_t o) {
  return (unsigned{b[o]} << 24) | (b[o + 1] << 16) | (b[o + 2] << 8) | b[o + 3];
}
bool have_gnuplot() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}
fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("tgf_bench_plot_" + std::to_string(::getpid()) + "_" + name);
}

TEST(BenchPlot, FastTimePlotKeepsTheLastLine) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed (tools/setup installs gnuplot-nox)";
  const fs::path png = temp("fast.png");
  const PlotRun r = plot_bench("--aircraft 50 --duration 5 --threads 1 --plot " + png.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::regex_match(last_stdout_line(r.out), std::regex(R"(aircraft_steps_per_s=[0-9]+(\.[0-9]+)?)")))
      << r.out;
  EXPECT_NE(r.out.find("wrote " + png.string() + " (50 ticks)"), std::string::npos) << r.out;
  const auto b = bytes(png);
  ASSERT_GT(b.size(), 1000u);
  EXPECT_EQ(std::string(b.begin() + 1, b.begin() + 4), "PNG");
  EXPECT_EQ(be32(b, 16), 1000u);  // one panel, 1000 x 400
  EXPECT_EQ(be32(b, 20), 400u);
  fs::remove(png);
}

TEST(BenchPlot, RealTimePlotHasTheLatenessPanel) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed (tools/setup installs gnuplot-nox)";
  const fs::path png = temp("paced.png");
  const PlotRun r = plot_bench("--aircraft 20 --duration 1 --real-time --threads 1 --plot " + png.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::regex_match(last_stdout_line(r.out),
                               std::regex(R"(lateness_p99_ms=[0-9]+(\.[0-9]+)? cpu_percent=[0-9]+(\.[0-9]+)?)")))
      << r.out;
  EXPECT_NE(r.out.find("wrote " + png.string() + " (10 ticks)"), std::string::npos) << r.out;
  const auto b = bytes(png);
  ASSERT_GT(b.size(), 1000u);
  EXPECT_EQ(be32(b, 20), 700u);  // two panels
  fs::remove(png);
}

TEST(BenchPlot, AnUnwritablePathIsRefusedBeforeTheRun) {
  const PlotRun r = plot_bench("--aircraft 5 --duration 1 --plot /nonexistent-dir/x.png");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--plot:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("aircraft="), std::string::npos) << "nothing ran: " << r.out;
  EXPECT_FALSE(fs::exists("/nonexistent-dir/x.png"));
}

}  // namespace
