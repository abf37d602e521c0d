#pragma once
/// \file
/// The reference a flight follows: the plan's motion at the plan's own timing.
///
///     sim::reference ref(times, positions);             // from plan samples
///     sim::reference_point r = ref(t);                  // position, velocity, acceleration
///
/// The planner's double integrator is forward Euler (model/double_integrator.hpp):
/// p_{k+1} = p_k + dt·v_k, v_{k+1} = v_k + dt·a_k. Its exact motion between samples is the
/// straight segment p_k → p_{k+1} flown at the constant velocity v_k = (p_{k+1} − p_k)/dt, the
/// velocity stepping by dt·a_k at each sample — the same straight segments the task checks
/// verify (mission/path.hpp). That is the reference: `exact(t)` gives it, and tracking error is
/// measured against it. After the last sample the reference hovers at the last position.
///
/// A quadrotor cannot change velocity instantly, and the acceleration of that motion is a
/// train of impulses, useless as feed-forward. `operator()` therefore returns the motion
/// smoothed by a moving average of width w (`smoothing`, seconds): position, velocity and
/// acceleration of the averaged path, consistent with one another (v = ṗ, a = v̇). Where the
/// velocity is constant over the window the smoothed reference is exact; at a sample where the
/// velocity steps by Δv it cuts the corner by at most |Δv|·w/8. w = 0 gives the exact motion
/// with zero acceleration.
///
/// `time_scale` plays the plan faster (the original VernaCopter's playback of one target per
/// 48 Hz control step is 5.6× the planned speed): reference time t reads plan time t·scale.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace vernacopter::sim {

struct reference_point {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
};

class reference {
 public:
  /// `times` strictly increasing (plan seconds), `positions` 3 × times.size().
  reference(std::vector<double> times, Eigen::Matrix3Xd positions, double smoothing = 0.25,
            double time_scale = 1.0)
      : t_(std::move(times)), p_(std::move(positions)), w_(smoothing), scale_(time_scale) {
    if (t_.empty() || static_cast<Eigen::Index>(t_.size()) != p_.cols())
      throw std::invalid_argument("reference: need one time per position column, at least one");
    for (std::size_t k = 1; k < t_.size(); ++k)
      if (!(t_[k] > t_[k - 1])) throw std::invalid_argument("reference: times must increase");
    if (!(w_ >= 0) || !std::isfinite(w_))
      throw std::invalid_argument("reference: smoothing must be >= 0");
    if (!(scale_ > 0) || !std::isfinite(scale_))
      throw std::invalid_argument("reference: time_scale must be positive");
    if (!p_.allFinite()) throw std::invalid_argument("reference: positions must be finite");
    const std::size_t n = t_.size();
    v_.resize(3, static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k + 1 < n; ++k)
      v_.col(idx(k)) = (p_.col(idx(k + 1)) - p_.col(idx(k))) / (t_[k + 1] - t_[k]);
    v_.col(idx(n - 1)).setZero();  // hover after the end
    // ∫ p from t_0 to t_k, for the moving average.
    cum_.resize(3, static_cast<Eigen::Index>(n));
    cum_.col(0).setZero();
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double h = t_[k + 1] - t_[k];
      cum_.col(idx(k + 1)) = cum_.col(idx(k)) + p_.col(idx(k)) * h + v_.col(idx(k)) * (h * h / 2);
    }
  }

  double start() const { return t_.front() / scale_; }
  /// When the plan's last sample is reached (reference time).
  double end() const { return t_.back() / scale_; }
  double smoothing() const { return w_; }
  double time_scale() const { return scale_; }

  /// The exact motion at reference time t (before the start: the start held, as the drone
  /// waits there; after the end: hover).
  reference_point exact(double t) const {
    const double s = t * scale_;
    reference_point r;
    const std::size_t k = segment(s);
    const double tau = std::clamp(s, t_.front(), t_.back()) - t_[k];
    r.p = p_.col(idx(k)) + v_.col(idx(k)) * tau;
    if (s >= t_.front() && s < t_.back()) r.v = v_.col(idx(k)) * scale_;
    return r;
  }

  /// The smoothed motion at reference time t (see the file comment).
  reference_point operator()(double t) const {
    if (w_ == 0) return exact(t);
    const double s = t * scale_, h = w_ * scale_ / 2;  // the window, in plan time
    reference_point r;
    r.p = (integral(s + h) - integral(s - h)) / (2 * h);
    r.v = (position(s + h) - position(s - h)) / (2 * h) * scale_;
    r.a = (velocity(s + h) - velocity(s - h)) / (2 * h) * (scale_ * scale_);
    return r;
  }

 private:
  static Eigen::Index idx(std::size_t k) { return static_cast<Eigen::Index>(k); }
  /// The segment [t_k, t_{k+1}) holding plan time s (clamped to the ends).
  std::size_t segment(double s) const {
    if (s <= t_.front()) return 0;
    if (s >= t_.back()) return t_.size() - 1;
    return static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), s) - t_.begin()) - 1;
  }
  Eigen::Vector3d position(double s) const {
    const std::size_t k = segment(s);
    return p_.col(idx(k)) + v_.col(idx(k)) * (std::clamp(s, t_.front(), t_.back()) - t_[k]);
  }
  Eigen::Vector3d velocity(double s) const {
    if (s < t_.front() || s >= t_.back()) return Eigen::Vector3d::Zero();
    return v_.col(idx(segment(s)));
  }
  /// ∫ p from t_0 to s, the path held constant outside [t_0, t_N].
  Eigen::Vector3d integral(double s) const {
    if (s <= t_.front()) return p_.col(0) * (s - t_.front());
    if (s >= t_.back()) return cum_.col(cum_.cols() - 1) + p_.col(p_.cols() - 1) * (s - t_.back());
    const std::size_t k = segment(s);
    const double tau = s - t_[k];
    return cum_.col(idx(k)) + p_.col(idx(k)) * tau + v_.col(idx(k)) * (tau * tau / 2);
  }

  std::vector<double> t_;
  Eigen::Matrix3Xd p_, v_, cum_;
  double w_, scale_;
};

}  // namespace vernacopter::sim
