#pragma once
/// \file
/// The cascaded PID controller of the DSLPIDControl family (UTIAS DSL's Crazyflie controller
/// in gym-pybullet-drones), with velocity and acceleration feed-forward from the plan.
///
///     sim::pid_controller c(frame);                       // DSL gains, feed-forward on
///     rotor_speeds rpm = c.update(measured, ref, 1.0 / 48);
///
/// One update, at the control rate:
///  1. position loop (force): F = Kp∘(p_r − p) + Ki∘∫(p_r − p) + Kd∘(v_r − v) + m g e_z
///     (+ m a_r with feed-forward); the integral is clamped to ±2 m·s (x, y) and ±0.15 m·s (z).
///     Without feed-forward v_r = 0, as the original VernaCopter flies (position targets only).
///  2. thrust and desired attitude: collective thrust F·R e_z (not negative), desired body z
///     axis along F, desired yaw ψ_r (0): R_d = [y×z, z×x_c / |z×x_c|, F/|F|], x_c = (cos ψ, sin ψ,
///     0).
///  3. attitude loop (in PWM units, as DSL's gains are): e_R = vee(R_dᵀR − RᵀR_d), torque command
///     −Kp_R∘e_R + Kd_R∘(ω_d − ω̄) + Ki_R∘∫(−e_R), ω̄ the mean body rate (below), ω_d = 0, the
///     integral clamped to ±1 (roll, pitch) and ±1500 (yaw), the command to ±3200.
///  4. mixing: PWMᵢ = PWM(thrust) + Mᵢ·τ, clamped to [20000, 65535], rpmᵢ = 0.2685·PWMᵢ + 4070.3,
///     where PWM(thrust) inverts that map for four equal rotors.
///
/// Optional (not DSLPIDControl's; off in this class unless asked, on in sim::options' flights
/// at 0.1 s): a disturbance observer. A gust pushes through drag for a second or two, too short
/// for the integral term (0.05 N per m·s) and long enough to move the drone 0.1 to 0.3 m off
/// the plan. The observer estimates the external force
/// as m·(Δv_measured/dt) minus the force the rotors applied since the last update (the thrust
/// of the rpm commanded, along the body z axis, less the weight), low-passed with time constant
/// `observer_seconds` against the sensor noise, clamped to half the weight per axis, and
/// subtracts it from the force asked.
///
/// The defaults are DSLPIDControl's published gains for the Crazyflie 2.x. The rate term
/// differentiates the attitude between updates, as DSLPIDControl does: the mean body rate over
/// the last control interval, log(R_prevᵀR)/dt (DSLPIDControl differences roll-pitch-yaw
/// angles, which agrees near level flight and here has no wrap at ±π). It matters: with the
/// instantaneous gyro rate the drone wobbles more.
///
/// A property of these gains worth knowing: at 48 Hz their roll and pitch rate loop is linearly
/// unstable (the D term's change of body rate per update, Kd·dt/I ≈ 4, exceeds 2). The ±3200
/// torque clamp bounds it to a limit cycle of a few hundredths of a radian, rotor commands
/// switching by ~±860 rpm at the control rate, once something disturbs the attitude — as in
/// gym-pybullet-drones, whose RPM logs chatter the same way. It moves the drone by about a
/// centimetre at most; at 240 Hz control the same gains settle (tests/sim/quadrotor.cpp).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "airframe.hpp"
#include "quadrotor.hpp"

namespace vernacopter::sim {

struct pid_gains {
  vec3 p_force{0.4, 0.4, 1.25};  ///< N per m
  vec3 i_force{0.05, 0.05, 0.05};
  vec3 d_force{0.2, 0.2, 0.5};         ///< N per m/s
  vec3 p_torque{70000, 70000, 60000};  ///< PWM per rad
  vec3 i_torque{0, 0, 500};
  vec3 d_torque{20000, 20000, 12000};  ///< PWM per rad/s
  vec3 i_position_clamp{2, 2, 0.15};   ///< m·s
  vec3 i_attitude_clamp{1, 1, 1500};   ///< rad·s
  double torque_clamp = 3200;          ///< PWM
  double pwm_to_rpm_scale = 0.2685;
  double pwm_to_rpm_offset = 4070.3;
  double min_pwm = 20000, max_pwm = 65535;
};

/// DSLPIDControl's gains for the Crazyflie 2.x (cf2x).
inline pid_gains dsl_pid_gains() {
  return {};
}

/// What the controller is asked to follow at one instant.
struct setpoint {
  vec3 p = vec3::Zero();
  vec3 v = vec3::Zero();
  vec3 a = vec3::Zero();
  double yaw = 0;
};

/// What it measures (possibly noisy): position, velocity, attitude, body rates.
struct measurement {
  vec3 p = vec3::Zero();
  vec3 v = vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  vec3 w = vec3::Zero();
};

inline measurement measure(const quad_state& s) {
  return {s.p, s.v, s.q, s.w};
}

class pid_controller {
 public:
  explicit pid_controller(const airframe& a, const pid_gains& g = dsl_pid_gains(),
                          bool feed_forward = true, double observer_seconds = 0)
      : frame_(a), gains_(g), feed_forward_(feed_forward), observer_(observer_seconds) {
    check(a);
    if (!(observer_seconds >= 0) || !std::isfinite(observer_seconds))
      throw std::invalid_argument("pid controller: the observer time constant must be >= 0");
  }

  void reset() {
    int_p_.setZero();
    int_r_.setZero();
    last_q_.reset();
    last_v_.reset();
    disturbance_.setZero();
  }
  /// The observer's estimate of the external force (world frame, N; zero when it is off).
  const vec3& estimated_disturbance() const { return disturbance_; }
  bool feed_forward() const { return feed_forward_; }
  const vec3& position_integral() const { return int_p_; }
  /// The force the position loop asked for at the last update (world frame, N).
  const vec3& last_force() const { return last_force_; }

  /// One control update over `dt` seconds; returns the rotor speed commands (rpm).
  rotor_speeds update(const measurement& m, const setpoint& r, double dt) {
    const pid_gains& g = gains_;
    const Eigen::Matrix3d R = m.q.normalized().toRotationMatrix();
    // 1. position loop
    const vec3 e_p = r.p - m.p;
    const vec3 e_v = (feed_forward_ ? r.v : vec3::Zero()) - m.v;
    int_p_ = (int_p_ + e_p * dt).cwiseMax(-g.i_position_clamp).cwiseMin(g.i_position_clamp);
    vec3 F = g.p_force.cwiseProduct(e_p) + g.i_force.cwiseProduct(int_p_) +
             g.d_force.cwiseProduct(e_v) + vec3(0, 0, frame_.weight());
    if (feed_forward_) F += frame_.mass * r.a;
    if (observer_ > 0) {
      if (last_v_) {
        const vec3 push =
            frame_.mass * (m.v - *last_v_) / dt - applied_ + vec3(0, 0, frame_.weight());
        disturbance_ += (dt / (observer_ + dt)) * (push - disturbance_);
        const vec3 bound = vec3::Constant(0.5 * frame_.weight());
        disturbance_ = disturbance_.cwiseMax(-bound).cwiseMin(bound);
      }
      last_v_ = m.v;
      F -= disturbance_;
    }
    last_force_ = F;
    // 2. thrust along the current body z, desired attitude from the force direction
    const double thrust = std::max(0.0, F.dot(R.col(2)));
    const double pwm_thrust =
        (std::sqrt(thrust / (4.0 * frame_.kf)) - g.pwm_to_rpm_offset) / g.pwm_to_rpm_scale;
    const double fn = F.norm();
    const vec3 z_d = fn > 1e-9 ? vec3(F / fn) : vec3(0, 0, 1);
    const vec3 x_c(std::cos(r.yaw), std::sin(r.yaw), 0);
    vec3 y_d = z_d.cross(x_c);
    // A force along x_c (never in this use) leaves the heading undefined: keep the current one.
    y_d = y_d.norm() > 1e-9 ? vec3(y_d.normalized()) : vec3(R.col(1));
    const vec3 x_d = y_d.cross(z_d);
    Eigen::Matrix3d Rd;
    Rd.col(0) = x_d;
    Rd.col(1) = y_d;
    Rd.col(2) = z_d;
    // 3. attitude loop
    const Eigen::Matrix3d E = Rd.transpose() * R - R.transpose() * Rd;
    const vec3 e_R(E(2, 1), E(0, 2), E(1, 0));
    // Mean body rate since the last update (zero at the first): the rotation angle-axis.
    const Eigen::AngleAxisd turn(last_q_ ? Eigen::Quaterniond(last_q_->conjugate() * m.q)
                                         : Eigen::Quaterniond::Identity());
    last_q_ = m.q;
    const vec3 e_w = -turn.axis() * (turn.angle() / dt);  // desired body rates: zero
    int_r_ = (int_r_ - e_R * dt).cwiseMax(-g.i_attitude_clamp).cwiseMin(g.i_attitude_clamp);
    const vec3 tau = (-g.p_torque.cwiseProduct(e_R) + g.d_torque.cwiseProduct(e_w) +
                      g.i_torque.cwiseProduct(int_r_))
                         .cwiseMax(-g.torque_clamp)
                         .cwiseMin(g.torque_clamp);
    // 4. mixing (rows: roll, pitch, yaw weights per rotor, X configuration)
    static constexpr double mix[4][3] = {{-.5, -.5, -1}, {-.5, .5, 1}, {.5, .5, -1}, {.5, -.5, 1}};
    rotor_speeds rpm;
    for (int i = 0; i < 4; ++i) {
      const double pwm =
          std::clamp(pwm_thrust + mix[i][0] * tau.x() + mix[i][1] * tau.y() + mix[i][2] * tau.z(),
                     g.min_pwm, g.max_pwm);
      rpm[i] = g.pwm_to_rpm_scale * pwm + g.pwm_to_rpm_offset;
    }
    if (observer_ > 0)  // what the rotors will push with until the next update
      applied_ = rotor_thrusts(frame_, rpm).sum() * R.col(2);
    return rpm;
  }

 private:
  airframe frame_;
  pid_gains gains_;
  bool feed_forward_;
  double observer_;  ///< s, the disturbance observer's time constant; 0: off
  vec3 int_p_ = vec3::Zero();
  vec3 disturbance_ = vec3::Zero();
  vec3 applied_ = vec3::Zero();  ///< the rotors' force of the last command, world frame
  std::optional<vec3> last_v_;
  vec3 int_r_ = vec3::Zero();
  vec3 last_force_ = vec3::Zero();
  std::optional<Eigen::Quaterniond> last_q_;
};

}  // namespace vernacopter::sim
