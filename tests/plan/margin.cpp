// Plans with a margin (plan::options::margin, largest_margin.hpp): a plan at margin M keeps
// robustness >= M by the robustness evaluator on its states, on specs of every first-plan route
// (legs, lazy avoidance, untils, choices); a margin the scene does not allow is planned at the
// largest one it does and said so; a margin the margin-0 plan's choices leave no room for is
// still planned at it; the largest margin agrees with a brute-force scan and with the
// hand-computed width of a goal.
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/stl/parse.hpp>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace plan_margin_test {

namespace fs = std::filesystem;
namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

namespace {

vp::scenario paper(const std::string& name) {
  return vp::load_scenario(fs::path(VERNACOPTER_SHARE_DIR) / "scenarios" / (name + ".json"));
}

std::string data_spec(const std::string& file) {
  std::ifstream in(fs::path(VERNACOPTER_TEST_DATA_DIR) / "specs" / file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A room with one goal 0.6 m wide in x and y and 0.8 m in z: inside() shrinks it by the 0.1 m
// tolerance to 0.4 x 0.4 x 0.6, so a sample can keep at most 0.2 m from every face (its centre):
// the largest margin of `F inside(goal)` is 0.2 m, by hand. A pillar between start and goal.
const char* room_json = R"({
  "name": "room", "start": [0.5, 0.5, 1.0], "horizon_s": 12.0, "dt": 0.5,
  "max_speed": 1.0, "max_acceleration": 4.0, "workspace": [0, 5, 0, 4, 0, 2],
  "objects": [
    {"name": "goal",   "role": "goal",     "box": [3.7, 4.3, 2.7, 3.3, 0.6, 1.4]},
    {"name": "pillar", "role": "obstacle", "box": [2.0, 2.6, 1.2, 2.0, 0.0, 2.0]}
  ]})";

const vp::scenario& room() {
  static const vp::scenario s = vp::parse_scenario(room_json);
  return s;
}

vp::options first(double margin) {
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 600;  // never reached in a release build; a loaded sanitizer build once took 60
  o.margin = margin;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(plan_margin)

BOOST_AUTO_TEST_CASE(a_plan_at_margin_m_keeps_robustness_m) {
  struct item {
    vp::scenario sc;
    std::string spec;
  };
  const std::vector<item> items = {
      {paper("reach_avoid"), data_spec("reach_avoid_gpt4o.txt")},
      {paper("treasure_hunt"), data_spec("treasure_hunt_gpt4o.txt")},
      {paper("treasure_hunt"), data_spec("treasure_hunt_until.txt")},
      {room(), "F[0,24] inside(goal) & G[0,24] outside(pillar)"},
      // a choice, and a visit then a hover: other routes to the first plan
      {room(), "(F[0,24] inside(goal) | F[0,24] z >= 1.8) & G[0,24] outside(pillar)"},
      {room(), "F[0,12] inside(goal) & F[14,20] G[0,3] x <= 1 & G[0,24] outside(pillar)"},
  };
  for (const double m : {0.03, 0.05}) {  // the treasure hunt keeps 0.072 m at most that we know of
    for (const auto& it : items) {
      const stl::formula f = stl::parse(it.spec, it.sc.scene());
      const vp::result r = vp::solve(it.sc, f, first(m));
      BOOST_TEST_INFO(it.sc.name << " at margin " << m << ": " << it.spec << ": " << r.message);
      BOOST_REQUIRE((r.status == vp::status::satisfied));
      BOOST_TEST(r.margin == m);
      // The evaluator's word on the states, not the planner's.
      BOOST_TEST(stl::robustness(f, r.states) >= m);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_margin_the_margin_zero_choices_leave_no_room_for_is_planned_at_it) {
  // The depot's key and door (benchmarks/specs' depot/door): the margin-0 plan's choices keep
  // 0.047 m at most (its QP at 0.05 m fails, checked first, so that this case is what it says),
  // but the routes at 0.05 m plan it: the answer is a plan at 0.05 m, no smaller margin and no
  // message, in first-plan mode and in the default run.
  const vp::scenario sc = paper("depot");
  const std::string spec =
      "(!inside(gate) U[0s,80s] inside(badge)) & F[0s,80s] inside(badge) & F[0s,80s] "
      "inside(pad_e) & G[0s,80s] outside(rack_1) & G[0s,80s] outside(rack_2) & G[0s,80s] "
      "outside(rack_3) & G[0s,80s] outside(wall_low) & G[0s,80s] outside(wall_high) & G[0s,80s] "
      "outside(pillar_1) & G[0s,80s] outside(pillar_2) & G[0s,80s] outside(crate) & G[0s,80s] "
      "inside(hall)";
  const stl::formula f = stl::parse(spec, sc.scene(), sc.parse_options());
  const double m = 0.05;
  {
    const vp::normal_form nf(f);
    vp::solver_stats stats;
    const vp::options o = first(m);
    const auto point = vp::detail::margin_zero_point(sc, nf, o, 60, stats);
    BOOST_REQUIRE(point.has_value());
    const vp::detail::stopwatch w{60};
    BOOST_TEST(!vp::detail::plan_with_choices(sc, nf, o, *point, w, stats).has_value());
  }
  // The search at 0.05 m alone (no fallback, no margin-0 plan) and the margin-0 plan alone:
  // the first plan at 0.05 m is the former's, with no margin-0 plan's rounds before it.
  vp::options strict = first(m);
  strict.margin_fallback = strict.margin_from_zero = false;
  const vp::result direct = vp::solve(sc, f, strict);
  const vp::result zero = vp::solve(sc, f, first(0));
  BOOST_REQUIRE((direct.status == vp::status::satisfied));
  BOOST_REQUIRE((zero.status == vp::status::satisfied));
  for (const bool first_only : {true, false}) {
    vp::options o = first(m);
    o.first_plan_only = first_only;  // the default run ends when its plan stops improving
    const vp::result r = vp::solve(sc, f, o);
    BOOST_TEST_INFO((first_only ? "first plan: " : "default run: ") << r.message);
    BOOST_REQUIRE((r.status == vp::status::satisfied));
    BOOST_TEST(r.margin == m);
    BOOST_TEST(r.margin_asked == m);
    BOOST_TEST(r.message.empty());
    BOOST_TEST(stl::robustness(f, r.states) >= m);  // the evaluator's word
    BOOST_TEST_MESSAGE("lazy rounds: at 0.05 m " << r.stats.lazy_rounds << ", its search alone "
                                                 << direct.stats.lazy_rounds << ", at 0 "
                                                 << zero.stats.lazy_rounds);
    // The margin-0 plan and its QPs first (before 2026-12-25) added its rounds to the search's.
    if (first_only)
      BOOST_TEST(r.stats.lazy_rounds < direct.stats.lazy_rounds + zero.stats.lazy_rounds);
  }
}

BOOST_AUTO_TEST_CASE(a_margin_the_scene_does_not_allow_is_reported) {
  const stl::formula f =
      stl::parse("F[0,24] inside(goal) & G[0,24] outside(pillar)", room().scene());
  // Without the fallback: infeasible at 0.3 m, and said so.
  vp::options strict = first(0.3);
  strict.margin_fallback = false;
  const vp::result no = vp::solve(room(), f, strict);
  BOOST_TEST((no.status == vp::status::infeasible));
  // With it (the default): planned at the largest margin, 0.2 m by hand, and said so.
  const vp::result r = vp::solve(room(), f, first(0.3));
  BOOST_TEST_INFO(r.message);
  BOOST_REQUIRE((r.status == vp::status::satisfied));
  BOOST_TEST(r.margin_asked == 0.3);
  BOOST_TEST(r.margin <= 0.2 + 1e-9);
  BOOST_TEST(r.margin >= 0.2 - vp::options{}.margin_tolerance);
  BOOST_TEST(stl::robustness(f, r.states) >= r.margin);
  BOOST_TEST(r.margin_bound >= 0.2 - 1e-9);
  BOOST_TEST(r.margin_bound <= r.margin + vp::options{}.margin_tolerance + 1e-9);
  BOOST_TEST(r.message.find("no plan keeps the margin 0.3 m") != std::string::npos);
  BOOST_TEST(r.message.find("largest margin") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_largest_margin_agrees_with_a_brute_force_scan) {
  // Through the gap between two pillars 0.8 m apart (0.6 m after the tolerance): the largest
  // margin is 0.3 m at the gap's centre line unless the goal allows less (0.2 m): the scan
  // decides, the bisection must agree.
  const vp::scenario sc = vp::parse_scenario(R"({
    "name": "gap", "start": [0.5, 2.0, 1.0], "horizon_s": 10.0, "dt": 0.5,
    "max_speed": 1.0, "max_acceleration": 4.0, "workspace": [0, 5, 0, 4, 0, 2],
    "objects": [
      {"name": "goal",  "role": "goal",     "box": [4.0, 4.8, 1.6, 2.4, 0.5, 1.5]},
      {"name": "south", "role": "obstacle", "box": [2.0, 2.5, 0.0, 1.8, 0.0, 2.0]},
      {"name": "north", "role": "obstacle", "box": [2.0, 2.5, 2.6, 4.0, 0.0, 2.0]}
    ]})");
  const stl::formula f = stl::parse(
      "F[0,20] inside(goal) & G[0,20] outside(south) & G[0,20] outside(north) & G[0,20] z <= 1.35",
      sc.scene());
  // z <= 1.35 against the goal's z >= 0.6 (shrunk): a margin of at most 0.375 from those two;
  // the gap's 0.6 m leaves 0.3; the goal's 0.6 m (shrunk) in x and y leaves 0.3. The scan:
  double scanned = 0;
  for (double m = 0; m <= 0.5; m += 0.01) {
    vp::options o = first(m);
    o.margin_fallback = false;
    if (vp::solve(sc, f, o).status != vp::status::satisfied) break;
    scanned = m;
  }
  vp::options o = first(0);
  o.largest_margin = true;
  const vp::result r = vp::solve(sc, f, o);
  BOOST_TEST_INFO(r.message);
  BOOST_REQUIRE((r.status == vp::status::satisfied));
  BOOST_TEST_MESSAGE("scan " << scanned << ", bisection " << r.margin << " < " << r.margin_bound
                             << " in " << r.margin_probes << " probes, " << r.stats.seconds
                             << " s");
  BOOST_TEST(r.margin >= scanned - o.margin_tolerance);
  BOOST_TEST(r.margin < scanned + 0.01 + 1e-9);  // the scan's next step failed
  BOOST_TEST(r.margin_bound_proved);
  BOOST_TEST(r.margin_bound - r.margin <= o.margin_tolerance + 1e-9);
  BOOST_TEST(stl::robustness(f, r.states) >= r.margin);
  BOOST_TEST(r.message.find("the largest margin the scene allows") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(margin_and_cushion_are_checked) {
  const stl::formula f = stl::parse("F[0,24] inside(goal)", room().scene());
  vp::options o = first(-0.1);
  BOOST_CHECK_THROW(vp::build_problem(room(), f, o), std::invalid_argument);
  o.margin = 0;
  o.cushion = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(vp::build_problem(room(), f, o), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_margin_test
