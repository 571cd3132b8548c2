// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Names of enum values as written in YAML and printed in messages: one table per enum, declared
// next to the enum as a constexpr function found by argument-dependent lookup,
//   constexpr EnumTable<Color, 2> EnumNamesOf(Color) { return {{{"red", Color::kRed}, ...}}; }
// and read by EnumName / FindEnum here (the schema lists the names, the reader parses them).
#include <array>
#include <cstddef>
#include <string_view>
#include <type_traits>
#include <utility>

namespace orbitank {

template <class E, std::size_t N>
using EnumTable = std::array<std::pair<const char*, E>, N>;

/// An enum with a name table (EnumNamesOf(E) declared next to it).
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) { EnumNamesOf(e); };

/// Name of an enum value ("?" for a value without a name).
template <NamedEnum E>
const char* EnumName(E value) {
  for (const auto& [name, v] : EnumNamesOf(E{})) {
    if (v == value) return name;
  }
  return "?";
}

/// The value named `name`; false if there is none.
template <NamedEnum E>
bool FindEnum(std::string_view name, E* value) {
  for (const auto& [n, v] : EnumNamesOf(E{})) {
    if (name == n) {
      *value = v;
      return true;
    }
  }
  return false;
}

}  // namespace orbitank
