#pragma once
/// \file
/// An offer of plan/relax.hpp in the person's own words: the duration (or length) of the
/// command that set the window bound (or limit) the offer changes, and the same phrase with
/// the new value.
///
///     auto w = translate::reword("Get the key in the first 8 seconds.", given, offer, 0.7);
///     // w->was {"in the first 8 seconds"}, w->now {"in the first 17 seconds"}
///
/// What an offer changes is read off the two formulas (the same tree with windows moved, or a
/// one-component limit `z <= 3` moved; an offer that drops a conjunct has nothing to say). A
/// window bound is matched to the durations of the command (words.hpp's tokens and durations)
/// whose value the parser reads as that step (stl::steps_of_seconds: an F's start rounds up,
/// its end down, a G's the other way); a limit to the lengths written with a unit (m, cm, mm) of
/// its value. Nothing is returned, and the offer keeps its own wording, when a value is given by
/// more than one phrase, or when a part the offer keeps has the same value (the phrase may be that
/// part's too), or when no value is said at all: never a guess. A changed value said by no phrase
/// is left out (`all_said` false): the agent loop keeps such a rewording only when the offline
/// translator, given the new command, writes the offer's formula.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../stl/formula.hpp"
#include "../stl/parse_options.hpp"
#include "../text/number.hpp"
#include "words.hpp"

namespace vernacopter::translate {

struct reworded {
  /// The phrases as written and as changed, in the command's order: "in the first 8
  /// seconds", "in the first 17 seconds".
  std::vector<std::string> was, now;
  std::string command;  ///< the whole command with each phrase changed
  /// Every value the offer changes was said in the command. When not (a deadline the
  /// translator derived from a stay, say), the new command may mean a different spec: the
  /// caller translates it again and keeps it only if it gives the offer's formula.
  bool all_said = true;
  /// `"in the first 17 seconds" instead of "in the first 8 seconds"`, `; ` between phrases.
  std::string text() const {
    std::string out;
    for (std::size_t k = 0; k < was.size(); ++k)
      out += (k ? "; \"" : "\"") + now[k] + "\" instead of \"" + was[k] + '"';
    return out;
  }
};

namespace reword_detail {

/// A value the command may have said: a window's start or end (steps) or a limit (metres).
enum class what { start, end, length };
struct value {
  what kind = what::end;
  double v = 0;
  bool every = false;  ///< a bound of a G or R window (stl::steps_of_seconds)
  bool operator==(const value& o) const {
    return kind == o.kind && every == o.every &&
           std::abs(v - o.v) <= 1e-9 * std::max(1.0, std::abs(v));
  }
};
struct change {
  value from;
  double to = 0;
  bool operator==(const change& o) const {
    return from == o.from &&
           value{from.kind, to, from.every} == value{o.from.kind, o.to, o.from.every};
  }
};

/// x_i ≥ v or x_i ≤ v (a·x − b ≥ 0 with one component a_i): v, or nothing.
inline std::optional<double> limit_value(const stl::predicate& p) {
  const int i = p.axis();
  if (i < 0 || i > 2) return std::nullopt;
  return p.offset() / p.coefficient(i);
}

/// What `b` moves of `a` (and what it keeps), if b is a with windows or limits moved.
inline bool moved(const stl::formula& a, const stl::formula& b, std::vector<change>& changed,
                  std::vector<value>& kept) {
  const auto& x = a.node().value;
  const auto& y = b.node().value;
  if (x.index() != y.index()) return false;
  auto note = [&](what k, double from, double to, bool every = false) {
    if (value{k, from, every} == value{k, to, every})
      kept.push_back({k, from, every});
    else
      changed.push_back({{k, from, every}, to});
  };
  auto window = [&](const stl::interval& p, const stl::interval& q, bool every) {
    note(what::start, p.a, q.a, every);
    note(what::end, p.b, q.b, every);
  };
  return std::visit(
      [&](const auto& n) -> bool {
        using N = std::decay_t<decltype(n)>;
        const N& m = std::get<N>(y);
        if constexpr (std::is_same_v<N, stl::predicate>) {
          const auto u = limit_value(n), w = limit_value(m);
          if (a == b) {
            if (u) kept.push_back({what::length, *u});
            return true;
          }
          // The same face moved: the same component, the same direction.
          if (!u || !w || n.axis() != m.axis() ||
              (n.coefficient(n.axis()) > 0) != (m.coefficient(m.axis()) > 0))
            return false;
          note(what::length, *u, *w);
          return true;
        } else if constexpr (std::is_same_v<N, stl::nodes::negation<stl::formula>>) {
          return moved(n.child, m.child, changed, kept);
        } else if constexpr (std::is_same_v<N,
                                            stl::nodes::conjunction<std::vector<stl::formula>>> ||
                             std::is_same_v<N,
                                            stl::nodes::disjunction<std::vector<stl::formula>>>) {
          if (n.children.size() != m.children.size()) return false;
          for (std::size_t i = 0; i < n.children.size(); ++i)
            if (!moved(n.children[i], m.children[i], changed, kept)) return false;
          return true;
        } else if constexpr (std::is_same_v<N, stl::nodes::always<stl::formula>> ||
                             std::is_same_v<N, stl::nodes::eventually<stl::formula>>) {
          window(n.window, m.window, std::is_same_v<N, stl::nodes::always<stl::formula>>);
          return moved(n.child, m.child, changed, kept);
        } else {  // until, release
          window(n.window, m.window,
                 std::is_same_v<N, stl::nodes::release<stl::formula, stl::formula>>);
          return moved(n.left, m.left, changed, kept) && moved(n.right, m.right, changed, kept);
        }
      },
      x);
}

/// A duration or a length of the command: tokens [first, last), its value (seconds or
/// metres), and for a length the unit's metres.
struct phrase {
  std::size_t first = 0, last = 0;
  double v = 0;
  double unit = 1;
};

inline std::vector<phrase> durations(const std::vector<english::token>& t) {
  std::vector<phrase> out;
  english::reader r(t);
  for (std::size_t k = 0; k < t.size();) {
    r.pos = k;
    if (auto v = r.duration(); v && r.pos > k) {
      out.push_back({k, r.pos, *v, 1});
      k = r.pos;
    } else {
      ++k;
    }
  }
  return out;
}

/// The lengths written with a unit ("3 m", "150 cm"; a bare number may be anything).
inline std::vector<phrase> lengths(const std::vector<english::token>& t) {
  std::vector<phrase> out;
  english::reader r(t);
  for (std::size_t k = 0; k < t.size();) {
    r.pos = k;
    const auto v = r.number();
    const english::token* u = v ? r.at() : nullptr;
    const auto metres = u && u->kind == english::token_kind::word
                            ? english::reader::length_unit(u->text)
                            : std::nullopt;
    if (metres) {
      out.push_back({k, r.pos + 1, *v * *metres, *metres});
      k = r.pos + 1;
    } else {
      ++k;
    }
  }
  return out;
}

/// The shortest of v's decimals (up to three) that is v.
inline std::string decimal(double v) {
  for (int digits = 0; digits < 3; ++digits)
    if (std::abs(std::round(v * std::pow(10.0, digits)) - v * std::pow(10.0, digits)) < 1e-6)
      return text::format_fixed(v, digits);
  return text::format_fixed(v, 3);
}

/// The shortest decimal of seconds (whole, tenths, hundredths; `fewest` decimals at the least)
/// the parser reads as step `to`, if one is (`every`: a bound of a G or R window).
inline std::optional<std::string> seconds_text(int to, double dt, bool start, int fewest = 0,
                                               bool every = false) {
  for (int digits = fewest; digits <= 2; ++digits) {
    const double scale = std::pow(10.0, digits), exact = to * dt * scale;
    // A bound that rounds down (an F's end): the least value at this precision that reaches
    // `to`; one that rounds up (an F's start, a G's end), the greatest.
    const bool up = start != every;
    const double v = (up ? std::floor(exact + 1e-6) : std::ceil(exact - 1e-6)) / scale;
    if (v >= 0 && stl::steps_of_seconds(v, dt, start, every) == to)
      return text::format_fixed(v, digits);
  }
  return std::nullopt;
}

/// Words that open a time or limit phrase ("in the first 8 seconds", "within 10 s", "for 15
/// seconds", "below 3 m", "at least 1 m").
inline bool opens_phrase(const english::token& w) {
  static constexpr std::string_view words[] = {
      "in",   "within", "by",     "for",  "after", "before", "under", "until",  "till",
      "from", "at",     "during", "over", "below", "above",  "than",  "beneath"};
  return w.kind == english::token_kind::word &&
         std::find(std::begin(words), std::end(words), w.text) != std::end(words);
}

}  // namespace reword_detail

/// Whether a and b are one formula, limits equal to 1e-9 of their size (a limit loosened by
/// 110 × 0.01 m is 4.1 m give or take a rounding): what a translation of the reworded command
/// is checked against.
inline bool same_formula(const stl::formula& a, const stl::formula& b) {
  std::vector<reword_detail::change> changed;
  std::vector<reword_detail::value> kept;
  return reword_detail::moved(a, b, changed, kept) && changed.empty();
}

/// `command` (whose spec is `given`) with the window bounds and limits that `offer` changes
/// said in its own phrases (see the file comment), or nothing. `dt`: seconds per step;
/// `digits`: the fewest decimals of a time (0: whole seconds where they say the step).
inline std::optional<reworded> reword(std::string_view command, const stl::formula& given,
                                      const stl::formula& offer, double dt, int digits = 0) {
  using namespace reword_detail;
  if (!(dt > 0)) return std::nullopt;
  std::vector<change> changed;
  std::vector<value> kept;
  if (!moved(given, offer, changed, kept)) return std::nullopt;
  // One value moved in several places alike (a deadline said once for an F and its U).
  std::vector<change> distinct;
  for (const auto& c : changed)
    if (std::find(distinct.begin(), distinct.end(), c) == distinct.end()) distinct.push_back(c);
  if (distinct.empty()) return std::nullopt;
  const std::vector<english::token> t = english::tokenize(command);
  const std::vector<phrase> ds = durations(t), ls = lengths(t);
  struct edit {
    std::size_t begin, number, end;  // bytes: the phrase, its number, its end
    std::string now;
  };
  std::vector<edit> edits;
  bool all_said = true;
  for (const auto& c : distinct) {
    if (std::find(kept.begin(), kept.end(), c.from) != kept.end()) return std::nullopt;
    for (const auto& o : distinct)
      if (o.from == c.from && !(o == c)) return std::nullopt;  // one phrase, two new values
    const bool time = c.from.kind != what::length;
    const bool start = c.from.kind == what::start;
    const phrase* hit = nullptr;
    for (const auto& d : time ? ds : ls)
      if (time ? stl::steps_of_seconds(d.v, dt, start, c.from.every) == c.from.v
               : value{what::length, d.v} == c.from) {
        if (hit) return std::nullopt;  // more than once
        hit = &d;
      }
    if (!hit) {
      all_said = false;
      continue;
    }
    const english::token& unit_token = t[hit->last - 1];
    std::string now;
    if (time) {
      const auto v = seconds_text(static_cast<int>(c.to), dt, start, digits, c.from.every);
      if (!v) return std::nullopt;
      // The unit as written when it is one word of seconds ("8 s", "8 seconds"); else seconds.
      std::string unit = *v == "1" ? "second" : "seconds";
      if (hit->last - hit->first == 2 && english::reader::time_unit(unit_token.text) == 1.0 &&
          unit_token.text.size() <= 4)
        unit = unit_token.text;
      now = *v + " " + unit;
    } else {  // in the unit written
      now = decimal(c.to / hit->unit) + " " + unit_token.text;
    }
    // The phrase opens at the nearest such word up to three words back, in the same sentence.
    std::size_t open = hit->first;
    for (std::size_t back = 1; back <= 3 && back <= hit->first; ++back) {
      const english::token& w = t[hit->first - back];
      if (w.kind != english::token_kind::word) break;
      if (opens_phrase(w)) {
        open = hit->first - back;
        break;
      }
    }
    edits.push_back({t[open].begin, t[hit->first].begin, unit_token.end, now});
  }
  if (edits.empty()) return std::nullopt;
  std::sort(edits.begin(), edits.end(),
            [](const edit& a, const edit& b) { return a.begin < b.begin; });
  for (std::size_t k = 1; k < edits.size(); ++k)
    if (edits[k].begin < edits[k - 1].end) return std::nullopt;  // one phrase for two values
  reworded w;
  w.all_said = all_said;
  w.command = std::string(command);
  for (std::size_t k = edits.size(); k-- > 0;)
    w.command.replace(edits[k].number, edits[k].end - edits[k].number, edits[k].now);
  for (const auto& e : edits) {
    w.was.emplace_back(command.substr(e.begin, e.end - e.begin));
    w.now.push_back(std::string(command.substr(e.begin, e.number - e.begin)) + e.now);
  }
  return w;
}

}  // namespace vernacopter::translate
