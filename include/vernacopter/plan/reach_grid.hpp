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
#include <memory>
#include <utility>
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
  reach_grid(const stl::box& w, double max_cells) : space(w) {
    const double vol = std::max(1e-9, (w.xmax - w.xmin) * (w.ymax - w.ymin) * (w.zmax - w.zmin));
    h = std::max(0.1, std::cbrt(vol / max_cells));
    nx = std::max(1, static_cast<int>(std::ceil((w.xmax - w.xmin) / h)));
    ny = std::max(1, static_cast<int>(std::ceil((w.ymax - w.ymin) / h)));
    nz = std::max(1, static_cast<int>(std::ceil((w.zmax - w.zmin) / h)));
    std::size_t n = 0;  // an inner cell's neighbours, in around()'s order
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if (di || dj || dk) step_[n++] = (dk * ny + dj) * nx + di;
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
  /// Kept for the next call with an equal formula (the untils' deadlines, the legs and the
  /// choices ask for the same guards and goals).
  std::vector<char> where(const stl::formula& f) const {
    for (const auto& [g, mask] : where_)
      if (g == f) return mask;
    const Eigen::VectorXd rho = stl::robustness_signal(f, centres());
    std::vector<char> out(static_cast<std::size_t>(size()));
    for (int c = 0; c < size(); ++c) out[static_cast<std::size_t>(c)] = rho[c] >= 0;
    if (where_.size() >= where_entries) where_.erase(where_.begin());
    where_.emplace_back(f, out);
    return out;
  }

  /// Calls f(neighbour) for each of the up to 26 cells around cell c.
  template <class F>
  void around(int c, F&& f) const {
    const int i = c % nx, j = (c / nx) % ny, k = c / (nx * ny);
    if (i > 0 && j > 0 && k > 0 && i + 1 < nx && j + 1 < ny && k + 1 < nz) {
      for (int d : step_) f(c + d);  // no bounds to check: the visit-order proofs' hot loop
      return;
    }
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
  /// Kept for the next call with equal arguments, as where() is.
  std::vector<int> distances(const std::vector<int>& sources, const std::vector<char>& free) const {
    for (const auto& m : distances_)
      if (m.sources == sources && m.free == free) return m.d;
    std::vector<int> d(static_cast<std::size_t>(size()), -1);
    std::vector<int> q;  // breadth first: every cell enters once
    q.reserve(static_cast<std::size_t>(size()));
    for (int s : sources)
      if (d[static_cast<std::size_t>(s)] < 0) {
        d[static_cast<std::size_t>(s)] = 0;
        q.push_back(s);
      }
    for (std::size_t head = 0; head < q.size(); ++head) {
      const int c = q[head];
      const int next = d[static_cast<std::size_t>(c)] + 1;
      around(c, [&](int n) {
        if (d[static_cast<std::size_t>(n)] >= 0 || !free[static_cast<std::size_t>(n)]) return;
        d[static_cast<std::size_t>(n)] = next;
        q.push_back(n);
      });
    }
    if (distances_.size() >= distances_entries) distances_.erase(distances_.begin());
    distances_.push_back({sources, free, d});
    return d;
  }

 private:
  /// The cells' centres at rest, one sample per cell: a trace for stl::robustness_signal,
  /// made on the first where() (6 doubles a cell: 7 MB at the default budget, which the
  /// visit-order proofs, reading distances only, need not fill).
  const Eigen::MatrixXd& centres() const {
    if (centres_.cols() == 0) {
      centres_.resize(6, size());
      for (int c = 0; c < size(); ++c) centres_.col(c) = centre(c);
    }
    return centres_;
  }
  mutable Eigen::MatrixXd centres_;
  std::array<int, 26> step_{};
  /// where() and distances() already answered, the oldest dropped first.
  static constexpr std::size_t where_entries = 32, distances_entries = 8;  // 5 and 6 MB
  struct distances_memo {
    std::vector<int> sources;
    std::vector<char> free;
    std::vector<int> d;
  };
  mutable std::vector<std::pair<stl::formula, std::vector<char>>> where_;
  mutable std::vector<distances_memo> distances_;
};

/// The grid of `w` at about `max_cells` that the steps of a solve share (the visit-order
/// proof, the untils' deadlines, the legs, the choices' windows: each made its own, and
/// asked it the same where() and distances(), most of a small spec's planning time): the
/// last one made on this thread, with what it was asked. Not for concurrent use of one
/// grid: each thread has its own.
inline std::shared_ptr<const reach_grid> shared_reach_grid(const stl::box& w, double max_cells) {
  thread_local std::shared_ptr<const reach_grid> last;
  thread_local double last_cells = 0;
  if (!last || !(last->space == w) || last_cells != max_cells) {
    last = std::make_shared<const reach_grid>(w, max_cells);
    last_cells = max_cells;
  }
  return last;
}

}  // namespace vernacopter::plan::detail
