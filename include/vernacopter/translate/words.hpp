#pragma once
/// \file
/// The words of a command, for the translator (translate.hpp): tokens with byte
/// offsets, numbers written as digits or words, durations and lengths with their units.
///
///     auto t = english::tokenize("Reach the goal within thirty seconds.");
///     // word "reach" [0,5), word "the", word "goal", word "within", word "thirty",
///     // word "seconds", punct "."
///     english::reader r(t);  r.pos = 4;
///     r.duration();          // 30 (seconds), r.pos now at "."
///
/// Words are lower-cased (ASCII) and keep their byte span in the command, so a refusal can
/// point at the words it could not place. Apostrophes inside words (' and U+2019) are kept as
/// `'`, so "don’t" reads as "don't". A number glued to letters ("30s", "150cm") is two tokens.
/// Bytes that are not ASCII letters, digits, blanks or the punctuation below are `other`
/// tokens, which no phrase accepts.

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vernacopter::translate::english {

/// `placeholder`: a grounded expression lifted out of the words (grounding.hpp); `value` is
/// the index of its reference.
enum class token_kind { word, number, punct, other, placeholder };

struct token {
  token_kind kind = token_kind::other;
  std::size_t begin = 0, end = 0;  ///< byte offsets into the command
  std::string text;                ///< lower-case word, the punctuation character, or the digits
  double value = 0;                ///< numbers
};

namespace detail {
inline bool is_alpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
inline bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
inline char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}
/// U+2019 (right single quotation mark) as UTF-8.
inline bool is_curly_apostrophe(std::string_view s, std::size_t i) {
  return i + 2 < s.size() + 0 && s.substr(i, 3) == "\xE2\x80\x99";
}
}  // namespace detail

/// Splits `s` into tokens. Blanks separate; a newline is a `punct` token "\n" (a line break
/// ends a sentence); double quotes and backticks are ignored (people quote names).
inline std::vector<token> tokenize(std::string_view s) {
  using namespace detail;
  std::vector<token> out;
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '"' || c == '`') {
      ++i;
      continue;
    }
    token t;
    t.begin = i;
    if (is_alpha(c) || c == '_') {
      while (i < n) {
        if (is_alpha(s[i]) || is_digit(s[i]) || s[i] == '_') {
          t.text += lower(s[i]);
          ++i;
        } else if (s[i] == '\'' && i + 1 < n && is_alpha(s[i + 1])) {
          t.text += '\'';
          ++i;
        } else if (is_curly_apostrophe(s, i) && i + 3 < n && is_alpha(s[i + 3])) {
          t.text += '\'';
          i += 3;
        } else {
          break;
        }
      }
      t.kind = token_kind::word;
    } else if (is_digit(c) || (c == '.' && i + 1 < n && is_digit(s[i + 1])) ||
               (c == '-' && i + 1 < n && (is_digit(s[i + 1]) || s[i + 1] == '.') &&
                (i == 0 || !(is_alpha(s[i - 1]) || is_digit(s[i - 1]))))) {
      std::size_t j = i;
      if (s[j] == '-') ++j;
      while (j < n && is_digit(s[j])) ++j;
      if (j + 1 < n && s[j] == '.' && is_digit(s[j + 1])) {
        ++j;
        while (j < n && is_digit(s[j])) ++j;
      }
      t.text = std::string(s.substr(i, j - i));
      if (t.text == "-" || t.text == "-.") {  // a lone minus: punctuation
        t.kind = token_kind::punct;
        t.text = "-";
        j = i + 1;
      } else {
        t.kind = token_kind::number;
        // Digits only: std::stod cannot fail here, but keep huge values finite.
        double v = 0, scale = 0;
        bool neg = false;
        for (std::size_t k = 0; k < t.text.size(); ++k) {
          const char d = t.text[k];
          if (d == '-')
            neg = true;
          else if (d == '.')
            scale = 1;
          else if (scale > 0)
            v += (d - '0') * (scale /= 10);
          else
            v = v * 10 + (d - '0');
        }
        t.value = std::isfinite(v) ? (neg ? -v : v) : 1e300;
      }
      i = j;
    } else if (c == '\n' || c == ',' || c == '.' || c == ';' || c == ':' || c == '!' || c == '?' ||
               c == '-' || c == '(' || c == ')') {
      t.kind = token_kind::punct;
      t.text = std::string(1, c);
      ++i;
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      // One UTF-8 character (or a run of stray continuation bytes).
      ++i;
      while (i < n && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;
      t.kind = token_kind::other;
      t.text = std::string(s.substr(t.begin, i - t.begin));
    } else {
      t.kind = token_kind::other;
      t.text = std::string(1, c);
      ++i;
    }
    t.end = i;
    out.push_back(std::move(t));
  }
  return out;
}

/// The words of the units of time and length, with seconds and metres per unit.
inline constexpr std::pair<std::string_view, double> time_units[] = {
    {"s", 1.0},    {"sec", 1.0},   {"secs", 1.0},    {"second", 1.0},  {"seconds", 1.0},
    {"min", 60.0}, {"mins", 60.0}, {"minute", 60.0}, {"minutes", 60.0}};
inline constexpr std::pair<std::string_view, double> length_units[] = {{"m", 1.0},
                                                                       {"meter", 1.0},
                                                                       {"meters", 1.0},
                                                                       {"metre", 1.0},
                                                                       {"metres", 1.0},
                                                                       {"cm", 0.01},
                                                                       {"centimeter", 0.01},
                                                                       {"centimeters", 0.01},
                                                                       {"centimetre", 0.01},
                                                                       {"centimetres", 0.01},
                                                                       {"mm", 0.001},
                                                                       {"millimeter", 0.001},
                                                                       {"millimeters", 0.001},
                                                                       {"millimetre", 0.001},
                                                                       {"millimetres", 0.001}};

/// The value of a number word below a hundred that stands alone ("seven", "twelve", "forty").
inline std::optional<int> small_number_word(std::string_view w) {
  static constexpr std::string_view ones[] = {
      "zero",     "one",     "two",     "three",     "four",     "five",    "six",
      "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",  "thirteen",
      "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen"};
  for (int i = 0; i < 20; ++i)
    if (w == ones[i]) return i;
  static constexpr std::string_view tens[] = {"twenty", "thirty",  "forty",  "fifty",
                                              "sixty",  "seventy", "eighty", "ninety"};
  for (int i = 0; i < 8; ++i)
    if (w == tens[i]) return 20 + 10 * i;
  return std::nullopt;
}

/// A cursor over tokens with the phrase helpers the grammar is written in.
struct reader {
  const std::vector<token>& t;
  std::size_t pos = 0;

  explicit reader(const std::vector<token>& tokens) : t(tokens) {}

  bool done() const { return pos >= t.size(); }
  const token* at(std::size_t k = 0) const { return pos + k < t.size() ? &t[pos + k] : nullptr; }
  bool is_word(std::string_view w, std::size_t k = 0) const {
    const token* x = at(k);
    return x && x->kind == token_kind::word && x->text == w;
  }
  bool is_punct(std::string_view p, std::size_t k = 0) const {
    const token* x = at(k);
    return x && x->kind == token_kind::punct && x->text == p;
  }
  /// Takes the words of `phrase` (space-separated) if they come next.
  bool phrase(std::string_view phrase) {
    std::size_t k = 0, b = 0;
    while (b < phrase.size()) {
      std::size_t e = phrase.find(' ', b);
      if (e == std::string_view::npos) e = phrase.size();
      if (!is_word(phrase.substr(b, e - b), k)) return false;
      ++k;
      b = e + 1;
    }
    pos += k;
    return true;
  }
  /// Takes the longest of `phrases` that comes next; returns its index or -1.
  int any(std::initializer_list<std::string_view> phrases) {
    int best = -1;
    std::size_t best_len = 0;
    int i = 0;
    for (auto p : phrases) {
      const std::size_t save = pos;
      if (phrase(p) && pos - save > best_len) {
        best = i;
        best_len = pos - save;
      }
      pos = save;
      ++i;
    }
    pos += best_len;
    return best;
  }

  /// A number: digits, or words ("seven", "twenty-five", "thirty five", "a hundred and
  /// twenty", "one and a half", "one point five", "half a", "a quarter of a"), "a"/"an"
  /// before a unit of time ("a minute").
  std::optional<double> number() {
    const std::size_t save = pos;
    if (const token* x = at(); x && x->kind == token_kind::number) {
      ++pos;
      double v = x->value;
      if (phrase("and a half")) v += 0.5;
      return v;
    }
    if (is_word("half")) {  // "half a minute"
      ++pos;
      if (is_word("a") || is_word("an")) {
        ++pos;
        return 0.5;
      }
      if (const token* u = at();
          u && u->kind == token_kind::word && (is_time_unit(u->text) || length_unit(u->text)))
        return 0.5;  // "half minute", "half metre"
      pos = save;
      return std::nullopt;
    }
    // "a minute". Not yet "a metre": it would make dev5.tsv:111 ("keep a metre from X while
    // you go get Y", meant until Y) read as the whole flight, the reading dev4.tsv:158 means
    // for the same "while" (a conflict of the sets' intents for the grammar to settle).
    if ((is_word("a") || is_word("an")) && at(1) && at(1)->kind == token_kind::word &&
        is_time_unit(at(1)->text)) {
      ++pos;
      return 1.0;
    }
    if (phrase("a quarter of a") || phrase("quarter of a")) {  // "a quarter of a minute"
      if (const token* u = at();
          u && u->kind == token_kind::word && (is_time_unit(u->text) || length_unit(u->text)))
        return 0.25;
      pos = save;
      return std::nullopt;
    }
    if (phrase("a hundred")) {
      double v = 100;
      if (auto rest = below_hundred_after_and()) v += *rest;
      return v;
    }
    const token* x = at();
    if (!x || x->kind != token_kind::word) return std::nullopt;
    auto first = small_number_word(x->text);
    if (!first) return std::nullopt;
    ++pos;
    double v = *first;
    if (*first >= 20 && *first % 10 == 0) {  // "twenty-five", "twenty five"
      const std::size_t s2 = pos;
      if (is_punct("-")) ++pos;
      if (const token* y = at(); y && y->kind == token_kind::word) {
        auto unit = small_number_word(y->text);
        if (unit && *unit >= 1 && *unit <= 9) {
          ++pos;
          v += *unit;
        } else {
          pos = s2;
        }
      } else {
        pos = s2;
      }
    }
    if (*first <= 9 && is_word("point") && at(1) && at(1)->kind == token_kind::word) {
      // "one point five": a digit word after "point"
      if (auto d = small_number_word(at(1)->text); d && *d <= 9) {
        pos += 2;
        return v + *d / 10.0;
      }
    }
    if (*first >= 1 && *first <= 9 && is_word("hundred")) {
      ++pos;
      v *= 100;
      if (auto rest = below_hundred_after_and()) v += *rest;
    }
    if (phrase("and a half")) v += 0.5;
    return v;
  }

  static bool is_time_unit(std::string_view w) { return time_unit(w).has_value(); }
  /// Seconds per unit word, or nullopt.
  static std::optional<double> time_unit(std::string_view w) {
    for (const auto& [word, seconds] : time_units)
      if (w == word) return seconds;
    return std::nullopt;
  }
  /// Metres per unit word, or nullopt.
  static std::optional<double> length_unit(std::string_view w) {
    for (const auto& [word, metres] : length_units)
      if (w == word) return metres;
    return std::nullopt;
  }

  /// A unit of time if one comes next (taken), in seconds per unit.
  std::optional<double> take_time_unit() {
    if (const token* x = at(); x && x->kind == token_kind::word)
      if (auto u = time_unit(x->text)) {
        ++pos;
        return u;
      }
    return std::nullopt;
  }

  /// A duration in seconds: a number and a unit ("30 s", "thirty seconds", "half a minute",
  /// "1.5 minutes", "a minute and a half", "1 minute 10 seconds"). `unit_missing` is set, and
  /// the number returned, when a number has no unit: the caller may take the unit of a later
  /// number ("between 10 and 20 seconds") or refuse.
  std::optional<double> duration(bool* unit_missing = nullptr) {
    const std::size_t save = pos;
    auto v = number();
    if (!v) return std::nullopt;
    auto u = take_time_unit();
    if (!u) {
      if (unit_missing) {
        *unit_missing = true;
        return v;
      }
      pos = save;
      return std::nullopt;
    }
    if (unit_missing) *unit_missing = false;
    double secs = *v * *u;
    if (phrase("and a half")) secs += 0.5 * *u;
    if (*u == 60.0) {  // "1 minute (and) 10 seconds"
      const std::size_t s2 = pos;
      if (is_word("and")) ++pos;
      if (auto extra = number()) {
        if (auto u2 = take_time_unit(); u2 && *u2 == 1.0) {
          secs += *extra;
          return secs;
        }
      }
      pos = s2;
    }
    return secs;
  }

  /// A length in metres: a number with an optional unit (metres when none is given).
  std::optional<double> length() {
    const std::size_t save = pos;
    auto v = number();
    if (!v) return std::nullopt;
    if (auto metres = unit_after(*v)) return metres;
    if (const token* x = at(); x && x->kind == token_kind::word && time_unit(x->text)) {
      pos = save;  // "below 3 seconds" is no length
      return std::nullopt;
    }
    return v;
  }

  /// A length said with its unit ("2 m", "30 cm", "a metre", "half a metre", "a half metre",
  /// "a metre and a half"), in metres; nothing is taken without a unit.
  std::optional<double> length_with_unit() {
    const std::size_t save = pos;
    double f = 0;  // a unit said with an article
    if (phrase("half a") || phrase("a half") || phrase("half of a"))
      f = 0.5;
    else if (phrase("a") || phrase("one"))
      f = 1;
    if (f > 0)
      if (auto metres = unit_after(f)) return metres;
    pos = save;
    if (auto v = number())
      if (auto metres = unit_after(*v)) return metres;
    pos = save;
    return std::nullopt;
  }

 private:
  /// `v` in the length unit next, taken with "and a half" after it ("a metre and a half").
  std::optional<double> unit_after(double v) {
    const token* x = at();
    if (!x || x->kind != token_kind::word) return std::nullopt;
    auto u = length_unit(x->text);
    if (!u) return std::nullopt;
    ++pos;
    double metres = v * *u;
    if (phrase("and a half")) metres += 0.5 * *u;
    return metres;
  }
  std::optional<double> below_hundred_after_and() {
    const std::size_t save = pos;
    if (is_word("and")) ++pos;
    const token* x = at();
    if (x && x->kind == token_kind::word) {
      if (auto a = small_number_word(x->text); a && *a > 0) {
        ++pos;
        double v = *a;
        if (*a >= 20 && *a % 10 == 0) {
          const std::size_t s2 = pos;
          if (is_punct("-")) ++pos;
          if (const token* y = at(); y && y->kind == token_kind::word) {
            auto u = small_number_word(y->text);
            if (u && *u >= 1 && *u <= 9) {
              ++pos;
              v += *u;
            } else {
              pos = s2;
            }
          } else {
            pos = s2;
          }
        }
        return v;
      }
    }
    pos = save;
    return std::nullopt;
  }
};

}  // namespace vernacopter::translate::english
