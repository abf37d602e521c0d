// translate/feasibility.hpp: a goal too far for its deadline (distances computed by hand) and
// a goal walled off (a flood fill that must prove a closed wall and never deny a gap).
#include <boost/test/unit_test.hpp>

#include <string>
#include <vernacopter/translate/feasibility.hpp>
#include <vernacopter/translate/translate.hpp>

#include "set.hpp"

namespace translate_feasibility_test {

namespace tr = vernacopter::translate;
namespace mission = vernacopter::mission;
namespace stl = vernacopter::stl;
using translate_set::scenes;

namespace {

/// 10 m × 10 m × 3 m, the start at (2, 5, 1), 1 m/s, dt 1 s, 60 s; a goal at x 8 to 9.
mission::scenario walled(const std::vector<stl::box>& walls) {
  mission::scenario s;
  s.name = "walled";
  s.workspace = {0, 10, 0, 10, 0, 3};
  s.start = {2, 5, 1};
  s.max_speed = 1;
  s.max_acceleration = 1;
  s.dt = 1;
  s.horizon_seconds = 60;
  s.objects.push_back({"goal", mission::role::goal, {8, 9, 4, 6, 0, 2}});
  for (std::size_t i = 0; i < walls.size(); ++i)
    s.objects.push_back({"wall_" + std::to_string(i), mission::role::obstacle, walls[i]});
  return s;
}

/// The goal (object 0) by `deadline` (none: the end), every wall avoided the whole flight.
tr::task avoid_walls(const mission::scenario& s, std::optional<double> deadline = {}) {
  tr::task t;
  tr::goal g;
  g.places = {0};
  g.window.hi = deadline;
  t.goals.push_back(g);
  for (std::size_t i = 1; i < s.objects.size(); ++i) {
    tr::avoidance a;
    a.object = i;
    t.avoid.push_back(a);
  }
  return t;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(translate_feasibility)

// reach_avoid: the start (-3.5, -3.5, 0.5), the goal [4, 5]³ read shrunk by 0.1 m: 7.6 m
// along x (and y); 0.5 m/s, dt 0.7 s: k steps carry the drone k · 0.35 m along an axis.
BOOST_AUTO_TEST_CASE(a_goal_too_far_for_its_deadline_by_hand) {
  const auto& s = scenes().at("reach_avoid");
  tr::task t;
  tr::goal g;
  g.places = {0};
  BOOST_TEST_REQUIRE(s.objects[0].name == "goal");
  // 10 s: 14 steps, 4.9 m
  g.window.hi = 10.0;
  t.goals = {g};
  auto why = tr::infeasibility(t, s);
  BOOST_TEST_REQUIRE(why.has_value());
  BOOST_TEST(*why ==
             "'goal' is 7.6 m from the start along x, and at 0.5 m/s the drone flies at "
             "most 4.9 m along an axis by 10 s");
  // 15.3 s: 21 steps, 7.35 m < 7.6 m; 15.5 s: 22 steps, 7.7 m
  t.goals[0].window.hi = 15.3;
  BOOST_TEST(tr::infeasibility(t, s).has_value());
  t.goals[0].window.hi = 15.5;
  BOOST_TEST(!tr::infeasibility(t, s).has_value());
  // within 2 m of the goal: the box grown by 2 m, [2, 7]³, 5.5 m away: 16 steps (5.6 m, by
  // 11.3 s) suffice, 15 (5.25 m, by 10.9 s) do not
  t.goals[0].near = 2;
  t.goals[0].window.hi = 11.3;
  BOOST_TEST(!tr::infeasibility(t, s).has_value());
  t.goals[0].window.hi = 10.9;
  BOOST_TEST(tr::infeasibility(t, s).has_value());
  // a choice is out of reach only when every place is
  t.goals[0] = g;
  t.goals[0].window.hi = 3.0;  // 4 steps, 1.4 m
  t.goals[0].places = {0, 1};  // obstacle1 [-3, -1] × [-0.5, 1.5]: 3.1 m along y (shrunk)
  BOOST_TEST(tr::infeasibility(t, s).has_value());
  t.goals[0].window.hi = 6.4;  // 9 steps, 3.15 m
  BOOST_TEST(!tr::infeasibility(t, s).has_value());
}

BOOST_AUTO_TEST_CASE(a_closed_wall_is_proved_and_a_gap_is_never_denied) {
  // A wall across the room, x 4 to 5: no way round.
  const auto closed = walled({{4, 5, 0, 10, 0, 3}});
  auto why = tr::infeasibility(avoid_walls(closed), closed);
  BOOST_TEST_REQUIRE(why.has_value());
  BOOST_TEST(*why == "'goal' cannot be reached at all keeping clear of 'wall_0'");
  // The same wall in two pieces, a gap from y 5 to 5.25 (0.05 m once both are grown by the
  // tolerance), far narrower than a cube at every budget tried: the gap stays open.
  const auto gap = walled({{4, 5, 0, 5, 0, 3}, {4, 5, 5.25, 10, 0, 3}});
  for (long cells : {8L, 100L, 1000L, 50000L})
    BOOST_TEST(!tr::infeasibility(avoid_walls(gap), gap, 0.1, cells).has_value(), cells);
  // Two pieces that overlap once grown (a gap of 0.15 m, closed by 2 × 0.1 m): blocked at
  // every budget, though no one piece covers the cubes at the joint.
  const auto shut = walled({{4, 5, 0, 5, 0, 3}, {4, 5, 5.15, 10, 0, 3}});
  for (long cells : {1000L, 50000L})
    BOOST_TEST(tr::infeasibility(avoid_walls(shut), shut, 0.1, cells).has_value(), cells);
  // The workspace's top is open above a wall 2.5 m high: no claim.
  const auto low = walled({{4, 5, 0, 10, 0, 2.5}});
  BOOST_TEST(!tr::infeasibility(avoid_walls(low), low).has_value());
  // ... unless a limit keeps the drone below it.
  tr::task t = avoid_walls(low);
  tr::limit l;
  l.value = 2.5;
  t.limits.push_back(l);
  BOOST_TEST(tr::infeasibility(t, low).has_value());
  // Kept clear only for the first 10 s: the goal, due at the end, is open after it.
  t = avoid_walls(closed);
  t.avoid[0].window.hi = 10.0;
  BOOST_TEST(!tr::infeasibility(t, closed).has_value());
}

// The gap at the far end: y 9.6 to 10 once the wall is grown by the tolerance. Straight, the
// goal (shrunk: x from 8.1, y 4.1 to 5.9) is 6.1 m away along x; any way round climbs from
// y 5 to 9.6 and back down to 5.9, 8.3 m along y at least, and (2, 5) -> (3.9, 9.6) ->
// (5.1, 9.6) -> (8.1, 5.9) is 4.6 + 1.2 + 3.7 = 9.5 m in Chebyshev length.
BOOST_AUTO_TEST_CASE(a_way_round_too_long_for_the_deadline) {
  const auto s = walled({{4, 5, 0, 9.5, 0, 3}});
  // 7 s: straight it would do (7 m >= 6.1 m), round the wall it cannot (8.3 m).
  auto why = tr::infeasibility(avoid_walls(s, 7.0), s);
  BOOST_TEST_REQUIRE(why.has_value());
  BOOST_TEST(why->find("'goal' is at least ") == 0u, *why);
  BOOST_TEST(why->find("m away by any way keeping clear of 'wall_0'") != std::string::npos);
  // The way of 9.5 m fits in 10 s: never denied.
  BOOST_TEST(!tr::infeasibility(avoid_walls(s, 10.0), s).has_value());
}

// Through the translator: the spec is kept and the reason said before it.
BOOST_AUTO_TEST_CASE(the_translation_keeps_the_spec_and_says_why) {
  const auto& ra = scenes().at("reach_avoid");
  const tr::translation t = tr::translate("Reach the goal in 10 seconds.", ra);
  BOOST_TEST_REQUIRE(!t.refused);
  BOOST_TEST(t.spec.has_value());
  BOOST_TEST_REQUIRE(t.infeasible.has_value());
  BOOST_TEST(t.text.find("This cannot be flown as asked: 'goal' is 7.6 m from the start") !=
             std::string::npos);
  BOOST_TEST(t.text.find("This cannot") < t.text.find('<'));
  BOOST_TEST(!tr::translate("Reach the goal.", ra).infeasible.has_value());
  const auto& th = scenes().at("treasure_hunt");
  const tr::translation d = tr::translate(
      "get to the chest staying in the room, keep off all the walls and dont go through the door",
      th);
  BOOST_TEST_REQUIRE(!d.refused, d.reason);
  BOOST_TEST_REQUIRE(d.infeasible.has_value());
  BOOST_TEST(d.infeasible->find("'chest' cannot be reached at all") == 0u, *d.infeasible);
  // the door allowed: the way exists
  BOOST_TEST(!tr::translate("get to the chest staying in the room, keep off all the walls", th)
                  .infeasible.has_value());
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace translate_feasibility_test
