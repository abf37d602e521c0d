#pragma once
/// \file
/// The planner: a scenario and an STL specification in, a verified trajectory out.
///
///     plan::result r = plan::solve(scenario, spec, {});
///     if (r.status == plan::status::satisfied) use(r.path());
///
/// Steps:
///  1. build the MILP (problem.hpp): the scenario's double integrator, the big-M encoding of
///     ρ(spec, 0) ≥ margin, the L1 effort cost (minus robustness_weight · r if asked);
///  2. solve it with the bundled solver (milp::solve) within options::time_limit. With
///     options::lazy_avoidance (the default) the `G[a,b] outside(box)`-like conjuncts are
///     enforced lazily (lazy.hpp): rounds of relaxations, first for any plan, then for the
///     cheapest, each adding the steps where the path violates a conjunct, until a round's path
///     violates nothing; that path is then completed to a point of the full model. With segment
///     safety the rounds first check samples only and repair the segments of their path
///     afterwards. An infeasible round proves infeasibility; an optimal round that violates
///     nothing is the full optimum. A top-level `φ U[a,b] ψ` gets its first plan from the
///     stronger `G[0,b] φ ∧ F[a,b] ψ` (lazy when φ is an avoidance); the rounds of the spec
///     itself then improve it. Without lazy conjuncts (or if completion fails) the full model
///     is solved, from the first plan if there is one;
///  3. polish: the binaries fixed at their values (lo = hi), the objective replaced by
///     Σ_k ‖a_k‖² (the paper's cost), solved by the QP (milp::solve_qp) — every constraint is
///     kept, so the plan's logic does not change, only its smoothness; if the polish fails or
///     its path does not verify, the MILP path is kept;
///  4. verify independently: ρ(spec, 0) on the returned 6 × (N+1) state trace by the
///     robustness evaluator (stl/robustness.hpp). A plan is `satisfied` only if that ρ ≥ 0,
///     exactly, with no tolerance: the margin of step 1 absorbs the solvers' tolerances. A
///     solver answer that fails this is reported as `unverified`, never as satisfied.
///  5. on infeasibility, diagnose (diagnose.hpp): which conjuncts conflict, which window end
///     would do.

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "../milp/qp.hpp"
#include "../milp/solve.hpp"
#include "../model/double_integrator.hpp"
#include "../stl/measure.hpp"
#include "../stl/robustness.hpp"
#include "diagnose.hpp"
#include "lazy.hpp"
#include "path.hpp"
#include "problem.hpp"
#include "scenario.hpp"

namespace vernacopter::plan {

/// satisfied: a plan whose independently evaluated robustness is ≥ 0. infeasible: the solver
/// proved that no plan exists (see result::diagnosis). limit: the time limit passed before any
/// plan was found. invalid_spec: the specification does not fit the scenario (its horizon is
/// longer than the plan, say). unverified: the solver returned a plan that fails the
/// independent check (a numerical failure; the plan is still in the result for inspection).
/// error: the solver failed (result::message says how).
enum class status { satisfied, infeasible, limit, invalid_spec, unverified, error };

constexpr std::string_view to_string(status s) {
  switch (s) {
    case status::satisfied:
      return "satisfied";
    case status::infeasible:
      return "infeasible";
    case status::limit:
      return "limit";
    case status::invalid_spec:
      return "invalid_spec";
    case status::unverified:
      return "unverified";
    case status::error:
      return "error";
  }
  return "error";
}

/// Figures of one planning run.
struct solver_stats {
  int rows = 0;
  int columns = 0;
  int binaries = 0;  ///< integer columns of the model (all from the encoding)
  std::size_t nonzeros = 0;
  double largest_big_m = 0;  ///< the largest M of the encoding
  long nodes = 0;            ///< branch-and-bound nodes
  long lp_iterations = 0;
  milp::status milp_status = milp::status::error;
  double milp_seconds = 0;
  double first_plan_seconds = std::numeric_limits<double>::quiet_NaN();
  double gap = std::numeric_limits<double>::infinity();  ///< of the L1 objective
  double milp_objective = std::numeric_limits<double>::quiet_NaN();
  double milp_bound = std::numeric_limits<double>::quiet_NaN();
  bool polished = false;  ///< the returned path is the QP polish's
  double polish_seconds = 0;
  int lazy_rounds = 0;  ///< relaxations solved by lazy avoidance (0 if not used)
  double seconds = 0;   ///< the whole solve() call, diagnosis included
};

struct result {
  plan::status status = status::error;
  std::string message;  ///< what went wrong, for every status but satisfied
  double dt = 0;
  int steps = 0;                  ///< N
  Eigen::MatrixXd states;         ///< 6 × (N+1): x y z vx vy vz per sample; empty if no plan
  Eigen::MatrixXd accelerations;  ///< 3 × N
  /// ρ(spec, 0) of `states` by the robustness evaluator; NaN without a plan.
  double robustness = std::numeric_limits<double>::quiet_NaN();
  double effort = std::numeric_limits<double>::quiet_NaN();          ///< Σ_k Σ_i |a_k,i|
  double quadratic_cost = std::numeric_limits<double>::quiet_NaN();  ///< Σ_k ‖a_k‖²
  solver_stats stats;
  std::optional<plan::diagnosis> diagnosis;  ///< for status infeasible, if asked

  bool has_plan() const { return states.cols() > 0; }
  auto positions() const { return states.topRows(3); }
  auto velocities() const { return states.bottomRows(3); }
  /// The plan as timed waypoints (sample k at k·dt).
  plan::path path() const { return path_from_states(states, dt); }
};

namespace detail {

struct candidate {
  Eigen::MatrixXd states, accel;
  double rho = -std::numeric_limits<double>::infinity();
};

inline candidate evaluate(const problem& p, const stl::formula& spec, std::span<const double> x) {
  // Solvers meet column bounds only to their tolerance (x = -3.5 - 9e-16 under x >= -3.5);
  // clamped, a bound-like conjunct (problem.hpp) that holds with zero margin verifies exactly.
  std::vector<double> y(x.begin(), x.end());
  for (int j = 0; j < p.model.num_variables() && static_cast<std::size_t>(j) < y.size(); ++j)
    y[static_cast<std::size_t>(j)] =
        std::clamp(y[static_cast<std::size_t>(j)], p.model.var(j).lower, p.model.var(j).upper);
  candidate c;
  c.states = model::states(p.vars, y);
  c.accel = model::accelerations(p.vars, y);
  c.rho = stl::robustness(spec, c.states);
  if (std::isnan(c.rho)) c.rho = -std::numeric_limits<double>::infinity();
  return c;
}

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

/// What a lazy search needs from solve(): the scenario, options, the MILP options, the clock
/// and the statistics to add to.
struct lazy_context {
  const scenario& s;
  const options& o;
  const milp::options& mo;
  std::function<double()> remaining, elapsed;
  solver_stats& stats;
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
/// segments, solve the small MILP around the unsafe ones, widen the free neighbourhood
/// (doubling it, three tries) when that fails. Feasibility only: cheaper plans are the local
/// search's (improve_near). `round` is the result that gave `path`. On success `split` has the
/// repair's enforced steps (and no commitments) and the repaired path with its round's result
/// is returned; it violates nothing with segment safety. On failure `split` is as it was.
inline std::optional<std::pair<Eigen::MatrixXd, milp::result>> repair(const lazy_context& c,
                                                                      lazy_split& split,
                                                                      const Eigen::MatrixXd& path,
                                                                      const milp::result& round,
                                                                      double pass) {
  options o = c.o;
  o.segment_safety = true;
  milp::options mo = c.quiet();
  mo.feasibility_only = true;
  for (int attempt = 0, spread = std::max(1, o.lazy_spread); attempt < 3; ++attempt, spread *= 2) {
    lazy_split trial = split;
    const int unsafe = commit_segments(trial, path, pass, spread);
    if (unsafe == 0) return std::pair{path, round};  // already segment-safe
    if (c.remaining() <= 0) break;
    ++c.stats.lazy_rounds;
    problem q = build_problem(c.s, relaxed_spec(trial), o);
    mo.time_limit = c.remaining();
    const milp::result rr = milp::solve(q.model, mo);
    c.count(rr);
    std::optional<Eigen::MatrixXd> st;
    if (rr.has_solution()) st = model::states(q.vars, rr.x);
    clear_commitments(trial);
    const bool ok = st && enforce_violations(trial, *st, pass, true, 0) == 0;
    if (o.verbosity > 0)
      c.log() << "repair round " << c.stats.lazy_rounds << ": " << unsafe << " unsafe segments, "
              << q.model.num_integer() << " binaries within " << spread << " steps, "
              << (ok ? "repaired, L1 " + std::to_string(rr.objective)
                     : std::string(milp::to_string(rr.status)))
              << "\n";
    if (ok) {
      split = std::move(trial);
      return std::pair{std::move(*st), rr};
    }
    if (rr.status != milp::status::infeasible) break;  // out of time or trouble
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
      if (c.remaining() <= reserve) return;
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
  bool samples_only = o.segment_safety;  // phase A: sample-safe relaxations, then repairs
  lo.segment_safety = !samples_only;
  const double pass = o.margin - 1e-6;
  milp::options mlo = c.quiet();
  bool improving = false;  // phase: false = any plan, true = cheaper plans
  auto accept = [&](const Eigen::MatrixXd& st, double cost) {
    if (cost >= out.best_cost) return;
    out.best_states = st;
    out.best_cost = cost;
    if (!std::isfinite(c.stats.first_plan_seconds)) c.stats.first_plan_seconds = c.elapsed();
  };
  if (incumbent) {
    out.best_states = incumbent->best_states;
    out.best_cost = incumbent->best_cost;
    improving = true;
  }
  bool searched_near = false;
  for (;;) {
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
    const milp::result rr = milp::solve(q.model, mlo);
    c.count(rr);
    if (std::isfinite(rr.bound)) out.lower = std::max(out.lower, rr.bound);
    if (!rr.has_solution()) {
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

/// The polish model: binaries fixed at their rounded values, Σ‖a‖² as the objective; with a
/// robustness column, r may not fall (much) below what the MILP reached.
inline milp::model polish_model(const problem& p, std::span<const double> x) {
  milp::model q = p.model;
  for (int j = 0; j < q.num_variables(); ++j) {
    auto& v = q.var(j);
    if (v.type == milp::var_type::continuous) continue;
    const double val = std::round(x[static_cast<std::size_t>(j)]);
    v.lower = v.upper = val;
  }
  if (p.robustness_column >= 0) {
    auto& r = q.var(p.robustness_column);
    const double reached = x[static_cast<std::size_t>(p.robustness_column)];
    r.lower = std::max(r.lower, reached - 1e-3 * std::abs(reached) - 1e-6);
  }
  model::set_quadratic_acceleration_cost(q, p.vars);
  return q;
}

}  // namespace detail

inline result solve(const scenario& s, const stl::formula& spec, const options& o = {});

namespace detail {

/// Whether retry_without_margin has a margin left to drop.
inline bool bound_margin_left(const options& o) {
  return (o.bound_margin >= 0 ? o.bound_margin : o.margin) > 0 && o.robustness_weight == 0;
}
inline bool has_margin(const options& o) {
  return o.margin > 0 || bound_margin_left(o);
}

/// No plan keeps options::margin: the spec may still hold with robustness exactly 0 (the start
/// z = 0.5 under `G z >= 0.5`), and the margin must never turn that into "infeasible". Solves
/// again in the time left, first with margin 0 on the bound-like conjuncts only (met exactly:
/// the rest keeps its margin against solver tolerances), then (through the same function, one
/// level down) with margin 0 everywhere; says what is true.
inline result retry_without_margin(const scenario& s, const stl::formula& spec, const options& o,
                                   const result& first, double spent) {
  options o0 = o;
  if (bound_margin_left(o))
    o0.bound_margin = 0.0;
  else
    o0.margin = 0.0;
  o0.time_limit = std::max(0.5, o.time_limit - spent);
  o0.diagnose = false;  // below, with the full per-relaxation limit
  result r = plan::solve(s, spec, o0);
  if (r.status == status::infeasible && o.diagnose && !r.diagnosis) {
    // Infeasible with every margin dropped (the levels below ran first): diagnose at zero
    // margin, so no conjunct is blamed that only the margin ruled out.
    options od = o;
    od.margin = 0.0;
    od.bound_margin = 0.0;
    r.diagnosis = diagnose(s, spec, od);
    r.message += "\n" + r.diagnosis->text;
  }
  r.stats.seconds += spent;
  r.stats.lazy_rounds += first.stats.lazy_rounds;
  r.stats.nodes += first.stats.nodes;
  const std::string margin = std::to_string(o.margin);
  switch (r.status) {
    case status::satisfied:
      r.message = "satisfiable only with zero margin: no plan keeps robustness >= " + margin +
                  ", and this one meets the specification with robustness " +
                  std::to_string(r.robustness) + " (a predicate holds with equality)";
      break;
    case status::unverified:
      r.message = "satisfiable only with zero margin: no plan keeps robustness >= " + margin +
                  "; the plan found for margin 0 misses by " + std::to_string(-r.robustness) +
                  ", within the solver's tolerances";
      break;
    case status::limit:
      r.message = "no plan keeps robustness >= " + margin +
                  "; whether one with robustness exactly 0 exists was not decided within the "
                  "time limit";
      break;
    default:
      break;  // infeasible even at margin 0 (diagnosed there), or an error: as it says
  }
  return r;
}

}  // namespace detail

/// Plans `spec` in scenario `s` (see the file comment). Never throws for a specification that
/// does not fit (that is status invalid_spec); throws std::invalid_argument for bad options.
/// A spec that holds only with robustness 0 (none keeps options::margin) is retried with
/// margin 0 rather than reported infeasible; result::message then says so.
inline result solve(const scenario& s, const stl::formula& spec, const options& o) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto since = [](clock::time_point t) {
    return std::chrono::duration<double>(clock::now() - t).count();
  };
  result r;
  r.dt = s.dt;
  r.steps = s.steps();
  auto done = [&]() -> result& {
    r.stats.seconds = since(t0);
    return r;
  };

  const int h = stl::horizon(spec);
  if (h > r.steps) {
    r.status = status::invalid_spec;
    r.message = "the specification looks " + std::to_string(h) +
                " steps ahead but the plan has only " + std::to_string(r.steps) + " steps (" +
                std::to_string(s.horizon_seconds) + " s at dt = " + std::to_string(s.dt) + " s)";
    return done();
  }
  problem p;
  try {
    p = build_problem(s, spec, o);
  } catch (const std::invalid_argument& e) {
    r.status = status::invalid_spec;
    r.message = e.what();
    return done();
  }
  r.stats.rows = p.model.num_rows();
  r.stats.columns = p.model.num_variables();
  r.stats.binaries = p.model.num_integer();
  r.stats.nonzeros = p.model.num_nonzeros();
  r.stats.largest_big_m = p.encoding.largest_big_m;

  milp::options mo;
  mo.time_limit = o.time_limit;
  mo.relative_gap = o.relative_gap;
  mo.feasibility_only = o.first_plan_only;
  mo.verbosity = o.verbosity;
  mo.log = o.log;
  mo.on_progress = o.on_progress;
  auto remaining = [&] { return std::max(0.0, o.time_limit - since(t0)); };

  // Lazily generated avoidance constraints (lazy.hpp): rounds of relaxations, first solved
  // for any plan (the first plan), then for the cheapest one, until a round's path violates
  // nothing. The best such path is completed to a point of the full model. Without lazy
  // conjuncts, or if completion fails, the full model is solved directly.
  milp::result mr;
  bool solved = false;
  const bool lazy = o.lazy_avoidance && o.robustness_weight == 0;
  lazy_split split;
  if (lazy) split = split_lazy(spec);
  const detail::lazy_context ctx{s, o, mo, remaining, [&] { return since(t0); }, r.stats};
  std::optional<detail::lazy_outcome> first;
  if (lazy)
    if (auto strong = strengthen_untils(spec)) {
      // The untils' left sides held up to the window's end: a stronger spec with lazy
      // avoidance, whose plan is a first plan of this one (lazy.hpp).
      if (o.verbosity > 0) ctx.log() << "first plan with the untils strengthened\n";
      first = detail::lazy_search(ctx, split_lazy(*strong), nullptr, true);
      first->lower = -milp::inf;  // a bound of the stronger spec, not of this one
      first->terminal.reset();    // and its infeasibility proves nothing
      if (first->best_states.cols() == 0) first.reset();
    }
  if (!split.lazy.empty() && !(first && o.first_plan_only)) {
    detail::lazy_outcome out =
        detail::lazy_search(ctx, split, first ? &*first : nullptr, o.first_plan_only);
    if (out.terminal) {
      mr = *out.terminal;  // infeasible (a relaxation: so is the whole), limit or error
      solved = !first || mr.status == milp::status::infeasible;
    }
    if (out.best_states.cols() > 0) first = std::move(out);
  }
  if (!solved && first) {
    const detail::lazy_outcome& out = *first;
    r.stats.milp_bound = std::min(out.lower, out.best_cost);
    r.stats.gap =
        std::abs(out.best_cost - r.stats.milp_bound) / std::max(1e-9, std::abs(out.best_cost));
    milp::options mc = ctx.quiet();
    mc.feasibility_only = true;
    mc.time_limit = std::max(0.5, remaining());
    std::optional<std::vector<double>> x = detail::complete(p, out.best_states, mc);
    if (x && split.lazy.empty() && !o.first_plan_only && remaining() > 0) {
      p.model.set_initial_solution(*x);  // no lazy rounds to improve it: the full model will
    } else if (x) {
      mr.status = r.stats.gap <= o.relative_gap ? milp::status::optimal : milp::status::feasible;
      mr.x = std::move(*x);
      mr.objective = p.model.objective_value(mr.x);
      mr.gap = r.stats.gap;
      mr.bound = r.stats.milp_bound;
      solved = true;
    }
    // Otherwise (tolerances at a face, say) the full model is solved from scratch below.
  }
  if (!solved) {
    mo.time_limit = std::max(0.5, remaining());
    const double start = since(t0);
    mr = milp::solve(p.model, mo);
    if (!std::isfinite(r.stats.first_plan_seconds))
      r.stats.first_plan_seconds = start + mr.first_incumbent_seconds;
    r.stats.nodes += mr.nodes;
    r.stats.lp_iterations += mr.lp_iterations;
    r.stats.gap = mr.gap;
    r.stats.milp_bound = mr.bound;
  }
  r.stats.milp_status = mr.status;
  r.stats.milp_seconds = since(t0);
  r.stats.milp_objective = mr.objective;

  switch (mr.status) {
    case milp::status::infeasible:
      if (detail::has_margin(o)) return detail::retry_without_margin(s, spec, o, r, since(t0));
      r.status = status::infeasible;
      r.message = "no plan satisfies the specification";
      if (o.diagnose) {
        r.diagnosis = diagnose(s, spec, o);
        r.message += "\n" + r.diagnosis->text;
      }
      return done();
    case milp::status::limit:
      r.status = status::limit;
      r.message = "no plan found within the time limit of " + std::to_string(o.time_limit) + " s";
      return done();
    case milp::status::unbounded:
    case milp::status::error:
      r.status = status::error;
      r.message = "solver: " + std::string(milp::to_string(mr.status)) +
                  (mr.message.empty() ? "" : ": " + mr.message);
      return done();
    case milp::status::optimal:
    case milp::status::feasible:
      break;
  }

  detail::candidate best = detail::evaluate(p, spec, mr.x);
  if (o.polish) {
    const auto tp = clock::now();
    milp::model q = detail::polish_model(p, mr.x);
    milp::qp_options qo = milp::make_qp_options(mo);
    qo.time_limit = std::max(1.0, o.time_limit - since(t0));
    qo.verbosity = 0;
    std::vector<double> hint = mr.x;
    for (int j = 0; j < q.num_variables(); ++j)
      if (q.var(j).type != milp::var_type::continuous)
        hint[static_cast<std::size_t>(j)] = q.var(j).lower;
    const milp::result pr = milp::solve_qp(q, qo, hint);
    r.stats.polish_seconds = since(tp);
    if (pr.has_solution()) {
      detail::candidate c = detail::evaluate(p, spec, pr.x);
      // The polished path keeps every constraint, so it verifies unless the QP was inexact.
      if (c.rho >= 0 || c.rho >= best.rho) {
        best = std::move(c);
        r.stats.polished = true;
      }
    }
  }
  r.states = std::move(best.states);
  r.accelerations = std::move(best.accel);
  r.robustness = best.rho;
  r.effort = r.accelerations.cwiseAbs().sum();
  r.quadratic_cost = r.accelerations.squaredNorm();
  if (r.robustness >= 0) {
    r.status = status::satisfied;
  } else {
    r.status = status::unverified;
    r.message = "the solver's plan fails the independent check: robustness " +
                std::to_string(r.robustness) + " < 0";
  }
  return done();
}

}  // namespace vernacopter::plan
