#pragma once
/// \file
/// The interior point method behind solve_qp (qp.hpp): Mehrotra's predictor-corrector on the
/// quasi-definite augmented system, over the problem as qp.hpp's presolve leaves it (fixed
/// columns substituted out, minimisation) and Ruiz-equilibrated here. See qp.hpp's file comment
/// for the system and its regularisation. Internal: users call solve_qp.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "model.hpp"
#include "qp_options.hpp"

namespace vernacopter::milp::detail::qp {

using clock = std::chrono::steady_clock;
using vec = Eigen::VectorXd;
using spmat = Eigen::SparseMatrix<double>;  // column major

inline double seconds_since(clock::time_point t0) {
  return std::chrono::duration<double>(clock::now() - t0).count();
}

inline double inf_norm(const vec& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

/// The problem the interior point method sees: fixed columns removed, empty and free rows
/// dropped, minimisation, equilibrated. x_model = col_scale ∘ x, rows multiplied by row_scale,
/// objective multiplied by cost_scale.
struct problem {
  int n = 0, m = 0;
  spmat A;  ///< m × n
  spmat Q;  ///< n × n, both triangles stored
  vec c;
  double constant = 0.0;            ///< unscaled, minimisation sense (offset and fixed columns)
  vec xl, xu, rl, ru;               ///< column and row bounds, ±inf allowed
  std::vector<int> col_of, row_of;  ///< internal index → model index
  vec col_scale, row_scale;
  double cost_scale = 1.0;
};
/// Ruiz equilibration of [Q Aᵀ; A 0]: rows and columns are divided by the square root of
/// their largest entry until all are close to one; then the objective is scaled so that its
/// largest coefficient is about one.
inline void equilibrate(problem& p) {
  vec dc = vec::Ones(p.n), dr = vec::Ones(p.m);
  for (int pass = 0; pass < 20; ++pass) {
    vec cn = vec::Zero(p.n), rn = vec::Zero(p.m);
    for (int k = 0; k < p.A.outerSize(); ++k)
      for (spmat::InnerIterator it(p.A, k); it; ++it) {
        const double a = std::abs(it.value());
        cn[it.col()] = std::max(cn[it.col()], a);
        rn[it.row()] = std::max(rn[it.row()], a);
      }
    for (int k = 0; k < p.Q.outerSize(); ++k)
      for (spmat::InnerIterator it(p.Q, k); it; ++it)
        cn[it.col()] = std::max(cn[it.col()], std::abs(it.value()));
    double dev = 0.0;
    vec sc(p.n), sr(p.m);
    for (int j = 0; j < p.n; ++j) {
      sc[j] = cn[j] > 0.0 ? 1.0 / std::sqrt(cn[j]) : 1.0;
      dev = std::max(dev, std::abs(1.0 - cn[j]) * (cn[j] > 0.0));
    }
    for (int i = 0; i < p.m; ++i) {
      sr[i] = rn[i] > 0.0 ? 1.0 / std::sqrt(rn[i]) : 1.0;
      dev = std::max(dev, std::abs(1.0 - rn[i]) * (rn[i] > 0.0));
    }
    if (dev < 1e-2) break;
    p.A = sr.asDiagonal() * p.A * sc.asDiagonal();
    p.Q = sc.asDiagonal() * p.Q * sc.asDiagonal();
    dc.array() *= sc.array();
    dr.array() *= sr.array();
  }
  p.c.array() *= dc.array();
  p.xl.array() /= dc.array();
  p.xu.array() /= dc.array();
  p.rl.array() *= dr.array();
  p.ru.array() *= dr.array();
  double cmax = inf_norm(p.c);
  for (int k = 0; k < p.Q.outerSize(); ++k)
    for (spmat::InnerIterator it(p.Q, k); it; ++it) cmax = std::max(cmax, std::abs(it.value()));
  if (cmax > 0.0) p.cost_scale = std::clamp(1.0 / cmax, 1e-6, 1e6);
  p.c *= p.cost_scale;
  p.Q *= p.cost_scale;
  p.col_scale = dc;
  p.row_scale = dr;
}

/// How the interior point method ended.
enum class outcome { optimal, infeasible, unbounded, iteration_limit, time_limit, numerical };

struct ipm_result {
  outcome kind = outcome::numerical;
  vec x;  ///< internal (scaled) columns
  double pobj = 0.0, dobj = 0.0;
  int iterations = 0;
  std::string message;
};

/// Mehrotra predictor-corrector on the problem above; see the file comment for the system.
class interior_point {
 public:
  interior_point(const problem& p, const qp_options& o, clock::time_point start)
      : p_(p), opt_(o), start_(start) {}

  ipm_result run() {
    setup();
    ipm_result res;
    init_point();
    const bool lp = p_.Q.nonZeros() == 0;
    int stalls = 0, extra = 0, best_it = 0;
    double best_pres = inf;
    for (int it = 0;; ++it) {
      residuals();
      res.iterations = it;
      res.pobj = pobj_;
      res.dobj = dobj_;
      log_iteration(it);
      if (pres_ <= opt_.tolerance && dres_ <= opt_.tolerance && gap_ <= opt_.tolerance) {
        // The caller checks rows in absolute terms: a few more iterations drive the residual
        // in model units well below that tolerance when the relative test alone would not.
        if (prow_ <= 0.1 * opt_.feasibility_tolerance || ++extra > 5) {
          res.kind = outcome::optimal;
          break;
        }
      }
      // Dual feasible and complementary while the primal residual no longer falls: the rows
      // are consistent only up to rounding. Stop; the absolute check on the point decides.
      if (pres_ < 0.9 * best_pres) best_pres = pres_, best_it = it;
      if (dres_ <= opt_.tolerance && gap_ <= opt_.tolerance && it - best_it >= 5) {
        std::ostringstream s;
        s << "primal residual stalled at " << std::scientific << std::setprecision(1) << pres_
          << " (relative)";
        res.kind = outcome::optimal;
        res.message = s.str();
        break;
      }
      if (it >= opt_.max_iterations) {
        res.kind = outcome::iteration_limit;
        res.message = "interior point: iteration limit " + std::to_string(opt_.max_iterations);
        break;
      }
      if (seconds_since(start_) > opt_.time_limit) {
        res.kind = outcome::time_limit;
        res.message = "interior point: time limit";
        break;
      }
      if (it > 5 && pres_ > opt_.tolerance && farkas_ray()) {
        res.kind = outcome::infeasible;
        res.message = "interior point: dual iterates approach a Farkas ray";
        break;
      }
      if (it > 5 && pres_ <= 1e-6 && inf_norm(v_.head(n_)) > 1e8 && improving_ray(v_.head(n_))) {
        res.kind = outcome::unbounded;
        res.message = "interior point: primal iterates run along an improving ray";
        break;
      }
      if (!factorize()) {
        res.kind = outcome::numerical;
        res.message = "interior point: KKT factorisation failed";
        break;
      }
      // Predictor.
      for (Eigen::Index k = 0; k < nv_; ++k) {
        rcl_[k] = hl_[k] ? -gl_[k] * zl_[k] : 0.0;
        rcu_[k] = hu_[k] ? -gu_[k] * zu_[k] : 0.0;
      }
      newton(dv_, dy_, dzl_, dzu_);
      double ap = max_primal_step(dv_), ad = max_dual_step(dzl_, dzu_);
      if (!lp) ap = ad = std::min(ap, ad);
      double sigma = 0.0;
      if (nc_ > 0) {
        double mu_aff = 0.0;
        for (Eigen::Index k = 0; k < nv_; ++k) {
          if (hl_[k]) mu_aff += (gl_[k] + ap * dv_[k]) * (zl_[k] + ad * dzl_[k]);
          if (hu_[k]) mu_aff += (gu_[k] - ap * dv_[k]) * (zu_[k] + ad * dzu_[k]);
        }
        mu_aff /= static_cast<double>(nc_);
        sigma = std::clamp(std::pow(mu_aff / mu_, 3.0), 0.0, 1.0);
        // Corrector, with the second-order term of the predictor.
        for (Eigen::Index k = 0; k < nv_; ++k) {
          rcl_[k] = hl_[k] ? sigma * mu_ - gl_[k] * zl_[k] - dv_[k] * dzl_[k] : 0.0;
          rcu_[k] = hu_[k] ? sigma * mu_ - gu_[k] * zu_[k] + dv_[k] * dzu_[k] : 0.0;
        }
        newton(dv_, dy_, dzl_, dzu_);
        ap = max_primal_step(dv_);
        ad = max_dual_step(dzl_, dzu_);
        if (!lp) ap = ad = std::min(ap, ad);
      }
      const double eta = std::max(0.9, 1.0 - 10.0 * mu_);
      ap = std::min(1.0, eta * ap);
      ad = std::min(1.0, eta * ad);
      if (nc_ == 0) ap = ad = 1.0;
      if (ap >= 0.9 && pres_ <= 1e-6 && improving_ray(dv_.head(n_))) {
        res.kind = outcome::unbounded;
        res.message = "interior point: the step is an improving ray";
        break;
      }
      alpha_p_ = ap;
      alpha_d_ = ad;
      stalls = (std::max(ap, ad) < 1e-8) ? stalls + 1 : 0;
      if (stalls >= 5) {
        res.kind = outcome::numerical;
        res.message = "interior point: no progress (step lengths below 1e-8)";
        break;
      }
      v_ += ap * dv_;
      for (Eigen::Index k = 0; k < nv_; ++k) {
        if (hl_[k]) gl_[k] += ap * dv_[k], zl_[k] += ad * dzl_[k];
        if (hu_[k]) gu_[k] -= ap * dv_[k], zu_[k] += ad * dzu_[k];
      }
      y_ += ad * dy_;
    }
    res.x = v_.head(p_.n);
    return res;
  }

 private:
  void setup() {
    n_ = p_.n;
    m_ = p_.m;
    slack_.assign(static_cast<std::size_t>(m_), -1);
    mi_ = 0;
    for (Eigen::Index i = 0; i < m_; ++i)
      if (p_.rl[i] != p_.ru[i]) slack_[static_cast<std::size_t>(i)] = n_ + mi_++;
    nv_ = n_ + mi_;
    lv_.resize(nv_);
    uv_.resize(nv_);
    lv_.head(n_) = p_.xl;
    uv_.head(n_) = p_.xu;
    b_ = vec::Zero(m_);
    for (Eigen::Index i = 0; i < m_; ++i) {
      const int s = slack_[static_cast<std::size_t>(i)];
      if (s < 0)
        b_[i] = p_.rl[i];
      else
        lv_[s] = p_.rl[i], uv_[s] = p_.ru[i];
    }
    hl_.assign(static_cast<std::size_t>(nv_), 0);
    hu_.assign(static_cast<std::size_t>(nv_), 0);
    nc_ = 0;
    for (Eigen::Index k = 0; k < nv_; ++k) {
      hl_[static_cast<std::size_t>(k)] = std::isfinite(lv_[k]);
      hu_[static_cast<std::size_t>(k)] = std::isfinite(uv_[k]);
      nc_ += hl_[static_cast<std::size_t>(k)] + hu_[static_cast<std::size_t>(k)];
    }
    data_norm_ = 0.0;
    for (Eigen::Index i = 0; i < m_; ++i) {
      if (std::isfinite(p_.rl[i])) data_norm_ = std::max(data_norm_, std::abs(p_.rl[i]));
      if (std::isfinite(p_.ru[i])) data_norm_ = std::max(data_norm_, std::abs(p_.ru[i]));
    }
    cnorm_ = inf_norm(p_.c);
    At_ = p_.A.transpose();

    // Lower triangle of the augmented matrix; only its diagonal changes between iterations.
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < p_.Q.outerSize(); ++k)
      for (spmat::InnerIterator it(p_.Q, k); it; ++it)
        if (it.row() > it.col()) t.emplace_back(it.row(), it.col(), -it.value());
    for (int k = 0; k < p_.A.outerSize(); ++k)
      for (spmat::InnerIterator it(p_.A, k); it; ++it)
        t.emplace_back(n_ + it.row(), it.col(), it.value());
    for (Eigen::Index k = 0; k < n_ + m_; ++k) t.emplace_back(k, k, 0.0);
    K_.resize(n_ + m_, n_ + m_);
    K_.setFromTriplets(t.begin(), t.end());
    qdiag_ = vec::Zero(n_);
    for (Eigen::Index j = 0; j < n_; ++j) qdiag_[j] = p_.Q.coeff(j, j);
    diag_.resize(static_cast<std::size_t>(n_ + m_));
    for (Eigen::Index k = 0; k < n_ + m_; ++k) {
      const auto* idx = K_.innerIndexPtr();
      auto b = K_.outerIndexPtr()[k], e = K_.outerIndexPtr()[k + 1];
      auto pos = std::lower_bound(idx + b, idx + e, static_cast<int>(k));
      diag_[static_cast<std::size_t>(k)] = pos - idx;
    }
    ldlt_.analyzePattern(K_);

    v_.resize(nv_);
    gl_ = vec::Zero(nv_);
    gu_ = vec::Zero(nv_);
    zl_ = vec::Zero(nv_);
    zu_ = vec::Zero(nv_);
    y_ = vec::Zero(m_);
    rcl_.resize(nv_);
    rcu_.resize(nv_);
  }

  /// A point strictly inside every bound, at distance about one where there is room.
  static double push_inside(double v, double l, double u) {
    const double margin =
        std::min(1.0, (std::isfinite(l) && std::isfinite(u)) ? 0.5 * (u - l) : 1.0);
    if (std::isfinite(l)) v = std::max(v, l + margin);
    if (std::isfinite(u)) v = std::min(v, u - margin);
    return v;
  }

  void init_point() {
    for (Eigen::Index j = 0; j < n_; ++j) v_[j] = push_inside(0.0, lv_[j], uv_[j]);
    vec ax = p_.A * v_.head(n_);
    for (Eigen::Index i = 0; i < m_; ++i) {
      const int s = slack_[static_cast<std::size_t>(i)];
      if (s >= 0) v_[s] = push_inside(ax[i], lv_[s], uv_[s]);
    }
    for (Eigen::Index k = 0; k < nv_; ++k) {
      if (hl_[k]) gl_[k] = v_[k] - lv_[k], zl_[k] = 1.0;
      if (hu_[k]) gu_[k] = uv_[k] - v_[k], zu_[k] = 1.0;
    }
  }

  void residuals() {
    const auto x = v_.head(n_);
    ax_ = p_.A * x;
    qx_ = p_.Q * x;
    rp_ = b_ - ax_;
    for (Eigen::Index i = 0; i < m_; ++i) {
      const int s = slack_[static_cast<std::size_t>(i)];
      if (s >= 0) rp_[i] += v_[s];
    }
    const vec aty = At_ * y_;
    rd_.resize(nv_);
    rd_.head(n_) = -(p_.c + qx_ - aty - zl_.head(n_) + zu_.head(n_));
    for (Eigen::Index i = 0; i < m_; ++i) {
      const int s = slack_[static_cast<std::size_t>(i)];
      if (s >= 0) rd_[s] = -(y_[i] - zl_[s] + zu_[s]);
    }
    const double xqx = x.dot(qx_);
    pobj_ = p_.c.dot(x) + 0.5 * xqx;
    dobj_ = b_.dot(y_) - 0.5 * xqx;
    double cmp = 0.0;
    for (Eigen::Index k = 0; k < nv_; ++k) {
      if (hl_[k]) dobj_ += lv_[k] * zl_[k], cmp += gl_[k] * zl_[k];
      if (hu_[k]) dobj_ -= uv_[k] * zu_[k], cmp += gu_[k] * zu_[k];
    }
    mu_ = nc_ > 0 ? cmp / static_cast<double>(nc_) : 0.0;
    pres_ = inf_norm(rp_) / (1.0 + std::max(data_norm_, inf_norm(ax_)));
    prow_ = m_ ? (rp_.array() / p_.row_scale.array()).abs().maxCoeff() : 0.0;
    dres_ = inf_norm(rd_) / (1.0 + std::max(cnorm_, inf_norm(qx_)));
    gap_ = cmp / (1.0 + std::abs(pobj_));
  }

  bool factorize() {
    sigma_.resize(nv_);
    for (Eigen::Index k = 0; k < nv_; ++k)
      sigma_[k] = (hl_[k] ? zl_[k] / gl_[k] : 0.0) + (hu_[k] ? zu_[k] / gu_[k] : 0.0);
    for (double reg = 1e-9; reg <= 1e-3; reg *= 100.0) {
      reg_ = reg;
      double* val = K_.valuePtr();
      for (Eigen::Index j = 0; j < n_; ++j)
        val[diag_[static_cast<std::size_t>(j)]] = -(qdiag_[j] + sigma_[j] + reg);
      for (Eigen::Index i = 0; i < m_; ++i) {
        const int s = slack_[static_cast<std::size_t>(i)];
        val[diag_[static_cast<std::size_t>(n_ + i)]] = (s >= 0 ? 1.0 / sigma_[s] : 0.0) + reg;
      }
      ldlt_.factorize(K_);
      // A quasi-definite matrix has exactly n negative pivots; anything else is breakdown.
      if (ldlt_.info() == Eigen::Success && ldlt_.vectorD().allFinite() &&
          (ldlt_.vectorD().array() < 0.0).count() == n_)
        return true;
    }
    return false;
  }

  /// Solves the regularised system and refines against the unregularised one.
  vec solve(const vec& rhs) {
    vec sol = ldlt_.solve(rhs);
    const double rnorm = inf_norm(rhs);
    double last = inf;
    for (int r = 0; r < 4; ++r) {
      vec k0 = K_.selfadjointView<Eigen::Lower>() * sol;
      k0.head(n_) += reg_ * sol.head(n_);
      k0.tail(m_) -= reg_ * sol.tail(m_);
      const vec res = rhs - k0;
      const double e = inf_norm(res);
      if (e <= 1e-14 * (1.0 + rnorm) || e >= 0.5 * last) break;
      last = e;
      sol += ldlt_.solve(res);
    }
    return sol;
  }

  /// Newton direction for the complementarity targets in rcl_, rcu_.
  void newton(vec& dv, vec& dy, vec& dzl, vec& dzu) {
    vec h = rd_;
    for (Eigen::Index k = 0; k < nv_; ++k) {
      if (hl_[k]) h[k] += rcl_[k] / gl_[k];
      if (hu_[k]) h[k] -= rcu_[k] / gu_[k];
    }
    vec rhs(n_ + m_);
    rhs.head(n_) = -h.head(n_);
    for (Eigen::Index i = 0; i < m_; ++i) {
      const int s = slack_[static_cast<std::size_t>(i)];
      rhs[n_ + i] = rp_[i] + (s >= 0 ? h[s] / sigma_[s] : 0.0);
    }
    const vec sol = solve(rhs);
    dv.resize(nv_);
    dv.head(n_) = sol.head(n_);
    dy = sol.tail(m_);
    // The slack step from the dual equation carries the solve's residual in row i into the
    // primal residual, and from the primal equation it carries Σ times it into the dual one:
    // take whichever amplifies less.
    const vec adx = p_.A * dv.head(n_);
    for (Eigen::Index i = 0; i < m_; ++i) {
      const int s = slack_[static_cast<std::size_t>(i)];
      if (s >= 0) dv[s] = sigma_[s] <= 1.0 ? adx[i] - rp_[i] : (h[s] - dy[i]) / sigma_[s];
    }
    dzl = vec::Zero(nv_);
    dzu = vec::Zero(nv_);
    for (Eigen::Index k = 0; k < nv_; ++k) {
      if (hl_[k]) dzl[k] = (rcl_[k] - zl_[k] * dv[k]) / gl_[k];
      if (hu_[k]) dzu[k] = (rcu_[k] + zu_[k] * dv[k]) / gu_[k];
    }
  }

  double max_primal_step(const vec& dv) const {
    double a = 1.0;
    for (Eigen::Index k = 0; k < nv_; ++k) {
      if (hl_[k] && dv[k] < 0.0) a = std::min(a, -gl_[k] / dv[k]);
      if (hu_[k] && dv[k] > 0.0) a = std::min(a, gu_[k] / dv[k]);
    }
    return a;
  }
  double max_dual_step(const vec& dzl, const vec& dzu) const {
    double a = 1.0;
    for (Eigen::Index k = 0; k < nv_; ++k) {
      if (hl_[k] && dzl[k] < 0.0) a = std::min(a, -zl_[k] / dzl[k]);
      if (hu_[k] && dzu[k] < 0.0) a = std::min(a, -zu_[k] / dzu[k]);
    }
    return a;
  }

  /// (y, zl, zu) with Aᵀy + zl − zu ≈ 0 and bᵀy + l·zl − u·zu > 0 proves that no point meets
  /// the constraints; the iterates approach such a ray when the problem is infeasible.
  bool farkas_ray() const {
    double s = b_.dot(y_);
    for (Eigen::Index k = 0; k < nv_; ++k) {
      if (hl_[k]) s += lv_[k] * zl_[k];
      if (hu_[k]) s -= uv_[k] * zu_[k];
    }
    if (!(s > 0.0)) return false;
    vec r(nv_);
    r.head(n_) = At_ * y_ + zl_.head(n_) - zu_.head(n_);
    for (Eigen::Index i = 0; i < m_; ++i) {
      const int sl = slack_[static_cast<std::size_t>(i)];
      if (sl >= 0) r[sl] = -y_[i] + zl_[sl] - zu_[sl];
    }
    return inf_norm(r) <= 1e-9 * s;
  }

  /// Whether the direction of x (an iterate or a step) is, to within a tight tolerance, a ray
  /// d with Qd = 0 and c·d < 0 along which every constraint stays satisfied: a convex QP with
  /// a feasible point and such a ray is unbounded below, and one without it is not.
  bool improving_ray(const vec& x) const {
    const double big = inf_norm(x);
    if (!(big > 0.0) || !std::isfinite(big)) return false;
    const vec d = x / big;
    const double eps = 1e-9;
    if (!(p_.c.dot(d) < -1e-7 * (1.0 + cnorm_))) return false;
    if (inf_norm(p_.Q * d) > eps * (1.0 + cnorm_)) return false;
    for (Eigen::Index j = 0; j < n_; ++j)
      if ((hl_[j] && d[j] < -eps) || (hu_[j] && d[j] > eps)) return false;
    const vec ad = p_.A * d;
    for (Eigen::Index i = 0; i < m_; ++i)
      if ((std::isfinite(p_.rl[i]) && ad[i] < -eps) || (std::isfinite(p_.ru[i]) && ad[i] > eps))
        return false;
    return true;
  }

  void log_iteration(int it) const {
    if (opt_.verbosity < 2) return;
    std::ostream& os = opt_.log ? *opt_.log : std::clog;
    if (it == 0)
      os << "qp: " << n_ << " columns, " << m_ << " rows (" << mi_ << " inequalities), "
         << K_.nonZeros() << " KKT nonzeros\n"
         << "qp:  it        primal          dual     pres     dres      gap   alpha\n";
    os << "qp: " << std::setw(3) << it << std::scientific << std::setprecision(6) << std::setw(14)
       << pobj_ << std::setw(14) << dobj_ << std::setprecision(1) << std::setw(9) << pres_
       << std::setw(9) << dres_ << std::setw(9) << gap_ << std::setw(8) << std::fixed
       << std::setprecision(3) << (it ? std::min(alpha_p_, alpha_d_) : 0.0) << '\n'
       << std::defaultfloat;
  }

  const problem& p_;
  const qp_options& opt_;
  clock::time_point start_;
  Eigen::Index n_ = 0, m_ = 0, mi_ = 0, nv_ = 0;
  long nc_ = 0;
  std::vector<int> slack_;  ///< row → index of its slack in v, or −1 for an equality
  std::vector<char> hl_, hu_;
  vec lv_, uv_, b_;
  spmat At_, K_;
  vec qdiag_;
  std::vector<std::ptrdiff_t> diag_;
  Eigen::SimplicialLDLT<spmat, Eigen::Lower> ldlt_;
  double reg_ = 1e-9, data_norm_ = 0.0, cnorm_ = 0.0;
  vec v_, gl_, gu_, zl_, zu_, y_;
  vec ax_, qx_, rp_, rd_, sigma_, rcl_, rcu_;
  vec dv_, dy_, dzl_, dzu_;
  double pobj_ = 0.0, dobj_ = 0.0, mu_ = 0.0, pres_ = inf, dres_ = inf, gap_ = inf;
  double prow_ = inf;  ///< largest primal residual in model units
  double alpha_p_ = 0.0, alpha_d_ = 0.0;
};

}  // namespace vernacopter::milp::detail::qp
