#pragma once
/// \file
/// What the STL encoder is asked (options) and what it reports (stats).

namespace vernacopter::encode {

/// How an n-way choice (a disjunction, the witness step of `eventually`, `until`, `release`)
/// becomes binaries.
///  - standard: n − 1 binaries, the last alternative taking what the others leave
///    (Σ alternatives = activation). The LP relaxation is that of the textbook one binary per
///    alternative with Σ z = 1; one binary fewer.
///  - logarithmic: ⌈log₂ n⌉ binaries (Kurtz & Lin 2022, after Vielma & Nemhauser): continuous
///    weights λ_i ≥ 0 with Σ λ_i = activation, and for each bit l of the alternatives' binary
///    codes Σ_{bit l of i = 1} λ_i ≤ z_l and Σ_{bit l of i = 0} λ_i ≤ 1 − z_l, so that integral
///    z leave only the alternative whose code z spells. Used where it saves binaries (n ≥ 4);
///    smaller choices are encoded the standard way.
enum class disjunction_encoding { standard, logarithmic };

struct options {
  /// Encode ρ(φ, 0) ≥ rho_min (the predicates' 0.1 m box tolerance comes on top).
  double rho_min = 0.0;
  /// For G[a,b] over a temporal-free sub-formula with a real choice in it (the typical
  /// `always outside(box)`): samples k and k+1 must satisfy it through the same choices, so the
  /// straight segment between them satisfies it too (each choice leads to a convex set). This
  /// is a sufficient condition, stronger than the sample-wise semantics.
  bool segment_safety = true;
  disjunction_encoding disjunctions = disjunction_encoding::standard;
  /// Add a continuous column r with ρ(φ, 0) ≥ r ≥ rho_min (maximise it for the most robust
  /// plan). Its upper bound is the interval bound of ρ(φ, 0) over the column bounds.
  bool robustness_variable = false;
  /// Predicates required at steps ≥ extra_from ask rho_min + extra (extra ≥ 0): a replan's
  /// future keeps more margin than its fixed past leaves the whole formula (plan/replan.hpp).
  /// Not with the robustness column (its r is the formula's, past included).
  int extra_from = 1 << 30;
  double extra = 0.0;
};

/// What an encoding added to the model. encoding_size gives the same counts without a model.
struct stats {
  int binaries = 0;
  int continuous = 0;  ///< auxiliary columns, the robustness column included
  int rows = 0;
  int robustness_column = -1;  ///< the r column if options::robustness_variable, else −1
  double largest_big_m = 0.0;  ///< the largest M in any row (0 from encoding_size)
};

}  // namespace vernacopter::encode
