#pragma once
/// \file
/// What the MPS and LP readers and writers share: the error a reader throws, the options a
/// writer takes, exact number text and name tables.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

#include "../text/number.hpp"

namespace vernacopter::milp {

/// A model file that cannot be read: names the 1-based line where reading stopped.
class format_error : public std::runtime_error {
 public:
  format_error(int line, const std::string& message)
      : std::runtime_error(describe(line, message)), line_(line), message_(message) {}
  /// 1-based line number; one past the last line for "unexpected end of file".
  int line() const noexcept { return line_; }
  /// The message without the "line N: " prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  static std::string describe(int line, const std::string& message) {
    std::string s = "line ";
    s += std::to_string(line);
    s += ": ";
    s += message;
    return s;
  }
  int line_;
  std::string message_;
};

/// What a reader accepted but doubts, at a 1-based line of the file.
struct file_warning {
  int line = 0;
  std::string message;
  friend bool operator==(const file_warning&, const file_warning&) = default;
};

/// How write_mps and write_lp render what not every reader agrees on.
struct write_options {
  /// false (default): the formats as specified, which read back into the same model and which
  /// HiGHS, CPLEX, Gurobi and SCIP read as meant.
  /// true: files that GLPK 5.0 and CBC 2.10 also read as meant, at the price of an exact round
  /// trip. MPS: a maximisation is written as the minimisation of the negated objective (GLPK
  /// rejects the OBJSENSE section and CBC ignores it), so readers report the optimum with the
  /// opposite sign. MPS and LP: a nonzero objective offset becomes a column fixed at 1 whose
  /// cost is the offset (GLPK reads the MPS objective RHS with the opposite sign of CBC and the
  /// standard; in LP files GLPK rejects objective constants and CBC drops them when minimising).
  bool portable = false;
};

namespace detail {

/// prefix followed by k ("C12"). Also keeps GCC 12's -Wrestrict false positive on
/// `"literal" + std::string&&` away.
inline std::string numbered(std::string_view prefix, std::size_t k) {
  std::string s(prefix);
  s += std::to_string(k);
  return s;
}

using text::format_number;

/// A whole token as a number: optional sign, decimal or exponent notation, "inf"/"infinity".
/// Anything left over makes it not a number.
inline std::optional<double> parse_number(std::string_view s) {
  if (s.empty()) return std::nullopt;
  bool negative = false;
  if (s.front() == '+' || s.front() == '-') {
    negative = s.front() == '-';
    s.remove_prefix(1);
    if (s.empty() || s.front() == '+' || s.front() == '-') return std::nullopt;
  }
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  // Out-of-range literals saturate rather than fail: files use "1e999" for infinity. Without
  // a negative exponent the literal overflowed, otherwise it underflowed.
  if (ec == std::errc::result_out_of_range && ptr == s.data() + s.size()) {
    auto e = s.find_first_of("eE");
    bool underflow = e != std::string_view::npos && e + 1 < s.size() && s[e + 1] == '-';
    v = underflow ? 0.0 : std::numeric_limits<double>::infinity();
  } else if (ec != std::errc{} || ptr != s.data() + s.size() || std::isnan(v)) {
    return std::nullopt;
  }
  return negative ? -v : v;
}

/// Values this large in a model file mean infinity (the CPLEX and MPS convention).
inline double infinity_clamp(double v) {
  constexpr double big = 1e30;
  if (v >= big) return std::numeric_limits<double>::infinity();
  if (v <= -big) return -std::numeric_limits<double>::infinity();
  return v;
}

/// Hands out names that are unique within one namespace (the rows of a file, or its columns).
/// A clash gets "_1", "_2", ... appended; an empty candidate becomes the fallback.
class name_table {
 public:
  /// Marks a name as taken without handing it out (keywords, names reserved for later).
  void reserve(const std::string& n) { used_.insert(n); }
  std::string unique(std::string candidate, std::string_view fallback) {
    if (candidate.empty()) candidate = std::string(fallback);
    if (used_.insert(candidate).second) return candidate;
    int& k = next_[candidate];
    for (;;) {
      std::string c = candidate + "_";
      c += std::to_string(++k);
      if (used_.insert(c).second) return c;
    }
  }

 private:
  std::unordered_set<std::string> used_;
  std::unordered_map<std::string, int> next_;
};

inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

}  // namespace detail
}  // namespace vernacopter::milp
