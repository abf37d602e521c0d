#pragma once
/// \file
/// The identifier rule shared by the spec language and the scenario files: letters, digits and
/// underscores, not starting with a digit (ASCII only). Object names in scenarios must be
/// identifiers so that specs can name them bare; the lexer reads names by the same rule and the
/// printer quotes any name that breaks it.

#include <algorithm>
#include <string_view>

namespace vernacopter::text {

constexpr bool is_identifier_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

constexpr bool is_identifier_char(char c) {
  return is_identifier_start(c) || (c >= '0' && c <= '9');
}

constexpr bool is_identifier(std::string_view s) {
  return !s.empty() && is_identifier_start(s.front()) &&
         std::all_of(s.begin(), s.end(), is_identifier_char);
}

}  // namespace vernacopter::text
