#pragma once
/// \file
/// `scene`: the named boxes a specification may talk about, in the order the scenario lists
/// them, with lookup and "did you mean" suggestions for names that do not exist.
///
///     stl::scene s{{"goal", {4, 5, 4, 5, 4, 5}}, {"wall", {0, 0.5, -5, 5, 0, 3}}};
///     s.find("goal");            // pointer to the box, or nullptr
///     s.closest("goal_region");  // {"goal"}

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "box.hpp"

namespace vernacopter::stl {

/// How far apart two names are: the optimal-string-alignment edit distance (insertions,
/// deletions, substitutions and swaps of neighbours each cost 1), ignoring ASCII case. With
/// `substitution` = 2 a changed letter costs as much as dropping one and adding another: the
/// distance by slips of typing only (translate/grounding.hpp). O(|a|·|b|) time, O(|b|) memory.
inline std::size_t name_distance(std::string_view a, std::string_view b,
                                 std::size_t substitution = 1) {
  auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  const std::size_t n = a.size(), m = b.size();
  // Three rows: the one before the previous one is needed for swaps.
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const bool same = lower(a[i - 1]) == lower(b[j - 1]);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : substitution)});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

/// The candidates that `name` plausibly misspells, best first (at most `limit`): those within
/// an edit distance of a third of the longer name (at least 1), and those that contain
/// `name` or are contained in it (`wall` suggests `west_inside_wall`). Ties keep the
/// candidates' order.
inline std::vector<std::string> closest_names(std::string_view name,
                                              const std::vector<std::string_view>& candidates,
                                              std::size_t limit = 3) {
  auto lower = [](std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  const std::string key = lower(name);
  std::vector<std::pair<std::size_t, std::size_t>> scored;  // (score, index)
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i] == name) continue;
    const std::string c = lower(candidates[i]);
    const std::size_t d = name_distance(key, c);
    const std::size_t allowed = std::max<std::size_t>(1, std::max(key.size(), c.size()) / 3);
    const bool contains = !key.empty() && (c.find(key) != std::string::npos ||
                                           (key.size() >= 3 && key.find(c) != std::string::npos));
    if (d <= allowed || contains) scored.emplace_back(d <= allowed ? d : allowed + 1, i);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& p, const auto& q) { return p.first < q.first; });
  std::vector<std::string> out;
  for (const auto& [score, i] : scored) {
    if (out.size() == limit) break;
    out.emplace_back(candidates[i]);
  }
  return out;
}

/// An ordered list of named boxes. Names are unique and case-sensitive. An object may also
/// answer to aliases (another version of a scene called it otherwise, say): a spec may use
/// them, and printing writes the name.
class scene {
 public:
  struct object {
    std::string name;
    box bounds;
    std::vector<std::string> aliases{};  // {} so that {name, box} still initializes fully
    /// Whether `n` is its name or one of its aliases.
    bool answers_to(std::string_view n) const {
      return name == n || std::find(aliases.begin(), aliases.end(), n) != aliases.end();
    }
  };

  scene() = default;
  scene(std::initializer_list<object> objects) {
    for (const auto& o : objects) add(o.name, o.bounds, o.aliases);
  }
  explicit scene(const std::vector<object>& objects) {
    for (const auto& o : objects) add(o.name, o.bounds, o.aliases);
  }
  /// From (name, box) pairs, e.g. `mission::scenario::boxes()`.
  explicit scene(const std::vector<std::pair<std::string, box>>& objects) {
    for (const auto& [name, bounds] : objects) add(name, bounds);
  }

  /// Appends an object; throws `std::invalid_argument` for an empty name or alias, one that
  /// an object already has (or this one twice), or a box whose min exceeds its max.
  void add(std::string name, const box& bounds, std::vector<std::string> aliases = {}) {
    std::vector<std::string_view> all{name};
    all.insert(all.end(), aliases.begin(), aliases.end());
    for (auto n = all.begin(); n != all.end(); ++n) {
      if (n->empty()) throw std::invalid_argument("scene: object name must not be empty");
      if (find(*n) || std::find(all.begin(), n, *n) != n)
        throw std::invalid_argument("scene: duplicate object name '" + std::string(*n) + "'");
    }
    if (!bounds.valid())
      throw std::invalid_argument("scene: object '" + name + "' has a box with min > max");
    objects_.push_back({std::move(name), bounds, std::move(aliases)});
  }

  /// The box called `name` (its name or an alias), or nullptr.
  const box* find(std::string_view name) const {
    for (const auto& o : objects_)
      if (o.answers_to(name)) return &o.bounds;
    return nullptr;
  }
  /// The box called `name`; throws `std::out_of_range` naming the closest names otherwise.
  const box& at(std::string_view name) const {
    if (const box* b = find(name)) return *b;
    std::string msg = "scene: no object '" + std::string(name) + "'";
    if (auto near = closest(name); !near.empty()) msg += "; did you mean '" + near.front() + "'?";
    throw std::out_of_range(msg);
  }
  bool contains(std::string_view name) const { return find(name) != nullptr; }

  /// The existing names that `name` plausibly misspells, best first (see `closest_names`).
  std::vector<std::string> closest(std::string_view name, std::size_t limit = 3) const {
    return closest_names(name, names(), limit);
  }
  /// All names, in order.
  std::vector<std::string_view> names() const {
    std::vector<std::string_view> out;
    out.reserve(objects_.size());
    for (const auto& o : objects_) out.emplace_back(o.name);
    return out;
  }

  const std::vector<object>& objects() const { return objects_; }
  std::size_t size() const { return objects_.size(); }
  bool empty() const { return objects_.empty(); }
  auto begin() const { return objects_.begin(); }
  auto end() const { return objects_.end(); }

 private:
  std::vector<object> objects_;
};

}  // namespace vernacopter::stl
