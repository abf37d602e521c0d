#pragma once
// The path every spec-taking subcommand shares: load --scenario, read the input (SPEC words,
// '-' for standard input, or --reply FILE, '-' again for standard input), extract the spec from
// a reply, parse it against the scenario, and describe an error (caret or JSON) one way.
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

#include <nlohmann/json.hpp>

#include <vernacopter/agent/extract.hpp>
#include <vernacopter/io/bounded_read.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/caret.hpp>
#include <vernacopter/stl/measure.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>

#include "args.hpp"
#include "command.hpp"
#include "report_error.hpp"
#include "scenario_dirs.hpp"

namespace vernacopter::cli {

/// The options of the spec-taking commands that plan (`solve`, `simulate`): where the spec is
/// planned and where it comes from.
inline const option_table spec_input_options = {
    {"--scenario", "S", "a scenario name (reach_avoid, treasure_hunt) or a scenario JSON file"},
    {"--seconds", "", "bare numbers in time windows are seconds"},
    {"--reply", "FILE", "take the specification from this chat reply (`-`: standard input)"},
};

/// The scenario `name_or_file` (a name in scenario_dirs() or a file); the file's text goes to
/// `contents` when given.
inline std::optional<mission::scenario> load_scenario_arg(std::string_view command,
                                                          const std::string& name_or_file,
                                                          std::string* contents = nullptr) {
  try {
    return mission::load_scenario(mission::find_scenario(name_or_file, scenario_dirs()), contents);
  } catch (const mission::scenario_error& e) {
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

/// A specification that could not be read: a reply without one (line 0) or a parse error.
struct spec_error {
  std::string what;     ///< the whole message, with the position
  std::string message;  ///< without it
  int line = 0, column = 0;
  std::string found, expected;
  std::vector<std::string> suggestions;
  std::string caret;  ///< the offending line with a caret under the column; empty for line 0

  nlohmann::json to_json() const {
    return {{"line", line},   {"column", column},     {"message", message},
            {"found", found}, {"expected", expected}, {"suggestions", suggestions}};
  }
};

/// The specification of one run: its text (extracted when the input is a reply) and either
/// the formula (with what the parser doubts about it) or what is wrong with it.
struct spec_reading {
  std::string spec;
  std::optional<stl::formula> formula;
  std::optional<spec_error> error;
  std::vector<stl::parse_warning> warnings;

  /// Says each warning on stderr ("vernacopter solve: warning: line 1, column 9: ...") and,
  /// when `out` is given, lists them under "warnings" for --json readers.
  void report_warnings(std::string_view command, nlohmann::json* out) const {
    for (const auto& w : warnings)
      std::cerr << "vernacopter " << command << ": warning: " << w.what() << '\n';
    if (!out || warnings.empty()) return;
    auto& list = (*out)["warnings"] = nlohmann::json::array();
    for (const auto& w : warnings)
      list.push_back({{"line", w.line}, {"column", w.column}, {"message", w.message}});
  }
};

/// Extracts the spec from `input` when it is a chat reply, then parses it against `sc` (times
/// in steps unless suffixed with s, or all in seconds with `seconds`).
inline spec_reading read_spec(const std::string& input, bool is_reply, const mission::scenario& sc,
                              bool seconds) {
  spec_reading r;
  r.spec = input;
  if (is_reply) {
    try {
      r.spec = agent::extract_spec(input).spec;
    } catch (const agent::extract_error& e) {
      r.error = spec_error{e.what(), e.what(), 0, 0, "", "", {}, ""};
      return r;
    }
  }
  const stl::parse_options po = sc.parse_options(seconds);
  try {
    r.formula = stl::parse(r.spec, sc.scene(), po, &r.warnings);
  } catch (const stl::parse_error& e) {
    r.error = spec_error{
        e.what(),  e.message(),  e.line(),        e.column(),
        e.found(), e.expected(), e.suggestions(), stl::caret_text(r.spec, e.line(), e.column())};
  }
  return r;
}

/// Prints a usage error of `command` and gives the exit status for it.
inline int usage_error(std::string_view command, const std::string& why) {
  return report_error(command, why + " (see vernacopter " + std::string(command) + " --help)");
}

/// What a spec-taking command was given: the scenario and the input text, a spec or (with
/// --reply) a chat reply.
struct command_input {
  mission::scenario scenario;
  std::string text;
  bool is_reply = false;
};

/// Reads --scenario and the spec (SPEC words, '-' or --reply FILE) of `command`; nullopt when
/// they are missing or cannot be read, after saying why on stderr (exit with exit_usage).
inline std::optional<command_input> read_command_input(std::string_view command, const args& a) {
  const auto scenario_arg = a.value("--scenario");
  const auto reply_file = a.value("--reply");
  const auto& pos = a.positional();
  const char* wrong = nullptr;
  if (!scenario_arg)
    wrong = "--scenario is required";
  else if (reply_file && !pos.empty())
    wrong = "give either SPEC, '-' or --reply FILE, not both";
  else if (!reply_file && pos.empty())
    wrong = "no specification: give SPEC, '-' or --reply FILE";
  else if (pos.size() > 1 && std::find(pos.begin(), pos.end(), "-") != pos.end())
    wrong = "'-' (read standard input) cannot be combined with SPEC";
  if (wrong) {
    usage_error(command, wrong);
    return std::nullopt;
  }
  auto sc = load_scenario_arg(command, *scenario_arg);
  if (!sc) return std::nullopt;
  auto text = read_spec_input(command, reply_file, pos);
  if (!text) return std::nullopt;
  return command_input{std::move(*sc), std::move(*text), reply_file.has_value()};
}

/// The spec of a planning command (solve, simulate), read from `in` and recorded in its JSON
/// `out` as solve does: "spec" (a reply's, once found), "error" (where the parse failed) or the
/// "formula" and its "horizon"; the parser's warnings on stderr and in `out`; for text, the
/// scenario and formula lines on standard output.
struct planned_spec {
  std::optional<stl::formula> formula;
  std::string text;   ///< the formula as printed (stl::to_string against the scene)
  std::string error;  ///< without a formula: the message to end with (status invalid_spec)
};

inline planned_spec take_spec(std::string_view command, const command_input& in, bool seconds,
                              bool json, nlohmann::json& out) {
  const mission::scenario& sc = in.scenario;
  const spec_reading spec = read_spec(in.text, in.is_reply, sc, seconds);
  if (in.is_reply && (spec.formula || spec.error->line > 0)) out["spec"] = spec.spec;
  planned_spec r;
  if (spec.error) {
    const spec_error& e = *spec.error;
    if (e.line > 0) out["error"] = e.to_json();
    std::string where = e.caret;
    if (!where.empty()) where.pop_back();  // the caller ends the line
    r.error = json || where.empty() ? e.what : e.what + "\n" + where;
    return r;
  }
  spec.report_warnings(command, &out);
  r.formula = *spec.formula;
  r.text = stl::to_string(*r.formula, sc.scene());
  out["formula"] = r.text;
  out["horizon"] = stl::horizon(*r.formula);
  if (!json)
    std::cout << "scenario: " << sc.name << " (N = " << sc.steps() << " steps of "
              << cli::number(sc.dt) << " s)\nformula: " << r.text << '\n';
  return r;
}

}  // namespace vernacopter::cli
