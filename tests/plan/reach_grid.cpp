// The reach grid: cell sizes from the cell budget, where() on hand-counted cells (through the
// robustness evaluator, so a predicate on velocity reads 0: cells are at rest), and
// breadth-first distances over the 26 neighbours against hand-counted Chebyshev paths.
#include <vernacopter/plan/reach_grid.hpp>
#include <vernacopter/stl/builders.hpp>

#include <array>
#include <boost/test/unit_test.hpp>
#include <random>

namespace plan_reach_grid_test {

namespace vpd = vernacopter::plan::detail;
namespace stl = vernacopter::stl;

namespace {

const stl::box unit{0, 1, 0, 1, 0, 1};

std::size_t count(const std::vector<char>& v) {
  std::size_t n = 0;
  for (char c : v) n += c != 0;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(reach_grid)

BOOST_AUTO_TEST_CASE(cells_follow_the_budget_and_never_go_below_a_decimetre) {
  const vpd::reach_grid g(unit, 1000);  // (1 / 1000)^(1/3) = 0.1 m
  BOOST_TEST(g.h == 0.1, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(g.nx == 10);
  BOOST_TEST(g.ny == 10);
  BOOST_TEST(g.nz == 10);
  BOOST_TEST(g.size() == 1000);
  BOOST_TEST(vpd::reach_grid(unit, 1e6).h == 0.1);              // 1 cm asked: 10 cm kept
  const vpd::reach_grid coarse(stl::box{0, 8, 0, 8, 0, 1}, 8);  // 64 m³ / 8 = 2³
  BOOST_TEST(coarse.h == 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(coarse.nx == 4);
  BOOST_TEST(coarse.nz == 1);
  // Cell centres, and the cell of a point (clamped into the grid).
  const auto c = g.centre(g.index(3, 0, 9));
  BOOST_TEST(c(0) == 0.35, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c(2) == 0.95, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c(3) == 0.0);
  BOOST_TEST(g.cell_of({0.37, 0.01, 0.99}) == g.index(3, 0, 9));
  BOOST_TEST(g.cell_of({-5.0, 0.55, 7.0}) == g.index(0, 5, 9));
}

BOOST_AUTO_TEST_CASE(where_marks_the_cells_whose_centre_satisfies_the_formula) {
  const vpd::reach_grid g(unit, 1000);
  // x <= 0.5: the columns i = 0..4 (centres 0.05 .. 0.45), 500 cells.
  const stl::formula left = stl::formula(stl::predicate({-1.0}, -0.5));
  BOOST_TEST(count(g.where(left)) == 500u);
  BOOST_TEST(g.where(left)[static_cast<std::size_t>(g.index(4, 7, 7))] == 1);
  BOOST_TEST(g.where(left)[static_cast<std::size_t>(g.index(5, 7, 7))] == 0);
  // x <= 0.5 and z >= 0.8 (k = 8, 9): 5 · 10 · 2; its negation the other 900.
  const stl::formula high = stl::formula(stl::predicate({0.0, 0.0, 1.0}, 0.8));
  const stl::formula both = stl::conjunction({left, high});
  BOOST_TEST(count(g.where(both)) == 100u);
  BOOST_TEST(count(g.where(stl::formula(!both))) == 900u);
  BOOST_TEST(count(g.where(stl::disjunction({left, high}))) == 500u + 100u);
  // At rest: vx >= 0 everywhere, vx >= 0.1 nowhere; "true" everywhere.
  BOOST_TEST(count(g.where(stl::formula(stl::predicate({0.0, 0.0, 0.0, 1.0}, 0.0)))) == 1000u);
  BOOST_TEST(count(g.where(stl::formula(stl::predicate({0.0, 0.0, 0.0, 1.0}, 0.1)))) == 0u);
  BOOST_TEST(count(g.where(stl::conjunction({}))) == 1000u);
}

BOOST_AUTO_TEST_CASE(distances_are_chebyshev_steps_through_free_cells) {
  const vpd::reach_grid g(unit, 1000);
  std::vector<char> open(1000, 1);
  const int from = g.index(0, 0, 0);
  const std::vector<int> d = g.distances({from}, open);
  BOOST_TEST(d[static_cast<std::size_t>(from)] == 0);
  BOOST_TEST(d[static_cast<std::size_t>(g.index(9, 9, 9))] == 9);  // the diagonal
  BOOST_TEST(d[static_cast<std::size_t>(g.index(9, 3, 0))] == 9);
  BOOST_TEST(d[static_cast<std::size_t>(g.index(2, 1, 1))] == 2);
  // A wall at i = 5 with a gap only at j = 9: (0,0,0) -> (5,9,·) is 9 moves, then 9 more to
  // (9,0,0); without the gap, no way.
  for (int j = 0; j < 9; ++j)
    for (int k = 0; k < 10; ++k) open[static_cast<std::size_t>(g.index(5, j, k))] = 0;
  const std::vector<int> around = g.distances({from}, open);
  const int goal = g.index(9, 0, 0);
  BOOST_TEST(around[static_cast<std::size_t>(goal)] == 18);
  const std::vector<int> way = g.way_back(around, goal);
  BOOST_TEST(way.size() == 18u);
  BOOST_TEST(way.back() == goal);
  for (int c : way) BOOST_TEST(open[static_cast<std::size_t>(c)] == 1);
  for (int k = 0; k < 10; ++k) open[static_cast<std::size_t>(g.index(5, 9, k))] = 0;
  BOOST_TEST(g.distances({from}, open)[static_cast<std::size_t>(goal)] == -1);
}

BOOST_AUTO_TEST_CASE(distances_match_a_plain_breadth_first_search_on_an_uneven_grid) {
  // 12 × 9 × 7 cells (no two sides alike, so a stride mixed up shows), a quarter of them
  // blocked at random: every distance against a breadth-first search over explicit (i, j, k)
  // neighbours, inner cells and cells on the faces alike; asked twice (the second answer is
  // the kept one).
  const vpd::reach_grid g(stl::box{0, 12, 0, 9, 0, 7}, 12 * 9 * 7);  // 1 m cells
  BOOST_REQUIRE(g.nx == 12);
  BOOST_REQUIRE(g.ny == 9);
  BOOST_REQUIRE(g.nz == 7);
  std::mt19937 rng(7);
  std::vector<char> open(static_cast<std::size_t>(g.size()));
  for (auto& c : open) c = rng() % 4 != 0;
  auto reference = [&](int from) {
    std::vector<int> d(open.size(), -1);
    std::vector<std::array<int, 3>> q{{from % 12, (from / 12) % 9, from / 108}};
    d[static_cast<std::size_t>(from)] = 0;
    for (std::size_t h = 0; h < q.size(); ++h) {
      const auto [i, j, k] = q[h];
      for (int a = i - 1; a <= i + 1; ++a)
        for (int b = j - 1; b <= j + 1; ++b)
          for (int e = k - 1; e <= k + 1; ++e) {
            if (a < 0 || b < 0 || e < 0 || a >= 12 || b >= 9 || e >= 7) continue;
            const auto n = static_cast<std::size_t>(a + 12 * (b + 9 * e));
            if (d[n] >= 0 || !open[n]) continue;
            d[n] = d[static_cast<std::size_t>(i + 12 * (j + 9 * k))] + 1;
            q.push_back({a, b, e});
          }
    }
    return d;
  };
  for (int from : {g.index(0, 0, 0), g.index(5, 4, 3), g.index(11, 8, 6), g.index(6, 0, 2)}) {
    const auto want = reference(from);
    BOOST_TEST(g.distances({from}, open) == want);
    BOOST_TEST(g.distances({from}, open) == want);
  }
}

BOOST_AUTO_TEST_CASE(the_shared_grid_is_one_per_workspace_and_budget) {
  const auto a = vpd::shared_reach_grid(unit, 1000);
  BOOST_TEST(vpd::shared_reach_grid(unit, 1000).get() == a.get());  // asked again: the same
  const auto b = vpd::shared_reach_grid(unit, 125);                 // another budget: 0.2 m
  BOOST_TEST(b.get() != a.get());
  BOOST_TEST(b->nx == 5);
  BOOST_TEST(a->nx == 10);  // the first one lives on with its holder
  const auto c = vpd::shared_reach_grid(stl::box{0, 2, 0, 1, 0, 1}, 125);  // another room
  BOOST_TEST(c.get() != b.get());
  BOOST_TEST(c->space.xmax == 2.0);
  // where() asked twice gives the same cells (the second is the kept answer).
  const stl::formula left = stl::formula(stl::predicate({-1.0}, -0.5));
  BOOST_TEST(count(a->where(left)) == 500u);
  BOOST_TEST(count(a->where(left)) == 500u);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_reach_grid_test
