#pragma once
/// \file
/// Convex quadratic programs with continuous variables: the "QP polish" step of the planner.
///
///     minimise (or maximise)   offset + c·x + ½ xᵀQx
///     subject to               row_lo ≤ A x ≤ row_hi,   col_lo ≤ x ≤ col_hi
///
/// Q must be positive semidefinite for a minimisation (negative semidefinite for a
/// maximisation) on the columns that are not fixed; integer columns must be fixed (lo == hi)
/// unless qp_options::relax_integrality is set.
///
/// Algorithm: an infeasible primal-dual interior point method with Mehrotra's
/// predictor-corrector. Every inequality row gets a slack w (a_i·x − w_i = 0, w_i within the
/// row's bounds), so only variables carry bounds; the Newton system is reduced to the
/// quasi-definite augmented system
///
///     [ −(Q + Σx + ρI)   Aᵀ          ] [dx]
///     [  A               Σw⁻¹ + δI   ] [dy]
///
/// factorised by sparse LDLᵀ (Eigen's SimplicialLDLT, AMD ordering, pattern analysed once),
/// with small static regularisation ρ, δ removed again by iterative refinement. The problem is
/// equilibrated (Ruiz) first. Fixed columns are substituted out.
///
/// What the caller gets is a point that keeps every constraint: the interior point is unscaled,
/// clipped to the column bounds and checked with model::check against
/// qp_options::feasibility_tolerance (absolute). A point that fails the check is never returned
/// as a solution. If the method fails and a feasible hint is given (the MILP incumbent), the
/// hint is returned with status feasible. Infeasibility is decided by a phase-1 LP that
/// minimises the largest row violation, so an `infeasible` status comes with the violation
/// that cannot be avoided.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <ostream>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "interior_point.hpp"
#include "model.hpp"
#include "options.hpp"
#include "qp_options.hpp"
#include "result.hpp"

namespace vernacopter::milp {

namespace detail::qp {

/// Presolve outcome: a problem, or a verdict reached without one.
struct presolved {
  problem p;
  std::vector<double> x;  ///< model-sized; the values of fixed columns
  double sign = 1.0;      ///< +1 minimise, −1 maximise
  std::optional<result> verdict;
};

inline result make_verdict(status s, std::string msg) {
  result r;
  r.status = s;
  r.message = std::move(msg);
  return r;
}

/// Whether the symmetric matrix Q (both triangles) is positive semidefinite, up to a relative
/// tolerance: LDLᵀ of Q + εI has only positive pivots exactly when Q + εI is definite.
inline bool is_positive_semidefinite(const spmat& Q) {
  if (Q.nonZeros() == 0) return true;
  double qmax = 0.0;
  for (int k = 0; k < Q.outerSize(); ++k)
    for (spmat::InnerIterator it(Q, k); it; ++it) qmax = std::max(qmax, std::abs(it.value()));
  spmat S = Q;
  for (int j = 0; j < S.cols(); ++j) S.coeffRef(j, j) += 1e-9 * std::max(1.0, qmax);
  Eigen::SimplicialLDLT<spmat> f(S);
  if (f.info() != Eigen::Success) return false;
  return (f.vectorD().array() > 0.0).all();
}

inline presolved presolve(const model& mdl, const qp_options& opt) {
  presolved out;
  const int nm = mdl.num_variables();
  out.x.assign(static_cast<std::size_t>(nm), 0.0);
  out.sign = mdl.sense() == objective_sense::maximize ? -1.0 : 1.0;
  const double sg = out.sign;
  problem& p = out.p;

  // Columns that no constrained row and no quadratic term mention are set by their cost alone.
  std::vector<char> coupled(static_cast<std::size_t>(nm), 0);
  for (const auto& r : mdl.rows())
    if (r.lower > -inf || r.upper < inf)
      for (int j : r.index) coupled[static_cast<std::size_t>(j)] = 1;
  for (const auto& q : mdl.quadratic())
    coupled[static_cast<std::size_t>(q.i)] = coupled[static_cast<std::size_t>(q.j)] = 1;

  std::vector<int> internal(static_cast<std::size_t>(nm), -1);
  for (int j = 0; j < nm; ++j) {
    const auto& v = mdl.var(j);
    if (v.lower > v.upper) {
      out.verdict = make_verdict(status::infeasible, "column '" + v.name + "' has lower bound " +
                                                         std::to_string(v.lower) + " > upper " +
                                                         std::to_string(v.upper));
      return out;
    }
    if (v.lower == v.upper) {
      out.x[static_cast<std::size_t>(j)] = v.lower;
      continue;
    }
    if (v.type != var_type::continuous && !opt.relax_integrality) {
      out.verdict = make_verdict(
          status::error, "solve_qp: integer column '" + v.name + "' is not fixed (lower != upper)");
      return out;
    }
    if (!coupled[static_cast<std::size_t>(j)]) {
      const double c = sg * v.objective;
      const double x = c > 0.0 ? v.lower : c < 0.0 ? v.upper : std::clamp(0.0, v.lower, v.upper);
      if (!std::isfinite(x)) {
        out.verdict = make_verdict(status::unbounded, "column '" + v.name +
                                                          "' has a cost, no constraints and no "
                                                          "bound in the improving direction");
        return out;
      }
      out.x[static_cast<std::size_t>(j)] = x;
      continue;
    }
    internal[static_cast<std::size_t>(j)] = p.n++;
    p.col_of.push_back(j);
  }
  const auto n = static_cast<Eigen::Index>(p.n);
  p.c = vec::Zero(n);
  p.xl.resize(n);
  p.xu.resize(n);
  p.constant = sg * mdl.objective_offset();
  for (int k = 0; k < p.n; ++k) {
    const auto& v = mdl.var(p.col_of[static_cast<std::size_t>(k)]);
    p.c[k] = sg * v.objective;
    p.xl[k] = v.lower;
    p.xu[k] = v.upper;
  }
  for (int j = 0; j < nm; ++j)
    if (internal[static_cast<std::size_t>(j)] < 0)
      p.constant += sg * mdl.var(j).objective * out.x[static_cast<std::size_t>(j)];

  // Q restricted to the free columns; terms with fixed columns become linear or constant.
  std::vector<Eigen::Triplet<double>> qt;
  for (const auto& q : mdl.quadratic()) {
    const int a = internal[static_cast<std::size_t>(q.i)],
              b = internal[static_cast<std::size_t>(q.j)];
    const double v = sg * q.value;
    const double xa = out.x[static_cast<std::size_t>(q.i)],
                 xb = out.x[static_cast<std::size_t>(q.j)];
    if (q.i == q.j) {
      if (a >= 0)
        qt.emplace_back(a, a, v);
      else
        p.constant += 0.5 * v * xa * xa;
    } else if (a >= 0 && b >= 0) {
      qt.emplace_back(a, b, v);
      qt.emplace_back(b, a, v);
    } else if (a >= 0) {
      p.c[a] += v * xb;
    } else if (b >= 0) {
      p.c[b] += v * xa;
    } else {
      p.constant += v * xa * xb;
    }
  }
  p.Q.resize(n, n);
  p.Q.setFromTriplets(qt.begin(), qt.end());
  p.Q.prune(0.0);
  if (!is_positive_semidefinite(p.Q)) {
    out.verdict = make_verdict(
        status::error, std::string("solve_qp: the quadratic objective is not convex (Q is not ") +
                           (sg > 0 ? "positive" : "negative") +
                           " semidefinite on the unfixed columns)");
    return out;
  }

  // Rows: move fixed columns to the bounds, drop rows with nothing left to decide.
  std::vector<Eigen::Triplet<double>> at;
  std::vector<double> rl, ru;
  const double ftol = opt.feasibility_tolerance;
  for (int i = 0; i < mdl.num_rows(); ++i) {
    const auto& r = mdl.constraint(i);
    if (r.lower > r.upper) {
      out.verdict = make_verdict(status::infeasible, "row '" + r.name + "' has lower bound " +
                                                         std::to_string(r.lower) + " > upper " +
                                                         std::to_string(r.upper));
      return out;
    }
    double fixed = 0.0;
    bool any = false;
    for (std::size_t k = 0; k < r.index.size(); ++k) {
      const int j = r.index[k];
      if (internal[static_cast<std::size_t>(j)] < 0)
        fixed += r.value[k] * out.x[static_cast<std::size_t>(j)];
      else
        any = true;
    }
    if (!any) {
      if (fixed < r.lower - ftol || fixed > r.upper + ftol) {
        std::ostringstream s;
        s << "row '" << r.name << "' has only fixed columns and activity " << fixed << " outside ["
          << r.lower << ", " << r.upper << "]";
        out.verdict = make_verdict(status::infeasible, s.str());
        return out;
      }
      continue;
    }
    if (r.lower == -inf && r.upper == inf) continue;
    const int ri = p.m++;
    p.row_of.push_back(i);
    for (std::size_t k = 0; k < r.index.size(); ++k) {
      const int j = internal[static_cast<std::size_t>(r.index[k])];
      if (j >= 0) at.emplace_back(ri, j, r.value[k]);
    }
    rl.push_back(r.lower - fixed);
    ru.push_back(r.upper - fixed);
    if (r.lower == r.upper) ru.back() = rl.back();  // stays an equality after the shift
  }
  p.A.resize(p.m, n);
  p.A.setFromTriplets(at.begin(), at.end());
  p.rl = Eigen::Map<vec>(rl.data(), static_cast<Eigen::Index>(rl.size()));
  p.ru = Eigen::Map<vec>(ru.data(), static_cast<Eigen::Index>(ru.size()));
  p.col_scale = vec::Ones(n);
  p.row_scale = vec::Ones(p.m);
  return out;
}

/// Largest violation of rows and bounds (and integrality unless relaxed) by x.
inline double violation(const model& mdl, std::span<const double> x, const qp_options& opt) {
  const auto v = mdl.check(x);
  return opt.relax_integrality ? std::max(v.bound, v.row) : v.max();
}

/// Model-sized x from internal scaled columns, clipped to the column bounds.
inline std::vector<double> to_model(const model& mdl, const presolved& ps, const vec& xs) {
  std::vector<double> x = ps.x;
  for (int k = 0; k < ps.p.n; ++k) {
    const int j = ps.p.col_of[static_cast<std::size_t>(k)];
    const auto& v = mdl.var(j);
    x[static_cast<std::size_t>(j)] = std::clamp(xs[k] * ps.p.col_scale[k], v.lower, v.upper);
  }
  return x;
}

inline result solve(const model& mdl, const qp_options& opt, std::span<const double> hint,
                    bool phase1_allowed, clock::time_point start);

/// Phase 1: minimise t subject to row_lo − t ≤ a·x ≤ row_hi + t and the column bounds. The
/// optimum is the smallest largest row violation any point within the bounds can have.
inline std::pair<double, std::string> min_max_violation(const model& mdl, const qp_options& opt,
                                                        clock::time_point start) {
  model e(mdl.name() + "_phase1");
  for (const auto& v : mdl.variables())
    e.add_variable(v.name, var_type::continuous, v.lower, v.upper);
  const int t = e.add_continuous("__violation", 0.0, inf, 1.0);
  std::vector<int> idx;
  std::vector<double> val;
  for (const auto& r : mdl.rows()) {
    idx.assign(r.index.begin(), r.index.end());
    val.assign(r.value.begin(), r.value.end());
    idx.push_back(t);
    if (std::isfinite(r.lower)) {
      val.push_back(1.0);
      e.add_row(r.name + "_lo", r.lower, inf, idx, val);
      val.pop_back();
    }
    if (std::isfinite(r.upper)) {
      val.push_back(-1.0);
      e.add_row(r.name + "_hi", -inf, r.upper, idx, val);
    }
  }
  qp_options o = opt;
  o.relax_integrality = true;  // integer columns are fixed here or the caller relaxed them
  o.verbosity = std::max(0, opt.verbosity - 1);
  const result r = solve(e, o, {}, false, start);
  if (r.status != status::optimal) return {std::numeric_limits<double>::quiet_NaN(), r.message};
  // Name the row that attains the violation.
  const std::span<const double> x(r.x.data(), static_cast<std::size_t>(mdl.num_variables()));
  double worst = -inf;
  std::string name;
  for (const auto& row : mdl.rows()) {
    double a = 0.0;
    for (std::size_t k = 0; k < row.index.size(); ++k)
      a += row.value[k] * x[static_cast<std::size_t>(row.index[k])];
    const double viol = std::max(row.lower - a, a - row.upper);
    if (viol > worst) worst = viol, name = row.name;
  }
  return {r.x.back(), name};
}

inline result solve(const model& mdl, const qp_options& opt, std::span<const double> hint,
                    bool phase1_allowed, clock::time_point start) {
  std::ostream& os = opt.log ? *opt.log : std::clog;
  auto finish = [&](result r) {
    r.seconds = seconds_since(start);
    if (r.has_solution() && r.status == status::optimal && std::isfinite(r.bound))
      r.gap = relative_gap(r.objective, r.bound);
    if (opt.verbosity >= 1 && phase1_allowed)
      os << "qp: " << to_string(r.status) << " objective " << r.objective << " in "
         << r.lp_iterations << " iterations, " << r.seconds << " s"
         << (r.message.empty() ? "" : " (" + r.message + ")") << '\n';
    return r;
  };

  // The fallback: a hint that keeps every constraint, returned when nothing better exists.
  std::optional<result> fallback;
  std::string hint_note;
  if (!hint.empty()) {
    if (hint.size() != static_cast<std::size_t>(mdl.num_variables())) {
      hint_note = "; hint ignored (wrong size)";
    } else if (const double viol = violation(mdl, hint, opt); viol <= opt.feasibility_tolerance) {
      result h;
      h.status = status::feasible;
      h.x.assign(hint.begin(), hint.end());
      h.objective = mdl.objective_value(hint);
      fallback = std::move(h);
    } else {
      std::ostringstream s;
      s << "; hint ignored (violation " << viol << ")";
      hint_note = s.str();
    }
  }
  auto fail = [&](result r, long iterations) {
    r.lp_iterations = iterations;
    if (fallback && r.status != status::infeasible && r.status != status::unbounded) {
      result h = *fallback;
      h.lp_iterations = iterations;
      h.message = r.message + "; returning the feasible hint";
      return finish(std::move(h));
    }
    r.message += hint_note;
    r.x.clear();
    return finish(std::move(r));
  };

  presolved ps = presolve(mdl, opt);
  if (ps.verdict) {  // a verdict on the model itself: no hint can stand in for a solve
    ps.verdict->message += hint_note;
    return finish(std::move(*ps.verdict));
  }
  if (opt.scaling) equilibrate(ps.p);

  ipm_result ir;
  if (ps.p.n == 0) {
    ir.kind = outcome::optimal;
  } else {
    interior_point ipm(ps.p, opt, start);
    ir = ipm.run();
  }

  // Infeasible, or stuck while not yet feasible: let phase 1 decide.
  if (ir.kind == outcome::infeasible ||
      ((ir.kind == outcome::iteration_limit || ir.kind == outcome::numerical) && phase1_allowed)) {
    if (!phase1_allowed) return fail(make_verdict(status::error, ir.message), ir.iterations);
    auto [viol, row] = min_max_violation(mdl, opt, start);
    std::ostringstream s;
    if (std::isnan(viol)) {
      s << ir.message << "; phase 1 failed: " << row;
      return fail(make_verdict(status::error, s.str()), ir.iterations);
    }
    if (viol > opt.feasibility_tolerance) {
      s << "infeasible: every point within the column bounds violates some row by at least " << viol
        << " (e.g. row '" << row << "')";
      return fail(make_verdict(status::infeasible, s.str()), ir.iterations);
    }
    if (ir.kind == outcome::infeasible) {
      s << ir.message << ", but phase 1 finds the rows satisfiable (violation " << viol << ")";
      return fail(make_verdict(status::error, s.str()), ir.iterations);
    }
  }

  result r;
  r.lp_iterations = ir.iterations;
  switch (ir.kind) {
    case outcome::optimal:
      break;
    case outcome::unbounded:
      r.status = status::unbounded;
      break;
    case outcome::time_limit:
      r.status = status::limit;
      break;
    default:
      r.status = status::error;
      break;
  }
  if (ir.kind != outcome::optimal) {
    r.message = ir.message;
    // A point reached before a limit may still be better than the hint and feasible.
    if (ir.kind == outcome::time_limit || ir.kind == outcome::iteration_limit) {
      auto x = to_model(mdl, ps, ir.x);
      if (violation(mdl, x, opt) <= opt.feasibility_tolerance &&
          (!fallback || mdl.objective_value(x) * ps.sign < fallback->objective * ps.sign)) {
        r.status = status::feasible;
        r.objective = mdl.objective_value(x);
        r.x = std::move(x);
        return finish(std::move(r));
      }
    }
    return fail(std::move(r), ir.iterations);
  }

  r.x = ps.p.n ? to_model(mdl, ps, ir.x) : ps.x;
  if (const auto viol = mdl.check(r.x); violation(mdl, r.x, opt) > opt.feasibility_tolerance) {
    std::ostringstream s;
    s << "interior point converged but the point violates rows by " << viol.row << " and bounds by "
      << viol.bound << " (tolerance " << opt.feasibility_tolerance << ")";
    return fail(make_verdict(status::error, s.str()), ir.iterations);
  }
  r.status = status::optimal;
  r.message = ir.message;
  r.objective = mdl.objective_value(r.x);
  if (ps.p.n)
    r.bound = ps.sign * (ir.dobj / ps.p.cost_scale + ps.p.constant);
  else
    r.bound = r.objective;
  return finish(std::move(r));
}

}  // namespace detail::qp

/// Solves a model whose integer columns are all fixed (lower == upper) and whose Q is positive
/// semidefinite (negative semidefinite when maximising) on the unfixed columns.
///
/// Returns status optimal with x keeping every row and bound within
/// options.feasibility_tolerance (absolute); infeasible (with the unavoidable violation in the
/// message); unbounded; limit (time); error (non-convex Q, unfixed integer column, numerical
/// failure; the message says which). lp_iterations counts interior point iterations; bound is
/// the dual objective. If `feasible_hint` (a model-sized point, e.g. the MILP solution) keeps
/// every constraint within the tolerance, it is returned with status feasible whenever the
/// interior point method fails to deliver a checked optimum (a limit, numerical trouble, a
/// point that fails the check); never for infeasible, unbounded or a rejected model. Without
/// a hint, model::initial_solution() serves as one when set.
inline result solve_qp(const model& mdl, const qp_options& opt = {},
                       std::span<const double> feasible_hint = {}) {
  const auto start = detail::qp::clock::now();
  if (feasible_hint.empty() && mdl.initial_solution())
    feasible_hint = std::span<const double>(*mdl.initial_solution());
  return detail::qp::solve(mdl, opt, feasible_hint, true, start);
}

}  // namespace vernacopter::milp
