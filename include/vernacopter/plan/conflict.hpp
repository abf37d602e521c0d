#pragma once
/// \file
/// Conflicts that need no solver: two top-level conjuncts that ask for disjoint places at a
/// common step, `F[a,b] ψ` (or `G[a,b] ψ`) against `G[c,d] φ` where every step ψ may be
/// asked at lies in [c, d] (for G: some step does) and ψ ∧ φ holds nowhere. "A goal inside an
/// obstacle" is the common case: `F inside(box) ∧ G outside(box)`; the lazy rounds would
/// enforce the avoidance step by step, and the last MILP must still prove that no witness
/// works, which the big-M relaxation does slowly.
///
/// ψ ∧ φ holds nowhere is decided exactly for temporal-free ψ, φ whose predicates each read
/// one state component (box faces, altitude and position limits): in disjunctive normal form
/// every pair of terms is a pair of boxes in the 6-D state space, and they meet when every
/// component's interval does (closed: touching faces meet, with robustness 0). Anything else
/// is "maybe", and left to the solver.

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "../encode/segment.hpp"
#include "../stl/formula.hpp"
#include "../stl/nnf.hpp"

namespace vernacopter::plan {

namespace detail {

/// A box of the state space: per component [lo, hi].
struct state_box {
  std::array<double, stl::max_state_dims> lo, hi;
  state_box() {
    lo.fill(-std::numeric_limits<double>::infinity());
    hi.fill(std::numeric_limits<double>::infinity());
  }
  bool empty() const {
    for (int i = 0; i < stl::max_state_dims; ++i)
      if (lo[static_cast<std::size_t>(i)] > hi[static_cast<std::size_t>(i)]) return true;
    return false;
  }
  state_box meet(const state_box& o) const {
    state_box b;
    for (std::size_t i = 0; i < lo.size(); ++i) {
      b.lo[i] = std::max(lo[i], o.lo[i]);
      b.hi[i] = std::min(hi[i], o.hi[i]);
    }
    return b;
  }
};

/// f (NNF, temporal-free) as a union of boxes; nullopt if a predicate reads several
/// components or the union grows past 64 boxes.
inline std::optional<std::vector<state_box>> as_boxes(const stl::formula& f) {
  using conj = stl::nodes::conjunction<std::vector<stl::formula>>;
  using disj = stl::nodes::disjunction<std::vector<stl::formula>>;
  if (const auto* p = std::get_if<stl::predicate>(&f.node().value)) {
    int used = -1;
    for (int i = 0; i < stl::max_state_dims; ++i)
      if (p->coefficient(i) != 0.0) {
        if (used >= 0) return std::nullopt;
        used = i;
      }
    state_box b;
    if (used < 0) {  // a constant: true or false
      if (-p->offset() < 0) b.lo[0] = 1, b.hi[0] = 0;
      return std::vector<state_box>{b};
    }
    const double a = p->coefficient(used), x = p->offset() / a;  // a·x − offset ≥ 0
    (a > 0 ? b.lo : b.hi)[static_cast<std::size_t>(used)] = x;
    return std::vector<state_box>{b};
  }
  if (const auto* c = std::get_if<conj>(&f.node().value)) {
    std::vector<state_box> out{state_box{}};
    for (const auto& child : c->children) {
      const auto part = as_boxes(child);
      if (!part) return std::nullopt;
      std::vector<state_box> next;
      for (const auto& x : out)
        for (const auto& y : *part)
          if (auto m = x.meet(y); !m.empty()) next.push_back(m);
      if (next.size() > 64) return std::nullopt;
      out = std::move(next);
    }
    return out;
  }
  if (const auto* d = std::get_if<disj>(&f.node().value)) {
    std::vector<state_box> out;
    for (const auto& child : d->children) {
      const auto part = as_boxes(child);
      if (!part) return std::nullopt;
      out.insert(out.end(), part->begin(), part->end());
      if (out.size() > 64) return std::nullopt;
    }
    return out;
  }
  return std::nullopt;
}

/// ψ ∧ φ holds nowhere (exactly; false when unsure).
inline bool disjoint(const stl::formula& psi, const stl::formula& phi) {
  if (!encode::temporal_free(psi) || !encode::temporal_free(phi)) return false;
  const auto a = as_boxes(psi), b = as_boxes(phi);
  if (!a || !b) return false;
  for (const auto& x : *a)
    for (const auto& y : *b)
      if (!x.meet(y).empty()) return false;
  return true;
}

}  // namespace detail

/// Indices of two conjuncts of `parts` (top-level, any form: put in NNF here) that conflict
/// as the file comment says, or nullopt.
inline std::optional<std::pair<std::size_t, std::size_t>> obvious_conflict(
    const std::vector<stl::formula>& parts) {
  using F = stl::nodes::eventually<stl::formula>;
  using G = stl::nodes::always<stl::formula>;
  std::vector<stl::formula> nnf;
  for (const auto& p : parts) nnf.push_back(stl::to_nnf(p));
  for (std::size_t i = 0; i < nnf.size(); ++i) {
    const auto* e = std::get_if<F>(&nnf[i].node().value);
    const auto* g = std::get_if<G>(&nnf[i].node().value);
    if (!e && !g) continue;
    const stl::formula& psi = e ? e->child : g->child;
    const stl::interval w = e ? e->window : g->window;
    for (std::size_t j = 0; j < nnf.size(); ++j) {
      const auto* h = std::get_if<G>(&nnf[j].node().value);
      if (i == j || !h) continue;
      const bool common = e ? h->window.a <= w.a && w.b <= h->window.b
                            : std::max(w.a, h->window.a) <= std::min(w.b, h->window.b);
      if (common && detail::disjoint(psi, h->child)) return std::pair{i, j};
    }
  }
  return std::nullopt;
}

}  // namespace vernacopter::plan
