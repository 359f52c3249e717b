#include "server/file_fingerprint.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <system_error>
#include <vector>

#include "core/error.h"

namespace tgf::server {
namespace {

struct Fnv1a64 {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(const char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(p[i]);
      h *= 0x100000001b3ull;
    }
  }
  void add(const std::string& s) { add(s.data(), s.size() + 1); }  // with its NUL
};

void add_file(Fnv1a64& hash, const std::filesystem::path& file, const std::string& name) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot be read");
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw Error(file.string() + ": " + ec.message());
  hash.add(name);
  hash.add(std::to_string(size));
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    hash.add(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw Error(file.string() + ": read error");
}

}  // namespace

std::string file_fingerprint(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return "none";
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw Error(path.string() + ": does not exist");
  Fnv1a64 hash;
  std::size_t files = 0;
  if (fs::is_regular_file(status)) {
    add_file(hash, path, std::string());  // content only: the same file wherever it is
    files = 1;
  } else {
    std::vector<fs::path> found;
    for (fs::recursive_directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file()) found.push_back(it->path());
    if (ec) throw Error(path.string() + ": " + ec.message());
    std::vector<std::pair<std::string, fs::path>> named;
    for (const auto& f : found) named.emplace_back(f.lexically_relative(path).generic_string(), f);
    std::sort(named.begin(), named.end());
    for (const auto& [name, file] : named) add_file(hash, file, name);
    files = named.size();
  }
  return fmt::format("fnv1a64:{:016x}:{}", hash.h, files);
}

}  // namespace tgf::server
