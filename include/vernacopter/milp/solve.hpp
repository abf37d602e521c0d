#pragma once
/// \file
/// The bundled solver's entry point.
///
///     milp::result r = milp::solve(model, options);
///
/// Linear models (continuous or mixed-integer): presolve (presolve.hpp), the root cut loop
/// (cut_loop.hpp; not for feasibility-only solves), then branch and bound (branch_and_bound.hpp)
/// on the dual simplex (simplex.hpp) over the presolved rows and the cuts; a model without
/// integer columns is a single root LP. Continuous models with a quadratic objective go to the
/// interior point QP solver (qp.hpp); mixed-integer quadratic models are rejected with
/// status::error.
///
/// Guarantees:
///   - any x returned (status optimal or feasible) keeps every bound and row of the ORIGINAL
///     model within options::feasibility_tolerance and is integral within
///     options::integrality_tolerance (model::check); a point that fails is never reported;
///   - objective and bound are in the model's sense (maximisation bounds are upper bounds);
///   - optimal: the gap is within options::relative_gap or options::absolute_gap; feasible: a
///     limit (time, nodes, feasibility_only) stopped the search with a solution; limit: it
///     stopped without one; infeasible / unbounded: proven (an unbounded relaxation of a MILP is
///     reported unbounded only after a feasible point is found); error: numerical trouble or an
///     unsupported model, with the reason in result::message;
///   - the model's initial solution, if feasible, is the first incumbent.

#include "branch_and_bound.hpp"
#include "cut_loop.hpp"
#include "deadline.hpp"
#include "model.hpp"
#include "options.hpp"
#include "presolve.hpp"
#include "ranges.hpp"
#include "result.hpp"
#if __has_include(<vernacopter/milp/qp.hpp>)
#include "qp.hpp"
#define VERNACOPTER_MILP_HAVE_QP 1
#endif

#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace vernacopter::milp {

namespace detail {

inline bool acceptable(const model& m, std::span<const double> x, const options& opt) {
  auto v = m.check(x);
  return std::max(v.bound, v.row) <= opt.feasibility_tolerance &&
         v.integrality <= opt.integrality_tolerance;
}

/// Presolve's infeasibility in the model's own names and bounds (it counts rows from 0).
inline std::string conflict_text(const model& m, const presolve_result& pre) {
  auto bounds = [](double lo, double up) {  // appended: a + chain trips g++ 12's -Wrestrict
    std::string b = "[";
    b += detail::format_number(lo);
    b += ", ";
    b += detail::format_number(up);
    b += ']';
    return b;
  };
  const int i = pre.conflict_row, j = pre.conflict_col;
  if (i >= 0 && i < m.num_rows() && j >= 0 && j < m.num_variables()) {
    const auto& r = m.constraint(i);
    const auto& v = m.var(j);
    return "infeasible: row '" + r.name + "' (bounds " + bounds(r.lower, r.upper) +
           ") has only column '" + v.name + "' left, and no value of '" + v.name +
           "' in its bounds " + bounds(v.lower, v.upper) +
           (v.type == var_type::continuous ? "" : ", integral,") +
           " meets it together with the other rows on '" + v.name + "' alone (presolve)";
  }
  if (i >= 0 && i < m.num_rows()) {
    const auto& r = m.constraint(i);
    return "infeasible: row '" + r.name + "' (bounds " + bounds(r.lower, r.upper) +
           ") cannot be met once the columns that presolve fixed are substituted";
  }
  if (j >= 0 && j < m.num_variables()) {
    const auto& v = m.var(j);
    return "infeasible: column '" + v.name + "' has no integer value in its bounds " +
           bounds(v.lower, v.upper);
  }
  return pre.message;
}

inline result verdict(status s, std::string message) {
  result r;
  r.status = s;
  r.message = std::move(message);
  return r;
}

}  // namespace detail

inline result solve(const model& m, const options& opt = {}) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  const double sense = m.sense() == objective_sense::maximize ? -1.0 : 1.0;

  // Coefficients beyond the arithmetic's range (ranges.hpp) are refused, not solved wrongly.
  if (auto why = coefficient_problem(m)) {
    auto r = detail::verdict(status::error, *why);
    r.seconds = seconds();
    return r;
  }
  if (m.has_quadratic()) {
    if (m.num_integer() > 0)
      return detail::verdict(status::error,
                             "solve: quadratic objectives with integer columns are not "
                             "supported (fix the integers and solve the QP)");
#ifdef VERNACOPTER_MILP_HAVE_QP
    return solve_qp(m, make_qp_options(opt));
#else
    return detail::verdict(status::error, "solve: no QP solver available for the quadratic term");
#endif
  }
  for (auto& v : m.variables())
    if (v.lower > v.upper || v.lower == inf || v.upper == -inf) {
      auto r = detail::verdict(status::infeasible, "variable '" + v.name + "' has empty bounds");
      r.seconds = seconds();
      return r;
    }
  for (auto& r : m.rows())
    if (r.lower > r.upper || r.lower == inf || r.upper == -inf) {
      auto res = detail::verdict(status::infeasible, "row '" + r.name + "' has empty bounds");
      res.seconds = seconds();
      return res;
    }

  // The initial solution, if feasible, is an incumbent from outside the search.
  std::vector<double> outside;
  double outside_obj = inf;
  bool has_outside = false;  // (not !outside.empty(): a model without columns has x = {})
  if (auto& x0 = m.initial_solution(); x0 && detail::acceptable(m, *x0, opt)) {
    outside = *x0;
    has_outside = true;
    outside_obj = sense * m.objective_value(outside);
  }

  const mip_problem full = mip_problem::from_model(m);
  const auto deadline = deadline_after(t0, opt.time_limit);  // huge limits: none (deadline.hpp)
  const presolve_result pre =
      presolve(full, opt.feasibility_tolerance, opt.integrality_tolerance, deadline);
  if (opt.verbosity >= 1) {
    std::ostream& log = opt.log ? *opt.log : std::clog;
    log << "milp: " << m.num_variables() << " columns (" << m.num_integer() << " integer), "
        << m.num_rows() << " rows, " << m.num_nonzeros()
        << " nonzeros; presolve: " << pre.removed_rows << " rows and " << pre.removed_cols
        << " columns removed, " << pre.tightened_bounds << " bounds and "
        << pre.tightened_coefficients << " coefficients tightened, " << pre.dual_fixed
        << " columns dual-fixed" << (pre.infeasible ? " (infeasible)" : "")
        << (pre.stopped_at_deadline ? " (stopped at the time limit)" : "") << '\n';
  }
  result res;
  auto finish = [&](result& r) {
    r.seconds = seconds();
    if (!r.has_solution()) r.x.clear();
    return r;
  };
  if (pre.infeasible && !has_outside) {
    res = detail::verdict(status::infeasible, detail::conflict_text(m, pre));
    return finish(res);
  }

  search_outcome out;
  if (!pre.infeasible) {
    search_settings s;
    s.opt = opt;
    s.start = t0;
    s.deadline = deadline;
    s.sense = sense;
    // Root cuts: the search runs on the presolved problem with the binding cuts appended.
    // (Not when any feasible point will do: cuts serve the bound.)
    cut_settings cs;
    cs.families = opt.feasibility_only ? "" : opt.cuts;
    cs.deadline = s.deadline;
    cs.sense = sense;
    const root_cut_outcome cuts = root_cuts(pre.reduced, cs);
    if (opt.verbosity >= 1 && !std::isnan(cuts.summary.bound_before)) {
      std::ostream& log = opt.log ? *opt.log : std::clog;
      if (opt.verbosity >= 2)
        for (auto& line : cuts.summary.round_lines) log << line << '\n';
      log << cuts.summary.text(sense) << '\n';
    }
    if (cuts.prob.lp.rows > pre.reduced.lp.rows) s.first_cut_row = pre.reduced.lp.rows;
    branch_and_bound bnb(cuts.prob, s, [&](const std::vector<double>& x) {
      return detail::acceptable(m, pre.expand(x), opt);
    });
    // The search uses the initial point (guided dives, RINS) when it maps into the reduced
    // space; otherwise it only looks for something better.
    bnb.set_root_basis(cuts.basis);
    if (has_outside && !bnb.try_incumbent(pre.restrict(outside), false, 'I'))
      bnb.set_cutoff(outside_obj);
    out = bnb.run();
  } else {
    out.status = status::infeasible;  // presolve found nothing better than the initial point
  }

  if (out.lp_unbounded) {
    // Unbounded relaxation: the MILP is unbounded exactly when it has a feasible point.
    if (m.num_integer() == 0) {
      res = detail::verdict(status::unbounded, "the LP is unbounded");
    } else {
      model feas = m;
      for (int j = 0; j < feas.num_variables(); ++j) feas.set_objective(j, 0.0);
      options fo = opt;
      fo.feasibility_only = true;
      fo.on_progress = nullptr;
      fo.stop_when = nullptr;
      fo.time_limit = std::max(0.0, opt.time_limit - seconds());
      result f = solve(feas, fo);
      if (f.has_solution())
        res = detail::verdict(status::unbounded,
                              "the LP relaxation is unbounded and a feasible point exists");
      else if (f.status == status::infeasible)
        res = detail::verdict(status::infeasible, "no integer feasible point exists");
      else
        res =
            detail::verdict(f.status == status::limit ? status::limit : status::error,
                            "the LP relaxation is unbounded; feasibility undecided: " + f.message);
    }
    res.nodes = out.nodes;
    res.lp_iterations = out.lp_iterations;
    return finish(res);
  }

  res.nodes = out.nodes;
  res.lp_iterations = out.lp_iterations;
  res.message = out.message;
  std::vector<double> x;
  double obj = inf;
  bool has_x = false;  // x may be empty and still a solution: a model without columns
  if (std::isfinite(out.objective)) {  // (the reduced problem may have no columns left)
    x = pre.expand(out.x);
    if (detail::acceptable(m, x, opt)) {
      has_x = true;
      obj = sense * m.objective_value(x);
      res.first_incumbent_seconds = out.first_incumbent_seconds;
    } else {
      x.clear();  // never report an unverified point
    }
  }
  if (has_outside && (!has_x || outside_obj <= obj)) {
    x = outside;
    has_x = true;
    obj = outside_obj;
    res.first_incumbent_seconds = 0.0;
  }
  status st = out.status;
  if (has_x) {
    if (st == status::infeasible) st = status::optimal;  // nothing beats the initial point
    if (st == status::limit || st == status::error) st = status::feasible;
  } else if (st == status::optimal || st == status::feasible) {
    st = status::error;
    res.message = "the solver's solution failed verification against the model";
  }
  res.status = st;
  if (has_x) {
    res.x = x;
    res.objective = sense * obj;
    double bound = std::min(out.bound, obj);
    if (st == status::optimal &&
        obj - bound > std::max(opt.absolute_gap, opt.relative_gap * std::abs(obj)))
      bound = obj;  // closed by the integral-objective rule: nothing lies strictly between
    res.bound = sense * bound;
    res.gap = relative_gap(obj, bound);
  } else if (std::isfinite(out.bound) && st != status::infeasible) {
    res.bound = sense * out.bound;
  }
  return finish(res);
}

}  // namespace vernacopter::milp
