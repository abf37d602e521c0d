#pragma once
/// \file
/// `{enum, name}` tables: one table per enum gives both its `to_string` and its parsing, so each
/// name is spelled once and the two directions cannot drift apart.
///
///     inline constexpr text::name_table<approach, 2> approach_names{
///         {{approach::vernacopter, "vernacopter"}, {approach::conventional, "conventional"}}};
///     constexpr std::string_view to_string(approach a) { return text::name_of(approach_names, a);
///     } text::parse_name(approach_names, "conventional");  // approach::conventional
///     text::parse_name(approach_names, "other");         // nullopt
///     text::unknown_name(approach_names, "--approach", "other")
///         // "--approach must be vernacopter or conventional, not 'other'"
///
/// A table lists the names in the order they are shown (reports, error messages).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace vernacopter::text {

template <class E>
struct named {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
using name_table = std::array<named<E>, N>;

/// The name of `v` in `t`; empty if the table lacks it (a value cast from an integer).
template <class E, std::size_t N>
constexpr std::string_view name_of(const name_table<E, N>& t, E v) {
  for (const auto& e : t)
    if (e.value == v) return e.name;
  return {};
}

/// The value called `name` in `t` (exact match), if there is one.
template <class E, std::size_t N>
constexpr std::optional<E> parse_name(const name_table<E, N>& t, std::string_view name) {
  for (const auto& e : t)
    if (e.name == name) return e.value;
  return std::nullopt;
}

/// The names of `t` in table order, joined by `sep`: "goal, obstacle, key" for messages.
template <class E, std::size_t N>
std::string joined_names(const name_table<E, N>& t, std::string_view sep = ", ") {
  std::string out;
  for (const auto& e : t) {
    if (!out.empty()) out += sep;
    out += e.name;
  }
  return out;
}

/// The names of `t` as a sentence lists them: "none, syntax, semantic or both".
template <class E, std::size_t N>
std::string listed_names(const name_table<E, N>& t) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? " or " : ", ";
    out += t[i].name;
  }
  return out;
}

/// The message for a name `t` lacks: "WHAT must be a, b or c, not 'NAME'".
template <class E, std::size_t N>
std::string unknown_name(const name_table<E, N>& t, std::string_view what, std::string_view name) {
  return std::string(what) + " must be " + listed_names(t) + ", not '" + std::string(name) + "'";
}

}  // namespace vernacopter::text
