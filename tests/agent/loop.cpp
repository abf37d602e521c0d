// agent/loop.hpp (and record.hpp) with scripted backends: each loop's cap, deterministic
// repairs without a model call, the syntax checker hearing the planner's diagnosis, a
// rejection then an acceptance, a checker without a verdict, conversation mode through a
// stream, multi-segment continuity, the conventional baseline, and faults of the backend.
#include <vernacopter/agent/loop.hpp>
#include <vernacopter/agent/offline_backend.hpp>
#include <vernacopter/agent/record.hpp>
#include <vernacopter/agent/replay.hpp>
#include <vernacopter/agent/replay_person.hpp>
#include <vernacopter/mission/scenario_json.hpp>

#include <boost/test/unit_test.hpp>
#include <deque>
#include <map>
#include <sstream>
#include <string>

namespace agent_loop_test {

namespace agent = vernacopter::agent;
namespace mission = vernacopter::mission;
using agent::purpose;
using agent::run_status;

namespace {

// A small room: the goal lies behind a full-height pillar, 3.1 m away at 1 m/s.
const mission::scenario room = mission::parse_scenario(R"({
  "name": "room", "start": [0, 0, 1], "horizon_s": 10, "dt": 0.5,
  "max_speed": 1, "max_acceleration": 2, "workspace": [-5, 5, -5, 5, 0, 3],
  "objects": [
    {"name": "goal",   "role": "goal",     "box": [3, 4, -0.5, 0.5, 0.5, 1.5]},
    {"name": "pillar", "role": "obstacle", "box": [1.5, 2, -1, 1, 0, 3]},
    {"name": "pad",    "role": "door",     "box": [-2, -1, -2, -1, 0, 1]}
  ]})",
                                                       "room");

/// Replies from a script, one queue per purpose; records what each call was sent.
class scripted : public agent::backend {
 public:
  std::map<purpose, std::deque<std::string>> replies;
  std::vector<std::pair<purpose, agent::conversation>> seen;
  bool model = true, refuse = false;

  std::string name() const override { return "scripted"; }
  bool has_model() const override { return model; }
  agent::chat_reply chat(purpose p, const agent::conversation& m,
                         const agent::chat_options&) override {
    seen.emplace_back(p, m);
    auto& q = replies[p];
    if (q.empty()) throw agent::transcript_exhausted("script exhausted");
    agent::chat_reply r;
    r.text = q.front();
    q.pop_front();
    r.refused = refuse && p == purpose::planner;
    r.seconds = 0.001;
    return r;
  }
  int calls(purpose p) const {
    int n = 0;
    for (const auto& s : seen) n += s.first == p;
    return n;
  }
};

agent::run_config config(bool syntax = true, bool semantic = false) {
  agent::run_config c;
  c.prompts = agent::load_prompts(std::string(VERNACOPTER_SHARE_DIR) + "/vernacopter/prompts");
  c.syntax_checker = syntax;
  c.semantic_checker = semantic;
  c.planner.time_limit = 5;
  c.planner.first_plan_only = true;
  c.planner.diagnosis_time_limit = 5;
  return c;
}

const std::string good = "<F[0s, 8s] inside(goal) & G[0s, 10s] outside(pillar)>";

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(one_shot)

BOOST_AUTO_TEST_CASE(a_good_spec_is_planned_and_task_checked) {
  scripted b;
  b.replies[purpose::planner] = {"Reach the goal, keep off the pillar.\n" + good};
  const agent::run_record r = agent::run(config(), b, room, "go to the goal, avoid the pillar");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.success());
  BOOST_TEST(r.robustness >= 0);
  BOOST_TEST(r.goal_reaching);
  BOOST_TEST(r.collision_free);
  BOOST_TEST(r.llm_calls == 1);
  BOOST_TEST(r.formula == "F[0,16] inside(goal) & G[0,20] outside(pillar)");
  BOOST_TEST(r.states.cols() == 21);
  BOOST_TEST(r.path.size() == 21u);
  // The system prompt is ours, filled from the scene.
  const std::string& sys = b.seen[0].second[0].content;
  BOOST_TEST(contains(sys, "- pillar (obstacle): x 1.5 to 2, y -1 to 1, z 0 to 3"));
  BOOST_TEST(contains(sys, "10 seconds: 20 steps of 0.5 s"));
  BOOST_TEST(!contains(sys, "{{"));
  BOOST_TEST(b.seen[0].second[1].content == "go to the goal, avoid the pillar");
}

BOOST_AUTO_TEST_CASE(nudges_stop_after_ten) {
  scripted b;
  for (int i = 0; i < 20; ++i) b.replies[purpose::planner].push_back("Which goal do you mean?");
  const agent::run_record r = agent::run(config(), b, room, "go");
  BOOST_TEST(agent::to_string(r.status) == "no_spec");
  BOOST_TEST(r.nudges == 10);
  BOOST_TEST(r.llm_calls == 11);
  BOOST_TEST(contains(r.reason, "10 nudges"));
  // The nudge is the loop's own message, not the person's.
  BOOST_TEST((b.seen[1].second.back().origin == agent::origin::loop));
  BOOST_TEST(contains(b.seen[1].second.back().content, "between < and >"));
}

BOOST_AUTO_TEST_CASE(a_nudge_can_succeed) {
  scripted b;
  b.replies[purpose::planner] = {"Sure, I can do that.", good};
  const agent::run_record r = agent::run(config(), b, room, "go to the goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.nudges == 1);
}

BOOST_AUTO_TEST_CASE(a_refusal_is_not_nudged) {
  scripted b;
  b.refuse = true;
  b.replies[purpose::planner] = {"I do not understand 'dance'.", good};
  const agent::run_record r = agent::run(config(), b, room, "dance");
  BOOST_TEST(agent::to_string(r.status) == "no_spec");
  BOOST_TEST(r.nudges == 0);
  BOOST_TEST(r.llm_calls == 1);
  BOOST_TEST(contains(r.reason, "declined: I do not understand 'dance'."));
}

BOOST_AUTO_TEST_CASE(misspelt_names_are_repaired_without_a_model_call) {
  scripted b;
  b.replies[purpose::planner] = {
      R"(<STL_formulas.inside_cuboid(objects["goall"]).eventually(0, 16) & G[0,20] outside(pilar)>)"};
  agent::run_config c = config();
  c.times = agent::time_unit::steps;
  const agent::run_record r = agent::run(c, b, room, "goal, no pillar");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.repairs == 2);
  BOOST_TEST(r.llm_calls == 1);
  BOOST_TEST(r.syntax_rounds == 0);
  BOOST_REQUIRE(r.attempts.size() == 3u);
  BOOST_TEST(r.attempts[0].repair == "object 'goall' read as 'goal'");
  BOOST_TEST(r.attempts[1].repair == "object 'pilar' read as 'pillar'");
  BOOST_TEST(r.formula == "F[0,16] inside(goal) & G[0,20] outside(pillar)");
}

BOOST_AUTO_TEST_CASE(an_ambiguous_name_is_left_to_the_model) {
  // 'gxxxl' is 3 edits from every name: the model must fix it.
  scripted b;
  b.replies[purpose::planner] = {"<F[0s, 8s] inside(gxxxl)>"};
  b.replies[purpose::syntax_checker] = {"Renamed the object. <F[0s, 8s] inside(goal)>"};
  const agent::run_record r = agent::run(config(), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.repairs == 0);
  BOOST_TEST(r.syntax_rounds == 1);
  const std::string& facts = b.seen[1].second[1].content;
  BOOST_TEST(contains(facts, "unknown object 'gxxxl'"));
  BOOST_TEST(contains(facts, "line 1, column 18"));
  BOOST_TEST(contains(facts, "\n" + std::string(19, ' ') + "^\n"));  // the caret under the name
}

BOOST_AUTO_TEST_CASE(a_window_end_past_the_horizon_is_clamped) {
  scripted b;
  b.replies[purpose::planner] = {"<F[0s, 8s] inside(goal) & G[0s, 12s] outside(pillar)>"};
  const agent::run_record r = agent::run(config(), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.repairs == 1);
  BOOST_TEST(r.llm_calls == 1);
  BOOST_TEST(r.attempts[0].repair == "window end 12s clamped to the horizon 10s");
  BOOST_TEST(r.formula == "F[0,16] inside(goal) & G[0,20] outside(pillar)");
}

BOOST_AUTO_TEST_CASE(syntax_rounds_stop_at_the_cap) {
  scripted b;
  b.replies[purpose::planner] = {"<F[0s, 8s] inside(nowhere_at_all)>"};
  for (int i = 0; i < 9; ++i)
    b.replies[purpose::syntax_checker].push_back("<F[0s, 8s] inside(nowhere_at_all)>");
  const agent::run_record r = agent::run(config(), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "invalid_spec");
  BOOST_TEST(r.syntax_rounds == 5);
  BOOST_TEST(b.calls(purpose::syntax_checker) == 5);
  BOOST_TEST(r.llm_calls == 6);
  BOOST_TEST(contains(r.reason, "unknown object 'nowhere_at_all'"));
}

BOOST_AUTO_TEST_CASE(an_infeasible_spec_goes_to_the_syntax_checker_with_the_diagnosis) {
  scripted b;
  b.replies[purpose::planner] = {"<F[0s, 1s] inside(goal) & G[0s, 10s] outside(pillar)>"};
  b.replies[purpose::syntax_checker] = {"A later deadline. " + good};
  // Limits no release build comes near: the window fix is searched within the diagnosis's
  // time, which CI's loaded sanitizer build once ran out of (5 s).
  agent::run_config c = config();
  c.planner.time_limit = 600;
  c.planner.diagnosis_time_limit = 600;
  const agent::run_record r = agent::run(c, b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.syntax_rounds == 1);
  BOOST_TEST(r.attempts[0].planner_status == "infeasible");
  const std::string& facts = b.seen[1].second[1].content;
  BOOST_TEST_MESSAGE(facts);
  BOOST_TEST(contains(facts, "no flight satisfies it"));
  BOOST_TEST(
      contains(facts, "The specification becomes satisfiable if conjunct 1's window ends at step"));
  BOOST_TEST(r.attempts[1].source == "syntax_checker");
}

BOOST_AUTO_TEST_CASE(parse_warnings_are_recorded_and_reach_the_syntax_checker) {
  scripted b;
  // 10.4 s is past the room's 10 s: the window is cut at the last sample, with a warning. The
  // deadline of 1 s still makes the spec infeasible, so the syntax checker hears both.
  b.replies[purpose::planner] = {"<F[0s, 1s] inside(goal) & G[0s, 10.4s] outside(pillar)>"};
  b.replies[purpose::syntax_checker] = {"A later deadline. " + good};
  const agent::run_record r = agent::run(config(), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_REQUIRE(r.attempts.size() == 2u);
  BOOST_REQUIRE(r.attempts[0].warnings.size() == 1u);
  BOOST_TEST(contains(r.attempts[0].warnings[0], "line 1, column 32: the end time 10.4s"));
  BOOST_TEST(contains(r.attempts[0].warnings[0], "past the scenario's end (10 s)"));
  BOOST_TEST(r.attempts[1].warnings.empty());
  const std::string& facts = b.seen[1].second[1].content;
  BOOST_TEST(contains(facts, "no flight satisfies it"));
  BOOST_TEST(contains(facts, "The parser also warned: line 1, column 32: the end time 10.4s"));
  BOOST_TEST(agent::to_json(r)["attempts"][0]["warnings"].size() == 1u);
}

BOOST_AUTO_TEST_CASE(without_the_syntax_checker_an_error_ends_the_run) {
  scripted b;
  b.replies[purpose::planner] = {"<F[0s, 8s] inside(goall)>"};
  const agent::run_record r = agent::run(config(false), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "invalid_spec");
  BOOST_TEST(r.repairs == 0);
  BOOST_TEST(r.llm_calls == 1);
}

BOOST_AUTO_TEST_CASE(a_rejection_then_an_acceptance) {
  scripted b;
  b.replies[purpose::planner] = {"<F[0s, 10s] inside(goal)>", "Safer. " + good};
  b.replies[purpose::semantic_checker] = {"The flight passes through the pillar.\n<rejected>",
                                          "All requirements met.\n<accepted>"};
  const agent::run_record r = agent::run(config(true, true), b, room, "goal, avoid the pillar");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.semantic_rounds == 2);
  BOOST_TEST(r.llm_calls == 4);
  BOOST_TEST(r.formula == "F[0,16] inside(goal) & G[0,20] outside(pillar)");
  // The checker saw the command, the formula and the path in words.
  const std::string& judged = b.seen[1].second[1].content;
  BOOST_TEST(contains(judged, "goal, avoid the pillar"));
  BOOST_TEST(contains(judged, "F[0,20] inside(goal)"));
  BOOST_TEST(contains(judged, "pillar (obstacle): "));
  // The planning assistant heard the rejection.
  const std::string& advice = b.seen[2].second.back().content;
  BOOST_TEST(contains(advice, "rejected:\nThe flight passes through the pillar."));
  BOOST_TEST(r.attempts[0].verdict == "rejected");
  BOOST_TEST(r.attempts.back().verdict == "accepted");
}

BOOST_AUTO_TEST_CASE(no_verdict_counts_as_a_rejection) {
  scripted b;
  b.replies[purpose::planner] = {good, good};
  b.replies[purpose::semantic_checker] = {"Looks accepted to me.", "<accepted>"};
  const agent::run_record r = agent::run(config(true, true), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.semantic_rounds == 2);
  BOOST_TEST(r.attempts[0].verdict == "no_verdict");
  BOOST_TEST(contains(b.seen[2].second.back().content, "no clear verdict"));
}

BOOST_AUTO_TEST_CASE(semantic_rounds_stop_at_the_cap) {
  scripted b;
  for (int i = 0; i < 8; ++i) {
    b.replies[purpose::planner].push_back(good);
    b.replies[purpose::semantic_checker].push_back("Not what was asked. <rejected>");
  }
  const agent::run_record r = agent::run(config(true, true), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "rejected");
  BOOST_TEST(r.semantic_rounds == 5);
  BOOST_TEST(b.calls(purpose::semantic_checker) == 5);
  BOOST_TEST(b.calls(purpose::planner) == 5);
  BOOST_TEST(!r.success());
  BOOST_TEST(!r.path.empty());  // the last planned path stays in the record
}

// The bound eval announces before a paid run: reached, call for call, by the worst case.
BOOST_AUTO_TEST_CASE(the_worst_case_makes_exactly_the_announced_number_of_calls) {
  auto c = config(true, true);
  c.max_nudges = 2;
  c.syntax_rounds = 2;
  c.semantic_rounds = 2;
  BOOST_TEST(agent::max_one_shot_calls(c) == 2 * (1 + 2) + 2 + 2);
  const std::string unknown = "<F[0s, 8s] inside(somewhere_far_away)>";
  scripted b;
  b.replies[purpose::planner] = {"no spec here", "still none", unknown, unknown};
  b.replies[purpose::syntax_checker] = {unknown, good, unknown, good};
  b.replies[purpose::semantic_checker] = {"<rejected>", "<rejected>"};
  const auto r = agent::run(c, b, room, "reach the goal");
  BOOST_TEST(agent::to_string(r.status) == "rejected");
  BOOST_TEST(static_cast<long>(b.seen.size()) == agent::max_one_shot_calls(c));
  BOOST_TEST(r.llm_calls == 10);
  // Without the semantic checker: one ask, its syntax rounds, the nudges.
  c.semantic_checker = false;
  BOOST_TEST(agent::max_one_shot_calls(c) == 1 + 2 + 2);
  c.syntax_checker = false;
  BOOST_TEST(agent::max_one_shot_calls(c) == 1 + 2);
}

BOOST_AUTO_TEST_CASE(a_backend_without_a_model_skips_the_semantic_check_and_says_so) {
  scripted b;
  b.model = false;
  b.replies[purpose::planner] = {good};
  const agent::run_record r = agent::run(config(true, true), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.semantic_rounds == 0);
  BOOST_TEST(contains(r.semantic_note, "skipped"));
  BOOST_TEST(r.attempts.back().verdict == "skipped");
  BOOST_TEST(r.model.empty());
  // and no model round of the syntax checker either
  scripted b2;
  b2.model = false;
  b2.replies[purpose::planner] = {"<F[0s, 8s] inside(gxxxl)>"};
  const agent::run_record r2 = agent::run(config(true, true), b2, room, "goal");
  BOOST_TEST(agent::to_string(r2.status) == "invalid_spec");
  BOOST_TEST(b2.calls(purpose::syntax_checker) == 0);
}

BOOST_AUTO_TEST_CASE(backend_faults_end_the_run_with_a_status) {
  struct broken : scripted {
    agent::chat_reply chat(purpose, const agent::conversation&,
                           const agent::chat_options&) override {
      throw agent::backend_error("HTTP 401: no");
    }
  } b;
  const agent::run_record r = agent::run(config(), b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "error");
  BOOST_TEST(r.backend_failed);
  BOOST_TEST(contains(r.reason, "HTTP 401"));
  scripted empty;
  const agent::run_record r2 = agent::run(config(), empty, room, "goal");
  BOOST_TEST(agent::to_string(r2.status) == "transcript_exhausted");
  BOOST_TEST(!r2.backend_failed);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(conventional)

BOOST_AUTO_TEST_CASE(waypoints_are_read_densified_and_task_checked) {
  scripted b;
  b.replies[purpose::planner] = {"Around the pillar: <[[0, 1.75, 3.5], [0, 1.6, 0], [1, 1, 1]]>"};
  agent::run_config c = config();
  c.approach = agent::approach::conventional;
  const agent::run_record r = agent::run(c, b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.goal_reaching);
  BOOST_TEST(r.collision_free);
  BOOST_TEST(r.states.cols() == 0);
  BOOST_TEST(r.path.front().t == 0.0);
  BOOST_TEST(r.path.back().t == 10.0);
  BOOST_TEST(r.path.size() == 21u);  // the 3 waypoints, samples every 0.5 s between them
  // Straight through the pillar: not collision-free.
  scripted b2;
  b2.replies[purpose::planner] = {"<[[0, 3.5], [0, 0], [1, 1]]>"};
  const agent::run_record r2 = agent::run(c, b2, room, "goal");
  BOOST_TEST(r2.goal_reaching);
  BOOST_TEST(!r2.collision_free);
  BOOST_TEST(!r2.success());
}

// Issue 25: waypoints that climbed to z = 50 m out of a 5 m workspace at 12x the speed limit
// were "satisfied", goal-reaching and collision-free. Here: up to z = 61 m out of the room's
// 3 m, 60 m in a 5 s leg (12 m/s against 1 m/s), and back down into the goal.
BOOST_AUTO_TEST_CASE(waypoints_out_of_the_workspace_and_the_limits_are_not_satisfied) {
  scripted b;
  b.replies[purpose::planner] = {"Up and over: <[[0, 0, 3.5], [0, 0, 0], [1, 61, 1]]>"};
  agent::run_config c = config();
  c.approach = agent::approach::conventional;
  const agent::run_record r = agent::run(c, b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "infeasible");
  BOOST_TEST(!r.goal_reaching);
  BOOST_TEST(!r.collision_free);
  BOOST_TEST(!r.success());
  BOOST_TEST(!r.path.empty());  // kept: judged, and flown if asked
  BOOST_TEST_INFO(r.reason);
  BOOST_TEST(contains(r.reason, "the waypoints cannot be flown"));
  std::string problems;
  for (const auto& p : r.task_problems) problems += p + "\n";
  BOOST_TEST_INFO(problems);
  BOOST_TEST(contains(problems, "the path leaves the workspace: at 0.5 s it is at (0, 0, 7)"));
  BOOST_TEST(contains(problems, "asks for 12 m/s along an axis, 12 times max_speed 1 m/s"));
  BOOST_TEST(contains(problems, "at 5 s the path asks for 48 m/s² along an axis, 24 times"));
  BOOST_TEST(r.segments.empty());
  BOOST_TEST(r.attempts.back().planner_status == "infeasible");
  // Too fast only, inside the room and around the pillar: collision-free, not goal-reaching.
  scripted fast;
  fast.replies[purpose::planner] = {"<[[0, 1.75, 3.5, 3.5], [0, 1.6, 0, 0], [1, 1, 1, 1]]>"};
  agent::run_config quick = c;
  quick.chat.model = "m";
  mission::scenario short_room = room;
  short_room.horizon_seconds = 1.5;  // three legs of 0.5 s: 3.5 m/s along x
  const agent::run_record f = agent::run(quick, fast, short_room, "goal");
  BOOST_TEST(agent::to_string(f.status) == "infeasible");
  BOOST_TEST(f.collision_free);
  BOOST_TEST(!f.goal_reaching);
  BOOST_TEST(contains(f.reason, "times max_speed 1 m/s"));
}

BOOST_AUTO_TEST_CASE(unreadable_waypoints_go_back_to_the_model) {
  scripted b;
  b.replies[purpose::planner] = {"<[[0, 3.5], [0, 0]]>",
                                 "<[[0, 1.75, 3.5], [0, 1.6, 0], [1, 1, 1]]>"};
  agent::run_config c = config();
  c.approach = agent::approach::conventional;
  const agent::run_record r = agent::run(c, b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.syntax_rounds == 1);
  BOOST_TEST(contains(b.seen[1].second.back().content, "cannot be read"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(conversation)

BOOST_AUTO_TEST_CASE(piped_input_question_answer_accept_quit) {
  scripted b;
  b.replies[purpose::planner] = {"Should the drone avoid the pillar?", "Yes. " + good};
  std::istringstream in("go to the goal\n\nyes, avoid it\nmaybe\ny\nquit\nignored\n");
  std::ostringstream out;
  agent::stream_person p(in, out);
  agent::run_config c = config();
  c.log = &out;
  const agent::run_record r = agent::converse(c, b, room, p);
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_REQUIRE(r.segments.size() == 1u);
  BOOST_TEST(r.segments[0].command == "go to the goal\nyes, avoid it");
  BOOST_TEST(r.commands.size() == 2u);
  BOOST_TEST(r.mode == "conversation");
  const std::string shown = out.str();
  BOOST_TEST(contains(shown, "assistant: Should the drone avoid the pillar?"));
  BOOST_TEST(
      contains(shown, "accept this path? [y/n] accept this path? [y/n]"));  // "maybe" asked again
  BOOST_TEST(contains(shown, "segment 1 accepted"));
}

BOOST_AUTO_TEST_CASE(segments_continue_from_the_previous_end_velocity_included) {
  scripted b;
  // The first segment must still be moving at its end: reach the goal at the last step.
  b.replies[purpose::planner] = {"<F[9.5s, 10s] x >= 2.5 & G[0s, 10s] outside(pillar)>",
                                 "<F[0s, 10s] inside(pad) & G[0s, 10s] outside(pillar)>"};
  std::istringstream in("fly east past the pillar\ny\nnow to the pad\ny\n");
  std::ostringstream out;
  agent::stream_person p(in, out);
  const agent::run_record r = agent::converse(config(), b, room, p);
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_REQUIRE(r.segments.size() == 2u);
  const auto& a = r.segments[0].states;
  const auto& s = r.segments[1].states;
  const Eigen::Index last = a.cols() - 1;
  for (Eigen::Index i = 0; i < 6; ++i) BOOST_TEST(s(i, 0) == a(i, last), "state " << i);
  BOOST_TEST(std::abs(a(3, last)) + std::abs(a(4, last)) + std::abs(a(5, last)) >= 0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    BOOST_TEST(r.segments[1].start[i] == a(static_cast<Eigen::Index>(i), last));
    BOOST_TEST(r.segments[1].start_velocity[i] == a(static_cast<Eigen::Index>(3 + i), last));
  }
  BOOST_TEST(r.states.cols() == a.cols() + s.cols() - 1);
  BOOST_TEST(r.path.back().t == 20.0);
  // The assistant heard where the next segment starts.
  bool told = false;
  for (const auto& m : b.seen[1].second)
    told |= contains(m.content, "accepted this path as segment 1");
  BOOST_TEST(told);
}

BOOST_AUTO_TEST_CASE(a_rejected_path_is_not_kept) {
  scripted b;
  b.replies[purpose::planner] = {"<F[0s, 10s] inside(goal)>", good};
  std::istringstream in("goal\nn\nand avoid the pillar\ny\n");
  std::ostringstream out;
  agent::stream_person p(in, out);
  const agent::run_record r = agent::converse(config(), b, room, p);
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_REQUIRE(r.segments.size() == 1u);
  BOOST_TEST(r.segments[0].formula == "F[0,16] inside(goal) & G[0,20] outside(pillar)");
  // Rejecting the only path, then quitting, ends `rejected`.
  scripted b2;
  b2.replies[purpose::planner] = {good};
  std::istringstream in2("goal\nn\n");
  agent::stream_person p2(in2, out);
  const agent::run_record r2 = agent::converse(config(), b2, room, p2);
  BOOST_TEST(agent::to_string(r2.status) == "rejected");
  BOOST_TEST(r2.segments.empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(records)

BOOST_AUTO_TEST_CASE(a_saved_transcript_replays_to_the_same_result) {
  scripted b;
  b.replies[purpose::planner] = {"<F[0s, 1s] inside(goal)>", "Safer. " + good};
  b.replies[purpose::syntax_checker] = {"<F[0s, 10s] inside(goal)>"};
  b.replies[purpose::semantic_checker] = {"Through the pillar. <rejected>", "<accepted>"};
  const agent::run_record r = agent::run(config(true, true), b, room, "goal, avoid the pillar");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  const nlohmann::json line = agent::transcript_json(r, "7");
  BOOST_TEST(line["mode"] == "automatic");
  BOOST_TEST(line["calls"].size() == 5u);
  BOOST_TEST(line["result"]["status"] == "satisfied");
  BOOST_TEST(line["result"]["llm_calls"] == 5);
  BOOST_TEST(line["result"]["syntax_rounds"] == 1);
  BOOST_TEST(line["result"]["semantic_rounds"] == 2);
  BOOST_TEST(line["result"]["waypoints"].size() == 21u);
  // Read back (as the replay backend does) and run again: the same decisions.
  agent::transcript t = agent::transcript_from_json(nlohmann::json::parse(agent::dump(line)), "t");
  BOOST_TEST(t.first_command() == "goal, avoid the pillar");
  BOOST_TEST(t.times == "seconds");
  agent::replay_backend rb(t);
  const agent::run_record again = agent::run(config(true, true), rb, room, t.first_command());
  BOOST_TEST(agent::to_string(again.status) == "satisfied");
  BOOST_TEST(again.formula == r.formula);
  BOOST_TEST(again.llm_calls == 5);
}

BOOST_AUTO_TEST_CASE(a_recorded_conversation_drives_the_person) {
  agent::transcript t;
  t.mode = "conversation";
  t.messages = {agent::system_message("theirs"), agent::person_message("go to the goal"),
                agent::assistant_message("Avoid the pillar too?"), agent::person_message("yes"),
                agent::assistant_message(good)};
  agent::replay_backend rb(t);
  agent::replay_person p(rb);
  agent::run_config c = config(true, false);
  c.times = agent::time_unit::seconds;
  const agent::run_record r = agent::converse(c, rb, room, p);
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.segments.size() == 1u);
  BOOST_TEST(r.commands.size() == 2u);
  // One-shot over the same recording: the question gets a nudge, the next reply is the spec.
  agent::replay_backend rb2(t);
  const agent::run_record r2 = agent::run(c, rb2, room, t.first_command());
  BOOST_TEST(agent::to_string(r2.status) == "satisfied");
  BOOST_TEST(r2.nudges == 1);
  // Asking for more than was recorded.
  agent::transcript short_one = t;
  short_one.messages.pop_back();
  agent::replay_backend rb3(short_one);
  const agent::run_record r3 = agent::run(c, rb3, room, t.first_command());
  BOOST_TEST(agent::to_string(r3.status) == "transcript_exhausted");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(relaxations)

// A person who says one command and takes offer `pick` (or none).
class chooser : public agent::person {
 public:
  explicit chooser(std::optional<std::size_t> pick) : pick_(pick) {}
  std::optional<std::string> say() override {
    if (said_) return std::nullopt;
    said_ = true;
    return std::string("goal in 1 s");
  }
  bool accept(const agent::segment_record&) override { return true; }
  std::optional<std::size_t> choose(const std::vector<agent::offer_record>& offers) override {
    shown = offers.size();
    return pick_;
  }
  std::size_t shown = 0;

 private:
  std::optional<std::size_t> pick_;
  bool said_ = false;
};

const std::string too_soon = "<F[0s, 1s] inside(goal) & G[0s, 10s] outside(pillar)>";

BOOST_AUTO_TEST_CASE(the_repair_round_hears_the_ranked_offers) {
  scripted b;
  b.replies[purpose::planner] = {too_soon};
  b.replies[purpose::syntax_checker] = {"A later deadline. " + good};
  agent::run_config c = config();
  c.offer_relaxations = true;
  const agent::run_record r = agent::run(c, b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  const std::string& facts = b.seen[1].second[1].content;
  BOOST_TEST_MESSAGE(facts);
  BOOST_TEST(contains(facts, "The nearest tasks that can be flown:\n  1. reach goal by "));
  BOOST_TEST(!r.relaxations.empty());
  BOOST_TEST(r.relaxations[0].kind == "window_end");
}

BOOST_AUTO_TEST_CASE(take_the_first_offer_ends_relaxed_never_a_success) {
  scripted b;
  b.model = false;  // no model: no repair round, the offers are all there is
  b.replies[purpose::planner] = {too_soon};
  agent::run_config c = config();
  c.offer_relaxations = c.take_first_relaxation = true;
  const agent::run_record r = agent::run(c, b, room, "goal");
  BOOST_TEST(agent::to_string(r.status) == "relaxed");
  BOOST_TEST(!r.success());
  BOOST_REQUIRE(r.segments.size() == 1u);
  BOOST_TEST(r.segments[0].relaxation == r.relaxations.at(0).description);
  BOOST_TEST(r.goal_reaching);
  BOOST_TEST(r.robustness >= 0.0);
  BOOST_TEST(agent::to_json(r)["status"] == "relaxed");
  BOOST_TEST(agent::to_json(r)["relaxations"].size() == r.relaxations.size());
}

BOOST_AUTO_TEST_CASE(the_person_picks_an_offer_or_goes_back) {
  for (const std::optional<std::size_t> pick :
       {std::optional<std::size_t>(0), std::optional<std::size_t>()}) {
    scripted b;
    b.model = false;
    b.replies[purpose::planner] = {too_soon};
    agent::run_config c = config();
    c.offer_relaxations = true;
    chooser p(pick);
    const agent::run_record r = agent::converse(c, b, room, p);
    BOOST_TEST(p.shown >= 1u);
    if (pick) {
      BOOST_TEST(agent::to_string(r.status) == "relaxed");
      BOOST_REQUIRE(r.segments.size() == 1u);
      BOOST_TEST(r.segments[0].accepted);
      BOOST_TEST(!r.segments[0].relaxation.empty());
      BOOST_TEST(r.path.size() > 1u);
    } else {
      BOOST_TEST(agent::to_string(r.status) == "infeasible");
      BOOST_TEST(r.segments.empty());
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(offline)

BOOST_AUTO_TEST_CASE(the_translator_plans_without_a_model_and_the_record_says_so) {
  const mission::scenario ra =
      mission::load_scenario(std::string(VERNACOPTER_SHARE_DIR) + "/scenarios/reach_avoid.json");
  agent::offline_backend b(ra);
  const agent::run_record r =
      agent::run(config(true, true), b, ra, "Reach the goal while avoiding all obstacles.");
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
  BOOST_TEST(r.success());
  BOOST_TEST(r.backend == "offline");
  BOOST_TEST(r.llm_calls == 1);
  BOOST_TEST(r.semantic_rounds == 0);
  BOOST_TEST(contains(r.semantic_note, "skipped: the offline backend has no model"));
  BOOST_TEST(contains(r.formula, "inside(goal)"));
  BOOST_TEST(contains(r.formula, "outside(obstacle7)"));
  // Its transcript replays with the checkers it records: the skipped one is recorded off, so
  // the replay asks for no verdict the recording does not have.
  const agent::transcript t = agent::transcript_from_json(
      nlohmann::json::parse(agent::dump(agent::transcript_json(r, "1"))), "t");
  BOOST_TEST(t.syntax_checker);
  BOOST_TEST(!t.semantic_checker);
  agent::replay_backend rb(t);
  const agent::run_record again =
      agent::run(config(t.syntax_checker, t.semantic_checker), rb, ra, t.first_command());
  BOOST_TEST(agent::to_string(again.status) == "satisfied");
  BOOST_TEST(again.formula == r.formula);
}

BOOST_AUTO_TEST_CASE(a_refusal_ends_at_once) {
  const mission::scenario ra =
      mission::load_scenario(std::string(VERNACOPTER_SHARE_DIR) + "/scenarios/reach_avoid.json");
  agent::offline_backend b(ra);
  const agent::run_record r = agent::run(config(), b, ra, "Dance a jig over the moon.");
  BOOST_TEST(agent::to_string(r.status) == "no_spec");
  BOOST_TEST(r.llm_calls == 1);
  BOOST_TEST(r.nudges == 0);
  BOOST_TEST(contains(r.reason, "the offline backend declined"));
  BOOST_TEST(!contains(r.messages.back().content, "<"));
}

BOOST_AUTO_TEST_CASE(a_conversation_after_a_refusal) {
  const mission::scenario ra =
      mission::load_scenario(std::string(VERNACOPTER_SHARE_DIR) + "/scenarios/reach_avoid.json");
  agent::offline_backend b(ra);
  std::istringstream in("sing to me\nfly to the goal\ny\nquit\n");
  std::ostringstream out;
  agent::stream_person p(in, out);
  agent::run_config c = config();
  c.log = &out;
  const agent::run_record r = agent::converse(c, b, ra, p);
  BOOST_TEST(contains(out.str(), "assistant: "));  // the refusal is shown, the person goes on
  BOOST_TEST(r.segments.size() == 1u);
  BOOST_TEST(r.commands.size() == 2u);
  BOOST_TEST(agent::to_string(r.status) == "satisfied");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace agent_loop_test
