#include <vernacopter/milp/simplex.hpp>

#include <boost/test/unit_test.hpp>

#include <random>

#include "cbc_oracle.hpp"

namespace milp_simplex_test {

using namespace vernacopter::milp;

namespace {

struct lp_answer {
  lp_status status;
  double objective;
  std::vector<double> x;
};

lp_answer solve_relaxation(const model& m) {
  simplex s(lp_problem::relaxation(m));
  lp_status st = s.solve();
  double sg = m.sense() == objective_sense::maximize ? -1.0 : 1.0;
  return {st, sg * s.objective(), s.solution()};
}

/// Random LP with every kind of bound and row, small integer data. Most rows are built around
/// a point inside the bounds (so most instances are feasible); some are random.
model random_lp(std::mt19937& rng, int n, int m) {
  std::uniform_int_distribution<int> coef(-5, 5), kind(0, 9), pick(0, 99);
  model md("random");
  std::vector<double> point;
  for (int j = 0; j < n; ++j) {
    double lo = coef(rng), up = lo + std::abs(coef(rng));
    point.push_back(lo + (up - lo) * (pick(rng) % 2));
    switch (kind(rng)) {
      case 0:
        lo = -inf, up = inf;
        break;
      case 1:
        lo = -inf;
        break;
      case 2:
        up = inf;
        break;
      case 3:
        up = lo, point.back() = lo;
        break;
      default:
        break;
    }
    md.add_continuous("", lo, up, coef(rng));
  }
  for (int i = 0; i < m; ++i) {
    std::vector<int> idx;
    std::vector<double> val;
    double act = 0.0;
    for (int j = 0; j < n; ++j)
      if (pick(rng) < 50) idx.push_back(j), val.push_back(coef(rng)), act += val.back() * point[j];
    if (pick(rng) < 10) act = coef(rng) * 3;
    double a = act - std::abs(coef(rng)), b = act + std::abs(coef(rng));
    switch (kind(rng) % 4) {
      case 0:
        md.add_row("", -inf, b, idx, val);
        break;
      case 1:
        md.add_row("", a, inf, idx, val);
        break;
      case 2:
        md.add_row("", act, act, idx, val);
        break;
      default:
        md.add_row("", a, b, idx, val);
        break;
    }
  }
  if (pick(rng) < 30) md.set_sense(objective_sense::maximize);
  return md;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(simplex_lp)

BOOST_AUTO_TEST_CASE(textbook_maximisation) {
  // max 3x + 5y, x <= 4, 2y <= 12, 3x + 2y <= 18 -> (2, 6), 36.
  model m;
  int x = m.add_continuous("x", 0, inf, 3), y = m.add_continuous("y", 0, inf, 5);
  m.set_sense(objective_sense::maximize);
  m.add_row("a", -inf, 4, {{x, 1}});
  m.add_row("b", -inf, 12, {{y, 2}});
  m.add_row("c", -inf, 18, {{x, 3}, {y, 2}});
  auto a = solve_relaxation(m);
  BOOST_REQUIRE(a.status == lp_status::optimal);
  BOOST_CHECK_CLOSE(a.objective, 36.0, 1e-9);
  BOOST_CHECK_CLOSE(a.x[0], 2.0, 1e-9);
  BOOST_CHECK_CLOSE(a.x[1], 6.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(free_variables_and_equalities) {
  // min x + y with x - y = 1, x + y >= -3 (x, y free): optimum -3 at x = -1, y = -2.
  model m;
  int x = m.add_continuous("x", -inf, inf, 1), y = m.add_continuous("y", -inf, inf, 1);
  m.add_row("e", 1, 1, {{x, 1}, {y, -1}});
  m.add_row("g", -3, inf, {{x, 1}, {y, 1}});
  auto a = solve_relaxation(m);
  BOOST_REQUIRE(a.status == lp_status::optimal);
  BOOST_CHECK_CLOSE(a.objective, -3.0, 1e-9);
  BOOST_CHECK_CLOSE(a.x[0], -1.0, 1e-9);
  BOOST_CHECK_CLOSE(a.x[1], -2.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(ranged_rows) {
  // min -x - 2y, 1 <= x + y <= 3 (ranged), 0 <= x <= 2, 0 <= y <= 2.5 -> y = 2.5, x = 0.5: -5.5
  model m;
  int x = m.add_continuous("x", 0, 2, -1), y = m.add_continuous("y", 0, 2.5, -2);
  m.add_row("r", 1, 3, {{x, 1}, {y, 1}});
  auto a = solve_relaxation(m);
  BOOST_REQUIRE(a.status == lp_status::optimal);
  BOOST_CHECK_CLOSE(a.objective, -5.5, 1e-9);
  BOOST_CHECK_CLOSE(a.x[0], 0.5, 1e-9);
}

BOOST_AUTO_TEST_CASE(degenerate_vertex) {
  // Many constraints through the optimum (0,0): min -x - y - z's degenerate cousin.
  model m;
  int x = m.add_continuous("x", 0, inf, -1), y = m.add_continuous("y", 0, inf, -1);
  for (int k = 1; k <= 8; ++k) m.add_row("", -inf, 0, {{x, double(k)}, {y, -double(9 - k)}});
  m.add_row("cap", -inf, 10, {{x, 1}, {y, 1}});
  // x k <= y (9-k) for all k: binding k=8 -> 8x <= y; k=1 -> x <= 8y. Optimum on x + y = 10.
  auto a = solve_relaxation(m);
  BOOST_REQUIRE(a.status == lp_status::optimal);
  BOOST_CHECK_CLOSE(a.objective, -10.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(infeasible_and_unbounded) {
  model inf_m;
  int x = inf_m.add_continuous("x", 0, inf, 1);
  inf_m.add_row("", 5, inf, {{x, 1}});
  inf_m.add_row("", -inf, 3, {{x, 1}});
  BOOST_CHECK(solve_relaxation(inf_m).status == lp_status::infeasible);

  model unb;
  int u = unb.add_continuous("u", -inf, inf, -1), v = unb.add_continuous("v", 0, inf, 0);
  unb.add_row("", 0, inf, {{u, 1}, {v, -1}});
  BOOST_CHECK(solve_relaxation(unb).status == lp_status::unbounded);

  // Dual infeasible and primal infeasible at once.
  model both;
  int a = both.add_continuous("a", -inf, inf, -1);
  int b = both.add_continuous("b", 0, 1, 0);
  both.add_row("", 2, inf, {{b, 1}});
  (void)a;
  BOOST_CHECK(solve_relaxation(both).status == lp_status::infeasible);
}

// Issue 14 item 1: an infinite cost made the bound-flipping ratio test spin (a NaN ratio never
// passes the breakpoint test) and no deadline was polled in that loop.
BOOST_AUTO_TEST_CASE(infinite_cost_ends_with_an_error_before_the_deadline) {
  model m;
  m.add_continuous("x0", 0, inf, 2);
  m.add_continuous("x1", 0, 2, 3);
  m.add_continuous("x2", -inf, 2, inf);
  m.add_row("a", -2, 2, std::vector<int>{0, 1, 2}, std::vector<double>{-3, -3, -2});
  m.add_row("b", -inf, 2, std::vector<int>{0, 1, 2}, std::vector<double>{-1, 2, -3});
  m.add_row("c", -2, 2, std::vector<int>{0, 1, 2}, std::vector<double>{1, 1, -3});
  simplex s(lp_problem::relaxation(m));
  lp_limits lim;
  const auto t0 = std::chrono::steady_clock::now();
  lim.deadline = t0 + std::chrono::seconds(2);
  const lp_status st = s.solve(lim);
  BOOST_CHECK(st == lp_status::error || st == lp_status::time_limit);
  BOOST_CHECK_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3.0);
}

BOOST_AUTO_TEST_CASE(warm_start_after_bound_change) {
  model m;
  int x = m.add_continuous("x", 0, 10, -1), y = m.add_continuous("y", 0, 10, -1);
  m.add_row("", -inf, 12, {{x, 1}, {y, 2}});
  m.add_row("", -inf, 12, {{x, 2}, {y, 1}});
  simplex s(lp_problem::relaxation(m));
  BOOST_REQUIRE(s.solve() == lp_status::optimal);
  BOOST_CHECK_CLOSE(s.objective(), -8.0, 1e-9);
  auto snap = s.save();
  s.set_col_bounds(x, 0, 1);
  long before = s.iterations();
  BOOST_REQUIRE(s.solve() == lp_status::optimal);
  BOOST_CHECK_CLOSE(s.objective(), -6.5, 1e-9);  // x = 1, y = 5.5
  BOOST_CHECK_LE(s.iterations() - before, 3);
  s.restore(snap);
  BOOST_REQUIRE(s.solve() == lp_status::optimal);
  BOOST_CHECK_CLOSE(s.objective(), -8.0, 1e-9);
  // A basis from another solver object works as a warm start.
  simplex t(lp_problem::relaxation(m));
  t.set_basis(s.basis());
  BOOST_REQUIRE(t.solve() == lp_status::optimal);
  BOOST_CHECK_EQUAL(t.iterations(), 0);
  BOOST_CHECK_CLOSE(t.objective(), -8.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(random_lps_against_cbc) {
  if (!testing::have_cbc()) return;
  std::mt19937 rng(12345);
  int counts[3] = {0, 0, 0}, skipped = 0;
  for (int trial = 0; trial < 150; ++trial) {
    int n = 2 + trial % 13, mr = 1 + (trial * 7) % 11;
    model m = random_lp(rng, n, mr);
    auto ours = solve_relaxation(m);
    auto ref = testing::run_cbc(m, "lp" + std::to_string(trial));
    BOOST_TEST_CONTEXT("trial " << trial << " ours " << int(ours.status) << " cbc " << ref.status
                                << "\n"
                                << testing::to_cplex_lp(m)) {
      if (ref.status == "optimal") {
        ++counts[0];
        BOOST_REQUIRE(ours.status == lp_status::optimal);
        BOOST_CHECK_SMALL(ours.objective - ref.objective, 1e-6 * (1 + std::abs(ref.objective)));
        BOOST_CHECK_LE(m.check(ours.x).max(), 1e-6);
      } else if (ref.status == "infeasible" || ref.status == "unbounded") {
        // cbc reports either for "infeasible or unbounded": decide with feasibility alone.
        model feas = m;
        for (int j = 0; j < feas.num_variables(); ++j) feas.set_objective(j, 0.0);
        auto f = testing::run_cbc(feas, "f" + std::to_string(trial));
        bool feasible = f.status == "optimal";
        ++counts[feasible ? 2 : 1];
        BOOST_CHECK(ours.status == (feasible ? lp_status::unbounded : lp_status::infeasible));
      } else {
        ++skipped;  // cbc gave up ("Stopped on difficulties")
      }
    }
  }
  BOOST_TEST_MESSAGE("optimal " << counts[0] << " infeasible " << counts[1] << " unbounded "
                                << counts[2] << " cbc gave up " << skipped);
  BOOST_CHECK_LT(skipped, 10);
  BOOST_CHECK_GT(counts[0], 50);
  BOOST_CHECK_GT(counts[1], 10);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_simplex_test
