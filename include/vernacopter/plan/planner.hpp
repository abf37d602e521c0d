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
///     nothing is the full optimum. The first plan comes, where it can, from a stronger spec,
///     by the routes of first_plan_routes, walked in order within shares of the time left
///     (options::tuning, tuning.hpp): each top-level `φ U[a,b] ψ` becomes `G[0,d] φ ∧ F[a,d] ψ`
///     with d from the grid's reach times (until_deadlines.hpp), and a spec of goals and
///     guards only is planned in legs, goal after goal (legs.hpp); else the stronger spec's
///     own lazy rounds (wider deadlines if those fail, then d = b). A spec with a choice
///     (choices.hpp: a disjunction among its conjuncts, a nested eventually) goes these routes
///     with the choice fixed first, one alternative after another. Conjuncts that others imply
///     are dropped first (until_deadlines.hpp's without_implied). The spec is put in normal
///     form once (normal_form.hpp), and every step reads that.
///     The rounds of the spec itself then improve that plan, until it stops improving (no
///     better plan in the last third of the elapsed time, nor for options::stale_seconds:
///     options::stop_when_stale) or the time is up. If time is left and the lazy rounds' bound
///     (a relaxation's) leaves more than the gap, the full model is searched from that plan,
///     with probing (milp/probing.hpp), until the gap or until neither the plan nor the gap
///     improves by the same rule (proof_stop). Without lazy conjuncts (or if completion
///     fails) the full model is solved, from the first plan if there is one, by that rule too;
///  3. polish: the binaries fixed at their values (lo = hi), the objective replaced by
///     Σ_k ‖a_k‖² (the paper's cost), solved by the QP (milp::solve_qp) — every constraint is
///     kept, so the plan's logic does not change, only its smoothness; if the polish fails or
///     its path does not verify, the MILP path is kept;
///  4. verify independently: ρ(spec, 0) on the returned 6 × (N+1) state trace by the
///     robustness evaluator (stl/robustness.hpp). A plan is `satisfied` only if that ρ ≥ 0,
///     exactly, with no tolerance: the margin of step 1 absorbs the solvers' tolerances. A
///     solver answer that fails this is reported as `unverified`, never as satisfied.
///  5. on infeasibility, diagnose (diagnose.hpp): which conjuncts conflict, which window end
///     would do, in what is left of options::time_limit (the relaxations decided by the first
///     plan of each, first_plan_verdict), so that solve() returns within the limit plus the
///     overrun of the diagnosis's last relaxation.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "../milp/qp.hpp"
#include "../milp/solve.hpp"
#include "../mission/path.hpp"
#include "../mission/scenario.hpp"
#include "../model/double_integrator.hpp"
#include "../stl/measure.hpp"
#include "../stl/robustness.hpp"
#include "../text/number.hpp"
#include "choices.hpp"
#include "conflict.hpp"
#include "diagnose.hpp"
#include "lazy.hpp"
#include "lazy_search.hpp"
#include "legs.hpp"
#include "normal_form.hpp"
#include "problem.hpp"
#include "result.hpp"
#include "tuning.hpp"
#include "until_deadlines.hpp"
#include "visit_order.hpp"

namespace vernacopter::plan {

using namespace mission;  // the scenes, paths and checks the planner works on

inline result solve(const scenario& s, const stl::formula& spec, const options& o = {});
/// The plan at the largest margin the scene allows (largest_margin.hpp).
inline result largest_margin(const scenario& s, const stl::formula& spec, const options& o,
                             double seconds, double hi = std::numeric_limits<double>::infinity(),
                             bool hi_proved = true);

namespace detail {

/// The clock of one solve() call against its time limit.
struct stopwatch {
  using clock = std::chrono::steady_clock;
  double limit;
  clock::time_point t0 = clock::now();
  double elapsed() const { return std::chrono::duration<double>(clock::now() - t0).count(); }
  double remaining() const { return std::max(0.0, limit - elapsed()); }
};

/// A path of the model with its independently evaluated robustness, on the samples and (with
/// segment safety) on the segments.
struct candidate {
  Eigen::MatrixXd states, accel;
  std::vector<double> x;  ///< the model point (clamped into the column bounds)
  double rho = -std::numeric_limits<double>::infinity();
  double segment_rho = std::numeric_limits<double>::infinity();
  double checked() const { return std::min(rho, segment_rho); }
};

/// `segments`: the spec's segment reading (encode::segment_reading), or null.
inline candidate evaluate(const problem& p, const stl::formula& spec, std::span<const double> x,
                          const stl::formula* segments) {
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
  c.x = std::move(y);
  if (std::isnan(c.rho)) c.rho = -std::numeric_limits<double>::infinity();
  if (segments) {
    c.segment_rho = stl::robustness(*segments, c.states);
    if (std::isnan(c.segment_rho)) c.segment_rho = -std::numeric_limits<double>::infinity();
  }
  return c;
}

/// Step 1: the MILP, or nothing when the specification does not fit the scenario (r then
/// says why, status invalid_spec).
inline std::optional<problem> build(const scenario& s, const normal_form& spec, const options& o,
                                    result& r) {
  const int h = stl::horizon(spec.spec);
  if (h > r.steps) {
    r.status = status::invalid_spec;
    r.message = "the specification looks " + std::to_string(h) +
                " steps ahead but the plan has only " + std::to_string(r.steps) + " steps (" +
                std::to_string(s.horizon_seconds) + " s at dt = " + std::to_string(s.dt) + " s)";
    return std::nullopt;
  }
  std::optional<problem> p;
  try {
    p = build_problem(s, spec, o);
  } catch (const std::invalid_argument& e) {
    r.status = status::invalid_spec;
    r.message = e.what();
    return std::nullopt;
  }
  r.stats.rows = p->model.num_rows();
  r.stats.columns = p->model.num_variables();
  r.stats.binaries = p->model.num_integer();
  r.stats.nonzeros = p->model.num_nonzeros();
  r.stats.largest_big_m = p->encoding.largest_big_m;
  return p;
}

/// What the planner's options ask of the MILP solves.
inline milp::options milp_options(const options& o) {
  milp::options mo;
  mo.time_limit = o.time_limit;
  mo.relative_gap = o.relative_gap;
  mo.feasibility_only = o.first_plan_only;
  mo.verbosity = o.verbosity;
  mo.log = o.log;
  mo.on_progress = o.on_progress;
  mo.cancel = o.cancel;
  return mo;
}

/// When a search of the full model (solve_model) stops: at the gap, with `lazy_lower` (the lazy
/// rounds' bound) counted, or once it has stopped paying (options::stop_when_stale): no better
/// plan than `start_cost` (the plan it starts from, if any) and no gap shrunk by a tenth in the
/// last third of the elapsed time, nor for stale_seconds. The clock runs from the plan's last
/// improvement (stats), not from the search's start, and staleness is judged once the search
/// has a bound of its own: a root that moves neither the bound nor the plan ends the search
/// (an `F A & F B` spec's bound stays 0: it ran 10 s for nothing), while the treasure hunt's
/// probing (bound 0.79 -> 2.9) keeps it going. A better plan counts for the stats too.
inline std::function<bool(const milp::progress&)> proof_stop(const options& o, const stopwatch& w,
                                                             solver_stats& stats, double lazy_lower,
                                                             double start_cost = milp::inf) {
  struct last_progress {
    double at, gap, cost;
  };
  const double since = stats.last_improvement_seconds;
  auto last = std::make_shared<last_progress>(last_progress{
      std::isfinite(since) && std::isfinite(start_cost) ? since : w.elapsed(),
      std::isfinite(start_cost) ? milp::relative_gap(start_cost, lazy_lower) : milp::inf,
      start_cost});
  return [&o, &w, &stats, lazy_lower, last](const milp::progress& pr) {
    if (!std::isfinite(pr.incumbent)) return false;
    const double now = w.elapsed();
    const double bound = std::min(std::max(pr.bound, lazy_lower), pr.incumbent);
    const double gap = milp::relative_gap(pr.incumbent, bound);
    if (gap <= o.relative_gap) return true;
    const bool better = pr.incumbent < last->cost - 1e-6 * std::max(1.0, std::abs(pr.incumbent));
    if (better) {
      if (std::isfinite(last->cost)) stats.last_improvement_seconds = now;
      *last = {now, gap, pr.incumbent};
    }
    if (!std::isfinite(pr.bound)) return false;  // before the root LP: nothing to judge yet
    if (!better && gap <= 0.9 * last->gap) last->at = now, last->gap = gap;
    const bool stale =
        o.stop_when_stale && now >= std::max(1.5 * last->at, last->at + o.stale_seconds);
    stats.stopped_stale = stats.stopped_stale || stale;
    return stale;
  };
}

/// What a first-plan route is given: the spec (or one with a choice fixed) in normal form, its
/// untils' deadlines at tuning.reach_slack (until_deadlines.hpp, computed once for the legs and
/// the first deadlines), its untils' sides (NNF), and the searches' context up to a share of
/// the time left to the routes' end, asked once the route's own spec is ready. A route's plan
/// is a plan of the stronger spec it searched: a first plan; its failure proves nothing.
struct route_input {
  const scenario& s;
  const options& o;
  const normal_form& f;
  bool fixed_choice;
  const std::optional<stl::formula>& deadlines;
  const std::vector<std::pair<stl::formula, stl::formula>>& untils;
  std::function<lazy_context(double share)> until;  ///< share 1: up to the end
  std::optional<stl::formula>& tried;  ///< the deadlines last searched (not searched again)
  lazy_resume* resume = nullptr;       ///< the route's place if a stalled round stopped it
};

/// A stronger spec searched by lazy rounds (lazy.hpp) within `share`; its plan, if any.
inline std::optional<lazy_outcome> stronger_first(const route_input& in, const stl::formula& strong,
                                                  double share, const char* what) {
  lazy_context c = in.until(share);
  c.resume = in.resume;
  if (in.o.verbosity > 0)
    c.log() << "first plan with " << what << (in.resume && in.resume->pending ? ", resumed" : "")
            << "\n";
  lazy_outcome out = lazy_search(c, split_lazy(strong), nullptr, true);
  out.lower = -milp::inf;  // a stronger spec's bound and verdict say nothing of the spec
  out.terminal.reset();
  if (out.best_states.cols() == 0) return std::nullopt;
  return out;
}

/// Goals and guards only (the untils given deadlines first) in legs (legs.hpp); legs start at
/// the scenario's start state: not for a plan with a fixed past.
inline std::optional<lazy_outcome> legs_route(const route_input& in, double share) {
  if (in.o.fixed_past.size() > 0) return std::nullopt;
  const lazy_context c = in.until(share);
  std::optional<lazy_outcome> out = in.deadlines
                                        ? legs_first_plan(c, normal_form(*in.deadlines), in.untils)
                                        : legs_first_plan(c, in.f, in.untils);
  if (out) {
    if (in.o.verbosity > 0) c.log() << "first plan from legs, " << c.elapsed() << " s\n";
    c.stats.first_plan_seconds = c.stats.last_improvement_seconds = c.elapsed();
  }
  return out;
}

/// The untils with deadlines `strong`, unless they are those searched last.
inline std::optional<lazy_outcome> deadlines_first(const route_input& in,
                                                   const std::optional<stl::formula>& strong,
                                                   double share) {
  const bool resumed = in.resume && in.resume->pending;
  if (!strong || (in.tried && *strong == *in.tried && !resumed)) return std::nullopt;
  in.tried = strong;
  return stronger_first(in, *strong, share, "the untils given deadlines");
}
inline std::optional<lazy_outcome> deadlines_route(const route_input& in, double share) {
  return deadlines_first(in, in.deadlines, share);
}
/// Wider deadlines (tuning.wider_slack), if the first leave no plan.
inline std::optional<lazy_outcome> wider_deadlines_route(const route_input& in, double share) {
  return deadlines_first(in, until_deadlines(in.s, in.f, in.o.tuning, in.o.tuning.wider_slack),
                         share);
}
/// The untils' left sides over their whole windows (lazy.hpp's strengthen_untils).
inline std::optional<lazy_outcome> strengthened_route(const route_input& in, double share) {
  const std::optional<stl::formula> strong = strengthen_untils(in.f.spec);
  if (!strong) return std::nullopt;
  return stronger_first(in, *strong, share, "the untils strengthened");
}
/// A spec with a choice fixed, by its own lazy rounds (the spec itself follows in solve_model).
inline std::optional<lazy_outcome> choice_route(const route_input& in, double share) {
  if (!in.fixed_choice) return std::nullopt;
  return stronger_first(in, in.f.spec, share, "a choice fixed");
}

/// One route to a first plan and its share of the time left (null: all of it).
struct first_plan_route {
  double tuning::*share;
  std::optional<lazy_outcome> (*run)(const route_input&, double share);
};

/// The routes solve_model walks, in order, until one finds a plan; a route whose lazy round
/// stalls (tuning.stall_rounds) hands over to the next and is resumed, uncapped, in a second
/// walk over the stalled ones.
inline constexpr first_plan_route first_plan_routes[] = {
    {&tuning::legs_share, legs_route},
    {&tuning::deadlines_share, deadlines_route},
    {&tuning::wider_deadlines_share, wider_deadlines_route},
    {&tuning::strengthened_share, strengthened_route},
    {nullptr, choice_route},
};

/// Step 2: the lazy search (lazy_search.hpp), its best path completed to a point of the full
/// model; without lazy conjuncts, or if completion fails, the full model solved directly (from
/// the first plan if there is one).
/// `seed`: a first plan found otherwise (first_plan_from_margin_zero), which the first-plan
/// routes then need not look for.
inline milp::result solve_model(const scenario& s, const normal_form& spec, const options& o,
                                problem& p, milp::options mo, const stopwatch& w,
                                solver_stats& stats, const Eigen::MatrixXd* seed = nullptr) {
  milp::result mr;
  bool solved = false;
  bool proof = false;  // the full model searched from the lazy rounds' plan (see below)
  std::vector<double> lazy_plan;
  double lazy_lower = -milp::inf;
  double start_cost = milp::inf;  // the plan the full model's search starts from
  const bool lazy = o.lazy_avoidance && o.robustness_weight == 0;
  // The spec without the conjuncts others imply (until_deadlines.hpp): equivalent, with fewer
  // witnesses to choose in every round.
  const normal_form lean = normal_form::of_nnf(stl::conjunction(without_implied(spec.parts)));
  lazy_split split;
  if (lazy) split = split_lazy(lean);
  // Once there is a plan, it has stopped improving (options::stop_when_stale) at 1.5 times
  // the time of the last improvement, and no sooner than stale_seconds after it; rounds that
  // improve it stop there, and each gets at least stale_seconds (a round cut short finds
  // nothing).
  auto stale_left = [&] {
    const double last = stats.last_improvement_seconds;
    if (!o.stop_when_stale || !std::isfinite(last)) return milp::inf;
    return std::max(1.5 * last, last + o.stale_seconds) - w.elapsed();
  };
  std::optional<lazy_outcome> first;
  // No plan yet: the search ends at options::first_plan_by (the rest is the caller's).
  auto planned = [&] { return first.has_value() || std::isfinite(stats.first_plan_seconds); };
  auto plan_end = [&] { return planned() ? w.limit : std::min(w.limit, o.first_plan_by); };
  auto remaining = [&] {
    return std::min({w.remaining(), std::max(stale_left(), o.stale_seconds),
                     std::max(0.0, plan_end() - w.elapsed())});
  };
  auto stale = [&] {
    const bool yes = stale_left() <= 0 && w.remaining() > 0;
    stats.stopped_stale = stats.stopped_stale || yes;
    return yes;
  };
  const lazy_context ctx{s, o, mo, remaining, [&] { return w.elapsed(); }, stats, stale};
  // The routes to a first plan below search stronger specs up to a time `until`: their
  // bounds and their infeasibility prove nothing here.
  auto context_until = [&](double until) {
    return lazy_context{s,
                        o,
                        mo,
                        [&w, until] { return std::max(0.0, until - w.elapsed()); },
                        [&] { return w.elapsed(); },
                        stats};
  };
  // The routes for f (the spec, or one with a choice fixed) up to `end`, each within its share
  // of the time left (first_plan_routes).
  auto first_plan_of = [&](const normal_form& f, double end, bool fixed_choice) {
    const std::optional<stl::formula> deadlines =
        until_deadlines(s, f, o.tuning, o.tuning.reach_slack);
    std::vector<std::pair<stl::formula, stl::formula>> untils;
    for (const auto& g : f.parts)
      if (const auto* u =
              std::get_if<stl::nodes::until<stl::formula, stl::formula>>(&g.node().value))
        untils.emplace_back(u->left, u->right);
    std::optional<stl::formula> tried;
    route_input in{s,
                   o,
                   f,
                   fixed_choice,
                   deadlines,
                   untils,
                   [&](double share) {
                     return context_until(
                         share >= 1 ? end : w.elapsed() + share * std::max(0.0, end - w.elapsed()));
                   },
                   tried};
    constexpr std::size_t n = std::size(first_plan_routes);
    std::array<lazy_resume, n> held{};  // each route's place, if a stalled round stopped it
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t i = 0; i < n; ++i) {
        if (pass == 1 && !held[i].pending) continue;
        in.resume = &held[i];
        const first_plan_route& r = first_plan_routes[i];
        if (auto out = r.run(in, r.share ? o.tuning.*r.share : 1.0)) {
          first = std::move(out);
          return;
        }
      }
  };
  if (lazy && seed) {
    first.emplace();
    first->best_states = *seed;
    first->best_cost = l1_effort(*seed, s.dt);
  } else if (lazy) {
    // A choice fixed (choices.hpp): each alternative in turn, in a share of the time left
    // (the later ones a larger share of what the earlier left); then the spec itself.
    const std::vector<stl::formula> choices = fixed_choices(s, lean, o.tuning);
    for (std::size_t i = 0; i < choices.size() && !first; ++i)
      first_plan_of(normal_form(choices[i]),
                    std::min(plan_end(), w.elapsed() + o.tuning.choices_share * w.remaining() /
                                                           static_cast<double>(choices.size() - i)),
                    true);
    if (!first) first_plan_of(lean, plan_end(), false);
  }
  if (!split.lazy.empty() && !(first && o.first_plan_only)) {
    lazy_outcome out = lazy_search(ctx, split, first ? &*first : nullptr, o.first_plan_only);
    if (out.terminal) {
      mr = *out.terminal;  // infeasible (a relaxation: so is the whole), limit or error
      solved = !first || mr.status == milp::status::infeasible;
    }
    if (out.best_states.cols() > 0) first = std::move(out);
  }
  if (!solved && first) {
    const lazy_outcome& out = *first;
    stats.milp_bound = std::min(out.lower, out.best_cost);
    stats.gap = milp::relative_gap(out.best_cost, stats.milp_bound);
    milp::options mc = ctx.quiet();
    mc.feasibility_only = true;
    mc.time_limit = std::max(0.5, w.remaining());
    std::optional<std::vector<double>> x = complete(p, out.best_states, mc);
    // No lazy rounds to improve it, or rounds that stopped short of the gap (their bounds are
    // a relaxation's): the full model goes on from the plan, the lazy bound kept.
    if (x && !o.first_plan_only && w.remaining() > 0 &&
        (split.lazy.empty() || stats.gap > o.relative_gap)) {
      p.model.set_initial_solution(*x);
      start_cost = p.model.objective_value(*x);
      proof = !split.lazy.empty();
      if (proof) {
        lazy_plan = std::move(*x);
        lazy_lower = stats.milp_bound;
      }
    } else if (x) {
      mr.status = stats.gap <= o.relative_gap ? milp::status::optimal : milp::status::feasible;
      mr.x = std::move(*x);
      mr.objective = p.model.objective_value(mr.x);
      mr.gap = stats.gap;
      mr.bound = stats.milp_bound;
      solved = true;
    }
    // Otherwise (tolerances at a face, say) the full model is solved from scratch below.
  }
  if (!solved && (w.remaining() <= 0 || (!planned() && w.elapsed() >= o.first_plan_by))) {
    mr.status = milp::status::limit;  // the lazy rounds took it all: no second model to presolve
    solved = true;
  }
  if (!solved) {
    mo.time_limit = w.remaining();
    if (proof) {
      // Probing alone (milp/probing.hpp): its fixings and bounds from the start state's reach
      // are what give the big-M rows a bound, and its loop leaves the search the time that
      // Gomory rounds would take (the treasure hunt: gap 15 % at 10 s, with gmcp 53 %).
      mo.cuts = "p";
    }
    // The same stop for a search without lazy rounds: on `F A & F B` over the horizon the
    // big-M bound barely moves, and the search ran to the limit with its plan final in 0.1 s.
    if (!o.first_plan_only) {
      stats.stopped_stale = false;  // the lazy rounds' stop, if any: this search decides now
      mo.stop_when = proof_stop(o, w, stats, lazy_lower, start_cost);
    }
    if (!planned() && std::isfinite(o.first_plan_by))
      mo.stop_when = [&w, &o, inner = mo.stop_when](const milp::progress& pr) {
        if (!std::isfinite(pr.incumbent) && w.elapsed() >= o.first_plan_by) return true;
        return inner && inner(pr);
      };
    const double start = w.elapsed();
    mr = milp::solve(p.model, mo);
    if (!std::isfinite(stats.first_plan_seconds))
      stats.first_plan_seconds = start + mr.first_incumbent_seconds;
    stats.nodes += mr.nodes;
    stats.lp_iterations += mr.lp_iterations;
    if (proof) {
      // Never a worse plan than the lazy rounds' (their point should be the search's start;
      // if the solver's tolerances rejected it, the search began from nothing).
      const double planned = p.model.objective_value(lazy_plan);
      if (!mr.has_solution() || mr.objective > planned) {
        mr.x = std::move(lazy_plan);
        mr.objective = planned;
      }
      mr.bound = std::min(std::max(mr.bound, lazy_lower), mr.objective);
      mr.gap = milp::relative_gap(mr.objective, mr.bound);
      mr.status = mr.gap <= o.relative_gap ? milp::status::optimal : milp::status::feasible;
      if (o.verbosity > 0)
        ctx.log() << "full model from the plan: L1 " << mr.objective << ", bound " << mr.bound
                  << " (lazy rounds " << lazy_lower << "), gap " << mr.gap << ", "
                  << (stats.stopped_stale ? "stopped paying" : "to the gap or the limit") << ", "
                  << w.elapsed() << " s\n";
    }
    stats.gap = mr.gap;
    stats.milp_bound = mr.bound;
  }
  stats.milp_status = mr.status;
  stats.milp_seconds = w.elapsed();
  stats.milp_objective = mr.objective;
  return mr;
}

/// A relaxation decided by the planner's first plan (a verified plan, or its proof of
/// infeasibility), within `seconds`: far sooner than the full MILP on a spec with untils.
inline relaxation_verdict first_plan_verdict(const scenario& s, const stl::formula& f,
                                             const options& o, double seconds) {
  options sub = o;
  sub.diagnose = false;
  sub.first_plan_only = true;
  sub.time_limit = seconds;
  sub.verbosity = 0;
  sub.on_progress = nullptr;  // the caller's progress is of its own solve
  sub.first_plan_by = std::numeric_limits<double>::infinity();
  switch (plan::solve(s, f, sub).status) {
    case status::satisfied:
      return relaxation_verdict::feasible;
    case status::infeasible:
      return relaxation_verdict::infeasible;
    default:
      return relaxation_verdict::unknown;
  }
}

/// Step 5 within `seconds`, at zero margin (so that no conjunct is blamed that only the margin
/// rules out), the relaxations decided by first_plan_verdict with o's margin (a plan that keeps
/// it is a plan at zero margin; one found at zero margin may miss by the solver's tolerances).
inline diagnosis diagnose_within(const scenario& s, const stl::formula& spec, const options& o,
                                 double seconds) {
  options od = o;
  od.margin = od.cushion = 0.0;
  od.bound_margin = 0.0;
  diagnosis_means means;
  means.seconds = seconds;
  means.plan = [&s, &o](const stl::formula& f, double t) { return first_plan_verdict(s, f, o, t); };
  return diagnose(s, spec, od, means);
}

/// The statuses without a plan, with step 5 (diagnose, within `seconds`) for an infeasible
/// one. True when `mr` holds a plan.
inline bool plan_found(const milp::result& mr, const scenario& s, const stl::formula& spec,
                       const options& o, double seconds, result& r) {
  switch (mr.status) {
    case milp::status::infeasible:
      r.status = status::infeasible;
      r.message = "no plan satisfies the specification";
      if (o.diagnose) {
        r.diagnosis = diagnose_within(s, spec, o, seconds);
        r.message += "\n" + r.diagnosis->text;
      }
      return false;
    case milp::status::limit:
      r.status = status::limit;
      r.message =
          o.first_plan_by < o.time_limit
              ? "no plan found within " + text::format_fixed(o.first_plan_by, 1) +
                    " s, the first plan's share of the time limit of " +
                    text::format_fixed(o.time_limit, 1) +
                    " s (the rest is kept for the relaxations)"
              : "no plan found within the time limit of " + std::to_string(o.time_limit) + " s";
      return false;
    case milp::status::unbounded:
    case milp::status::error:
      r.status = status::error;
      r.message = "solver: " + std::string(milp::to_string(mr.status)) +
                  (mr.message.empty() ? "" : ": " + mr.message);
      return false;
    case milp::status::optimal:
    case milp::status::feasible:
      break;
  }
  return true;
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

/// Step 3: the MILP's plan, or its QP polish when that verifies at least as well.
inline candidate polish(const problem& p, const normal_form& spec, const milp::result& mr,
                        const options& o, const milp::options& mo, const stopwatch& w,
                        solver_stats& stats) {
  // The independent check reads the segments as the encoding kept them (segment.hpp).
  const std::optional<stl::formula> segments =
      o.segment_safety ? std::optional(encode::segment_reading(spec.nnf)) : std::nullopt;
  const stl::formula* seg = segments ? &*segments : nullptr;
  candidate best = evaluate(p, spec.spec, mr.x, seg);
  if (!o.polish) return best;
  const auto tp = stopwatch::clock::now();
  milp::model q = polish_model(p, mr.x);
  milp::qp_options qo = milp::make_qp_options(mo);
  qo.time_limit = std::max(1.0, o.time_limit - w.elapsed());
  qo.verbosity = 0;
  std::vector<double> hint = mr.x;
  for (int j = 0; j < q.num_variables(); ++j)
    if (q.var(j).type != milp::var_type::continuous)
      hint[static_cast<std::size_t>(j)] = q.var(j).lower;
  const milp::result pr = milp::solve_qp(q, qo, hint);
  stats.polish_seconds = std::chrono::duration<double>(stopwatch::clock::now() - tp).count();
  if (pr.has_solution()) {
    candidate c = evaluate(p, spec.spec, pr.x, seg);
    // The polished path keeps every constraint, so it verifies unless the QP was inexact.
    if (c.checked() >= 0 || c.checked() >= best.checked()) {
      best = std::move(c);
      stats.polished = true;
    }
  }
  return best;
}

/// Step 4: the plan into the result, satisfied only if its robustness is ≥ 0.
inline void verify(candidate best, result& r) {
  r.states = std::move(best.states);
  r.accelerations = std::move(best.accel);
  r.point = std::move(best.x);
  r.robustness = best.rho;
  r.segment_robustness = best.segment_rho;
  r.effort = r.accelerations.cwiseAbs().sum();
  r.quadratic_cost = r.accelerations.squaredNorm();
  if (r.robustness >= 0 && r.segment_robustness >= 0) {
    r.status = status::satisfied;
  } else if (r.robustness < 0) {
    r.status = status::unverified;
    r.message = "the solver's plan fails the independent check: robustness " +
                std::to_string(r.robustness) + " < 0";
  } else {
    r.status = status::unverified;
    r.message =
        "the solver's plan fails the independent check on its segments: a straight "
        "segment between two samples leaves an avoided region by " +
        std::to_string(-r.segment_robustness);
  }
}

/// build_problem, or nothing for a specification that does not fit.
inline std::optional<problem> problem_or_none(const scenario& s, const normal_form& spec,
                                              const options& o) {
  try {
    return build_problem(s, spec, o);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

/// The first plan at margin 0 as a point of the MILP (every route of solve_model), within
/// `seconds`, for plan_with_choices; nothing if there is none by then.
inline std::optional<milp::result> margin_zero_point(const scenario& s, const normal_form& spec,
                                                     const options& o, double seconds,
                                                     solver_stats& stats) {
  options o0 = o;
  o0.margin = 0;
  o0.margin_fallback = o0.largest_margin = false;
  o0.first_plan_only = true;
  std::optional<problem> p0 = problem_or_none(s, spec, o0);
  if (!p0) return std::nullopt;
  const stopwatch w{seconds};
  solver_stats scratch;
  milp::options m0 = milp_options(o0);
  m0.time_limit = seconds;
  milp::result mr0 = solve_model(s, spec, o0, *p0, m0, w, scratch);
  stats.lazy_rounds += scratch.lazy_rounds;
  stats.nodes += scratch.nodes;
  stats.lp_iterations += scratch.lp_iterations;
  if (!mr0.has_solution()) return std::nullopt;
  return mr0;
}

/// A plan at o.margin with the choices of `point` (a margin_zero_point): the model at the
/// margin with that point's binaries fixed (its witnesses and its side of every box),
/// polished by the QP (polish_model). The models at 0 and at M have the same columns (the
/// margin moves row constants and column bounds only). Nothing if those choices leave no room
/// for the margin.
inline std::optional<candidate> plan_with_choices(const scenario& s, const normal_form& spec,
                                                  const options& o, const milp::result& point,
                                                  const stopwatch& w, solver_stats& stats) {
  std::optional<problem> p = problem_or_none(s, spec, o);
  if (!p || static_cast<std::size_t>(p->model.num_variables()) != point.x.size())
    return std::nullopt;
  options op = o;
  op.polish = true;
  solver_stats polish_stats;
  candidate c = polish(*p, spec, point, op, milp_options(o), w, polish_stats);
  if (!polish_stats.polished || !(c.checked() >= o.margin)) return std::nullopt;
  stats.polished = true;
  stats.polish_seconds += polish_stats.polish_seconds;
  return c;
}

/// A first plan at margin M > 0 the fast way: the margin-0 first plan (within half the time
/// left), then plan_with_choices at M. The same choices leave room for a few centimetres more
/// often than not, and a QP is far quicker than the lazy rounds at M, which cannot reuse the
/// legs and deadlines the margin makes tighter. Nothing if they leave no room: the caller plans
/// at M itself.
inline std::optional<candidate> first_plan_from_margin_zero(const scenario& s,
                                                            const normal_form& spec,
                                                            const options& o, const stopwatch& w,
                                                            solver_stats& stats) {
  const auto point =
      margin_zero_point(s, spec, o, o.tuning.margin_zero_share * w.remaining(), stats);
  std::optional<candidate> c;
  if (point) c = plan_with_choices(s, spec, o, *point, w, stats);
  if (o.verbosity > 0)
    (o.log ? *o.log : std::clog) << "margin " << o.margin
                                 << (c ? ": first plan from the margin-0 plan's choices, "
                                       : ": the margin-0 plan's choices leave no room, ")
                                 << w.elapsed() << " s\n";
  if (!c) return std::nullopt;
  stats.first_plan_seconds = stats.last_improvement_seconds = w.elapsed();
  stats.milp_status = milp::status::feasible;
  stats.milp_seconds = w.elapsed();
  stats.milp_objective = point->objective;
  return c;
}

}  // namespace detail

namespace detail {

/// Whether retry_without_margin has a margin (the cushion, at options::margin = 0) left to drop.
inline bool bound_margin_left(const options& o) {
  return asked_bound_margin(o) > 0 && o.robustness_weight == 0;
}
inline bool has_margin(const options& o) {
  return asked_margin(o) > 0 || bound_margin_left(o);
}

/// The diagnosis of a proof of visit_order.hpp: its conjuncts as the conflict (the proof fails
/// without any of them: a deletion filter over the proof itself), and, if o.diagnose, as
/// culprits those untils and eventuallys of it whose removal alone lets the planner find a
/// verified plan of the rest (each within a share of `seconds`).
inline diagnosis proof_diagnosis(const scenario& s, const normal_form& spec,
                                 const visit_proof& proof, const options& o, double seconds) {
  const stopwatch w{seconds};
  diagnosis d;
  const std::vector<stl::formula>& parts = spec.conjuncts;
  const stl::scene names = s.scene();
  for (const auto& c : parts) d.conjuncts.push_back(stl::to_string(c, names));
  // A deletion filter over the proof's conjuncts: each one it still holds without goes.
  std::vector<char> use(parts.size(), 0);
  for (std::size_t i : proof.conjuncts) use[i] = 1;
  std::string why = proof.text;
  for (std::size_t i : proof.conjuncts) {
    use[i] = 0;
    if (auto p = visit_order_conflict(s, parts, o, &use))
      why = p->text;
    else
      use[i] = 1;
  }
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (use[i]) keep.push_back(i);
  d.conflict = keep;
  if (o.diagnose) {
    std::vector<std::size_t> timed;
    for (std::size_t i : keep)
      if (!std::holds_alternative<stl::nodes::always<stl::formula>>(
              stl::to_nnf(parts[i]).node().value))
        timed.push_back(i);
    for (std::size_t k = 0; k < timed.size(); ++k) {
      std::vector<stl::formula> rest;
      for (std::size_t j = 0; j < parts.size(); ++j)
        if (j != timed[k]) rest.push_back(parts[j]);
      const double share = w.remaining() / static_cast<double>(timed.size() - k);
      if (share < 0.05) break;
      ++d.relaxations;
      if (first_plan_verdict(s, stl::conjunction(rest), o, share) == relaxation_verdict::feasible)
        d.culprits.push_back(timed[k]);
      else
        d.complete = false;
    }
  }
  d.seconds = w.elapsed();
  d.text =
      "No path from the start state within the speed limit satisfies the specification, "
      "without a solver: ";
  d.text += why;
  if (!d.culprits.empty()) d.text += culprit_sentence(d.culprits);
  return d;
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
    o0.margin = o0.cushion = 0.0;
  o0.time_limit = o.time_limit - spent;
  o0.first_plan_by = o.first_plan_by - spent;
  o0.diagnose = false;  // below, in the time the retry leaves
  const stopwatch w{o0.time_limit};
  result r;
  if (o0.time_limit > 0.01) {
    r = plan::solve(s, spec, o0);
  } else {
    r.status = status::limit;  // the time limit passed before the retry could start
    r.dt = s.dt;
    r.steps = s.steps();
  }
  if (r.status == status::infeasible && o.diagnose && !r.diagnosis) {
    // Infeasible with every margin dropped (the levels below ran first): diagnosed at zero
    // margin, in the time left.
    r.diagnosis = diagnose_within(s, spec, o, w.remaining());
    r.message += "\n" + r.diagnosis->text;
  }
  r.stats.seconds = spent + w.elapsed();
  r.stats.lazy_rounds += first.stats.lazy_rounds;
  r.stats.nodes += first.stats.nodes;
  const std::string margin = std::to_string(asked_margin(o));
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
  // A proof at the margin (visit_order.hpp) still says why no plan keeps it (the outermost
  // level's, which named the culprits).
  if ((r.status == status::limit || r.status == status::unverified) && first.diagnosis) {
    r.diagnosis = first.diagnosis;
    r.message += "\n" + r.diagnosis->text;
  }
  return r;
}

}  // namespace detail

/// Plans `spec` in scenario `s` (see the file comment). Never throws for a specification that
/// does not fit (that is status invalid_spec); throws std::invalid_argument for bad options.
/// A spec that holds only with robustness 0 (none keeps options::margin) is retried with
/// margin 0 rather than reported infeasible; result::message then says so.
inline result solve(const scenario& s, const stl::formula& spec, const options& o) {
  // The largest-margin search has first plans in it at every step: not held to first_plan_by.
  auto any_time = [&o] {
    options a = o;
    a.first_plan_by = std::numeric_limits<double>::infinity();
    return a;
  };
  if (o.largest_margin) return largest_margin(s, spec, any_time(), o.time_limit);
  const detail::stopwatch w{o.time_limit};
  // A margin: planned if it can be, else at the largest one the scene allows, said so.
  if (o.margin > 0 && o.margin_fallback) return largest_margin(s, spec, any_time(), o.time_limit);
  result r;
  r.dt = s.dt;
  r.steps = s.steps();
  r.margin = r.margin_asked = o.margin;
  auto done = [&]() -> result& {
    r.stats.seconds = w.elapsed();
    return r;
  };
  // The spec's normal form, once: every step below reads it (normal_form.hpp).
  const normal_form nf(spec);
  std::optional<problem> p = detail::build(s, nf, o, r);  // 1.
  if (!p) return done();
  if (obvious_conflict(nf.parts)) {  // conflict.hpp: no solver needed
    milp::result none;
    none.status = milp::status::infeasible;
    detail::plan_found(none, s, spec, o, w.remaining(), r);  // 5.
    return done();
  }
  // visit_order.hpp: the order the untils force cannot be flown, at this margin (from the
  // start state: not for a plan with a fixed past, whose flown samples may have gone faster).
  if (auto proof =
          o.fixed_past.size() > 0 ? std::nullopt : visit_order_conflict(s, nf.conjuncts, o)) {
    if (o.margin > 0) {  // no plan keeps this margin (the caller searches a smaller one)
      r.status = status::infeasible;
      r.message = "no plan keeps the margin " + std::to_string(o.margin) + ": " + proof->text;
      return done();
    }
    options o0 = o;
    o0.margin = o0.cushion = o0.bound_margin = 0;
    if (!detail::has_margin(o) || visit_order_conflict(s, nf.conjuncts, o0)) {
      milp::result none;  // whatever the margin: diagnosed at zero margin, as the retry does
      none.status = milp::status::infeasible;
      detail::plan_found(none, s, spec, o, w.remaining(), r);  // 5.
      return done();
    }
    // Only the margin rules the plans out (a sample on a face would do): the retry decides,
    // and if it cannot, this says why no plan keeps the margin.
    if (o.diagnose) {
      r.diagnosis = detail::proof_diagnosis(s, nf, *proof, o, 0.5 * w.remaining());
    } else {
      r.diagnosis.emplace();
      r.diagnosis->text = proof->text;
    }
    return detail::retry_without_margin(s, spec, o, r, w.elapsed());
  }
  const milp::options mo = detail::milp_options(o);
  // A margin: the first plan from the margin-0 plan's choices, if they leave room for it.
  std::optional<detail::candidate> seed;
  if (o.margin > 0 && o.robustness_weight == 0 && o.lazy_avoidance && o.margin_from_zero)
    seed = detail::first_plan_from_margin_zero(s, nf, o, w, r.stats);
  if (seed && o.first_plan_only) {
    detail::verify(std::move(*seed), r);
    return done();
  }
  const milp::result mr =
      detail::solve_model(s, nf, o, *p, mo, w, r.stats, seed ? &seed->states : nullptr);  // 2.
  if (mr.status == milp::status::infeasible && o.margin == 0 && detail::has_margin(o))
    return detail::retry_without_margin(s, spec, o, r, w.elapsed());         // 5. at zero margin
  if (!detail::plan_found(mr, s, spec, o, w.remaining(), r)) return done();  // 5.
  detail::verify(detail::polish(*p, nf, mr, o, mo, w, r.stats), r);          // 3., 4.
  return done();
}

}  // namespace vernacopter::plan

#include "largest_margin.hpp"  // largest_margin(), declared above
