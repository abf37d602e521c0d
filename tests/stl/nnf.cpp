// Negation normal form: negations end up on predicates (as negated predicates), the duals
// are the right ones (types for compile-time formulas, structure for `formula`), and
// robustness is preserved.
#include <boost/test/unit_test.hpp>
#include <random>
#include <type_traits>
#include <vernacopter/stl.hpp>

#include "random_formula.hpp"

namespace stl_nnf_test {

using namespace vernacopter::stl;
using namespace vernacopter::stl::testing;
namespace hana = boost::hana;

namespace {

constexpr predicate p({1.0}, 0.0), q({0.0, 1.0}, 0.5), r({0.0, 0.0, 1.0}, -1.0);
using P = predicate;
template <class... Cs>
using conj = nodes::conjunction<hana::tuple<Cs...>>;
template <class... Cs>
using disj = nodes::disjunction<hana::tuple<Cs...>>;

// The dual of each operator, as types.
static_assert(std::is_same_v<decltype(to_nnf(!p)), P>);
static_assert(std::is_same_v<decltype(to_nnf(!!p)), P>);
static_assert(std::is_same_v<decltype(to_nnf(!(p & q))), disj<P, P>>);
static_assert(std::is_same_v<decltype(to_nnf(!(p | q | r))), conj<P, P, P>>);
static_assert(std::is_same_v<decltype(to_nnf(!always(p, 0, 3))), nodes::eventually<P>>);
static_assert(std::is_same_v<decltype(to_nnf(!eventually(p, 0, 3))), nodes::always<P>>);
static_assert(std::is_same_v<decltype(to_nnf(!until(p, q, 0, 3))), nodes::release<P, P>>);
static_assert(std::is_same_v<decltype(to_nnf(!release(p, q, 0, 3))), nodes::until<P, P>>);
static_assert(std::is_same_v<decltype(to_nnf(always((!p) | q, 1, 2))), nodes::always<disj<P, P>>>);
static_assert(
    std::is_same_v<decltype(negate_nnf(p & always(q, 0, 1))), disj<P, nodes::eventually<P>>>);
// Values carry over: windows kept, predicates negated.
static_assert(to_nnf(!always(p, 2, 5)).window == interval(2, 5));
static_assert(to_nnf(!always(p, 2, 5)).child == p.negated());
static_assert(to_nnf(!p).offset() == -0.0 && to_nnf(!p).coefficient(0) == -1.0);
static_assert(to_nnf(!until(p, q, 1, 4)).left == p.negated());
static_assert(to_nnf(!until(p, q, 1, 4)).right == q.negated());

bool has_negation(const formula& f) {
  return f.visit([](const auto& n) {
    using T = std::decay_t<decltype(n)>;
    if constexpr (std::is_same_v<T, predicate>) {
      return false;
    } else if constexpr (std::is_same_v<T, nodes::negation<formula>>) {
      return true;
    } else if constexpr (requires { n.children; }) {
      for (const formula& c : n.children)
        if (has_negation(c)) return true;
      return false;
    } else if constexpr (requires { n.child; }) {
      return has_negation(n.child);
    } else {
      return has_negation(n.left) || has_negation(n.right);
    }
  });
}

}  // namespace

BOOST_AUTO_TEST_SUITE(nnf)

BOOST_AUTO_TEST_CASE(runtime_nnf_mirrors_compile_time_nnf) {
  const auto f =
      (!(until(p, !q, 0, 2) & eventually(!(r | p), 1, 3))) | always(!release(p, q, 0, 1), 2, 2);
  BOOST_CHECK(to_nnf(formula(f)) == formula(to_nnf(f)));
  BOOST_CHECK(negate_nnf(formula(f)) == formula(negate_nnf(f)));
  BOOST_CHECK(to_nnf(formula(!p)) == formula(p.negated()));
  BOOST_CHECK(to_nnf(formula(!always(p, 0, 3))) == formula(eventually(p.negated(), 0, 3)));
  BOOST_CHECK(to_nnf(formula(!until(p, q, 0, 3))) ==
              formula(release(p.negated(), q.negated(), 0, 3)));
  BOOST_CHECK(to_nnf(conjunction({})) == conjunction({}));
  BOOST_CHECK(negate_nnf(conjunction({})) == disjunction({}));  // ¬true = false
}

BOOST_AUTO_TEST_CASE(random_formulas_lose_all_negations_and_keep_robustness) {
  std::mt19937 rng(123);
  random_formula_options o;
  o.max_depth = 5;
  o.max_window = 6;
  o.constants = true;
  for (int trial = 0; trial < 800; ++trial) {
    const formula f = random_formula(rng, o);
    const formula n = to_nnf(f), m = negate_nnf(f);
    BOOST_TEST(!has_negation(n));
    BOOST_TEST(!has_negation(m));
    BOOST_CHECK(to_nnf(n) == n);  // idempotent
    BOOST_TEST(horizon(n) == horizon(f));
    BOOST_TEST(predicate_count(n) == predicate_count(f));
    const Eigen::MatrixXd x = random_trace(rng, o.state_dims, 1 + static_cast<int>(rng() % 15));
    const Eigen::VectorXd rho = robustness_signal(f, x);
    BOOST_TEST((robustness_signal(n, x).array() == rho.array()).all(), to_string(f));
    BOOST_TEST((robustness_signal(m, x).array() == -rho.array()).all(), to_string(f));
  }
}

BOOST_AUTO_TEST_CASE(nnf_preserves_robustness_on_inexact_values) {
  // Negating is exact in floating point, and so is every dual: no tolerance needed.
  std::mt19937 rng(5);
  std::normal_distribution<double> d(0.0, 3.0);
  const auto f =
      (!(until(p, !q, 0, 2) & eventually(!(r | p), 1, 3))) | always(!release(p, q, 0, 1), 2, 2);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::MatrixXd x(3, 12);
    for (int k = 0; k < 12; ++k)
      for (int i = 0; i < 3; ++i) x(i, k) = d(rng);
    const Eigen::VectorXd rho = robustness_signal(f, x);
    BOOST_TEST((robustness_signal(to_nnf(f), x).array() == rho.array()).all());
    BOOST_TEST((robustness_signal(negate_nnf(f), x).array() == -rho.array()).all());
    BOOST_TEST((robustness_signal(!f, x).array() == -rho.array()).all());
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_nnf_test
