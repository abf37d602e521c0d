#pragma once
/// \file
/// Normalising the words of a command before the grammar reads them: contractions spelled out
/// ("don't", "do n't", "dont" → "do not"; "can't", "cannot" → "can not"), filler dropped
/// ("please", "robot,", "the drone should", "i want you to", "make sure to"), sentence marks
/// unified ("!" and "?" end a sentence like ".", "…" too, a dash "—" joins clauses like ","),
/// ordinals written as digits read as words ("2nd" → "second"), "&" read as "and", "then"
/// after a comparative and before an amount read as "than" ("no later then 40 s"), emoji and
/// stray marks ("#5", "*", curly quotes) dropped, "make sure you are" read as "be", and the
/// words after a deadline that only say it is one dropped ("in 10 seconds flat", "20 s tops").
/// Slips of speech: "like" before an amount and a hedge before a verb at a clause's start
/// dropped ("for like 5 s", "and like hover there"), words that sound alike read as meant
/// ("their" after a stay, "than" not after a comparative, "too" before an article, "in to"),
/// a function word said twice once ("the the").
/// Every token keeps the byte span of the words it came from, so a refusal still points into the
/// command as typed.
///
///     normalise(english::tokenize("Please don't enter the kitchen!"))
///     // "do" "not" "enter" "the" "kitchen" "."
///
/// The filler table is lexicon.hpp's (`lexicon::filler`): what is dropped is data, not code.

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "lexicon.hpp"
#include "words.hpp"

namespace vernacopter::translate {

namespace normalise_detail {

inline english::token word_like(const english::token& from, std::string text) {
  english::token t = from;
  t.kind = english::token_kind::word;
  t.text = std::move(text);
  return t;
}

/// "don't" → {"do", "not"}; nothing when `w` is no contraction.
inline std::vector<std::string> spell_out(std::string_view w) {
  for (const auto& [from, to] : lexicon::contractions)
    if (w == from) {
      std::vector<std::string> out;
      std::size_t b = 0;
      while (b <= to.size()) {
        std::size_t e = to.find(' ', b);
        if (e == std::string_view::npos) e = to.size();
        out.emplace_back(to.substr(b, e - b));
        b = e + 1;
      }
      return out;
    }
  if (w.size() > 3 && w.ends_with("n't")) return {std::string(w.substr(0, w.size() - 3)), "not"};
  if (w == "n't") return {"not"};
  if (w.size() > 2 && w.ends_with("'s")) return {std::string(w.substr(0, w.size() - 2))};
  if (w.size() > 3 && w.ends_with("'ll")) return {std::string(w.substr(0, w.size() - 3)), "will"};
  if (w.size() > 3 && w.ends_with("'re")) return {std::string(w.substr(0, w.size() - 3)), "are"};
  if (w.size() > 3 && w.ends_with("'ve")) return {std::string(w.substr(0, w.size() - 3)), "have"};
  if (w.size() > 2 && w.ends_with("'d")) return {std::string(w.substr(0, w.size() - 2)), "would"};
  return {};
}

inline bool is_word(const std::vector<english::token>& t, std::size_t i, std::string_view w) {
  return i < t.size() && t[i].kind == english::token_kind::word && t[i].text == w;
}

/// How many tokens from `i` on spell the words of `phrase`, or 0.
inline std::size_t phrase_at(const std::vector<english::token>& t, std::size_t i,
                             std::string_view phrase) {
  std::size_t k = 0, b = 0;
  while (b < phrase.size()) {
    std::size_t e = phrase.find(' ', b);
    if (e == std::string_view::npos) e = phrase.size();
    if (!is_word(t, i + k, phrase.substr(b, e - b))) return 0;
    ++k;
    b = e + 1;
  }
  return k;
}

/// Characters that carry no meaning in a command: emoji and pictographs, curly and stray
/// quotes, and the marks "#", "*", "~", "^", "|"... dropped. Not "&", "+", "<", ">", "=", "/",
/// "%", "@": a grammar may read those.
inline bool is_symbol(std::string_view c) {
  if (c == "#" || c == "*" || c == "~" || c == "^" || c == "'" || c == "[" || c == "]" ||
      c == "{" || c == "}" || c == "\\")
    return true;
  if (c.size() < 3) return false;
  const auto b0 = static_cast<unsigned char>(c[0]), b1 = static_cast<unsigned char>(c[1]),
             b2 = static_cast<unsigned char>(c[2]);
  if (b0 == 0xF0) return true;  // U+10000 and above: emoji
  if (b0 == 0xE2 && b1 == 0x80 && (b2 == 0x98 || b2 == 0x99 || b2 == 0x9C || b2 == 0x9D))
    return true;                                            // ‘ ’ “ ”
  if (b0 == 0xE2 && b1 >= 0x98 && b1 <= 0x9E) return true;  // U+2600-27BF: ☺ ✓ ✔ ❤
  if (b0 == 0xEF && b1 == 0xB8 && b2 == 0x8F) return true;  // variation selector
  return false;
}

/// Whether the word "then" at `i` is a misspelt "than": after a comparative and before an
/// amount ("no later then 40 s", "more then 2 m", "less then half a minute"). "then" as a
/// connective is never followed by a number after a comparative.
inline bool than_meant(const std::vector<english::token>& in, std::size_t i) {
  if (i == 0 || i + 1 >= in.size() || in[i - 1].kind != english::token_kind::word) return false;
  static constexpr std::string_view comparatives[] = {
      "later",   "earlier", "sooner", "more",    "less",    "fewer",  "longer",
      "shorter", "higher",  "lower",  "greater", "closer",  "nearer", "further",
      "farther", "faster",  "slower", "bigger",  "smaller", "taller"};
  bool comparative = false;
  for (auto c : comparatives) comparative = comparative || in[i - 1].text == c;
  if (!comparative) return false;
  const english::token& n = in[i + 1];
  return n.kind == english::token_kind::number ||
         (n.kind == english::token_kind::word &&
          (english::small_number_word(n.text) || n.text == "a" || n.text == "an" ||
           n.text == "half"));
}

/// Whether "than" at `i` is a misheard "then": not after a comparative ("higher than", "more
/// than", "other than"), where "than" is a word of its own ("go to X, than to Y").
inline bool then_meant(const std::vector<english::token>& in, std::size_t i) {
  if (i == 0) return false;
  const english::token& p = in[i - 1];
  if (p.kind == english::token_kind::punct) return p.text == ",";
  if (p.kind != english::token_kind::word) return false;
  for (std::string_view c : {"more", "less", "rather", "other", "else", "different", "sooner",
                             "later", "fewer", "worse", "better", "further", "farther"})
    if (p.text == c) return false;
  return !(p.text.size() > 3 && p.text.ends_with("er"));
}

/// Whether "their" at `i` is a misheard "there": after a verb of staying ("remain their for the
/// rest", "stay their until the end"), where no noun follows it.
inline bool there_meant(const std::vector<english::token>& in, std::size_t i,
                        const std::vector<english::token>& before) {
  if (before.empty() || before.back().kind != english::token_kind::word) return false;
  const std::string& v = before.back().text;
  bool staying = v == "remain" || v == "be";
  for (std::string_view d : lexicon::dwell_verbs)
    staying = staying || d.substr(0, d.find(' ')) == v;
  if (!staying) return false;
  if (i + 1 >= in.size() || in[i + 1].kind != english::token_kind::word) return true;
  for (std::string_view w : {"for", "until", "till", "and", "then", "forever", "while", "to", "at",
                             "after", "indefinitely", "from", "during", "through"})
    if (in[i + 1].text == w) return true;
  return false;
}

/// The first words of the phrases of `tables` (the verbs a table's phrases start with).
template <class... Tables>
std::vector<std::string_view> first_words(const Tables&... tables) {
  std::vector<std::string_view> out;
  auto add = [&](const auto& table) {
    for (std::string_view v : table) out.push_back(v.substr(0, v.find(' ')));
  };
  (add(tables), ...);
  return out;
}

/// Whether a verb of the grammar's tables (or a negation) starts at `i`: what a hedge before
/// it may be dropped for.
inline bool verb_at(const std::vector<english::token>& t, std::size_t i) {
  if (i >= t.size() || t[i].kind != english::token_kind::word) return false;
  static const auto firsts = first_words(
      lexicon::motion_verbs, lexicon::avoid_verbs, lexicon::stay_verbs, lexicon::dwell_verbs,
      lexicon::negations, lexicon::finish_verbs, lexicon::pickup_verbs);
  return std::find(firsts.begin(), firsts.end(), t[i].text) != firsts.end();
}

/// "make sure you are in X", "ensure that the drone is at X": "be in X" (not before a
/// negation, which is left for the grammar to refuse or read).
inline std::vector<english::token> be_phrases(std::vector<english::token> t) {
  static constexpr std::string_view phrases[] = {
      "make sure that you are",   "make sure you are",      "make sure that the drone is",
      "make sure the drone is",   "ensure that you are",    "ensure you are",
      "ensure that the drone is", "ensure the drone is",    "be sure that you are",
      "be sure you are",          "see to it that you are", "make sure it is",
      "make sure that it is"};
  std::vector<english::token> out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size();) {
    std::size_t k = 0;
    for (auto p : phrases) k = std::max(k, phrase_at(t, i, p));
    if (k > 0 && i + k < t.size() && !is_word(t, i + k, "not") && !is_word(t, i + k, "never")) {
      english::token be = word_like(t[i], "be");
      be.end = t[i + k - 1].end;
      out.push_back(std::move(be));
      i += k;
      continue;
    }
    out.push_back(std::move(t[i]));
    ++i;
  }
  return out;
}

/// Words after a deadline's time that only say it is one: "in under ten seconds flat", "within
/// 20 s tops", "by 30 seconds at the latest", "in 15 s or less" (dropped). Only after a
/// deadline word ("in", "within", "under", "by", "before") a few words back: "for 5 s max"
/// bounds a stay from above, which no dropped word may turn into a minimum.
inline std::vector<english::token> after_deadline(std::vector<english::token> t) {
  static constexpr std::string_view tails[] = {
      "flat",          "tops",   "max",       "maximum", "at most",   "at the most",
      "at the latest", "latest", "at latest", "or less", "or sooner", "or earlier"};
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1].kind != english::token_kind::word || !english::reader::time_unit(t[i - 1].text))
      continue;
    std::size_t k = 0;
    for (auto p : tails) k = std::max(k, phrase_at(t, i, p));
    if (k == 0) continue;
    bool deadline = false;
    for (std::size_t b = i - 1, n = 0; b-- > 0 && n < 5; ++n) {
      if (t[b].kind == english::token_kind::punct) break;
      for (std::string_view d : {"in", "within", "under", "by", "before"})
        deadline = deadline || is_word(t, b, d);
      if (is_word(t, b, "for")) break;
    }
    if (deadline)
      t.erase(t.begin() + static_cast<std::ptrdiff_t>(i),
              t.begin() + static_cast<std::ptrdiff_t>(i + k));
  }
  return t;
}

/// Whether a unit of time or length follows the number at `i` ("4 s", "two metres", "half a
/// minute"): the amount an approximation word is said of.
inline bool amount_at(const std::vector<english::token>& t, std::size_t i) {
  english::reader r(t);
  r.pos = i;
  const bool number = r.number().has_value() || r.length_with_unit().has_value();
  if (!number || r.pos == i) return false;
  if (r.pos > i && t[r.pos - 1].kind == english::token_kind::word &&
      english::reader::length_unit(t[r.pos - 1].text))
    return true;
  return r.done() ? false
                  : r.at()->kind == english::token_kind::word &&
                        (english::reader::time_unit(r.at()->text) ||
                         english::reader::length_unit(r.at()->text));
}

/// Words that only say an amount is not exact, dropped: before a number with its unit ("for
/// about 4 s", "around 2 m away"; "go around the pillar" keeps its word), and after a unit ("in
/// 10 s or so", "2 m give or take"). The amount said is the one read.
inline std::vector<english::token> approximate(std::vector<english::token> t) {
  std::vector<english::token> out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i].kind == english::token_kind::word) {
      bool approx = false;
      for (auto a : lexicon::approximations) approx = approx || t[i].text == a;
      if (approx && amount_at(t, i + 1)) continue;
      if (!out.empty() && out.back().kind == english::token_kind::word &&
          (english::reader::time_unit(out.back().text) ||
           english::reader::length_unit(out.back().text))) {
        std::size_t k = 0;
        for (auto p : lexicon::approximation_tails) k = std::max(k, phrase_at(t, i, p));
        if (k > 0) {
          i += k - 1;
          continue;
        }
      }
    }
    out.push_back(std::move(t[i]));
  }
  return out;
}

/// The drone as the object of "keep" ("keep the drone 1 m from X", "keep it under 2 m"), and
/// "let it" after a negation ("never let it go above 4 m"): said of the drone itself ("keep 1
/// m from X", "never go above 4 m"). And "go and see X" as "go see X" (a motion verb of two
/// words said with "and" between them). Not "go and wait at X": "then wait at X for T" is not
/// yet ordered after the goal before it (see the report of branch h33t).
inline std::vector<english::token> drone_verbs(std::vector<english::token> t) {
  std::vector<english::token> out;
  out.reserve(t.size());
  auto object_at = [&](std::size_t i) {
    std::size_t k = 0;
    for (auto o : lexicon::drone_objects) k = std::max(k, phrase_at(t, i, o));
    return k;
  };
  auto starts = [&](auto const& table, std::string_view first, std::string_view second) {
    for (std::string_view v : table) {
      const std::size_t sp = v.find(' ');
      const std::string_view a = v.substr(0, sp);
      if (second.empty() ? (a == first && sp == std::string_view::npos)
                         : (a == first && sp != std::string_view::npos &&
                            v.substr(sp + 1).substr(0, v.substr(sp + 1).find(' ')) == second))
        return true;
    }
    return false;
  };
  // The first word of a verb of `table` is `w`.
  auto verb_of = [&](const auto& table, const std::string& w) {
    for (std::string_view v : table)
      if (v.substr(0, v.find(' ')) == w) return true;
    return false;
  };
  // Where a clause starts: the words before it join clauses or carry nothing.
  auto clause_start = [&] {
    if (out.empty() || out.back().kind == english::token_kind::punct) return true;
    for (std::string_view c : {"and", "then", "so", "please", "just", "now", "also", "but"})
      if (out.back().text == c) return true;
    return false;
  };
  // the first word of a verb of the grammar, after a causative verb and the drone
  auto causes_verb = [&](const std::string& w) {
    return verb_of(lexicon::motion_verbs, w) || verb_of(lexicon::dwell_verbs, w) ||
           verb_of(lexicon::finish_heads, w) || verb_of(lexicon::stay_verbs, w) ||
           verb_of(lexicon::avoid_verbs, w) || verb_of(lexicon::pass_verbs, w) || w == "spend";
  };
  for (std::size_t i = 0; i < t.size(); ++i) {
    // "get yourself up into the goal", "take yourself to X": the verb said of the drone
    if ((is_word(t, i, "yourself") || is_word(t, i, "itself")) && !out.empty() &&
        out.back().kind == english::token_kind::word &&
        verb_of(lexicon::motion_verbs, out.back().text))
      continue;
    // "leave it there until the flight is over": the drone stays there
    if (is_word(t, i, "leave") && clause_start())
      if (const std::size_t k = object_at(i + 1); k > 0 && is_word(t, i + 1 + k, "there")) {
        out.push_back(word_like(t[i], "stay"));
        i += k;
        continue;
      }
    if (is_word(t, i, "keep"))
      if (const std::size_t k = object_at(i + 1);
          k > 0 && i + 1 + k < t.size() && t[i + 1 + k].kind != english::token_kind::punct) {
        out.push_back(std::move(t[i]));
        i += k;
        continue;
      }
    if ((is_word(t, i, "let") || is_word(t, i, "allow")) && !out.empty() &&
        (is_word(out, out.size() - 1, "never") || is_word(out, out.size() - 1, "not")))
      if (const std::size_t k = object_at(i + 1); k > 0) {
        i += k + (is_word(t, i + 1 + k, "to") ? 1 : 0);
        continue;
      }
    // "then have it fly to X", "get the drone to wait at Y", "let the drone spend 10 s in X":
    // "then fly to X", "wait at Y", "spend 10 s in X"
    // (not after a subject: "once you have it go to X" is an event, then a goal)
    const bool subject_before =
        !out.empty() && out.back().kind == english::token_kind::word &&
        std::find(std::begin(lexicon::subject_pronouns), std::end(lexicon::subject_pronouns),
                  out.back().text) != std::end(lexicon::subject_pronouns);
    if (!subject_before && i + 1 < t.size() && t[i].kind == english::token_kind::word &&
        std::find(std::begin(lexicon::causative_verbs), std::end(lexicon::causative_verbs),
                  t[i].text) != std::end(lexicon::causative_verbs))
      if (const std::size_t k = object_at(i + 1); k > 0) {
        const std::size_t v = i + 1 + k + (is_word(t, i + 1 + k, "to") ? 1 : 0);
        if (v < t.size() && t[v].kind == english::token_kind::word && causes_verb(t[v].text)) {
          i = v - 1;
          continue;
        }
      }
    // "end the flight there", "finish the mission there": "end there" (the place said last)
    if (!out.empty() && out.back().kind == english::token_kind::word) {
      bool head = false;
      const std::string two =
          out.size() >= 2 ? out[out.size() - 2].text + " " + out.back().text : std::string();
      for (std::string_view h : lexicon::finish_heads)
        head = head || out.back().text == h || two == h;
      std::size_t k = 0;
      for (std::string_view f : lexicon::flight_words)
        if (f != "it") k = std::max(k, phrase_at(t, i, f));
      if (head && k > 0 && is_word(t, i + k, "there")) {
        i += k - 1;
        continue;
      }
    }
    if ((is_word(t, i, "go") || is_word(t, i, "come")) && is_word(t, i + 1, "and") &&
        i + 2 < t.size() && t[i + 2].kind == english::token_kind::word) {
      const std::string& w = t[i + 2].text;
      const std::string_view go = t[i].text;
      if (starts(lexicon::motion_verbs, go, w)) {  // "go and see X": "go see X"
        out.push_back(std::move(t[i]));
        ++i;
        continue;
      }
    }
    out.push_back(std::move(t[i]));
  }
  return out;
}

/// A verb in the third person after an adverb of frequency or a negation ("make sure it never
/// flies above 5 m", "it should always stays"): the base form, as the grammar's tables spell
/// it, when that is the first word of one of its verbs ("never flies" → "never fly").
inline std::vector<english::token> third_person(std::vector<english::token> t) {
  static const auto verbs =
      first_words(lexicon::motion_verbs, lexicon::negated_verbs, lexicon::avoid_verbs,
                  lexicon::stay_verbs, lexicon::dwell_verbs, lexicon::leave_verbs);
  auto known = [&](const std::string& v) {
    return std::find(verbs.begin(), verbs.end(), v) != verbs.end();
  };
  for (std::size_t i = 1; i < t.size(); ++i) {
    const std::string& w = t[i].text;
    if (t[i].kind != english::token_kind::word || w.size() < 4 || w.back() != 's') continue;
    if (!(is_word(t, i - 1, "never") || is_word(t, i - 1, "not") || is_word(t, i - 1, "always") ||
          is_word(t, i - 1, "only") || is_word(t, i - 1, "ever")))
      continue;
    std::string base;
    if (w.ends_with("ies") && known(w.substr(0, w.size() - 3) + "y"))
      base = w.substr(0, w.size() - 3) + "y";  // flies
    else if (w.ends_with("es") && known(w.substr(0, w.size() - 2)))
      base = w.substr(0, w.size() - 2);  // goes, touches
    else if (known(w.substr(0, w.size() - 1)))
      base = w.substr(0, w.size() - 1);  // enters, leaves
    if (!base.empty()) t[i].text = base;
  }
  return t;
}

/// Distances said as a gap: "keep 30 cm between the drone and X" ("keep 30 cm from X"), and
/// a negated coming within one: "do not fly within 1 m of X", "never come within 2 m of X"
/// ("keep 1 m from X").
inline std::vector<english::token> distance_words(std::vector<english::token> t) {
  using english::token_kind;
  static constexpr std::string_view gap[] = {"between the drone and", "between you and",
                                             "between it and", "between yourself and",
                                             "between the robot and"};
  static constexpr std::string_view negation[] = {"never", "not", "do not", "does not"};
  static constexpr std::string_view approach[] = {"go",    "fly",   "come", "get",    "move",
                                                  "drift", "stray", "pass", "travel", "wander"};
  std::vector<english::token> out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (is_word(t, i, "between") && !out.empty() && out.back().kind == token_kind::word &&
        english::reader::length_unit(out.back().text)) {
      std::size_t k = 0;
      for (auto g : gap) k = std::max(k, phrase_at(t, i, g));
      if (k > 0) {
        english::token from = word_like(t[i], "from");
        from.end = t[i + k - 1].end;
        out.push_back(std::move(from));
        i += k - 1;
        continue;
      }
    }
    std::size_t n = 0;
    for (auto g : negation) n = std::max(n, phrase_at(t, i, g));
    if (n > 0 && i + n + 1 < t.size() && is_word(t, i + n + 1, "within")) {
      bool verb = false;
      for (auto a : approach) verb = verb || is_word(t, i + n, a);
      english::reader r(t);
      r.pos = i + n + 2;
      if (verb && r.length_with_unit() && is_word(t, r.pos, "of")) {
        english::token keep = word_like(t[i], "keep");
        keep.end = t[i + n + 1].end;
        out.push_back(std::move(keep));
        for (std::size_t k = i + n + 2; k < r.pos; ++k) out.push_back(t[k]);
        english::token from = word_like(t[r.pos], "from");
        out.push_back(std::move(from));
        i = r.pos;
        continue;
      }
    }
    out.push_back(std::move(t[i]));
  }
  return out;
}

}  // namespace normalise_detail

/// The normalised tokens of a tokenized command (see the file comment).
inline std::vector<english::token> normalise(const std::vector<english::token>& in) {
  using english::token_kind;
  using namespace normalise_detail;
  std::vector<english::token> t;
  t.reserve(in.size() + 8);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const english::token& x = in[i];
    if (x.kind == token_kind::word) {
      if (x.text == "then" && than_meant(in, i)) {
        t.push_back(word_like(x, "than"));
        continue;
      }
      // Slips a transcript makes of words that sound alike: "than" for "then" ("the blue room,
      // than the yellow room"), "their" for "there" after a stay, "too" for "to" before an
      // article ("fly too the goal"), "in to" for "into" before one, a word said twice ("to the
      // the goal").
      if (x.text == "than" && then_meant(in, i)) {
        t.push_back(word_like(x, "then"));
        continue;
      }
      if (x.text == "their" && there_meant(in, i, t)) {
        t.push_back(word_like(x, "there"));
        continue;
      }
      const bool article_next =
          is_word(in, i + 1, "the") || is_word(in, i + 1, "a") || is_word(in, i + 1, "an");
      if (x.text == "too" && article_next && !t.empty() && t.back().kind == token_kind::word) {
        t.push_back(word_like(x, "to"));
        continue;
      }
      if (x.text == "in" && is_word(in, i + 1, "to") &&
          (is_word(in, i + 2, "the") || is_word(in, i + 2, "a") || is_word(in, i + 2, "an"))) {
        english::token into = word_like(x, "into");
        into.end = in[i + 1].end;
        t.push_back(std::move(into));
        ++i;
        continue;
      }
      if (!t.empty() && t.back().kind == token_kind::word && t.back().text == x.text &&
          t.back().end < x.begin) {
        bool function_word = false;
        for (std::string_view f : {"the", "a", "an", "to", "at", "in", "on", "into", "of", "and",
                                   "then", "from", "with"})
          function_word = function_word || x.text == f;
        if (function_word) continue;  // "go to the the goal"
      }
      if (x.text == "w" && i + 2 < in.size() && in[i + 1].text == "/" && in[i + 1].begin == x.end &&
          in[i + 2].kind == token_kind::word && in[i + 2].begin == in[i + 1].end &&
          (in[i + 2].text == "o" || in[i + 2].text == "out")) {
        // "w/o", "w/out": the abbreviation of "without"
        english::token w = word_like(x, "without");
        w.end = in[i + 2].end;
        t.push_back(std::move(w));
        i += 2;
        continue;
      }
      if (auto parts = spell_out(x.text); !parts.empty()) {
        for (auto& p : parts)
          if (!p.empty()) t.push_back(word_like(x, std::move(p)));
        continue;
      }
      t.push_back(x);
    } else if (x.kind == token_kind::number && i + 1 < in.size() &&
               in[i + 1].kind == token_kind::word && in[i + 1].begin == x.end &&
               (in[i + 1].text == "st" || in[i + 1].text == "nd" || in[i + 1].text == "rd" ||
                in[i + 1].text == "th") &&
               x.value >= 1 && x.value <= static_cast<double>(lexicon::ordinals.size()) &&
               x.value == static_cast<double>(static_cast<int>(x.value))) {
      english::token o =
          word_like(x, std::string(lexicon::ordinals[static_cast<int>(x.value) - 1]));
      o.end = in[i + 1].end;
      t.push_back(std::move(o));
      ++i;
    } else if (x.kind == token_kind::punct && (x.text == "!" || x.text == "?")) {
      english::token p = x;
      p.text = ".";
      t.push_back(std::move(p));
    } else if (x.kind == token_kind::punct && (x.text == "(" || x.text == ")" || x.text == ":")) {
      english::token p = x;
      p.text = ",";
      t.push_back(std::move(p));
    } else if (x.kind == token_kind::other && is_symbol(x.text)) {
      // emoji, stray quotes and marks ("#5", "*", "~"): no meaning, dropped
    } else if (x.kind == token_kind::other && (x.text == "\xe2\x80\xa6")) {  // "…"
      english::token p = x;
      p.kind = token_kind::punct;
      p.text = ".";
      t.push_back(std::move(p));
    } else if (x.kind == token_kind::other &&
               (x.text == "\xe2\x80\x93" || x.text == "\xe2\x80\x94")) {  // "–", "—"
      english::token p = x;
      p.kind = token_kind::punct;
      p.text = ",";
      t.push_back(std::move(p));
    } else if (x.kind == token_kind::other && (x.text == "&" || x.text == "+")) {
      t.push_back(word_like(x, "and"));
    } else if (x.kind == token_kind::other && x.text == "/" && i > 0 && i + 1 < in.size() &&
               in[i - 1].kind == token_kind::word && in[i + 1].kind == token_kind::word &&
               in[i + 1].text != "s" && in[i + 1].text != "h" && in[i + 1].text != "sec") {
      // "pad a / pad f", "red/blue room": a choice (not "m/s", not "1/2")
      t.push_back(word_like(x, "or"));
    } else if ((x.text == "-" || x.text == "=") && i + 1 < in.size() &&
               in[i + 1].kind == token_kind::other && in[i + 1].text == ">") {
      // "key -> chest", "a => b": an order
      english::token o = word_like(x, "then");
      o.end = in[i + 1].end;
      t.push_back(std::move(o));
      ++i;
    } else if (x.kind == token_kind::other && x.text == "\xe2\x86\x92") {  // "→"
      t.push_back(word_like(x, "then"));
    } else if (x.kind == token_kind::punct && x.text == "-") {
      // A hyphen joins number words ("twenty-five"), makes a range of numbers ("obstacles
      // 1-7") and means nothing elsewhere ("off-limits").
      const bool numbers = i > 0 && i + 1 < in.size() && in[i - 1].kind == token_kind::word &&
                           in[i + 1].kind == token_kind::word &&
                           english::small_number_word(in[i - 1].text) &&
                           english::small_number_word(in[i + 1].text);
      const bool range = i > 0 && i + 1 < in.size() && in[i - 1].kind == token_kind::number &&
                         in[i + 1].kind == token_kind::number;
      if (numbers || range) t.push_back(x);
    } else {
      t.push_back(x);
    }
  }
  t = be_phrases(std::move(t));
  t = approximate(std::move(t));
  t = after_deadline(std::move(t));
  t = drone_verbs(std::move(t));
  // A particle after the thing moved goes back to its verb: "pick the key up" → "pick up the
  // key", "drop the box off at X" → "drop off the box at X".
  for (std::size_t i = 0; i + 2 < t.size(); ++i) {
    const std::string_view p = is_word(t, i, "pick") ? "up" : is_word(t, i, "drop") ? "off" : "";
    if (p.empty() || is_word(t, i + 1, p)) continue;
    for (std::size_t k = i + 2; k < t.size() && k <= i + 5; ++k) {
      if (t[k].kind != token_kind::word) break;
      if (t[k].text == p) {
        english::token part = t[k];
        t.erase(t.begin() + static_cast<std::ptrdiff_t>(k));
        t.insert(t.begin() + static_cast<std::ptrdiff_t>(i + 1), std::move(part));
        break;
      }
      if (t[k].text == "and" || t[k].text == "then" || t[k].text == "at" || t[k].text == "from")
        break;
    }
  }
  // Asides, then filler: dropped wherever they stand (the longest phrase first); a vocative
  // ("robot,", "drone:") only at the start of a sentence.
  {
    std::vector<english::token> kept;
    kept.reserve(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      std::size_t k = 0;
      for (auto f : lexicon::asides) k = std::max(k, phrase_at(t, i, f));
      // "at all" is an aside, "at all times" and "at all costs" are not
      if (k > 0 && is_word(t, i, "at") &&
          (is_word(t, i + k, "times") || is_word(t, i + k, "time") || is_word(t, i + k, "costs")))
        k = 0;
      // "i just want you to", "we simply need to": the request the filler drops
      if ((is_word(t, i, "just") || is_word(t, i, "simply") || is_word(t, i, "only")) &&
          !kept.empty() &&
          (is_word(kept, kept.size() - 1, "i") || is_word(kept, kept.size() - 1, "we")) &&
          (is_word(t, i + 1, "want") || is_word(t, i + 1, "need") || is_word(t, i + 1, "would")))
        k = 1;
      for (auto f : lexicon::intensifiers)
        if (k == 0 && is_word(t, i, f) && !kept.empty() && kept.back().kind == token_kind::word)
          for (auto g : lexicon::intensified) k = phrase_at(t, i + 1, g) > 0 ? 1 : k;
      if (k > 0)
        i += k - 1;
      else
        kept.push_back(std::move(t[i]));
    }
    t = std::move(kept);
  }
  std::vector<english::token> out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size();) {
    const bool sentence_start =
        out.empty() || (out.back().kind == token_kind::punct &&
                        (out.back().text == "." || out.back().text == "\n"));
    std::size_t take = 0;
    for (auto f : lexicon::filler) take = std::max(take, phrase_at(t, i, f));
    for (auto f : lexicon::closing_filler)
      if (std::size_t k = phrase_at(t, i, f);
          k > 0 && (i + k == t.size() || t[i + k].kind == token_kind::punct))
        take = std::max(take, k);
    if (sentence_start)
      for (auto f : lexicon::opening_filler) take = std::max(take, phrase_at(t, i, f));
    if (sentence_start)
      for (auto v : lexicon::labels)
        if (std::size_t k = phrase_at(t, i, v); k > 0) {
          if (is_word(t, i + k, "please")) ++k;  // "inspection round please:"
          if (i + k < t.size() && t[i + k].kind == token_kind::punct && t[i + k].text == ",")
            take = std::max(take, k + 1);
        }
    if (sentence_start)
      for (auto v : lexicon::vocatives)
        if (std::size_t k = phrase_at(t, i, v); k > 0 && i + k < t.size()) {
          const bool comma = t[i + k].kind == token_kind::punct && t[i + k].text == ",";
          take = std::max(take, comma ? k + 1 : k);
        }
    // "too" after a word at a phrase's end may be a misheard "two" ("avoid shelf too and shelf
    // three"): kept for grounding.hpp, which reads it after a numbered noun and drops it elsewhere
    if (take == 1 && is_word(t, i, "too") && !out.empty() && out.back().kind == token_kind::word &&
        (i + 1 == t.size() || t[i + 1].kind == token_kind::punct || is_word(t, i + 1, "and") ||
         is_word(t, i + 1, "or") || is_word(t, i + 1, "then")))
      take = 0;
    // A hedge at a clause's start, before a verb ("and like hover there", "like do not fly
    // above 2 m"): dropped ("things like shelves" keeps it)
    if (take == 0 && (sentence_start || (out.back().kind == token_kind::punct) ||
                      is_word(out, out.size() - 1, "and") || is_word(out, out.size() - 1, "so") ||
                      is_word(out, out.size() - 1, "then") || is_word(out, out.size() - 1, "but")))
      for (auto h : lexicon::hedges)
        if (std::size_t k = phrase_at(t, i, h); k > 0 && verb_at(t, i + k))
          take = std::max(take, k);
    if (take > 0) {
      i += take;
      continue;
    }
    // The progressive of a verb of position after "be" says where, as "be" does ("be sitting
    // on pad a", "be hovering over the goal"): the participle is dropped.
    // So after "i want it", "i need the drone" ("i want it parked at X").
    const bool wanted = out.size() >= 2 && out.back().kind == token_kind::word &&
                        (out.back().text == "it" || out.back().text == "drone") &&
                        (out[out.size() - 2].text == "want" || out[out.size() - 2].text == "need" ||
                         out[out.size() - 2].text == "like" || out[out.size() - 2].text == "the");
    // So after a verb of ending ("the flight should end sitting on pad d", "finish the
    // flight landed on X").
    auto ended = [&] {
      std::size_t k = out.size();
      for (std::string_view f : lexicon::flight_words) {  // "the flight", "your mission"
        std::size_t n = 1 + static_cast<std::size_t>(std::count(f.begin(), f.end(), ' '));
        if (f != "it" && n <= k && phrase_at(out, k - n, f) == n) {
          k -= n;
          break;
        }
      }
      for (std::string_view h : lexicon::finish_heads) {
        std::size_t n = 1 + static_cast<std::size_t>(std::count(h.begin(), h.end(), ' '));
        if (n <= k && phrase_at(out, k - n, h) == n) return true;
      }
      return false;
    };
    if (t[i].kind == token_kind::word && !out.empty() && out.back().kind == token_kind::word &&
        i + 1 < t.size() && t[i + 1].kind == token_kind::word &&
        std::find(std::begin(lexicon::position_participles),
                  std::end(lexicon::position_participles),
                  t[i].text) != std::end(lexicon::position_participles) &&
        std::find(std::begin(lexicon::position_particles), std::end(lexicon::position_particles),
                  t[i + 1].text) != std::end(lexicon::position_particles) &&
        (out.back().text == "be" || wanted || ended())) {
      ++i;
      continue;
    }
    // "red room, go": a "go" that is a clause of its own (after a comma, before its end) is
    // the signal to start, no verb of a clause
    if (t[i].kind == token_kind::word && t[i].text == "go" && !out.empty() &&
        out.back().kind == token_kind::punct && out.back().text == "," &&
        (i + 1 == t.size() || t[i + 1].kind == token_kind::punct)) {
      out.pop_back();
      ++i;
      continue;
    }
    // "pad a / pad f": a slash between two words is a choice
    if (t[i].text == "/" && !out.empty() && out.back().kind != token_kind::punct &&
        i + 1 < t.size() && t[i + 1].kind != token_kind::punct) {
      english::token o = t[i];
      o.kind = token_kind::word;
      o.text = "or";
      out.push_back(std::move(o));
      ++i;
      continue;
    }
    // A comma at the start of a sentence or after another is no separator.
    if (t[i].kind == token_kind::punct && t[i].text == "," &&
        (sentence_start || (out.back().kind == token_kind::punct && out.back().text == ","))) {
      ++i;
      continue;
    }
    out.push_back(t[i]);
    ++i;
  }
  return distance_words(third_person(std::move(out)));
}

}  // namespace vernacopter::translate
