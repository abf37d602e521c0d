#pragma once
/// \file
/// Which scene objects a few words of a command mean, for the offline translator
/// (offline.hpp). Objects are named by:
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
/// Longest match first: the words "the west inside wall" are one name, not "the west" and
/// more. An ambiguous singular ("the wall" when there are five) is an error that lists the
/// candidates, never a guess.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../plan/scenario.hpp"
#include "english.hpp"

namespace vernacopter::agent {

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
inline object_parts_t object_parts(const plan::scenario& s) {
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
inline std::optional<plan::role> role_word(std::string_view w) {
  if (w == "goal" || w == "target" || w == "destination") return plan::role::goal;
  if (w == "obstacle") return plan::role::obstacle;
  if (w == "key") return plan::role::key;
  if (w == "door") return plan::role::door;
  if (w == "room" || w == "bounds" || w == "boundary" || w == "boundaries" || w == "arena")
    return plan::role::bounds;
  return std::nullopt;
}

/// The answer of `match_objects`.
struct object_match {
  std::size_t tokens = 0;            ///< how many tokens the reference spans (0: none)
  std::vector<std::size_t> objects;  ///< indices into scenario::objects, in scene order
  bool plural = false;
  std::string error;  ///< set when the words are a reference but not to one object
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

inline std::string join_names(const plan::scenario& s, const std::vector<std::size_t>& idx) {
  std::string out;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    if (i) out += i + 1 == idx.size() ? " or " : ", ";
    out += s.objects[idx[i]].name;
  }
  return out;
}

/// Words a name may end in that people leave out ("the pickup" for pickup_zone).
inline bool is_generic_noun(std::string_view w) {
  return w == "zone" || w == "area" || w == "region" || w == "box" || w == "spot" || w == "bay";
}

/// Objects whose name parts contain `p` in order and end with p's last word.
inline object_match resolve_parts_tail(const std::vector<std::string>& p, const plan::scenario& s,
                                       const object_parts_t& all) {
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
inline object_match resolve_parts(const std::vector<std::string>& p, const plan::scenario& s,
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
  // 2. A plural: a role or the last word of names, narrowed by the words before it.
  if (auto one = singular_of(last)) {
    std::vector<std::string> mods(p.begin(), p.end() - 1);
    const auto role = role_word(*one);
    for (std::size_t i = 0; i < objs.size(); ++i) {
      const auto& parts = all[i];
      const bool by_role = mods.empty() && role && objs[i].role == *role;
      // The last word of the name, ignoring a trailing number ("obstacle" of obstacle4).
      std::string head;
      for (auto it = parts.rbegin(); it != parts.rend(); ++it)
        if (!english::detail::is_digit((*it)[0])) {
          head = *it;
          break;
        }
      std::vector<std::string> pre(parts.begin(), parts.end());
      const bool by_name = head == *one && is_subsequence(mods, pre);
      if (by_role || by_name) m.objects.push_back(i);
    }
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
  return tail;
}

}  // namespace detail

/// The objects meant by the tokens at `r.pos` (determiners already skipped), trying the
/// longest span of at most 6 tokens first; `quantified` ("all", "every", "any" before it)
/// lets a singular mean every object it fits. With a number list after a noun
/// ("obstacles 1, 2 and 7", "shelf 2 and 3") each number names one object. Does not move
/// `r`; the answer says how many tokens the reference spans.
inline object_match match_objects(const english::reader& r, const plan::scenario& s,
                                  const object_parts_t& all, bool quantified = false) {
  using english::token_kind;
  std::size_t n = 0;
  while (n < 6 && r.at(n) &&
         (r.at(n)->kind == token_kind::word || r.at(n)->kind == token_kind::number))
    ++n;
  for (std::size_t len = n; len >= 1; --len) {
    std::vector<std::string> p;
    for (std::size_t k = 0; k < len; ++k) {
      auto tp = detail::token_parts(*r.at(k));
      p.insert(p.end(), tp.begin(), tp.end());
    }
    // A noun followed by a number list: "obstacles 1 and 7".
    if (len <= 2 && r.at(len) && p.size() >= 1 && !english::detail::is_digit(p.back()[0])) {
      english::reader q(r.t);
      q.pos = r.pos + len;
      std::vector<std::string> numbers;
      std::size_t list_end = q.pos;
      for (;;) {
        const std::size_t s0 = q.pos;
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
        const std::size_t s1 = q.pos;
        if (q.is_punct(",")) ++q.pos;
        if (q.is_word("and") || q.is_word("or")) ++q.pos;
        if (q.pos == s1) break;
      }
      if (!numbers.empty() && (numbers.size() > 1 || singular_of(p.back()))) {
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
inline object_match match_objects(const english::reader& r, const plan::scenario& s,
                                  bool quantified = false) {
  return match_objects(r, s, object_parts(s), quantified);
}

}  // namespace vernacopter::agent
