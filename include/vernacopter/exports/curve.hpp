#pragma once
/// \file
/// The flyable curve of a plan: its samples (mission/path.hpp's timed waypoints, with the plan's
/// velocity states) as a C¹ piecewise cubic, the motion that the Crazyswarm2 and setpoint
/// exports (crazyswarm.hpp, setpoints.hpp) hand to a flight stack.
///
///     std::vector<exports::vec3> v = ...;          // v[k]: the plan's velocity at sample k
///     exports::curve c = exports::flight_curve(result.path(), v);
///     exports::sample s = c(2.1);                    // position, velocity, acceleration
///
/// One piece per step, the cubic Hermite interpolant of the step's two samples: on step k it
/// starts at p_k with velocity v_k and ends at p_{k+1} with velocity v_{k+1}, so the curve
/// passes through every sample of the plan with the plan's velocity, and is C¹ at every joint.
///
/// The planner's double integrator is forward Euler (model/double_integrator.hpp): p_{k+1} =
/// p_k + dt·v_k, v_{k+1} = v_k + dt·a_k. A motion with those samples cannot be one of constant
/// acceleration per step (that would move dt·v_k + dt²·a_k/2), and no C¹ chain of quadratics
/// fits them; a cubic does. On a plan's step the cubic is p_k + v_k·τ − a_k·τ² + (a_k/dt)·τ³:
/// its acceleration runs linearly from −2·a_k to +4·a_k (mean a_k, the model's input), so it
/// steps at a joint from 4·a_{k−1} to −2·a_k, and the velocity dips to v_k − dt·a_k/3 at
/// τ = dt/3 before rising to v_{k+1}. The curve reports its largest speed and acceleration
/// per axis (`peak_speed`, `peak_acceleration`) so that a flight stack's limits can be
/// checked against it.
///
/// Without velocities (a conventional planner's timed waypoints, or a result file without
/// them) the forward-Euler reading of the path is used: v_k = (p_{k+1} − p_k)/(t_{k+1} − t_k),
/// and the last sample keeps the last segment's velocity (the last piece is straight).

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "../mission/path.hpp"

namespace vernacopter::exports {

using vec3 = std::array<double, 3>;

/// One piece: p(τ) = c0 + c1·τ + c2·τ² + c3·τ³, 0 ≤ τ ≤ duration, per axis.
struct piece {
  double start = 0.0;       ///< plan time of τ = 0
  double duration = 0.0;    ///< seconds, > 0
  std::array<vec3, 4> c{};  ///< c[degree][axis]
};

struct sample {
  vec3 p{}, v{}, a{};
};

struct curve {
  std::vector<piece> pieces;
  double peak_speed = 0.0;         ///< the largest |velocity| of any axis on the curve, m/s
  double peak_acceleration = 0.0;  ///< the largest |acceleration| of any axis, m/s²

  double start() const { return pieces.empty() ? 0.0 : pieces.front().start; }
  double end() const { return pieces.empty() ? 0.0 : pieces.back().start + pieces.back().duration; }

  /// The curve at plan time t, clamped to [start, end].
  sample operator()(double t) const {
    if (pieces.empty()) return {};
    t = std::clamp(t, start(), end());
    auto it = std::upper_bound(pieces.begin(), pieces.end(), t,
                               [](double x, const piece& q) { return x < q.start; });
    const piece& q = it == pieces.begin() ? pieces.front() : *(it - 1);
    const double tau = std::min(t - q.start, q.duration);
    sample s;
    for (std::size_t i = 0; i < 3; ++i) {
      const double c0 = q.c[0][i], c1 = q.c[1][i], c2 = q.c[2][i], c3 = q.c[3][i];
      s.p[i] = c0 + tau * (c1 + tau * (c2 + tau * c3));
      s.v[i] = c1 + tau * (2 * c2 + tau * 3 * c3);
      s.a[i] = 2 * c2 + 6 * c3 * tau;
    }
    return s;
  }
};

namespace detail {

/// The cubic from (p0, v0) at τ = 0 to (p1, v1) at τ = h.
inline piece hermite(double start, double h, const vec3& p0, const vec3& v0, const vec3& p1,
                     const vec3& v1) {
  piece q;
  q.start = start;
  q.duration = h;
  for (std::size_t i = 0; i < 3; ++i) {
    const double slope = (p1[i] - p0[i]) / h;
    q.c[0][i] = p0[i];
    q.c[1][i] = v0[i];
    q.c[2][i] = (3 * slope - 2 * v0[i] - v1[i]) / h;
    q.c[3][i] = (v0[i] + v1[i] - 2 * slope) / (h * h);
  }
  return q;
}

/// Raises c's peaks to those of q: the velocity (a quadratic) at the ends and at its
/// extremum, the acceleration (linear) at the ends.
inline void add_peaks(curve& c, const piece& q) {
  const double h = q.duration;
  for (std::size_t i = 0; i < 3; ++i) {
    const double c1 = q.c[1][i], c2 = q.c[2][i], c3 = q.c[3][i];
    auto v = [&](double tau) { return std::abs(c1 + tau * (2 * c2 + tau * 3 * c3)); };
    double peak = std::max(v(0), v(h));
    if (c3 != 0) {
      const double at = -c2 / (3 * c3);
      if (at > 0 && at < h) peak = std::max(peak, v(at));
    }
    c.peak_speed = std::max(c.peak_speed, peak);
    c.peak_acceleration =
        std::max({c.peak_acceleration, std::abs(2 * c2), std::abs(2 * c2 + 6 * c3 * h)});
  }
}

}  // namespace detail

/// The curve of `path` with the velocity of each sample (see the file comment; empty: the
/// forward-Euler velocities of the path); std::invalid_argument for a path of fewer than two
/// waypoints, one that check_path refuses, or velocities that are not one finite triple per
/// waypoint.
inline curve flight_curve(const mission::path& path, std::span<const vec3> velocities = {}) {
  mission::check_path(path);
  if (path.size() < 2)
    throw std::invalid_argument("a path of fewer than two waypoints has no motion to export");
  const std::size_t n = path.size() - 1;  // steps
  std::vector<vec3> v(n + 1);
  if (velocities.empty()) {
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < 3; ++i)
        v[k][i] = (path[k + 1].p[i] - path[k].p[i]) / (path[k + 1].t - path[k].t);
    v[n] = v[n - 1];
  } else {
    if (velocities.size() != path.size())
      throw std::invalid_argument("the path has " + std::to_string(path.size()) +
                                  " waypoints but " + std::to_string(velocities.size()) +
                                  " velocities");
    for (std::size_t k = 0; k <= n; ++k) {
      for (double x : velocities[k])
        if (!std::isfinite(x))
          throw std::invalid_argument("velocity " + std::to_string(k) + " is not finite");
      v[k] = velocities[k];
    }
  }
  curve c;
  c.pieces.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    c.pieces.push_back(detail::hermite(path[k].t, path[k + 1].t - path[k].t, path[k].p, v[k],
                                       path[k + 1].p, v[k + 1]));
    detail::add_peaks(c, c.pieces.back());
  }
  return c;
}

}  // namespace vernacopter::exports
