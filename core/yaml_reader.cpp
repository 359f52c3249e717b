#include "core/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/excerpt.h"

namespace tgf::yaml {
namespace {

// Drops one leading '+' (YAML allows it, from_chars does not); "+-1" stays invalid.
std::optional<std::string_view> unsigned_part(std::string_view text) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (text.empty() || text.front() == '-' || text.front() == '+') return std::nullopt;
  }
  if (text.empty()) return std::nullopt;
  return text;
}

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string where(std::string_view source, const YAML::Mark& m) {
  std::string out(source);
  if (m.line >= 0) out += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  return out;
}

// The mark of a node, or of `fallback` when the node has none (undefined).
YAML::Mark mark_of(const YAML::Node& n, const YAML::Mark& fallback) {
  if (!n.IsDefined()) return fallback;
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? m : fallback;
}

// Refuses duplicate keys in every mapping of the document. Iterative (no recursion depth on
// deeply nested input) and visiting each node once (aliases share their node and its mark).
void check_duplicates(const YAML::Node& root, std::string_view source) {
  std::vector<std::pair<YAML::Node, std::string>> stack{{root, std::string()}};
  std::set<std::pair<int, int>> visited;
  while (!stack.empty()) {
    auto [n, path] = std::move(stack.back());
    stack.pop_back();
    if (!n.IsMap() && !n.IsSequence()) continue;
    if (!visited.insert({n.Mark().line, n.Mark().column}).second) continue;
    if (n.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : n) stack.emplace_back(item, path + "[" + std::to_string(i++) + "]");
      continue;
    }
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex>");
      const std::string full = path.empty() ? key : path + "." + key;
      if (kv.first.IsScalar() && !seen.insert(key).second)
        Field(source, kv.first, full, kv.first.Mark()).fail("duplicate key");
      stack.emplace_back(kv.second, full);
    }
  }
}

}  // namespace

std::optional<bool> parse_bool(std::string_view text) {
  std::string t(text);
  std::transform(t.begin(), t.end(), t.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (t == "true" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "no" || t == "off") return false;
  return std::nullopt;
}

std::optional<double> parse_number(std::string_view text) {
  const auto t = unsigned_part(text);
  if (!t) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t->data(), t->data() + t->size(), v);
  if (ec != std::errc() || ptr != t->data() + t->size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  const auto t = unsigned_part(text);
  if (!t) return std::nullopt;
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(t->data(), t->data() + t->size(), v);
  if (ec != std::errc() || ptr != t->data() + t->size()) return std::nullopt;
  return v;
}

std::string range_text(double lo, double hi, std::string_view unit) {
  std::string out = std::isinf(hi) ? "at least " + format_number(lo)
                                   : "[" + format_number(lo) + ", " + format_number(hi) + "]";
  if (!unit.empty()) out += " " + std::string(unit);
  return out;
}

std::string join_names(std::span<const std::string_view> names) {
  std::string out;
  for (auto n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

Field::Field(std::string_view source, YAML::Node node, std::string path, YAML::Mark mark)
    : source_(source), node_(std::move(node)), path_(std::move(path)), mark_(mark) {}

void Field::fail(std::string_view message, std::string_view allowed) const {
  std::string out = where(source_, mark_) + ": " +
                    (path_.empty() ? "<top>" : excerpt(path_, 2 * kExcerptChars)) + ": " +
                    std::string(message);
  if (!allowed.empty()) out += " (allowed: " + std::string(allowed) + ")";
  throw Error(out);
}

Field Field::operator[](std::string_view key) const {
  const std::string full = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  if (!node_.IsMap()) return Field(source_, YAML::Node(YAML::NodeType::Undefined), full, mark_);
  const YAML::Node child = node_[std::string(key)];
  return Field(source_, child, full, mark_of(child, mark_));
}

const Field& Field::allow_keys(std::span<const std::string_view> allowed) const {
  if (!node_.IsMap()) fail(present() ? "expected a mapping" : "missing");
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      Field(source_, kv.first, path_, mark_of(kv.first, mark_)).fail("expected a plain key");
    const std::string& key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      Field(source_, kv.first, path_.empty() ? key : path_ + "." + key, mark_of(kv.first, mark_))
          .fail("unknown key", join_names(allowed));
    }
  }
  return *this;
}

const Field& Field::exact_keys(std::initializer_list<std::string_view> keys) const {
  allow_keys(keys);
  for (auto k : keys)
    if (!node_[std::string(k)].IsDefined()) (*this)[k].fail("missing");
  return *this;
}

std::vector<std::pair<std::string, Field>> Field::entries() const {
  if (!node_.IsMap()) fail(present() ? "expected a mapping" : "missing");
  std::vector<std::pair<std::string, Field>> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      Field(source_, kv.first, path_, mark_of(kv.first, mark_)).fail("expected a plain key");
    const std::string& key = kv.first.Scalar();
    out.emplace_back(key, Field(source_, kv.second, path_.empty() ? key : path_ + "." + key,
                                mark_of(kv.second, mark_of(kv.first, mark_))));
  }
  return out;
}

std::vector<Field> Field::items() const {
  if (!node_.IsSequence()) fail(present() ? "expected a list" : "missing");
  std::vector<Field> out;
  std::size_t i = 0;
  for (const auto& item : node_)
    out.emplace_back(source_, item, path_ + "[" + std::to_string(i++) + "]", mark_of(item, mark_));
  return out;
}

std::string Field::text() const {
  if (!node_.IsDefined()) fail("missing");
  if (node_.IsNull()) fail("missing value");
  if (!node_.IsScalar()) fail("expected a single value");
  return node_.Scalar();
}

std::string Field::nonempty_text() const {
  std::string t = text();
  if (t.empty()) fail("empty");
  return t;
}

double Field::number(double lo, double hi, std::string_view unit) const {
  const std::string t = text();
  const auto v = parse_number(t);
  if (!v) fail("'" + excerpt(t) + "' is not a number");
  if (*v < lo || *v > hi) fail(excerpt(t) + " is outside " + range_text(lo, hi, unit));
  return *v;
}

std::int64_t Field::integer(std::int64_t lo, std::int64_t hi) const {
  const std::string t = text();
  const auto v = parse_integer(t);
  if (!v) fail("'" + excerpt(t) + "' is not an integer");
  if (*v < lo || *v > hi)
    fail(excerpt(t) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return *v;
}

bool Field::boolean() const {
  const std::string t = text();
  const auto v = parse_bool(t);
  if (!v) fail("'" + excerpt(t) + "' is not a boolean", kBoolAllowed);
  return *v;
}

std::size_t Field::choice(std::span<const std::string_view> names) const {
  const std::string t = text();
  const auto it = std::find(names.begin(), names.end(), t);
  if (it == names.end()) fail("'" + excerpt(t) + "' is not allowed", join_names(names));
  return static_cast<std::size_t>(it - names.begin());
}

namespace {
bool marker_line(std::string_view line, std::string_view marker) {
  return line.substr(0, 3) == marker && (line.size() == 3 || line[3] == ' ' || line[3] == '\t');
}

// The line (0-based) where a second YAML document starts, if any: a '---' after content, or
// content after a '...'. (yaml-cpp's LoadAll finds them too, but loops forever on some
// malformed input: "\x2c a- a\n- b\n- b\n", found by the fleet_loader fuzz target.)
std::optional<int> second_document_line(std::string_view text) {
  bool content = false, ended = false;
  std::optional<int> marker;  // a second '---' seen: report the first content line after it
  int n = 0;
  for (std::size_t start = 0; start <= text.size(); ++n) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    start = end + 1;
    const std::size_t first = line.find_first_not_of(" \t");
    const bool blank = first == std::string_view::npos || line[first] == '#';
    if (marker_line(line, "---")) {
      if (content || ended) {
        if (!marker) marker = n;
        if (line.find_first_not_of(" \t", 3) != std::string_view::npos) return n;
        continue;
      }
      if (line.find_first_not_of(" \t", 3) != std::string_view::npos) content = true;
      continue;
    }
    if (marker_line(line, "...")) {
      ended = content || ended;
      continue;
    }
    if (blank || (!content && line[0] == '%')) continue;  // comments, directives
    if (marker) return n;
    if (ended) return n;
    content = true;
  }
  return marker;
}
}  // namespace

Field parse(std::string_view text, std::string_view source) {
  YAML::Node root;
  if (const auto line = second_document_line(text)) {
    YAML::Mark m = YAML::Mark();
    m.line = *line;
    m.column = 0;
    throw Error(where(source, m) + ": a second YAML document ('---'): a file holds one document");
  }
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw Error(where(source, e.mark) + ": YAML syntax error: " + e.msg);
  }
  try {
    check_duplicates(root, source);
  } catch (const YAML::Exception& e) {
    throw Error(where(source, e.mark) + ": YAML: " + e.msg);
  }
  return Field(source, root, std::string(), mark_of(root, YAML::Mark()));
}

}  // namespace tgf::yaml
