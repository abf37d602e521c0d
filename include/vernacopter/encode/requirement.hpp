#pragma once
/// \file
/// The encoding itself: "ρ(ψ, k) ≥ r whenever activation is on", recursively over a formula
/// in negation normal form. Written once over a sink, so that the same walk fills a model
/// (encode.hpp) or only counts what it would add (encoding_size, in constexpr).
///
/// Because only ρ ≥ r is needed, min-like nodes need no binaries:
///   predicate     one row a·x_k − b − r ≥ −M(1 − act)                    (bigm.hpp)
///   ψ1 ∧ … ∧ ψn   every child at k with the same activation
///   G[a,b] ψ      ψ at every j ∈ [k+a, k+b] with the same activation
/// and max-like nodes split the activation among alternatives (choice.hpp):
///   ψ1 ∨ … ∨ ψn   one_of over the children
///   F[a,b] ψ      one_of over the steps j ∈ [k+a, k+b]
///   φ U[a,b] ψ    φ on [k, k+a−1] with act; a chain over the witness j ∈ [k+a, k+b]:
///                 φ(k+a+t) with h(t) ("the witness is not before k+a+t"), ψ(k+a+t) with
///                 h(t) − h(t+1). This is ρ ≥ r ⇔ φ ≥ r on [k, j] and ψ(j) ≥ r for some j,
///                 in w binaries and O(w) rows instead of the O(w²) unrolling.
///   φ R[a,b] ψ    a chain over the first step c ∈ [k, k+b] where φ ≥ r, or none: φ(c) with
///                 h(c−k) − h(c−k+1), ψ(j) for j ∈ [k+a, k+b] with h(j−k+1) ("no φ up to j").
///                 For every j, ψ(j) ≥ r or φ ≥ r somewhere in [k, j]: exactly ρ(φ R ψ) ≥ r.
/// A disjunction or window with one alternative passes the activation through; the empty
/// disjunction ("false") asks activation ≤ 0. With segment safety (segment.hpp) G[a,b] ψ over
/// a temporal-free ψ with choices makes one set of choices per step j < k+b, binding both j
/// and j+1 (the last sample is covered by the choice of the one before). An until whose left
/// side is such a ψ (`!inside(door) U inside(key)`) is the same avoidance over [k, witness]:
/// the choices of step j bind j and j+1 under h(j+1) ("the witness is after j").

#include <limits>
#include <stdexcept>

#include "choice.hpp"
#include "segment.hpp"

namespace vernacopter::encode {

template <class Sink>
class walker {
 public:
  constexpr walker(Sink& sink, const options& opt) : sink_(sink), opt_(opt) {}

  constexpr void require(const stl::predicate& p, int k, const activation& act) {
    sink_.predicate_row(p, k, act);
  }

  template <class Ch>
  constexpr void require(const stl::nodes::conjunction<Ch>& n, int k, const activation& act) {
    stl::for_each_child(n.children, [&](const auto& c) { require(c, k, act); });
  }

  template <class Ch>
  constexpr void require(const stl::nodes::disjunction<Ch>& n, int k, const activation& act) {
    const int count = static_cast<int>(stl::child_count(n.children));
    if (count == 0) return never(act);
    if (count == 1) {
      stl::for_each_child(n.children, [&](const auto& c) { require(c, k, act); });
      return;
    }
    const one_of choice = make_one_of(count, act);
    int i = 0;
    stl::for_each_child(n.children, [&](const auto& c) { require(c, k, choice.alternative(i++)); });
  }

  template <class C>
  constexpr void require(const stl::nodes::always<C>& n, int k, const activation& act) {
    const int a = n.window.a, b = n.window.b;
    if (opt_.segment_safety && segment_safe_candidate(n)) {
      for (int j = k + a; j < k + b; ++j) segment(n.child, j, act, mode::free);
      segment(n.child, k + b, act, mode::last);
      return;
    }
    for (int j = k + a; j <= k + b; ++j) require(n.child, j, act);
  }

  template <class C>
  constexpr void require(const stl::nodes::eventually<C>& n, int k, const activation& act) {
    const int a = n.window.a, count = n.window.width() + 1;
    if (count == 1) return require(n.child, k + a, act);
    const one_of choice = make_one_of(count, act);
    for (int i = 0; i < count; ++i) require(n.child, k + a + i, choice.alternative(i));
  }

  template <class L, class R>
  constexpr void require(const stl::nodes::until<L, R>& n, int k, const activation& act) {
    const int a = n.window.a, count = n.window.width() + 1;
    const activation base = count > 1 ? simplify(act) : act;
    // Segment-safe left side (segment.hpp): the segment j → j+1 is bound when the witness is
    // after j; the witness's own sample gets the predicates its segment left out (mode last),
    // or all of φ when it is the first sample.
    const bool safe = opt_.segment_safety && segment_safe_candidate(n);
    for (int i = k; i < k + a; ++i) {
      if (safe)
        segment(n.left, i, base, mode::free);
      else
        require(n.left, i, base);
    }
    const chain witness(sink_, count, base, opt_.disjunctions);
    for (int t = 0; t < count; ++t) {
      const int j = k + a + t;
      if (!safe) {
        require(n.left, j, witness.h(t));
      } else {
        if (j == k)
          require(n.left, j, witness.alternative(0));
        else
          segment(n.left, j, witness.alternative(t), mode::last);
        if (t + 1 < count) segment(n.left, j, witness.h(t + 1), mode::free);
      }
      require(n.right, j, witness.alternative(t));
    }
  }

  template <class L, class R>
  constexpr void require(const stl::nodes::release<L, R>& n, int k, const activation& act) {
    const int a = n.window.a, b = n.window.b;
    const chain first(sink_, b + 2, simplify(act), opt_.disjunctions);
    for (int i = 0; i <= b; ++i) require(n.left, k + i, first.alternative(i));
    for (int j = a; j <= b; ++j) require(n.right, k + j, first.h(j + 1));
  }

  template <class C>
  constexpr void require(const stl::nodes::negation<C>&, int, const activation&) {
    throw std::logic_error("encode: negation left in a formula that should be in NNF");
  }

  void require(const stl::formula& f, int k, const activation& act) {
    f.visit([&](const auto& n) { require(n, k, act); });
  }

 private:
  /// free: a step j < k+b; chosen: below a disjunction chosen for j, so also binding j+1;
  /// last: the step k+b, whose choices were made at k+b−1.
  enum class mode { free, chosen, last };

  constexpr void segment(const stl::predicate& p, int j, const activation& act, mode m) {
    sink_.predicate_row(p, j, act);
    if (m == mode::chosen) sink_.predicate_row(p, j + 1, act);
  }
  template <class Ch>
  constexpr void segment(const stl::nodes::conjunction<Ch>& n, int j, const activation& act,
                         mode m) {
    stl::for_each_child(n.children, [&](const auto& c) { segment(c, j, act, m); });
  }
  template <class Ch>
  constexpr void segment(const stl::nodes::disjunction<Ch>& n, int j, const activation& act,
                         mode m) {
    const int count = static_cast<int>(stl::child_count(n.children));
    if (m == mode::last && count != 1) return;
    if (count == 0) return never(act);
    if (count == 1) {
      stl::for_each_child(n.children, [&](const auto& c) { segment(c, j, act, m); });
      return;
    }
    const one_of choice = make_one_of(count, act);
    int i = 0;
    stl::for_each_child(
        n.children, [&](const auto& c) { segment(c, j, choice.alternative(i++), mode::chosen); });
  }
  template <class N>
  constexpr void segment(const N&, int, const activation&, mode) {
    throw std::logic_error("encode: segment safety reached a temporal or negated node");
  }
  void segment(const stl::formula& f, int j, const activation& act, mode m) {
    f.visit([&](const auto& n) { segment(n, j, act, m); });
  }

  constexpr one_of make_one_of(int count, const activation& act) {
    const bool needs_simple = count == 2 && !use_logarithmic(opt_.disjunctions, count);
    return one_of(sink_, count, needs_simple ? simplify(act) : act, opt_.disjunctions);
  }

  /// An activation of at most one column: itself, or a new column c with c = act.
  constexpr activation simplify(const activation& act) {
    if (act.simple()) return act;
    const int c = sink_.continuous("act", 0.0, 1.0);
    sink_.row("act_eq", 0.0, 0.0, [&](milp::linear_expr& x) {
      x.add(c, 1.0);
      act.add_to(x, -1.0);
    });
    return activation::of(c);
  }

  /// "false": the activation must be off.
  constexpr void never(const activation& act) {
    sink_.row("false", -std::numeric_limits<double>::infinity(), 0.0,
              [&](milp::linear_expr& x) { act.add_to(x, 1.0); });
  }

  Sink& sink_;
  const options& opt_;
};

}  // namespace vernacopter::encode
