#pragma once
/// \file
/// The workspace as a grid of cells for reach times: which cells a temporal-free formula
/// allows (by the robustness evaluator, stl/robustness.hpp) and breadth-first cell distances
/// through allowed cells, over the 26 neighbours (a Chebyshev metric, as the double
/// integrator's per-axis |v_i| <= v_max). No proof of anything: the untils' deadlines
/// (until_deadlines.hpp), the legs (legs.hpp), the visit-order proofs' leg times
/// (visit_order.hpp) and the choices' windows (choices.hpp) take their estimates from it.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <vector>

#include "../stl/box.hpp"
#include "../stl/formula.hpp"
#include "../stl/robustness.hpp"

namespace vernacopter::plan::detail {

/// The workspace as cells of side h (cell centres), at most about `max_cells` of them
/// (options::tuning.grid_cells), and no smaller than 0.1 m.
struct reach_grid {
  stl::box space;
  double h = 0.1;
  int nx = 1, ny = 1, nz = 1;
  /// The cells' centres at rest, one sample per cell: a trace for stl::robustness_signal.
  Eigen::MatrixXd centres;

  reach_grid(const stl::box& w, double max_cells) : space(w) {
    const double vol = std::max(1e-9, (w.xmax - w.xmin) * (w.ymax - w.ymin) * (w.zmax - w.zmin));
    h = std::max(0.1, std::cbrt(vol / max_cells));
    nx = std::max(1, static_cast<int>(std::ceil((w.xmax - w.xmin) / h)));
    ny = std::max(1, static_cast<int>(std::ceil((w.ymax - w.ymin) / h)));
    nz = std::max(1, static_cast<int>(std::ceil((w.zmax - w.zmin) / h)));
    centres.resize(6, size());
    for (int c = 0; c < size(); ++c) centres.col(c) = centre(c);
  }
  int size() const { return nx * ny * nz; }
  int index(int i, int j, int k) const { return (k * ny + j) * nx + i; }
  Eigen::Matrix<double, 6, 1> centre(int c) const {
    const int i = c % nx, j = (c / nx) % ny, k = c / (nx * ny);
    Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
    x(0) = std::min(space.xmax, space.xmin + (i + 0.5) * h);
    x(1) = std::min(space.ymax, space.ymin + (j + 0.5) * h);
    x(2) = std::min(space.zmax, space.zmin + (k + 0.5) * h);
    return x;
  }
  int cell_of(const std::array<double, 3>& p) const {
    auto clampi = [](double v, int n) { return std::clamp(static_cast<int>(v), 0, n - 1); };
    return index(clampi((p[0] - space.xmin) / h, nx), clampi((p[1] - space.ymin) / h, ny),
                 clampi((p[2] - space.zmin) / h, nz));
  }

  /// Where the temporal-free f holds (robustness ≥ 0 at the cell's centre, at rest): the
  /// robustness evaluator over the centres as one trace, whose sample k is cell k (a
  /// temporal-free formula reads only its own sample).
  std::vector<char> where(const stl::formula& f) const {
    const Eigen::VectorXd rho = stl::robustness_signal(f, centres);
    std::vector<char> out(static_cast<std::size_t>(size()));
    for (int c = 0; c < size(); ++c) out[static_cast<std::size_t>(c)] = rho[c] >= 0;
    return out;
  }

  /// Calls f(neighbour) for each of the up to 26 cells around cell c.
  template <class F>
  void around(int c, F&& f) const {
    const int i = c % nx, j = (c / nx) % ny, k = c / (nx * ny);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj, e = k + dk;
          if ((di || dj || dk) && a >= 0 && b >= 0 && e >= 0 && a < nx && b < ny && e < nz)
            f(index(a, b, e));
        }
  }

  /// A shortest way to `cell` in the distances `d` of distances(): the cells from one after
  /// the source to `cell`, in order.
  std::vector<int> way_back(const std::vector<int>& d, int cell) const {
    std::vector<int> way;
    while (d[static_cast<std::size_t>(cell)] > 0) {
      way.push_back(cell);
      int prev = -1;
      around(cell, [&](int n) {
        if (prev < 0 && d[static_cast<std::size_t>(n)] == d[static_cast<std::size_t>(cell)] - 1)
          prev = n;
      });
      cell = prev;
    }
    std::reverse(way.begin(), way.end());
    return way;
  }

  /// Cell steps from `sources` to every cell through cells with `free` set (sources are
  /// entered whatever `free` says); −1 where none.
  std::vector<int> distances(const std::vector<int>& sources, const std::vector<char>& free) const {
    std::vector<int> d(static_cast<std::size_t>(size()), -1);
    std::deque<int> q;
    for (int s : sources)
      if (d[static_cast<std::size_t>(s)] < 0) {
        d[static_cast<std::size_t>(s)] = 0;
        q.push_back(s);
      }
    while (!q.empty()) {
      const int c = q.front();
      q.pop_front();
      around(c, [&](int n) {
        if (d[static_cast<std::size_t>(n)] >= 0 || !free[static_cast<std::size_t>(n)]) return;
        d[static_cast<std::size_t>(n)] = d[static_cast<std::size_t>(c)] + 1;
        q.push_back(n);
      });
    }
    return d;
  }
};

}  // namespace vernacopter::plan::detail
