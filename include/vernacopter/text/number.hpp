#pragma once
/// \file
/// `format_number`: the shortest text that reads back as the same double ("0.1", "1e-07",
/// "-3", "inf"). Every layer that writes numbers for people or for files (printed specs,
/// error messages, MPS/LP files, scenario errors, JSON answers) uses this one, so a number
/// looks the same everywhere and always round-trips.

#include <charconv>
#include <string>

namespace vernacopter::text {

/// Appends the shortest round-trip form of `v` to `out`.
inline void append_number(std::string& out, double v) {
  char buf[32];  // the longest shortest form ("-2.2250738585072014e-308") is 24 characters
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

/// The shortest round-trip form of `v`.
inline std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace vernacopter::text
