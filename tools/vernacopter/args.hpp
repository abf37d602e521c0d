#pragma once
// The options of a subcommand, declared once in a table: each entry gives the name, what value it
// takes, its line of --help and, for a number, its range. The scanner (`args`) accepts what the
// table has and nothing else, so a typo never silently changes what runs; the readers check a
// number against its table range and name the option and the range when it is out; `help_text`
// lays the table out under the command's own prose.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "output.hpp"

namespace vernacopter::cli {

/// The numbers an option takes: from `lo` to `hi` (`lo` itself excluded when `above`), whole
/// numbers only when `whole`; `unit` follows the bounds in a message (" s"), `note` the range.
struct range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool above = false, whole = false;
  std::string_view unit{}, note{};

  bool holds(double v) const {
    return (above ? v > lo : v >= lo) && v <= hi && (!whole || v == std::floor(v));
  }
  /// "must be positive", "must be between 0 and 3600 s", "must be a whole number from 1 to 100".
  std::string must_be() const {
    auto n = [&](double v) {
      if (whole && std::abs(v) < 1e18) return std::to_string(static_cast<long long>(v));
      std::string t = number(v);  // "1e15", not "1e+15"
      if (auto e = t.find("e+"); e != std::string::npos) t.erase(e + 1, 1);
      return t;
    };
    std::string s = "must be ";
    if (whole)
      s += "a whole number from " + n(lo) + " to " + n(hi);
    else if (above && lo == 0 && std::isinf(hi))
      s += "positive";
    else if (above)
      s += "above " + n(lo) + (std::isinf(hi) ? "" : " and at most " + n(hi));
    else if (std::isinf(hi))
      s += ">= " + n(lo);
    else
      s += "between " + n(lo) + " and " + n(hi);
    s += unit;
    if (!note.empty()) s += " (" + std::string(note) + ")";
    return s;
  }
};

inline constexpr double unbounded = std::numeric_limits<double>::infinity();
inline range positive(std::string_view unit = {}, std::string_view note = {}) {
  return {0, unbounded, true, false, unit, note};
}
inline range at_least(double lo, std::string_view unit = {}) {
  return {lo, unbounded, false, false, unit, {}};
}
inline range between(double lo, double hi, std::string_view unit = {}, std::string_view note = {}) {
  return {lo, hi, false, false, unit, note};
}
inline range whole(double lo, double hi) {
  return {lo, hi, false, true, {}, {}};
}

/// One option of a command. Without `value` it is a flag (`--json`), with it it takes one
/// (`--scenario NAME` or `--scenario=NAME`). `help` is its text in --help, lines split by '\n'
/// (empty: described in another option's text); `numbers` the range of a number option.
struct option {
  std::string_view name, value{}, help{};
  std::optional<range> numbers{};
};

using option_table = std::vector<option>;

/// A command's table from its parts, in the order of its --help (shared parts in between).
inline option_table joined(std::initializer_list<std::span<const option>> parts) {
  option_table t;
  for (auto p : parts) t.insert(t.end(), p.begin(), p.end());
  return t;
}

/// `head` (usage and prose, ending with "options:\n"), one entry per listed option, `tail`. The
/// help starts in `column`, or two spaces after a longer name.
inline std::string help_text(std::string_view head, std::span<const option> table,
                             std::string_view tail, std::size_t column = 23) {
  std::string out(head);
  for (const option& o : table) {
    if (o.help.empty()) continue;
    std::string left =
        "  " + std::string(o.name) + (o.value.empty() ? "" : " ") + std::string(o.value);
    left += std::string(left.size() < column ? column - left.size() : 2, ' ');
    out += left;
    for (char c : o.help) out += c == '\n' ? "\n" + std::string(column, ' ') : std::string(1, c);
    out += '\n';
  }
  return out += tail;
}

class args {
 public:
  /// Scans `argv` against `table`; invalid_argument for an option it does not have, a flag
  /// given a value, or an option without one.
  args(std::span<const std::string> argv, std::span<const option> table) : table_(table) {
    for (std::size_t i = 0; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      if (a == "-" || a.rfind("-", 0) != 0 || is_number(a)) {
        positional_.push_back(a);
        continue;
      }
      std::string key = a, value;
      bool has_value = false;
      if (auto eq = a.find('='); eq != std::string::npos) {
        key = a.substr(0, eq);
        value = a.substr(eq + 1);
        has_value = true;
      }
      const option* o = find(key);
      if (!o) throw std::invalid_argument("unknown option '" + key + "'");
      if (o->value.empty()) {
        if (has_value) throw std::invalid_argument(key + " takes no value");
        flags_.push_back(key);
      } else {
        if (!has_value) {
          if (i + 1 >= argv.size()) throw std::invalid_argument(key + " needs a value");
          value = argv[++i];
        }
        values_.emplace_back(key, value);
      }
    }
  }

  bool flag(std::string_view f) const {
    declared(f);
    for (const auto& s : flags_)
      if (s == f) return true;
    return false;
  }
  std::optional<std::string> value(std::string_view key) const {
    declared(key);
    for (auto it = values_.rbegin(); it != values_.rend(); ++it)
      if (it->first == key) return it->second;
    return std::nullopt;
  }
  /// The number given for `key`, or `fallback` (unchecked) when it is absent; invalid_argument
  /// naming the option for what is not a number or is outside the table's range.
  double number(std::string_view key, double fallback) const {
    auto v = value(key);
    if (!v) return fallback;
    const double d = parse(key, *v);
    if (const auto& r = declared(key).numbers; r && !r->holds(d))
      throw std::invalid_argument(std::string(key) + " " + r->must_be() + ", got '" + *v + "'");
    return d;
  }
  /// The `n` comma-separated numbers given for `key` ("1,2.5,-3"), or nothing when it is absent;
  /// invalid_argument naming the option for anything else (a number that is not finite too).
  std::optional<std::vector<double>> numbers(std::string_view key, std::size_t n) const {
    auto v = value(key);
    if (!v) return std::nullopt;
    std::vector<double> out;
    bool ok = true;
    for (std::size_t at = 0; ok;) {
      const std::size_t comma = std::min(v->find(',', at), v->size());
      const auto d = to_number(v->substr(at, comma - at));
      ok = d && std::isfinite(*d);
      out.push_back(d.value_or(0));
      if (comma == v->size()) break;
      at = comma + 1;
    }
    if (!ok || out.size() != n)
      throw std::invalid_argument(std::string(key) + " needs " + std::to_string(n) +
                                  " comma-separated numbers (" + std::string(declared(key).value) +
                                  "), got '" + *v + "'");
    return out;
  }
  /// A whole number in the table's range, or nothing when the option is absent; exact for every
  /// integer ("9223372036854775807"), and a number that is whole ("1e3") is taken too.
  std::optional<long long> whole(std::string_view key) const {
    auto v = value(key);
    if (!v) return std::nullopt;
    const range r = declared(key).numbers.value_or(
        cli::whole(static_cast<double>(std::numeric_limits<long long>::min()),
                   static_cast<double>(std::numeric_limits<long long>::max())));
    // The bounds as integers: a double's are inexact near 2^63.
    auto bound = [](double b) {
      return b >= 9.2e18    ? std::numeric_limits<long long>::max()
             : b <= -9.2e18 ? std::numeric_limits<long long>::min()
                            : static_cast<long long>(b);
    };
    const long long lo = bound(r.lo), hi = bound(r.hi);
    auto refuse = [&] {
      return std::invalid_argument(std::string(key) + " must be a whole number from " +
                                   std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
                                   *v + "'");
    };
    long long n = 0;
    const char* end = v->data() + v->size();
    const auto [ptr, ec] = std::from_chars(v->data(), end, n);
    if (ptr == end && ec == std::errc::result_out_of_range) throw refuse();
    if (ptr != end || ec != std::errc()) {
      const double d = parse(key, *v);
      // Whole and inside [lo, hi] before the cast: out of range it would be undefined.
      if (!(d >= static_cast<double>(lo) && d < static_cast<double>(hi) + 1.0) ||
          d != std::floor(d))
        throw refuse();
      n = static_cast<long long>(d);
    }
    if (n < lo || n > hi) throw refuse();
    return n;
  }
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  static bool is_number(const std::string& s) {
    return s.size() > 1 && (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.');
  }
  /// `v` as a number; invalid_argument naming `key` for what is none (an empty value too: "needs
  /// a number", not a confusing range error later).
  static double parse(std::string_view key, const std::string& v) {
    if (auto d = to_number(v)) return *d;
    throw std::invalid_argument(std::string(key) + " needs a number, got '" + v + "'");
  }
  /// All of `v` as a number ("1e3", "inf"), or nothing.
  static std::optional<double> to_number(const std::string& v) {
    std::size_t used = 0;
    try {
      const double d = std::stod(v, &used);
      if (used == v.size()) return d;
    } catch (const std::exception&) {
    }
    return std::nullopt;
  }
  const option* find(std::string_view key) const {
    for (const option& o : table_)
      if (o.name == key) return &o;
    return nullptr;
  }
  /// A read of an option the table lacks is the program's mistake, said as such.
  const option& declared(std::string_view key) const {
    if (const option* o = find(key)) return *o;
    throw std::logic_error("option " + std::string(key) + " is read but not declared");
  }
  std::span<const option> table_;
  std::vector<std::string> flags_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> positional_;
};

}  // namespace vernacopter::cli
