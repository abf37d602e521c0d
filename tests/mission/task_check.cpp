#include <vernacopter/mission/task_check.hpp>

#include <boost/test/unit_test.hpp>

#include <string>

#include "../plan/small_hunt.hpp"

namespace mission_task_check_test {

namespace vp = vernacopter::mission;
using vernacopter::stl::box;

namespace {

using vernacopter::test::small_hunt::scene;
using vernacopter::test::small_hunt::through;

bool mentions(const vp::task_report& r, const std::string& what) {
  for (const auto& s : r.problems)
    if (s.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(task_check)

BOOST_AUTO_TEST_CASE(key_then_door_then_chest_succeeds) {
  // Around the pillar's south end to the key, back north through the door to the chest.
  auto p = through({{0, 0}, {1, -1.5}, {3, -1.5}, {3.5, 0.5}, {2.5, 1.8}, {0.5, 2.2}, {0.5, 4.5}});
  auto r = vp::check_tasks(p, scene);
  BOOST_TEST_INFO(r.text());
  BOOST_TEST(r.goal_reaching);
  BOOST_TEST(r.collision_free);
  BOOST_TEST(r.success());
  BOOST_TEST(r.problems.empty());
  BOOST_TEST(r.text() == "goal-reaching: yes\ncollision-free: yes\n");
}

BOOST_AUTO_TEST_CASE(door_before_key_fails_goal_reaching) {
  auto p = through(
      {{0, 0}, {0.5, 2.2}, {1, -1.5}, {3, -1.5}, {3.5, 0.5}, {2.5, 1.8}, {0.5, 2.2}, {0.5, 4.5}});
  auto r = vp::check_tasks(p, scene);
  BOOST_TEST(!r.goal_reaching);
  BOOST_TEST(r.collision_free);
  BOOST_TEST(mentions(r, "door 'door' is entered before the key"));
}

BOOST_AUTO_TEST_CASE(goal_only_before_key_or_without_it_fails) {
  // Chest first (through the door), then the key: the door is entered before the key too.
  auto p = through({{0, 0}, {0.5, 2.2}, {0.5, 4.5}, {0.5, 2.2}, {1, -1.5}, {3, -1.5}, {3.5, 0.5}});
  auto r = vp::check_tasks(p, scene);
  BOOST_TEST(!r.goal_reaching);
  BOOST_TEST(mentions(r, "goal 'chest' is reached only before the key"));
  // Never the key.
  r = vp::check_tasks(through({{0, 0}, {0.5, 2.2}, {0.5, 4.5}}), scene);
  BOOST_TEST(!r.goal_reaching);
  BOOST_TEST(mentions(r, "key 'key' is never reached"));
  // Key but no chest.
  r = vp::check_tasks(through({{0, 0}, {1, -1.5}, {3, -1.5}, {3.5, 0.5}}), scene);
  BOOST_TEST(!r.goal_reaching);
  BOOST_TEST(mentions(r, "goal 'chest' is never reached"));
  BOOST_TEST(r.collision_free);
}

BOOST_AUTO_TEST_CASE(corner_cut_between_samples_is_a_collision) {
  // (1, 1.8) and (2.2, 1.2) are both outside the pillar [1.5, 2] x [-1, 1.5]; the segment
  // between them passes (1.6, 1.5)..(2, 1.3), inside it.
  vp::path p = through({{1, 1.8}, {2.2, 1.2}});
  for (const auto& w : p) BOOST_TEST(!scene[4].box.contains(w.p[0], w.p[1], w.p[2]));
  auto r = vp::check_tasks(p, scene);
  BOOST_TEST(!r.collision_free);
  BOOST_TEST(mentions(r, "obstacle 'pillar' is entered: passes through between steps 0 and 1"));
  // The same two samples with a detour around the corner are fine.
  r = vp::check_tasks(through({{1, 1.8}, {2.2, 1.8}, {2.2, 1.2}}), scene);
  BOOST_TEST(r.collision_free);
}

BOOST_AUTO_TEST_CASE(touching_an_obstacle_face_is_a_collision) {
  auto r = vp::check_tasks(through({{1, 0}, {1.5, 0}, {1, 0}}), scene);
  BOOST_TEST(!r.collision_free);
  BOOST_TEST(mentions(r, "obstacle 'pillar' is entered: inside at 0.7 s (step 1)"));
}

BOOST_AUTO_TEST_CASE(leaving_the_bounds_fails) {
  vp::path p = through({{0, 0}, {0, -1.9}});
  p.push_back({1.4, {0, -2.1, 0.5}});
  p.push_back({2.1, {0, 0, 0.5}});
  auto r = vp::check_tasks(p, scene);
  BOOST_TEST(!r.collision_free);
  BOOST_TEST(mentions(r, "the path leaves bounds 'room': step 2 at 1.4 s is at (0, -2.1, 0.5)"));
  // Above the room's ceiling also counts.
  r = vp::check_tasks({{0, {0, 0, 0.5}}, {1, {0, 0, 2.01}}}, scene);
  BOOST_TEST(!r.collision_free);
}

BOOST_AUTO_TEST_CASE(scene_without_keys_needs_goals_only) {
  std::vector<vp::object> s{{"goal", vp::role::goal, {1, 2, 1, 2, 0, 1}},
                            {"gate", vp::role::door, {0, 0.5, 0, 0.5, 0, 1}}};
  auto r = vp::check_tasks(through({{0.2, 0.2}, {1.5, 1.5}}), s);
  BOOST_TEST(r.goal_reaching);  // a door without a key is always open
  BOOST_TEST(r.collision_free);
  r = vp::check_tasks(through({{0.2, 0.2}, {0.5, 2}}), s);
  BOOST_TEST(!r.goal_reaching);
  BOOST_TEST(vp::check_tasks(through({{0, 0}}), std::vector<vp::object>{}).success());
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace mission_task_check_test
