#pragma once
/// \file
/// Stronger specifications that fix a choice the MILP would otherwise make, for the planner's
/// first plan (planner.hpp): each implies the spec, so a plan of one is a plan of the spec,
/// and each has the shape the first-plan routes take (legs.hpp: goals and guards only).
///
///  - A disjunction among the top-level conjuncts, `F inside(A) | F inside(B)`: one spec per
///    alternative, that conjunct replaced by it (an alternative alone implies the disjunction).
///    Only the first such conjunct branches; alternatives that conflict on their face
///    (conflict.hpp) are left out.
///  - A nested eventually `F[a,b] (X ∧ F[c,d] Y ∧ G[e,f] Z)` (X, Y, Z temporal-free): the
///    outer witness j is confined to [s, t], and then `F[s,t] X ∧ F[t+c, s+d] Y ∧
///    G[s+e, t+f] Z` implies it — the witness of X is some j ∈ [s,t], the one of Y lies in
///    [t+c, s+d] ⊆ [j+c, j+d], and G covers [j+e, j+f] — when t − s ≤ d − c. t is the grid's
///    earliest time to X (reach_grid.hpp), stretched as the untils' deadlines
///    are, s = t − (d − c)/2: Y's window keeps half its width.
///
/// Empty when there is no choice to fix.

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "../encode/segment.hpp"
#include "../mission/scenario.hpp"
#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/nnf.hpp"
#include "conflict.hpp"
#include "normal_form.hpp"
#include "problem.hpp"
#include "reach_grid.hpp"
#include "tuning.hpp"

namespace vernacopter::plan {

using namespace mission;  // the scenes, paths and checks the planner works on

namespace detail {

/// `F[a,b] (X ∧ F[c,d] Y ∧ G[e,f] Z …)` with its outer witness confined (see the file comment),
/// as conjuncts; nullopt if f has not that shape (at least one inner F, some X) or the grid
/// finds X unreachable. `steps_to(X)`: the grid's earliest step at X, or −1.
template <class StepsTo>
std::optional<std::vector<stl::formula>> confine_nested(const stl::formula& f, StepsTo&& steps_to,
                                                        double slack = tuning{}.reach_slack) {
  using F = stl::nodes::eventually<stl::formula>;
  using G = stl::nodes::always<stl::formula>;
  const auto* outer = std::get_if<F>(&f.node().value);
  if (!outer) return std::nullopt;
  std::vector<stl::formula> here, inner_f, inner_g;
  for (const auto& c : conjuncts_of(outer->child)) {
    const auto* e = std::get_if<F>(&c.node().value);
    const auto* g = std::get_if<G>(&c.node().value);
    if (encode::temporal_free(c))
      here.push_back(c);
    else if (e && encode::temporal_free(e->child))
      inner_f.push_back(c);
    else if (g && encode::temporal_free(g->child))
      inner_g.push_back(c);
    else
      return std::nullopt;
  }
  if (here.empty() || inner_f.empty()) return std::nullopt;
  const stl::formula x = stl::conjunction(here);
  const int reach = steps_to(x);
  if (reach < 0) return std::nullopt;
  int width = outer->window.b;  // the narrowest inner F's window
  for (const auto& c : inner_f) width = std::min(width, std::get<F>(c.node().value).window.width());
  const int t =
      std::clamp(static_cast<int>(std::ceil(slack * reach)) + 2, outer->window.a, outer->window.b);
  const int s = std::max(outer->window.a, t - width / 2);
  std::vector<stl::formula> out{stl::eventually(x, s, t)};
  for (const auto& c : inner_f) {
    const auto& e = std::get<F>(c.node().value);
    out.push_back(stl::eventually(e.child, t + e.window.a, s + e.window.b));
  }
  for (const auto& c : inner_g) {
    const auto& g = std::get<G>(c.node().value);
    out.push_back(stl::always(g.child, s + g.window.a, t + g.window.b));
  }
  return out;
}

}  // namespace detail

/// The stronger specs of the file comment (of the normal form's parts), at most
/// `max_alternatives` of them; the grid and the slack from `tune`.
inline std::vector<stl::formula> fixed_choices(const scenario& s, const normal_form& spec,
                                               const tuning& tune,
                                               std::size_t max_alternatives = 8) {
  using disj = stl::nodes::disjunction<std::vector<stl::formula>>;
  const std::vector<stl::formula>& parts = spec.parts;
  // The grid's earliest step at a temporal-free goal from the start, through the cells the
  // whole-horizon temporal-free guards allow; −1 if none (or no speed to tell).
  std::shared_ptr<const detail::reach_grid> grid;
  std::vector<int> from_start;
  auto steps_to = [&](const stl::formula& goal) {
    if (!(s.max_speed > 0) || !(s.dt > 0)) return -1;
    if (!grid) {
      grid = detail::shared_reach_grid(s.workspace, tune.grid_cells);
      std::vector<char> free(static_cast<std::size_t>(grid->size()), 1);
      for (const auto& f : parts)
        if (const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&f.node().value))
          if (g->window.a == 0 && g->window.b >= s.steps() && encode::temporal_free(g->child)) {
            const auto ok = grid->where(g->child);
            for (std::size_t c = 0; c < free.size(); ++c) free[c] = free[c] && ok[c];
          }
      from_start = grid->distances({grid->cell_of(s.start)}, free);
    }
    const std::vector<char> at = grid->where(goal);
    int best = -1;
    for (std::size_t c = 0; c < at.size(); ++c)
      if (at[c] && from_start[c] >= 0 && (best < 0 || from_start[c] < best)) best = from_start[c];
    return best < 0 ? -1 : static_cast<int>(std::ceil(best * grid->h / s.max_speed / s.dt));
  };
  // Nested eventualities confined, wherever they are among `ps`; false if none was.
  auto confine = [&](std::vector<stl::formula>& ps) {
    bool changed = false;
    std::vector<stl::formula> out;
    for (const auto& f : ps)
      if (auto c = detail::confine_nested(f, steps_to, tune.reach_slack)) {
        out.insert(out.end(), c->begin(), c->end());
        changed = true;
      } else {
        out.push_back(f);
      }
    ps = std::move(out);
    return changed;
  };
  std::vector<stl::formula> out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto* d = std::get_if<disj>(&parts[i].node().value);
    if (!d || d->children.size() < 2) continue;
    for (const auto& alt : d->children) {
      if (out.size() >= max_alternatives) break;
      std::vector<stl::formula> ps;
      for (std::size_t j = 0; j < parts.size(); ++j)
        if (j != i) ps.push_back(parts[j]);
      for (const auto& c : conjuncts_of(alt)) ps.push_back(c);
      confine(ps);
      if (!obvious_conflict(ps)) out.push_back(stl::conjunction(ps));
    }
    return out;  // only the first disjunction branches
  }
  std::vector<stl::formula> ps = parts;
  if (confine(ps)) out.push_back(stl::conjunction(ps));
  return out;
}

/// The same for a formula, at the default tuning.
inline std::vector<stl::formula> fixed_choices(const scenario& s, const stl::formula& spec,
                                               std::size_t max_alternatives = 8) {
  return fixed_choices(s, normal_form(spec), tuning{}, max_alternatives);
}

}  // namespace vernacopter::plan
