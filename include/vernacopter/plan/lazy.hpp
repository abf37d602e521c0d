#pragma once
/// \file
/// Lazy avoidance constraints: the planner's way to its first plan.
///
/// Most of the binaries of a planning MILP come from `G[a,b] outside(box)` conjuncts (one
/// choice of face per obstacle and step), yet at any moment the drone is near few obstacles.
/// So the first plan is found by constraint generation: solve with those conjuncts enforced at
/// no step, look at where the path violates them, enforce them there (and a few steps around),
/// solve again, until the path violates none. Each round solves a relaxation of the real
/// problem, so an infeasible round proves the specification infeasible, and the last round's
/// path satisfies every conjunct at every step — it is then a feasible point of the full model,
/// which the planner completes and hands to the solver as its first incumbent.
///
/// With segment safety the last of those rounds is the hard one: the path has to turn every
/// corner with a sample on the far side, and a search over all remaining choices at once is
/// slow. So the planner first asks only the samples to be safe (a relaxation, and fast), then
/// repairs that path: each segment it already keeps safe is *committed* to an alternative that
/// holds at both of its ends (a convex constraint, no binary), and only the steps around an
/// unsafe segment keep their choice. That small MILP's answer is a plan of the full model. The
/// commitments restrict rather than relax, so if that MILP is infeasible the free
/// neighbourhood is widened, and in the end the plain rounds take over.
///
/// A conjunct is lazy when it is `G[a,b] ψ` with ψ a disjunction whose alternatives are
/// predicates or conjunctions of predicates (convex sets): `outside(box)`, or unions of
/// half-spaces. A step k is satisfied when some alternative holds at k with the required
/// margin, and (with segment safety) the segment k → k+1 when one alternative holds at both
/// ends, exactly what the encoder demands of the steps it enforces.

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/nnf.hpp"
#include "normal_form.hpp"

namespace vernacopter::plan {

/// A lazy conjunct and the steps at which it is enforced so far.
struct lazy_conjunct {
  stl::formula body;  ///< ψ
  stl::interval window;
  std::vector<std::vector<stl::predicate>> alternatives;  ///< ψ's disjuncts as conjunctions
  std::vector<bool> enforced;                             ///< per step a..b
  /// Per segment a+i → a+i+1: the alternative both its ends are held to, or −1.
  std::vector<int> committed;

  /// Step i lies in committed convex sets on every side it has a segment: it needs no choice.
  bool held(int i) const {
    const int m = static_cast<int>(committed.size());
    const bool left = i > 0 && committed[static_cast<std::size_t>(i) - 1] >= 0;
    const bool right = i < m && committed[static_cast<std::size_t>(i)] >= 0;
    return (left || right) && (left || i == 0) && (right || i == m);
  }
};

/// Splits a specification into lazy conjuncts and the rest (both in negation normal form).
struct lazy_split {
  std::vector<lazy_conjunct> lazy;
  std::vector<stl::formula> rest;
};

namespace detail {

/// ψ's alternatives if ψ is a disjunction of predicates / conjunctions of predicates.
inline bool convex_alternatives(const stl::formula& psi,
                                std::vector<std::vector<stl::predicate>>& out) {
  const auto* d =
      std::get_if<stl::nodes::disjunction<std::vector<stl::formula>>>(&psi.node().value);
  if (!d || d->children.size() < 2) return false;
  for (const auto& c : d->children) {
    std::vector<stl::predicate> conj;
    if (const auto* p = std::get_if<stl::predicate>(&c.node().value)) {
      conj.push_back(*p);
    } else if (const auto* k = std::get_if<stl::nodes::conjunction<std::vector<stl::formula>>>(
                   &c.node().value)) {
      for (const auto& x : k->children) {
        const auto* p2 = std::get_if<stl::predicate>(&x.node().value);
        if (!p2) return false;
        conj.push_back(*p2);
      }
    } else {
      return false;
    }
    out.push_back(std::move(conj));
  }
  return true;
}

/// Value of an alternative (the min of its predicates) at sample k.
inline double alternative_value(const std::vector<stl::predicate>& alt, const Eigen::MatrixXd& st,
                                Eigen::Index k) {
  double v = std::numeric_limits<double>::infinity();
  for (const auto& p : alt) v = std::min(v, p.value([&](int i) { return st(i, k); }));
  return v;
}

}  // namespace detail

inline lazy_split split_lazy(const normal_form& spec) {
  lazy_split out;
  const std::vector<stl::formula>& parts = spec.parts;
  auto take = [&](const stl::formula& body, stl::interval window) {
    lazy_conjunct l;
    if (!detail::convex_alternatives(body, l.alternatives)) return false;
    l.body = body;
    l.window = window;
    l.enforced.assign(static_cast<std::size_t>(window.width() + 1), false);
    l.committed.assign(static_cast<std::size_t>(window.width()), -1);
    out.lazy.push_back(std::move(l));
    return true;
  };
  for (const auto& f : parts) {
    const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&f.node().value);
    if (!g) {
      out.rest.push_back(f);
      continue;
    }
    // G distributes over ∧: `G (outside(A) & outside(B))`, as people group their avoidances,
    // is one lazy conjunct per avoidance, the rest of the group kept whole.
    const auto* group =
        std::get_if<stl::nodes::conjunction<std::vector<stl::formula>>>(&g->child.node().value);
    if (!group) {
      if (!take(g->child, g->window)) out.rest.push_back(f);
      continue;
    }
    std::vector<stl::formula> kept;
    for (const auto& c : group->children)
      if (!take(c, g->window)) kept.push_back(c);
    if (kept.size() == group->children.size())
      out.rest.push_back(f);
    else if (!kept.empty())
      out.rest.push_back(stl::always(stl::conjunction(std::move(kept)), g->window.a, g->window.b));
  }
  return out;
}

/// The same for a formula (its normal form's parts).
inline lazy_split split_lazy(const stl::formula& spec) {
  return split_lazy(normal_form(spec));
}

/// The specification with each lazy conjunct enforced at its enforced steps only: runs of
/// enforced steps become `G[s,e] ψ`, runs of segments committed to one alternative
/// `G[s,e+1]` of that alternative's conjunction. An enforced step between two committed
/// segments already lies in a convex set and needs no choice.
inline stl::formula relaxed_spec(const lazy_split& s) {
  std::vector<stl::formula> parts = s.rest;
  for (const auto& l : s.lazy) {
    const int n = static_cast<int>(l.enforced.size());
    auto chooses = [&](int i) { return l.enforced[static_cast<std::size_t>(i)] && !l.held(i); };
    for (int i = 0; i < n;) {
      if (!chooses(i)) {
        ++i;
        continue;
      }
      int j = i;
      while (j + 1 < n && chooses(j + 1)) ++j;
      parts.push_back(stl::always(l.body, l.window.a + i, l.window.a + j));
      i = j + 1;
    }
    const int m = static_cast<int>(l.committed.size());
    for (int i = 0; i < m;) {
      const int alt = l.committed[static_cast<std::size_t>(i)];
      if (alt < 0) {
        ++i;
        continue;
      }
      int j = i;
      while (j + 1 < m && l.committed[static_cast<std::size_t>(j) + 1] == alt) ++j;
      std::vector<stl::formula> conj;
      for (const auto& p : l.alternatives[static_cast<std::size_t>(alt)]) conj.emplace_back(p);
      parts.push_back(stl::always(stl::conjunction(conj), l.window.a + i, l.window.a + j + 1));
      i = j + 1;
    }
  }
  return stl::conjunction(parts);
}

/// Marks the steps (and segments, with segment safety) of `states` that violate a lazy
/// conjunct, widened by `spread` steps on each side, as enforced. A step passes when some
/// alternative's value is at least `threshold`. Returns the number of newly enforced steps.
inline int enforce_violations(lazy_split& s, const Eigen::MatrixXd& states, double threshold,
                              bool segment_safety, int spread) {
  int added = 0;
  for (auto& l : s.lazy) {
    const int a = l.window.a;
    const int n = static_cast<int>(l.enforced.size());
    const int last = static_cast<int>(states.cols()) - 1;
    std::vector<bool> bad(static_cast<std::size_t>(n), false);
    for (int i = 0; i < n && a + i <= last; ++i) {
      const int k = a + i;
      bool sample = false, segment = !segment_safety || i + 1 >= n || k + 1 > last;
      for (const auto& alt : l.alternatives) {
        const double here = detail::alternative_value(alt, states, k);
        if (here >= threshold) {
          sample = true;
          if (!segment && detail::alternative_value(alt, states, k + 1) >= threshold)
            segment = true;
        }
      }
      if (!sample) bad[static_cast<std::size_t>(i)] = true;
      if (!segment) bad[static_cast<std::size_t>(i)] = bad[static_cast<std::size_t>(i) + 1] = true;
    }
    for (int i = 0; i < n; ++i) {
      if (!bad[static_cast<std::size_t>(i)]) continue;
      for (int j = std::max(0, i - spread); j <= std::min(n - 1, i + spread); ++j)
        if (!l.enforced[static_cast<std::size_t>(j)]) {
          l.enforced[static_cast<std::size_t>(j)] = true;
          ++added;
        }
    }
  }
  return added;
}

/// A stronger specification for a first plan: each top-level `φ U[a,b] ψ` becomes
/// `G[0,b] φ ∧ F[a,b] ψ`. Every witness j ≤ b then has φ on [0, j], so a plan of the result
/// is a plan of `spec`; the converse fails (φ may not hold after the witness), so its
/// infeasibility proves nothing. The gain: with φ an avoidance, G[0,b] φ is lazy.
/// nullopt if `spec` has no such until.
inline std::optional<stl::formula> strengthen_untils(const stl::formula& spec) {
  std::vector<stl::formula> parts = stl::conjuncts_of(stl::to_nnf(spec));
  bool changed = false;
  for (auto& f : parts)
    if (const auto* u =
            std::get_if<stl::nodes::until<stl::formula, stl::formula>>(&f.node().value)) {
      f = stl::conjunction({stl::always(u->left, 0, u->window.b),
                            stl::eventually(u->right, u->window.a, u->window.b)});
      changed = true;
    }
  if (!changed) return std::nullopt;
  return stl::conjunction(parts);
}

/// Drops every commitment: the rounds are relaxations again.
inline void clear_commitments(lazy_split& s) {
  for (auto& l : s.lazy) std::fill(l.committed.begin(), l.committed.end(), -1);
}

/// The neighbourhoods of the repair (see the file comment) and of the improvement: a segment
/// is *loose* when no alternative keeps both its ends at `threshold` (unsafe), or, with
/// `near` > `threshold`, when the best one keeps less than `near` (it passes close to the
/// box). The steps within `spread` of a loose segment are enforced and left free; every
/// other segment is committed to its alternative with the largest margin. Returns the number
/// of loose segments (0 with `near` = `threshold`: the path is already a plan).
inline int commit_segments(lazy_split& s, const Eigen::MatrixXd& states, double threshold,
                           int spread, double near = -std::numeric_limits<double>::infinity()) {
  int loose = 0;
  for (auto& l : s.lazy) {
    const int a = l.window.a;
    const int m = static_cast<int>(l.committed.size());
    const int last = static_cast<int>(states.cols()) - 1;
    std::vector<int> best(static_cast<std::size_t>(m), -1);
    std::vector<bool> free(static_cast<std::size_t>(m) + 1, false);
    for (int i = 0; i < m && a + i + 1 <= last; ++i) {
      double margin = -std::numeric_limits<double>::infinity();
      for (std::size_t q = 0; q < l.alternatives.size(); ++q) {
        const double v = std::min(detail::alternative_value(l.alternatives[q], states, a + i),
                                  detail::alternative_value(l.alternatives[q], states, a + i + 1));
        if (v >= threshold && v > margin) {
          margin = v;
          best[static_cast<std::size_t>(i)] = static_cast<int>(q);
        }
      }
      if (best[static_cast<std::size_t>(i)] >= 0 && margin >= near) continue;
      ++loose;
      for (int j = std::max(0, i - spread); j <= std::min(m, i + 1 + spread); ++j)
        free[static_cast<std::size_t>(j)] = l.enforced[static_cast<std::size_t>(j)] = true;
    }
    for (int i = 0; i < m; ++i)
      l.committed[static_cast<std::size_t>(i)] =
          free[static_cast<std::size_t>(i)] && free[static_cast<std::size_t>(i) + 1]
              ? -1
              : best[static_cast<std::size_t>(i)];
  }
  return loose;
}

}  // namespace vernacopter::plan
