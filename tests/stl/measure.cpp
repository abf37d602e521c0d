// Static figures of a formula: horizon, predicate count, state dimensions; constexpr for
// compile-time formulas and the same for their run-time conversions.
#include <boost/test/unit_test.hpp>
#include <random>
#include <vernacopter/stl.hpp>

#include "random_formula.hpp"
#include "reference.hpp"

namespace stl_measure_test {

using namespace vernacopter::stl;
using namespace vernacopter::stl::testing;

namespace {

constexpr predicate x0({1.0}, 0.0), y0({0.0, 1.0}, 0.0), vz({0, 0, 0, 0, 0, 1.0}, 0.0);
constexpr box goal{4, 5, 4, 5, 4, 5};

// Horizon: windows add along a path, the deepest path counts; until/release add their b to
// the larger of both sides (the left side is read up to k + b too).
static_assert(horizon(x0) == 0);
static_assert(horizon(!x0) == 0);
static_assert(horizon(always(x0, 2, 7)) == 7);
static_assert(horizon(always(eventually(x0, 1, 3), 2, 7)) == 10);
static_assert(horizon(always(x0, 0, 7) & eventually(y0, 3, 9)) == 9);
static_assert(horizon(until(always(x0, 0, 4), y0, 1, 2)) == 6);
static_assert(horizon(release(x0, eventually(y0, 0, 5), 0, 3)) == 8);
static_assert(horizon(!eventually(x0 | always(y0, 1, 1), 0, 2)) == 3);
// Predicates counted with repetition; a box has six.
static_assert(predicate_count(x0 & x0 & x0) == 3);
static_assert(predicate_count(inside(goal)) == 6);
static_assert(predicate_count(until(inside(goal), outside(goal) | x0, 0, 1)) == 13);
// State dimensions: 1 + the highest component read.
static_assert(measure(x0).state_dims == 1);
static_assert(measure(y0 & x0).state_dims == 2);
static_assert(measure(inside(goal)).state_dims == 3);
static_assert(measure(always(vz, 0, 1) | x0).state_dims == 6);
static_assert(measure(predicate({}, 1.0)).state_dims == 0);

}  // namespace

BOOST_AUTO_TEST_SUITE(measures)

BOOST_AUTO_TEST_CASE(runtime_formulas_measure_the_same) {
  const auto f = until(always(x0, 0, 4), inside(goal), 1, 2) & eventually(vz, 0, 9);
  const formula g = f;
  BOOST_TEST(horizon(g) == horizon(f));
  BOOST_TEST(horizon(g) == 9);
  BOOST_TEST(predicate_count(g) == 8);
  BOOST_TEST(measure(g).state_dims == 6);
  BOOST_TEST(measure(g).temporaries == measure(f).temporaries);
  BOOST_TEST(predicate_count(conjunction({})) == 0);
  BOOST_TEST(horizon(disjunction({})) == 0);
}

BOOST_AUTO_TEST_CASE(horizon_is_what_the_definition_reads) {
  // Against the reference's own horizon (read off the definitions) on random formulas.
  std::mt19937 rng(2);
  random_formula_options o;
  o.max_depth = 5;
  o.max_window = 20;
  for (int trial = 0; trial < 500; ++trial) {
    const formula f = random_formula(rng, o);
    BOOST_TEST(horizon(f) == testing::detail::ref_horizon(f), to_string(f));
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_measure_test
