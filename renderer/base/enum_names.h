// An enum's names, as written in files and messages, kept in one table per
// enum so that the name of a value and the value of a name cannot disagree.
// The table lists the names in the order of the enum's values, which must be
// 0, 1, 2 … (an enum class without initialisers). Header-only: path, which
// links nothing but GLM, uses it too.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace pathcast {

// The name of `value`, or `unknown` for a value beyond the table.
template <class E, std::size_t N>
constexpr std::string_view name_of(const std::string_view (&names)[N], E value, std::string_view unknown) {
  const auto i = static_cast<std::size_t>(value);
  return i < N ? names[i] : unknown;
}

// The value named `name`; none for a name not in the table.
template <class E, std::size_t N>
constexpr std::optional<E> value_of(const std::string_view (&names)[N], std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<E>(i);
  return std::nullopt;
}

}  // namespace pathcast
