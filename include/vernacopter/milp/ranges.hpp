#pragma once
/// \file
/// The range of numbers the bundled solver computes with, checked before it starts.
///
/// Objective, matrix and quadratic coefficients must be finite and at most max_coefficient
/// (1e15, HiGHS's large_matrix_value) in magnitude. The simplex works with absolute tolerances
/// (1e-7 on the scaled problem): beyond that scale the other coefficients' digits are lost, and
/// products with bounds overflow double (a cost of 1e308 made the ratio test spin on NaN).
/// Bounds and right-hand sides may be infinite; the readers map |v| >= 1e30 to infinity.
///
///     if (auto why = milp::coefficient_problem(m)) reject(*why);

#include <cmath>
#include <optional>
#include <string>

#include "file_text.hpp"
#include "model.hpp"

namespace vernacopter::milp {

inline constexpr double max_coefficient = 1e15;

/// True for a coefficient the solver accepts.
inline bool coefficient_in_range(double v) {
  return std::isfinite(v) && std::abs(v) <= max_coefficient;
}

/// Why `what` (e.g. "objective coefficient") `v` is refused, for messages.
inline std::string coefficient_range_message(const std::string& what, double v) {
  return what + " " + detail::format_number(v) +
         " is out of range: coefficients must be finite and at most 1e15 in magnitude (rescale "
         "the model)";
}

/// The first coefficient of `m` out of range, described in the model's names; nullopt if none.
inline std::optional<std::string> coefficient_problem(const model& m) {
  for (const auto& v : m.variables())
    if (!coefficient_in_range(v.objective))
      return coefficient_range_message("column '" + v.name + "': objective coefficient",
                                       v.objective);
  for (const auto& r : m.rows())
    for (std::size_t k = 0; k < r.index.size(); ++k)
      if (!coefficient_in_range(r.value[k]))
        return coefficient_range_message(
            "row '" + r.name + "', column '" + m.var(r.index[k]).name + "': coefficient",
            r.value[k]);
  for (const auto& q : m.quadratic())
    if (!coefficient_in_range(q.value))
      return coefficient_range_message("quadratic term of columns '" + m.var(q.i).name + "' and '" +
                                           m.var(q.j).name + "': coefficient",
                                       q.value);
  return std::nullopt;
}

}  // namespace vernacopter::milp
