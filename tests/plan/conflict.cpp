#include <vernacopter/plan/conflict.hpp>
#include <vernacopter/stl/parse.hpp>

#include <boost/test/unit_test.hpp>

namespace plan_conflict_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

namespace {

stl::scene scene() {
  stl::scene s;
  s.add("wall", stl::box{4, 5, 0, 3, 0, 3});
  s.add("goal", stl::box{7, 8, 1, 2, 0, 1});
  return s;
}

std::optional<std::pair<std::size_t, std::size_t>> conflict_of(const std::string& text) {
  const auto f = stl::parse(text, scene());
  const auto* c = std::get_if<stl::nodes::conjunction<std::vector<stl::formula>>>(&f.node().value);
  return vp::obvious_conflict(c ? c->children : std::vector<stl::formula>{f});
}

}  // namespace

BOOST_AUTO_TEST_SUITE(conflict)

BOOST_AUTO_TEST_CASE(a_goal_inside_an_obstacle) {
  const auto c = conflict_of("G[0,9] z >= 0 & F[0,9] inside(wall) & G[0,9] outside(wall)");
  BOOST_REQUIRE(c.has_value());
  BOOST_TEST(c->first == 1u);
  BOOST_TEST(c->second == 2u);
}

BOOST_AUTO_TEST_CASE(windows_must_cover_every_witness) {
  // The avoidance ends before the goal's window does: the goal may come after it.
  BOOST_TEST(!conflict_of("F[0,9] inside(wall) & G[0,5] outside(wall)").has_value());
  // A G goal needs one common step only.
  BOOST_TEST(conflict_of("G[5,9] inside(wall) & G[0,5] outside(wall)").has_value());
  BOOST_TEST(!conflict_of("G[6,9] inside(wall) & G[0,5] outside(wall)").has_value());
}

BOOST_AUTO_TEST_CASE(limits_and_touching_faces) {
  BOOST_TEST(conflict_of("F[0,9] z >= 2 & G[0,9] z <= 1.5").has_value());
  // z = 2 meets both with robustness 0: satisfiable, so no conflict.
  BOOST_TEST(!conflict_of("F[0,9] z >= 2 & G[0,9] z <= 2").has_value());
  // Separate places that do not exclude each other.
  BOOST_TEST(!conflict_of("F[0,9] inside(goal) & G[0,9] outside(wall)").has_value());
}

BOOST_AUTO_TEST_CASE(unsure_is_no_conflict) {
  // A predicate that reads two components is not decided here.
  BOOST_TEST(!conflict_of("F[0,9] x + y >= 30 & G[0,9] x <= 1").has_value());
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_conflict_test
