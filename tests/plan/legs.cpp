#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/legs.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/stl/parse.hpp>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../encode/cbc.hpp"

namespace plan_legs_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

namespace {

// A hall of our own, small enough for quick tests: a wall across it with a door at its north
// end, a key and goal a on the start's side, goals b and c beyond the wall.
const char* hall_json = R"({
  "name": "hall", "start": [0.5, 0.5, 1.0], "horizon_s": 20.0, "dt": 0.5,
  "max_speed": 1.0, "max_acceleration": 4.0, "workspace": [0, 10, 0, 6, 0, 3],
  "objects": [
    {"name": "key",  "role": "key",      "box": [1.0, 2.0, 2.5, 3.5, 0.5, 1.5]},
    {"name": "a",    "role": "goal",     "box": [2.0, 3.0, 4.5, 5.5, 0.5, 1.5]},
    {"name": "b",    "role": "goal",     "box": [6.0, 7.0, 4.5, 5.5, 0.5, 1.5]},
    {"name": "c",    "role": "goal",     "box": [8.0, 9.0, 0.5, 1.5, 0.5, 1.5]},
    {"name": "door", "role": "door",     "box": [4.0, 4.5, 3.5, 6.0, 0.0, 3.0]},
    {"name": "wall", "role": "obstacle", "box": [4.0, 4.5, 0.0, 3.5, 0.0, 3.0]},
    {"name": "pole", "role": "obstacle", "box": [7.0, 7.5, 2.5, 3.0, 0.0, 3.0]}
  ]})";

const vp::scenario& hall() {
  static const vp::scenario s = vp::parse_scenario(hall_json);
  return s;
}

const std::string avoid = " & G[0s,20s] outside(wall) & G[0s,20s] outside(pole)";

stl::formula spec(const std::string& text) {
  return stl::parse(text + avoid, hall().scene(), {.seconds = false, .dt = hall().dt});
}

vp::options first_plan() {
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 60;
  return o;
}

/// A plan, judged by the robustness evaluator on its states, not by the planner's word.
void satisfied(const std::string& text) {
  const auto f = spec(text);
  const auto r = vp::solve(hall(), f, first_plan());
  BOOST_TEST_INFO(text << ": " << r.message);
  BOOST_REQUIRE(r.status == vp::status::satisfied);
  BOOST_TEST(stl::robustness(f, r.states) >= 0.0);
  // Segment safety: consecutive samples share a side of every avoided box.
  auto split = vp::split_lazy(f);
  BOOST_TEST(vp::enforce_violations(split, r.states, 0.0, true, 0) == 0);
}

/// No plan, with the culprit named; cbc on the very model agrees there is none.
void infeasible(const std::string& text, const std::string& culprit) {
  const auto f = spec(text);
  vp::options o = first_plan();
  o.diagnosis_time_limit = 30;
  const auto r = vp::solve(hall(), f, o);
  BOOST_TEST_INFO(text << ": " << r.message);
  BOOST_REQUIRE(r.status == vp::status::infeasible);
  BOOST_REQUIRE(r.diagnosis.has_value());
  BOOST_TEST(r.diagnosis->text.find(culprit) != std::string::npos);
  namespace oracle = vernacopter::encode::testing;
  if (oracle::have_cbc()) {
    vp::options o0 = o;
    o0.margin = o0.cushion = o0.bound_margin = 0;
    BOOST_TEST(oracle::run_cbc(vp::build_problem(hall(), f, o0).model).infeasible);
  }
}

/// legs_first_plan on its own in `s` (60 s), its counts into `stats`.
std::optional<vp::detail::lazy_outcome> legs_alone(const vp::scenario& s, const stl::formula& f,
                                                   vp::solver_stats& stats) {
  const vp::options o = first_plan();
  vernacopter::milp::options mo;
  const vp::detail::lazy_context c{s, o, mo, [] { return 60.0; }, [] { return 0.0; }, stats};
  return vp::detail::legs_first_plan(c, f);
}

/// A plan of f by the evaluator, and safe on the segments.
void plan_of(const stl::formula& f, const Eigen::MatrixXd& states) {
  BOOST_TEST(stl::robustness(f, states) >= 0.0);
  auto split = vp::split_lazy(f);
  BOOST_TEST(vp::enforce_violations(split, states, 0.0, true, 0) == 0);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(legs)

BOOST_AUTO_TEST_CASE(ordered_visits_as_untils) {
  // "a, then b, then c", each "not the next before the previous" over the whole horizon.
  satisfied(
      "(!inside(b) U[0s,20s] inside(a)) & (!inside(c) U[0s,20s] inside(b)) & F[0s,20s] inside(a)"
      " & F[0s,20s] inside(b) & F[0s,20s] inside(c)");
}

BOOST_AUTO_TEST_CASE(ordered_visits_with_deadlines) {
  satisfied("(!inside(b) U[0s,8s] inside(a)) & F[0s,8s] inside(a) & F[0s,16s] inside(b)");
}

BOOST_AUTO_TEST_CASE(key_before_door_and_goal) {
  // The headline shape of issue 13: the door and the goal both kept until the key.
  satisfied(
      "(!inside(door) U[0s,20s] inside(key)) & (!inside(b) U[0s,20s] inside(key)) & "
      "F[0s,20s] inside(key) & F[0s,20s] inside(b)");
}

BOOST_AUTO_TEST_CASE(dwell_and_hover_at_the_end) {
  satisfied("F[0s,15s] G[0s,3s] inside(a)");
  satisfied("G[20s,20s] inside(c)");
  satisfied("G[17s,20s] inside(b)");
}

BOOST_AUTO_TEST_CASE(choices) {
  satisfied("(F[0s,20s] inside(a) | F[0s,20s] inside(c)) & F[0s,20s] inside(b)");
  satisfied("F[0s,20s] inside(c) & F[0s,20s] inside(a)");  // any order
  satisfied("F[0s,20s] inside(a) | F[0s,20s] inside(b)");  // no until: a choice fixed
}

BOOST_AUTO_TEST_CASE(a_goal_said_twice) {
  // The key within 8 s and the key some time (a transcript's shape): the second is implied.
  satisfied("F[0s,8s] inside(key) & F[8s,20s] inside(b) & F[0s,20s] inside(key)");
}

BOOST_AUTO_TEST_CASE(altitude_band_and_position_limit) {
  satisfied(
      "G[0s,3s] z <= 1.2 & G[0s,20s] (z >= 0.3 & z <= 2) & G[0s,5s] x <= 2 & "
      "F[0s,20s] inside(b)");
}

BOOST_AUTO_TEST_CASE(nested_eventually) {
  satisfied("F[0s,10s] (inside(a) & F[0s,8s] inside(b))");
}

BOOST_AUTO_TEST_CASE(deadline_too_short) {
  infeasible("F[0s,1s] inside(c)", "F[0,2]");
}

BOOST_AUTO_TEST_CASE(goal_inside_an_obstacle) {
  infeasible("F[0s,20s] inside(wall)", "inside(wall)");
}

BOOST_AUTO_TEST_CASE(legs_plan_meets_every_goal_and_guard) {
  // legs_first_plan on its own: a path of the dynamics from the start that satisfies the
  // goals-and-guards spec (the evaluator's verdict), each goal in its window.
  const auto f = spec("F[0s,10s] inside(a) & F[0s,20s] inside(c) & G[0s,20s] z >= 0.3");
  vp::solver_stats stats;
  const auto out = legs_alone(hall(), f, stats);
  BOOST_REQUIRE(out.has_value());
  BOOST_REQUIRE(out->best_states.cols() == hall().steps() + 1);
  BOOST_TEST(stl::robustness(f, out->best_states) >= 0.0);
  BOOST_TEST(out->best_states(0, 0) == 0.5);
  for (int k = 0; k < hall().steps(); ++k)  // p+ = p + dt v, |v| <= v_max
    for (int i = 0; i < 3; ++i) {
      BOOST_TEST(std::abs(out->best_states(i, k + 1) - out->best_states(i, k) -
                          hall().dt * out->best_states(3 + i, k)) <= 1e-6);
      BOOST_TEST(std::abs(out->best_states(3 + i, k)) <= hall().max_speed + 1e-6);
    }
  BOOST_TEST(stats.lazy_rounds > 0);
  BOOST_TEST(std::isnan(stats.first_plan_seconds));  // a leg's plan is not the spec's
}

BOOST_AUTO_TEST_CASE(a_goal_the_waypoints_made_late_is_flown_to_without_them) {
  // The paper's treasure hunt (GPT-4o's spec): the key within 30 steps, which the fastest
  // path meets at step 29. Its two waypoints are each reached a step after the grid's time,
  // and from the second the key cannot be reached by step 30; the leg straight from the one
  // before does it (before that fallback: no plan from legs).
  namespace fs = std::filesystem;
  const vp::scenario s =
      vp::load_scenario(fs::path(VERNACOPTER_SHARE_DIR) / "scenarios" / "treasure_hunt.json");
  std::ifstream in(fs::path(VERNACOPTER_TEST_DATA_DIR) / "specs" / "treasure_hunt_gpt4o.txt");
  std::stringstream text;
  text << in.rdbuf();
  const stl::formula f = stl::parse(text.str(), s.scene());
  vp::solver_stats stats;
  const auto out = legs_alone(s, f, stats);
  BOOST_REQUIRE(out.has_value());
  plan_of(f, out->best_states);
}

BOOST_AUTO_TEST_CASE(a_guard_that_ends_before_the_next_goal_is_waited_out) {
  // The door kept shut until 4 s, the key within 4 s (met at about 3 s, just before the door's
  // end), b beyond the wall after 4 s: from the key the door still holds for a step or two,
  // and with it the wall closes the whole hall, so the way to b is planned through the door
  // and the legs wait for it (before: no way, no plan from legs; treasure_hunt/corpus11).
  const auto f = spec("F[0s,4s] inside(key) & F[4s,20s] inside(b) & G[0s,4s] outside(door)");
  vp::solver_stats stats;
  const auto out = legs_alone(hall(), f, stats);
  BOOST_REQUIRE(out.has_value());
  plan_of(f, out->best_states);
}

BOOST_AUTO_TEST_CASE(a_stalled_round_hands_over_and_resumes_where_it_stopped) {
  // A first-plan route's lazy search (the strengthened until; c lies beyond the wall, so the
  // first round's path crosses it and a second round follows) with a stall limit of 0 s: the
  // first round is never cut, the second is at once, and the search stops with its place in
  // the resume slot, no plan and no verdict of infeasibility. Resumed, uncapped, it goes on
  // from there to a plan that the evaluator accepts, in as many rounds as a search never cut
  // plus the one cut.
  const auto strong = vp::strengthen_untils(spec("(!inside(b) U[0s,20s] inside(c))"));
  BOOST_REQUIRE(strong.has_value());
  vp::options o = first_plan();
  o.tuning.stall_seconds = 0;
  o.tuning.stall_rounds = 0;
  vernacopter::milp::options mo;
  vp::solver_stats stats, plain_stats;
  vp::detail::lazy_resume held;
  // A clock that moves a second per reading: every round "takes" time.
  vp::detail::lazy_context c{
      hall(), o, mo, [] { return 60.0; }, [t = 0.0]() mutable { return t += 1.0; }, stats};
  c.resume = &held;
  const auto split = vp::split_lazy(*strong);
  const auto cut = vp::detail::lazy_search(c, split, nullptr, true);
  BOOST_REQUIRE(held.pending);
  BOOST_TEST(!held.capped);  // the next call is not cut
  BOOST_TEST(cut.best_states.cols() == 0);
  BOOST_REQUIRE(cut.terminal.has_value());
  BOOST_TEST((cut.terminal->status == vernacopter::milp::status::limit));
  const auto resumed = vp::detail::lazy_search(c, split, nullptr, true);
  BOOST_TEST(!held.pending);
  BOOST_REQUIRE(resumed.best_states.cols() == hall().steps() + 1);
  BOOST_TEST(stl::robustness(*strong, resumed.best_states) >= 0.0);
  const vp::detail::lazy_context plain{hall(),     o, mo, [] { return 60.0; }, [] { return 0.0; },
                                       plain_stats};
  const auto whole = vp::detail::lazy_search(plain, split, nullptr, true);
  BOOST_REQUIRE(whole.best_states.cols() == hall().steps() + 1);
  BOOST_TEST(stats.lazy_rounds == plain_stats.lazy_rounds + 1);
}

BOOST_AUTO_TEST_CASE(default_run_keeps_the_plan_it_returns) {
  // The default run (improving, stopping once the plan stops improving) returns a plan at
  // least as cheap as the first one and still satisfied.
  const auto f = spec("(!inside(b) U[0s,20s] inside(a)) & F[0s,20s] inside(b)");
  vp::options o;
  o.time_limit = 8;  // the improving rounds and the full model's search stop by then at most
  o.polish = false;
  const auto first = vp::solve(hall(), f, first_plan());
  const auto r = vp::solve(hall(), f, o);
  BOOST_REQUIRE(first.status == vp::status::satisfied);
  BOOST_REQUIRE(r.status == vp::status::satisfied);
  BOOST_TEST(stl::robustness(f, r.states) >= 0.0);
  BOOST_TEST(r.stats.last_improvement_seconds >= r.stats.first_plan_seconds);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_legs_test
