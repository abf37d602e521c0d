#pragma once
/// \file
/// The second-generation offline translator: plain English to STL over a scenario's objects,
/// deterministically and without a model, as a lifted pipeline with the language as data:
///
///     words.hpp      tokens with byte spans, numbers and durations
///     normalise.hpp  contractions, filler, sentence marks
///     grounding.hpp  the scene's objects found and lifted to placeholders
///     lexicon.hpp    the tables of words every rule reads (and the phrasings listed)
///     clauses.hpp    the grammar over lifted clauses, into a task
///     checks.hpp     contradictions in the task
///     feasibility.hpp  goals too far for their time or walled off: said, the spec kept
///     emission.hpp   the task as a formula built with the stl builders, and as sentences
///
///     mission::scenario s = ...;  // warehouse
///     translate::translation t = translate::translate("fly to the pickup via the gate", s);
///     // t.spec_text == "(outside(loading_gate) U[0s,40s] inside(loading_gate)) & ..."
///
/// Its first duty is never to give a wrong specification: what it cannot place it refuses,
/// naming the words by span (`unread`), and saying so when a question would settle it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../io/bounded_read.hpp"
#include "../mission/scenario.hpp"
#include "../stl/formula.hpp"
#include "../stl/parse.hpp"
#include "../stl/print_scene.hpp"
#include "checks.hpp"
#include "clauses.hpp"
#include "emission.hpp"
#include "feasibility.hpp"
#include "grounding.hpp"
#include "lexicon.hpp"
#include "normalise.hpp"
#include "words.hpp"

namespace vernacopter::translate {

/// The translator's answer.
struct translation {
  bool refused = false;
  /// The formula when translated, in steps.
  std::optional<stl::formula> spec;
  /// Mathematical syntax, every time in seconds with the `s` suffix; parses back with the
  /// scene's objects, dt and horizon as `spec`.
  std::string spec_text;
  /// The reply a language model would give: how it was read, then the spec in `<...>` (a
  /// refusal has no brackets).
  std::string text;
  /// How it was read, one sentence per goal, order, restriction and limit, in the grammar's
  /// own words: translating them again gives the same spec.
  std::vector<std::string> explanation;
  /// When refused: why, and the phrasings the translator knows.
  std::string reason;
  /// When refused: the words it could not place (may be empty when the words were read but
  /// mean something it refuses, such as a contradiction).
  std::vector<word_span> unread;
  /// When refused: whether the reason is a question a person could answer ("which room?").
  bool question = false;
  /// The words read as context or a reason, not as a task ("the paint is still wet"), each
  /// said back in `text` so that nothing is dropped unseen.
  std::vector<word_span> context;
  /// When translated: why the task cannot be flown though the words are clear (a goal too far
  /// for its deadline, or walled off by what is to be kept clear), said in `text` before the
  /// spec; the spec is kept so that the planner can prove it and offer the nearest plan.
  std::optional<std::string> infeasible;
};

namespace detail {

/// The refusal quotes the user's words, and the agent loop reads a reply's `<...>` or fenced
/// block as its spec: the quote is kept on one line with its angle brackets and backticks
/// turned into look-alikes, so that no quoted command can pass for a specification.
inline std::string inert(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\xe2\x80\xb9";  // ‹
    else if (c == '>')
      out += "\xe2\x80\xba";  // ›
    else if (c == '`')
      out += '\'';
    else if (c == '\n' || c == '\r' || c == '\t')
      out += ' ';
    else
      out += c;
  }
  return out;
}

}  // namespace detail

/// The longest command read (a longer one is refused unread).
inline constexpr std::size_t max_command_bytes = 64 * 1024;

/// Translates `command` over the objects of `s` (see the file comment).
inline translation translate(std::string_view command, const mission::scenario& s) {
  translation out;
  auto refuse = [&](std::string why, std::vector<word_span> unread, bool question) {
    out.refused = true;
    out.question = question;
    out.unread = std::move(unread);
    std::string words;
    for (const auto& u : out.unread)
      words += (words.empty() ? "'" : ", '") +
               std::string(command.substr(u.begin, u.end - u.begin)) + "'";
    out.reason =
        detail::inert(std::string(question ? "A question: " : "I cannot translate this: ") + why +
                      (words.empty() ? "" : " (I could not read " + words + ")")) +
        ".\n" + lexicon::phrasings();
    out.text = out.reason;
    return out;
  };
  if (command.size() > max_command_bytes)
    return refuse("the command is longer than the limit of 64 KiB", {}, false);
  if (command.find_first_not_of(" \t\r\n") == std::string_view::npos)
    return refuse("the command is empty", {}, false);
  const lifted l = lift(normalise(english::tokenize(command)), s);
  reading r = read_clauses(l, s);
  if (!r.error.empty()) return refuse(r.error, r.unread, r.question);
  if (auto why = contradiction(r.what, s)) return refuse(*why, {}, false);
  try {
    emitted e = emit(r.what, s);
    out.spec = e.formula;
    out.spec_text = stl::to_string_seconds(e.formula, s.scene(), s.dt);
    out.explanation = std::move(e.sentences);
  } catch (const emission_error& err) {
    return refuse(err.what(), {}, false);
  }
  // The spec must read back (solve --reply, the loops): many places times many windows can
  // outgrow what the parser takes.
  if (const std::size_t limit = stl::parse_options{}.max_length; out.spec_text.size() > limit) {
    const std::string why = "the specification of this command would be " +
                            std::to_string(out.spec_text.size()) +
                            " bytes long, over the limit of " + io::size_text(limit) +
                            " for a specification; ask for fewer places or time windows at once";
    out.spec.reset();
    out.spec_text.clear();
    out.explanation.clear();
    return refuse(why, {}, false);
  }
  for (const auto& x : out.explanation) out.text += x + "\n";
  out.context = std::move(r.context);
  for (const auto& c : out.context)
    out.text += detail::inert("Context, not read as a task: '" +
                              std::string(command.substr(c.begin, c.end - c.begin)) + "'.") +
                "\n";
  out.infeasible = infeasibility(r.what, s);
  if (out.infeasible)
    out.text += detail::inert("This cannot be flown as asked: " + *out.infeasible + ".") + "\n";
  out.text += "<" + out.spec_text + ">";
  return out;
}

}  // namespace vernacopter::translate
