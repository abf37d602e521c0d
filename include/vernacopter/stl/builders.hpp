#pragma once
/// \file
/// Building formulas: functions and operators that give compile-time node types when every
/// operand is one, and a run-time `formula` as soon as one operand is.
///
///     constexpr auto spec = eventually(inside(goal), 0, 35) & always(outside(wall), 0, 35);
///     formula f = parse(...);  auto g = always(f, 0, 10) | spec;   // g is a formula
///
/// `&` and `|` flatten: `a & b & c` is one conjunction of three children, never nested.

#include <boost/hana/concat.hpp>
#include <boost/hana/tuple.hpp>
#include <type_traits>
#include <vector>

#include "box.hpp"
#include "formula.hpp"

namespace vernacopter::stl {

namespace detail {

template <class T>
struct is_conjunction : std::false_type {};
template <class Ch>
struct is_conjunction<nodes::conjunction<Ch>> : std::true_type {};
template <class T>
struct is_disjunction : std::false_type {};
template <class Ch>
struct is_disjunction<nodes::disjunction<Ch>> : std::true_type {};

/// The children a static operand contributes to a flattened n-ary node of kind `Is`.
template <template <class> class Is, class T>
constexpr auto flat_children(const T& t) {
  if constexpr (Is<T>::value) {
    return t.children;
  } else {
    return boost::hana::make_tuple(t);
  }
}

/// Appends a run-time operand to `out`, splicing its children if it is of the same kind.
template <class Nary>
void append_flat(std::vector<formula>& out, const formula& f) {
  if (const auto* n = std::get_if<Nary>(&f.node().value))
    out.insert(out.end(), n->children.begin(), n->children.end());
  else
    out.push_back(f);
}

template <class T>
using stored_t = std::conditional_t<static_formula<T>, std::remove_cvref_t<T>, formula>;

template <template <class> class Node, class C>
constexpr auto make_unary(const C& c, int a, int b) {
  if constexpr (static_formula<C>) {
    return Node<C>{c, interval(a, b)};
  } else {
    return formula(Node<formula>{formula(c), interval(a, b)});
  }
}

template <template <class, class> class Node, class L, class R>
constexpr auto make_binary(const L& l, const R& r, int a, int b) {
  if constexpr (static_formula<L> && static_formula<R>) {
    return Node<L, R>{l, r, interval(a, b)};
  } else {
    return formula(Node<formula, formula>{formula(l), formula(r), interval(a, b)});
  }
}

}  // namespace detail

// ---- boolean ------------------------------------------------------------------------------

template <formula_expr L, formula_expr R>
constexpr auto operator&(const L& l, const R& r) {
  if constexpr (static_formula<L> && static_formula<R>) {
    auto cs = boost::hana::concat(detail::flat_children<detail::is_conjunction>(l),
                                  detail::flat_children<detail::is_conjunction>(r));
    return nodes::conjunction<decltype(cs)>{cs};
  } else {
    using N = nodes::conjunction<std::vector<formula>>;
    std::vector<formula> cs;
    detail::append_flat<N>(cs, formula(l));
    detail::append_flat<N>(cs, formula(r));
    return formula(N{std::move(cs)});
  }
}

template <formula_expr L, formula_expr R>
constexpr auto operator|(const L& l, const R& r) {
  if constexpr (static_formula<L> && static_formula<R>) {
    auto cs = boost::hana::concat(detail::flat_children<detail::is_disjunction>(l),
                                  detail::flat_children<detail::is_disjunction>(r));
    return nodes::disjunction<decltype(cs)>{cs};
  } else {
    using N = nodes::disjunction<std::vector<formula>>;
    std::vector<formula> cs;
    detail::append_flat<N>(cs, formula(l));
    detail::append_flat<N>(cs, formula(r));
    return formula(N{std::move(cs)});
  }
}

template <formula_expr C>
constexpr auto operator!(const C& c) {
  if constexpr (static_formula<C>) {
    return nodes::negation<C>{c};
  } else {
    return formula(nodes::negation<formula>{formula(c)});
  }
}

/// φ → ψ, i.e. ¬φ ∨ ψ.
template <formula_expr L, formula_expr R>
constexpr auto implies(const L& l, const R& r) {
  return (!l) | r;  // bracketed: g++ -Wparentheses flags `!l | r`
}

/// n-ary conjunction of run-time children, flattened; `conjunction({})` is "true".
inline formula conjunction(const std::vector<formula>& children) {
  using N = nodes::conjunction<std::vector<formula>>;
  std::vector<formula> cs;
  for (const auto& c : children) detail::append_flat<N>(cs, c);
  if (cs.size() == 1) return cs.front();
  return formula(N{std::move(cs)});
}

/// The top-level conjuncts of f: a conjunction's children (none for the empty conjunction,
/// "true", so that `conjunction(conjuncts_of(f))` means f for every f), else f itself.
inline std::vector<formula> conjuncts_of(const formula& f) {
  if (const auto* c = std::get_if<nodes::conjunction<std::vector<formula>>>(&f.node().value))
    return c->children;
  return {f};
}

/// n-ary disjunction of run-time children, flattened; `disjunction({})` is "false".
inline formula disjunction(const std::vector<formula>& children) {
  using N = nodes::disjunction<std::vector<formula>>;
  std::vector<formula> cs;
  for (const auto& c : children) detail::append_flat<N>(cs, c);
  if (cs.size() == 1) return cs.front();
  return formula(N{std::move(cs)});
}

// ---- temporal -----------------------------------------------------------------------------

/// G[a,b] φ: φ holds at every step in [k+a, k+b].
template <formula_expr C>
constexpr auto always(const C& c, int a, int b) {
  return detail::make_unary<nodes::always>(c, a, b);
}

/// F[a,b] φ: φ holds at some step in [k+a, k+b].
template <formula_expr C>
constexpr auto eventually(const C& c, int a, int b) {
  return detail::make_unary<nodes::eventually>(c, a, b);
}

/// φ U[a,b] ψ: ψ holds at some j in [k+a, k+b] and φ holds on all of [k, j].
template <formula_expr L, formula_expr R>
constexpr auto until(const L& l, const R& r, int a, int b) {
  return detail::make_binary<nodes::until>(l, r, a, b);
}

/// φ R[a,b] ψ = ¬(¬φ U[a,b] ¬ψ).
template <formula_expr L, formula_expr R>
constexpr auto release(const L& l, const R& r, int a, int b) {
  return detail::make_binary<nodes::release>(l, r, a, b);
}

// ---- boxes --------------------------------------------------------------------------------

/// The six face predicates of a box shrunk by `tolerance`, all of which must hold:
/// x ≥ xmin+t, x ≤ xmax−t, y ≥ ymin+t, y ≤ ymax−t, z ≥ zmin+t, z ≤ zmax−t.
constexpr auto inside(const box& b, double tolerance = default_tolerance) {
  auto cs = boost::hana::make_tuple(predicate::axis_bound(0, +1, b.xmin + tolerance),
                                    predicate::axis_bound(0, -1, b.xmax - tolerance),
                                    predicate::axis_bound(1, +1, b.ymin + tolerance),
                                    predicate::axis_bound(1, -1, b.ymax - tolerance),
                                    predicate::axis_bound(2, +1, b.zmin + tolerance),
                                    predicate::axis_bound(2, -1, b.zmax - tolerance));
  return nodes::conjunction<decltype(cs)>{cs};
}

/// The six face half-spaces of a box grown by `tolerance`, one of which must hold:
/// x ≤ xmin−t, x ≥ xmax+t, y ≤ ymin−t, y ≥ ymax+t, z ≤ zmin−t, z ≥ zmax+t.
constexpr auto outside(const box& b, double tolerance = default_tolerance) {
  auto cs = boost::hana::make_tuple(predicate::axis_bound(0, -1, b.xmin - tolerance),
                                    predicate::axis_bound(0, +1, b.xmax + tolerance),
                                    predicate::axis_bound(1, -1, b.ymin - tolerance),
                                    predicate::axis_bound(1, +1, b.ymax + tolerance),
                                    predicate::axis_bound(2, -1, b.zmin - tolerance),
                                    predicate::axis_bound(2, +1, b.zmax + tolerance));
  return nodes::disjunction<decltype(cs)>{cs};
}

}  // namespace vernacopter::stl
