#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/mission/task_check.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/stl/parse.hpp>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../encode/cbc.hpp"

namespace plan_planner_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;
namespace fs = std::filesystem;

namespace {

vp::scenario paper(const std::string& name) {
  return vp::load_scenario(fs::path(VERNACOPTER_SHARE_DIR) / "scenarios" / (name + ".json"));
}

stl::formula spec_file(const vp::scenario& s, const std::string& file) {
  std::ifstream in(fs::path(VERNACOPTER_TEST_DATA_DIR) / "specs" / file);
  std::stringstream text;
  text << in.rdbuf();
  BOOST_REQUIRE(!text.str().empty());
  return stl::parse(text.str(), s.scene());
}

/// Everything a returned plan must satisfy, checked independently of the planner.
void check_plan(const vp::scenario& s, const stl::formula& f, const vp::result& r) {
  BOOST_REQUIRE(r.has_plan());
  const int N = s.steps();
  BOOST_REQUIRE(r.states.rows() == 6);
  BOOST_REQUIRE(r.states.cols() == N + 1);
  BOOST_REQUIRE(r.accelerations.cols() == N);
  // The robustness the planner reports is the evaluator's, and it is not negative.
  const double rho = stl::robustness(f, r.states);
  BOOST_TEST(rho == r.robustness);
  BOOST_TEST(rho >= 0.0);
  // Start state, dynamics (p+ = p + dt v, v+ = v + dt a) and limits.
  for (int i = 0; i < 3; ++i) {
    BOOST_TEST(r.states(i, 0) == s.start[static_cast<std::size_t>(i)]);
    BOOST_TEST(r.states(3 + i, 0) == s.start_velocity[static_cast<std::size_t>(i)]);
  }
  double worst = 0;
  for (int k = 0; k < N; ++k)
    for (int i = 0; i < 3; ++i) {
      worst = std::max(worst,
                       std::abs(r.states(i, k + 1) - r.states(i, k) - s.dt * r.states(3 + i, k)));
      worst = std::max(worst, std::abs(r.states(3 + i, k + 1) - r.states(3 + i, k) -
                                       s.dt * r.accelerations(i, k)));
      BOOST_TEST(std::abs(r.states(3 + i, k + 1)) <= s.max_speed + 1e-6);
      BOOST_TEST(std::abs(r.accelerations(i, k)) <= s.max_acceleration + 1e-6);
    }
  BOOST_TEST(worst <= 1e-6);
  auto ws = s.workspace;  // the solvers' feasibility tolerance
  ws.xmin -= 1e-6, ws.ymin -= 1e-6, ws.zmin -= 1e-6, ws.xmax += 1e-6, ws.ymax += 1e-6,
      ws.zmax += 1e-6;
  for (int k = 0; k <= N; ++k)
    BOOST_TEST(ws.contains(r.states(0, k), r.states(1, k), r.states(2, k)));
  BOOST_TEST(r.quadratic_cost == r.accelerations.squaredNorm());
  // Segment safety (the default): consecutive samples share a side of every avoided box.
  auto split = vp::split_lazy(f);
  BOOST_TEST(vp::enforce_violations(split, r.states, 0.0, true, 0) == 0);
}

vp::options quick() {
  vp::options o;
  o.first_plan_only = true;
  // Seconds at most in a release build; a loaded sanitizer build once ran past 60 s on the
  // treasure hunt's until spec. A first plan stops at the plan, so the limit costs nothing.
  o.time_limit = 600;
  return o;
}

/// The first plan of a corpus spec in a paper scene: satisfied, and it passes every check.
vp::result plan_corpus_spec(const std::string& scene, const std::string& spec) {
  const auto s = paper(scene);
  const auto f = spec_file(s, spec);
  auto r = vp::solve(s, f, quick());
  BOOST_TEST_INFO(r.message);
  BOOST_REQUIRE(r.status == vp::status::satisfied);
  check_plan(s, f, r);
  const auto t = vp::check_tasks(r.path(), s);
  BOOST_TEST_INFO(t.text());
  BOOST_TEST(t.goal_reaching);
  BOOST_TEST(t.collision_free);
  return r;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(planner)

BOOST_AUTO_TEST_CASE(reach_avoid_gpt4o_spec) {
  const auto r = plan_corpus_spec("reach_avoid", "reach_avoid_gpt4o.txt");
  BOOST_TEST(r.stats.binaries > 0);
  BOOST_TEST(r.stats.binaries < 1728);  // stlpy's one binary per predicate and step
  BOOST_TEST(r.stats.rows > 0);
  BOOST_TEST(r.stats.lazy_rounds >= 1);
}

BOOST_AUTO_TEST_CASE(treasure_hunt_gpt4o_spec) {
  const auto r = plan_corpus_spec("treasure_hunt", "treasure_hunt_gpt4o.txt");
  BOOST_TEST(r.stats.binaries < 4248);
}

BOOST_AUTO_TEST_CASE(treasure_hunt_until_spec) {
  // The door avoided until the key, as an until: the first plan comes from the stronger spec
  // with a lazy G over the until's window, and must satisfy the until itself.
  plan_corpus_spec("treasure_hunt", "treasure_hunt_until.txt");
}

BOOST_AUTO_TEST_CASE(until_keeps_out_of_the_door_until_the_key) {
  // A door wall between the start and the goal, the key on the start's side: the direct way
  // goes through the door, the spec forbids it before the key.
  const auto s = vp::parse_scenario(R"({
    "name": "door", "start": [0, 0, 1], "horizon_s": 14.0, "dt": 0.7,
    "max_speed": 0.5, "max_acceleration": 2.0, "workspace": [-1, 5, -2, 2, 0, 2],
    "objects": [
      {"name": "key", "role": "key", "box": [-0.9, -0.3, 1.2, 1.8, 0.5, 1.5]},
      {"name": "gate", "role": "door", "box": [0.8, 1.2, -2, 2, 0, 2]},
      {"name": "goal", "role": "goal", "box": [3, 4, -0.5, 0.5, 0.5, 1.5]}
    ]})");
  const auto f =
      stl::parse("(outside(gate) U[0,12] inside(key)) & F[0,20] inside(goal)", s.scene());
  const auto r = vp::solve(s, f, quick());
  BOOST_TEST_INFO(r.message);
  BOOST_REQUIRE(r.status == vp::status::satisfied);
  check_plan(s, f, r);
  const auto t = vp::check_tasks(r.path(), s);
  BOOST_TEST_INFO(t.text());
  BOOST_TEST(t.goal_reaching);  // key first, and the door not entered before it
  BOOST_TEST(t.collision_free);
  // Without the until the cheapest plan skips the key: a check that the test can fail.
  const auto g = stl::parse("F[0,20] inside(goal)", s.scene());
  const auto r2 = vp::solve(s, g, quick());
  BOOST_REQUIRE(r2.status == vp::status::satisfied);
  BOOST_TEST(!vp::check_tasks(r2.path(), s).goal_reaching);
}

/// A small scene that solves to optimality in well under a second.
vp::scenario small_scene() {
  return vp::parse_scenario(R"({
    "name": "small", "start": [0, 0, 1], "horizon_s": 7.0, "dt": 0.7,
    "max_speed": 0.5, "max_acceleration": 2.0, "workspace": [-1, 4, -2, 2, 0, 2],
    "objects": [
      {"name": "goal", "role": "goal", "box": [2.5, 3.5, -0.5, 0.5, 0.5, 1.5]},
      {"name": "post", "role": "obstacle", "box": [1.0, 1.5, -0.3, 0.3, 0, 2]}
    ]})");
}

BOOST_AUTO_TEST_CASE(optimum_matches_cbc_on_the_exported_model) {
  namespace et = vernacopter::encode::testing;
  if (!et::have_cbc()) return;
  const auto s = small_scene();
  const auto f = stl::parse("F[0,10] inside(goal) & G[0,10] outside(post)", s.scene());
  vp::options o;
  o.relative_gap = 1e-6;
  o.polish = false;
  // The optimum, not the speed, is under test: a budget a sanitizer build on a busy machine
  // keeps (the first step at the margin takes tuning::margin_share of the limit).
  o.time_limit = 120.0;
  const vp::problem p = vp::build_problem(s, f, o);
  const auto c = et::run_cbc(p.model);
  BOOST_REQUIRE(c.optimal);
  // Both ways to the optimum: the full model, and lazy rounds (a relaxation's optimum that
  // violates nothing is the full optimum).
  for (bool lazy : {false, true}) {
    o.lazy_avoidance = lazy;
    const auto r = vp::solve(s, f, o);
    BOOST_TEST_INFO("lazy " << lazy << ": " << r.message);
    BOOST_REQUIRE(r.status == vp::status::satisfied);
    BOOST_TEST((r.stats.milp_status == vernacopter::milp::status::optimal));
    BOOST_TEST(r.stats.milp_objective == c.objective, boost::test_tools::tolerance(1e-5));
    BOOST_TEST(r.effort == c.objective, boost::test_tools::tolerance(1e-4));
    check_plan(s, f, r);
  }
}

// Issue 25: a speed or acceleration limit of 1e17 made presolve "prove" F[0,35] inside(goal)
// infeasible. The dynamics rows' activity sums held terms of ±1e17, which swallowed the
// accelerations (1e17 − 7 == 1e17 in double), so propagation fixed every velocity at its start
// value. cbc solves the same exported model (objective 1.128 for the speed limit).
BOOST_AUTO_TEST_CASE(huge_limits_leave_a_feasible_model_feasible) {
  namespace et = vernacopter::encode::testing;
  if (!et::have_cbc()) return;
  const auto base = paper("reach_avoid");
  const auto f = stl::parse("F[0,35] inside(goal)", base.scene());
  for (const auto& [speed, accel] : {std::pair{1e17, 10.0}, {0.5, 1e17}, {1e17, 1e17}}) {
    BOOST_TEST_CONTEXT("max_speed " << speed << ", max_acceleration " << accel) {
      auto s = base;  // built in code: a scenario file refuses such limits (scenario.cpp)
      s.max_speed = speed;
      s.max_acceleration = accel;
      vp::options o;
      o.relative_gap = 1e-6;
      o.polish = false;
      const auto c = et::run_cbc(vp::build_problem(s, f, o).model);
      BOOST_REQUIRE(c.optimal);
      if (accel == 10.0)
        BOOST_TEST(c.objective == 1.128469387755102, boost::test_tools::tolerance(1e-6));
      const auto r = vp::solve(s, f, o);
      BOOST_TEST_INFO(r.message);
      BOOST_REQUIRE(r.status == vp::status::satisfied);
      BOOST_TEST(r.stats.milp_objective == c.objective, boost::test_tools::tolerance(1e-5));
      check_plan(s, f, r);
    }
  }
}

// The largest magnitudes a scenario file accepts (scenario.hpp: coordinates within ±1e6 m,
// speed and acceleration limits at most 1e6) still plan the paper's reach-avoid task and verify.
BOOST_AUTO_TEST_CASE(the_largest_scenario_magnitudes_plan_and_verify) {
  auto s = paper("reach_avoid");
  s.workspace = {
      -vp::max_coordinate, vp::max_coordinate, -vp::max_coordinate, vp::max_coordinate, 0,
      vp::max_coordinate};
  s.max_speed = s.max_acceleration = vp::max_vehicle_limit;
  const auto f = spec_file(s, "reach_avoid_gpt4o.txt");
  const auto r = vp::solve(s, f, quick());
  BOOST_TEST_INFO(r.message);
  BOOST_REQUIRE(r.status == vp::status::satisfied);
  check_plan(s, f, r);
  const auto t = vp::check_tasks(r.path(), s);
  BOOST_TEST(t.success(), t.text());
}

BOOST_AUTO_TEST_CASE(polish_keeps_the_plan_and_lowers_the_quadratic_cost) {
  const auto s = small_scene();
  const auto f = stl::parse("F[0,10] inside(goal) & G[0,10] outside(post)", s.scene());
  vp::options o = quick();
  o.polish = false;
  const auto raw = vp::solve(s, f, o);
  o.polish = true;
  const auto smooth = vp::solve(s, f, o);
  BOOST_REQUIRE(raw.status == vp::status::satisfied);
  BOOST_REQUIRE(smooth.status == vp::status::satisfied);
  BOOST_TEST(!raw.stats.polished);
  BOOST_TEST(smooth.stats.polished);
  check_plan(s, f, smooth);
  // Same binaries (the solver is deterministic), Σ‖a‖² minimised over them.
  BOOST_TEST(smooth.quadratic_cost <= raw.quadratic_cost + 1e-9);
  BOOST_TEST(vp::check_tasks(smooth.path(), s).success());
}

BOOST_AUTO_TEST_CASE(goal_inside_an_obstacle_is_infeasible_and_both_conflict) {
  auto s = small_scene();
  s.objects[1].box = {2.0, 4.0, -1.0, 1.0, 0.0, 2.0};  // the post swallows the goal
  const auto f =
      stl::parse("F[0,10] inside(goal) & G[0,10] outside(post) & G[0,10] z >= 0.2", s.scene());
  const auto r = vp::solve(s, f, quick());
  BOOST_REQUIRE(r.status == vp::status::infeasible);
  BOOST_TEST(!r.has_plan());
  BOOST_REQUIRE(r.diagnosis.has_value());
  const auto& d = *r.diagnosis;
  BOOST_TEST(d.complete);
  BOOST_TEST(d.conflict == (std::vector<std::size_t>{0, 1}));
  BOOST_TEST(d.culprits == (std::vector<std::size_t>{0, 1}));
  BOOST_TEST(d.conjuncts[0] == "F[0,10] inside(goal)");
  BOOST_TEST(d.text.find("[1] F[0,10] inside(goal)") != std::string::npos);
  BOOST_TEST(d.text.find("[2] G[0,10] outside(post)") != std::string::npos);
  BOOST_TEST(r.message.find("cannot all hold together") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(deadline_too_short_names_the_window) {
  // From (-3.5, -3.5, 0.5) at rest the goal's shrunk box starts 7.6 m away on x and y. The
  // first step cannot move (p1 = p0 + dt·v0, v0 = 0) and then each step covers at most
  // 0.7 · 0.5 = 0.35 m per axis: 1 + 7.6 / 0.35 = 22.7, so step 23 is the earliest.
  const auto s = paper("reach_avoid");
  const auto f = stl::parse("F[0,5] inside(goal) & G[0,35] outside(obstacle4)", s.scene());
  vp::options o = quick();
  o.diagnosis_time_limit = 600;  // a complete diagnosis, however slow the build
  const auto r = vp::solve(s, f, o);
  BOOST_REQUIRE(r.status == vp::status::infeasible);
  BOOST_REQUIRE(r.diagnosis.has_value());
  const auto& d = *r.diagnosis;
  BOOST_TEST(d.conflict == (std::vector<std::size_t>{0}));
  BOOST_TEST(d.culprits == (std::vector<std::size_t>{0}));
  BOOST_REQUIRE(d.window_fixes.size() == 1u);
  BOOST_TEST(d.window_fixes[0].conjunct == 0u);
  BOOST_TEST(d.window_fixes[0].end == 23);
  BOOST_TEST(d.window_fixes[0].whole);  // obstacle4 does not stand in the way
  BOOST_TEST(d.text.find("Conjunct 1 cannot be met even on its own") != std::string::npos);
  BOOST_TEST(d.text.find("window ends at step 23 (16.1 s) or later") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_window_fix_said_is_the_whole_specs_not_the_conflicts) {
  // The goal is 2 m beyond a wall that reaches from y = 0 to 5.5: on its own it is reached by
  // step 6, around the wall (y up 2.5 m and down 2 m at 0.5 m a step) not before step 14. The
  // diagnosis once said step 6, and the offer that followed it 14.
  const auto s = vp::parse_scenario(R"({
    "name": "wall_room", "start": [0.5, 3.0, 1.0], "horizon_s": 20.0, "dt": 0.5,
    "max_speed": 1.0, "max_acceleration": 4.0, "workspace": [0, 10, 0, 6, 0, 3],
    "objects": [
      {"name": "goal", "role": "goal", "box": [2.5, 3.5, 2.5, 3.5, 0.5, 1.5]},
      {"name": "wall", "role": "obstacle", "box": [1.5, 2.2, 0.0, 5.5, 0.0, 3.0]}
    ]})");
  auto spec = [&](int b) {
    return stl::parse("F[0," + std::to_string(b) + "] inside(goal) & G[0,40] outside(wall)",
                      s.scene());
  };
  vp::options o = quick();
  o.time_limit = 600;  // decided in seconds; never a slow machine's time-out
  o.diagnosis_time_limit = 600;
  const auto r = vp::solve(s, spec(3), o);
  BOOST_REQUIRE(r.status == vp::status::infeasible);
  BOOST_REQUIRE(r.diagnosis.has_value());
  const auto& d = *r.diagnosis;
  BOOST_TEST(d.conflict == (std::vector<std::size_t>{0}));  // the wall is not in the conflict
  BOOST_REQUIRE(d.window_fixes.size() == 1u);
  const auto& fix = d.window_fixes[0];
  BOOST_TEST(fix.whole);
  // The planner's word, one end at a time: a plan at the end said, none one step sooner.
  o.diagnose = false;
  BOOST_TEST((vp::solve(s, spec(fix.end), o).status == vp::status::satisfied));
  BOOST_TEST((vp::solve(s, spec(fix.end - 1), o).status == vp::status::infeasible));
  BOOST_TEST(fix.end >= 14);
  BOOST_TEST(d.text.find("The specification becomes satisfiable if conjunct 1's window ends at "
                         "step " +
                         std::to_string(fix.end)) != std::string::npos,
             d.text);
}

BOOST_AUTO_TEST_CASE(horizon_beyond_the_plan_is_an_invalid_spec) {
  const auto s = paper("reach_avoid");
  const auto f = stl::parse("F[0,40] inside(goal)", s.scene());
  const auto r = vp::solve(s, f, quick());
  BOOST_TEST((r.status == vp::status::invalid_spec));
  BOOST_TEST(r.message.find("40 steps") != std::string::npos);
  BOOST_TEST(vp::to_string(r.status) == "invalid_spec");
}

BOOST_AUTO_TEST_CASE(true_has_no_conjuncts_and_any_path_plans_it) {
  // `true` (the empty conjunction) has no conjuncts (stl::conjuncts_of): no bounds, no
  // conflict, no lazy conjunct; any path plans it, with robustness +inf.
  const auto s = small_scene();
  const auto f = stl::parse("true", s.scene());
  BOOST_TEST(vp::conjuncts_of(f).empty());
  const auto r = vp::solve(s, f, quick());
  BOOST_TEST((r.status == vp::status::satisfied));
  check_plan(s, f, r);
  BOOST_TEST(r.robustness == std::numeric_limits<double>::infinity());
}

BOOST_AUTO_TEST_CASE(start_outside_a_bounds_conjunct_is_infeasible) {
  // G[0,10] inside(box) becomes column bounds; the fixed start outside them is infeasible.
  const auto s = small_scene();
  const auto f = stl::parse("G[0,10] inside(goal)", s.scene());
  const auto r = vp::solve(s, f, quick());
  BOOST_TEST((r.status == vp::status::infeasible));
}

BOOST_AUTO_TEST_CASE(proof_phase_stops_at_the_gap_or_once_it_stops_paying) {
  // The rule of the full model's search (planner.hpp's proof_stop), on hand-made snapshots;
  // the stopwatch is set back so that 5 s have elapsed.
  namespace milp = vernacopter::milp;
  vp::options o;  // relative_gap 1e-2, stale_seconds 2
  vp::detail::stopwatch w{10.0};
  w.t0 -= std::chrono::seconds(5);
  vp::solver_stats stats;
  auto snap = [](double inc, double bound) {
    milp::progress pr;
    pr.incumbent = inc;
    pr.bound = bound;
    return pr;
  };
  const double before_root = -milp::inf;
  // The lazy bound 9.95 counts: the search's own 3 leaves a gap of 70 %, with it 0.5 %.
  BOOST_TEST(vp::detail::proof_stop(o, w, stats, 9.95)(snap(10, 3)));
  // Without a plan to start from, the clock starts with the search (5 s): stale at 7.5 s.
  auto stop = vp::detail::proof_stop(o, w, stats, 2.0);
  BOOST_TEST(!stop(snap(10, 3)));    // gap 70 %: the first plan, from 5 s
  w.t0 -= std::chrono::seconds(2);   // 7 s
  BOOST_TEST(!stop(snap(10, 3.5)));  // 65 %, not a tenth less: still from 5 s
  w.t0 -= std::chrono::seconds(1);   // 8 s
  BOOST_TEST(stop(snap(10, 3.5)));   // past 7.5 s
  BOOST_TEST(stats.stopped_stale);
  stats.stopped_stale = false;
  // From a plan of cost 10 last improved at 1 s, lazy bound 2 (gap 80 %): the clock runs
  // from 1 s, so only progress at the root keeps the search going.
  stats.last_improvement_seconds = 1.0;
  auto flat = vp::detail::proof_stop(o, w, stats, 2.0, 10.0);
  BOOST_TEST(!flat(snap(10, before_root)));  // no bound of its own yet: not judged
  BOOST_TEST(flat(snap(10, 2.0)));           // the root bound no better than the lazy one: stale
  BOOST_TEST(stats.stopped_stale);
  stats.stopped_stale = false;
  auto again = vp::detail::proof_stop(o, w, stats, 2.0, 10.0);  // at 8 s
  BOOST_TEST(!again(snap(10, 3)));  // 70 % ≤ 0.9 × 80 %: progress at 8 s, stale at 12 s
  w.t0 -= std::chrono::seconds(3);  // 11 s
  BOOST_TEST(!again(snap(10, 4)));  // 60 % ≤ 0.9 × 70 %: progress at 11 s, stale at 16.5 s
  w.t0 -= std::chrono::seconds(4);  // 15 s
  BOOST_TEST(!again(snap(9, 4)));   // a better plan: an improvement for the stats too
  BOOST_TEST(stats.last_improvement_seconds == 15.0, boost::test_tools::tolerance(1e-3));
  w.t0 -= std::chrono::seconds(7);  // 22 s: 1.5 × 15 is 22.5
  BOOST_TEST(!again(snap(9, 4)));
  w.t0 -= std::chrono::seconds(1);
  BOOST_TEST(again(snap(9, 4)));
  BOOST_TEST(stats.stopped_stale);
  // Without stop_when_stale only the gap ends it.
  o.stop_when_stale = false;
  auto never = vp::detail::proof_stop(o, w, stats, 2.0, 10.0);
  w.t0 -= std::chrono::seconds(100);
  BOOST_TEST(!never(snap(10, 3)));
  BOOST_TEST(never(snap(10, 9.95)));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_planner_test
