// mission/sample_check.hpp: the original VernaCopter's success check at the samples, against
// hand-placed paths whose verdict is known: the cases it shares with task_check.hpp, and the
// cases where it differs (a corner cut between samples, leaving the room, a key never reached,
// the chest before the key), each checked against task_check too.
#include <vernacopter/mission/sample_check.hpp>
#include <vernacopter/mission/task_check.hpp>

#include <boost/test/unit_test.hpp>

#include "../plan/small_hunt.hpp"

namespace mission_sample_check_test {

namespace vp = vernacopter::mission;

namespace {

using vernacopter::test::small_hunt::scene;
using vernacopter::test::small_hunt::through;

}  // namespace

BOOST_AUTO_TEST_SUITE(sample_check)

BOOST_AUTO_TEST_CASE(key_then_door_then_chest_passes_both_checks) {
  const auto p = through({{2.5, -1.5}, {3.5, 0.5}, {2.5, 1.8}, {0.5, 2.2}, {0.5, 4.5}});
  const auto o = vp::check_samples(p, scene);
  BOOST_TEST(o.goal_reaching);
  BOOST_TEST(o.collision_free);
  BOOST_TEST(vp::check_tasks(p, scene).success());
}

BOOST_AUTO_TEST_CASE(a_sample_in_an_obstacle_fails_both) {
  const auto p = through({{0, 0}, {1.75, 0}, {3.5, 0.5}, {0.5, 2.2}, {0.5, 4.5}});
  BOOST_TEST(!vp::check_samples(p, scene).collision_free);
  BOOST_TEST(!vp::check_tasks(p, scene).collision_free);
}

BOOST_AUTO_TEST_CASE(a_segment_through_the_pillar_between_samples_passes_here_only) {
  // (1, 0) and (2.5, 0) are both outside the pillar [1.5, 2] × [−1, 1.5]; the segment is not.
  const auto p = through({{1, 0}, {2.5, 0}, {3.5, 0.5}, {2.5, 1.8}, {0.5, 2.2}, {0.5, 4.5}});
  BOOST_TEST(vp::check_samples(p, scene).collision_free);
  BOOST_TEST(!vp::check_tasks(p, scene).collision_free);
}

BOOST_AUTO_TEST_CASE(leaving_the_room_is_not_checked_by_the_original) {
  const auto p = through({{3.5, 0.5}, {4.5, 3}, {6, 3}, {0.5, 2.2}, {0.5, 4.5}});
  BOOST_TEST(vp::check_samples(p, scene).success());
  BOOST_TEST(!vp::check_tasks(p, scene).collision_free);
}

BOOST_AUTO_TEST_CASE(the_door_before_the_key_fails_both) {
  const auto p = through({{0.5, 2.2}, {3.5, 0.5}, {0.5, 2.2}, {0.5, 4.5}});
  BOOST_TEST(!vp::check_samples(p, scene).goal_reaching);
  BOOST_TEST(!vp::check_tasks(p, scene).goal_reaching);
}

BOOST_AUTO_TEST_CASE(a_key_never_reached_or_the_chest_first_pass_here_only) {
  // Door and chest without the key: the original compared the door's time with the key's
  // only when both were entered.
  const auto nokey = through({{0.5, 0}, {0.5, 2.2}, {0.5, 4.5}});
  BOOST_TEST(vp::check_samples(nokey, scene).success());
  BOOST_TEST(!vp::check_tasks(nokey, scene).goal_reaching);
  // The chest at a sample before the key (the door after the key).
  const auto chest_first =
      through({{-1.5, 3}, {0.5, 4.5}, {-1.5, 3}, {-1.5, -1.5}, {3.5, -1.5}, {3.5, 0.5}});
  BOOST_TEST(vp::check_samples(chest_first, scene).success());
  BOOST_TEST(!vp::check_tasks(chest_first, scene).goal_reaching);
}

BOOST_AUTO_TEST_CASE(closed_boxes_without_tolerance) {
  // On the chest's face reaches it; on the pillar's face is a collision.
  const auto p = through({{3.5, 0.5}, {0.5, 2.2}, {1, 4}, {1.5, 1.5}});
  const auto o = vp::check_samples(p, scene);
  BOOST_TEST(o.goal_reaching);
  BOOST_TEST(!o.collision_free);
}

BOOST_AUTO_TEST_CASE(an_empty_path_reaches_nothing) {
  const auto o = vp::check_samples(vp::path{}, scene);
  BOOST_TEST(!o.goal_reaching);
  BOOST_TEST(o.collision_free);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace mission_sample_check_test
