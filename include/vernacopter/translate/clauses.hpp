#pragma once
/// \file
/// The grammar over lifted clauses: a lifted command (grounding.hpp) read into a `task` —
/// goals with their windows and dwells, the order between them, avoidance (always, in a
/// window, or until an event), containment and limits. The words each rule accepts are the
/// tables of lexicon.hpp; this header holds only the shapes:
///
/// - goal:        [then-word] VERB [particle] [locative] PLACES [via PLACES] [TIME] [dwell]
///                PLACES: P, P and P (all), P or P (a choice), P then P (an order), with
///                "in this order" / "in any order"; "from P to Q" is P then Q
/// - stop on the way: "go to Y via / through X", "pass X on the way to Y", "go through X to Y"
/// - order:       "X, then Y", "first X, then Y", "after X, Y", "X before Y", "Y after X",
///                "go to Y, but visit X first"
/// - end:         "finish at X", "be back at X at the end" (inside X at the last sample)
/// - dwell:       "and stay there for T", "hover in X for T"
/// - avoidance:   "avoid X", "never / do not enter X", "without hitting X", "X is off
///                limits", with "except P", a window, or "until / before you reach Y"
/// - permission:  "after that you may enter X", "the door opens when you reach the key"
///                (X is avoided until the goal)
/// - containment: "stay in X", "never leave X", "stay on the first floor" [window]
/// - limits:      "stay below 2 m", "never fly higher than 2 m", "keep x above 1 m"
///
/// Time words (TIME): "within / in / by / before T", "after T", "between A and B", "in the
/// last T", "at all times"; a time needs its unit. Anything else — a word no rule places, a
/// name that means no single object, "near X" without a distance — is a refusal naming the
/// words (`unread`), with a question when one would settle it ("which room?").

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "../mission/scenario.hpp"
#include "../text/number.hpp"
#include "grounding.hpp"
#include "lexicon.hpp"
#include "words.hpp"

namespace vernacopter::translate {

/// Whether box `small` lies inside box `big` (faces may touch).
inline bool box_within(const stl::box& small, const stl::box& big) {
  return small.xmin >= big.xmin && small.xmax <= big.xmax && small.ymin >= big.ymin &&
         small.ymax <= big.ymax && small.zmin >= big.zmin && small.zmax <= big.zmax;
}

/// Byte offsets [begin, end) into the command.
struct word_span {
  std::size_t begin = 0, end = 0;
  friend bool operator==(const word_span&, const word_span&) = default;
};

/// A window in seconds from take-off; `hi` empty means the end of the flight.
struct when {
  double lo = 0;
  std::optional<double> hi;
  bool given = false;  ///< said in words (not the default whole flight)
  bool hold = false;   ///< the whole window, not some time in it ("at 35 s", "from A to B")
  /// said as "between A and B": with "be in / be at", a moment in it (unless "the whole time")
  bool between = false;
  bool whole = false;   ///< "the whole time", "throughout": the whole window
  bool by_end = false;  ///< said "by the end (of the flight)": with "be at X", at the end
  /// the end said with a word for an event's deadline ("within", "by", "in": event_deadline_words)
  bool deadline = false;
};

struct goal {
  std::vector<std::size_t> places;  ///< one object, or the alternatives of a choice
  when window;
  double dwell = 0;     ///< seconds to stay once there
  bool at_end = false;  ///< inside at the last sample ("finish at X")
  word_span where;
  double near = -1;  ///< "within d m of X": the box grown by d (no tolerance); -1: the box
  /// a door said with a verb of passing ("the badge before going through the gate"): kept
  /// clear, not only not entered, until the goals ordered before it
  bool passed = false;
};
struct avoidance {
  std::size_t object = 0;
  when window;
  std::optional<std::size_t> until;  ///< the object whose reaching ends it
  when until_window;                 ///< when that is to happen (the goal's own window)
  word_span where;
  double margin = -1;   ///< "keep 1 m from X": the box grown by it; -1: the tolerance
  bool not_in = false;  ///< "reach X after T, not before": not inside X (a goal), not kept clear
};
struct containment {
  std::size_t object = 0;
  when window;
  word_span where;
  std::optional<std::size_t> until;  ///< the object whose reaching ends it
};
struct limit {
  int axis = 2;  ///< 0 x, 1 y, 2 z
  bool upper = true;
  double value = 0;
  when window;
  word_span where;
  std::optional<std::size_t> until;  ///< the object whose reaching ends it
};

/// What a command asks, before any formula.
struct task {
  std::vector<goal> goals;
  std::vector<std::pair<std::size_t, std::size_t>> order;  ///< (first, then) goal indices
  std::vector<avoidance> avoid;
  std::vector<containment> stay;
  std::vector<limit> limits;
};

/// The grammar's answer: the task, or why not.
struct reading {
  task what;
  std::string error;  ///< empty when read
  bool question = false;
  std::vector<word_span> unread;
  /// Context and reasons skipped, not read as a task ("the paint is still wet"): said back.
  std::vector<word_span> context;
};

namespace clauses_detail {

using english::token;
using english::token_kind;

/// Gerund of a verb ("reach" → "reaching", "enter" → "entering", "hit" → "hitting",
/// "leave" → "leaving").
inline std::string gerund(std::string_view v) {
  std::string s(v);
  if (s == "be") return "being";
  if (s.size() > 2 && s.back() == 'e' && s[s.size() - 2] != 'e')
    return s.substr(0, s.size() - 1) + "ing";
  auto vowel = [](char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; };
  if (s.size() == 3 && !vowel(s[0]) && vowel(s[1]) && !vowel(s[2]) && s[2] != 'w' && s[2] != 'x' &&
      s[2] != 'y')
    return s + s.back() + "ing";
  if (s == "drop" || s == "stop" || s == "travel") return s + s.back() + "ing";
  return s + "ing";
}

class parser {
 public:
  parser(const lifted& l, const mission::scenario& s) : t_(l.tokens), refs_(l.refs), s_(s) {}

  reading run() {
    while (!done()) {
      if (!sentence()) break;
    }
    if (out_.error.empty()) unordered_pass();
    if (out_.error.empty()) return_at_end();
    if (out_.error.empty()) back_to_start();
    if (out_.error.empty()) doors_passed();
    if (out_.error.empty()) timed_order();
    if (out_.error.empty()) context_places_named();
    return std::move(out_);
  }

 private:
  /// "go to Y, but make sure you pass through X": a place said with a verb of passing is a
  /// stop on the way to something. Where no order ties it to the other goals, two unordered
  /// goals would be a wrong spec; the question is asked instead.
  void unordered_pass() {
    const auto& gs = out_.what.goals;
    for (std::size_t g = 0; g < gs.size(); ++g) {
      bool ordered = false;
      for (const auto& [a, b] : out_.what.order) ordered = ordered || a == g || b == g;
      bool other = false;  // a goal said elsewhere ("go through all four doors" is one list)
      for (const auto& h : gs) other = other || h.where.begin != gs[g].where.begin;
      if (ordered || !other) continue;
      std::size_t i = 0;
      while (i < t_.size() && t_[i].begin != gs[g].where.begin) ++i;
      if (i == t_.size() || !passed_before(i)) continue;
      const std::string name = s_.objects[gs[g].places.at(0)].name;
      fail("pass through '" + name + "' on the way to the other goal" + (gs.size() > 2 ? "s" : "") +
               ", or after? (say 'go to Y via " + name + "' or '" + name + ", then Y')",
           i, true);
      return;
    }
  }
  /// "visit the red room, then return to the corridor (where you started), be there at the
  /// end": a place the drone starts in, held at the end, comes after the other goals by being
  /// the end; "not before them" cannot hold (it is there at take-off) and is not meant.
  /// A return said after other goals: "visit the rooms and come back to the corridor" (where
  /// the drone starts, so no "not before" can hold) ends the flight there by dev10.tsv's
  /// header but is refused by families.tsv's row 45: the sets disagree, so it is asked ("and
  /// finish there" settles it). "Go to pad a, then pad f, then come back to pad a and finish
  /// there" visits pad a twice, the second time at the end: the goal held at the end is a goal
  /// of its own, after every other by being the end, and the order round is cut there.
  void return_at_end() {
    auto& w = out_.what;
    const auto& st = s_.start;
    const std::size_t n = w.goals.size();
    auto has_out = [&](std::size_t g) {
      return std::any_of(w.order.begin(), w.order.end(),
                         [&](const auto& e) { return e.first == g; });
    };
    auto has_in = [&](std::size_t g) {
      return std::any_of(w.order.begin(), w.order.end(),
                         [&](const auto& e) { return e.second == g; });
    };
    for (std::size_t g = 0; g < n; ++g) {
      goal& x = w.goals[g];
      if (x.at_end || x.window.given || x.dwell != 0 || x.near >= 0 || x.places.size() != 1 ||
          !s_.objects[x.places[0]].box.contains(st[0], st[1], st[2]) || has_out(g) || !has_in(g))
        continue;
      const std::string name = s_.objects[x.places[0]].name;
      fail("back to '" + name + "', where the drone starts: and stay there at the end? (say " +
               "'and finish in " + name + "')",
           0, true);
      out_.unread.assign(1, {x.where.begin, x.where.end});
      return;
    }
    for (std::size_t g = 0; g < n; ++g) {
      if (!w.goals[g].at_end || !has_out(g)) continue;
      // the goals after g's first visit (reachable from g)
      std::vector<bool> later(n, false);
      std::vector<std::size_t> todo{g};
      while (!todo.empty()) {
        const std::size_t v = todo.back();
        todo.pop_back();
        for (const auto& [a, b] : w.order)
          if (a == v && !later[b]) later[b] = true, todo.push_back(b);
      }
      if (!later[g]) continue;  // no loop through it
      goal end = w.goals[g];
      w.goals[g].at_end = false;
      std::erase_if(w.order, [&](const auto& e) { return e.second == g && later[e.first]; });
      w.goals.push_back(std::move(end));
    }
  }
  void back_to_start() {
    auto& w = out_.what;
    const auto& st = s_.start;
    std::erase_if(w.order, [&](const std::pair<std::size_t, std::size_t>& e) {
      const goal& b = w.goals[e.second];
      return b.at_end && b.places.size() == 1 &&
             s_.objects[b.places[0]].box.contains(st[0], st[1], st[2]);
    });
  }
  /// A door goal said right after a verb of passing is `passed` ("get the badge before going
  /// through the gate"); one named as a step ("badge -> gate -> pad f") is not.
  void doors_passed() {
    for (std::size_t i = 0; i < t_.size(); ++i) {
      if (t_[i].kind != token_kind::placeholder) continue;
      const auto& objs = refs_[static_cast<std::size_t>(t_[i].value)].objects;
      if (objs.size() != 1 || s_.objects[objs[0]].role != mission::role::door) continue;
      const bool through = i > 0 && t_[i - 1].kind == token_kind::word &&
                           (t_[i - 1].text == "through" || t_[i - 1].text == "thru");
      if (!through && !passed_before(i)) continue;
      for (auto& g : out_.what.goals)
        if (g.places == objs) g.passed = true;
    }
  }
  /// Orders that say nothing more than the goals do: places held at times that already follow
  /// each other ("be in the blue room at 32 s and in the yellow room at 64 s": ordered by their
  /// times, not by a "not before"), and a place before one inside it ("go upstairs and hover at
  /// the printer": the floor is reached on reaching the printer, as a stop that holds the
  /// target is).
  void timed_order() {
    auto& w = out_.what;
    std::erase_if(w.order, [&](const std::pair<std::size_t, std::size_t>& e) {
      const goal &ga = w.goals[e.first], &gb = w.goals[e.second];
      const when &a = ga.window, &b = gb.window;
      if (a.hold && b.hold && a.hi && !ga.at_end && !gb.at_end && *a.hi <= b.lo && ga.dwell == 0 &&
          gb.dwell == 0)
        return true;
      return ga.places.size() == 1 && !a.given && ga.dwell == 0 && !ga.at_end && ga.near < 0 &&
             gb.near < 0 && !gb.places.empty() &&
             std::all_of(gb.places.begin(), gb.places.end(), [&](std::size_t p) {
               return box_within(s_.objects[p].box, s_.objects[ga.places[0]].box);
             });
    });
  }
  /// Whether a verb of passing ("pass through", "crossing") ends just before token `i`: a
  /// phrase of the table read from a start before `i` that ends at it. Takes nothing.
  bool passed_before(std::size_t i) {
    const std::size_t save = pos_;
    bool yes = false;
    for (std::size_t from = i >= 4 ? i - 4 : 0; from < i && !yes; ++from)
      for (std::string_view p : lexicon::pass_verbs) {
        pos_ = from;
        if (phrase(p, true) && pos_ == i) yes = true;
      }
    pos_ = save;
    return yes;
  }

  const std::vector<token>& t_;
  const std::vector<reference>& refs_;
  const mission::scenario& s_;
  std::size_t pos_ = 0;
  reading out_;
  std::vector<std::size_t> frontier_;    ///< goals with nothing ordered after them yet
  std::vector<std::size_t> last_goals_;  ///< the goals of the latest goal clause

  // ---- tokens ----------------------------------------------------------------------------
  bool done() const { return pos_ >= t_.size(); }
  const token* at(std::size_t k = 0) const {
    return pos_ + k < t_.size() ? &t_[pos_ + k] : nullptr;
  }
  bool word(std::string_view w, std::size_t k = 0) const {
    const token* x = at(k);
    return x && x->kind == token_kind::word && x->text == w;
  }
  bool punct(std::string_view p, std::size_t k = 0) const {
    const token* x = at(k);
    return x && x->kind == token_kind::punct && x->text == p;
  }
  bool sentence_end(std::size_t k = 0) const {
    return !at(k) || punct(".", k) || punct("\n", k) || punct(";", k);
  }
  bool placeholder(std::size_t k = 0) const {
    const token* x = at(k);
    return x && x->kind == token_kind::placeholder;
  }
  /// Takes `phrase` (words separated by spaces; the first may be a gerund when `ing`).
  bool phrase(std::string_view p, bool ing = false) {
    std::size_t k = 0, b = 0;
    while (b < p.size()) {
      std::size_t e = p.find(' ', b);
      if (e == std::string_view::npos) e = p.size();
      const std::string_view w = p.substr(b, e - b);
      // Terse writers drop the article inside a phrase ("at end", "all time", "on way to"):
      // a "the" that is not the phrase's last word may be missing.
      if (w == "the" && e < p.size() && !word(w, k)) {
        b = e + 1;
        continue;
      }
      if (!(word(w, k) || (ing && k == 0 && word(gerund(w), k)))) return false;
      ++k;
      b = e + 1;
    }
    pos_ += k;
    return true;
  }
  /// The longest phrase of `table` that comes next (taken); its length in tokens.
  template <class Table>
  std::size_t any(const Table& table, bool ing = false) {
    std::size_t best = 0;
    const std::size_t save = pos_;
    for (std::string_view p : table) {
      pos_ = save;
      if (phrase(p, ing)) best = std::max(best, pos_ - save);
    }
    pos_ = save + best;
    return best;
  }
  bool any_of(std::initializer_list<std::string_view> table) { return any(table) > 0; }
  /// A verb of staying next (lexicon::hold_verbs, then dwell_verbs), taken; its length.
  std::size_t dwell_verb() {
    const std::size_t n = any(lexicon::hold_verbs);
    return n > 0 ? n : any(lexicon::dwell_verbs);
  }

  // ---- errors ----------------------------------------------------------------------------
  /// Refuses with `why`; the words from `from` to the end of the clause are unread.
  bool fail(std::string why, std::size_t from, bool question = false) {
    if (!out_.error.empty()) return false;
    out_.error = std::move(why);
    out_.question = question;
    if (from < t_.size()) {
      // Up to the next separator: the words of this clause only.
      auto separator = [&](const token& x) {
        return x.kind == token_kind::punct ||
               (x.kind == token_kind::word &&
                (x.text == "and" || x.text == "then" || x.text == "while" || x.text == "but"));
      };
      std::size_t e = from;
      while (e < t_.size() && !(e > from && separator(t_[e]))) ++e;
      out_.unread.push_back({t_[from].begin, t_[e - 1].end});
    }
    return false;
  }
  bool fail_ref(const reference& r) {
    const bool q = r.objects.size() > 1;
    out_.error = q ? "which one? " + r.error : r.error;
    out_.question = q;
    out_.unread.push_back({r.begin, r.end});
    return false;
  }

  // ---- places ----------------------------------------------------------------------------
  /// The placeholder next, taken; refuses a reference that names no single object.
  const reference* place() {
    const reference* r = here();
    if (r) pos_ += here_len_;
    return r;
  }
  /// The reference of the placeholder next (not taken), or null.
  const reference* here() {
    demonstrated_ = false;
    here_len_ = 1;
    // "go to floor 2, then stay on that floor": a demonstrative picks the one place of the
    // goal said last among those its noun could mean
    if ((word("that") || word("this")) && placeholder(1) && last_goals_.size() == 1 &&
        out_.what.goals[last_goals_[0]].places.size() == 1) {
      const reference& r = refs_[static_cast<std::size_t>(at(1)->value)];
      const std::size_t o = out_.what.goals[last_goals_[0]].places[0];
      if (std::find(r.objects.begin(), r.objects.end(), o) != r.objects.end()) {
        demonstrative_ = reference{{o}, false, false, false, "", false, r.begin, r.end};
        demonstrated_ = true;
        here_len_ = 2;
        return &demonstrative_;
      }
    }
    // "rack 1 is in the way, so do not hit it": "it" / "them" in the clause after a context
    // clause (context_clause()) is the place that clause was about
    if (context_ref_pending_ && !placeholder()) {
      const bool one = word("it") && context_ref_.objects.size() == 1;
      // "both of them", "all of them", "each of them"
      const bool all = context_ref_.objects.size() > 1 &&
                       (word("them") || ((word("both") || word("all") || word("each")) &&
                                         word("of", 1) && word("them", 2)));
      if (one || all) {
        here_len_ = word("them") || one ? 1 : 3;
        contexts_.back().referred = true;
        context_ref_.begin = at()->begin;
        context_ref_.end = at(here_len_ - 1)->end;
        return &context_ref_;
      }
    }
    if (!placeholder()) return nullptr;
    return &refs_[static_cast<std::size_t>(at()->value)];
  }
  std::size_t here_len_ = 1;   ///< tokens here() read
  reference demonstrative_;    ///< the place "that floor" picked (see here())
  bool demonstrated_ = false;  ///< here() picked it so
  struct places {
    std::vector<std::vector<std::size_t>> items;  ///< each item: one object or a choice
    bool ordered = false;                         ///< "then" or "in this order"
    bool choice = false;
    word_span where;
    /// With `ordered`, each item's step: "A and B, then C" is 0, 0, 1 (A and B in any order)
    std::vector<std::size_t> stage;
    bool group = false;        ///< a group word said them ("the rooms"): no order of its own
    bool commas_only = false;  ///< several places joined by commas alone ("key, door, chest")
  };
  /// A list of places for goals: "X", "X and Y", "X or Y", "X then Y", "either X or Y",
  /// plurals ("the shelves": each one), choices ("any of the rooms": one of them).
  std::optional<places> goal_places() {
    places p;
    const std::size_t start = pos_;
    any(lexicon::locatives);
    const reference* r = place();
    if (!r) {
      pos_ = start;
      return std::nullopt;
    }
    bool saw_and = false, saw_or = false, saw_then = false, or_after_then = false;
    bool saw_and_word = false;   // "and" said, not only commas
    std::size_t first_then = 0;  // the items before the first "then"
    std::size_t step = 0;        // "then"s so far
    reference narrowed;
    for (;;) {
      if (!r->error.empty()) {
        fail_ref(*r);
        return std::nullopt;
      }
      if (in_container(*r, narrowed)) {
        if (narrowed.objects.empty()) {
          fail(r->objects.size() == 1
                   ? "'" + s_.objects[r->objects[0]].name + "' does not lie in that place"
                   : "none of them lies in that place",
               start);
          return std::nullopt;
        }
        r = &narrowed;
      }
      if (r->count && r->objects.size() != *r->count) {  // "all three upstairs rooms"
        fail("you said " + std::to_string(*r->count) + " of them, but I know " +
                 std::to_string(r->objects.size()),
             start);
        return std::nullopt;
      }
      if (r->objects.size() > 1 && (r->plural || r->all || r->any)) {
        // "every room except the green one", "any pad but pad c"
        const std::size_t s0 = pos_;
        if (punct(",")) ++pos_;
        if (any_of({"except", "except for", "but not", "other than", "apart from", "excluding",
                    "save for", "but"}) &&
            placeholder()) {
          auto ex = object_list();
          if (!ex) return std::nullopt;
          if (r != &narrowed) narrowed = *r;
          for (auto o : *ex) {
            auto it = std::find(narrowed.objects.begin(), narrowed.objects.end(), o);
            if (it == narrowed.objects.end()) {
              fail("'except " + s_.objects[o].name + "': it is not among the places before it", s0);
              return std::nullopt;
            }
            narrowed.objects.erase(it);
          }
          if (narrowed.objects.empty()) {
            fail("every place is excepted", s0);
            return std::nullopt;
          }
          r = &narrowed;
        } else {
          pos_ = s0;
        }
      }
      if (r->any && r->objects.size() > 1) {
        p.items.push_back(r->objects);
      } else if (r->plural || r->all) {
        for (auto o : r->objects) p.items.push_back({o});
        p.group = p.group || r->objects.size() > 1;
      } else {
        p.items.push_back(r->objects);
      }
      p.stage.resize(p.items.size(), step);
      p.where.end = r->end;
      {  // "where you started, in the corridor,": the same place said again
        const std::size_t s0 = pos_;
        if (punct(",") &&
            (++pos_, any_of({"in", "at", "that is", "i e", "namely", "which is"}), true) &&
            placeholder() && r->objects.size() == 1 &&
            refs_[static_cast<std::size_t>(at()->value)].objects == r->objects)
          ++pos_;
        else
          pos_ = s0;
      }
      {  // "the goal on the far side": where the place is, said of it (no other place; a
         // corner is read in grounding.hpp's `described`, where the box confirms it)
        const std::size_t s0 = pos_;
        if (any_of({"in the", "at the", "on the", "over in the"})) {
          while (any(lexicon::side_words) > 0) {
          }
          if (!any_of({"side", "middle", "centre", "center", "far end"})) pos_ = s0;
        }
      }
      {  // "take the stairs up and go to the printer": the way a flight of stairs is taken
        const std::size_t s0 = pos_;
        const bool stairs = r->objects.size() == 1 &&
                            s_.objects[r->objects[0]].name.find("stair") != std::string::npos;
        if (!(stairs && any_of({"up", "down", "upstairs", "downstairs"}) &&
              (sentence_end() || punct(",") || word("and") || word("then"))))
          pos_ = s0;
      }
      if (one_place_) break;  // an event is one place ("till you have the key, then ...")
      const std::size_t save = pos_;
      bool sep_or = false, sep_then = false, sep_and_word = false;
      if (punct(",")) ++pos_;
      if (any(lexicon::or_words) > 0)
        sep_or = true;
      else if (any(lexicon::then_words) > 0)
        sep_then = true;
      else if (word("and")) {
        ++pos_;
        if (any(lexicon::then_words) > 0) sep_then = true;
        sep_and_word = !sep_then;
      } else if (pos_ == save) {
        break;
      }
      // "pad c or to pad d", "go to the key or go to the chest": a choice says its verb again
      if (sep_or) {
        any(lexicon::motion_verbs);
        any(lexicon::particles);
      }
      // "X and then go to Y": the next clause, not this list.
      any(lexicon::locatives);
      if (word("the") && placeholder(1)) ++pos_;
      const reference* n = place();
      if (!n || subject_next()) {
        pos_ = save;
        break;
      }
      // "pickup zone, forklift clearance 1 m": after a bare comma an obstacle starts the next
      // clause; no list of goals goes on with one
      const bool bare_comma =
          !sep_or && !sep_then && t_[save].kind == token_kind::punct && t_[save].text == "," &&
          save + 1 < t_.size() &&
          !(t_[save + 1].kind == token_kind::word && t_[save + 1].text == "and");
      if (bare_comma && !n->objects.empty() && !r->objects.empty() &&
          std::all_of(
              n->objects.begin(), n->objects.end(),
              [&](std::size_t o) { return s_.objects[o].role == mission::role::obstacle; }) &&
          std::none_of(r->objects.begin(), r->objects.end(), [&](std::size_t o) {
            return s_.objects[o].role == mission::role::obstacle;
          })) {
        pos_ = save;
        break;
      }
      if (sep_then && no_then_) {  // a list of stops ends at "then" (see no_then_)
        pos_ = save;
        break;
      }
      if (sep_then && !saw_then) first_then = p.items.size();
      or_after_then |= sep_or && saw_then;
      saw_or |= sep_or;
      saw_then |= sep_then;
      saw_and |= !sep_or && !sep_then;
      saw_and_word |= sep_and_word;
      if (sep_then) ++step;
      r = n;
    }
    p.where.begin = t_[start].begin;
    // "either X or Y, then Z": the choice first, then the rest in order
    if (saw_or && saw_then && !saw_and && !or_after_then && first_then >= 2) {
      std::vector<std::size_t> choice;
      for (std::size_t i = 0; i < first_then; ++i)
        choice.insert(choice.end(), p.items[i].begin(), p.items[i].end());
      std::vector<std::vector<std::size_t>> items = {choice};
      items.insert(items.end(), p.items.begin() + static_cast<std::ptrdiff_t>(first_then),
                   p.items.end());
      p.items = std::move(items);
      p.ordered = true;
      p.stage.clear();
      for (std::size_t i = 0; i < p.items.size(); ++i) p.stage.push_back(i);
      return p;
    }
    if (saw_or && (saw_and || saw_then)) {
      fail("'and' and 'or' mixed in one list of places: say which are choices", start);
      return std::nullopt;
    }
    if (saw_or) {
      // "..., either one is fine", "..., whichever you like": the choice left to the drone
      const std::size_t s0 = pos_;
      if (punct(",") || punct(";")) ++pos_;
      if (!(any(lexicon::choice_tails) > 0 && (sentence_end() || punct(",") || word("and"))))
        pos_ = s0;
      std::vector<std::size_t> all;
      for (auto& i : p.items) all.insert(all.end(), i.begin(), i.end());
      p.items = {all};
      p.choice = true;
    }
    p.ordered = saw_then;
    if (!p.ordered) p.stage.assign(p.items.size(), 0);
    p.commas_only = saw_and && !saw_and_word && !saw_then && !saw_or;
    return p;
  }
  /// "the rooms on the top floor", "one of the rooms upstairs": a group narrowed to the
  /// objects inside the one place after it (taken, into `out`); false when none follows.
  bool in_container(const reference& group, reference& out) {
    // A single place may say where it is too ("the water cooler on the second floor").
    const bool one = group.objects.size() == 1 && group.error.empty();
    if (!one && (group.objects.size() < 2 || !(group.plural || group.all || group.any)))
      return false;
    const std::size_t save = pos_;
    any_of({"on", "in", "inside", "of", "within"});
    const token* x = at();
    if (!x || x->kind != token_kind::placeholder) {
      pos_ = save;
      return false;
    }
    const reference& c = refs_[static_cast<std::size_t>(x->value)];
    if (!c.error.empty() || c.objects.size() != 1 ||
        std::find(group.objects.begin(), group.objects.end(), c.objects[0]) !=
            group.objects.end()) {
      pos_ = save;
      return false;
    }
    ++pos_;
    const stl::box& b = s_.objects[c.objects[0]].box;
    out = group;
    out.objects.clear();
    for (auto o : group.objects)
      if (box_within(s_.objects[o].box, b)) out.objects.push_back(o);
    out.end = c.end;
    return true;
  }
  /// Whether the words next make the place before them the subject of a clause ("the door
  /// opens", "the gate is locked", "the kitchen is off limits").
  bool subject_next_at(std::size_t k) {
    const std::size_t save = pos_;
    pos_ += k;
    const bool yes = subject_next();
    pos_ = save;
    return yes;
  }
  bool subject_next() {
    const std::size_t save = pos_;
    const bool yes = any(lexicon::opens_words) > 0 || any(lexicon::locked_words) > 0 ||
                     any(lexicon::forbidden_words) > 0 ||
                     any_of({"is", "are", "must", "will", "should", "can", "may"});
    pos_ = save;
    return yes;
  }
  /// Objects for avoidance or containment: every object the words name ("obstacles 1 and
  /// 7", "all walls and the pillar"), with "except X" taken off.
  std::optional<std::vector<std::size_t>> object_list() {
    const reference* r = place();
    if (!r) return std::nullopt;
    std::vector<std::size_t> out;
    for (;;) {
      // "avoid the slab": the parts of one thing are all kept out of
      if (!r->error.empty() && !(r->parts && avoiding_)) {
        fail_ref(*r);
        return std::nullopt;
      }
      for (auto o : r->objects)
        if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
      const std::size_t save = pos_;
      const bool comma = punct(",");
      if (comma) ++pos_;
      const bool joined = word("and") || word("or") || word("nor");
      if (joined) ++pos_;
      if (word("the") && placeholder(1)) ++pos_;
      // After a bare comma, a place with a deadline after it is a goal ("keep out of the
      // stairwell, vending machine within 25 s"): no restriction is said with "within".
      if (comma && !joined && avoiding_ &&
          (word("within", 1) || word("by", 1) || word("before", 1) || word("in", 1)) &&
          timed_goal_next()) {
        pos_ = save;
        break;
      }
      const reference* n = place();
      if (!n) {
        pos_ = save;
        break;
      }
      // After a bare comma, a place of another role starts the next clause ("do not hit
      // obstacle 7, goal in 22 s"), not this list.
      if (comma && !joined && !n->objects.empty() && !r->objects.empty() &&
          s_.objects[n->objects[0]].role != s_.objects[r->objects[0]].role) {
        pos_ = save;
        break;
      }
      r = n;
    }
    const std::size_t save = pos_;
    if (punct(",")) ++pos_;
    if (any_of({"except", "except for", "but not", "other than", "apart from", "excluding",
                "save for", "besides"})) {
      auto ex = object_list();
      if (!ex) return std::nullopt;
      for (auto o : *ex) {
        auto it = std::find(out.begin(), out.end(), o);
        if (it == out.end()) {
          fail("'except " + s_.objects[o].name + "': it is not among the places before it", save);
          return std::nullopt;
        }
        out.erase(it);
      }
    } else {
      pos_ = save;
    }
    return out;
  }

  // ---- times -----------------------------------------------------------------------------
  /// A duration in seconds (a unit required), or nullopt with pos unchanged.
  std::optional<double> duration(bool* missing_unit = nullptr) {
    english::reader r(t_);
    r.pos = pos_;
    bool missing = false;
    auto d = r.duration(&missing);
    if (!d) return std::nullopt;
    if (missing) {
      if (missing_unit) {
        *missing_unit = true;
        pos_ = r.pos;
        return d;
      }
      return std::nullopt;
    }
    time_unit_ = unit_at(pos_);
    pos_ = r.pos;
    return d;
  }
  /// Seconds per unit of the latest time said with its unit ("by 20 seconds and ... by 45").
  std::optional<double> time_unit_;
  /// A number with no unit after a time said with one, ending its clause: in that unit.
  std::optional<double> number_in_last_unit() {
    if (!time_unit_ || !unitless_number() || length_next()) return std::nullopt;
    english::reader r(t_);
    r.pos = pos_;
    auto v = r.number();
    if (!v) return std::nullopt;
    const std::size_t save = pos_;
    pos_ = r.pos;
    if (!(sentence_end() || punct(",") || word("and") || word("then") || word("but"))) {
      pos_ = save;
      return std::nullopt;
    }
    return *v * *time_unit_;
  }
  /// Whether a length with its unit comes next ("0.5 m"): no time.
  bool length_next() {
    const std::size_t save = pos_;
    const bool yes = length_with_unit().has_value();
    pos_ = save;
    return yes;
  }
  /// A number with no unit where a time was expected: refused.
  bool unitless_number() {
    english::reader r(t_);
    r.pos = pos_;
    bool missing = false;
    auto d = r.duration(&missing);
    return d && missing;
  }
  /// Time words at pos (taken) into `w`; false when none. Refuses a time without a unit.
  /// Skips "t =" / "t=" before a time.
  void skip_t_equals() {
    if (word("t") && at(1) && at(1)->kind == token_kind::other && at(1)->text == "=") pos_ += 2;
  }
  /// Seconds per unit of the duration at pos (1 when none).
  double unit_at(std::size_t k) const {
    english::reader r(t_);
    r.pos = k;
    if (!r.number()) return 1.0;
    return r.take_time_unit().value_or(1.0);
  }
  bool sometime_ = false;  ///< time words said "sometime" ("be in X sometime after 16 s")
  /// "second 20" (the 20th second of the flight), taken; nullopt with pos unchanged.
  std::optional<double> second_mark() {
    if (!(word("second") || word("sec")) || !at(1) || at(1)->kind != token_kind::number)
      return std::nullopt;
    pos_ += 2;
    return t_[pos_ - 1].value;
  }
  /// "the 20 second mark" (taken), or nothing with pos unchanged.
  std::optional<double> the_mark() {
    const std::size_t save = pos_;
    if (word("the")) {
      ++pos_;
      if (auto d = duration(); d && any_of({"mark", "point"})) return d;
    }
    pos_ = save;
    return std::nullopt;
  }
  bool time_words(when& w) {
    {  // "21 seconds in", "21 s into the flight": that moment
      const std::size_t s0 = pos_;
      if (auto d = duration();
          d && (any_of({"into the flight", "into the mission"}) ||
                (word("in") && (sentence_end(1) || punct(",", 1) || word("and", 1)) ? (++pos_, true)
                                                                                    : false))) {
        w.lo = *d;
        w.hi = *d;
        w.given = w.hold = true;
        return true;
      }
      pos_ = s0;
    }
    if (any(lexicon::sometime_words) > 0) {
      while (any(lexicon::sometime_words) > 0) {
      }  // "at some point sometime": once (and no recursion on a run of them)
      sometime_ = true;
      if (when v; time_words(v)) {
        if (v.hold) return fail("'sometime' and a time to hold", pos_ > 0 ? pos_ - 1 : 0, true);
        w = v;
      }
      return true;
    }
    const std::size_t save = pos_;
    if (any(lexicon::by_the_end) > 0) {
      w.given = true;  // the whole flight
      w.by_end = true;
      return true;
    }
    // "at 35 s", "at t = 21 s", "at the 35 second mark", "when the clock says 21 seconds":
    // that moment
    if (word("at") || any(lexicon::clock_words) > 0) {
      if (word("at")) ++pos_;
      skip_t_equals();
      auto d = the_mark();
      if (!d) d = duration();
      if (d) {
        any_of({"into the flight", "after take off", "after takeoff", "exactly"});
        w.lo = *d;
        w.hi = *d;
        w.given = w.hold = true;
        return true;
      }
      pos_ = save;
    }
    // "for the last 4 seconds (of the flight)": the whole end of the flight
    if (any_of({"for the last", "for the final", "during the last", "during the final",
                "throughout the last", "throughout the final", "the last", "the final"})) {
      if (auto d = duration()) {
        any_of({"of the flight", "of flight", "of the mission"});
        w.lo = s_.steps() * s_.dt - *d;
        w.hi.reset();
        w.given = w.hold = true;
        return true;
      }
      pos_ = save;
    }
    if (any(lexicon::always_words) > 0) {
      // "for the whole flight" and the like: the default window.
      w.given = true;
      w.whole = true;
      return true;
    }
    if (any_of({"between", "from"})) {
      const bool from = t_[save].text == "from";
      bool m1 = false, m2 = false;
      skip_t_equals();
      auto a = second_mark();
      if (!a) a = duration(&m1);
      if (a && any_of({"and", "to", "until", "till"})) {
        skip_t_equals();
        const std::size_t at_b = pos_;
        auto b = second_mark();
        if (!b) b = duration(&m2);
        if (b && !m2) {
          w.lo = *a * (m1 ? unit_at(at_b) : 1.0);
          w.hi = *b;
          w.given = true;
          w.hold = from;
          w.between = !from;
          return true;
        }
        // "from 18 s until the end"
        if (!b && !m1 && from &&
            any_of({"the end", "the end of the flight", "the end of the mission", "landing"})) {
          w.lo = *a;
          w.hi.reset();
          w.given = w.hold = true;
          return true;
        }
      }
      pos_ = save;
    }
    if (any(lexicon::last_words) > 0) {
      if (auto d = duration()) {
        w.lo = s_.steps() * s_.dt - *d;
        w.given = true;
        return true;
      }
      pos_ = save;
    }
    // "you have 20 seconds to reach the goal": a deadline said as the time given
    if (any_of({"you have", "you have got", "you get", "you only have", "you have only"})) {
      if (auto d = duration(); d && word("to")) {
        ++pos_;
        w.hi = *d;
        w.given = true;
        return true;
      }
      pos_ = save;
    }
    if (const std::size_t n = any(lexicon::deadline_words); n > 0) {
      const std::size_t end = pos_;
      pos_ = save;
      const bool event = any(lexicon::event_deadline_words) == n;
      pos_ = end;
      if (word("the") && !word("first", 1)) {
        // "by the 20 second mark"
        if (auto d = the_mark()) {
          w.hi = *d;
          w.given = true;
          w.deadline = event;
          return true;
        }
        pos_ = save;
        return false;
      }
      skip_t_equals();
      if (auto d = duration()) {
        w.hi = *d;
        w.given = true;
        w.deadline = event;
        any(lexicon::from_take_off);  // "within one minute of take-off"
        any_of({"into the flight",
                "from now",
                "from take off",
                "from takeoff",
                "of the flight",
                "or less",
                "at the latest",
                "at the very latest",
                "latest",
                "or earlier",
                "at most",
                "or sooner",
                "from the start",
                "after take off",
                "after takeoff",
                "after the start",
                "after starting",
                "have passed",
                "have elapsed",
                "are up",
                "pass",
                "mark",
                "point",
                "mark of the flight",
                "flat",
                "tops",
                "max",
                "total",
                "in total",
                "all told",
                "altogether"});
        other_bound(w, false);  // "within 20 s and after 10 s"
        return true;
      }
      if (auto d = number_in_last_unit()) {
        w.hi = *d;
        w.given = true;
        w.deadline = event;
        return true;
      }
      if (unitless_number() && !length_next())
        return fail("a time needs its unit (seconds or minutes)", save);
      pos_ = save;
    }
    if (any(lexicon::start_words) > 0) {
      if (auto d = the_mark()) {  // "after the 18 second mark"
        w.lo = *d;
        w.given = true;
        return true;
      }
      if (auto d = duration()) {
        w.lo = *d;
        w.given = true;
        any_of({"have passed", "have elapsed", "of flight", "from take off", "from takeoff",
                "from the start", "into the flight", "after take off", "after takeoff"});
        other_bound(w, true);  // "after 20 s and before 50 s", "after 20 s but within 50 s"
        return true;
      }
      if (auto d = number_in_last_unit()) {
        w.lo = *d;
        w.given = true;
        return true;
      }
      if (unitless_number() && !length_next())
        return fail("a time needs its unit (seconds or minutes)", save);
      pos_ = save;
    }
    return false;
  }
  /// The other bound of a window after one ("within 20 s and after 10 s", "after 10 s (and)
  /// before 50 s"), taken into `w` when it comes next: a deadline when `upper`, else a start
  /// (which needs "and" or "but" before it).
  void other_bound(when& w, bool upper) {
    const std::size_t save = pos_;
    const bool joined = word("and") || word("but");
    if (joined) ++pos_;
    const bool bound =
        upper ? any(lexicon::deadline_words) > 0 : joined && any(lexicon::start_words) > 0;
    if (bound)
      if (auto d = duration()) {
        if (upper)
          w.hi = *d;
        else
          w.lo = *d;
        return;
      }
    pos_ = save;
  }
  /// All the time words at pos into `w`.
  bool times(when& w) {
    bool any_time = false;
    for (int k = 0; k < 3; ++k) {
      const std::size_t save = pos_;
      const when before = w;
      const bool comma = punct(",") && !sentence_end(1);
      if (comma) ++pos_;
      if (!time_words(w)) {
        pos_ = save;
        break;
      }
      // "go to the goal, after 5 s never go below 1 m": the time opens the next clause
      if (comma && out_.error.empty() &&
          !(sentence_end() || punct(",") || word("and") || word("then") || word("but"))) {
        w = before;
        pos_ = save;
        break;
      }
      any_time = true;
    }
    return any_time;
  }
  /// "and stay there for T", "for T" after a goal: the dwell, or 0.
  /// How long a stay lasts: "5 s", "3 seconds or more"; "for 5" after a time said with its
  /// unit ("within 20 seconds and then wait there for 5") is in that unit.
  std::optional<double> stay_length() {
    auto d = duration();
    if (!d) d = number_in_last_unit();
    if (d) any_of({"or more", "or longer", "at least", "minimum", "at a minimum"});
    return d;
  }
  double dwell() {
    const std::size_t save = pos_;
    if (punct(",")) ++pos_;
    if (word("and") || word("then")) ++pos_;
    if (word("then")) ++pos_;
    // "and do not leave (it) until the flight is over": there to the end
    if (const std::size_t s1 = pos_;
        any(lexicon::negations) > 0 && (any(lexicon::leave_verbs) > 0 || any_of({"come out"}))) {
      any_of({"it", "there", "of it", "from there"});
      if (any(lexicon::until_end) > 0) return -1;
      // "go up to the goal and then do not leave it": there to the end (the sets' convention)
      if (pos_ > s1 && t_[pos_ - 1].kind == token_kind::word &&
          (t_[pos_ - 1].text == "it" || t_[pos_ - 1].text == "there") &&
          (sentence_end() || punct(",")))
        return -1;
      pos_ = s1;
    }
    if (dwell_verb() > 0) {
      const bool there = any(lexicon::there_words) > 0;
      if (there && (any(lexicon::until_end) > 0 || sentence_end() || punct(","))) return -1;
      any_of({"for at least", "for", "at least", "for a minimum of", "for about"});
      if (auto d = stay_length()) {
        if (!there) any(lexicon::there_words);  // "wait 5 s there"
        return *d;
      }
    }
    pos_ = save;
    if (any_of({"for at least", "for", "for a minimum of"}))
      if (auto d = duration()) return *d;
    pos_ = save;
    return 0;
  }

  // ---- goals -----------------------------------------------------------------------------
  std::size_t add_goal(const std::vector<std::size_t>& places, const when& w, double d,
                       word_span where, bool at_end = false) {
    // "go to X ... and be at X at the end": the same goal, at the end.
    if (at_end && places.size() == 1)
      for (std::size_t g = 0; g < out_.what.goals.size(); ++g) {
        goal& old = out_.what.goals[g];
        if (old.places == places && !old.window.given && old.dwell == 0) {
          old.at_end = true;
          reused_goal_ = true;
          return g;
        }
      }
    // The same single place said again (with no window of its own) is the same goal.
    if (places.size() == 1 && !at_end)
      for (std::size_t g = 0; g < out_.what.goals.size(); ++g) {
        goal& old = out_.what.goals[g];
        if (old.places == places && !old.at_end) {
          if (w.given) {
            if (old.window.given) {
              fail("'" + s_.objects[places[0]].name + "' has two times; say one", 0);
              reused_goal_ = true;
              return g;
            }
            old.window = w;
          }
          if (d > 0) old.dwell = d;
          reused_goal_ = true;
          return g;
        }
      }
    goal g;
    g.places = places;
    g.window = w;
    g.dwell = d;
    g.at_end = at_end;
    g.where = where;
    out_.what.goals.push_back(std::move(g));
    return out_.what.goals.size() - 1;
  }
  void order(std::size_t a, std::size_t b) {
    if (a == b) return;
    for (auto& e : out_.what.order)
      if (e.first == a && e.second == b) return;
    out_.what.order.emplace_back(a, b);
  }
  /// New goals `gs` of a clause; `after` orders them after the frontier.
  void place_goals(const std::vector<std::size_t>& gs, bool after) {
    if (after && not_before_)
      for (auto g : gs) {
        if (out_.what.goals[g].at_end) continue;  // the end is after any time
        when& w = out_.what.goals[g].window;
        if (w.lo < *not_before_) w.lo = *not_before_;
        w.given = true;
      }
    if (after)
      for (auto f : frontier_)
        for (auto g : gs) order(f, g);
    if (after)
      frontier_ = gs;
    else
      frontier_.insert(frontier_.end(), gs.begin(), gs.end());
    last_goals_ = gs;
  }
  /// A goal held at the end of the flight ("finish at X"). The end comes after every goal; said
  /// after an order word ("A, then finish at X") it is a step of the order too, X not entered
  /// before A (the sets' convention: one until per step, the last included). A place already
  /// ordered before another ("X, then Y, then back to X") is not ordered again: it would go round.
  void place_end_goal(std::size_t g, bool after) {
    bool ordered_before = std::find(frontier_.begin(), frontier_.end(), g) != frontier_.end();
    for (const auto& e : out_.what.order) ordered_before = ordered_before || e.first == g;
    place_goals({g}, after && !ordered_before);
  }
  /// Goals of a list of places: each item one goal; an ordered list chains them.
  std::vector<std::size_t> goals_of(const places& p, const when& w, double d) {
    std::vector<std::size_t> gs;
    for (std::size_t i = 0; i < p.items.size(); ++i) {
      gs.push_back(add_goal(p.items[i], w, i + 1 == p.items.size() ? d : 0.0, p.where));
      // "from X go to Y, then Z", "A or B, then the stairs up to C": the order of the list
      if (p.ordered && i > 0) order(gs[i - 1], gs[i]);
    }
    return gs;
  }

  /// Stops on the way to a goal at the end of the flight.
  void stops_before_end(const places& via, bool after) {
    auto stops = goals_of(via, when{}, 0);
    place_goals(stops, after);
  }
  bool landing = false;    ///< the latest motion verb was "land"
  bool gerund_ = false;    ///< the latest motion verb was a gerund ("using", "visiting")
  bool adjacent_ = false;  ///< this clause follows the one before with no word between
  /// "stay in the corridor for 20 s, then ...": what follows "then" starts after it.
  std::optional<double> not_before_;
  bool unsourced_cargo_ = false;  ///< the latest motion verb carried a thing from nowhere said
  bool entering_ = false;         ///< the latest motion verb was "enter" ("enter X by the door")
  bool stative_ = false;          ///< ... was "be at", "i need the drone at": a state, no motion
  bool carrying_ = false;     ///< ... carried a thing ("bring it to X"): from where it was taken
  bool reused_goal_ = false;  ///< add_goal gave a goal said before (the same place again)
  bool motion_verb() {
    const std::size_t save = pos_;
    unsourced_cargo_ = false;
    stative_ = word("be") || word("i");
    landing = word("land") || word("landing");
    entering_ = word("enter") || word("entering");
    gerund_ = at() && at()->text.size() > 4 && at()->text.ends_with("ing");
    if (any(lexicon::motion_verbs, true) > 0 || any(lexicon::pass_verbs, true) > 0) {
      // "go get the key", "go and check on X": the second verb says the same motion
      if (const std::size_t s1 = pos_; !landing) {
        if (word("and")) ++pos_;
        if (!(any(lexicon::motion_verbs) > 0)) pos_ = s1;
      }
      // "bring it to the chest", "take a box over to X": the thing carried, before a particle
      if (const std::size_t s2 = pos_; any(lexicon::cargo_words) > 0) {
        carrying_ = true;
        // A thing named for the first time ("the box", not "it") is carried from somewhere
        // no word says: where it is picked up is asked ("bring the box from X to Y")
        // ("take the drone over to X": the drone carries itself)
        const bool named = t_[pos_ - 1].text != "it" && t_[pos_ - 1].text != "them" &&
                           !std::count(std::begin(lexicon::vocatives), std::end(lexicon::vocatives),
                                       t_[pos_ - 1].text);
        any_of({"back", "over", "up", "down", "straight", "directly"});
        const std::size_t s3 = pos_;
        if (any(lexicon::particles) == 0) pos_ = s2;
        // ... but "pick something up at X" says where it is taken
        for (std::size_t k = s3; k < pos_ && named; ++k)
          unsourced_cargo_ = unsourced_cargo_ || t_[k].text == "to" || t_[k].text == "into" ||
                             t_[k].text == "onto" || t_[k].text == "towards";
        return true;
      }
      any_of({"back", "again", "over", "up", "down", "straight", "directly", "first", "on",
              "on over", "right over", "straight over"});
      any(lexicon::particles);
      return true;
    }
    pos_ = save;
    return false;
  }

  /// "deliver a parcel from X", "take the printer paper from X": up to three words for the
  /// thing carried before "from" (taken when "from" follows them).
  bool pickup_from_ = false;  ///< the clause opens with a verb of taking ("collect ... from X")
  void carried_thing() {
    const std::size_t save = pos_;
    for (int k = 0; k < 3 && at() && at()->kind == token_kind::word && !word("from") &&
                    !word("to") && !word("and") && !word("then");
         ++k)
      ++pos_;
    if (!word("from")) pos_ = save;
  }
  /// Whether the place next (after a locative) names an obstacle. Takes nothing.
  bool obstacle_next() {
    const std::size_t save = pos_;
    any(lexicon::locatives);
    bool yes = false;
    if (placeholder())
      for (auto o : refs_[static_cast<std::size_t>(at()->value)].objects)
        yes = yes || s_.objects[o].role == mission::role::obstacle;
    pos_ = save;
    return yes;
  }
  /// Whether a locative and a place come next ("any spot in the dropoff zone"). Takes nothing.
  bool locative_next() {
    const std::size_t save = pos_;
    const bool yes = any(lexicon::locatives) > 0 && placeholder();
    pos_ = save;
    return yes;
  }
  /// Whether a place that is no obstacle comes next with a time after it ("..., goal in 22 s"):
  /// a goal even after a restriction. Takes nothing.
  bool timed_goal_next() {
    if (!placeholder()) return false;
    const reference& r = refs_[static_cast<std::size_t>(at()->value)];
    for (auto o : r.objects)
      if (s_.objects[o].role == mission::role::obstacle) return false;
    const std::size_t save = pos_;
    const reading before = out_;
    ++pos_;
    when w;
    const bool timed = (time_words(w) && w.given) || any(lexicon::at_the_end) > 0;
    pos_ = save;
    out_ = before;  // a time word that failed is read again by the clause
    return timed;
  }
  /// A goal clause (see the file comment). `after`: a then-word came before it.
  bool goal_clause(bool after, when lead) {
    // "either go to the key or go to the chest": a choice of two goals, each with its verb
    bool either = false;
    if (word("either")) {
      ++pos_;
      const std::size_t s = pos_;
      either = motion_verb();
      pos_ = either ? s : s - 1;
    }
    const std::size_t save = pos_;
    const bool said_after = after;  // an order word, not "and" ("X and finish at Y": any order)
    bool from = false;
    {
      const std::size_t s0 = pos_;
      pickup_from_ = any(lexicon::pickup_verbs) > 0;
      pos_ = s0;
    }
    if (any(lexicon::from_verbs) > 0 && (carried_thing(), word("from"))) {
      from = true;
    } else if (pos_ = save; motion_verb()) {
      if (unsourced_cargo_)
        return fail("carry it from where? (say 'bring it from X to Y')", save, true);
      // "fly to Y using X": a gerund right after a goal could be a stop or a later goal
      // "go to Y, visiting X": a participle after a goal is a circumstance of it, not a
      // next goal: on the way or after is asked (a verb of passing is read as a stop before)
      if (gerund_ && (adjacent_ || (prev_goal_ && !after && !and_sequence_)))
        return fail("a verb ending in -ing right after a goal: a stop on the way, or after it?",
                    save, true);
      after = after || and_sequence_;
    } else {
      // "from X to Y" / "deliver from X to Y" without a verb of motion before "from".
      if (any(lexicon::from_verbs) > 0 && word("from")) {
        from = true;
      } else if (pos_ = save, word("from") && placeholder(1)) {
        from = true;  // "from the red room to the green room"
      } else if (pos_ = save,
                 (elliptic_ok_ || timed_goal_next()) &&
                     (any_of({"to",           "on to",       "onto",         "over to",
                              "up to",        "back to",     "back down to", "back up to",
                              "down to",      "and back to", "then back to", "back",
                              "through",      "via",         "past",         "up",
                              "down",         "across",      "into",         "up through",
                              "down through", "over"}) ||
                      (goal_before_ && any_of({"at", "in", "inside", "on"})) || true) &&
                     (placeholder() || locative_next()) && !subject_next_at(1)) {
        // "and back to pad a": a sequence like a verb of motion; "stop at pad b and at pad
        // d": a place said again with its preposition of place alone is one more of a list
        const bool place_only = pos_ == save + 1 && t_[save].kind == token_kind::word &&
                                (t_[save].text == "at" || t_[save].text == "in" ||
                                 t_[save].text == "inside" || t_[save].text == "on");
        if (pos_ > save && !place_only) after = after || and_sequence_;
        // "..., then the dropoff zone within 35 s": the verb of the clause before
      } else {
        pos_ = save;
        return false;
      }
    }
    if (word("from")) from = true;
    if (from) {
      ++pos_;
      auto a = goal_places();
      if (!a) return out_.error.empty() ? (pos_ = save, false) : false;
      const std::size_t s9 = pos_;
      if (punct(",")) ++pos_;
      // "from pad d take it over to pad c": the verb after the place
      const bool verb_after = motion_verb() && placeholder();
      if (!verb_after) pos_ = s9;
      if (!verb_after &&
          !any_of({"to", "into", "over to", "and then to", "then to", "and on to", "on to",
                   "and drop it at", "and drop it off at", "and deliver it to"})) {
        // "collect something from pad b": a goal there
        if (pickup_from_) {
          when w = lead;
          times(w);
          place_goals(goals_of(*a, w, 0), after);
          goal_clause_last_ = true;
          return out_.error.empty();
        }
        return fail("'from' with no 'to': where to?", save, true);
      }
      auto b = goal_places();
      if (!b) return out_.error.empty() ? fail("where to?", pos_, true) : false;
      // "from X to Y to Z": each "to" one more stop, in order
      for (;;) {
        const std::size_t s10 = pos_;
        if (!any_of({"to", "then to", "and then to", "on to", "and on to"}) || !placeholder()) {
          pos_ = s10;
          break;
        }
        auto c = goal_places();
        if (!c || c->choice || b->choice) {
          if (!out_.error.empty()) return false;
          pos_ = s10;
          break;
        }
        b->items.insert(b->items.end(), c->items.begin(), c->items.end());
        b->ordered = true;
      }
      when w = lead;
      times(w);
      double d = dwell();
      if (d < 0) return fail("'stay there' after a delivery: until the end?", save, true);
      auto ga = goals_of(*a, when{}, 0);
      place_goals(ga, after);
      auto gb = goals_of(*b, w, d);
      place_goals(gb, true);
      return true;
    }
    // "go through X to Y", "pass X on the way to Y"
    auto p = goal_places();
    if (p && either && !p->choice) return fail("either this or what?", save, true);
    if (p) any(lexicon::passive_goal);  // "the goal must be reached after 16 s"
    if (!p) {
      if (!out_.error.empty()) return false;
      if (any(lexicon::near_words) > 0) {
        // "fly near the statue, within 1.5 m": the distance said after the place
        const std::size_t at_place = pos_;
        auto q = goal_places();
        if (q && q->items.size() == 1 && q->items[0].size() == 1) {
          if (punct(",")) ++pos_;
          any_of({"say", "i mean", "that is"});
          if (any_of({"within", "no more than", "not more than", "at most", "less than",
                      "no further than", "not further than", "no farther than"})) {
            if (auto d = length_with_unit()) {
              any_of({"of it", "away from it", "from it", "away"});
              return near_goal(*q, *d, lead, after);
            }
          }
        }
        if (!out_.error.empty()) return false;
        pos_ = at_place;
        return fail("'near' needs a distance (for example 'come within 1 m of X')", save);
      }
      // "land there": the last goal at the end of the flight
      if (landing && any(lexicon::there_words) > 0 && !last_goals_.empty()) {
        goal& g = out_.what.goals[last_goals_.back()];
        if (g.window.given || g.dwell > 0)
          return fail("land there: at the end, or at its time?", save, true);
        g.at_end = true;
        return true;
      }
      // "the goal: reach it after 15 s": the goal said last, with a time of its own
      if (word("it") && last_goals_.size() == 1) {
        ++pos_;
        when w = lead;
        times(w);
        const double d = dwell();
        if (d < 0) return fail("'stay there': until the end?", save, true);
        const goal& g = out_.what.goals[last_goals_[0]];
        if (g.places.size() != 1 || g.at_end || g.near >= 0 || (w.given && g.window.given))
          return fail("which goal is 'it'?", save, true);
        auto same = add_goal(g.places, w, d, g.where);
        place_goals({same}, false);
        goal_clause_last_ = true;
        return out_.error.empty();
      }
      // "go to X and land": the last goal at the end of the flight
      if (landing && (sentence_end() || punct(",") || word("and")) && !last_goals_.empty()) {
        goal& g = out_.what.goals[last_goals_.back()];
        if (g.window.given || g.dwell > 0 || g.places.size() != 1)
          return fail("land: where, and when?", save, true);
        g.at_end = true;
        return true;
      }
      // "go there", "go back there"
      if (any(lexicon::there_words) > 0 && !last_goals_.empty()) {
        // "do not enter X until you have been to Y, then go there": X or Y? (the place kept
        // clear until the event is as near to "there" as the event)
        for (std::size_t k = prev_avoid_.first; k < prev_avoid_.second; ++k)
          if (const auto& a = out_.what.avoid[k]; a.until && a.object != *a.until)
            return fail("'there': '" + s_.objects[a.object].name + "' or '" +
                            s_.objects[*a.until].name + "'? (name the place)",
                        save, true);
        when w = lead;
        times(w);
        const double d = dwell();
        if (w.given || d != 0) {  // "get there within 15 s": the time of the goals said last
          for (auto g : last_goals_) {
            goal& x = out_.what.goals[g];
            if (d < 0 || x.at_end || x.near >= 0 ||
                (d > 0 && (x.dwell > 0 || last_goals_.size() != 1)) ||
                (w.given && !merge_window(x.window, w)))
              return fail("two times for one goal: which holds?", save, true);
            if (d > 0) x.dwell = d;
          }
        }
        goal_clause_last_ = true;
        return true;
      }
      return fail("a verb of motion without a place I know", save);
    }
    when w = lead;
    {
      // "go to X, then Y in 15 s": a bare "in T" on a goal after another can count from
      // take-off or from the goal before ("in 15 seconds' time"); asked ("within 15 s" and
      // "then Y, all in 50 s" say which)
      const std::size_t t0 = pos_;
      const bool untimed_before =
          (after || and_sequence_) && !last_goals_.empty() &&
          std::none_of(last_goals_.begin(), last_goals_.end(),
                       [&](std::size_t g) { return out_.what.goals[g].window.given; });
      if (times(w) && (untimed_before || (p->ordered && p->items.size() > 1)) && !lead.given &&
          t_[t0].kind == token_kind::word && t_[t0].text == "in" && t0 + 1 < t_.size() &&
          !(t_[t0 + 1].kind == token_kind::word &&
            (t_[t0 + 1].text == "under" || t_[t0 + 1].text == "less" || t_[t0 + 1].text == "the" ||
             t_[t0 + 1].text == "no" || t_[t0 + 1].text == "not")) &&
          w.hi && !w.hold)
        return fail(
            "in that time from take-off, or from the goal before? (say 'within T' for "
            "from take-off, or 'and reach it T after that')",
            t0, true);
    }
    // stops on the way after the target: "go to Y via X and Z"
    std::optional<places> via;
    bool via_first = false;
    bool and_before_target = false;  // "X and to Y": an "and" before the place after the stop
    when via_window;
    {
      const std::size_t s2 = pos_;
      if (punct(",")) ++pos_;
      and_before_target = word("and");
      if (and_before_target) ++pos_;
      // "enter the red room by the red door": with a verb of entering, "by" is the way in
      const bool comma_alone = pos_ == s2 + 1 && t_[s2].kind == token_kind::punct;
      if (any(lexicon::via_words) > 0 || pass_verb_next(comma_alone) ||
          (entering_ && word("by") && placeholder(1) && (++pos_, true))) {
        no_then_ = true;  // "go to A via B, then C": the "then" starts the next clause
        via = goal_places();
        no_then_ = false;
        if (!via) {
          if (!out_.error.empty()) return false;
          pos_ = s2;
        }
      } else if (any(lexicon::on_the_way) > 0 || any_of({"to",
                                                         "into",
                                                         "up to",
                                                         "down to",
                                                         "over to",
                                                         "across to",
                                                         "on to",
                                                         "all the way to",
                                                         "to get to",
                                                         "to get up to",
                                                         "to get down to",
                                                         "to go up to",
                                                         "to go down to",
                                                         "to get over to",
                                                         "to reach",
                                                         "to get into",
                                                         "to go to",
                                                         "in order to reach",
                                                         "in order to get to",
                                                         "so as to reach",
                                                         "to make it to",
                                                         "and into",
                                                         "and on to",
                                                         "to end up in",
                                                         "to arrive at",
                                                         "to arrive in"})) {
        // "go through X to Y", "pass X on the way to Y": the places said first are the stops,
        // and a time said with them is theirs
        auto target = goal_places();
        if (!target) {
          if (!out_.error.empty()) return false;
          pos_ = s2;
        } else {
          via = p;
          p = target;
          via_first = true;
          via_window = w;
          w = when{};
        }
      } else {
        pos_ = s2;
      }
    }
    if (via_first) {  // "go upstairs to the yellow room through the stairwell": more stops
      const std::size_t s8 = pos_;
      times(w);
      if (punct(",")) ++pos_;
      if (word("and")) ++pos_;
      std::optional<places> more;
      if (any(lexicon::via_words) > 0 || any(lexicon::pass_verbs, true) > 0) {
        no_then_ = true;
        more = goal_places();
        no_then_ = false;
      }
      if (more && !more->choice) {
        via->items.insert(via->items.end(), more->items.begin(), more->items.end());
      } else {
        if (!out_.error.empty()) return false;
        pos_ = s8;
      }
    }
    // A stop that holds the target ("head upstairs to the printer") is passed on reaching it.
    if (via && p->items.size() == 1 && p->items[0].size() == 1) {
      const stl::box& target = s_.objects[p->items[0][0]].box;
      auto& items = via->items;
      items.erase(std::remove_if(items.begin(), items.end(),
                                 [&](const std::vector<std::size_t>& it) {
                                   return it.size() == 1 &&
                                          box_within(target, s_.objects[it[0]].box);
                                 }),
                  items.end());
      if (items.empty()) via.reset();
    }
    times(w);
    // "get to X within 30 s and to Y between 40 and 60 s": two places joined by "and", each
    // with its own time, where a stop on the way would add an order the times do not say
    if (via_first && and_before_target && via_window.given && w.given)
      return fail(
          "two places, each with its own time: one after the other, or each at its own time? "
          "(say 'then' for an order, or say each place with its own verb)",
          save, true);
    double d = 0;
    {
      // "and stay in it for the last 4 seconds": the goal held for that window
      const std::size_t s5 = pos_;
      if (punct(",")) ++pos_;
      if (word("and") || word("then")) ++pos_;
      when h;
      if (dwell_verb() > 0 && (any(lexicon::there_words), true) && time_words(h) && h.hold) {
        if (w.given) return fail("a time for arriving and a time for staying", s5, true);
        w = h;
      } else {
        pos_ = s5;
        d = dwell();
      }
    }
    bool to_end = false;
    // "be sitting on pad a by the time the flight ends": a state said by "be" at the end of
    // the flight is the state the flight ends in ("reach X by the end" is any time)
    if (stative_ && w.by_end && w.lo == 0 && !w.hi && d == 0 && !via) {
      to_end = true;
      w = when{};
    }
    if (const std::size_t s7 = pos_; d == 0 && !w.given) {
      if (punct(",")) ++pos_;
      if (any(lexicon::at_the_end) > 0)
        to_end = true;  // "charging pad at the end"
      else
        pos_ = s7;
    }
    if (d < 0 && w.given && !w.hold && w.hi && w.lo == 0 && !via) {
      // "reach X by 20 s and stay there until the end": inside from 20 s to the end
      w.lo = *w.hi;
      w.hi.reset();
      w.hold = true;
      d = 0;
    }
    if (d < 0) {  // "and stay there (until the end)"
      if (w.given) return fail("'stay there' until the end, and a time for arriving?", save, true);
      d = 0;
      to_end = true;
    }
    if (d > 0) {
      when after_stay;
      const std::size_t s4 = pos_;
      if (times(after_stay) && after_stay.given)
        return fail("a time after a stay: is it for arriving or for leaving?", s4, true);
    }
    if (p->ordered) {  // "X then Y then Z, in that order": the order said again
      const std::size_t s3 = pos_;
      if (punct(",")) ++pos_;
      if (any(lexicon::in_order) == 0) pos_ = s3;
    }
    bool any_order = false;
    if (!p->ordered && !p->choice) {
      const std::size_t s3 = pos_;
      if (punct(",")) ++pos_;
      if (any(lexicon::in_order) > 0) {
        if (const std::size_t s4 = pos_; p->group && punct(",") && placeholder(1)) {
          // "visit the rooms in this order: green, yellow, blue": the list after a group is
          // the order (the scene's order of the group is not the speaker's)
          ++pos_;
          auto list = goal_places();
          if (!out_.error.empty()) return false;
          if (!list || list->choice || list->items.size() < 2)
            return fail("in which order? (say 'X, then Y, then Z')", s3, true);
          for (const auto& it : list->items)
            for (auto o : it)
              if (std::none_of(p->items.begin(), p->items.end(),
                               [&](const std::vector<std::size_t>& x) {
                                 return x.size() == 1 && x[0] == o;
                               }))
                return fail("'" + s_.objects[o].name + "' is not one of them", s4, true);
          p = std::move(list);
        }
        p->ordered = true;
        p->stage.clear();
        for (std::size_t i = 0; i < p->items.size(); ++i) p->stage.push_back(i);
        // "one after the other in that order": the order said twice
        while (any(lexicon::in_order) > 0) {
        }
      } else if (any(lexicon::any_order) > 0) {
        any_order = true;
      } else {
        pos_ = s3;
      }
      times(w);
    }
    // "go key, door, chest": a list said with commas alone reads as a route as often as a set
    // (unless an order word after it says more: "pad a, pad b first")
    const auto order_word_next = [&] {
      const std::size_t k = punct(",") ? 1 : 0;
      for (std::string_view x : {"first", "second", "last", "next", "then", "before", "after",
                                 "beforehand", "afterwards", "later", "finally"})
        if (word(x, k)) return true;
      return false;
    };
    if (p->commas_only && !p->ordered && !any_order && p->items.size() > 1 && !order_word_next())
      return fail("in this order, or in any order? (say 'X, then Y' or 'X and Y in any order')",
                  save, true);
    // "be at X between A and B" is a moment in the window: every writer of the sets meant that
    // (seven rows over three sets); "the whole time between" says the other.
    // "go to A, then C via B": a way said after an ordered list is the way to its last place
    const bool via_last = via && !via_first && p->ordered && p->items.size() > 1;
    std::vector<std::size_t> stops;
    if (via && !via_last) {
      stops = goals_of(*via, via_window, 0);
      place_goals(stops, after);
    }
    // "land on X" with no time: at the end of the flight ("and land there" too)
    // "fly to X and Y and stay there": there is one of them, unless an order says the last
    if (to_end && (p->choice || (p->items.size() > 1 && !p->ordered)))
      return fail("stay at which one at the end? (say 'and finish at X')", save, true);
    if ((to_end || (landing && !w.given && d == 0)) && p->items.size() == 1 && !p->choice) {
      goal_clause_last_ = true;
      if (via) {
        stops_before_end(*via, after);
        auto g = add_goal(p->items[0], when{}, 0, p->where, true);
        place_goals({g}, true);
        return true;
      }
      auto g = add_goal(p->items[0], when{}, 0, p->where, true);
      // "go through the gate and land on pad f": "land" is a verb of motion, and two of them
      // joined by "and" are a sequence ("and finish at Y" is not: h34f)
      place_end_goal(g, landing ? after : said_after);
      return true;
    }
    std::vector<std::size_t> gs;
    if (p->ordered) {
      // step by step; the places of one step ("A and B, then C") in any order
      const std::size_t n = p->items.size();
      if ((to_end || d != 0) && n > 1 && p->stage[n - 2] == p->stage[n - 1])
        return fail("stay at which one? (say 'and finish at X')", save, true);
      for (std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while (j < n && p->stage[j] == p->stage[i]) ++j;
        const bool last = j == n;
        if (via_last && last) place_goals(goals_of(*via, via_window, 0), true);
        std::vector<std::size_t> step;
        // "go to X, then Y and stay there": the last place at the end of the flight
        for (std::size_t k = i; k < j; ++k)
          step.push_back(add_goal(p->items[k], w, last ? d : 0.0, p->where, last && to_end));
        place_goals(step, i > 0 || after || (via.has_value() && !via_last));
        gs.insert(gs.end(), step.begin(), step.end());
        i = j;
      }
    } else {
      gs = goals_of(*p, w, d);
      place_goals(gs, after || via.has_value());
    }
    // "go to Y, but visit X first"; "go to Y before X"; "go to Y after X"
    trailing_order(gs, stops);
    // "the charging pad first" after "go to the dropoff zone"; "chest second" after "key first"
    {
      const std::size_t s6 = pos_;
      if (punct(",")) ++pos_;
      // A list "X, Y first" puts its last place first; a single place is ordered against the
      // goals of the clause before.
      std::vector<std::size_t> mine = gs, others = before_clause_;
      if (gs.size() > 1) {
        mine = {gs.back()};
        others.assign(gs.begin(), gs.end() - 1);
      }
      if (any_of({"first", "before that", "beforehand", "before it", "before this"}) &&
          (sentence_end() || punct(",") || word("and") || word("then"))) {
        // "finish at X, Y first": Y before X, which is not entered before Y, as in "Y, then
        // finish at X" (a finish where the drone starts is left unordered: back_to_start)
        if (others.empty() && !before_clause_.empty()) {
          goal_clause_last_ = true;
          return out_.error.empty();
        }
        if (others.empty()) {  // "key first, chest second": the next clause comes after
          first_said_ = true;
          goal_clause_last_ = true;
          return out_.error.empty();
        }
        for (auto b : others)
          for (auto g : mine) order(g, b);
      } else if (any_of({"second", "after", "next", "afterwards", "third", "later", "after that",
                         "last", "thereafter", "then", "after it"}) &&
                 (sentence_end() || punct(","))) {
        if (others.empty()) {
          // "stay out of X for the first 15 s and go to Y after that": after its window
          if (const auto end = last_window_end(gs.size()); end) {
            for (auto g : gs) {
              when& gw = out_.what.goals[g].window;
              if (gw.given || out_.what.goals[g].at_end) return fail("after what?", s6, true);
              gw.lo = *end;
              gw.given = true;
            }
            goal_clause_last_ = true;
            return out_.error.empty();
          }
          return fail("after what?", s6, true);
        }
        for (auto b : others)
          for (auto g : mine) order(b, g);
      } else {
        pos_ = s6;
      }
    }
    goal_clause_last_ = true;
    return out_.error.empty();
  }

  /// A verb of passing next (taken). After a comma alone only its -ing form is a stop on the
  /// way ("go to Y, passing X"): "get the key, go through the door" is a clause of its own
  /// ("go to Y, and make sure to pass X" is still a stop).
  bool pass_verb_next(bool separated) {
    const std::size_t v = pos_;
    if (any(lexicon::pass_verbs, true) == 0) return false;
    if (!separated || t_[v].text.ends_with("ing")) return true;
    pos_ = v;
    return false;
  }
  /// "..., but (visit) X first", "before X", "after X" after a goal clause whose goals are
  /// `later` and its stops on the way `stops`: what comes first comes before the stops too
  /// ("reach Y through X after fetching Z": Z, X, Y).
  void trailing_order(const std::vector<std::size_t>& later,
                      const std::vector<std::size_t>& stops) {
    std::vector<std::size_t> gs = later;
    gs.insert(gs.end(), stops.begin(), stops.end());
    const std::size_t save = pos_;
    if (punct(",")) ++pos_;
    if (word("but") || word("and")) ++pos_;
    const bool first = any(lexicon::first_words) > 0;
    const bool before_that = !first && any_of({"before that", "beforehand"});
    if (first || before_that) {
      // "but first visit X", "but before that, go to X" ("X first, Y second" is no such)
      if (before_that && punct(",")) ++pos_;
      if (motion_verb() || true) {
        auto p = goal_places();
        if (p && !p->choice) {
          when w;
          times(w);
          std::vector<std::size_t> firsts;
          for (auto& it : p->items) firsts.push_back(add_goal(it, w, 0, p->where));
          for (auto f : firsts)
            for (auto g : gs) order(f, g);
          // "go to Z, but before that go through Y, and before that ...": before Y
          if (before_that) last_goals_ = firsts;
          return;
        }
        if (!out_.error.empty()) return;
      }
      pos_ = save;
    } else {
      pos_ = save;
    }
    if (punct(",")) ++pos_;
    if (word("but") || word("and")) ++pos_;
    const std::size_t s1 = pos_;
    if (motion_verb()) {
      auto p = goal_places();
      if (p && !p->choice && !p->ordered) {
        when w;
        times(w);
        if ((any(lexicon::first_after) > 0 ||
             any_of({"on the way", "on your way", "along the way", "en route", "on the way there",
                     "on your way there", "on its way", "on the way over"})) &&
            !placeholder()) {
          std::vector<std::size_t> firsts;
          for (auto& it : p->items) firsts.push_back(add_goal(it, w, 0, p->where));
          for (auto f : firsts)
            for (auto g : gs) order(f, g);
          return;
        }
      }
      if (!out_.error.empty()) return;
    }
    pos_ = s1;
    if (any_of({"not before", "only after", "not until", "not before you have",
                "only once you have", "only once", "only when you have"})) {
      if (event_before(gs)) return;
      if (!out_.error.empty()) return;
      motion_verb();
      any_of({"you", "you have", "you got", "you get", "you reach", "reaching", "visiting",
              "getting", "got", "visited", "reached", "been to"});
      if (order_against(gs, false) || !out_.error.empty()) return;
    }
    pos_ = s1;
    if (any(lexicon::before_words) > 0) {
      motion_verb();
      if (order_against(later, true) || !out_.error.empty()) return;
    }
    pos_ = s1;
    if (any(lexicon::after_words) > 0) {
      if (event_before(gs) || !out_.error.empty()) return;
      motion_verb();
      if (order_against(gs, false) || !out_.error.empty()) return;
    }
    pos_ = save;
  }
  /// "pad e, but only after you grab the badge": an event said with its subject, a goal before
  /// the goals `gs`; false (nothing taken) when no subject and event come next.
  bool event_before(const std::vector<std::size_t>& gs) {
    const std::size_t save = pos_;
    const bool subject_said = pos_ > 0 && t_[pos_ - 1].kind == token_kind::word &&
                              (t_[pos_ - 1].text == "you" || t_[pos_ - 1].text == "have" ||
                               t_[pos_ - 1].text == "has");  // "after you have" was one phrase
    if (!(subject_said || word("you") || word("we") || (word("the") && word("drone", 1))) ||
        word("it"))  // "once you have it go to Y": "it" is the goal said, not a subject
      return false;
    auto e = event();
    if (!e) return (pos_ = save, false);
    for (auto g : gs)  // "X, once you have it ...": the goal itself, read by the next clause
      for (auto p : out_.what.goals[g].places)
        if (p == *e) return (pos_ = save, false);
    auto first = add_goal({*e}, when{}, 0, {t_[save].begin, t_[pos_ - 1].end});
    for (auto g : gs) order(first, g);
    return true;
  }

  /// The places next as goals ordered after (`later`) or before the goals `gs`; false (and
  /// nothing taken) when no places come next.
  bool order_against(const std::vector<std::size_t>& gs, bool later) {
    // "visit the badge before pad e or pad f": a choice is one goal, ordered as a whole
    auto p = goal_places();
    if (!p) return false;
    for (auto& it : p->items) {
      auto other = add_goal(it, when{}, 0, p->where);
      for (auto g : gs) later ? order(g, other) : order(other, g);
    }
    return true;
  }

  /// "finish there", "be there at the end": the one goal said last, held at the end of the
  /// flight; nullopt (nothing done) when no single goal was said last.
  std::optional<bool> last_goal_at_end(const when& lead, std::size_t save) {
    if (last_goals_.size() != 1 || lead.given) return std::nullopt;
    goal& g = out_.what.goals[last_goals_[0]];
    if (g.window.given || g.dwell > 0 || g.places.size() != 1 || g.near >= 0)
      return fail("there at the end, or at its time?", save, true);
    g.at_end = true;
    return true;
  }
  /// "be in it when the flight ends": the one place said last, held at the end; a goal there
  /// with a time of its own ("reach it within 22 s") stays, and the end is a goal beside it.
  bool there_at_end(const when& lead, std::size_t save, bool after) {
    if (last_goals_.size() != 1 || lead.given)
      return fail("there at the end: which place?", save, true);
    const goal& g = out_.what.goals[last_goals_[0]];
    if (g.dwell > 0 || g.places.size() != 1 || g.near >= 0)
      return fail("there at the end, or at its time?", save, true);
    if (!g.window.given) return *last_goal_at_end(lead, save);
    const std::vector<std::size_t> places = g.places;
    const word_span where = g.where;
    place_end_goal(add_goal(places, when{}, 0, where, true), after);
    return true;
  }
  /// "finish at X", "be back at X at the end", "return to X at the end".
  bool finish_clause(bool after, when lead) {
    const std::size_t save = pos_;
    any(lexicon::at_the_end);
    if (punct(",")) ++pos_;
    // "go up to the top floor and finish there": the goal said last, at the end
    if (const std::size_t s1 = pos_;
        any_of({"finish", "end", "end up", "finish up", "wrap up", "stop", "land"}) &&
        any(lexicon::there_words) > 0 && (sentence_end() || punct(",") || word("and"))) {
      if (auto r = last_goal_at_end(lead, save)) return *r;
      pos_ = s1;
    } else {
      pos_ = s1;
    }
    bool verb = any(lexicon::finish_verbs, true) > 0;
    // "the flight should end on pad d", "the mission ends in the red room": the flight said
    // as the subject ("should" is filler)
    if (const std::size_t s0 = pos_; !verb && any(lexicon::flight_words) > 0) {
      verb = any(lexicon::flight_end_verbs) > 0;
      if (!verb) pos_ = s0;
    }
    if (const std::size_t s2 = pos_; !verb) {
      // "wrap up the mission in X", "end your flight back at X": a verb of ending, what is
      // ended, and where
      const bool head = any(lexicon::finish_heads, true) > 0 &&
                        (any(lexicon::flight_words), true) && (any_of({"back", "up"}), true);
      verb = head && any_of({"at", "in", "inside", "on", "over at"});
      if (const std::size_t s3 = pos_; head && !verb && word("within")) {
        // "end the mission within half a metre of the goal": near it at the last sample
        ++pos_;
        auto d = length_with_unit();
        if (d && any_of({"of", "from"})) {
          one_place_ = true;
          auto p = goal_places();
          one_place_ = false;
          if (p && p->items.size() == 1 && p->items[0].size() == 1) {
            any(lexicon::at_the_end);
            if (lead.given) return fail("a time for the end of the flight", save);
            goal g;
            g.places = p->items[0];
            g.at_end = true;
            g.near = *d;
            g.where = p->where;
            out_.what.goals.push_back(std::move(g));
            place_end_goal(out_.what.goals.size() - 1, after);
            goal_clause_last_ = true;
            return true;
          }
          if (!out_.error.empty()) return false;
        }
        pos_ = s3;
      }
      if (!verb) pos_ = s2;
    }
    if (!verb) {
      pos_ = save;
      const bool end_first = any(lexicon::at_the_end) > 0;
      if (punct(",")) ++pos_;
      any(lexicon::still_words);  // "and still be up there when the flight ends"
      // "reach the goal within 22 s, and be in it when the flight ends": "be" with a word
      // for the place said last ("in it"), then the end
      if (const std::size_t s1 = pos_; word("be")) {
        ++pos_;
        any(lexicon::still_words);
        if (any(lexicon::there_words) > 0) {
          if (punct(",")) ++pos_;
          if (end_first || any(lexicon::at_the_end) > 0) return there_at_end(lead, save, after);
        }
        pos_ = s1;
      }
      if (!(motion_verb() || any_of({"be back at", "be back in", "be back on", "be at", "be in",
                                     "be on", "be inside", "be"}))) {
        pos_ = save;
        return false;
      }
      // "fly to the goal and be there when time runs out"
      if (const std::size_t s1 = pos_; (any(lexicon::still_words), any(lexicon::there_words) > 0)) {
        if (punct(",")) ++pos_;
        if (end_first || any(lexicon::at_the_end) > 0)
          if (auto r = last_goal_at_end(lead, save)) return *r;
        pos_ = s1;
      }
      auto p = goal_places();
      if (!p || p->items.size() != 1) {
        pos_ = save;
        return false;
      }
      if (!end_first) {
        if (punct(",")) ++pos_;
        if (any(lexicon::at_the_end) == 0) {
          pos_ = save;
          return false;
        }
      }
      if (lead.given) return fail("a time for the end of the flight", save);
      auto g = add_goal(p->items[0], when{}, 0, p->where, true);
      place_end_goal(g, after);
      return true;
    }
    // "finish in there", "end up there": the goal said last
    if (const std::size_t s1 = pos_; any(lexicon::there_words) > 0) {
      if (auto r = last_goal_at_end(lead, save)) return *r;
      pos_ = s1;
    }
    if (!placeholder()) any_of({"on", "in", "at", "to", "inside", "into"});  // "be back on X"
    const std::size_t at_place = pos_;
    auto p = goal_places();
    if (p && p->items.size() > 1 && !p->choice && out_.error.empty()) {
      // "finish in the chest, key first": one place, and the next clause orders another
      // before it ("end up on pad a and pad b" stays two places to end in: refused)
      const std::size_t after_list = pos_;
      pos_ = at_place;
      one_place_ = true;
      p = goal_places();
      one_place_ = false;
      const std::size_t s3 = pos_;
      bool first_next = false;
      if (punct(",") && placeholder(1)) {
        pos_ += 2;
        first_next = any(lexicon::first_after) > 0;
      }
      pos_ = first_next ? s3 : after_list;
      if (!first_next) return fail("finish in several places at once?", save, true);
    }
    if (!p || p->items.size() != 1) {
      if (!out_.error.empty()) return false;
      return fail("finish where?", save, true);
    }
    if (any(lexicon::at_the_end) == 0) any(lexicon::by_the_end);
    if (lead.given) return fail("a time for the end of the flight", save);
    auto g = add_goal(p->items[0], when{}, 0, p->where, true);
    place_end_goal(g, after);
    goal_clause_last_ = true;  // "finish in the chest, key first": a place after it is a goal
    return true;
  }

  // ---- avoidance, containment, limits -----------------------------------------------------
  /// A length with its unit next ("1 m", "30 cm"), taken.
  std::optional<double> length_with_unit() {
    english::reader r(t_);
    r.pos = pos_;
    auto d = r.length_with_unit();
    if (d) pos_ = r.pos;
    return d;
  }
  /// `objs` kept `d` m away, in the window of the time words next ("stay 1 m from the door
  /// until the key", "keep 2 m from X on the way to Y"); `save` opens the clause.
  bool kept_away(const std::vector<std::size_t>& objs, double d, when lead, std::size_t save) {
    when w = lead;
    times(w);
    std::optional<std::size_t> until;
    if (!restriction_event(until)) return false;
    when event_window;
    if (until) {
      if (w.given) return fail("a window and an event for one restriction", save);
      times(event_window);
    }
    for (auto o : objs)
      out_.what.avoid.push_back({o, w, until, event_window, {t_[save].begin, t_[pos_ - 1].end}, d});
    return true;
  }
  /// The distance of a berth, taken: "a 1 m berth", "half a metre of space", "a berth of 1 m"
  /// (lexicon::berth_words, berth_of_words); nullopt with pos unchanged.
  std::optional<double> berth() {
    const std::size_t save = pos_;
    if (any(lexicon::berth_of_words) > 0) {
      any_of({"at least", "a minimum of", "no less than"});
      if (auto d = length_with_unit()) return d;
      pos_ = save;
      return std::nullopt;
    }
    auto d = length_with_unit();
    if (!d && any_of({"a", "an"})) d = length_with_unit();  // "a 1 m berth"
    if (d && any(lexicon::berth_words) > 0) return d;
    pos_ = save;
    return std::nullopt;
  }
  /// "give the pillars a 1 m berth", "give every obstacle half a metre of space": the places
  /// kept at that distance (lexicon::give_verbs); a berth with no distance is asked.
  bool give_berth_clause(when lead) {
    const std::size_t save = pos_;
    if (any(lexicon::give_verbs) == 0 || !placeholder()) return (pos_ = save, false);
    if (const reference& r = refs_[static_cast<std::size_t>(at()->value)];
        !r.error.empty() && !r.parts)
      return (pos_ = save, false);  // no berth read: another rule says what is wrong
    avoiding_ = true;
    auto objs = object_list();
    avoiding_ = false;
    if (!objs) return out_.error.empty() ? (pos_ = save, false) : false;
    any_of({"at least", "a minimum of", "no less than"});
    auto d = berth();
    if (!d) {
      if (const std::size_t s1 = pos_;
          any_of({"a", "an", "some", "plenty of", "lots of", "enough"}),
          any(lexicon::berth_words) > 0)
        return fail("how much room? (say 'give X 1 m of space')", save, true);
      else
        pos_ = s1;
      return (pos_ = save, false);
    }
    return kept_away(*objs, *d, lead, save);
  }
  /// "keep 1 m away from X", "stay at least 0.5 m from X", "keep 0.3 m clearance from X".
  bool clearance_clause(when lead) {
    const std::size_t save = pos_;
    if (give_berth_clause(lead)) return true;
    if (!out_.error.empty()) return false;
    pos_ = save;
    any_of({"keep", "stay", "remain", "fly", "be", "maintain", "keeping", "staying", "remaining",
            "maintaining", "keeping a distance of", "keep a distance of", "keep a clearance of",
            "keep a margin of", "maintain a distance of", "maintain a clearance of",
            "keep a gap of", "keep a safe distance of"});
    any_of({"at least", "a minimum of", "no less than", "a distance of", "a clearance of"});
    auto d = length_with_unit();
    if (const std::size_t s0 = pos_; !d && pos_ > save && any_of({"a", "an"})) {
      d = length_with_unit();  // "keep a 1 meter gap to X"
      if (!d) pos_ = s0;
    }
    // "shelf 3 clearance 0.5 m", "crate and pillars 0.5 m clearance", "walls 0.2 m clear":
    // with no verb, a word of clearance in the clause says the distance is a margin
    auto clearance_ahead = [&] {
      for (std::size_t k = pos_; k < t_.size() && t_[k].kind != token_kind::punct; ++k)
        if (t_[k].kind == token_kind::word &&
            (t_[k].text == "clearance" || t_[k].text == "clear" || t_[k].text == "margin"))
          return true;
      return false;
    };
    if (!d && placeholder() && (pos_ > save || clearance_ahead())) {
      // "keep obstacle 1 at least 0.8 m away (from you)": the place before the distance
      const bool verb = pos_ > save;
      avoiding_ = true;
      auto objs = object_list();
      avoiding_ = false;
      if (!objs) return out_.error.empty() ? (pos_ = save, false) : false;
      const bool word_before =
          !verb && any_of({"clearance", "clearance of", "a clearance of", "margin", "with"});
      any_of({"at least", "a minimum of", "no less than"});
      auto d2 = length_with_unit();
      const bool word_after =
          d2 &&
          (verb ? any_of({"away", "clear", "off", "away from you", "from you", "from the drone"})
                : any_of({"clear", "clearance", "of clearance", "margin", "away"}));
      if (!d2 || !(word_after || word_before)) {
        pos_ = save;
        return false;
      }
      when w = lead;
      times(w);
      for (auto o : *objs)
        out_.what.avoid.push_back({o, w, {}, when{}, {t_[save].begin, t_[pos_ - 1].end}, *d2});
      return true;
    }
    if (!d) {
      pos_ = save;
      return false;
    }
    if (any(lexicon::berth_words) == 0) any_of({"away", "clear", "apart"});
    if (!any_of({"from", "of", "off", "to", "away from", "around"})) {
      pos_ = save;
      return false;
    }
    avoiding_ = true;
    auto objs = object_list();
    avoiding_ = false;
    if (!objs) return out_.error.empty() ? (pos_ = save, false) : false;
    return kept_away(*objs, *d, lead, save);
  }
  /// "..., all within 40 s", "both in 30 s", "you have a minute (for that)", "20 s max": one
  /// deadline for the goals said so far, or with "for that" for the goals of the clause before.
  bool shared_deadline_clause() {
    const std::size_t save = pos_;
    when w;
    bool said = false;
    if (any_of({"all", "both", "all of it", "all of that", "all of this", "everything",
                "the whole thing"})) {
      said = time_words(w) && !w.hold;
    } else if (any_of({"you have", "you have got", "you got", "you get", "you only have",
                       "you have only"})) {
      if (auto d = duration()) {
        w.hi = *d;
        w.given = said = true;
      }
    } else if (auto d = duration(); d && any_of({"max", "maximum", "tops", "at most", "or less"})) {
      w.hi = *d;
      w.given = said = true;
    } else if (d && !last_goals_.empty() && !length_next() &&
               (sentence_end() || punct(",") || word("and") || word("then"))) {
      // "red room, 15 s, then ...", "Goal. 20 s.": the deadline of the goals said last
      for (auto g : last_goals_) {
        goal& x = out_.what.goals[g];
        if (x.window.given || x.at_end || x.near >= 0)
          return fail("two times for one goal: which holds?", save, true);
        x.window.hi = *d;
        x.window.given = true;
      }
      return true;
    } else if (d && last_goals_.size() == 1 && dwell_verb() > 0 &&
               (sentence_end() || punct(",") || word("and") || word("then"))) {
      // "charging pad, 10 s hover"
      goal& x = out_.what.goals[last_goals_[0]];
      if (x.dwell > 0 || x.at_end || x.near >= 0) return fail("two stays for one goal", save, true);
      x.dwell = *d;
      return true;
    }
    if (!said) {
      pos_ = save;
      return false;
    }
    const bool last = any_of({"for that", "for it", "for this", "to do it", "to do that",
                              "to get there", "for that one"});
    any_of({"max", "maximum", "tops", "at most"});
    if (!(sentence_end() || punct(",") || word("and") || word("then"))) {
      pos_ = save;
      return false;
    }
    std::vector<std::size_t> gs = last_goals_;
    if (!last) {
      gs.clear();
      for (std::size_t g = 0; g < out_.what.goals.size(); ++g) gs.push_back(g);
    }
    if (gs.empty()) return fail("a time for which goal?", save, true);
    for (auto g : gs) {
      const goal& x = out_.what.goals[g];
      if (x.window.given || x.at_end || x.near >= 0)
        return fail("a time for all the goals, and one of their own: which holds?", save, true);
    }
    for (auto g : gs) out_.what.goals[g].window = w;
    return true;
  }
  /// "and be there within 40 seconds", "it should be there by 15 s", "do it in 18 seconds
  /// max": a time said of the goal said last ("there"; it must be one place) or of the job
  /// ("do it"; the task must have one goal). Anything else is asked.
  bool there_time_clause() {
    const std::size_t save = pos_;
    any_of({"it", "you", "the drone"});
    any(lexicon::there_time_modals);
    const bool there = any(lexicon::be_there_words) > 0;
    if (!there && any(lexicon::job_words) == 0) return (pos_ = save, false);
    when w;
    if (!times(w) || w.hold || w.between) return (pos_ = save, false);
    any_of({"max", "maximum", "tops", "at most", "at the latest", "latest"});
    if (!(sentence_end() || punct(",") || word("and") || word("but") || word("then")))
      return (pos_ = save, false);
    // "there": the one goal said last (one place, or a choice); "do it": every goal so far
    std::vector<std::size_t> gs;
    if (there && last_goals_.size() == 1) gs = last_goals_;
    if (!there)
      for (std::size_t g = 0; g < out_.what.goals.size(); ++g) gs.push_back(g);
    if (gs.empty())
      return fail(there ? "be there in time: which place?" : "do what in time: which goal?", save,
                  true);
    for (auto g : gs) {
      goal& x = out_.what.goals[g];
      if (x.at_end || x.near >= 0 || !merge_window(x.window, w))
        return fail("two times for one goal: which holds?", save, true);
    }
    return true;
  }
  /// "come within 1 m of X", "get within 0.5 m of X": a goal near X, with the distance.
  bool near_goal_clause(bool after, when lead) {
    const std::size_t save = pos_;
    if (!motion_verb()) dwell_verb();  // "hover within 1 m of X for 5 s"
    any_of({"to"});
    if (!word("within")) {
      pos_ = save;
      return false;
    }
    ++pos_;
    auto d = length_with_unit();
    if (!d || !any_of({"of", "from"})) {
      pos_ = save;
      return false;
    }
    one_place_ = true;  // "within 1 m of X, then Y": one place, the order read after
    auto p = goal_places();
    one_place_ = false;
    if (!p || p->items.size() != 1 || p->items[0].size() != 1)
      return out_.error.empty() ? fail("within that distance of which place?", save, true) : false;
    any_of({"at some point", "at some time", "once"});
    return near_goal(*p, *d, lead, after);
  }
  /// The goal "within `d` m of" the one place `p`, with the time words next.
  bool near_goal(const places& p, double d, when lead, bool after) {
    times(lead);
    {  // "within 1 m of X first, then Y": "first" only says what the "then" says
      const std::size_t s1 = pos_;
      if (word("first")) {
        ++pos_;
        if (punct(",")) ++pos_;
        pos_ = any(lexicon::then_words) > 0 ? s1 + 1 : s1;
      }
    }
    const std::size_t s0 = pos_;
    const double stay = dwell();  // "... for 5 s", "... and stay there for 5 s"
    if (stay < 0) return fail("'stay there': until the end?", s0, true);
    goal g;
    g.places = p.items[0];
    g.window = lead;
    g.near = d;
    g.dwell = stay;
    g.where = p.where;
    out_.what.goals.push_back(std::move(g));
    const std::size_t near = out_.what.goals.size() - 1;
    place_goals({near}, after || and_sequence_);
    goal_clause_last_ = true;
    // "pass within 1 m of X on your way to Y": a stop before Y
    if (const std::size_t s1 = pos_;
        any(lexicon::on_the_way) > 0 || any_of({"on the way to", "on your way to"})) {
      auto q = goal_places();
      if (!q || q->choice)
        return out_.error.empty() ? fail("on the way to where?", s1, true) : false;
      when w;
      times(w);
      std::vector<std::size_t> later = goals_of(*q, w, 0);
      for (auto l : later) order(near, l);
      last_goals_ = later;
    }
    return true;
  }
  void add_avoid(const std::vector<std::size_t>& objs, const when& w,
                 std::optional<std::size_t> until, word_span where) {
    for (auto o : objs) out_.what.avoid.push_back({o, w, until, when{}, where, -1});
  }

  bool one_place_ = false;  ///< goal_places reads one place only
  bool no_then_ = false;    ///< goal_places stops at "then" (a list of stops on the way)
  /// The event after "until": "you reach X", "X is reached", "you have X".
  std::optional<std::size_t> event() {
    const std::size_t save = pos_;
    // The event in any tense: "you reach X", "you have got X", "you are holding X", "getting to
    // X", "the drone has X", "you've picked X up": a subject, auxiliaries, then a verb of
    // reaching or having (its participle, gerund or third person) and its particle.
    any_of({"you", "the drone", "it", "we"});
    any_of({"have", "has", "are", "is", "have finally", "have already", "finally", "actually",
            "safely", "have safely", "do", "did"});
    {
      const std::size_t s0 = pos_;
      const std::size_t a = any(lexicon::participles);
      pos_ = s0;
      const std::size_t b = any(lexicon::event_verbs, true);
      pos_ = s0;
      std::size_t c = 0;  // "reaches", "gets to", "has": the third person
      if (const token* x = at();
          x && x->kind == token_kind::word && x->text.size() > 2 && x->text.back() == 's') {
        const std::string_view w = x->text;
        for (std::string_view v : lexicon::event_verbs) {
          const std::string_view head = v.substr(0, v.find(' '));
          const bool third = w == std::string(head) + "s" || w == std::string(head) + "es" ||
                             (head == "have" && w == "has");
          if (!third) continue;
          // the rest of the phrase after its first word
          const std::size_t k = v.find(' ');
          ++pos_;
          if (k == std::string_view::npos || phrase(v.substr(k + 1))) c = std::max(c, pos_ - s0);
          pos_ = s0;
        }
      }
      pos_ = s0 + std::max({a, b, c});
      // the particle, also after an until-word that ended in the verb ("before getting to")
      any_of({"to", "at", "in", "into", "on", "onto", "up to"});
    }
    if (any_of({"there", "at it", "in it", "it"}) && last_goals_.size() == 1 &&
        out_.what.goals[last_goals_[0]].places.size() == 1)
      return out_.what.goals[last_goals_[0]].places[0];  // "till you are there", "have it"
    one_place_ = true;
    auto p = goal_places();
    one_place_ = false;
    if (!p || p->items.size() != 1 || p->items[0].size() != 1) {
      if (out_.error.empty()) pos_ = save;
      return std::nullopt;
    }
    // the passive, in any tense: "till the key is picked up", "the key's been picked up"
    any_of({"first",
            "is reached",
            "has been reached",
            "is visited",
            "has been visited",
            "up",
            "in hand",
            "with you",
            "on board",
            "is picked up",
            "has been picked up",
            "is been picked up",
            "been picked up",
            "is collected",
            "has been collected",
            "is been collected",
            "is taken",
            "has been taken",
            "is grabbed",
            "has been grabbed",
            "is fetched",
            "has been fetched",
            "is in hand",
            "is been reached",
            "is been visited"});
    return p->items[0][0];
  }

  /// The event next into `until` (pos back at `reset` when none follows); false on an error.
  bool event_into(std::optional<std::size_t>& until, std::size_t reset) {
    if (auto e = event()) {
      until = e;
      return true;
    }
    if (!out_.error.empty()) return false;
    pos_ = reset;
    return true;
  }
  /// The event that ends a restriction, if one comes next ("until (you reach) Y", "on your
  /// way to Y"), into `until`; false on an error.
  bool restriction_event(std::optional<std::size_t>& until) {
    {
      const std::size_t s2 = pos_;
      if (punct(",")) ++pos_;
      if (any(lexicon::until_words) > 0) {
        pos_ = s2;
        if (punct(",")) ++pos_;
        // re-take the longest until phrase, then the event's place
        any(lexicon::until_words);
        auto e = event();
        if (!e) {
          if (!out_.error.empty()) return false;
          pos_ = s2;
        } else {
          until = e;
        }
      } else {
        pos_ = s2;
      }
    }
    if (!until) {  // "avoid X on your way to Y": until Y
      const std::size_t s4 = pos_;
      if (punct(",")) ++pos_;
      if (any_of({"on the way to", "on your way to", "on its way to", "en route to",
                  "along the way to", "to reach", "to get to", "in order to reach",
                  "in order to get to"}) ||
          any(lexicon::on_the_way) > 0) {
        if (!event_into(until, s4)) return false;
      } else {
        pos_ = s4;
      }
    }
    return true;
  }
  bool avoiding_ = false;  ///< object_list reads the places of an avoidance
  bool avoid_clause(when lead) {
    const std::size_t save = pos_;
    bool ok = false, to_goal = false;
    if (any(lexicon::avoid_verbs, true) > 0) {
      any(lexicon::negated_verbs, true);
      any(lexicon::part_words);  // "avoid every part of the east wall"
      ok = true;
    } else if (word("no") && placeholder(1)) {
      ++pos_;  // "no walls"
      ok = true;
    } else if (word("leave") && placeholder(1)) {
      // "leave obstacle 4 alone"
      ++pos_;
      avoiding_ = true;
      auto objs = object_list();
      avoiding_ = false;
      if (!objs || !word("alone")) {
        if (!out_.error.empty()) return false;
        pos_ = save;
        return false;
      }
      ++pos_;
      when w = lead;
      times(w);
      for (auto o : *objs)
        out_.what.avoid.push_back({o, w, {}, when{}, {t_[save].begin, t_[pos_ - 1].end}, -1});
      return true;
    } else if (any(lexicon::negations) > 0) {
      // "make for the goal but not through X": the route to the goal, so until it
      if (t_[pos_ - 1].text == "not" && (word("through") || word("via") || word("past")) &&
          prev_goal_) {
        to_goal = true;
        if (word("via")) ++pos_;  // "through" and "past" are negated verbs of their own
      }
      any_of({"ever", "at any time", "at any point"});
      if (any(lexicon::negated_verbs, true) > 0) {
        if (any(lexicon::part_words) == 0) any_of({"any of", "into"});  // "touch any part of X"
        ok = true;
      } else if (placeholder()) {
        ok = true;  // "visit pad a but not pad c", "never the corridor", "not via X"
      }
    } else if (word("without")) {
      ++pos_;
      // "without ever entering X": "ever" stretches it over the whole flight, not the way
      const bool ever = any_of({"ever", "once", "at any point", "at any time"});
      if (any(lexicon::negated_verbs, true) > 0) ok = true;
      if (ok) any(lexicon::part_words);
      to_goal = !ever;
    } else if (any_of({"collisions with", "collision with", "no collisions with",
                       "no collision with", "contact with", "no contact with", "crashing into",
                       "touching", "entering"})) {
      ok = true;
    }
    if (!ok) {
      pos_ = save;
      return false;
    }
    if (any(lexicon::near_words) > 0)
      return fail("'near' needs a distance (for example 'stay 1 m away from X')", save);
    avoiding_ = true;
    auto objs = object_list();
    avoiding_ = false;
    if (!objs) {
      if (!out_.error.empty()) return false;
      pos_ = save;
      return false;
    }
    any_of({"are not allowed", "is not allowed", "are forbidden", "is forbidden", "are prohibited",
            "are not permitted", "is not permitted", "way", "path"});  // "the forklift's way"
    double margin = -1;
    if (const std::size_t s1 = pos_; any_of({"by", "by at least", "by a margin of"})) {
      if (auto d = length_with_unit())
        margin = *d;
      else
        pos_ = s1;
    }
    if (const std::size_t s1 = pos_; margin < 0) {
      // "stay away from the shelves, half a metre at least", "avoid X, at least 1 m": the
      // distance said after the places, with a word that makes it one
      if (punct(",")) ++pos_;
      const bool least = any_of({"at least", "a minimum of", "no less than"});
      auto d = length_with_unit();
      if (d && (least || any_of({"at least", "minimum", "or more", "away", "clearance",
                                 "of clearance", "clear"})))
        margin = *d;
      else
        pos_ = s1;
    }
    when w = lead;
    times(w);
    std::optional<std::size_t> until;
    if (!restriction_event(until)) return false;
    when event_window;  // "until you reach Y within 22 s": Y's window
    times(until ? event_window : w);
    {
      const std::size_t s3 = pos_;
      if (punct(",")) ++pos_;
      if (any(lexicon::on_the_way_end) > 0)
        to_goal = true;
      else
        pos_ = s3;
    }
    if (until && w.given) return fail("a window and an event for one restriction", save);
    // "reach Y without X", "avoid X on the way": until the goal of the clause is reached.
    if (to_goal && !until) {
      if (w.given) return fail("a window and 'on the way' for one restriction", save);
      if (last_goals_.size() != 1 || out_.what.goals[last_goals_[0]].places.size() != 1 ||
          out_.what.goals[last_goals_[0]].at_end)
        return fail("on the way to which goal?", save, true);
      const goal& g = out_.what.goals[last_goals_[0]];
      for (auto o : *objs) {
        out_.what.avoid.push_back(
            {o, when{}, g.places[0], g.window, {t_[save].begin, t_[pos_ - 1].end}});
      }
      return true;
    }
    if (margin >= 0) {  // "avoid X by 1 m until Y": the margin kept until the event
      for (auto o : *objs)
        out_.what.avoid.push_back(
            {o, w, until, event_window, {t_[save].begin, t_[pos_ - 1].end}, margin});
      return true;
    }
    for (auto o : *objs)
      out_.what.avoid.push_back(
          {o, w, until, event_window, {t_[save].begin, t_[pos_ - 1].end}, -1});
    return true;
  }

  /// "X is off limits", "X are forbidden", "X must be avoided" (a place first).
  bool passive_avoid(when lead) {
    const std::size_t save = pos_;
    // "none of the walls may be touched", "no part of the east wall may be hit": all of them
    const bool none = any(lexicon::none_words) > 0;
    if (none) avoiding_ = true;
    auto objs = object_list();
    avoiding_ = false;
    if (!objs) {
      if (!out_.error.empty()) return false;
      pos_ = save;
      return false;
    }
    if (none) {
      if (any(lexicon::none_passive) == 0) return (pos_ = save, false);
      when w = lead;
      times(w);
      add_avoid(*objs, w, std::nullopt, {t_[save].begin, t_[pos_ - 1].end});
      return true;
    }
    any_of({"is", "are", "be", "must be", "should be", "remain", "remains", "stay", "stays"});
    // "obst1, obst2 avoid", "walls avoid": the verb after its places, ending the clause
    const std::size_t s0 = pos_;
    const bool verb_after = any(lexicon::avoid_verbs) > 0 &&
                            (sentence_end() || punct(",") || word("and") || word("then"));
    if (!verb_after) pos_ = s0;
    if (!verb_after && any(lexicon::forbidden_words) == 0) {
      pos_ = save;
      return false;
    }
    any_of({"to you", "to enter", "for the drone", "to the drone", "zone", "zones", "area"});
    when w = lead;
    times(w);
    std::optional<std::size_t> until;
    const std::size_t s2 = pos_;
    if (punct(",")) ++pos_;
    if (any(lexicon::until_words) > 0) {
      if (!event_into(until, s2)) return false;
    } else {
      pos_ = s2;
    }
    add_avoid(*objs, w, until, {t_[save].begin, t_[pos_ - 1].end});
    return true;
  }

  /// "after that you may enter X", "after reaching Y you can go into X", "the door opens when
  /// you reach the key", "the key opens the door", "the door is locked until you get the key".
  bool permission_clause(std::optional<std::size_t> after_goal) {
    const std::size_t save = pos_;
    // door first: "X opens when/once you reach Y", "X is locked until you get Y"
    if (auto objs = object_list()) {
      if (objs->size() == 1) {
        const std::size_t s2 = pos_;
        // The door avoided until the event read next: the clause's answer, or none.
        auto avoided_until_event = [&]() -> std::optional<bool> {
          if (auto e = event()) {
            add_avoid(*objs, when{}, e, {t_[save].begin, t_[pos_ - 1].end});
            return true;
          }
          if (!out_.error.empty()) return false;
          return std::nullopt;
        };
        if (any(lexicon::opens_words) > 0) {
          any_of({"only"});
          if (any_of({"when", "once", "after", "as soon as", "if", "only when", "only after",
                      "only once"}))
            if (auto r = avoided_until_event()) return *r;
          pos_ = s2;
        }
        if (any(lexicon::locked_words) > 0 && any(lexicon::until_words) > 0)
          if (auto r = avoided_until_event()) return *r;
        pos_ = s2;
        // "the key opens the door"
        if (any(lexicon::opens_words) > 0) {
          if (auto door = object_list(); door && door->size() == 1) {
            add_avoid(*door, when{}, (*objs)[0], {t_[save].begin, t_[pos_ - 1].end});
            return true;
          }
          if (!out_.error.empty()) return false;
        }
      }
    }
    if (!out_.error.empty()) return false;
    pos_ = save;
    // "you may enter X (only) after / once you reach Y"
    std::optional<std::size_t> event_obj = after_goal;
    if (any(lexicon::permission_words) > 0) {
      // "pick up the badge, you may then go through the gate": after the goal said last
      if ((word("then") || t_[pos_ - 1].text == "then") && !event_obj && !last_goals_.empty() &&
          out_.what.goals[last_goals_.back()].places.size() == 1)
        event_obj = out_.what.goals[last_goals_.back()].places[0];
      any_of({"only", "then", "now", "also"});
      const std::size_t verb_at = pos_;
      if (any(lexicon::negated_verbs) > 0 || any(lexicon::motion_verbs) > 0 ||
          any(lexicon::particles) > 0) {
        // "after the door you can go to the chest": a verb of going to a place is a goal said
        // politely or only a place allowed; unless it lifts a restriction said before, asked
        const bool going_to = pos_ > verb_at && (t_[pos_ - 1].text == "to" || word("to") ||
                                                 word("towards") || word("toward"));
        any(lexicon::particles);
        std::optional<std::vector<std::size_t>> objs;
        if ((word("it") || word("them")) && !out_.what.avoid.empty()) {
          // "after that you may go through it": what the restriction said last kept out of
          const word_span last = out_.what.avoid.back().where;
          std::vector<std::size_t> v;
          for (const auto& a : out_.what.avoid)
            if (a.where == last) v.push_back(a.object);
          if ((word("it") && v.size() != 1) || (word("them") && v.size() < 2))
            return fail("which place is '" + at()->text + "'?", pos_, true);
          ++pos_;
          objs = std::move(v);
        } else {
          objs = object_list();
        }
        if (objs) {
          const std::size_t s3 = pos_;
          any_of({"only"});
          if (any_of({"after that", "after this", "afterwards", "afterward", "then"}) &&
              !last_goals_.empty() && out_.what.goals[last_goals_.back()].places.size() == 1) {
            event_obj = out_.what.goals[last_goals_.back()].places[0];  // "... only after that"
          } else if (pos_ = s3, any_of({"only"}),
                     any(lexicon::after_words) > 0 || any_of({"when", "once", "after"})) {
            auto e = event();
            if (e)
              event_obj = e;
            else if (!out_.error.empty())
              return false;
            else
              pos_ = s3;
          } else {
            pos_ = s3;
          }
          if (!event_obj)
            return fail("a permission with no goal before it: after what?", save, true);
          // It lifts an avoidance of X: the avoidance holds until the event.
          bool lifted = false;
          for (auto& a : out_.what.avoid)
            for (auto o : *objs)
              if (a.object == o && !a.until && !a.window.given) {
                a.until = event_obj;
                lifted = true;
              }
          const bool said_before =
              std::any_of(out_.what.avoid.begin(), out_.what.avoid.end(), [&](const avoidance& a) {
                return std::find(objs->begin(), objs->end(), a.object) != objs->end();
              });
          if (!lifted && !said_before && going_to)
            return fail(
                "a goal, or only allowed? (say 'then go to X' for a goal, or 'you may "
                "enter X' for a permission)",
                save, true);
          if (!lifted) add_avoid(*objs, when{}, event_obj, {t_[save].begin, t_[pos_ - 1].end});
          return true;
        }
        if (!out_.error.empty()) return false;
      }
    }
    pos_ = save;
    return false;
  }

  bool stay_clause(bool after, when lead) {
    const std::size_t save = pos_;
    // "do not change floors": stay on the floor it starts on
    auto all_floors = [&] {
      if (!placeholder()) return false;
      const reference& r = refs_[static_cast<std::size_t>(at()->value)];
      if (!r.plural || r.objects != floors_of(s_)) return false;
      ++pos_;
      return true;
    };
    if (any(lexicon::negations) > 0 &&
        (any_of({"change floors", "change floor", "change levels", "change level", "switch floors",
                 "switch levels", "go to another floor", "go to another level"}) ||
         (any_of({"change", "switch"}) && all_floors()))) {
      const auto f = start_floor(s_);
      if (!f) return fail("which floor do you start on?", save, true);
      when w = lead;
      times(w);
      out_.what.stay.push_back({*f, w, {t_[save].begin, t_[pos_ - 1].end}, {}});
      return true;
    }
    pos_ = save;
    // "hall only", "ground floor only:": the one place the drone starts in, never left
    if (placeholder() && word("only", 1) && (sentence_end(2) || punct(",", 2) || punct(":", 2))) {
      const reference& r = refs_[static_cast<std::size_t>(at()->value)];
      const auto& st = s_.start;
      if (r.error.empty() && r.objects.size() == 1 &&
          s_.objects[r.objects[0]].box.contains(st[0], st[1], st[2])) {
        pos_ += 2;
        out_.what.stay.push_back({r.objects[0], lead, {t_[save].begin, t_[pos_ - 1].end}, {}});
        return true;
      }
    }
    // "only use the ground floor", "stick to the hall": containment in the place the drone
    // starts in; a place elsewhere is a way ("only use the stairwell") and is not read here
    if (const std::size_t s0 = pos_; any(lexicon::only_use_words) > 0 && placeholder()) {
      const reference& r = refs_[static_cast<std::size_t>(at()->value)];
      const auto& st = s_.start;
      if (r.error.empty() && r.objects.size() == 1 &&
          s_.objects[r.objects[0]].box.contains(st[0], st[1], st[2])) {
        ++pos_;
        when w = lead;
        times(w);
        out_.what.stay.push_back({r.objects[0], w, {t_[save].begin, t_[pos_ - 1].end}, {}});
        return true;
      }
      pos_ = s0;
    }
    const bool everything =
        any(lexicon::everything_in) > 0 ||
        (word("do") && placeholder(1) && refs_[static_cast<std::size_t>(at(1)->value)].all &&
         (pos_ += 2, true));
    if (everything && any_of({"on", "in", "inside", "within"}) && placeholder()) {
      // "do everything on the ground floor: reception, vending machine, statue"
      const reference& r = refs_[static_cast<std::size_t>(at()->value)];
      if (!r.error.empty()) return fail_ref(r);
      if (r.objects.size() != 1) return fail("do everything in which place?", save, true);
      ++pos_;
      const word_span where{t_[save].begin, t_[pos_ - 1].end};
      if (punct(":") || punct(",")) ++pos_;
      any_of({"visit", "go to", "reach"});
      auto p = goal_places();
      if (!p) return out_.error.empty() ? fail("everything: which places?", save, true) : false;
      when w = lead;
      times(w);
      out_.what.stay.push_back({r.objects[0], when{}, where, {}});
      place_goals(goals_of(*p, w, 0), and_sequence_);
      goal_clause_last_ = true;
      return out_.error.empty();
    }
    pos_ = save;
    bool ok = false;
    if (restriction_last_ && (word("inside") || word("within")) && placeholder(1)) {
      // "stay below 3 m and inside the hall": the verb of the restriction before
      ++pos_;
      ok = true;
    } else if (any(lexicon::negations) > 0) {
      if (any(lexicon::leave_verbs, true) > 0) ok = true;
    } else if (word("without")) {
      ++pos_;
      any_of({"ever", "once", "at any point", "at any time"});
      if (any(lexicon::leave_verbs, true) > 0) ok = true;
    } else if (any(lexicon::stay_verbs, true) > 0) {
      ok = true;
    }
    if (!ok) {
      pos_ = save;
      return false;
    }
    const bool be_verb = t_[save].kind == token_kind::word && t_[save].text == "be";
    const std::size_t at_place = pos_;
    any(lexicon::locatives);
    const reference* r = here();
    if (!r) {
      pos_ = save;
      return false;
    }
    pos_ += here_len_;
    // "go to floor 2, then stay on that floor until the end": the goal said last, held
    if (demonstrated_) {
      if (any(lexicon::until_end) > 0) {
        goal& g = out_.what.goals[last_goals_[0]];
        if (g.window.given || g.dwell > 0 || g.near >= 0)
          return fail("there until the end, and a time of its own?", save, true);
        g.at_end = true;
        return true;
      }
      any_of({"for at least", "for", "for a minimum of"});
      if (auto d = stay_length()) {  // "... then stay in that room for 5 s"
        goal& g = out_.what.goals[last_goals_[0]];
        if (g.dwell > 0 || g.at_end || g.near >= 0)
          return fail("a stay there with two times", save);
        g.dwell = *d;
        return true;
      }
      return fail("stay there for how long?", save, true);
    }
    std::vector<std::size_t> objs = r->objects;
    // "the room you start in", "your starting floor": the one the start lies in.
    if (any_of({"you start in", "you are in", "you start on", "you are on", "you begin in",
                "where you start", "you take off in", "you take off from", "you start from",
                "the drone starts in", "the drone is in", "you are currently in",
                "you started in"})) {
      std::vector<std::size_t> in;
      for (auto o : r->objects)
        if (s_.objects[o].box.contains(s_.start[0], s_.start[1], s_.start[2])) in.push_back(o);
      if (in.size() != 1) return fail("which one do you start in?", at_place, true);
      objs = in;
    } else if (!r->error.empty()) {
      return fail_ref(*r);
    }
    if (objs.size() != 1) return fail("stay inside several places at once?", at_place, true);
    when w = lead;
    times(w);
    // "be in X between A and B": a moment in the window, as "be at X between" (see goals)
    if (sometime_ || (be_verb && w.between && !w.whole) ||
        (be_verb && w.given && !w.hold && w.hi && w.lo == 0) ||
        (be_verb && w.hold && w.hi && *w.hi == w.lo)) {
      // "be in the goal sometime after 16 s", "be in the goal by 19 s": a goal, not a stay
      if (!be_verb) return fail("staying somewhere 'sometime'?", save, true);
      auto g = add_goal({objs[0]}, w, 0, {t_[save].begin, t_[pos_ - 1].end});
      place_goals({g}, after || and_sequence_);
      goal_clause_last_ = true;
      return out_.error.empty();
    }
    if (dwell_like_window()) {
      any_of({"for at least", "for"});
      const double d = *duration();
      const stl::box& b = s_.objects[objs[0]].box;
      const auto& st = s_.start;
      if (b.contains(st[0], st[1], st[2])) {
        // Where it starts: from take-off ("stay in the corridor for 20 s, then ...").
        if (w.given) return fail("'stay in X for T' with a time of its own", save, true);
        w.hi = d;
        w.given = true;
        out_.what.stay.push_back({objs[0], w, {t_[save].begin, t_[pos_ - 1].end}, {}});
        not_before_ = d;
        return true;
      }
      // Elsewhere: go there and stay ("stay on pad a for 3 s"); after "then", after the
      // goals before ("go to pad e. then stay at pad b for 10 s")
      auto g = add_goal({objs[0]}, w, d, {t_[save].begin, t_[pos_ - 1].end});
      place_goals({g}, after || and_sequence_);
      goal_clause_last_ = true;
      return true;
    }
    if (any(lexicon::until_words) > 0) {
      // "stay in the room until you get the key"
      auto e = event();
      if (!e)
        return out_.error.empty() ? fail("staying in a place until what?", save, true) : false;
      if (w.given) return fail("a window and an event for one stay", save);
      out_.what.stay.push_back({objs[0], w, {t_[save].begin, t_[pos_ - 1].end}, e});
      return true;
    }
    out_.what.stay.push_back({objs[0], w, {t_[save].begin, t_[pos_ - 1].end}, {}});
    return true;
  }
  bool dwell_like_window() {
    const std::size_t save = pos_;
    if (any_of({"for", "for at least"}) && duration()) {
      pos_ = save;
      return true;
    }
    pos_ = save;
    return false;
  }

  bool limit_clause(when lead) {
    const std::size_t save = pos_;
    bool negated = any(lexicon::negations) > 0;
    if (!negated && word("without")) {  // "without ever climbing above 4.5 m"
      ++pos_;
      negated = true;
    }
    any_of({"ever"});
    int axis = 2;
    bool verb = false;
    static constexpr std::string_view limit_verbs[] = {
        "fly",     "go",   "stay",   "keep",  "remain", "be",   "get",     "rise", "climb",
        "descend", "drop", "ascend", "hover", "travel", "move", "operate", "sink", "dip"};
    if (any(limit_verbs, true) > 0) {
      verb = true;
      any_of({"yourself", "it", "the drone"});
    }
    // "ceiling 5 m", "max height 2 m": the upper limit said as a noun
    bool ceiling = false;
    if (!verb && any_of({"ceiling",
                         "ceiling of",
                         "a ceiling of",
                         "altitude ceiling",
                         "max height",
                         "max altitude",
                         "maximum height",
                         "maximum altitude",
                         "height max",
                         "altitude max",
                         "max alt",
                         "ceiling is",
                         "the ceiling is",
                         "the max height is",
                         "max height is",
                         "the maximum height is",
                         "the max altitude is",
                         "the maximum altitude is",
                         "the height limit is",
                         "height limit is",
                         "the altitude limit is"})) {
      const std::size_t s0 = pos_;
      ceiling = length_with_unit().has_value();
      pos_ = s0;
      if (!ceiling) {
        pos_ = save;
        return false;
      }
      verb = true;
    }
    bool axis_said = false;  // "keep z between 0.5 and 2.5": metres without the unit
    if (ceiling) {
    } else if (any(lexicon::altitude_words) > 0) {
      verb = true;
      axis_said = true;
    } else if (word("x") || word("y")) {
      axis = at()->text == "x" ? 0 : 1;
      ++pos_;
      verb = true;
      axis_said = true;
    }
    any_of({"is", "must stay", "must be", "stays", "should stay", "should be", "remains", "always",
            "must remain", "stay", "remain", "be"});
    // "stay in the hall and below 3 m": the verb of the containment before
    auto bound_next = [&] {
      const std::size_t s0 = pos_;
      const bool yes = (any(lexicon::upper_words) > 0 || any(lexicon::lower_words) > 0) &&
                       length_with_unit().has_value();
      pos_ = s0;
      return yes;
    };
    // "below 2.5 m, pad c, pad a": a bound with its unit opening a sentence is a limit
    const bool opens =
        pos_ == 0 ||
        (t_[pos_ - 1].kind == token_kind::punct &&
         (t_[pos_ - 1].text == "." || t_[pos_ - 1].text == "\n" || t_[pos_ - 1].text == ";"));
    if (!verb && !negated && !limit_last_ && !(restriction_last_ && bound_next()) &&
        !(opens && bound_next())) {
      pos_ = save;
      return false;
    }
    // A length: with its unit, or after "z", "x", "y", "the altitude" in metres without it
    auto metres = [&]() -> std::optional<double> {
      if (auto m = length_with_unit()) return m;
      if (!axis_said) return std::nullopt;
      english::reader r(t_);
      r.pos = pos_;
      auto v = r.length();
      if (v) pos_ = r.pos;
      return v;
    };
    if (const std::size_t s1 = pos_; verb && !negated && word("between")) {
      // "stay between half a metre and 2.5 m (high)": a floor and a ceiling; "between 0.4
      // and 2 m": the unit said once, after the second
      ++pos_;
      auto lo = metres();
      if (!lo) {
        english::reader r(t_);
        r.pos = pos_;
        const auto n1 = r.number();
        if (n1 && r.is_word("and")) {
          ++r.pos;
          const std::size_t s11 = r.pos;
          const auto n2 = r.number();
          const token* u = r.at();
          const auto f = n2 && u && u->kind == token_kind::word
                             ? english::reader::length_unit(u->text)
                             : std::nullopt;
          if (f) {
            lo = *n1 * *f;
            pos_ = s11 - 1;
          }
        }
      }
      if (lo && word("and")) {
        ++pos_;
        if (auto hi = metres(); hi && *lo < *hi) {
          any_of({"above the ground", "above ground", "off the ground", "of altitude", "altitude",
                  "high", "in altitude", "in height", "height", "up"});
          when w = lead;
          times(w);
          const word_span where{t_[save].begin, t_[pos_ - 1].end};
          out_.what.limits.push_back({axis, false, *lo, w, where, {}});
          out_.what.limits.push_back({axis, true, *hi, w, where, {}});
          limit_last_ = true;
          return true;
        }
      }
      pos_ = s1;
    }
    // "exceed 3 m", "never exceed"
    bool upper;
    // "exceed 3 m" is "go above": negated ("never exceed") it is an upper limit.
    if (ceiling || any(lexicon::upper_words) > 0)
      upper = true;
    else if (any(lexicon::lower_words) > 0 || any_of({"exceed", "go over", "go beyond", "surpass"}))
      upper = false;
    else {
      pos_ = save;
      return false;
    }
    if (any_of({"higher than", "lower than"})) {
    }
    any_of({"an altitude of", "a height of", "altitude of", "height of"});
    english::reader r(t_);
    r.pos = pos_;
    auto v = r.length();
    if (!v) {
      // "ceiling is 4.5 m so never above that": the limit of the clause before, said again
      if (restriction_last_ && !out_.what.limits.empty() &&
          any_of({"that", "it", "this", "that height", "that level", "this height"})) {
        const limit& l = out_.what.limits.back();
        if (l.axis == axis && l.upper == (negated ? !upper : upper) && !lead.given &&
            (sentence_end() || punct(",") || word("and")))
          return true;
      }
      pos_ = save;
      return false;
    }
    pos_ = r.pos;
    any_of({"above the ground", "above ground", "off the ground", "above the floor",
            "from the ground", "of altitude", "altitude", "high", "in altitude", "in height",
            "height", "above"});
    // "at least 30 cm above the ground" reads as a lower limit.
    if (negated) upper = !upper;
    when w = lead;
    times(w);
    std::optional<std::size_t> until;
    if (const std::size_t s2 = pos_; any(lexicon::until_words) > 0) {
      until = event();
      if (!until) {
        if (!out_.error.empty()) return false;
        pos_ = s2;
      } else if (w.given) {
        return fail("a window and an event for one limit", save);
      }
    }
    out_.what.limits.push_back({axis, upper, *v, w, {t_[save].begin, t_[pos_ - 1].end}, until});
    limit_last_ = true;
    // "never go above 4.6 m or below 0.3 m": the negation spans both, so both are limits
    if (const std::size_t s3 = pos_; negated && !until && (word("or") || word("nor"))) {
      ++pos_;
      std::optional<bool> up2;
      if (any(lexicon::upper_words) > 0)
        up2 = false;  // negated: "or below B" keeps above B
      else if (any(lexicon::lower_words) > 0)
        up2 = true;
      std::optional<double> v2;
      if (up2) {
        english::reader r2(t_);
        r2.pos = pos_;
        v2 = r2.length();
        if (v2) pos_ = r2.pos;
      }
      if (!v2 || *up2 == upper) {
        pos_ = s3;
      } else {
        any_of({"above the ground", "above ground", "off the ground", "high", "altitude"});
        when w2 = lead;
        times(w2);
        out_.what.limits.push_back({axis, *up2, *v2, w2, {t_[save].begin, t_[pos_ - 1].end}, {}});
      }
    }
    // "and never exceed 4.9 m": another limit on the same axis
    return true;
  }

  /// "hover in X for T", "wait at X for 5 s", "stay there for T".
  bool dwell_clause(bool after, when lead) {
    const std::size_t save = pos_;
    if (any_of({"spend", "pass"})) {
      // "spend 5 s in X" (a dwell), "spend the last 4 seconds (of the flight) inside X"
      when w = lead;
      double d = 0;
      any_of({"at least", "a minimum of", "no less than", "not less than"});
      if (auto t = duration()) {
        d = *t;
      } else {
        any_of({"the"});
        if (!any_of({"last", "final"})) return (pos_ = save, false);
        auto t2 = duration();
        if (!t2) return (pos_ = save, false);
        any_of({"of the flight", "of flight", "of the mission"});
        if (w.given) return fail("'the last T' and a time of its own", save, true);
        w.lo = s_.steps() * s_.dt - *t2;
        w.hi.reset();
        w.given = w.hold = true;
      }
      if (!any_of({"in", "at", "inside", "on", "over", "above", "hovering in", "hovering at",
                   "hovering over"}))
        return (pos_ = save, false);
      one_place_ = true;
      auto p = goal_places();
      one_place_ = false;
      if (!p || p->items.size() != 1) return out_.error.empty() ? (pos_ = save, false) : false;
      times(w);
      if (d > 0 && w.hold) return fail("a stay with two times", save, true);
      auto g = add_goal(p->items[0], w, d, p->where);
      place_goals({g}, after || and_sequence_);
      goal_clause_last_ = true;
      return out_.error.empty();
    }
    if (dwell_verb() == 0) return false;
    if (any(lexicon::there_words) > 0) {
      // "then stay on that floor until the end": the goal said last, held at the end
      if (any(lexicon::until_end) > 0 && last_goals_.size() == 1) {
        goal& g = out_.what.goals[last_goals_[0]];
        if (g.window.given || g.dwell > 0 || g.places.size() != 1 || g.near >= 0)
          return fail("there until the end, and a time of its own?", save, true);
        g.at_end = true;
        return true;
      }
      if (when h; time_words(h) && h.hold && !last_goals_.empty()) {
        goal& g = out_.what.goals[last_goals_.back()];
        if (g.window.given || g.dwell > 0) return fail("a stay there with two times", save);
        if (g.at_end) {
          // "end up at the chest and be inside it the final 7 s": held to the end, which
          // the end says again; any other window beside the end is asked
          if (h.hi) return fail("there at the end, and at another time?", save, true);
          g.at_end = false;
        }
        g.window = h;
        return true;
      }
      any_of({"for at least", "for", "for a minimum of"});
      auto d = stay_length();
      if (!d || last_goals_.empty()) {
        pos_ = save;
        return false;
      }
      out_.what.goals[last_goals_.back()].dwell = *d;
      return true;
    }
    // "stay 10 s at pad e", "hover 5 s blue room": the length said before the place
    std::optional<double> before_place;
    {
      const std::size_t s0 = pos_;
      any_of({"for at least", "for", "for a minimum of"});
      before_place = duration();
      if (!before_place) pos_ = s0;
    }
    any_of({"in", "at", "inside", "over", "on", "above"});
    one_place_ = before_place.has_value();  // "hover 4 s at X, then Y": the stay is at X
    auto p = goal_places();
    one_place_ = false;
    if (!p || p->items.size() != 1) {
      if (!out_.error.empty()) return false;
      pos_ = save;
      return false;
    }
    when w = lead;
    times(w);
    if (before_place) {
      if (w.hold) return fail("a stay with two times", save, true);
      auto g = add_goal(p->items[0], w, *before_place, p->where);
      place_goals({g}, after || and_sequence_);
      return true;
    }
    if (w.hold) {  // "hover in the goal from 20 s to 24 s", "... for the last 10 seconds"
      auto g = add_goal(p->items[0], w, 0, p->where);
      place_goals({g}, after || and_sequence_);
      goal_clause_last_ = true;
      return true;
    }
    // "hover at the key 3 s": the length after the place, "for" left out
    any_of({"for at least", "for", "for a minimum of"});
    auto d = duration();
    if (!d) {
      pos_ = save;
      return false;
    }
    times(w);
    auto g = add_goal(p->items[0], w, *d, p->where);
    place_goals({g}, after || and_sequence_);  // "go to X, then hover at Y for T": Y after X
    return true;
  }

  // ---- sentences ---------------------------------------------------------------------------
  bool goal_clause_last_ = false;  ///< the clause before was a goal clause
  bool first_said_ = false;
  /// A bare place reads as a goal only where a goal clause could stand: not after an
  /// avoidance or a limit ("avoid X, obstacle 3 too" is refused, not a goal).
  bool elliptic_ok_ = true;
  bool limit_last_ = false;  ///< the clause before was a limit ("under 4 m and above 1 m") ///< "X
                             ///< first": the next goal clause is ordered after it
  bool and_sequence_ = false;               ///< joined to a goal clause before by "and"
  std::vector<std::size_t> before_clause_;  ///< the goals of the clause before this one
  bool sentence() {
    bool after = false, joined_by_and = false, separated = true;
    goal_clause_last_ = false;
    bool first_clause = true;
    std::optional<std::size_t> after_goal;  // "after reaching X," before a clause
    std::vector<std::size_t> before_targets;
    while (!done()) {
      if (sentence_end()) {
        ++pos_;
        return true;
      }
      if (punct(",") || word("and") || word("while") || word("but") || word("whilst") ||
          word("as") || word("so")) {
        if (word("and")) joined_by_and = true;
        const bool whiles = word("while") || word("whilst") || word("as");
        // "avoid X while you go to Y": writers mean the whole flight (dev4.tsv) or only on
        // the way (dev5.tsv); a goal clause after it asks which
        if (whiles && avoid_last_) avoid_while_ = true;
        separated = true;
        ++pos_;
        if (whiles &&
            !any_of({"you are at it", "you are at that", "you are doing that", "you are doing so",
                     "doing so", "doing that", "you do that", "at it"}))
          any_of({"you", "the drone", "it"});  // "while you go to X"
        continue;
      }
      const std::size_t clause_start = pos_;
      if ((any(lexicon::then_words) > 0 || any(lexicon::first_words) > 0) && sentence_end()) {
        // "avoid X until you reach Y, afterwards it does not matter": the end said again
        if (!out_.what.avoid.empty() && out_.what.avoid.back().until &&
            release(out_.what.avoid.back().until, false))
          continue;
        return fail("an order word with nothing after it", clause_start);
      }
      pos_ = clause_start;
      if (any(lexicon::then_words) > 0) {
        after = true;
        if (punct(",")) ++pos_;
        any(lexicon::then_words);
        if (!last_goals_.empty()) {
          after_goal = out_.what.goals[last_goals_.back()].places[0];
        } else if (!out_.what.avoid.empty() && out_.what.avoid.back().until) {
          // "avoid X till you have the key, then the chest": what follows comes after the key
          const avoidance& a = out_.what.avoid.back();
          after_goal = a.until;
          place_goals({add_goal({*a.until}, a.until_window, 0, a.where)}, false);
        } else if (!out_.what.stay.empty() && out_.what.stay.back().until) {
          after_goal = out_.what.stay.back().until;
          place_goals(
              {add_goal({*out_.what.stay.back().until}, when{}, 0, out_.what.stay.back().where)},
              false);
        }
      } else if (any(lexicon::first_words) > 0) {
        if (punct(",")) ++pos_;
      }
      // "after reaching X, ..." / "once you have the key, ..."
      {
        const std::size_t s = pos_;
        if (any(lexicon::after_words) > 0 && (any(lexicon::participles), placeholder())) {
          auto p = goal_places();
          if (p && !p->choice) {
            when w;
            times(w);
            // "go to Y after you have picked up X": said last, X comes before the goals of the
            // clause before (never an unordered goal)
            if (sentence_end()) {
              if (last_goals_.empty()) return fail("after that, what?", s, true);
              const auto later = last_goals_;
              std::vector<std::size_t> gs = goals_of(*p, w, 0);
              for (auto g : gs)
                for (auto l : later) order(g, l);
              continue;
            }
            std::vector<std::size_t> gs = goals_of(*p, w, 0);
            place_goals(gs, after);
            after = true;
            after_goal = p->items.back()[0];
            if (punct(",")) ++pos_;
            continue;
          }
          if (!out_.error.empty()) return false;
        }
        pos_ = s;
        if (any_of({"after that",
                    "after this",
                    "then",
                    "once there",
                    "afterwards",
                    "only after that",
                    "only after this",
                    "only afterwards",
                    "only then",
                    "only once there",
                    "only once that is done",
                    "once you are there",
                    "once you get there",
                    "when you get there",
                    "when you are there",
                    "once you have got there",
                    "once you arrive",
                    "once you have arrived",
                    "after you get there",
                    "once you reach it",
                    "once you have reached it",
                    "after you have got it",
                    "once you have got it",
                    "once you have it",
                    "after you have it",
                    "after getting it",
                    "once you got it",
                    "after you got it",
                    "when you have it",
                    "when you have got it"}) &&
            !last_goals_.empty()) {
          after_goal = out_.what.goals[last_goals_.back()].places[0];
          after = true;  // "go to X, once you have it go to Y": Y after X
        } else if (pos_ > s && !out_.what.avoid.empty() && out_.what.avoid.back().until)
          after_goal = out_.what.avoid.back().until;  // "avoid X until you have Y, after that"
        else if (pos_ > s && !out_.what.stay.empty() && out_.what.stay.back().until)
          after_goal = out_.what.stay.back().until;
        else
          pos_ = s;
        // "until then, stay out of X": a restriction that lasts until the goal said last
        if (const std::size_t s1 = pos_; any_of(
                {"until then", "till then", "up to then", "until that point", "until that",
                 "before then", "up until then", "until you get there", "until you are there"})) {
          if (last_goals_.size() != 1 || out_.what.goals[last_goals_[0]].places.size() != 1 ||
              out_.what.goals[last_goals_[0]].at_end)
            return fail("until when?", s1, true);
          if (punct(",")) ++pos_;
          until_then_ = last_goals_[0];
        }
      }
      // "fly to pad d. on the way there, do not touch rack 2", "finish in the stairwell, and on
      // your way there stop at the vending machine": "there" is the one place said last; a
      // restriction holds until it is reached, a goal comes before it
      {
        const std::size_t s = pos_;
        if (!last_goals_.empty() && any(lexicon::on_the_way_there) > 0) {
          if (last_goals_.size() != 1 || out_.what.goals[last_goals_[0]].places.size() != 1)
            return fail("on the way to which place?", s, true);
          const std::size_t later = last_goals_[0];
          const std::size_t y = out_.what.goals[later].places[0];
          if (punct(",")) ++pos_;
          const std::size_t n0 = out_.what.goals.size();
          const std::size_t n_avoid0 = out_.what.avoid.size(), n_stay0 = out_.what.stay.size(),
                            n_limit0 = out_.what.limits.size();
          when lead;
          times(lead);
          if (!clause(false, lead, std::nullopt))
            return out_.error.empty() ? fail("words I cannot place", s) : false;
          if (out_.what.goals.size() == n0) {
            if (!scope_to_event(n_avoid0, n_stay0, n_limit0, y))
              return fail(
                  "'on the way there' before something that is no goal and no restriction "
                  "without a time of its own",
                  s);
            continue;
          }
          for (std::size_t g = n0; g < out_.what.goals.size(); ++g) order(g, later);
          continue;
        }
        pos_ = s;
      }
      // "before going to Y, visit X"
      {
        const std::size_t s = pos_;
        if ((any(lexicon::before_words) > 0 ||
             any_of({"on the way to", "on your way to", "en route to", "along the way to",
                     "on its way to", "on the way over to", "on your way over to",
                     "on the way up to", "on your way up to", "on the way down to",
                     "on your way down to"})) &&
            placeholder()) {
          auto p = goal_places();
          if (p && !p->choice) {
            if (punct(",")) ++pos_;
            const std::size_t n0 = out_.what.goals.size();
            const std::size_t n_avoid0 = out_.what.avoid.size(), n_stay0 = out_.what.stay.size(),
                              n_limit0 = out_.what.limits.size();
            const auto saved_frontier = frontier_;
            when lead;
            times(lead);
            if (!clause(false, lead, std::nullopt))
              return out_.error.empty() ? fail("words I cannot place", s) : false;
            std::vector<std::size_t> firsts;
            for (std::size_t g = n0; g < out_.what.goals.size(); ++g) firsts.push_back(g);
            if (firsts.empty()) {
              // "on your way to Y, steer clear of X", "before getting to Y, avoid X": the
              // restrictions of the clause hold until Y is reached
              if (p->items.size() != 1 || p->items[0].size() != 1)
                return fail("on the way to which place?", s, true);
              if (!scope_to_event(n_avoid0, n_stay0, n_limit0, p->items[0][0]))
                return fail(
                    "'on the way to' or 'before' before something that is no goal and "
                    "no restriction without a time of its own",
                    s);
              place_goals({add_goal(p->items[0], when{}, 0, p->where)}, false);
              continue;
            }
            for (auto& it : p->items) {
              auto later = add_goal(it, when{}, 0, p->where);
              for (auto f : firsts) order(f, later);
            }
            continue;
          }
          if (!out_.error.empty()) return false;
        }
        pos_ = s;
      }
      // "until you reach the goal steer clear of all the obstacles", "until the drone has
      // arrived in the goal, obstacles 3 and 6 are off limits": the restrictions of the clause
      // after the event hold until it (a goal there is asked: until then, or after?)
      {
        const std::size_t s = pos_;
        if (any(lexicon::until_words) > 0) {
          const std::size_t at_event = pos_;
          if (auto e = event(); e && pos_ > at_event) {
            if (punct(",")) ++pos_;
            const task_counts n{out_.what.goals.size(), out_.what.avoid.size(),
                                out_.what.stay.size(), out_.what.limits.size()};
            if (!led_clause(s)) return false;
            if (out_.what.goals.size() != n.goals)
              return fail("a goal until an event: before it, or instead of it?", s, true);
            if (!scope_to_event(n.avoid, n.stay, n.limits, *e))
              return fail(
                  "'until' before something that is no restriction without a time of its own", s);
            continue;
          }
          if (!out_.error.empty()) return false;
        }
        pos_ = s;
      }
      // "by way of the door, go to the chest": stops first, then the clause's goals
      {
        const std::size_t s = pos_;
        if (first_clause && !after && any(lexicon::via_words) > 0 && placeholder()) {
          auto via = goal_places();
          if (via && !via->choice && punct(",")) {
            ++pos_;
            const std::size_t n0 = out_.what.goals.size();
            when lead;
            times(lead);
            std::vector<std::size_t> stops = goals_of(*via, when{}, 0);
            if (!clause(false, lead, std::nullopt))
              return out_.error.empty() ? fail("words I cannot place", s) : false;
            std::vector<std::size_t> later;
            for (std::size_t g = n0; g < out_.what.goals.size(); ++g)
              if (std::find(stops.begin(), stops.end(), g) == stops.end()) later.push_back(g);
            if (later.empty()) return fail("through it on the way to where?", s, true);
            for (auto a : stops)
              for (auto b : later) order(a, b);
            continue;
          }
          if (!out_.error.empty()) return false;
        }
        pos_ = s;
      }
      // "go to Y. Before that, visit X": the goals of this clause come before the last ones
      {
        const std::size_t s = pos_;
        if (!last_goals_.empty() && any_of({"before that", "before this", "before doing that",
                                            "before you do that", "prior to that"})) {
          if (punct(",")) ++pos_;
          const auto later = last_goals_;
          const std::size_t n0 = out_.what.goals.size();
          when lead;
          times(lead);
          if (!clause(false, lead, std::nullopt))
            return out_.error.empty() ? fail("words I cannot place", s) : false;
          if (out_.what.goals.size() == n0) return fail("before that: which goal?", s, true);
          for (auto l : later)
            for (std::size_t g = n0; g < out_.what.goals.size(); ++g) order(g, l);
          continue;
        }
        pos_ = s;
      }
      // "first you go and get the key", "you are confined to the corridor": a subject before
      // a verb of the grammar says nothing more ("you may", "you are not to" keep theirs)
      if (const std::size_t s0 = pos_;
          any(lexicon::negations) == 0 && (pos_ = s0, true) && any_of({"you", "the drone", "we"})) {
        const std::size_t s1 = pos_;
        const bool verb = any(lexicon::motion_verbs) > 0 || any(lexicon::avoid_verbs) > 0 ||
                          any(lexicon::stay_verbs) > 0 || dwell_verb() > 0 ||
                          any(lexicon::negations) > 0;
        pos_ = verb ? s1 : s0;
      } else {
        pos_ = s0;
      }
      if (remark()) continue;
      if (context_clause()) continue;
      if (!out_.error.empty()) return false;
      // "take off, go to X": every flight starts so; said alone before a clause, it says nothing
      if (const std::size_t s0 = pos_;
          any(lexicon::take_off_words) > 0 && (punct(",") || word("and") || word("then"))) {
        if (!out_.what.goals.empty()) return fail("take off again?", s0);
        continue;
      } else {
        pos_ = s0;
      }
      const std::size_t words_start = pos_;  // after the connectives: what is unread
      sometime_ = false;
      when lead;
      times(lead);
      if (punct(",")) ++pos_;
      // "get the key and go to the chest": two goal clauses joined by "and" are a sequence.
      const bool sequence = joined_by_and && goal_clause_last_;
      const bool goal_before = goal_clause_last_;
      joined_by_and = false;
      const std::size_t goals_before = out_.what.goals.size();
      const auto last_before = last_goals_;
      goal_clause_last_ = false;
      const bool limit_before = limit_last_;
      const bool first_said_before = first_said_;
      limit_last_ = false;
      and_sequence_ = sequence || first_said_;
      first_said_ = false;
      before_clause_ = last_goals_;
      limit_last_ = limit_before;
      // After a goal clause a bare place is a goal again unless it is an obstacle ("go to pad
      // a, pad b"; "go to the goal, obstacle 3" stays unread).
      elliptic_ok_ = first_clause || after || first_said_before ||
                     (goal_before && !obstacle_next()) || bare_goal_next();
      adjacent_ = !separated && !after;
      prev_goal_ = goal_before;
      goal_before_ = goal_before;
      separated = false;
      const std::size_t n_avoid = out_.what.avoid.size(), n_stay = out_.what.stay.size(),
                        n_limit = out_.what.limits.size(), n_goal = out_.what.goals.size();
      const auto frontier_before = frontier_;
      const std::size_t n_order = out_.what.order.size();
      carrying_ = reused_goal_ = false;
      if (!clause(after, lead, after_goal)) {
        if (out_.error.empty()) fail("words I cannot place", words_start);
        return false;
      }
      // ("collect the keycard in 10 s and return it to the pad by 25 s": the thing carried,
      // or a place of the clause before said again, says the order)
      if (sequence && !after && !first_said_before && !carrying_ && !reused_goal_ &&
          !carries_words(words_start))
        untie_timed_clauses(last_before, n_goal, n_order, frontier_before);
      if (out_.what.goals.size() == n_goal &&
          !restriction_deadline(n_avoid, n_stay, n_limit, goal_before, last_before, words_start))
        return false;
      context_ref_pending_ = false;  // "it" names the context's place in the next clause only
      if (avoid_while_ && out_.what.goals.size() > n_goal)
        return fail(
            "avoid it the whole flight, or only until you get there? (say 'avoid X for "
            "the whole flight' or 'avoid X on the way to Y')",
            words_start, true);
      avoid_while_ = false;
      prev_avoid_ = {n_avoid, out_.what.avoid.size()};
      avoid_last_ = out_.what.avoid.size() > n_avoid && out_.what.goals.size() == n_goal &&
                    !out_.what.avoid.back().until && !out_.what.avoid.back().window.given;
      restriction_last_ = out_.what.goals.size() == n_goal && out_.what.avoid.size() == n_avoid &&
                          (out_.what.stay.size() > n_stay || out_.what.limits.size() > n_limit);
      if (until_then_) {
        // Only a restriction said with no window or event of its own can end then.
        const std::size_t e = out_.what.goals[*until_then_].places[0];
        const when ew = out_.what.goals[*until_then_].window;
        bool took = out_.what.goals.size() == n_goal;
        for (std::size_t k = n_avoid; k < out_.what.avoid.size(); ++k) {
          auto& a = out_.what.avoid[k];
          took = took && !a.until && !a.window.given && a.margin < 0;
          a.until = e;
          a.until_window = ew;
        }
        for (std::size_t k = n_stay; k < out_.what.stay.size(); ++k) {
          auto& c = out_.what.stay[k];
          took = took && !c.until && !c.window.given;
          c.until = e;
        }
        for (std::size_t k = n_limit; k < out_.what.limits.size(); ++k) {
          auto& l = out_.what.limits[k];
          took = took && !l.until && !l.window.given;
          l.until = e;
        }
        took = took && out_.what.avoid.size() + out_.what.stay.size() + out_.what.limits.size() >
                           n_avoid + n_stay + n_limit;
        until_then_.reset();
        if (!took) return fail("'until then' before something that is no restriction", words_start);
      }
      after_goal.reset();
      after = false;
      first_clause = false;
      (void)goals_before;
      (void)last_before;
    }
    return true;
  }

  /// "goal, avoid all obstacles, within 20s": a deadline word ("within", "by", "in":
  /// lexicon::event_deadline_words) places an event, and a restriction holds for a span ("for
  /// the first 20 s", "before 20 s"), so a deadline said of the restrictions of a clause with no
  /// goal (those added from the counts given) is the deadline of the one goal of the clause
  /// before, when that goal has no time or stay of its own; else a question. False when refused.
  bool restriction_deadline(std::size_t n_avoid, std::size_t n_stay, std::size_t n_limit,
                            bool goal_before, const std::vector<std::size_t>& before,
                            std::size_t from) {
    auto& t = out_.what;
    std::vector<when*> said;
    auto take = [&](when& w) {
      if (w.given && w.deadline && w.lo <= 0 && w.hi && !w.hold) said.push_back(&w);
    };
    for (std::size_t k = n_avoid; k < t.avoid.size(); ++k) take(t.avoid[k].window);
    for (std::size_t k = n_stay; k < t.stay.size(); ++k) take(t.stay[k].window);
    for (std::size_t k = n_limit; k < t.limits.size(); ++k) take(t.limits[k].window);
    if (said.empty()) return true;
    const double hi = *said.front()->hi;
    bool one_time = true;
    for (const when* w : said) one_time = one_time && *w->hi == hi;
    if (one_time && goal_before && before.size() == 1) {
      goal& g = t.goals[before[0]];
      if (!g.window.given && !g.at_end && g.dwell == 0) {
        g.window.hi = hi;
        g.window.given = true;
        g.window.deadline = true;
        for (when* w : said) *w = when{};
        return true;
      }
    }
    return fail(
        "a deadline ('within', 'by', 'in') is for reaching a place, and a restriction holds for "
        "a time: is the time for a goal (say it after that goal), or for the first seconds of "
        "the flight (say 'for the first ...')?",
        from, true);
  }

  /// Whether the words from `from` to here carry a thing or come back with it ("return it to
  /// the pad", "bring them"): a clause that does says its order by them.
  bool carries_words(std::size_t from) const {
    static constexpr std::string_view carry[] = {"it",      "them", "bring", "return", "carry",
                                                 "deliver", "take", "drop",  "fetch",  "back"};
    for (std::size_t k = from; k < pos_ && k < t_.size(); ++k)
      if (t_[k].kind == token_kind::word &&
          std::find(std::begin(carry), std::end(carry), t_[k].text) != std::end(carry))
        return true;
    return false;
  }

  /// "be at X in the first 20 s and at Y between 30 and 50 s": "and" between two goal clauses
  /// reads as a sequence, but where each clause says its own time the times say when, and
  /// the "and" only joins them: the orders the "and" alone made (from the goals of the clause
  /// before, `before`, to the goals added from `n_goal` on, among the orders from `n_order` on)
  /// are taken back, and the frontier is the one before the clause with the new goals added.
  void untie_timed_clauses(const std::vector<std::size_t>& before, std::size_t n_goal,
                           std::size_t n_order, const std::vector<std::size_t>& frontier_before) {
    auto& w = out_.what;
    if (before.empty() || w.goals.size() == n_goal) return;
    auto timed = [&](std::size_t g) {
      return w.goals[g].window.given && !w.goals[g].at_end && !w.goals[g].window.by_end;
    };
    for (auto b : before)
      if (!timed(b)) return;
    for (std::size_t g = n_goal; g < w.goals.size(); ++g)
      if (!timed(g)) return;
    auto made_by_and = [&](const std::pair<std::size_t, std::size_t>& e) {
      return std::find(before.begin(), before.end(), e.first) != before.end() && e.second >= n_goal;
    };
    // Orders the clause's own words made (within it) stay; only a tie from before goes.
    std::vector<std::pair<std::size_t, std::size_t>> kept(
        w.order.begin(), w.order.begin() + static_cast<std::ptrdiff_t>(n_order));
    bool untied = false;
    for (std::size_t k = n_order; k < w.order.size(); ++k) {
      if (made_by_and(w.order[k]))
        untied = true;
      else
        kept.push_back(w.order[k]);
    }
    if (!untied) return;
    w.order = std::move(kept);
    std::vector<std::size_t> f = frontier_before;
    for (auto g : frontier_)
      if (std::find(f.begin(), f.end(), g) == f.end()) f.push_back(g);
    frontier_ = std::move(f);
  }

  /// Whether the places next are goals said bare after a restriction ("never above 3 m, pad b
  /// and pad d", "avoid the forklift, dropoff"): none is an obstacle, and either the clause
  /// before closed its places (a limit, a containment, a distance said) or each is a goal or
  /// a key of the scene (no list of things to avoid goes on with those). Takes nothing.
  bool bare_goal_next() {
    if (!placeholder()) return false;
    const reference& r = refs_[static_cast<std::size_t>(at()->value)];
    if (!r.error.empty() || r.objects.empty()) return false;
    bool goals = true;
    for (auto o : r.objects) {
      const auto role = s_.objects[o].role;
      if (role == mission::role::obstacle) return false;
      goals = goals && (role == mission::role::goal || role == mission::role::key);
    }
    const bool closed =
        restriction_last_ || limit_last_ ||
        (avoid_last_ && !out_.what.avoid.empty() && out_.what.avoid.back().margin >= 0);
    return closed || goals;
  }
  /// How many goals and restrictions the task held before a clause.
  struct task_counts {
    std::size_t goals, avoid, stay, limits;
  };
  /// The clause after a phrase that leads it ("until you reach Y, ..."), with its own time
  /// words; false when refused (`s` opens the phrase: what is unread).
  bool led_clause(std::size_t s) {
    when lead;
    times(lead);
    if (clause(false, lead, std::nullopt)) return true;
    return out_.error.empty() ? fail("words I cannot place", s) : false;
  }
  /// The restrictions added since the counts given end when `e` is reached; false when
  /// there is none, or one with a window, an event or a distance of its own.
  bool scope_to_event(std::size_t n_avoid, std::size_t n_stay, std::size_t n_limit, std::size_t e) {
    auto& w = out_.what;
    if (w.avoid.size() + w.stay.size() + w.limits.size() == n_avoid + n_stay + n_limit)
      return false;
    for (std::size_t k = n_avoid; k < w.avoid.size(); ++k) {
      auto& a = w.avoid[k];
      if (a.until || a.window.given || a.margin >= 0) return false;
      a.until = e;
    }
    for (std::size_t k = n_stay; k < w.stay.size(); ++k) {
      auto& c = w.stay[k];
      if (c.until || c.window.given) return false;
      c.until = e;
    }
    for (std::size_t k = n_limit; k < w.limits.size(); ++k) {
      auto& l = w.limits[k];
      if (l.until || l.window.given) return false;
      l.until = e;
    }
    return true;
  }
  /// The words that make a would-be remark or context ask something of the drone: the first
  /// words of the grammar's verbs, and lexicon::remark_asks.
  static const std::set<std::string, std::less<>>& asking_words() {
    static const std::set<std::string, std::less<>> asks = [] {
      std::set<std::string, std::less<>> w;
      auto words = [&](const auto& table, bool first_only) {
        for (std::string_view p : table) {
          std::size_t b = 0;
          while (b < p.size()) {
            std::size_t e = p.find(' ', b);
            if (e == std::string_view::npos) e = p.size();
            w.emplace(p.substr(b, e - b));
            if (first_only) break;
            b = e + 1;
          }
        }
      };
      words(lexicon::motion_verbs, true);
      words(lexicon::avoid_verbs, true);
      words(lexicon::stay_verbs, true);
      words(lexicon::dwell_verbs, true);
      words(lexicon::leave_verbs, true);
      // (the verbs of negated_verbs ask only after a negation, itself a word that asks: "i
      // run the shop floor" is context)
      words(lexicon::remark_asks, false);
      return w;
    }();
    return asks;
  }
  /// Context and reasons, said around the task, skipped and said back (reading::context):
  /// "the paint is still wet", "we are testing the door sensor", "rack 1 is in the way"
  /// (before "so do not hit it"), "so the magnet can latch onto it" (a purpose after "so").
  /// A declarative clause: it opens with a subject that is not the drone or "you"
  /// (lexicon::context_subjects, or places joined by "and" before a copula), or, after "so",
  /// with a subject and a modal of ability (lexicon::context_purpose); up to its end (a mark,
  /// "and", "but", "so", "then") it holds no number and no word that could ask, restrict or
  /// permit (asking_words(), lexicon::context_asks; "has" / "have" only before "to"). A place
  /// it names is kept for "it" / "them" in the next clause, and must be named by the task
  /// (context_places_named()): context about a place nothing else mentions is asked about.
  bool context_clause() {
    const std::size_t save = pos_;
    const auto& asks = asking_words();
    auto is_word = [&](std::size_t k, std::string_view w) {
      return k < t_.size() && t_[k].kind == token_kind::word && t_[k].text == w;
    };
    auto in = [](const auto& table, std::string_view w) {
      return std::find(std::begin(table), std::end(table), w) != std::end(table);
    };
    const bool purpose = pos_ > 0 && t_[pos_ - 1].kind == token_kind::word &&
                         (t_[pos_ - 1].text == "so" || t_[pos_ - 1].text == "that") &&
                         (t_[pos_ - 1].text == "so" || is_word(pos_ - 2, "so"));
    std::size_t k = pos_;
    std::vector<std::size_t> places;  // token indices of the places named
    bool determiner = false;
    std::size_t subjects = 0;  // how many places open the clause as its subject
    if (word("the") && placeholder(1)) ++k;
    if (t_[k].kind == token_kind::placeholder) {
      // "[rack 1] is in the way", "[obstacle 3] and [obstacle 6] are the two hanging up high"
      while (k < t_.size() && t_[k].kind == token_kind::placeholder) {
        places.push_back(k++);
        if (is_word(k, "and") && k + 1 < t_.size() && t_[k + 1].kind == token_kind::placeholder)
          ++k;
      }
      if (!(k < t_.size() && t_[k].kind == token_kind::word &&
            in(lexicon::context_copulas, t_[k].text)))
        return false;
      subjects = places.size();
    } else if (const std::size_t n = any(lexicon::context_subjects); n > 0) {
      k = pos_;
      pos_ = save;
      if (is_word(k, "to")) return false;  // "it has to"
      // a determiner opens a noun that is no place ("the paint"), and a verb must follow it:
      // "the door, then the chest" is a list of goals, not context
      determiner = n == 1 && in(lexicon::context_determiners, t_[save].text);
      if (determiner && !(k < t_.size() && t_[k].kind == token_kind::word)) return false;
    } else if (purpose && any(lexicon::context_purpose) > 0) {
      k = pos_;
      pos_ = save;
    } else {
      return false;
    }
    const std::size_t first = k;
    bool modal_ok = purpose;
    for (; k < t_.size(); ++k) {
      const token& x = t_[k];
      if (x.kind == token_kind::punct ||
          (x.kind == token_kind::word &&
           (x.text == "and" || x.text == "but" || x.text == "so" || x.text == "then")))
        break;
      if (x.kind == token_kind::placeholder) {
        places.push_back(k);
        continue;
      }
      if (x.kind != token_kind::word) return false;  // a number or a duration
      if (modal_ok && in(lexicon::context_modals, x.text)) {
        modal_ok = false;               // one modal of ability in a purpose ("so it can top up")
        if (is_word(k + 1, "be")) ++k;  // "so the battery can be swapped"
        continue;
      }
      // a copula says what something is ("the walls are made of glass"); "has to" asks
      const bool copula = in(lexicon::context_copulas, x.text) && !is_word(k + 1, "to");
      if ((asks.count(x.text) > 0 && !copula) || in(lexicon::context_asks, x.text)) return false;
    }
    if (k - save < 2 || k == first) return false;
    // "the robot goes to the red room": the drone by another name, or a verb of the grammar
    // inflected ("goes", "visiting", "entered") in a clause that names a place, is no context
    if (determiner) {
      const std::size_t d = pos_;
      pos_ = save;
      const bool drone = any(lexicon::drone_objects) > 0;
      pos_ = d;
      if (drone) return false;
    }
    if (!places.empty())
      for (std::size_t m = first; m < k; ++m)
        // a participle after a copula says a state ("the forklift is parked by the gate")
        if (t_[m].kind == token_kind::word && inflected_ask(t_[m].text) &&
            !(t_[m].text.ends_with("ed") && m > 0 && t_[m - 1].kind == token_kind::word &&
              in(lexicon::context_copulas, t_[m - 1].text)))
          return false;
    if (determiner) {
      bool verb = false;
      for (std::size_t m = first + 1; m < k; ++m)
        verb = verb || (t_[m].kind == token_kind::word &&
                        (in(lexicon::context_copulas, t_[m].text) ||
                         in(lexicon::context_modals, t_[m].text) || t_[m].text.ends_with("ed") ||
                         (t_[m].text.ends_with("s") && !t_[m].text.ends_with("ss"))));
      if (!verb) return false;
    }
    for (std::size_t p : places) {
      const reference& r = refs_[static_cast<std::size_t>(t_[p].value)];
      if (!r.error.empty()) return false;  // read by the grammar, or refused there
    }
    contexts_.push_back({{t_[save].begin, t_[k - 1].end}, {}, {}, false});
    auto& c = contexts_.back();
    for (std::size_t p : places) {
      const reference& r = refs_[static_cast<std::size_t>(t_[p].value)];
      // a place after a preposition of place only says where the subject is ("parked by the
      // gate"); it need not be named by the task where another place of the clause is
      auto word_at = [&](std::size_t m) {
        return m >= save && t_[m].kind == token_kind::word ? std::string_view(t_[m].text)
                                                           : std::string_view();
      };
      const bool locative =
          p > save && (in(lexicon::context_locatives, word_at(p - 1)) ||
                       // "next to", "close to", "in front of", "on top of", "either side of"
                       (p > save + 1 && (word_at(p - 1) == "to" || word_at(p - 1) == "of") &&
                        in(lexicon::context_locative_heads, word_at(p - 2))));
      for (auto o : r.objects) c.places.push_back({o, locative});
    }
    // "it" / "them" after it: the places it opens with ("the forklift is parked by the gate, so
    // keep clear of it"), else all it names
    if (subjects > 0) places.resize(subjects);
    for (std::size_t p = 0; p < subjects; ++p)
      for (auto o : refs_[static_cast<std::size_t>(t_[places[p]].value)].objects)
        c.subjects.push_back(o);
    context_ref_ = reference{};
    for (std::size_t p : places)
      for (auto o : refs_[static_cast<std::size_t>(t_[p].value)].objects)
        if (std::find(context_ref_.objects.begin(), context_ref_.objects.end(), o) ==
            context_ref_.objects.end())
          context_ref_.objects.push_back(o);
    if (!places.empty()) {
      context_ref_.begin = refs_[static_cast<std::size_t>(t_[places[0]].value)].begin;
      context_ref_.end = refs_[static_cast<std::size_t>(t_[places.back()].value)].end;
    }
    context_ref_.plural = context_ref_.objects.size() > 1;
    context_ref_pending_ = !places.empty();
    pos_ = k;
    return true;
  }
  struct context_said {
    word_span where;
    std::vector<std::pair<std::size_t, bool>> places;  ///< (object, after a locative)
    std::vector<std::size_t> subjects;                 ///< the objects it opens with
    bool referred = false;  ///< "it" / "them" in the clause after it named its places
  };
  std::vector<context_said> contexts_;  ///< the context clauses skipped, in order
  /// Whether `w` is an inflected form of a word of asking_words() ("goes", "visiting",
  /// "entered", "flies").
  static bool inflected_ask(std::string_view w) {
    const auto& asks = asking_words();
    auto has = [&](std::string_view stem) { return !stem.empty() && asks.count(stem) > 0; };
    auto strip = [&](std::string_view suffix) -> std::string_view {
      return w.size() > suffix.size() + 1 && w.ends_with(suffix)
                 ? w.substr(0, w.size() - suffix.size())
                 : std::string_view();
    };
    for (std::string_view suf : {"s", "es", "ed", "d", "ing"}) {
      const std::string_view st = strip(suf);
      if (st.empty()) continue;
      if (has(st) || has(std::string(st) + "e")) return true;
      if (st.size() > 2 && st[st.size() - 1] == st[st.size() - 2] &&
          has(st.substr(0, st.size() - 1)))
        return true;  // "stopping", "dropped"
    }
    if (const std::string_view st = strip("ies"); !st.empty() && has(std::string(st) + "y"))
      return true;  // "flies"
    if (const std::string_view st = strip("ied"); !st.empty() && has(std::string(st) + "y"))
      return true;
    return false;
  }
  reference context_ref_;             ///< the places of the context clause said last
  bool context_ref_pending_ = false;  ///< ... and the clause after it is not read yet
  /// Every place a context clause names is named by the task too (a goal, an avoidance, a
  /// stay, an event), but for one after a preposition of place beside a place that is: "the
  /// forklift is parked by the gate, so keep clear of it" asks nothing of the gate; "somebody
  /// is working in the blue room. Go to the red room" asks what to do about the blue room.
  void context_places_named() {
    const auto& w = out_.what;
    // a place of a choice is not named enough: "go to the red room or the blue room; the blue
    // room is occupied" may mean the red room
    auto restricted = [&](std::size_t o) {
      for (const auto& a : w.avoid)
        if (a.object == o || a.until == o) return true;
      for (const auto& c : w.stay)
        if (c.object == o || c.until == o) return true;
      return false;
    };
    auto named = [&](std::size_t o) {
      for (const auto& g : w.goals)
        if (g.places.size() == 1 && g.places[0] == o) return true;
      for (const auto& a : w.avoid)
        if (a.object == o || a.until == o) return true;
      for (const auto& c : w.stay)
        if (c.object == o || c.until == o) return true;
      for (const auto& l : w.limits)
        if (l.until == o) return true;
      return false;
    };
    for (const auto& c : contexts_) {
      bool any_named = false;
      for (const auto& [o, locative] : c.places) any_named = any_named || named(o);
      for (const auto& [o, locative] : c.places) {
        // what the context says of a place it opens with ("the statue is fragile") bears on
        // the task only where "it" takes it up after, or a restriction names it
        const bool subject = std::find(c.subjects.begin(), c.subjects.end(), o) != c.subjects.end();
        const bool ok = subject ? c.referred || restricted(o) : named(o) || (locative && any_named);
        if (!ok) {
          const std::string& name = s_.objects[o].name;
          fail("what should I do about '" + name +
                   "'? I read the words as context, not as a task (say 'avoid " + name +
                   "' or 'go to " + name + "')",
               0, true);
          out_.unread.assign(1, {c.where.begin, c.where.end});
          return;
        }
      }
      out_.context.push_back(c.where);
    }
  }
  /// A remark about a thing, skipped whole ("its in the corner", "they are close to it", "its
  /// only a marker today"): a clause that opens with a pronoun and a copula and, up to its
  /// end, names no place, says no number, and has no word that could ask anything of the
  /// drone (a verb of the grammar, a negation, a permission, "you", "target"). Anything more
  /// is read, or refused.
  bool remark() {
    const std::size_t save = pos_;
    if (!any(lexicon::remark_openings)) return false;
    const auto& asks = asking_words();
    std::size_t k = pos_;
    for (; k < t_.size(); ++k) {
      const token& x = t_[k];
      // "and" goes on with the remark when a word that asks nothing follows ("small and shiny")
      const bool and_goes_on = x.kind == token_kind::word && x.text == "and" && k + 1 < t_.size() &&
                               t_[k + 1].kind == token_kind::word &&
                               asks.count(t_[k + 1].text) == 0;
      if (x.kind == token_kind::punct ||
          (x.kind == token_kind::word && !and_goes_on &&
           (x.text == "and" || x.text == "but" || x.text == "so" || x.text == "then")))
        break;
      if (x.kind != token_kind::word || asks.count(x.text) > 0) {
        pos_ = save;
        return false;
      }
    }
    if (k == pos_) {
      pos_ = save;
      return false;
    }
    out_.context.push_back({t_[save].begin, t_[k - 1].end});
    pos_ = k;
    return true;
  }
  /// The end of the window of the one restriction said so far, when it has one from take-off
  /// ("for the first 15 s") and no goal came before the clause's own; else nothing.
  std::optional<double> last_window_end(std::size_t goals_of_clause) const {
    const auto& w = out_.what;
    std::optional<double> end;
    int n = 0;
    auto take = [&](const when& x) {
      ++n;
      if (x.given && x.lo <= 0 && x.hi && !x.hold) end = x.hi;
    };
    for (const auto& a : w.avoid) take(a.window);
    for (const auto& c : w.stay) take(c.window);
    for (const auto& l : w.limits) take(l.window);
    if (n != 1 || w.goals.size() != goals_of_clause) return std::nullopt;
    return end;
  }
  /// The avoidances [first, second) the clause before added.
  std::pair<std::size_t, std::size_t> prev_avoid_{0, 0};
  /// "stay away from the shelves, half a metre at least": a distance said alone after an
  /// avoidance is its margin.
  bool distance_apposition() {
    const std::size_t save = pos_;
    const auto [b, e] = prev_avoid_;
    if (b >= e || e != out_.what.avoid.size()) return false;
    any_of({"at least", "a minimum of", "no less than", "by at least", "by"});
    auto d = length_with_unit();
    if (!d) return (pos_ = save, false);
    any_of({"at least", "minimum", "at a minimum", "or more", "of clearance", "clearance", "away",
            "clear", "of space", "at all times"});
    if (!(sentence_end() || punct(",") || word("and") || word("but"))) return (pos_ = save, false);
    for (std::size_t k = b; k < e; ++k)
      if (out_.what.avoid[k].margin >= 0 || out_.what.avoid[k].until)
        return fail("which distance holds?", save, true);
    for (std::size_t k = b; k < e; ++k) out_.what.avoid[k].margin = *d;
    return true;
  }
  bool restriction_last_ = false;  ///< the clause before only kept a place or a limit
  bool avoid_last_ = false;        ///< the clause before only avoided, for the whole flight
  bool avoid_while_ = false;       ///< ... and "while" came after it
  bool prev_goal_ = false;         ///< the clause before this one was a goal clause
  bool goal_before_ = false;  ///< the same, kept for the elliptic goal ("and at pad d after 40 s")
  std::optional<std::size_t> until_then_;  ///< "until then, ...": the goal that ends it
  /// `w` joined to the window `o` of a goal said before ("after 5 s" and then "not after 20
  /// s"); false when they clash (two starts, two deadlines, a held window).
  static bool merge_window(when& o, const when& w) {
    if (!o.given) {
      o = w;
      return true;
    }
    if (o.hold || w.hold || (o.lo > 0 && w.lo > 0) || (o.hi && w.hi)) return false;
    if (w.lo > 0) o.lo = w.lo;
    if (w.hi) o.hi = w.hi;
    return true;
  }
  bool clause(bool after, when lead, std::optional<std::size_t> after_goal) {
    if (!out_.error.empty()) return false;
    // "reach the goal, but not before 10 s": a time alone after a goal clause is that goal's
    if (lead.given && prev_goal_ && !last_goals_.empty() &&
        (sentence_end() || punct(",") || word("and") || word("but"))) {
      for (auto g : last_goals_) {
        goal& x = out_.what.goals[g];
        if (x.at_end || x.near >= 0 || !merge_window(x.window, lead))
          return fail("two times for one goal: which holds?", pos_ > 0 ? pos_ - 1 : 0, true);
      }
      return true;
    }
    // "stay at the statue for 16 seconds, just hanging around": a stay said again
    if (!lead.given && !last_goals_.empty()) {
      const goal& g = out_.what.goals[last_goals_.back()];
      const std::size_t s0 = pos_;
      if ((g.dwell > 0 || g.at_end || g.window.hold) && any(lexicon::dwell_restatements) > 0 &&
          (sentence_end() || punct(",")))
        return true;
      pos_ = s0;
    }
    const std::size_t n_avoid = out_.what.avoid.size();
    auto try_rule = [&](auto&& rule) {
      const std::size_t save = pos_;
      if (rule()) return true;
      if (out_.error.empty()) pos_ = save;
      return false;
    };
    if (try_rule([&] { return permission_clause(after_goal); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return not_before_clause(); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return release_clause(after_goal); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return ignore_clause(); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return finish_clause(after, lead); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return shared_deadline_clause(); })) return true;
    if (!out_.error.empty()) return false;
    if (!lead.given && try_rule([&] { return there_time_clause(); })) return true;
    if (!out_.error.empty()) return false;
    if (!lead.given && try_rule([&] { return distance_apposition(); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return clearance_clause(lead); }))
      return after ? refuse_then_rule(n_avoid) : true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return near_goal_clause(after, lead); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return limit_clause(lead); })) return true;
    if (!out_.error.empty()) return false;
    const std::size_t n_stay = out_.what.stay.size();
    if (try_rule([&] { return stay_clause(after, lead); }))
      return after && out_.what.stay.size() > n_stay ? refuse_then_rule(n_avoid) : true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return avoid_clause(lead); }))
      return after ? refuse_then_rule(n_avoid) : true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return passive_avoid(lead); }))
      return after ? refuse_then_rule(n_avoid) : true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return dwell_clause(after, lead); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return copula_goal(after, lead); })) return true;
    if (!out_.error.empty()) return false;
    if (try_rule([&] { return goal_clause(after, lead); })) return true;
    return false;
  }
  /// "the chest is your target", "your destination is the red room": a goal said by a
  /// copula, with its time after it.
  bool copula_goal(bool after, when lead) {
    const std::size_t save = pos_;
    // A role word ("your target", "the destination") is a reference of its own: it must hold
    // the place named on the other side of "is".
    auto role_of = [&](std::size_t k) -> const reference* {
      const token* x = at(k);
      if (!x || x->kind != token_kind::placeholder) return nullptr;
      return &refs_[static_cast<std::size_t>(x->value)];
    };
    auto holds = [](const reference* role, const std::vector<std::size_t>& place) {
      return role && !place.empty() && std::all_of(place.begin(), place.end(), [&](std::size_t o) {
               return std::find(role->objects.begin(), role->objects.end(), o) !=
                      role->objects.end();
             });
    };
    bool before = any(lexicon::copula_goal_before) > 0;
    const reference* role = nullptr;
    if (!before && any_of({"your", "the", "our", "my"}) && role_of(0) && word("is", 1)) {
      role = role_of(0);  // "your destination is the dropoff zone"
      pos_ += 2;
      before = true;
    } else if (!before && (pos_ = save, role_of(0)) && punct(":", 1)) {
      role = role_of(0);  // "Destination: pickup zone"
      pos_ += 2;
      before = true;
    } else if (!before) {
      pos_ = save;
    }
    one_place_ = true;
    auto p = goal_places();
    one_place_ = false;
    if (!p || p->items.size() != 1) return out_.error.empty() ? (pos_ = save, false) : false;
    if (role && !holds(role, p->items[0])) return (pos_ = save, false);
    const std::size_t save_is = pos_;
    if (!before && any(lexicon::copula_goal_after) == 0) {
      // "the chest is your target"
      if (word("is") && any_of({"is your", "is the", "is our", "is my"}) && role_of(0) &&
          holds(role_of(0), p->items[0])) {
        ++pos_;
      } else if (pos_ = save_is, word("is") && role_of(1) && holds(role_of(1), p->items[0])) {
        pos_ += 2;  // "pad f is the target": "the" went into the role's words
      } else {
        pos_ = save;
        return false;
      }
    }
    // "i need pad f checked by 70 s": the need is the goal, its participle says nothing more
    if (before) any(lexicon::participles);
    when w = lead;
    times(w);
    auto g = add_goal(p->items[0], w, 0, p->where);
    place_goals({g}, after || and_sequence_);
    goal_clause_last_ = true;
    return out_.error.empty();
  }
  /// Every restriction said so far ends when `e` is reached: those that end then already say
  /// it again; with `lift`, one with no window or event of its own is made to end then. False
  /// (nothing changed) when there is none, or one that ends otherwise.
  bool release(std::optional<std::size_t> e, bool lift) {
    if (!e) return false;
    auto& w = out_.what;
    if (w.avoid.empty() && w.stay.empty() && w.limits.empty()) return false;
    auto fits = [&](const auto& r) { return r.until ? *r.until == *e : lift && !r.window.given; };
    for (const auto& a : w.avoid)
      if (!fits(a) || (!a.until && a.margin >= 0)) return false;
    for (const auto& c : w.stay)
      if (!fits(c)) return false;
    for (const auto& l : w.limits)
      if (!fits(l)) return false;
    for (auto& a : w.avoid) a.until = e;
    for (auto& c : w.stay) c.until = e;
    for (auto& l : w.limits) l.until = e;
    return true;
  }
  /// "get to the goal after 15 s, not before": the goal said last is kept out of until its
  /// window opens (not only reached in it).
  bool not_before_clause() {
    const std::size_t save = pos_;
    if (!prev_goal_ || last_goals_.size() != 1) return false;
    if (!any_of({"not before", "not before that", "not before then", "not earlier", "no earlier",
                 "not any earlier", "not any sooner", "not sooner", "no sooner"}))
      return false;
    if (!(sentence_end() || punct(",") || word("and") || word("but"))) return (pos_ = save, false);
    const goal& g = out_.what.goals[last_goals_[0]];
    if (g.places.size() != 1 || g.at_end || g.window.hold || g.window.lo <= 0 || g.near >= 0)
      return fail("not before when?", save, true);
    when w;
    w.lo = 0;
    w.hi = g.window.lo;
    w.given = true;
    out_.what.avoid.push_back(
        {g.places[0], w, {}, when{}, {t_[save].begin, t_[pos_ - 1].end}, -1, true});
    return true;
  }
  /// The event that ends the restriction said last, if it has one.
  std::optional<std::size_t> last_until() const {
    const auto& w = out_.what;
    word_span best{};
    std::optional<std::size_t> e;
    auto take = [&](const auto& r) {
      if (r.where.begin >= best.begin) best = r.where, e = r.until;
    };
    for (const auto& a : w.avoid) take(a);
    for (const auto& c : w.stay) take(c);
    for (const auto& l : w.limits) take(l);
    return e;
  }
  /// "after that you can go anywhere", "once there, do what you like": a release naming no
  /// place ends every restriction said before at the event; "then you may climb" only where
  /// they end then already. Anything else is asked.
  bool release_clause(std::optional<std::size_t> after_goal) {
    const std::size_t save = pos_;
    const bool any_way = any(lexicon::release_words) > 0;
    if (!any_way && any(lexicon::release_again_words) == 0) return false;
    any_of({"you like", "you want", "after that", "afterwards", "then"});
    if (!(sentence_end() || punct(",") || word("and") || word("but"))) return (pos_ = save, false);
    if (!after_goal) after_goal = last_until();
    if (!release(after_goal, any_way))
      return fail("free after what? (say 'avoid X until you reach Y')", save, true);
    return true;
  }
  /// "you can ignore obstacle 3": an avoidance of it said before, for the whole flight, is
  /// lifted (nothing is asked of it either way); "the others you can ignore" after an
  /// avoidance of some of a group asks nothing of the rest.
  bool ignore_clause() {
    const std::size_t save = pos_;
    if (any(lexicon::rest_words) > 0) {
      any(lexicon::permission_words);
      if (any(lexicon::ignore_words) > 0 ||
          any_of({"do not matter", "does not matter", "are fine"})) {
        if (!(sentence_end() || punct(",") || word("and") || word("but")))
          return (pos_ = save, false);
        if (out_.what.avoid.empty()) return fail("the others than what?", save, true);
        return true;
      }
      return (pos_ = save, false);
    }
    if (any(lexicon::ignore_words) == 0) return false;
    auto objs = object_list();
    if (!objs) return out_.error.empty() ? (pos_ = save, false) : false;
    if (!(sentence_end() || punct(",") || word("and") || word("but"))) return (pos_ = save, false);
    auto& av = out_.what.avoid;
    for (auto o : *objs)
      for (const auto& a : av)
        if (a.object == o && (a.until || a.window.given || a.margin >= 0))
          return fail("avoid it or ignore it?", save, true);
    av.erase(std::remove_if(av.begin(), av.end(),
                            [&](const avoidance& a) {
                              return std::find(objs->begin(), objs->end(), a.object) != objs->end();
                            }),
             av.end());
    return true;
  }
  /// "X, then avoid Y": a restriction that starts at an event is not read.
  bool refuse_then_rule(std::size_t) {
    return fail("'then' before a restriction (one that starts when a goal is reached)", 0);
  }
};

}  // namespace clauses_detail

/// The task a lifted command asks for, or the refusal (see the file comment).
inline reading read_clauses(const lifted& l, const mission::scenario& s) {
  clauses_detail::parser p(l, s);
  return p.run();
}

}  // namespace vernacopter::translate
