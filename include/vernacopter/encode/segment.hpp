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

}  // namespace vernacopter::encode
