// The run-time `formula`: a regular value type (copyable, comparable, immutable), what any
// compile-time formula converts to, and evaluated by the same evaluator bit for bit.
#include <boost/test/unit_test.hpp>
#include <concepts>
#include <cstring>
#include <random>
#include <vernacopter/stl.hpp>

#include "random_formula.hpp"

namespace stl_formula_test {

using namespace vernacopter::stl;

namespace {

constexpr predicate p({1.0}, 0.0), q({0.0, 1.0}, 0.5), r({0.0, 0.0, 1.0}, -1.0);
constexpr box goal{4, 5, 4, 5, 4, 5};
constexpr box wall{0, 0.5, -1, 5, 0, 3};
constexpr auto spec = eventually(inside(goal), 0, 35) & always(outside(wall), 0, 35);

static_assert(std::regular<formula>);
static_assert(std::is_nothrow_move_constructible_v<formula>);
static_assert(std::is_convertible_v<decltype(spec), formula>);
static_assert(std::is_convertible_v<predicate, formula>);
static_assert(std::is_convertible_v<nodes::until<predicate, predicate>, formula>);
static_assert(formula_expr<formula> && formula_expr<decltype(spec)>);
static_assert(!formula_expr<int> && !formula_expr<box>);

bool bit_identical(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(formula_value)

BOOST_AUTO_TEST_CASE(default_is_true) {
  const formula t;
  BOOST_CHECK(t == conjunction({}));
  BOOST_CHECK(t != disjunction({}));
  BOOST_TEST(robustness(t, Eigen::MatrixXd::Zero(1, 3)) == std::numeric_limits<double>::infinity());
  BOOST_TEST(horizon(t) == 0);
  BOOST_TEST(predicate_count(t) == 0);
}

BOOST_AUTO_TEST_CASE(copies_share_and_compare_equal) {
  const formula a = spec;
  const formula b = a;  // NOLINT(performance-unnecessary-copy-initialization): the point
  BOOST_TEST(&a.node() == &b.node());  // immutable, so copying shares the tree
  BOOST_CHECK(a == b);
  formula c;
  c = a;
  BOOST_CHECK(c == a);
  const formula moved = std::move(c);
  BOOST_CHECK(moved == a);
}

BOOST_AUTO_TEST_CASE(comparison_is_structural) {
  // Built twice, separately: different nodes, equal values.
  const formula a = spec, b = spec;
  BOOST_TEST(&a.node() != &b.node());
  BOOST_CHECK(a == b);
  BOOST_CHECK(formula(always(p, 0, 3)) == always(formula(p), 0, 3));
  // Anything different makes them unequal: window, predicate, kind, order, arity.
  BOOST_CHECK(formula(always(p, 0, 3)) != formula(always(p, 0, 4)));
  BOOST_CHECK(formula(always(p, 0, 3)) != formula(always(p, 1, 3)));
  BOOST_CHECK(formula(always(p, 0, 3)) != formula(eventually(p, 0, 3)));
  BOOST_CHECK(formula(always(p, 0, 3)) != formula(always(q, 0, 3)));
  BOOST_CHECK(formula(p & q) != formula(q & p));
  BOOST_CHECK(formula(p & q) != formula(p | q));
  BOOST_CHECK(formula(p & q) != formula(p & q & r));
  BOOST_CHECK(formula(until(p, q, 0, 2)) != formula(until(q, p, 0, 2)));
  BOOST_CHECK(formula(until(p, q, 0, 2)) != formula(release(p, q, 0, 2)));
  BOOST_CHECK(formula(!p) != formula(p.negated()));  // same robustness, different formula
  BOOST_CHECK(formula(predicate({1.0}, 0.5)) != formula(predicate({1.0}, 0.25)));
}

BOOST_AUTO_TEST_CASE(conversion_keeps_the_structure) {
  const formula f = spec;
  const auto& c = std::get<nodes::conjunction<std::vector<formula>>>(f.node().value);
  BOOST_REQUIRE(c.children.size() == 2u);
  const auto& ev = std::get<nodes::eventually<formula>>(c.children[0].node().value);
  BOOST_CHECK(ev.window == interval(0, 35));
  const auto& in = std::get<nodes::conjunction<std::vector<formula>>>(ev.child.node().value);
  BOOST_TEST(in.children.size() == 6u);
  BOOST_CHECK(std::get<predicate>(in.children[0].node().value) ==
              predicate::axis_bound(0, +1, 4 + default_tolerance));
  const auto& al = std::get<nodes::always<formula>>(c.children[1].node().value);
  BOOST_TEST(
      std::get<nodes::disjunction<std::vector<formula>>>(al.child.node().value).children.size() ==
      6u);
  // Every node kind converts.
  const formula u = until(!p, release(q, r, 1, 2), 3, 4);
  const auto& un = std::get<nodes::until<formula, formula>>(u.node().value);
  BOOST_CHECK(un.window == interval(3, 4));
  BOOST_CHECK(un.left == formula(!p));
  BOOST_CHECK(std::get<nodes::negation<formula>>(un.left.node().value).child == formula(p));
  const auto& rel = std::get<nodes::release<formula, formula>>(un.right.node().value);
  BOOST_CHECK(rel.window == interval(1, 2));
  // Visiting reaches the concrete node.
  const int kind = u.visit([](const auto& node) {
    return std::is_same_v<std::decay_t<decltype(node)>, nodes::until<formula, formula>> ? 1 : 0;
  });
  BOOST_TEST(kind == 1);
}

BOOST_AUTO_TEST_CASE(measures_agree_with_the_compile_time_ones) {
  const formula f = spec;
  BOOST_TEST(horizon(f) == horizon(spec));
  BOOST_TEST(predicate_count(f) == predicate_count(spec));
  BOOST_TEST(measure(f).state_dims == measure(spec).state_dims);
}

BOOST_AUTO_TEST_CASE(builders_accept_formulas_and_leave_them_unchanged) {
  const formula f = p;
  const formula before = f;
  const formula g = always(f, 0, 2) & eventually(f, 1, 3) & until(f, spec, 0, 1) &
                    release(spec, f, 0, 1) & !f & implies(f, q) & (f | spec);
  BOOST_CHECK(f == before);
  BOOST_CHECK(std::get<predicate>(f.node().value) == p);
  BOOST_CHECK(g == formula(always(p, 0, 2) & eventually(p, 1, 3) & until(p, spec, 0, 1) &
                           release(spec, p, 0, 1) & !p & implies(p, q) & (p | spec)));
  BOOST_TEST(horizon(g) == 36);
}

BOOST_AUTO_TEST_CASE(compile_time_and_runtime_give_bit_identical_signals) {
  // One evaluator for both: on random paths, the compile-time spec and its conversion give
  // the same bits (here with inexact decimals such as 4.1, so a different order of
  // operations would show).
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coord(-1.0, 6.0);
  const formula f = spec;
  const formula g = until(outside(wall), inside(goal), 0, 10) | (!eventually(inside(goal), 2, 4));
  const auto g_static =
      until(outside(wall), inside(goal), 0, 10) | (!eventually(inside(goal), 2, 4));
  robustness_workspace ws;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::MatrixXd path(3, 36);
    for (int k = 0; k < 36; ++k)
      for (int i = 0; i < 3; ++i) path(i, k) = coord(rng);
    BOOST_TEST(bit_identical(robustness_signal(spec, path), robustness_signal(f, path)));
    BOOST_TEST(bit_identical(robustness_signal(g_static, path), robustness_signal(g, path, ws)));
    BOOST_TEST(robustness(spec, path) == robustness(f, path));
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_formula_test
