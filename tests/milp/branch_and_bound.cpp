#include <vernacopter/milp/solve.hpp>

#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>

#include "cbc_oracle.hpp"
#include "planning_model.hpp"

namespace milp_branch_and_bound_test {

using namespace vernacopter::milp;
using testing::planning_spec;
using testing::planning_vars;

namespace {

/// Independent check of a plan: every sample outside every obstacle (by the margin) and every
/// goal visited, from the positions alone.
void check_path(const planning_spec& s, const planning_vars& pv, const std::vector<double>& x) {
  const double tol = 1e-6;
  for (int k = 1; k <= s.steps; ++k)
    for (const auto& b : s.obstacles) {
      bool outside = false;
      for (int d = 0; d < s.dims; ++d) {
        double p = x[pv.p[k][d]];
        outside |= p <= b.lo[d] - s.margin + tol || p >= b.hi[d] + s.margin - tol;
      }
      BOOST_CHECK_MESSAGE(outside, "step " << k << " inside an obstacle");
    }
  for (const auto& g : s.goals) {
    bool visited = false;
    for (int k = 1; k <= s.steps && !visited; ++k) {
      bool in = true;
      for (int d = 0; d < s.dims; ++d) {
        double p = x[pv.p[k][d]];
        in &= p >= g.lo[d] - tol && p <= g.hi[d] + tol;
      }
      visited = in;
    }
    BOOST_CHECK_MESSAGE(visited, "a goal is never visited");
  }
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(milp_branch_and_bound)

BOOST_AUTO_TEST_CASE(planning_2d_matches_cbc) {
  planning_spec s = testing::scene_2d(22, 3);
  planning_vars pv;
  model m = testing::planning_model(s, &pv);
  BOOST_TEST_MESSAGE("2-D planning model: " << m.num_variables() << " columns, " << m.num_integer()
                                            << " binaries, " << m.num_rows() << " rows");
  BOOST_REQUIRE_GE(m.num_integer(), 200);
  auto t0 = std::chrono::steady_clock::now();
  result r = solve(m);
  double ours = since(t0);
  BOOST_REQUIRE(r.status == status::optimal);
  BOOST_CHECK_LE(m.check(r.x).max(), 1e-6);
  check_path(s, pv, r.x);
  BOOST_CHECK_LE(r.bound, r.objective + 1e-9);
  BOOST_TEST_MESSAGE("ours: objective " << r.objective << ", " << r.nodes << " nodes, "
                                        << r.lp_iterations << " LP iterations, first incumbent "
                                        << r.first_incumbent_seconds << " s, total " << ours
                                        << " s");
  if (testing::have_cbc()) {
    auto ref = testing::run_cbc(m, "plan2d");
    BOOST_REQUIRE_EQUAL(ref.status, "optimal");
    BOOST_CHECK_SMALL(r.objective - ref.objective, 1e-6 * std::abs(ref.objective));
    BOOST_TEST_MESSAGE("cbc: objective " << ref.objective << " in " << ref.seconds << " s");
  }
}

BOOST_AUTO_TEST_CASE(deterministic) {
  planning_spec s = testing::scene_2d(20, 2);
  model m = testing::planning_model(s);
  result a = solve(m), b = solve(m);
  BOOST_REQUIRE(a.status == status::optimal);
  BOOST_CHECK(b.status == a.status);
  BOOST_CHECK_EQUAL(a.nodes, b.nodes);
  BOOST_CHECK_EQUAL(a.lp_iterations, b.lp_iterations);
  BOOST_CHECK(a.x == b.x);
}

BOOST_AUTO_TEST_CASE(first_incumbent_on_a_3d_planning_model) {
  // Two goals, four obstacles, 60 steps: about 1500 binaries.
  planning_spec s = testing::scene_3d(60);
  planning_vars pv;
  model m = testing::planning_model(s, &pv);
  BOOST_TEST_MESSAGE("3-D planning model: " << m.num_variables() << " columns, " << m.num_integer()
                                            << " binaries, " << m.num_rows() << " rows");
  options o;
  o.feasibility_only = true;
  auto t0 = std::chrono::steady_clock::now();
  result r = solve(m, o);
  double t = since(t0);
  BOOST_REQUIRE(r.has_solution());
  BOOST_CHECK_LE(m.check(r.x).max(), 1e-6);
  check_path(s, pv, r.x);
  BOOST_TEST_MESSAGE("first incumbent " << r.objective << " after " << r.first_incumbent_seconds
                                        << " s (" << t << " s in total), bound " << r.bound);
  BOOST_CHECK_LE(r.bound, r.objective + 1e-9);
}

BOOST_AUTO_TEST_CASE(node_limit_reports_a_checked_incumbent_and_an_honest_bound) {
  planning_spec s = testing::scene_2d(30, 3);
  model m = testing::planning_model(s);
  options o;
  o.node_limit = 30;
  o.cuts = "";  // the limit's report is the point; the root's cut rounds would only cost time
  result r = solve(m, o);
  BOOST_REQUIRE(r.status == status::feasible || r.status == status::optimal ||
                r.status == status::limit);
  if (r.has_solution()) {
    BOOST_CHECK_LE(m.check(r.x).max(), 1e-6);
    BOOST_CHECK_LE(r.bound, r.objective + 1e-9);
    BOOST_CHECK_LE(r.nodes, 30 + 1);
  }
  // Maximising the negated objective reports the same point with mirrored bound.
  model neg = m;
  neg.set_sense(objective_sense::maximize);
  for (int j = 0; j < neg.num_variables(); ++j) neg.set_objective(j, -m.var(j).objective);
  result q = solve(neg, o);
  BOOST_CHECK(q.status == r.status);
  if (q.has_solution() && r.has_solution()) {
    BOOST_CHECK_CLOSE(q.objective, -r.objective, 1e-9);
    BOOST_CHECK_GE(q.bound, q.objective - 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(stop_when_ends_the_search_with_an_honest_bound) {
  // The same model to optimality, then with a caller's rule that stops the search at its
  // first snapshot with an incumbent and more than five nodes: fewer nodes, the incumbent a
  // checked point, the bound below the optimum (cbc's when installed).
  planning_spec s = testing::scene_2d(22, 3);
  model m = testing::planning_model(s);
  options o;
  o.cuts = "";  // a tree to stop in
  const result full = solve(m, o);
  BOOST_REQUIRE(full.status == status::optimal);
  BOOST_REQUIRE_GT(full.nodes, 20);
  int asked = 0;
  o.stop_when = [&](const progress& pr) {
    ++asked;
    return std::isfinite(pr.incumbent) && pr.nodes > 5;
  };
  const result r = solve(m, o);
  BOOST_TEST_MESSAGE("stopped after " << r.nodes << " nodes (" << full.nodes << " to optimality), "
                                      << asked << " snapshots, gap " << r.gap);
  BOOST_CHECK_GT(asked, 0);
  BOOST_REQUIRE(r.has_solution());
  BOOST_CHECK(r.status == status::feasible);
  BOOST_CHECK_LT(r.nodes, full.nodes);
  BOOST_CHECK_LE(m.check(r.x).max(), 1e-6);
  double optimum = full.objective;
  if (testing::have_cbc()) {
    auto ref = testing::run_cbc(m, "stopwhen");
    BOOST_REQUIRE_EQUAL(ref.status, "optimal");
    optimum = ref.objective;
  }
  BOOST_CHECK_LE(r.bound, optimum + 1e-6 * std::max(1.0, std::abs(optimum)));
  BOOST_CHECK_GE(r.objective, optimum - 1e-6 * std::max(1.0, std::abs(optimum)));
}

BOOST_AUTO_TEST_CASE(stop_when_is_asked_between_the_root_heuristics) {
  // From a known plan, a rule that stops the search once the root LP is solved: the search
  // must not go on into the root's dives and RINS (a RINS sub-MIP of the treasure hunt ran 5 s
  // past its caller's stop). Against the same root with a node limit of one and no rule.
  planning_spec s = testing::scene_2d(22, 3);
  model m = testing::planning_model(s);
  options o;
  o.cuts = "";
  const result full = solve(m, o);
  BOOST_REQUIRE(full.status == status::optimal);
  m.set_initial_solution(full.x);
  options root_only = o;
  root_only.node_limit = 1;
  const result ref = solve(m, root_only);
  o.stop_when = [](const progress& pr) { return pr.lp_iterations > 0; };
  const result r = solve(m, o);
  BOOST_TEST_MESSAGE("LP iterations: stopped " << r.lp_iterations << ", the whole root "
                                               << ref.lp_iterations);
  BOOST_REQUIRE(r.has_solution());
  BOOST_CHECK_LE(m.check(r.x).max(), 1e-6);
  BOOST_CHECK_GT(r.lp_iterations, 0);
  BOOST_CHECK_LT(r.lp_iterations, ref.lp_iterations);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_branch_and_bound_test
