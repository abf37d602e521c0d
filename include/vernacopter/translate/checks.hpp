#pragma once
/// \file
/// Contradictions a task (clauses.hpp) shows before any formula is built: what cannot be
/// flown is refused with the reason, never planned to a failure. Checked: a goal that is also
/// to be avoided, or lies outside the place to stay in or beyond a limit, while that holds
/// through the goal's whole window ("stay on the first floor the whole time and go to the
/// water cooler" upstairs); a start inside what
/// must be avoided from take-off, outside what must not be left, or beyond a limit; limits
/// that exclude each other; an order that loops, or whose later goal is due before the earlier
/// one can be reached; a later goal the drone starts in (it is there before the first); a
/// place kept closed until a goal that is ordered after it. A goal too far for its time is not
/// refused here: the words are clear, and the planner proves it infeasible and offers the
/// nearest plan (plan/relax.hpp), which a refusal would take from the person.
///
/// Boxes are compared as the formulas read them: a goal is reached inside its box shrunk by
/// the tolerance, an avoided box is kept out of grown by it.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "../mission/scenario.hpp"
#include "../stl/box.hpp"
#include "../text/number.hpp"
#include "clauses.hpp"

namespace vernacopter::translate {

namespace checks_detail {

inline stl::box grown(const stl::box& b, double t) {
  return {b.xmin - t, b.xmax + t, b.ymin - t, b.ymax + t, b.zmin - t, b.zmax + t};
}
inline bool empty(const stl::box& b) {
  return b.xmin >= b.xmax || b.ymin >= b.ymax || b.zmin >= b.zmax;
}
inline bool within(const stl::box& small, const stl::box& big) {
  return box_within(small, big);
}
inline bool meet(const stl::box& a, const stl::box& b) {
  return a.xmin < b.xmax && b.xmin < a.xmax && a.ymin < b.ymax && b.ymin < a.ymax &&
         a.zmin < b.zmax && b.zmin < a.zmax;
}
inline bool from_takeoff(const when& w) {
  return w.lo <= 0;
}
/// Whether window `a` holds through all of window `b`.
inline bool covers(const when& a, const when& b, double horizon) {
  return a.lo <= b.lo && a.hi.value_or(horizon) >= b.hi.value_or(horizon);
}
inline bool overlap(const when& a, const when& b, double horizon) {
  const double ah = a.hi.value_or(horizon), bh = b.hi.value_or(horizon);
  return a.lo <= bh && b.lo <= ah;
}

}  // namespace checks_detail

/// The first contradiction of `t` in scenario `s`, or nothing.
inline std::optional<std::string> contradiction(const task& t, const mission::scenario& s,
                                                double tolerance = stl::default_tolerance) {
  using namespace checks_detail;
  const auto& o = s.objects;
  const double T = s.horizon_seconds;
  const auto& st = s.start;
  auto name = [&](std::size_t i) { return "'" + o[i].name + "'"; };
  for (const goal& g : t.goals) {
    // A restriction rules a goal out only where its window holds through the whole of the
    // goal's: "avoid X for 10 s" leaves X reachable later.
    const when gw = g.at_end ? when{T, T, true, true} : g.window;
    std::string why;  // why the first place cannot be reached
    bool reachable = false;
    for (auto p : g.places) {
      const stl::box in = grown(o[p].box, -tolerance);
      std::string no = empty(in) ? "it is smaller than the tolerance" : "";
      for (const auto& a : t.avoid)
        if (no.empty() && !a.until && covers(a.window, gw, T) &&
            within(in, grown(o[a.object].box, a.margin >= 0 ? a.margin : tolerance)))
          no = "it lies inside " + name(a.object) + ", which is to be avoided then";
      for (const auto& c : t.stay)
        if (no.empty() && !c.until && covers(c.window, gw, T) &&
            !meet(in, grown(o[c.object].box, -tolerance)))
          no = "it lies outside " + name(c.object) + ", where the drone must stay then";
      for (const auto& l : t.limits) {
        if (!no.empty() || l.until || !covers(l.window, gw, T)) continue;
        const double lo = in.min(l.axis), hi = in.max(l.axis);
        if (l.upper ? lo > l.value : hi < l.value)
          no = std::string("it lies ") + (l.upper ? "above" : "below") + " the limit of " +
               text::format_number(l.value) + " m on " + "xyz"[l.axis] + " the drone must keep";
      }
      reachable |= no.empty();
      if (why.empty()) why = no;
    }
    if (!reachable) return name(g.places[0]) + " is to be reached, but " + why;
  }
  for (const auto& a : t.avoid) {
    if ((a.until || from_takeoff(a.window)) &&
        grown(o[a.object].box, a.margin >= 0 ? a.margin : tolerance).contains(st[0], st[1], st[2]))
      return "the drone starts inside " + name(a.object) + ", which it must avoid";
    if (a.until && *a.until == a.object) return name(a.object) + " is avoided until it is reached";
  }
  for (const auto& c : t.stay)
    if (from_takeoff(c.window) && !grown(o[c.object].box, -tolerance).contains(st[0], st[1], st[2]))
      return "the drone starts outside " + name(c.object) + ", which it must stay in";
  for (const auto& l : t.limits) {
    if (from_takeoff(l.window) && (l.upper ? st[static_cast<std::size_t>(l.axis)] > l.value
                                           : st[static_cast<std::size_t>(l.axis)] < l.value))
      return "the drone starts beyond the limit it must keep";
    for (const auto& m : t.limits)
      if (m.axis == l.axis && l.upper && !m.upper && m.value >= l.value &&
          overlap(l.window, m.window, T))
        return "two limits exclude each other";
    const double lo = s.workspace.min(l.axis), hi = s.workspace.max(l.axis);
    if (l.upper ? l.value <= lo : l.value >= hi) return "a limit outside the workspace";
  }
  // The order: no loop, nothing due before what must come first, no later goal at the start.
  const std::size_t n = t.goals.size();
  std::vector<std::vector<std::size_t>> next(n);
  for (auto [a, b] : t.order) next[a].push_back(b);
  std::vector<int> state(n, 0);
  bool loop = false;
  auto dfs = [&](auto&& self, std::size_t v) -> void {
    state[v] = 1;
    for (auto w : next[v]) {
      if (state[w] == 1) loop = true;
      if (state[w] == 0) self(self, w);
    }
    state[v] = 2;
  };
  for (std::size_t v = 0; v < n; ++v)
    if (state[v] == 0) dfs(dfs, v);
  if (loop) return "the order loops (a place to visit again after another?)";
  for (auto [a, b] : t.order) {
    const goal &ga = t.goals[a], &gb = t.goals[b];
    if (gb.window.hi && *gb.window.hi < ga.window.lo)
      return name(gb.places[0]) + " is due before " + name(ga.places[0]) + " can be reached";
    for (auto p : gb.places)
      if (grown(o[p].box, tolerance).contains(st[0], st[1], st[2]))
        return "the drone starts in " + name(p) + ", so it cannot come after " + name(ga.places[0]);
    // A place closed until an event ordered after it.
    for (const auto& av : t.avoid)
      if (av.until)
        for (auto p : ga.places)
          if (p == av.object)
            for (auto q : gb.places)
              if (q == *av.until)
                return name(p) + " is closed until " + name(q) + ", which comes after it";
  }
  return std::nullopt;
}

}  // namespace vernacopter::translate
