#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace mission_scenario_test {

namespace vp = vernacopter::mission;
namespace fs = std::filesystem;

namespace {

const char* minimal = R"({
  "name": "tiny",
  "start": [0, 0, 1],
  "horizon_s": 25.0,
  "dt": 0.7,
  "max_speed": 0.5,
  "max_acceleration": 10,
  "workspace": [-5, 5, -5, 5, 0, 5],
  "objects": [
    {"name": "goal", "role": "goal", "box": [1, 2, 1, 2, 1, 2]},
    {"name": "wall", "role": "obstacle", "box": [-1, 0.5, 2, 3, 0, 3]}
  ]
})";

/// The message of the scenario_error that parsing `text` raises ("" if none).
std::string error_of(const std::string& text) {
  try {
    vp::parse_scenario(text, "t.json");
  } catch (const vp::scenario_error& e) {
    return e.what();
  }
  return "";
}

/// `minimal` with the first occurrence of `from` replaced by `to`.
std::string edit(const std::string& from, const std::string& to) {
  std::string s = minimal;
  auto p = s.find(from);
  BOOST_REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

void check_error(const std::string& text, const std::string& expected) {
  std::string msg = error_of(text);
  BOOST_TEST_INFO("message: " << msg);
  BOOST_TEST(msg.find(expected) != std::string::npos);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(scenario)

BOOST_AUTO_TEST_CASE(parses_minimal_file_with_defaults) {
  auto s = vp::parse_scenario(minimal, "t.json");
  BOOST_TEST(s.name == "tiny");
  BOOST_TEST(s.title == "tiny");
  BOOST_TEST(s.command == "");
  BOOST_TEST(s.start[2] == 1.0);
  BOOST_TEST(s.start_velocity[0] == 0.0);
  BOOST_TEST(s.dt == 0.7);
  BOOST_TEST(s.steps() == 35);  // 25 / 0.7 = 35.71
  BOOST_REQUIRE(s.objects.size() == 2u);
  BOOST_TEST(s.objects[1].name == "wall");
  BOOST_TEST((s.objects[1].role == vp::role::obstacle));
  BOOST_TEST(s.objects[1].box.xmax == 0.5);
  BOOST_TEST(s.box("goal").zmin == 1.0);
  BOOST_TEST(s.find("nope") == nullptr);
  auto boxes = s.boxes();
  BOOST_REQUIRE(boxes.size() == 2u);
  BOOST_TEST(boxes[0].first == "goal");
  BOOST_TEST(boxes[1].second.ymin == 2.0);
  auto scene = s.scene();
  BOOST_REQUIRE(scene.size() == 2u);
  BOOST_TEST(scene.objects()[1].name == "wall");
  BOOST_TEST((*scene.find("goal") == s.box("goal")));
  BOOST_TEST(s.with_role(vp::role::goal).size() == 1u);
  BOOST_TEST(s.with_role(vp::role::key).empty());
}

BOOST_AUTO_TEST_CASE(aliases_name_the_same_object_and_print_as_its_name) {
  const auto s = vp::parse_scenario(
      edit(R"("name": "wall", "role": "obstacle",)",
           R"("name": "wall", "aliases": ["old_wall", "barrier"], "role": "obstacle",)"),
      "t.json");
  BOOST_REQUIRE(s.objects[1].aliases.size() == 2u);
  BOOST_TEST(s.find("barrier") == &s.objects[1]);
  BOOST_TEST((s.box("old_wall") == s.box("wall")));
  const auto f =
      vernacopter::stl::parse("G[0,35] outside(old_wall) & F[0,35] inside(goal)", s.scene());
  BOOST_TEST(vernacopter::stl::to_string(f, s.scene()) ==
             "G[0,35] outside(wall) & F[0,35] inside(goal)");
  const auto rename = [](const std::string& aliases) {
    return edit(R"("name": "wall", "role": "obstacle",)",
                R"("name": "wall", "aliases": )" + aliases + R"(, "role": "obstacle",)");
  };
  check_error(rename(R"(["goal"])"), "t.json: objects[1].aliases[0]: duplicate object name 'goal'");
  check_error(rename(R"(["wall"])"), "objects[1].aliases[0]: duplicate object name 'wall'");
  check_error(rename(R"(["a", "a"])"), "objects[1].aliases[1]: duplicate object name 'a'");
  check_error(rename(R"(["2nd"])"), "objects[1].aliases[0]: '2nd' is not an identifier");
  check_error(rename(R"("old_wall")"), "objects[1].aliases: expected an array, found string");
  check_error(rename(R"([7])"), "objects[1].aliases[0]: expected a string, found number");
}

BOOST_AUTO_TEST_CASE(the_treasure_hunt_knows_the_original_name_of_its_bounds) {
  // Some of the original experiments' prompts called room_bounds region_bounds (transcripts
  // 39, 40, 59 and 60 of the shared corpus), and the model's specs use that name.
  const auto s =
      vp::load_scenario(fs::path(VERNACOPTER_SHARE_DIR) / "scenarios/treasure_hunt.json");
  const auto f = vernacopter::stl::parse("G[0,100] inside(region_bounds)", s.scene());
  BOOST_TEST(vernacopter::stl::to_string(f, s.scene()) == "G[0,100] inside(room_bounds)");
}

BOOST_AUTO_TEST_CASE(steps_floor_with_float_slack) {
  vp::scenario s;
  s.dt = 0.7;
  for (auto [t, n] : std::vector<std::pair<double, int>>{
           {25.0, 35}, {70.0, 100}, {0.7, 1}, {1.4, 2}, {2.1, 3}, {0.69, 0}, {7.0, 10}}) {
    s.horizon_seconds = t;
    BOOST_TEST_INFO("T = " << t);
    BOOST_TEST(s.steps() == n);
  }
  s.dt = 0.1;
  s.horizon_seconds = 0.3;  // 2.9999999999999996 in binary
  BOOST_TEST(s.steps() == 3);
}

BOOST_AUTO_TEST_CASE(unknown_object_lists_names) {
  auto s = vp::parse_scenario(minimal);
  try {
    (void)s.box("gaol");
    BOOST_FAIL("expected an error");
  } catch (const vp::scenario_error& e) {
    std::string m = e.what();
    BOOST_TEST(m.find("'gaol'") != std::string::npos);
    BOOST_TEST(m.find("goal wall") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(rejects_malformed_files_with_key_path) {
  check_error(edit("[1, 2, 1, 2, 1, 2]", "[1, 2, 2, 1, 1, 2]"),
              "t.json: objects[0].box: y min 2 exceeds y max 1");
  check_error(edit("\"dt\": 0.7,", ""), "t.json: missing key 'dt'");
  check_error(edit("\"max_speed\": 0.5", "\"max_speed\": \"fast\""),
              "max_speed: expected a number, found string");
  check_error(edit("\"max_speed\": 0.5", "\"max_speed\": -1"), "max_speed: must be positive");
  check_error(edit("\"dt\": 0.7", "\"dt\": 1e999"),
              "invalid JSON: number overflow parsing '1e999'");
  check_error(edit("\"dt\": 0.7", "\"dt\": NaN"), "invalid JSON at line 5");
  check_error(edit("\"dt\": 0.7", "\"dt\": 30"), "dt: dt 30 exceeds the horizon 25 s");
  check_error(edit("\"role\": \"obstacle\"", "\"role\": \"wall\""),
              "objects[1].role: unknown role 'wall' (expected one of: goal, obstacle, key, door, "
              "bounds, region)");
  check_error(edit("\"name\": \"wall\"", "\"name\": \"goal\""),
              "objects[1].name: duplicate object name 'goal'");
  check_error(edit("\"name\": \"wall\"", "\"name\": \"the wall\""),
              "objects[1].name: 'the wall' is not an identifier");
  check_error(edit("[1, 2, 1, 2, 1, 2]", "[1, 2, 1, 2, 1]"),
              "objects[0].box: expected 6 numbers, found 5");
  check_error(edit("[1, 2, 1, 2, 1, 2]", "[1, 2, 1, \"x\", 1, 2]"),
              "objects[0].box[3]: expected a number, found string");
  check_error(edit("\"start\": [0, 0, 1]", "\"start\": [0, 0, 9]"),
              "start: the start position lies outside the workspace");
  check_error(edit("\"start\": [0, 0, 1]", "\"start\": [0, 0, 1], \"start_velocity\": [0, 1, 0]"),
              "start_velocity[1]: speed 1 exceeds max_speed 0.5");
  check_error(edit("\"horizon_s\"", "\"horizon\""), "unknown key 'horizon'");
  check_error(edit("{\"name\": \"goal\", \"role\": \"goal\",",
                   "{\"name\": \"goal\", \"role\": \"goal\", \"colour\": 1,"),
              "objects[0]: unknown key 'colour'");
  check_error(edit("\"objects\": [", "\"objects\": 3, \"x\": ["), "unknown key 'x'");
  check_error(edit("{\"name\": \"goal\", \"role\": \"goal\", ", "{\"role\": \"goal\", "),
              "objects[0]: missing key 'name'");
  check_error("[1, 2]", "expected a JSON object at the top level, found array");
  // Issue 14: the parser kept the last of repeated keys silently.
  check_error(edit("\"dt\": 0.7", "\"dt\": 0.7, \"dt\": 7"), "t.json: duplicate key 'dt'");
  check_error("{\"name\": ", "t.json: invalid JSON at line 1");
  check_error(edit("\"workspace\": [-5, 5, -5, 5, 0, 5]", "\"workspace\": {}"),
              "workspace: expected an array of 6 numbers, found object");
}

// Issue 14 item 8 (and its messages): N is capped at load; dt 1e-300 and horizon_s 1e308 said
// "dt exceeds the horizon" (steps() overflowed int) and horizon_s 1e6 was accepted.
BOOST_AUTO_TEST_CASE(caps_the_number_of_steps) {
  check_error(
      edit("\"horizon_s\": 25.0", "\"horizon_s\": 1e6"),
      "t.json: dt: horizon_s / dt = 1428571.4285714286 steps, more than the limit of 10000");
  check_error(edit("\"dt\": 0.7", "\"dt\": 1e-300"), "more than the limit of 10000");
  check_error(edit("\"horizon_s\": 25.0", "\"horizon_s\": 1e308"), "more than the limit of 10000");
  BOOST_TEST(vp::parse_scenario(edit("\"horizon_s\": 25.0", "\"horizon_s\": 7000"), "t").steps() ==
             vp::max_steps);
}

// Issue 25: limits of 1e17 made presolve "prove" a feasible plan infeasible, and a workspace of
// ±1e10 m ended in "an integral LP solution failed verification": magnitudes the planning MILP
// cannot represent are refused, each with its key path and the bound.
BOOST_AUTO_TEST_CASE(refuses_magnitudes_the_planner_cannot_represent) {
  check_error(edit("\"max_speed\": 0.5", "\"max_speed\": 1e17"),
              "t.json: max_speed: 1e+17 is out of range: at most 1e+06 m/s in magnitude");
  check_error(edit("\"max_acceleration\": 10", "\"max_acceleration\": 1e17"),
              "t.json: max_acceleration: 1e+17 is out of range: at most 1e+06 m/s²");
  check_error(edit("[-5, 5, -5, 5, 0, 5]", "[-1e10, 1e10, -1e10, 1e10, -1e10, 1e10]"),
              "t.json: workspace[0]: -1e+10 is out of range: at most 1e+06 m in magnitude");
  check_error(edit("[1, 2, 1, 2, 1, 2]", "[1, 2, 1, 2, 1, 2e6]"),
              "t.json: objects[0].box[5]: 2e+06 is out of range");
  check_error(edit("[-5, 5, -5, 5, 0, 5]", "[-5, 5, -5, 5, 0, 1.5e6]"), "workspace[5]");
  // Exactly at the bounds is accepted (the planner is measured there: tests/plan/planner.cpp).
  const vp::scenario s = vp::parse_scenario(edit("\"max_speed\": 0.5", "\"max_speed\": 1e6"), "t");
  BOOST_TEST(s.max_speed == vp::max_vehicle_limit);
  BOOST_TEST(error_of(edit("[-5, 5, -5, 5, 0, 5]", "[-1e6, 1e6, -1e6, 1e6, 0, 1e6]")) == "");
  BOOST_TEST(error_of(edit("\"max_acceleration\": 10", "\"max_acceleration\": 1e6")) == "");
}

// Issue 14 item 9 and messages: a directory, a symlink loop or an endless file as a scenario
// said "no such scenario file" (or read forever); reads stop at max_scenario_bytes + 1.
BOOST_AUTO_TEST_CASE(scenario_files_that_are_not_files) {
  const fs::path dir = fs::temp_directory_path() / "vernacopter-h14-dir.json";
  fs::create_directories(dir);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const vp::scenario_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::vector<fs::path> none;
  BOOST_TEST(message([&] { vp::find_scenario(dir.string(), none); }).find("is a directory") !=
             std::string::npos);
  BOOST_TEST(message([&] { vp::load_scenario(dir); }).find("is a directory") != std::string::npos);
  const fs::path loop = fs::temp_directory_path() / "vernacopter-h14-loop.json";
  fs::remove(loop);
  fs::create_symlink(loop, loop);
  BOOST_TEST(message([&] {
               vp::find_scenario(loop.string(), none);
             }).find("Too many levels of symbolic links") != std::string::npos);
  fs::remove(loop);
  fs::remove(dir);
  BOOST_TEST(message([&] { vp::load_scenario("/dev/zero"); })
                 .find("/dev/zero: is not a regular file (a pipe, a device or a socket), not a "
                       "scenario file") != std::string::npos);
}

// Issue 14 messages: a NUL in an object name cut the message off there.
BOOST_AUTO_TEST_CASE(control_characters_in_names_are_shown) {
  check_error(edit("\"name\": \"wall\"", "\"name\": \"wa\\u0000ll\""),
              "objects[1].name: 'wa\\x00ll' is not an identifier (letters");
}

BOOST_AUTO_TEST_CASE(paper_scenarios_load) {
  const fs::path dir = fs::path(VERNACOPTER_SHARE_DIR) / "scenarios";
  auto ra = vp::load_scenario(dir / "reach_avoid.json");
  BOOST_TEST(ra.steps() == 35);
  BOOST_TEST(ra.objects.size() == 8u);
  BOOST_TEST(ra.with_role(vp::role::obstacle).size() == 7u);
  auto th = vp::load_scenario(dir / "treasure_hunt.json");
  BOOST_TEST(th.steps() == 100);
  BOOST_TEST(th.objects.front().name == "door_key");
  BOOST_TEST((th.find("room_bounds")->role == vp::role::bounds));
  BOOST_TEST((th.find("door")->role == vp::role::door));
  BOOST_TEST(th.box("chest").xmin == -4.25);
  BOOST_TEST(th.start[0] == 3.0);
}

BOOST_AUTO_TEST_CASE(find_scenario_resolves_names_and_files) {
  const fs::path share = fs::path(VERNACOPTER_SHARE_DIR) / "scenarios";
  const fs::path missing = fs::temp_directory_path() / "vernacopter-no-such-dir";
  std::vector<fs::path> dirs{missing, share};
  BOOST_TEST(vp::find_scenario("treasure_hunt", dirs) == share / "treasure_hunt.json");
  auto file = (share / "reach_avoid.json").string();
  BOOST_TEST(vp::find_scenario(file, dirs) == fs::path(file));
  try {
    vp::find_scenario("treasure_hnt", dirs);
    BOOST_FAIL("expected an error");
  } catch (const vp::scenario_error& e) {
    std::string m = e.what();
    BOOST_TEST(m.find("unknown scenario 'treasure_hnt'") != std::string::npos);
    // Every shipped name, sorted: the paper's two stand side by side among the others.
    BOOST_TEST(m.find("; available: ") != std::string::npos);
    BOOST_TEST(m.find(" reach_avoid treasure_hunt ") != std::string::npos);
  }
  BOOST_CHECK_THROW(vp::find_scenario("nowhere/x.json", dirs), vp::scenario_error);
  BOOST_CHECK_THROW(vp::find_scenario("x", std::vector<fs::path>{missing}), vp::scenario_error);
  BOOST_CHECK_THROW(vp::load_scenario(missing / "a.json"), vp::scenario_error);
}

BOOST_AUTO_TEST_CASE(load_prefixes_file_name) {
  const fs::path f = fs::temp_directory_path() / "vernacopter-h7-bad-scenario.json";
  {
    std::ofstream out(f);
    out << edit("[1, 2, 1, 2, 1, 2]", "[1, 2, 1, 2, 3, 2]");
  }
  try {
    vp::load_scenario(f);
    BOOST_FAIL("expected an error");
  } catch (const vp::scenario_error& e) {
    std::string m = e.what();
    BOOST_TEST(m == f.string() + ": objects[0].box: z min 3 exceeds z max 2");
  }
  fs::remove(f);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace mission_scenario_test
