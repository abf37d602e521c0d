// Robustness inside constant evaluation: compile-time formulas on fixed_signal, checked by
// static_assert against hand-computed values. If this file compiles, the asserts hold; the
// run-time cases only repeat them through the Eigen path so both entry points are covered.
#include <boost/test/unit_test.hpp>
#include <limits>
#include <vernacopter/stl.hpp>

namespace stl_constexpr_test {

using namespace vernacopter::stl;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// RTAMT's trace (see robustness.cpp): req = [100, −1, −2, 5, −1], gnt = [20, −2, 10, 4, −1].
constexpr fixed_signal<2, 5> trace({{{100, 20}, {-1, -2}, {-2, 10}, {5, 4}, {-1, -1}}});
constexpr predicate req({1.0}, 0.0);
constexpr predicate gnt({0.0, 1.0}, 0.0);

template <std::size_t N>
using values = std::array<double, N>;

// always: G[0,1] req = min of neighbours, clipped at the end.
static_assert(robustness_signal(always(req, 0, 1), trace) == values<5>{-1, -2, -2, -1, -1});
static_assert(robustness(always(req, 0, 1), trace) == -1);
static_assert(robustness(always(req, 0, 4), trace) == -2);
static_assert(robustness(always(req, 0, 1), trace, 3) == -1);

// eventually: F[0,1] req.
static_assert(robustness_signal(eventually(req, 0, 1), trace) == values<5>{100, -1, 5, 5, -1});
static_assert(robustness(eventually(gnt, 1, 3), trace) == 10);  // max(−2, 10, 4)

// until, the paper's (witness inside the prefix): [20, −2, −2, 4, −1]; worked out in
// robustness.cpp, where RTAMT's [20, −1, 10, 4, −1] is compared.
static_assert(robustness_signal(until(req, gnt, 0, 4), trace) == values<5>{20, -2, -2, 4, -1});
// U[1,2] at k = 3: j = 4 only, min(gnt(4), min(req(3), req(4))) = min(−1, 5, −1) = −1.
static_assert(robustness_signal(until(req, gnt, 1, 2), trace)[3] == -1);

// release: req R[1,2] gnt = [100, 5, 5, 5, +∞].
static_assert(robustness_signal(release(req, gnt, 1, 2), trace) == values<5>{100, 5, 5, 5, inf});

// negation flips, ∧ / ∨ are min / max, implication is ¬φ ∨ ψ.
static_assert(robustness_signal(!req, trace) == values<5>{-100, 1, 2, -5, 1});
static_assert(robustness_signal(req & gnt, trace) == values<5>{20, -2, -2, 4, -1});
static_assert(robustness_signal(req | gnt, trace) == values<5>{100, -1, 10, 5, -1});
static_assert(robustness_signal(implies(req, gnt), trace) == values<5>{20, 1, 10, 4, 1});
static_assert(robustness(!always(req, 0, 1), trace) == 1);

// clipping: G[1,3] reads [k+1, min(k+3, 4)]; F[2,3] likewise.
static_assert(robustness_signal(always(req, 1, 3), trace) == values<5>{-2, -2, -1, -1, inf});
static_assert(robustness_signal(eventually(gnt, 2, 3), trace) == values<5>{10, 4, -1, -inf, -inf});

// identities on empty windows: +∞ for G and R, −∞ for F and U.
static_assert(robustness_signal(always(req, 5, 6), trace)[0] == inf);
static_assert(robustness_signal(eventually(req, 5, 6), trace)[0] == -inf);
static_assert(robustness_signal(until(req, gnt, 5, 6), trace)[0] == -inf);
static_assert(robustness_signal(release(req, gnt, 5, 6), trace)[0] == inf);
static_assert(robustness_signal(always(req, 1, 1), trace)[4] == inf);
static_assert(robustness_signal(eventually(always(req, 1, 1), 0, 0), trace)[4] == inf);

// A scalar signal through fixed_signal::scalar; nested windows.
// x = [0, 1, 2, 3, 4, 5]; F[0,2] (x ≥ 3) = [−1, 0, 1, 2, 2, 2]; G[1,2] of that.
constexpr auto ramp = fixed_signal<1, 6>::scalar({0, 1, 2, 3, 4, 5});
static_assert(robustness_signal(always(eventually(predicate({1.0}, 3.0), 0, 2), 1, 2), ramp) ==
              values<6>{0, 1, 2, 2, 2, inf});

// The reach-avoid shape on a 3-D constexpr path: hover at (4.5, 4.5, 4.5) in the goal, with a
// wall near x = 0. Inside: every shrunk face is 0.4 away (4.5 − (4 + 0.1), (5 − 0.1) − 4.5).
// Outside: the nearest grown wall face is x ≥ 0.5 + 0.1, 4.5 − 0.6 = 3.9, so ρ = 0.4.
constexpr box goal{4, 5, 4, 5, 4, 5};
constexpr box wall{0, 0.5, -1, 5, 0, 3};
constexpr auto spec = eventually(inside(goal), 0, 3) & always(outside(wall), 0, 3);
constexpr fixed_signal<3, 4> hover(
    {{{4.5, 4.5, 4.5}, {4.5, 4.5, 4.5}, {4.5, 4.5, 4.5}, {4.5, 4.5, 4.5}}});
static_assert(robustness(spec, hover) == (5 - default_tolerance) - 4.5);
static_assert(robustness(spec, hover) == 4.5 - (4 + default_tolerance));
static_assert(horizon(spec) == 3 && predicate_count(spec) == 12);
// A custom tolerance moves every face: inside(goal, 0.25) leaves 0.25.
static_assert(robustness(eventually(inside(goal, 0.25), 0, 3), hover) == 0.25);

// Usable where only constant expressions are allowed, e.g. a template argument.
static_assert(std::bool_constant<robustness(until(req, gnt, 0, 4), trace) == 20>::value);

}  // namespace

BOOST_AUTO_TEST_SUITE(constexpr_robustness)

BOOST_AUTO_TEST_CASE(the_eigen_path_agrees_with_the_constexpr_path) {
  Eigen::MatrixXd x(2, 5);
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i < 2; ++i) x(i, k) = trace(i, k);
  const auto check = [&](const auto& f) {
    const auto fixed = robustness_signal(f, trace);
    const Eigen::VectorXd dynamic = robustness_signal(f, x);
    for (int k = 0; k < 5; ++k) BOOST_TEST(fixed[std::size_t(k)] == dynamic[k]);
  };
  check(always(req, 0, 1));
  check(until(req, gnt, 0, 4));
  check(release(req, gnt, 1, 2));
  check(always(req, 1, 3));
  check((!eventually(req & gnt, 2, 3)) | gnt);
}

BOOST_AUTO_TEST_CASE(constexpr_evaluation_still_throws_at_run_time) {
  // The same function refuses a horizon past the trace (in a constant expression that is a
  // compile error instead).
  BOOST_CHECK_THROW(robustness(always(req, 0, 5), trace), std::out_of_range);
  const auto too_few_rows = fixed_signal<1, 5>::scalar({1, 2, 3, 4, 5});
  BOOST_CHECK_THROW(robustness_signal(gnt, too_few_rows), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_constexpr_test
