#include "dis/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace tgf::dis {

OutputFile::OutputFile(const std::string& path, std::string_view what, std::size_t buffer_bytes)
    : path_(path), capacity_(buffer_bytes) {
  const auto fail = [&](const std::string& why) {
    throw Error(std::string(what) + " " + path + ": " + why);
  };
  // stat before open: opening a FIFO for writing would block, a device would be written to.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    fail(S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file (refused)");
  // O_NONBLOCK: should the path become a FIFO between stat and open, open does not block
  // (and fstat refuses it); it has no effect on a regular file.
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NONBLOCK, 0644);
  if (fd_ < 0) fail(std::string("cannot open for writing: ") + std::strerror(errno));
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    fail("not a regular file (refused)");
  }
  buffer_ = std::make_unique<std::byte[]>(capacity_);
}

OutputFile::~OutputFile() {
  if (fd_ < 0) return;
  flush();
  ::close(fd_);
}

bool OutputFile::write_all(const std::byte* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd_, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      last_errno_ = w < 0 ? errno : ENOSPC;
      return false;
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool OutputFile::flush() {
  if (fd_ < 0) return false;
  if (used_ == 0) return true;
  const bool ok = write_all(buffer_.get(), used_);
  if (ok) {
    good_offset_ += used_;
    records_written_ += buffered_records_;
  } else {
    ++write_errors_;
    records_lost_ += buffered_records_;
    // Cut the partial write off so the file ends with a whole record.
    if (::ftruncate(fd_, static_cast<off_t>(good_offset_)) != 0 ||
        ::lseek(fd_, static_cast<off_t>(good_offset_), SEEK_SET) < 0) {
      last_errno_ = errno;
    }
  }
  used_ = 0;
  buffered_records_ = 0;
  return ok;
}

bool OutputFile::append(std::span<const std::byte> head, std::span<const std::byte> tail) {
  if (fd_ < 0) return false;
  const std::size_t n = head.size() + tail.size();
  bool ok = true;
  if (used_ + n > capacity_) ok = flush();
  if (n > capacity_) {
    // Larger than the whole buffer: written on its own (still whole, or cut back).
    const bool w = write_all(head.data(), head.size()) && write_all(tail.data(), tail.size());
    if (w) {
      good_offset_ += n;
      ++records_written_;
    } else {
      ++write_errors_;
      ++records_lost_;
      if (::ftruncate(fd_, static_cast<off_t>(good_offset_)) != 0 ||
          ::lseek(fd_, static_cast<off_t>(good_offset_), SEEK_SET) < 0) {
        last_errno_ = errno;
      }
    }
    return ok && w;
  }
  if (!head.empty()) std::memcpy(buffer_.get() + used_, head.data(), head.size());
  if (!tail.empty()) std::memcpy(buffer_.get() + used_ + head.size(), tail.data(), tail.size());
  used_ += n;
  ++buffered_records_;
  return ok;
}

}  // namespace tgf::dis
