#pragma once
/// \file
/// A stronger specification for the first plan of a spec with untils: each top-level
/// `φ U[a,b] ψ` becomes `G[0,d] φ ∧ F[a,d] ψ` for a deadline d ≤ b chosen from how soon ψ can
/// be reached. Any witness j ≤ d then has φ on [0, j], so a plan of the result is a plan of
/// the spec (the converse fails: its infeasibility proves nothing). With φ an avoidance
/// (`!inside(door)`) the `G[0,d] φ` is a time-varying avoidance, lazy like `G outside(wall)`
/// (lazy.hpp), and F[a,d] ψ is an eventually: no until chain is left in the model.
///
/// Why a deadline and not b: "first X, then Y" is `!inside(Y) U[0,N] inside(X)` with
/// `F inside(Y)`, and d = N would forbid Y for the whole plan. The deadline leaves the rest of
/// the horizon to what follows.
///
/// How d is chosen: the untils are ordered (u before v when ψ_v cannot hold where φ_u does:
/// `!inside(Y) U X` comes before the until that reaches Y), and the time of each is bounded
/// below by a breadth-first search on a grid of the workspace: from the start (or from where
/// the untils before it are met, at their times) to ψ's cells, through cells that every
/// conjunct `G[0,N] ψ'` with ψ' temporal-free allows (walls, the room, altitude bands) and that
/// the untils not yet met allow (φ: the door before the key). Moves go to any of the 26
/// neighbouring cells at the scenario's per-axis speed limit (a Chebyshev metric, as the
/// double integrator's |v_i| ≤ v_max). d is that time stretched by `slack` plus two steps
/// (acceleration, the tolerance at faces, the grid's coarseness), clipped to [a, b].
///
/// nullopt when the spec has no such until, when an until's sides are not temporal-free,
/// when the order has a cycle, or when the grid finds a ψ unreachable (the grid is no proof:
/// the planner then takes its other routes).

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "../encode/segment.hpp"
#include "../mission/scenario.hpp"
#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "normal_form.hpp"
#include "reach_grid.hpp"
#include "tuning.hpp"

namespace vernacopter::plan {

using namespace mission;  // the scenes, paths and checks the planner works on

namespace detail {

/// `parts` (conjuncts) without those that others imply, so an equivalent conjunction:
/// duplicates, `F[a,b] ψ` where an `F[c,d] ψ` with [c,d] ⊆ [a,b] is kept, `G[a,b] φ` where a
/// `G[c,d] φ` with [a,b] ⊆ [c,d] is. A model that writes "the key within 30 s" and again
/// "the key some time" leaves the MILP a second witness to choose for nothing.
inline std::vector<stl::formula> without_implied(std::vector<stl::formula> parts) {
  using F = stl::nodes::eventually<stl::formula>;
  using G = stl::nodes::always<stl::formula>;
  auto covers = [](const stl::formula& x, const stl::formula& y) {  // x implies y
    if (const auto* ey = std::get_if<F>(&y.node().value))
      if (const auto* ex = std::get_if<F>(&x.node().value))
        return ex->child == ey->child && ey->window.a <= ex->window.a &&
               ex->window.b <= ey->window.b;
    if (const auto* gy = std::get_if<G>(&y.node().value))
      if (const auto* gx = std::get_if<G>(&x.node().value))
        return gx->child == gy->child && gx->window.a <= gy->window.a &&
               gy->window.b <= gx->window.b;
    return x == y;
  };
  std::vector<stl::formula> out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    bool implied = false;
    for (std::size_t j = 0; j < parts.size() && !implied; ++j)  // of two equal ones, the first
      implied = j != i && covers(parts[j], parts[i]) && (j < i || !covers(parts[i], parts[j]));
    if (!implied) out.push_back(parts[i]);
  }
  return out;
}

/// The conjuncts of a strengthened spec cut into legs (each step a strengthening or an
/// equivalence, so a plan of the result is still a plan of the spec): duplicates dropped,
/// `F[a,b] ψ` dropped where an `F[c,d] ψ` with [c,d] ⊆ [a,b] is kept, and an `F[a,b] ψ`
/// whose window starts (ends) inside the window of a `G[c,d] φ` with φ ∧ ψ nowhere on the
/// grid starts after d (ends before c). Then `!inside(Y) U X`'s `G[0,d] !inside(Y)` moves the
/// `F inside(Y)` after X's deadline: fewer choices for the MILP, the order of the legs fixed.
inline stl::formula into_legs(const reach_grid& grid, std::vector<stl::formula> parts) {
  using F = stl::nodes::eventually<stl::formula>;
  using G = stl::nodes::always<stl::formula>;
  std::vector<stl::formula> kept;
  for (auto& f : parts)
    if (std::find(kept.begin(), kept.end(), f) == kept.end()) kept.push_back(std::move(f));
  auto ev = [](const stl::formula& f) { return std::get_if<F>(&f.node().value); };
  // Windows trimmed against the avoidances, repeated while one moves (a handful of passes).
  for (int pass = 0; pass < 4; ++pass) {
    bool moved = false;
    for (auto& f : kept) {
      const F* e = ev(f);
      if (!e || !encode::temporal_free(e->child)) continue;
      int a = e->window.a, b = e->window.b;
      std::optional<std::vector<char>> psi;
      for (const auto& g : kept) {
        const auto* al = std::get_if<G>(&g.node().value);
        if (!al || !encode::temporal_free(al->child)) continue;
        const int c = al->window.a, d = al->window.b;
        const bool cuts_start = c <= a && a <= d && d < b, cuts_end = c <= b && b <= d && a < c;
        if (!cuts_start && !cuts_end) continue;
        if (!psi) psi = grid.where(e->child);
        const std::vector<char> phi = grid.where(al->child);
        bool meet = false;
        for (std::size_t k = 0; k < phi.size() && !meet; ++k) meet = phi[k] && (*psi)[k];
        if (meet) continue;
        if (cuts_start) a = d + 1;
        if (cuts_end) b = c - 1;
      }
      if (a != e->window.a || b != e->window.b) {
        f = stl::eventually(e->child, a, b);
        moved = true;
      }
    }
    if (!moved) break;
  }
  return stl::conjunction(without_implied(std::move(kept)));
}

}  // namespace detail

/// The untils of `spec` (its normal form's parts) with deadlines (see the file comment);
/// `slack` stretches the grid's times (tune.reach_slack, or tune.wider_slack on the second
/// try), the grid has about tune.grid_cells cells. nullopt if there is nothing to do or the grid
/// cannot tell.
inline std::optional<stl::formula> until_deadlines(const scenario& s, const normal_form& spec,
                                                   const tuning& tune, double slack) {
  using until_node = stl::nodes::until<stl::formula, stl::formula>;
  const std::vector<stl::formula>& parts = spec.parts;
  std::vector<std::size_t> untils;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (const auto* u = std::get_if<until_node>(&parts[i].node().value)) {
      if (!encode::temporal_free(u->left) || !encode::temporal_free(u->right)) return std::nullopt;
      untils.push_back(i);
    }
  if (untils.empty() || !(s.max_speed > 0) || !(s.dt > 0)) return std::nullopt;
  const int N = s.steps();
  const auto shared = detail::shared_reach_grid(s.workspace, tune.grid_cells);
  const detail::reach_grid& grid = *shared;
  // The cells every whole-horizon temporal-free `always` allows.
  std::vector<char> free(static_cast<std::size_t>(grid.size()), 1);
  for (const auto& f : parts)
    if (const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&f.node().value))
      if (g->window.a == 0 && g->window.b >= N && encode::temporal_free(g->child)) {
        const auto ok = grid.where(g->child);
        for (std::size_t c = 0; c < free.size(); ++c) free[c] = free[c] && ok[c];
      }
  const std::size_t n = untils.size();
  std::vector<std::vector<char>> phi(n), psi(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& u = std::get<until_node>(parts[untils[i]].node().value);
    phi[i] = grid.where(u.left);
    psi[i] = grid.where(u.right);
  }
  // before[i][j]: i is met strictly before j (ψ_j never holds where φ_i does).
  std::vector<std::vector<char>> before(n, std::vector<char>(n, 0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      bool meet = false;
      for (std::size_t c = 0; c < free.size() && !meet; ++c) meet = phi[i][c] && psi[j][c];
      before[i][j] = !meet;
    }
  // Transitive closure (n is small), then a cycle means no order: leave it to the MILP.
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (before[i][k] && before[k][j]) before[i][j] = 1;
  for (std::size_t i = 0; i < n; ++i)
    if (before[i][i]) return std::nullopt;
  // Times in order of the number of predecessors (a topological order of the closure).
  std::vector<std::size_t> order(n);
  std::vector<int> preds(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = i;
    for (std::size_t j = 0; j < n; ++j) preds[i] += before[j][i];
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return preds[x] < preds[y]; });
  const double cell_seconds = grid.h / s.max_speed;
  std::vector<double> seconds(n, 0.0);
  std::vector<int> deadline(n, 0);
  for (std::size_t i : order) {
    std::vector<char> open = free;  // the untils not met before i keep their φ
    for (std::size_t j = 0; j < n; ++j)
      if (!before[j][i])
        for (std::size_t c = 0; c < open.size(); ++c) open[c] = open[c] && phi[j][c];
    double t = -1;
    auto leg = [&](const std::vector<int>& from, double t0) {
      const std::vector<int> d = grid.distances(from, open);
      int best = -1;
      for (std::size_t c = 0; c < d.size(); ++c)
        if (psi[i][c] && d[c] >= 0 && (best < 0 || d[c] < best)) best = d[c];
      return best < 0 ? -1.0 : t0 + best * cell_seconds;
    };
    bool first = true;
    for (std::size_t p = 0; p < n; ++p) {
      if (!before[p][i]) continue;
      std::vector<int> from;
      for (int c = 0; c < grid.size(); ++c)
        if (psi[p][static_cast<std::size_t>(c)]) from.push_back(c);
      const double tp = leg(from, seconds[p]);
      if (tp < 0) return std::nullopt;
      t = first ? tp : std::max(t, tp);
      first = false;
    }
    if (first) t = leg({grid.cell_of(s.start)}, 0.0);
    if (t < 0) return std::nullopt;
    seconds[i] = t;
    const auto& u = std::get<until_node>(parts[untils[i]].node().value);
    const int steps = static_cast<int>(std::ceil(slack * t / s.dt)) + 2;
    deadline[i] = std::clamp(steps, u.window.a, u.window.b);
  }
  // Goals are not reached before the grid's earliest time: from the start with every until's
  // φ kept, or from where an until is met, at its time. Windows start there (a lower bound,
  // 0.85 of it against the grid's coarseness), so the eventually has fewer steps to choose.
  std::vector<char> closed = free;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t c = 0; c < closed.size(); ++c) closed[c] = closed[c] && phi[j][c];
  const std::vector<int> from_start = grid.distances({grid.cell_of(s.start)}, closed);
  std::vector<std::vector<int>> from_until(n);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<int> cells;
    for (int c = 0; c < grid.size(); ++c)
      if (psi[j][static_cast<std::size_t>(c)]) cells.push_back(c);
    from_until[j] = grid.distances(cells, free);
  }
  auto earliest_step = [&](const stl::formula& goal) {
    const std::vector<char> g = grid.where(goal);
    double t = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < g.size(); ++c) {
      if (!g[c]) continue;
      if (from_start[c] >= 0) t = std::min(t, from_start[c] * cell_seconds);
      for (std::size_t j = 0; j < n; ++j)
        if (from_until[j][c] >= 0) t = std::min(t, seconds[j] + from_until[j][c] * cell_seconds);
    }
    return std::isfinite(t) ? static_cast<int>(std::floor(0.85 * t / s.dt)) : 0;
  };
  auto later_start = [&](const stl::formula& f) {
    const auto* e = std::get_if<stl::nodes::eventually<stl::formula>>(&f.node().value);
    if (!e || !encode::temporal_free(e->child)) return f;
    const int a = std::max(e->window.a, earliest_step(e->child));
    return a > e->window.a && a <= e->window.b ? stl::eventually(e->child, a, e->window.b) : f;
  };
  std::vector<stl::formula> out;
  for (std::size_t i = 0, next = 0; i < parts.size(); ++i) {
    if (next < n && untils[next] == i) {
      const auto& u = std::get<until_node>(parts[i].node().value);
      out.push_back(stl::always(u.left, 0, deadline[next]));
      out.push_back(later_start(stl::eventually(u.right, u.window.a, deadline[next])));
      ++next;
    } else {
      out.push_back(later_start(parts[i]));
    }
  }
  return detail::into_legs(grid, std::move(out));
}

/// The same for a formula, at the default tuning's grid; `slack` as above.
inline std::optional<stl::formula> until_deadlines(const scenario& s, const stl::formula& spec,
                                                   double slack = tuning{}.reach_slack) {
  return until_deadlines(s, normal_form(spec), tuning{}, slack);
}

}  // namespace vernacopter::plan
