// OutputFile: the --trace and --record files. Non-regular paths are refused; a write that fails
// (here a real EFBIG from RLIMIT_FSIZE, as a full disk gives ENOSPC) is counted, and the file
// is cut back so that it holds whole records only (issue 13 item 5: the trace stopped mid-row).
#include "dis/output_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace tgf::dis {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string error_of(const std::string& path) {
  try {
    OutputFile f(path, "--trace");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tgf-output-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFileTest, DevicesFifosAndDirectoriesAreRefused) {
  EXPECT_EQ(error_of("/dev/full"), "--trace /dev/full: not a regular file (refused)");
  EXPECT_EQ(error_of("/dev/null"), "--trace /dev/null: not a regular file (refused)");
  EXPECT_THAT(error_of(dir_.string()), HasSubstr(": is a directory"));
  const auto fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(error_of(fifo), HasSubstr("fifo: not a regular file (refused)"));  // no block
  EXPECT_THAT(error_of((dir_ / "no" / "such" / "dir.csv").string()),
              HasSubstr("cannot open for writing: No such file or directory"));
}

TEST_F(OutputFileTest, RecordsReachTheFileWholeInOrder) {
  const auto p = dir_ / "t.csv";
  {
    OutputFile f(p.string(), "--trace", 16);  // a 16-byte buffer: flushes on the way
    EXPECT_TRUE(f.append("header\n"));
    for (int i = 0; i < 10; ++i) EXPECT_TRUE(f.append("row " + std::to_string(i) + "\n"));
    EXPECT_TRUE(f.append(std::string(40, 'L') + "\n"));  // larger than the buffer
    EXPECT_TRUE(f.flush());
    EXPECT_EQ(f.records_written(), 12u);
    EXPECT_EQ(f.write_errors(), 0u);
  }
  std::string expect = "header\n";
  for (int i = 0; i < 10; ++i) expect += "row " + std::to_string(i) + "\n";
  expect += std::string(40, 'L') + "\n";
  EXPECT_EQ(read_all(p), expect);
}

// RLIMIT_FSIZE makes write() fail with EFBIG past the limit (SIGXFSZ ignored), which is what a
// full disk does with ENOSPC: a real failing write, not a mock.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &old_);
    rlimit r = old_;
    r.rlim_cur = bytes;
    ok_ = ::setrlimit(RLIMIT_FSIZE, &r) == 0;
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  bool ok() const { return ok_; }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
  bool ok_ = false;
};

TEST_F(OutputFileTest, AFailedWriteIsCountedAndTheFileEndsAtAWholeRecord) {
  const auto p = dir_ / "full.csv";
  const std::string row = "12.00,KLM123,A320,52.3000000,4.7600000,24000.0\n";  // 47 bytes
  std::uint64_t errors = 0, lost = 0, written = 0;
  int err = 0;
  {
    OutputFile f(p.string(), "--trace", 100);  // two rows a flush
    FileSizeLimit limit(1000);                 // 21.3 rows: the 11th flush writes part of a row
    ASSERT_TRUE(limit.ok());
    for (int i = 0; i < 40; ++i) f.append(row);
    f.flush();
    errors = f.write_errors();
    lost = f.records_lost();
    written = f.records_written();
    err = f.last_error();
  }
  EXPECT_GT(errors, 0u);
  EXPECT_EQ(err, EFBIG);
  EXPECT_EQ(written + lost, 40u);
  const std::string text = read_all(p);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.size() % row.size(), 0u) << "the file ends mid-row: " << text.size() << " bytes";
  EXPECT_EQ(text.size(), written * row.size());
  EXPECT_LE(text.size(), 1000u);
  EXPECT_EQ(text.back(), '\n');
}

TEST_F(OutputFileTest, WritesResumeWhenThereIsRoomAgain) {
  const auto p = dir_ / "again.csv";
  OutputFile f(p.string(), "--trace", 64);
  {
    FileSizeLimit limit(0);
    ASSERT_TRUE(limit.ok());
    f.append("lost\n");
    EXPECT_FALSE(f.flush());
  }
  EXPECT_EQ(f.records_lost(), 1u);
  f.append("kept\n");
  EXPECT_TRUE(f.flush());
  EXPECT_EQ(read_all(p), "kept\n");
}

}  // namespace
}  // namespace tgf::dis
