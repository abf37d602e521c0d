#pragma once
/// \file
/// Solver machinery, internal: users call milp::solve (solve.hpp) on a model (model.hpp).
///
/// A bounded-variable simplex solver for LP relaxations: dual simplex (dual steepest-edge
/// pricing, bound-flipping ratio test with Harris tolerances) as the workhorse, a primal simplex
/// for clean-up and objective changes, on a factorized basis (lu.hpp) with warm starts.
///
/// Internal form: every row i gets a logical variable s_i = a_i·x with the row bounds as its
/// bounds, so the constraints read [A −I](x, s) = 0 and all bounds are on variables. Variables
/// may be free, one-sided, boxed or fixed; rows may be ranged or equalities.
///
/// Scaling: a few passes of geometric row/column scaling followed by equilibration (largest
/// entry 1 in every column), with factors rounded to powers of two so scaling is exact in
/// floating point. All tolerances below apply to the scaled problem.
///
/// Tolerances (scaled problem):
///   - primal feasibility 1e-7: a basic variable is infeasible when it is more than this
///     outside its bounds; the dual simplex prices only such rows.
///   - dual feasibility 1e-7: a reduced cost of the wrong sign smaller than this is accepted.
///     The Harris ratio test relaxes the dual step by this amount so that, among near-ties,
///     the candidate with the largest pivot is chosen; a resulting negative step is replaced
///     by zero and the entering cost shifted, shifts are removed at the end (and the primal
///     simplex repairs any dual infeasibility that removal creates).
///   - pivot 1e-7: entries of the pivot row/column smaller than this are never pivots.
///
/// Dual phase 1 (a start that is not dual feasible) solves the auxiliary problem with bounds
/// [0,1], [−1,0], [−1,1], [0,0] for lower-bounded, upper-bounded, free and boxed variables; its
/// optimum is zero exactly when its final basis is dual feasible for the real bounds.

#include "lu.hpp"
#include "model.hpp"
#include "problem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace vernacopter::milp {

enum class lp_status : std::uint8_t {
  optimal,
  infeasible,
  unbounded,
  cutoff,           ///< the objective provably exceeds limits::cutoff
  iteration_limit,  ///< the current point is dual feasible: objective() is a lower bound
  time_limit,
  error
};

/// Where a variable sits: in the basis, or nonbasic at a bound (zero: a free nonbasic variable).
enum class var_status : std::uint8_t { basic, lower, upper, zero };

/// A simplex basis: one status per column followed by one per row (its logical).
struct lp_basis {
  std::vector<var_status> status;
  bool empty() const { return status.empty(); }
};

struct lp_limits {
  long iterations = std::numeric_limits<long>::max();
  double cutoff = inf;  ///< minimisation objective above which the solve may stop
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

class simplex {
 public:
  static constexpr double primal_tol = 1e-7;
  static constexpr double dual_tol = 1e-7;
  static constexpr double pivot_tol = 1e-7;
  static constexpr int refactor_interval = 100;

  explicit simplex(const lp_problem& p) { load(p); }

  int rows() const { return m_; }
  int cols() const { return n_; }
  long iterations() const { return iterations_; }
  const std::string& message() const { return message_; }

  // ---- problem changes (unscaled values) ----------------------------------------------------
  void set_col_bounds(int j, double lo, double up) {
    auto u = static_cast<std::size_t>(j);
    lo_[u] = lo / cscale_[u];
    up_[u] = up / cscale_[u];
    if (status_[u] != var_status::basic) {
      place_nonbasic(u);
      primal_dirty_ = true;
    }
  }
  double col_lower(int j) const { return lo_[static_cast<std::size_t>(j)] * cscale_[j]; }
  double col_upper(int j) const { return up_[static_cast<std::size_t>(j)] * cscale_[j]; }

  /// Replaces the linear costs (length cols(); the offset stays); the basis is kept.
  void set_costs(std::span<const double> c) {
    for (int j = 0; j < n_; ++j) cost_[j] = c[static_cast<std::size_t>(j)] * cscale_[j];
    std::fill(cost_.begin() + n_, cost_.end(), 0.0);
    wcost_ = cost_;
    shifted_ = false;
    dual_dirty_ = true;
  }
  double cost(int j) const { return cost_[static_cast<std::size_t>(j)] / cscale_[j]; }

  // ---- basis --------------------------------------------------------------------------------
  lp_basis basis() const { return {status_}; }

  /// Installs a basis (e.g. a parent node's). A basis of the wrong size, with the wrong number
  /// of basic variables, or singular, is replaced by the slack basis.
  void set_basis(const lp_basis& b) {
    if (b.status.size() != static_cast<std::size_t>(N_) ||
        std::count(b.status.begin(), b.status.end(), var_status::basic) != m_) {
      slack_basis();
      return;
    }
    status_ = b.status;
    basic_.clear();
    for (int j = 0; j < N_; ++j) {
      pos_[j] = -1;
      if (status_[j] == var_status::basic) {
        pos_[j] = static_cast<int>(basic_.size());
        basic_.push_back(j);
      } else {
        place_nonbasic(static_cast<std::size_t>(j));
      }
    }
    std::fill(dse_.begin(), dse_.end(), 1.0);
    need_factor_ = true;
  }

  /// The slack basis: all logicals basic, structurals at the bound their cost prefers.
  void slack_basis() {
    basic_.resize(static_cast<std::size_t>(m_));
    for (int j = 0; j < n_; ++j) {
      status_[j] = cost_[j] < 0 ? var_status::upper : var_status::lower;
      pos_[j] = -1;
      place_nonbasic(static_cast<std::size_t>(j));
    }
    for (int i = 0; i < m_; ++i) {
      status_[n_ + i] = var_status::basic;
      pos_[n_ + i] = i;
      basic_[i] = n_ + i;
    }
    std::fill(dse_.begin(), dse_.end(), 1.0);
    need_factor_ = true;
  }

  /// Full state for a cheap return (strong branching, dives): bounds, basis and values; the
  /// factorization is rolled back when no refactorization happened in between.
  struct snapshot {
    std::vector<double> lo, up, x, d, dse, wcost;
    std::vector<var_status> status;
    std::vector<int> basic;
    basis_lu::mark mark;
    bool valid = false, primal_dirty = true, dual_dirty = true, shifted = false;
  };
  snapshot save() const {
    return {lo_,
            up_,
            x_,
            d_,
            dse_,
            wcost_,
            status_,
            basic_,
            lu_.checkpoint(),
            !need_factor_,
            primal_dirty_,
            dual_dirty_};
  }
  void restore(const snapshot& s) {
    lo_ = s.lo;
    up_ = s.up;
    x_ = s.x;
    d_ = s.d;
    dse_ = s.dse;
    wcost_ = s.wcost;
    shifted_ = s.shifted;
    status_ = s.status;
    basic_ = s.basic;
    std::fill(pos_.begin(), pos_.end(), -1);
    for (int r = 0; r < m_; ++r) pos_[basic_[r]] = r;
    primal_dirty_ = s.primal_dirty;
    dual_dirty_ = s.dual_dirty;
    if (!s.valid || !lu_.rollback(s.mark)) need_factor_ = true, primal_dirty_ = dual_dirty_ = true;
  }

  // ---- results (unscaled) -------------------------------------------------------------------
  double objective() const {
    double f = offset_;
    for (int j = 0; j < n_; ++j) f += cost_[j] * x_[j];
    return f;
  }
  double value(int j) const { return x_[static_cast<std::size_t>(j)] * cscale_[j]; }
  std::vector<double> solution() const {
    std::vector<double> x(static_cast<std::size_t>(n_));
    for (int j = 0; j < n_; ++j) x[j] = value(j);
    return x;
  }
  /// Reduced cost of column j at the current basis (0 for basic columns).
  double reduced_cost(int j) const { return d_[static_cast<std::size_t>(j)] / cscale_[j]; }
  var_status status(int j) const { return status_[static_cast<std::size_t>(j)]; }
  /// The variable basic at position r (0 ≤ r < rows()): a column j < cols(), or cols() + i
  /// for the logical of row i (its value is row i's activity).
  int basic_variable(int r) const { return basic_[static_cast<std::size_t>(r)]; }
  /// Unscaled value and bounds of any variable, logicals included.
  double var_value(int j) const { return x_[static_cast<std::size_t>(j)] * unscale(j); }
  double var_lower(int j) const { return lo_[static_cast<std::size_t>(j)] * unscale(j); }
  double var_upper(int j) const { return up_[static_cast<std::size_t>(j)] * unscale(j); }

  /// Row r of the tableau in unscaled terms, for cut generation at an optimal basis: with
  /// v_p the variable basic at r, v_p + Σ_j alpha_j v_j = 0 over the nonbasic variables j.
  /// Entries come as (j, alpha_j) pairs; entries below 1e-11 (scaled) are left out.
  std::vector<std::pair<int, double>> tableau_row(int r) {
    if (need_factor_ && !refactor()) return {};
    rho_.assign(static_cast<std::size_t>(m_), 0.0);
    rho_[static_cast<std::size_t>(r)] = 1.0;
    lu_.btran(rho_);
    pivot_row(rho_);
    const int p = basic_[static_cast<std::size_t>(r)];
    const double sp = unscale(p);
    std::vector<std::pair<int, double>> out;
    for (int j : row_nz_) {
      const auto u = static_cast<std::size_t>(j);
      if (status_[u] == var_status::basic || std::abs(row_[u]) < 1e-11) continue;
      out.emplace_back(j, row_[u] * sp / unscale(j));
    }
    return out;
  }

  /// Largest bound violation of a basic variable in the scaled problem.
  double primal_infeasibility() const {
    double worst = 0.0;
    for (int j : basic_) worst = std::max(worst, infeasibility(static_cast<std::size_t>(j)));
    return worst;
  }

  // ---- solving ------------------------------------------------------------------------------
  lp_status solve(const lp_limits& lim = {}) {
    limits_ = lim;
    start_iterations_ = iterations_;
    message_.clear();
    if (!prepare()) return lp_status::error;
    for (int round = 0; round < 12; ++round) {
      flip_to_dual_feasible();
      lp_status st;
      if (dual_infeasibilities() > 0) {
        if (primal_infeasibility() <= primal_tol) {
          st = primal();
        } else {
          st = dual_phase1();
          if (st == lp_status::unbounded) st = resolve_dual_infeasible();
          if (st != lp_status::optimal) return finish(st);
          continue;
        }
      } else {
        st = dual();
      }
      if (st == lp_status::optimal) {
        // Remove cost shifts, recompute everything from the factorization and verify.
        if (shifted_) wcost_ = cost_, shifted_ = false;
        compute_primal();
        compute_dual();
        flip_to_dual_feasible();
        if (primal_infeasibility() <= primal_tol && dual_infeasibilities() == 0)
          return finish(lp_status::optimal);
        continue;
      }
      if (st == lp_status::infeasible) {
        if (!confirmed_) {  // one fresh factorization before believing it
          confirmed_ = true;
          if (!refactor()) return finish(lp_status::error);
          continue;
        }
        return finish(st);
      }
      return finish(st);
    }
    message_ = "simplex: no convergence after repeated clean-up rounds";
    return finish(lp_status::error);
  }

 private:
  // ---- setup --------------------------------------------------------------------------------
  void load(const lp_problem& p) {
    n_ = p.cols;
    m_ = p.rows;
    N_ = n_ + m_;
    offset_ = p.offset;
    start_ = p.start;
    index_ = p.index;
    value_ = p.value;
    scale();
    // Row-wise copy (of the scaled matrix) for pivot rows.
    row_wise_copy(m_, n_, start_, index_, value_, rstart_, rindex_, rvalue_);
    lo_.resize(static_cast<std::size_t>(N_));
    up_.resize(static_cast<std::size_t>(N_));
    cost_.assign(static_cast<std::size_t>(N_), 0.0);
    for (int j = 0; j < n_; ++j) {
      lo_[j] = p.col_lo[j] / cscale_[j];
      up_[j] = p.col_up[j] / cscale_[j];
      cost_[j] = p.cost[j] * cscale_[j];
    }
    for (int i = 0; i < m_; ++i) {
      lo_[n_ + i] = p.row_lo[i] * rscale_[i];
      up_[n_ + i] = p.row_up[i] * rscale_[i];
    }
    wcost_ = cost_;
    x_.assign(static_cast<std::size_t>(N_), 0.0);
    d_.assign(static_cast<std::size_t>(N_), 0.0);
    status_.assign(static_cast<std::size_t>(N_), var_status::lower);
    pos_.assign(static_cast<std::size_t>(N_), -1);
    dse_.assign(static_cast<std::size_t>(m_), 1.0);
    work_.assign(static_cast<std::size_t>(m_), 0.0);
    slack_basis();
  }

  static double pow2(double s) { return std::exp2(std::round(std::log2(s))); }
  /// Unscaled value = scaled value × this (a column's scale, or one over a row's).
  double unscale(int j) const {
    return j < n_ ? cscale_[static_cast<std::size_t>(j)]
                  : 1.0 / rscale_[static_cast<std::size_t>(j - n_)];
  }

  void scale() {
    rscale_.assign(static_cast<std::size_t>(m_), 1.0);
    cscale_.assign(static_cast<std::size_t>(n_), 1.0);
    if (index_.empty()) return;
    std::vector<double> rmin(static_cast<std::size_t>(m_)), rmax(static_cast<std::size_t>(m_));
    for (int pass = 0; pass < 6; ++pass) {
      std::fill(rmin.begin(), rmin.end(), inf);
      std::fill(rmax.begin(), rmax.end(), 0.0);
      for (int j = 0; j < n_; ++j)
        for (int k = start_[j]; k < start_[j + 1]; ++k) {
          double a = std::abs(value_[k]) * cscale_[j];
          rmin[index_[k]] = std::min(rmin[index_[k]], a);
          rmax[index_[k]] = std::max(rmax[index_[k]], a);
        }
      for (int i = 0; i < m_; ++i)
        if (rmax[i] > 0) rscale_[i] = pass < 4 ? 1.0 / std::sqrt(rmin[i] * rmax[i]) : 1.0 / rmax[i];
      for (int j = 0; j < n_; ++j) {
        double lo = inf, hi = 0.0;
        for (int k = start_[j]; k < start_[j + 1]; ++k) {
          double a = std::abs(value_[k]) * rscale_[index_[k]];
          lo = std::min(lo, a), hi = std::max(hi, a);
        }
        if (hi > 0) cscale_[j] = pass < 4 ? 1.0 / std::sqrt(lo * hi) : 1.0 / hi;
      }
    }
    for (auto& s : rscale_) s = pow2(s);
    for (auto& s : cscale_) s = pow2(s);
    for (int j = 0; j < n_; ++j)
      for (int k = start_[j]; k < start_[j + 1]; ++k) value_[k] *= rscale_[index_[k]] * cscale_[j];
  }

  // ---- basic linear algebra -----------------------------------------------------------------
  /// Adds mult·(column j of [A −I]) to dense v.
  void add_column(int j, double mult, std::vector<double>& v) const {
    if (j >= n_) {
      v[j - n_] -= mult;
      return;
    }
    for (int k = start_[j]; k < start_[j + 1]; ++k) v[index_[k]] += mult * value_[k];
  }
  /// a_j · y.
  double dot_column(int j, const std::vector<double>& y) const {
    if (j >= n_) return -y[j - n_];
    double s = 0.0;
    for (int k = start_[j]; k < start_[j + 1]; ++k) s += value_[k] * y[index_[k]];
    return s;
  }

  bool refactor() {
    auto column = [this](int k, std::vector<int>& idx, std::vector<double>& val) {
      int j = basic_[k];
      if (j >= n_) {
        idx.push_back(j - n_);
        val.push_back(-1.0);
      } else {
        for (int t = start_[j]; t < start_[j + 1]; ++t)
          idx.push_back(index_[t]), val.push_back(value_[t]);
      }
    };
    if (!lu_.factorize(m_, column)) {
      // Dependent columns were replaced by logicals: make the basis match.
      for (auto [r, row] : lu_.repairs()) {
        int out = basic_[r], in = n_ + row;
        status_[out] = var_status::lower;
        pos_[out] = -1;
        place_nonbasic(static_cast<std::size_t>(out));
        basic_[r] = in;
        status_[in] = var_status::basic;
        dse_[r] = 1.0;
      }
    }
    // Renumber the basis so that position == pivot row (what the factors expect).
    const auto rows = lu_.pivot_rows();
    std::vector<int> basic(basic_.size());
    std::vector<double> dse(dse_.size());
    for (int k = 0; k < m_; ++k) basic[rows[k]] = basic_[k], dse[rows[k]] = dse_[k];
    basic_ = std::move(basic);
    dse_ = std::move(dse);
    for (int k = 0; k < m_; ++k) pos_[basic_[k]] = k;
    need_factor_ = false;
    compute_primal();
    compute_dual();
    return true;
  }

  bool prepare() {
    if (need_factor_) return refactor();
    if (primal_dirty_) compute_primal();
    if (dual_dirty_) compute_dual();
    return true;
  }

  void compute_primal() {
    std::fill(work_.begin(), work_.end(), 0.0);
    for (int j = 0; j < N_; ++j)
      if (status_[j] != var_status::basic && x_[j] != 0.0) add_column(j, -x_[j], work_);
    lu_.ftran(work_);
    for (int r = 0; r < m_; ++r) x_[basic_[r]] = work_[r];
    primal_dirty_ = false;
  }

  void compute_dual() {
    for (int r = 0; r < m_; ++r) work_[r] = wcost_[basic_[r]];
    lu_.btran(work_);
    for (int j = 0; j < N_; ++j)
      d_[j] = status_[j] == var_status::basic ? 0.0 : wcost_[j] - dot_column(j, work_);
    dual_dirty_ = false;
  }

  void place_nonbasic(std::size_t j) {
    bool lf = std::isfinite(lo_[j]), uf = std::isfinite(up_[j]);
    auto& s = status_[j];
    if (s == var_status::upper && !uf) s = lf ? var_status::lower : var_status::zero;
    if (s == var_status::lower && !lf) s = uf ? var_status::upper : var_status::zero;
    if (s == var_status::zero && (lf || uf)) s = lf ? var_status::lower : var_status::upper;
    if (s == var_status::basic)
      s = lf ? var_status::lower : uf ? var_status::upper : var_status::zero;
    x_[j] = s == var_status::lower ? lo_[j] : s == var_status::upper ? up_[j] : 0.0;
  }

  double infeasibility(std::size_t j) const {
    return std::max({lo_[j] - x_[j], x_[j] - up_[j], 0.0});
  }
  bool fixed(std::size_t j) const { return lo_[j] == up_[j]; }
  bool boxed(std::size_t j) const { return std::isfinite(lo_[j]) && std::isfinite(up_[j]); }

  /// Moves boxed nonbasic variables to the bound their reduced cost asks for.
  void flip_to_dual_feasible() {
    bool moved = false;
    for (int j = 0; j < N_; ++j) {
      auto u = static_cast<std::size_t>(j);
      if (status_[u] == var_status::basic || !boxed(u) || fixed(u)) continue;
      if (status_[u] == var_status::lower && d_[u] < -dual_tol) {
        status_[u] = var_status::upper, x_[u] = up_[u], moved = true;
      } else if (status_[u] == var_status::upper && d_[u] > dual_tol) {
        status_[u] = var_status::lower, x_[u] = lo_[u], moved = true;
      }
    }
    if (moved) compute_primal();
  }

  /// Nonbasic variables whose reduced cost has the wrong sign for their status.
  int dual_infeasibilities() const {
    int count = 0;
    for (int j = 0; j < N_; ++j) count += dual_infeasible(static_cast<std::size_t>(j));
    return count;
  }
  bool dual_infeasible(std::size_t j) const {
    if (status_[j] == var_status::basic || fixed(j)) return false;
    switch (status_[j]) {
      case var_status::lower:
        return d_[j] < -dual_tol;
      case var_status::upper:
        return d_[j] > dual_tol;
      case var_status::zero:
        return std::abs(d_[j]) > dual_tol;
      default:
        return false;
    }
  }

  // Polled at the top of every pass of the dual and primal loops, pivot or not (a pass that
  // refactorizes or flips bounds only must not escape the deadline); the clock every 64th.
  bool out_of_time() {
    if ((++time_polls_ & 63) != 0) return false;
    return std::chrono::steady_clock::now() >= limits_.deadline;
  }
  bool out_of_iterations() const { return iterations_ - start_iterations_ >= limits_.iterations; }

  lp_status finish(lp_status st) {
    confirmed_ = false;
    if (st == lp_status::error && message_.empty()) message_ = "simplex: numerical trouble";
    return st;
  }

  /// Values beyond double range (costs near 1e308, say) turned the duals into inf or NaN.
  lp_status overflow() {
    message_ = "simplex: reduced costs overflowed (objective or matrix values too large)";
    return lp_status::error;
  }

  double working_objective() const {
    double f = offset_;
    for (int j = 0; j < N_; ++j) f += wcost_[j] * x_[j];
    return f;
  }

  /// Pivot row alpha_r = rho·[A −I] into row_ (dense over all variables, zero outside the
  /// index list row_nz_, which also lets the ratio test and dual update skip the zeros).
  void pivot_row(const std::vector<double>& rho) {
    if (row_.size() != static_cast<std::size_t>(N_)) {
      row_.assign(static_cast<std::size_t>(N_), 0.0);
      row_mark_.assign(static_cast<std::size_t>(N_), 0);
      row_nz_.clear();
    }
    for (int j : row_nz_) row_[j] = 0.0, row_mark_[j] = 0;
    row_nz_.clear();
    for (int i = 0; i < m_; ++i) {
      double ri = rho[i];
      if (std::abs(ri) < 1e-13) continue;
      for (int k = rstart_[i]; k < rstart_[i + 1]; ++k) {
        int j = rindex_[k];
        if (!row_mark_[j]) row_mark_[j] = 1, row_nz_.push_back(j);
        row_[j] += ri * rvalue_[k];
      }
      row_[n_ + i] = -ri;
      row_mark_[n_ + i] = 1;
      row_nz_.push_back(n_ + i);
    }
  }

  /// Nonzero positions of col_ into col_nz_ (used by the updates and the eta column).
  void col_pattern() {
    col_nz_.clear();
    for (int i = 0; i < m_; ++i)
      if (col_[i] != 0.0) col_nz_.push_back(i);
  }

  /// Basis change (col_ and col_nz_ hold the entering column's FTRAN): q enters at position r, the
  /// leaving variable goes to leave_status.
  void pivot(int r, int q, var_status leave_status, double leave_value) {
    int p = basic_[r];
    status_[p] = leave_status;
    x_[p] = leave_value;
    pos_[p] = -1;
    basic_[r] = q;
    pos_[q] = r;
    status_[q] = var_status::basic;
    lu_.update(r, col_, col_nz_);
    ++iterations_;
  }

  /// Refactorizes when the eta file is long; returns false on failure.
  bool maybe_refactor() {
    if (lu_.updates() < refactor_interval &&
        lu_.eta_nonzeros() < 4 * lu_.factor_nonzeros() + 10 * static_cast<std::size_t>(m_))
      return true;
    return refactor();
  }

  // ---- dual simplex -------------------------------------------------------------------------
  struct candidate {
    int j;
    double t, a;
  };

  /// Dual phase 2 from a dual feasible basis. optimal = primal feasible (w.r.t. working costs).
  lp_status dual(bool use_cutoff = true) {
    int trouble = 0;
    for (;;) {
      if (out_of_iterations()) return lp_status::iteration_limit;
      if (out_of_time()) return lp_status::time_limit;
      if (!maybe_refactor()) return lp_status::error;
      // The dual objective only grows: checking it every few iterations is enough.
      if (use_cutoff && (iterations_ & 7) == 0 && std::isfinite(limits_.cutoff) && !shifted_ &&
          working_objective() > limits_.cutoff)
        return lp_status::cutoff;
      // Pricing: dual steepest edge.
      int r = -1;
      double best = 0.0;
      for (int i = 0; i < m_; ++i) {
        double v = infeasibility(static_cast<std::size_t>(basic_[i]));
        if (v <= primal_tol) continue;
        double score = v * v / dse_[i];
        if (score > best) best = score, r = i;
      }
      if (r < 0) return lp_status::optimal;
      const int p = basic_[r];
      const bool to_lower = x_[p] < lo_[p];
      const double s = to_lower ? -1.0 : 1.0;
      const double bound = to_lower ? lo_[p] : up_[p];
      double slope = std::abs(x_[p] - bound);
      // BTRAN and pivot row.
      rho_.assign(static_cast<std::size_t>(m_), 0.0);
      rho_[r] = 1.0;
      lu_.btran(rho_);
      pivot_row(rho_);
      // Bound-flipping ratio test with Harris tolerances.
      cands_.clear();
      for (int j : row_nz_) {
        auto u = static_cast<std::size_t>(j);
        if (status_[u] == var_status::basic || fixed(u)) continue;
        double at = s * row_[u];
        if (std::abs(at) <= pivot_tol) continue;
        if (status_[u] == var_status::lower && at < 0) continue;
        if (status_[u] == var_status::upper && at > 0) continue;
        const double t = d_[u] / at;
        if (std::isnan(t)) return overflow();  // a NaN breaks the sort and the pass below
        cands_.push_back({j, t, std::abs(at)});
      }
      if (cands_.empty()) return lp_status::infeasible;
      std::sort(cands_.begin(), cands_.end(),
                [](const candidate& a, const candidate& b) { return a.t < b.t; });
      std::vector<double>& sufmin = tmp_;
      sufmin.assign(cands_.size() + 1, inf);
      for (std::size_t k = cands_.size(); k-- > 0;)
        sufmin[k] = std::min(sufmin[k + 1], cands_[k].t + dual_tol / cands_[k].a);
      std::size_t at = 0;
      int q = -1;
      std::size_t flip_end = 0;
      while (at < cands_.size()) {
        double th = sufmin[at];
        std::size_t e = at;
        double reduction = 0.0;
        while (e < cands_.size() && cands_[e].t <= th) {
          auto u = static_cast<std::size_t>(cands_[e].j);
          reduction += cands_[e].a * (up_[u] - lo_[u]);  // inf for unboxed
          ++e;
        }
        if (e == at) return overflow();  // no breakpoint within th: only with inf/NaN values
        // Pass the breakpoints only if the slope stays clearly positive after them.
        if (std::isfinite(reduction) && slope - reduction > 1e-9) {
          slope -= reduction;
          flip_end = e;
          at = e;
          continue;
        }
        double big = 0.0;
        for (std::size_t k = at; k < e; ++k)
          if (cands_[k].a > big) big = cands_[k].a, q = cands_[k].j;
        break;
      }
      if (q < 0) return lp_status::infeasible;
      // FTRAN of the entering column; consistency check against the pivot row.
      col_.assign(static_cast<std::size_t>(m_), 0.0);
      add_column(q, 1.0, col_);
      lu_.ftran(col_);
      const double arq = row_[q];
      if (std::abs(col_[r] - arq) > 1e-7 * (1.0 + std::abs(arq)) || std::abs(col_[r]) < pivot_tol) {
        if (++trouble > 3) {
          message_ = "simplex: pivot row and column disagree (ill-conditioned basis)";
          return lp_status::error;
        }
        if (!refactor()) return lp_status::error;
        continue;
      }
      // Dual step (zero with a cost shift when Harris chose a slightly wrong-signed d_q).
      double theta_d = d_[q] / arq;
      if (s * theta_d < 0.0) {
        wcost_[q] -= d_[q];
        shifted_ = true;
        d_[q] = 0.0;
        theta_d = 0.0;
      }
      for (int j : row_nz_)
        if (status_[j] != var_status::basic) d_[j] -= theta_d * row_[j];
      d_[q] = 0.0;
      // Bound flips of the passed breakpoints.
      if (flip_end > 0) {
        std::vector<double>& delta = tmp2_;
        delta.assign(static_cast<std::size_t>(m_), 0.0);
        for (std::size_t k = 0; k < flip_end; ++k) {
          auto u = static_cast<std::size_t>(cands_[k].j);
          double to = status_[u] == var_status::lower ? up_[u] : lo_[u];
          add_column(cands_[k].j, to - x_[u], delta);
          status_[u] = status_[u] == var_status::lower ? var_status::upper : var_status::lower;
          x_[u] = to;
        }
        lu_.ftran(delta);
        for (int i = 0; i < m_; ++i) x_[basic_[i]] -= delta[i];
      }
      // DSE: tau = B^{-1} rho.
      double wr = 0.0;
      for (double v : rho_) wr += v * v;
      tau_ = rho_;
      lu_.ftran(tau_);
      // Primal step (over the nonzeros of the entering column).
      col_pattern();
      const double theta_p = (x_[p] - bound) / col_[r];
      for (int i : col_nz_) x_[basic_[i]] -= theta_p * col_[i];
      x_[q] += theta_p;
      for (int i : col_nz_) {
        if (i == r) continue;
        double ratio = col_[i] / col_[r];
        dse_[i] = std::max(dse_[i] - 2.0 * ratio * tau_[i] + ratio * ratio * wr, 1e-8);
      }
      dse_[r] = std::max(wr / (col_[r] * col_[r]), 1e-8);
      pivot(r, q, to_lower ? var_status::lower : var_status::upper, bound);
      d_[p] = -theta_d;
      trouble = 0;
    }
  }

  /// Dual phase 1 on the auxiliary box problem. optimal: now dual feasible for the real
  /// bounds; unbounded: the real problem is dual infeasible.
  lp_status dual_phase1() {
    std::vector<double> lo = lo_, up = up_;
    for (int j = 0; j < N_; ++j) {
      bool lf = std::isfinite(lo[j]), uf = std::isfinite(up[j]);
      lo_[j] = lf && uf ? 0.0 : lf ? 0.0 : -1.0;
      up_[j] = lf && uf ? 0.0 : uf ? 0.0 : 1.0;
      if (status_[j] != var_status::basic) {
        status_[j] = d_[j] >= 0 ? var_status::lower : var_status::upper;
        place_nonbasic(static_cast<std::size_t>(j));
      }
    }
    compute_primal();
    lp_status st = dual(false);
    lo_ = lo;
    up_ = up;
    for (int j = 0; j < N_; ++j) {
      if (status_[j] == var_status::basic) continue;
      if (std::isfinite(lo_[j]) && std::isfinite(up_[j]))
        status_[j] = d_[j] >= 0 ? var_status::lower : var_status::upper;
      place_nonbasic(static_cast<std::size_t>(j));
    }
    compute_primal();
    if (st != lp_status::optimal) return st == lp_status::infeasible ? lp_status::error : st;
    if (shifted_) {
      wcost_ = cost_;
      shifted_ = false;
      compute_dual();
    }
    flip_to_dual_feasible();
    return dual_infeasibilities() > 0 ? lp_status::unbounded : lp_status::optimal;
  }

  /// The problem is dual infeasible: it is unbounded if primal feasible, else infeasible.
  /// Decided by finding a feasible point (zero costs, dual simplex), then the primal simplex.
  lp_status resolve_dual_infeasible() {
    std::vector<double> keep = cost_;
    std::fill(wcost_.begin(), wcost_.end(), 0.0);
    cost_ = wcost_;
    compute_dual();
    lp_status st = dual(false);
    cost_ = keep;
    wcost_ = keep;
    shifted_ = false;
    compute_dual();
    if (st == lp_status::infeasible) return st;
    if (st != lp_status::optimal) return st;
    st = primal();
    if (st == lp_status::optimal) {
      compute_primal();
      compute_dual();
    }
    return st;
  }

  // ---- primal simplex -----------------------------------------------------------------------
  /// Primal phase 2 from a primal feasible basis with Dantzig pricing and a Harris ratio test.
  lp_status primal() {
    int trouble = 0;
    for (;;) {
      if (out_of_iterations()) return lp_status::iteration_limit;
      if (out_of_time()) return lp_status::time_limit;
      if (!maybe_refactor()) return lp_status::error;
      int q = -1;
      double best = dual_tol;
      for (int j = 0; j < N_; ++j) {
        auto u = static_cast<std::size_t>(j);
        if (!dual_infeasible(u)) continue;
        if (std::abs(d_[u]) > best) best = std::abs(d_[u]), q = j;
      }
      if (q < 0) return lp_status::optimal;
      const double dir = d_[q] < 0 ? 1.0 : -1.0;  // entering moves up when d < 0
      col_.assign(static_cast<std::size_t>(m_), 0.0);
      add_column(q, 1.0, col_);
      lu_.ftran(col_);
      // Harris pass 1: largest step keeping all basics within bounds + tolerance.
      double theta_max = up_[q] - lo_[q];  // bound flip of the entering variable
      for (int i = 0; i < m_; ++i) {
        double g = -dir * col_[i];  // rate of change of basic i
        if (std::abs(col_[i]) <= pivot_tol) continue;
        auto u = static_cast<std::size_t>(basic_[i]);
        if (g < 0 && std::isfinite(lo_[u]))
          theta_max = std::min(theta_max, (x_[u] - lo_[u] + primal_tol) / -g);
        else if (g > 0 && std::isfinite(up_[u]))
          theta_max = std::min(theta_max, (up_[u] - x_[u] + primal_tol) / g);
      }
      if (!std::isfinite(theta_max)) {
        message_ = "LP unbounded";
        return lp_status::unbounded;
      }
      // Pass 2: among rows whose exact ratio is within theta_max, the largest pivot.
      int r = -1;
      double big = 0.0, theta = 0.0;
      bool r_to_lower = false;
      for (int i = 0; i < m_; ++i) {
        double g = -dir * col_[i];
        if (std::abs(col_[i]) <= pivot_tol) continue;
        auto u = static_cast<std::size_t>(basic_[i]);
        double ratio;
        bool tl;
        if (g < 0 && std::isfinite(lo_[u]))
          ratio = (x_[u] - lo_[u]) / -g, tl = true;
        else if (g > 0 && std::isfinite(up_[u]))
          ratio = (up_[u] - x_[u]) / g, tl = false;
        else
          continue;
        if (ratio <= theta_max && std::abs(col_[i]) > big)
          big = std::abs(col_[i]), r = i, theta = std::max(ratio, 0.0), r_to_lower = tl;
      }
      const double range = up_[q] - lo_[q];
      if (r < 0 || range <= theta) {
        // Bound flip of the entering variable: no basis change.
        if (!std::isfinite(range)) {
          message_ = "LP unbounded";
          return lp_status::unbounded;
        }
        for (int i = 0; i < m_; ++i) x_[basic_[i]] -= dir * range * col_[i];
        x_[q] = dir > 0 ? up_[q] : lo_[q];
        status_[q] = dir > 0 ? var_status::upper : var_status::lower;
        ++iterations_;
        continue;
      }
      rho_.assign(static_cast<std::size_t>(m_), 0.0);
      rho_[r] = 1.0;
      lu_.btran(rho_);
      pivot_row(rho_);
      const double arq = row_[q];
      if (std::abs(col_[r] - arq) > 1e-7 * (1.0 + std::abs(arq))) {
        if (++trouble > 3) {
          message_ = "simplex: pivot row and column disagree (ill-conditioned basis)";
          return lp_status::error;
        }
        if (!refactor()) return lp_status::error;
        continue;
      }
      const int p = basic_[r];
      const double step = dir * theta;
      col_pattern();
      for (int i : col_nz_) x_[basic_[i]] -= step * col_[i];
      x_[q] += step;
      const double theta_d = d_[q] / arq;
      for (int j : row_nz_)
        if (status_[j] != var_status::basic) d_[j] -= theta_d * row_[j];
      pivot(r, q, r_to_lower ? var_status::lower : var_status::upper, r_to_lower ? lo_[p] : up_[p]);
      d_[q] = 0.0;
      d_[p] = -theta_d;
      std::fill(dse_.begin(), dse_.end(), 1.0);  // dual weights are stale after primal pivots
      trouble = 0;
    }
  }

  int n_ = 0, m_ = 0, N_ = 0;
  double offset_ = 0.0;
  std::vector<int> start_, index_, rstart_, rindex_;
  std::vector<double> value_, rvalue_, rscale_, cscale_;
  std::vector<double> lo_, up_, cost_, wcost_, x_, d_, dse_;
  std::vector<var_status> status_;
  std::vector<int> basic_, pos_;
  basis_lu lu_;
  bool need_factor_ = true, primal_dirty_ = true, dual_dirty_ = true, confirmed_ = false;
  bool shifted_ = false;  ///< wcost_ differs from cost_ (Harris cost shifts)
  lp_limits limits_;
  long iterations_ = 0, start_iterations_ = 0;
  unsigned long time_polls_ = 0;
  std::string message_;
  // scratch
  std::vector<double> work_, rho_, row_, col_, tau_, tmp_, tmp2_;
  std::vector<candidate> cands_;
  std::vector<int> row_nz_, col_nz_;
  std::vector<char> row_mark_;
};

}  // namespace vernacopter::milp
