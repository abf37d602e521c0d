#pragma once
// Test and benchmark helper: a reach-avoid planning MILP of the shape the planner builds
// (double integrator, big-M box avoidance, "eventually inside a goal box", L1 effort), written
// directly against milp::model so solver tests do not depend on the encoder.

#include <vernacopter/milp/model.hpp>

#include <array>
#include <string>
#include <vector>

namespace vernacopter::milp::testing {

struct box {
  std::array<double, 3> lo, hi;
};

struct planning_spec {
  int dims = 2;
  int steps = 30;
  double dt = 0.5;
  double vmax = 1.0, amax = 1.0;
  std::array<double, 3> start{0, 0, 0};
  box workspace{{-1, -1, 0}, {11, 11, 5}};
  std::vector<box> obstacles;
  std::vector<box> goals;  // each must be visited at some step
  double margin = 0.1;     // distance kept from obstacle faces
};

struct planning_vars {
  std::vector<std::array<int, 3>> p, v, a;
};

/// Builds the model; variables p (positions), v, a per step and axis; minimises Σ|a|.
/// "p3_1" for ("p", 3, 1). Built by appending: `"p" + std::to_string(k) + ...` trips a false
/// -Wrestrict warning of g++ 12 at -O3 (GCC bug 105329).
inline std::string indexed_name(const char* prefix, long long a, long long b) {
  std::string s(prefix);
  s += std::to_string(a);
  s += '_';
  s += std::to_string(b);
  return s;
}

inline model planning_model(const planning_spec& s, planning_vars* out = nullptr) {
  model m("planning");
  const int D = s.dims, N = s.steps;
  planning_vars pv;
  pv.p.resize(N + 1), pv.v.resize(N + 1), pv.a.resize(N);
  for (int k = 0; k <= N; ++k)
    for (int d = 0; d < D; ++d) {
      double plo = s.workspace.lo[d], phi = s.workspace.hi[d];
      if (k == 0) plo = phi = s.start[d];
      pv.p[k][d] = m.add_continuous(indexed_name("p", k, d), plo, phi);
      double vm = k == 0 ? 0.0 : s.vmax;
      pv.v[k][d] = m.add_continuous(indexed_name("v", k, d), -vm, vm);
    }
  for (int k = 0; k < N; ++k)
    for (int d = 0; d < D; ++d) {
      pv.a[k][d] = m.add_continuous(indexed_name("a", k, d), -s.amax, s.amax);
      int t = m.add_continuous(indexed_name("t", k, d), 0, inf, 1.0);
      m.add_row("", 0, inf, {{t, 1}, {pv.a[k][d], -1}});
      m.add_row("", 0, inf, {{t, 1}, {pv.a[k][d], 1}});
      m.add_row("", 0, 0, {{pv.p[k + 1][d], 1}, {pv.p[k][d], -1}, {pv.v[k][d], -s.dt}});
      m.add_row("", 0, 0, {{pv.v[k + 1][d], 1}, {pv.v[k][d], -1}, {pv.a[k][d], -s.dt}});
    }
  // Obstacle avoidance at every step: one binary per face, at least one face active.
  for (std::size_t o = 0; o < s.obstacles.size(); ++o) {
    const auto& b = s.obstacles[o];
    for (int k = 1; k <= N; ++k) {
      std::vector<std::pair<int, double>> sum;
      for (int d = 0; d < D; ++d) {
        int x = pv.p[k][d];
        double wlo = s.workspace.lo[d], whi = s.workspace.hi[d];
        // below: x <= lo - margin + M (1 - z), M = whi - (lo - margin)
        int zl = m.add_binary(indexed_name("zl", o, k));
        double c = b.lo[d] - s.margin, M = whi - c;
        m.add_row("", -inf, c + M, {{x, 1}, {zl, M}});
        // above: x >= hi + margin - M (1 - z), M = (hi + margin) - wlo
        int zh = m.add_binary(indexed_name("zh", o, k));
        double c2 = b.hi[d] + s.margin, M2 = c2 - wlo;
        m.add_row("", c2 - M2, inf, {{x, 1}, {zh, -M2}});
        sum.emplace_back(zl, 1.0);
        sum.emplace_back(zh, 1.0);
      }
      std::vector<int> idx;
      std::vector<double> val;
      for (auto [j, c] : sum) idx.push_back(j), val.push_back(c);
      m.add_row("", 1, inf, idx, val);
    }
  }
  // Goals: some step inside each goal box.
  for (std::size_t g = 0; g < s.goals.size(); ++g) {
    const auto& b = s.goals[g];
    std::vector<int> idx;
    std::vector<double> val;
    for (int k = 1; k <= N; ++k) {
      int z = m.add_binary(indexed_name("g", g, k));
      idx.push_back(z), val.push_back(1.0);
      for (int d = 0; d < D; ++d) {
        int x = pv.p[k][d];
        double wlo = s.workspace.lo[d], whi = s.workspace.hi[d];
        double Ml = b.lo[d] - wlo, Mh = whi - b.hi[d];
        m.add_row("", b.lo[d] - Ml, inf, {{x, 1}, {z, -Ml}});  // x >= lo - Ml (1 - z)
        m.add_row("", -inf, b.hi[d] + Mh, {{x, 1}, {z, Mh}});  // x <= hi + Mh (1 - z)
      }
    }
    m.add_row("", 1, inf, idx, val);
  }
  if (out) *out = pv;
  return m;
}

/// A 2-D scene: start bottom-left, a goal top-right, a wall of boxes in between.
inline planning_spec scene_2d(int steps, int obstacles) {
  planning_spec s;
  s.dims = 2;
  s.steps = steps;
  s.dt = 0.5;
  s.vmax = 1.5;
  s.amax = 1.0;
  s.start = {0, 0, 0};
  s.workspace = {{-1, -1, 0}, {11, 11, 5}};
  const box all[] = {{{3, 2, 0}, {5, 6, 3}},
                     {{6, 5, 0}, {8, 9, 3}},
                     {{2, 7, 0}, {4, 9, 3}},
                     {{6, 0, 0}, {8, 3, 3}},
                     {{4, 4, 0}, {5, 5, 3}}};
  for (int o = 0; o < obstacles && o < 5; ++o) s.obstacles.push_back(all[o]);
  s.goals.push_back({{8.5, 8.5, 0}, {10, 10, 3}});
  return s;
}

/// A 3-D scene: two goals (both must be visited), several obstacles.
inline planning_spec scene_3d(int steps) {
  planning_spec s;
  s.dims = 3;
  s.steps = steps;
  s.dt = 0.5;
  s.vmax = 1.5;
  s.amax = 1.5;
  s.start = {0, 0, 0.5};
  s.workspace = {{-1, -1, 0}, {11, 11, 5}};
  s.obstacles = {{{3, 2, 0}, {5, 6, 4}},
                 {{6, 5, 0}, {8, 9, 4}},
                 {{2, 7, 0}, {4, 9, 4}},
                 {{6, 0, 1}, {8, 3, 5}}};
  s.goals = {{{8.5, 8.5, 1}, {10, 10, 3}}, {{8.5, 0, 2}, {10, 2, 4}}};
  return s;
}

}  // namespace vernacopter::milp::testing
