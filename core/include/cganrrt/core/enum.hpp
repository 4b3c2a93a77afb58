#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace cganrrt::core {

// Enums that appear in configs or on the command line provide, next to their declaration,
//   constexpr std::array<std::pair<E, std::string_view>, N> enum_names(E);
// found by argument-dependent lookup. These helpers convert both ways.
template <class E>
std::string_view enum_name(E value) {
  for (const auto& [v, name] : enum_names(E{})) {
    if (v == value) return name;
  }
  return "?";
}

template <class E>
std::optional<E> parse_enum(std::string_view text) {
  for (const auto& [v, name] : enum_names(E{})) {
    if (name == text) return v;
  }
  return std::nullopt;
}

// "a, b, c": the accepted names, for error messages.
template <class E>
std::string enum_choices() {
  std::string out;
  for (const auto& [v, name] : enum_names(E{})) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace cganrrt::core
