#pragma once
/// \file
/// Solver machinery, internal: users call milp::solve (solve.hpp) on a model (model.hpp).
///
/// Factorization of a simplex basis B: a sparse LU at each refactorization and product-form
/// updates (one eta column per basis change) in between.
///
/// LU: left-looking (Gilbert–Peierls). Singleton columns (logicals in particular) are pivoted
/// first; the other columns follow in order of increasing count in the rows still unpivoted.
/// Each column is solved against the L built so far (only the steps it reaches), and its pivot
/// is chosen by threshold partial pivoting (|x_i| ≥ 0.1·max) preferring the row with the
/// fewest entries left, which keeps fill low on the mostly triangular bases of LP relaxations.
/// The result is B·Q = L·U with L unit lower triangular stored by columns in row space and U
/// upper triangular stored by columns in step space.
///
/// A column whose remaining part is numerically zero (below 1e-9) is dependent: it is dropped
/// and the logical (−e_r) of a row left without a pivot takes its place. repairs() reports
/// these (basis position, row) pairs so the simplex can change its basis to match.
///
/// Updates: with B_k = B_0 E_1 ... E_k, where E_t is the identity with column r_t replaced by
/// alpha_t = B_{t-1}^{-1} a_q, FTRAN applies B_0^{-1} then E_1^{-1}, ..., E_k^{-1}; BTRAN
/// applies E_k^{-T}, ..., E_1^{-T} then B_0^{-T}. Updates can be rolled back to a mark (strong
/// branching and dives return to a saved basis without refactorizing).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace vernacopter::milp {

class basis_lu {
 public:
  static constexpr double pivot_threshold = 0.1;
  static constexpr double singular_tol = 1e-9;

  /// A point to roll back to: valid while no refactorization happened since.
  struct mark {
    unsigned generation = 0;
    std::size_t etas = 0;
  };

  /// Factorizes the m×m matrix whose k-th column is given by column(k, idx, val), which must
  /// append the column's row indices and values. Returns false if columns had to be replaced
  /// by logicals (see repairs()); the factorization is then that of the repaired matrix.
  template <class ColumnFn>
  bool factorize(int m, ColumnFn&& column) {
    m_ = m;
    ++generation_;
    clear_etas();
    repairs_.clear();
    const auto M = static_cast<std::size_t>(m);
    // Gather the columns.
    cstart_.assign(M + 1, 0);
    cidx_.clear();
    cval_.clear();
    std::vector<int> idx;
    std::vector<double> val;
    for (int k = 0; k < m; ++k) {
      idx.clear();
      val.clear();
      column(k, idx, val);
      for (std::size_t t = 0; t < idx.size(); ++t)
        if (val[t] != 0.0) cidx_.push_back(idx[t]), cval_.push_back(val[t]);
      cstart_[k + 1] = static_cast<int>(cidx_.size());
    }
    row_step_.assign(M, -1);
    row_count_.assign(M, 0);
    for (int i : cidx_) ++row_count_[i];
    row_of_step_.clear();
    pos_of_step_.clear();
    lstart_.assign(1, 0);
    lidx_.clear();
    lval_.clear();
    ustart_.assign(1, 0);
    uidx_.clear();
    uval_.clear();
    udiag_.clear();
    work_.assign(M, 0.0);
    in_nz_.assign(M, 0);
    step_seen_.assign(M, 0);
    std::vector<int> rest, singular;
    // Singleton columns first.
    for (int k = 0; k < m; ++k) {
      if (cstart_[k + 1] - cstart_[k] == 1 && row_step_[cidx_[cstart_[k]]] < 0 &&
          std::abs(cval_[cstart_[k]]) > singular_tol) {
        int r = cidx_[cstart_[k]];
        add_step(k, r, cval_[cstart_[k]]);
        --row_count_[r];
      } else {
        rest.push_back(k);
      }
    }
    // The others by their count in unpivoted rows.
    std::vector<std::pair<int, int>> order;
    for (int k : rest) {
      int c = 0;
      for (int t = cstart_[k]; t < cstart_[k + 1]; ++t) c += row_step_[cidx_[t]] < 0;
      order.emplace_back(c, k);
    }
    std::stable_sort(order.begin(), order.end(),
                     [](auto& a, auto& b) { return a.first < b.first; });
    for (auto [count, k] : order) {
      (void)count;
      if (!eliminate(k)) singular.push_back(k);
    }
    // Repair: logicals of the rows left without a pivot replace the dependent columns.
    if (!singular.empty()) {
      std::size_t s = 0;
      for (int r = 0; r < m && s < singular.size(); ++r)
        if (row_step_[r] < 0) {
          add_step(singular[s], r, -1.0);
          repairs_.emplace_back(singular[s], r);
          ++s;
        }
    }
    factor_nnz_ = lidx_.size() + uidx_.size() + M;
    for (int& j : uidx_) j = row_of_step_[j];  // U entries by row: solves run in row space
    uinv_.resize(udiag_.size());
    for (std::size_t k = 0; k < udiag_.size(); ++k) uinv_[k] = 1.0 / udiag_[k];
    lsteps_.clear();
    for (std::size_t j = 0; j + 1 < lstart_.size(); ++j)
      if (lstart_[j + 1] > lstart_[j]) lsteps_.push_back(static_cast<int>(j));
    return repairs_.empty();
  }

  /// (basis position, row) pairs, positions as given to factorize(): the position now holds
  /// the logical of that row (and pivots on it).
  const std::vector<std::pair<int, int>>& repairs() const { return repairs_; }
  int size() const { return m_; }
  int updates() const { return static_cast<int>(eta_pos_.size()); }
  std::size_t eta_nonzeros() const { return eta_index_.size(); }
  std::size_t factor_nonzeros() const { return factor_nnz_; }

  /// x := B^{-1} x. After a factorization the basis positions are the pivot rows (see
  /// pivot_rows()), so x is indexed by rows on input and output and no permutation is needed.
  void ftran(std::span<double> x) const {
    for (int j : lsteps_) {
      double v = x[row_of_step_[j]];
      if (v == 0.0) continue;
      for (int t = lstart_[j]; t < lstart_[j + 1]; ++t) x[lidx_[t]] -= lval_[t] * v;
    }
    for (int k = static_cast<int>(row_of_step_.size()); k-- > 0;) {
      const int r = row_of_step_[k];
      if (x[r] == 0.0) continue;
      double z = x[r] * uinv_[k];
      x[r] = z;
      for (int t = ustart_[k]; t < ustart_[k + 1]; ++t) x[uidx_[t]] -= uval_[t] * z;
    }
    for (std::size_t t = 0; t < eta_pos_.size(); ++t) {
      const auto r = static_cast<std::size_t>(eta_pos_[t]);
      if (x[r] == 0.0) continue;
      double xr = x[r] / eta_pivot_[t];
      x[r] = xr;
      for (std::size_t k = eta_start_[t]; k < eta_start_[t + 1]; ++k)
        x[static_cast<std::size_t>(eta_index_[k])] -= eta_value_[k] * xr;
    }
  }

  /// y := B^{-T} y (indexed by rows = basis positions, as for ftran).
  void btran(std::span<double> y) const {
    for (std::size_t t = eta_pos_.size(); t-- > 0;) {
      const auto r = static_cast<std::size_t>(eta_pos_[t]);
      double s = y[r];
      for (std::size_t k = eta_start_[t]; k < eta_start_[t + 1]; ++k)
        s -= eta_value_[k] * y[static_cast<std::size_t>(eta_index_[k])];
      y[r] = s / eta_pivot_[t];
    }
    const int K = static_cast<int>(row_of_step_.size());
    for (int k = 0; k < K; ++k) {
      const int r = row_of_step_[k];
      double s = y[r];
      for (int t = ustart_[k]; t < ustart_[k + 1]; ++t) s -= uval_[t] * y[uidx_[t]];
      y[r] = s * uinv_[k];
    }
    for (std::size_t q = lsteps_.size(); q-- > 0;) {
      const int j = lsteps_[q];
      double s = y[row_of_step_[j]];
      for (int t = lstart_[j]; t < lstart_[j + 1]; ++t) s -= lval_[t] * y[lidx_[t]];
      y[row_of_step_[j]] = s;
    }
  }

  /// For each basis position given to factorize(), the row it pivots on. The caller renumbers
  /// its basis so that position == pivot row; ftran, btran and update use that numbering.
  std::vector<int> pivot_rows() const {
    std::vector<int> r(row_of_step_.size());
    for (std::size_t k = 0; k < row_of_step_.size(); ++k) r[pos_of_step_[k]] = row_of_step_[k];
    return r;
  }

  /// Records the replacement of basis column r by a column whose FTRAN is alpha, nonzero
  /// only at the positions listed in pattern.
  void update(int r, std::span<const double> alpha, std::span<const int> pattern) {
    eta_pos_.push_back(r);
    eta_pivot_.push_back(alpha[static_cast<std::size_t>(r)]);
    for (int i : pattern) {
      double a = alpha[static_cast<std::size_t>(i)];
      if (i != r && std::abs(a) > 1e-14) eta_index_.push_back(i), eta_value_.push_back(a);
    }
    eta_start_.push_back(eta_index_.size());
  }

  mark checkpoint() const { return {generation_, eta_pos_.size()}; }

  /// Drops the updates made since mk; false (and nothing changed) if a refactorization happened.
  bool rollback(const mark& mk) {
    if (mk.generation != generation_ || mk.etas > eta_pos_.size()) return false;
    eta_pos_.resize(mk.etas);
    eta_pivot_.resize(mk.etas);
    eta_start_.resize(mk.etas + 1);
    eta_index_.resize(eta_start_.back());
    eta_value_.resize(eta_start_.back());
    return true;
  }

 private:
  void add_step(int pos, int row, double diag) {
    row_step_[row] = static_cast<int>(row_of_step_.size());
    row_of_step_.push_back(row);
    pos_of_step_.push_back(pos);
    udiag_.push_back(diag);
    lstart_.push_back(static_cast<int>(lidx_.size()));
    ustart_.push_back(static_cast<int>(uidx_.size()));
  }

  /// One left-looking step for basis column k; false if it is dependent.
  bool eliminate(int k) {
    nz_.clear();
    for (int t = cstart_[k]; t < cstart_[k + 1]; ++t) {
      int i = cidx_[t];
      work_[i] = cval_[t];
      in_nz_[i] = 1;
      nz_.push_back(i);
    }
    // Steps reached through L (any order), then applied in step order.
    reach_.clear();
    stack_.clear();
    for (int i : nz_)
      if (row_step_[i] >= 0 && !step_seen_[row_step_[i]])
        step_seen_[row_step_[i]] = 1, stack_.push_back(row_step_[i]);
    while (!stack_.empty()) {
      int j = stack_.back();
      stack_.pop_back();
      reach_.push_back(j);
      for (int t = lstart_[j]; t < lstart_[j + 1]; ++t) {
        int i = lidx_[t];
        if (!in_nz_[i]) in_nz_[i] = 1, nz_.push_back(i);
        int s = row_step_[i];
        if (s >= 0 && !step_seen_[s]) step_seen_[s] = 1, stack_.push_back(s);
      }
    }
    std::sort(reach_.begin(), reach_.end());
    for (int j : reach_) {
      step_seen_[j] = 0;
      double v = work_[row_of_step_[j]];
      if (v == 0.0) continue;
      for (int t = lstart_[j]; t < lstart_[j + 1]; ++t) work_[lidx_[t]] -= lval_[t] * v;
    }
    double big = 0.0;
    for (int i : nz_)
      if (row_step_[i] < 0) big = std::max(big, std::abs(work_[i]));
    int r = -1;
    if (big > singular_tol) {
      int best_count = 0;
      double best_abs = 0.0;
      for (int i : nz_) {
        if (row_step_[i] >= 0) continue;
        double a = std::abs(work_[i]);
        if (a < pivot_threshold * big) continue;
        if (r < 0 || row_count_[i] < best_count || (row_count_[i] == best_count && a > best_abs))
          r = i, best_count = row_count_[i], best_abs = a;
      }
    }
    if (r >= 0) {
      // U column: the reached steps; L column: the other unpivoted rows.
      for (int j : reach_) {
        double u = work_[row_of_step_[j]];
        if (u != 0.0) uidx_.push_back(j), uval_.push_back(u);
      }
      const double piv = work_[r];
      for (int i : nz_)
        if (row_step_[i] < 0 && i != r) {
          double l = work_[i] / piv;
          if (std::abs(l) > 1e-14) lidx_.push_back(i), lval_.push_back(l);
        }
      row_step_[r] = static_cast<int>(row_of_step_.size());
      row_of_step_.push_back(r);
      pos_of_step_.push_back(k);
      udiag_.push_back(piv);
      lstart_.push_back(static_cast<int>(lidx_.size()));
      ustart_.push_back(static_cast<int>(uidx_.size()));
      for (int t = cstart_[k]; t < cstart_[k + 1]; ++t) --row_count_[cidx_[t]];
    }
    for (int i : nz_) work_[i] = 0.0, in_nz_[i] = 0;
    return r >= 0;
  }

  void clear_etas() {
    eta_pos_.clear();
    eta_pivot_.clear();
    eta_index_.clear();
    eta_value_.clear();
    eta_start_.assign(1, 0);
  }

  int m_ = 0;
  unsigned generation_ = 0;
  std::size_t factor_nnz_ = 0;
  // Columns of B while factorizing.
  std::vector<int> cstart_, cidx_;
  std::vector<double> cval_;
  // Factors: step j pivots row row_of_step_[j] for basis position pos_of_step_[j].
  std::vector<int> row_step_, row_count_, row_of_step_, pos_of_step_;
  std::vector<int> lstart_, lidx_, ustart_, uidx_;
  std::vector<double> lval_, uval_, udiag_, uinv_;
  std::vector<int> lsteps_;  ///< steps with a nonempty L column
  std::vector<std::pair<int, int>> repairs_;
  // Eta file.
  std::vector<int> eta_pos_;
  std::vector<double> eta_pivot_;
  std::vector<std::size_t> eta_start_{0};
  std::vector<int> eta_index_;
  std::vector<double> eta_value_;
  // Scratch.
  std::vector<double> work_;
  std::vector<char> in_nz_, step_seen_;
  std::vector<int> nz_, reach_, stack_;
};

}  // namespace vernacopter::milp
