#pragma once
/// \file
/// A proof without a solver that the goals of a spec cannot be visited in the order its
/// untils force, within their deadlines: "the chest before the key, and the door shut until
/// the key" where the door is the only way to the chest.
///
/// The order. Each top-level `φ U[a,b] ψ` (and `F[a,b] ψ`, as `true U[a,b] ψ`) has a
/// witness w ≤ b with ψ at w and φ on every sample of [0, w] and, with segment safety
/// (encode/segment.hpp), on every segment before w. When ψ_j ∧ φ_i holds at no point with the
/// margin the planner asks (every predicate ≥ m), φ_i fails at w_j, so w_i < w_j: i comes
/// first. With m > 0 `!inside(key) U inside(chest)` puts the chest before the key; with m = 0
/// it does not (a sample on the key's face is inside and not inside, both with robustness 0),
/// so the planner's retry at zero margin gets no proof from here.
///
/// The legs. Along a chain c_1 ≺ c_2 ≺ … the path flies from the start to ψ_{c_1}, then on to
/// ψ_{c_2}, …; on the leg that ends at w_{c_t} every φ_i with i = c_t or c_t ≺ i still holds,
/// and so does every top-level `G[0,d] χ` with d ≥ b_{c_t} (χ temporal-free), on the samples
/// and on the segments between them (a convex χ holds on a segment whose ends it holds at; one
/// with a choice is segment-safe). So the straight-line path between the samples is a curve
/// in the leg's free set F_t (the workspace where these hold at margin m).
///
/// Connectivity, exactly: every predicate reads one position component (box faces, altitude
/// and position limits; a velocity limit is dropped, a relaxation) and F_t is a union of
/// boxes. The coordinates of all their faces cut the workspace into elements (per axis: each
/// coordinate, and each open interval between two), on each of which every predicate keeps its
/// sign, so one point decides an element. Joining elements that touch (26 neighbours) gives
/// the components of F_t, or a coarser partition: if ψ_{c_t} meets none of the elements
/// reachable from where the last leg ended, no path exists. This is what sees a door sealed
/// by the margin: the wall grown by 0.1 m and the door shrunk by 0.1 m overlap by 2m.
///
/// Time, a lower bound: a uniform grid of cells of side h, a cell usable when it meets an
/// element reachable on the leg. Cut the path of L∞-length L into ⌈L/h⌉ pieces of length ≤ h:
/// the pieces' ends lie in usable cells (the floor cell of each), neighbours or equal, so the
/// grid distance D from the start's cell to the goal's is at most ⌈L/h⌉, i.e. L > (D − 1)·h;
/// summed over the legs (each leg's end cell is the next one's start), L > (ΣD − t)·h after t
/// legs. And L ≤ Σ_{k<w} dt·‖v_k‖∞ ≤ w·dt·v_max: the per-axis speed limit of the double
/// integrator (p_{k+1} = p_k + dt·v_k), whatever the acceleration. A leg that cannot be flown
/// by its deadline b·dt is a proof. Acceleration is not used, so the bound is loose by the
/// time to speed up, and sound.
///
/// A nested eventually `F[a,b] (X ∧ F[c,d] Y ∧ …)` (X, Y temporal-free; the other parts of
/// the conjunction dropped, a relaxation) is two goals: X by b, then Y by b + d, and within d
/// steps of X's witness. With X ∧ Y nowhere at the margin, Y comes strictly after X, so it
/// joins the order; on a chain where Y follows X the leg from X to Y alone is bounded as above,
/// from distance 0 at X's reached cells, against d·dt.
///
/// Cycles of the order (i ≺ … ≺ i: `!A U B ∧ !B U A`) are a proof as well. nullopt (no proof)
/// when segment safety is off, for a predicate that reads several components, or when the
/// geometry is too large (bounded element counts).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "../encode/segment.hpp"
#include "../mission/scenario.hpp"
#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/nnf.hpp"
#include "../stl/print_scene.hpp"
#include "conflict.hpp"
#include "problem.hpp"
#include "reach_grid.hpp"

namespace vernacopter::plan {

using namespace mission;  // the scenes, paths and checks the planner works on

/// A proof (see the file comment): the top-level conjuncts it uses and why, in words.
struct visit_proof {
  std::vector<std::size_t> conjuncts;
  std::string text;
};

namespace detail {

/// f (NNF, temporal-free) asked with margin m: every predicate a·x − b ≥ m.
inline stl::formula with_margin(const stl::formula& f, double m) {
  using conj = stl::nodes::conjunction<std::vector<stl::formula>>;
  using disj = stl::nodes::disjunction<std::vector<stl::formula>>;
  if (const auto* p = std::get_if<stl::predicate>(&f.node().value))
    return stl::formula(stl::predicate(p->coefficients(), p->offset() + m));
  std::vector<stl::formula> cs;
  if (const auto* c = std::get_if<conj>(&f.node().value)) {
    for (const auto& x : c->children) cs.push_back(with_margin(x, m));
    return stl::conjunction(cs);
  }
  if (const auto* d = std::get_if<disj>(&f.node().value)) {
    for (const auto& x : d->children) cs.push_back(with_margin(x, m));
    return stl::disjunction(cs);
  }
  return f;  // not reached for temporal-free NNF
}

/// A closed box of positions.
struct position_box {
  std::array<double, 3> lo, hi;
  bool holds(const std::array<double, 3>& p) const {
    for (std::size_t i = 0; i < 3; ++i)
      if (p[i] < lo[i] || p[i] > hi[i]) return false;
    return true;
  }
};

/// f at margin m as a union of position boxes (velocity components dropped: a relaxation).
inline std::optional<std::vector<position_box>> position_boxes(const stl::formula& f, double m) {
  if (!encode::temporal_free(f)) return std::nullopt;
  const auto boxes = as_boxes(with_margin(f, m));
  if (!boxes) return std::nullopt;
  std::vector<position_box> out;
  for (const auto& b : *boxes) {
    position_box p;
    for (std::size_t i = 0; i < 3; ++i) p.lo[i] = b.lo[i], p.hi[i] = b.hi[i];
    out.push_back(p);
  }
  return out;
}

/// The workspace cut at every face coordinate (see the file comment). Element index e per
/// axis: even e is the coordinate c[e/2], odd e the open interval between c[e/2] and the next.
class element_grid {
 public:
  element_grid(const stl::box& w, const std::vector<std::vector<position_box>>& sets,
               const std::array<double, 3>& start) {
    const std::array<double, 3> lo{w.xmin, w.ymin, w.zmin}, hi{w.xmax, w.ymax, w.zmax};
    for (std::size_t i = 0; i < 3; ++i) {
      auto& c = c_[i];
      c = {lo[i], hi[i], std::clamp(start[i], lo[i], hi[i])};
      for (const auto& set : sets)
        for (const auto& b : set)
          for (double v : {b.lo[i], b.hi[i]})
            if (v > lo[i] && v < hi[i]) c.push_back(v);
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
      n_[i] = 2 * static_cast<int>(c.size()) - 1;
    }
    std::size_t n = 0;  // an inner element's neighbours, in around()'s order
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if (di || dj || dk) step_[n++] = (static_cast<long>(dk) * n_[1] + dj) * n_[0] + di;
  }
  long size() const { return static_cast<long>(n_[0]) * n_[1] * n_[2]; }
  int count(int axis) const { return n_[static_cast<std::size_t>(axis)]; }
  long index(int i, int j, int k) const { return (static_cast<long>(k) * n_[1] + j) * n_[0] + i; }
  std::array<int, 3> axes(long e) const {
    return {static_cast<int>(e % n_[0]), static_cast<int>((e / n_[0]) % n_[1]),
            static_cast<int>(e / (static_cast<long>(n_[0]) * n_[1]))};
  }
  /// The closure of element e along `axis`, and a point of it that decides it.
  double lo(int axis, int e) const { return c_[static_cast<std::size_t>(axis)][e / 2]; }
  double hi(int axis, int e) const {
    return c_[static_cast<std::size_t>(axis)][static_cast<std::size_t>((e + 1) / 2)];
  }
  std::array<double, 3> point(long e) const {
    const auto a = axes(e);
    std::array<double, 3> p{};
    for (int i = 0; i < 3; ++i)
      p[static_cast<std::size_t>(i)] =
          0.5 * (lo(i, a[static_cast<std::size_t>(i)]) + hi(i, a[static_cast<std::size_t>(i)]));
    return p;
  }
  /// The element holding p (p inside the workspace).
  long element_of(const std::array<double, 3>& p) const {
    std::array<int, 3> e{};
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& c = c_[i];
      const auto it = std::lower_bound(c.begin(), c.end(), p[i]);
      const int at = static_cast<int>(it - c.begin());
      e[i] = it != c.end() && *it == p[i] ? 2 * at : std::clamp(2 * at - 1, 0, n_[i] - 1);
    }
    return index(e[0], e[1], e[2]);
  }
  template <class F>
  void around(long e, F&& f) const {
    const auto a = axes(e);
    if (a[0] > 0 && a[1] > 0 && a[2] > 0 && a[0] + 1 < n_[0] && a[1] + 1 < n_[1] &&
        a[2] + 1 < n_[2]) {
      for (long d : step_) f(e + d);
      return;
    }
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int x = a[0] + di, y = a[1] + dj, z = a[2] + dk;
          if ((di || dj || dk) && x >= 0 && y >= 0 && z >= 0 && x < n_[0] && y < n_[1] && z < n_[2])
            f(index(x, y, z));
        }
  }

 private:
  std::array<std::vector<double>, 3> c_;
  std::array<int, 3> n_{};
  std::array<long, 26> step_{};
};

inline bool in_union(const std::vector<position_box>& set, const std::array<double, 3>& p) {
  return std::any_of(set.begin(), set.end(), [&](const position_box& b) { return b.holds(p); });
}

/// A goal of the order: `φ U[a,b] ψ` or `F[a,b] ψ` (φ: none), at margin m; or the inner goal
/// Y of a nested eventually, within `gap` steps of the goal `anchor` (an index of the visits).
struct visit {
  std::size_t part = 0;
  stl::formula psi;
  std::optional<stl::formula> phi;
  int deadline = 0;
  std::vector<position_box> phi_boxes, psi_boxes;
  int anchor = -1, gap = 0;
};

/// `F[a,b] (X ∧ F[c,d] Y ∧ …)` as (X, Y, d), X the temporal-free parts of the conjunction and
/// Y the first eventually of a temporal-free formula; nullopt for any other child.
inline std::optional<std::tuple<stl::formula, stl::formula, int>> nested_goals(
    const stl::formula& child) {
  using conj = stl::nodes::conjunction<std::vector<stl::formula>>;
  using F = stl::nodes::eventually<stl::formula>;
  const auto* c = std::get_if<conj>(&child.node().value);
  if (!c) return std::nullopt;
  std::vector<stl::formula> here;
  const F* inner = nullptr;
  for (const auto& x : c->children) {
    if (encode::temporal_free(x)) {
      here.push_back(x);
    } else if (const auto* e = std::get_if<F>(&x.node().value);
               e && !inner && encode::temporal_free(e->child)) {
      inner = e;
    }
  }
  if (here.empty() || !inner) return std::nullopt;
  return std::tuple{stl::conjunction(here), inner->child, inner->window.b};
}

}  // namespace detail

/// The proof of the file comment for the top-level conjuncts `parts` (those with `use` set,
/// if given), or nullopt. `margin` and `bound_margin` as the MILP asks them (problem.hpp: the
/// conjuncts that become column bounds get `bound_margin`).
inline std::optional<visit_proof> visit_order_conflict(const scenario& s,
                                                       const std::vector<stl::formula>& parts,
                                                       const options& o,
                                                       const std::vector<char>* use = nullptr) {
  using F = stl::nodes::eventually<stl::formula>;
  using G = stl::nodes::always<stl::formula>;
  using U = stl::nodes::until<stl::formula, stl::formula>;
  const double m = asked_margin(o);
  const double mb = o.robustness_weight > 0 ? m : asked_bound_margin(o);
  if (!o.segment_safety || !(s.max_speed > 0) || !(s.dt > 0)) return std::nullopt;
  std::vector<stl::formula> nnf;
  for (const auto& p : parts) nnf.push_back(stl::to_nnf(p));
  auto used_here = [&](std::size_t i) { return !use || (*use)[i]; };
  std::vector<detail::visit> visits;
  for (std::size_t i = 0; i < nnf.size(); ++i) {
    if (!used_here(i)) continue;
    detail::visit v;
    v.part = i;
    if (const auto* u = std::get_if<U>(&nnf[i].node().value)) {
      if (u->window.b < 1 || !encode::temporal_free(u->left)) continue;
      v.psi = u->right, v.phi = u->left, v.deadline = u->window.b;
    } else if (const auto* e = std::get_if<F>(&nnf[i].node().value)) {
      v.psi = e->child, v.deadline = e->window.b;
      if (auto nested = detail::nested_goals(e->child)) {
        auto [x, y, gap] = *nested;
        auto x_boxes = detail::position_boxes(x, m), y_boxes = detail::position_boxes(y, m);
        if (!x_boxes || !y_boxes) continue;
        v.psi = x, v.psi_boxes = std::move(*x_boxes);
        detail::visit inner;
        inner.part = i, inner.psi = y, inner.psi_boxes = std::move(*y_boxes);
        inner.deadline = e->window.b + gap;
        inner.anchor = static_cast<int>(visits.size()), inner.gap = gap;
        visits.push_back(std::move(v));
        visits.push_back(std::move(inner));
        continue;
      }
    } else {
      continue;
    }
    auto psi = detail::position_boxes(v.psi, m);
    auto phi = v.phi ? detail::position_boxes(*v.phi, m) : std::nullopt;
    if (!psi || (v.phi && !phi)) continue;
    v.psi_boxes = std::move(*psi);
    if (phi) v.phi_boxes = std::move(*phi);
    visits.push_back(std::move(v));
  }
  const std::size_t n = visits.size();
  if (n == 0 || n > 12) return std::nullopt;
  const stl::scene names = s.scene();
  auto said = [&](std::size_t part) {
    return "[" + std::to_string(part + 1) + "] " + stl::to_string(parts[part], names);
  };
  // before[i][j]: i's witness comes strictly before j's (ψ_j ∧ φ_i nowhere at margin m).
  std::vector<std::vector<char>> before(n, std::vector<char>(n, 0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      before[i][j] = (visits[i].phi && detail::disjoint(detail::with_margin(visits[j].psi, m),
                                                        detail::with_margin(*visits[i].phi, m))) ||
                     (visits[j].anchor == static_cast<int>(i) &&
                      detail::disjoint(detail::with_margin(visits[j].psi, m),
                                       detail::with_margin(visits[i].psi, m)));
  std::vector<std::vector<char>> after = before;  // the transitive closure
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (after[i][k] && after[k][j]) after[i][j] = 1;
  for (std::size_t i = 0; i < n; ++i)
    if (after[i][i]) {
      visit_proof p;
      std::vector<std::size_t> cycle{i};
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && after[i][j] && after[j][i]) cycle.push_back(j);
      p.text =
          "These untils order their goals in a cycle (each goal must come after the one "
          "before it, with margin " +
          std::to_string(m) + "):\n";
      for (std::size_t j : cycle) {
        p.conjuncts.push_back(visits[j].part);
        p.text += "  " + said(visits[j].part) + '\n';
      }
      std::sort(p.conjuncts.begin(), p.conjuncts.end());
      return p;
    }

  // The constraints of each leg: the whole-horizon avoidances and bounds, and the φ's.
  struct guard {
    std::size_t part;
    int until;  ///< the last step it is known to hold on
    std::vector<detail::position_box> boxes;
  };
  std::vector<guard> guards;
  for (std::size_t i = 0; i < nnf.size(); ++i) {
    const auto* g = std::get_if<G>(&nnf[i].node().value);
    if (!used_here(i) || !g || g->window.a != 0 || !encode::temporal_free(g->child)) continue;
    stl::interval w;
    const double margin = detail::box_predicates(nnf[i], w).empty() ? m : mb;
    if (auto b = detail::position_boxes(g->child, margin))
      guards.push_back({i, g->window.b, std::move(*b)});
  }
  std::vector<std::vector<detail::position_box>> sets;
  for (const auto& g : guards) sets.push_back(g.boxes);
  for (const auto& v : visits) sets.push_back(v.psi_boxes), sets.push_back(v.phi_boxes);
  const detail::element_grid cells(s.workspace, sets, s.start);
  if (cells.size() > 4'000'000) return std::nullopt;
  const long start = cells.element_of(s.start);
  const auto shared = detail::shared_reach_grid(s.workspace, o.tuning.grid_cells);
  const detail::reach_grid& grid = *shared;
  const double v_max = std::max({s.max_speed, std::abs(s.start_velocity[0]),
                                 std::abs(s.start_velocity[1]), std::abs(s.start_velocity[2])});
  // A grid cell's index range along `axis` for the closed interval [lo, hi].
  auto cell_range = [&](int axis, double lo, double hi, int count) {
    const double w0 = axis == 0   ? s.workspace.xmin
                      : axis == 1 ? s.workspace.ymin
                                  : s.workspace.zmin;
    const int a = std::clamp(static_cast<int>(std::ceil((lo - w0) / grid.h)) - 1, 0, count - 1);
    const int b = std::clamp(static_cast<int>(std::floor((hi - w0) / grid.h)), 0, count - 1);
    return std::pair{a, b};
  };

  // Every chain of the order from a first goal (none before it) along `before`, depth first,
  // each leg flown once for all the chains that share the legs before it.
  int legs = 0;
  std::vector<std::size_t> ch;
  auto fly = [&](auto&& self, std::vector<long> sources, const std::vector<int>& cost,
                 std::vector<std::size_t> used) -> std::optional<visit_proof> {
    if (++legs > 256) return std::nullopt;
    const std::size_t t = ch.size() - 1;
    const detail::visit& goal = visits[ch[t]];
    // This leg's constraints.
    std::vector<const std::vector<detail::position_box>*> keep;
    for (std::size_t i = 0; i < n; ++i)
      if (visits[i].phi && (i == ch[t] || after[ch[t]][i])) {
        keep.push_back(&visits[i].phi_boxes);
        used.push_back(visits[i].part);
      }
    for (const auto& g : guards)
      if (g.until >= goal.deadline) {
        keep.push_back(&g.boxes);
        used.push_back(g.part);
      }
    used.push_back(goal.part);
    std::vector<char> ok(static_cast<std::size_t>(cells.size()));
    for (long e = 0; e < cells.size(); ++e) {
      const auto p = cells.point(e);
      ok[static_cast<std::size_t>(e)] = std::all_of(
          keep.begin(), keep.end(), [&](const auto* set) { return detail::in_union(*set, p); });
    }
    auto free = [&](long e) { return ok[static_cast<std::size_t>(e)] != 0; };
    // The elements reachable from the sources.
    std::vector<char> seen(static_cast<std::size_t>(cells.size()), 0);
    std::deque<long> q;
    for (long e : sources)
      if (!seen[static_cast<std::size_t>(e)] && free(e)) {
        seen[static_cast<std::size_t>(e)] = 1;
        q.push_back(e);
      }
    std::vector<long> reached, targets;
    while (!q.empty()) {
      const long e = q.front();
      q.pop_front();
      reached.push_back(e);
      if (detail::in_union(goal.psi_boxes, cells.point(e))) targets.push_back(e);
      cells.around(e, [&](long x) {
        if (seen[static_cast<std::size_t>(x)] || !free(x)) return;
        seen[static_cast<std::size_t>(x)] = 1;
        q.push_back(x);
      });
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    const std::string from =
        t == 0 ? std::string("the start")
               : "where " + stl::to_string(visits[ch[t - 1]].psi, names) + " is met";
    if (targets.empty()) {
      visit_proof p;
      p.conjuncts = used;
      p.text = "No way leads from " + from + " to " + stl::to_string(goal.psi, names) +
               " while the conjuncts that hold until then do (with margin " + std::to_string(m) +
               "):\n";
      for (std::size_t u : used) p.text += "  " + said(u) + '\n';
      if (t > 0)
        p.text += "The untils put " + stl::to_string(goal.psi, names) + " after " +
                  stl::to_string(visits[ch[t - 1]].psi, names) + ".\n";
      return p;
    }
    // The time: grid distances through the cells that meet a reached element.
    std::vector<char> usable(static_cast<std::size_t>(grid.size()), 0), ends(usable.size(), 0),
        starts(usable.size(), 0);
    auto mark = [&](long e, std::vector<char>& into) {
      const auto a = cells.axes(e);
      const auto [x0, x1] = cell_range(0, cells.lo(0, a[0]), cells.hi(0, a[0]), grid.nx);
      const auto [y0, y1] = cell_range(1, cells.lo(1, a[1]), cells.hi(1, a[1]), grid.ny);
      const auto [z0, z1] = cell_range(2, cells.lo(2, a[2]), cells.hi(2, a[2]), grid.nz);
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) into[static_cast<std::size_t>(grid.index(x, y, z))] = 1;
    };
    for (long e : reached) mark(e, usable);
    for (long e : targets) mark(e, ends);
    // Grid distances through the usable cells from `init` (a cost per cell, −1: not a
    // source), and the least at an end cell.
    auto distances = [&](std::vector<int> d) {
      auto least = [&](const std::vector<int>& e) {
        int best = -1;
        for (std::size_t c = 0; c < e.size(); ++c)
          if (ends[c] && e[c] >= 0 && (best < 0 || e[c] < best)) best = e[c];
        return best;
      };
      // Every source at 0 (the first leg's start cell): the grid's own breadth-first search,
      // without the buckets (on a small spec, most of this proof's time went to them).
      if (std::all_of(d.begin(), d.end(), [](int x) { return x <= 0; })) {
        std::vector<int> zero;
        for (std::size_t c = 0; c < d.size(); ++c)
          if (d[c] == 0) zero.push_back(static_cast<int>(c));
        std::vector<int> e = grid.distances(zero, usable);
        const int best = least(e);
        return std::pair{std::move(e), best};
      }
      std::vector<std::vector<int>> bucket(1);
      for (std::size_t c = 0; c < d.size(); ++c)
        if (d[c] >= 0) {
          if (bucket.size() <= static_cast<std::size_t>(d[c])) bucket.resize(d[c] + 1);
          bucket[static_cast<std::size_t>(d[c])].push_back(static_cast<int>(c));
        }
      for (std::size_t b = 0; b < bucket.size(); ++b)
        for (std::size_t i = 0; i < bucket[b].size(); ++i) {
          const int c = bucket[b][i];
          if (d[static_cast<std::size_t>(c)] != static_cast<int>(b)) continue;
          grid.around(c, [&](int x) {
            auto& dx = d[static_cast<std::size_t>(x)];
            if (!usable[static_cast<std::size_t>(x)] || (dx >= 0 && dx <= static_cast<int>(b) + 1))
              return;
            dx = static_cast<int>(b) + 1;
            if (bucket.size() <= b + 1) bucket.resize(b + 2);
            bucket[b + 1].push_back(x);
          });
        }
      const int best = least(d);
      return std::pair{std::move(d), best};
    };
    std::vector<int> init(usable.size(), -1);
    if (t == 0) {
      init[static_cast<std::size_t>(grid.cell_of(s.start))] = 0;  // the floor cell
    } else {
      for (long e : sources) mark(e, starts);
      for (std::size_t c = 0; c < init.size(); ++c)
        if (starts[c] && usable[c] && cost[c] >= 0) init[c] = cost[c];
    }
    auto [d, best] = distances(init);
    if (best < 0) return std::nullopt;  // cannot happen (the targets were reached)
    const double metres = std::max(0.0, (best - static_cast<double>(t + 1)) * grid.h);
    const double need = metres / v_max, have = goal.deadline * s.dt;
    // The proof that `what` takes longer than the `have` seconds the spec gives.
    auto too_slow = [&](const std::string& what, double metres, double have, const char* after) {
      visit_proof p;
      p.conjuncts = used;
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    " needs at least %.1f s of flight (%.1f m at %.2f m/s per axis); the spec "
                    "gives %.1f s%s (with margin %g):\n",
                    metres / v_max, metres, v_max, have, after, m);
      p.text = what + buf;
      for (std::size_t u : used) p.text += "  " + said(u) + '\n';
      return p;
    };
    if (goal.anchor >= 0 && t > 0 && ch[t - 1] == static_cast<std::size_t>(goal.anchor)) {
      // The leg alone, from X's reached cells, against its own window.
      for (int& c : init) c = c >= 0 ? 0 : -1;
      const int leg = distances(init).second;
      const double leg_metres = std::max(0.0, (leg - 1.0) * grid.h);
      if (leg >= 0 && leg_metres / v_max > goal.gap * s.dt)
        return too_slow("Going from " + stl::to_string(visits[ch[t - 1]].psi, names) + " to " +
                            stl::to_string(goal.psi, names),
                        leg_metres, goal.gap * s.dt, " after the first");
    }
    if (need > have) {
      std::string order;
      for (std::size_t u = 0; u <= t; ++u)
        order += (u ? " then " : "") + stl::to_string(visits[ch[u]].psi, names);
      return too_slow("Visiting " + order, metres, have, "");
    }
    sources.clear();
    for (long e : targets) sources.push_back(e);
    for (std::size_t j = 0; j < n; ++j)
      if (before[ch.back()][j]) {
        ch.push_back(j);
        auto p = self(self, sources, d, used);
        ch.pop_back();
        if (p) return p;
      }
    return std::nullopt;
  };
  for (std::size_t i = 0; i < n; ++i) {
    bool first = true;
    for (std::size_t j = 0; j < n; ++j) first = first && !before[j][i];
    if (!first) continue;
    ch = {i};
    if (auto p = fly(fly, {start}, {}, {})) return p;
  }
  return std::nullopt;
}

}  // namespace vernacopter::plan
