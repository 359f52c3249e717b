#pragma once
/// excerpt(): a value as error messages quote it. Printable ASCII is kept, a backslash and
/// every other byte (control characters, binary, UTF-8) are escaped as \\ and \xNN, and a value
/// longer than `max_chars` is cut with "... (N bytes)", so that no message carries raw binary or
/// echoes a 1 MB field. Tested in tests/core/excerpt_test.cpp.

#include <cstddef>
#include <string>
#include <string_view>

namespace tgf {

inline constexpr std::size_t kExcerptChars = 64;

inline std::string excerpt(std::string_view value, std::size_t max_chars = kExcerptChars) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  std::size_t i = 0;
  for (; i < value.size() && out.size() < max_chars; ++i) {
    const auto c = static_cast<unsigned char>(value[i]);
    if (c == '\\') {
      out += "\\\\";
    } else if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    }
  }
  if (i < value.size()) out += "... (" + std::to_string(value.size()) + " bytes)";
  return out;
}

}  // namespace tgf
