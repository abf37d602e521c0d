#pragma once
// What `check` and `solve` share: loading --scenario, reading the spec text from SPEC words,
// '-' (standard input) or --reply FILE ('-' again for standard input), and showing where a
// spec's error is.
// Failures are printed as "vernacopter <command>: ..." and reported as an empty optional, so
// the caller exits with exit_usage.

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <vernacopter/io/bounded_read.hpp>
#include <vernacopter/plan/scenario.hpp>

#include "report_error.hpp"
#include "scenario_dirs.hpp"

namespace vernacopter::cli {

inline std::optional<plan::scenario> load_scenario_arg(std::string_view command,
                                                       const std::string& name_or_file) {
  try {
    return plan::load_scenario(plan::find_scenario(name_or_file, scenario_dirs()));
  } catch (const plan::scenario_error& e) {
    cli::report_error(command, e.what());
    return std::nullopt;
  }
}

/// Standard input and --reply files are read no further than this (the parser's default
/// parse_options::max_length, 64 KiB): /dev/zero or a 200 MB reply is refused, not buffered.
inline constexpr std::size_t max_input_bytes = 64 * 1024;

inline std::optional<std::string> read_spec_input(std::string_view command,
                                                  const std::optional<std::string>& reply_file,
                                                  const std::vector<std::string>& words) {
  std::string input;
  const bool from_stdin = reply_file ? *reply_file == "-" : (words.size() == 1 && words[0] == "-");
  if (from_stdin) {
    try {
      if (auto text = io::read_bounded(std::cin, max_input_bytes)) return text;
      report_error(command,
                   "standard input is larger than the limit of " + io::size_text(max_input_bytes));
    } catch (const io::read_error& e) {
      report_error(command, std::string("cannot read standard input: ") + e.what());
    }
    return std::nullopt;
  }
  if (reply_file) {
    try {
      return io::read_bounded_file(*reply_file, max_input_bytes, "reply file");
    } catch (const io::read_error& e) {
      report_error(command, e.what());
    }
    return std::nullopt;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) input += ' ';
    input += words[i];
  }
  return input;
}

/// The 1-based line `line` of `text` (without its newline).
inline std::string_view line_of(std::string_view text, int line) {
  std::size_t b = 0;
  for (int l = 1; l < line; ++l) {
    const std::size_t nl = text.find('\n', b);
    if (nl == std::string_view::npos) return {};
    b = nl + 1;
  }
  std::size_t e = text.find('\n', b);
  if (e == std::string_view::npos) e = text.size();
  if (e > b && text[e - 1] == '\r') --e;
  return text.substr(b, e - b);
}

/// The line with a caret under `column` (in code points); long lines are cut to a window
/// around it.
inline std::string caret_display(std::string_view line, int column) {
  std::vector<std::string_view> chars;  // one UTF-8 sequence each
  for (std::size_t i = 0; i < line.size();) {
    std::size_t n = 1;
    while (i + n < line.size() && (static_cast<unsigned char>(line[i + n]) & 0xC0) == 0x80) ++n;
    chars.push_back(line.substr(i, n));
    i += n;
  }
  const std::size_t at = static_cast<std::size_t>(column > 0 ? column - 1 : 0);
  constexpr std::size_t width = 100, before = 60;
  std::size_t from = 0, to = chars.size();
  if (chars.size() > width) {
    from = at > before ? at - before : 0;
    to = std::min(chars.size(), from + width);
  }
  std::string shown = from > 0 ? "..." : "", marks(from > 0 ? 3 : 0, ' ');
  for (std::size_t i = from; i < to; ++i) {
    shown += chars[i];
    if (i < at) marks += chars[i] == "\t" ? '\t' : ' ';
  }
  if (to < chars.size()) shown += "...";
  return "  " + shown + "\n  " + marks + "^\n";
}

}  // namespace vernacopter::cli
