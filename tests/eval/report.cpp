// eval/trial.hpp, report.hpp, figures.hpp and report_html.hpp on hand-made trials whose table
// is counted by hand: counts, percentages, Wilson intervals, the paper's rows beside ours (and
// alone for an approach not run), the status breakdown, mean calls, the original's check on
// the same path, the JSON form, the pictures (one panel per approach, failing trials marked)
// and a record that goes to JSON and back.
#include <vernacopter/agent/replay.hpp>
#include <vernacopter/eval/figures.hpp>
#include <vernacopter/eval/report.hpp>
#include <vernacopter/eval/report_html.hpp>
#include <vernacopter/eval/trial.hpp>
#include <vernacopter/mission/scenario_json.hpp>

#include <boost/test/unit_test.hpp>
#include <string>

namespace eval_report_test {

namespace ev = vernacopter::eval;
namespace vp = vernacopter::plan;
namespace agent = vernacopter::agent;

namespace {

// Loaded on first use, not at start-up: a missing file fails the tests that need it, by name.
const vp::scenario& scene() {
  static const vp::scenario s =
      vp::load_scenario(std::string(VERNACOPTER_SHARE_DIR) + "/scenarios/reach_avoid.json");
  return s;
}

ev::trial make(std::string approach, int n, std::string status, bool goal, bool free, int calls,
               std::optional<bool> original = std::nullopt) {
  ev::trial t;
  t.key = {"reach_avoid", std::move(approach), n};
  t.status = std::move(status);
  t.goal_reaching = goal;
  t.collision_free = free;
  t.llm_calls = calls;
  if (original) t.original_check = vp::sample_report{*original, true};
  t.path = {{0, {-3.5, -3.5, 0.5}}, {25, {4.5, 4.5, 4.5}}};
  return t;
}

std::size_t count(const std::string& s, const std::string& part) {
  std::size_t n = 0;
  for (auto p = s.find(part); p != std::string::npos; p = s.find(part, p + 1)) ++n;
  return n;
}

// Five VernaCopter trials (4 succeed, 1 infeasible) and four conventional ones (goal 3, free 1).
std::vector<ev::trial> example() {
  return {make("vernacopter", 1, "satisfied", true, true, 1, true),
          make("vernacopter", 2, "satisfied", true, true, 1, true),
          make("vernacopter", 3, "infeasible", false, false, 3),
          make("vernacopter", 4, "satisfied", true, true, 2, true),
          make("vernacopter", 5, "satisfied", true, true, 1, true),
          make("conventional", 1, "satisfied", true, false, 1, true),
          make("conventional", 2, "satisfied", true, true, 2, true),
          make("conventional", 3, "satisfied", true, false, 1, true),
          make("conventional", 4, "no_spec", false, false, 11)};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(report)

BOOST_AUTO_TEST_CASE(counts_per_scene_and_approach) {
  const auto tables = ev::aggregate(example());
  BOOST_TEST_REQUIRE(tables.size() == 1u);
  BOOST_TEST_REQUIRE(tables[0].rows.size() == 2u);
  const ev::row& v = tables[0].rows[0];
  BOOST_TEST(v.approach == "vernacopter");
  BOOST_TEST(v.trials == 5);
  BOOST_TEST(v.goal_reaching == 4);
  BOOST_TEST(v.collision_free == 4);
  BOOST_TEST(v.success == 4);
  BOOST_TEST(v.with_path == 4);
  BOOST_TEST(v.original_success == 4);
  BOOST_TEST(v.status_counts.at("satisfied") == 4);
  BOOST_TEST(v.status_counts.at("infeasible") == 1);
  BOOST_TEST(v.mean_calls() == 8.0 / 5);
  BOOST_TEST_REQUIRE(v.paper.has_value());
  BOOST_TEST(v.paper->goal_reaching == 50);
  const ev::row& c = tables[0].rows[1];
  BOOST_TEST(c.approach == "conventional");
  BOOST_TEST(c.goal_reaching == 3);
  BOOST_TEST(c.collision_free == 1);
  BOOST_TEST(c.success == 1);
  BOOST_TEST(c.mean_calls() == 15.0 / 4);
  BOOST_TEST(c.paper->trials == 45);
  BOOST_TEST(c.paper->collision_free == 16);
}

BOOST_AUTO_TEST_CASE(markdown_rows_with_intervals_and_the_papers_figures) {
  const std::string md = ev::markdown(ev::aggregate(example()));
  // 4/5: Wilson [0.3755, 0.9638]; 3/4: [0.3006, 0.9544]; 1/4: [0.0456, 0.6994].
  BOOST_TEST(md.find("| vernacopter | 5 | 4/5 (80 %) | 38–96 % | 4/5 (80 %) | 38–96 % | 4/5 "
                     "(80 %) | 4/5 (80 %) | 50/50 (100 %) | 50/50 (100 %) |") != std::string::npos);
  BOOST_TEST(md.find("| conventional | 4 | 3/4 (75 %) | 30–95 % | 1/4 (25 %) | 5–70 % | 1/4 "
                     "(25 %) | 3/4 (75 %) | 23/45 (51 %) | 16/45 (36 %) |") != std::string::npos);
  BOOST_TEST(md.find("| vernacopter | 4 | 1 | 0 | 0 | 0 | 0 | 0 | 0 | 0 | 1.60 |") !=
             std::string::npos);
  BOOST_TEST(md.find("| conventional | 3 | 0 | 0 | 0 | 0 | 1 | 0 | 0 | 0 | 3.75 |") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_relaxed_trial_is_counted_apart_never_as_a_success) {
  // An offered relaxation flown (agent/run_record.hpp): its path may reach the goal safely,
  // but the task as given had no plan.
  auto ts = example();
  const ev::row before = ev::aggregate(ts).at(0).rows.at(0);
  ts.push_back(make("vernacopter", 6, "relaxed", true, true, 1));
  const auto tables = ev::aggregate(ts);
  const ev::row& v = tables.at(0).rows.at(0);
  BOOST_TEST(v.trials == 6);
  BOOST_TEST(v.success == 4);
  // Nor in goal-reaching or collision-free: its path flew another task.
  BOOST_TEST(v.goal_reaching == before.goal_reaching);
  BOOST_TEST(v.collision_free == before.collision_free);
  BOOST_TEST(v.with_path == before.with_path);
  BOOST_TEST(v.status_counts.at("relaxed") == 1);
  const std::string md = ev::markdown(tables);
  BOOST_TEST(
      md.find("| vernacopter | 4 | 1 | 0 | 0 | 0 | 0 | 0 | 0 | 1 | 1.50 |") != std::string::npos,
      md);
}

BOOST_AUTO_TEST_CASE(an_approach_of_the_paper_not_run_has_the_papers_row_only) {
  auto ts = example();
  ts.resize(5);
  const auto tables = ev::aggregate(ts);
  BOOST_TEST_REQUIRE(tables[0].rows.size() == 2u);
  BOOST_TEST(tables[0].rows[1].trials == 0);
  const std::string md = ev::markdown(tables);
  BOOST_TEST(md.find("| conventional | not run | | | | | | | 23/45 (51 %) | 16/45 (36 %) |") !=
             std::string::npos);
  BOOST_TEST(count(md, "| conventional |") == 1u);  // not in the status breakdown
}

BOOST_AUTO_TEST_CASE(a_scene_of_its_own_has_no_papers_figures) {
  auto t = make("vernacopter", 1, "satisfied", true, true, 1, true);
  t.key.scenario = "warehouse";
  const auto tables = ev::aggregate({t});
  BOOST_TEST_REQUIRE(tables[0].rows.size() == 1u);
  BOOST_TEST(!tables[0].rows[0].paper.has_value());
}

BOOST_AUTO_TEST_CASE(json_aggregates) {
  const auto j = ev::to_json(ev::aggregate(example()));
  const auto& v = j.at(0).at("rows").at(0);
  BOOST_TEST(j.at(0).at("scenario") == "reach_avoid");
  BOOST_TEST(v.at("goal_reaching").at("count") == 4);
  BOOST_TEST(v.at("goal_reaching").at("ci95").at(0).get<double>() == 0.375526,
             boost::test_tools::tolerance(1e-4));
  BOOST_TEST(v.at("statuses").at("infeasible") == 1);
  BOOST_TEST(v.at("paper").at("trials") == 50);
}

BOOST_AUTO_TEST_CASE(a_record_goes_to_json_and_back_with_the_originals_check) {
  // A conventional run whose straight leg cuts obstacle1 ([-3, -1] × [-0.5, 1.5] × [0.5, 2.5])
  // between two samples outside it: not collision-free for us, collision-free at the samples.
  agent::run_record r;
  r.status = agent::run_status::satisfied;
  r.scenario = "reach_avoid";
  r.approach = "conventional";
  r.mode = "one_shot";
  r.backend = "openai";
  r.model = "m";
  r.times = "seconds";
  r.path = {{0, {-3.5, -3.5, 0.5}},
            {5, {-3.2, -0.3, 1.5}},
            {10, {-0.8, -0.3, 1.5}},
            {25, {4.5, 4.5, 4.5}}};
  const auto tasks = vp::check_tasks(r.path, scene());
  r.goal_reaching = tasks.goal_reaching;
  r.collision_free = tasks.collision_free;
  r.llm_calls = 2;
  const auto j = ev::trial_json(r, scene(), {7, 107, {{"backend", "openai"}}, false});
  BOOST_TEST(j.at("trial") == 7);
  BOOST_TEST(j.at("seed") == 107);
  BOOST_TEST(j.at("source") == "vernacopter eval");
  const ev::trial t = ev::read_trial(nlohmann::json::parse(j.dump()));
  BOOST_TEST(t.key.approach == "conventional");
  BOOST_TEST(t.key.number == 7);
  BOOST_TEST(t.goal_reaching);
  BOOST_TEST(!t.collision_free);
  BOOST_TEST_REQUIRE(t.original_check.has_value());
  BOOST_TEST(t.original_check->collision_free);
  BOOST_TEST(t.original_check->goal_reaching);
  BOOST_TEST((t.recorded_original == std::optional<bool>(false)));
  BOOST_TEST(t.path.size() == 4u);
  // The record is a transcript line too.
  const auto replayable = agent::transcript_from_json(j, "test");
  BOOST_TEST(replayable.scenario == "reach_avoid");
  // Without timings, two records of the same run are equal.
  auto k = j;
  k["result"]["seconds"] = 99.0;
  BOOST_TEST(ev::without_timings(j) == ev::without_timings(k));
  BOOST_CHECK_THROW(ev::read_trial(nlohmann::json{{"trial", 1}}), ev::trial_error);
}

BOOST_AUTO_TEST_CASE(pictures_and_page) {
  const auto ts = example();
  const std::string svg = ev::paths_svg(scene(), ts);
  // One panel per approach; the 1 + 3 failing trials drawn as failures, 4 + 1 as passing.
  BOOST_TEST(count(svg, "vernacopter: 4 of 5 goal-reaching and collision-free") == 1u);
  BOOST_TEST(count(svg, "conventional: 1 of 4 goal-reaching and collision-free") == 1u);
  BOOST_TEST(count(svg, "class=\"fail\"") == 4u);
  BOOST_TEST(count(svg, "class=\"pass\"") == 5u);
  const auto tables = ev::aggregate(ts);
  const std::string bars = ev::bars_svg(tables);
  BOOST_TEST(count(bars, "class=\"bar\"") == 8u);  // ours and the paper's, two approaches
  const std::string html = ev::report_html("t", tables, {svg, bars});
  BOOST_TEST(count(html, "<table>") == 2u);
  BOOST_TEST(count(html, "<svg ") == 2u);
  BOOST_TEST(count(html, "<?xml") == 0u);
  BOOST_TEST(count(html, "<td>23/45 (51 %)</td>") == 1u);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace eval_report_test
