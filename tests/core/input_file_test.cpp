// read_input_file(): every loader's reader takes regular files only, up to a documented size.
// The reproductions of issue 13: a scenario that is /dev/zero grew to 3 GB; 100 MB files were
// read whole.
#include "core/input_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace tgf {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string error_of(const std::string& path, std::uintmax_t max = kMaxInputFileBytes) {
  try {
    read_input_file(path, "scenario file", max);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tgf-input-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir_;
};

TEST_F(InputFile, ReadsARegularFileWhole) {
  const std::string text("a: 1\n\0b\n", 8);
  EXPECT_EQ(read_input_file(write("s.yaml", text), "scenario file"), text);
  EXPECT_EQ(read_input_file(write("e.yaml", ""), "scenario file"), "");
}

TEST_F(InputFile, DevZeroAndOtherDevicesAreRefusedBeforeReading) {
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: scenario file: not a regular file");
  EXPECT_EQ(error_of("/dev/null"), "/dev/null: scenario file: not a regular file");
}

TEST_F(InputFile, AFifoIsRefusedWithoutBlocking) {
  const auto fifo = (dir_ / "pipe.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(error_of(fifo), HasSubstr("pipe.yaml: scenario file: not a regular file"));
}

TEST_F(InputFile, DirectoriesAndMissingFilesAreRefused) {
  EXPECT_THAT(error_of(dir_.string()), HasSubstr(": scenario file: is a directory, not a file"));
  EXPECT_THAT(error_of((dir_ / "nope.yaml").string()),
              HasSubstr("nope.yaml: scenario file: no such file"));
}

TEST_F(InputFile, AFileAboveTheMaximumIsRefusedWithItsSize) {
  const auto p = write("big.yaml", std::string(1001, 'x'));
  EXPECT_THAT(error_of(p, 1000),
              HasSubstr("big.yaml: scenario file: 1001 bytes is more than the maximum of 1000 "
                        "bytes"));
  EXPECT_EQ(read_input_file(p, "scenario file", 1001).size(), 1001u);
  // The documented maximum is 16 MiB: one byte more is refused without reading it.
  const auto huge = (dir_ / "huge.yaml").string();
  { std::ofstream(huge, std::ios::binary) << 'x'; }
  fs::resize_file(huge, kMaxInputFileBytes + 1);
  EXPECT_THAT(error_of(huge), HasSubstr("16777217 bytes is more than the maximum of 16777216"));
}

}  // namespace
}  // namespace tgf
