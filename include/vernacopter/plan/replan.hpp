#pragma once
/// \file
/// Shrinking-horizon replanning (Raman et al. 2014): the flown samples 0..k fixed, the rest of
/// the plan re-solved from the flown state at k, against the same specification and windows.
///
///     plan::replan_result rr = plan::replan(scenario, spec, flown, previous, options);
///     if (rr.plan.status == plan::status::satisfied) fly(rr.plan.states);  // 0..k = flown
///
/// `flown`: 6 × (k+1), the states at the plan's samples 0..k (at its dt). The model is the
/// planner's (problem.hpp) with options::fixed_past = flown: the past samples are constants
/// without dynamics, the future follows the double integrator from the flown position and
/// velocity at k. ρ(spec, 0) is asked over past and future together, so the past's own
/// robustness caps the margin: the replan asks min(margin, the most any continuation can reach)
/// (stl::monitor's upper bound over the flown samples, positions in the workspace and
/// velocities within the speed limit afterwards). A past that no continuation can save
/// (upper < 0) is said so, without a solver.
///
/// Routes, fastest first:
///  1. the previous plan's choices: its MILP point (result::point) has the same columns as the
///     replan's model (the past only moves column bounds), so its binaries of the future —
///     which side of each box, which sample witnesses each goal — are fixed; those that share a
///     row with a state of the fixed past are left to the solver (the flown sample may have
///     crossed to another face's side), which settles them by propagation from the fixed
///     columns; then the QP polish (planner.hpp) finds the smoothest future with those choices.
///     Tried first with the margin asked for the future samples alone (options::future_margin,
///     then halfway down to the capped margin): a gust-pushed past caps what the whole formula
///     can keep, but the future can still keep clear of the faces by the margin the gusts need
///     (on the treasure hunt, once the key is behind, the rest of the flight keeps 0.285 m where
///     the key's deadline allowed the whole plan 0.07 m); then at the capped margin, at the
///     previous plan's margin, at half the margin and at zero (milliseconds each on the paper
///     scenes);
///  2. the planner itself with the past fixed (plan::solve, first plan only, no diagnosis, no
///     largest-margin search), within what is left of options::time_limit; at zero margin if
///     the margin leaves no plan. Its reach grid (the untils' deadlines, reach_grid.hpp) is
///     a tenth as fine as a first plan's (replan_grid_cells): the deadlines come from the
///     scene's start, the same for every replan, and the fine grid alone took 96 % of the
///     depot's replans by this route (0.6 to 0.9 s against a 0.2 s search cap).
/// A caller that takes a replan only if it beats the plan it flies (sim/replan.hpp) says what
/// that takes (replan_need); the margins of either route that cannot reach it are not tried,
/// and if none is left the replan answers at once (route "none", status limit).
/// The answer is verified like every plan: ρ(spec, 0) on past + future by the robustness
/// evaluator, satisfied only if ≥ 0.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../stl/monitor.hpp"
#include "../text/number.hpp"
#include "planner.hpp"

namespace vernacopter::plan {

/// What a replan must reach to be of use: robustness ≥ `robustness`, or ≥ robustness − slack
/// with a future that keeps more than `future_margin` (sim/replan.hpp takes a new plan on
/// these terms). A margin the replan asks is what its plan keeps, so margins that cannot
/// reach this are not tried. The default: any plan.
struct replan_need {
  double robustness = -std::numeric_limits<double>::infinity();
  double slack = 0;
  double future_margin = std::numeric_limits<double>::infinity();
  /// A plan of robustness `rho` whose future keeps `future` meets the need.
  bool met_by(double rho, double future) const {
    return rho >= robustness || (rho >= robustness - slack && future > future_margin);
  }
};

/// Reach-grid cells of the replans' planner route (tuning::grid_cells; see the file comment).
constexpr double replan_grid_cells = 1.5e4;

struct replan_result {
  result plan;  ///< samples 0..k are the flown ones
  /// "choices" (route 1, or its margins alone tried), "planner" (route 2), "none" (nothing
  /// tried: no margin could meet the need, or no time was left); empty when the past decides.
  std::string route;
  /// The most any continuation of the flown past can reach (the monitor's upper bound).
  double past_bound = std::numeric_limits<double>::quiet_NaN();
  int choice_tries = 0;  ///< route 1's margins tried
  /// The margin the plan's future samples keep (≥ plan.margin: see route 1).
  double future_margin = 0;
};

namespace detail {

/// The least the future's margin must exceed the whole formula's to be asked apart (m).
constexpr double future_step = 5e-3;

/// Bounds of the state over the whole flight for the monitor: the workspace and the speed
/// limit, widened to whatever the flown samples reached (a gust may push past either).
inline stl::state_bounds flight_bounds(const scenario& s, const Eigen::MatrixXd& flown) {
  stl::state_bounds b = stl::state_bounds::of(s.workspace);
  for (std::size_t i = 3; i < 6; ++i) b.lower[i] = -s.max_speed, b.upper[i] = s.max_speed;
  for (Eigen::Index k = 0; k < flown.cols(); ++k)
    for (std::size_t i = 0; i < 6; ++i) {
      const double x = flown(static_cast<Eigen::Index>(i), k);
      b.lower[i] = std::min(b.lower[i], x);
      b.upper[i] = std::max(b.upper[i], x);
    }
  return b;
}

/// The integer columns of `p` that share a row with a state column of samples 0..fixed−1.
inline std::vector<char> past_binaries(const problem& p, std::size_t fixed) {
  const auto n = static_cast<std::size_t>(p.model.num_variables());
  std::vector<char> past_state(n, 0), out(n, 0);
  for (std::size_t k = 0; k < fixed && k < p.vars.state.size(); ++k)
    for (int c : p.vars.state[k]) past_state[static_cast<std::size_t>(c)] = 1;
  for (const auto& r : p.model.rows()) {
    if (std::none_of(r.index.begin(), r.index.end(),
                     [&](int j) { return past_state[static_cast<std::size_t>(j)] != 0; }))
      continue;
    for (int j : r.index)
      if (p.model.var(j).type != milp::var_type::continuous) out[static_cast<std::size_t>(j)] = 1;
  }
  return out;
}

/// Route 1 at o.margin (see the file comment): nothing if the choices leave no plan there.
inline std::optional<candidate> plan_with_future_choices(const scenario& s,
                                                         const stl::formula& spec, const options& o,
                                                         const std::vector<double>& point,
                                                         const stopwatch& w, solver_stats& stats) {
  const normal_form nf(spec);
  std::optional<problem> p = problem_or_none(s, nf, o);
  if (!p || static_cast<std::size_t>(p->model.num_variables()) != point.size()) return std::nullopt;
  const std::vector<char> past = past_binaries(*p, static_cast<std::size_t>(o.fixed_past.cols()));
  for (int j = 0; j < p->model.num_variables(); ++j) {
    auto& v = p->model.var(j);
    if (v.type == milp::var_type::continuous || past[static_cast<std::size_t>(j)]) continue;
    v.lower = v.upper =
        std::clamp(std::round(point[static_cast<std::size_t>(j)]), v.lower, v.upper);
  }
  milp::options mo = milp_options(o);
  mo.feasibility_only = true;
  mo.verbosity = 0;
  mo.on_progress = nullptr;
  mo.time_limit = w.remaining();
  const milp::result mr = milp::solve(p->model, mo);
  stats.nodes += mr.nodes;
  stats.lp_iterations += mr.lp_iterations;
  if (!mr.has_solution()) return std::nullopt;
  options op = o;
  op.polish = true;
  solver_stats polish_stats;
  candidate c = polish(*p, nf, mr, op, mo, w, polish_stats);
  stats.polish_seconds += polish_stats.polish_seconds;
  stats.polished = polish_stats.polished;
  if (!(c.checked() >= o.margin)) return std::nullopt;
  return c;
}

}  // namespace detail

/// The most ρ(spec, 0) any continuation of `flown` (6 × (k+1)) can reach in `s`.
inline double past_bound(const scenario& s, const stl::formula& spec,
                         const Eigen::MatrixXd& flown) {
  stl::monitor m(spec, detail::flight_bounds(s, flown));
  for (Eigen::Index k = 0; k < flown.cols(); ++k) m.push(flown.col(k));
  return m.interval().upper;
}

/// Re-solves `spec` from the last sample of `flown` (see the file comment) at o.margin;
/// `previous` is the plan being flown (its point warm-starts route 1; any plan, or an empty
/// result); margins that cannot meet `need` are skipped. Throws std::invalid_argument for a
/// `flown` that is not 6 × (1..N+1) finite states.
inline replan_result replan(const scenario& s, const stl::formula& spec,
                            const Eigen::MatrixXd& flown, const result& previous, const options& o,
                            const replan_need& need = {}) {
  if (flown.rows() != 6 || flown.cols() < 1 || flown.cols() > s.steps() + 1 || !flown.allFinite())
    throw std::invalid_argument("replan: the flown past needs 6 rows of finite states, 1 to " +
                                std::to_string(s.steps() + 1) + " samples");
  const detail::stopwatch w{o.time_limit};
  replan_result out;
  out.plan.dt = s.dt;
  out.plan.steps = s.steps();
  out.plan.margin_asked = o.margin;
  out.past_bound = past_bound(s, spec, flown);
  auto done = [&]() -> replan_result& {
    out.plan.stats.seconds = w.elapsed();
    return out;
  };
  if (!(out.past_bound >= 0)) {
    out.plan.status = status::infeasible;
    out.plan.message =
        "the flown past already violates the specification: no continuation "
        "reaches robustness above " +
        std::to_string(out.past_bound);
    return done();
  }
  options base = o;
  base.fixed_past = flown;
  base.first_plan_only = true;
  base.diagnose = false;
  base.largest_margin = base.margin_fallback = false;
  // The past caps the margin; the cushion stays below what it leaves.
  const double cap = std::max(0.0, out.past_bound - 2 * o.cushion);
  const double margin = std::min(o.margin, cap);

  // Route 1: the previous plan's choices, down a short ladder of margins: first the margin
  // asked for the future samples alone (the past caps only the whole formula's), then the
  // whole plan's.
  if (!previous.point.empty()) {
    std::vector<std::pair<double, double>> ladder;  // (the formula's margin, the future's)
    if (o.margin > margin + detail::future_step) {
      ladder.emplace_back(margin, o.margin);
      ladder.emplace_back(margin, 0.5 * (o.margin + margin));
    }
    std::vector<double> plain{margin, 0.5 * margin, 0.0};
    if (previous.margin < margin) plain.push_back(previous.margin);
    std::sort(plain.begin(), plain.end(), std::greater<>());
    plain.erase(std::unique(plain.begin(), plain.end()), plain.end());
    for (double m : plain) ladder.emplace_back(m, m);
    for (const auto& [m, fm] : ladder) {
      if (w.remaining() <= 0) break;
      if (!need.met_by(m, fm)) continue;  // its plan keeps m: of no use to the caller
      options om = base;
      om.margin = m;
      om.future_margin = fm;
      ++out.choice_tries;
      if (auto c =
              detail::plan_with_future_choices(s, spec, om, previous.point, w, out.plan.stats)) {
        out.route = "choices";
        out.plan.margin = m;
        out.future_margin = fm;
        detail::verify(std::move(*c), out.plan);
        out.plan.message = "replanned from sample " + std::to_string(flown.cols() - 1) +
                           " with the previous plan's choices at margin " + std::to_string(m) +
                           (fm > m ? " (" + std::to_string(fm) + " for the future samples)" : "");
        return done();
      }
    }
  }
  // Route 2: the planner with the past fixed, at the margin, then at zero.
  base.tuning.grid_cells = std::min(base.tuning.grid_cells, replan_grid_cells);
  bool planned = false;
  for (double m : {margin, 0.0}) {
    if (w.remaining() <= 0.01) break;
    if (!need.met_by(m, m)) continue;
    planned = true;
    out.route = "planner";
    options om = base;
    om.margin = m;
    om.time_limit = w.remaining();
    result r = solve(s, spec, om);
    const bool ok = r.status == status::satisfied;
    r.stats.seconds = w.elapsed();
    r.margin = m;
    r.margin_asked = o.margin;
    out.future_margin = m;
    out.plan = std::move(r);
    if (ok || m == 0.0) break;
  }
  if (!planned) {  // out of time, or every margin left below the need
    const bool tried = out.choice_tries > 0;
    out.route = tried ? "choices" : "none";
    out.plan.status = status::limit;
    out.plan.message = std::string(tried ? "no plan with the previous plan's choices, and " : "") +
                       (w.remaining() <= 0.01 ? "no time left to replan"
                                              : "no margin left to try keeps the robustness "
                                                "needed (" +
                                                    text::format_fixed(need.robustness, 3) + " m)");
  }
  return done();
}

}  // namespace vernacopter::plan
