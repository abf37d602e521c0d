// to_string: the mathematical syntax of print.hpp, for every node kind, with the brackets
// precedence needs and no more; compile-time and run-time formulas print alike. (Parsing the
// text back is the parser's tests' business.)
#include <boost/test/unit_test.hpp>
#include <vernacopter/stl.hpp>

namespace stl_print_test {

using namespace vernacopter::stl;

namespace {

constexpr predicate p({1.0}, 0.0), q({0.0, 1.0}, 0.5), r({0.0, 0.0, 1.0}, -1.0);
constexpr box goal{4, 5, 4, 5, 4, 5};

/// Prints the compile-time formula and its run-time conversion; both must give `expected`.
template <class F>
void check(const F& f, const std::string& expected) {
  BOOST_TEST(to_string(f) == expected);
  BOOST_TEST(to_string(formula(f)) == expected);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(print)

BOOST_AUTO_TEST_CASE(predicates) {
  check(p, "x >= 0");
  check(q, "y >= 0.5");
  check(r, "z >= -1");
  check(predicate::axis_bound(0, -1, 4.9), "x <= 4.9");
  check(predicate({2.0, -1.0}, 1.0), "2*x - y >= 1");
  check(predicate({-1.0, 1.0}, 0.0), "-x + y >= 0");
  check(predicate({0, 0, 0, 0, 0, 0.5}, -2.0), "0.5*vz >= -2");
  check(predicate({0, 0, 0, -3.0}, 0.25), "-3*vx >= 0.25");
  check(predicate({}, 1.0), "0 >= 1");
  // Shortest text that reads back as the same double.
  check(predicate({1.0}, 0.1 + 0.2), "x >= 0.30000000000000004");
  check(predicate({1.0}, 4 + default_tolerance), "x >= 4.1");
}

BOOST_AUTO_TEST_CASE(operators_and_windows) {
  check(!p, "!(x >= 0)");
  check(always(p, 0, 3), "G[0,3] (x >= 0)");
  check(eventually(p & q, 1, 2), "F[1,2] (x >= 0 & y >= 0.5)");
  check(until(p, q, 0, 5), "(x >= 0) U[0,5] (y >= 0.5)");
  check(release(p, q, 2, 7), "(x >= 0) R[2,7] (y >= 0.5)");
  check(p & q & r, "x >= 0 & y >= 0.5 & z >= -1");
  check(p | q | r, "x >= 0 | y >= 0.5 | z >= -1");
  check(implies(p, q), "!(x >= 0) | y >= 0.5");
  BOOST_TEST(to_string(conjunction({})) == "true");
  BOOST_TEST(to_string(disjunction({})) == "false");
  BOOST_TEST(to_string(formula()) == "true");
}

BOOST_AUTO_TEST_CASE(brackets_follow_precedence) {
  // & binds tighter than |: brackets only for | inside &.
  check(p & (q | r), "x >= 0 & (y >= 0.5 | z >= -1)");
  check(p | (q & r), "x >= 0 | y >= 0.5 & z >= -1");
  // Unary operators take a unary operand; anything looser is bracketed.
  check(always(p, 0, 1) & r, "G[0,1] (x >= 0) & z >= -1");
  check(!always(p, 0, 1), "!(G[0,1] (x >= 0))");
  check(always(!p, 0, 1), "G[0,1] !(x >= 0)");
  check(eventually(always(p, 0, 1), 2, 3), "F[2,3] G[0,1] (x >= 0)");
  check(always(p | q, 0, 1), "G[0,1] (x >= 0 | y >= 0.5)");
  // Until's operands are unary: a binary or n-ary operand is bracketed.
  check(until(p | q, r, 0, 1), "(x >= 0 | y >= 0.5) U[0,1] (z >= -1)");
  check(until(until(p, q, 0, 1), r, 0, 2), "((x >= 0) U[0,1] (y >= 0.5)) U[0,2] (z >= -1)");
  check(until(always(p, 0, 1), !q, 0, 2), "G[0,1] (x >= 0) U[0,2] !(y >= 0.5)");
  check(until(p, q, 0, 1) & r, "(x >= 0) U[0,1] (y >= 0.5) & z >= -1");
}

BOOST_AUTO_TEST_CASE(boxes_print_as_their_faces) {
  check(inside(goal), "x >= 4.1 & x <= 4.9 & y >= 4.1 & y <= 4.9 & z >= 4.1 & z <= 4.9");
  check(outside(goal, 0.0), "x <= 4 | x >= 5 | y <= 4 | y >= 5 | z <= 4 | z >= 5");
  check(eventually(inside(goal, 0.25), 0, 35),
        "F[0,35] (x >= 4.25 & x <= 4.75 & y >= 4.25 & y <= 4.75 & z >= 4.25 & z <= 4.75)");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_print_test
