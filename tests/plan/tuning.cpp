// The planner's tuning: the defaults are the numbers the routes were tuned with (written out
// here, so that a change to one is seen), options carries them, and the grid size and slacks
// reach the routes that read them.
#include <vernacopter/plan/choices.hpp>
#include <vernacopter/plan/problem.hpp>
#include <vernacopter/plan/tuning.hpp>
#include <vernacopter/plan/until_deadlines.hpp>

#include <boost/test/unit_test.hpp>

#include "empty_room.hpp"

namespace plan_tuning_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

using vernacopter::test::empty_room::parse;
using vernacopter::test::empty_room::room;

BOOST_AUTO_TEST_SUITE(tuning)

BOOST_AUTO_TEST_CASE(the_defaults_are_the_numbers_the_planner_was_tuned_with) {
  constexpr vp::tuning tuned{.grid_cells = 1.5e5,
                             .reach_slack = 1.3,
                             .wider_slack = 2.0,
                             .legs_share = 0.5,
                             .deadlines_share = 0.6,
                             .wider_deadlines_share = 0.5,
                             .strengthened_share = 0.5,
                             .stall_rounds = 3.0,
                             .stall_seconds = 0.3,
                             .choices_share = 0.6,
                             .margin_zero_share = 0.5,
                             .margin_share = 0.5};
  BOOST_CHECK(vp::tuning{} == tuned);
  BOOST_CHECK(vp::options{}.tuning == tuned);
  vp::tuning other = tuned;  // and == sees every field
  other.margin_zero_share = 0.4;
  BOOST_CHECK(!(other == tuned));
}

BOOST_AUTO_TEST_CASE(the_slack_and_the_grid_reach_the_untils_deadlines) {
  // a is 8 steps away (empty_room.hpp): the deadline is about slack · 8 + 2 steps.
  const vp::normal_form f(parse("(!inside(b) U[0,40] inside(a)) & F[0,40] inside(b)"));
  auto deadline = [&](const vp::tuning& t, double slack) {
    const auto strong = vp::until_deadlines(room(), f, t, slack);
    BOOST_REQUIRE(strong.has_value());
    for (const auto& c : vp::conjuncts_of(*strong))
      if (const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&c.node().value))
        return g->window.b;
    BOOST_FAIL("no guard");
    return -1;
  };
  const vp::tuning t;
  const int d13 = deadline(t, t.reach_slack), d20 = deadline(t, t.wider_slack);
  BOOST_TEST(d13 >= 10);  // 1.3 * 8 + 2, less the cells' error (until_deadlines.cpp)
  BOOST_TEST(d13 <= 14);
  BOOST_TEST(d20 > d13);  // 2 * 8 + 2
  BOOST_TEST(d20 <= 22);
  // The formula overload is the default tuning's.
  BOOST_CHECK(vp::until_deadlines(room(), f.spec).value() ==
              vp::until_deadlines(room(), f, t, 1.3).value());
  // A grid of one cell's budget: 5.6 m cells over the 10 × 6 × 3 m room, whose centres
  // (2.8 or 8.5, 2.8 or 6, 2.8) are in no goal: the grid cannot tell, no deadlines.
  vp::tuning coarse;
  coarse.grid_cells = 1;
  BOOST_TEST(!vp::until_deadlines(room(), f, coarse, coarse.reach_slack).has_value());
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_tuning_test
