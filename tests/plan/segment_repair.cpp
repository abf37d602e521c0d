// The repair of a sample-safe path (lazy_search.hpp's repair): its first try keeps the path
// fixed outside the unsafe segments' neighbourhoods. A thin post across the straight way, long
// steps: the samples-only rounds hop over it, and the repair has to take the path round it.
// Judged by the robustness evaluator, on the samples and on the segments (the spec's segment
// reading, encode/segment.hpp), not by the planner's word.
#include <vernacopter/encode/segment.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/lazy_search.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/robustness.hpp>

#include <boost/test/unit_test.hpp>
#include <sstream>
#include <string>

namespace plan_segment_repair_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

namespace {

// 1 s steps at up to 2 m/s: 2 m segments against a post 0.05 m thick (0.25 m with the
// 0.1 m grown by outside()), across the straight way from the start to the goal.
const char* room_json = R"({
  "name": "posts", "start": [0.5, 3.0, 1.0], "horizon_s": 16.0, "dt": 1.0,
  "max_speed": 2.0, "max_acceleration": 2.0, "workspace": [0, 12, 0, 6, 0, 3],
  "objects": [
    {"name": "goal", "role": "goal",     "box": [10.5, 11.5, 2.5, 3.5, 0.5, 1.5]},
    {"name": "post", "role": "obstacle", "box": [5.0, 5.05, 2.0, 4.0, 0.0, 3.0]}
  ]})";

const vp::scenario& room() {
  static const vp::scenario s = vp::parse_scenario(room_json);
  return s;
}

stl::formula spec() {
  return stl::parse("F[0,16] inside(goal) & G[0,16] outside(post)", room().scene(),
                    {.seconds = false, .dt = room().dt});
}

}  // namespace

BOOST_AUTO_TEST_SUITE(segment_repair)

BOOST_AUTO_TEST_CASE(the_path_fixed_away_from_the_post_is_taken_round_it) {
  const auto f = spec();
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 60;
  o.verbosity = 1;
  std::ostringstream log;
  o.log = &log;
  vernacopter::milp::options mo;
  vp::solver_stats stats;
  const vp::detail::lazy_context c{room(), o, mo, [] { return 60.0; }, [] { return 0.0; }, stats};
  const auto out = vp::detail::lazy_search(c, vp::split_lazy(f), nullptr, true);
  BOOST_TEST_INFO(log.str());
  BOOST_REQUIRE(out.best_states.cols() == room().steps() + 1);
  // The samples-only rounds hopped over the post, and the first, local repair mended it.
  const std::string text = log.str();
  const auto at = text.find("local repair round");
  BOOST_REQUIRE(at != std::string::npos);
  const std::string line = text.substr(at, text.find('\n', at) - at);
  BOOST_TEST_INFO(line);
  BOOST_TEST(line.find("the path fixed elsewhere, repaired") != std::string::npos);
  BOOST_TEST(text.find("\nrepair round") == std::string::npos);  // no wider try needed
  // Independent checks: the spec on the samples and on the segments.
  const auto segments = vernacopter::encode::segment_reading(stl::to_nnf(f));
  BOOST_TEST(stl::robustness(f, out.best_states) >= 0.0);
  BOOST_TEST(stl::robustness(segments, out.best_states) >= 0.0);
  // And the planner's whole first plan from it verifies.
  vp::options po;
  po.first_plan_only = true;
  po.time_limit = 60;
  const auto r = vp::solve(room(), f, po);
  BOOST_REQUIRE(r.status == vp::status::satisfied);
  BOOST_TEST(stl::robustness(f, r.states) >= 0.0);
  BOOST_TEST(stl::robustness(segments, r.states) >= 0.0);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_segment_repair_test
