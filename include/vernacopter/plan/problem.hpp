#pragma once
/// \file
/// The planning MILP of a scenario and a specification, before any solving: the double
/// integrator of the scenario (model/double_integrator.hpp), the big-M encoding of the spec
/// (encode/encode.hpp) and the L1 effort cost. The planner (planner.hpp) solves it; the
/// `solve --export-mps/--export-lp` command and the benchmarks write it for other solvers.
///
///     plan::problem p = plan::build_problem(scenario, spec, {});
///     milp::write_mps(out, p.model);
///
/// Top-level conjuncts `G[a,b] ψ` whose ψ is a conjunction of one-component predicates (the
/// typical `G[0,N] inside(room)`, or `G[0,N] z >= 0.5`) do not go through the encoder: they
/// become bounds of the state columns of steps a..b (x ≥ c + margin), which is the same
/// constraint, with no rows, and it tightens every big-M and removes the alternatives that
/// it rules out (a wall's "above the ceiling" face under a ceiling, say). Not with a
/// robustness column, whose r must see every conjunct.
///
/// Objective: Σ_k Σ_i |a_k,i| − robustness_weight · r (the robustness column r exists only
/// when robustness_weight > 0). The encoding asks ρ(φ, 0) ≥ margin + cushion rather than ≥ margin,
/// so that solver tolerances (rows are met to 1e-6, binaries are integral to 1e-6, the QP
/// polish to 1e-7) cannot push the independently evaluated robustness of the returned path
/// below the margin; the planner then accepts a path only if that robustness is ≥ 0 exactly.

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <iosfwd>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "../encode/budget.hpp"
#include "../encode/encode.hpp"
#include "../milp/model.hpp"
#include "../milp/options.hpp"
#include "../milp/ranges.hpp"
#include "../milp/result.hpp"
#include "../mission/scenario.hpp"
#include "../model/double_integrator.hpp"
#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/nnf.hpp"
#include "normal_form.hpp"
#include "tuning.hpp"

namespace vernacopter::plan {

using namespace mission;  // the scenes, paths and checks the planner works on

/// What the planner is asked. Defaults give a verified plan quickly and then improve it within
/// the time limit.
struct options {
  /// Wall-clock seconds for the MILP search (first plan and improvement together).
  double time_limit = 10.0;
  /// Stop the MILP at this relative gap of the L1 cost. The L1 cost is only the search's
  /// guide (the polish then minimises Σ‖a‖²), so proving it optimal to 1e-4 buys little.
  double relative_gap = 1e-2;
  /// Stop at the first feasible plan (then polish it).
  bool first_plan_only = false;
  /// Stop improving once the plan has stopped improving: no better plan in the last third of
  /// the elapsed time, and none for `stale_seconds` (the time limit then bounds the worst case
  /// only). Applies to the lazy search's rounds and to every search of the full model
  /// (planner.hpp's proof_stop: a gap shrunk by a tenth counts as an improvement too, and the
  /// clock runs from the plan's last improvement, so a root that moves nothing ends it).
  bool stop_when_stale = true;
  double stale_seconds = 2.0;
  /// Every predicate of the plan holds with robustness ≥ margin (metres, like the robustness):
  /// goal boxes shrunk by it, avoided boxes grown by it, limits moved by it. A scene too tight
  /// for it is planned at the largest margin it allows (planner.hpp, largest_margin), and the
  /// result says so.
  double margin = 0;
  /// What the MILP asks on top of `margin` (ρ(φ, 0) ≥ margin + cushion; see the file comment),
  /// so that the solvers' tolerances cannot take the verified plan below `margin`.
  double cushion = 1e-4;
  /// The margin of the conjuncts that become column bounds (see the file comment); negative:
  /// margin + cushion. The planner meets bounds exactly (it clamps the solver's values into
  /// them), so 0 is safe there: plan::solve retries with 0 when the cushion makes a spec
  /// infeasible.
  double bound_margin = -1;
  /// Plan at the largest margin the scene allows instead of at `margin` (planner.hpp,
  /// largest_margin: a bisection over the margin with first plans, to margin_tolerance).
  bool largest_margin = false;
  double margin_tolerance = 0.005;
  /// When no plan keeps `margin` > 0: plan at the largest margin below it (true), or report
  /// infeasible (false; what the bisection's probes ask).
  bool margin_fallback = true;
  /// A first plan at margin > 0 from the margin-0 plan's choices first (planner.hpp,
  /// first_plan_from_margin_zero); the largest-margin search turns it off where it knows the
  /// choices leave no room.
  bool margin_from_zero = true;
  /// > 0: add a robustness column r ≤ ρ(φ, 0) and subtract weight · r from the L1 cost, for
  /// plans that keep further from the boxes' faces (and the polish keeps r). At most 1e15
  /// (milp::max_coefficient); build_problem throws beyond.
  double robustness_weight = 0.0;
  /// Samples 0..k fixed at these states (6 × (k+1), e.g. a flight's flown past: replan.hpp);
  /// the plan re-solves k+1..N from the state at k, against the same spec and windows. The
  /// planner's routes that reason from the start state (legs, the visit-order proofs) are
  /// skipped. Empty: the scenario's start state only.
  Eigen::MatrixXd fixed_past{};
  /// > margin, with a fixed past: the predicates at the samples after it keep this margin
  /// (plus the cushion) instead. The flown past caps what the whole formula can keep, not
  /// what its future can (plan/replan.hpp: a gust-pushed past, a future kept clear of it).
  double future_margin = 0;
  /// Encoder choices (encode/options.hpp).
  bool segment_safety = true;
  encode::disjunction_encoding disjunctions = encode::disjunction_encoding::standard;
  /// Find the first plan by generating avoidance constraints where the path needs them
  /// (lazy.hpp) instead of solving the full model from scratch.
  bool lazy_avoidance = true;
  /// Steps enforced on each side of a violation found in a lazy round.
  int lazy_spread = 5;
  /// Smooth the MILP plan: binaries fixed, minimise Σ‖a_k‖² (the paper's cost) by the QP.
  bool polish = true;
  /// On infeasibility, find which top-level conjuncts are to blame (diagnose.hpp), spending at
  /// most this many seconds in total, and (in plan::solve) no more than is left of time_limit.
  bool diagnose = true;
  double diagnosis_time_limit = 10.0;
  /// Seconds from the start of the solve by which the search of the full spec must have found
  /// a first plan (or proven that none exists); if not, the solve ends there with status
  /// limit. A caller that offers relaxations of a spec without a plan (relax.hpp) keeps the
  /// rest of time_limit for them. Infinity: time_limit alone. Honoured by the search of the
  /// spec at margin 0 (planner.hpp's solve_model), not by the largest-margin search.
  double first_plan_by = std::numeric_limits<double>::infinity();
  /// Solver log: 0 silent, 1 a line about every second (to `log`, std::clog when null).
  int verbosity = 0;
  std::ostream* log = nullptr;
  /// Called with the MILP's progress about once a second and at every new plan.
  std::function<void(const milp::progress&)> on_progress;
  /// Set to true by another thread to abandon the solve: plan::solve throws milp::cancelled
  /// within a node of the MILP search (milp/options.hpp). Null: never.
  const std::atomic<bool>* cancel = nullptr;
  /// The first-plan routes' numbers (tuning.hpp): grid size, slacks, time shares.
  plan::tuning tuning{};
};

/// What the MILP asks of the encoded conjuncts and of those that become column bounds.
inline double asked_margin(const options& o) {
  return o.margin + o.cushion;
}
inline double asked_bound_margin(const options& o) {
  return o.bound_margin >= 0 ? o.bound_margin : asked_margin(o);
}

/// The model and where its parts are.
struct problem {
  milp::model model;
  model::double_integrator dynamics;
  model::trajectory_vars vars;
  encode::stats encoding;
  std::vector<int> effort_columns;  ///< the |a| auxiliaries of the L1 cost
  int robustness_column = -1;       ///< r, or −1
};

/// The top-level conjuncts (stl/builders.hpp), under the name the planner's callers use.
using stl::conjuncts_of;

namespace detail {

/// The predicates of `G[a,b] ψ` when ψ is a predicate or a conjunction of predicates that each
/// read one state component; empty otherwise.
inline std::vector<stl::predicate> box_predicates(const stl::formula& f, stl::interval& window) {
  const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&f.node().value);
  if (!g) return {};
  std::vector<stl::predicate> out;
  auto take = [&](const stl::formula& c) {
    const auto* p = std::get_if<stl::predicate>(&c.node().value);
    if (!p) return false;
    int used = 0;
    for (int i = 0; i < stl::max_state_dims; ++i) used += p->coefficient(i) != 0.0;
    if (used != 1) return false;
    out.push_back(*p);
    return true;
  };
  const auto& child = g->child;
  if (const auto* c =
          std::get_if<stl::nodes::conjunction<std::vector<stl::formula>>>(&child.node().value)) {
    for (const auto& x : c->children)
      if (!take(x)) return {};
  } else if (!take(child)) {
    return {};
  }
  window = g->window;
  return out;
}

/// Moves box-like top-level `always` conjuncts (of the spec's normal form) into column bounds
/// (see the file comment); returns the conjuncts left for the encoder.
inline stl::formula bound_conjuncts(milp::model& m, const model::trajectory_vars& vars,
                                    const normal_form& spec, double margin,
                                    int extra_from = 1 << 30, double extra = 0) {
  std::vector<stl::formula> rest;
  for (const auto& c : spec.parts) {
    stl::interval w;
    const auto preds = box_predicates(c, w);
    if (preds.empty() || w.b > vars.steps) {
      rest.push_back(c);
      continue;
    }
    for (int k = w.a; k <= w.b; ++k)
      for (const auto& p : preds)
        for (int i = 0; i < stl::max_state_dims; ++i) {
          const double a = p.coefficient(i);
          if (a == 0.0) continue;
          auto& v = m.var(vars.state[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)]);
          const double mk = k >= extra_from ? margin + extra : margin;
          const double bound = (p.offset() + mk) / a;  // a·x − b ≥ margin
          if (a > 0)
            v.lower = std::max(v.lower, bound);
          else
            v.upper = std::min(v.upper, bound);
        }
  }
  return stl::conjunction(rest);
}

}  // namespace detail

/// The scenario's double integrator: dt, N = floor(T/dt), limits, start state, workspace.
inline model::double_integrator dynamics_of(const scenario& s) {
  model::double_integrator d;
  d.dt = s.dt;
  d.steps = s.steps();
  d.max_speed = s.max_speed;
  d.max_acceleration = s.max_acceleration;
  d.start_position = s.start;
  d.start_velocity = s.start_velocity;
  d.workspace = s.workspace;
  return d;
}

inline encode::options encoder_options(const options& o) {
  encode::options e;
  e.rho_min = asked_margin(o);
  if (o.fixed_past.cols() > 0 && o.future_margin > o.margin && o.robustness_weight <= 0)
    e.extra_from = static_cast<int>(o.fixed_past.cols()), e.extra = o.future_margin - o.margin;
  e.segment_safety = o.segment_safety;
  e.disjunctions = o.disjunctions;
  e.robustness_variable = o.robustness_weight > 0;
  return e;
}

/// Builds the planning MILP. Throws std::invalid_argument when the specification does not fit
/// the scenario (its horizon exceeds N, say, or its encoding passes
/// encode::default_encoding_budget rows and columns: encode/budget.hpp) and scenario_error for
/// an inconsistent scenario.
inline problem build_problem(const scenario& s, const normal_form& spec, const options& o) {
  if (!(o.margin >= 0) || !std::isfinite(o.margin) || !(o.cushion >= 0) ||
      !std::isfinite(o.cushion))
    throw std::invalid_argument("plan::options: margin and cushion must be finite and >= 0");
  if (!(o.future_margin >= 0) || !std::isfinite(o.future_margin))
    throw std::invalid_argument("plan::options: future_margin must be finite and >= 0");
  // The weight is an objective coefficient: milp/ranges.hpp bounds it.
  if (!(o.robustness_weight >= 0) || !(o.robustness_weight <= milp::max_coefficient))
    throw std::invalid_argument("plan::options: robustness_weight must be between 0 and 1e15");
  problem p;
  p.model.set_name(s.name.empty() ? "vernacopter" : s.name);
  p.dynamics = dynamics_of(s);
  p.dynamics.past = o.fixed_past;
  p.vars = model::add_dynamics(p.model, p.dynamics);
  const encode::options eo = encoder_options(o);
  const stl::formula encoded =
      o.robustness_weight > 0
          ? spec.spec
          : detail::bound_conjuncts(p.model, p.vars, spec, asked_bound_margin(o), eo.extra_from,
                                    eo.extra);
  // Nested windows multiply the encoding: refuse one past the budget before building it.
  encode::check_encoding_budget(encoded, p.vars.steps, eo);
  p.encoding = encode::encode(p.model, encoded, p.vars, eo);
  p.effort_columns = model::add_l1_acceleration_cost(p.model, p.vars);
  p.robustness_column = p.encoding.robustness_column;
  if (p.robustness_column >= 0) p.model.set_objective(p.robustness_column, -o.robustness_weight);
  return p;
}

/// The same for a formula.
inline problem build_problem(const scenario& s, const stl::formula& spec, const options& o = {}) {
  return build_problem(s, normal_form(spec), o);
}

}  // namespace vernacopter::plan
