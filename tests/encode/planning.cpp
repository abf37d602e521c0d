// The encoder on the double integrator: plans found by an external solver (cbc) are checked
// by the robustness evaluator and, between samples, geometrically.

#include <vernacopter/encode/encode.hpp>
#include <vernacopter/model/double_integrator.hpp>
#include <vernacopter/stl.hpp>

#include <boost/test/unit_test.hpp>

#include <cmath>

#include "cbc.hpp"

namespace encode_planning_test {

using namespace vernacopter;
using encode::testing::have_cbc;
using encode::testing::run_cbc;

namespace {

// A wall between start and goal; the way round is north or south of it.
constexpr stl::box wall{0.7, 1.1, -0.8, 0.8, 0.0, 2.0};
constexpr stl::box target{1.7, 2.3, -0.3, 0.3, 0.2, 0.8};
constexpr int steps = 12;
constexpr auto spec =
    stl::eventually(stl::inside(target), 0, steps) & stl::always(stl::outside(wall), 0, steps);

model::double_integrator scene() {
  model::double_integrator d;
  d.dt = 0.7;
  d.steps = steps;
  d.start_position = {0.0, 0.0, 0.5};
  d.workspace = {-1.0, 3.0, -2.0, 2.0, 0.0, 2.0};
  return d;
}

/// Smallest distance by which a point of the segments between samples enters the box
/// (negative: how far it stays out), checked on a fine subdivision.
double deepest_entry(const Eigen::MatrixXd& s, const stl::box& b) {
  double deepest = -1e9;
  for (Eigen::Index k = 0; k + 1 < s.cols(); ++k)
    for (int t = 0; t <= 200; ++t) {
      const Eigen::Vector3d p =
          s.block<3, 1>(0, k) + (t / 200.0) * (s.block<3, 1>(0, k + 1) - s.block<3, 1>(0, k));
      double depth = 1e9;  // inside depth: distance to the nearest face, if inside
      for (int i = 0; i < 3; ++i) depth = std::min({depth, p(i) - b.min(i), b.max(i) - p(i)});
      deepest = std::max(deepest, depth);
    }
  return deepest;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(encode_planning)

BOOST_AUTO_TEST_CASE(segment_safe_plan_satisfies_spec_between_samples) {
  if (!have_cbc()) return;
  for (const auto enc :
       {encode::disjunction_encoding::standard, encode::disjunction_encoding::logarithmic}) {
    milp::model m;
    const auto vars = model::add_dynamics(m, scene());
    encode::encode(m, spec, vars, {.disjunctions = enc});
    model::add_l1_acceleration_cost(m, vars);
    const auto r = run_cbc(m);
    BOOST_REQUIRE(r.optimal);
    const Eigen::MatrixXd s = model::states(vars, r.x);
    BOOST_TEST(stl::robustness(spec, s) >= -1e-6);
    // Robustness ≥ 0 with the 0.1 m margin, now along the segments too.
    BOOST_TEST(deepest_entry(s, wall) < -0.1 + 1e-6);
  }
}

BOOST_AUTO_TEST_CASE(most_robust_plan_matches_evaluator) {
  if (!have_cbc()) return;
  milp::model m;
  const auto vars = model::add_dynamics(m, scene());
  const auto st = encode::encode(
      m, spec, vars, {.rho_min = -1.0, .segment_safety = false, .robustness_variable = true});
  m.set_objective(st.robustness_column, -1.0);
  const auto r = run_cbc(m);
  BOOST_REQUIRE(r.optimal);
  const double best = r.x[static_cast<std::size_t>(st.robustness_column)];
  const Eigen::MatrixXd s = model::states(vars, r.x);
  // ρ ≥ r holds for the returned path, and r is as large as the path allows.
  BOOST_TEST(std::abs(stl::robustness(spec, s) - best) < 1e-5);
  // The target is 0.6 m wide with a 0.1 m margin each side: at best 0.2 in x and y, and z
  // reaches it too; the wall is no tighter than that.
  BOOST_TEST(best <= 0.2 + 1e-6);
  BOOST_TEST(best > 0.1);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace encode_planning_test
