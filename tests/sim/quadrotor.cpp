// The airframe, the rigid-body model and the cascaded PID (sim/airframe.hpp, quadrotor.hpp,
// pid_controller.hpp, reference.hpp, disturbance.hpp): hover, thrust at hover, a reference
// step, the reference's exact and smoothed motion, seeded disturbances. No planner here, so
// this suite compiles in seconds.
#include <vernacopter/sim/airframe.hpp>
#include <vernacopter/sim/disturbance.hpp>
#include <vernacopter/sim/pid_controller.hpp>
#include <vernacopter/sim/quadrotor.hpp>
#include <vernacopter/sim/reference.hpp>

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>
#include <vector>

namespace sim_quadrotor_test {

namespace sim = vernacopter::sim;
using sim::vec3;

namespace {

constexpr double physics_dt = 1.0 / 240, control_dt = 1.0 / 48;

/// Flies the controller towards a fixed setpoint for `seconds`; returns the positions at every
/// physics step.
std::vector<vec3> fly_to(const sim::airframe& a, sim::quad_state& s, const sim::setpoint& r,
                         double seconds, bool feed_forward = true) {
  sim::pid_controller c(a, sim::dsl_pid_gains(), feed_forward);
  std::vector<vec3> out;
  sim::rotor_speeds cmd = s.rpm;
  const int n = static_cast<int>(std::lround(seconds / physics_dt));
  for (int i = 0; i < n; ++i) {
    if (i % 5 == 0) cmd = c.update(sim::measure(s), r, control_dt);
    sim::step(a, s, cmd, physics_dt);
    out.push_back(s.p);
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(airframe)

BOOST_AUTO_TEST_CASE(crazyflie_numbers) {
  const sim::airframe a = sim::crazyflie_2x();
  BOOST_TEST(a.mass == 0.027);
  BOOST_TEST(a.arm == 0.0397);
  // ω_hover = sqrt(m g / 4 kf) = sqrt(0.2646 / 1.264e-9) ≈ 14468 rpm; max = sqrt(2.25)·that.
  BOOST_TEST(a.hover_rpm() == 14468.4, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(a.max_rpm() == 1.5 * a.hover_rpm(), boost::test_tools::tolerance(1e-12));
  // Rotors on the diagonals at arm's length.
  for (int i = 0; i < 4; ++i) {
    const auto r = a.rotor_position(i);
    BOOST_TEST(std::hypot(r[0], r[1]) == a.arm, boost::test_tools::tolerance(1e-12));
  }
  sim::airframe bad = a;
  bad.thrust_to_weight = 0.9;
  BOOST_CHECK_THROW(sim::check(bad), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(quadrotor)

BOOST_AUTO_TEST_CASE(four_rotor_thrusts_carry_the_weight_at_hover) {
  const sim::airframe a = sim::crazyflie_2x();
  const sim::quad_state s = sim::hovering_at(a, {0, 0, 1});
  BOOST_TEST(sim::rotor_thrusts(a, s.rpm).sum() == a.mass * a.gravity,
             boost::test_tools::tolerance(1e-12));
  // Equal speeds: no torque, no acceleration.
  BOOST_TEST(sim::rotor_torque(a, s.rpm).norm() < 1e-15);
  const sim::quad_rate d = sim::derivative(a, s, s.rpm);
  BOOST_TEST(d.dv.norm() < 1e-12);
  BOOST_TEST(d.dw.norm() < 1e-12);
}

BOOST_AUTO_TEST_CASE(open_loop_hover_and_free_fall) {
  const sim::airframe a = sim::crazyflie_2x();
  sim::quad_state s = sim::hovering_at(a, {0, 0, 1});
  for (int i = 0; i < 240; ++i) sim::step(a, s, s.rpm, physics_dt);
  BOOST_TEST((s.p - vec3(0, 0, 1)).norm() < 1e-9);
  // Rotors off: free fall, z = 1 − g t²/2 (RK4 is exact on a quadratic), then the floor holds.
  sim::quad_state f = sim::hovering_at(a, {0, 0, 1});
  for (int i = 0; i < 48; ++i) sim::step(a, f, sim::rotor_speeds::Zero(), physics_dt);
  BOOST_TEST(f.p.z() == 1 - a.gravity * 0.2 * 0.2 / 2, boost::test_tools::tolerance(1e-9));
  for (int i = 0; i < 240; ++i) sim::step(a, f, sim::rotor_speeds::Zero(), physics_dt);
  BOOST_TEST(f.p.z() == 0.0);
  BOOST_TEST(f.v.norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(differential_thrust_rolls_and_yaws_the_right_way) {
  const sim::airframe a = sim::crazyflie_2x();
  sim::quad_state s = sim::hovering_at(a, {0, 0, 1});
  const double w = a.hover_rpm();
  // Left rotors (2, 3) faster: positive roll torque (about +x).
  const vec3 roll = sim::rotor_torque(a, {0.9 * w, 0.9 * w, 1.1 * w, 1.1 * w});
  BOOST_TEST(roll.x() > 0);
  BOOST_TEST(std::abs(roll.y()) < 1e-15);
  // Rear rotors (1, 2) faster: positive pitch torque (about +y, nose down).
  const vec3 pitch = sim::rotor_torque(a, {0.9 * w, 1.1 * w, 1.1 * w, 0.9 * w});
  BOOST_TEST(pitch.y() > 0);
  // Rotors 1 and 3 faster: positive yaw.
  BOOST_TEST(sim::rotor_torque(a, {0.9 * w, 1.1 * w, 0.9 * w, 1.1 * w}).z() > 0);
  // Spinning about z keeps the quaternion unit.
  s.w = vec3(0.3, -0.2, 2.0);
  for (int i = 0; i < 2400; ++i) sim::step(a, s, s.rpm, physics_dt);
  BOOST_TEST(std::abs(s.q.norm() - 1) < 1e-12);
}

BOOST_AUTO_TEST_CASE(motor_lag_approaches_the_command) {
  sim::airframe a = sim::crazyflie_2x();
  a.motor_time_constant = 0.05;
  sim::quad_state s = sim::hovering_at(a, {0, 0, 1});
  const double target = 1.2 * a.hover_rpm();
  // After one time constant 1 − 1/e of the step is done.
  for (int i = 0; i < 12; ++i) sim::step(a, s, sim::rotor_speeds::Constant(target), physics_dt);
  const double done = (s.rpm[0] - a.hover_rpm()) / (target - a.hover_rpm());
  BOOST_TEST(done == 1 - std::exp(-1.0), boost::test_tools::tolerance(1e-6));
  // Commands beyond the motor limit are clamped.
  for (int i = 0; i < 240; ++i) sim::step(a, s, sim::rotor_speeds::Constant(1e6), physics_dt);
  BOOST_TEST(s.rpm.maxCoeff() <= a.max_rpm());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(pid_controller)

BOOST_AUTO_TEST_CASE(hover_holds_position) {
  const sim::airframe a = sim::crazyflie_2x();
  sim::quad_state s = sim::hovering_at(a, {1, -2, 0.5});
  const auto p = fly_to(a, s, {{1, -2, 0.5}}, 10);
  double worst = 0;
  for (const auto& x : p) worst = std::max(worst, (x - vec3(1, -2, 0.5)).norm());
  // The PWM quantisation of the thrust map is not modelled, so hover is held to the micrometre.
  BOOST_TEST(worst < 1e-3);
  BOOST_TEST(s.v.norm() < 1e-4);
  // Rotor thrusts back at m·g.
  BOOST_TEST(sim::rotor_thrusts(a, s.rpm).sum() == a.weight(), boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(step_settles_like_a_second_order_loop) {
  // A 0.2 m step in x. The position loop is m ẍ = Kp e − Kd ẋ (+ a slow integral): a
  // second-order loop with ωn = sqrt(Kp/m) ≈ 3.85 rad/s. The D path runs through the attitude
  // loop, whose lag lowers the damping from the nominal Kd/(2 m ωn) ≈ 0.96; so ζ is read off
  // the overshoot, and the rise time must then be the one of that (ζ, ωn) loop:
  // t(10–90 %) ≈ (1 − 0.4167ζ + 2.917ζ²)/ωn.
  const sim::airframe a = sim::crazyflie_2x();
  const sim::pid_gains g = sim::dsl_pid_gains();
  const double wn = std::sqrt(g.p_force.x() / a.mass);
  sim::quad_state s = sim::hovering_at(a, {0, 0, 1});
  const auto p = fly_to(a, s, {{0.2, 0, 1}}, 8, false);
  double peak = 0, t10 = -1, t90 = -1, settle = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p[i].x() / 0.2, t = static_cast<double>(i + 1) * physics_dt;
    peak = std::max(peak, x);
    if (t10 < 0 && x >= 0.1) t10 = t;
    if (t90 < 0 && x >= 0.9) t90 = t;
    if (std::abs(x - 1) > 0.1) settle = t;
  }
  const double os = std::log(peak - 1);
  const double zeta = -os / std::sqrt(std::numbers::pi * std::numbers::pi + os * os);
  const double predicted_rise = (1 - 0.4167 * zeta + 2.917 * zeta * zeta) / wn;
  BOOST_TEST_MESSAGE("step: 10-90 % rise " << t90 - t10 << " s (second-order " << predicted_rise
                                           << " s at zeta " << zeta << "), overshoot "
                                           << (peak - 1) * 100 << " %, 10 % settling " << settle
                                           << " s");
  BOOST_TEST(peak > 1.0);
  BOOST_TEST(peak < 1.2);
  BOOST_TEST(zeta > 0.4);
  BOOST_TEST(t90 - t10 == predicted_rise, boost::test_tools::tolerance(0.2));
  BOOST_TEST(settle < 2.5);
  // After the rise: the attitude limit cycle (see pid_controller.hpp) makes the drone wander by
  // about a centimetre, chaotically (the details change with the last bit of rounding), so the
  // last 2 s are judged by their mean and their extremes.
  vec3 mean = vec3::Zero(), worst = vec3::Zero();
  const std::size_t tail = 2 * 240;
  for (std::size_t i = p.size() - tail; i < p.size(); ++i) {
    mean += p[i] / static_cast<double>(tail);
    worst = worst.cwiseMax((p[i] - vec3(0.2, 0, 1)).cwiseAbs());
  }
  BOOST_TEST_MESSAGE("last 2 s: mean " << mean.transpose() << ", worst deviation "
                                       << worst.transpose());
  BOOST_TEST(std::abs(mean.x() - 0.2) < 0.01);
  BOOST_TEST(worst.x() < 0.025);
  BOOST_TEST(worst.y() < 0.025);
  BOOST_TEST(worst.z() < 0.005);
  // A vertical step is stiffer (Kp_z = 1.25 N/m) and settles too.
  sim::quad_state v = sim::hovering_at(a, {0, 0, 1});
  const auto pz = fly_to(a, v, {{0, 0, 1.2}}, 8, false);
  BOOST_TEST(std::abs(pz.back().z() - 1.2) < 0.01);
}

BOOST_AUTO_TEST_CASE(attitude_loop_limit_cycle_at_48_hz) {
  // DSL's rate gain is linearly unstable at 48 Hz (Kd·dt/I ≈ 4); the torque clamp bounds it to
  // a small limit cycle. At 240 Hz the same gains settle. Both from a 0.1 rad roll.
  const sim::airframe a = sim::crazyflie_2x();
  for (int every : {5, 1}) {
    sim::quad_state s = sim::hovering_at(a, {0, 0, 1});
    s.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, vec3::UnitX()));
    sim::pid_controller c(a);
    sim::rotor_speeds cmd = s.rpm;
    double late = 0;
    for (int i = 0; i < 240 * 4; ++i) {
      if (i % every == 0) cmd = c.update(sim::measure(s), {{0, 0, 1}}, every * physics_dt);
      sim::step(a, s, cmd, physics_dt);
      if (i > 240 * 3) late = std::max(late, Eigen::AngleAxisd(s.q).angle());
    }
    BOOST_TEST_MESSAGE("control every " << every << " physics steps: tilt after 3 s up to " << late
                                        << " rad");
    BOOST_TEST(late < (every == 5 ? 0.05 : 0.002));
    BOOST_TEST((s.p - vec3(0, 0, 1)).norm() < 0.02);
  }
}

BOOST_AUTO_TEST_CASE(feed_forward_tracks_a_ramp_closer) {
  // Along x at 0.5 m/s: with the velocity in the loop the lag is a fraction of the one without.
  const sim::airframe a = sim::crazyflie_2x();
  double lag[2];
  for (int ff = 0; ff < 2; ++ff) {
    sim::quad_state s = sim::hovering_at(a, {0, 0, 1});
    sim::pid_controller c(a, sim::dsl_pid_gains(), ff == 1);
    sim::rotor_speeds cmd = s.rpm;
    double worst = 0;
    for (int i = 0; i < 240 * 10; ++i) {
      const double t = i * physics_dt;
      const vec3 ref(0.5 * t, 0, 1);
      if (i % 5 == 0) cmd = c.update(sim::measure(s), {ref, {0.5, 0, 0}}, control_dt);
      sim::step(a, s, cmd, physics_dt);
      if (t > 5) worst = std::max(worst, (s.p - vec3(0.5 * (t + physics_dt), 0, 1)).norm());
    }
    lag[ff] = worst;
  }
  BOOST_TEST_MESSAGE("ramp lag: without feed-forward " << lag[0] << " m, with " << lag[1] << " m");
  BOOST_TEST(lag[1] < 0.25 * lag[0]);
  BOOST_TEST(lag[1] < 0.02);
}

BOOST_AUTO_TEST_CASE(the_observer_reads_the_wind_and_holds_the_drone_in_a_gust) {
  // Hovering at the origin in a steady 2 m/s wind along x: the external force is the drag,
  // (Σ rotor speeds in rad/s)·drag_xy·2 N against the wind's direction reversed, i.e. along +x
  // (airframe.hpp); at hover the four rotors turn at hover_rpm. Then a "1 − cosine" gust of
  // 8 m/s over 1.5 s: the observer (0.2 s) keeps the drone within three quarters of the plain
  // loop's push (measured: 0.056 against 0.084 m).
  const sim::airframe a = sim::crazyflie_2x();
  const double drag = 4 * a.hover_rpm() * 2 * std::numbers::pi / 60 * a.drag_xy * 2.0;
  double push[2];
  for (int on = 0; on < 2; ++on) {
    sim::quad_state s = sim::hovering_at(a, {0, 0, 1});
    sim::pid_controller c(a, sim::dsl_pid_gains(), true, on ? 0.2 : 0.0);
    sim::rotor_speeds cmd = s.rpm;
    for (int i = 0; i < 240 * 20; ++i) {
      if (i % 5 == 0) cmd = c.update(sim::measure(s), {{0, 0, 1}}, control_dt);
      sim::step(a, s, cmd, physics_dt, vec3(2, 0, 0));
    }
    if (on) {
      BOOST_TEST_MESSAGE("observer: " << c.estimated_disturbance().transpose() << " N, drag "
                                      << drag << " N");
      BOOST_TEST(c.estimated_disturbance().x() == drag, boost::test_tools::tolerance(0.1));
      BOOST_TEST(std::abs(c.estimated_disturbance().y()) < 0.05 * drag);
    } else {
      BOOST_TEST(c.estimated_disturbance().norm() == 0);
    }
    double worst = 0;
    for (int i = 0; i < 240 * 4; ++i) {
      const double t = i * physics_dt;
      const double gust = t < 1.5 ? 8 * 0.5 * (1 - std::cos(2 * std::numbers::pi * t / 1.5)) : 0;
      if (i % 5 == 0) cmd = c.update(sim::measure(s), {{0, 0, 1}}, control_dt);
      sim::step(a, s, cmd, physics_dt, vec3(2, gust, 0));
      worst = std::max(worst, std::abs(s.p.y()));
    }
    push[on] = worst;
  }
  BOOST_TEST_MESSAGE("8 m/s gust: pushed " << push[0] << " m without the observer, " << push[1]
                                           << " m with it");
  BOOST_TEST(push[1] < 0.75 * push[0]);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(reference)

BOOST_AUTO_TEST_CASE(exact_motion_is_the_straight_segments) {
  Eigen::Matrix3Xd p(3, 3);
  p << 0, 1, 1,  //
      0, 0, 1,   //
      1, 1, 1;
  const sim::reference r({0, 2, 4}, p, 0.5);
  BOOST_TEST((r.exact(1).p - vec3(0.5, 0, 1)).norm() < 1e-15);
  BOOST_TEST((r.exact(1).v - vec3(0.5, 0, 0)).norm() < 1e-15);
  BOOST_TEST((r.exact(3).v - vec3(0, 0.5, 0)).norm() < 1e-15);
  BOOST_TEST((r.exact(9).p - vec3(1, 1, 1)).norm() < 1e-15);  // hover at the end
  BOOST_TEST(r.exact(9).v.norm() == 0.0);
  // Smoothed: exact mid-segment, corner cut by |Δv|·w/8 at the sample, a = Δv/w there.
  BOOST_TEST((r(1).p - vec3(0.5, 0, 1)).norm() < 1e-12);
  BOOST_TEST((r(1).v - vec3(0.5, 0, 0)).norm() < 1e-12);
  BOOST_TEST(r(1).a.norm() < 1e-12);
  const double cut = (r(2).p - vec3(1, 0, 1)).norm();
  BOOST_TEST(cut == std::sqrt(0.5) * 0.5 / 8, boost::test_tools::tolerance(1e-9));
  BOOST_TEST((r(2).a - vec3(-1, 1, 0)).norm() < 1e-9);  // (0,0.5,0) − (0.5,0,0) over 0.5 s
  // Velocity is the derivative of position (central difference).
  for (double t : {0.1, 1.9, 2.1, 3.8, 4.1}) {
    const vec3 fd = (r(t + 1e-6).p - r(t - 1e-6).p) / 2e-6;
    BOOST_TEST((fd - r(t).v).norm() < 1e-6);
  }
  // Played 2× faster, the same path in half the time.
  const sim::reference fast({0, 2, 4}, p, 0.0, 2.0);
  BOOST_TEST(fast.end() == 2.0);
  BOOST_TEST((fast.exact(0.5).p - r.exact(1).p).norm() < 1e-15);
  BOOST_TEST((fast.exact(0.5).v - 2 * r.exact(1).v).norm() < 1e-15);
  BOOST_CHECK_THROW(sim::reference({0, 0}, Eigen::Matrix3Xd::Zero(3, 2)), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(disturbance)

BOOST_AUTO_TEST_CASE(seeded_and_shaped) {
  sim::disturbances d;
  BOOST_TEST(!d.any());
  d.wind = {0.5, 0, 0};
  d.gusts.push_back({10, 2, {0, 3, 0}});
  d.random_gust_rate = 0.1;
  d.position_noise = 0.01;
  sim::disturbance_source a(d, 100), b(d, 100);
  BOOST_TEST(a.gusts().size() > 1u);
  BOOST_TEST(a.gusts().size() == b.gusts().size());
  for (int i = 0; i < 100; ++i) BOOST_TEST((a.position_noise() - b.position_noise()).norm() == 0.0);
  // The given gust peaks at its middle, is zero at its ends.
  sim::disturbances only;
  only.gusts.push_back({10, 2, {0, 3, 0}});
  sim::disturbance_source g(only, 100);
  BOOST_TEST((g.wind(11) - vec3(0, 3, 0)).norm() < 1e-12);
  BOOST_TEST(g.wind(10).norm() == 0.0);
  BOOST_TEST(g.wind(12.5).norm() == 0.0);
  // Noise has the asked standard deviation.
  d.seed = 7;
  sim::disturbance_source n(d, 1);
  double s2 = 0;
  for (int i = 0; i < 20000; ++i) s2 += n.position_noise().squaredNorm();
  BOOST_TEST(std::sqrt(s2 / 60000) == 0.01, boost::test_tools::tolerance(0.02));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace sim_quadrotor_test
