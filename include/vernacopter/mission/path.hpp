#pragma once
/// \file
/// A path as the planners hand it over: timed waypoints joined by straight segments, and
/// when it is inside a box.
///
///     mission::path p = mission::path_from_states(states, dt);   // 6 x (N+1) or 3 x (N+1)
///     for (const mission::span& s : mission::inside_spans(p, box)) ...
///
/// Both the MILP planner and the conventional planner (an LLM listing waypoints with times)
/// produce this, so the path analyzer and the task checks treat them alike.
///
/// "Inside" means the closed box, no tolerance. Segments are tested exactly (slab clipping
/// of the straight segment against the box), which is the limit of densifying the path
/// between samples: anything a densified check finds, this finds too, including a segment
/// that cuts a corner of a box between two samples that are both outside it.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "../stl/box.hpp"

namespace vernacopter::mission {

struct waypoint {
  double t = 0.0;  ///< seconds
  std::array<double, 3> p{};
  friend bool operator==(const waypoint&, const waypoint&) = default;
};

/// Waypoints in time order (strictly increasing t).
using path = std::vector<waypoint>;

/// Throws std::invalid_argument unless times strictly increase and every value is finite.
inline void check_path(const path& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& w = p[i];
    if (!std::isfinite(w.t) || !std::isfinite(w.p[0]) || !std::isfinite(w.p[1]) ||
        !std::isfinite(w.p[2]))
      throw std::invalid_argument("path: waypoint " + std::to_string(i) + " is not finite");
    if (i > 0 && !(w.t > p[i - 1].t))
      throw std::invalid_argument("path: waypoint times must increase (waypoint " +
                                  std::to_string(i) + ")");
  }
}

/// The path through the first three rows of a state trace (x, y, z per column), sample k at
/// time k·dt.
template <class Derived>
path path_from_states(const Eigen::MatrixBase<Derived>& states, double dt) {
  if (states.rows() < 3) throw std::invalid_argument("path_from_states: need 3 position rows");
  path out;
  out.reserve(static_cast<std::size_t>(states.cols()));
  for (Eigen::Index k = 0; k < states.cols(); ++k)
    out.push_back({static_cast<double>(k) * dt, {states(0, k), states(1, k), states(2, k)}});
  return out;
}

/// A maximal time interval [begin, end] during which the path is in a box. The waypoints
/// inside it are first_sample..last_sample; a span that lies strictly between two waypoints
/// (a segment crossing the box) has first_sample = last_sample + 1, the index of the
/// waypoint after it.
struct span {
  double begin = 0.0;
  double end = 0.0;
  int first_sample = 0;
  int last_sample = -1;
  bool has_samples() const { return first_sample <= last_sample; }
};

namespace detail {

/// Parameters s in [0, 1] for which a + s·(b − a) is in the closed box; false if none.
inline bool clip_segment(const std::array<double, 3>& a, const std::array<double, 3>& b,
                         const stl::box& box, double& s0, double& s1) {
  s0 = 0.0;
  s1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double d = b[ui] - a[ui];
    const double lo = box.min(i), hi = box.max(i);
    if (d == 0.0) {
      if (a[ui] < lo || a[ui] > hi) return false;
      continue;
    }
    double e0 = (lo - a[ui]) / d, e1 = (hi - a[ui]) / d;
    if (e0 > e1) std::swap(e0, e1);
    s0 = std::max(s0, e0);
    s1 = std::min(s1, e1);
    if (s0 > s1) return false;
  }
  return true;
}

inline bool contains(const stl::box& b, const std::array<double, 3>& p) {
  return b.contains(p[0], p[1], p[2]);
}

}  // namespace detail

/// The spans during which the path is in `box`, in time order, merged where they touch.
/// A waypoint exactly on a face counts as inside.
inline std::vector<span> inside_spans(const path& p, const stl::box& box) {
  std::vector<span> out;
  const int n = static_cast<int>(p.size());
  auto sample_inside = [&](int k) {
    return detail::contains(box, p[static_cast<std::size_t>(k)].p);
  };
  // Adds [t0, t1], extending the last span if it ends where this one starts.
  auto add = [&](double t0, double t1, int first, int last) {
    if (!out.empty() && out.back().end >= t0) {
      out.back().end = std::max(out.back().end, t1);
      if (first <= last) {
        if (!out.back().has_samples()) out.back().first_sample = first;
        out.back().last_sample = std::max(out.back().last_sample, last);
      }
      return;
    }
    out.push_back({t0, t1, first, last});
  };
  if (n == 1 && sample_inside(0)) add(p[0].t, p[0].t, 0, 0);
  for (int k = 0; k + 1 < n; ++k) {
    const auto& a = p[static_cast<std::size_t>(k)];
    const auto& b = p[static_cast<std::size_t>(k) + 1];
    const bool ia = sample_inside(k), ib = sample_inside(k + 1);
    double s0 = 0, s1 = 0;
    if (!detail::clip_segment(a.p, b.p, box, s0, s1)) {
      // Rounding in the clip can lose a waypoint that lies exactly on a face.
      if (ia) add(a.t, a.t, k, k);
      if (ib) add(b.t, b.t, k + 1, k + 1);
      continue;
    }
    // Endpoints that are inside pin the span to the sample times exactly.
    const double t0 = ia ? a.t : a.t + s0 * (b.t - a.t);
    const double t1 = ib ? b.t : a.t + s1 * (b.t - a.t);
    add(t0, std::max(t0, t1), ia ? k : k + 1, ib ? k + 1 : k);
  }
  return out;
}

}  // namespace vernacopter::mission
