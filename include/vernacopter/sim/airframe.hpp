#pragma once
/// \file
/// Physical parameters of an X-configuration quadrotor, with the Crazyflie 2.x as default.
///
///     sim::airframe cf = sim::crazyflie_2x();      // mass 0.027 kg, arm 0.0397 m, ...
///     double w = cf.hover_rpm();                   // ≈ 14 468 rpm
///
/// Rotor speeds are in revolutions per minute and the thrust and drag-torque coefficients are
/// per rpm², as in gym-pybullet-drones' `cf2x.urdf`, so its numbers carry over unchanged:
/// thrust of rotor i is kf·ωᵢ² (N), its reaction torque about the body z axis is ±km·ωᵢ² (N·m).
///
/// Body frame: x forward, y left, z up. Rotors sit on the diagonals, numbered as in cf2x:
/// 0 front-right (+x, −y), 1 rear-right (−x, −y), 2 rear-left (−x, +y), 3 front-left (+x, +y),
/// each `arm` metres from the centre. Rotors 0 and 2 turn one way (their reaction torque is −z),
/// 1 and 3 the other (+z).

#include <array>
#include <cmath>
#include <stdexcept>

namespace vernacopter::sim {

struct airframe {
  double mass = 0.027;             ///< kg
  double arm = 0.0397;             ///< m, centre to rotor axis
  double ixx = 1.4e-5;             ///< kg·m², body x
  double iyy = 1.4e-5;             ///< kg·m², body y
  double izz = 2.17e-5;            ///< kg·m², body z
  double kf = 3.16e-10;            ///< N per rpm², thrust of one rotor
  double km = 7.94e-12;            ///< N·m per rpm², reaction torque of one rotor
  double thrust_to_weight = 2.25;  ///< all four rotors at max_rpm() lift this many weights
  double gravity = 9.8;            ///< m/s², the value gym-pybullet-drones uses
  /// Linear drag: the force is −(Σᵢ ωᵢ in rad/s)·diag(xy, xy, z)·(v − wind) in the body frame,
  /// the rotor-speed-scaled model of cf2x (drag_coeff_xy, drag_coeff_z): linear in the air
  /// velocity, about 5.6 mN per m/s at hover.
  double drag_xy = 9.1785e-7;  ///< N·s/m per rad/s of total rotor speed
  double drag_z = 10.311e-7;   ///< N·s/m per rad/s of total rotor speed
  /// First-order motor lag (s): dω/dt = (ω_cmd − ω)/τ. 0 means the commanded speed is applied
  /// at once (as gym-pybullet-drones does).
  double motor_time_constant = 0.0;

  double weight() const { return mass * gravity; }
  /// The speed at which four rotors carry the weight.
  double hover_rpm() const { return std::sqrt(weight() / (4.0 * kf)); }
  /// The speed limit of each motor, from the thrust-to-weight ratio.
  double max_rpm() const { return std::sqrt(thrust_to_weight * weight() / (4.0 * kf)); }
  /// Rotor i's position in the body frame (x, y), i = 0..3.
  std::array<double, 2> rotor_position(int i) const {
    static constexpr double sx[4] = {1, -1, -1, 1}, sy[4] = {-1, -1, 1, 1};
    const double d = arm / std::sqrt(2.0);
    return {sx[i] * d, sy[i] * d};
  }
  /// The sign of rotor i's reaction torque about body z.
  static constexpr double spin(int i) { return (i % 2 == 0) ? -1.0 : 1.0; }
};

/// Throws std::invalid_argument unless every parameter is finite and physical.
inline void check(const airframe& a) {
  const double pos[] = {a.mass, a.arm, a.ixx, a.iyy, a.izz, a.kf, a.km, a.gravity};
  for (double v : pos)
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument("airframe: mass, arm, inertia, kf, km, gravity must be > 0");
  if (!(a.thrust_to_weight > 1) || !std::isfinite(a.thrust_to_weight))
    throw std::invalid_argument("airframe: thrust_to_weight must exceed 1 to fly");
  if (!(a.drag_xy >= 0) || !(a.drag_z >= 0) || !(a.motor_time_constant >= 0) ||
      !std::isfinite(a.drag_xy) || !std::isfinite(a.drag_z) ||
      !std::isfinite(a.motor_time_constant))
    throw std::invalid_argument("airframe: drag and motor time constant must be >= 0");
}

/// The Crazyflie 2.x in X configuration, as gym-pybullet-drones' cf2x.urdf describes it.
inline airframe crazyflie_2x() {
  return {};
}

}  // namespace vernacopter::sim
