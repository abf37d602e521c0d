#pragma once
/// \file
/// The lazy search of the planner's step 2 (planner.hpp): rounds of relaxations over a
/// lazy_split (lazy.hpp), first for any plan, then for cheaper ones; the repair that makes a
/// sample-safe path segment-safe; the local search near the best plan; and `complete`, which
/// turns a path into a point of the full model.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "../milp/solve.hpp"
#include "../mission/scenario.hpp"
#include "../model/double_integrator.hpp"
#include "lazy.hpp"
#include "problem.hpp"
#include "result.hpp"

namespace vernacopter::plan::detail {

/// A point of `p`'s model whose positions are those of `states` (a path that satisfies the
/// model's constraints), the other columns found by the solver; nullopt if none is found.
inline std::optional<std::vector<double>> complete(const problem& p, const Eigen::MatrixXd& states,
                                                   milp::options mo) {
  milp::model c = p.model;
  for (std::size_t k = 0; k < p.vars.state.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) {
      auto& v = c.var(p.vars.state[k][i]);
      v.lower = v.upper = states(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
    }
  mo.feasibility_only = true;
  milp::result r = milp::solve(c, mo);
  if (!r.has_solution()) return std::nullopt;
  return std::move(r.x);
}

/// Where a lazy search cut short by a stalled round stood (lazy_context::resume): its
/// enforced steps and phase, from which a later call goes on where it stopped.
struct lazy_resume {
  bool pending = false;  ///< a search stopped here, to be resumed
  bool capped = true;    ///< this search's rounds may be cut short (stall_limit)
  lazy_split split;
  bool samples_only = false;
};

/// What a lazy search needs from solve(): the scenario, options, the MILP options, the clock
/// and the statistics to add to.
struct lazy_context {
  const scenario& s;
  const options& o;
  const milp::options& mo;
  std::function<double()> remaining, elapsed;
  solver_stats& stats;
  /// True once the best plan has stopped improving (options::stop_when_stale): the rounds
  /// that improve it stop there. Null: never.
  std::function<bool()> stale = nullptr;
  bool is_stale() const { return stale && stale(); }
  /// Non-null for a first-plan route (planner.hpp): with resume->capped, a round of the
  /// any-plan phase that runs past stall_limit (tuning.hpp: stall_rounds times the longest
  /// round before it, at least stall_seconds) has stalled; the search stops there and leaves
  /// its place in *resume, so the other routes are tried before this one goes on. The first
  /// round is never cut: nothing before it says how long a round takes (a wall-clock floor
  /// alone cut the choice route's first round at a load of 12, for nothing).
  lazy_resume* resume = nullptr;
  double stall_limit(double longest_round) const {
    if (!resume || !resume->capped || !(longest_round > 0)) return milp::inf;
    return std::max(o.tuning.stall_seconds, o.tuning.stall_rounds * longest_round);
  }
  std::ostream& log() const { return o.log ? *o.log : std::clog; }
  /// The MILP options for the inner solves: no progress callback, no solver log.
  milp::options quiet() const {
    milp::options q = mo;
    q.on_progress = nullptr;
    q.verbosity = 0;
    return q;
  }
  /// Adds a solve's work to the statistics.
  void count(const milp::result& r) const {
    stats.nodes += r.nodes;
    stats.lp_iterations += r.lp_iterations;
  }
};

/// The repair of a path whose samples pass every lazy conjunct (lazy.hpp): commit the safe
/// segments, solve the small MILP around the unsafe ones (first with the path fixed outside
/// them, then free), widen the free neighbourhood (doubling it, three tries) when that fails.
/// Feasibility only: cheaper plans are the local search's (improve_near). `round` is the result
/// that gave `path`. On success `split` has the repair's enforced steps (and no commitments) and
/// the repaired path with its round's result is returned; it violates nothing with segment safety.
/// On failure `split` is as it was.
inline std::optional<std::pair<Eigen::MatrixXd, milp::result>> repair(const lazy_context& c,
                                                                      lazy_split& split,
                                                                      const Eigen::MatrixXd& path,
                                                                      const milp::result& round,
                                                                      double pass) {
  options o = c.o;
  o.segment_safety = true;
  milp::options mo = c.quiet();
  mo.feasibility_only = true;
  // First the neighbourhoods alone: the path's positions fixed elsewhere (as complete() fixes
  // them), so that the MILP keeps their choices only, not every goal's witness and the whole
  // path's dynamics (nested_stay of benchmarks/specs: 0.35 s of its 0.5); a cut corner is
  // mostly mended by moving the samples near it. Then the whole path, wider and wider.
  for (int attempt = 0, spread = std::max(1, o.lazy_spread); attempt < 4; ++attempt) {
    const bool local = attempt == 0;
    if (attempt > 1) spread *= 2;
    lazy_split trial = split;
    const int unsafe = commit_segments(trial, path, pass, spread);
    if (unsafe == 0) return std::pair{path, round};  // already segment-safe
    if (c.remaining() <= 0) break;
    ++c.stats.lazy_rounds;
    problem q = build_problem(c.s, relaxed_spec(trial), o);
    if (local) {
      std::vector<char> open(static_cast<std::size_t>(path.cols()), 0);
      for (const auto& l : trial.lazy)
        for (int i = 0; i < static_cast<int>(l.enforced.size()); ++i)
          if (l.enforced[static_cast<std::size_t>(i)] && !l.held(i) && l.window.a + i < path.cols())
            open[static_cast<std::size_t>(l.window.a + i)] = 1;
      for (std::size_t k = 0; k < q.vars.state.size() && k < open.size(); ++k)
        if (!open[k])
          for (std::size_t i = 0; i < 3; ++i) {
            auto& v = q.model.var(q.vars.state[k][i]);
            v.lower = v.upper = path(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
          }
    }
    mo.time_limit = c.remaining();
    const milp::result rr = milp::solve(q.model, mo);
    c.count(rr);
    std::optional<Eigen::MatrixXd> st;
    if (rr.has_solution()) st = model::states(q.vars, rr.x);
    clear_commitments(trial);
    const bool ok = st && enforce_violations(trial, *st, pass, true, 0) == 0;
    if (o.verbosity > 0)
      c.log() << (local ? "local repair round " : "repair round ") << c.stats.lazy_rounds << ": "
              << unsafe << " unsafe segments, " << q.model.num_integer() << " binaries within "
              << spread << " steps" << (local ? ", the path fixed elsewhere, " : ", ")
              << (ok ? "repaired, L1 " + std::to_string(rr.objective)
                     : std::string(milp::to_string(rr.status)))
              << ", " << c.elapsed() << " s\n";
    if (ok) {
      split = std::move(trial);
      return std::pair{std::move(*st), rr};
    }
    if (!local && rr.status != milp::status::infeasible) break;  // out of time or trouble
  }
  return std::nullopt;
}

/// A lazy search's answer: the best path that violates nothing (none: no columns), its L1
/// cost, the best bound of the relaxations (valid for the whole spec of the split), and the
/// result of a round without a solution in the any-plan phase (an infeasible round proves
/// the spec infeasible).
struct lazy_outcome {
  Eigen::MatrixXd best_states;
  double best_cost = milp::inf;
  double lower = -milp::inf;
  std::optional<milp::result> terminal;
};

/// Local search around the best plan (lazy.hpp's commit_segments): every segment keeps the
/// side of each box it is on, except near a box (margin below `near`), where the path may
/// change sides. Each such MILP's answer is a plan of the spec; solved again around each
/// improvement, with a wider `near` once there is none, until `reserve` seconds are left.
inline void improve_near(const lazy_context& c, const lazy_split& split, lazy_outcome& out,
                         double pass, double reserve) {
  milp::options mo = c.quiet();
  mo.feasibility_only = false;
  lazy_split unchecked = split;  // every step of every conjunct is checked against it
  for (auto& l : unchecked.lazy) std::fill(l.enforced.begin(), l.enforced.end(), false);
  for (double near : {0.3, 0.6, 1.2}) {  // metres
    for (;;) {
      if (c.remaining() <= reserve || c.is_stale()) return;
      lazy_split trial = split;
      const int loose = commit_segments(trial, out.best_states, pass, 1, near);
      if (loose == 0) break;
      ++c.stats.lazy_rounds;
      problem q = build_problem(c.s, relaxed_spec(trial), c.o);
      mo.time_limit = c.remaining() - reserve;
      if (auto x0 = complete(q, out.best_states, mo)) q.model.set_initial_solution(*x0);
      // A round that cannot prove its neighbourhood's optimum soon still hands on its best.
      mo.time_limit = std::min(c.remaining() - reserve, std::max(0.5, 0.2 * c.remaining()));
      const milp::result rr = milp::solve(q.model, mo);
      c.count(rr);
      if (!rr.has_solution()) return;
      const Eigen::MatrixXd st = model::states(q.vars, rr.x);
      lazy_split check = unchecked;
      const bool ok = enforce_violations(check, st, pass, c.o.segment_safety, 0) == 0;
      const bool better = ok && rr.objective < out.best_cost - 1e-6 * std::max(1.0, out.best_cost);
      if (c.o.verbosity > 0)
        c.log() << "local round " << c.stats.lazy_rounds << ": free within " << near
                << " m of a box, " << q.model.num_integer() << " binaries, L1 " << rr.objective
                << (better ? " (better)" : "") << ", " << c.elapsed() << " s\n";
      if (!better) break;
      out.best_states = st;
      out.best_cost = rr.objective;
      c.stats.last_improvement_seconds = c.elapsed();
    }
  }
}

/// The lazy rounds (see the file comment and lazy.hpp) over `split`, from `incumbent` (a plan
/// of the split's spec, its bound ignored) if given. With segment safety the rounds check samples
/// only and their paths are repaired, until a repair fails; then they check segments too.
inline lazy_outcome lazy_search(const lazy_context& c, lazy_split split,
                                const lazy_outcome* incumbent, bool first_only) {
  const options& o = c.o;
  lazy_outcome out;
  options lo = o;
  // Phase A: sample-safe relaxations, then repairs of the lazy conjuncts' segments. Without
  // lazy conjuncts nothing would repair the rest's segments: segment-safe from the start.
  bool samples_only = o.segment_safety && !split.lazy.empty();
  lo.segment_safety = !samples_only;
  const double pass = asked_margin(o) - 1e-6;
  milp::options mlo = c.quiet();
  bool improving = false;  // phase: false = any plan, true = cheaper plans
  auto accept = [&](const Eigen::MatrixXd& st, double cost) {
    if (cost >= out.best_cost) return;
    out.best_states = st;
    out.best_cost = cost;
    if (!std::isfinite(c.stats.first_plan_seconds)) c.stats.first_plan_seconds = c.elapsed();
    c.stats.last_improvement_seconds = c.elapsed();
  };
  if (incumbent) {
    out.best_states = incumbent->best_states;
    out.best_cost = incumbent->best_cost;
    improving = true;
  }
  if (c.resume && c.resume->pending) {  // on from where a stalled round stopped the search
    split = std::move(c.resume->split);
    samples_only = c.resume->samples_only;
    lo.segment_safety = !samples_only;
    c.resume->pending = false;
  }
  double longest_round = 0;  // of the any-plan phase, for the stall limit
  bool searched_near = false;
  for (;;) {
    if (c.remaining() <= 0) {  // a round's model takes seconds to build on large specs
      if (!improving) {
        out.terminal.emplace();
        out.terminal->status = milp::status::limit;
      }
      break;
    }
    if (improving && c.is_stale()) break;
    if (improving && !searched_near && !first_only) {
      // Cheaper plans near the first one, then rounds that may find others and tighten the bound.
      searched_near = true;
      improve_near(c, split, out, pass, 0.4 * c.remaining());
    }
    ++c.stats.lazy_rounds;
    problem q = build_problem(c.s, relaxed_spec(split), lo);
    mlo.feasibility_only = !improving;
    mlo.time_limit = c.remaining();
    if (improving) {
      // The best path so far, completed on this round's model, as its incumbent.
      if (auto x0 = complete(q, out.best_states, mlo)) q.model.set_initial_solution(*x0);
      // A sample-safe round leaves time to repair what it finds.
      mlo.time_limit = samples_only ? 0.6 * c.remaining() : c.remaining();
    }
    const double cap = improving ? milp::inf : c.stall_limit(longest_round);
    const bool capped = cap < mlo.time_limit;
    if (capped) mlo.time_limit = cap;
    const double round_start = c.elapsed();
    const milp::result rr = milp::solve(q.model, mlo);
    c.count(rr);
    longest_round = std::max(longest_round, c.elapsed() - round_start);
    if (std::isfinite(rr.bound)) out.lower = std::max(out.lower, rr.bound);
    if (!rr.has_solution()) {
      if (capped && rr.status == milp::status::limit) {  // stalled: resumed later, uncapped
        if (o.verbosity > 0)
          c.log() << "lazy round " << c.stats.lazy_rounds << ": stalled (no plan in " << cap
                  << " s), the next route first, " << c.elapsed() << " s\n";
        *c.resume = {true, false, split, samples_only};
      }
      if (!improving) out.terminal = rr;
      break;  // improving: out of time, keep the best path
    }
    const Eigen::MatrixXd st = model::states(q.vars, rr.x);
    const int added = enforce_violations(split, st, pass, lo.segment_safety, o.lazy_spread);
    if (o.verbosity > 0)
      c.log() << "lazy round " << c.stats.lazy_rounds << (improving ? " (improve): " : ": ")
              << q.model.num_integer() << " binaries, L1 " << rr.objective << ", "
              << (added ? std::to_string(added) + " steps added" : std::string("no violation"))
              << (lo.segment_safety ? "" : " (samples only)") << ", " << c.elapsed() << " s\n";
    if (added > 0) continue;
    const bool round_optimal = rr.status == milp::status::optimal;
    if (samples_only) {
      // The samples are safe; make the segments safe near where they are not.
      if (auto fixed = repair(c, split, st, rr, pass))
        accept(fixed->first, fixed->second.objective);
      // A segment-safe plan, a search of the cheaper ones that tightens the bound. Without
      // a plan (no repair worked) the segment-safe rounds look for one.
      if (improving || out.best_states.cols() == 0) {
        samples_only = false;
        lo.segment_safety = true;
        if (improving && !round_optimal) break;  // out of time
        continue;
      }
    } else {
      // No violation: this path is a plan. Optimal for the round's relaxation means
      // optimal for the full problem too.
      accept(st, rr.objective);
      if (improving) break;  // optimal, or out of time
    }
    if (first_only || c.remaining() <= 0) break;
    improving = true;
  }
  return out;
}

}  // namespace vernacopter::plan::detail
