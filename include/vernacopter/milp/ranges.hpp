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
/// The MPS and LP readers refuse coefficients that are not finite or at least 1e30 (what files
/// mean by infinity, which no coefficient can be) with the line (file_coefficient_in_range);
/// between 1e15 and 1e30 a file still reads, and solve() refuses it with the model's names.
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

/// True for a coefficient a model file may hold.
inline bool file_coefficient_in_range(double v) {
  return std::isfinite(v) && std::abs(v) < 1e30;
}

/// The readers' message for a coefficient file_coefficient_in_range refuses.
inline std::string file_coefficient_message(const std::string& what, double v) {
  return what + " " + detail::format_number(v) +
         " is out of range: coefficients must be finite and below 1e30 in magnitude (1e30 and "
         "more mean infinity in model files)";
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
