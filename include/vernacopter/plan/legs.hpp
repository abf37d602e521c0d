#pragma once
/// \file
/// A first plan from legs: a spec that is a conjunction of goals `F[a,b] ψ` and guards
/// `G[c,d] φ` (ψ, φ temporal-free: what until_deadlines.hpp makes of "X, then Y, then Z") is
/// planned one goal at a time, in order of the goals' windows' ends. The way to a goal is the
/// grid's (reach_grid.hpp: a shortest way through the cells the guards that
/// hold until the goal's deadline allow); every ten or so steps of it a small box around a
/// cell is a waypoint, reached at the earliest step from the grid's time on that works (a
/// column bound: no choice), then the goal likewise, or anywhere in its window. Each leg
/// starts where the last one ended (position, velocity, step t0), keeps the guards that
/// overlap it, shifted by t0, and looks one step past its end (that sample follows from the
/// velocity there); a last leg keeps the guards to the end. Each leg is a small reach-avoid
/// problem for the lazy search (lazy_search.hpp), fast where the whole model, with a choice
/// of witness for every goal and of side for every box at every step, is not.
///
/// The legs' paths joined are a path of the double integrator from the scenario's start that
/// meets every goal at its witness and every guard at every sample and segment, so it is a
/// plan of the spec; the planner completes it to a point of the full model as it does with
/// the lazy search's plans, and the MILP then improves it. A leg without a plan ends the
/// attempt (nullopt): that proves nothing, the order, the way and the times being choices.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "../mission/scenario.hpp"
#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/nnf.hpp"
#include "../stl/robustness.hpp"
#include "lazy.hpp"
#include "lazy_search.hpp"
#include "normal_form.hpp"
#include "problem.hpp"
#include "reach_grid.hpp"

namespace vernacopter::plan::detail {

/// Σ_k Σ_i |a_k,i| of a path's states (the L1 cost the MILP minimises).
inline double l1_effort(const Eigen::MatrixXd& states, double dt) {
  double sum = 0;
  for (Eigen::Index k = 0; k + 1 < states.cols(); ++k)
    sum += ((states.col(k + 1).tail(3) - states.col(k).tail(3)) / dt).cwiseAbs().sum();
  return sum;
}

/// The plan from legs (see the file comment), or nullopt.
/// `untils`: the (left, right) sides of the original spec's untils (NNF) whose guards
/// `G[0,d] left` (until_deadlines.hpp) hold only until their goal `F[.,d] right` is met: once
/// it is, at j, the until holds with witness j and the guard ends there.
inline std::optional<lazy_outcome> legs_first_plan(
    const lazy_context& c, const normal_form& spec,
    const std::vector<std::pair<stl::formula, stl::formula>>& untils = {}) {
  using F = stl::nodes::eventually<stl::formula>;
  using G = stl::nodes::always<stl::formula>;
  const scenario& s = c.s;
  const int N = s.steps();
  std::vector<const F*> goals;
  std::vector<const G*> guards;
  for (const auto& f : spec.parts) {
    if (const auto* e = std::get_if<F>(&f.node().value); e && encode::temporal_free(e->child))
      goals.push_back(e);
    else if (const auto* g = std::get_if<G>(&f.node().value); g && encode::temporal_free(g->child))
      guards.push_back(g);
    else
      return std::nullopt;
  }
  if (goals.size() < 2 || !(s.max_speed > 0)) return std::nullopt;
  std::stable_sort(goals.begin(), goals.end(),
                   [](const F* x, const F* y) { return x->window.b < y->window.b; });
  // Each guard's last step, and the goal whose witness ends it (−1: none).
  std::vector<int> guard_end(guards.size()), ended_by(guards.size(), -1);
  for (std::size_t i = 0; i < guards.size(); ++i) {
    guard_end[i] = guards[i]->window.b;
    for (const auto& [left, right] : untils)
      if (guards[i]->window.a == 0 && guards[i]->child == left)
        for (std::size_t k = 0; k < goals.size(); ++k)
          if (goals[k]->child == right && goals[k]->window.b == guards[i]->window.b)
            ended_by[i] = static_cast<int>(k);
  }
  const auto shared = shared_reach_grid(s.workspace, c.o.tuning.grid_cells);
  const reach_grid& grid = *shared;
  std::vector<char> free(static_cast<std::size_t>(grid.size()), 1);
  for (const G* g : guards)
    if (g->window.a == 0 && g->window.b >= N) {
      const auto ok = grid.where(g->child);
      for (std::size_t k = 0; k < free.size(); ++k) free[k] = free[k] && ok[k];
    }
  Eigen::MatrixXd path(6, N + 1);
  path.col(0) << s.start[0], s.start[1], s.start[2], s.start_velocity[0], s.start_velocity[1],
      s.start_velocity[2];
  int t0 = 0;
  // Solves the leg [t0, t1] with the target (if any) in [lo, t1]; appends it up to the witness.
  auto leg = [&](const stl::formula* target, int lo, int t1) -> bool {
    scenario sub = s;
    sub.start = {path(0, t0), path(1, t0), path(2, t0)};
    sub.start_velocity = {path(3, t0), path(4, t0), path(5, t0)};
    // One step past t1: the velocity at the witness decides the next sample, which the next
    // leg cannot move, so this leg checks it.
    const int h = std::min(N, t1 + 1);
    sub.horizon_seconds = (h - t0) * s.dt;
    std::vector<stl::formula> legspec;
    for (std::size_t i = 0; i < guards.size(); ++i) {
      const G* g = guards[i];
      // The leg's first sample is the last one's end, checked there (to the lazy search's
      // tolerance: asked again, with its columns fixed, it may fail by that much).
      const int a = std::max(g->window.a, t0 > 0 ? t0 + 1 : 0), b = std::min(guard_end[i], h);
      if (a <= b) legspec.push_back(stl::always(g->child, a - t0, b - t0));
    }
    if (target && lo == t1)
      legspec.push_back(stl::always(*target, t1 - t0, t1 - t0));  // column bounds: no choice
    else if (target)
      legspec.push_back(stl::eventually(*target, lo - t0, t1 - t0));
    solver_stats scratch;  // a leg's plan is no plan of the spec: its times stay out of stats
    const lazy_context lc{sub, c.o, c.mo, c.remaining, c.elapsed, scratch};
    const lazy_outcome out = lazy_search(lc, split_lazy(stl::conjunction(legspec)), nullptr, true);
    c.stats.lazy_rounds += scratch.lazy_rounds;
    c.stats.nodes += scratch.nodes;
    c.stats.lp_iterations += scratch.lp_iterations;
    if (c.o.verbosity > 0)
      c.log() << "leg " << t0 << " -> " << t1 << (target ? "" : " (to the end)") << ": "
              << (out.best_states.cols() == h - t0 + 1 ? "planned" : "no plan") << "\n";
    if (out.best_states.cols() != h - t0 + 1) return false;
    int end = t1 - t0;
    if (target)
      for (int j = lo - t0; j <= t1 - t0; ++j)
        if (stl::robustness(*target, out.best_states, j) >= asked_margin(c.o) - 1e-9) {
          end = j;
          break;
        }
    path.middleCols(t0, end + 1) = out.best_states.leftCols(end + 1);
    t0 += end;
    return true;
  };
  // Steps for `cells` grid moves: the reach time stretched by `slack`, plus `extra` steps.
  auto steps_for = [&](int cells, double slack, int extra = 2) {
    return static_cast<int>(std::ceil(slack * cells * grid.h / s.max_speed / s.dt)) + extra;
  };
  // Grid cells per intermediate waypoint: about ten steps of flight.
  const int stride = std::max(2, static_cast<int>(std::lround(10 * s.dt * s.max_speed / grid.h)));
  for (std::size_t gi = 0; gi < goals.size(); ++gi) {
    const F* goal = goals[gi];
    if (gi > 0)  // the last goal's witness is t0: the guards it ended stop there
      for (std::size_t i = 0; i < guards.size(); ++i)
        if (ended_by[i] == static_cast<int>(gi) - 1) guard_end[i] = std::min(guard_end[i], t0);
    if (c.remaining() <= 0) return std::nullopt;
    const int lo = std::max(goal->window.a, t0);
    if (lo > goal->window.b) return std::nullopt;
    if (lo == t0 && stl::robustness(goal->child, path, t0) >= asked_margin(c.o))
      continue;  // met here
    // The grid's way from here to the goal, through the guards that hold from now on. If
    // there is none, through those that hold until the goal's deadline: one that ends sooner
    // (the door's kept until step 30, the key met at 29, the chest behind the door) is waited
    // out, the legs keeping it to its end.
    const std::array<double, 3> here{path(0, t0), path(1, t0), path(2, t0)};
    const std::vector<char> target = grid.where(goal->child);
    std::vector<int> d;
    int best = -1;
    for (const int until : {std::min(goal->window.b, t0 + 1), goal->window.b}) {
      std::vector<char> open = free;
      for (std::size_t i = 0; i < guards.size(); ++i)
        if (guards[i]->window.a <= t0 && guard_end[i] >= until) {
          const auto ok = grid.where(guards[i]->child);
          for (std::size_t k = 0; k < open.size(); ++k) open[k] = open[k] && ok[k];
        }
      d = grid.distances({grid.cell_of(here)}, open);
      for (std::size_t k = 0; k < d.size(); ++k)
        if (target[k] && d[k] >= 0 && (best < 0 || d[k] < d[static_cast<std::size_t>(best)]))
          best = static_cast<int>(k);
      if (best >= 0 || until == goal->window.b) break;
    }
    if (best < 0) return std::nullopt;
    // Waypoints: every stride-th cell of the way back from the goal (a detour round a wall
    // becomes short, nearly straight legs, each a round or two of the lazy search).
    const std::vector<int> way = grid.way_back(d, best);
    int done = 0;
    std::vector<int> starts{t0};  // where the goal's legs began: its start, then each waypoint
    for (int w = stride; w + stride / 2 < static_cast<int>(way.size()); w += stride) {
      const auto p = grid.centre(way[static_cast<std::size_t>(w) - 1]);  // d = w
      const double r = grid.h;
      const stl::formula near =
          stl::inside(stl::box{p(0) - r, p(0) + r, p(1) - r, p(1) + r, p(2) - r, p(2) + r}, 0.0);
      // Reached at one step (bounds, no choice), a little later than the grid says.
      const int t1 = std::min(N, t0 + steps_for(w - done, 1.0, 0));
      const int later = std::min(N, t1 + 1 + (t1 - t0) / 4);  // round a corner, say
      // The earliest arrival that works, step by step (bounds only: an infeasible leg is
      // quick to prove so).
      bool reached = false;
      for (int t = t1; t <= std::min(later, goal->window.b) && !reached; ++t)
        reached = leg(&near, t, t);
      if (!reached) break;  // straight to the goal then
      done = w;
      starts.push_back(t0);
    }
    const int rest = std::max(1, d[static_cast<std::size_t>(best)] - done);
    const int from = std::max(goal->window.a, t0);
    // At the grid's time (bounds, no choice), else anywhere in a wider window, else in the
    // goal's own.
    const int exact = std::max(from, t0 + steps_for(rest, 1.0, 1));
    const int t1 =
        std::min(goal->window.b, std::max(from, t0 + steps_for(rest, c.o.tuning.reach_slack)));
    bool reached = false;
    for (int t = exact; t <= std::min(exact + 3, goal->window.b) && t > t0 && !reached; ++t)
      reached = leg(&goal->child, t, t);
    if (reached) continue;
    if (t1 > t0 && (leg(&goal->child, from, t1) ||
                    (t1 < goal->window.b && leg(&goal->child, from, goal->window.b))))
      continue;
    // Each waypoint is reached a step or so after the grid's time: on a tight deadline they
    // add up to too late. Back to the waypoint before, straight to the goal in its window from
    // there, down to the goal's own start (the key at step 29 of 30 in the treasure hunt).
    starts.pop_back();
    for (reached = false; !reached && !starts.empty(); starts.pop_back()) {
      t0 = starts.back();
      const int start = std::max(goal->window.a, t0);
      reached = start <= goal->window.b && leg(&goal->child, start, goal->window.b);
    }
    if (!reached) return std::nullopt;
  }
  for (std::size_t i = 0; i < guards.size(); ++i)
    if (ended_by[i] == static_cast<int>(goals.size()) - 1)
      guard_end[i] = std::min(guard_end[i], t0);
  if (t0 < N && !leg(nullptr, N, N)) return std::nullopt;
  lazy_outcome out;
  out.best_states = std::move(path);
  out.best_cost = l1_effort(out.best_states, s.dt);
  return out;
}

/// The same for a formula.
inline std::optional<lazy_outcome> legs_first_plan(
    const lazy_context& c, const stl::formula& spec,
    const std::vector<std::pair<stl::formula, stl::formula>>& untils = {}) {
  return legs_first_plan(c, normal_form(spec), untils);
}

}  // namespace vernacopter::plan::detail
