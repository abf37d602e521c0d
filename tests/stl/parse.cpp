// The specification parser: both syntaxes against the builders, every error with its position,
// the limits, and the round trip parse(to_string(φ)) == φ over thousands of random formulas.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vernacopter/stl.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>

#include "random_formula.hpp"

namespace stl_parse_test {

namespace stl = vernacopter::stl;
using stl::formula;

namespace {

// reach_avoid's goal and first obstacle, and a wall, as in share/scenarios.
const stl::box goal{4.0, 5.0, 4.0, 5.0, 4.0, 5.0};
const stl::box obstacle1{-3.0, -1.0, -0.5, 1.5, 0.5, 2.5};
const stl::box wall{0.0, 0.5, -5.0, -2.5, 0.0, 3.0};

const stl::scene& test_scene() {
  static const stl::scene s{{"goal", goal}, {"obstacle1", obstacle1}, {"wall", wall}};
  return s;
}

stl::parse_options steps35() {
  stl::parse_options o;
  o.horizon = 35;
  o.dt = 0.7;
  return o;
}

formula parse(std::string_view text, stl::parse_options o = steps35()) {
  return stl::parse(text, test_scene(), o);
}

/// The error `text` raises; fails the test if it parses.
stl::parse_error error_of(std::string_view text, stl::parse_options o = steps35()) {
  try {
    formula f = stl::parse(text, test_scene(), o);
    BOOST_ERROR("expected a parse error for: " << text << "\n  parsed as " << stl::to_string(f));
  } catch (const stl::parse_error& e) {
    return e;
  }
  return stl::parse_error("none", 0, 0, 0, "", "");
}

void check_error(std::string_view text, int line, int column, std::string_view message_part,
                 stl::parse_options o = steps35()) {
  const auto e = error_of(text, o);
  BOOST_TEST_CONTEXT(text << "\n  -> " << e.what()) {
    BOOST_TEST(e.line() == line);
    BOOST_TEST(e.column() == column);
    BOOST_TEST(std::string(e.what()).find(message_part) != std::string::npos);
    BOOST_TEST(
        std::string(e.what()).rfind(
            "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ", 0) == 0);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(parse_method_syntax)

BOOST_AUTO_TEST_CASE(reach_avoid_prompt_example) {
  const formula f = parse(R"(STL_formulas.inside_cuboid(objects["goal"]).eventually(0, 35) & )"
                          R"(STL_formulas.outside_cuboid(objects["obstacle1"]).always(0, 35))");
  const formula want =
      stl::eventually(stl::inside(goal), 0, 35) & stl::always(stl::outside(obstacle1), 0, 35);
  BOOST_TEST((f == want));
}

BOOST_AUTO_TEST_CASE(spellings_of_the_same_box_agree) {
  const formula want = stl::eventually(stl::inside(goal), 2, 9);
  for (const char* text : {
           R"(STL_formulas.inside_cuboid(objects["goal"]).eventually(2, 9))",
           R"(STL_formulas.inside_cuboid(objects['goal']).eventually(2, 9))",
           R"(inside_cuboid(objects["goal"]).eventually(2,9))",
           R"(inside(goal).eventually(2, 9))",
           R"(inside("goal").eventually(2, 9))",
           R"(inside(objects[goal]).eventually(2, 9))",
           R"(STL_formulas.inside_cuboid(bounds=objects["goal"]).eventually(2, 9))",
           R"(STL_formulas.inside_cuboid(objects["goal"], tolerance=0.1).eventually(2, 9))",
           R"(STL_formulas.inside_cuboid(objects["goal"], 0.1).eventually(2, 9))",
           R"(STL_formulas.inside_cuboid((4.0, 5.0, 4.0, 5.0, 4.0, 5.0)).eventually(2, 9))",
           R"(inside([4, 5, 4, 5, 4, 5,]).eventually(2, 9))",
           "\n  STL_formulas . inside_cuboid (\n objects [ \"goal\" ] \n) .\teventually( 2 ,9 )\n",
           "F[2,9] inside(goal)",
           "eventually[2, 9] inside(goal)",
           "eventually(inside(goal), 2, 9)",
           "F[2,9] (inside(goal))",
       }) {
    BOOST_TEST_CONTEXT(text) {
      BOOST_TEST((parse(text) == want));
    }
  }
}

BOOST_AUTO_TEST_CASE(tolerance_argument) {
  BOOST_TEST(
      (parse(R"(STL_formulas.outside_cuboid(objects["wall"], tolerance=0.25).always(0, 5))") ==
       formula(stl::always(stl::outside(wall, 0.25), 0, 5))));
  BOOST_TEST(
      (parse("G[0,5] inside(goal, 0)") == formula(stl::always(stl::inside(goal, 0.0), 0, 5))));
  stl::parse_options o = steps35();
  o.tolerance = 0.3;
  BOOST_TEST(
      (parse("G[0,5] inside(goal)", o) == formula(stl::always(stl::inside(goal, 0.3), 0, 5))));
  check_error("G[0,5] inside(goal, tolerance=-0.1)", 1, 31, "must not be negative, found -0.1");
  check_error("G[0,5] inside(goal, margin=0.1)", 1, 21, "unknown argument 'margin'");
}

BOOST_AUTO_TEST_CASE(brackets_before_a_method) {
  const formula f = parse(R"((outside(obstacle1) & outside(wall)).always(0, 10))");
  BOOST_TEST((f == stl::always(stl::outside(obstacle1) & stl::outside(wall), 0, 10)));
}

BOOST_AUTO_TEST_CASE(until_and_release_methods) {
  const formula in_goal = stl::inside(goal), out_wall = stl::outside(wall);
  BOOST_TEST(
      (parse("outside(wall).until(inside(goal), 0, 35)") == stl::until(out_wall, in_goal, 0, 35)));
  BOOST_TEST((parse("outside(wall) U[0,35] inside(goal)") == stl::until(out_wall, in_goal, 0, 35)));
  BOOST_TEST(
      (parse("until(outside(wall), inside(goal), 0, 35)") == stl::until(out_wall, in_goal, 0, 35)));
  BOOST_TEST((parse("outside(wall).release(inside(goal), 3, 4)") ==
              stl::release(out_wall, in_goal, 3, 4)));
  BOOST_TEST((parse("outside(wall) R[3,4] inside(goal)") == stl::release(out_wall, in_goal, 3, 4)));
}

BOOST_AUTO_TEST_CASE(methods_bind_tighter_than_prefix_operators) {
  const formula in_goal = stl::inside(goal), out_wall = stl::outside(wall);
  // Python: ~a.always(0, 5) is ~(a.always(0, 5)).
  BOOST_TEST((parse("~outside(wall).always(0, 5)") == !stl::always(out_wall, 0, 5)));
  BOOST_TEST((parse("!outside(wall).always(0, 5)") == !stl::always(out_wall, 0, 5)));
  BOOST_TEST((parse("G[0,3] inside(goal).eventually(1, 2)") ==
              stl::always(stl::eventually(in_goal, 1, 2), 0, 3)));
  // ... and a & b.always(...) applies the method to b only.
  const auto e = error_of("inside(goal) & outside(wall).always(0, 5)");
  BOOST_TEST(e.column() == 1);
  BOOST_TEST(e.found() == "inside");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(parse_math_syntax)

BOOST_AUTO_TEST_CASE(printer_example) {
  const formula f = parse("F[0,35] inside(goal) & G[0,35] !inside(wall)");
  BOOST_TEST(
      (f == (stl::eventually(stl::inside(goal), 0, 35) & stl::always(!stl::inside(wall), 0, 35))));
}

BOOST_AUTO_TEST_CASE(precedence) {
  const formula a = stl::predicate({1}, 1), b = stl::predicate({0, 1}, 2),
                c = stl::predicate({0, 0, 1}, 3);
  auto p = [](std::string_view t) {
    stl::parse_options o = steps35();
    o.require_temporal = false;
    return parse(t, o);
  };
  BOOST_TEST((p("x >= 1 | y >= 2 & z >= 3") == (a | (b & c))));
  BOOST_TEST((p("(x >= 1 | y >= 2) & z >= 3") == ((a | b) & c)));
  BOOST_TEST((p("x >= 1 -> y >= 2 | z >= 3") == stl::implies(a, b | c)));
  BOOST_TEST((p("x >= 1 -> y >= 2 -> z >= 3") == stl::implies(a, stl::implies(b, c))));
  BOOST_TEST((p("!x >= 1 & y >= 2") == ((!a) & b)));
  BOOST_TEST((p("G[0,2] x >= 1 & y >= 2") == (stl::always(a, 0, 2) & b)));
  BOOST_TEST((p("x >= 1 U[1,2] y >= 2 & z >= 3") == (stl::until(a, b, 1, 2) & c)));
  BOOST_TEST((p("G[0,1] x >= 1 U[1,2] y >= 2") == stl::until(stl::always(a, 0, 1), b, 1, 2)));
  BOOST_TEST((p("x >= 1 && y >= 2 || z >= 3") == ((a & b) | c)));
  BOOST_TEST((p("true & x >= 1") == (formula() & a)));
  BOOST_TEST((p("false | x >= 1") == (stl::disjunction({}) | a)));
  BOOST_TEST(
      (p("always[0,2] eventually[1,3] x >= 1") == stl::always(stl::eventually(a, 1, 3), 0, 2)));
}

BOOST_AUTO_TEST_CASE(linear_predicates) {
  stl::parse_options o = steps35();
  o.require_temporal = false;
  auto p = [&](std::string_view t) { return std::get<stl::predicate>(parse(t, o).node().value); };
  // a·x − b ≥ 0, worked out by hand.
  BOOST_TEST((p("z >= 0.5") == stl::predicate({0, 0, 1}, 0.5)));
  BOOST_TEST((p("z > 0.5") == stl::predicate({0, 0, 1}, 0.5)));
  BOOST_TEST((p("x <= 4.9") == stl::predicate({-1}, -4.9)));
  BOOST_TEST((p("x < 4.9") == stl::predicate({-1}, -4.9)));
  BOOST_TEST((p("2*x - y < 1") == stl::predicate({-2, 1}, -1)));
  BOOST_TEST((p("x*2 + 3 <= y - 1") == stl::predicate({-2, 1}, 4)));
  BOOST_TEST((p("-vx + 2*vz >= -1e-3") == stl::predicate({0, 0, 0, -1, 0, 2}, -1e-3)));
  BOOST_TEST((p("vy >= .5") == stl::predicate({0, 0, 0, 0, 1}, 0.5)));
  BOOST_TEST((p("x + x - - y >= 35.") == stl::predicate({2, 1}, 35)));
  BOOST_TEST((p("1E2 >= z") == stl::predicate({0, 0, -1}, -100)));
  BOOST_TEST((p("0 >= 1") == stl::predicate({}, 1)));
  check_error("G[0,5] x == 1", 1, 10, "'==' is not supported", o);
  check_error("G[0,5] x = 1", 1, 10, "'=' is not a comparison", o);
  check_error("G[0,5] 0 <= z <= 3", 1, 15, "comparisons do not chain", o);
  check_error("G[0,5] w >= 1", 1, 8, "unknown name 'w'", o);
  check_error("G[0,5] x * y >= 1", 1, 12, "expected a number after '*'", o);
  check_error("G[0,5] x + >= 1", 1, 12, "expected a number or a state component", o);
  check_error("G[0,5] x + 1", 1, 13, "expected a comparison", o);
  check_error("G[0,5] 1e999 >= x", 1, 8, "out of range", o);
  check_error("G[0,5] 1e308*x + 1e308*x >= 1", 1, 8, "overflows", o);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(parse_times)

BOOST_AUTO_TEST_CASE(seconds) {
  // dt = 0.7: start rounds up, end rounds down; 7 s is exactly step 10.
  BOOST_TEST((parse("F[0s, 24.5s] inside(goal)") == stl::eventually(stl::inside(goal), 0, 35)));
  check_error("F[0s, 25.2s] inside(goal)", 1, 7, "the time 25.2s (step 36) is beyond the horizon");
  stl::parse_options o = steps35();
  o.horizon = 100;
  BOOST_TEST((parse("F[0s, 30s] inside(goal)", o) == stl::eventually(stl::inside(goal), 0, 42)));
  BOOST_TEST((parse("F[0.5s, 7s] inside(goal)", o) == stl::eventually(stl::inside(goal), 1, 10)));
  BOOST_TEST((parse("F[1.4s, 2.1s] inside(goal)", o) == stl::eventually(stl::inside(goal), 2, 3)));
  o.seconds = true;
  BOOST_TEST((parse("F[0, 30] inside(goal)", o) == stl::eventually(stl::inside(goal), 0, 42)));
  BOOST_TEST(
      (parse("inside(goal).eventually(0.7, 21)", o) == stl::eventually(stl::inside(goal), 1, 30)));
  check_error("F[1s, 1.2s] inside(goal)", 1, 3, "covers steps 2 to 1, no sample");
  check_error("F[0, 70.7] inside(goal)", 1, 6, "the time 70.7 (step 101) is beyond", o);
}

// A window in seconds is put on the grid so that the sampled formula asks at least what the
// seconds ask: F and U keep the samples inside their window, G and R take the samples that
// cover theirs. dt = 0.7: 5 s is 7.14 steps, 10 s 14.29, 20 s 28.57, 1 s 1.43, 1.2 s 1.71.
BOOST_AUTO_TEST_CASE(a_window_that_holds_covers_its_seconds) {
  stl::parse_options o = steps35();
  o.horizon = 100;
  const formula g = stl::inside(goal), w = stl::outside(wall);
  // "stay 5 s": steps 0 to 8 (5.6 s), never 0 to 7 (4.9 s, shorter than asked)
  BOOST_TEST((parse("G[0s, 5s] inside(goal)", o) == stl::always(g, 0, 8)));
  BOOST_TEST((parse("F[0s, 5s] inside(goal)", o) == stl::eventually(g, 0, 7)));
  BOOST_TEST((parse("G[10s, 20s] inside(goal)", o) == stl::always(g, 14, 29)));
  BOOST_TEST((parse("F[10s, 20s] inside(goal)", o) == stl::eventually(g, 15, 28)));
  BOOST_TEST((parse("inside(goal).always(10s, 20s)", o) == stl::always(g, 14, 29)));
  BOOST_TEST((parse("always(inside(goal), 10s, 20s)", o) == stl::always(g, 14, 29)));
  BOOST_TEST((parse("outside(wall) U[10s, 20s] inside(goal)", o) == stl::until(w, g, 15, 28)));
  BOOST_TEST((parse("outside(wall) R[10s, 20s] inside(goal)", o) == stl::release(w, g, 14, 29)));
  // the stay nested in a reach: arrive from 40.6 s (step 58), stay 5.6 s (8 steps)
  BOOST_TEST((parse("F[40s, 64s] G[0s, 5s] inside(goal)", o) ==
              stl::eventually(stl::always(g, 0, 8), 58, 91)));
  // on the grid the two agree: 7 s is step 10, 14 s step 20
  BOOST_TEST((parse("G[7s, 14s] inside(goal)", o) == stl::always(g, 10, 20)));
  BOOST_TEST((parse("F[7s, 14s] inside(goal)", o) == stl::eventually(g, 10, 20)));
  // a span with no sample inside it is covered by the two around it
  BOOST_TEST((parse("G[1s, 1.2s] inside(goal)", o) == stl::always(g, 1, 2)));
  check_error("F[1s, 1.2s] inside(goal)", 1, 3, "covers steps 2 to 1, no sample", o);
  // a covering end past the last sample (24.5 s, step 35) stops at it; further is an error
  BOOST_TEST((parse("G[0s, 24.6s] inside(goal)") == stl::always(g, 0, 35)));
  check_error("G[0s, 25.2s] inside(goal)", 1, 7, "the time 25.2s (step 36) is beyond the horizon");
  // a stay of 5 s after a deadline of 20 s ends at step 28 + 8 = 36, past step 35
  check_error("F[0s, 20s] G[0s, 5s] inside(goal)", 1, 1, "looks 36 steps ahead");
}

BOOST_AUTO_TEST_CASE(step_errors) {
  check_error("F[0, 4.5] inside(goal)", 1, 6, "not a whole number of steps");
  check_error("F[0, 36] inside(goal)", 1, 6, "beyond the horizon of 35 steps");
  check_error("F[36, 36] inside(goal)", 1, 3, "beyond the horizon");
  check_error("inside(goal).eventually(0, 40)", 1, 28, "the time 40 is beyond the horizon");
  check_error("F[10, 5] inside(goal)", 1, 3, "[10, 5] is empty: its start 10 is after its end 5");
  check_error("F[-1, 5] inside(goal)", 1, 3, "must not be negative");
  check_error("F[0, x] inside(goal)", 1, 6, "expected the end time");
  check_error("G[0,10] F[0,30] inside(goal)", 1, 1, "looks 40 steps ahead");
  check_error("inside(goal).eventually(0, 30).always(0, 10)", 1, 32, "looks 40 steps ahead");
  stl::parse_options no_dt;
  check_error("F[0, 3s] inside(goal)", 1, 6, "no time step dt", no_dt);
  // Without a horizon only max_time bounds times.
  BOOST_TEST((stl::parse("F[0, 1000] inside(goal)", test_scene(), no_dt) ==
              stl::eventually(stl::inside(goal), 0, 1000)));
  check_error("F[0, 2000000] inside(goal)", 1, 6, "exceeds the limit of 1000000 steps", no_dt);
  check_error("F[0, 1e300s] inside(goal)", 1, 6, "exceeds the limit", steps35());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(parse_warnings)

std::vector<stl::parse_warning> warnings_of(std::string_view text,
                                            stl::parse_options o = steps35()) {
  std::vector<stl::parse_warning> w;
  stl::parse(text, test_scene(), o, &w);
  return w;
}

BOOST_AUTO_TEST_CASE(window_end_past_the_scenario) {
  // N = 35 at dt = 0.7 is 24.5 s; the scenario says 25 s. 25.1 s floors onto step 35 too, so
  // the horizon check passes, but the window is not what was written.
  stl::parse_options o = steps35();
  o.horizon_seconds = 25.0;
  const auto w = warnings_of("F[0s, 25.1s] inside(goal)", o);
  BOOST_TEST_REQUIRE(w.size() == 1u);
  BOOST_TEST(w[0].line == 1);
  BOOST_TEST(w[0].column == 7);
  BOOST_TEST(w[0].offset == 6u);
  BOOST_TEST(w[0].what() ==
             "line 1, column 7: the end time 25.1s is past the scenario's end (25 s); the window "
             "ends at its last sample, step 35 (24.5 s)");
  // Up to the scenario's own end, rounding onto N is what was meant.
  BOOST_TEST(warnings_of("F[0s, 25s] inside(goal)", o).empty());
  BOOST_TEST(warnings_of("F[0s, 24.5s] inside(goal) & G[0, 35] x <= 9", o).empty());
  // Without horizon_seconds the end is N·dt.
  BOOST_TEST(warnings_of("F[0s, 24.6s] inside(goal)").size() == 1u);
  // Steps are never rounded, so they never warn.
  BOOST_TEST(warnings_of("F[0, 35] inside(goal)", o).empty());
}

BOOST_AUTO_TEST_CASE(tolerance_that_empties_a_box) {
  // wall is 0.5 m wide in x: a tolerance of 0.25 m on each side leaves a plane, 0.3 m nothing.
  BOOST_TEST(warnings_of("F[0, 35] inside(wall, tolerance=0.25)").empty());
  const auto w = warnings_of("G[0, 3] x >= 0 & F[0, 35] inside(wall, tolerance=0.3)");
  BOOST_TEST_REQUIRE(w.size() == 1u);
  BOOST_TEST(w[0].column == 27);
  BOOST_TEST(w[0].message ==
             "'inside(wall, tolerance=0.3)' can never hold: the box is 0.5 m wide in x, and the "
             "tolerance of 0.3 m on each side leaves no point inside it");
  // outside() grows the box: never empty.
  BOOST_TEST(warnings_of("G[0, 35] outside(wall, tolerance=3)").empty());
  stl::parse_options o = steps35();
  o.tolerance = 0.6;  // every inside(goal) of a 1 m box is empty
  BOOST_TEST(warnings_of("F[0, 35] inside(goal) | F[0, 9] inside(goal)", o).size() == 2u);
}

BOOST_AUTO_TEST_CASE(none_from_a_rejected_text) {
  // The warning about the first conjunct is not left behind when the text is rejected later.
  std::vector<stl::parse_warning> w;
  BOOST_CHECK_THROW(stl::parse("F[0, 35] inside(wall, tolerance=1) & F[0, 36] inside(goal)",
                               test_scene(), steps35(), &w),
                    stl::parse_error);
  BOOST_TEST(w.empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(parse_errors)

BOOST_AUTO_TEST_CASE(unknown_object_lists_names_and_suggests) {
  const std::string text =
      R"(STL_formulas.inside_cuboid(objects["goal_region"]).eventually(0, 35))";
  const auto e = error_of(text);
  BOOST_TEST(e.line() == 1);
  BOOST_TEST(e.column() == 36);  // the quoted name
  BOOST_TEST(std::string(e.what()) ==
             "line 1, column 36: unknown object 'goal_region'; the objects are goal, obstacle1, "
             "wall; did you mean 'goal'?");
  BOOST_TEST(e.suggestions() == std::vector<std::string>{"goal"});
  BOOST_TEST(e.found() == "\"goal_region\"");
  BOOST_TEST(e.expected() == "an object name");
  check_error("G[0,5] outside(obstacle)", 1, 16, "did you mean 'obstacle1'?");
  check_error("G[0,5] outside(Wall)", 1, 16, "did you mean 'wall'?");
}

BOOST_AUTO_TEST_CASE(positions_on_later_lines) {
  const auto e = error_of("F[0,35] inside(goal) &\n  G[0,35] outside(wal)");
  BOOST_TEST(e.line() == 2);
  BOOST_TEST(e.column() == 19);
  BOOST_TEST(e.offset() == 41u);
  // Columns count characters, not bytes.
  const auto u = error_of("G[0,5] inside(\"g\u00e9al\") & G[0,5] outside(\"w\u00e9ll\")");
  BOOST_TEST(u.column() == 15);
  const auto v = error_of("G[0,5] inside(\"\u00e9\") | G[0,5] outside(wal)");
  BOOST_TEST(v.column() == 15);
  const auto w = error_of("G[0,5] outside(wall) & \"\u00e9\u00e9\" & x");
  BOOST_TEST(w.column() == 24);
}

BOOST_AUTO_TEST_CASE(unbalanced_brackets) {
  check_error("(inside(goal) & outside(wall).eventually(0, 3)", 1, 47,
              "expected ')' to close the '(' at line 1, column 1, found end of input");
  check_error("F[0,3] inside(goal))", 1, 20, "unbalanced ')'");
  check_error("F[0,3 inside(goal)", 1, 7, "expected ']' to close the '[' at line 1, column 2");
  check_error("F[0,3] inside(goal]", 1, 19, "expected ')' to close the '(' at line 1, column 14");
  check_error("inside(objects[\"goal\").eventually(0, 3)", 1, 22,
              "expected ']' to close the '[' at line 1, column 15");
  check_error("F[0,3] inside(goal) ]", 1, 21, "unbalanced ']'");
  check_error("G[0,5] ((inside(goal))", 1, 23, "to close the '(' at line 1, column 8");
}

BOOST_AUTO_TEST_CASE(missing_temporal_operator) {
  check_error("inside(goal)", 1, 1, "has no temporal operator");
  const auto e = error_of(R"(STL_formulas.inside_cuboid(objects["goal"]).eventually(0, 35) & )"
                          R"(STL_formulas.outside_cuboid(objects["wall"]))");
  BOOST_TEST(e.column() == 65);
  BOOST_TEST(std::string(e.what()).find(
                 R"(e.g. STL_formulas.outside_cuboid(objects["wall"]).always(0, 35))") !=
             std::string::npos);
  check_error("F[0,3] inside(goal) | !x >= 1", 1, 24, "e.g. G[0,35] x >= 1");
  check_error("F[0,3] inside(goal) -> outside(wall)", 1, 24, "'outside(wall)' has no temporal");
  // Constants need none; with require_temporal off anything goes.
  BOOST_TEST((parse("true") == formula()));
  stl::parse_options o = steps35();
  o.require_temporal = false;
  BOOST_TEST((parse("inside(goal)", o) == formula(stl::inside(goal))));
}

BOOST_AUTO_TEST_CASE(unknown_functions_methods_and_names) {
  check_error(R"(STL_formulas.inside_cuboid_at_time(objects["goal"], 27, 28))", 1, 14,
              "unknown function 'STL_formulas.inside_cuboid_at_time'");
  check_error("inside(goal).eventualy(0, 3)", 1, 14, "did you mean 'eventually'?");
  check_error("inside(goal).always", 1, 20, "expected '(' after .always");
  check_error("inside(goal).eventually(0)", 1, 26, "expected ','");
  check_error("G inside(goal)", 1, 3, "expected '[' after 'G'");
  check_error("inside(goal) U inside(wall)", 1, 16, "expected '[' after 'U'");
  check_error("F[0,3] goal", 1, 8, "object 'goal' is a box, not a formula");
  check_error("F[0,3] objects[\"goal\"]", 1, 8, "objects[...] is a box");
  check_error("F[0,3] inside(goal) and F[0,3] inside(wall)", 1, 21,
              "'and' is not an operator here: write '&'");
  check_error("F[0,3] and(goal)", 1, 8, "'and' is not an operator here");
  check_error("F[0,3] insde(goal)", 1, 8, "did you mean 'inside'?");
  check_error("F[0,3] inside", 1, 14, "expected '(' after 'inside'");
  check_error("F[0,3] inside()", 1, 15, "expected an object for inside");
  check_error("F[0,3] a U[0,1] b U[0,1] c", 1, 8, "unknown name 'a'");
  check_error("F[0,3] x>=1 U[0,1] y>=1 U[0,1] z>=1", 1, 25, "until and release do not chain");
}

BOOST_AUTO_TEST_CASE(lexical_errors) {
  check_error("", 1, 1, "the specification is empty");
  check_error("   \n  ", 2, 3, "the specification is empty");
  check_error("F[0,3] inside(\"goal)", 1, 15, "unterminated string");
  check_error("F[0,3] inside(goal) \u2227 G[0,3] outside(wall)", 1, 21,
              "unexpected character '\u2227'; write & instead");
  check_error("F[0,3] inside(goal) @", 1, 21, "unexpected character '@'");
  check_error("F[0,3] inside(goal) \x01", 1, 21, "unexpected character '\\x01'");
  check_error("F[0,3] inside(goal) & ", 1, 23, "expected a formula, found end of input");
  check_error("F[0,3] inside(goal) F[0,3] inside(goal)", 1, 21,
              "after a complete formula (a missing '&' or '|' between two formulas?)");
  check_error("G[0,3] x != 1", 1, 10, "'!=' is not supported");
}

BOOST_AUTO_TEST_CASE(box_literals) {
  check_error("G[0,5] inside((1, 2, 3, 4, 5))", 1, 29, "before zmax (a box has 6 numbers)");
  check_error("G[0,5] inside((1, 2, 3, 4, 5, 6, 7))", 1, 34, "exactly 6 numbers");
  check_error("G[0,5] inside((2, 1, 3, 4, 5, 6))", 1, 15,
              "the box is empty: xmin 2 exceeds xmax 1");
  check_error("G[0,5] inside((1, 2, 3, 4, 5, 6s))", 1, 31, "found the time '6s'");
  check_error("G[0,5] inside((-1e308, 1e308, 0, 1, 0, 1), 1e308)", 1, 8, "overflow");
  BOOST_TEST((parse("G[0,5] outside((-1, 1, -2, 2, 0, 3.5))") ==
              formula(stl::always(stl::outside(stl::box{-1, 1, -2, 2, 0, 3.5}), 0, 5))));
}

BOOST_AUTO_TEST_CASE(limits) {
  // Length.
  std::string long_spec = "F[0,3] inside(goal)" + std::string(70000, ' ');
  check_error(long_spec, 1, 1, "the limit is 65536");
  // Bracket nesting.
  std::string deep = std::string(100, '(') + "F[0,3] inside(goal)" + std::string(100, ')');
  check_error(deep, 1, 65, "nested deeper than 64 levels");
  check_error(std::string(200, '!') + "F[0,3] inside(goal)", 1, 65, "nested deeper");
  // Tree depth through a chain of methods, which does not recurse in the parser.
  stl::parse_options o = steps35();
  o.horizon = -1;
  std::string chain = "inside(goal)";
  for (int i = 0; i < 100; ++i) chain += ".always(0, 1)";
  const auto e = error_of(chain, o);
  BOOST_TEST(std::string(e.what()).find("nested deeper than 64") != std::string::npos);
  // Node count.
  o.max_nodes = 50;
  std::string many = "G[0,1] (";
  for (int i = 0; i < 10; ++i) many += (i ? " & " : "") + std::string("inside(goal)");
  check_error(many + ")", 1, 114, "more than 50 formula nodes", o);  // the 8th box
  // A long flat chain is fine: & and -> are parsed without recursion, and flatten.
  std::string flat, implications;
  for (int i = 0; i < 2500; ++i) flat += (i ? " & " : "") + std::string("F[0,3] inside(goal)");
  for (int i = 0; i < 3000; ++i) implications += (i ? " -> " : "") + std::string("G[0,1] true");
  stl::parse_options big = steps35();
  big.max_nodes = 1'000'000;
  const formula f = parse(flat, big);
  BOOST_TEST(
      std::get<stl::nodes::conjunction<std::vector<formula>>>(f.node().value).children.size() ==
      2500u);
  const formula g = parse(implications, big);
  BOOST_TEST(
      std::get<stl::nodes::disjunction<std::vector<formula>>>(g.node().value).children.size() ==
      3000u);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(parse_round_trip)

namespace {

/// Random formulas beyond random_formula.hpp's: arbitrary doubles in predicates, boxes of the
/// scene with several tolerances, one-child conjunctions (`true & φ`), implications.
formula wild_formula(std::mt19937& rng, int depth) {
  std::uniform_int_distribution<int> pick(0, 11);
  std::uniform_real_distribution<double> real(-50, 50);
  auto window = [&] {
    int a = static_cast<int>(rng() % 20), b = static_cast<int>(rng() % 20);
    if (a > b) std::swap(a, b);
    return stl::interval(a, b);
  };
  const int k = depth <= 0 ? static_cast<int>(rng() % 3) : pick(rng);
  switch (k) {
    case 0: {
      std::array<double, stl::max_state_dims> a{};
      for (auto& c : a)
        if (rng() % 3 == 0) c = rng() % 2 ? real(rng) : std::ldexp(real(rng), -30);
      return stl::predicate(a, rng() % 4 == 0 ? 0.0 : real(rng) * 1e3);
    }
    case 1: {
      const auto& o = test_scene().objects()[rng() % test_scene().size()];
      const double tol = rng() % 2 ? stl::default_tolerance : (rng() % 5) * 0.05;
      return rng() % 2 ? formula(stl::inside(o.bounds, tol)) : formula(stl::outside(o.bounds, tol));
    }
    case 2:
      return rng() % 2 ? formula() : stl::disjunction({});
    case 3:
      return wild_formula(rng, depth - 1) & wild_formula(rng, depth - 1);
    case 4:
      return wild_formula(rng, depth - 1) | wild_formula(rng, depth - 1);
    case 5:
      return formula() & wild_formula(rng, depth - 1);
    case 6:
      return stl::disjunction({}) | wild_formula(rng, depth - 1);
    case 7:
      return !wild_formula(rng, depth - 1);
    case 8: {
      auto w = window();
      return stl::always(wild_formula(rng, depth - 1), w.a, w.b);
    }
    case 9: {
      auto w = window();
      return stl::eventually(wild_formula(rng, depth - 1), w.a, w.b);
    }
    case 10: {
      auto w = window();
      return stl::until(wild_formula(rng, depth - 1), wild_formula(rng, depth - 1), w.a, w.b);
    }
    default: {
      auto w = window();
      return rng() % 2 ? stl::release(wild_formula(rng, depth - 1), wild_formula(rng, depth - 1),
                                      w.a, w.b)
                       : stl::implies(wild_formula(rng, depth - 1), wild_formula(rng, depth - 1));
    }
  }
}

stl::parse_options free_options() {
  stl::parse_options o;
  o.require_temporal = false;
  return o;
}

void check_round_trip(const formula& f) {
  const std::string plain = stl::to_string(f);
  const std::string named = stl::to_string(f, test_scene());
  formula back, back_named;
  try {
    back = stl::parse(plain, test_scene(), free_options());
    back_named = stl::parse(named, test_scene(), free_options());
  } catch (const stl::parse_error& e) {
    BOOST_ERROR("printed formula does not parse: " << e.what() << "\n  " << plain << "\n  "
                                                   << named);
    return;
  }
  BOOST_TEST((back == f), "plain round trip: " << plain);
  BOOST_TEST((back_named == f), "named round trip: " << named);
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_formulas_from_the_shared_generator) {
  std::mt19937 rng(20240611);
  stl::testing::random_formula_options o;
  o.state_dims = 6;
  o.constants = true;
  for (int i = 0; i < 3000; ++i) {
    o.max_depth = 1 + i % 5;
    check_round_trip(stl::testing::random_formula(rng, o));
  }
}

BOOST_AUTO_TEST_CASE(wild_random_formulas) {
  std::mt19937 rng(99);
  for (int i = 0; i < 3000; ++i) check_round_trip(wild_formula(rng, 1 + i % 4));
}

BOOST_AUTO_TEST_CASE(scene_names_in_print) {
  const formula f = parse("F[0,35] inside(goal) & G[0,35] outside(wall)");
  BOOST_TEST(stl::to_string(f, test_scene()) == "F[0,35] inside(goal) & G[0,35] outside(wall)");
  const formula g = parse("G[0,5] (inside(goal) & z >= 1 & inside(wall)) | F[0,1] !inside(goal)");
  BOOST_TEST(stl::to_string(g, test_scene()) ==
             "G[0,5] (inside(goal) & z >= 1 & inside(wall)) | F[0,1] !inside(goal)");
  // Another tolerance is not the scene's box: printed as predicates.
  const formula h = parse("G[0,5] outside(wall, 0.5)");
  BOOST_TEST(stl::to_string(h, test_scene()) == stl::to_string(h));
  BOOST_TEST(stl::to_string(h, test_scene(), 0.5) == "G[0,5] outside(wall)");
  // One-child n-ary nodes print so that they read back as themselves.
  BOOST_TEST(stl::to_string(formula() & stl::predicate({1}, 2)) == "true & x >= 2");
  BOOST_TEST(stl::to_string(stl::always(stl::disjunction({}) | stl::predicate({1}, 2), 0, 1)) ==
             "G[0,1] (false | x >= 2)");
  // Names that are not identifiers are quoted.
  const stl::scene odd{{"my box", goal}};
  const formula q = stl::parse("G[0,1] inside(\"my box\")", odd);
  BOOST_TEST(stl::to_string(q, odd) == "G[0,1] inside(\"my box\")");
  BOOST_TEST((stl::parse(stl::to_string(q, odd), odd) == q));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(scene_lookup)

BOOST_AUTO_TEST_CASE(find_closest_and_errors) {
  const auto& s = test_scene();
  BOOST_TEST(s.size() == 3u);
  BOOST_TEST((*s.find("wall") == wall));
  BOOST_TEST(s.find("Wall") == nullptr);
  BOOST_TEST(s.closest("goal_region") == std::vector<std::string>{"goal"});
  BOOST_TEST(s.closest("obstacle") == std::vector<std::string>{"obstacle1"});
  BOOST_TEST(s.closest("tree").empty());
  BOOST_TEST(stl::name_distance("kitten", "sitting") == 3u);
  BOOST_TEST(stl::name_distance("ab", "ba") == 1u);
  BOOST_TEST(stl::name_distance("", "abc") == 3u);
  // A changed letter costing 2 (slips of typing only): k→s and e→i 2 each, g added 1.
  BOOST_TEST(stl::name_distance("kitten", "sitting", 2) == 5u);
  BOOST_TEST(stl::name_distance("went", "west", 2) == 2u);
  BOOST_TEST(stl::name_distance("stairwel", "stairwell", 2) == 1u);
  BOOST_TEST(stl::name_distance("frist", "first", 2) == 1u);
  BOOST_CHECK_THROW(s.at("nothing"), std::out_of_range);
  stl::scene t;
  t.add("a", goal);
  BOOST_CHECK_THROW(t.add("a", wall), std::invalid_argument);
  BOOST_CHECK_THROW(t.add("", wall), std::invalid_argument);
  BOOST_CHECK_THROW(t.add("b", stl::box{1, 0, 0, 1, 0, 1}), std::invalid_argument);
  const stl::scene u(std::vector<std::pair<std::string, stl::box>>{{"p", goal}, {"q", wall}});
  BOOST_TEST(u.names() == (std::vector<std::string_view>{"p", "q"}));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_parse_test
