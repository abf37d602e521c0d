#pragma once
/// \file
/// What a run of the VernaCopter loops (loop.hpp) reports: its configuration, the record of
/// every backend call, attempt and segment, and the run's outcome (`run_record`, written as
/// JSON by record.hpp); and the person a conversation talks to. Data and interfaces only, so
/// that reports and evaluations read records without the loops behind them.

#include <Eigen/Core>
#include <array>
#include <cctype>
#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "../io/bounded_read.hpp"
#include "../mission/path.hpp"
#include "../mission/task_check.hpp"
#include "../plan/problem.hpp"
#include "../text/names.hpp"
#include "backend.hpp"
#include "extract.hpp"
#include "prompts.hpp"

namespace vernacopter::agent {

enum class run_status {
  satisfied,
  infeasible,
  invalid_spec,
  limit,
  rejected,
  no_spec,
  transcript_exhausted,
  error,
  /// The task as given has no plan; a relaxation of it (plan/relax.hpp) was flown instead:
  /// never a success.
  relaxed
};

/// The statuses' names, in the order reports list them (eval/report.hpp).
inline constexpr text::name_table<run_status, 9> run_status_names{
    {{run_status::satisfied, "satisfied"},
     {run_status::infeasible, "infeasible"},
     {run_status::invalid_spec, "invalid_spec"},
     {run_status::limit, "limit"},
     {run_status::rejected, "rejected"},
     {run_status::no_spec, "no_spec"},
     {run_status::transcript_exhausted, "transcript_exhausted"},
     {run_status::error, "error"},
     {run_status::relaxed, "relaxed"}}};

constexpr std::string_view to_string(run_status s) {
  return text::name_of(run_status_names, s);
}

/// The first line of a run's reason: what ended it. The lines after it (the planner's diagnosis
/// of an infeasible spec) are logged where they arise, so a status line shows only this.
constexpr std::string_view headline(std::string_view reason) {
  return reason.substr(0, reason.find('\n'));
}

enum class approach { vernacopter, conventional };

/// The approaches' names, in the order reports list them.
inline constexpr text::name_table<approach, 2> approach_names{
    {{approach::vernacopter, "vernacopter"}, {approach::conventional, "conventional"}}};

constexpr std::string_view to_string(approach a) {
  return text::name_of(approach_names, a);
}

/// The approach called `name` (vernacopter, conventional), if there is one.
constexpr std::optional<approach> parse_approach(std::string_view name) {
  return text::parse_name(approach_names, name);
}

/// How bare numbers in a spec's windows read: our prompts ask for seconds; the recorded
/// corpus (and `stl::to_string`) writes steps.
enum class time_unit { seconds, steps };

inline constexpr text::name_table<time_unit, 2> time_unit_names{
    {{time_unit::seconds, "seconds"}, {time_unit::steps, "steps"}}};

constexpr std::string_view to_string(time_unit u) {
  return text::name_of(time_unit_names, u);
}

/// The time unit called `name` (seconds, steps), if there is one.
constexpr std::optional<time_unit> parse_time_unit(std::string_view name) {
  return text::parse_name(time_unit_names, name);
}

/// Which of the two checkers a run asks (--checkers, the Python module's `checkers`).
enum class checkers { none, syntax, semantic, both };

inline constexpr text::name_table<checkers, 4> checkers_names{{{checkers::none, "none"},
                                                               {checkers::syntax, "syntax"},
                                                               {checkers::semantic, "semantic"},
                                                               {checkers::both, "both"}}};

/// The checkers called `name` (none, syntax, semantic, both), if there are.
constexpr std::optional<checkers> parse_checkers(std::string_view name) {
  return text::parse_name(checkers_names, name);
}

/// The checkers of the two flags a run or a recording keeps.
constexpr checkers checkers_of(bool syntax, bool semantic) {
  return syntax && semantic ? checkers::both
         : syntax           ? checkers::syntax
         : semantic         ? checkers::semantic
                            : checkers::none;
}

constexpr bool asks_syntax(checkers c) {
  return c == checkers::syntax || c == checkers::both;
}

constexpr bool asks_semantic(checkers c) {
  return c == checkers::semantic || c == checkers::both;
}

struct run_config {
  agent::approach approach = approach::vernacopter;
  bool syntax_checker = true;
  bool semantic_checker = true;
  int max_nudges = 10;
  int syntax_rounds = 5;
  int semantic_rounds = 5;
  time_unit times = time_unit::seconds;
  chat_options chat;
  plan::options planner;
  prompt_set prompts;
  /// What happens, for a person watching (replies, specs, statuses); null: silent.
  std::ostream* log = nullptr;
  /// For a spec without a plan: compute the ranked relaxations (plan/relax.hpp), record
  /// them, give them to the model's repair round, offer them to the person.
  bool offer_relaxations = false;
  /// One-shot: fly the first offer (the run ends `relaxed`).
  bool take_first_relaxation = false;
};

/// The most backend calls one one-shot run with `c` can make: what an evaluation against a
/// paid endpoint announces before it starts. Each of the semantic checker's rounds (at least
/// one when it is on) asks the planning assistant once, may use every syntax round, and is
/// judged once; the nudges are shared by the whole run. A conversation has no such bound (the
/// person decides how long it lasts).
inline long max_one_shot_calls(const run_config& c) {
  const long syntax = c.syntax_checker ? c.syntax_rounds : 0;
  const long semantic = c.semantic_checker ? (c.semantic_rounds > 1 ? c.semantic_rounds : 1) : 0;
  const long asks = semantic > 0 ? semantic : 1;
  return asks * (1 + syntax) + semantic + c.max_nudges;
}

struct call_record {
  agent::purpose purpose = purpose::planner;
  int segment = 0;
  std::string reply;
  double seconds = 0;
  int tries = 1;
  std::optional<long> prompt_tokens, completion_tokens;
  std::string note;
};

/// One spec (or waypoint list) that the loop tried: parsed, repaired, planned, judged.
struct attempt_record {
  int segment = 0;
  std::string source;                 ///< planner, repair, syntax_checker
  std::string spec;                   ///< the text given to the parser
  std::string formula;                ///< normalised (stl::to_string), when it parsed
  std::string error;                  ///< why it did not parse
  std::vector<std::string> warnings;  ///< what the parser accepted but doubted (parse_warning)
  std::string repair;                 ///< the deterministic repair made after this attempt
  std::string planner_status;         ///< plan::status, empty if not planned
  std::string message;                ///< the planner's message (diagnosis included)
  double robustness = std::numeric_limits<double>::quiet_NaN();
  double planner_seconds = 0;
  std::string verdict;       ///< accepted, rejected, no_verdict, skipped; empty: not judged
  std::string verdict_text;  ///< the checker's reasoning
};

/// One relaxation offered for a spec without a plan (plan::relaxation, its plan left out).
struct offer_record {
  std::string kind, description, formula;  ///< formula: the whole relaxed spec, steps
  double change = 0;
  std::string unit;  ///< "s", "m"; empty for a dropped conjunct
  bool safety = false;
  double effort = std::numeric_limits<double>::quiet_NaN();
  double robustness = std::numeric_limits<double>::quiet_NaN();
  /// Without a model: the times the offer moves in the person's words (translate/reword.hpp),
  /// `"in the first 17 seconds" instead of "in the first 8 seconds"`; empty when not said.
  std::string words;
};

struct segment_record {
  int index = 0;
  std::string command;  ///< the person's words this segment plans
  std::string spec, formula;
  std::array<double, 3> start{}, start_velocity{};
  double time_offset = 0;  ///< seconds from the start of the run
  Eigen::MatrixXd states;  ///< 6 × (N+1), segment-local; empty for the conventional baseline
  mission::path path;      ///< segment-local times
  double robustness = std::numeric_limits<double>::quiet_NaN();
  mission::task_report tasks;
  std::string analysis;
  std::string verdict;
  bool accepted = false;
  std::string relaxation;  ///< the offer this segment flies instead of its command's spec
};

struct run_record {
  run_status status = run_status::error;
  std::string reason;
  bool backend_failed = false;  ///< the backend could not be used (bad URL, key, unreachable)
  std::string backend, model, mode, approach, scenario, times;
  bool syntax_checker = false, semantic_checker = false;
  std::string semantic_note;  ///< why the semantic checker did not run, when it did not
  std::vector<std::string> commands;
  conversation messages;  ///< the planning assistant's conversation
  std::vector<call_record> calls;
  std::vector<attempt_record> attempts;
  std::vector<segment_record> segments;  ///< accepted (conversation) / final (one-shot)
  /// The final result: the accepted segments end to end, or else the last planned one.
  std::string spec, formula;
  double dt = 0;
  Eigen::MatrixXd states;  ///< 6 × samples, all segments; empty for the conventional baseline
  mission::path path;
  double robustness = std::numeric_limits<double>::quiet_NaN();  ///< the least over segments
  bool goal_reaching = false, collision_free = false;
  std::vector<std::string> task_problems;
  std::string path_analysis;
  int llm_calls = 0, syntax_rounds = 0, semantic_rounds = 0, nudges = 0, repairs = 0;
  double seconds = 0, llm_seconds = 0, planner_seconds = 0;
  long prompt_tokens = 0, completion_tokens = 0;
  bool tokens_reported = false;
  /// The ranked offers for the last spec without a plan (run_config::offer_relaxations).
  std::vector<offer_record> relaxations;
  double relaxations_seconds = 0, first_offer_seconds = std::numeric_limits<double>::quiet_NaN();
  /// No offer and complete: a proof that none of the kinds of plan/relax.hpp exists.
  bool relaxations_complete = true;

  /// A satisfied plan that passes both task checks.
  bool success() const {
    return status == run_status::satisfied && goal_reaching && collision_free;
  }
};

/// The person in conversation mode.
class person {
 public:
  virtual ~person() = default;
  /// The person's next words; nothing: the session ends.
  virtual std::optional<std::string> say() = 0;
  /// Whether the person accepts this planned segment.
  virtual bool accept(const segment_record& s) = 0;
  /// For a command without a plan: which of the ranked `offers` (each shown already, with
  /// its path) to fly, or nothing to go back to the command.
  virtual std::optional<std::size_t> choose(const std::vector<offer_record>& offers) {
    (void)offers;
    return std::nullopt;
  }
};

/// A person at a terminal (or a pipe): `quit`, `exit` or the end of input end the session;
/// empty lines are skipped; y/yes and n/no answer the acceptance question. A line longer than
/// max_line_bytes (/dev/zero has no newline) is read no further: the session ends there and
/// error() says why.
class stream_person : public person {
 public:
  static constexpr std::size_t max_line_bytes = 64 * 1024;

  stream_person(std::istream& in, std::ostream& out) : in_(in), out_(out) {}
  std::optional<std::string> say() override {
    std::string line;
    for (;;) {
      out_ << "you> " << std::flush;
      if (!next(line)) {
        out_ << '\n';
        return std::nullopt;
      }
      const std::string t = detail::trim(line);
      if (t == "quit" || t == "exit") return std::nullopt;
      if (!t.empty()) return t;
    }
  }
  bool accept(const segment_record&) override {
    std::string line;
    for (;;) {
      out_ << "accept this path? [y/n] " << std::flush;
      if (!next(line)) return false;
      const std::string t = answer(line);
      if (t == "y" || t == "yes") return true;
      if (t == "n" || t == "no") return false;
    }
  }
  /// `y` the first offer, a number that offer, `n` none (back to the command).
  std::optional<std::size_t> choose(const std::vector<offer_record>& offers) override {
    std::string line;
    for (;;) {
      out_ << "fly offer 1? [y / n / a number 1-" << offers.size() << "] " << std::flush;
      if (!next(line)) return std::nullopt;
      const std::string t = answer(line);
      if (t == "y" || t == "yes")
        return offers.empty() ? std::nullopt : std::optional<std::size_t>(0);
      if (t == "n" || t == "no") return std::nullopt;
      if (!t.empty() && t.size() < 6 && t.find_first_not_of("0123456789") == std::string::npos) {
        const std::size_t k = std::stoul(t);
        if (k >= 1 && k <= offers.size()) return k - 1;
      }
    }
  }
  /// Why the input ended early (a line over the limit), or nothing.
  const std::optional<std::string>& error() const { return error_; }

 private:
  /// A reply to a question, trimmed and in lower case.
  static std::string answer(const std::string& line) {
    std::string t = detail::trim(line);
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t;
  }
  bool next(std::string& line) {
    if (error_) return false;
    const io::line_end e = io::read_line(in_, line, max_line_bytes);
    if (e == io::line_end::too_long)
      error_ = "a line is longer than the limit of " + io::size_text(max_line_bytes) +
               "; the conversation ended there";
    return e == io::line_end::newline || e == io::line_end::end;
  }

  std::istream& in_;
  std::ostream& out_;
  std::optional<std::string> error_;
};

}  // namespace vernacopter::agent
