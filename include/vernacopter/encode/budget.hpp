#pragma once
/// \file
/// A bound on the size of an encoding, checked before anything is built.
///
/// Nested temporal operators multiply: every step of an outer window encodes its child again,
/// so ten `F[0,1] G[0,1]` around `inside(goal)` (a 150-byte spec) need 4^10 copies of six
/// predicate rows, and once took 7.6 GB before failing. check_encoding_budget walks the formula
/// as encoding_size does but stops as soon as the rows plus columns pass `budget`
/// (default_encoding_budget, 1,000,000: about 200 MB of model; the paper's treasure hunt needs
/// under 30,000), so the check itself costs at most the budget's time and no memory.
///
///     encode::check_encoding_budget(spec, steps, opt);   // throws encoding_too_large

#include <stdexcept>
#include <string>

#include "../stl/measure.hpp"
#include "../stl/nnf.hpp"
#include "options.hpp"
#include "requirement.hpp"

namespace vernacopter::encode {

inline constexpr long default_encoding_budget = 1'000'000;

/// The encoding would pass the budget. An invalid_argument, so callers that report a spec that
/// does not fit (plan::solve: invalid_spec) report this too.
class encoding_too_large : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {

/// Counts like encode.hpp's counting_sink, and throws once the count passes the budget.
struct budget_sink {
  long budget;
  long used = 0;
  int next_column = 0;

  void spend() {
    if (++used > budget)
      throw encoding_too_large(
          "the specification's encoding needs more than " + std::to_string(budget) +
          " rows and columns: nested temporal operators multiply (each step of an outer window "
          "encodes the inner formula again); flatten the nesting or shorten the inner windows");
  }
  int binary(const char*) {
    spend();
    return next_column++;
  }
  int continuous(const char*, double, double) {
    spend();
    return next_column++;
  }
  template <class Fill>
  void row(const char*, double, double, Fill&&) {
    spend();
  }
  void predicate_row(const stl::predicate&, int, const activation&) { spend(); }
};

}  // namespace detail

/// Throws encoding_too_large if encoding φ over `steps` steps adds more than `budget` rows and
/// columns; the horizon is not checked here (encode does).
template <stl::formula_expr F>
void check_encoding_budget(const F& phi, int steps, const options& opt = {},
                           long budget = default_encoding_budget) {
  const auto f = stl::to_nnf(phi);
  if (stl::horizon(f) > steps) return;  // encode reports it, with its own message
  detail::budget_sink sink{budget};
  walker<detail::budget_sink> w(sink, opt);
  w.require(f, 0, activation{});
}

}  // namespace vernacopter::encode
