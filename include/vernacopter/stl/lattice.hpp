#pragma once
/// \file
/// Which lattice operation each node stands for: min for conjunction, always and the
/// prefix of until; max for disjunction, eventually and the choice of until (release swaps
/// them). Evaluators and printers ask these traits instead of matching node kinds one by one.

#include <limits>

#include "nodes.hpp"

namespace vernacopter::stl::detail {

struct min_op {
  static constexpr double identity = std::numeric_limits<double>::infinity();
  static constexpr double apply(double x, double y) { return y < x ? y : x; }
  /// x is at least as good as y: y can never be the answer while x is in the window.
  static constexpr bool dominates(double x, double y) { return x <= y; }
};

struct max_op {
  static constexpr double identity = -std::numeric_limits<double>::infinity();
  static constexpr double apply(double x, double y) { return y > x ? y : x; }
  static constexpr bool dominates(double x, double y) { return x >= y; }
};

template <class T>
struct nary_op;
template <class Ch>
struct nary_op<nodes::conjunction<Ch>> {
  using type = min_op;
};
template <class Ch>
struct nary_op<nodes::disjunction<Ch>> {
  using type = max_op;
};
template <class T>
struct temporal_op;
template <class C>
struct temporal_op<nodes::always<C>> {
  using type = min_op;
};
template <class C>
struct temporal_op<nodes::eventually<C>> {
  using type = max_op;
};
/// until: outer max over j, inner min over the prefix; release swaps them.
template <class T>
struct binary_ops;
template <class L, class R>
struct binary_ops<nodes::until<L, R>> {
  using outer = max_op;
  using inner = min_op;
};
template <class L, class R>
struct binary_ops<nodes::release<L, R>> {
  using outer = min_op;
  using inner = max_op;
};

template <class T>
concept nary_node = requires {
  typename nary_op<T>::type;
};
template <class T>
concept temporal_node = requires {
  typename temporal_op<T>::type;
};
template <class T>
concept binary_node = requires {
  typename binary_ops<T>::outer;
};

}  // namespace vernacopter::stl::detail
