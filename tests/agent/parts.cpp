// The agent layer's small parts, without the planner: verdict.hpp (strict), waypoints.hpp,
// prompts.hpp (files, placeholders), repair.hpp (deterministic repairs), replay.hpp over
// the recorded corpus (share/vernacopter/corpus: order of replies, recorded and implied verdicts,
// exhaustion).
#include <vernacopter/agent/prompts.hpp>
#include <vernacopter/agent/repair.hpp>
#include <vernacopter/agent/replay.hpp>
#include <vernacopter/agent/verdict.hpp>
#include <vernacopter/agent/waypoints.hpp>
#include <vernacopter/mission/scenario_json.hpp>

#include <sys/stat.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace agent_parts_test {

namespace agent = vernacopter::agent;
namespace mission = vernacopter::mission;
namespace stl = vernacopter::stl;

namespace {

mission::scenario scenario(const char* name) {
  return mission::load_scenario(std::string(VERNACOPTER_SHARE_DIR) + "/scenarios/" + name +
                                ".json");
}

const std::string corpus =
    std::string(VERNACOPTER_SHARE_DIR) + "/vernacopter/corpus/vernacopter-transcripts.jsonl";

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// The repair of the first parse error of `text`, if any.
std::optional<agent::spec_repair> repair(const std::string& text, const mission::scenario& s,
                                         bool seconds = false) {
  const stl::parse_options po = s.parse_options(seconds);
  try {
    stl::parse(text, s.scene(), po);
  } catch (const stl::parse_error& e) {
    return agent::repair_spec(text, e, s, po);
  }
  BOOST_FAIL("expected a parse error for " + text);
  return std::nullopt;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verdicts)

BOOST_AUTO_TEST_CASE(strict_reading) {
  using k = agent::verdict::kind;
  BOOST_TEST((agent::parse_verdict("All good.\n<accepted>").value == k::accepted));
  BOOST_TEST((agent::parse_verdict("3. <REJECTED>").value == k::rejected));
  BOOST_TEST(agent::parse_verdict("Inside obstacle7.\n<rejected>").reasoning ==
             "Inside obstacle7.");
  BOOST_TEST((agent::parse_verdict("accepted").value == k::no_verdict));
  BOOST_TEST((agent::parse_verdict("<accepted> or <rejected>?").value == k::no_verdict));
  BOOST_TEST((agent::parse_verdict("<accepted>\n<accepted>").value == k::accepted));
  BOOST_TEST((agent::parse_verdict("< accepted >").value == k::no_verdict));
  BOOST_TEST((agent::parse_verdict("").value == k::no_verdict));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(waypoint_lists)

BOOST_AUTO_TEST_CASE(reading) {
  const auto w = agent::parse_waypoints(" [[0, 1.5, -2e0], [0,0,1], [+0.5, 1, 1 ]] ");
  BOOST_REQUIRE(w.size() == 3u);
  BOOST_TEST(w[2][0] == -2.0);
  BOOST_TEST(w[0][2] == 0.5);
  BOOST_CHECK_THROW(agent::parse_waypoints("[[0, 1], [0], [0, 1]]"), agent::waypoint_error);
  BOOST_CHECK_THROW(agent::parse_waypoints("[[0, 1], [0, 1]]"), agent::waypoint_error);
  BOOST_CHECK_THROW(agent::parse_waypoints("[[0, x], [0, 1], [0, 1]]"), agent::waypoint_error);
  BOOST_CHECK_THROW(agent::parse_waypoints("[[], [], []]"), agent::waypoint_error);
  BOOST_CHECK_THROW(agent::parse_waypoints("[[0], [0], [0]] and more"), agent::waypoint_error);
  BOOST_CHECK_THROW(agent::parse_waypoints("__import__('os')"), agent::waypoint_error);
  try {
    agent::parse_waypoints("[[0, 1], [0, 1] [0, 1]]");
  } catch (const agent::waypoint_error& e) {
    BOOST_TEST(e.offset() == 16u);
    BOOST_TEST(contains(e.what(), "expected ',' between the coordinate lists"));
  }
}

BOOST_AUTO_TEST_CASE(extraction) {
  BOOST_TEST(agent::extract_waypoints("Here: <[[0, 1], [0, 1], [1, 1]]>") ==
             "[[0, 1], [0, 1], [1, 1]]");
  BOOST_TEST(agent::extract_waypoints("Fly [[0, 1], [0, 1], [1, [1]]] ok") ==
             "[[0, 1], [0, 1], [1, [1]]]");
  BOOST_CHECK_THROW(agent::extract_waypoints("no idea"), agent::extract_error);
}

BOOST_AUTO_TEST_CASE(path_from_the_start_with_equal_legs) {
  const mission::scenario s =
      scenario("reach_avoid");  // 35 steps of 0.7 s, start (-3.5, -3.5, 0.5)
  const mission::path p = agent::waypoint_path({{4.5, 4.5, 4.5}}, s);
  BOOST_TEST(p.front().p == s.start);  // prepended
  BOOST_TEST(p.size() == 36u);
  BOOST_TEST(p.back().t == 24.5, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(p.back().p[0] == 4.5);
  BOOST_TEST(p[1].p[0] == -3.5 + 8.0 / 35, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(agent::max_axis_speed(p) == 8.0 / 24.5, boost::test_tools::tolerance(1e-9));
  const mission::path two = agent::waypoint_path({s.start, {0, 0, 1}, {4.5, 4.5, 4.5}}, s);
  bool corner = false;  // the middle waypoint is kept exactly
  for (const auto& w : two) corner |= w.p == std::array<double, 3>{0, 0, 1};
  BOOST_TEST(corner);
  mission::check_path(two);
}

// Issue 25: the baseline's paths are judged against the workspace and the limits too.
BOOST_AUTO_TEST_CASE(judged_against_the_workspace_and_the_limits) {
  mission::scenario s = scenario("reach_avoid");  // 0.5 m/s, 10 m/s², dt 0.7 s, z in [0, 5]
  const mission::path p = agent::waypoint_path({{4.5, 4.5, 4.5}}, s);
  // 8 m along each axis in 24.5 s: 0.327 m/s, from rest in one step of 0.7 s: 0.466 m/s².
  BOOST_TEST(agent::judge_waypoint_path(p, s).flyable());
  s.max_acceleration = 0.4;
  auto j = agent::judge_waypoint_path(p, s);
  BOOST_TEST(j.outside.empty());
  BOOST_REQUIRE(j.limits.size() == 1u);
  BOOST_TEST(j.limits[0] ==
             "at 0 s the path asks for 0.466 m/s² along an axis, 1.17 times max_acceleration "
             "0.4 m/s²");
  s.max_speed = 0.3;
  j = agent::judge_waypoint_path(p, s);
  BOOST_REQUIRE(j.limits.size() == 2u);
  BOOST_TEST(j.limits[0] ==
             "the leg from (-3.5, -3.5, 0.5) at 0 s asks for 0.327 m/s along an axis, 1.09 times "
             "max_speed 0.3 m/s");
  // Out of the workspace (z above 5 from 22.05 s; the samples are 0.7 s apart): neither
  // collision-free nor goal-reaching.
  s = scenario("reach_avoid");
  j = agent::judge_waypoint_path(agent::waypoint_path({{4.5, 4.5, 5.5}}, s), s);
  BOOST_REQUIRE(j.outside.size() == 1u);
  BOOST_TEST(j.outside[0] ==
             "the path leaves the workspace: at 22.4 s it is at (3.81, 3.81, 5.07)");
  mission::task_report r;
  r.goal_reaching = r.collision_free = true;
  j.apply(r);
  BOOST_TEST(!r.goal_reaching);
  BOOST_TEST(!r.collision_free);
  BOOST_TEST(r.problems == j.outside);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(prompt_files)

BOOST_AUTO_TEST_CASE(the_installed_prompts_fill_from_each_scenario) {
  const agent::prompt_set p =
      agent::load_prompts(std::string(VERNACOPTER_SHARE_DIR) + "/vernacopter/prompts");
  for (const char* name : {"reach_avoid", "treasure_hunt"}) {
    const auto v = agent::prompt_values(scenario(name));
    for (const std::string* t : {&p.planner_one_shot, &p.planner_conversation, &p.syntax_checker,
                                 &p.semantic_checker, &p.conventional}) {
      const std::string filled = agent::fill(*t, v);
      BOOST_TEST(!contains(filled, "{{"));
      BOOST_TEST(!contains(filled, "STL_formulas"));  // our syntax, not the original prompt's
    }
  }
  const std::string one =
      agent::fill(p.planner_one_shot, agent::prompt_values(scenario("treasure_hunt")));
  BOOST_TEST(contains(one, "- door_key (key): x 3.75 to 4.75, y 3.75 to 4.75, z 1 to 2"));
  BOOST_TEST(contains(one, "70 seconds: 100 steps of 0.7 s"));
  BOOST_TEST(contains(one, "with an s suffix"));
  BOOST_TEST(contains(one, "<F[0s, 35s] inside(chest) & G[0s, 70s] outside(NE_inside_wall)>"));
  // The worked example parses in our syntax, in seconds.
  const mission::scenario ra = scenario("reach_avoid");
  BOOST_CHECK_NO_THROW(
      stl::parse(agent::prompt_values(ra).at("example_spec"), ra.scene(), ra.parse_options(true)));
  BOOST_CHECK_NO_THROW(agent::parse_waypoints(agent::prompt_values(ra).at("example_waypoints")));
}

BOOST_AUTO_TEST_CASE(placeholders) {
  const agent::prompt_values_map v{{"a", "1"}, {"b", "two"}};
  BOOST_TEST(agent::fill("x {{a}} y {{ b }}{{a}}", v) == "x 1 y two1");
  BOOST_CHECK_THROW(agent::fill("{{c}}", v), agent::prompt_error);
  BOOST_CHECK_THROW(agent::fill("{{a", v), agent::prompt_error);
  try {
    agent::fill("{{objetcs}}", v);
  } catch (const agent::prompt_error& e) {
    BOOST_TEST(contains(e.what(), "unknown placeholder {{objetcs}} (known: a, b)"));
  }
  const auto dir = std::filesystem::temp_directory_path() / "vernacopter_prompts_missing";
  std::filesystem::create_directories(dir);
  BOOST_CHECK_THROW(agent::load_prompts(dir), agent::prompt_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(repairs)

BOOST_AUTO_TEST_CASE(names_within_two_edits_and_strictly_nearest_to_one_object) {
  const mission::scenario s = scenario("treasure_hunt");
  auto r = repair(R"(STL_formulas.inside_cuboid(objects["door_kye"]).eventually(0, 30))", s);
  BOOST_REQUIRE(r);
  BOOST_TEST(r->text == R"(STL_formulas.inside_cuboid(objects["door_key"]).eventually(0, 30))");
  BOOST_TEST(r->description == "object 'door_kye' read as 'door_key'");
  BOOST_TEST(repair("F[0,10] inside(Chest)", s)->text == "F[0,10] inside(chest)");
  BOOST_TEST(!repair("F[0,10] inside(arena_bounds)", s));  // far from room_bounds
  BOOST_TEST(!repair("F[0,10] inside(walls)", s));         // close to none
  const mission::scenario ra = scenario("reach_avoid");
  BOOST_TEST(!repair("G[0,10] outside(obstacle)", ra));  // one edit from seven names: a tie
  // Within 2 of all seven, but 0 (case aside) from obstacle7 and 1 from the rest.
  BOOST_TEST(repair("G[0,10] outside(Obstacle7)", ra)->text == "G[0,10] outside(obstacle7)");
  // One swap from obstacle1, two edits from obstacle2..7 (issue 25): the nearest wins.
  BOOST_TEST(stl::name_distance("obstacel1", "obstacle1") == 1u);
  BOOST_TEST(stl::name_distance("obstacel1", "obstacle2") == 2u);
  auto o = repair("G[0,10] outside(obstacel1)", ra);
  BOOST_REQUIRE(o);
  BOOST_TEST(o->text == "G[0,10] outside(obstacle1)");
  BOOST_TEST(o->description == "object 'obstacel1' read as 'obstacle1'");
  // Three edits from goal and farther from the rest: nearest, but beyond 2.
  BOOST_TEST(!repair("F[0,10] inside(gxxxl)", ra));
  // One edit from obstacle1 and obstacle2 alike: a tie stays.
  BOOST_TEST(!repair("G[0,10] outside(obstacle12)", ra));
  BOOST_TEST(repair("F[0,10] inside(gaol)", ra)->text == "F[0,10] inside(goal)");  // a swap
}

BOOST_AUTO_TEST_CASE(window_ends_only) {
  const mission::scenario s = scenario("reach_avoid");  // N = 35
  BOOST_TEST(repair("F[0,35] inside(goal) & G[0, 40] outside(obstacle1)", s)->text ==
             "F[0,35] inside(goal) & G[0, 35] outside(obstacle1)");
  BOOST_TEST(repair("inside(goal).eventually(0, 36)", s)->text == "inside(goal).eventually(0, 35)");
  BOOST_TEST(repair("F[0s, 30s] inside(goal)", s)->text == "F[0s, 24.5s] inside(goal)");
  BOOST_TEST(repair("F[0, 30] inside(goal)", s, true)->text == "F[0, 24.5] inside(goal)");
  BOOST_TEST(!repair("F[36, 40] inside(goal)", s));        // the start overflows
  BOOST_TEST(!repair("G[0,30] F[0,10] inside(goal)", s));  // nested: 40 steps ahead
  // A repaired spec parses.
  BOOST_CHECK_NO_THROW(stl::parse("F[0, 24.5] inside(goal)", s.scene(), s.parse_options(true)));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(replay)

BOOST_AUTO_TEST_CASE(the_corpus_reads_whole) {
  const auto all = agent::read_transcripts(corpus);
  BOOST_TEST(all.size() == 67u);
  BOOST_TEST(all[0].scenario == "reach_avoid");
  BOOST_TEST(all[0].times == "steps");
  BOOST_TEST(all[0].first_command() == "Reach the goal while avoiding all obstacles.");
  BOOST_CHECK_THROW(agent::read_transcript(corpus, 67), agent::transcript_error);
}

BOOST_AUTO_TEST_CASE(recorded_rejections_then_an_implied_acceptance) {
  agent::replay_backend b(agent::read_transcript(corpus, 37));  // conversation, checkers on
  const agent::conversation none;
  using agent::purpose;
  BOOST_TEST(*b.next_person_turn() == "Go to the goal");
  BOOST_TEST(contains(b.chat(purpose::planner, none, {}).text, "Should the drone only go"));
  BOOST_TEST(*b.next_person_turn() == "Also avoid all obstacles");
  BOOST_TEST(!b.person_turns_left());
  BOOST_TEST(contains(b.chat(purpose::planner, none, {}).text, "Putting it all together"));
  const auto v1 = b.chat(purpose::semantic_checker, none, {});
  BOOST_TEST(v1.text.starts_with("1. The user requires"));
  BOOST_TEST((agent::parse_verdict(v1.text).value == agent::verdict::kind::rejected));
  BOOST_TEST(contains(b.chat(purpose::planner, none, {}).text, "including obstacle7"));
  // The original's second "verdict" holds a spec and no verdict: strictly, no verdict.
  const auto v2 = b.chat(purpose::semantic_checker, none, {});
  BOOST_TEST((agent::parse_verdict(v2.text).value == agent::verdict::kind::no_verdict));
  BOOST_TEST(contains(b.chat(purpose::planner, none, {}).text, "avoid obstacle7 at all times"));
  const auto v3 = b.chat(purpose::semantic_checker, none, {});
  BOOST_TEST(v3.text == "<accepted>");
  BOOST_TEST(contains(v3.note, "implied by the recording"));
  BOOST_CHECK_THROW(b.chat(purpose::planner, none, {}), agent::transcript_exhausted);
  BOOST_CHECK_THROW(b.chat(purpose::syntax_checker, none, {}), agent::transcript_exhausted);
}

BOOST_AUTO_TEST_CASE(no_verdicts_from_a_run_without_the_checker) {
  agent::replay_backend b(agent::read_transcript(corpus, 7));  // checkers off
  const agent::conversation none;
  BOOST_TEST(b.chat(agent::purpose::planner, none, {}).text.starts_with("<"));
  BOOST_CHECK_THROW(b.chat(agent::purpose::semantic_checker, none, {}),
                    agent::transcript_exhausted);
  agent::replay_backend empty(agent::read_transcript(corpus, 48));  // nothing recorded
  BOOST_CHECK_THROW(empty.chat(agent::purpose::planner, none, {}), agent::transcript_exhausted);
}

BOOST_AUTO_TEST_CASE(malformed_files_name_the_line) {
  const auto file = std::filesystem::temp_directory_path() / "vernacopter_bad_transcript.jsonl";
  std::ofstream(file)
      << "{\"messages\": []}\n\n{\"messages\": [{\"role\": \"robot\", \"content\": \"x\"}]}\n";
  try {
    agent::read_transcripts(file.string());
    BOOST_FAIL("expected a transcript_error");
  } catch (const agent::transcript_error& e) {
    BOOST_TEST(contains(e.what(), ":3: messages[0]: unknown role 'robot'"));
  }
  BOOST_CHECK_THROW(agent::read_transcripts("/nonexistent/file.jsonl"), agent::transcript_error);
}

// Issue 25: the reader's bounds (per line, per file, transcripts), and only regular files.
BOOST_AUTO_TEST_CASE(transcript_reads_are_bounded) {
  auto error_of = [](const std::string& text, const agent::transcript_limits& l) {
    std::istringstream in(text);
    try {
      agent::for_each_transcript(
          in, "t.jsonl", [](agent::transcript, std::size_t) { return true; }, l);
    } catch (const agent::transcript_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string one = "{\"scenario\": \"reach_avoid\"}\n";  // 28 bytes with its newline
  agent::transcript_limits l;
  l.line_bytes = 27;
  BOOST_TEST(error_of(one + one, l) == "");
  l.line_bytes = 26;
  BOOST_TEST(error_of(one + one, l) == "t.jsonl:1: the line is longer than the limit of 26 bytes");
  l = {};
  l.file_bytes = 56;
  BOOST_TEST(error_of(one + one, l) == "");
  BOOST_TEST(error_of(one + one + one, l) ==
             "t.jsonl: the transcript file is larger than the limit of 56 bytes");
  l = {};
  l.transcripts = 2;
  BOOST_TEST(error_of(one + "\n" + one, l) == "");
  BOOST_TEST(error_of(one + one + one, l) == "t.jsonl: more than 2 transcripts, the limit");
  // A last line without its newline is read; the callback stops the reading.
  std::istringstream in(one + one.substr(0, one.size() - 1));
  std::size_t n = 0;
  BOOST_TEST(agent::for_each_transcript(in, "t", [&](agent::transcript t, std::size_t) {
               n += t.scenario == "reach_avoid";
               return true;
             }) == 2u);
  BOOST_TEST(n == 2u);
  const auto fifo = std::filesystem::temp_directory_path() / "vernacopter_h25b_fifo.jsonl";
  std::filesystem::remove(fifo);
  BOOST_TEST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  try {
    agent::read_transcripts(fifo.string());  // opening it would block forever
    BOOST_FAIL("expected a transcript_error");
  } catch (const agent::transcript_error& e) {
    BOOST_TEST(contains(e.what(), "is not a regular file"));
  }
  std::filesystem::remove(fifo);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace agent_parts_test
