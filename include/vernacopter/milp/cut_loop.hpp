#pragma once
/// \file
/// Solver machinery, internal: users call milp::solve (solve.hpp) on a model (model.hpp).
///
/// The root cut loop: solve the LP relaxation, separate cuts (cuts.hpp), add the good ones as
/// rows, re-solve warm (the old basis with the new rows' logicals basic is dual feasible), and
/// repeat while the bound moves. The result is the problem with the cuts that are binding at
/// the end appended as rows, which the search then uses everywhere (LPs, propagation, sub-MIPs):
/// the cuts are valid for every integer point, so the search space is unchanged.
///
/// The pool: candidates of a round are sorted by efficacy (distance cut off); one is taken
/// only if it is not nearly parallel (cosine above 0.98) to a cut taken before it in the same
/// round (a violated cut parallel to one already in the LP is stronger than it at this point:
/// on the planning models' degenerate LPs the bound moves only with these). Cuts age while their
/// row is slack and leave the LP after three slack rounds. Limits: at most max_rounds rounds, per
/// round at most max(20, rows/4) cuts, in all at most max(50, rows) cut rows, and the loop's LP
/// work at most 50 times the first root LP's (plus 5000 iterations), and under a time limit at
/// most 30 % of the time left. The loop stops when no cut is found, or when twenty rounds in a row
/// move the bound by less than 1e-4 of what the loop has gained so far.
///
/// With probing (family p, probing.hpp) the loop first probes the binaries: its fixings and
/// hull bounds become the column bounds of the problem the loop and the search run on, and
/// its implications are separated as implied-bound cuts in every round.

#include "cuts.hpp"
#include "probing.hpp"
#include "problem.hpp"
#include "simplex.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace vernacopter::milp {

/// What the root cut loop did, for the log and the benchmarks.
struct cut_summary {
  int rounds = 0;
  double bound_before = std::nan(""), bound_after = std::nan("");  ///< minimisation form
  std::array<int, 4> added{};  ///< per family (Gomory, MIR, cover, implied): cuts put into the LP
  std::array<int, 4> kept{};   ///< per family: cuts binding at the end (passed to the search)
  int probed = 0, probe_fixed = 0, probe_tightened = 0;  ///< probing: binaries, fixings, bounds
  long implications = 0;
  double probe_seconds = 0.0;
  std::vector<std::string> round_lines;  ///< one per round: what was added, the bound after
  long lp_iterations = 0;
  double seconds = 0.0;

  static int slot(char family) {
    return family == 'g' ? 0 : family == 'm' ? 1 : family == 'c' ? 2 : 3;
  }
  /// One line: families that fired, what they added and kept, the bound before and after
  /// (sense: −1 shows a maximisation model's bound in its own sense).
  std::string text(double sense) const {
    static constexpr const char* names[4] = {"gomory", "mir", "cover", "implied"};
    std::string s = "cuts: " + std::to_string(rounds) + " rounds";
    if (probed > 0) {
      char pb[160];
      std::snprintf(pb, sizeof pb,
                    ", probing %d binaries (%d fixed, %d bounds tightened, %ld implications, "
                    "%.3g s)",
                    probed, probe_fixed, probe_tightened, implications, probe_seconds);
      s += pb;
    }
    for (int f = 0; f < 4; ++f)
      if (added[static_cast<std::size_t>(f)] > 0)
        s += ", " + std::string(names[f]) + " " +
             std::to_string(added[static_cast<std::size_t>(f)]) + " (" +
             std::to_string(kept[static_cast<std::size_t>(f)]) + " kept)";
    char buf[96];
    std::snprintf(buf, sizeof buf, ", %ld LP iterations, %.3g s; root bound %.10g -> %.10g",
                  lp_iterations, seconds, sense * bound_before, sense * bound_after);
    return s + buf;
  }
};

struct cut_settings {
  std::string families = "gmc";  ///< g Gomory, m MIR, c cover, p probing (implied bounds)
  int max_rounds = 200;          ///< (plan2d_n40_o3_ev's bound still moves after 100)
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  double sense = 1.0;  ///< for the round lines only
};

struct root_cut_outcome {
  mip_problem prob;  ///< the problem with the binding cuts appended as rows
  lp_basis basis;    ///< an optimal basis of its LP (empty when the loop did not run)
  cut_summary summary;
};

namespace detail {

/// base with the cuts appended as rows (−inf ≤ Σ a x ≤ rhs).
inline lp_problem with_cuts(const lp_problem& base, const std::vector<cut>& cuts) {
  lp_problem p = base;
  if (cuts.empty()) return p;
  std::vector<int> count(static_cast<std::size_t>(p.cols), 0);
  for (auto& c : cuts)
    for (int j : c.index) ++count[static_cast<std::size_t>(j)];
  std::vector<int> start(static_cast<std::size_t>(p.cols) + 1, 0);
  for (int j = 0; j < p.cols; ++j)
    start[j + 1] = start[j] + (base.start[j + 1] - base.start[j]) + count[j];
  std::vector<int> index(static_cast<std::size_t>(start.back()));
  std::vector<double> value(index.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int j = 0; j < p.cols; ++j)
    for (int k = base.start[j]; k < base.start[j + 1]; ++k) {
      index[static_cast<std::size_t>(fill[j])] = base.index[k];
      value[static_cast<std::size_t>(fill[j]++)] = base.value[k];
    }
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    const int row = base.rows + static_cast<int>(c);
    for (std::size_t k = 0; k < cuts[c].index.size(); ++k) {
      const auto j = static_cast<std::size_t>(cuts[c].index[k]);
      index[static_cast<std::size_t>(fill[j])] = row;
      value[static_cast<std::size_t>(fill[j]++)] = cuts[c].value[k];
    }
    p.row_lo.push_back(-inf);
    p.row_up.push_back(cuts[c].rhs);
  }
  p.rows = base.rows + static_cast<int>(cuts.size());
  p.start = std::move(start);
  p.index = std::move(index);
  p.value = std::move(value);
  return p;
}

/// Cosine of the angle between two cuts (sorted indices).
inline double parallelism(const cut& a, const cut& b) {
  double dot = 0.0;
  std::size_t i = 0, k = 0;
  while (i < a.index.size() && k < b.index.size()) {
    if (a.index[i] < b.index[k])
      ++i;
    else if (a.index[i] > b.index[k])
      ++k;
    else
      dot += a.value[i++] * b.value[k++];
  }
  const double na = a.norm(), nb = b.norm();
  return na > 0 && nb > 0 ? dot / (na * nb) : 0.0;
}

}  // namespace detail

/// The root cut loop on p (see the file comment).
inline root_cut_outcome root_cuts(const mip_problem& original, const cut_settings& s) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool use_p = s.families.find('p') != std::string::npos;
  probing_result pr;
  if (use_p && original.num_integer() > 0 && original.lp.rows > 0) {
    probing_limits pl;
    pl.deadline = s.deadline;
    pr = probe_binaries(original, pl);
  }
  mip_problem probed;
  if (pr.ran) {
    probed = original;
    probed.lp.col_lo = pr.lo;
    probed.lp.col_up = pr.up;
  }
  const mip_problem& p = pr.ran ? probed : original;
  root_cut_outcome out{p, {}, {}};
  out.summary.probed = pr.probed;
  out.summary.probe_fixed = pr.fixed;
  out.summary.probe_tightened = pr.tightened;
  out.summary.implications = static_cast<long>(pr.implied.size());
  out.summary.probe_seconds = pr.seconds;
  const auto& base = p.lp;
  const int n = base.cols, m0 = base.rows;
  if (s.families.empty() || p.num_integer() == 0 || m0 == 0) return out;
  const cut_problem cp(p, base.col_lo, base.col_up);
  std::vector<char> row_integral(static_cast<std::size_t>(m0), 1);
  for (int i = 0; i < m0; ++i)
    for (int k = cp.rstart[i]; k < cp.rstart[i + 1]; ++k)
      if (!p.integer[static_cast<std::size_t>(cp.rindex[k])] ||
          !detail::integral_value(cp.rvalue[k]))
        row_integral[static_cast<std::size_t>(i)] = 0;
  const bool use_g = s.families.find('g') != std::string::npos;
  const bool use_m = s.families.find('m') != std::string::npos;
  const bool use_c = s.families.find('c') != std::string::npos;

  lp_limits lim;
  lim.deadline = s.deadline;
  // Under a time limit the loop takes at most 30 % of what is left: the search needs the rest.
  auto loop_end = s.deadline;
  if (s.deadline != std::chrono::steady_clock::time_point::max()) {
    const auto now = std::chrono::steady_clock::now();
    if (s.deadline > now) loop_end = now + (s.deadline - now) * 3 / 10;
  }
  auto lp = std::make_unique<simplex>(base);
  if (lp->solve(lim) != lp_status::optimal) return out;
  const long first_iters = lp->iterations();
  long iters = first_iters;
  const long budget = 50 * first_iters + 5000;
  auto& sum = out.summary;
  sum.bound_before = sum.bound_after = lp->objective();
  std::vector<cut> active;
  std::vector<int> age;
  std::vector<char> active_family;
  lp_basis best_basis = lp->basis();
  std::vector<cut> best_cuts;
  const int per_round = std::max(20, m0 / 4), most = std::max(50, m0);
  int stalls = 0;
  for (int round = 0; round < s.max_rounds; ++round) {
    if (std::chrono::steady_clock::now() >= loop_end || iters > budget) break;
    const auto x = lp->solution();
    bool fractional = false;
    for (int j = 0; j < n && !fractional; ++j)
      fractional = p.integer[static_cast<std::size_t>(j)] &&
                   !detail::integral_value(x[static_cast<std::size_t>(j)], 1e-6);
    if (!fractional) break;
    std::vector<double> act(static_cast<std::size_t>(m0), 0.0);
    for (int i = 0; i < m0; ++i)
      for (int k = cp.rstart[i]; k < cp.rstart[i + 1]; ++k)
        act[static_cast<std::size_t>(i)] +=
            cp.rvalue[k] * x[static_cast<std::size_t>(cp.rindex[k])];
    // Candidates from each family.
    std::vector<cut> cands;
    if (use_g) {
      std::vector<int> rs{0}, ri;
      std::vector<double> rv;
      for (auto& c : active) {
        ri.insert(ri.end(), c.index.begin(), c.index.end());
        rv.insert(rv.end(), c.value.begin(), c.value.end());
        rs.push_back(static_cast<int>(ri.size()));
      }
      auto g = gomory_cuts(*lp, cp, row_integral, x, 2 * per_round, rs, ri, rv);
      cands.insert(cands.end(), g.begin(), g.end());
    }
    if (use_m) {
      auto mc = mir_cuts(cp, x, act, 2 * per_round);
      cands.insert(cands.end(), mc.begin(), mc.end());
    }
    if (use_c) {
      auto cc = cover_cuts(cp, x, 2 * per_round);
      cands.insert(cands.end(), cc.begin(), cc.end());
    }
    if (use_p) {
      auto ic = implied_bound_cuts(pr.implied, x, base.col_lo, base.col_up, 2 * per_round);
      cands.insert(cands.end(), ic.begin(), ic.end());
    }
    // Selection: efficacy order, parallelism filter, limits.
    std::vector<double> eff(cands.size());
    for (std::size_t k = 0; k < cands.size(); ++k) eff[k] = cands[k].efficacy(x);
    std::vector<std::size_t> order(cands.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return eff[a] > eff[b]; });
    // Aging first, so that room is made for the new cuts.
    std::vector<cut> next;
    std::vector<int> next_age;
    lp_basis old = lp->basis();
    std::vector<var_status> st(old.status.begin(), old.status.begin() + n + m0);
    for (std::size_t c = 0; c < active.size(); ++c) {
      const int jl = n + m0 + static_cast<int>(c);
      const bool slack = old.status[static_cast<std::size_t>(jl)] == var_status::basic &&
                         active[c].activity(x) < active[c].rhs - 1e-6;
      const int a = slack ? age[c] + 1 : 0;
      if (a >= 3 && old.status[static_cast<std::size_t>(jl)] == var_status::basic) continue;
      next.push_back(active[c]);
      next_age.push_back(a);
      st.push_back(old.status[static_cast<std::size_t>(jl)]);
    }
    std::array<int, 4> round_added{};
    const std::size_t first_new = next.size();
    std::vector<cut> fresh;
    for (std::size_t k : order) {
      if (static_cast<int>(fresh.size()) >= per_round ||
          static_cast<int>(first_new + fresh.size()) >= most)
        break;
      if (eff[k] < 1e-5) break;
      // Only against this round's cuts: a violated cut nearly parallel to one in the LP is a
      // different, stronger one at this point (the planning models' degenerate LPs need these).
      bool parallel = false;
      for (const cut& t : fresh)
        if (!parallel && detail::parallelism(cands[k], t) > 0.98) parallel = true;
      if (parallel) continue;
      fresh.push_back(cands[k]);
    }
    if (fresh.empty()) break;
    for (auto& c : fresh) {
      ++round_added[static_cast<std::size_t>(cut_summary::slot(c.family))];
      next.push_back(c);
      next_age.push_back(0);
      st.push_back(var_status::basic);
    }
    auto trial = std::make_unique<simplex>(detail::with_cuts(base, next));
    trial->set_basis(lp_basis{st});
    const long before = trial->iterations();
    const lp_status rs = trial->solve(lim);
    iters += trial->iterations() - before;
    if (rs != lp_status::optimal) break;  // keep the last good LP (numerics, or time)
    const double z_old = sum.bound_after, z = trial->objective();
    lp = std::move(trial);
    active = std::move(next);
    age = std::move(next_age);
    ++sum.rounds;
    for (int f = 0; f < 4; ++f)
      sum.added[static_cast<std::size_t>(f)] += round_added[static_cast<std::size_t>(f)];
    sum.bound_after = std::max(sum.bound_after, z);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "cut round %d: +%d gomory +%d mir +%d cover +%d implied, bound %.10g", sum.rounds,
                  round_added[0], round_added[1], round_added[2], round_added[3], s.sense * z);
    sum.round_lines.emplace_back(buf);
    // A stall: the round moved the bound by less than 1e-4 of what the loop gained
    // (measured against 1e-6 of the bound's size while the gain is still tiny).
    const double moved = z - z_old;
    const double gained = std::max(z - sum.bound_before, 1e-6 * std::max(1.0, std::abs(z)));
    stalls = moved < 1e-4 * gained ? stalls + 1 : 0;
    if (stalls >= 20) break;
  }
  sum.lp_iterations = iters;
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (active.empty()) return out;
  // Pass on only the cuts binding at the end (their logical nonbasic).
  lp_basis fin = lp->basis();
  std::vector<var_status> st(fin.status.begin(), fin.status.begin() + n + m0);
  std::vector<cut> keep;
  for (std::size_t c = 0; c < active.size(); ++c) {
    const auto v = fin.status[static_cast<std::size_t>(n + m0) + c];
    if (v == var_status::basic) continue;
    keep.push_back(active[c]);
    st.push_back(v);
    ++sum.kept[static_cast<std::size_t>(cut_summary::slot(active[c].family))];
  }
  out.prob.lp = detail::with_cuts(base, keep);
  out.basis = lp_basis{st};
  return out;
}

}  // namespace vernacopter::milp
