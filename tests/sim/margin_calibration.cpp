// The margin a flight needs (sim/margin_calibration.hpp): the manoeuvre keeps the double
// integrator's limits; the calibration is reproducible and grows with the disturbances; a plan
// at the calibrated margin flown under those disturbances (seeds the calibration never saw)
// keeps the spec's robustness >= 0, where the margin-0 plan does not.
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/sim/margin_calibration.hpp>
#include <vernacopter/stl/parse.hpp>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "reach_avoid.hpp"

namespace sim_margin_calibration_test {

namespace fs = std::filesystem;
namespace vp = vernacopter::plan;
namespace sim = vernacopter::sim;
namespace stl = vernacopter::stl;

namespace {

vp::scenario reach_avoid() {
  return vernacopter::test::paper_reach_avoid::scene();
}

stl::formula gpt4o_spec(const vp::scenario& sc) {
  return vernacopter::test::paper_reach_avoid::gpt4o_spec(sc);
}

sim::options gusty(double rate, double speed, double noise) {
  sim::options o;
  o.disturb.random_gust_rate = rate;
  o.disturb.random_gust_speed = speed;
  o.disturb.position_noise = o.disturb.velocity_noise = noise;
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(margin_calibration)

BOOST_AUTO_TEST_CASE(the_manoeuvre_keeps_the_limits) {
  const vp::scenario sc = reach_avoid();
  const Eigen::MatrixXd st = sim::calibration_manoeuvre(sc, 5);
  BOOST_REQUIRE(st.cols() == sc.steps() + 1);
  for (Eigen::Index k = 0; k + 1 < st.cols(); ++k)
    for (int i = 0; i < 3; ++i) {
      BOOST_TEST(std::abs(st(3 + i, k)) <= sc.max_speed + 1e-12);
      const double a = (st(3 + i, k + 1) - st(3 + i, k)) / sc.dt;
      BOOST_TEST(std::abs(a) <= sc.max_acceleration + 1e-9);
      // The double integrator's own position update.
      BOOST_TEST(st(i, k + 1) == st(i, k) + sc.dt * st(3 + i, k) + 0.5 * sc.dt * sc.dt * a,
                 boost::test_tools::tolerance(1e-9));
    }
  // It reverses: both signs of velocity on x.
  BOOST_TEST(st.row(3).maxCoeff() > 0.4 * sc.max_speed);
  BOOST_TEST(st.row(3).minCoeff() < -0.4 * sc.max_speed);
}

BOOST_AUTO_TEST_CASE(calibration_is_seeded_and_grows_with_the_air) {
  const vp::scenario sc = reach_avoid();
  sim::calibration_options c;
  c.flights = 5;
  const auto calm = sim::calibrate_margin(sc, sim::options{}, c);
  const auto calm2 = sim::calibrate_margin(sc, sim::options{}, c);
  const auto windy = sim::calibrate_margin(sc, gusty(0.3, 5, 0.005), c);
  BOOST_TEST_MESSAGE("calm " << calm.margin << " m, gusts 0.3/s at 5 m/s " << windy.margin << " m");
  BOOST_TEST(calm.margin == calm2.margin);
  BOOST_TEST(calm.errors.size() == 5u);
  BOOST_TEST(calm.margin > 0.0);
  BOOST_TEST(calm.margin < 0.1);  // the controller tracks the plan within the box tolerance
  BOOST_TEST(windy.margin > calm.margin);
  BOOST_CHECK_THROW(sim::calibrate_margin(sc, sim::options{}, {.flights = 0}),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_plan_at_the_calibrated_margin_flies_within_its_spec) {
  const vp::scenario sc = reach_avoid();
  const stl::formula f = gpt4o_spec(sc);
  const sim::options air = gusty(0.2, 2, 0.002);
  const auto cal = sim::calibrate_margin(sc, air);
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 60;
  const vp::result bare = vp::solve(sc, f, o);
  o.margin = cal.margin;
  const vp::result kept = vp::solve(sc, f, o);
  BOOST_REQUIRE((bare.status == vp::status::satisfied));
  BOOST_REQUIRE((kept.status == vp::status::satisfied));
  BOOST_TEST(stl::robustness(f, kept.states) >= cal.margin);
  int bare_ok = 0, kept_ok = 0;
  const int flights = 8;
  for (int seed = 1; seed <= flights; ++seed) {
    sim::options fo = air;
    fo.disturb.seed = static_cast<std::uint64_t>(seed);
    const sim::flight a = sim::simulate(sc, bare, f, fo);
    const sim::flight b = sim::simulate(sc, kept, f, fo);
    bare_ok += a.satisfies_spec();
    kept_ok += b.satisfies_spec();
    BOOST_TEST(b.flown_tasks.collision_free);
    BOOST_TEST(b.kept_promises());  // with no slack
  }
  BOOST_TEST_MESSAGE("margin " << cal.margin << " m: " << kept_ok << " of " << flights
                               << " flights satisfy the spec; at margin 0: " << bare_ok);
  BOOST_TEST(kept_ok == flights);
  BOOST_TEST(bare_ok < flights);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace sim_margin_calibration_test
