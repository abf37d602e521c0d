#pragma once
/// \file
/// The rigid-body quadrotor: state, equations of motion, and one RK4 step.
///
///     sim::quad_state s = sim::hovering_at(frame, {0, 0, 1});
///     sim::step(frame, s, rpm_command, 1.0 / 240, wind);   // 4th-order Runge–Kutta
///
/// State: position p and velocity v (world frame, z up, m and m/s), attitude q (unit
/// quaternion, body to world), body rates ω (rad/s), rotor speeds (rpm). Motion:
///
///     ṗ = v
///     m v̇ = R(q)·(0, 0, Σ kf ωᵢ²) − m g e_z + R(q)·F_drag
///     J ω̇ = τ − ω × Jω,     τ = (Σ yᵢ Fᵢ, −Σ xᵢ Fᵢ, Σ sᵢ km ωᵢ²)   (X configuration)
///     q̇ = ½ q ⊗ (0, ω)
///     ω̇ᵢ = (ω_cmd,i − ωᵢ)/τ_m   (or ωᵢ = ω_cmd,i when the motor lag τ_m is 0)
///
/// with F_drag = −(Σ ωᵢ in rad/s)·diag(kxy, kxy, kz)·Rᵀ(v − wind) (airframe.hpp). Commands are
/// clamped to [0, max_rpm]. The quaternion is renormalised after every step. The floor z = 0
/// is a plastic contact: a step that ends below it puts the drone on it with no downward or
/// sideways speed and no body rates (it cannot fall through, bounce or slide).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "airframe.hpp"

namespace vernacopter::sim {

using vec3 = Eigen::Vector3d;
using rotor_speeds = Eigen::Array4d;  ///< rpm, rotors 0..3 as in airframe.hpp

struct quad_state {
  vec3 p = vec3::Zero();
  vec3 v = vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  vec3 w = vec3::Zero();  ///< body rates
  rotor_speeds rpm = rotor_speeds::Zero();
};

/// At rest and level at `p`, rotors at hover speed.
inline quad_state hovering_at(const airframe& a, const vec3& p) {
  quad_state s;
  s.p = p;
  s.rpm = rotor_speeds::Constant(a.hover_rpm());
  return s;
}

/// Per-rotor thrust (N) at the given speeds.
inline Eigen::Array4d rotor_thrusts(const airframe& a, const rotor_speeds& rpm) {
  return a.kf * rpm.square();
}

namespace detail {

/// Body-frame torque (N·m) of rotor thrusts `f` (N) at speeds `rpm`: rotors on the diagonals at
/// ±d = arm/√2 (airframe.hpp), so roll = d·(−f0 − f1 + f2 + f3), pitch = d·(−f0 + f1 + f2 − f3).
inline vec3 torque_of(const airframe& a, const Eigen::Array4d& f, const rotor_speeds& rpm) {
  const double d = a.arm * (1 / std::numbers::sqrt2);
  const Eigen::Array4d w2 = rpm.square();
  return {d * (-f[0] - f[1] + f[2] + f[3]), d * (-f[0] + f[1] + f[2] - f[3]),
          a.km * (-w2[0] + w2[1] - w2[2] + w2[3])};
}

}  // namespace detail

/// Body-frame torque (N·m) of the rotors at the given speeds.
inline vec3 rotor_torque(const airframe& a, const rotor_speeds& rpm) {
  return detail::torque_of(a, rotor_thrusts(a, rpm), rpm);
}

/// The time derivative of a state, in the same layout (q̇ as quaternion coefficients).
struct quad_rate {
  vec3 dp, dv;
  Eigen::Vector4d dq;  ///< x y z w, Eigen's coefficient order
  vec3 dw;
  rotor_speeds drpm;
};

namespace detail {

inline quad_rate rate(const airframe& a, const quad_state& s, const rotor_speeds& cmd,
                      const vec3& wind) {
  quad_rate d;
  // With a lag the rotors' own state drives the forces; without, the command does.
  const rotor_speeds rpm = a.motor_time_constant > 0 ? s.rpm : cmd;
  d.drpm = a.motor_time_constant > 0 ? rotor_speeds((cmd - s.rpm) / a.motor_time_constant)
                                     : rotor_speeds(rotor_speeds::Zero());
  const Eigen::Matrix3d R = s.q.normalized().toRotationMatrix();
  const Eigen::Array4d f = rotor_thrusts(a, rpm);
  const double thrust = f.sum();
  const double spin_rad = (rpm * (2.0 * std::numbers::pi / 60.0)).abs().sum();
  const vec3 air_body = R.transpose() * (s.v - wind);
  const vec3 drag_body(-spin_rad * a.drag_xy * air_body.x(), -spin_rad * a.drag_xy * air_body.y(),
                       -spin_rad * a.drag_z * air_body.z());
  d.dp = s.v;
  d.dv = (R * (vec3(0, 0, thrust) + drag_body)) / a.mass - vec3(0, 0, a.gravity);
  const vec3 J(a.ixx, a.iyy, a.izz);
  const vec3 Jw = J.cwiseProduct(s.w);
  d.dw = (detail::torque_of(a, f, rpm) - s.w.cross(Jw)).cwiseQuotient(J);
  const Eigen::Quaterniond qd = s.q * Eigen::Quaterniond(0, s.w.x(), s.w.y(), s.w.z());
  d.dq = 0.5 * qd.coeffs();
  return d;
}

inline quad_state advance(const quad_state& s, const quad_rate& d, double h) {
  quad_state o;
  o.p = s.p + h * d.dp;
  o.v = s.v + h * d.dv;
  o.q.coeffs() = s.q.coeffs() + h * d.dq;
  o.w = s.w + h * d.dw;
  o.rpm = s.rpm + h * d.drpm;
  return o;
}

}  // namespace detail

/// The derivative of `s` under rotor command `cmd` (rpm, clamped) and `wind` (m/s, world).
inline quad_rate derivative(const airframe& a, const quad_state& s, const rotor_speeds& cmd,
                            const vec3& wind = vec3::Zero()) {
  return detail::rate(a, s, cmd.max(0.0).min(a.max_rpm()), wind);
}

/// Advances `s` by `h` seconds with the command and the wind held over the step (classic
/// RK4), renormalises the quaternion and applies the floor contact.
inline void step(const airframe& a, quad_state& s, const rotor_speeds& command, double h,
                 const vec3& wind = vec3::Zero()) {
  const rotor_speeds cmd = command.max(0.0).min(a.max_rpm());
  const quad_rate k1 = detail::rate(a, s, cmd, wind);
  const quad_rate k2 = detail::rate(a, detail::advance(s, k1, h / 2), cmd, wind);
  const quad_rate k3 = detail::rate(a, detail::advance(s, k2, h / 2), cmd, wind);
  const quad_rate k4 = detail::rate(a, detail::advance(s, k3, h), cmd, wind);
  quad_rate sum;
  sum.dp = k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp;
  sum.dv = k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv;
  sum.dq = k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq;
  sum.dw = k1.dw + 2 * k2.dw + 2 * k3.dw + k4.dw;
  sum.drpm = k1.drpm + 2 * k2.drpm + 2 * k3.drpm + k4.drpm;
  s = detail::advance(s, sum, h / 6);
  s.q.normalize();
  if (a.motor_time_constant > 0)
    s.rpm = s.rpm.max(0.0).min(a.max_rpm());
  else
    s.rpm = cmd;
  if (s.p.z() < 0) {
    s.p.z() = 0;
    s.v = vec3(0, 0, std::max(0.0, s.v.z()));
    s.w.setZero();
  }
}

}  // namespace vernacopter::sim
