#pragma once
/// \file
/// Solver machinery, internal: users call milp::solve (solve.hpp) on a model (model.hpp).
///
/// Pseudo-costs: the average objective gain per unit of fractionality removed when a column is
/// branched down or up, learned from strong branching and from solved child nodes. A column is
/// reliable in a direction once it has been observed `reliability` times there; until then the
/// branching rule asks strong branching. Unobserved columns use the average over observed
/// ones (1 when nothing is known yet).

#include <algorithm>
#include <vector>

namespace vernacopter::milp {

class pseudocosts {
 public:
  int reliability = 4;

  explicit pseudocosts(int n = 0) { resize(n); }
  void resize(int n) {
    for (int d = 0; d < 2; ++d)
      sum_[d].assign(static_cast<std::size_t>(n), 0.0),
          count_[d].assign(static_cast<std::size_t>(n), 0);
  }

  /// Records a gain observed when column j moved by `distance` (> 0) in direction up (or down).
  void observe(int j, bool up, double distance, double gain) {
    if (distance <= 1e-9) return;
    double unit = std::max(gain, 0.0) / distance;
    auto u = static_cast<std::size_t>(j);
    sum_[up][u] += unit;
    ++count_[up][u];
    total_[up] += unit;
    ++total_count_[up];
  }
  double cost(int j, bool up) const {
    auto u = static_cast<std::size_t>(j);
    if (count_[up][u] > 0) return sum_[up][u] / count_[up][u];
    return total_count_[up] > 0 ? total_[up] / total_count_[up] : 1.0;
  }
  int count(int j, bool up) const { return count_[up][static_cast<std::size_t>(j)]; }
  bool reliable(int j) const { return std::min(count(j, false), count(j, true)) >= reliability; }

  /// Product score of branching on j with fractional part f (SCIP's choice: it rewards
  /// columns that move the bound in both children).
  static double score(double down_gain, double up_gain) {
    constexpr double eps = 1e-6;
    return std::max(down_gain, eps) * std::max(up_gain, eps);
  }
  double score(int j, double f) const { return score(cost(j, false) * f, cost(j, true) * (1 - f)); }

 private:
  std::vector<double> sum_[2];
  std::vector<int> count_[2];
  double total_[2] = {0.0, 0.0};
  long total_count_[2] = {0, 0};
};

}  // namespace vernacopter::milp
