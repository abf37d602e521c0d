#pragma once
/// \file
/// The node types of STL formulas: cheap value trees, with no behaviour of their own.
///
/// Every node is a template over its children, so the same templates serve two worlds:
/// - compile time: children are other node types, n-ary children a `boost::hana::tuple`, and
///   the whole formula is one type (`conjunction<hana::tuple<predicate, always<...>>>`);
/// - run time: children are `formula` (see formula.hpp), n-ary children `std::vector<formula>`.
/// Evaluators (robustness.hpp, measure.hpp, print.hpp, nnf.hpp, the MILP encoder) are written
/// once over these templates.
///
/// Time is discrete: samples k = 0..N, `dt` apart. Windows [a, b] are inclusive step offsets,
/// 0 ≤ a ≤ b; a > b is rejected when the node is built.
///
/// Semantics (ρ is robustness, φ(k) stands for ρ(φ, k)):
///   predicate    ρ(a·x ≥ b, k)        = a·x_k − b
///   negation     ρ(¬φ, k)             = −φ(k)
///   conjunction  ρ(φ1 ∧ … ∧ φn, k)   = min_i φi(k)              (n = 0: +∞, "true")
///   disjunction  ρ(φ1 ∨ … ∨ φn, k)   = max_i φi(k)              (n = 0: −∞, "false")
///   always       ρ(G[a,b] φ, k)       = min_{j ∈ [k+a, k+b]} φ(j)
///   eventually   ρ(F[a,b] φ, k)       = max_{j ∈ [k+a, k+b]} φ(j)
///   until        ρ(φ U[a,b] ψ, k)     = max_{j ∈ [k+a, k+b]} min(ψ(j), min_{i ∈ [k, j]} φ(i))
///   release      ρ(φ R[a,b] ψ, k)     = min_{j ∈ [k+a, k+b]} max(ψ(j), max_{i ∈ [k, j]} φ(i))
/// Until is the VernaCopter paper's (Appendix A): φ must hold up to and *including* the
/// sample where ψ is met. RTAMT and stlpy stop φ one sample earlier (i ∈ [k, j−1]); the two
/// agree whenever φ and ψ overlap at j. Release is the exact dual: ρ(φ R ψ) = −ρ(¬φ U ¬ψ).
///
/// Windows that run past the last sample N are clipped to it; a window empty after
/// clipping gives the operator's identity (+∞ for always and release, −∞ for eventually and
/// until). This yields a robustness signal for every k; asking for ρ at k = 0 of a formula
/// whose horizon exceeds N is an error instead (see robustness.hpp).

#include <stdexcept>

#include "predicate.hpp"

namespace vernacopter::stl {

/// Inclusive window of step offsets [a, b].
struct interval {
  int a = 0;
  int b = 0;
  constexpr interval() = default;
  constexpr interval(int lo, int hi) : a(lo), b(hi) {
    if (lo < 0) throw std::invalid_argument("interval: start must be >= 0");
    if (lo > hi) throw std::invalid_argument("interval: start must not exceed end (a > b)");
  }
  constexpr int width() const { return b - a; }
  friend constexpr bool operator==(const interval&, const interval&) = default;
};

/// The node templates live in their own namespace so that the builder functions of
/// builders.hpp can have the natural names (`always(φ, a, b)` builds a `nodes::always`).
namespace nodes {

template <class C>
struct negation {
  C child;
};

template <class Children>
struct conjunction {
  Children children;
};

template <class Children>
struct disjunction {
  Children children;
};

template <class C>
struct always {
  C child;
  interval window;
};

template <class C>
struct eventually {
  C child;
  interval window;
};

template <class L, class R>
struct until {
  L left;
  R right;
  interval window;
};

template <class L, class R>
struct release {
  L left;
  R right;
  interval window;
};

}  // namespace nodes

}  // namespace vernacopter::stl
