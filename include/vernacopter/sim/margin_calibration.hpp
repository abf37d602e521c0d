#pragma once
/// \file
/// The margin a flight needs: how far the simulated airframe and controller stray from a plan
/// under the configured disturbances, measured by flying a calibration manoeuvre.
///
///     sim::margin_calibration c = sim::calibrate_margin(scenario, sim_options);
///     plan_options.margin = c.margin;   // the flown path then keeps ρ ≥ 0, if the error does
///
/// Why the tracking error is the margin: the spec's predicates are box faces, a·x − b with one
/// unit coefficient, and min/max are 1-Lipschitz, so ρ(flown) ≥ ρ(plan) − max_k ‖e_k‖_∞, e_k the
/// flown minus the planned position at the plan's sample k (where the flight is judged). A plan
/// with margin ≥ that error keeps ρ ≥ 0 when flown. (Velocity predicates are not covered.)
///
/// The manoeuvre depends on the scenario's dynamics only (dt, limits, start, horizon), not on a
/// spec, so one calibration serves every plan of the scenario under one disturbance model: the
/// double integrator at the scenario's limits reversing its horizontal velocity (±0.9 of the
/// speed limit) every `reversal_steps` samples, y a quarter period after x, and z every
/// 2·reversal_steps at half that speed — the planner's plans are bang-bang at these limits. It is
/// flown `flights` times with disturbance seeds seed, seed + 1, ...; the margin is the largest
/// error of any of them, times `safety`.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "../mission/scenario.hpp"
#include "simulate.hpp"

namespace vernacopter::sim {

struct calibration_options {
  int flights = 20;
  std::uint64_t seed = 1'000'000;  ///< far from the seeds a user flies
  int reversal_steps = 5;
  double safety = 1.0;
};

struct margin_calibration {
  double margin = 0;           ///< m: safety × the largest error
  std::vector<double> errors;  ///< per flight: max over samples of ‖flown − planned‖_∞, m
  int samples = 0;             ///< of the manoeuvre
};

/// The calibration manoeuvre of `sc` (see the file comment): 6 × (N+1) states, dt = sc.dt.
inline Eigen::MatrixXd calibration_manoeuvre(const mission::scenario& sc, int reversal_steps) {
  if (reversal_steps < 1) throw std::invalid_argument("calibration: reversal_steps must be >= 1");
  const int n = sc.steps();
  Eigen::MatrixXd st = Eigen::MatrixXd::Zero(6, n + 1);
  for (int i = 0; i < 3; ++i) st(i, 0) = sc.start[static_cast<std::size_t>(i)];
  const double dt = sc.dt, amax = sc.max_acceleration;
  const int period[3] = {reversal_steps, reversal_steps, 2 * reversal_steps};
  const int shift[3] = {0, std::max(1, reversal_steps / 2), 0};
  const double speed[3] = {0.9 * sc.max_speed, 0.9 * sc.max_speed, 0.45 * sc.max_speed};
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < 3; ++i) {
      // ±speed, starting in the positive half so that the manoeuvre stays about the start.
      const int phase = ((k + shift[i]) / period[i]) % 2;
      const double target = (k == 0 && shift[i] > 0) ? 0.0 : (phase == 0 ? 1 : -1) * speed[i];
      const double v = st(3 + i, k);
      const double a = std::clamp((target - v) / dt, -amax, amax);
      st(i, k + 1) = st(i, k) + dt * v + 0.5 * dt * dt * a;
      st(3 + i, k + 1) = v + dt * a;
    }
  return st;
}

/// Flies the manoeuvre under `o` (its disturbances, reseeded per flight) and measures the error.
inline margin_calibration calibrate_margin(const mission::scenario& sc, const options& o,
                                           const calibration_options& c = {}) {
  if (c.flights < 1 || !(c.safety > 0))
    throw std::invalid_argument("calibration: flights >= 1 and safety > 0 needed");
  const Eigen::MatrixXd st = calibration_manoeuvre(sc, c.reversal_steps);
  std::vector<double> times;
  for (Eigen::Index k = 0; k < st.cols(); ++k) times.push_back(static_cast<double>(k) * sc.dt);
  margin_calibration out;
  out.samples = static_cast<int>(st.cols());
  double worst = 0;
  for (int f = 0; f < c.flights; ++f) {
    options fo = o;
    fo.disturb.seed = c.seed + static_cast<std::uint64_t>(f);
    const flight fl = fly(sc, times, st, nullptr, fo);
    double e = std::isnan(fl.diverged_at) ? 0 : std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < st.cols(); ++k)
      for (int i = 0; i < 3; ++i) e = std::max(e, std::abs(fl.flown_states(i, k) - st(i, k)));
    out.errors.push_back(e);
    worst = std::max(worst, e);
  }
  out.margin = c.safety * worst;
  return out;
}

}  // namespace vernacopter::sim
