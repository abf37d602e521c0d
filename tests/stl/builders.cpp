// Builders and operators: the node structure is the type (static_assert on types), & and |
// flatten, inside/outside give exactly the faces the paper's tolerance implies, and a
// run-time operand turns the result into a `formula`.
#include <boost/hana/at.hpp>
#include <boost/test/unit_test.hpp>
#include <type_traits>
#include <vernacopter/stl.hpp>

namespace stl_builders_test {

using namespace vernacopter::stl;
namespace hana = boost::hana;

namespace {

constexpr predicate p({1.0}, 0.0), q({0.0, 1.0}, 0.0), r({0.0, 0.0, 1.0}, 0.0), s({1.0, 1.0}, 1.0);
constexpr box goal{4, 5, 4, 5, 4, 5};
constexpr box wall{0, 0.5, -1, 5, 0, 3};

template <class... Cs>
using conj = nodes::conjunction<hana::tuple<Cs...>>;
template <class... Cs>
using disj = nodes::disjunction<hana::tuple<Cs...>>;
using P = predicate;
using six_faces_and = conj<P, P, P, P, P, P>;
using six_faces_or = disj<P, P, P, P, P, P>;

// ---- the type is the structure --------------------------------------------------------

static_assert(std::is_same_v<decltype(p & q), conj<P, P>>);
static_assert(std::is_same_v<decltype(p & q & r), conj<P, P, P>>);  // flattened, not nested
static_assert(std::is_same_v<decltype((p & q) & (r & s)), conj<P, P, P, P>>);
static_assert(std::is_same_v<decltype(p | q | r), disj<P, P, P>>);
static_assert(std::is_same_v<decltype((p | q) | (r | s)), disj<P, P, P, P>>);
// Different kinds nest.
static_assert(std::is_same_v<decltype(p & (q | r)), conj<P, disj<P, P>>>);
static_assert(std::is_same_v<decltype((p | q) & r), conj<disj<P, P>, P>>);
static_assert(std::is_same_v<decltype(p | (q & r) | s), disj<P, conj<P, P>, P>>);
static_assert(std::is_same_v<decltype(!p), nodes::negation<P>>);
static_assert(std::is_same_v<decltype(!!p), nodes::negation<nodes::negation<P>>>);
// A negated conjunction is not a conjunction: it does not splice.
static_assert(std::is_same_v<decltype((!(p & q)) & r), conj<nodes::negation<conj<P, P>>, P>>);
static_assert(std::is_same_v<decltype(always(p, 0, 3)), nodes::always<P>>);
static_assert(std::is_same_v<decltype(eventually(p & q, 1, 2)), nodes::eventually<conj<P, P>>>);
static_assert(std::is_same_v<decltype(until(p, q | r, 0, 1)), nodes::until<P, disj<P, P>>>);
static_assert(std::is_same_v<decltype(release(p, q, 0, 1)), nodes::release<P, P>>);
static_assert(std::is_same_v<decltype(implies(p, q)), disj<nodes::negation<P>, P>>);
// Temporal nodes are opaque to flattening.
static_assert(
    std::is_same_v<decltype(always(p & q, 0, 1) & r), conj<nodes::always<conj<P, P>>, P>>);

// Boxes: six faces each, and they flatten into the surrounding & / |.
static_assert(std::is_same_v<decltype(inside(goal)), six_faces_and>);
static_assert(std::is_same_v<decltype(outside(wall)), six_faces_or>);
static_assert(std::is_same_v<decltype(inside(goal) & p), conj<P, P, P, P, P, P, P>>);
static_assert(std::is_same_v<decltype(outside(wall) | p), disj<P, P, P, P, P, P, P>>);
static_assert(
    std::is_same_v<decltype(inside(goal) & outside(wall)), conj<P, P, P, P, P, P, six_faces_or>>);

// The spec and its siblings.
constexpr auto spec = eventually(inside(goal), 0, 35) & always(outside(wall), 0, 35);
static_assert(std::is_same_v<std::remove_cv_t<decltype(spec)>,
                             conj<nodes::eventually<six_faces_and>, nodes::always<six_faces_or>>>);
static_assert(horizon(spec) == 35);
static_assert(predicate_count(spec) == 12);
constexpr auto u = until(outside(wall), inside(goal), 0, 10);
static_assert(
    std::is_same_v<std::remove_cv_t<decltype(u)>, nodes::until<six_faces_or, six_faces_and>>);
constexpr auto n =
    (!eventually(inside(goal), 2, 4)) | always(predicate({0.0, 0.0, 1.0}, 0.5), 0, 3);
static_assert(
    std::is_same_v<std::remove_cv_t<decltype(n)>,
                   disj<nodes::negation<nodes::eventually<six_faces_and>>, nodes::always<P>>>);

// Everything compile time stays static; one run-time operand makes a formula.
static_assert(static_formula<decltype(spec)>);
static_assert(!static_formula<formula>);
static_assert(std::is_same_v<decltype(spec & std::declval<formula>()), formula>);
static_assert(std::is_same_v<decltype(std::declval<formula>() | p), formula>);
static_assert(std::is_same_v<decltype(!std::declval<formula>()), formula>);
static_assert(std::is_same_v<decltype(always(std::declval<formula>(), 0, 1)), formula>);
static_assert(std::is_same_v<decltype(until(p, std::declval<formula>(), 0, 1)), formula>);
static_assert(std::is_same_v<decltype(release(std::declval<formula>(), u, 0, 1)), formula>);
static_assert(std::is_same_v<decltype(implies(std::declval<formula>(), p)), formula>);

// Windows and faces are values, visible at compile time.
static_assert(always(p, 2, 7).window == interval(2, 7));
static_assert(hana::at_c<1>(spec.children).window.b == 35);
static_assert(hana::at_c<0>(inside(goal).children).offset() == 4 + default_tolerance);

/// Face i of a box formula: (coefficient vector, offset).
template <class Nary>
predicate face(const Nary& box_formula, int i) {
  predicate out;
  int j = 0;
  for_each_child(box_formula.children, [&](const predicate& f) {
    if (j++ == i) out = f;
  });
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(builders)

BOOST_AUTO_TEST_CASE(inside_shrinks_every_face_by_the_tolerance) {
  // x ≥ xmin + t, x ≤ xmax − t (as −x ≥ −(xmax − t)), then y, then z.
  const auto in = inside(goal);
  const double t = 0.1;
  BOOST_CHECK(face(in, 0) == predicate::axis_bound(0, +1, 4 + t));
  BOOST_TEST(face(in, 0).coefficients() == (std::array<double, 6>{1, 0, 0, 0, 0, 0}));
  BOOST_TEST(face(in, 0).offset() == 4 + t);
  BOOST_TEST(face(in, 1).coefficients() == (std::array<double, 6>{-1, 0, 0, 0, 0, 0}));
  BOOST_TEST(face(in, 1).offset() == -(5 - t));
  BOOST_TEST(face(in, 2).coefficients() == (std::array<double, 6>{0, 1, 0, 0, 0, 0}));
  BOOST_TEST(face(in, 2).offset() == 4 + t);
  BOOST_TEST(face(in, 3).offset() == -(5 - t));
  BOOST_TEST(face(in, 4).coefficients() == (std::array<double, 6>{0, 0, 1, 0, 0, 0}));
  BOOST_TEST(face(in, 4).offset() == 4 + t);
  BOOST_TEST(face(in, 5).coefficients() == (std::array<double, 6>{0, 0, -1, 0, 0, 0}));
  BOOST_TEST(face(in, 5).offset() == -(5 - t));
  // Custom tolerance, and none.
  BOOST_TEST(face(inside(goal, 0.25), 0).offset() == 4.25);
  BOOST_TEST(face(inside(goal, 0.25), 1).offset() == -4.75);
  BOOST_TEST(face(inside(goal, 0.0), 0).offset() == 4.0);
  BOOST_TEST(face(inside(goal, 0.0), 5).offset() == -5.0);
}

BOOST_AUTO_TEST_CASE(outside_grows_every_face_by_the_tolerance) {
  // x ≤ xmin − t (−x ≥ −(xmin − t)), x ≥ xmax + t, then y, then z.
  const auto out = outside(wall);
  const double t = 0.1;
  BOOST_TEST(face(out, 0).coefficients() == (std::array<double, 6>{-1, 0, 0, 0, 0, 0}));
  BOOST_TEST(face(out, 0).offset() == -(0 - t));
  BOOST_TEST(face(out, 1).coefficients() == (std::array<double, 6>{1, 0, 0, 0, 0, 0}));
  BOOST_TEST(face(out, 1).offset() == 0.5 + t);
  BOOST_TEST(face(out, 2).coefficients() == (std::array<double, 6>{0, -1, 0, 0, 0, 0}));
  BOOST_TEST(face(out, 2).offset() == -(-1 - t));
  BOOST_TEST(face(out, 3).offset() == 5 + t);
  BOOST_TEST(face(out, 4).coefficients() == (std::array<double, 6>{0, 0, -1, 0, 0, 0}));
  BOOST_TEST(face(out, 4).offset() == -(0 - t));
  BOOST_TEST(face(out, 5).coefficients() == (std::array<double, 6>{0, 0, 1, 0, 0, 0}));
  BOOST_TEST(face(out, 5).offset() == 3 + t);
  BOOST_TEST(face(outside(wall, 0.5), 1).offset() == 1.0);
  BOOST_TEST(face(outside(wall, 0.0), 2).offset() == 1.0);
}

BOOST_AUTO_TEST_CASE(box_robustness_is_the_distance_to_the_nearest_relevant_face) {
  // A point 0.2 inside the goal's x-min face and well inside otherwise: inside() leaves
  // 0.2 − 0.1. A point 0.3 beyond the wall's y-max face: outside() has 0.3 − 0.1.
  Eigen::MatrixXd at(3, 1);
  at << 4.2, 4.5, 4.5;
  BOOST_TEST(robustness(inside(goal), at) == 0.1, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(robustness(inside(goal, 0.0), at) == 0.2, boost::test_tools::tolerance(1e-12));
  at << 0.25, 5.3, 1.0;
  BOOST_TEST(robustness(outside(wall), at) == 0.2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(robustness(outside(wall, 0.0), at) == 0.3, boost::test_tools::tolerance(1e-12));
  // Deep inside the wall: the best face is 0.25 away, plus the tolerance.
  at << 0.25, 2.0, 1.5;
  BOOST_TEST(robustness(outside(wall), at) == -0.35, boost::test_tools::tolerance(1e-12));
  // A flat box (zero thickness) is still a box; inside it nothing fits with a tolerance.
  constexpr box flat{0, 1, 0, 1, 2, 2};
  at << 0.5, 0.5, 2.0;
  BOOST_TEST(robustness(inside(flat, 0.0), at) == 0.0);
  BOOST_TEST(robustness(inside(flat), at) == -0.1, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(runtime_operands_flatten_too) {
  const formula f = p, g = q & r;
  const formula h = f & g & s;  // (p) & (q & r) & s: one conjunction of four
  const auto* c = std::get_if<nodes::conjunction<std::vector<formula>>>(&h.node().value);
  BOOST_REQUIRE(c != nullptr);
  BOOST_TEST(c->children.size() == 4u);
  BOOST_CHECK(c->children[0] == formula(p));
  BOOST_CHECK(c->children[1] == formula(q));
  BOOST_CHECK(c->children[3] == formula(s));
  // Mixed compile-time and run-time operands build the same tree as converting first.
  BOOST_CHECK(h == formula(p & q & r & s));
  BOOST_CHECK((f | (q | r)) == formula(p | q | r));
  BOOST_CHECK((spec & f) == formula(spec & p));
  // conjunction()/disjunction() over vectors flatten and unwrap singletons.
  BOOST_CHECK(conjunction({f, g}) == formula(p & q & r));
  BOOST_CHECK(conjunction({f}) == f);
  BOOST_CHECK(disjunction({formula(p | q), formula(r)}) == formula(p | q | r));
  BOOST_TEST(std::get<nodes::conjunction<std::vector<formula>>>(conjunction({}).node().value)
                 .children.empty());
  BOOST_TEST(std::get<nodes::disjunction<std::vector<formula>>>(disjunction({}).node().value)
                 .children.empty());
}

BOOST_AUTO_TEST_CASE(conjuncts_of_undoes_conjunction) {
  const formula a = eventually(formula(p), 0, 3), b = always(formula(q), 1, 2);
  const std::vector<formula> ab = conjuncts_of(conjunction({a, b}));
  BOOST_TEST(ab.size() == 2u);
  BOOST_CHECK(ab[0] == a && ab[1] == b);
  // Not a conjunction: itself, one conjunct (a disjunction included).
  BOOST_TEST(conjuncts_of(a).size() == 1u);
  BOOST_CHECK(conjuncts_of(a)[0] == a);
  BOOST_TEST(conjuncts_of(formula(p | q)).size() == 1u);
  // The empty conjunction ("true", also the parser's `true`) has no conjuncts, so that
  // conjunction(conjuncts_of(f)) is f again; planner and simulator read it so alike.
  BOOST_TEST(conjuncts_of(conjunction({})).empty());
  BOOST_TEST(conjuncts_of(formula()).empty());
  BOOST_CHECK(conjunction(conjuncts_of(conjunction({}))) == conjunction({}));
  BOOST_CHECK(conjunction(conjuncts_of(conjunction({a, b}))) == conjunction({a, b}));
  BOOST_CHECK(conjunction(conjuncts_of(a)) == a);
}

BOOST_AUTO_TEST_CASE(builders_check_their_arguments) {
  BOOST_CHECK_THROW(always(p, 2, 1), std::invalid_argument);
  BOOST_CHECK_THROW(eventually(p, -1, 1), std::invalid_argument);
  BOOST_CHECK_THROW(until(formula(p), q, 4, 3), std::invalid_argument);
  BOOST_CHECK_THROW(predicate({1, 2, 3, 4, 5, 6, 7}, 0.0), std::invalid_argument);
  // A predicate knows how many state components it reads.
  BOOST_TEST(predicate({0.0, 0.0, 1.0}, 0.5).size() == 3);
  BOOST_TEST(predicate({0.0, 0.0, 0.0, 0.0, 2.0}, 0.5).size() == 5);
  BOOST_TEST(predicate({}, 0.5).size() == 0);
  // −(a·x − b) is (−a)·x − (−b).
  BOOST_CHECK(predicate({1.0, -2.0}, 3.0).negated() == predicate({-1.0, 2.0}, -3.0));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_builders_test
