// The flight pictures (viz/flight_svg.hpp, viz/flight_html.hpp) on a small hand-made scene and a
// waypoint path (no planner): the documents are complete, carry the flight, and escape what
// could break out of their markup. The real-browser check is browser_check.py.
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/viz/flight_html.hpp>
#include <vernacopter/viz/flight_svg.hpp>

#include <boost/test/unit_test.hpp>
#include <string>

namespace viz_flight_html_test {

namespace vp = vernacopter::plan;
namespace sim = vernacopter::sim;
namespace viz = vernacopter::viz;

namespace {

vp::scenario room() {
  vp::scenario s;
  s.name = "room";
  s.title = "A room </script><b>&";
  s.start = {0, 0, 1};
  s.horizon_seconds = 8;
  s.dt = 1;
  s.max_speed = 0.5;
  s.max_acceleration = 2;
  s.workspace = {-1, 3, -1, 3, 0, 2};
  s.objects = {{"goal", vp::role::goal, {1.5, 2.5, 1.5, 2.5, 0.5, 1.5}},
               {"post", vp::role::obstacle, {0.8, 1.2, -1, 0.2, 0, 2}},
               {"walls", vp::role::bounds, {-1, 3, -1, 3, 0, 2}}};
  return s;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(flight_pictures)

BOOST_AUTO_TEST_CASE(svg_and_html_carry_the_flight) {
  const vp::scenario s = room();
  const vp::path p{{0, {0, 0, 1}}, {4, {0, 2, 1}}, {8, {2, 2, 1}}};
  const sim::flight f = sim::simulate(s, p, nullptr);
  BOOST_TEST(f.flown_tasks.goal_reaching);
  BOOST_TEST(f.flown_tasks.collision_free);

  const std::string svg = viz::render_flight_svg(s, f);
  BOOST_TEST(svg.rfind("<?xml", 0) == 0u);
  BOOST_TEST(count(svg, "<?xml") == 1u);  // the nested scene lost its declaration
  BOOST_TEST(count(svg, "<svg") == 2u);
  BOOST_TEST(count(svg, "</svg>") == 2u);
  BOOST_TEST(svg.find("tracking error: max") != std::string::npos);
  BOOST_TEST(svg.find("box tolerance 10 cm") != std::string::npos);
  BOOST_TEST(svg.find("</script><b>") == std::string::npos);  // the title is escaped

  const std::string html = viz::render_flight_html(s, f);
  BOOST_TEST(html.rfind("<!DOCTYPE html>", 0) == 0u);
  // Self-contained: no external resource of any kind.
  for (const char* ext : {"src=", "href=", "http://", "https://", "@import", "url("})
    BOOST_TEST(html.find(ext) == std::string::npos, ext);
  // Exactly two scripts (data and viewer): the title cannot close one early.
  BOOST_TEST(count(html, "<script>") == 2u);
  BOOST_TEST(count(html, "</script>") == 2u);
  BOOST_TEST(html.find("\\u003c/script\\u003e") != std::string::npos);
  // 30 frames per second over the flight, the objects with their roles, the plan.
  const auto frames = static_cast<std::size_t>(f.sim_seconds * 30) + 1;
  const auto t0 = html.find("\"t\":["), t1 = html.find(']', t0);
  BOOST_TEST(count(html.substr(t0, t1 - t0), ",") + 1 == frames);
  BOOST_TEST(html.find("{\"name\":\"post\",\"role\":\"obstacle\",\"box\":[0.8,1.2,-1,0.2,0,2]}") !=
             std::string::npos);
  BOOST_TEST(html.find("\"plan\":[[0,0,1],[0,2,1],[2,2,1]]") != std::string::npos);
  BOOST_TEST(html.find("goal-reaching, collision-free") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_flown_path_is_judged_on_its_own) {
  // A path through the post: the plan collides already, so the flight breaks no promise by it;
  // a path past the post with a gust into it: the flight does.
  const vp::scenario s = room();
  const vp::path through{{0, {0, -0.5, 1}}, {6, {2, -0.5, 1}}};
  const sim::flight f = sim::simulate(s, through, nullptr);
  BOOST_TEST(!f.planned_tasks.collision_free);
  BOOST_TEST(!f.flown_tasks.collision_free);
  for (const auto& b : f.broken) BOOST_TEST(b.what.find("post") == std::string::npos);
  const vp::path past{{0, {0, 0.5, 1}}, {6, {2, 0.5, 1}}};
  sim::options o;
  o.disturb.gusts.push_back({1.5, 3, {0, -40, 0}});
  const sim::flight g = sim::simulate(s, past, nullptr, o);
  BOOST_TEST(g.planned_tasks.collision_free);
  BOOST_TEST(!g.flown_tasks.collision_free);
  BOOST_TEST_REQUIRE(!g.broken.empty());
  BOOST_TEST(g.broken.front().what.find("obstacle 'post' is entered at") != std::string::npos);
  BOOST_TEST(s.objects[1].box.contains(g.broken.front().where[0], g.broken.front().where[1],
                                       g.broken.front().where[2]));
  BOOST_TEST(viz::render_flight_html(s, g).find("1 broken promise(s)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(door_before_key_is_a_broken_promise) {
  // Key east of the start, a door beside the way there, the goal behind the door: the plan
  // passes the door 0.35 m away, fetches the key, then goes through the door to the goal. A gust
  // on the way out pushes the drone into the door before it has the key.
  vp::scenario s = room();
  s.objects = {{"key", vp::role::key, {1.8, 2.2, -0.2, 0.2, 0.8, 1.2}},
               {"door", vp::role::door, {0.8, 1.2, 0.35, 0.6, 0, 2}},
               {"goal", vp::role::goal, {0.8, 1.2, 1.5, 1.9, 0.8, 1.2}}};
  const vp::path p{{0, {0, 0, 1}}, {5, {2, 0, 1}}, {8, {1, 0, 1}}, {12, {1, 1.7, 1}}};
  const sim::flight calm = sim::simulate(s, p, nullptr);
  BOOST_TEST(calm.planned_tasks.goal_reaching);
  BOOST_TEST(calm.flown_tasks.goal_reaching);
  BOOST_TEST(calm.kept_promises());
  sim::options o;
  o.observer_seconds = 0;  // the DSL loop alone: the default observer holds the drone off the door
  o.disturb.gusts.push_back({1, 3, {0, 40, 0}});
  const sim::flight g = sim::simulate(s, p, nullptr, o);
  BOOST_TEST(!g.flown_tasks.goal_reaching);
  bool order = false;
  for (const auto& b : g.broken) {
    BOOST_TEST_MESSAGE(b.what << " | t " << b.t);
    if (b.what.find("door 'door' is entered before the key") != std::string::npos) {
      order = true;
      BOOST_TEST(b.t > 1.0);
      BOOST_TEST(b.t < 4.0);
      BOOST_TEST(s.objects[1].box.contains(b.where[0], b.where[1], b.where[2]));
    }
  }
  BOOST_TEST(order);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace viz_flight_html_test
