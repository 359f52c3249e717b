#pragma once
/// The one YAML reading helper of every loader (server config, scenarios, the open fleet, nav
/// data). A Field is a node of a parsed document with its dotted path ("dis.version",
/// "aircraft[2].callsign"); every accessor checks presence, kind and range and throws tgf::Error
///     file:line:column: key: message (allowed: ...)
/// where "(allowed: ...)" lists the accepted keys or names when there is such a list.
///  - Duplicate keys in any mapping, and a second document after '---', are refused when the
///    document is parsed (yaml-cpp itself silently keeps the first of each).
///  - Values and keys are quoted in messages through excerpt() (core/excerpt.h): escaped and
///    cut, never raw binary or a whole 1 MB field.
///  - Booleans: true/false, yes/no, on/off, any case.
///  - Numbers: decimal, optionally signed, finite; ranges are inclusive and named in the message.
///  - Integers: decimal, no fraction.
/// The text-level parsers are shared with the command line (server/server_settings.cpp).
/// Links yaml-cpp; dis does not use it. Tested in tests/core/yaml_reader_test.cpp.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/enum_names.h"

namespace tgf::yaml {

/// true/false, yes/no, on/off in any case; nullopt otherwise.
std::optional<bool> parse_bool(std::string_view text);
inline constexpr std::string_view kBoolAllowed = "true, false, yes, no, on, off";
/// A finite decimal number ("-1.5", "+2", "3e4"); nullopt otherwise.
std::optional<double> parse_number(std::string_view text);
/// A decimal integer ("-3", "+7"); nullopt otherwise (also on overflow).
std::optional<std::int64_t> parse_integer(std::string_view text);
/// "[lo, hi]" followed by the unit, "at least lo" when hi is infinite: for range messages.
std::string range_text(double lo, double hi, std::string_view unit = {});
/// "a, b, c".
std::string join_names(std::span<const std::string_view> names);

class Field {
 public:
  Field(std::string_view source, YAML::Node node, std::string path, YAML::Mark mark);

  /// Defined and not null.
  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  explicit operator bool() const { return present(); }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  /// The child `key` of a mapping (absent: a Field that is not present, placed at this one).
  Field operator[](std::string_view key) const;

  /// Throws unless this is a mapping whose keys are all in `allowed` (and scalar).
  const Field& allow_keys(std::span<const std::string_view> allowed) const;
  const Field& allow_keys(std::initializer_list<std::string_view> allowed) const {
    return allow_keys(std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }
  /// allow_keys, and every key of `keys` must be there.
  const Field& exact_keys(std::initializer_list<std::string_view> keys) const;
  /// The keys of a mapping with their values, in document order.
  std::vector<std::pair<std::string, Field>> entries() const;
  /// The elements of a sequence ("path[i]"); throws unless a sequence.
  std::vector<Field> items() const;

  /// A single value (throws when missing, null or not a scalar).
  std::string text() const;
  /// A single value that is not empty.
  std::string nonempty_text() const;
  /// A finite number in [lo, hi]; `unit` follows the range in the message.
  double number(double lo, double hi, std::string_view unit = {}) const;
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;
  bool boolean() const;
  /// One of `names`; returns its index.
  std::size_t choice(std::span<const std::string_view> names) const;
  template <class E, std::size_t N>
  E choice(const EnumNames<E, N>& names) const {
    const auto list = names.names();
    return names.entries[choice(std::span<const std::string_view>(list))].value;
  }

  /// Throws the one error format at this field; `allowed` is appended as "(allowed: ...)".
  [[noreturn]] void fail(std::string_view message, std::string_view allowed = {}) const;

 private:
  std::string_view source_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
};

/// Parses a document (`source` names it in errors and must outlive the Fields). Throws on a
/// syntax error and on a duplicate key anywhere; the root Field has the path "<top>".
Field parse(std::string_view text, std::string_view source);

}  // namespace tgf::yaml
