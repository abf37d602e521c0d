#pragma once
/// \file
/// Solver machinery, internal: users call milp::solve (solve.hpp) on a model (model.hpp).
///
/// Primal heuristics run by branch and bound: rounding, LP diving with propagation, the
/// feasibility pump, and two large-neighbourhood searches (RINS, local branching) that hand a
/// restricted copy of the problem to a sub-MIP search the caller supplies (sub_mip_search).
///
/// The LP heuristics leave the LP as they found it (simplex snapshots) and offer candidates
/// through heuristic_context::submit, which rounds, polishes (re-solves the continuous part with
/// the integers fixed) and verifies against the original model before anything becomes the
/// incumbent.
///
/// Diving: repeatedly fix a batch of fractional integer columns (the ones a rule likes best),
/// propagate the fixings through the rows, re-solve the LP warm; on an infeasible or cut-off LP
/// retry the first column alone, then its other direction, then give up. Big-M planning models
/// profit from this: a binary the LP already pushes towards 1 selects a face or a goal time,
/// propagation fixes what the dynamics then imply, and the LP moves the path.

#include "propagate.hpp"
#include "pseudocost.hpp"
#include "simplex.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <vector>

namespace vernacopter::milp {

struct heuristic_context {
  const mip_problem& problem;
  simplex& lp;
  propagator& prop;
  const pseudocosts& pc;
  double integrality_tol = 1e-6;
  /// Offers a point; polish asks for the continuous part to be re-optimised with the integers
  /// fixed. Returns true when it became the incumbent.
  std::function<bool(const std::vector<double>&, bool polish)> submit;
  std::function<double()> cutoff;  ///< current objective cutoff (minimisation)
  std::chrono::steady_clock::time_point deadline;
};

enum class dive_rule { fractional, pseudocost, guided };

namespace detail {

inline bool is_fractional(double v, double tol) {
  return std::abs(v - std::round(v)) > tol;
}

/// Makes the LP's integer column bounds equal to lo/up.
inline void push_integer_bounds(const mip_problem& p, simplex& lp, const std::vector<double>& lo,
                                const std::vector<double>& up) {
  for (int j = 0; j < p.lp.cols; ++j)
    if (p.integer[j] && (lp.col_lower(j) != lo[j] || lp.col_upper(j) != up[j]))
      lp.set_col_bounds(j, lo[j], up[j]);
}

}  // namespace detail

/// Rounds every integer column of x to the nearest integer and offers the point for polishing.
inline bool rounding_heuristic(heuristic_context& ctx, const std::vector<double>& x) {
  std::vector<double> r = x;
  for (int j = 0; j < ctx.problem.lp.cols; ++j)
    if (ctx.problem.integer[j]) r[j] = std::round(r[j]);
  return ctx.submit(r, true);
}

/// One dive from the LP's current (solved) state under node bounds lo/up.
/// `guide` (for dive_rule::guided) is a point to dive towards, e.g. the incumbent.
inline bool dive(heuristic_context& ctx, std::vector<double> lo, std::vector<double> up,
                 dive_rule rule, long max_iterations, const std::vector<double>* guide = nullptr) {
  auto& lp = ctx.lp;
  const auto& p = ctx.problem;
  const auto snap = lp.save();
  const long it0 = lp.iterations();
  bool found = false;
  std::vector<double> x = lp.solution();
  struct cand {
    int j;
    bool up;
    double key;
  };
  std::vector<cand> cands;
  std::vector<int> changed;
  const int max_steps = 4 * p.num_integer() + 50;  // general integers may be fixed repeatedly
  for (int step = 0; step < max_steps; ++step) {
    if (lp.iterations() - it0 > max_iterations) break;
    if (std::chrono::steady_clock::now() > ctx.deadline) break;
    if (lp.objective() >= ctx.cutoff()) break;
    cands.clear();
    for (int j = 0; j < p.lp.cols; ++j) {
      if (!p.integer[j] || !detail::is_fractional(x[j], ctx.integrality_tol)) continue;
      double f = x[j] - std::floor(x[j]);
      switch (rule) {
        case dive_rule::fractional:
          cands.push_back({j, f >= 0.5, std::min(f, 1 - f)});
          break;
        case dive_rule::pseudocost: {
          double cd = ctx.pc.cost(j, false) * f, cu = ctx.pc.cost(j, true) * (1 - f);
          bool go_up = f > 0.7 || (f >= 0.3 && cu < cd);
          cands.push_back({j, go_up, go_up ? cu : cd});
          break;
        }
        case dive_rule::guided: {
          double g = guide ? (*guide)[j] : std::round(x[j]);
          cands.push_back({j, g > x[j], std::abs(g - x[j])});
          break;
        }
      }
    }
    if (cands.empty()) {
      found = ctx.submit(x, false);
      break;
    }
    std::stable_sort(cands.begin(), cands.end(),
                     [](const cand& a, const cand& b) { return a.key < b.key; });
    std::size_t batch = std::max<std::size_t>(1, cands.size() / 5);
    bool flipped = false, ok = false;
    const std::vector<double> lo0 = lo, up0 = up;
    for (int attempt = 0; attempt < 3 && !ok; ++attempt) {
      changed.clear();
      for (std::size_t k = 0; k < batch; ++k) {
        const auto& c = cands[k];
        bool go_up = flipped && k == 0 ? !c.up : c.up;
        if (go_up)
          lo[c.j] = std::ceil(x[c.j]);
        else
          up[c.j] = std::floor(x[c.j]);
        changed.push_back(c.j);
      }
      if (ctx.prop.propagate(lo, up, changed)) {
        detail::push_integer_bounds(p, lp, lo, up);
        lp_limits lim;
        lim.iterations = std::max(1L, max_iterations - (lp.iterations() - it0));
        lim.cutoff = ctx.cutoff();
        lim.deadline = ctx.deadline;
        lp_status st = lp.solve(lim);
        if (st == lp_status::optimal) {
          ok = true;
          break;
        }
        if (st != lp_status::infeasible && st != lp_status::cutoff) break;  // limit or trouble
      }
      lo = lo0;
      up = up0;
      detail::push_integer_bounds(p, lp, lo, up);
      if (batch > 1)
        batch = 1;
      else
        flipped = true;
    }
    if (!ok) break;
    x = lp.solution();
  }
  lp.restore(snap);
  return found;
}

/// Feasibility pump (with a fading share of the original objective): alternates between the
/// rounding of the LP point and the LP point closest (L1, over binaries) to that rounding;
/// flips the most-disagreeing binaries on a cycle.
inline bool feasibility_pump(heuristic_context& ctx, int rounds, long max_iterations) {
  auto& lp = ctx.lp;
  const auto& p = ctx.problem;
  const int n = p.lp.cols;
  const auto snap = lp.save();
  const long it0 = lp.iterations();
  std::vector<double> c0(static_cast<std::size_t>(n));
  double norm = 0.0;
  int nbin = 0;
  for (int j = 0; j < n; ++j) {
    c0[j] = lp.cost(j);
    norm += c0[j] * c0[j];
    nbin += p.integer[j] != 0;
  }
  norm = std::sqrt(norm);
  std::vector<double> x = lp.solution(), target(static_cast<std::size_t>(n)), c(c0.size());
  for (int j = 0; j < n; ++j) target[j] = std::round(x[j]);
  bool found = false;
  double alpha = norm > 0 ? 1.0 : 0.0;
  for (int round = 0; round < rounds && !found; ++round) {
    if (lp.iterations() - it0 > max_iterations) break;
    if (std::chrono::steady_clock::now() > ctx.deadline) break;
    alpha *= 0.9;
    for (int j = 0; j < n; ++j) {
      c[j] = norm > 0 ? alpha * c0[j] / norm * std::sqrt(double(std::max(nbin, 1))) : 0.0;
      if (!p.integer[j]) continue;
      double lo = lp.col_lower(j), up = lp.col_upper(j);
      if (target[j] <= lo)
        c[j] += 1.0 - alpha;
      else if (target[j] >= up)
        c[j] -= 1.0 - alpha;
    }
    lp.set_costs(c);
    lp_limits lim;
    lim.iterations = std::max(1L, max_iterations - (lp.iterations() - it0));
    lim.deadline = ctx.deadline;
    if (lp.solve(lim) != lp_status::optimal) break;
    x = lp.solution();
    bool integral = true;
    for (int j = 0; j < n && integral; ++j)
      if (p.integer[j] && detail::is_fractional(x[j], ctx.integrality_tol)) integral = false;
    if (integral) {
      found = ctx.submit(x, true);
      if (found) break;
    }
    // New target: the rounding; on a cycle flip the binaries farthest from it.
    bool same = true;
    std::vector<std::pair<double, int>> far;
    for (int j = 0; j < n; ++j) {
      if (!p.integer[j]) continue;
      double r = std::round(x[j]);
      if (r != target[j]) same = false;
      far.emplace_back(-std::abs(x[j] - target[j]), j);
      target[j] = r;
    }
    if (same) {
      std::sort(far.begin(), far.end());
      std::size_t flips =
          std::min<std::size_t>(far.size(), 10 + static_cast<std::size_t>(round % 20));
      for (std::size_t k = 0; k < flips; ++k) {
        int j = far[k].second;
        if (far[k].first == 0.0 && k > 0) break;
        double lo = lp.col_lower(j), up = lp.col_upper(j);
        target[j] = target[j] <= lo ? std::min(lo + 1, up) : std::max(up - 1, lo);
      }
    }
  }
  lp.set_costs(c0);
  lp.restore(snap);
  return found;
}

/// Searches a restricted copy of the problem (a sub-MIP) and offers its solutions as
/// incumbents; `tag` names the heuristic in the log. Returns true when the copy was searched to
/// the end (no better point is left in it).
using sub_mip_search = std::function<bool(const mip_problem& sub, char tag)>;

/// RINS: the integer columns where `x` (an LP point) and the incumbent agree are fixed and the
/// rest is searched, within the global bounds lo/up. Skipped (false) when fewer than 30 % or
/// all of them agree: the sub-MIP would be as hard as the problem, or empty.
inline bool rins(const mip_problem& p, const std::vector<double>& lo, const std::vector<double>& up,
                 const std::vector<double>& x, const std::vector<double>& incumbent,
                 const std::vector<int>& int_cols, const sub_mip_search& search) {
  mip_problem sub = p;
  sub.lp.col_lo = lo;
  sub.lp.col_up = up;
  std::size_t fixed = 0;
  for (int j : int_cols)
    if (std::abs(x[j] - incumbent[j]) < 0.1) {
      sub.lp.col_lo[j] = sub.lp.col_up[j] = incumbent[j];
      ++fixed;
    }
  if (fixed < int_cols.size() * 3 / 10 || fixed == int_cols.size()) return false;
  return search(sub, 'L');
}

/// Local branching: the binaries may differ from the incumbent in at most k places (one
/// added row). Skipped (false) when there are no more than 2k free binaries.
inline bool local_branching(const mip_problem& p, const std::vector<double>& lo,
                            const std::vector<double>& up, const std::vector<double>& incumbent,
                            const std::vector<int>& int_cols, int k, const sub_mip_search& search) {
  mip_problem sub = p;
  sub.lp.col_lo = lo;
  sub.lp.col_up = up;
  std::vector<int> idx;
  std::vector<double> val;
  double ones = 0.0;
  for (int j : int_cols) {
    if (lo[j] != 0.0 || up[j] != 1.0) continue;
    bool one = incumbent[j] > 0.5;
    idx.push_back(j);
    val.push_back(one ? -1.0 : 1.0);
    ones += one;
  }
  if (idx.size() <= static_cast<std::size_t>(2 * k)) return false;
  // Σ_{inc=1} (1 − z) + Σ_{inc=0} z ≤ k
  auto& lp = sub.lp;
  std::vector<int> start(lp.start.size()), index;
  std::vector<double> value;
  std::vector<double> coef(static_cast<std::size_t>(lp.cols), 0.0);
  for (std::size_t t = 0; t < idx.size(); ++t) coef[idx[t]] = val[t];
  for (int j = 0; j < lp.cols; ++j) {
    start[j] = static_cast<int>(index.size());
    for (int t = lp.start[j]; t < lp.start[j + 1]; ++t)
      index.push_back(lp.index[t]), value.push_back(lp.value[t]);
    if (coef[j] != 0.0) index.push_back(lp.rows), value.push_back(coef[j]);
  }
  start[lp.cols] = static_cast<int>(index.size());
  lp.start = std::move(start);
  lp.index = std::move(index);
  lp.value = std::move(value);
  lp.row_lo.push_back(-inf);
  lp.row_up.push_back(k - ones);
  ++lp.rows;
  return search(sub, 'K');
}

}  // namespace vernacopter::milp
