#pragma once
// One table of names per enumeration (docs/architecture.md "Names"): to_string, the YAML reader
// and writer, the CLI and its help all read the table, so every name is spelled once. The
// table of an enum is the specialisation EnumNames<E>, written next to the enum.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace platoon::core {

template <class E>
struct EnumNames;  // static constexpr std::pair<E, std::string_view> values[] = {...};

template <class E>
concept NamedEnum = requires {
  EnumNames<E>::values;
};

template <NamedEnum E>
constexpr std::string_view to_string(E e) noexcept {
  for (const auto& [value, name] : EnumNames<E>::values)
    if (value == e) return name;
  return "?";
}

template <NamedEnum E>
constexpr std::optional<E> from_string(std::string_view name) noexcept {
  for (const auto& [value, n] : EnumNames<E>::values)
    if (n == name) return value;
  return std::nullopt;
}

template <NamedEnum E>
std::vector<std::string_view> names_of() {
  std::vector<std::string_view> out;
  for (const auto& [value, name] : EnumNames<E>::values) out.push_back(name);
  return out;
}

// "a, b, c"
std::string join_names(const std::vector<std::string_view>& names, std::string_view sep = ", ");

// Levenshtein distance, for did-you-mean hints.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The known name closest to `got` when it is close enough to be a likely typo (distance at most
// max(2, |got|/3)); empty otherwise.
std::string closest_name(std::string_view got, const std::vector<std::string_view>& known);

// A number as validation messages print it (12 significant digits, no trailing zeros).
std::string number_text(double v);

// "must be one of a, b, c, got 'x' (did you mean 'y'?)": the one wording every named choice uses.
std::string one_of_message(std::string_view got, const std::vector<std::string_view>& known);

}  // namespace platoon::core
