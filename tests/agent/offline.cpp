// The offline backend's translator (include/vernacopter/translate/) where it meets the planner
// and the agent loop: the paper's two commands planned to goal-reaching and collision-free
// paths, a planner cross-check on a few commands of the test set, the reply as a model's
// reply, and the refusals' details. The test sets themselves are measured by
// tests/translate/translate.cpp.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <string>
#include <vernacopter/agent/extract.hpp>
#include <vernacopter/agent/offline_backend.hpp>
#include <vernacopter/mission/task_check.hpp>
#include <vernacopter/translate/translate.hpp>

#include "translate_set.hpp"

namespace agent_offline_test {

namespace agent = vernacopter::agent;
namespace plan = vernacopter::plan;
namespace mission = vernacopter::mission;
namespace stl = vernacopter::stl;
namespace tr = vernacopter::translate;
namespace ts = translate_set;
namespace fs = std::filesystem;

namespace {

using ts::scenes;
const std::vector<ts::row>& rows() {
  static const auto r = ts::load(fs::path(VERNACOPTER_TEST_DATA_DIR) / "translate/commands.tsv");
  return r;
}
const mission::scenario& scene(const std::string& n) {
  return scenes().at(n);
}

/// The words of the command that `t` marks unread, joined by '|'.
std::string unread_words(const std::string& command, const tr::translation& t) {
  std::string out;
  for (const auto& u : t.unread) {
    BOOST_TEST_REQUIRE(u.begin < u.end);
    BOOST_TEST_REQUIRE(u.end <= command.size());
    if (!out.empty()) out += '|';  // piecewise: g++ 12 warns falsely (-Wrestrict) on a + chain
    out.append(command, u.begin, u.end - u.begin);
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(offline_translator)

// The treasure hunt's first plan takes seconds in a release build and minutes under the
// sanitizers; there the translation is compared with the text a release build plans.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool sanitized = true;
#else
constexpr bool sanitized = false;
#endif
#else
constexpr bool sanitized = false;
#endif

BOOST_AUTO_TEST_CASE(the_paper_commands_plan_to_successful_paths) {
  const std::string treasure_spec =
      "F[0s,70s] inside(chest) & !inside(chest) U[0s,29.4s] inside(door_key) & "
      "G[0s,70s] outside(NE_inside_wall) & G[0s,70s] outside(south_mid_inside_wall) & G[0s,70s] "
      "outside(north_mid_inside_wall) & G[0s,70s] outside(west_inside_wall) & G[0s,70s] "
      "outside(above_door_wall) & outside(door) U[0s,70s] inside(door_key) & G[0s,70s] "
      "inside(room_bounds)";
  for (const char* name : {"reach_avoid", "treasure_hunt"}) {
    BOOST_TEST_CONTEXT(name) {
      const auto& s = scene(name);
      BOOST_TEST_REQUIRE(!s.command.empty());
      const tr::translation t = tr::translate(s.command, s);
      BOOST_TEST_REQUIRE(!t.refused, t.reason);
      if (s.name == "treasure_hunt") {
        BOOST_TEST(t.spec_text == treasure_spec);
        if (sanitized) continue;
      }
      plan::options o;
      o.first_plan_only = true;
      o.time_limit = 120;
      const plan::result r = plan::solve(s, *t.spec, o);
      BOOST_TEST_REQUIRE((r.status == plan::status::satisfied), plan::to_string(r.status));
      const mission::task_report tasks = mission::check_tasks(r.path(), s);
      BOOST_TEST(tasks.goal_reaching, tasks.text());
      BOOST_TEST(tasks.collision_free, tasks.text());
    }
  }
}

BOOST_AUTO_TEST_CASE(plans_of_intended_and_translated_specs_satisfy_each_other) {
  plan::options o;
  o.first_plan_only = true;
  o.time_limit = 30;
  o.diagnose = false;
  const std::vector<std::string> picked = {
      "Get to the goal by 20 s and stay there for at least 3 seconds.",
      "Avoid obstacle 1 until you reach the goal.",
      "The door is locked until you get the key. Go to the chest.",
      "Reach the pickup zone within 20 s, then the dropoff zone within 35 s.",
  };
  int checked = 0;
  for (const auto& r : rows()) {
    if (std::find(picked.begin(), picked.end(), r.command) == picked.end()) continue;
    BOOST_TEST_CONTEXT(r.command) {
      const auto& s = scene(r.scenario);
      const auto t = tr::translate(r.command, s);
      BOOST_TEST_REQUIRE(!t.refused);
      const auto c = ts::cross_check(s, ts::intended(r, s), *t.spec, o);
      BOOST_TEST(c.planned_intended);
      BOOST_TEST(c.planned_translation);
      BOOST_TEST(c.intended_plan_ok, c.rho_of_intended_plan);
      BOOST_TEST(c.translation_plan_ok, c.rho_of_translation_plan);
      ++checked;
    }
  }
  BOOST_TEST(checked == static_cast<int>(picked.size()));
}

BOOST_AUTO_TEST_CASE(unread_words_are_named) {
  const auto& ra = scene("reach_avoid");
  std::string c = "Do a backflip.";
  auto t = tr::translate(c, ra);
  BOOST_TEST(t.refused);
  BOOST_TEST(unread_words(c, t) == "Do a backflip");
  c = "Reach the goal quickly and avoid obstacle 2.";
  t = tr::translate(c, ra);
  BOOST_TEST(t.refused);
  BOOST_TEST(unread_words(c, t) == "quickly");
  BOOST_TEST(t.reason.find("I could not read 'quickly'") != std::string::npos);
  BOOST_CHECK_THROW(agent::extract_spec(t.text), agent::extract_error);
}

BOOST_AUTO_TEST_CASE(refusals_say_why) {
  const auto& ra = scene("reach_avoid");
  const auto& th = scene("treasure_hunt");
  auto why = [](const std::string& c, const mission::scenario& s) {
    const auto t = tr::translate(c, s);
    BOOST_TEST(t.refused, c);
    return t.reason;
  };
  BOOST_TEST(why("Reach the goal within 30 seconds.", ra).find("past the end of the flight") !=
             std::string::npos);
  BOOST_TEST(why("Avoid the wall.", th).find("could be NE_inside_wall") != std::string::npos);
  BOOST_TEST(why("Avoid the wall.", th).find("A question: which one?") != std::string::npos);
  BOOST_TEST(why("Reach the goal within 20.", ra).find("needs its unit") != std::string::npos);
  BOOST_TEST(why("Reach the goal and avoid the goal.", ra).find("to be avoided") !=
             std::string::npos);
  BOOST_TEST(why("Stay below 0.3 m.", ra).find("starts beyond the limit") != std::string::npos);
  BOOST_TEST(why("Go to the key, then the chest, then return to the key.", th).find("loops") !=
             std::string::npos);
  BOOST_TEST(
      why("Reach the goal, then avoid obstacle 1.", ra).find("'then' before a restriction") !=
      std::string::npos);
  BOOST_TEST(why("", ra).find("empty") != std::string::npos);
  BOOST_TEST(why("   \n ", ra).find("empty") != std::string::npos);
  BOOST_TEST(why(std::string(70000, 'a'), ra).find("limit") != std::string::npos);
  BOOST_TEST(why("Go near the goal.", ra).find("needs a distance") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(numbers_units_and_names) {
  const auto& th = scene("treasure_hunt");
  const auto& wh = scene("warehouse");
  auto spec = [](const std::string& c, const mission::scenario& s) {
    const auto t = tr::translate(c, s);
    BOOST_TEST(!t.refused, c << ": " << t.reason);
    return t.spec_text;
  };
  BOOST_TEST(spec("Reach the key within half a minute.", th) == "F[0s,29.4s] inside(door_key)");
  BOOST_TEST(spec("Reach the key within thirty seconds.", th) == "F[0s,29.4s] inside(door_key)");
  BOOST_TEST(spec("Reach the key within 0.5 minutes.", th) == "F[0s,29.4s] inside(door_key)");
  BOOST_TEST(spec("Reach the key within twenty-five seconds.", th) ==
             "F[0s,24.5s] inside(door_key)");
  BOOST_TEST(spec("Reach the key within 1 min.", th) == "F[0s,59.5s] inside(door_key)");
  BOOST_TEST(spec("Never fly higher than 250 cm.", th) == "G[0s,70s] (z <= 2.5)");
  BOOST_TEST(spec("Avoid obstacle4.", scene("reach_avoid")) == "G[0s,24.5s] outside(obstacle4)");
  BOOST_TEST(spec("Avoid obstacle four.", scene("reach_avoid")) ==
             "G[0s,24.5s] outside(obstacle4)");
  BOOST_TEST(spec("Avoid NE_inside_wall.", th) == "G[0s,70s] outside(NE_inside_wall)");
  BOOST_TEST(spec("Avoid the ne inside wall.", th) == "G[0s,70s] outside(NE_inside_wall)");
  BOOST_TEST(spec("Go to the pickup.", wh) == "F[0s,40s] inside(pickup_zone)");
  BOOST_TEST(spec("Go to the gate.", wh) == "F[0s,40s] inside(loading_gate)");
  BOOST_TEST(spec("Stay in the room.", wh) == "G[0s,40s] inside(warehouse)");
  BOOST_TEST(spec("Go to the pikcup zone.", wh) == "F[0s,40s] inside(pickup_zone)");  // a typo
  // A stay lasts at least what was said: 5 s at dt = 0.8 s is 6.25 steps, so 7 (5.6 s), and
  // it ends by the end of the flight: arrival by 40 - 5 = 35 s, step 43 (34.4 s), 43 + 7 ≤ 50.
  BOOST_TEST(spec("Hover in the pickup zone for 5 seconds.", wh) ==
             "F[0s,34.4s] G[0s,5.6s] inside(pickup_zone)");
}

BOOST_AUTO_TEST_CASE(the_reply_reads_like_a_model_reply) {
  const auto& s = scene("reach_avoid");
  const auto t = tr::translate("Reach the goal while avoiding all obstacles.", s);
  BOOST_TEST_REQUIRE(!t.refused);
  BOOST_TEST(t.explanation.size() == 8u);  // the goal, and each of seven obstacles
  BOOST_TEST(t.explanation[0] == "Go to goal.");
  BOOST_TEST(t.explanation[1] == "Avoid obstacle1.");
  BOOST_TEST(t.text.find(t.explanation[1]) != std::string::npos);
  BOOST_TEST(t.text.ends_with("<" + t.spec_text + ">"));
  BOOST_TEST(agent::extract_spec(t.text).spec == t.spec_text);
  // Deterministic.
  BOOST_TEST(tr::translate("Reach the goal while avoiding all obstacles.", s).text == t.text);
  // The backend answers with that reply.
  agent::offline_backend b(s);
  agent::conversation m;
  agent::message msg;
  msg.role = agent::role::user;
  msg.origin = agent::origin::person;
  msg.content = "Reach the goal while avoiding all obstacles.";
  m.push_back(msg);
  const auto r = b.chat(agent::purpose::planner, m, {});
  BOOST_TEST(!r.refused);
  BOOST_TEST(r.text == t.text);
}

// A task that cannot be flown is no refusal: the reply keeps the spec (the loop plans it and
// offers the nearest plan) and says why before it, so that the conversation says it first.
BOOST_AUTO_TEST_CASE(a_task_that_cannot_be_flown_is_said_before_the_spec) {
  const auto& s = scene("reach_avoid");
  agent::offline_backend b(s);
  agent::conversation m;
  agent::message msg;
  msg.role = agent::role::user;
  msg.origin = agent::origin::person;
  msg.content = "Reach the goal in 10 seconds.";  // 7.6 m away, 4.9 m at 0.5 m/s by then
  m.push_back(msg);
  const auto r = b.chat(agent::purpose::planner, m, {});
  BOOST_TEST(!r.refused);
  BOOST_TEST(agent::extract_spec(r.text).spec == "F[0s,9.8s] inside(goal)");
  const auto why = r.text.find("This cannot be flown as asked: 'goal' is 7.6 m from the start");
  BOOST_TEST(why != std::string::npos, r.text);
  BOOST_TEST(why < r.text.find('<'));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace agent_offline_test
