#include <vernacopter/milp/cut_loop.hpp>
#include <vernacopter/milp/cuts.hpp>
#include <vernacopter/milp/probing.hpp>
#include <vernacopter/milp/simplex.hpp>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "random_models.hpp"

namespace milp_cuts_test {

using namespace vernacopter::milp;

namespace {

/// The cut as a dense vector over n columns, with its right-hand side.
struct dense_cut {
  std::vector<double> a;
  double rhs;
};
dense_cut dense(const cut& c, int n) {
  dense_cut d{std::vector<double>(static_cast<std::size_t>(n), 0.0), c.rhs};
  for (std::size_t k = 0; k < c.index.size(); ++k)
    d.a[static_cast<std::size_t>(c.index[k])] = c.value[k];
  return d;
}

/// Expects c to be the hand-computed a·x ≤ rhs up to a positive factor (cuts come scaled).
void expect_cut(const cut& c, std::vector<double> a, double rhs) {
  const auto d = dense(c, static_cast<int>(a.size()));
  double big = 0.0;
  for (double v : a) big = std::max(big, std::abs(v));
  for (std::size_t j = 0; j < a.size(); ++j)
    BOOST_TEST(d.a[j] == a[j] / big, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(std::abs(d.rhs - rhs / big) < 1e-7);
}

/// The LP optimum of p (solved by the simplex, which the caller keeps for the tableau).
std::vector<double> lp_point(simplex& lp) {
  BOOST_REQUIRE(lp.solve() == lp_status::optimal);
  return lp.solution();
}

std::vector<double> activities(const mip_problem& p, const std::vector<double>& x) {
  std::vector<double> act(static_cast<std::size_t>(p.lp.rows), 0.0);
  for (int j = 0; j < p.lp.cols; ++j)
    for (int k = p.lp.start[j]; k < p.lp.start[j + 1]; ++k)
      act[static_cast<std::size_t>(p.lp.index[k])] +=
          p.lp.value[k] * x[static_cast<std::size_t>(j)];
  return act;
}

/// max x2 s.t. 3x1 + 2x2 ≤ 6, −3x1 + 2x2 ≤ 0, x integer in [0, 10] (see the first test).
model textbook_example() {
  model m;
  m.add_integer("x1", 0, 10, 0.0);
  m.add_integer("x2", 0, 10, 1.0);
  m.set_sense(objective_sense::maximize);
  m.add_row("a", -inf, 6, {{0, 3.0}, {1, 2.0}});
  m.add_row("b", -inf, 0, {{0, -3.0}, {1, 2.0}});
  return m;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(milp_cuts)

// max x2 s.t. 3x1 + 2x2 ≤ 6, −3x1 + 2x2 ≤ 0, x integer in [0, 10]: the LP optimum is
// (1, 1.5). With y1 = 6 − r1 and y2 = −r2 (the rows' slacks, integral) the tableau row of x2 is
// x2 + y1/4 + y2/4 = 3/2; f0 = 1/2, f = 1/4 ≤ f0, so the GMI cut is y1/2 + y2/2 ≥ 1, which is
// 6 − 4 x2 ≥ 2, i.e. x2 ≤ 1. The row of x1 has x1 = 1: no cut.
BOOST_AUTO_TEST_CASE(gomory_cut_of_the_textbook_example) {
  const auto p = mip_problem::from_model(textbook_example());
  simplex lp(p.lp);
  const auto x = lp_point(lp);
  BOOST_TEST(x[0] == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(x[1] == 1.5, boost::test_tools::tolerance(1e-9));
  const cut_problem cp(p, p.lp.col_lo, p.lp.col_up);
  const std::vector<char> row_integral{1, 1};
  const auto cuts = gomory_cuts(lp, cp, row_integral, x, 10);
  BOOST_REQUIRE_EQUAL(cuts.size(), 1u);
  expect_cut(cuts[0], {0.0, 1.0}, 1.0);
  BOOST_TEST(cuts[0].family == 'g');
  BOOST_TEST(cuts[0].efficacy(x) > 0.49);
}

// The loop on the same example: the cut x2 ≤ 1 makes the LP optimum integral, so the root
// bound moves from the LP's 3/2 to the integer optimum 1 (−1.5 to −1 in minimisation form)
// and the loop stops; the binding cuts are passed on as rows, with an optimal basis.
BOOST_AUTO_TEST_CASE(root_loop_closes_the_textbook_example) {
  const auto p = mip_problem::from_model(textbook_example());
  const auto out = root_cuts(p, cut_settings{});
  BOOST_TEST(out.summary.bound_before == -1.5, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(out.summary.bound_after == -1.0, boost::test_tools::tolerance(1e-7));
  BOOST_TEST(out.summary.rounds >= 1);
  BOOST_TEST(out.summary.added[0] >= 1);  // Gomory
  BOOST_REQUIRE(out.prob.lp.rows > 2);    // the binding cuts appended to the two rows
  BOOST_TEST(out.basis.status.size() == static_cast<std::size_t>(2 + out.prob.lp.rows));
  const std::string line = out.summary.text(-1.0);
  BOOST_TEST(line.find("gomory") != std::string::npos);
  BOOST_TEST(line.find("root bound 1.5 -> 1") != std::string::npos, line);
  // The search on the problem with the cut starts from that basis at the integer optimum.
  simplex lp(out.prob.lp);
  lp.set_basis(out.basis);
  BOOST_REQUIRE(lp.solve() == lp_status::optimal);
  BOOST_TEST(lp.objective() == -1.0, boost::test_tools::tolerance(1e-7));
  BOOST_TEST(lp.iterations() == 0);
}

// Knapsack 2x1 + 2x2 + 2x3 ≤ 3 over binaries at x = (1/2, 1, 1/2): {x1, x2} is a minimal
// cover (4 > 3), x1 + x2 ≤ 1; x3 weighs as much as the heaviest cover item, so the extended
// cover is x1 + x2 + x3 ≤ 1 (value 2 at the point).
BOOST_AUTO_TEST_CASE(extended_cover_cut) {
  model m;
  for (const char* n : {"x1", "x2", "x3"}) m.add_binary(n, -1.0);
  m.add_row("k", -inf, 3, {{0, 2.0}, {1, 2.0}, {2, 2.0}});
  const auto p = mip_problem::from_model(m);
  const cut_problem cp(p, p.lp.col_lo, p.lp.col_up);
  const std::vector<double> x{0.5, 1.0, 0.5};
  const auto cuts = cover_cuts(cp, x, 10);
  BOOST_REQUIRE_EQUAL(cuts.size(), 1u);
  expect_cut(cuts[0], {1.0, 1.0, 1.0}, 1.0);
}

// 2x1 − 2x2 + 2x3 ≤ 1: with z2 = 1 − x2 it reads 2x1 + 2z2 + 2x3 ≤ 3, whose extended cover
// x1 + z2 + x3 ≤ 1 is x1 − x2 + x3 ≤ 0 (x1 or x3 only with x2, and not both); at
// x = (1/2, 1/2, 1/2) its left side is 1/2.
BOOST_AUTO_TEST_CASE(cover_cut_with_a_complemented_binary) {
  model m;
  for (const char* n : {"x1", "x2", "x3"}) m.add_binary(n, -1.0);
  m.add_row("k", -inf, 1, {{0, 2.0}, {1, -2.0}, {2, 2.0}});
  const auto p = mip_problem::from_model(m);
  const cut_problem cp(p, p.lp.col_lo, p.lp.col_up);
  const std::vector<double> x{0.5, 0.5, 0.5};
  const auto cuts = cover_cuts(cp, x, 10);
  BOOST_REQUIRE_EQUAL(cuts.size(), 1u);
  expect_cut(cuts[0], {1.0, -1.0, 1.0}, 0.0);
}

// x − y ≤ 3/2, x integer in [0, 10], y continuous in [0, 10], at (3/2, 0): the MIR with
// f0 = 1/2 is x − y/(1 − f0) ≤ 1, i.e. x − 2y ≤ 1.
BOOST_AUTO_TEST_CASE(mir_cut_on_one_row) {
  model m;
  m.add_integer("x", 0, 10, -1.0);
  m.add_continuous("y", 0, 10, 0.0);
  m.add_row("r", -inf, 1.5, {{0, 1.0}, {1, -1.0}});
  const auto p = mip_problem::from_model(m);
  const cut_problem cp(p, p.lp.col_lo, p.lp.col_up);
  const std::vector<double> x{1.5, 0.0};
  const auto cuts = mir_cuts(cp, x, activities(p, x), 10);
  BOOST_REQUIRE_EQUAL(cuts.size(), 1u);
  expect_cut(cuts[0], {1.0, -2.0}, 1.0);
}

// The big-M shape: x ≥ 3/2 (demand), x ≤ 4z (z binary, x continuous in [0, 10]); the LP
// takes z = 3/8. With x replaced through its variable bound x = 4z − x', the demand row reads
// −4z + x' ≤ −3/2, and its MIR (divisor 4, f0 = 5/8) is −z ≤ −1: z ≥ 1.
BOOST_AUTO_TEST_CASE(mir_cut_through_a_variable_upper_bound) {
  model m;
  m.add_continuous("x", 0, 10, 0.0);
  m.add_binary("z", 1.0);
  m.add_row("demand", 1.5, inf, {{0, 1.0}});
  m.add_row("bigM", -inf, 0, {{0, 1.0}, {1, -4.0}});
  const auto p = mip_problem::from_model(m);
  const cut_problem cp(p, p.lp.col_lo, p.lp.col_up);
  const std::vector<double> x{1.5, 0.375};
  const auto cuts = mir_cuts(cp, x, activities(p, x), 10);
  BOOST_REQUIRE(!cuts.empty());
  bool found = false;
  for (auto& c : cuts) {
    const auto d = dense(c, 2);
    if (std::abs(d.a[0]) < 1e-12 && d.a[1] < 0) {
      expect_cut(c, {0.0, -1.0}, -1.0);
      found = true;
    }
  }
  BOOST_TEST(found);
}

// Dynamism and tiny coefficients: a coefficient 1e-12 of the largest is removed with the
// right-hand side relaxed over its bounds (−2e-12·x2 with x2 ≤ 3: by 6e-12); a cut whose remaining
// coefficients span more than 1e6 is rejected.
BOOST_AUTO_TEST_CASE(clean_cut_relaxes_and_rejects) {
  const std::vector<double> lo{0, 0, -2}, up{1, 1, 3};
  cut c{{0, 1, 2}, {1.0, 2.0, -2e-12}, 2.0, 'g'};
  BOOST_REQUIRE(clean_cut(c, lo, up));
  BOOST_REQUIRE_EQUAL(c.index.size(), 2u);
  // scaled by 1/2: 0.5 x0 + x1 ≤ 1 + (2e-12 · 2) / 2, plus the safety margin
  BOOST_TEST(c.rhs >= 1.0 + 2e-12);
  BOOST_TEST(c.rhs <= 1.0 + 1e-8);
  cut bad{{0, 1}, {1.0, 1e-7}, 1.0, 'm'};
  BOOST_TEST(!clean_cut(bad, lo, up));
  // −1e-13·x1 with x1 unbounded above: no finite relaxation exists.
  cut unbounded{{0, 1}, {1.0, -1e-13}, 1.0, 'm'};
  const std::vector<double> open_up{1, inf};
  BOOST_TEST(!clean_cut(unbounded, lo, open_up));
}

// Probing on z1, z2, z3 binary, x in [0, 10], rows x + 8 z1 ≤ 10 (z1 = 1 ⇒ x ≤ 2),
// x − 5 z2 ≥ 0 (z2 = 1 ⇒ x ≥ 5), x − 11 z3 ≥ 0. By hand: z3 = 1 forces x ≥ 11, so z3 is
// fixed at 0; z1 = 1 gives x ≤ 2, then z2 ≤ 2/5, so z2 = 0; z2 = 1 gives x ≥ 5, then
// z1 ≤ 5/8, so z1 = 0. At (z1, z2, z3, x) = (0.7, 0.6, 0, 3), which keeps every row, the
// clique z1 + z2 ≤ 1 is violated and is the implied-bound cut found.
BOOST_AUTO_TEST_CASE(probing_fixes_and_finds_the_clique) {
  model m;
  const int z1 = m.add_binary("z1"), z2 = m.add_binary("z2"), z3 = m.add_binary("z3");
  const int x = m.add_continuous("x", 0, 10);
  m.add_row("vub", -inf, 10, {{x, 1.0}, {z1, 8.0}});
  m.add_row("vlb", 0, inf, {{x, 1.0}, {z2, -5.0}});
  m.add_row("never", 0, inf, {{x, 1.0}, {z3, -11.0}});
  const auto p = mip_problem::from_model(m);
  const probing_result pr = probe_binaries(p);
  BOOST_TEST(pr.ran);
  BOOST_TEST(pr.probed == 3);
  BOOST_TEST(pr.fixed == 1);
  BOOST_TEST(pr.up[static_cast<std::size_t>(z3)] == 0.0);
  bool z1_implies_z2 = false;
  for (auto& im : pr.implied)
    if (im.z == z1 && im.j == z2) z1_implies_z2 = im.up1 == 0.0 && im.up0 == 1.0;
  BOOST_TEST(z1_implies_z2);
  const std::vector<double> point{0.7, 0.6, 0.0, 3.0};
  const auto cuts = implied_bound_cuts(pr.implied, point, pr.lo, pr.up, 10);
  BOOST_REQUIRE(!cuts.empty());
  expect_cut(cuts[0], {1.0, 1.0, 0.0, 0.0}, 1.0);
  BOOST_TEST(cuts[0].family == 'i');
  BOOST_TEST(cuts[0].efficacy(point) > 0.2);
}

// Property: on small random MILPs, every cut of every family (implied-bound cuts from probing
// included), every cut the root loop passes on and every column bound its probing tightened
// is satisfied by every integer-feasible point (the integers enumerated, the
// continuous part maximising the cut's left side by LP), and each separated cut cuts off the
// LP optimum it was separated from.
BOOST_AUTO_TEST_CASE(cuts_are_valid_on_random_models) {
  int checked_cuts = 0, models = 0;
  for (std::uint64_t seed = 1; seed <= 400 && models < 150; ++seed) {
    vernacopter::test::random_model_options o;
    o.min_vars = 3, o.max_vars = 7, o.min_rows = 2, o.max_rows = 6;
    o.unbounded_share = 0.0;
    model m = vernacopter::test::random_model(seed, o);
    // Every other model gets big-M rows: a variable upper bound x ≤ 3z and, on a second
    // continuous column, a variable lower bound x ≥ z/2 (z the first integer column).
    if (seed % 2 == 0) {
      std::vector<int> conts;
      int z = -1;
      for (int j = 0; j < m.num_variables(); ++j) {
        if (m.var(j).type == var_type::continuous)
          conts.push_back(j);
        else if (z < 0)
          z = j;
      }
      if (z >= 0 && !conts.empty()) m.add_row("vub", -inf, 0, {{conts[0], 1.0}, {z, -3.0}});
      if (z >= 0 && conts.size() > 1) m.add_row("vlb", -inf, 0, {{conts[1], -2.0}, {z, 1.0}});
    }
    const auto p = mip_problem::from_model(m);
    const int n = p.lp.cols;
    long points = 1;
    std::vector<int> ints;
    for (int j = 0; j < n; ++j)
      if (p.integer[j]) {
        ints.push_back(j);
        points *= static_cast<long>(p.lp.col_up[j] - p.lp.col_lo[j] + 1);
      }
    if (ints.empty() || points > 3000) continue;
    simplex lp(p.lp);
    if (lp.solve() != lp_status::optimal) continue;
    const auto x = lp.solution();
    const cut_problem cp(p, p.lp.col_lo, p.lp.col_up);
    std::vector<char> row_integral(static_cast<std::size_t>(p.lp.rows), 1);
    for (int i = 0; i < p.lp.rows; ++i)
      for (int k = cp.rstart[i]; k < cp.rstart[i + 1]; ++k)
        if (!p.integer[cp.rindex[k]] || cp.rvalue[k] != std::round(cp.rvalue[k]))
          row_integral[i] = 0;
    std::vector<cut> cuts = gomory_cuts(lp, cp, row_integral, x, 50);
    for (auto& c : mir_cuts(cp, x, activities(p, x), 50)) cuts.push_back(c);
    for (auto& c : cover_cuts(cp, x, 50)) cuts.push_back(c);
    for (auto& c : cuts) BOOST_TEST(c.efficacy(x) > 0.0);
    for (auto& c : implied_bound_cuts(probe_binaries(p).implied, x, p.lp.col_lo, p.lp.col_up, 50))
      cuts.push_back(c);
    cut_settings s;
    s.families = seed % 3 == 0 ? "gmc" : "gmcp";
    const auto loop = root_cuts(p, s);
    // Bounds the loop (probing) tightened are cuts too: x_j ≤ up_j, −x_j ≤ −lo_j.
    for (int j = 0; j < n; ++j) {
      if (loop.prob.lp.col_up[j] < p.lp.col_up[j])
        cuts.push_back(cut{{j}, {1.0}, loop.prob.lp.col_up[j], 'B'});
      if (loop.prob.lp.col_lo[j] > p.lp.col_lo[j])
        cuts.push_back(cut{{j}, {-1.0}, -loop.prob.lp.col_lo[j], 'B'});
    }
    for (int i = p.lp.rows; i < loop.prob.lp.rows; ++i) {
      cut c;
      c.rhs = loop.prob.lp.row_up[i];
      for (int j = 0; j < n; ++j)
        for (int k = loop.prob.lp.start[j]; k < loop.prob.lp.start[j + 1]; ++k)
          if (loop.prob.lp.index[k] == i)
            c.index.push_back(j), c.value.push_back(loop.prob.lp.value[k]);
      c.family = 'L';
      cuts.push_back(c);
    }
    if (cuts.empty()) continue;
    ++models;
    // Enumerate the integer parts; for each, the largest left side over the continuous part.
    std::vector<double> fix(static_cast<std::size_t>(n));
    for (int j : ints) fix[j] = p.lp.col_lo[j];
    for (;;) {
      for (auto& c : cuts) {
        lp_problem q = p.lp;
        for (int j : ints) q.col_lo[j] = q.col_up[j] = fix[j];
        std::fill(q.cost.begin(), q.cost.end(), 0.0);
        for (std::size_t k = 0; k < c.index.size(); ++k) q.cost[c.index[k]] = -c.value[k];
        q.offset = 0.0;
        simplex s2(q);
        const auto st = s2.solve();
        if (st == lp_status::infeasible) break;  // this integer part has no feasible point
        BOOST_REQUIRE(st == lp_status::optimal);
        const double most = -s2.objective();
        BOOST_TEST(most <= c.rhs + 1e-7,
                   "seed " << seed << " family " << c.family << ": " << most << " > " << c.rhs);
        ++checked_cuts;
      }
      std::size_t t = 0;
      while (t < ints.size() && fix[ints[t]] >= p.lp.col_up[ints[t]])
        fix[ints[t]] = p.lp.col_lo[ints[t]], ++t;
      if (t == ints.size()) break;
      fix[ints[t]] += 1.0;
    }
  }
  BOOST_TEST(models >= 40);
  BOOST_TEST(checked_cuts > 1000);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_cuts_test
