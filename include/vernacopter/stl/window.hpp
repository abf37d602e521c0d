#pragma once
/// \file
/// Windowed extremum over a whole signal: for every k,
///     out[k] = op over in[j], j ∈ [k+a, min(k+b, n−1)],
/// or `identity` where that range is empty.
///
/// van Herk / Gil-Werman: cut the indices into blocks of the window's length W = b − a + 1.
/// A full window then spans at most two blocks, so it is op(suffix of one block, prefix of
/// the next), both precomputed in one pass each. Three passes without data-dependent
/// branches: O(n) whatever the width, and close to the same time for every width (a
/// monotone wedge, Lemire's streaming alternative, mispredicts its pops on noisy signals
/// and costs several times more). Ties resolve to the earliest index, as a left-to-right
/// loop over the window would (this matters only for the sign of a zero).

#include "lattice.hpp"

namespace vernacopter::stl::detail {

/// `scratch` holds n doubles; `in`, `out` and `scratch` must not overlap.
template <class Op>
constexpr void sliding(const double* in, double* out, int n, int a, int b, double* scratch) {
  if (n <= 0) return;
  // Windows wider than the trace behave like one block covering it (and W cannot overflow).
  const int W = (b - a >= n ? n - 1 : b - a) + 1;
  const int nonempty_end = a > n - 1 ? 0 : n - a;  // k < nonempty_end: k + a ≤ n − 1
  if (W == 1) {                                    // [a, a]: a shift
    for (int k = 0; k < nonempty_end; ++k) out[k] = in[k + a];
    for (int k = nonempty_end; k < n; ++k) out[k] = Op::identity;
    return;
  }
  // Prefix within each block, into out: out[i] = op in[block start .. i].
  double r = Op::identity;
  for (int i = 0, p = 0; i < n; ++i) {
    r = Op::apply(p == 0 ? Op::identity : r, in[i]);
    out[i] = r;
    p = p == W - 1 ? 0 : p + 1;
  }
  // Suffix within each block (the last one cut at n − 1), into scratch.
  r = Op::identity;
  for (int i = n - 1, p = (n - 1) % W; i >= 0; --i) {
    r = Op::apply(in[i], p == W - 1 ? Op::identity : r);
    scratch[i] = r;
    p = p == 0 ? W - 1 : p - 1;
  }
  // Combine; out[k + b] is read before out[k + b] is overwritten since b ≥ 0.
  const int full_end = b > n - 1 ? 0 : n - b;  // k < full_end: k + b ≤ n − 1
  const int last_block = (n - 1) / W * W;
  int k = 0;
  for (; k < full_end; ++k) out[k] = Op::apply(scratch[k + a], out[k + b]);
  // Clipped at n − 1: one block (a suffix) or two (suffix, then the last block's prefix).
  for (; k < nonempty_end; ++k)
    out[k] = k + a >= last_block ? scratch[k + a] : Op::apply(scratch[k + a], out[n - 1]);
  for (; k < n; ++k) out[k] = Op::identity;
}

}  // namespace vernacopter::stl::detail
