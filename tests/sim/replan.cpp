// Replanning in the air (plan/replan.hpp, sim/replan.hpp): a replan from a flown prefix keeps
// the past exactly and the double integrator from the flown state on; a pushed drone that can
// still reach its goal by the deadline (hand-computed in the empty room) gets a plan whose
// robustness over past and future is at least the margin, one that cannot is told so; a gusty
// flight that breaks its spec open loop at margin 0 satisfies it when it replans; a past that
// caps the formula's robustness leaves the future's margin alone (hand-computed boxes); a
// replan tries only the margins that can give the flight what it takes (replan_need).
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/replan.hpp>
#include <vernacopter/sim/replan.hpp>
#include <vernacopter/stl/parse.hpp>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "reach_avoid.hpp"

#include "../plan/empty_room.hpp"

namespace sim_replan_test {

namespace fs = std::filesystem;
namespace vp = vernacopter::plan;
namespace sim = vernacopter::sim;
namespace stl = vernacopter::stl;
namespace room = vernacopter::test::empty_room;

namespace {

vp::scenario reach_avoid() {
  return vernacopter::test::paper_reach_avoid::scene();
}

stl::formula gpt4o_spec(const vp::scenario& sc) {
  return vernacopter::test::paper_reach_avoid::gpt4o_spec(sc);
}

/// The first plan at margin 0, with time to spare (no wall-clock verdict in a test).
vp::result first_plan(const vp::scenario& sc, const stl::formula& f) {
  vp::options o;
  o.time_limit = 60;
  o.first_plan_only = true;
  vp::result r = vp::solve(sc, f, o);
  BOOST_REQUIRE((r.status == vp::status::satisfied));
  BOOST_REQUIRE(r.point.size() > 0u);
  return r;
}

/// Replanning options: the margin, with time to spare.
vp::options at_margin(double m) {
  vp::options o;
  o.time_limit = 60;
  o.margin = m;
  return o;
}

/// The future of a plan follows the double integrator from sample `from` on, within limits.
void check_dynamics(const vp::scenario& sc, const vp::result& r, int from) {
  const Eigen::MatrixXd& x = r.states;
  for (Eigen::Index k = from; k + 1 < x.cols(); ++k)
    for (int i = 0; i < 3; ++i) {
      BOOST_TEST(x(i, k + 1) == x(i, k) + sc.dt * x(3 + i, k), boost::test_tools::tolerance(1e-6));
      BOOST_TEST(std::abs(x(3 + i, k + 1) - x(3 + i, k)) <= sc.dt * sc.max_acceleration + 1e-6);
      BOOST_TEST(std::abs(x(3 + i, k + 1)) <= sc.max_speed + 1e-6);
    }
}

/// The room's pushed drone: samples 0..3 flown, held at the start, then pushed back to x = 0.2
/// with vx = -0.4 m/s at sample 3. From there (hand-computed): x_4 = 0.2 - 0.5 * 0.4 = 0, then
/// at most 0.5 m a step (1 m/s, dt 0.5 s; vx reaches 1 in one step, a ≤ 4 m/s²), so
/// x_k ≤ 0.5 (k - 4): a's shrunk box starts at x = 4.6, reached at k = 14 (x_14 ≤ 5.0, room
/// for margin 0.4), not at k = 13 (x_13 ≤ 4.5).
Eigen::MatrixXd pushed_past() {
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(6, 4);
  for (int k = 0; k < 4; ++k) p.col(k) << 0.5, 0.5, 1.0, 0, 0, 0;
  p.col(3) << 0.2, 0.5, 1.0, -0.4, 0, 0;
  return p;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(replan_in_flight)

BOOST_AUTO_TEST_CASE(a_pushed_drone_still_reaches_its_goal_by_the_deadline) {
  const vp::scenario& sc = room::room();
  const stl::formula f = room::parse("F[0,14] inside(a)");
  const vp::result first = first_plan(sc, f);
  const Eigen::MatrixXd past = pushed_past();
  const vp::replan_result rr = vp::replan(sc, f, past, first, at_margin(0.05));
  BOOST_TEST_MESSAGE("route " << rr.route << ", " << rr.plan.message << ", "
                              << rr.plan.stats.seconds << " s");
  BOOST_REQUIRE((rr.plan.status == vp::status::satisfied));
  BOOST_REQUIRE(rr.plan.states.cols() == sc.steps() + 1);
  // The past exactly as flown, bit for bit.
  for (Eigen::Index k = 0; k < past.cols(); ++k)
    for (int i = 0; i < 6; ++i) BOOST_TEST(rr.plan.states(i, k) == past(i, k));
  check_dynamics(sc, rr.plan, 3);
  // The robustness over past and new plan, by the evaluator: at least the margin.
  const double rho = stl::robustness(f, rr.plan.states);
  BOOST_TEST(rho == rr.plan.robustness);
  BOOST_TEST(rho >= 0.05);
  // Hand-computed: a is reached at sample 14 and not before (x_13 ≤ 4.5 < 4.6).
  BOOST_TEST(rr.plan.states(0, 13) <= 4.5 + 1e-6);
  BOOST_TEST(rr.plan.states(0, 14) >= 4.65 - 1e-6);
}

BOOST_AUTO_TEST_CASE(a_push_past_the_deadline_is_no_plan) {
  const vp::scenario& sc = room::room();
  const stl::formula f = room::parse("F[0,13] inside(a)");  // one sample short (see above)
  const vp::replan_result rr = vp::replan(sc, f, pushed_past(), first_plan(sc, f), at_margin(0.05));
  BOOST_TEST_MESSAGE(rr.plan.message);
  BOOST_TEST((rr.plan.status == vp::status::infeasible));
  BOOST_TEST(rr.route == "planner");  // the choices' QPs failed first
}

BOOST_AUTO_TEST_CASE(a_past_that_broke_the_spec_is_told_without_a_solver) {
  const vp::scenario& sc = room::room();
  // Always below z = 1.2: the flown sample 2 at z = 1.3 broke it for good.
  const stl::formula f = room::parse("F[0,14] inside(a) & G[0,40] z <= 1.2");
  Eigen::MatrixXd past = pushed_past();
  past(2, 2) = 1.3;
  const vp::options o = at_margin(0.05);
  const vp::replan_result rr = vp::replan(sc, f, past.leftCols(3), vp::result{}, o);
  BOOST_TEST((rr.plan.status == vp::status::infeasible));
  BOOST_TEST(rr.past_bound == -0.1, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(rr.route.empty());
  BOOST_CHECK_THROW(vp::replan(sc, f, Eigen::MatrixXd::Zero(3, 2), vp::result{}, o),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_replan_tries_only_the_margins_that_can_meet_the_need) {
  // The terms on which sim/replan.hpp takes a replan, by hand: robustness >= 0.06, or >= 0.05
  // (0.06 less the slack 0.01) with a future above 0.08.
  const vp::replan_need need{0.06, 0.01, 0.08};
  BOOST_TEST(need.met_by(0.06, 0.0));
  BOOST_TEST(need.met_by(0.05, 0.09));
  BOOST_TEST(!need.met_by(0.05, 0.08));
  BOOST_TEST(!need.met_by(0.049, 1.0));
  BOOST_TEST(vp::replan_need{}.met_by(0.0, 0.0));  // the default: any plan
  // The room's pushed drone, asked 0.05 m: its ladder is 0.05, 0.025, 0 (no past cap).
  const vp::scenario& sc = room::room();
  const stl::formula f = room::parse("F[0,14] inside(a)");
  const vp::result first = first_plan(sc, f);
  // A need above every margin of the ladder: nothing tried, answered at once.
  const vp::replan_result none =
      vp::replan(sc, f, pushed_past(), first, at_margin(0.05), {0.3, 0.0, 1.0});
  BOOST_TEST_MESSAGE(none.plan.message);
  BOOST_TEST(none.route == "none");
  BOOST_TEST((none.plan.status == vp::status::limit));
  BOOST_TEST(none.choice_tries == 0);
  BOOST_TEST(none.plan.stats.seconds < 1.0);  // no solver ran (generous for a sanitizer build)
  // A need that the margin asked meets (0.025 and 0 do not): a plan at 0.05 m.
  const vp::replan_result met =
      vp::replan(sc, f, pushed_past(), first, at_margin(0.05), {0.04, 0.0, 1.0});
  BOOST_TEST_MESSAGE(met.route << ": " << met.plan.message);
  BOOST_REQUIRE((met.plan.status == vp::status::satisfied));
  BOOST_TEST(met.plan.margin == 0.05);
  BOOST_TEST(stl::robustness(f, met.plan.states) >= 0.05);
}

BOOST_AUTO_TEST_CASE(a_replan_from_a_prefix_keeps_the_past_on_reach_avoid) {
  const vp::scenario sc = reach_avoid();
  const stl::formula f = gpt4o_spec(sc);
  const vp::result first = first_plan(sc, f);
  // The first 8 samples flown 3 cm off in x and y, the velocity at 8 off by 0.1 m/s.
  Eigen::MatrixXd past = first.states.leftCols(9);
  past.topRows(2).array() += 0.03;
  past(3, 8) = std::clamp(past(3, 8) - 0.1, -sc.max_speed, sc.max_speed);
  const vp::replan_result rr = vp::replan(sc, f, past, first, at_margin(0.05));
  BOOST_TEST_MESSAGE("route " << rr.route << ", " << rr.plan.message << ", "
                              << rr.plan.stats.seconds << " s");
  BOOST_REQUIRE((rr.plan.status == vp::status::satisfied));
  for (Eigen::Index k = 0; k < past.cols(); ++k)
    for (int i = 0; i < 6; ++i) BOOST_TEST(rr.plan.states(i, k) == past(i, k));
  check_dynamics(sc, rr.plan, 8);
  // The margin asked, capped by what the past allows; the evaluator's robustness keeps it.
  BOOST_TEST_MESSAGE("past bound " << rr.past_bound << ", margin " << rr.plan.margin);
  BOOST_TEST(rr.plan.margin <= std::min(0.05, rr.past_bound));
  BOOST_TEST(stl::robustness(f, rr.plan.states) >= rr.plan.margin);
}

BOOST_AUTO_TEST_CASE(a_gusty_flight_keeps_its_spec_when_it_replans) {
  const vp::scenario sc = reach_avoid();
  const stl::formula f = gpt4o_spec(sc);
  const vp::result bare = first_plan(sc, f);  // margin 0: grazes its boxes
  sim::options air;
  air.disturb.random_gust_rate = 0.3;
  air.disturb.random_gust_speed = 5;
  air.disturb.position_noise = air.disturb.velocity_noise = 0.005;
  sim::replan_options ro;
  ro.margin = 0.15;   // about the calibrated margin of this level (benchmarks/README.md)
  ro.deadline = 1e6;  // no wall-clock verdict in a test (ASan, a loaded machine)
  ro.search_seconds = 60;
  ro.planner.time_limit = 60;
  for (std::uint64_t seed : {1, 2}) {
    air.disturb.seed = seed;
    const sim::flight open = sim::simulate(sc, bare, f, air);
    const sim::flight closed = sim::simulate_replanning(sc, bare, f, air, ro);
    int taken = 0;
    for (const auto& e : closed.replans) taken += e.taken;
    BOOST_TEST_MESSAGE("seed " << seed << ": open loop " << open.flown_robustness << ", replanning "
                               << closed.flown_robustness << " (" << closed.replans.size()
                               << " replans, " << taken << " taken)");
    BOOST_TEST(!open.satisfies_spec());
    BOOST_TEST(closed.satisfies_spec());
    BOOST_TEST(closed.flown_tasks.collision_free);
    BOOST_TEST(taken >= 1);
    BOOST_TEST(closed.monitor.size() == static_cast<std::size_t>(sc.steps() + 1));
    // The monitor's interval holds the flown robustness at every sample; exact at the end.
    for (const auto& iv : closed.monitor) {
      BOOST_TEST(iv.lower <= closed.flown_robustness + 1e-12);
      BOOST_TEST(iv.upper >= closed.flown_robustness - 1e-12);
    }
    BOOST_TEST(closed.monitor.back().lower == closed.flown_robustness,
               boost::test_tools::tolerance(1e-12));
    for (const auto& e : closed.replans) BOOST_TEST(!e.late);
  }
}

BOOST_AUTO_TEST_CASE(the_future_keeps_the_margin_the_past_no_longer_allows) {
  // A gust lifted sample 2 to z = 1.45 under a ceiling at 1.5: the whole formula can keep no
  // more than 0.05 m from now on. The future samples still keep the 0.3 m asked: every one
  // at z <= 1.2, and a's box entered 0.3 m deep (x in [4.8, 5.2], y in [0.3, 0.7], z in
  // [0.8, 1.2]: a = [4.5, 5.5] x [0, 1] x [0.5, 1.5] shrunk by 0.3), at a sample of 20..30.
  const vp::scenario& sc = room::room();
  const stl::formula f = room::parse("F[20,30] inside(a) & G[0,40] z <= 1.5");
  const vp::result first = first_plan(sc, f);
  Eigen::MatrixXd past = first.states.leftCols(4);
  past(2, 2) = 1.45;
  const vp::replan_result rr = vp::replan(sc, f, past, first, at_margin(0.3));
  BOOST_TEST_MESSAGE("route " << rr.route << ", " << rr.plan.message);
  BOOST_REQUIRE((rr.plan.status == vp::status::satisfied));
  BOOST_TEST(rr.route == "choices");
  BOOST_TEST(rr.future_margin == 0.3);
  BOOST_TEST(rr.plan.margin <= 0.05);
  for (Eigen::Index k = 0; k < past.cols(); ++k)
    for (int i = 0; i < 6; ++i) BOOST_TEST(rr.plan.states(i, k) == past(i, k));
  check_dynamics(sc, rr.plan, 3);
  const double rho = stl::robustness(f, rr.plan.states);
  BOOST_TEST(rho >= rr.plan.margin);
  BOOST_TEST(rho <= 0.05 + 1e-12);  // sample 2 caps it
  for (Eigen::Index k = 4; k < rr.plan.states.cols(); ++k)
    BOOST_TEST(rr.plan.states(2, k) <= 1.2 + 1e-6);
  bool deep = false;
  for (Eigen::Index k = 20; k <= 30; ++k) {
    const auto& x = rr.plan.states.col(k);
    deep = deep || (x(0) >= 4.8 - 1e-6 && x(0) <= 5.2 + 1e-6 && x(1) >= 0.3 - 1e-6 &&
                    x(1) <= 0.7 + 1e-6 && x(2) >= 0.8 - 1e-6 && x(2) <= 1.2 + 1e-6);
  }
  BOOST_TEST(deep);
  // Asked no more than the past allows, the future keeps only that.
  const vp::replan_result capped = vp::replan(sc, f, past, first, at_margin(0.04));
  BOOST_REQUIRE((capped.plan.status == vp::status::satisfied));
  BOOST_TEST(capped.future_margin == capped.plan.margin);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace sim_replan_test
