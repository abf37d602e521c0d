// The O(n) evaluator against the naive reference (reference.hpp) on thousands of random
// formulas and traces: run-time formulas from random_formula.hpp, and compile-time formulas
// of fixed shapes with random windows and predicates, evaluated both as compile-time types
// and converted to `formula`. Also NNF, negation and release duality, bit for bit.
#include <boost/test/unit_test.hpp>
#include <cstring>
#include <random>
#include <sstream>
#include <vernacopter/stl.hpp>

#include "random_formula.hpp"
#include "reference.hpp"

namespace stl_robustness_property_test {

using namespace vernacopter::stl;
using namespace vernacopter::stl::testing;

namespace {

std::vector<double> to_vector(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

/// Bit-for-bit equality (so +0 and −0 differ, and ±∞ must match exactly).
bool identical(const std::vector<double>& p, const std::vector<double>& q) {
  return p.size() == q.size() && std::memcmp(p.data(), q.data(), p.size() * sizeof(double)) == 0;
}

/// Equal as numbers (−0 == +0): the reference and the library add a·x and −b in different
/// orders, which can give zeros of different sign, and negating 0 gives −0, legitimately.
bool same_values(const std::vector<double>& p, const std::vector<double>& q) {
  return p == q;
}

std::string describe(const formula& f, const Eigen::MatrixXd& x) {
  std::ostringstream s;
  s << to_string(f) << "\n  on trace (" << x.cols() << " samples):\n" << x;
  return s.str();
}

/// Checks ρ(f, k) (the one-sample path of robustness(), not the signal) at every k: the
/// library and the reference must agree on when the horizon runs past the trace, and on the
/// value when it does not. F is a compile-time type or `formula`.
template <class F>
void check_at_every_k(const F& f, const Eigen::MatrixXd& x, const std::vector<double>& ref) {
  const formula rf = f;
  robustness_workspace ws;
  for (long k = 0; k < x.cols(); ++k) {
    const int kk = static_cast<int>(k);
    if (horizon(f) <= x.cols() - 1 - k) {
      BOOST_TEST(robustness(f, x, kk) == ref[std::size_t(k)]);
      BOOST_TEST(robustness(f, x, kk, ws) == ref[std::size_t(k)]);
      BOOST_TEST(reference_robustness(rf, x, k) == ref[std::size_t(k)]);
    } else {
      BOOST_CHECK_THROW(robustness(f, x, kk), std::out_of_range);
      BOOST_CHECK_THROW(robustness(f, x, kk, ws), std::out_of_range);
      BOOST_CHECK_THROW(reference_robustness(rf, x, k), std::out_of_range);
    }
  }
}

/// Random windows and predicates for the compile-time shapes below.
struct leaves {
  std::mt19937& rng;
  int max_window;
  int dims;
  predicate p() { return random_predicate(rng, dims); }
  interval w() { return random_interval(rng, max_window); }
  box b() {
    std::uniform_int_distribution<int> q(-12, 12);
    auto range = [&] {
      double lo = q(rng) / 4.0, hi = q(rng) / 4.0;
      return lo <= hi ? std::pair{lo, hi} : std::pair{hi, lo};
    };
    auto [x0, x1] = range();
    auto [y0, y1] = range();
    auto [z0, z1] = range();
    return {x0, x1, y0, y1, z0, z1};
  }
};

// Compile-time shapes: each returns a different node type; numbers are random.
auto shape_always(leaves& g) {
  auto w = g.w();
  return always(g.p(), w.a, w.b);
}
auto shape_eventually_pointwise(leaves& g) {
  auto w = g.w();
  return eventually(g.p() & !g.p(), w.a, w.b);
}
auto shape_until(leaves& g) {
  auto w = g.w();
  return until(g.p(), g.p(), w.a, w.b);
}
auto shape_release_of_eventually(leaves& g) {
  auto w = g.w(), v = g.w();
  return release(g.p() | !g.p(), eventually(g.p(), v.a, v.b), w.a, w.b);
}
auto shape_response(leaves& g) {
  auto w = g.w(), v = g.w();
  return always(implies(g.p(), eventually(g.p(), v.a, v.b)), w.a, w.b);
}
auto shape_mixed(leaves& g) {
  auto w = g.w(), v = g.w(), u = g.w();
  return (!(eventually(g.p(), w.a, w.b) & always(g.p(), v.a, v.b))) |
         until(g.p(), g.p() & g.p(), u.a, u.b);
}
auto shape_boxes(leaves& g) {
  auto w = g.w(), v = g.w();
  return eventually(inside(g.b()), w.a, w.b) & always(outside(g.b(), 0.25), v.a, v.b);
}
auto shape_nested(leaves& g) {
  auto w = g.w(), v = g.w(), u = g.w(), t = g.w();
  return always(eventually(until(g.p(), always(g.p(), t.a, t.b), u.a, u.b), v.a, v.b), w.a, w.b);
}
auto shape_flat_conjunction(leaves& g) {
  auto w = g.w(), v = g.w();
  return g.p() & always(g.p(), w.a, w.b) & !g.p() & (g.p() | eventually(g.p(), v.a, v.b));
}
auto shape_until_of_release(leaves& g) {
  auto w = g.w(), v = g.w(), u = g.w();
  return until(release(g.p(), g.p(), v.a, v.b), !release(g.p(), g.p(), u.a, u.b), w.a, w.b);
}

/// One compile-time formula: ct signal, run-time signal of its conversion, and the reference
/// must all agree bit for bit; NNF (itself compile time) too.
template <class F>
void check_static(const F& f, const Eigen::MatrixXd& x) {
  static_assert(static_formula<F>);
  const formula rf = f;
  const auto ct = to_vector(robustness_signal(f, x));
  const auto rt = to_vector(robustness_signal(rf, x));
  const auto ref = reference_signal(rf, x);
  BOOST_TEST_CONTEXT(describe(rf, x)) {
    BOOST_TEST(identical(ct, rt));
    BOOST_TEST(same_values(ct, ref));
    const auto nnf = to_nnf(f);
    static_assert(static_formula<decltype(nnf)>);
    BOOST_TEST(same_values(to_vector(robustness_signal(nnf, x)), ct));
    BOOST_CHECK(formula(nnf) == to_nnf(rf));
    check_at_every_k(f, x, ref);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(robustness_property)

BOOST_AUTO_TEST_CASE(runtime_formulas_match_reference) {
  std::mt19937 rng(20240611);
  random_formula_options o;
  o.max_depth = 4;
  o.max_window = 12;
  o.constants = true;
  robustness_workspace ws;  // reused across all formulas: stale scratch must not leak through
  int evaluated = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    o.state_dims = 1 + trial % 3;
    const formula f = random_formula(rng, o);
    // Traces from 1 sample (every window but [0, b] empty from k = 1) to longer than most
    // horizons.
    const int samples = 1 + static_cast<int>(rng() % 30);
    const Eigen::MatrixXd x = random_trace(rng, o.state_dims, samples);
    const auto ref = reference_signal(f, x);
    BOOST_TEST_CONTEXT(describe(f, x)) {
      BOOST_TEST(same_values(to_vector(robustness_signal(f, x, ws)), ref));
      check_at_every_k(f, x, ref);
    }
    ++evaluated;
  }
  BOOST_TEST(evaluated == 3000);
}

BOOST_AUTO_TEST_CASE(windows_wider_than_the_trace) {
  std::mt19937 rng(77);
  random_formula_options o;
  o.max_depth = 3;
  o.max_window = 40;
  o.state_dims = 2;
  for (int trial = 0; trial < 1000; ++trial) {
    const formula f = random_formula(rng, o);
    const Eigen::MatrixXd x = random_trace(rng, 2, 1 + static_cast<int>(rng() % 8));
    const auto ref = reference_signal(f, x);
    BOOST_TEST_CONTEXT(describe(f, x)) {
      BOOST_TEST(same_values(to_vector(robustness_signal(f, x)), ref));
      check_at_every_k(f, x, ref);
    }
  }
}

BOOST_AUTO_TEST_CASE(compile_time_shapes_match_runtime_and_reference) {
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 300; ++trial) {
    leaves g{rng, 1 + trial % 15, 3};
    const Eigen::MatrixXd x = random_trace(rng, 3, 1 + static_cast<int>(rng() % 40));
    check_static(shape_always(g), x);
    check_static(shape_eventually_pointwise(g), x);
    check_static(shape_until(g), x);
    check_static(shape_release_of_eventually(g), x);
    check_static(shape_response(g), x);
    check_static(shape_mixed(g), x);
    check_static(shape_boxes(g), x);
    check_static(shape_nested(g), x);
    check_static(shape_flat_conjunction(g), x);
    check_static(shape_until_of_release(g), x);
  }
}

BOOST_AUTO_TEST_CASE(nnf_preserves_robustness_and_negation_flips_it) {
  std::mt19937 rng(99);
  random_formula_options o;
  o.max_depth = 4;
  o.max_window = 8;
  for (int trial = 0; trial < 1500; ++trial) {
    const formula f = random_formula(rng, o);
    const Eigen::MatrixXd x = random_trace(rng, o.state_dims, 1 + static_cast<int>(rng() % 20));
    const auto rho = to_vector(robustness_signal(f, x));
    std::vector<double> minus(rho.size());
    for (std::size_t k = 0; k < rho.size(); ++k) minus[k] = -rho[k];
    BOOST_TEST_CONTEXT(describe(f, x)) {
      BOOST_TEST(same_values(to_vector(robustness_signal(to_nnf(f), x)), rho));
      BOOST_TEST(same_values(to_vector(robustness_signal(!f, x)), minus));
      BOOST_TEST(same_values(to_vector(robustness_signal(negate_nnf(f), x)), minus));
    }
  }
}

BOOST_AUTO_TEST_CASE(release_is_the_dual_of_until) {
  std::mt19937 rng(5);
  random_formula_options o;
  o.max_depth = 2;
  for (int trial = 0; trial < 500; ++trial) {
    const formula l = random_formula(rng, o), r = random_formula(rng, o);
    const interval w = random_interval(rng, 10);
    const Eigen::MatrixXd x = random_trace(rng, o.state_dims, 1 + static_cast<int>(rng() % 20));
    const auto rel = to_vector(robustness_signal(release(l, r, w.a, w.b), x));
    auto dual = to_vector(robustness_signal(until(!l, !r, w.a, w.b), x));
    for (double& v : dual) v = -v;
    BOOST_TEST(same_values(rel, dual));
  }
}

BOOST_AUTO_TEST_CASE(fixed_signal_and_eigen_agree_for_runtime_formulas) {
  std::mt19937 rng(31);
  random_formula_options o;
  o.state_dims = 2;
  for (int trial = 0; trial < 300; ++trial) {
    const formula f = random_formula(rng, o);
    const Eigen::MatrixXd x = random_trace(rng, 2, 12);
    fixed_signal<2, 12> s;
    for (int k = 0; k < 12; ++k)
      for (int i = 0; i < 2; ++i) s(i, k) = x(i, k);
    const auto a = robustness_signal(f, s);
    BOOST_TEST(same_values(std::vector<double>(a.begin(), a.end()), reference_signal(f, x)));
  }
}

BOOST_AUTO_TEST_CASE(reversed_intervals_are_rejected) {
  std::mt19937 rng(8);
  const formula p = predicate({1.0}, 0.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int b = static_cast<int>(rng() % 50);
    const int a = b + 1 + static_cast<int>(rng() % 50);
    BOOST_CHECK_THROW(always(p, a, b), std::invalid_argument);
    BOOST_CHECK_THROW(eventually(predicate({1.0}, 0.0), a, b), std::invalid_argument);
    BOOST_CHECK_THROW(until(p, p, a, b), std::invalid_argument);
    BOOST_CHECK_THROW(release(predicate({1.0}, 0.0), p, a, b), std::invalid_argument);
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_robustness_property_test
