#pragma once
// One name <-> value table per enum that appears as text (YAML, summary.json, messages): the
// writer, the readers and the messages that list the allowed names all use the same table, so a
// name is spelled once. A table is a constexpr array of {value, name}, in the order messages list
// them.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace slungsim {

template <class Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

template <class Enum, std::size_t N>
using EnumNames = std::array<EnumName<Enum>, N>;

/// The name of `value` (empty if the table lacks it: a table that misses a value is a bug).
template <class Enum, std::size_t N>
constexpr std::string_view nameOf(const EnumNames<Enum, N>& table, Enum value) {
  for (const EnumName<Enum>& e : table) {
    if (e.value == value) return e.name;
  }
  return {};
}

/// The value named `name`, if the table has it.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> valueNamed(const EnumNames<Enum, N>& table, std::string_view name) {
  for (const EnumName<Enum>& e : table) {
    if (e.name == name) return e.value;
  }
  return std::nullopt;
}

/// Every name, in table order.
template <class Enum, std::size_t N>
std::vector<std::string> namesOf(const EnumNames<Enum, N>& table) {
  std::vector<std::string> out;
  for (const EnumName<Enum>& e : table) out.emplace_back(e.name);
  return out;
}

/// The names quoted for a message: "\"rod\", \"chain\" or \"cable\"".
template <class Enum, std::size_t N>
std::string quotedNames(const EnumNames<Enum, N>& table) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    out += (i == 0 ? "" : i + 1 == N ? " or " : ", ");
    out += '"';
    out += table[i].name;
    out += '"';
  }
  return out;
}

}  // namespace slungsim
