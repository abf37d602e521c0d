#pragma once
/// \file
/// Solver machinery, internal: users call milp::solve (solve.hpp) on a model (model.hpp).
///
/// Probing on binaries at the root: each binary z is set to 0 and to 1 in turn and the rows
/// are propagated (propagate.hpp) from the global bounds. What follows:
///   - a side that propagation proves empty fixes z to the other side (both empty: the problem
///     is infeasible, which probing leaves to the search to prove);
///   - a column whose bounds move on both sides keeps only their hull (x_j ≤ max(u0, u1));
///   - every column whose bound moves on either side gives an implication, kept for the
///     implied-bound cuts x_j ≤ u0 + (u1 − u0)·z and x_j ≥ l0 + (l1 − l0)·z (valid: at z = 0
///     and z = 1 they are the probed bounds). With z′ binary, z = 1 ⇒ z′ = 0 is the clique
///     cut z + z′ ≤ 1; for the planner's big-M rows x ≤ c + M(1 − z) the cut with x's
///     probed bound at z = 0 is the row with M tightened.
/// Fixings and hull bounds are propagated over all rows before the next probe, so later
/// probes start from them. The work is capped (row entries scanned, a deadline), and so is
/// the number of implications kept.

#include "cuts.hpp"
#include "problem.hpp"
#include "propagate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <vector>

namespace vernacopter::milp {

/// The bounds of column j with binary z at 0 and at 1 (the global ones where a side moved
/// nothing).
struct implication {
  int z = -1, j = -1;
  double lo0, up0, lo1, up1;
};

struct probing_result {
  std::vector<double> lo, up;  ///< global bounds after the fixings and hull bounds
  std::vector<implication> implied;
  int probed = 0, fixed = 0, tightened = 0;
  bool ran = false;  ///< false: nothing was changed (no binaries, or probing proved infeasible)
  double seconds = 0.0;
};

struct probing_limits {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  double max_seconds = 2.0;
  long work = 0;  ///< probes' work in all, in row entries; 0: 5000 passes over the matrix
  std::size_t max_implications = 200000;
};

/// Probing on every unfixed binary of p (see the file comment).
inline probing_result probe_binaries(const mip_problem& p, const probing_limits& lim = {}) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto stop =
      std::min(lim.deadline, t0 + std::chrono::duration_cast<clock::duration>(
                                      std::chrono::duration<double>(lim.max_seconds)));
  probing_result out;
  out.lo = p.lp.col_lo;
  out.up = p.lp.col_up;
  const int n = p.lp.cols;
  propagator prop(p);
  const long nnz = static_cast<long>(p.lp.index.size());
  const long budget = lim.work > 0 ? lim.work : 5000 * nnz + 100000;
  const long per_probe = 2 * nnz + 1000;
  long work = 0;
  std::vector<double>& glo = out.lo;
  std::vector<double>& gup = out.up;
  std::vector<double> wlo = glo, wup = gup;
  std::vector<int> moved[2];
  std::vector<double> mlo[2], mup[2];  // bounds of the moved columns on each side
  bool any = false;
  // Propagates a global change (a fixing, hull bounds) and resyncs the work bounds.
  auto commit = [&](std::vector<int> changed) {
    std::vector<int> t;
    if (!prop.propagate(glo, gup, changed, false, &t)) return false;
    for (int j : changed) wlo[j] = glo[j], wup[j] = gup[j];
    for (int j : t) wlo[j] = glo[j], wup[j] = gup[j];
    work += per_probe;
    any = true;
    return true;
  };
  for (int z = 0; z < n; ++z) {
    if (!p.integer[z] || glo[z] != 0.0 || gup[z] != 1.0) continue;
    if (clock::now() >= stop || work > budget) break;
    ++out.probed;
    bool feasible[2];
    for (int side = 0; side < 2; ++side) {
      auto& mv = moved[side];
      mv.clear();
      mlo[side].clear();
      mup[side].clear();
      wlo[z] = wup[z] = side;
      std::vector<int> t;
      const int zz[1] = {z};
      feasible[side] = prop.propagate(wlo, wup, zz, false, &t, per_probe);
      work += per_probe / 4;  // a probe touches a neighbourhood (the deadline bounds the rest)
      if (feasible[side])
        for (int j : t)
          if (j != z) mv.push_back(j);
      std::sort(mv.begin(), mv.end());
      mv.erase(std::unique(mv.begin(), mv.end()), mv.end());
      for (int j : mv) mlo[side].push_back(wlo[j]), mup[side].push_back(wup[j]);
      for (int j : t) wlo[j] = glo[j], wup[j] = gup[j];
      wlo[z] = glo[z], wup[z] = gup[z];
    }
    if (!feasible[0] && !feasible[1]) {  // infeasible: the search proves it
      out = probing_result{};
      out.seconds = std::chrono::duration<double>(clock::now() - t0).count();
      return out;
    }
    if (!feasible[0] || !feasible[1]) {
      glo[z] = gup[z] = feasible[1] ? 1.0 : 0.0;
      ++out.fixed;
      if (!commit({z})) {
        out = probing_result{};
        return out;
      }
      continue;
    }
    // Hull bounds, then the implications (with the hull as the global bound).
    std::vector<int> hull;
    std::size_t a = 0, b = 0;
    std::vector<implication> local;
    while (a < moved[0].size() || b < moved[1].size()) {
      const int j0 = a < moved[0].size() ? moved[0][a] : n;
      const int j1 = b < moved[1].size() ? moved[1][b] : n;
      const int j = std::min(j0, j1);
      const double l0 = j0 == j ? mlo[0][a] : glo[j], u0 = j0 == j ? mup[0][a] : gup[j];
      const double l1 = j1 == j ? mlo[1][b] : glo[j], u1 = j1 == j ? mup[1][b] : gup[j];
      if (j0 == j) ++a;
      if (j1 == j) ++b;
      const double hl = std::min(l0, l1), hu = std::max(u0, u1);
      bool h = false;
      if (hl > glo[j]) glo[j] = hl, h = true;
      if (hu < gup[j]) gup[j] = hu, h = true;
      if (h) hull.push_back(j), ++out.tightened;
      local.push_back({z, j, l0, u0, l1, u1});
    }
    for (auto& im : local)
      if (out.implied.size() < lim.max_implications) out.implied.push_back(im);
    if (!hull.empty() && !commit(hull)) {
      out = probing_result{};
      return out;
    }
  }
  out.ran = any || !out.implied.empty();
  out.seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return out;
}

/// Implied-bound cuts from the implications (probing_result) that x violates, at most
/// max_cuts, most violated first; lo/up are the global bounds the cuts are cleaned against.
inline std::vector<cut> implied_bound_cuts(std::span<const implication> implied,
                                           std::span<const double> x, std::span<const double> lo,
                                           std::span<const double> up, int max_cuts) {
  struct cand {
    double viol;
    cut c;
  };
  std::vector<cand> cands;
  for (const auto& im : implied) {
    const auto j = static_cast<std::size_t>(im.j), z = static_cast<std::size_t>(im.z);
    if (lo[z] == up[z]) continue;  // fixed since: a simple bound now
    const double u0 = std::min(im.up0, up[j]), u1 = std::min(im.up1, up[j]);
    const double l0 = std::max(im.lo0, lo[j]), l1 = std::max(im.lo1, lo[j]);
    // x_j − (u1 − u0) z ≤ u0 and −x_j + (l1 − l0) z ≤ −l0.
    for (int side = 0; side < 2; ++side) {
      cut c;
      c.family = 'i';
      if (side == 0) {
        if (!std::isfinite(u0) || !std::isfinite(u1) || u0 == u1) continue;
        c.index = {im.j, im.z};
        c.value = {1.0, -(u1 - u0)};
        c.rhs = u0;
      } else {
        if (!std::isfinite(l0) || !std::isfinite(l1) || l0 == l1) continue;
        c.index = {im.j, im.z};
        c.value = {-1.0, l1 - l0};
        c.rhs = -l0;
      }
      if (im.z < im.j) std::swap(c.index[0], c.index[1]), std::swap(c.value[0], c.value[1]);
      const double viol = c.activity(x) - c.rhs;
      if (viol <= 1e-6 * std::max(1.0, std::abs(c.rhs))) continue;
      if (!clean_cut(c, lo, up)) continue;
      const double eff = c.efficacy(x);
      if (eff <= 1e-6) continue;
      cands.push_back({eff, std::move(c)});
    }
  }
  std::stable_sort(cands.begin(), cands.end(),
                   [](const cand& a, const cand& b) { return a.viol > b.viol; });
  std::vector<cut> out;
  for (auto& c : cands) {
    if (static_cast<int>(out.size()) >= max_cuts) break;
    out.push_back(std::move(c.c));
  }
  return out;
}

}  // namespace vernacopter::milp
