#pragma once
/// \file
/// A task (clauses.hpp) as a formula, built with the `stl` builders (never text parsed back),
/// and as sentences in the grammar's own words (translating them again gives the same
/// formula). Meaning:
///
/// - a goal: `F[a,b] inside(X)`, with a dwell of d steps `F[a,b] G[0,d] inside(X)` (b the
///   deadline for arriving, or N−d without one), a
///   choice `inside(X) | inside(Y)`; at the end of the flight `G[N,N] inside(X)`;
/// - X before Y: `!inside(Y) U[window of X] inside(X)` (X's own F is implied), whatever
///   Y's role: not yet at Y is the negation of being at Y;
/// - avoidance `G[a,b] outside(X)`, until an event `outside(X) U[0,N] inside(Y)`;
/// - containment `G[a,b] inside(X)`; limits `G[a,b] z <= v`.
///
/// Times are seconds from take-off, put on the sample grid as the parser puts a spec's
/// (stl::steps_of_seconds), so that the formula asks at least what the words ask: a window
/// in which a place is reached (a deadline, a start: F, U) keeps the samples inside it, its
/// start rounding up and its end down; a window in which something holds (a stay, an
/// avoidance, a containment, a limit, a place held: G) takes the samples that cover it, its
/// start rounding down and its end up (to the horizon at most), so that a dwell of T lasts at
/// least T. A time past the horizon, or a window with no step, is an error
/// (`emission_error`), not a clip.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "../mission/scenario.hpp"
#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/parse_options.hpp"
#include "../text/number.hpp"
#include "clauses.hpp"

namespace vernacopter::translate {

class emission_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Seconds as a step, as the parser reads them (stl::steps_of_seconds; `every`: a window in
/// which something holds).
inline long to_step(double seconds, double dt, bool is_start, bool every = false) {
  const double steps = stl::steps_of_seconds(seconds, dt, is_start, every);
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
/// The window in words; `holds`: the window of a restriction, whose span from take-off is
/// "for the first T seconds" ("within T" is a deadline, for reaching a place).
inline std::string window_words(const when& w, bool holds = false) {
  if (!w.given) return "";
  if (w.hold && w.hi && *w.hi == w.lo) return " at " + secs(w.lo) + " seconds";
  if (w.hold && w.hi) return " from " + secs(w.lo) + " to " + secs(*w.hi) + " seconds";
  if (w.lo > 0 && w.hi) return " between " + secs(w.lo) + " and " + secs(*w.hi) + " seconds";
  if (w.lo > 0) return " after " + secs(w.lo) + " seconds";
  if (w.hi) return (holds ? " for the first " : " within ") + secs(*w.hi) + " seconds";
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
  auto steps = [&](const when& w, bool every = false) {
    if (w.hi && *w.hi > s.horizon_seconds + 1e-9)
      throw emission_error("a time of " + secs(*w.hi) + " s is past the end of the flight (" +
                           secs(s.horizon_seconds) + " s)");
    if (w.lo > s.horizon_seconds + 1e-9 || w.lo < -1e-9)
      throw emission_error("a time of " + secs(w.lo) + " s is outside the flight (0 to " +
                           secs(s.horizon_seconds) + " s)");
    const long a = to_step(w.lo, dt, true, every);
    const long b = w.hi ? std::min<long>(to_step(*w.hi, dt, false, every), N) : N;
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
  // "go to X after T, not before" (clauses.hpp's not_before_clause): said with the goal it
  // keeps back, so that the sentences read back as the same restriction
  auto said_not_before = [&](const avoidance& av) {
    if (!av.not_in || !av.window.hi) return false;
    for (const goal& g : t.goals)
      if (g.places.size() == 1 && g.places[0] == av.object && !g.at_end && !g.window.hold &&
          g.window.lo > 0 && g.window.lo == *av.window.hi && g.near < 0)
        return true;
    return false;
  };
  emitted e;
  std::vector<stl::formula> parts;
  std::vector<bool> has_next(t.goals.size(), false);
  for (auto [a, b] : t.order) has_next[a] = true;
  auto body = [&](const goal& g, int& a, int& b) {
    auto [lo, hi] = steps(g.window);
    // A deadline is for arriving; with none, the stay must end by the end of the flight. The
    // stay is a window in which the place holds: its end rounds up, so it lasts at least T.
    const int d = static_cast<int>(to_step(g.dwell, dt, false, true));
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
      auto [a, b] = steps(g.window, true);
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
    for (const auto& av : t.avoid)
      if (said_not_before(av) && g.places.size() == 1 && av.object == g.places[0] &&
          g.window.lo == *av.window.hi) {
        say += ", not before";
        break;
      }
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
    // Not yet at the later place: the negation of reaching it, whatever its role. A door is
    // kept clear (`outside`, the box grown by the tolerance) only where words avoid it ("the
    // door opens when you reach the key"): an order says nothing of the band round its faces.
    std::vector<stl::formula> not_yet;
    for (auto p : gj.places) not_yet.push_back(!stl::formula(stl::inside(obj[p].box, tolerance)));
    parts.push_back(stl::until(stl::conjunction(not_yet), f, a, b));
    e.sentences.push_back("Visit " + names(gi.places) + " before " +
                          (gj.passed ? "going through " : "") + names(gj.places) + ".");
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
      auto [a, b] = steps(av.window, true);
      parts.push_back(stl::always(stl::formula(stl::outside(obj[av.object].box, av.margin)), a, b));
      e.sentences.push_back("Keep " + secs(av.margin) + " m away from " + obj[av.object].name +
                            window_words(av.window, true) + ".");
    } else if (av.not_in) {
      auto [a, b] = steps(av.window, true);
      parts.push_back(stl::always(!stl::formula(stl::inside(obj[av.object].box, tolerance)), a, b));
      if (!said_not_before(av))
        e.sentences.push_back("Do not be in " + obj[av.object].name +
                              window_words(av.window, true) + ".");
    } else {
      auto [a, b] = steps(av.window, true);
      parts.push_back(stl::always(stl::formula(stl::outside(obj[av.object].box, tolerance)), a, b));
      e.sentences.push_back("Avoid " + obj[av.object].name + window_words(av.window, true) + ".");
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
    auto [a, b] = steps(c.window, true);
    parts.push_back(stl::always(stl::formula(stl::inside(obj[c.object].box, tolerance)), a, b));
    e.sentences.push_back("Stay in " + obj[c.object].name + window_words(c.window, true) + ".");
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
    auto [a, b] = steps(l.window, true);
    parts.push_back(stl::always(bound, a, b));
    e.sentences.push_back(std::string("Keep ") + axes[l.axis] + (l.upper ? " below " : " above ") +
                          secs(l.value) + " m" + window_words(l.window, true) + ".");
  }
  if (parts.empty()) throw emission_error("nothing to do: no goal, restriction or limit");
  e.formula = stl::conjunction(parts);
  return e;
}

}  // namespace vernacopter::translate
