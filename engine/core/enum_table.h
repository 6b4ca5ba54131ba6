// One string table per enumeration: every enum that reaches a file (run status, vertex kind,
// reject reason, engine, augmenter, …) is named in exactly one array of {value, name} rows,
// and both directions — to_string for writing, parse for reading options and logs — read
// that array, so a name cannot be spelled two ways in two places.
//
//   enum class Colour { Red, Green };
//   inline constexpr EnumName<Colour> kColourNames[] = {{Colour::Red, "red"}, {Colour::Green, "green"}};
//   name_of(kColourNames, Colour::Red) == "red";  parse_name(kColourNames, "green") == Colour::Green
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace drlab {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
constexpr std::string_view name_of(const EnumName<E> (&table)[N], E value) {
  for (const auto& row : table) {
    if (row.value == value) return row.name;
  }
  return "?";
}

template <class E, std::size_t N>
constexpr std::optional<E> parse_name(const EnumName<E> (&table)[N], std::string_view name) {
  for (const auto& row : table) {
    if (row.name == name) return row.value;
  }
  return std::nullopt;
}

// "a, b, c": the accepted names, for error messages and --help.
template <class E, std::size_t N>
std::string name_list(const EnumName<E> (&table)[N]) {
  std::string out;
  for (const auto& row : table) {
    if (!out.empty()) out += ", ";
    out += row.name;
  }
  return out;
}

}  // namespace drlab
