#pragma once
/// \file
/// The conventional baseline's answer: waypoints `[[x1, x2, ...], [y1, ...], [z1, ...]]`
/// written by the model, read by our own small parser (numbers, commas, brackets; nothing is
/// evaluated), and the path through them.
///
///     std::string text = agent::extract_waypoints(reply);   // <[[...]]> or the last [[...]]
///     auto points = agent::parse_waypoints(text);           // waypoint_error with the byte
///     mission::path p = agent::waypoint_path(points, scenario);
///     auto j = agent::judge_waypoint_path(p, scenario);   // the workspace, the limits
///
/// The path starts at the scenario's start (prepended when the first waypoint is elsewhere),
/// gives every leg the same time over the horizon, and is densified linearly at the
/// scenario's dt; the waypoints themselves stay in it, so the task checks (which test the
/// straight segments exactly) judge the very path the model described.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "../mission/path.hpp"
#include "../mission/path_analysis.hpp"
#include "../mission/scenario.hpp"
#include "../mission/task_check.hpp"
#include "../text/number.hpp"
#include "extract.hpp"

namespace vernacopter::agent {

class waypoint_error : public std::runtime_error {
 public:
  waypoint_error(const std::string& what, std::size_t offset)
      : std::runtime_error("byte " + std::to_string(offset + 1) + ": " + what), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

/// The waypoint text of a reply: the `<...>` spec if there is one, else the last `[[ ... ]]`.
/// Throws extract_error when there is neither.
inline std::string extract_waypoints(std::string_view reply) {
  try {
    return extract_spec(reply).spec;
  } catch (const extract_error&) {
  }
  const std::size_t open = reply.rfind("[[");
  if (open != std::string_view::npos) {
    int depth = 0;
    for (std::size_t i = open; i < reply.size(); ++i) {
      depth += reply[i] == '[' ? 1 : reply[i] == ']' ? -1 : 0;
      if (depth == 0) return std::string(reply.substr(open, i - open + 1));
    }
  }
  throw extract_error(
      "no waypoints found in the reply: write them between '<' and '>' as "
      "[[x1, x2, ...], [y1, y2, ...], [z1, z2, ...]]");
}

/// Reads `[[x...], [y...], [z...]]`: three lists of finite numbers, of equal length >= 1.
inline std::vector<std::array<double, 3>> parse_waypoints(std::string_view text) {
  std::size_t i = 0;
  auto skip = [&] {
    while (i < text.size() && detail::is_space(text[i])) ++i;
  };
  auto expect = [&](char c, const char* what) {
    skip();
    if (i >= text.size() || text[i] != c)
      throw waypoint_error(
          std::string("expected ") + what + ", found " +
              (i >= text.size() ? std::string("the end") : "'" + std::string(1, text[i]) + "'"),
          i);
    ++i;
  };
  std::array<std::vector<double>, 3> axes;
  expect('[', "'[' opening the list of three coordinate lists");
  for (std::size_t a = 0; a < 3; ++a) {
    if (a > 0) expect(',', "',' between the coordinate lists");
    expect('[', "'[' opening a coordinate list");
    for (bool first = true;; first = false) {
      skip();
      if (i < text.size() && text[i] == ']' && first) break;
      if (!first) {
        if (i < text.size() && text[i] == ']') break;
        expect(',', "',' or ']' in a coordinate list");
        skip();
      }
      std::size_t b = i;
      if (i < text.size() && text[i] == '+') ++i, ++b;
      double v = 0;
      const auto r = std::from_chars(text.data() + i, text.data() + text.size(), v);
      if (r.ec != std::errc() || !std::isfinite(v)) throw waypoint_error("expected a number", b);
      i = static_cast<std::size_t>(r.ptr - text.data());
      axes[a].push_back(v);
      if (axes[a].size() > 100000) throw waypoint_error("too many waypoints", i);
    }
    ++i;  // ']'
  }
  expect(']', "']' closing the list of coordinate lists");
  skip();
  if (i != text.size()) throw waypoint_error("unexpected text after the waypoints", i);
  if (axes[0].empty()) throw waypoint_error("the coordinate lists are empty", 0);
  if (axes[0].size() != axes[1].size() || axes[0].size() != axes[2].size())
    throw waypoint_error(
        "the x, y and z lists have different lengths (" + std::to_string(axes[0].size()) + ", " +
            std::to_string(axes[1].size()) + ", " + std::to_string(axes[2].size()) + ")",
        0);
  std::vector<std::array<double, 3>> out(axes[0].size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = {axes[0][k], axes[1][k], axes[2][k]};
  return out;
}

/// The timed path through `points` from the scenario's start (see the file comment).
inline mission::path waypoint_path(std::vector<std::array<double, 3>> points,
                                   const mission::scenario& s) {
  auto same = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) < 1e-9;
  };
  if (points.empty() || !same(points.front(), s.start)) points.insert(points.begin(), s.start);
  if (points.size() == 1) points.push_back(points.front());  // hover
  const double T = s.steps() * s.dt;
  const double leg = T / static_cast<double>(points.size() - 1);
  mission::path p;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double t0 = static_cast<double>(i) * leg;
    p.push_back({t0, points[i]});
    // Samples at multiples of dt strictly inside the leg.
    for (double k = std::floor(t0 / s.dt) + 1; k * s.dt < t0 + leg - 1e-9; ++k) {
      if (k * s.dt <= t0 + 1e-9) continue;
      const double f = (k * s.dt - t0) / leg;
      std::array<double, 3> q{};
      for (std::size_t a = 0; a < 3; ++a)
        q[a] = points[i][a] + f * (points[i + 1][a] - points[i][a]);
      p.push_back({k * s.dt, q});
    }
  }
  p.push_back({T, points.back()});
  return p;
}

/// The fastest leg of a path: the largest speed along one axis (m/s) and the index of the
/// waypoint it starts at (the first one, if several are as fast).
struct fastest_leg {
  double speed = 0;
  std::size_t from = 0;
};
inline fastest_leg find_fastest_leg(const mission::path& p) {
  fastest_leg f;
  for (std::size_t i = 1; i < p.size(); ++i)
    for (std::size_t a = 0; a < 3; ++a)
      // The first of equally fast legs (the samples of one leg differ in the last bits).
      if (const double v = std::abs(p[i].p[a] - p[i - 1].p[a]) / (p[i].t - p[i - 1].t);
          v > f.speed * (1 + 1e-9))
        f = {v, i - 1};
  return f;
}

/// The largest speed along one axis that the path asks for (m/s), to compare with max_speed.
inline double max_axis_speed(const mission::path& p) {
  return find_fastest_leg(p).speed;
}

/// What makes a waypoint path impossible for the drone of scenario `s`, one sentence each:
/// - `outside`: a waypoint outside the workspace (a box is convex, so the straight path stays
///   in it exactly when every waypoint does);
/// - `limits`: a leg faster than max_speed along an axis; a change of velocity faster than
///   max_acceleration along an axis, as the planner's double integrator would need it: the
///   path sampled every dt from the start, each step flown at its mean velocity, from the
///   scenario's start velocity (a corner between two legs at full speed asks for up to
///   2·max_speed/dt).
struct waypoint_judgement {
  std::vector<std::string> outside, limits;
  bool flyable() const { return outside.empty() && limits.empty(); }
  /// The path's task report with these: leaving the workspace is neither collision-free nor
  /// goal-reaching; a path beyond the limits is not goal-reaching (it cannot be flown there).
  void apply(mission::task_report& r) const {
    if (!outside.empty()) r.collision_free = false;
    if (!flyable()) r.goal_reaching = false;
    r.problems.insert(r.problems.end(), outside.begin(), outside.end());
    r.problems.insert(r.problems.end(), limits.begin(), limits.end());
  }
  std::string text() const {
    std::string out;
    for (const auto* v : {&outside, &limits})
      for (const auto& why : *v) out += (out.empty() ? "" : "; ") + why;
    return out;
  }
};

inline waypoint_judgement judge_waypoint_path(const mission::path& p, const mission::scenario& s) {
  using text::format_point;
  using text::format_seconds;
  mission::check_path(p);
  auto g = [](double v) {  // three digits: 0.503 m/s against 0.5 must not read "0.5"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return std::string(buf);
  };
  waypoint_judgement j;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (!mission::detail::contains(s.workspace, p[k].p)) {
      j.outside.push_back("the path leaves the workspace: at " + format_seconds(p[k].t) +
                          " s it is at " + format_point(p[k].p));
      break;
    }
  const fastest_leg f = find_fastest_leg(p);
  if (f.speed > s.max_speed * (1 + 1e-9))
    j.limits.push_back("the leg from " + format_point(p[f.from].p) + " at " +
                       format_seconds(p[f.from].t) + " s asks for " + g(f.speed) +
                       " m/s along an axis, " + g(f.speed / s.max_speed) + " times max_speed " +
                       g(s.max_speed) + " m/s");
  // Accelerations of the path sampled every dt (see the struct comment).
  if (p.size() >= 2 && s.dt > 0) {
    std::size_t seg = 0;
    auto at = [&](double t) {  // t never decreases between calls
      while (seg + 2 < p.size() && p[seg + 1].t <= t) ++seg;
      const auto& a = p[seg];
      const auto& b = p[seg + 1];
      const double f = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
      return std::array<double, 3>{a.p[0] + f * (b.p[0] - a.p[0]), a.p[1] + f * (b.p[1] - a.p[1]),
                                   a.p[2] + f * (b.p[2] - a.p[2])};
    };
    const double t0 = p.front().t, span = p.back().t - t0;
    const auto n = static_cast<std::size_t>(std::floor(span / s.dt + 1e-9));
    std::array<double, 3> prev_v = s.start_velocity, q = at(t0);
    double worst = 0, worst_t = t0;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = t0 + static_cast<double>(k + 1) * s.dt;
      const std::array<double, 3> next = at(t);
      for (std::size_t a = 0; a < 3; ++a) {
        const double v = (next[a] - q[a]) / s.dt;
        if (const double acc = std::abs(v - prev_v[a]) / s.dt; acc > worst)
          worst = acc, worst_t = t - s.dt;
        prev_v[a] = v;
      }
      q = next;
    }
    if (worst > s.max_acceleration * (1 + 1e-9))
      j.limits.push_back("at " + format_seconds(worst_t) + " s the path asks for " + g(worst) +
                         " m/s² along an axis, " + g(worst / s.max_acceleration) +
                         " times max_acceleration " + g(s.max_acceleration) + " m/s²");
  }
  return j;
}

}  // namespace vernacopter::agent
