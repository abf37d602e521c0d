#pragma once
/// \file
/// A specification with its normal form, computed once on the way into the planner: the
/// negation normal form (stl/nnf.hpp) and its top-level conjuncts, which the MILP's bounds,
/// the conflict checks and every first-plan route read, and the conjuncts as written, which
/// the visit-order proofs and their diagnosis name.
///
///     const plan::normal_form f(spec);
///     for (const auto& c : f.parts) ...   // conjuncts_of(to_nnf(spec))

#include <utility>
#include <vector>

#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/nnf.hpp"

namespace vernacopter::plan {

struct normal_form {
  stl::formula spec;                    ///< as given
  std::vector<stl::formula> conjuncts;  ///< conjuncts_of(spec): as written
  stl::formula nnf;                     ///< stl::to_nnf(spec)
  std::vector<stl::formula> parts;      ///< conjuncts_of(nnf)

  explicit normal_form(stl::formula f)
      : spec(std::move(f)),
        conjuncts(stl::conjuncts_of(spec)),
        nnf(stl::to_nnf(spec)),
        parts(stl::conjuncts_of(nnf)) {}

  /// The normal form of an f already in NNF (no negation node: to_nnf(f) == f, as for a
  /// conjunction of a normal form's parts), without computing it again.
  static normal_form of_nnf(const stl::formula& f) { return normal_form(f, f); }

 private:
  normal_form(const stl::formula& f, const stl::formula& nnf_)
      : spec(f), conjuncts(stl::conjuncts_of(f)), nnf(nnf_), parts(conjuncts) {}
};

}  // namespace vernacopter::plan
