#include <vernacopter/milp/solve.hpp>

#include <boost/test/unit_test.hpp>

#include <random>
#include <sstream>

#include "cbc_oracle.hpp"

namespace milp_solve_test {

using namespace vernacopter::milp;

namespace {

void require_verified(const model& m, const result& r) {
  BOOST_REQUIRE(r.has_solution());
  auto v = m.check(r.x);
  BOOST_CHECK_LE(v.max(), 1e-6);
  BOOST_CHECK_SMALL(m.objective_value(r.x) - r.objective, 1e-9 * (1 + std::abs(r.objective)));
}

/// Random small MILP: mixed bounds, rows around an integer point (mostly feasible).
model random_milp(std::mt19937& rng, int n, int m) {
  std::uniform_int_distribution<int> coef(-6, 6), pick(0, 99);
  model md("random_milp");
  std::vector<double> point;
  for (int j = 0; j < n; ++j) {
    int kind = pick(rng);
    double lo = coef(rng) / 2, up = lo + 1 + std::abs(coef(rng));
    var_type t = kind < 30   ? var_type::binary
                 : kind < 65 ? var_type::integer
                             : var_type::continuous;
    if (t == var_type::binary) lo = 0, up = 1;
    point.push_back(std::round(lo + (up - lo) * (pick(rng) / 100.0)));
    if (t == var_type::integer && pick(rng) < 15) lo = -inf;  // half-free integer
    md.add_variable("", t, lo, up, coef(rng));
  }
  for (int i = 0; i < m; ++i) {
    std::vector<int> idx;
    std::vector<double> val;
    double act = 0.0;
    for (int j = 0; j < n; ++j)
      if (pick(rng) < 45) idx.push_back(j), val.push_back(coef(rng)), act += val.back() * point[j];
    double slack = std::abs(coef(rng)) * 0.5;
    switch (pick(rng) % 4) {
      case 0:
        md.add_row("", -inf, act + slack, idx, val);
        break;
      case 1:
        md.add_row("", act - slack, inf, idx, val);
        break;
      case 2:
        md.add_row("", act, act, idx, val);
        break;
      default:
        md.add_row("", act - slack, act + 2 * slack, idx, val);
        break;
    }
  }
  if (pick(rng) < 40) md.set_sense(objective_sense::maximize);
  return md;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(milp_solve)

BOOST_AUTO_TEST_CASE(knapsack_maximisation) {
  // max 10a + 13b + 7c + 8d, 4a + 6b + 3c + 5d <= 10: best is a, b (23)? a+c (17, w7)+... :
  // {a,b}: 23 (w10); {b,c}: 20; {a,c,?}: a+c+? w7 -> none fits d (w12); {a,d}: 18; so 23.
  model m;
  int a = m.add_binary("a", 10), b = m.add_binary("b", 13), c = m.add_binary("c", 7),
      d = m.add_binary("d", 8);
  m.set_sense(objective_sense::maximize);
  m.add_row("w", -inf, 10, {{a, 4}, {b, 6}, {c, 3}, {d, 5}});
  auto r = solve(m);
  BOOST_CHECK(r.status == status::optimal);
  require_verified(m, r);
  BOOST_CHECK_CLOSE(r.objective, 23.0, 1e-9);
  BOOST_CHECK_GE(r.bound, r.objective - 1e-9);  // maximisation: the bound is an upper bound
  BOOST_CHECK_LE(r.gap, 1e-4);
}

BOOST_AUTO_TEST_CASE(integer_infeasible_but_lp_feasible) {
  model m;
  int x = m.add_integer("x", -10, 10), y = m.add_integer("y", -10, 10);
  m.add_row("odd", 1, 1, {{x, 2}, {y, 4}});  // 2x + 4y = 1 has no integer solution
  auto r = solve(m);
  BOOST_CHECK(r.status == status::infeasible);
  BOOST_CHECK(r.x.empty());
}

BOOST_AUTO_TEST_CASE(unbounded_milp_and_infeasible_unbounded_relaxation) {
  model m;
  int x = m.add_integer("x", 0, inf, -1), y = m.add_continuous("y", 0, inf);
  m.add_row("", -inf, 3, {{y, 1}, {x, -1}});
  auto r = solve(m);
  BOOST_CHECK(r.status == status::unbounded);

  // Relaxation unbounded, but no integer point at all.
  model n;
  int u = n.add_integer("u", -inf, inf, -1);
  std::vector<int> w;
  for (int k = 0; k < 4; ++k) w.push_back(n.add_binary(""));
  n.add_row("", 2.5, 2.5, {{w[0], 1}, {w[1], 1}, {w[2], 1}, {w[3], 1}});  // odd: no 0/1 point
  n.add_row("", -inf, 5, {{u, -1}, {w[0], 3}});
  auto s = solve(n);
  BOOST_CHECK(s.status == status::infeasible);
}

BOOST_AUTO_TEST_CASE(general_integers_and_equalities) {
  // min x + y + z, 3x + 5y + 7z = 31, x, y, z >= 0 integer: 31 = 7*3 + 5*2 -> 5 items;
  // 7*4 + 3 = 31 -> z=4, x=1 -> 5; 3*2 + 5*5 = 31 -> 7. Optimum 5.
  model m;
  int x = m.add_integer("x", 0, 20, 1), y = m.add_integer("y", 0, 20, 1),
      z = m.add_integer("z", 0, 20, 1);
  m.add_row("", 31, 31, {{x, 3}, {y, 5}, {z, 7}});
  auto r = solve(m);
  BOOST_CHECK(r.status == status::optimal);
  require_verified(m, r);
  BOOST_CHECK_CLOSE(r.objective, 5.0, 1e-9);
}

// Issue 14 item 2: 1e10 s overflowed steady_clock's nanoseconds into a deadline in the past.
BOOST_AUTO_TEST_CASE(huge_time_limits_mean_no_limit) {
  using clock = std::chrono::steady_clock;
  const auto now = clock::now();
  BOOST_TEST((deadline_after(now, 1e10) == clock::time_point::max()));
  BOOST_TEST((deadline_after(now, inf) == clock::time_point::max()));
  BOOST_TEST((deadline_after(now, std::nan("")) == now));
  BOOST_TEST((deadline_after(now, 2.0) - now == std::chrono::seconds(2)));
  model m;
  int x = m.add_integer("x", 0, 10, -1);
  m.add_row("c", -inf, 7.5, {{x, 1}});
  options o;
  o.time_limit = 1e10;
  const result r = solve(m, o);
  BOOST_TEST((r.status == status::optimal));
  BOOST_TEST(r.objective == -7.0);
}

// Issue 14 items 1 and 5: coefficients beyond 1e15 (ranges.hpp) are refused with the model's
// names before any arithmetic: -1e308 said "infeasible", 1e308 hung the simplex.
BOOST_AUTO_TEST_CASE(out_of_range_coefficients_are_refused) {
  for (double c : {1e20, -1e308, inf}) {
    model m;
    int x = m.add_continuous("x", 0, 2, c), y = m.add_continuous("y", 0, 2, 1);
    m.add_row("c", 1, inf, {{x, 1}, {y, 1}});
    const result r = solve(m);
    BOOST_TEST((r.status == status::error));
    BOOST_TEST(r.message.find("column 'x': objective coefficient") != std::string::npos);
  }
  model m;
  int x = m.add_continuous("x", 0, 2, 1);
  m.add_row("c", 1, inf, {{x, 1e16}});
  BOOST_TEST(solve(m).message.find("row 'c', column 'x': coefficient 1e+16 is out of range") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(pure_lp_through_solve) {
  model m;
  int x = m.add_continuous("x", -inf, inf, 1), y = m.add_continuous("y", -inf, 4, -1);
  m.add_row("", -2, 6, {{x, 1}, {y, -1}});  // ranged
  m.set_objective_offset(10);
  auto r = solve(m);
  BOOST_CHECK(r.status == status::optimal);
  require_verified(m, r);
  BOOST_CHECK_CLOSE(r.objective, 8.0, 1e-9);  // x - y = -2 at its minimum: 10 - 2
  BOOST_CHECK_CLOSE(r.bound, 8.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(initial_solution_is_used) {
  model m;
  std::vector<int> z;
  for (int i = 0; i < 30; ++i) z.push_back(m.add_binary("", 1.0 + (i % 7)));
  for (int i = 0; i + 2 < 30; ++i) m.add_row("", 1, inf, {{z[i], 1}, {z[i + 1], 1}, {z[i + 2], 1}});
  std::vector<double> all_on(30, 1.0);
  m.set_initial_solution(all_on);
  options o;
  o.node_limit = 0;  // no search: only the given point can be reported
  auto r = solve(m, o);
  BOOST_CHECK(r.status == status::feasible);
  require_verified(m, r);
  double sum = 0;
  for (int i = 0; i < 30; ++i) sum += 1.0 + (i % 7);
  BOOST_CHECK_LE(r.objective, sum);
  BOOST_CHECK(std::isfinite(r.first_incumbent_seconds));

  // An infeasible initial point is ignored, not reported.
  std::vector<double> none(30, 0.0);
  m.set_initial_solution(none);
  auto s = solve(m, o);
  BOOST_CHECK(s.status == status::limit);
  BOOST_CHECK(s.x.empty());
}

BOOST_AUTO_TEST_CASE(limits_feasibility_only_log_and_progress) {
  std::mt19937 rng(7);
  model m("cover");
  const int n = 60;
  for (int j = 0; j < n; ++j) m.add_binary("", 1 + rng() % 9);
  for (int i = 0; i < 80; ++i) {
    std::vector<int> idx;
    std::vector<double> val;
    for (int j = 0; j < n; ++j)
      if (rng() % 10 == 0) idx.push_back(j), val.push_back(1);
    if (idx.empty()) continue;
    m.add_row("", 1, inf, idx, val);
  }
  options o;
  o.feasibility_only = true;
  std::ostringstream log;
  o.log = &log;
  o.verbosity = 1;
  int calls = 0;
  o.on_progress = [&](const progress& p) {
    ++calls;
    BOOST_CHECK_GE(p.seconds, 0.0);
  };
  auto r = solve(m, o);
  BOOST_CHECK(r.has_solution());
  require_verified(m, r);
  BOOST_CHECK_GE(calls, 1);
  BOOST_CHECK_NE(log.str().find("incumbent"), std::string::npos);

  options z;
  z.time_limit = 0.0;
  auto t = solve(m, z);
  BOOST_CHECK(t.status == status::limit || t.status == status::feasible);
  if (t.has_solution()) require_verified(m, t);

  auto full = solve(m);
  BOOST_CHECK(full.status == status::optimal);
  require_verified(m, full);
  if (testing::have_cbc()) {
    auto ref = testing::run_cbc(m, "cover");
    BOOST_CHECK_CLOSE(full.objective, ref.objective, 1e-6);
  }
}

BOOST_AUTO_TEST_CASE(quadratic_models) {
  model m;
  int x = m.add_continuous("x", -10, 10), y = m.add_continuous("y", -10, 10);
  m.add_quadratic(x, x, 2.0);  // x^2 + y^2 - 2x - 4y: optimum (1, 2), value -5
  m.add_quadratic(y, y, 2.0);
  m.set_objective(x, -2);
  m.set_objective(y, -4);
  auto r = solve(m);
#ifdef VERNACOPTER_MILP_HAVE_QP
  BOOST_CHECK(r.status == status::optimal);
  BOOST_CHECK_CLOSE(r.objective, -5.0, 1e-5);
#else
  BOOST_CHECK(r.status == status::error);
#endif
  m.add_binary("z");
  auto s = solve(m);
  BOOST_CHECK(s.status == status::error);
  BOOST_CHECK(!s.message.empty());
}

BOOST_AUTO_TEST_CASE(random_milps_against_cbc) {
  if (!testing::have_cbc()) return;
  std::mt19937 rng(2024);
  int optimal = 0, infeasible = 0;
  for (int trial = 0; trial < 120; ++trial) {
    int n = 3 + trial % 12, mr = 2 + (trial * 5) % 9;
    model m = random_milp(rng, n, mr);
    auto r = solve(m);
    auto ref = testing::run_cbc(m, "milp" + std::to_string(trial));
    BOOST_TEST_CONTEXT("trial " << trial << " ours " << to_string(r.status) << " cbc " << ref.status
                                << "\n"
                                << testing::to_cplex_lp(m)) {
      if (ref.status == "optimal") {
        ++optimal;
        BOOST_CHECK(r.status == status::optimal);
        if (r.has_solution()) {
          require_verified(m, r);
          BOOST_CHECK_SMALL(r.objective - ref.objective, 1e-6 * (1 + std::abs(ref.objective)));
        }
      } else if (ref.status == "infeasible" || ref.status == "unbounded") {
        model feas = m;
        for (int j = 0; j < feas.num_variables(); ++j) feas.set_objective(j, 0.0);
        auto f = testing::run_cbc(feas, "mf" + std::to_string(trial));
        bool feasible = f.status == "optimal";
        infeasible += !feasible;
        BOOST_CHECK(r.status == (feasible ? status::unbounded : status::infeasible));
      }
    }
  }
  BOOST_TEST_MESSAGE("random MILPs: optimal " << optimal << " infeasible " << infeasible);
  BOOST_CHECK_GT(optimal, 60);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(milp_model_rows)

BOOST_AUTO_TEST_CASE(add_row_merges_duplicates_in_first_occurrence_order) {
  model m;
  for (int j = 0; j < 40; ++j) m.add_continuous("", 0, 1);
  // Long row (sorted merge): 39, 0, 39 again, 5 cancelling, then 1..30.
  std::vector<int> idx{39, 0, 39, 5, 5};
  std::vector<double> val{1.0, 2.0, 0.5, 3.0, -3.0};
  for (int j = 1; j <= 30; ++j) idx.push_back(j == 5 ? 6 : j), val.push_back(1.0);
  int r = m.add_row("long", -inf, 1, idx, val);
  const auto& row = m.constraint(r);
  BOOST_REQUIRE_GE(row.index.size(), 3u);
  BOOST_CHECK_EQUAL(row.index[0], 39);
  BOOST_CHECK_EQUAL(row.value[0], 1.5);
  BOOST_CHECK_EQUAL(row.index[1], 0);
  BOOST_CHECK_EQUAL(row.value[1], 2.0);
  BOOST_CHECK_EQUAL(row.index[2], 1);
  for (std::size_t k = 0; k < row.index.size(); ++k) BOOST_CHECK_NE(row.index[k], 5);
  // 39, 0, 1..30 without 5 (6 twice) -> 2 + 29 distinct
  BOOST_CHECK_EQUAL(row.index.size(), 31u);
  int r2 = m.add_row("short", -inf, 1, {{3, 1.0}, {4, 1.0}, {3, -1.0}});
  BOOST_CHECK_EQUAL(m.constraint(r2).index.size(), 1u);
  BOOST_CHECK_EQUAL(m.constraint(r2).index[0], 4);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_solve_test
