#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/until_deadlines.hpp>
#include <vernacopter/stl/parse.hpp>

#include <boost/test/unit_test.hpp>

#include "empty_room.hpp"

namespace plan_until_deadlines_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

namespace {

using vernacopter::test::empty_room::parse;
using vernacopter::test::empty_room::room;

/// The windows of the result's `F` and `G` conjuncts whose child is `child`.
std::vector<stl::interval> windows(const stl::formula& f, const stl::formula& child, bool always) {
  std::vector<stl::interval> out;
  for (const auto& c : vp::conjuncts_of(f)) {
    if (always) {
      if (const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&c.node().value))
        if (g->child == child) out.push_back(g->window);
    } else if (const auto* e = std::get_if<stl::nodes::eventually<stl::formula>>(&c.node().value)) {
      if (e->child == child) out.push_back(e->window);
    }
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(until_deadlines)

BOOST_AUTO_TEST_CASE(first_x_then_y_gets_a_deadline_and_the_rest_of_the_horizon) {
  // !inside(b) U[0,40] inside(a) & F[0,40] inside(b): a is 4 m away, 8 steps at 1 m/s and
  // dt 0.5 (the grid's cells measure it to within a cell), so the deadline is about
  // 1.3 * 8 + 2 ≈ 12 steps, far below the window's 40; b comes after it.
  const auto strong =
      vp::until_deadlines(room(), parse("(!inside(b) U[0,40] inside(a)) & F[0,40] inside(b)"));
  BOOST_REQUIRE(strong.has_value());
  const auto a = stl::to_nnf(parse("G[0,0] inside(a)"));
  const auto not_b = stl::to_nnf(parse("G[0,0] !inside(b)"));
  const auto b = stl::to_nnf(parse("G[0,0] inside(b)"));
  auto child = [](const stl::formula& g) {
    return std::get<stl::nodes::always<stl::formula>>(g.node().value).child;
  };
  const auto fa = windows(*strong, child(a), false);
  const auto gb = windows(*strong, child(not_b), true);
  const auto fb = windows(*strong, child(b), false);
  BOOST_REQUIRE(fa.size() == 1);
  BOOST_REQUIRE(gb.size() == 1);
  BOOST_REQUIRE(fb.size() == 1);
  BOOST_TEST(fa[0].b >= 10);  // 1.3 * 8 - the cells' error
  BOOST_TEST(fa[0].b <= 14);
  BOOST_TEST(gb[0].a == 0);
  BOOST_TEST(gb[0].b == fa[0].b);      // not b until a's deadline
  BOOST_TEST(fb[0].a == fa[0].b + 1);  // b only after it (the guard forbids it before)
  BOOST_TEST(fb[0].b == 40);
  // a cannot be reached before ~0.85 of its 8 steps: the window starts there.
  BOOST_TEST(fa[0].a >= 5);
  BOOST_TEST(fa[0].a <= 8);
}

BOOST_AUTO_TEST_CASE(every_until_is_replaced) {
  // "a, then b" and "not z above 2.5 until b": both untils become a guard and a goal.
  const auto strong = vp::until_deadlines(
      room(), parse("(!inside(b) U[0,40] inside(a)) & (z <= 2.5 U[0,40] inside(b))"));
  BOOST_REQUIRE(strong.has_value());
  // Both untils replaced: no until left.
  using until_node = stl::nodes::until<stl::formula, stl::formula>;
  for (const auto& c : vp::conjuncts_of(*strong)) {
    const bool is_until = std::holds_alternative<until_node>(c.node().value);
    BOOST_TEST(!is_until);
  }
}

BOOST_AUTO_TEST_CASE(nothing_to_do_without_an_until) {
  BOOST_TEST(!vp::until_deadlines(room(), parse("F[0,40] inside(a)")).has_value());
}

BOOST_AUTO_TEST_CASE(a_cycle_of_orders_is_left_to_the_milp) {
  // a before b and b before a: no order, no deadlines.
  BOOST_TEST(!vp::until_deadlines(room(), parse("(!inside(b) U[0,40] inside(a)) & "
                                                "(!inside(a) U[0,40] inside(b))"))
                  .has_value());
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_until_deadlines_test
