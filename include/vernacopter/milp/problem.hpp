#pragma once
/// \file
/// The solver's problem data, apart from the algorithms that work on it: an LP in column
/// form (what the simplex loads), a MILP as that LP plus integrality flags (what presolve,
/// propagation and branch and bound share), and the row-wise copy of a column-wise matrix that
/// pricing and propagation need. These are internal forms: users build a `model` (model.hpp).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "model.hpp"

namespace vernacopter::milp {

/// A linear program in column form: minimise offset + cost·x subject to
/// row_lo ≤ A x ≤ row_up, col_lo ≤ x ≤ col_up. A is stored by columns (CSC).
struct lp_problem {
  int rows = 0, cols = 0;
  std::vector<double> cost, col_lo, col_up, row_lo, row_up;
  std::vector<int> start{0}, index;
  std::vector<double> value;
  double offset = 0.0;

  /// The LP relaxation of m (integrality and quadratic term dropped), as a minimisation:
  /// the objective is negated for maximisation models.
  static lp_problem relaxation(const model& m) {
    lp_problem p;
    p.rows = m.num_rows();
    p.cols = m.num_variables();
    const double sg = m.sense() == objective_sense::maximize ? -1.0 : 1.0;
    p.offset = sg * m.objective_offset();
    std::vector<int> count(static_cast<std::size_t>(p.cols) + 1, 0);
    for (auto& r : m.rows())
      for (int j : r.index) ++count[static_cast<std::size_t>(j) + 1];
    p.start.assign(static_cast<std::size_t>(p.cols) + 1, 0);
    for (int j = 0; j < p.cols; ++j) p.start[j + 1] = p.start[j] + count[j + 1];
    p.index.resize(static_cast<std::size_t>(p.start.back()));
    p.value.resize(p.index.size());
    std::vector<int> fill(p.start.begin(), p.start.end() - 1);
    for (int i = 0; i < p.rows; ++i) {
      const auto& r = m.constraint(i);
      p.row_lo.push_back(r.lower);
      p.row_up.push_back(r.upper);
      for (std::size_t k = 0; k < r.index.size(); ++k) {
        int at = fill[static_cast<std::size_t>(r.index[k])]++;
        p.index[static_cast<std::size_t>(at)] = i;
        p.value[static_cast<std::size_t>(at)] = r.value[k];
      }
    }
    for (auto& v : m.variables()) {
      p.cost.push_back(sg * v.objective);
      p.col_lo.push_back(v.lower);
      p.col_up.push_back(v.upper);
    }
    return p;
  }
};

/// A MILP in minimisation form: the LP plus which columns are integer.
struct mip_problem {
  lp_problem lp;
  std::vector<char> integer;  ///< per column: 1 for integer (binary included)

  /// From a model: the relaxation (minimisation form) and the integrality flags.
  static mip_problem from_model(const model& m) {
    mip_problem p{lp_problem::relaxation(m), {}};
    for (auto& v : m.variables()) p.integer.push_back(v.type != var_type::continuous);
    return p;
  }
  int num_integer() const {
    return static_cast<int>(std::count(integer.begin(), integer.end(), char{1}));
  }
};

/// The row-wise (CSR) copy of a rows × cols matrix stored by columns (CSC).
inline void row_wise_copy(int rows, int cols, const std::vector<int>& start,
                          const std::vector<int>& index, const std::vector<double>& value,
                          std::vector<int>& rstart, std::vector<int>& rindex,
                          std::vector<double>& rvalue) {
  rstart.assign(static_cast<std::size_t>(rows) + 1, 0);
  for (int i : index) ++rstart[static_cast<std::size_t>(i) + 1];
  for (int i = 0; i < rows; ++i) rstart[i + 1] += rstart[i];
  rindex.resize(index.size());
  rvalue.resize(index.size());
  std::vector<int> fill(rstart.begin(), rstart.end() - 1);
  for (int j = 0; j < cols; ++j)
    for (int k = start[j]; k < start[j + 1]; ++k) {
      const int at = fill[index[k]]++;
      rindex[at] = j;
      rvalue[at] = value[k];
    }
}

}  // namespace vernacopter::milp
