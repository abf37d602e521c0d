// The interior point QP solver against hand-computed optima, closed forms, brute-force
// active-set enumeration and GLPK (first-order optimality: x* minimises ∇f(x*)·x over the
// feasible set exactly when a convex QP is solved by x*).
#include "vernacopter/milp/qp.hpp"

#include "qp_planning_model.hpp"

#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace milp_qp_test {

namespace m = vernacopter::milp;
using m::inf;

namespace {

/// prefix + number (appending avoids a GCC 12 -Wrestrict false positive on operator+).
std::string name(std::string prefix, long k) {
  prefix.append(std::to_string(k));
  return prefix;
}

/// Σ_j (½ q_j x_j² + c_j x_j) objective on fresh free columns.
m::model separable(const std::vector<double>& q, const std::vector<double>& c, double lo = -inf,
                   double hi = inf) {
  m::model md("separable");
  for (std::size_t j = 0; j < q.size(); ++j) {
    const int v = md.add_continuous(name("x", j), lo, hi, c[j]);
    md.add_quadratic(v, v, q[j]);
  }
  return md;
}

double max_violation(const m::model& md, const std::vector<double>& x) {
  const auto v = md.check(x);
  return std::max(v.bound, v.row);
}

/// ∇f(x) = c + Qx in minimisation terms (model sense ignored: all callers minimise).
std::vector<double> gradient(const m::model& md, const std::vector<double>& x) {
  std::vector<double> g(static_cast<std::size_t>(md.num_variables()));
  for (int j = 0; j < md.num_variables(); ++j) g[static_cast<std::size_t>(j)] = md.var(j).objective;
  for (const auto& q : md.quadratic()) {
    const auto i = static_cast<std::size_t>(q.i), j = static_cast<std::size_t>(q.j);
    if (i == j) {
      g[i] += q.value * x[i];
    } else {
      g[i] += q.value * x[j];
      g[j] += q.value * x[i];
    }
  }
  return g;
}

void write_term(std::ostream& os, double v, int j) {
  os << (v < 0 ? " - " : " + ") << std::abs(v) << " x" << j;
}

/// min g·x over the model's feasible set, solved by glpsol (CPLEX LP format). Returns NaN if
/// glpsol does not report an optimum.
double glpk_linear_minimum(const m::model& md, const std::vector<double>& g,
                           const std::string& tag) {
  const std::string base = "qp_test_" + tag + "_" + std::to_string(::getpid());
  {
    std::ofstream os(base + ".lp");
    os.precision(17);
    os << "Minimize\n obj:";
    bool any = false;
    for (int j = 0; j < md.num_variables(); ++j)
      if (g[static_cast<std::size_t>(j)] != 0.0)
        write_term(os, g[static_cast<std::size_t>(j)], j), any = true;
    if (!any) os << " 0 x0";
    os << "\nSubject To\n";
    int k = 0;
    for (const auto& r : md.rows()) {
      auto expr = [&] {
        if (r.index.empty()) os << " 0 x0";  // a row whose terms cancelled
        for (std::size_t t = 0; t < r.index.size(); ++t) write_term(os, r.value[t], r.index[t]);
      };
      if (r.lower == r.upper) {
        os << " r" << k++ << ":";
        expr();
        os << " = " << r.lower << '\n';
        continue;
      }
      if (std::isfinite(r.lower)) os << " r" << k++ << ":", expr(), os << " >= " << r.lower << '\n';
      if (std::isfinite(r.upper)) os << " r" << k++ << ":", expr(), os << " <= " << r.upper << '\n';
    }
    os << "Bounds\n";
    for (int j = 0; j < md.num_variables(); ++j) {
      const auto& v = md.var(j);
      if (v.lower == v.upper)
        os << " x" << j << " = " << v.lower << '\n';
      else if (!std::isfinite(v.lower) && !std::isfinite(v.upper))
        os << " x" << j << " free\n";
      else {
        os << ' ';
        if (std::isfinite(v.lower))
          os << v.lower;
        else
          os << "-inf";
        os << " <= x" << j << " <= ";
        if (std::isfinite(v.upper))
          os << v.upper;
        else
          os << "+inf";
        os << '\n';
      }
    }
    os << "End\n";
  }
  const std::string cmd = "glpsol --lp " + base + ".lp -o " + base + ".out > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  double value = std::numeric_limits<double>::quiet_NaN();
  std::ifstream in(base + ".out");
  std::string line;
  bool optimal = false;
  while (std::getline(in, line)) {
    if (line.rfind("Status:", 0) == 0) optimal = line.find("OPTIMAL") != std::string::npos;
    if (line.rfind("Objective:", 0) == 0) {
      const auto eq = line.find('=');
      value = std::stod(line.substr(eq + 1));
    }
  }
  std::remove((base + ".lp").c_str());
  std::remove((base + ".out").c_str());
  return rc == 0 && optimal ? value : std::numeric_limits<double>::quiet_NaN();
}

/// Asserts first-order optimality of x for the (minimising, convex) model through GLPK.
void check_optimal_by_glpk(const m::model& md, const std::vector<double>& x,
                           const std::string& tag) {
  const auto g = gradient(md, x);
  double gx = 0.0, gnorm = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) gx += g[j] * x[j], gnorm += std::abs(g[j]);
  const double lp = glpk_linear_minimum(md, g, tag);
  BOOST_TEST_REQUIRE(std::isfinite(lp));
  // x is feasible, so lp ≤ g·x up to the feasibility tolerance; optimality means no lower.
  BOOST_TEST(lp >= gx - 1e-6 * (1.0 + std::abs(gx) + gnorm), "glpk " << lp << " vs g.x " << gx);
  BOOST_TEST(lp <= gx + 1e-6 * (1.0 + std::abs(gx) + gnorm));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(qp)

BOOST_AUTO_TEST_CASE(projection_onto_halfplane) {
  // min (x-1)² + (y-2)² s.t. x + y ≤ 1  →  (0, 1), objective 2.
  auto md = separable({2.0, 2.0}, {-2.0, -4.0});
  md.set_objective_offset(5.0);
  md.add_row("sum", -inf, 1.0, {{0, 1.0}, {1, 1.0}});
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST(r.x[0] == 0.0, boost::test_tools::tolerance(1e-7));
  BOOST_TEST(std::abs(r.x[0]) <= 1e-7);
  BOOST_TEST(std::abs(r.x[1] - 1.0) <= 1e-7);
  BOOST_TEST(std::abs(r.objective - 2.0) <= 1e-7);
  BOOST_TEST(std::abs(r.bound - 2.0) <= 1e-6);
  BOOST_TEST(max_violation(md, r.x) <= 1e-7);
  BOOST_TEST(r.lp_iterations > 0);
}

BOOST_AUTO_TEST_CASE(box_with_active_bounds) {
  // min Σ (x_j - t_j)², 0 ≤ x ≤ 1, t = (-1, 0.5, 2)  →  (0, 0.5, 1).
  const std::array<double, 3> t{-1.0, 0.5, 2.0};
  auto md = separable({2.0, 2.0, 2.0}, {2.0, -1.0, -4.0}, 0.0, 1.0);
  md.set_objective_offset(1.0 + 0.25 + 4.0);
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  const std::array<double, 3> want{0.0, 0.5, 1.0};
  for (std::size_t j = 0; j < 3; ++j) BOOST_TEST(std::abs(r.x[j] - want[j]) <= 1e-7);
  double f = 0.0;
  for (std::size_t j = 0; j < 3; ++j) f += (want[j] - t[j]) * (want[j] - t[j]);
  BOOST_TEST(std::abs(r.objective - f) <= 1e-7);
  BOOST_TEST(max_violation(md, r.x) == 0.0);  // clipped to the bounds exactly
}

BOOST_AUTO_TEST_CASE(equality_constrained_least_squares_closed_form) {
  // min ½‖Cx − d‖² s.t. Ex = f, free x: the KKT system [CᵀC Eᵀ; E 0] is solved densely.
  std::mt19937 rng(7);
  std::normal_distribution<double> N01;
  for (int trial = 0; trial < 5; ++trial) {
    const int n = 6, p = 10, q = 2;
    Eigen::MatrixXd C(p, n), E(q, n);
    Eigen::VectorXd d(p), f(q);
    for (auto* M : {&C, &E})
      for (Eigen::Index i = 0; i < M->rows(); ++i)
        for (Eigen::Index j = 0; j < M->cols(); ++j) (*M)(i, j) = N01(rng);
    for (Eigen::Index i = 0; i < p; ++i) d[i] = N01(rng);
    for (Eigen::Index i = 0; i < q; ++i) f[i] = N01(rng);
    const Eigen::MatrixXd Q = C.transpose() * C;
    const Eigen::VectorXd c = -C.transpose() * d;

    m::model md("ls");
    for (int j = 0; j < n; ++j) md.add_continuous(name("x", j), -inf, inf, c[j]);
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) md.add_quadratic(i, j, Q(i, j));
    md.set_objective_offset(0.5 * d.squaredNorm());
    for (int i = 0; i < q; ++i) {
      std::vector<int> idx;
      std::vector<double> val;
      for (int j = 0; j < n; ++j) idx.push_back(j), val.push_back(E(i, j));
      md.add_row(name("e", i), f[i], f[i], idx, val);
    }
    const auto r = m::solve_qp(md);
    BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);

    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + q, n + q);
    K.topLeftCorner(n, n) = Q;
    K.topRightCorner(n, q) = E.transpose();
    K.bottomLeftCorner(q, n) = E;
    Eigen::VectorXd rhs(n + q);
    for (Eigen::Index j = 0; j < n; ++j) rhs[j] = -c[j];
    for (Eigen::Index i = 0; i < q; ++i) rhs[n + i] = f[i];  // (not .tail(): GCC 12 false alarm)
    const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
    const Eigen::VectorXd x = sol.head(n);
    for (int j = 0; j < n; ++j)
      BOOST_TEST(std::abs(r.x[static_cast<std::size_t>(j)] - x[j]) <= 1e-6);
    const double fx = 0.5 * (C * x - d).squaredNorm();
    BOOST_TEST(std::abs(r.objective - fx) <= 1e-7 * (1.0 + fx));
    BOOST_TEST(max_violation(md, r.x) <= 1e-7);
  }
}

BOOST_AUTO_TEST_CASE(lp_vertex) {
  // max 3x + 2y s.t. x + y ≤ 4, x + 3y ≤ 6, 0 ≤ x ≤ 3, y ≥ 0  →  vertex (3, 1), value 11.
  m::model md("lp");
  md.set_sense(m::objective_sense::maximize);
  md.add_continuous("x", 0.0, 3.0, 3.0);
  md.add_continuous("y", 0.0, inf, 2.0);
  md.add_row("a", -inf, 4.0, {{0, 1.0}, {1, 1.0}});
  md.add_row("b", -inf, 6.0, {{0, 1.0}, {1, 3.0}});
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST(std::abs(r.x[0] - 3.0) <= 1e-6);
  BOOST_TEST(std::abs(r.x[1] - 1.0) <= 1e-6);
  BOOST_TEST(std::abs(r.objective - 11.0) <= 1e-6);
  BOOST_TEST(r.bound >= 11.0 - 1e-6);  // a maximisation's dual bound is an upper bound
  BOOST_TEST(max_violation(md, r.x) <= 1e-7);
}

BOOST_AUTO_TEST_CASE(maximising_a_concave_objective) {
  // max −(x − 1)² − (y + 2)² with y ≥ 0  →  (1, 0), value −4.
  m::model md("concave");
  md.set_sense(m::objective_sense::maximize);
  md.add_continuous("x", -inf, inf, 2.0);
  md.add_continuous("y", 0.0, inf, -4.0);
  md.add_quadratic(0, 0, -2.0);
  md.add_quadratic(1, 1, -2.0);
  md.set_objective_offset(-5.0);
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST(std::abs(r.x[0] - 1.0) <= 1e-7);
  BOOST_TEST(std::abs(r.x[1]) <= 1e-7);
  BOOST_TEST(std::abs(r.objective + 4.0) <= 1e-7);
}

BOOST_AUTO_TEST_CASE(off_diagonal_terms_and_ranged_rows) {
  // min x² + xy + y² − 3x with 1 ≤ x − y ≤ 2: unconstrained optimum (2, −1) has x − y = 3, so
  // the row is active at 2: y = x − 2, f = 3x² − 9x + 4 → x = 1.5, y = −0.5, f = −2.75.
  m::model md("offdiag");
  md.add_continuous("x", -inf, inf, -3.0);
  md.add_continuous("y", -inf, inf);
  md.add_quadratic(0, 0, 2.0);
  md.add_quadratic(1, 0, 1.0);  // stored as (0, 1)
  md.add_quadratic(1, 1, 2.0);
  md.add_row("range", 1.0, 2.0, {{0, 1.0}, {1, -1.0}});
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST(std::abs(r.x[0] - 1.5) <= 1e-7);
  BOOST_TEST(std::abs(r.x[1] + 0.5) <= 1e-7);
  BOOST_TEST(std::abs(r.objective + 2.75) <= 1e-7);
}

BOOST_AUTO_TEST_CASE(fixed_binaries_are_substituted) {
  // min x² + (y−3)² with a big-M row x ≥ 2 − 10(1 − z), z fixed to 1, and y ≤ 1 + 5w, w = 0.
  m::model md("fixed");
  const int x = md.add_continuous("x", -10.0, 10.0);
  const int y = md.add_continuous("y", -10.0, 10.0, -6.0);
  const int z = md.add_binary("z");
  const int w = md.add_binary("w");
  md.var(z).lower = 1.0;
  md.var(w).upper = 0.0;
  md.add_quadratic(x, x, 2.0);
  md.add_quadratic(y, y, 2.0);
  md.add_quadratic(y, z, 0.5);  // with z = 1: a linear term 0.5·y
  md.set_objective_offset(9.0);
  md.add_row("bigM", -8.0, inf, {{x, 1.0}, {z, -10.0}});
  md.add_row("cap", -inf, 1.0, {{y, 1.0}, {w, -5.0}});
  md.add_row("fixed_only", 0.5, 2.0, {{z, 1.0}, {w, 1.0}});
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  // y: minimise y² − 5.5y with y ≤ 1 → y = 1.
  BOOST_TEST(std::abs(r.x[0] - 2.0) <= 1e-7);
  BOOST_TEST(std::abs(r.x[1] - 1.0) <= 1e-7);
  BOOST_TEST(r.x[2] == 1.0);
  BOOST_TEST(r.x[3] == 0.0);
  BOOST_TEST(std::abs(r.objective - (4.0 + 4.0 + 0.5)) <= 1e-7);

  md.var(w).upper = 1.0;  // an unfixed integer column is refused ...
  const auto bad = m::solve_qp(md);
  BOOST_TEST(m::to_string(bad.status) == "error");
  BOOST_TEST(bad.message.find("'w'") != std::string::npos, bad.message);
  m::qp_options relaxed;  // ... unless relaxed: w = 0.8 lets y reach 5 ... but y ≤ 1 + 5w,
  relaxed.relax_integrality = true;  // and the unconstrained y optimum 2.75 needs w ≥ 0.35.
  const auto rel = m::solve_qp(md, relaxed);
  BOOST_TEST_REQUIRE(m::to_string(rel.status) == "optimal", rel.message);
  BOOST_TEST(std::abs(rel.x[1] - 2.75) <= 1e-6);
  BOOST_TEST(max_violation(md, rel.x) <= 1e-7);
}

BOOST_AUTO_TEST_CASE(infeasible_rows_are_reported) {
  // x + y ≥ 3 with x, y in [0, 1]: every point misses the row by at least 1.
  m::model md("infeasible");
  md.add_continuous("x", 0.0, 1.0);
  md.add_continuous("y", 0.0, 1.0);
  md.add_quadratic(0, 0, 1.0);
  md.add_row("need", 3.0, inf, {{0, 1.0}, {1, 1.0}});
  const auto r = m::solve_qp(md);
  BOOST_TEST(m::to_string(r.status) == "infeasible", r.message);
  BOOST_TEST(r.message.find("need") != std::string::npos, r.message);
  BOOST_TEST(r.x.empty());

  // Inconsistent equalities on free columns: x + y = 1, x − y = 0, x = 2.
  m::model eq("inconsistent");
  eq.add_continuous("x", -inf, inf);
  eq.add_continuous("y", -inf, inf);
  eq.add_quadratic(0, 0, 2.0);
  eq.add_quadratic(1, 1, 2.0);
  eq.add_row("s", 1.0, 1.0, {{0, 1.0}, {1, 1.0}});
  eq.add_row("d", 0.0, 0.0, {{0, 1.0}, {1, -1.0}});
  eq.add_row("x2", 2.0, 2.0, {{0, 1.0}});
  const auto e = m::solve_qp(eq);
  BOOST_TEST(m::to_string(e.status) == "infeasible", e.message);

  // Contradictory bounds and rows over fixed columns are caught before any iteration.
  m::model fx("fixed");
  fx.add_continuous("x", 1.0, 1.0);
  fx.add_row("r", 2.0, inf, {{0, 1.0}});
  BOOST_TEST(m::to_string(m::solve_qp(fx).status) == "infeasible");
}

BOOST_AUTO_TEST_CASE(nonconvex_objective_is_an_error) {
  m::model md("saddle");
  md.add_continuous("x", -1.0, 1.0);
  md.add_continuous("y", -1.0, 1.0);
  md.add_quadratic(0, 0, 1.0);
  md.add_quadratic(0, 1, 2.0);
  md.add_quadratic(1, 1, 1.0);  // [[1, 2], [2, 1]] has eigenvalue −1
  const auto r = m::solve_qp(md);
  BOOST_TEST(m::to_string(r.status) == "error");
  BOOST_TEST(r.message.find("convex") != std::string::npos, r.message);
  // Maximising a convex function is just as non-convex.
  auto mx = separable({2.0}, {0.0});
  mx.set_sense(m::objective_sense::maximize);
  BOOST_TEST(m::to_string(m::solve_qp(mx).status) == "error");
  // Fixing the column that makes it indefinite leaves a convex problem.
  md.var(1).lower = md.var(1).upper = 0.5;
  BOOST_TEST(m::to_string(m::solve_qp(md).status) == "optimal");
}

BOOST_AUTO_TEST_CASE(unbounded_lp_and_qp) {
  // min −x − y s.t. x − y ≤ 1, x, y ≥ 0: the ray (1, 1) improves forever.
  m::model md("unbounded");
  md.add_continuous("x", 0.0, inf, -1.0);
  md.add_continuous("y", 0.0, inf, -1.0);
  md.add_row("r", -inf, 1.0, {{0, 1.0}, {1, -1.0}});
  const auto r = m::solve_qp(md);
  BOOST_TEST(m::to_string(r.status) == "unbounded", r.message);
  // A singular Q that does not curve along the ray: + (x − y)².
  md.add_quadratic(0, 0, 2.0);
  md.add_quadratic(0, 1, -2.0);
  md.add_quadratic(1, 1, 2.0);
  const auto q = m::solve_qp(md);
  BOOST_TEST(m::to_string(q.status) == "unbounded", q.message);
  // A column that nothing constrains, with a cost towards its missing bound.
  m::model lone("lone");
  lone.add_continuous("x", 0.0, 1.0, 1.0);
  lone.add_continuous("free_fall", -inf, 5.0, 1.0);
  const auto l = m::solve_qp(lone);
  BOOST_TEST(m::to_string(l.status) == "unbounded", l.message);
  BOOST_TEST(l.message.find("free_fall") != std::string::npos, l.message);
  lone.var(1).lower = -2.0;  // now it sits at that bound
  const auto b = m::solve_qp(lone);
  BOOST_TEST_REQUIRE(m::to_string(b.status) == "optimal", b.message);
  BOOST_TEST(b.x[1] == -2.0);
  BOOST_TEST(b.x[0] == 0.0);
}

BOOST_AUTO_TEST_CASE(feasible_hint_is_the_fallback) {
  auto md = separable({2.0, 2.0}, {-2.0, -4.0});
  md.set_objective_offset(5.0);
  md.add_row("sum", -inf, 1.0, {{0, 1.0}, {1, 1.0}});
  const std::vector<double> hint{0.5, 0.5};  // feasible, objective 0.25 + 2.25 = 2.5
  m::qp_options starved;
  starved.max_iterations = 1;
  const auto r = m::solve_qp(md, starved, hint);
  BOOST_TEST_REQUIRE(r.has_solution(), r.message);
  BOOST_TEST(m::to_string(r.status) == "feasible");
  BOOST_TEST(r.objective <= 2.5 + 1e-12);
  BOOST_TEST(max_violation(md, r.x) <= 1e-7);
  // Without the hint the same failure has no solution at all.
  BOOST_TEST(!m::solve_qp(md, starved).has_solution());
  // An infeasible hint is not a fallback, and the message says so.
  const std::vector<double> bad{1.0, 1.0};
  const auto b = m::solve_qp(md, starved, bad);
  BOOST_TEST(!b.has_solution());
  BOOST_TEST(b.message.find("hint ignored") != std::string::npos, b.message);
  // The model's initial solution is the hint when none is passed.
  auto with_start = md;
  with_start.set_initial_solution(hint);
  const auto s = m::solve_qp(with_start, starved);
  BOOST_TEST(m::to_string(s.status) == "feasible", s.message);
  // With enough iterations the hint does not matter.
  const auto ok = m::solve_qp(md, {}, hint);
  BOOST_TEST(m::to_string(ok.status) == "optimal");
  BOOST_TEST(std::abs(ok.objective - 2.0) <= 1e-7);
}

BOOST_AUTO_TEST_CASE(dependent_equalities_and_isolated_columns) {
  // x + y = 1 three times over (once scaled), min x² + 2y²  →  x = 2/3, y = 1/3; z appears
  // nowhere and costs nothing, w is boxed and has a linear cost only.
  m::model md("dependent");
  md.add_continuous("x", -inf, inf);
  md.add_continuous("y", -inf, inf);
  md.add_continuous("z", -inf, inf);
  md.add_continuous("w", -1.0, 2.0, 1.0);
  md.add_quadratic(0, 0, 2.0);
  md.add_quadratic(1, 1, 4.0);
  md.add_row("a", 1.0, 1.0, {{0, 1.0}, {1, 1.0}});
  md.add_row("b", 1.0, 1.0, {{0, 1.0}, {1, 1.0}});
  md.add_row("c", 2.0, 2.0, {{0, 2.0}, {1, 2.0}});
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST(std::abs(r.x[0] - 2.0 / 3.0) <= 1e-7);
  BOOST_TEST(std::abs(r.x[1] - 1.0 / 3.0) <= 1e-7);
  BOOST_TEST(std::isfinite(r.x[2]));
  BOOST_TEST(std::abs(r.x[3] + 1.0) <= 1e-7);
  BOOST_TEST(std::abs(r.objective - (4.0 / 9.0 + 2.0 / 9.0 - 1.0)) <= 1e-7);
}

BOOST_AUTO_TEST_CASE(badly_scaled_rows_and_costs) {
  // The projection problem with rows and costs scaled by wildly different factors has the
  // same solution: min 1e-6 ((x−1)² + (y−2)²) s.t. 1e4 x + 1e4 y ≤ 1e4, 1e-3 x ≥ −1e-3.
  auto md = separable({2e-6, 2e-6}, {-2e-6, -4e-6});
  md.set_objective_offset(5e-6);
  md.add_row("big", -inf, 1e4, {{0, 1e4}, {1, 1e4}});
  md.add_row("small", -1e-3, inf, {{0, 1e-3}});
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST(std::abs(r.x[0]) <= 1e-7);
  BOOST_TEST(std::abs(r.x[1] - 1.0) <= 1e-7);
  BOOST_TEST(max_violation(md, r.x) <= 1e-7);
  m::qp_options unscaled;  // equilibration off: the same answer, maybe more iterations
  unscaled.scaling = false;
  const auto u = m::solve_qp(md, unscaled);
  BOOST_TEST_REQUIRE(m::to_string(u.status) == "optimal", u.message);
  BOOST_TEST(std::abs(u.x[1] - 1.0) <= 1e-6);
}

BOOST_AUTO_TEST_CASE(time_limit) {
  auto q = vernacopter::testing::make_planning_qp(40, 0.5, 1.5, 1.0);
  m::qp_options none;
  none.time_limit = 0.0;
  const auto r = m::solve_qp(q.md, none);
  BOOST_TEST(m::to_string(r.status) == "limit", r.message);
  BOOST_TEST(r.x.empty());
  const auto h = m::solve_qp(q.md, none, q.hint);  // the hint is the incumbent
  BOOST_TEST(m::to_string(h.status) == "feasible", h.message);
  BOOST_TEST(h.x == q.hint);
}

BOOST_AUTO_TEST_CASE(empty_after_presolve) {
  m::model md("allfixed");
  md.add_continuous("x", 2.0, 2.0, 1.0);
  md.add_quadratic(0, 0, 3.0);
  md.add_row("r", 1.0, 3.0, {{0, 1.0}});
  const auto r = m::solve_qp(md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST(r.x[0] == 2.0);
  BOOST_TEST(r.objective == 2.0 + 6.0);
}

// ---- random convex QPs against brute-force active-set enumeration -------------------------

namespace {

struct halfspaces {
  std::vector<Eigen::VectorXd> g;  // g·x ≤ h
  std::vector<double> h;
  std::vector<Eigen::VectorXd> e;  // e·x = f
  std::vector<double> f;
};

/// Minimum of ½xᵀQx + c·x (Q definite) over the polyhedron, by trying every set of active
/// inequalities: the optimum is the best feasible equality-constrained minimiser.
std::pair<double, Eigen::VectorXd> brute_force(const Eigen::MatrixXd& Q, const Eigen::VectorXd& c,
                                               const halfspaces& hs) {
  const auto n = Q.rows();
  const std::size_t k = hs.g.size();
  double best = inf;
  Eigen::VectorXd arg;
  for (unsigned mask = 0; mask < (1u << k); ++mask) {
    std::vector<Eigen::VectorXd> rows(hs.e);
    std::vector<double> rhs(hs.f);
    for (std::size_t i = 0; i < k; ++i)
      if (mask >> i & 1u) rows.push_back(hs.g[i]), rhs.push_back(hs.h[i]);
    const auto a = static_cast<Eigen::Index>(rows.size());
    if (a > n) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + a, n + a);
    Eigen::VectorXd b(n + a);
    K.topLeftCorner(n, n) = Q;
    b.head(n) = -c;
    for (Eigen::Index i = 0; i < a; ++i) {
      K.block(n + i, 0, 1, n) = rows[static_cast<std::size_t>(i)].transpose();
      K.block(0, n + i, n, 1) = rows[static_cast<std::size_t>(i)];
      b[n + i] = rhs[static_cast<std::size_t>(i)];
    }
    const auto lu = K.fullPivLu();
    if (!lu.isInvertible()) continue;
    const Eigen::VectorXd x = lu.solve(b).head(n);
    bool ok = true;
    for (std::size_t i = 0; i < k && ok; ++i) ok = hs.g[i].dot(x) <= hs.h[i] + 1e-9;
    if (!ok) continue;
    const double f = 0.5 * x.dot(Q * x) + c.dot(x);
    if (f < best) best = f, arg = x;
  }
  return {best, arg};
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_small_qps_match_brute_force) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> N01;
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  int solved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 3);
    Eigen::MatrixXd B(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) B(i, j) = N01(rng);
    const Eigen::MatrixXd Q = B.transpose() * B + 0.05 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd c(n), x0(n);
    for (int j = 0; j < n; ++j) c[j] = 3.0 * N01(rng), x0[j] = N01(rng);

    m::model md("random");
    halfspaces hs;
    for (int j = 0; j < n; ++j) {
      // Column bounds around x0: free, lower, upper or boxed.
      double lo = -inf, hi = inf;
      const unsigned kind = rng() % 4;
      if (kind & 1u) lo = x0[j] - U01(rng);
      if (kind & 2u) hi = x0[j] + U01(rng);
      if (hs.g.size() + (kind & 1u) + (kind >> 1 & 1u) > 6) lo = -inf, hi = inf;
      md.add_continuous(name("x", j), lo, hi, c[j]);
      Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
      u[j] = 1.0;
      if (std::isfinite(lo)) hs.g.push_back(-u), hs.h.push_back(-lo);
      if (std::isfinite(hi)) hs.g.push_back(u), hs.h.push_back(hi);
    }
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) md.add_quadratic(i, j, Q(i, j));
    const int rows = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < rows; ++i) {
      Eigen::VectorXd a(n);
      for (int j = 0; j < n; ++j) a[j] = N01(rng);
      const double ax = a.dot(x0);
      const unsigned kind = i == 0 && trial % 5 == 0 ? 3 : rng() % 3;  // ≤, ≥, ranged, =
      double lo = -inf, hi = inf;
      if (kind == 0 || kind == 2) hi = ax + U01(rng);
      if (kind == 1 || kind == 2) lo = ax - U01(rng);
      if (kind == 3) lo = hi = ax;
      const std::size_t need = kind == 2 ? 2 : kind == 3 ? 0 : 1;
      if (hs.g.size() + need > 6) continue;
      std::vector<int> idx;
      std::vector<double> val;
      for (int j = 0; j < n; ++j) idx.push_back(j), val.push_back(a[j]);
      md.add_row(name("r", i), lo, hi, idx, val);
      if (kind == 3) hs.e.push_back(a), hs.f.push_back(ax);
      if (std::isfinite(lo) && kind != 3) hs.g.push_back(-a), hs.h.push_back(-lo);
      if (std::isfinite(hi) && kind != 3) hs.g.push_back(a), hs.h.push_back(hi);
    }
    const auto [fbest, xbest] = brute_force(Q, c, hs);
    BOOST_TEST_REQUIRE(std::isfinite(fbest));
    const auto r = m::solve_qp(md);
    BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", "trial " << trial << ": " << r.message);
    BOOST_TEST(std::abs(r.objective - fbest) <= 1e-6 * (1.0 + std::abs(fbest)),
               "trial " << trial << ": " << r.objective << " vs " << fbest);
    for (int j = 0; j < n; ++j)
      BOOST_TEST(std::abs(r.x[static_cast<std::size_t>(j)] - xbest[j]) <= 1e-5, "trial " << trial);
    BOOST_TEST(max_violation(md, r.x) <= 1e-7);
    ++solved;
  }
  BOOST_TEST(solved == 300);
}

BOOST_AUTO_TEST_CASE(random_sparse_qps_are_first_order_optimal) {
  // Larger problems with a rank-deficient Q, checked against GLPK on the linearisation.
  std::mt19937 rng(99);
  std::normal_distribution<double> N01;
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 40, mrows = 60, rank = trial < 4 ? 10 : 0;  // the last two are LPs
    m::model md(name("sparse", trial));
    std::vector<double> x0(n);
    for (int j = 0; j < n; ++j) {
      x0[static_cast<std::size_t>(j)] = N01(rng);
      const unsigned kind = rng() % 4;
      const double lo = kind & 1u ? x0[static_cast<std::size_t>(j)] - U01(rng) : -inf;
      const double hi = kind & 2u ? x0[static_cast<std::size_t>(j)] + U01(rng) : inf;
      md.add_continuous(name("x", j), lo, hi, N01(rng));
    }
    // Q = BᵀB with B sparse rank × n; columns outside B's support have no curvature.
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(rank, n);
    for (int i = 0; i < rank; ++i)
      for (int t = 0; t < 4; ++t) B(i, static_cast<Eigen::Index>(rng() % n)) = N01(rng);
    const Eigen::MatrixXd Q = B.transpose() * B;
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j)
        if (Q(i, j) != 0.0) md.add_quadratic(i, j, Q(i, j));
    for (int i = 0; i < mrows; ++i) {
      std::vector<int> idx;
      std::vector<double> val;
      double ax = 0.0;
      for (int t = 0; t < 4; ++t) {
        const int j = static_cast<int>(rng() % n);
        const double a = N01(rng);
        idx.push_back(j), val.push_back(a);
      }
      for (std::size_t t = 0; t < idx.size(); ++t)
        ax += val[t] * x0[static_cast<std::size_t>(idx[t])];
      const unsigned kind = rng() % 4;
      double lo = -inf, hi = inf;
      if (kind == 0 || kind == 2) hi = ax + U01(rng);
      if (kind == 1 || kind == 2) lo = ax - U01(rng);
      if (kind == 3) lo = hi = ax;
      md.add_row(name("r", i), lo, hi, idx, val);
    }
    const auto r = m::solve_qp(md);
    BOOST_TEST_MESSAGE("sparse trial " << trial << ": " << m::to_string(r.status) << " in "
                                       << r.lp_iterations << " iterations");
    BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", "trial " << trial << ": " << r.message);
    BOOST_TEST(max_violation(md, r.x) <= 1e-7);
    check_optimal_by_glpk(md, r.x, name("sparse", trial));
  }
}

// ---- double integrator -------------------------------------------------------------------

namespace {

struct integrator {
  m::model md{"double_integrator"};
  int N = 30;
  double dt = 0.1;
  std::vector<int> p, v, a;
};

/// 1-D double integrator from rest at 0 to rest at 1 in N steps, minimising Σ a_k².
integrator make_integrator(int N, double dt, double vmax, double amax) {
  integrator d;
  d.N = N;
  d.dt = dt;
  for (int k = 0; k <= N; ++k) {
    const bool end = k == 0 || k == N;
    const double pk = k == N ? 1.0 : 0.0;
    d.p.push_back(d.md.add_continuous(name("p", k), end ? pk : -inf, end ? pk : inf));
    d.v.push_back(d.md.add_continuous(name("v", k), end ? 0.0 : -vmax, end ? 0.0 : vmax));
  }
  for (int k = 0; k < N; ++k) {
    d.a.push_back(d.md.add_continuous(name("a", k), -amax, amax));
    d.md.add_quadratic(d.a.back(), d.a.back(), 2.0);
  }
  for (int k = 0; k < N; ++k) {
    const auto u = static_cast<std::size_t>(k);
    d.md.add_row(name("pos", k), 0.0, 0.0, {{d.p[u + 1], 1.0}, {d.p[u], -1.0}, {d.v[u], -dt}});
    d.md.add_row(name("vel", k), 0.0, 0.0, {{d.v[u + 1], 1.0}, {d.v[u], -1.0}, {d.a[u], -dt}});
  }
  return d;
}

/// The whole state trajectory of an acceleration sequence.
std::vector<double> rollout(const integrator& d, const std::vector<double>& acc) {
  std::vector<double> x(static_cast<std::size_t>(d.md.num_variables()), 0.0);
  double p = 0.0, v = 0.0;
  for (int k = 0; k <= d.N; ++k) {
    const auto u = static_cast<std::size_t>(k);
    x[static_cast<std::size_t>(d.p[u])] = p;
    x[static_cast<std::size_t>(d.v[u])] = v;
    if (k == d.N) break;
    x[static_cast<std::size_t>(d.a[u])] = acc[u];
    p += d.dt * v;
    v += d.dt * acc[u];
  }
  return x;
}

}  // namespace

BOOST_AUTO_TEST_CASE(double_integrator_minimum_energy) {
  const int N = 30;
  const double dt = 0.1, amax = 1.0;
  // Unconstrained minimum energy: the constraints on a are Σa = 0 (rest at the end) and
  // dt² Σ a_j (N−1−j) = 1 (position), so a = Gᵀ(GGᵀ)⁻¹h, linear in j.
  Eigen::MatrixXd G(2, N);
  for (int j = 0; j < N; ++j) G(0, j) = 1.0, G(1, j) = dt * dt * (N - 1 - j);
  const Eigen::Vector2d h(0.0, 1.0);
  const Eigen::VectorXd a_free = G.transpose() * (G * G.transpose()).ldlt().solve(h);
  const double e_free = a_free.squaredNorm();

  {  // Limits that do not bind: the QP must reproduce the closed form.
    auto d = make_integrator(N, dt, 10.0, 10.0);
    const auto r = m::solve_qp(d.md);
    BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
    for (int k = 0; k < N; ++k)
      BOOST_TEST(std::abs(r.x[static_cast<std::size_t>(d.a[static_cast<std::size_t>(k)])] -
                          a_free[k]) <= 1e-6);
    BOOST_TEST(std::abs(r.objective - e_free) <= 1e-7 * e_free);
  }

  // The free solution peaks at |v| ≈ 1.5 D/T = 0.5; a limit of 0.45 binds.
  const double vmax = 0.45;
  auto d = make_integrator(N, dt, vmax, amax);
  const auto r = m::solve_qp(d.md);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST(max_violation(d.md, r.x) <= 1e-7);
  std::vector<double> acc, vel;
  for (int k = 0; k < N; ++k)
    acc.push_back(r.x[static_cast<std::size_t>(d.a[static_cast<std::size_t>(k)])]);
  for (int k = 0; k <= N; ++k)
    vel.push_back(r.x[static_cast<std::size_t>(d.v[static_cast<std::size_t>(k)])]);
  // Time reversal a_j → −a_{N−1−j} maps the feasible set onto itself and keeps the cost, and
  // the optimum is unique in a: the profile is antisymmetric.
  for (int k = 0; k < N; ++k)
    BOOST_TEST(std::abs(acc[static_cast<std::size_t>(k)] +
                        acc[static_cast<std::size_t>(N - 1 - k)]) <= 1e-6);
  BOOST_TEST(*std::max_element(vel.begin(), vel.end()) >= vmax - 1e-6);  // the limit binds
  BOOST_TEST(r.objective > e_free);
  // A bang-coast-bang profile with K steps at ±α, α = 1 / (dt² K (N − K)), is feasible for
  // 4 ≤ K (α ≤ amax) and K ≤ 7 (peak v = 1 / (dt (N − K)) ≤ 0.45); the optimum costs no more
  // than any of them.
  for (int K = 4; K <= 7; ++K) {
    const double alpha = 1.0 / (dt * dt * K * (N - K));
    std::vector<double> bang(static_cast<std::size_t>(N), 0.0);
    for (int k = 0; k < K; ++k)
      bang[static_cast<std::size_t>(k)] = alpha, bang[static_cast<std::size_t>(N - 1 - k)] = -alpha;
    const auto xb = rollout(d, bang);
    BOOST_TEST_REQUIRE(max_violation(d.md, xb) <= 1e-9);
    BOOST_TEST(r.objective <= d.md.objective_value(xb) + 1e-9);
  }
  check_optimal_by_glpk(d.md, r.x, "integrator");
  // The rollout of the solver's own accelerations is the solver's trajectory.
  const auto xr = rollout(d, acc);
  for (std::size_t j = 0; j < xr.size(); ++j) BOOST_TEST(std::abs(xr[j] - r.x[j]) <= 1e-7);
}

BOOST_AUTO_TEST_CASE(planning_polish_keeps_every_constraint) {
  auto q = vernacopter::testing::make_planning_qp(40, 0.5, 1.5, 1.0);
  BOOST_TEST_REQUIRE(max_violation(q.md, q.hint) <= 1e-9);  // the fixture's reference path
  const auto r = m::solve_qp(q.md, {}, q.hint);
  BOOST_TEST_REQUIRE(m::to_string(r.status) == "optimal", r.message);
  BOOST_TEST_MESSAGE("planning polish: " << q.md.num_variables() << " columns, " << q.md.num_rows()
                                         << " rows, " << r.lp_iterations << " iterations");
  BOOST_TEST(q.md.check(r.x).max() <= 1e-7);
  BOOST_TEST(r.objective <= q.md.objective_value(q.hint));
  BOOST_TEST(r.bound <= r.objective + 1e-6 * (1.0 + r.objective));
  check_optimal_by_glpk(q.md, r.x, "planning");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_qp_test
