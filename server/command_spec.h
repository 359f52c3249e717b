#pragma once
/// The command table: one declaration per verb gives everything about it.
///
/// After BlueSky's stack registry (STYLE.md anchor 4, item 10): verb, aliases, docs group, the
/// typed arguments (each bound to the member of the Command struct it fills), help text, an
/// example, and the handler. The handler's context type gives the scope: a SimulationContext
/// handler runs on the simulation thread between ticks (server/commands/*_commands.cpp), a
/// SessionContext handler in the control session at once (session_commands.cpp). The usage line
/// is generated from the arguments; the parser (command_parser.h), HELP, dispatch and
/// docs/commands.md all read this one table, so they cannot drift apart.
///
/// Checked at compile time (command_spec.cpp): every Command alternative has exactly one entry,
/// so a new struct without an entry (and so without a handler) does not build; every argument's
/// type fits the member it fills. tests/server/command_spec_test.cpp walks the table (help and
/// examples, unique names, usage, docs/commands.md); command_table_test.cpp applies every
/// example. docs/adding-a-command.md says how to add a verb.

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "server/argument.h"
#include "server/command.h"
#include "server/reply.h"

namespace tgf::server {

struct SimulationContext;  // server/commands/command_context.h
struct SessionContext;     // server/commands/session_commands.h

/// Where a verb is answered.
enum class Scope : std::uint8_t { simulation, session };

/// A short list held in place, so the table can be a constant expression.
template <class T, std::size_t N>
struct FixedList {
  constexpr FixedList() = default;
  constexpr FixedList(std::initializer_list<T> items) {
    for (const T& x : items) {
      if (count == N) throw "FixedList: too many items";  // a compile error in the table
      data[count++] = x;
    }
  }
  constexpr const T* begin() const { return data.data(); }
  constexpr const T* end() const { return data.data() + count; }
  constexpr std::size_t size() const { return count; }
  constexpr bool empty() const { return count == 0; }
  constexpr const T& operator[](std::size_t i) const { return data[i]; }
  constexpr const T& back() const { return data[count - 1]; }

  std::array<T, N> data{};
  std::size_t count = 0;
};

struct ArgSpec {
  std::string_view name{};  ///< as in the usage line ("callsign", "alt", "vs_fpm")
  ArgType type = ArgType::callsign;
  bool optional = false;  ///< may be omitted (only trailing arguments)
  bool repeats = false;   ///< the last argument may be given one or more times
  /// Stores one parsed value (monostate: omitted) into the member this argument fills.
  void (*assign)(Command&, const ArgValue&) = nullptr;
  /// The inverse: appends the member's value (monostate for an empty optional; every element
  /// of a repeating argument's vector). to_text() (command_text.h) writes lines from it.
  void (*extract)(const Command&, std::vector<ArgValue>& out) = nullptr;
};

struct CommandSpec {
  std::string_view verb{};                 ///< canonical name, upper case
  FixedList<std::string_view, 4> aliases{};  ///< other names, upper case
  std::string_view group{};                ///< section in the docs ("Traffic", "Autopilot", ...)
  FixedList<ArgSpec, 8> args{};
  std::string_view help{};     ///< one or two sentences, no newline
  std::string_view example{};  ///< a line that parses and, applied, answers OK

  // Filled by declare<handler>() from the handler's type:
  std::size_t alternative = 0;  ///< index of the verb's struct in Command
  Scope scope = Scope::simulation;
  Reply (*simulation)(const Command&, SimulationContext&) = nullptr;  ///< scope simulation
  Reply (*session)(const Command&, SessionContext&) = nullptr;        ///< scope session
  Command (*make)() = nullptr;  ///< a default-constructed struct of the verb

  /// "ALT callsign alt [vs_fpm]", generated from the arguments.
  std::string_view usage() const;
  std::size_t min_args() const;
  std::size_t max_args() const;  ///< SIZE_MAX when the last argument repeats
  /// The Command from one value per argument (monostate for an omitted optional one); a
  /// repeating last argument takes every value from its index on.
  Command build(std::span<const ArgValue> values) const;
};

/// Every command, in documentation order.
std::span<const CommandSpec> command_table();

/// The command called `name` (canonical or alias, any case; its first form), or nullptr.
const CommandSpec* find_command(std::string_view name);

/// The form of a verb that takes `given` arguments (CRE: 7 for a position, 3 for a runway); the
/// first form when none fits (its usage goes in the ARG_COUNT reply), nullptr for no such verb.
const CommandSpec* find_command_form(std::string_view name, std::size_t given);

/// The table entry of a command's verb.
const CommandSpec& spec_of(const Command& command);

/// The answer to HELP (verb empty: every verb; else that verb's usage, aliases and help).
Reply help_reply(std::string_view verb);

/// docs/commands.md, generated from the table.
std::string commands_markdown();

}  // namespace tgf::server
