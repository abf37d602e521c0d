#include <vernacopter/encode/encode.hpp>
#include <vernacopter/stl.hpp>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <string>

#include "../stl/random_formula.hpp"
#include "cbc.hpp"

namespace encode_encode_test {

using namespace vernacopter;
using encode::disjunction_encoding;
using encode::testing::have_cbc;
using encode::testing::run_cbc;

namespace {

/// A model whose trajectory is pinned to `trace` by equality rows, while the state columns
/// keep the box bounds [−bound, bound]: the big-M constants come from those bounds, not from
/// the (degenerate) fixed values.
struct pinned {
  milp::model m;
  model::trajectory_vars vars;
};

pinned pin(const Eigen::MatrixXd& trace, double bound = 5.0) {
  pinned p;
  const int samples = static_cast<int>(trace.cols());
  p.vars.steps = samples - 1;
  p.vars.state.resize(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k)
    for (int i = 0; i < 6; ++i) {
      const int c = p.m.add_continuous("s", -bound, bound);
      p.vars.state[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = c;
      const double v = i < trace.rows() ? trace(i, k) : 0.0;
      p.m.add_row("pin", v, v, {{c, 1.0}});
    }
  return p;
}

/// encode, checking that its stats, the model's growth and encoding_size all agree.
template <class F>
encode::stats encode_checked(milp::model& m, const F& f, const model::trajectory_vars& vars,
                             const encode::options& o) {
  const int cols0 = m.num_variables(), rows0 = m.num_rows(), ints0 = m.num_integer();
  const encode::stats s = encode::encode(m, f, vars, o);
  const encode::stats z = encode::encoding_size(f, vars.steps, o);
  BOOST_TEST(s.binaries == m.num_integer() - ints0);
  BOOST_TEST(s.continuous == m.num_variables() - cols0 - s.binaries);
  BOOST_TEST(s.rows == m.num_rows() - rows0);
  BOOST_TEST(z.binaries == s.binaries);
  BOOST_TEST(z.continuous == s.continuous);
  BOOST_TEST(z.rows == s.rows);
  for (const auto& r : m.rows())
    for (double v : r.value) BOOST_TEST(std::isfinite(v));
  return s;
}

/// Feasibility of ρ(f, 0) ≥ 0 on the pinned trace.
bool feasible(const stl::formula& f, const Eigen::MatrixXd& trace, encode::options o) {
  auto p = pin(trace);
  o.robustness_variable = false;
  o.rho_min = 0.0;
  encode_checked(p.m, f, p.vars, o);
  const auto r = run_cbc(p.m);
  return r.optimal;
}

/// The largest r with ρ(f, 0) ≥ r on the pinned trace.
double best_r(const stl::formula& f, const Eigen::MatrixXd& trace, encode::options o) {
  auto p = pin(trace);
  o.robustness_variable = true;
  o.rho_min = -100.0;
  const auto s = encode_checked(p.m, f, p.vars, o);
  BOOST_REQUIRE(s.robustness_column >= 0);
  p.m.set_objective(s.robustness_column, -1.0);
  const auto r = run_cbc(p.m);
  BOOST_REQUIRE(r.optimal);
  return r.x[static_cast<std::size_t>(s.robustness_column)];
}

// The paper's scenes (share/scenarios/*.json), as compile-time boxes.
constexpr stl::box goal{4.0, 5.0, 4.0, 5.0, 4.0, 5.0};
constexpr stl::box ra_obstacles[] = {
    {-3.0, -1.0, -0.5, 1.5, 0.5, 2.5}, {-4.5, -3.0, 0.0, 2.25, 0.5, 2.0},
    {-2.0, -1.0, 4.0, 5.0, 3.5, 4.5},  {3.0, 4.0, -3.5, -2.5, 1.0, 2.0},
    {4.0, 5.0, 0.0, 1.0, 2.0, 3.5},    {2.0, 3.5, 1.5, 2.5, 3.75, 5.0},
    {-2.0, -1.0, -2.0, -1.0, 1.0, 2.0}};
constexpr auto reach_avoid = stl::eventually(stl::inside(goal), 0, 35) &
                             stl::always(stl::outside(ra_obstacles[0]), 0, 35) &
                             stl::always(stl::outside(ra_obstacles[1]), 0, 35) &
                             stl::always(stl::outside(ra_obstacles[2]), 0, 35) &
                             stl::always(stl::outside(ra_obstacles[3]), 0, 35) &
                             stl::always(stl::outside(ra_obstacles[4]), 0, 35) &
                             stl::always(stl::outside(ra_obstacles[5]), 0, 35) &
                             stl::always(stl::outside(ra_obstacles[6]), 0, 35);

constexpr stl::box door_key{3.75, 4.75, 3.75, 4.75, 1.0, 2.0};
constexpr stl::box chest{-4.25, -3.0, -4.5, -3.75, 0.0, 0.75};
constexpr stl::box door{0.0, 0.5, -2.5, -1.0, 0.0, 2.5};
constexpr stl::box room{-5.0, 5.0, -5.0, 5.0, 0.0, 3.0};
constexpr stl::box th_walls[] = {{2.0, 5.0, 3.0, 3.5, 0.0, 3.0},
                                 {0.0, 0.5, -5.0, -2.5, 0.0, 3.0},
                                 {0.0, 0.5, -1.0, 5.0, 0.0, 3.0},
                                 {-2.25, -1.75, -5.0, 3.5, 0.0, 3.0},
                                 {0.0, 0.5, -2.5, -1.0, 2.5, 3.0}};
constexpr auto treasure_hunt =
    stl::eventually(stl::inside(door_key), 0, 42) & stl::eventually(stl::inside(chest), 0, 100) &
    stl::always(stl::outside(th_walls[0]), 0, 100) &
    stl::always(stl::outside(th_walls[1]), 0, 100) &
    stl::always(stl::outside(th_walls[2]), 0, 100) &
    stl::always(stl::outside(th_walls[3]), 0, 100) &
    stl::always(stl::outside(th_walls[4]), 0, 100) & stl::always(stl::inside(room), 0, 100) &
    stl::until(stl::outside(door), stl::inside(door_key), 0, 100);

constexpr encode::options standard{};
constexpr encode::options logarithmic{.disjunctions = disjunction_encoding::logarithmic};

// Hand counts, standard encoding, segment safety on (N = 35):
//   F[0,35] inside(goal): 36 alternatives → 35 binaries, 1 continuous, 1 + 36·6 rows;
//   G[0,35] outside(o): one 6-way choice for each k = 0..34 (k = 35 is covered by k = 34):
//     35·5 binaries, 35 continuous, 35·(1 + 6·2) rows; seven of them.
static_assert(encode::encoding_size(reach_avoid, 35, standard).binaries == 35 + 7 * 35 * 5);
static_assert(encode::encoding_size(reach_avoid, 35, standard).continuous == 1 + 7 * 35);
static_assert(encode::encoding_size(reach_avoid, 35, standard).rows == 1 + 216 + 7 * 35 * 13);
// Logarithmic: ⌈log₂ 36⌉ = 6 and ⌈log₂ 6⌉ = 3 binaries.
static_assert(encode::encoding_size(reach_avoid, 35, logarithmic).binaries == 6 + 7 * 35 * 3);
// Without segment safety every sample k = 0..35 makes its own choice.
static_assert(encode::encoding_size(reach_avoid, 35, {.segment_safety = false}).binaries ==
              35 + 7 * 36 * 5);
// Treasure hunt (N = 100): F[0,42] 42; F[0,100] 100; five walls 5·100·5; the room none;
// until: a chain of 101 positions (100 binaries) and outside(door) at each of its 101 steps
// (5 each).
static_assert(encode::encoding_size(treasure_hunt, 100, standard).binaries ==
              42 + 100 + 5 * 100 * 5 + 100 + 101 * 5);
// Logarithmic: 6 + 7 + 5·100·3 + 7 + 101·3.
static_assert(encode::encoding_size(treasure_hunt, 100, logarithmic).binaries ==
              6 + 7 + 5 * 100 * 3 + 7 + 101 * 3);

// until and release at the root, by hand (p, q single predicates):
//   p U[2,5] q: p on [0, 1] (2 rows); a chain of 4 positions: 3 binaries, 2 rows (h1 ≤ 1 is a
//   bound); p and q at each position (8 rows). Logarithmic: 3 continuous h, ⌈log₂ 4⌉ = 2
//   binaries and 4 code rows on top.
//   p R[1,3] q: a chain over the first φ step c ∈ [0, 3] or none, 5 positions: 4 binaries,
//   3 rows; p at 4 steps, q at 3. Logarithmic: 4 continuous, 3 binaries, 6 code rows.
constexpr auto p0 = stl::predicate::axis_bound(0, +1, 0.0);
constexpr auto q0 = stl::predicate::axis_bound(1, +1, 0.0);
static_assert(encode::encoding_size(stl::until(p0, q0, 2, 5), 5).binaries == 3);
static_assert(encode::encoding_size(stl::until(p0, q0, 2, 5), 5).continuous == 0);
static_assert(encode::encoding_size(stl::until(p0, q0, 2, 5), 5).rows == 2 + 2 + 8);
static_assert(encode::encoding_size(stl::until(p0, q0, 2, 5), 5, logarithmic).binaries == 2);
static_assert(encode::encoding_size(stl::until(p0, q0, 2, 5), 5, logarithmic).continuous == 3);
static_assert(encode::encoding_size(stl::until(p0, q0, 2, 5), 5, logarithmic).rows == 12 + 4);
static_assert(encode::encoding_size(stl::release(p0, q0, 1, 3), 3).binaries == 4);
static_assert(encode::encoding_size(stl::release(p0, q0, 1, 3), 3).rows == 3 + 4 + 3);
static_assert(encode::encoding_size(stl::release(p0, q0, 1, 3), 3, logarithmic).binaries == 3);
static_assert(encode::encoding_size(stl::release(p0, q0, 1, 3), 3, logarithmic).rows == 10 + 6);
// Negation goes through NNF: ¬G ¬p is F p, and costs the same.
static_assert(encode::encoding_size(!stl::always(!p0, 0, 4), 4).binaries ==
              encode::encoding_size(stl::eventually(p0, 0, 4), 4).binaries);
// The robustness column is one more continuous column and nothing else.
static_assert(encode::encoding_size(reach_avoid, 35, {.robustness_variable = true}).continuous ==
              encode::encoding_size(reach_avoid, 35).continuous + 1);

}  // namespace

BOOST_AUTO_TEST_SUITE(encode_suite)

BOOST_AUTO_TEST_CASE(paper_spec_figures) {
  // stlpy's encoding: one binary per predicate per step, as the paper's optimizer uses.
  constexpr int stlpy_reach_avoid = 1728, stlpy_treasure_hunt = 4248;
  for (const auto& [name, o] :
       {std::pair{"standard", standard}, std::pair{"logarithmic", logarithmic}}) {
    const auto ra = encode::encoding_size(reach_avoid, 35, o);
    const auto th = encode::encoding_size(treasure_hunt, 100, o);
    BOOST_TEST_MESSAGE("reach-avoid " << name << ": " << ra.binaries << " binaries, "
                                      << ra.continuous << " continuous, " << ra.rows
                                      << " rows (stlpy " << stlpy_reach_avoid << " binaries)");
    BOOST_TEST_MESSAGE("treasure hunt " << name << ": " << th.binaries << " binaries, "
                                        << th.continuous << " continuous, " << th.rows
                                        << " rows (stlpy " << stlpy_treasure_hunt << " binaries)");
    BOOST_TEST(ra.binaries < stlpy_reach_avoid);
    BOOST_TEST(th.binaries < stlpy_treasure_hunt);
  }
  // The same figures from a real model built on the paper's dynamics.
  milp::model m;
  model::double_integrator d;
  d.steps = 35;
  d.start_position = {-3.5, -3.5, 0.5};
  const auto vars = model::add_dynamics(m, d);
  const auto s = encode_checked(m, reach_avoid, vars, standard);
  BOOST_TEST(s.binaries == 1260);
  // Run-time formulas count the same as compile-time ones.
  const stl::formula th = treasure_hunt;
  BOOST_TEST(encode::encoding_size(th, 100).binaries ==
             encode::encoding_size(treasure_hunt, 100).binaries);
  BOOST_TEST(encode::encoding_size(th, 100).rows == encode::encoding_size(treasure_hunt, 100).rows);
}

BOOST_AUTO_TEST_CASE(big_m_comes_from_bounds) {
  // F[0,1] (x ≥ 4.1), x_0 = 0 fixed, x_1 ∈ [−5, 5]. One binary z: alternative k = 0 is z,
  // k = 1 is 1 − z. x_0 − 4.1 ≤ −4.1 can never reach 0, so by hand the rows are
  //   z ≤ 0 (no M)                     and      x_1 − 9.1·(1 − z) ≥ 4.1 − 9.1,
  // the latter written x_1 + 9.1·z ≥ 4.1: M = −lo(x_1 − 4.1) = 9.1.
  milp::model m;
  model::double_integrator d;
  d.steps = 1;
  const auto vars = model::add_dynamics(m, d);
  const auto f = stl::eventually(stl::predicate::axis_bound(0, +1, 4.1), 0, 1);
  const int rows0 = m.num_rows();
  const auto s = encode_checked(m, f, vars, standard);
  BOOST_TEST(s.binaries == 1);
  BOOST_TEST(s.rows == 2);
  BOOST_TEST(std::abs(s.largest_big_m - 9.1) < 1e-12);
  const auto& r0 = m.constraint(rows0);
  const auto& r1 = m.constraint(rows0 + 1);
  const int z = m.num_variables() - 1;
  BOOST_TEST((m.var(z).type == milp::var_type::binary));
  auto coef = [](const milp::row& r, int col) {
    for (std::size_t t = 0; t < r.index.size(); ++t)
      if (r.index[t] == col) return r.value[t];
    return 0.0;
  };
  BOOST_TEST(r0.index.size() == 1u);
  BOOST_TEST(coef(r0, z) == 1.0);
  BOOST_TEST(r0.upper == 0.0);
  BOOST_TEST(r0.lower == -milp::inf);
  BOOST_TEST(r1.index.size() == 2u);
  BOOST_TEST(coef(r1, vars.state[1][0]) == 1.0);
  BOOST_TEST(std::abs(coef(r1, z) - 9.1) < 1e-12);
  BOOST_TEST(std::abs(r1.lower - 4.1) < 1e-12);
  BOOST_TEST(r1.upper == milp::inf);

  // With the robustness column: r ≤ bound of ρ = 5 − 4.1 = 0.9, so M = 0.9 + 9.1 = 10, and M
  // never exceeds the range of what it relaxes, (x − 4.1 − r) ∈ [−9.1 − 0.9, 0.9 + 1].
  milp::model m2;
  const auto vars2 = model::add_dynamics(m2, d);
  const auto s2 = encode_checked(m2, f, vars2, {.rho_min = -1.0, .robustness_variable = true});
  BOOST_TEST(std::abs(m2.var(s2.robustness_column).upper - 0.9) < 1e-12);
  BOOST_TEST(m2.var(s2.robustness_column).lower == -1.0);
  BOOST_TEST(std::abs(s2.largest_big_m - 10.0) < 1e-12);

  // The paper's reach-avoid on the paper's workspace: no M above the widest predicate range
  // (10 m) plus the robustness range.
  milp::model m3;
  model::double_integrator pd;
  pd.start_position = {-3.5, -3.5, 0.5};
  const auto s3 = encode_checked(m3, reach_avoid, model::add_dynamics(m3, pd), standard);
  BOOST_TEST(s3.largest_big_m > 0.0);
  BOOST_TEST(s3.largest_big_m <= 10.0);
}

BOOST_AUTO_TEST_CASE(unbounded_state_is_rejected_not_guessed) {
  milp::model m;
  model::trajectory_vars v;
  v.steps = 1;
  v.state.resize(2);
  for (auto& s : v.state)
    for (auto& c : s) c = m.add_continuous("free", -milp::inf, milp::inf);
  const auto f = stl::predicate::axis_bound(0, +1, 1.0) | stl::predicate::axis_bound(1, +1, 1.0);
  BOOST_CHECK_THROW(encode::encode(m, f, v), std::invalid_argument);
  // An always-on predicate needs no M and is fine.
  milp::model m2;
  model::trajectory_vars v2 = v;
  for (auto& s : v2.state)
    for (auto& c : s) c = m2.add_continuous("free", -milp::inf, milp::inf);
  BOOST_CHECK_NO_THROW(
      encode::encode(m2, stl::always(stl::predicate::axis_bound(0, +1, 1.0), 0, 1), v2));
}

BOOST_AUTO_TEST_CASE(horizon_beyond_trajectory_throws) {
  milp::model m;
  model::double_integrator d;
  d.steps = 10;
  const auto vars = model::add_dynamics(m, d);
  const auto f = stl::eventually(stl::inside(goal), 0, 11);
  try {
    encode::encode(m, f, vars);
    BOOST_FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("horizon is 11") != std::string::npos);
  }
  BOOST_CHECK_THROW(encode::encoding_size(f, 10), std::invalid_argument);
  BOOST_CHECK_NO_THROW(encode::encode(m, f, model::add_dynamics(m, {.steps = 11})));
}

BOOST_AUTO_TEST_CASE(until_is_linear_in_the_window) {
  // G[0,g] (p U[0,w] q): a chain of w+1 positions (w binaries, w rows with a binary base)
  // per outer step, p and q single predicates: O(g·w), not O(g·w²).
  const auto p = stl::predicate::axis_bound(0, +1, 0.0);
  const auto q = stl::predicate::axis_bound(1, +1, 0.0);
  for (int w : {1, 5, 20}) {
    const int g = 10;
    const auto f = stl::always(stl::until(p, q, 0, w), 0, g);
    const auto s = encode::encoding_size(f, g + w);
    BOOST_TEST(s.binaries == (g + 1) * w);
    // per outer step: w − 1 chain rows (base always on), w+1 p rows, w+1 q rows.
    BOOST_TEST(s.rows == (g + 1) * ((w - 1) + 2 * (w + 1)));
    const auto u = encode::encoding_size(stl::until(p, q, 3, 3 + w), 3 + w);
    BOOST_TEST(u.binaries == w);
    BOOST_TEST(u.rows == 3 + (w - 1) + 2 * (w + 1));
  }
}

BOOST_AUTO_TEST_CASE(random_formulas_agree_with_the_evaluator) {
  if (!have_cbc()) return;
  std::mt19937 rng(20240917);
  stl::testing::random_formula_options o;
  o.max_depth = 3;
  o.max_window = 3;
  o.state_dims = 2;
  o.constants = true;
  int decided = 0, positive = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const stl::formula f = stl::testing::random_formula(rng, o);
    const int h = stl::horizon(f);
    const int samples = h + 1 + static_cast<int>(rng() % 2);
    const Eigen::MatrixXd trace = stl::testing::random_trace(rng, 2, samples);
    const double rho = stl::robustness(f, trace);
    BOOST_TEST_CONTEXT("trial " << trial << ": " << stl::to_string(f) << ", rho = " << rho) {
      for (const auto enc : {disjunction_encoding::standard, disjunction_encoding::logarithmic}) {
        encode::options exact{.segment_safety = false, .disjunctions = enc};
        if (std::abs(rho) > 1e-6) {
          ++decided;
          positive += rho > 0;
          BOOST_TEST(feasible(f, trace, exact) == (rho > 0));
        }
        if (std::isfinite(rho)) BOOST_TEST(std::abs(best_r(f, trace, exact) - rho) < 1e-5);
      }
      // Segment safety only ever strengthens: whatever it admits, the samples satisfy.
      if (std::isfinite(rho)) BOOST_TEST(best_r(f, trace, {}) <= rho + 1e-5);
    }
  }
  BOOST_TEST_MESSAGE(decided << " decided feasibility checks, " << positive << " satisfied");
  BOOST_TEST(positive > 5);
  BOOST_TEST(decided - positive > 5);
}

BOOST_AUTO_TEST_CASE(logarithmic_uses_fewer_binaries) {
  const auto f = stl::eventually(stl::inside(goal), 0, 20) | stl::always(stl::outside(door), 0, 20);
  const auto s = encode::encoding_size(f, 20, standard);
  const auto l = encode::encoding_size(f, 20, logarithmic);
  // Standard: 1 (top-level or) + 20 (F) + 20·5 (G outside, segment safe); log: 1 + 5 + 20·3.
  BOOST_TEST(s.binaries == 1 + 20 + 100);
  BOOST_TEST(l.binaries == 1 + 5 + 60);
  // Small choices are the same in both.
  const auto two = stl::predicate::axis_bound(0, +1, 0) | stl::predicate::axis_bound(1, +1, 0);
  BOOST_TEST(encode::encoding_size(two, 0, logarithmic).binaries == 1);
  BOOST_TEST(encode::encoding_size(two, 0, logarithmic).rows == encode::encoding_size(two, 0).rows);
}

BOOST_AUTO_TEST_CASE(segment_safety_forbids_corner_cutting) {
  // Obstacle [0,1]² (z unbounded in effect), grown by 0.1 to [−0.1, 1.1]². Samples
  // (−0.3, 0.3) (west of it) and (0.3, 1.5) (north of it): each sample is outside, but the
  // segment passes (0, 0.9), inside the box. No face separates both samples.
  Eigen::MatrixXd trace(3, 2);
  trace << -0.3, 0.3,  //
      0.3, 1.5,        //
      0.0, 0.0;
  const stl::box obstacle{0, 1, 0, 1, -4, 4};
  const auto f = stl::always(stl::outside(obstacle), 0, 1);
  BOOST_TEST(stl::robustness(f, trace) > 0.1);
  if (!have_cbc()) return;
  BOOST_TEST(feasible(f, trace, {.segment_safety = false}));
  BOOST_TEST(!feasible(f, trace, {.segment_safety = true}));
  BOOST_TEST(!feasible(f, trace, logarithmic));
  // Moving the second sample west of the box too gives a shared face: allowed again.
  trace(0, 1) = -0.5;
  BOOST_TEST(feasible(f, trace, {.segment_safety = true}));
  BOOST_TEST(feasible(f, trace, logarithmic));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace encode_encode_test
