#include <vernacopter/encode/bounds.hpp>
#include <vernacopter/stl.hpp>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "../stl/random_formula.hpp"

namespace encode_bounds_test {

using namespace vernacopter;

namespace {

struct boxed {
  milp::model m;
  model::trajectory_vars vars;
  Eigen::MatrixXd lo, hi;
};

/// Six state columns per sample with random bounds, wide or degenerate.
boxed random_bounds(std::mt19937& rng, int samples) {
  std::uniform_int_distribution<int> eighth(-32, 32);
  boxed b;
  b.vars.steps = samples - 1;
  b.vars.state.resize(static_cast<std::size_t>(samples));
  b.lo.resize(6, samples);
  b.hi.resize(6, samples);
  for (int k = 0; k < samples; ++k)
    for (int i = 0; i < 6; ++i) {
      double l = eighth(rng) / 8.0, h = eighth(rng) / 8.0;
      if (rng() % 5 == 0) h = l;
      if (l > h) std::swap(l, h);
      b.lo(i, k) = l;
      b.hi(i, k) = h;
      b.vars.state[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] =
          b.m.add_continuous("s", l, h);
    }
  return b;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(encode_bounds)

BOOST_AUTO_TEST_CASE(predicate_range_by_hand) {
  milp::model m;
  std::array<int, 6> s{};
  const double lo[6] = {-1, 0, 2, -0.5, 0, 0}, hi[6] = {3, 1, 2, 0.5, 0, 0};
  for (int i = 0; i < 6; ++i) s[static_cast<std::size_t>(i)] = m.add_continuous("s", lo[i], hi[i]);
  // 2x − 3y + z + vx − 1 over x ∈ [−1, 3], y ∈ [0, 1], z = 2, vx ∈ [−0.5, 0.5]:
  // lo = −2 − 3 + 2 − 0.5 − 1 = −4.5, hi = 6 − 0 + 2 + 0.5 − 1 = 7.5.
  const auto r = encode::predicate_range(stl::predicate({2, -3, 1, 1}, 1), m, s);
  BOOST_TEST(r.lo == -4.5);
  BOOST_TEST(r.hi == 7.5);
  // An unbounded column gives an infinite side only where its coefficient points.
  m.var(s[1]).upper = milp::inf;
  const auto u = encode::predicate_range(stl::predicate({2, -3, 1, 1}, 1), m, s);
  BOOST_TEST(u.lo == -milp::inf);
  BOOST_TEST(u.hi == 7.5);
}

BOOST_AUTO_TEST_CASE(robustness_lies_within_its_bounds) {
  std::mt19937 rng(5);
  stl::testing::random_formula_options o;
  o.max_depth = 4;
  o.max_window = 4;
  o.state_dims = 6;
  o.constants = true;
  int tight = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const stl::formula f = stl::testing::random_formula(rng, o);
    const int samples = 1 + static_cast<int>(rng() % 12);
    auto b = random_bounds(rng, samples);
    const auto bounds = encode::bound_robustness(f, b.m, b.vars);
    BOOST_REQUIRE(bounds.lo.size() == static_cast<std::size_t>(samples));
    for (int t = 0; t < 5; ++t) {
      // Random points of the box, and its corners (where linear predicates are extreme).
      Eigen::MatrixXd x(6, samples);
      for (int k = 0; k < samples; ++k)
        for (int i = 0; i < 6; ++i) {
          const double w = t < 2 ? double(t) : std::uniform_real_distribution<double>(0, 1)(rng);
          x(i, k) = b.lo(i, k) + w * (b.hi(i, k) - b.lo(i, k));
        }
      const Eigen::VectorXd rho = stl::robustness_signal(f, x);
      for (int k = 0; k < samples; ++k) {
        BOOST_TEST(rho(k) >= bounds.lo[static_cast<std::size_t>(k)] - 1e-12);
        BOOST_TEST(rho(k) <= bounds.hi[static_cast<std::size_t>(k)] + 1e-12);
      }
    }
    // For a single predicate the bounds are attained: they are exact, not just valid.
    const auto p = stl::testing::random_predicate(rng, 6);
    const auto pb = encode::bound_robustness(p, b.m, b.vars);
    Eigen::MatrixXd corner(6, samples);
    for (int k = 0; k < samples; ++k)
      for (int i = 0; i < 6; ++i) corner(i, k) = p.coefficient(i) > 0 ? b.hi(i, k) : b.lo(i, k);
    const Eigen::VectorXd top = stl::robustness_signal(p, corner);
    for (int k = 0; k < samples; ++k) tight += top(k) == pb.hi[static_cast<std::size_t>(k)];
    BOOST_TEST(pb.predicate_cap == *std::max_element(pb.hi.begin(), pb.hi.end()));
  }
  BOOST_TEST(tight > 300);
}

BOOST_AUTO_TEST_CASE(temporal_bounds_by_hand) {
  // x_k ∈ [k, k + 1] for k = 0..3. F[1,2] (x ≥ 0) at k = 0: max over k = 1, 2 → [2, 3];
  // G[0,3] at k = 0 → [0, 1]; x U[1,2] (x ≥ 2.5) at 0: the prefix min x ≥ [0, 1] caps it.
  milp::model m;
  model::trajectory_vars v;
  v.steps = 3;
  v.state.resize(4);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 6; ++i)
      v.state[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] =
          m.add_continuous("s", i == 0 ? k : 0, i == 0 ? k + 1 : 0);
  const auto x = stl::predicate({1.0}, 0.0);
  const auto F = encode::bound_robustness(stl::eventually(x, 1, 2), m, v);
  BOOST_TEST(F.lo[0] == 2.0);
  BOOST_TEST(F.hi[0] == 3.0);
  BOOST_TEST(F.lo[3] == -milp::inf);  // window clipped empty
  const auto G = encode::bound_robustness(stl::always(x, 0, 3), m, v);
  BOOST_TEST(G.lo[0] == 0.0);
  BOOST_TEST(G.hi[0] == 1.0);
  const auto U = encode::bound_robustness(stl::until(x, stl::predicate({1.0}, 2.5), 1, 2), m, v);
  // ψ = x − 2.5 ∈ [−0.5, 0.5] at k = 2 and [−1.5, −0.5] at k = 1; φ's prefix min ∈ [0, 1].
  BOOST_TEST(U.lo[0] == -0.5);
  BOOST_TEST(U.hi[0] == 0.5);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace encode_bounds_test
