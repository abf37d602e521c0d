#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/choices.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print.hpp>

#include <boost/test/unit_test.hpp>
#include <string>

#include "empty_room.hpp"

namespace plan_choices_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

namespace {

using vernacopter::test::empty_room::parse;
using vernacopter::test::empty_room::room;

std::vector<std::string> printed(const std::vector<stl::formula>& fs) {
  std::vector<std::string> out;
  for (const auto& f : fs) out.push_back(stl::to_string(f, room().scene()));
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(choices)

BOOST_AUTO_TEST_CASE(each_alternative_of_a_disjunction_with_the_rest) {
  const auto alts = printed(vp::fixed_choices(
      room(), parse("(F[0,40] inside(a) | F[0,40] inside(c)) & F[0,40] inside(b)")));
  BOOST_REQUIRE(alts.size() == 2);
  BOOST_TEST(alts[0] == "F[0,40] inside(b) & F[0,40] inside(a)");
  BOOST_TEST(alts[1] == "F[0,40] inside(b) & F[0,40] inside(c)");
}

BOOST_AUTO_TEST_CASE(alternatives_that_conflict_on_their_face_are_left_out) {
  // inside(a) under `G outside(a)`: that alternative has no plan, no time is spent on it.
  const auto alts = printed(vp::fixed_choices(
      room(), parse("(F[0,40] inside(a) | F[0,40] inside(c)) & G[0,40] outside(a)")));
  BOOST_REQUIRE(alts.size() == 1);
  BOOST_TEST(alts[0] == "G[0,40] outside(a) & F[0,40] inside(c)");
}

BOOST_AUTO_TEST_CASE(no_choice_no_spec) {
  BOOST_TEST(vp::fixed_choices(room(), parse("F[0,40] inside(a) & G[0,40] z >= 0.5")).empty());
  // An inner G alone (reach and stay) has no witness window to confine.
  BOOST_TEST(vp::fixed_choices(room(), parse("F[0,30] (inside(a) & G[0,4] z <= 2)")).empty());
}

BOOST_AUTO_TEST_CASE(nested_eventually_gets_a_window_for_its_witness) {
  // F[0,20] (a & F[0,16] b): a is 8 steps away (the grid's cells measure it to within a
  // cell), so t ≈ 1.3 * 8 + 2 ≈ 12, s = t - 16/2; a in [s,t], then b in [t, s + 16]: any
  // witness j of a in [s,t] has b's in [j, j + 16].
  const auto alts =
      vp::fixed_choices(room(), parse("F[0,20] (inside(a) & F[0,16] inside(b) & G[0,3] z <= 2)"));
  BOOST_REQUIRE(alts.size() == 1);
  const auto parts = vp::conjuncts_of(alts[0]);
  BOOST_REQUIRE(parts.size() == 3);
  const auto& fa = std::get<stl::nodes::eventually<stl::formula>>(parts[0].node().value);
  const auto& fb = std::get<stl::nodes::eventually<stl::formula>>(parts[1].node().value);
  const auto& gz = std::get<stl::nodes::always<stl::formula>>(parts[2].node().value);
  const int s = fa.window.a, t = fa.window.b;
  BOOST_TEST(t >= 10);
  BOOST_TEST(t <= 14);
  BOOST_TEST(s == t - 8);
  BOOST_TEST(fb.window.a == t);
  BOOST_TEST(fb.window.b == s + 16);
  BOOST_TEST(gz.window.a == s);
  BOOST_TEST(gz.window.b == t + 3);
}

BOOST_AUTO_TEST_CASE(a_plan_of_a_fixed_choice_is_a_plan_of_the_spec) {
  // The stronger spec planned, the original judged by the robustness evaluator.
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 30;
  for (const char* text : {"F[0,20] (inside(a) & F[0,16] inside(b))",
                           "(F[0,40] inside(b) | F[0,40] inside(c)) & G[0,40] z >= 0.5"}) {
    const auto spec = parse(text);
    for (const auto& strong : vp::fixed_choices(room(), spec)) {
      const auto r = vp::solve(room(), strong, o);
      BOOST_TEST_INFO(text << " as " << stl::to_string(strong, room().scene()) << ": "
                           << r.message);
      BOOST_REQUIRE(r.status == vp::status::satisfied);
      BOOST_TEST(stl::robustness(spec, r.states) >= 0.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(implied_conjuncts_are_dropped) {
  // F within 10 implies F within 40; G over [0,40] implies G over [5,20]; duplicates once.
  const auto kept = printed(vp::detail::without_implied(vp::conjuncts_of(
      parse("F[0,40] inside(a) & F[0,10] inside(a) & G[5,20] z >= 0.5 & G[0,40] z >= 0.5 & "
            "F[0,10] inside(a) & F[5,40] inside(b)"))));
  BOOST_REQUIRE(kept.size() == 3);
  BOOST_TEST(kept[0] == "F[0,10] inside(a)");
  BOOST_TEST(kept[1] == "G[0,40] (z >= 0.5)");
  BOOST_TEST(kept[2] == "F[5,40] inside(b)");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_choices_test
