#pragma once
/// \file
/// A task (clauses.hpp) as a formula, built with the `stl` builders (never text parsed back),
/// and as sentences in the grammar's own words (translating them again gives the same
/// formula). Meaning:
///
/// - a goal: `F[a,b] inside(X)`, with a dwell of d steps `F[a,b] G[0,d] inside(X)` (b the
///   deadline for arriving, or N−d without one), a
///   choice `inside(X) | inside(Y)`; at the end of the flight `G[N,N] inside(X)`;
/// - X before Y: `!inside(Y) U[window of X] inside(X)` (X's own F is implied), a door
///   (role door) kept out of with `outside(Y)`;
/// - avoidance `G[a,b] outside(X)`, until an event `outside(X) U[0,N] inside(Y)`;
/// - containment `G[a,b] inside(X)`; limits `G[a,b] z <= v`.
///
/// Times are seconds from take-off: a window's start rounds up to a step, its end down; a
/// dwell of T lasts at least T (its steps round up). A time past the horizon, or a window
/// with no step, is an error (`emission_error`), not a clip.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "../mission/scenario.hpp"
#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../text/number.hpp"
#include "clauses.hpp"

namespace vernacopter::translate {

class emission_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Seconds as a step: a window's start rounds up, its end down, after snapping values within
/// 1e-9 of a whole step (as the parser does).
inline long to_step(double seconds, double dt, bool is_start) {
  double steps = seconds / dt;
  const double r = std::round(steps);
  if (std::abs(steps - r) <= 1e-9 * std::max(1.0, std::abs(r))) steps = r;
  steps = is_start ? std::ceil(steps) : std::floor(steps);
  if (!(steps < 1e9)) return 1'000'000'000L;
  if (!(steps > -1e9)) return -1'000'000'000L;
  return static_cast<long>(steps);
}

struct emitted {
  stl::formula formula;
  std::vector<std::string> sentences;
};

namespace emission_detail {

inline std::string secs(double v) {
  return text::format_number(std::round(v * 1e9) / 1e9);
}
inline std::string window_words(const when& w) {
  if (!w.given) return "";
  if (w.hold && w.hi && *w.hi == w.lo) return " at " + secs(w.lo) + " seconds";
  if (w.hold && w.hi) return " from " + secs(w.lo) + " to " + secs(*w.hi) + " seconds";
  if (w.lo > 0 && w.hi) return " between " + secs(w.lo) + " and " + secs(*w.hi) + " seconds";
  if (w.lo > 0) return " after " + secs(w.lo) + " seconds";
  if (w.hi) return " within " + secs(*w.hi) + " seconds";
  return "";
}

}  // namespace emission_detail

/// The formula and sentences of `t` over `s` (see the file comment).
inline emitted emit(const task& t, const mission::scenario& s,
                    double tolerance = stl::default_tolerance) {
  using namespace emission_detail;
  const int N = s.steps();
  const double dt = s.dt;
  const auto& obj = s.objects;
  auto steps = [&](const when& w) {
    if (w.hi && *w.hi > s.horizon_seconds + 1e-9)
      throw emission_error("a time of " + secs(*w.hi) + " s is past the end of the flight (" +
                           secs(s.horizon_seconds) + " s)");
    if (w.lo > s.horizon_seconds + 1e-9 || w.lo < -1e-9)
      throw emission_error("a time of " + secs(w.lo) + " s is outside the flight (0 to " +
                           secs(s.horizon_seconds) + " s)");
    const long a = to_step(w.lo, dt, true);
    const long b = w.hi ? to_step(*w.hi, dt, false) : N;
    if (a > b) throw emission_error("a window with no sample in it");
    return std::pair<int, int>(static_cast<int>(a), static_cast<int>(b));
  };
  auto in = [&](const std::vector<std::size_t>& places, double near = -1) {
    std::vector<stl::formula> alts;
    for (auto p : places) {
      const stl::box& b = obj[p].box;
      alts.push_back(near >= 0
                         ? stl::formula(stl::inside({b.xmin - near, b.xmax + near, b.ymin - near,
                                                     b.ymax + near, b.zmin - near, b.zmax + near},
                                                    0.0))
                         : stl::formula(stl::inside(b, tolerance)));
    }
    return stl::disjunction(alts);
  };
  auto names = [&](const std::vector<std::size_t>& places) {
    std::string out;
    for (std::size_t i = 0; i < places.size(); ++i) out += (i ? " or " : "") + obj[places[i]].name;
    return out;
  };
  emitted e;
  std::vector<stl::formula> parts;
  std::vector<bool> has_next(t.goals.size(), false);
  for (auto [a, b] : t.order) has_next[a] = true;
  auto body = [&](const goal& g, int& a, int& b) {
    auto [lo, hi] = steps(g.window);
    // A deadline is for arriving; with none, the stay must end by the end of the flight. The
    // stay is a window in seconds like any other: its end rounds down to a step.
    const int d = static_cast<int>(to_step(g.dwell, dt, false));
    if (g.window.hi) {
      if (hi + d > N)
        throw emission_error("a stay of " + secs(g.dwell) + " s past the end of the flight");
    } else if (g.dwell > 0) {
      if (g.dwell > N * dt + 1e-9) throw emission_error("a stay longer than the flight");
      hi = static_cast<int>(to_step(N * dt - g.dwell, dt, false));
    }
    if (hi < lo)
      throw emission_error("a stay of " + secs(g.dwell) + " s does not fit in its window");
    a = lo;
    b = hi;
    return d > 0 ? stl::always(in(g.places, g.near), 0, d) : in(g.places, g.near);
  };
  // Goals first, in the order said, with the order constraints of the goals before them.
  for (std::size_t i = 0; i < t.goals.size(); ++i) {
    const goal& g = t.goals[i];
    if (g.at_end) {
      parts.push_back(stl::always(in(g.places, g.near), N, N));
      e.sentences.push_back(g.near >= 0
                                ? "Finish within " + secs(g.near) + " m of " + names(g.places) + "."
                                : "Finish at " + names(g.places) + ".");
      continue;
    }
    if (g.window.hold) {  // the whole window
      if (has_next[i] || g.dwell > 0) throw emission_error("an order with a place held for a time");
      auto [a, b] = steps(g.window);
      parts.push_back(stl::always(in(g.places), a, b));
      if (g.window.hi)
        e.sentences.push_back("Be at " + names(g.places) + window_words(g.window) + ".");
      else
        e.sentences.push_back("Be at " + names(g.places) + " for the last " +
                              secs(N * dt - g.window.lo) + " seconds.");
      continue;
    }
    int a = 0, b = 0;
    stl::formula f = body(g, a, b);
    std::string say = (g.near >= 0 ? "Go to within " + secs(g.near) + " m of " : "Go to ") +
                      names(g.places) + window_words(g.window);
    if (g.dwell > 0) say += " and stay there for " + secs(g.dwell) + " seconds";
    e.sentences.push_back(say + ".");
    if (!has_next[i]) parts.push_back(stl::eventually(f, a, b));
  }
  const auto& st = s.start;
  for (auto [i, j] : t.order) {
    const goal &gi = t.goals[i], &gj = t.goals[j];
    // A first place the drone starts in is passed at take-off ("go through the corridor to
    // the yellow room" from the corridor): nothing to order.
    if (gi.places.size() == 1 && !gi.window.given && gi.dwell == 0 && !gi.at_end) {
      const stl::box& b = obj[gi.places[0]].box;
      if (st[0] > b.xmin + tolerance && st[0] < b.xmax - tolerance && st[1] > b.ymin + tolerance &&
          st[1] < b.ymax - tolerance && st[2] > b.zmin + tolerance && st[2] < b.zmax - tolerance) {
        e.sentences.push_back("Visit " + names(gi.places) + " before " + names(gj.places) + ".");
        continue;
      }
    }
    int a = 0, b = 0;
    stl::formula f = body(gi, a, b);
    std::vector<stl::formula> not_yet;
    for (auto p : gj.places)
      not_yet.push_back(obj[p].role == mission::role::door
                            ? stl::formula(stl::outside(obj[p].box, tolerance))
                            : stl::formula(!stl::formula(stl::inside(obj[p].box, tolerance))));
    parts.push_back(stl::until(stl::conjunction(not_yet), f, a, b));
    e.sentences.push_back("Visit " + names(gi.places) + " before " + names(gj.places) + ".");
  }
  for (const auto& av : t.avoid) {
    if (av.until) {
      auto [a, b] = steps(av.until_window);
      const double m = av.margin >= 0 ? av.margin : tolerance;
      parts.push_back(stl::until(stl::formula(stl::outside(obj[av.object].box, m)),
                                 stl::formula(stl::inside(obj[*av.until].box, tolerance)), a, b));
      e.sentences.push_back(
          (av.margin >= 0 ? "Keep " + secs(av.margin) + " m away from " : std::string("Avoid ")) +
          obj[av.object].name + " until you reach " + obj[*av.until].name +
          window_words(av.until_window) + ".");
    } else if (av.margin >= 0) {
      auto [a, b] = steps(av.window);
      parts.push_back(stl::always(stl::formula(stl::outside(obj[av.object].box, av.margin)), a, b));
      e.sentences.push_back("Keep " + secs(av.margin) + " m away from " + obj[av.object].name +
                            window_words(av.window) + ".");
    } else if (av.not_in) {
      auto [a, b] = steps(av.window);
      parts.push_back(stl::always(!stl::formula(stl::inside(obj[av.object].box, tolerance)), a, b));
      e.sentences.push_back("Do not be in " + obj[av.object].name + window_words(av.window) + ".");
    } else {
      auto [a, b] = steps(av.window);
      parts.push_back(stl::always(stl::formula(stl::outside(obj[av.object].box, tolerance)), a, b));
      e.sentences.push_back("Avoid " + obj[av.object].name + window_words(av.window) + ".");
    }
  }
  for (const auto& c : t.stay) {
    if (c.until) {
      parts.push_back(stl::until(stl::formula(stl::inside(obj[c.object].box, tolerance)),
                                 stl::formula(stl::inside(obj[*c.until].box, tolerance)), 0, N));
      e.sentences.push_back("Stay in " + obj[c.object].name + " until you reach " +
                            obj[*c.until].name + ".");
      continue;
    }
    auto [a, b] = steps(c.window);
    parts.push_back(stl::always(stl::formula(stl::inside(obj[c.object].box, tolerance)), a, b));
    e.sentences.push_back("Stay in " + obj[c.object].name + window_words(c.window) + ".");
  }
  for (const auto& l : t.limits) {
    static constexpr const char* axes[] = {"x", "y", "the altitude"};
    const stl::formula bound(stl::predicate::axis_bound(l.axis, l.upper ? -1.0 : 1.0, l.value));
    if (l.until) {
      parts.push_back(
          stl::until(bound, stl::formula(stl::inside(obj[*l.until].box, tolerance)), 0, N));
      e.sentences.push_back(std::string("Keep ") + axes[l.axis] +
                            (l.upper ? " below " : " above ") + secs(l.value) +
                            " m until you reach " + obj[*l.until].name + ".");
      continue;
    }
    auto [a, b] = steps(l.window);
    parts.push_back(stl::always(bound, a, b));
    e.sentences.push_back(std::string("Keep ") + axes[l.axis] + (l.upper ? " below " : " above ") +
                          secs(l.value) + " m" + window_words(l.window) + ".");
  }
  if (parts.empty()) throw emission_error("nothing to do: no goal, restriction or limit");
  e.formula = stl::conjunction(parts);
  return e;
}

}  // namespace vernacopter::translate
