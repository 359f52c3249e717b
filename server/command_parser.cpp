#include "server/command_parser.h"

#include <fmt/format.h>

#include "server/command_spec.h"

namespace tgf::server {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

ParseError arg_error(ErrorCode code, const CommandSpec& spec, std::string_view what) {
  return {code, fmt::format("{}. Usage: {}", what, spec.usage())};
}

}  // namespace

bool is_blank(std::string_view line) {
  for (char c : line) {
    if (!is_space(c)) return false;
  }
  return true;
}

std::vector<std::string_view> split_arguments(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  bool after_comma = false;  // a comma was seen since the last argument
  while (i < line.size()) {
    const char c = line[i];
    if (is_space(c)) {
      ++i;
    } else if (c == ',') {
      if (after_comma || out.empty()) out.emplace_back();  // ",," or a leading comma
      after_comma = true;
      ++i;
    } else {
      const std::size_t start = i;
      while (i < line.size() && !is_space(line[i]) && line[i] != ',') ++i;
      out.push_back(line.substr(start, i - start));
      after_comma = false;
    }
  }
  if (after_comma) out.emplace_back();  // a trailing comma leaves an empty last argument
  return out;
}

ParseResult parse_command(std::string_view line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto u = static_cast<unsigned char>(line[i]);
    if ((u < 0x20 && u != '\t') || u >= 0x7f) {
      return ParseError{ErrorCode::bad_line,
                        fmt::format("byte 0x{:02X} at column {} is not text", u, i + 1)};
    }
  }
  std::vector<std::string_view> words = split_arguments(line);
  if (words.empty() || (words.size() == 1 && words[0].empty())) {
    return ParseError{ErrorCode::unknown_verb, "empty line"};
  }
  const CommandSpec* spec = find_command(words[0]);
  if (spec == nullptr && words.size() >= 2) {
    // BlueSky's aircraft-first order: "KLM123 HDG 90".
    const CommandSpec* second = find_command(words[1]);
    if (second != nullptr && !second->args.empty() && second->args[0].type == ArgType::callsign) {
      std::swap(words[0], words[1]);
      spec = second;
    }
  }
  if (spec == nullptr) {
    std::string verb(words[0].substr(0, 32));
    return ParseError{ErrorCode::unknown_verb,
                      fmt::format("no command '{}' (HELP lists them)", verb)};
  }
  const std::size_t given = words.size() - 1;
  const CommandSpec* first_form = spec;
  spec = find_command_form(spec->verb, given);
  const std::size_t lo = spec->min_args(), hi = spec->max_args();
  if (given < lo || given > hi) {
    std::string range = lo == hi         ? fmt::format("{}", lo)
                        : hi == SIZE_MAX ? fmt::format("at least {}", lo)
                                         : fmt::format("{} to {}", lo, hi);
    return arg_error(
        ErrorCode::arg_count, *spec,
        fmt::format("{} takes {} argument{}, but {} {} given", spec->verb, range,
                    (lo == hi && lo == 1) ? "" : "s", given, given == 1 ? "was" : "were"));
  }
  std::vector<ArgValue> values(given);
  std::string why;
  for (std::size_t i = 0; i < given; ++i) {
    const ArgSpec& arg = spec->args[std::min(i, spec->args.size() - 1)];
    const std::string_view text = words[i + 1];
    if (text.empty()) {
      if (arg.optional) continue;  // stays monostate
      return arg_error(ErrorCode::bad_arg, *spec, fmt::format("{}: missing", arg.name));
    }
    if (!parse_argument(arg.type, text, values[i], why)) {
      if (spec != first_form)  // e.g. a truncated position CRE: the count error of the verb
        return arg_error(ErrorCode::arg_count, *first_form,
                         fmt::format("{} takes {} arguments, or {} ({}; {}: {}), but {} {} given",
                                     first_form->verb, first_form->min_args(), spec->min_args(),
                                     spec->usage(), arg.name, why, given,
                                     given == 1 ? "was" : "were"));
      return arg_error(ErrorCode::bad_arg, *spec, fmt::format("{}: {}", arg.name, why));
    }
  }
  values.resize(std::max(given, spec->args.size()));  // omitted trailing optionals: monostate
  return spec->build(values);
}

}  // namespace tgf::server
