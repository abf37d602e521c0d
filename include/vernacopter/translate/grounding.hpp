#pragma once
/// \file
/// Grounding: which scene objects a few words of a command mean, and the command lifted with
/// each such expression replaced by a placeholder (`lift`), for the translator (translate.hpp).
/// Objects are named by:
///
/// - their name, in any case, with spaces for underscores and between letters and digits:
///   "NE_inside_wall", "ne inside wall", "obstacle4", "obstacle 4", "obstacle four";
/// - part of their name that ends with its last word: "the west wall" (west_inside_wall),
///   "the key" (door_key) — only when one object fits;
/// - a role word: "the goal", "the target", "the key", "the door", "the room" / "the bounds" /
///   "the arena" (the bounds object) — only when the scene has one object of that role;
/// - a plural: "obstacles", "walls", "shelves", "goals" (every object of that role, or whose
///   name ends in that word), also with a number list: "obstacles 1 and 7".
///
/// `lift` also reads an object's aliases (when its name does not match), ordinals ("the first
/// floor" for floor_1, "the 2nd shelf", "the ground / top floor" by height), number markers
/// ("obstacle number five", "no 3"), misspellings (`spelled`: a word the lexicon and the scene
/// do not know, read as the one nearest word they know: "pikup", "aviod", "keey out"), names
/// written as one word ("watercooler"), a possessive without its apostrophe ("obstacle7s"),
/// common synonyms of a name's word ("doorway" for a door, "hallway" for a corridor), and an
/// indefinite in an avoidance as every one ("never hit a shelf", "no wall collisions"; in a
/// goal, "go to a shelf" stays a question). Slips of speech too (`spoken`, `repaired`): letters
/// and numbers misheard after a noun whose names they complete ("pad dee", "obstacle for"),
/// number words side by side in a list, ranges of letters ("pads a through f"), and self-repairs
/// ("pad d i mean pad e": the name after the repair replaces the one before); and a corner said
/// of a thing where its box stands there (`described`).
///
/// Longest match first: the words "the west inside wall" are one name, not "the west" and
/// more. An ambiguous singular ("the wall" when there are five) is an error that lists the
/// candidates, never a guess.

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "../mission/scenario.hpp"
#include "../stl/scene.hpp"
#include "lexicon.hpp"
#include "words.hpp"

namespace vernacopter::translate {

/// The words of an object name: "NE_inside_wall" → {ne, inside, wall}, "obstacle4" →
/// {obstacle, 4}, "shelf_2b" → {shelf, 2, b}.
inline std::vector<std::string> name_parts(std::string_view name) {
  std::vector<std::string> out;
  std::string cur;
  int cur_kind = 0;  // 1 letters, 2 digits
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  for (char c : name) {
    const int k = english::detail::is_digit(c) ? 2 : english::detail::is_alpha(c) ? 1 : 0;
    if (k == 0) {
      flush();
      cur_kind = 0;
      continue;
    }
    if (k != cur_kind) flush();
    cur_kind = k;
    cur += english::detail::lower(c);
  }
  flush();
  // "04" and "4" are the same number.
  for (auto& p : out)
    if (english::detail::is_digit(p[0])) {
      std::size_t z = 0;
      while (z + 1 < p.size() && p[z] == '0') ++z;
      p = p.substr(z);
    }
  return out;
}

/// name_parts of every object of a scenario, in scene order (computed once per command).
using object_parts_t = std::vector<std::vector<std::string>>;
inline object_parts_t object_parts(const mission::scenario& s) {
  object_parts_t out;
  out.reserve(s.objects.size());
  for (const auto& o : s.objects) out.push_back(name_parts(o.name));
  return out;
}

/// English plural to singular for the nouns names are made of ("walls", "shelves", "boxes",
/// "obstacles"); nullopt when `w` does not look plural.
inline std::optional<std::string> singular_of(std::string_view w) {
  if (w.size() < 3 || w.back() != 's' || w.ends_with("ss")) return std::nullopt;
  if (w.ends_with("ves")) return std::string(w.substr(0, w.size() - 3)) + "f";  // shelves
  if (w.ends_with("ies")) return std::string(w.substr(0, w.size() - 3)) + "y";  // batteries
  if (w.ends_with("xes") || w.ends_with("ches") || w.ends_with("shes"))
    return std::string(w.substr(0, w.size() - 2));  // boxes, benches
  return std::string(w.substr(0, w.size() - 1));
}

/// The role a word stands for ("goal", "target", "room", ...), if any.
inline std::optional<mission::role> role_word(std::string_view w) {
  if (w == "goal" || w == "target" || w == "destination") return mission::role::goal;
  if (w == "obstacle") return mission::role::obstacle;
  if (w == "key") return mission::role::key;
  if (w == "door") return mission::role::door;
  if (w == "room" || w == "bounds" || w == "boundary" || w == "boundaries" || w == "arena")
    return mission::role::bounds;
  return std::nullopt;
}

/// The answer of `match_objects`.
struct object_match {
  std::size_t tokens = 0;            ///< how many tokens the reference spans (0: none)
  std::vector<std::size_t> objects;  ///< indices into scenario::objects, in scene order
  bool plural = false;
  std::string error;  ///< set when the words are a reference but not to one object
  /// With an error: the candidates read as the parts of one thing ("the slab" of slab_west
  /// and slab_east, "the west wall" of west_wall_south and west_wall_north), which an
  /// avoidance may take together.
  bool parts = false;
};

namespace detail {

/// The name-parts of a token: a word split like a name, an integral number as digits, a
/// number word as digits.
inline std::vector<std::string> token_parts(const english::token& t) {
  if (t.kind == english::token_kind::number) {
    if (t.value >= 0 && t.value < 1e9 && t.value == static_cast<double>(static_cast<long>(t.value)))
      return {std::to_string(static_cast<long>(t.value))};
    return {t.text};
  }
  if (t.kind != english::token_kind::word) return {};
  if (auto n = english::small_number_word(t.text)) return {std::to_string(*n)};
  return name_parts(t.text);
}

inline bool is_subsequence(const std::vector<std::string>& small,
                           const std::vector<std::string>& big) {
  std::size_t j = 0;
  for (const auto& p : big)
    if (j < small.size() && small[j] == p) ++j;
  return j == small.size();
}

inline std::string join_names(const mission::scenario& s, const std::vector<std::size_t>& idx) {
  std::string out;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    if (i) out += i + 1 == idx.size() ? " or " : ", ";
    out += s.objects[idx[i]].name;
  }
  return out;
}

/// Words a name may end in that people leave out ("the pickup" for pickup_zone).
inline bool is_generic_noun(std::string_view w) {
  return w == "zone" || w == "area" || w == "region" || w == "box" || w == "spot" || w == "bay" ||
         w == "room" || w == "pad";
}

/// The last word of a name that is no number or single letter ("pad" of pad_a).
inline std::string head_of(const std::vector<std::string>& parts) {
  for (auto it = parts.rbegin(); it != parts.rend(); ++it)
    if (!english::detail::is_digit((*it)[0]) && it->size() > 1) return *it;
  return {};
}
inline bool is_head_noun(const std::string& w, const object_parts_t& all) {
  for (const auto& parts : all)
    if (head_of(parts) == w) return true;
  return false;
}

/// Objects whose names begin with the words `p` and go on in words of position only (the
/// parts of one thing: slab_west, slab_east; west_wall_south, west_wall_north).
inline std::vector<std::size_t> parts_of_one(const std::vector<std::string>& p,
                                             const object_parts_t& all) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& parts = all[i];
    if (parts.size() <= p.size() || !std::equal(p.begin(), p.end(), parts.begin())) continue;
    bool position = true;
    for (std::size_t k = p.size(); k < parts.size(); ++k)
      position = position &&
                 std::find(std::begin(lexicon::position_words), std::end(lexicon::position_words),
                           parts[k]) != std::end(lexicon::position_words);
    if (position) out.push_back(i);
  }
  return out;
}

/// Objects whose name parts contain `p` in order and end with p's last word.
inline object_match resolve_parts_tail(const std::vector<std::string>& p,
                                       const mission::scenario& s, const object_parts_t& all) {
  object_match m;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const auto& parts = all[i];
    if (!parts.empty() && parts.back() == p.back() && is_subsequence(p, parts)) {
      m.objects.push_back(i);
    } else if (parts.size() >= 2 && is_generic_noun(parts.back()) &&
               parts[parts.size() - 2] == p.back() &&
               is_subsequence(p, std::vector<std::string>(parts.begin(), parts.end() - 1))) {
      m.objects.push_back(i);  // "the pickup" for pickup_zone
    }
  }
  return m;
}

/// Objects for the parts `p` (one reference), singular or plural.
inline object_match resolve_parts(const std::vector<std::string>& p, const mission::scenario& s,
                                  const object_parts_t& all, bool quantified) {
  object_match m;
  if (p.empty()) return m;
  const auto& objs = s.objects;
  // 1. The whole name.
  for (std::size_t i = 0; i < objs.size(); ++i)
    if (all[i] == p) m.objects.push_back(i);
  if (!m.objects.empty()) {
    if (m.objects.size() > 1 && !quantified)
      m.error = "'" + join_names(s, m.objects) + "' are written alike; use the exact name";
    return m;
  }
  const std::string& last = p.back();
  // 2. A plural: a role or the last word of names, narrowed by the words before it ("any pad"
  //    and "every rack" are plurals too).
  std::optional<std::string> one = singular_of(last);
  // "any pad", "every wall": a singular after a quantifier is a plural only when it is the
  // noun some name ends in ("either the blue" names no group).
  if (!one && quantified && is_head_noun(last, all)) one = last;
  if (one) {
    std::vector<std::string> mods(p.begin(), p.end() - 1);
    const auto role = role_word(*one);
    for (std::size_t i = 0; i < objs.size(); ++i) {
      const auto& parts = all[i];
      // The last word of the name, ignoring a trailing number ("obstacle" of obstacle4).
      // (or a single letter: "pad" of pad_a)
      const std::string head = head_of(parts);
      std::vector<std::string> pre(parts.begin(), parts.end());
      // A plural names every object with that word in its name ("the walls": west_wall_south
      // and red_green_wall alike).
      const bool has_word = std::find(parts.begin(), parts.end(), *one) != parts.end();
      const bool by_name = (head == *one || has_word) && is_subsequence(mods, pre);
      if (by_name) m.objects.push_back(i);
    }
    // Names before roles: "the rooms" are red_room and blue_room, not the bounds "arena".
    if (m.objects.empty())
      for (std::size_t i = 0; i < objs.size(); ++i)
        if (mods.empty() && role && objs[i].role == *role) m.objects.push_back(i);
    if (!m.objects.empty()) {
      m.plural = true;
      return m;
    }
  }
  // 3. A role word (one word).
  if (p.size() == 1)
    if (auto r = role_word(last)) {
      for (std::size_t i = 0; i < objs.size(); ++i)
        if (objs[i].role == *r) m.objects.push_back(i);
      // A role word that also ends other names ("the room" with a red_room) is ambiguous.
      object_match named = resolve_parts_tail(p, s, all);
      for (auto i : named.objects)
        if (std::find(m.objects.begin(), m.objects.end(), i) == m.objects.end() && !quantified) {
          for (auto j : m.objects)
            if (std::find(named.objects.begin(), named.objects.end(), j) == named.objects.end())
              named.objects.push_back(j);
          std::sort(named.objects.begin(), named.objects.end());
          named.error = "'" + p[0] + "' could be " + join_names(s, named.objects) + "; name one";
          return named;
        }
      if (m.objects.size() == 1 || (quantified && !m.objects.empty())) {
        m.plural = m.objects.size() > 1;
        return m;
      }
      if (m.objects.size() > 1) {
        // A name part may still single one out below ("the key" when one name ends in key).
        object_match named = resolve_parts_tail(p, s, all);
        if (named.objects.size() == 1) return named;
        m.error = "'" + p[0] + "' could be " + join_names(s, m.objects) +
                  "; name one, or say all of them";
        return m;
      }
      m.objects.clear();
    }
  // 4. Part of a name ending in its last word.
  object_match tail = resolve_parts_tail(p, s, all);
  if (tail.objects.size() > 1) {
    if (quantified) {
      tail.plural = true;
      return tail;
    }
    std::string words;
    for (const auto& w : p) words += (words.empty() ? "" : " ") + w;
    tail.error = "'" + words + "' could be " + join_names(s, tail.objects) + "; name one";
  }
  // 5. One word that several names begin with ("the pad" with pad_a and pad_b, "the slab"
  //    with slab_west and slab_east): which one? Never a guess, even when one name holds it.
  if (tail.objects.empty() && p.size() == 1 && !quantified) {
    object_match some;
    for (std::size_t i = 0; i < objs.size(); ++i)
      if (!all[i].empty() && all[i].front() == p[0]) some.objects.push_back(i);
    if (some.objects.size() > 1) {
      some.error = "'" + p[0] + "' could be " + join_names(s, some.objects) + "; name one";
      some.parts = parts_of_one(p, all) == some.objects;
      return some;
    }
  }
  // "the goal box", "the pickup area": a name and a generic noun after it
  if (tail.objects.empty() && p.size() > 1 && is_generic_noun(p.back()) &&
      !is_generic_noun(p[p.size() - 2])) {
    object_match named = resolve_parts({p.begin(), p.end() - 1}, s, all, quantified);
    if (named.objects.size() == 1 && named.error.empty()) return named;
  }
  if (tail.objects.empty() && p.size() > 1 && !quantified) {
    object_match some;
    some.objects = parts_of_one(p, all);
    if (some.objects.size() > 1) {
      std::string words;
      for (const auto& w : p) words += (words.empty() ? "" : " ") + w;
      some.error = "'" + words + "' could be " + join_names(s, some.objects) + "; name one";
      some.parts = true;
      return some;
    }
  }
  return tail;
}

}  // namespace detail

/// Whether `w` (or its singular) is a word of some object's name: only such a noun takes a
/// number list ("obstacles 1 and 7", not "goal from 20 to 24").
inline bool names_part(const object_parts_t& all, const std::string& w) {
  const std::string one = singular_of(w).value_or(w);
  for (const auto& parts : all)
    for (const auto& p : parts)
      if (p == w || p == one) return true;
  return false;
}

/// The objects meant by the tokens at `r.pos` (determiners already skipped), trying the
/// longest span of at most 6 tokens first; `quantified` ("all", "every", "any" before it)
/// lets a singular mean every object it fits. With a number list after a noun
/// ("obstacles 1, 2 and 7", "shelf 2 and 3") each number names one object. Does not move
/// `r`; the answer says how many tokens the reference spans.
inline object_match match_objects(const english::reader& r, const mission::scenario& s,
                                  const object_parts_t& all, bool quantified = false) {
  using english::token_kind;
  std::size_t n = 0;
  while (n < 6 && r.at(n) &&
         (r.at(n)->kind == token_kind::word || r.at(n)->kind == token_kind::number))
    ++n;
  for (std::size_t len = n; len >= 1; --len) {
    // "obstacle 1, 2 and 7": the noun and its number list, not obstacle1 and a stray "2"
    if (len >= 2 && r.at(len - 1)->kind == token_kind::number && r.at(len) && r.at(len + 1) &&
        ((r.at(len)->kind == token_kind::punct && r.at(len)->text == ",") ||
         (r.at(len)->kind == token_kind::word &&
          (r.at(len)->text == "and" || r.at(len)->text == "or"))) &&
        r.at(len + 1)->kind == token_kind::number &&
        !(r.at(len + 2) && r.at(len + 2)->kind == token_kind::word &&
          (english::reader::time_unit(r.at(len + 2)->text) ||
           english::reader::length_unit(r.at(len + 2)->text))))
      continue;
    // "pads a b and c": letters side by side are a list, not one name
    auto letter = [&](std::size_t k) {
      return r.at(k) && r.at(k)->kind == token_kind::word && r.at(k)->text.size() == 1;
    };
    if (len >= 2 && letter(len - 1) && (letter(len - 2) || letter(len))) continue;
    // "every pad a through f": the noun before a range of letters, not its first name
    if (len == 2 && letter(1) && letter(3) && r.at(2)->kind == token_kind::word &&
        (r.at(2)->text == "through" || (quantified && r.at(2)->text == "to")))
      continue;
    std::vector<std::string> p;
    for (std::size_t k = 0; k < len; ++k) {
      auto tp = detail::token_parts(*r.at(k));
      p.insert(p.end(), tp.begin(), tp.end());
    }
    // "pad c pad a": a word said twice is two names, not one ("pad c pad" is no name)
    bool twice = false;
    for (std::size_t a = 0; a < p.size() && !twice; ++a)
      for (std::size_t b = a + 1; b < p.size() && !twice; ++b)
        twice = p[a] == p[b] && p[a].size() > 1 && !english::detail::is_digit(p[a][0]);
    if (twice) continue;
    // A noun followed by a number list: "obstacles 1 and 7".
    if (len <= 2 && r.at(len) && p.size() >= 1 && !english::detail::is_digit(p.back()[0]) &&
        p.back() != "numbered" && p.back() != "number" && names_part(all, p.back())) {
      english::reader q(r.t);
      q.pos = r.pos + len;
      // "obstacle number five", "shelf no 2": a marker makes one number a name's too
      const bool marked = q.is_word("numbered") || q.is_word("number") || q.is_word("nos") ||
                          q.is_word("no") || q.is_word("nr") || q.is_word("num");
      if (marked) ++q.pos;
      std::vector<std::string> numbers;
      std::size_t list_end = q.pos;
      bool joined = false, side_by_side = false;
      for (;;) {
        const std::size_t s0 = q.pos;
        // A letter names one too ("pads d and e").
        if (const english::token* l = q.at();
            l && l->kind == token_kind::word && l->text.size() == 1 &&
            (l->text != "a" ||
             ((q.is_word("through", 1) || (quantified && q.is_word("to", 1))) && q.at(2) &&
              q.at(2)->kind == token_kind::word && q.at(2)->text.size() == 1) ||
             (singular_of(p.back()) &&
              (q.is_word("and", 1) || q.is_word("or", 1) || q.is_punct(",", 1) ||
               (q.at(1) && q.at(1)->kind == token_kind::word && q.at(1)->text.size() == 1))))) {
          // ("a" is an article, except in a list after a plural: "pads a and c")
          numbers.push_back(l->text);
          ++q.pos;
          list_end = q.pos;
          // A range of letters: "pads a through f", "every pad b to d" (with "to" after a
          // plural or a quantifier only: "pad a to f" may be a way from one to the other)
          if (q.is_word("through") || ((quantified || singular_of(p.back())) && q.is_word("to")))
            if (const english::token* z = q.at(1); z && z->kind == token_kind::word &&
                                                   z->text.size() == 1 && z->text[0] > l->text[0] &&
                                                   z->text[0] <= 'z' && l->text[0] >= 'a') {
              for (char c = static_cast<char>(l->text[0] + 1); c <= z->text[0]; ++c)
                numbers.push_back(std::string(1, c));
              q.pos += 2;
              list_end = q.pos;
            }
          const std::size_t s1 = q.pos;
          if (q.is_punct(",")) ++q.pos;
          if (q.is_word("and") || q.is_word("or")) {
            ++q.pos;
            joined = true;
          }
          // "pads a b and c": letters side by side (with an "and" at the end of the list)
          if (q.pos == s1) {
            if (!(q.at() && q.at()->kind == token_kind::word && q.at()->text.size() == 1 &&
                  q.at()->text != "a"))
              break;
            side_by_side = true;
          }
          continue;
        }
        auto v = q.number();
        if (!v || !(*v >= 0 && *v <= 1e6) || *v != static_cast<double>(static_cast<long>(*v))) {
          q.pos = s0;
          break;
        }
        // A number followed by a unit is a time or a length, not an object number.
        if (const english::token* u = q.at();
            u && u->kind == token_kind::word &&
            (english::reader::time_unit(u->text) || english::reader::length_unit(u->text))) {
          q.pos = s0;
          break;
        }
        numbers.push_back(std::to_string(static_cast<long>(*v)));
        list_end = q.pos;
        // A range: "1 to 3", "4 through 7", "2-5".
        if (const std::size_t s2 = q.pos;
            q.is_word("to") || q.is_word("through") || q.is_word("thru") || q.is_punct("-")) {
          ++q.pos;
          auto w = q.number();
          if (w && *w > *v && *w - *v <= 100 && *w == static_cast<double>(static_cast<long>(*w))) {
            for (long k = static_cast<long>(*v) + 1; k <= static_cast<long>(*w); ++k)
              numbers.push_back(std::to_string(k));
            list_end = q.pos;
          } else {
            q.pos = s2;
            break;
          }
        }
        const std::size_t s1 = q.pos;
        if (q.is_punct(",")) ++q.pos;
        if (q.is_word("and") || q.is_word("or")) ++q.pos;
        // "obstacles 1 2 or 7": numbers side by side
        // (and in words: "obstacles one two and seven")
        if (q.pos == s1 && !(q.at() && (q.at()->kind == token_kind::number ||
                                        (q.at()->kind == token_kind::word &&
                                         english::small_number_word(q.at()->text)))))
          break;
      }
      if (side_by_side && !joined) numbers.clear();  // "pads A-F" is no list of two
      if (!numbers.empty() && (numbers.size() > 1 || singular_of(p.back()) || marked)) {
        std::vector<std::string> stem = p;
        if (auto one = singular_of(stem.back())) stem.back() = *one;
        object_match m;
        m.tokens = list_end - r.pos;
        m.plural = numbers.size() > 1;
        for (const auto& num : numbers) {
          auto want = stem;
          want.push_back(num);
          std::optional<std::size_t> hit;
          for (std::size_t i = 0; i < s.objects.size(); ++i)
            if (all[i] == want) hit = i;
          if (!hit) {
            std::string words;
            for (const auto& w : want) words += (words.empty() ? "" : " ") + w;
            m.error = "there is no object '" + words + "'";
            m.objects.clear();
            return m;
          }
          if (std::find(m.objects.begin(), m.objects.end(), *hit) == m.objects.end())
            m.objects.push_back(*hit);
        }
        return m;
      }
    }
    object_match m = detail::resolve_parts(p, s, all, quantified);
    if (!m.objects.empty() || !m.error.empty()) {
      m.tokens = len;
      return m;
    }
  }
  return {};
}

/// The same, computing the objects' name parts on the way.
inline object_match match_objects(const english::reader& r, const mission::scenario& s,
                                  bool quantified = false) {
  return match_objects(r, s, object_parts(s), quantified);
}

/// A grounded expression: the objects it means, or why it means none.
struct reference {
  std::vector<std::size_t> objects;  ///< indices into scenario::objects (candidates on error)
  bool plural = false;               ///< several objects meant together
  bool any = false;                  ///< a choice quantifier ("any of the rooms", "either")
  bool all = false;                  ///< a universal one ("all", "every", "any obstacle")
  std::string error;                 ///< set when the words name no single object
  bool parts = false;                ///< with an error: the parts of one thing (object_match)
  std::optional<std::size_t> count;  ///< how many were said ("all six pads"), if a number was
  std::size_t begin = 0, end = 0;    ///< byte span in the command
};

/// A command with its grounded expressions lifted to placeholders (token_kind::placeholder,
/// `value` the index into `refs`).
struct lifted {
  std::vector<english::token> tokens;
  std::vector<reference> refs;
};

namespace lift_detail {

using word_set = std::set<std::string, std::less<>>;

/// The words of `phrase` into `out`, and (with `pairs`) each two words side by side in it as
/// "a b": the context that tells a misspelt word which word it is ("keey out" is keep out).
inline void add_words(word_set& out, std::string_view phrase, word_set* pairs = nullptr) {
  std::size_t b = 0;
  std::string_view before;
  while (b < phrase.size()) {
    std::size_t e = phrase.find(' ', b);
    if (e == std::string_view::npos) e = phrase.size();
    const std::string_view word = phrase.substr(b, e - b);
    out.emplace(word);
    if (pairs && !before.empty()) pairs->emplace(std::string(before) + " " + std::string(word));
    before = word;
    b = e + 1;
  }
}

/// The words of the lexicon's tables (and of the numbers, units and ordinals words.hpp
/// reads), and the pairs of words side by side in its phrases.
struct vocabulary {
  word_set words, pairs;
};
inline const vocabulary& lexicon_vocabulary() {
  static const vocabulary v = [] {
    vocabulary out;
    word_set& w = out.words;
    for (const auto& f : lexicon::families())
      for (std::size_t i = 0; i < f.count; ++i) add_words(w, f.words[i], &out.pairs);
    auto all = [&](const auto& table) {
      for (std::string_view p : table) add_words(w, p, &out.pairs);
    };
    all(lexicon::filler);
    all(lexicon::asides);
    all(lexicon::approximations);
    all(lexicon::approximation_tails);
    all(lexicon::drone_objects);
    all(lexicon::intensifiers);
    all(lexicon::labels);
    all(lexicon::closing_filler);
    all(lexicon::cargo_words);
    all(lexicon::pickup_verbs);
    all(lexicon::locatives);
    all(lexicon::pass_verbs);
    all(lexicon::negations);
    all(lexicon::forbidden_words);
    all(lexicon::leave_verbs);
    all(lexicon::dwell_verbs);
    all(lexicon::there_words);
    all(lexicon::first_words);
    all(lexicon::before_words);
    all(lexicon::after_words);
    all(lexicon::opens_words);
    all(lexicon::locked_words);
    all(lexicon::choice_quantifiers);
    all(lexicon::all_quantifiers);
    all(lexicon::in_order);
    all(lexicon::any_order);
    all(lexicon::at_the_end);
    all(lexicon::start_words);
    all(lexicon::last_words);
    all(lexicon::always_words);
    all(lexicon::lower_words);
    all(lexicon::altitude_words);
    all(lexicon::near_words);
    all(lexicon::from_verbs);
    all(lexicon::ordinals);
    all(lexicon::participles);
    all(lexicon::until_end);
    all(lexicon::by_the_end);
    all(lexicon::sometime_words);
    all(lexicon::passive_goal);
    all(lexicon::opening_filler);
    all(lexicon::vocatives);
    all(lexicon::particles);
    all(lexicon::without_verbs);
    all(lexicon::on_the_way_end);
    all(lexicon::event_verbs);
    all(lexicon::finish_heads);
    all(lexicon::flight_words);
    all(lexicon::still_words);
    all(lexicon::side_words);
    all(lexicon::remark_openings);
    all(lexicon::remark_words);
    all(lexicon::take_off_words);
    all(lexicon::copula_goal_after);
    all(lexicon::copula_goal_before);
    all(lexicon::everything_in);
    all(lexicon::group_modifiers);
    all(lexicon::none_passive);
    all(lexicon::hold_verbs);
    all(lexicon::none_words);
    all(lexicon::part_words);
    all(lexicon::dwell_restatements);
    all(lexicon::give_verbs);
    all(lexicon::berth_words);
    all(lexicon::berth_of_words);
    all(lexicon::only_use_words);
    all(lexicon::flight_end_verbs);
    all(lexicon::clock_words);
    all(lexicon::from_take_off);
    all(lexicon::hedges);
    all(lexicon::repair_markers);
    for (const auto& l : lexicon::letter_names) w.emplace(l.first);
    for (std::string_view x :
         {"half", "quarter", "mark", "time", "runs", "see", "find", "choose", "spend", "pass"})
      w.emplace(x);
    for (std::string_view x :
         {"the",        "and",        "of",        "with",     "seconds",    "second",
          "minutes",    "minute",     "meters",    "metres",   "there",      "while",
          "collisions", "are",        "is",        "allowed",  "while",      "your",
          "you",        "it",         "them",      "except",   "order",      "any",
          "own",        "way",        "flight",    "package",  "start",      "starting",
          "where",      "stay",       "zone",      "area",     "room",       "ground",
          "floor",      "above",      "below",     "drone",    "robot",      "around",
          "round",      "there",      "these",     "those",    "other",      "place",
          "point",      "spot",       "first",     "second",   "later",      "after",
          "before",     "again",      "quickly",   "slowly",   "carefully",  "fast",
          "roof",       "ceiling",    "wall",      "walls",    "corner",     "center",
          "centre",     "middle",     "left",      "right",    "north",      "south",
          "east",       "west",       "back",      "front",    "side",       "sides",
          "level",      "height",     "while",     "until",    "without",    "within",
          "between",    "never",      "always",    "should",   "would",      "could",
          "might",      "which",      "whichever", "where",    "their",      "there",
          "thing",      "things",     "something", "anything", "everything", "nothing",
          "order",      "random",     "visit",     "visits",   "along",      "across",
          "toward",     "towards",    "inside",    "outside",  "entire",     "whole",
          "route",      "path",       "trip",      "journey",  "mission",    "flight",
          "flying",     "landing",    "takeoff",   "launch",   "upstairs",   "downstairs",
          "anything",   "everything", "current",   "altitude", "alone"})
      w.emplace(x);
    // The words words.hpp reads: a unit or a number is never a misspelling of another word.
    for (const auto& u : english::time_units) w.emplace(u.first);
    for (const auto& u : english::length_units) w.emplace(u.first);
    for (std::string_view x : {"hundred", "half", "quarter", "point", "and", "a", "an"})
      w.emplace(x);
    return out;
  }();
  return v;
}

/// The parts of the names and aliases of `s`, and the role words.
inline word_set scene_words(const mission::scenario& s) {
  word_set w;
  for (const auto& o : s.objects) {
    for (auto& p : name_parts(o.name)) w.insert(p);
    for (const auto& a : o.aliases)
      for (auto& p : name_parts(a)) w.insert(p);
  }
  for (std::string_view r : {"goal", "target", "destination", "obstacle", "key", "door", "room",
                             "bounds", "boundary", "arena"})
    w.emplace(r);
  return w;
}

/// The parts side by side in the names and aliases of `s` ("yellow room"), as "a b".
inline word_set scene_pairs(const mission::scenario& s) {
  word_set out;
  auto add = [&](const std::string& name) {
    const auto parts = name_parts(name);
    for (std::size_t k = 1; k < parts.size(); ++k) out.insert(parts[k - 1] + " " + parts[k]);
  };
  for (const auto& o : s.objects) {
    add(o.name);
    for (const auto& a : o.aliases) add(a);
  }
  return out;
}

/// A misspelt word with the words either side of it (empty at a sentence's edge).
struct misspelling {
  std::string_view word, before, after;
};

/// The word `m.word` misspells, or nullopt. The candidates are the words of the scene's names
/// and the lexicon's phrases (with words.hpp's units and numbers) nearest to it in edit
/// distance (a swap of two letters is one edit), within one edit (two for words of eight
/// letters or more). It is corrected only to a single candidate:
///
/// - one nearest candidate (a plural and its singular are one): that one ("obstacel", "frist");
/// - else the one candidate that makes a pair of words a phrase of the lexicon or a name of
///   the scene says with a word beside it ("keey out" is keep out, not key; "the yelow room");
/// - else the one scene word among them ("yelow" alone is yellow, not below);
/// - else none: the word stays unread and the command is refused, naming it.
///
/// Without such a neighbour a candidate counts only when the slips of typing make it (a letter
/// dropped, added or swapped with the next: the distance with a changed letter costing 2) with the
/// first letter kept: English words differ from each other by a changed letter ("went", "west"),
/// typing slips rarely do. A short word is more easily another word: one of three letters is read
/// only as a scene word ("kee" is key, "bed" is not red), one of four as a word of the lexicon only
/// with a neighbour ("the hole flight" is the whole flight). A word made of known words
/// ("halfway", "bounded") is no misspelling (`word_of_known`), and the caller never passes a
/// word it knows: a known word is never turned into another.
inline std::optional<std::string> spelled(const misspelling& m, const word_set& scene,
                                          const word_set& scene_pair, const vocabulary& lex) {
  const std::string_view w = m.word;
  if (w.size() < 3) return std::nullopt;
  for (char c : w)
    if (!(c >= 'a' && c <= 'z')) return std::nullopt;
  const std::size_t bound = w.size() >= 8 ? 2 : 1;
  auto paired = [&](const std::string& c) {
    // "the", "a", "an" go before any noun: no evidence.
    auto generic = [](std::string_view x) { return x == "the" || x == "a" || x == "an"; };
    auto has = [&](std::string_view a, std::string_view b) {
      const std::string key = std::string(a) + " " + std::string(b);
      return lex.pairs.count(key) || scene_pair.count(key);
    };
    return (!m.before.empty() && !generic(m.before) && has(m.before, c)) ||
           (!m.after.empty() && !generic(m.after) && has(c, m.after));
  };
  struct candidate {
    std::string word, base;
    bool scene = false, paired = false;
  };
  std::vector<candidate> best;
  std::size_t best_d = bound + 1;
  // `base`: the word a candidate is a form of (a plural and its singular are one candidate).
  auto consider = [&](const std::string& cand, const std::string& base, bool from_scene) {
    if (cand.size() < 3) return;
    if (w.size() == 3 && (!from_scene || cand[0] != w[0])) return;
    const std::size_t lo = cand.size() > w.size() ? cand.size() - w.size() : w.size() - cand.size();
    if (lo > bound) return;
    const std::size_t d = stl::name_distance(w, cand);
    if ((d == 0 && cand == base) || d > bound || d > best_d) return;
    // Without a neighbour's word for it, only the slips of typing: a letter dropped, added or
    // swapped with the next, the first letter kept. A letter changed for another is how real
    // words differ ("went" and "west", "late" and "gate", "halt" and "hall").
    const bool pair = paired(cand);
    // the first letter kept, or the first two swapped (a swap keeps the length: "aback" is no
    // slip of "back", nor "await" of "wait")
    const bool first = cand[0] == w[0] || (w.size() == cand.size() && cand[0] == w[1] &&
                                           cand[1] == w[0] && w.substr(2) == cand.substr(2));
    if (!pair && (!first || stl::name_distance(w, cand, 2) > (w.size() >= 10 ? 2u : 1u))) return;
    if (d < best_d) {
      best.clear();
      best_d = d;
    }
    for (auto& b : best)
      if (b.base == base) {
        b.scene = b.scene || from_scene;
        return;
      }
    best.push_back({cand, base, from_scene, pair});
  };
  for (const auto& c : scene) {
    consider(c, c, true);
    consider(c + "s", c, true);
  }
  // Another form of one scene word ("charger" of charging_pad): the same stem of five
  // letters or more once a suffix is taken off, and no other scene word with it.
  if (best.empty()) {
    auto stem = [](std::string_view x) {
      for (std::string_view suf : {"ing", "er", "ed", "es", "s"})
        if (x.size() >= suf.size() + 5 && x.ends_with(suf))
          return x.substr(0, x.size() - suf.size());
      return x;
    };
    const std::string_view mine = stem(w);
    std::optional<std::string> hit;
    int hits = 0;
    if (mine.size() >= 5 && mine.size() < w.size())
      for (const auto& c : scene)
        if (c != w && stem(c) == mine && c.size() > mine.size()) {
          hit = c;
          ++hits;
        }
    if (hits == 1) return hit;
  }
  for (const auto& c : lex.words) consider(c, c, false);
  // Four letters: a word of the lexicon only with a neighbour that confirms it.
  if (w.size() == 4)
    best.erase(std::remove_if(best.begin(), best.end(),
                              [](const candidate& c) { return !c.scene && !c.paired; }),
               best.end());
  if (best.size() == 1) return best[0].word;
  std::optional<std::string> pick;
  int n = 0;
  for (const auto& c : best)
    if (c.paired) pick = c.word, ++n;
  if (n == 1) return pick;
  if (n > 1) return std::nullopt;
  for (const auto& c : best)
    if (c.scene) pick = c.word, ++n;
  if (n == 1) return pick;
  return std::nullopt;
}

/// The scene word `w` abbreviates by its first letters ("obst" for obstacle, "obst1" for
/// obstacle1, "recep" for reception), or nullopt: four letters or more, at least two short of
/// the word, and the start of one scene word only and of no other word of the lexicon.
inline std::optional<std::string> abbreviated(std::string_view w, std::string_view next,
                                              const word_set& scene, const vocabulary& lex) {
  std::size_t n = 0;
  while (n < w.size() && w[n] >= 'a' && w[n] <= 'z') ++n;
  for (std::size_t k = n; k < w.size(); ++k)
    if (!english::detail::is_digit(w[k])) return std::nullopt;
  if (n < 4) return std::nullopt;
  const std::string_view head = w.substr(0, n);
  std::optional<std::string> hit;
  auto same = [](const std::string& a, const std::string& b) {
    return a == b || a + "s" == b || b + "s" == a;
  };
  for (const auto& c : scene) {
    if (c.size() < n + 2 || !c.starts_with(head)) continue;
    if (hit && !same(*hit, c)) return std::nullopt;
    if (!hit || c.size() < hit->size()) hit = c;
  }
  if (!hit) return std::nullopt;
  for (const auto& c : lex.words)
    if (c.starts_with(head) && !same(*hit, c)) return std::nullopt;
  // "fork lift": the word after goes on with the name, which the grounding reads whole
  if (n == w.size() && !next.empty() && hit->substr(n).starts_with(next)) return std::nullopt;
  return *hit + std::string(w.substr(n));
}

/// Tokens from `i` on that spell one of `phrases` (the longest), or 0.
template <class Table>
std::size_t longest(const std::vector<english::token>& t, std::size_t i, const Table& phrases) {
  std::size_t best = 0;
  for (std::string_view p : phrases) {
    std::size_t k = 0, b = 0;
    bool ok = true;
    while (b < p.size()) {
      std::size_t e = p.find(' ', b);
      if (e == std::string_view::npos) e = p.size();
      if (!(i + k < t.size() && t[i + k].kind == english::token_kind::word &&
            t[i + k].text == p.substr(b, e - b))) {
        ok = false;
        break;
      }
      ++k;
      b = e + 1;
    }
    if (ok) best = std::max(best, k);
  }
  return best;
}

/// The scenario with one object per alias (mapped back through `owner`).
inline mission::scenario alias_scene(const mission::scenario& s, std::vector<std::size_t>& owner) {
  mission::scenario a;
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    for (const auto& n : s.objects[i].aliases) {
      mission::object o = s.objects[i];
      o.name = n;
      o.aliases.clear();
      a.objects.push_back(std::move(o));
      owner.push_back(i);
    }
  return a;
}

}  // namespace lift_detail

namespace lift_detail {

/// "the red and blue rooms", "green or yellow room", "the red, blue and green rooms": the noun
/// written once for several names. Each word before it gets a copy of the noun (with the
/// word's span) when it and the noun name exactly one object.
inline std::vector<english::token> distribute(std::vector<english::token> t,
                                              const mission::scenario& s,
                                              const object_parts_t& all) {
  using english::token_kind;
  auto is_word = [&](std::size_t k) { return k < t.size() && t[k].kind == token_kind::word; };
  auto sep = [&](std::size_t k) {
    return k < t.size() &&
           ((t[k].kind == token_kind::punct && t[k].text == ",") ||
            (t[k].kind == token_kind::word && (t[k].text == "and" || t[k].text == "or")));
  };
  auto names_one = [&](const std::string& adj, const std::string& noun) {
    object_match m = detail::resolve_parts({adj, noun}, s, all, false);
    return m.error.empty() && m.objects.size() == 1;
  };
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!is_word(i)) continue;
    std::vector<std::size_t> adjs{i};
    std::size_t k = i + 1;
    while (sep(k)) {
      std::size_t n = k;
      while (sep(n)) ++n;
      if (is_word(n) && t[n].text == "the") ++n;  // "the blue or the yellow room"
      if (!is_word(n)) break;
      adjs.push_back(n);
      k = n + 1;
    }
    if (adjs.size() < 2 || !is_word(k)) continue;
    const std::string noun = singular_of(t[k].text).value_or(t[k].text);
    if (!names_one(t[adjs.back()].text, noun)) continue;
    bool ok = true;
    for (auto a : adjs) ok = ok && names_one(t[a].text, noun);
    if (!ok) continue;
    // Insert copies back to front so that the indices hold.
    for (std::size_t a = adjs.size() - 1; a-- > 0;) {
      english::token copy = t[k];
      copy.text = noun;
      copy.begin = t[adjs[a]].begin;
      copy.end = t[adjs[a]].end;
      t.insert(t.begin() + static_cast<std::ptrdiff_t>(adjs[a]) + 1, copy);
    }
    i = k + adjs.size() - 1;
  }
  return t;
}

}  // namespace lift_detail

/// The floors of a scene: objects with "floor", "level" or "storey" in the name or an alias.
inline std::vector<std::size_t> floors_of(const mission::scenario& s) {
  std::vector<std::size_t> floors;
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    bool is_floor = false;
    auto check = [&](const std::string& n) {
      for (auto& part : name_parts(n))
        if (part == "floor" || part == "level" || part == "storey") is_floor = true;
    };
    check(s.objects[k].name);
    for (const auto& a : s.objects[k].aliases) check(a);
    if (is_floor) floors.push_back(k);
  }
  return floors;
}

/// The floor the drone starts on, if one holds the start.
inline std::optional<std::size_t> start_floor(const mission::scenario& s) {
  const auto& st = s.start;
  std::optional<std::size_t> here;
  for (auto k : floors_of(s))
    if (s.objects[k].box.contains(st[0], st[1], st[2])) here = k;
  return here;
}

namespace lift_detail {

/// "the pick up zone", "the drop off": two words after "the" that make one word of a name
/// are read as it ("pickup", "dropoff"); so anywhere when the next word of that name follows
/// ("drop off zone please", "key card" of a key_card_reader).
inline std::vector<english::token> compounds(std::vector<english::token> t,
                                             const std::set<std::string, std::less<>>& scene,
                                             const object_parts_t& all) {
  using english::token_kind;
  auto followed = [&](const std::string& joined, std::size_t k) {
    if (k >= t.size() || t[k].kind != token_kind::word) return false;
    for (const auto& p : all)
      for (std::size_t a = 0; a + 1 < p.size(); ++a)
        if (p[a] == joined && p[a + 1] == t[k].text) return true;
    return false;
  };
  std::vector<english::token> out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i + 1 < t.size() && t[i].kind == token_kind::word && t[i + 1].kind == token_kind::word &&
        scene.count(t[i].text + t[i + 1].text) &&
        ((!out.empty() && out.back().kind == token_kind::word && out.back().text == "the") ||
         followed(t[i].text + t[i + 1].text, i + 2) ||
         // "go to pickup then drop off": a name's word as a step of its own at a clause's end
         (!out.empty() && out.back().kind == token_kind::word &&
          (out.back().text == "then" || out.back().text == "to") &&
          (i + 2 == t.size() || t[i + 2].kind == token_kind::punct)))) {
      english::token j = t[i];
      j.text += t[i + 1].text;
      j.end = t[i + 1].end;
      out.push_back(std::move(j));
      ++i;
      continue;
    }
    out.push_back(std::move(t[i]));
  }
  return out;
}

/// Words as a voice transcript writes them, read where the scene confirms them: a letter said
/// as a word after a noun whose objects are named by letters ("pad dee" is pad d), a number
/// misheard at a phrase's end after a noun whose objects are numbered ("obstacle for" is
/// obstacle 4, "shelf too" shelf 2) or between "all" / "the" and a plural of the scene ("all
/// for rooms"); a "too" that is none of these is the filler it is elsewhere (normalise.hpp kept
/// it). And a self-repair's words ("i mean", "no wait": `lexicon::repair_markers`) after a name
/// made one mark no phrase reads, so that the name before stops at it (see `repaired`).
inline std::vector<english::token> spoken(std::vector<english::token> t, const object_parts_t& all,
                                          const std::set<std::string, std::less<>>& scene) {
  using english::token_kind;
  auto named = [&](const std::string& head, const std::string& tail) {
    for (const auto& p : all)
      if (p.size() == 2 && p[0] == head && p[1] == tail) return true;
    return false;
  };
  auto word = [&](std::size_t k, std::string_view w) {
    return k < t.size() && t[k].kind == token_kind::word && t[k].text == w;
  };
  std::vector<english::token> out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    english::token x = t[i];
    if (x.kind == token_kind::word && !out.empty() && out.back().kind == token_kind::word) {
      const std::string& head = out.back().text;
      for (auto [said, letter] : lexicon::letter_names)
        if (x.text == said && named(head, std::string(letter))) x.text = std::string(letter);
      const bool phrase_end = i + 1 == t.size() || t[i + 1].kind == token_kind::punct ||
                              word(i + 1, "and") || word(i + 1, "or") || word(i + 1, "then") ||
                              word(i + 1, "but");
      for (auto [said, n] : lexicon::number_homophones)
        if (x.text == said && ((phrase_end && named(head, std::to_string(n))) ||
                               ((head == "all" || head == "the") && i + 1 < t.size() &&
                                t[i + 1].kind == token_kind::word && singular_of(t[i + 1].text) &&
                                scene.count(*singular_of(t[i + 1].text))))) {
          x.kind = token_kind::number;
          x.value = n;
          x.text = std::to_string(n);
        }
    }
    if (x.kind == token_kind::word && x.text == "too") continue;
    if (!out.empty() &&
        (out.back().kind == token_kind::word || out.back().kind == token_kind::number)) {
      std::size_t k = 0;
      for (std::string_view m : lexicon::repair_markers) {
        std::size_t n = 0, b = 0;
        bool same = true;
        while (same && b < m.size()) {
          std::size_t e = m.find(' ', b);
          if (e == std::string_view::npos) e = m.size();
          same = word(i + n, m.substr(b, e - b));
          ++n;
          b = e + 1;
        }
        if (same) k = std::max(k, n);
      }
      if (k > 0) {
        english::token mark = x;
        mark.kind = token_kind::other;
        mark.text = "i mean";
        mark.end = t[i + k - 1].end;
        out.push_back(std::move(mark));
        i += k - 1;
        continue;
      }
    }
    out.push_back(std::move(x));
  }
  return out;
}

/// How many tokens from `i` on only say where the one object `o` stands, confirmed by its box,
/// at a clause's end: a corner ("in the corner", "up in the top corner": within a tenth of the
/// workspace of two of its sides across; "top" / "bottom" at the north or south side, or high or
/// low, "far" the corner farthest from the start, "up" above the start). 0 when a word is not
/// confirmed: the grammar then refuses, naming it. (Not yet a shape, "the goal cube": dev10.tsv:31
/// would then read "reach Y without hitting X", whose convention the sets disagree on.)
inline std::size_t described(const std::vector<english::token>& t, std::size_t i,
                             const mission::scenario& s, std::size_t o,
                             const std::set<std::string, std::less<>>& scene) {
  using english::token_kind;
  const stl::box& b = s.objects[o].box;
  const stl::box& w = s.workspace;
  auto word = [&](std::size_t k, std::string_view x) {
    return k < t.size() && t[k].kind == token_kind::word && t[k].text == x;
  };
  const std::size_t k = i;
  std::size_t c = k;
  bool ok = true;
  if (word(c, "up")) {
    ok = b.zmin > s.start[2];
    ++c;
  }
  if (word(c, "in") || word(c, "at")) ++c;
  if (word(c, "the")) ++c;
  std::string where;
  for (std::string_view x : lexicon::corner_words)
    if (word(c, x)) where = x;
  if (!where.empty()) ++c;
  if (c > k && word(c, "corner") && !scene.count("corner") &&
      (c + 1 == t.size() || t[c + 1].kind == token_kind::punct || word(c + 1, "and") ||
       word(c + 1, "then") || word(c + 1, "but"))) {
    const double near_x = 0.1 * (w.xmax - w.xmin), near_y = 0.1 * (w.ymax - w.ymin),
                 near_z = 0.1 * (w.zmax - w.zmin);
    const bool east = w.xmax - b.xmax <= near_x, west = b.xmin - w.xmin <= near_x;
    const bool north = w.ymax - b.ymax <= near_y, south = b.ymin - w.ymin <= near_y;
    ok = ok && (east || west) && (north || south);
    // (in height only for a thing that does not span it: a room's corner is a side's)
    const bool high = w.zmax - b.zmax <= near_z && b.zmin - w.zmin > near_z,
               low = b.zmin - w.zmin <= near_z && w.zmax - b.zmax > near_z;
    if (where == "top") ok = ok && (north || high);
    if (where == "bottom") ok = ok && (south || low);
    if (where == "far") {
      const double cx = east ? w.xmax : w.xmin, cy = north ? w.ymax : w.ymin;
      auto d = [&](double x, double y) {
        return (x - s.start[0]) * (x - s.start[0]) + (y - s.start[1]) * (y - s.start[1]);
      };
      for (double x : {w.xmin, w.xmax})
        for (double y : {w.ymin, w.ymax}) ok = ok && d(cx, cy) >= d(x, y);
    }
    if (ok) return c + 1 - i;
  }
  return 0;
}

/// A self-repair placed: the name said after the mark replaces the one before it ("obstacle
/// four no wait obstacle five", "the drop off zone i mean the pick up zone sorry"), and a name
/// said again before it does too ("the chest the treasure chest i mean"). A mark between no
/// two names is left for the grammar, which cannot read it and refuses, naming its words.
inline void repaired(lifted& l) {
  using english::token_kind;
  auto& t = l.tokens;
  auto is = [&](std::size_t k, token_kind kind) { return k < t.size() && t[k].kind == kind; };
  auto mark = [&](std::size_t k) { return is(k, token_kind::other) && t[k].text == "i mean"; };
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (!mark(k) || !is(k - 1, token_kind::placeholder)) continue;
    const auto at = [&](std::size_t a) { return t.begin() + static_cast<std::ptrdiff_t>(a); };
    if (is(k + 1, token_kind::placeholder)) {
      if (mark(k + 2) && !is(k + 3, token_kind::placeholder)) t.erase(at(k + 2));  // "... sorry"
      t.erase(at(k - 1), at(k + 1));
      k = 0;
    } else if (k >= 2 && is(k - 2, token_kind::placeholder)) {
      t.erase(at(k));
      t.erase(at(k - 2));
      k = 0;
    }
  }
}

/// "the fourth and fifth obstacles" → "the obstacles 4 and 5": ordinals joined by "and" or
/// commas before a plural of a scene word become the number list after it.
inline std::vector<english::token> ordinal_lists(std::vector<english::token> t,
                                                 const std::set<std::string, std::less<>>& scene) {
  using english::token_kind;
  auto ordinal = [&](std::size_t k) -> int {
    if (k >= t.size() || t[k].kind != token_kind::word) return 0;
    const auto it = std::find(lexicon::ordinals.begin(), lexicon::ordinals.end(), t[k].text);
    return it == lexicon::ordinals.end() ? 0 : static_cast<int>(it - lexicon::ordinals.begin()) + 1;
  };
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!ordinal(i)) continue;
    std::size_t k = i + 1, count = 1;
    while (k + 1 < t.size() &&
           ((t[k].kind == token_kind::word && (t[k].text == "and" || t[k].text == "or")) ||
            (t[k].kind == token_kind::punct && t[k].text == ","))) {
      std::size_t n = k + 1;
      if (t[n].kind == token_kind::word && (t[n].text == "and" || t[n].text == "or")) ++n;
      if (!ordinal(n)) break;
      k = n + 1;
      ++count;
    }
    if (count < 2 || k >= t.size() || t[k].kind != token_kind::word) continue;
    const auto one = singular_of(t[k].text);
    if (!one || !scene.count(*one)) continue;
    english::token noun = t[k];
    for (std::size_t m = i; m < k; ++m)
      if (int o = ordinal(m)) {
        t[m].kind = token_kind::number;
        t[m].value = o;
        t[m].text = std::to_string(o);
      }
    t.erase(t.begin() + static_cast<std::ptrdiff_t>(k));
    t.insert(t.begin() + static_cast<std::ptrdiff_t>(i), std::move(noun));
    i = k;
  }
  return t;
}

/// "the red one", "the yellow one": "one" stands for the noun said before it ("any room
/// except the red one") when the word before it and that noun name exactly one object.
inline std::vector<english::token> pronoun_one(std::vector<english::token> t,
                                               const mission::scenario& s,
                                               const object_parts_t& all) {
  using english::token_kind;
  for (std::size_t k = 2; k < t.size(); ++k) {
    if (t[k].kind != token_kind::word || t[k].text != "one" || t[k - 1].kind != token_kind::word ||
        detail::is_head_noun(t[k - 1].text, all))
      continue;
    // "pad d and pad e one after the other", "one by one": no pronoun
    auto w = [&](std::size_t j, std::string_view x) {
      return j < t.size() && t[j].kind == token_kind::word && t[j].text == x;
    };
    if ((w(k + 1, "after") && (w(k + 2, "another") || (w(k + 2, "the") && w(k + 3, "other")))) ||
        (w(k + 1, "by") && w(k + 2, "one")))
      continue;
    for (std::size_t n = k - 1; n-- > 0;) {
      if (t[n].kind != token_kind::word) continue;
      const std::string noun = singular_of(t[n].text).value_or(t[n].text);
      if (!detail::is_head_noun(noun, all)) continue;
      object_match m = detail::resolve_parts({t[k - 1].text, noun}, s, all, false);
      if (m.error.empty() && m.objects.size() == 1) t[k].text = noun;
      break;
    }
  }
  return t;
}

/// Places named by where the drone starts or by a role: "anything" / "everything" (every
/// obstacle), "this floor" / "the current floor" (the floor it starts on), "upstairs" /
/// "downstairs" (the floor above it, the floor below it or, on the lowest, that one). A floor
/// is an object with "floor", "level" or "storey" in its name or an alias. Returns the objects
/// and how many tokens the words span (0: none of these).
inline std::pair<std::vector<std::size_t>, std::size_t> named_by_start(
    const std::vector<english::token>& t, std::size_t i, const mission::scenario& s) {
  auto w = [&](std::size_t k) -> std::string_view {
    return k < t.size() && t[k].kind == english::token_kind::word ? std::string_view(t[k].text)
                                                                  : std::string_view();
  };
  std::vector<std::size_t> out;
  if (w(i) == "anything" || w(i) == "everything") {
    for (std::size_t k = 0; k < s.objects.size(); ++k)
      if (s.objects[k].role == mission::role::obstacle) out.push_back(k);
    return {out, 1};
  }
  // "the ground floor", "the top level": the lowest or the highest floor, in a scene whose
  // floors do not say so themselves (office_building's aliases do)
  {
    std::size_t k = i;
    if (w(k) == "the" || w(k) == "your") ++k;
    const std::string_view adj = w(k);
    const int level = (adj == "ground" || adj == "bottom" || adj == "lowest" || adj == "lower") ? -1
                      : (adj == "top" || adj == "highest" || adj == "uppermost" || adj == "upper")
                          ? 1
                          : 0;
    const std::string_view noun = w(k + 1);
    if (level != 0 && (noun == "floor" || noun == "level" || noun == "storey")) {
      const std::vector<std::size_t> floors = floors_of(s);
      bool named = false;
      for (auto f : floors) {
        for (const auto& p : name_parts(s.objects[f].name)) named = named || p == adj;
        for (const auto& a : s.objects[f].aliases)
          for (const auto& p : name_parts(a)) named = named || p == adj;
      }
      if (!named && floors.size() >= 2) {
        std::size_t pick = floors[0];
        for (auto f : floors) {
          const stl::box &b = s.objects[f].box, &c = s.objects[pick].box;
          if (level < 0 ? b.zmin < c.zmin : b.zmax > c.zmax) pick = f;
        }
        return {{pick}, k + 2 - i};
      }
    }
  }
  // "where you started", "your starting point": the one place besides the bounds (and no
  // obstacle) that the start lies in; none or several is a question
  for (std::string_view phrase :
       {"where you took off from", "where you started from", "where you started", "where you start",
        "where you began", "where you took off", "your starting point", "the starting point",
        "your start point", "the start point", "your starting position", "the starting position",
        "your start position", "where the drone started", "the takeoff point", "your takeoff point",
        "the take off point"}) {
    std::size_t k = 0, b = 0;
    bool ok = true;
    while (ok && b < phrase.size()) {
      std::size_t e = phrase.find(' ', b);
      if (e == std::string_view::npos) e = phrase.size();
      ok = w(i + k) == phrase.substr(b, e - b);
      ++k;
      b = e + 1;
    }
    if (!ok) continue;
    for (std::size_t o = 0; o < s.objects.size(); ++o)
      if (s.objects[o].role != mission::role::bounds &&
          s.objects[o].role != mission::role::obstacle &&
          s.objects[o].box.contains(s.start[0], s.start[1], s.start[2]))
        out.push_back(o);
    if (out.size() != 1) out.clear();
    return {out, k};
  }
  std::size_t span = 0;
  int which = 0;  // 0 this floor, +1 upstairs, -1 downstairs
  if (w(i) == "upstairs")
    span = 1, which = 1;
  else if (w(i) == "downstairs")
    span = 1, which = -1;
  else if ((w(i) == "this" || w(i) == "the" || w(i) == "your") &&
           (w(i + 1) == "floor" || w(i + 1) == "level" || w(i + 1) == "storey") && w(i) == "this")
    span = 2;
  else if ((w(i) == "the" || w(i) == "your") && (w(i + 1) == "current" || w(i + 1) == "same") &&
           (w(i + 2) == "floor" || w(i + 2) == "level"))
    span = 3;
  if (span == 0) return {{}, 0};
  const std::vector<std::size_t> floors = floors_of(s);
  const std::optional<std::size_t> here = start_floor(s);
  if (!here) return {{}, span};
  if (which == 0) return {{*here}, span};
  const stl::box& h = s.objects[*here].box;
  std::optional<std::size_t> pick;
  bool lowest = true;
  for (auto k : floors) {
    if (k == *here) continue;
    const stl::box& b = s.objects[k].box;
    if (b.zmax <= h.zmin + 1e-9) lowest = false;
    const bool fits = which > 0 ? b.zmin >= h.zmax - 1e-9 : b.zmax <= h.zmin + 1e-9;
    if (fits && (!pick || (which > 0 ? b.zmin < s.objects[*pick].box.zmin
                                     : b.zmax > s.objects[*pick].box.zmax)))
      pick = k;
  }
  if (which < 0 && !pick && lowest) return {{*here}, span};
  if (!pick) return {{}, span};
  return {{*pick}, span};
}

}  // namespace lift_detail

namespace lift_detail {

/// Common words for what a scene's names call otherwise: "doorway" for a door, "hallway" for
/// a corridor. A word is read as one of its synonyms only when the scene does not use the word
/// itself and exactly one of them is a word of its names.
inline constexpr std::pair<std::string_view, std::string_view> synonyms[] = {
    {"doorway", "door"},     {"doorway", "gate"},        {"gateway", "gate"},
    {"entrance", "door"},    {"entrance", "gate"},       {"hallway", "corridor"},
    {"hallway", "hall"},     {"hall", "corridor"},       {"corridor", "hallway"},
    {"corridor", "hall"},    {"passage", "corridor"},    {"passageway", "corridor"},
    {"stairs", "stairwell"}, {"staircase", "stairwell"}, {"stairway", "stairwell"},
    {"stairwell", "stairs"}, {"stairwell", "staircase"}, {"lift", "elevator"},
    {"elevator", "lift"}};

/// The synonym of `w` (or of its singular, then made plural) that the scene's names use
/// (`named`: their words, not the role words), if exactly one.
inline std::optional<std::string> synonym_in(const std::string& w, const word_set& scene) {
  auto one_of = [&](std::string_view x) -> std::optional<std::string> {
    std::optional<std::string> pick;
    int n = 0;
    for (const auto& [from, to] : synonyms)
      if (from == x && scene.count(to)) pick = std::string(to), ++n;
    return n == 1 ? pick : std::nullopt;
  };
  if (scene.count(w)) return std::nullopt;
  if (auto hit = one_of(w)) return hit;
  if (auto one = singular_of(w); one && !scene.count(*one))
    if (auto hit = one_of(*one)) return *hit + "s";
  return std::nullopt;
}

/// Whether `w` is a word made of known words, so no misspelling: two of them joined
/// ("halfway", "bedside": half way, bed side) or one with an ending ("bluer", "liked",
/// "bounded", "stopping" of stop).
template <class Known>
bool word_of_known(std::string_view w, const Known& known) {
  for (std::size_t k = 3; k + 3 <= w.size(); ++k)
    if (known(std::string(w.substr(0, k))) && known(std::string(w.substr(k)))) return true;
  // "y" makes adjectives of nouns and verbs ("bumpy", "roomy", "windy", "sticky")
  for (std::string_view end : {"ing", "ed", "er", "est", "ly", "s", "d", "r", "y"}) {
    if (w.size() < end.size() + 3 || !w.ends_with(end)) continue;
    const std::string stem(w.substr(0, w.size() - end.size()));
    if (end.size() == 1 && end != "s" && end != "y" && stem.back() != 'e')
      continue;                                                           // "liked", not "padd"
    if (end == "y" && (stem.size() < 4 || stem.back() == 'y')) continue;  // "keyy" is a slip
    if (known(stem) || known(stem + "e")) return true;
    // a doubled consonant before the ending: "stopped", "stopping"
    if (stem.size() >= 4 && stem.back() == stem[stem.size() - 2] &&
        known(stem.substr(0, stem.size() - 1)))
      return true;
  }
  return false;
}

/// The scene's words as people write them: a misspelling corrected (`spelled`), two words of a
/// name written as one split ("watercooler" → water cooler, "redroom"), a possessive without
/// its apostrophe ("obstacle7s box" → obstacle7 box) and a synonym of a name's word
/// ("doorway" → door). Only words that neither the lexicon nor the scene knows change.
inline std::vector<english::token> scene_spelling(std::vector<english::token> t,
                                                  const mission::scenario& s,
                                                  const word_set& scene) {
  using english::token_kind;
  const vocabulary& lex = lexicon_vocabulary();
  const word_set pairs = scene_pairs(s);
  auto known_word = [&](const std::string& w) {
    if (scene.count(w) || lex.words.count(w) || english::small_number_word(w)) return true;
    const auto one = singular_of(w);
    return one && (scene.count(*one) || lex.words.count(*one));
  };
  auto known = [&](const std::string& w) {  // "obstacle7", "shelf_2": known parts
    if (known_word(w)) return true;
    const auto parts = name_parts(w);
    if (parts.size() < 2) return false;
    for (const auto& p : parts)
      if (!english::detail::is_digit(p[0]) && (p.size() < 2 || !known_word(p))) return false;
    return true;
  };
  // Names of two or more parts, joined: "watercooler" is water_cooler's.
  std::vector<std::vector<std::string>> names;
  word_set named;  // the words of the names and aliases (not the role words)
  for (const auto& o : s.objects) {
    names.push_back(name_parts(o.name));
    for (const auto& a : o.aliases) names.push_back(name_parts(a));
  }
  for (const auto& parts : names) named.insert(parts.begin(), parts.end());
  auto joined = [&](const std::string& w) -> std::vector<std::string> {
    // words of three letters or more only: "padd" is no "pad d"
    auto wordy = [](const std::string& p) {
      return p.size() >= 3 && !english::detail::is_digit(p[0]);
    };
    for (const auto& parts : names)
      for (std::size_t b = 0; b + 1 < parts.size(); ++b) {
        if (!wordy(parts[b])) continue;
        std::string cat = parts[b];
        for (std::size_t e = b + 1; e < parts.size() && wordy(parts[e]); ++e) {
          cat += parts[e];
          if (cat.size() > w.size()) break;
          if (cat == w)
            return {parts.begin() + static_cast<std::ptrdiff_t>(b),
                    parts.begin() + static_cast<std::ptrdiff_t>(e) + 1};
        }
      }
    return {};
  };
  std::vector<english::token> out;
  out.reserve(t.size() + 4);
  for (std::size_t i = 0; i < t.size(); ++i) {
    english::token x = std::move(t[i]);
    // "obstacle7s": a name that ends in a number, with an "s" glued on, is its possessive.
    if (x.kind == token_kind::word && x.text.size() >= 3 && x.text.back() == 's' &&
        english::detail::is_digit(x.text[x.text.size() - 2])) {
      x.text.pop_back();
      out.push_back(std::move(x));
      continue;
    }
    if (x.kind != token_kind::word || known(x.text)) {
      out.push_back(std::move(x));
      continue;
    }
    if (auto parts = joined(x.text); !parts.empty()) {
      for (auto& p : parts) {
        english::token y = x;
        y.text = std::move(p);
        out.push_back(std::move(y));
      }
      continue;
    }
    if (auto syn = synonym_in(x.text, named)) {
      x.text = *syn;
      out.push_back(std::move(x));
      continue;
    }
    if (word_of_known(x.text, known_word)) {
      out.push_back(std::move(x));
      continue;
    }
    if (auto full = abbreviated(
            x.text, i + 1 < t.size() && t[i + 1].kind == token_kind::word ? t[i + 1].text : "",
            scene, lex)) {
      x.text = *full;
      out.push_back(std::move(x));
      continue;
    }
    misspelling m{x.text, {}, {}};
    if (!out.empty() && out.back().kind == token_kind::word && out.back().end <= x.begin)
      m.before = out.back().text;
    if (i + 1 < t.size() && t[i + 1].kind == token_kind::word) m.after = t[i + 1].text;
    if (auto fix = spelled(m, scene, pairs, lex)) x.text = *fix;
    out.push_back(std::move(x));
  }
  return out;
}

}  // namespace lift_detail

namespace lift_detail {

/// Words of collision a noun before them makes generic ("no wall collisions").
inline constexpr std::string_view collision_words[] = {
    "collision", "collisions", "crash", "crashes", "contact", "hits", "bumps", "strikes"};

/// Whether the words before `i` end in an avoidance: an avoidance verb ("avoid", "stay away
/// from") or, after a negation in the same clause, a verb of motion or contact ("never hit",
/// "do not fly into", "without touching").
inline bool avoided_at(const std::vector<english::token>& t, std::size_t i) {
  auto ends_at = [&](std::string_view phrase) {
    std::vector<std::string_view> words;
    std::size_t b = 0;
    while (b < phrase.size()) {
      std::size_t e = phrase.find(' ', b);
      if (e == std::string_view::npos) e = phrase.size();
      words.push_back(phrase.substr(b, e - b));
      b = e + 1;
    }
    if (words.size() > i) return false;
    for (std::size_t k = 0; k < words.size(); ++k) {
      const english::token& x = t[i - words.size() + k];
      if (x.kind != english::token_kind::word || x.text != words[k]) return false;
    }
    return true;
  };
  for (std::string_view v : lexicon::avoid_verbs)
    if (ends_at(v)) return true;
  bool verb = false;
  for (std::string_view v : lexicon::negated_verbs) verb = verb || ends_at(v);
  for (std::string_view v : lexicon::without_verbs) verb = verb || ends_at(v);
  if (!verb) return false;
  for (std::size_t k = i; k-- > 0;) {
    const english::token& x = t[k];
    if (x.kind == english::token_kind::punct || x.kind == english::token_kind::placeholder)
      return false;
    if (x.kind != english::token_kind::word) continue;
    if (x.text == "never" || x.text == "not" || x.text == "no" || x.text == "without") return true;
    for (std::string_view stop : {"and", "then", "but", "until", "till", "before", "after", "while",
                                  "once", "when", "unless", "or"})
      if (x.text == stop) return false;
  }
  return false;
}

}  // namespace lift_detail

/// Appends `ref` to `out` and its placeholder token to the lifted words.
inline void push_placeholder(lifted& out, reference ref) {
  english::token p;
  p.kind = english::token_kind::placeholder;
  p.begin = ref.begin;
  p.end = ref.end;
  p.value = static_cast<double>(out.refs.size());
  p.text = "#" + std::to_string(out.refs.size());
  out.refs.push_back(std::move(ref));
  out.tokens.push_back(std::move(p));
}

/// The command's normalised tokens with every expression that names scene objects replaced by
/// a placeholder. Quantifiers and determiners before a name are part of it; a bare number is
/// never a name (it is a time, a length or a list after a noun).
inline lifted lift(std::vector<english::token> t, const mission::scenario& s) {
  using english::token_kind;
  using namespace lift_detail;
  // Misspellings first, so that names and phrases read the corrected words.
  const auto scene = scene_words(s);
  t = scene_spelling(std::move(t), s, scene);
  // "level one", "the second storey": a floor, in a scene whose floors say "floor"
  if (!scene.count("level") && scene.count("floor"))
    for (auto& x : t)
      if (x.kind == token_kind::word && (x.text == "level" || x.text == "storey")) x.text = "floor";
  // "middle" for "mid" and the like, in a scene that spells only the other
  for (auto [a, b] : {std::pair<std::string_view, std::string_view>{"middle", "mid"},
                      {"mid", "middle"},
                      {"centre", "center"},
                      {"center", "centre"},
                      {"central", "center"}})
    if (!scene.count(a) && scene.count(b))
      for (auto& x : t)
        if (x.kind == token_kind::word && x.text == a) x.text = std::string(b);
  // "north east", "north-east", "northeast" for "ne" and the like, in a scene whose names
  // abbreviate them (NE_inside_wall)
  for (auto [a, b, ab] :
       {std::tuple<std::string_view, std::string_view, std::string_view>{"north", "east", "ne"},
        {"north", "west", "nw"},
        {"south", "east", "se"},
        {"south", "west", "sw"}}) {
    const std::string joined = std::string(a) + std::string(b);
    if (!scene.count(ab) || scene.count(joined)) continue;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k].kind != token_kind::word) continue;
      if (t[k].text == joined) {
        t[k].text = std::string(ab);
      } else if (t[k].text == a && k + 1 < t.size() && t[k + 1].kind == token_kind::word &&
                 t[k + 1].text == b) {
        t[k].text = std::string(ab);
        t[k].end = t[k + 1].end;
        t.erase(t.begin() + static_cast<std::ptrdiff_t>(k + 1));
      }
    }
  }
  // "the wall above the door" for above_door_wall: a name that starts with a preposition and
  // ends in its head noun, said in the order of English (head, preposition, the rest)
  for (const auto& o : s.objects) {
    const auto p = name_parts(o.name);
    if (p.size() < 3) continue;
    bool prep = false;
    for (std::string_view x : {"above", "below", "under", "behind", "beside", "over", "near", "by",
                               "next", "beyond", "opposite"})
      prep = prep || p[0] == x;
    if (!prep) continue;
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      if (t[k].kind != token_kind::word || t[k].text != p.back() || t[k + 1].text != p[0]) continue;
      std::size_t j = k + 2;
      if (j < t.size() && t[j].kind == token_kind::word && t[j].text == "the") ++j;
      bool same = true;
      for (std::size_t m = 1; m + 1 < p.size(); ++m, ++j)
        same = same && j < t.size() && t[j].kind == token_kind::word && t[j].text == p[m];
      if (!same) continue;
      const std::size_t b = t[k].begin, e = t[j - 1].end;
      std::vector<english::token> named;
      for (const auto& part : p) {
        english::token w = t[k];
        w.text = part;
        w.begin = b;
        w.end = e;
        named.push_back(std::move(w));
      }
      t.erase(t.begin() + static_cast<std::ptrdiff_t>(k),
              t.begin() + static_cast<std::ptrdiff_t>(j));
      t.insert(t.begin() + static_cast<std::ptrdiff_t>(k), named.begin(), named.end());
    }
  }
  // "all the obstacles except number 7", "every shelf but 2": the number is one of the group
  // named before ("except obstacle 7"; "except 3 and 7": "except obstacles 3 and 7")
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k].kind != token_kind::word) continue;
    const auto one = singular_of(t[k].text);
    const std::string head = one && scene.count(*one) ? *one : t[k].text;
    const bool every = k > 0 && (t[k - 1].text == "every" || t[k - 1].text == "each");
    if (!scene.count(head) || (head == t[k].text && !every)) continue;
    std::size_t j = k + 1;
    std::size_t but = 0;
    for (std::string_view e :
         {"except", "except for", "but not", "other than", "apart from", "excluding"})
      but = std::max(but, longest(t, j, std::array{e}));
    if (but == 0) continue;
    j += but;
    std::size_t marker = 0;
    if (j < t.size() && t[j].kind == token_kind::word &&
        (t[j].text == "number" || t[j].text == "no" || t[j].text == "num"))
      marker = 1;
    const std::size_t n = j + marker;
    auto is_number = [&](std::size_t x) {
      return x < t.size() &&
             (t[x].kind == token_kind::number ||
              (t[x].kind == token_kind::word && english::small_number_word(t[x].text)));
    };
    if (!is_number(n)) continue;
    const bool list = n + 2 < t.size() && t[n + 1].kind == token_kind::word &&
                      (t[n + 1].text == "and" || t[n + 1].text == "or") && is_number(n + 2);
    english::token h = t[j];
    h.kind = token_kind::word;
    h.text = list ? head + "s" : head;
    h.end = t[n].end;  // the number's words name it
    if (!marker) h.begin = t[n].begin;
    if (marker)
      t[j] = std::move(h);
    else
      t.insert(t.begin() + static_cast<std::ptrdiff_t>(j), std::move(h));
  }
  // "the upstairs rooms", "both downstairs rooms": the plural narrowed by the floor, as the
  // grammar reads "the rooms upstairs"
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    if (t[k].kind == token_kind::word && t[k + 1].kind == token_kind::word &&
        (t[k].text == "upstairs" || t[k].text == "downstairs")) {
      const auto one = singular_of(t[k + 1].text);
      if (one && scene.count(*one)) std::swap(t[k], t[k + 1]);
    }
  t = ordinal_lists(std::move(t), scene);
  lifted out;
  const object_parts_t parts = object_parts(s);
  t = spoken(std::move(t), parts, scene);
  t = distribute(compounds(std::move(t), scene, parts), s, parts);
  t = pronoun_one(std::move(t), s, parts);
  std::vector<std::size_t> owner;
  const mission::scenario aliases = alias_scene(s, owner);
  const object_parts_t alias_parts = object_parts(aliases);
  english::reader r(t);
  std::size_t i = 0;
  while (i < t.size()) {
    const english::token& x = t[i];
    const bool wordy = x.kind == token_kind::word && (!english::small_number_word(x.text) ||
                                                      longest(t, i, lexicon::choice_quantifiers));
    if (!wordy) {
      out.tokens.push_back(x);
      ++i;
      continue;
    }
    // "pad f is the target", "your goal is pad c": the role word of a copula is no reference
    if (const std::size_t c = std::max(longest(t, i, lexicon::copula_goal_after),
                                       longest(t, i, lexicon::copula_goal_before));
        c > 0) {
      for (std::size_t k = 0; k < c; ++k) out.tokens.push_back(t[i + k]);
      i += c;
      continue;
    }
    // "its door": the part of the name of the one object named last ("the green room ... its
    // door" is green_door). Not in an avoidance ("without using its door"): whether the goal can
    // still be reached is no question of words, and the grammar cannot tell. ("that floor" is
    // clauses.hpp's here(): the goal said last.)
    if (!out.refs.empty() && out.refs.back().error.empty() && out.refs.back().objects.size() == 1 &&
        i + 2 < t.size() && x.text == "it" && t[i + 1].text == "is" &&
        t[i].begin == t[i + 1].begin && t[i + 2].kind == token_kind::word) {
      bool negated = avoided_at(t, i);
      for (std::size_t b = i >= 4 ? i - 4 : 0; b < i; ++b)
        negated = negated || t[b].text == "without" || t[b].text == "not" || t[b].text == "never" ||
                  t[b].text == "no";
      // only with a verb of motion in its clause: a verbless "then the yellow room through the
      // yellow door" is misordered by the structure (see the report of branch h32t)
      bool verb = false;
      for (std::size_t b = i; b-- > 0;) {
        if (t[b].kind == token_kind::punct || t[b].text == "then" || t[b].text == "and") break;
        for (std::string_view v : lexicon::motion_verbs)
          verb = verb || (v.find(' ') == std::string_view::npos && t[b].text == v);
      }
      negated = negated || !verb;
      const auto lp = name_parts(s.objects[out.refs.back().objects[0]].name);
      const std::string& w = t[i + 2].text;
      std::optional<std::size_t> hit;
      if (!negated && lp.size() > 1 && detail::head_of(lp) == lp.back() && w != lp.back()) {
        std::vector<std::string> p(lp.begin(), lp.end() - 1);
        p.push_back(w);
        for (std::size_t o = 0; o < parts.size(); ++o)
          if (parts[o] == p) hit = o;
      }
      if (hit) {
        reference ref;
        ref.objects = {*hit};
        ref.begin = t[i].begin;
        ref.end = t[i + 2].end;
        push_placeholder(out, std::move(ref));
        i += 3;
        continue;
      }
    }
    if (auto special = named_by_start(t, i, s); special.second > 0) {
      reference ref;
      ref.objects = special.first;
      ref.plural = ref.all = ref.objects.size() > 1;
      ref.begin = t[i].begin;
      ref.end = t[i + special.second - 1].end;
      if (ref.objects.empty()) ref.error = "'" + t[i].text + "': which place is that?";
      push_placeholder(out, std::move(ref));
      i += special.second;
      continue;
    }
    std::size_t j = i;
    bool any = false, all = false;
    const std::size_t kq = longest(t, j, lexicon::all_quantifiers),
                      cq = longest(t, j, lexicon::choice_quantifiers);
    if (cq > kq) {
      any = t[j].text != "a" && t[j].text != "an";
      j += cq;
    } else if (kq > 0) {
      all = true;
      any = t[j].text == "any";  // a goal at any one of them; avoidance of all of them
      j += kq;
    }
    if (j < t.size() && t[j].kind == token_kind::word && t[j].text == "the") ++j;
    // "all six pads", "the 4 rooms", "both rooms": the count said must be the group's
    std::optional<std::size_t> count;
    if (all && t[i].text == "both") count = 2;
    const bool the = j > i && t[j - 1].text == "the";
    if (j < t.size() && t[j].kind == token_kind::word &&
        ((t[j].text == "other" && (all || any)) ||
         (english::small_number_word(t[j].text) && (all || any || the)))) {
      if (auto n = english::small_number_word(t[j].text)) count = static_cast<std::size_t>(*n);
      ++j;
    } else if (j + 1 < t.size() && t[j].kind == token_kind::number && (all || any || the) &&
               t[j].value >= 2 && t[j].value <= 99 && t[j].value == std::floor(t[j].value) &&
               t[j + 1].kind == token_kind::word &&
               (singular_of(t[j + 1].text) || (j + 2 < t.size() && singular_of(t[j + 2].text)))) {
      count = static_cast<std::size_t>(t[j].value);
      ++j;
    }
    // "all the landing pads", "every coloured room": a word that says what every one of the
    // group is, when the scene's names do not use it
    if ((all || count) && j + 1 < t.size() && t[j].kind == token_kind::word &&
        std::find(std::begin(lexicon::group_modifiers), std::end(lexicon::group_modifiers),
                  t[j].text) != std::end(lexicon::group_modifiers) &&
        !scene.count(t[j].text))
      ++j;
    object_match m;
    std::size_t len = 0;
    auto scene_word = [&](const std::string& w) {
      if (scene.count(w)) return true;
      if (auto one = singular_of(w); one && scene.count(*one)) return true;
      for (auto& p : name_parts(w))
        if (scene.count(p)) return true;
      return std::find(lexicon::ordinals.begin(), lexicon::ordinals.end(), w) !=
             lexicon::ordinals.end();
    };
    // A unit is never a name ("seconds" is no plural of second_floor), but an ordinal before
    // a noun is ("the second floor").
    const bool ordinal_noun = j + 1 < t.size() && t[j + 1].kind == token_kind::word &&
                              std::find(lexicon::ordinals.begin(), lexicon::ordinals.end(),
                                        t[j].text) != lexicon::ordinals.end() &&
                              scene_word(t[j + 1].text);
    if (j < t.size() && t[j].kind == token_kind::word && !english::small_number_word(t[j].text) &&
        (ordinal_noun ||
         (!english::reader::time_unit(t[j].text) && !english::reader::length_unit(t[j].text))) &&
        scene_word(t[j].text)) {
      r.pos = j;
      // An ordinal before a noun: "the first floor" is floor 1.
      for (std::size_t o = 0; o < lexicon::ordinals.size() && m.objects.empty(); ++o)
        if (t[j].text == lexicon::ordinals[o] && j + 1 < t.size() &&
            t[j + 1].kind == token_kind::word) {
          auto p = detail::token_parts(t[j + 1]);
          if (auto one = singular_of(t[j + 1].text); one && p.size() == 1) p = {*one};
          p.push_back(std::to_string(o + 1));
          object_match om = detail::resolve_parts(p, s, parts, false);
          if (!om.objects.empty() && om.error.empty()) {
            m = om;
            len = 2;
          }
        }
      if (m.objects.empty()) {
        m = match_objects(r, s, parts, all || any);
        len = m.tokens;
      }
      if (!aliases.objects.empty()) {
        // An alias that spans more words than the name match wins ("reception desk").
        object_match am = match_objects(r, aliases, alias_parts, all || any);
        if (am.tokens > len ||
            (len > 0 && !m.error.empty() && am.tokens == len && am.error.empty())) {
          m = {};
          std::set<std::size_t> seen;
          for (std::size_t k : am.objects)
            if (seen.insert(owner[k]).second) m.objects.push_back(owner[k]);
          std::sort(m.objects.begin(), m.objects.end());
          m.plural = m.objects.size() > 1 && (am.plural || all || any);
          m.error = m.objects.size() > 1 && !(am.plural || all || any)
                        ? "'" + std::string(t[j].text) + "' could be " +
                              detail::join_names(s, m.objects) + "; name one"
                        : am.error;
          len = am.tokens;
        }
      }
    }
    // "never hit a shelf", "without touching a wall": an indefinite in an avoidance is every
    // one of them; "no wall collisions": so is a bare noun before a word of collision. In a
    // goal ("go to a shelf") it stays a question.
    if (len > 0 && !m.error.empty() && m.objects.size() > 1 && !all && !any) {
      const bool indefinite = j > i && (t[i].text == "a" || t[i].text == "an") && avoided_at(t, i);
      const bool adjunct = j == i && j + len < t.size() && t[j + len].kind == token_kind::word &&
                           std::find(std::begin(collision_words), std::end(collision_words),
                                     t[j + len].text) != std::end(collision_words);
      if (indefinite || adjunct) {
        r.pos = j;
        object_match every = match_objects(r, s, parts, true);
        if (every.tokens == len && every.error.empty() && every.objects.size() > 1) {
          m = every;
          m.plural = all = true;
          if (adjunct) {
            // "no wall collisions" read as "collisions with" the walls, the order the
            // grammar reads (the "no" goes: "collisions with X" is already an avoidance)
            english::token c = t[j + len];
            c.text = "collisions";
            if (!out.tokens.empty() && out.tokens.back().kind == token_kind::word &&
                out.tokens.back().text == "no") {
              c.begin = out.tokens.back().begin;
              out.tokens.pop_back();
            }
            out.tokens.push_back(c);
            c.text = "with";
            out.tokens.push_back(std::move(c));
            t[j + len].kind = token_kind::other;  // taken
            t[j + len].text.clear();
          }
        }
      }
    }
    if (len == 0) {
      out.tokens.push_back(x);
      ++i;
      continue;
    }
    // "both rooms on the top floor": words after it may narrow the group (the grammar reads
    // them), so the count is checked only at the end of the reference's phrase
    auto narrowed = [&] {
      const std::size_t e = j + len;
      if (e >= t.size() || t[e].kind != token_kind::word) return false;
      for (std::string_view w :
           {"on", "in", "inside", "upstairs", "downstairs", "at", "of", "that", "which", "from",
            "near", "by", "along", "with", "except", "but", "besides", "other", "apart"})
        if (t[e].text == w) return true;
      return false;
    };
    if (count && t[i].text == "both" && !m.plural) count.reset();  // "both the key and ..."
    if (count && m.error.empty() && m.objects.size() != *count && !narrowed()) {
      m.error = "you said " + std::to_string(*count) + " of them, but I know " +
                std::to_string(m.objects.size()) + ": " + detail::join_names(s, m.objects);
      m.objects.clear();
    }
    if (count && (the || *count > 1)) all = true;
    reference ref;
    ref.objects = m.objects;
    ref.plural = m.plural || (all && m.objects.size() > 1);
    ref.any = any;
    ref.all = all;
    ref.error = m.error;
    ref.parts = m.parts;
    ref.count = count;
    ref.begin = t[i].begin;
    ref.end = t[j + len - 1].end;
    // "pad b pad d pad e": names of one noun side by side are a list (not before a repair's
    // mark: "the blue room the yellow room i mean")
    const bool repair_next =
        j + len < t.size() && t[j + len].kind == token_kind::other && t[j + len].text == "i mean";
    if (!out.tokens.empty() && out.tokens.back().kind == token_kind::placeholder &&
        ref.objects.size() == 1 && ref.error.empty() && !repair_next) {
      const reference& prev = out.refs.back();
      if (prev.objects.size() == 1 && prev.error.empty() && prev.objects[0] != ref.objects[0] &&
          parts[prev.objects[0]].size() > 1 && parts[ref.objects[0]].size() > 1 &&
          detail::head_of(parts[prev.objects[0]]) == detail::head_of(parts[ref.objects[0]])) {
        english::token c;
        c.kind = token_kind::punct;
        c.text = ",";
        c.begin = prev.end;
        c.end = ref.begin;
        out.tokens.push_back(std::move(c));
      }
    }
    push_placeholder(out, std::move(ref));
    i = j + len;
    // "the goal up in the top corner": where its box confirms it stands says no more
    if (out.refs.back().error.empty() && out.refs.back().objects.size() == 1)
      i += described(t, i, s, out.refs.back().objects[0], scene);
    // "the table in there", "the middle walls on both sides": where the named thing is, said
    // after a name that is already one thing or group, says no more (only at a clause's end)
    {
      static constexpr std::string_view where[] = {
          "in there",      "over there",     "in here",     "out there",
          "on both sides", "on either side", "either side", "on each side",
          "both sides",    "at either end",  "at both ends"};
      std::size_t k = 0;
      for (std::string_view w : where) k = std::max(k, longest(t, i, std::array{w}));
      const bool end =
          i + k >= t.size() || t[i + k].kind == token_kind::punct ||
          (t[i + k].kind == token_kind::word &&
           (t[i + k].text == "and" || t[i + k].text == "then" || t[i + k].text == "but"));
      if (k > 0 && end && out.refs.back().error.empty()) i += k;
    }
    // "badge pickup", "pad c visit": a noun of the visit after the place says no more
    if (i < t.size() && t[i].kind == token_kind::word && !scene.count(t[i].text) &&
        (t[i].text == "pickup" || t[i].text == "collection" || t[i].text == "visit"))
      ++i;
    if (i < t.size() && t[i].kind == token_kind::other && t[i].text.empty()) ++i;
  }
  repaired(out);
  return out;
}

}  // namespace vernacopter::translate
