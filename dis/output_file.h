#pragma once
/// OutputFile: a file written in whole records (a trace row, a pcap record), for the outputs a
/// run produces (tgf-server --trace, --record).
///  - Only a regular file: a path that exists and is not one (/dev/full, a FIFO, a directory)
///    is refused at open, before anything is written or truncated.
///  - Records go to a buffer allocated once at open and reach the file only whole: when a
///    flush fails (a full disk, EFBIG, EIO), the file is cut back to the end of the last flush
///    that succeeded, the buffered records are counted as lost and the file stays a sequence
///    of complete records. Later flushes try again (the disk may have room again).
///  - append() and flush() do not allocate, lock or throw; errors are counted for the caller
///    to report (write_errors(), last_error()).
/// Tested in tests/dis/output_file_test.cpp.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace tgf::dis {

class OutputFile {
 public:
  /// Creates (truncates) `path`; `what` names the output in errors ("--trace"). Throws
  /// tgf::Error "WHAT PATH: reason" when the path is not a regular file or cannot be created.
  OutputFile(const std::string& path, std::string_view what, std::size_t buffer_bytes = 1u << 20);
  ~OutputFile();  ///< flushes and closes
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends one record made of `head` then `tail` (either may be empty); flushes first when
  /// the buffer cannot take it. False when that flush failed (the record is still buffered).
  bool append(std::span<const std::byte> head, std::span<const std::byte> tail = {});
  bool append(std::string_view record) {
    return append(std::as_bytes(std::span<const char>(record.data(), record.size())));
  }
  /// Writes the buffered records. False on an error (see the class comment).
  bool flush();

  std::uint64_t records_written() const { return records_written_; }
  std::uint64_t records_lost() const { return records_lost_; }
  std::uint64_t write_errors() const { return write_errors_; }
  int last_error() const { return last_errno_; }  ///< errno of the last failure (0: none)
  const std::string& path() const { return path_; }

 private:
  bool write_all(const std::byte* data, std::size_t n);

  std::string path_;
  int fd_ = -1;
  std::unique_ptr<std::byte[]> buffer_;
  std::size_t capacity_ = 0, used_ = 0, buffered_records_ = 0;
  std::uint64_t good_offset_ = 0;  ///< file size after the last successful flush
  std::uint64_t records_written_ = 0, records_lost_ = 0, write_errors_ = 0;
  int last_errno_ = 0;
};

}  // namespace tgf::dis
