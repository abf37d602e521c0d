#pragma once
/// \file
/// The tokens of the specification language and the lexer that cuts text into them, one
/// token at a time (so an error late in the text never hides an earlier one). Positions are
/// 1-based lines and columns counted in Unicode code points; offsets are bytes.
///
/// Tokens: names `[A-Za-z_][A-Za-z0-9_]*`; numbers `12`, `4.5`, `.5`, `1e-3` (unsigned: a
/// minus is its own token), optionally suffixed `s` for seconds (`30s`); strings in single or
/// double quotes, on one line, without escapes; punctuation `( ) [ ] , . = + - *`; the
/// operators `&` `&&` `|` `||` `!` `~` `->` `>=` `<=` `>` `<` `==`. Whitespace, including
/// newlines, separates tokens and is otherwise ignored.

#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>

#include "../text/identifier.hpp"
#include "parse_error.hpp"

namespace vernacopter::stl {

enum class token_kind {
  end,
  name,
  number,
  string,
  lparen,
  rparen,
  lbracket,
  rbracket,
  comma,
  dot,
  assign,
  plus,
  minus,
  star,
  and_op,
  or_op,
  not_op,  // ! or ~
  arrow,
  ge,
  le,
  gt,
  lt,
  eq,
};

struct token {
  token_kind kind = token_kind::end;
  std::string_view text;  ///< as written (a string's text includes its quotes)
  std::size_t offset = 0;
  int line = 1;
  int column = 1;
  double value = 0;      ///< numbers: the value (without the `s`)
  bool seconds = false;  ///< numbers: written with an `s` suffix

  /// For a string token: the text between the quotes.
  std::string_view content() const {
    return kind == token_kind::string ? text.substr(1, text.size() - 2) : text;
  }
  /// How messages quote the token: 'text', or "end of input".
  std::string describe() const {
    if (kind == token_kind::end) return "end of input";
    std::string_view t = text.size() > 40 ? text.substr(0, 40) : text;
    return "'" + std::string(t) + (text.size() > 40 ? "...'" : "'");
  }
};

/// Longest name or string accepted; longer ones are reported rather than compared.
inline constexpr std::size_t max_name_length = 256;

class lexer {
 public:
  explicit lexer(std::string_view text) : text_(text) {}

  /// The next token; throws `parse_error` for a character that starts none.
  token next() {
    skip_space();
    token t;
    t.offset = pos_;
    t.line = line_;
    t.column = column_;
    if (pos_ >= text_.size()) {
      t.kind = token_kind::end;
      return t;
    }
    const char c = text_[pos_];
    auto single = [&](token_kind k, std::size_t n = 1) {
      t.kind = k;
      advance(n);
    };
    if (is_name_start(c)) {
      std::size_t n = 1;
      while (pos_ + n < text_.size() && is_name_char(text_[pos_ + n])) ++n;
      if (n > max_name_length)
        fail(t, "a name longer than " + std::to_string(max_name_length) + " characters",
             text_.substr(pos_, 40));
      single(token_kind::name, n);
    } else if (is_digit(c) || (c == '.' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
      lex_number(t);
    } else if (c == '"' || c == '\'') {
      std::size_t n = 1;
      while (pos_ + n < text_.size() && text_[pos_ + n] != c && text_[pos_ + n] != '\n') ++n;
      if (pos_ + n >= text_.size() || text_[pos_ + n] != c)
        fail(t, std::string("unterminated string: expected a closing ") + c + " on the same line",
             text_.substr(pos_, 1));
      if (n - 1 > max_name_length)
        fail(t, "a string longer than " + std::to_string(max_name_length) + " characters",
             text_.substr(pos_, 40));
      single(token_kind::string, n + 1);
    } else {
      const char d = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';
      switch (c) {
        case '(':
          single(token_kind::lparen);
          break;
        case ')':
          single(token_kind::rparen);
          break;
        case '[':
          single(token_kind::lbracket);
          break;
        case ']':
          single(token_kind::rbracket);
          break;
        case ',':
          single(token_kind::comma);
          break;
        case '.':
          single(token_kind::dot);
          break;
        case '+':
          single(token_kind::plus);
          break;
        case '*':
          single(token_kind::star);
          break;
        case '&':
          single(token_kind::and_op, d == '&' ? 2 : 1);
          break;
        case '|':
          single(token_kind::or_op, d == '|' ? 2 : 1);
          break;
        case '!':
          if (d == '=') fail(t, "'!=' is not supported: a formula compares with >= or <=", "!=");
          single(token_kind::not_op);
          break;
        case '~':
          single(token_kind::not_op);
          break;
        case '-':
          d == '>' ? single(token_kind::arrow, 2) : single(token_kind::minus);
          break;
        case '>':
          d == '=' ? single(token_kind::ge, 2) : single(token_kind::gt);
          break;
        case '<':
          d == '=' ? single(token_kind::le, 2) : single(token_kind::lt);
          break;
        case '=':
          d == '=' ? single(token_kind::eq, 2) : single(token_kind::assign);
          break;
        default:
          unexpected_character(t);
      }
    }
    t.text = text_.substr(t.offset, pos_ - t.offset);
    return t;
  }

 private:
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_name_start(char c) { return text::is_identifier_start(c); }
  static bool is_name_char(char c) { return text::is_identifier_char(c); }

  [[noreturn]] static void fail(const token& at, const std::string& message, std::string_view found,
                                const std::string& expected = "") {
    throw parse_error(message, at.line, at.column, at.offset, std::string(found), expected);
  }

  void advance(std::size_t n) {
    for (std::size_t i = 0; i < n && pos_ < text_.size(); ++i, ++pos_) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c == '\n') {
        ++line_;
        column_ = 1;
      } else if ((c & 0xC0) != 0x80) {  // UTF-8 continuation bytes share their character's column
        ++column_;
      }
    }
  }

  void skip_space() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v')
        advance(1);
      else
        break;
    }
  }

  void lex_number(token& t) {
    std::size_t n = 0;
    auto digits = [&] {
      while (pos_ + n < text_.size() && is_digit(text_[pos_ + n])) ++n;
    };
    digits();
    if (pos_ + n + 1 < text_.size() && text_[pos_ + n] == '.' && is_digit(text_[pos_ + n + 1])) {
      ++n;
      digits();
    } else if (pos_ + n < text_.size() && text_[pos_ + n] == '.' &&
               (pos_ + n + 1 >= text_.size() || !is_name_start(text_[pos_ + n + 1]))) {
      ++n;  // "35." is a number; "1.always" is 1 then a method call
    }
    if (pos_ + n < text_.size() && (text_[pos_ + n] == 'e' || text_[pos_ + n] == 'E')) {
      std::size_t m = n + 1;
      if (pos_ + m < text_.size() && (text_[pos_ + m] == '+' || text_[pos_ + m] == '-')) ++m;
      if (pos_ + m < text_.size() && is_digit(text_[pos_ + m])) {
        n = m;
        digits();
      }
    }
    const std::string_view digits_text = text_.substr(pos_, n);
    if (n > 64) fail(t, "a number longer than 64 characters", digits_text.substr(0, 40));
    double v = 0;
    auto res = std::from_chars(digits_text.data(), digits_text.data() + digits_text.size(), v);
    if (res.ec != std::errc() || res.ptr != digits_text.data() + digits_text.size())
      fail(t, "number " + std::string(digits_text) + " is out of range", digits_text);
    t.kind = token_kind::number;
    t.value = v;
    // A directly attached `s` (not the start of a longer name) marks seconds.
    if (pos_ + n < text_.size() && text_[pos_ + n] == 's' &&
        (pos_ + n + 1 >= text_.size() || !is_name_char(text_[pos_ + n + 1]))) {
      t.seconds = true;
      ++n;
    }
    advance(n);
  }

  [[noreturn]] void unexpected_character(const token& t) const {
    const auto c = static_cast<unsigned char>(text_[pos_]);
    std::size_t len = 1;
    if (c >= 0xF0)
      len = 4;
    else if (c >= 0xE0)
      len = 3;
    else if (c >= 0xC0)
      len = 2;
    if (pos_ + len > text_.size()) len = text_.size() - pos_;
    for (std::size_t i = 1; i < len; ++i)
      if ((static_cast<unsigned char>(text_[pos_ + i]) & 0xC0) != 0x80) len = i;
    const std::string_view ch = text_.substr(pos_, len);
    std::string hint;
    struct alias {
      std::string_view symbol, ascii;
    };
    static constexpr alias aliases[] = {{"\u2227", "&"},  {"\u2228", "|"},  {"\u00AC", "!"},
                                        {"\u2192", "->"}, {"\u21D2", "->"}, {"\u2265", ">="},
                                        {"\u2264", "<="}, {"\u2212", "-"},  {"\u201C", "\""},
                                        {"\u201D", "\""}, {"\u2018", "'"},  {"\u2019", "'"}};
    for (const auto& a : aliases)
      if (ch == a.symbol) hint = "; write " + std::string(a.ascii) + " instead";
    std::string shown;
    if (c < 0x20 || c == 0x7F) {
      static constexpr char hex[] = "0123456789ABCDEF";
      shown = std::string("\\x") + hex[c >> 4] + hex[c & 15];
    } else {
      shown = std::string(ch);
    }
    fail(t, "unexpected character '" + shown + "'" + hint, shown, "a formula");
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace vernacopter::stl
