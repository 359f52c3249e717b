#include "core/input_file.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace tgf {

std::string read_input_file(const std::string& path, std::string_view what,
                            std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& why) {
    throw Error(path + ": " + std::string(what) + ": " + why);
  };
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail("no such file");
  if (!fs::is_regular_file(st))
    fail(fs::is_directory(st) ? "is a directory, not a file" : "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail("cannot read its size (" + ec.message() + ")");
  const std::string limit = std::to_string(max_bytes) + " bytes";
  if (size > max_bytes)
    fail(std::to_string(size) + " bytes is more than the maximum of " + limit);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open for reading");
  // Reads at most max_bytes + 1, so that a file that grows while read is refused, not followed.
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) fail("read error");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > size) {
    // Grew: allow it up to the maximum, not beyond.
    std::string more(static_cast<std::size_t>(max_bytes - size) + 1, '\0');
    in.read(more.data(), static_cast<std::streamsize>(more.size()));
    more.resize(static_cast<std::size_t>(in.gcount()));
    text += more;
    if (text.size() > max_bytes) fail("grew past the maximum of " + limit + " while read");
  }
  return text;
}

}  // namespace tgf
