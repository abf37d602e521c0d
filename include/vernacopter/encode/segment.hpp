#pragma once
/// \file
/// Segment safety: when G[a,b] ψ may be encoded so that the straight segments between
/// consecutive samples satisfy ψ too, not only the samples.
///
/// For a temporal-free ψ in negation normal form, require at samples j and j+1 the *same*
/// choice in every disjunction of ψ. Each complete set of choices leaves a conjunction of
/// predicates, a convex polyhedron (robustness ≥ r shrinks each half-space by r and stays
/// convex), and both endpoints lie in it, hence the whole segment does. For `outside(box)`
/// this is the classic "consecutive samples share a separating face". It is sufficient, not
/// necessary: a segment can pass a box's corner with no single face separating both ends.
///
/// Only worth doing where ψ has a real choice; without one ψ is already convex and the
/// sample-wise encoding covers the segments.
///
/// Our extension beyond `G`: the left side φ of `φ U[a,b] ψ` holds on [k, j] for the witness j,
/// so with φ an avoidance (`!inside(door) U inside(key)`) it is an avoidance over a time that
/// the witness ends. It gets the same treatment over the segments k → … → j: the door is not
/// passed between two samples before the key any more than a wall is.
///
/// segment_reading(f) writes what the encoding asks as a formula on the samples, for the
/// planner's independent check (the robustness evaluator on it): each segment-safe node's ψ
/// read with every predicate p as `G[0,1] p` (both ends, the same choices: a disjunction
/// picks one child for the pair) — a linear predicate's least value on a segment is at an
/// end, so that value ≥ 0 puts the whole segment in ψ.

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/lattice.hpp"

namespace vernacopter::encode {

inline bool temporal_free(const stl::formula& f);
inline bool has_choice(const stl::formula& f);

constexpr bool temporal_free(const stl::predicate&) {
  return true;
}
template <class C>
constexpr bool temporal_free(const stl::nodes::negation<C>& n) {
  return temporal_free(n.child);
}
template <stl::detail::nary_node N>
constexpr bool temporal_free(const N& n) {
  bool ok = true;
  stl::for_each_child(n.children, [&](const auto& c) { ok = ok && temporal_free(c); });
  return ok;
}
template <stl::detail::temporal_node N>
constexpr bool temporal_free(const N&) {
  return false;
}
template <stl::detail::binary_node N>
constexpr bool temporal_free(const N&) {
  return false;
}
inline bool temporal_free(const stl::formula& f) {
  return f.visit([](const auto& n) { return temporal_free(n); });
}

/// True if a disjunction with two or more children occurs (outside temporal operators).
constexpr bool has_choice(const stl::predicate&) {
  return false;
}
template <class C>
constexpr bool has_choice(const stl::nodes::negation<C>& n) {
  return has_choice(n.child);
}
template <class Ch>
constexpr bool has_choice(const stl::nodes::conjunction<Ch>& n) {
  bool any = false;
  stl::for_each_child(n.children, [&](const auto& c) { any = any || has_choice(c); });
  return any;
}
template <class Ch>
constexpr bool has_choice(const stl::nodes::disjunction<Ch>& n) {
  bool any = stl::child_count(n.children) >= 2;
  stl::for_each_child(n.children, [&](const auto& c) { any = any || has_choice(c); });
  return any;
}
template <stl::detail::temporal_node N>
constexpr bool has_choice(const N&) {
  return false;
}
template <stl::detail::binary_node N>
constexpr bool has_choice(const N&) {
  return false;
}
inline bool has_choice(const stl::formula& f) {
  return f.visit([](const auto& n) { return has_choice(n); });
}

/// Whether G[a,b] ψ gets the segment-safe encoding (when the option is on).
template <class C>
constexpr bool segment_safe_candidate(const stl::nodes::always<C>& g) {
  return g.window.a < g.window.b && temporal_free(g.child) && has_choice(g.child);
}
/// Whether φ U[a,b] ψ's left side does (a witness after k leaves a segment to keep).
template <class L, class R>
constexpr bool segment_safe_candidate(const stl::nodes::until<L, R>& u) {
  return u.window.b > 0 && temporal_free(u.left) && has_choice(u.left);
}

namespace detail {

/// ψ (temporal-free) read on the pair of samples j, j+1: every predicate as G[0,1] p.
inline stl::formula on_both_ends(const stl::formula& f) {
  return f.visit([&](const auto& n) -> stl::formula {
    using N = std::decay_t<decltype(n)>;
    if constexpr (std::is_same_v<N, stl::predicate>) {
      return stl::always(f, 0, 1);
    } else if constexpr (std::is_same_v<N, stl::nodes::negation<stl::formula>>) {
      throw std::logic_error("encode: segment_reading needs negation normal form");
    } else if constexpr (std::is_same_v<N, stl::nodes::conjunction<std::vector<stl::formula>>> ||
                         std::is_same_v<N, stl::nodes::disjunction<std::vector<stl::formula>>>) {
      std::vector<stl::formula> cs;
      for (const auto& c : n.children) cs.push_back(on_both_ends(c));
      if constexpr (std::is_same_v<N, stl::nodes::conjunction<std::vector<stl::formula>>>)
        return stl::conjunction(cs);
      else
        return stl::disjunction(cs);
    } else {
      throw std::logic_error("encode: segment_reading reached a temporal node in ψ");
    }
  });
}

}  // namespace detail

/// The formula whose robustness on the samples is that of `f` (NNF) as the segment-safe
/// encoding asks it (see the file comment): `G[a,b] ψ` → `G[a,b−1] ψ₂` (ψ₂: ψ on both ends);
/// `φ U[a,b] ψ` → `φ₂ U[a−1,b−1] F[1,1] ψ` (the segments up to the witness), or with a = 0
/// `(φ ∧ ψ) ∨ φ₂ U[0,b−1] F[1,1] ψ`. Every other node as it is, its children read alike.
/// A strengthening of f with the same horizon.
inline stl::formula segment_reading(const stl::formula& f) {
  return f.visit([&](const auto& n) -> stl::formula {
    using N = std::decay_t<decltype(n)>;
    using conj = stl::nodes::conjunction<std::vector<stl::formula>>;
    using disj = stl::nodes::disjunction<std::vector<stl::formula>>;
    if constexpr (std::is_same_v<N, stl::predicate>) {
      return f;
    } else if constexpr (std::is_same_v<N, stl::nodes::negation<stl::formula>>) {
      return stl::formula(N{segment_reading(n.child)});
    } else if constexpr (std::is_same_v<N, conj> || std::is_same_v<N, disj>) {
      std::vector<stl::formula> cs;
      for (const auto& c : n.children) cs.push_back(segment_reading(c));
      return stl::formula(N{std::move(cs)});
    } else if constexpr (std::is_same_v<N, stl::nodes::always<stl::formula>>) {
      if (segment_safe_candidate(n))
        return stl::always(detail::on_both_ends(n.child), n.window.a, n.window.b - 1);
      return stl::always(segment_reading(n.child), n.window.a, n.window.b);
    } else if constexpr (std::is_same_v<N, stl::nodes::eventually<stl::formula>>) {
      return stl::eventually(segment_reading(n.child), n.window.a, n.window.b);
    } else if constexpr (std::is_same_v<N, stl::nodes::until<stl::formula, stl::formula>>) {
      const stl::formula right = segment_reading(n.right);
      if (!segment_safe_candidate(n))
        return stl::until(segment_reading(n.left), right, n.window.a, n.window.b);
      const stl::formula later =
          stl::until(detail::on_both_ends(n.left), stl::eventually(right, 1, 1),
                     std::max(0, n.window.a - 1), n.window.b - 1);
      if (n.window.a > 0) return later;
      return stl::disjunction({stl::conjunction({n.left, right}), later});
    } else {  // release: as it is, its sides read alike
      return stl::release(segment_reading(n.left), segment_reading(n.right), n.window.a,
                          n.window.b);
    }
  });
}

}  // namespace vernacopter::encode
