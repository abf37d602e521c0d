#include <vernacopter/model/double_integrator.hpp>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <vector>

#include "../encode/cbc.hpp"

namespace model_double_integrator_test {

using namespace vernacopter;
using encode::testing::have_cbc;
using encode::testing::run_cbc;

namespace {

model::double_integrator small() {
  model::double_integrator d;
  d.dt = 0.5;
  d.steps = 2;
  d.max_speed = 1.0;
  d.max_acceleration = 2.0;
  d.start_position = {0.0, 0.0, 1.0};
  d.start_velocity = {0.1, 0.0, 0.0};
  d.workspace = {-1, 1, -1, 1, 0, 2};
  return d;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(double_integrator)

BOOST_AUTO_TEST_CASE(columns_rows_and_bounds) {
  milp::model m;
  const auto d = small();
  const auto t = model::add_dynamics(m, d);
  BOOST_TEST(t.steps == 2);
  BOOST_TEST(t.state.size() == 3u);
  BOOST_TEST(t.accel.size() == 2u);
  BOOST_TEST(m.num_variables() == 6 * 3 + 3 * 2);
  BOOST_TEST(m.num_rows() == 6 * 2);
  BOOST_TEST(m.num_integer() == 0);
  // Start state fixed by bounds; later samples bounded by workspace and speed.
  BOOST_TEST(m.var(t.state[0][2]).lower == 1.0);
  BOOST_TEST(m.var(t.state[0][2]).upper == 1.0);
  BOOST_TEST(m.var(t.state[0][3]).lower == 0.1);
  BOOST_TEST(m.var(t.state[1][0]).lower == -1.0);
  BOOST_TEST(m.var(t.state[1][2]).lower == 0.0);
  BOOST_TEST(m.var(t.state[2][2]).upper == 2.0);
  BOOST_TEST(m.var(t.state[2][4]).lower == -1.0);
  BOOST_TEST(m.var(t.state[2][5]).upper == 1.0);
  BOOST_TEST(m.var(t.accel[1][1]).lower == -2.0);
  BOOST_TEST(m.var(t.accel[0][0]).upper == 2.0);
}

// dt = 0.5, p0 = (0, 0, 1), v0 = (0.1, 0, 0), a0 = (1, 0, -1), a1 = (-1, 0.5, 0), by hand:
//   p1 = p0 + 0.5 v0 = (0.05, 0, 1)      v1 = v0 + 0.5 a0 = (0.6, 0, -0.5)
//   p2 = p1 + 0.5 v1 = (0.35, 0, 0.75)   v2 = v1 + 0.5 a1 = (0.1, 0.25, -0.5)
BOOST_AUTO_TEST_CASE(reproduces_hand_integrated_trajectory) {
  milp::model m;
  const auto t = model::add_dynamics(m, small());
  const double hand[3][6] = {
      {0, 0, 1, 0.1, 0, 0}, {0.05, 0, 1, 0.6, 0, -0.5}, {0.35, 0, 0.75, 0.1, 0.25, -0.5}};
  const double acc[2][3] = {{1, 0, -1}, {-1, 0.5, 0}};
  std::vector<double> x(static_cast<std::size_t>(m.num_variables()), 0.0);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 6; ++i) x[static_cast<std::size_t>(t.state[k][i])] = hand[k][i];
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) x[static_cast<std::size_t>(t.accel[k][i])] = acc[k][i];
  BOOST_TEST(m.check(x).max() < 1e-12);
  // Using v_{k+1} in the position update (semi-implicit Euler) would be a different model.
  auto y = x;
  y[static_cast<std::size_t>(t.state[2][0])] = 0.05 + 0.5 * 0.1;
  BOOST_TEST(m.check(y).max() > 0.1);

  const auto s = model::states(t, x);
  const auto a = model::accelerations(t, x);
  BOOST_TEST(s.rows() == 6);
  BOOST_TEST(s.cols() == 3);
  BOOST_TEST(a.rows() == 3);
  BOOST_TEST(a.cols() == 2);
  BOOST_TEST(s(2, 2) == 0.75);
  BOOST_TEST(s(4, 2) == 0.25);
  BOOST_TEST(a(1, 1) == 0.5);

  if (!have_cbc()) return;
  // With the accelerations fixed, the solver must find exactly the hand-integrated states.
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) {
      m.var(t.accel[k][i]).lower = acc[k][i];
      m.var(t.accel[k][i]).upper = acc[k][i];
    }
  const auto r = run_cbc(m);
  BOOST_REQUIRE(r.optimal);
  const auto sol = model::states(t, r.x);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 6; ++i) BOOST_TEST(std::abs(sol(i, k) - hand[k][i]) < 1e-9);
}

BOOST_AUTO_TEST_CASE(l1_cost_is_sum_of_absolute_accelerations) {
  milp::model m;
  auto d = small();
  d.start_velocity = {0, 0, 0};
  const auto t = model::add_dynamics(m, d);
  // Ask for vx_2 = 0.2 and vz_2 = -0.3: Σ a_x dt = 0.2, Σ a_z dt = -0.3, so the least
  // Σ|a| is (0.2 + 0.3) / 0.5 = 1.0.
  m.var(t.state[2][3]).lower = m.var(t.state[2][3]).upper = 0.2;
  m.var(t.state[2][5]).lower = m.var(t.state[2][5]).upper = -0.3;
  const auto aux = model::add_l1_acceleration_cost(m, t, 1.0);
  BOOST_TEST(aux.size() == 6u);
  BOOST_TEST(m.num_rows() == 12 + 12);
  for (int c : aux) BOOST_TEST(m.var(c).upper == 2.0);
  if (!have_cbc()) return;
  const auto r = run_cbc(m);
  BOOST_REQUIRE(r.optimal);
  BOOST_TEST(std::abs(r.objective - 1.0) < 1e-7);
  const auto a = model::accelerations(t, r.x);
  double l1 = 0;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) l1 += std::abs(a(i, k));
  BOOST_TEST(std::abs(l1 - 1.0) < 1e-7);
}

BOOST_AUTO_TEST_CASE(quadratic_cost_replaces_objective) {
  milp::model m;
  const auto t = model::add_dynamics(m, small());
  model::add_l1_acceleration_cost(m, t, 3.0);
  m.set_objective_offset(4.0);
  model::set_quadratic_acceleration_cost(m, t);
  BOOST_TEST(m.quadratic().size() == 6u);
  for (const auto& q : m.quadratic()) {
    BOOST_TEST(q.i == q.j);
    BOOST_TEST(q.value == 2.0);
  }
  std::vector<double> x(static_cast<std::size_t>(m.num_variables()), 1.0);
  x[static_cast<std::size_t>(t.accel[0][0])] = 3.0;
  x[static_cast<std::size_t>(t.accel[1][2])] = -2.0;
  // Σ‖a‖² = 9 + 1 + 1 + 1 + 1 + 4, nothing else counts.
  BOOST_TEST(m.objective_value(x) == 17.0);
  BOOST_CHECK_THROW(model::set_quadratic_acceleration_cost(m, t), std::logic_error);
}

BOOST_AUTO_TEST_CASE(rejects_inconsistent_parameters) {
  milp::model m;
  auto d = small();
  d.start_position = {0, 0, 3};  // above the workspace
  BOOST_CHECK_THROW(model::add_dynamics(m, d), std::invalid_argument);
  d = small();
  d.start_velocity = {0, 2, 0};
  BOOST_CHECK_THROW(model::add_dynamics(m, d), std::invalid_argument);
  d = small();
  d.dt = 0;
  BOOST_CHECK_THROW(model::add_dynamics(m, d), std::invalid_argument);
  d = small();
  d.steps = -1;
  BOOST_CHECK_THROW(model::add_dynamics(m, d), std::invalid_argument);
  BOOST_TEST(m.num_variables() == 0);
  d = small();
  d.steps = 0;
  const auto t = model::add_dynamics(m, d);
  BOOST_TEST(t.state.size() == 1u);
  BOOST_TEST(m.num_rows() == 0);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace model_double_integrator_test
