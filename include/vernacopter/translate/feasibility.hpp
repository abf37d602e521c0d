#pragma once
/// \file
/// Tasks whose words are clear but which cannot be flown: the spec is kept (the planner
/// proves it infeasible and offers the nearest plan, plan/relax.hpp) and the translation says
/// why before any planning. Two proofs, each only claimed when it holds:
///
/// - too far: a goal farther from the start than max_speed carries the drone by its
///   deadline. The double integrator bounds |v_i| ≤ max_speed on each axis at every sample and
///   p(k+1) − p(k) = dt (v(k) + v(k+1)) / 2, so after k steps the drone is within k·dt·max_speed
///   of the start along each axis (a Chebyshev ball); the goal's box as the formula reads it
///   (shrunk by the tolerance, or grown by a "within d m") must meet that ball.
/// - walled off: a flood fill over cubes of side h of the region the drone must stay in (the
///   workspace, the places to stay in, the limits) minus every box it must keep clear of, each
///   restriction holding from take-off through the goal's deadline. A cube is blocked only when
///   no point of it is free (the boxes kept clear are open, their faces free; the cover is
///   tested exactly, not at the cube's centre), so a way that exists always runs through free
///   cubes. A way of Chebyshev length L from the start visits at most floor(L/h) + 1 cubes one
///   after the other, each one of the 26 around the last (a stretch shorter than h cannot
///   leave them), so a goal D hops away is at least (D − 1)·h away along any way, and no hop
///   at all proves it cannot be reached. The way between samples is the straight segment
///   (the planner's segment safety, its default, keeps segments clear of what is avoided;
///   the places to stay in and the limits are convex).
///
/// Goals are checked one at a time from the start (an order only makes a goal later).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "../mission/scenario.hpp"
#include "../stl/box.hpp"
#include "../text/number.hpp"
#include "checks.hpp"
#include "clauses.hpp"
#include "emission.hpp"

namespace vernacopter::translate {

namespace feasibility_detail {

using checks_detail::grown;
inline stl::box meet(const stl::box& a, const stl::box& b) {
  return {std::max(a.xmin, b.xmin), std::min(a.xmax, b.xmax), std::max(a.ymin, b.ymin),
          std::min(a.ymax, b.ymax), std::max(a.zmin, b.zmin), std::min(a.zmax, b.zmax)};
}
inline double lo(const stl::box& b, int i) {
  return b.min(i);
}
inline double hi(const stl::box& b, int i) {
  return b.max(i);
}

/// The largest gap along one axis between the point `p` and the closed box `b` (0 inside).
inline double chebyshev_gap(const std::array<double, 3>& p, const stl::box& b, int* axis) {
  double far = 0;
  for (int i = 0; i < 3; ++i) {
    const double x = p[static_cast<std::size_t>(i)];
    const double d = std::max({lo(b, i) - x, x - hi(b, i), 0.0});
    if (d > far) far = d, *axis = i;
  }
  return far;
}

/// Whether every point of the closed box `c` lies in one of the open boxes `open`. The faces
/// of the boxes that cross `c` cut each axis into points and open intervals on which every
/// box's membership is constant, so one sample of each (the point, the middle) decides it.
inline bool covered(const stl::box& c, const std::vector<const stl::box*>& open) {
  std::vector<const stl::box*> near;
  for (const auto* o : open) {
    const stl::box& b = *o;
    bool cuts = true;
    for (int i = 0; i < 3 && cuts; ++i) cuts = lo(b, i) < hi(c, i) && hi(b, i) > lo(c, i);
    if (!cuts) continue;
    bool all = true;
    for (int i = 0; i < 3 && all; ++i) all = lo(b, i) < lo(c, i) && hi(c, i) < hi(b, i);
    if (all) return true;
    near.push_back(&b);
  }
  if (near.empty()) return false;
  std::array<std::vector<double>, 3> at;
  for (int i = 0; i < 3; ++i) {
    std::vector<double> cut{lo(c, i), hi(c, i)};
    for (const auto* b : near)
      for (double v : {lo(*b, i), hi(*b, i)})
        if (v > lo(c, i) && v < hi(c, i)) cut.push_back(v);
    std::sort(cut.begin(), cut.end());
    cut.erase(std::unique(cut.begin(), cut.end()), cut.end());
    auto& a = at[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < cut.size(); ++k) {
      a.push_back(cut[k]);
      if (k + 1 < cut.size()) a.push_back((cut[k] + cut[k + 1]) / 2);
    }
  }
  for (double x : at[0])
    for (double y : at[1])
      for (double z : at[2]) {
        bool in = false;
        for (const auto* b : near)
          if (b->xmin < x && x < b->xmax && b->ymin < y && y < b->ymax && b->zmin < z &&
              z < b->zmax) {
            in = true;
            break;
          }
        if (!in) return false;
      }
  return true;
}

/// Whether the straight segment from a to b meets the open box `o` (grown by a hair, so that
/// a miss is one for sure).
inline bool crosses(const std::array<double, 3>& a, const std::array<double, 3>& b,
                    const stl::box& o) {
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 3; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const double l = lo(o, i) - 1e-9, h = hi(o, i) + 1e-9, d = b[u] - a[u];
    if (d == 0) {
      if (!(l < a[u] && a[u] < h)) return false;
      continue;
    }
    double e0 = (l - a[u]) / d, e1 = (h - a[u]) / d;
    if (e0 > e1) std::swap(e0, e1);
    t0 = std::max(t0, e0);
    t1 = std::min(t1, e1);
    if (t0 >= t1) return false;
  }
  return true;
}

/// The free region as cubes of side h over `bound` (closed), with breadth-first hops over the
/// 26 neighbours from the cubes whose closure holds the start.
struct cube_grid {
  stl::box bound;
  double h = 1;
  std::array<long, 3> n{1, 1, 1};
  std::vector<char> free;

  cube_grid(const stl::box& b, const std::vector<stl::box>& open, long max_cells) : bound(b) {
    auto ext = [&](int i) { return std::max(0.0, hi(b, i) - lo(b, i)); };
    const double vol =
        std::max(1e-9, std::max(ext(0), 1e-3) * std::max(ext(1), 1e-3) * std::max(ext(2), 1e-3));
    h = std::max(1e-3, std::cbrt(vol / static_cast<double>(max_cells)));
    auto count = [&](int i) { return std::max(1L, static_cast<long>(std::ceil(ext(i) / h))); };
    // Each pass grows h: ends once the cubes fit (at the latest when one cube holds it all).
    while (count(0) * count(1) * count(2) > max_cells) h *= 1.25;
    for (int i = 0; i < 3; ++i) n[static_cast<std::size_t>(i)] = count(i);
    // Each box is tested against the cubes it reaches only (the rest are free).
    const auto cells = static_cast<std::size_t>(n[0] * n[1] * n[2]);
    free.assign(cells, 1);
    std::vector<std::vector<const stl::box*>> by_cell(cells);
    for (const auto& b : open) {
      std::array<std::pair<long, long>, 3> r;
      bool none = false;
      for (int a = 0; a < 3; ++a) {
        none = none || hi(b, a) < lo(bound, a) || lo(b, a) > hi(bound, a);
        r[static_cast<std::size_t>(a)] = span(a, lo(b, a), hi(b, a));
      }
      if (none) continue;
      for (long k = r[2].first; k <= r[2].second; ++k)
        for (long j = r[1].first; j <= r[1].second; ++j)
          for (long i = r[0].first; i <= r[0].second; ++i)
            by_cell[static_cast<std::size_t>(index(i, j, k))].push_back(&b);
    }
    for (long k = 0; k < n[2]; ++k)
      for (long j = 0; j < n[1]; ++j)
        for (long i = 0; i < n[0]; ++i) {
          const auto c = static_cast<std::size_t>(index(i, j, k));
          if (!by_cell[c].empty()) free[c] = !covered(cell(i, j, k), by_cell[c]);
        }
  }
  long index(long i, long j, long k) const { return (k * n[1] + j) * n[0] + i; }
  stl::box cell(long i, long j, long k) const {
    const std::array<long, 3> c{i, j, k};
    std::array<double, 6> v{};
    for (int a = 0; a < 3; ++a) {
      const auto s = static_cast<std::size_t>(a);
      v[2 * s] = lo(bound, a) + static_cast<double>(c[s]) * h;
      v[2 * s + 1] = std::min(hi(bound, a), lo(bound, a) + static_cast<double>(c[s] + 1) * h);
    }
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
  }
  /// The cube indices along axis a whose closure meets [x0, x1] (clipped to the bound).
  std::pair<long, long> span(int a, double x0, double x1) const {
    const auto s = static_cast<std::size_t>(a);
    auto at = [&](double x) {
      return std::clamp(static_cast<long>(std::floor((x - lo(bound, a)) / h)), 0L, n[s] - 1);
    };
    long i0 = at(x0), i1 = at(x1);
    if (i0 > 0 && lo(bound, a) + static_cast<double>(i0) * h >= x0) --i0;  // on a face: both
    return {i0, i1};
  }
  /// Hops from the start to the nearest free cube meeting `goal`; -1 when none is reached.
  long hops(const std::array<double, 3>& start, const stl::box& goal) const {
    std::vector<long> d(free.size(), -1), q;
    std::array<std::pair<long, long>, 3> s, g;
    for (int a = 0; a < 3; ++a) {
      const auto u = static_cast<std::size_t>(a);
      s[u] = span(a, start[u], start[u]);
      g[u] = span(a, std::max(lo(goal, a), lo(bound, a)), std::min(hi(goal, a), hi(bound, a)));
    }
    for (long k = s[2].first; k <= s[2].second; ++k)
      for (long j = s[1].first; j <= s[1].second; ++j)
        for (long i = s[0].first; i <= s[0].second; ++i) {
          const auto c = static_cast<std::size_t>(index(i, j, k));
          if (free[c] && d[c] < 0) d[c] = 0, q.push_back(index(i, j, k));
        }
    for (std::size_t head = 0; head < q.size(); ++head) {
      const long c = q[head], i = c % n[0], j = (c / n[0]) % n[1], k = c / (n[0] * n[1]);
      if (g[0].first <= i && i <= g[0].second && g[1].first <= j && j <= g[1].second &&
          g[2].first <= k && k <= g[2].second)
        return d[static_cast<std::size_t>(c)];
      for (long dk = -1; dk <= 1; ++dk)
        for (long dj = -1; dj <= 1; ++dj)
          for (long di = -1; di <= 1; ++di) {
            const long a = i + di, b = j + dj, e = k + dk;
            if (a < 0 || b < 0 || e < 0 || a >= n[0] || b >= n[1] || e >= n[2]) continue;
            const auto m = static_cast<std::size_t>(index(a, b, e));
            if (!free[m] || d[m] >= 0) continue;
            d[m] = d[static_cast<std::size_t>(c)] + 1;
            q.push_back(index(a, b, e));
          }
    }
    return -1;
  }
};

/// A distance said as "at least" (rounded down to the centimetre) or "at most" (up).
inline std::string metres(double v, bool at_most = false) {
  return text::format_number(at_most ? std::ceil(v * 100 - 1e-6) / 100
                                     : std::floor(v * 100 + 1e-6) / 100);
}

}  // namespace feasibility_detail

/// About this many cubes for the flood fill (a cube of 0.25 m over a 16 m × 16 m × 3 m scene).
inline constexpr long feasibility_cells = 50000;

/// Why the task `t` cannot be flown in `s`, though it reads (see the file comment), or nothing
/// when neither proof holds. Never claimed of a task that can be flown.
inline std::optional<std::string> infeasibility(const task& t, const mission::scenario& s,
                                                double tolerance = stl::default_tolerance,
                                                long max_cells = feasibility_cells) {
  using namespace feasibility_detail;
  const auto& o = s.objects;
  const int N = s.steps();
  if (!(s.max_speed > 0) || !(s.dt > 0) || N < 0) return std::nullopt;
  auto name = [&](std::size_t i) { return "'" + o[i].name + "'"; };
  auto step = [&](const when& w, bool every) {
    const long a = to_step(w.lo, s.dt, true, every);
    const long b = w.hi ? std::min<long>(to_step(*w.hi, s.dt, false, every), N) : N;
    return std::pair<long, long>(a, b);
  };
  auto said = [&](double seconds) { return text::format_number(std::round(seconds * 1e6) / 1e6); };
  for (const goal& g : t.goals) {
    // The last sample by which the goal must be reached, and the time said for it.
    long k = N;
    double by = s.horizon_seconds;
    if (g.window.hold && !g.at_end) {
      k = step(g.window, true).first;
      by = g.window.lo;
    } else if (!g.at_end && g.window.hi) {
      k = step(g.window, false).second;
      by = *g.window.hi;
    }
    if (k < 0) continue;
    const double flown = static_cast<double>(k) * s.dt * s.max_speed;  // along an axis
    const double reach = flown * (1 + 1e-9) + 1e-9;  // what is claimed beyond it, for sure
    std::vector<stl::box> places;
    for (auto p : g.places) places.push_back(grown(o[p].box, g.near >= 0 ? g.near : -tolerance));
    // Too far along a straight line.
    std::string far_why;
    bool near_enough = false;
    for (std::size_t i = 0; i < places.size(); ++i) {
      int axis = 0;
      const double d = chebyshev_gap(s.start, places[i], &axis);
      if (d <= reach) {
        near_enough = true;
        break;
      }
      if (far_why.empty())
        far_why = name(g.places[i]) + " is " + metres(d) + " m from the start along " +
                  "xyz"[axis] + ", and at " + said(s.max_speed) + " m/s the drone flies at most " +
                  metres(flown, true) + " m along an axis by " + said(by) + " s";
    }
    if (!near_enough) return far_why;
    // Walled off, or a way round too long: what holds from take-off through sample k.
    stl::box bound = s.workspace;
    std::vector<stl::box> open;
    std::string kept, inside;
    for (const auto& a : t.avoid) {
      if (a.until) continue;
      const auto [a0, a1] = step(a.window, true);
      if (a0 > 0 || a1 < k) continue;
      open.push_back(a.not_in ? grown(o[a.object].box, -tolerance)
                              : grown(o[a.object].box, a.margin >= 0 ? a.margin : tolerance));
      kept += (kept.empty() ? "" : ", ") + name(a.object);
    }
    for (const auto& c : t.stay) {
      if (c.until) continue;
      const auto [a0, a1] = step(c.window, true);
      if (a0 > 0 || a1 < k) continue;
      bound = meet(bound, grown(o[c.object].box, -tolerance));
      inside += (inside.empty() ? "" : ", ") + name(c.object);
    }
    bool limited = false;
    for (const auto& l : t.limits) {
      if (l.until) continue;
      const auto [a0, a1] = step(l.window, true);
      if (a0 > 0 || a1 < k) continue;
      stl::box half = bound;
      (l.axis == 0   ? (l.upper ? half.xmax : half.xmin)
       : l.axis == 1 ? (l.upper ? half.ymax : half.ymin)
                     : (l.upper ? half.zmax : half.zmin)) = l.value;
      bound = meet(bound, half);
      limited = true;
    }
    if (open.empty() && inside.empty() && !limited) continue;
    // A start outside the region is another check's (checks.hpp); nothing is claimed here.
    if (!bound.valid() || !bound.contains(s.start[0], s.start[1], s.start[2])) continue;
    for (const auto& b : open)
      if (b.xmin < s.start[0] && s.start[0] < b.xmax && b.ymin < s.start[1] &&
          s.start[1] < b.ymax && b.zmin < s.start[2] && s.start[2] < b.zmax)
        return std::nullopt;  // checks.hpp refuses it
    // A straight way to the nearest point of a place, clear of every box and in the region
    // (convex), is a way: nothing to prove, and most tasks end here without the grid.
    bool straight = false;
    for (const auto& p : places) {
      const stl::box q = meet(p, bound);
      if (!q.valid()) continue;
      std::array<double, 3> to{};
      for (int i = 0; i < 3; ++i)
        to[static_cast<std::size_t>(i)] =
            std::clamp(s.start[static_cast<std::size_t>(i)], lo(q, i), hi(q, i));
      int axis = 0;
      straight = chebyshev_gap(s.start, q, &axis) <= reach &&
                 std::none_of(open.begin(), open.end(),
                              [&](const stl::box& b) { return crosses(s.start, to, b); });
      if (straight) break;
    }
    if (straight) continue;
    const cube_grid grid(bound, open, max_cells);
    long best = -1;
    for (const auto& p : places) {
      if (!meet(p, bound).valid()) continue;
      const long d = grid.hops(s.start, p);
      if (d >= 0 && (best < 0 || d < best)) best = d;
    }
    std::string by_what = kept.empty() ? "" : "keeping clear of " + kept;
    if (!inside.empty()) by_what += (by_what.empty() ? "" : " and ") + ("staying in " + inside);
    if (limited) by_what += (by_what.empty() ? "" : " and ") + std::string("within the limits");
    std::string goals;
    for (std::size_t i = 0; i < g.places.size(); ++i)
      goals += (i ? " or " : "") + name(g.places[i]);
    if (best < 0) return goals + " cannot be reached at all " + by_what;
    const double way = static_cast<double>(best - 1) * grid.h;
    if (way > reach)
      return goals + " is at least " + metres(way) + " m away by any way " + by_what + ", and at " +
             said(s.max_speed) + " m/s the drone flies at most " + metres(flown, true) + " m by " +
             said(by) + " s";
  }
  return std::nullopt;
}

}  // namespace vernacopter::translate
