#pragma once
/// \file
/// When no plan exists, the nearest task that has one: ranked relaxations of a specification,
/// each verified by a plan of the planner (planner.hpp), for a person or a model to accept.
///
///     plan::relaxation_report rr = plan::relaxations(scenario, spec, options);
///     for (const auto& r : rr.offers) std::cout << r.description << '\n';
///     // "reach door_key by 16.8 s instead of 7.7 s"; rr.offers[0].plan is its plan
///
/// Kinds, each changing one top-level conjunct of the diagnosis's conflict (diagnose.hpp)
/// by the least amount that a verified plan of the whole relaxed spec allows (when none of
/// the conflict's changes helps, the rest holds another conflict: every other conjunct is
/// tried too, and the joint change is over all of them):
///  - window_end: `F[a,b] ψ` / `φ U[a,b] ψ` with a later end b' (the smallest, by bisection:
///    a larger end is a weaker spec; the diagnosis's window fix, found on the conflict alone,
///    is a lower bound when the diagnosis is complete, and is tried first), moved together
///    with the conjuncts of the same goal and window (`F[0,b] ψ & φ U[0,b] ψ`: one deadline
///    of the command, which neither meets alone);
///  - window_start: `F[a,b] ψ` / `φ U[a,b] ψ` with a > 0 and an earlier start a';
///  - dwell: `F[a,b] G[c,d] ψ` with a shorter stay d' < d, or a top-level `G[a,b] ψ` (ψ not a
///    safety rule nor a limit) held from a later a';
///  - limit: `G[a,b] ψ`, ψ one-component predicates that are not a scene box (an altitude or
///    position limit), each face loosened by the same δ metres (bisection to
///    limit_resolution);
///  - joint_window: when no single window change works and the conflict holds several
///    windows (or the conjuncts do, when the conflict's changes alone help nothing), all
///    their ends later by the same number of steps;
///  - drop: a conjunct whose removal alone leaves a feasible rest (the diagnosis's culprits);
///    when no other offer exists, two conjuncts at once (two conflicts, each of its own).
/// A safety rule (a top-level `G` that avoids an obstacle or keeps inside a bounds object) is
/// only ever dropped, and only when no other kind gives an offer; its description then says
/// so plainly ("only by breaking a safety rule: ..."). Margins are not relaxed here.
///
/// Ranking: safety changed last; then changes before drops (one goal before two); then the
/// least change (seconds for windows and dwells, metres for limits); ties by the plan's L1
/// effort. A plan found for one bound is read for tighter ones with the robustness evaluator
/// before the next solve (detail::least).
///
/// An undecided spec (the planner's status limit: no plan found, none proven impossible) gets
/// offers too, in the undecided_share of the limit that the planner's search for a first plan
/// leaves (sharing_with_relaxations, relaxation_budget), and their text says that the task as
/// given was not decided (relax_means::undecided).
///
/// Time: one budget (relax_means::seconds, at most options::time_limit), shared with the
/// diagnosis when none is given (it then gets half). Each plan gets at most what is left; a
/// check that ends undecided counts as "no" (the offer found may then be larger than the
/// least, never unverified) and makes the report incomplete; a conjunct whose changes gave no
/// offer with a check undecided is tried again once all kinds are through, each check then
/// given all the time left. Once an offer exists, a check starts only with a tenth of the
/// budget (at most 1 s) left, and each keeps 0.25 s back for a solve's overrun, so that the
/// offers are shown within the budget. `complete` with no offer is a
/// proof that none of the kinds above exists. An incomplete diagnosis does not make the report
/// incomplete: the search then covers every conjunct (its changes, each dropped, every pair of
/// goals dropped, the safety rules dropped), and its own checks decide.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "../encode/segment.hpp"
#include "../stl/builders.hpp"
#include "../stl/measure.hpp"
#include "../stl/print_scene.hpp"
#include "../stl/robustness.hpp"
#include "../text/names.hpp"
#include "../text/number.hpp"
#include "diagnose.hpp"
#include "planner.hpp"

namespace vernacopter::plan {

enum class relaxation_kind { window_end, window_start, dwell, limit, joint_window, drop };

inline constexpr text::name_table<relaxation_kind, 6> relaxation_kind_names{
    {{relaxation_kind::window_end, "window_end"},
     {relaxation_kind::window_start, "window_start"},
     {relaxation_kind::dwell, "dwell"},
     {relaxation_kind::limit, "limit"},
     {relaxation_kind::joint_window, "joint_window"},
     {relaxation_kind::drop, "drop"}}};

constexpr std::string_view to_string(relaxation_kind k) {
  return text::name_of(relaxation_kind_names, k);
}

/// One offer: the changed spec and the plan that shows it works (status satisfied).
struct relaxation {
  relaxation_kind kind = relaxation_kind::drop;
  std::string description;  ///< in the task's terms: "reach goal by 9.8 s instead of 7 s"
  stl::formula formula;     ///< the whole relaxed specification
  std::vector<std::size_t> conjuncts;  ///< the top-level conjuncts changed (0-based)
  bool safety = false;                 ///< a safety rule was changed (dropped)
  double change = 0;                   ///< seconds (windows, dwells) or metres (limits); drops 0
  std::string unit;                    ///< "s", "m", or "" for a drop
  int window = -1;                     ///< window_end/start, dwell: the new bound, steps
  result plan;
};

struct relaxation_report {
  std::vector<relaxation> offers;  ///< ranked, best first
  /// Every search was decided: with no offers, a proof that none of the kinds exists.
  bool complete = true;
  int plans = 0;  ///< plans tried
  double seconds = 0;
  /// From the search's start to its first verified plan of the first offer (which the
  /// bisection may then make smaller); seconds is when all offers are known.
  double first_offer_seconds = std::numeric_limits<double>::quiet_NaN();
  /// The task as given was undecided, not proven impossible (relax_means::undecided).
  bool undecided = false;
  /// The offers in words, one numbered line each (or why there is none), ending in '\n'.
  std::string text;
};

/// rr's offers in words, one numbered line each (or why there is none), ending in '\n';
/// `notes[k]`, when there and not empty, is a further line under offer k (the offer in the
/// command's own words, say).
inline std::string offers_text(const relaxation_report& rr,
                               const std::vector<std::string>& notes = {}) {
  if (rr.offers.empty())
    return rr.complete ? "No relaxation of the kinds tried (a later deadline, an earlier start, "
                         "a shorter stay, a looser limit, one or two goals dropped) has a "
                         "plan.\n"
                       : "No relaxation found within the time limit.\n";
  std::string t = rr.undecided ? "The task as given was not decided within the time limit (no "
                                 "plan was found, and no proof that none exists); these nearby "
                                 "tasks can be flown:\n"
                               : "The nearest tasks that can be flown:\n";
  for (std::size_t k = 0; k < rr.offers.size(); ++k) {
    t += "  " + std::to_string(k + 1) + ". " + rr.offers[k].description + '\n';
    if (k < notes.size() && !notes[k].empty()) t += "     " + notes[k] + '\n';
  }
  return t;
}

/// What relaxations() may spend and reuse.
struct relax_means {
  double seconds = std::numeric_limits<double>::infinity();
  const diagnosis* known = nullptr;  ///< the planner's diagnosis of spec, if it has one
  /// The planner decided nothing about spec (status limit): the offers' text says so, since
  /// the task as given may have a plan that was not found in the time.
  bool undecided = false;
};

/// The share of the time limit the offers for an undecided spec get (see relaxation_budget).
inline constexpr double undecided_share = 0.5;

/// What a relaxation search may spend after `r`, the planner's answer to the spec, planned with
/// `o`: what r left of o's time limit (the planner's diagnosis spent its share of it already).
/// An undecided spec (status limit) planned with o.first_plan_by (sharing_with_relaxations) gave
/// up at it, and its offers get the rest of the limit; one planned without it (or by the
/// largest-margin search, which does not honour it) spent the whole limit, and its offers get
/// undecided_share of the limit after it.
inline double relaxation_budget(const options& o, const result& r) {
  if (r.status == status::limit && !(o.first_plan_by < o.time_limit))
    return undecided_share * o.time_limit;
  return std::max(0.0, o.time_limit - r.stats.seconds);
}

/// o with the diagnosis held to half the time limit and the search for a first plan to
/// 1 - undecided_share of it, so that the relaxations that follow (of an infeasible or an
/// undecided spec) have time left within the limit (relaxation_budget).
inline options sharing_with_relaxations(options o) {
  o.diagnosis_time_limit = std::min(o.diagnosis_time_limit, 0.5 * o.time_limit);
  o.first_plan_by = std::min(o.first_plan_by, (1 - undecided_share) * o.time_limit);
  return o;
}

/// Smallest change of a limit the bisection resolves, metres.
inline constexpr double limit_resolution = 0.01;

namespace detail {

inline std::string secs(double s) {
  return text::format_fixed(s, 1);
}
inline std::string metres(double m) {
  return text::format_fixed(m, 2);
}

/// The place ψ names: `inside(NAME)` → NAME; else ψ's text in backquotes.
inline std::string subject(const stl::formula& psi, const scenario& s) {
  const std::string t = stl::to_string(psi, s.scene());
  if (t.starts_with("inside(") && t.ends_with(")") && t.find_first_of("&|() ", 7) == t.size() - 1)
    return t.substr(7, t.size() - 8);
  return "`" + t + "`";
}

/// G[a,b] ψ that avoids an obstacle or keeps inside a bounds object (scenario roles).
inline bool is_safety(const stl::formula& c, const scenario& s) {
  const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&c.node().value);
  if (!g) return false;
  const stl::scene names = s.scene();
  // The child itself (`inside(hall)` is a conjunction of its faces), or one of its conjuncts.
  std::vector<stl::formula> parts{g->child};
  if (const auto* cj =
          std::get_if<stl::nodes::conjunction<std::vector<stl::formula>>>(&g->child.node().value))
    parts.insert(parts.end(), cj->children.begin(), cj->children.end());
  for (const auto& p : parts) {
    const std::string t = stl::to_string(p, names);
    for (const auto& o : s.objects) {
      if (o.role == role::obstacle &&
          (t == "outside(" + o.name + ")" || t == "!inside(" + o.name + ")" ||
           t == "!(inside(" + o.name + "))"))
        return true;
      if (o.role == role::bounds && t == "inside(" + o.name + ")") return true;
    }
  }
  return false;
}

/// The one-component predicates of a limit `G[a,b] ψ` (not a scene box), or empty.
inline std::vector<stl::predicate> limit_predicates(const stl::formula& c, const scenario& s) {
  stl::interval w;
  std::vector<stl::predicate> ps = box_predicates(c, w);
  if (ps.empty() || ps.size() >= 6) return {};  // six faces: a box, an `inside(object)`
  (void)s;
  return ps;
}

inline stl::predicate loosened(const stl::predicate& p, double delta) {
  return stl::predicate(p.coefficients(), p.offset() - delta * std::abs(p.coefficient(p.axis())));
}

/// The limit c with its face `face` (all faces if negative) loosened by delta.
inline stl::formula loosened(const stl::formula& c, double delta, int face) {
  const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&c.node().value);
  std::vector<stl::formula> parts{g->child};
  if (const auto* cj =
          std::get_if<stl::nodes::conjunction<std::vector<stl::formula>>>(&g->child.node().value))
    parts = cj->children;
  for (std::size_t j = 0; j < parts.size(); ++j)
    if (face < 0 || static_cast<std::size_t>(face) == j)
      parts[j] = stl::formula(loosened(std::get<stl::predicate>(parts[j].node().value), delta));
  return stl::formula(stl::always(stl::conjunction(parts), g->window.a, g->window.b));
}

inline std::string limit_words(const stl::predicate& p) {
  static constexpr const char* axes[] = {"x", "y", "z", "vx", "vy", "vz"};
  const int i = p.axis();
  // Limits are single-axis by construction; a general predicate has no axis word to give.
  if (i < 0) return "a linear limit";
  const double v = p.offset() / p.coefficient(i);
  std::string name = i == 2 ? "altitude" : axes[i];
  return name + (p.coefficient(i) > 0 ? " at least " : " at most ") + metres(v) +
         (i < 3 ? " m" : " m/s");
}

/// Runs the plans of relaxations() within its budget.
class verifier {
 public:
  verifier(const scenario& s, const options& o, double budget)
      : s_(s), o_(o), budget_(budget), t0_(std::chrono::steady_clock::now()) {}
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  double left() const { return budget_ - elapsed(); }
  /// Whether a check that only makes an offer smaller (the bisection after its first plan) is
  /// worth starting: not in the last tenth of the budget (at most 1 s), where a loaded machine
  /// lets it end undecided and past the limit.
  bool room_to_refine() const { return left() >= std::min(1.0, 0.1 * budget_); }
  /// The time the search first held a verified plan of a relaxation it offers (least() then
  /// makes it smaller): the first offer could be made there.
  void offered() {
    if (std::isnan(first_offer_at)) first_offer_at = elapsed();
  }
  double first_offer_at = std::numeric_limits<double>::quiet_NaN();
  /// A verified plan of f, or nothing (no plan, or none decided in the time).
  /// `part`: the share of the time left this plan may take at most (at least 1 s).
  /// Once an offer exists, a check starts only with room_to_refine(): the offers found are
  /// shown within the budget rather than one more found past it.
  std::optional<result> verify(const stl::formula& f, double part = 0.34) {
    // What a solve may overrun its limit by on a loaded machine (0.3 s seen at load 8) is kept
    // back, so that the search ends within the budget.
    const double l = left() - std::min(0.25, 0.05 * budget_);
    if (l <= 0.02 || (!std::isnan(first_offer_at) && !room_to_refine())) {
      complete = false;
      return std::nullopt;
    }
    options sub = o_;
    sub.diagnose = false;
    sub.first_plan_only = true;
    sub.verbosity = 0;
    sub.log = nullptr;
    sub.on_progress = nullptr;
    sub.first_plan_by = std::numeric_limits<double>::infinity();
    sub.time_limit = std::min({l, o_.time_limit, std::max(1.0, std::max(part, part_floor) * l)});
    ++plans;
    result r = plan::solve(s_, f, sub);
    if (r.status == status::satisfied) return r;
    if (r.status != status::infeasible && r.status != status::invalid_spec) {
      complete = false;
      ++undecided;
    }
    return std::nullopt;
  }
  /// Whether f holds on r's path as the planner verifies it; sets r's robustness figures to
  /// f's when it does.
  bool holds(const stl::formula& f, result& r) const {
    if (!r.has_plan()) return false;
    const double rho = stl::robustness(f, r.states);
    const double seg = o_.segment_safety
                           ? stl::robustness(encode::segment_reading(stl::to_nnf(f)), r.states)
                           : std::numeric_limits<double>::infinity();
    if (!(rho >= 0) || !(seg >= 0)) return false;
    r.robustness = rho;
    r.segment_robustness = seg;
    return true;
  }
  bool complete = true;
  int plans = 0;
  int undecided = 0;  ///< checks that ended without a plan or a proof
  /// The least share of the time left a check gets (the second pass of relaxations(): all).
  double part_floor = 0;

 private:
  const scenario& s_;
  const options& o_;
  double budget_;
  std::chrono::steady_clock::time_point t0_;
};

/// The least k in (lo, hi] whose spec has a verified plan (monotone in k: a larger k, a
/// weaker spec), with that plan; nothing if hi has none. `first`: a k to try first. A plan
/// found for k is read for smaller k too (its path may meet a tighter window: the same check
/// as the planner's, the robustness evaluator on the samples and the segments), which saves
/// the solves between.
template <class Make>
std::optional<std::pair<int, result>> least(verifier& v, int lo, int hi, Make make,
                                            std::optional<int> first = std::nullopt) {
  if (hi <= lo) return std::nullopt;
  std::optional<std::pair<int, result>> best;
  auto take = [&](int k, result r) {
    v.offered();
    int a = lo, b = k;  // make(b) holds on r's path, make(a) is not known to
    while (b - a > 1) {
      const int mid = a + (b - a) / 2;
      (v.holds(make(mid), r) ? b : a) = mid;
    }
    v.holds(make(b), r);  // r's robustness figures for make(b)
    best.emplace(b, std::move(r));
    hi = b;
  };
  if (first && *first > lo && *first <= hi) {
    if (auto r = v.verify(make(*first)))
      take(*first, std::move(*r));
    else
      lo = *first;
  }
  if (!best) {  // whether this kind helps at all: a larger share
    auto r = v.verify(make(hi), 0.5);
    if (!r) return std::nullopt;
    take(hi, std::move(*r));
  }
  while (hi - lo > 1) {
    if (!v.room_to_refine()) {  // the offer stands, maybe not the least
      v.complete = false;
      break;
    }
    const int mid = lo + (hi - lo) / 2;
    if (auto r = v.verify(make(mid)))
      take(mid, std::move(*r));
    else
      lo = mid;
  }
  return best;
}

inline stl::formula replaced(const std::vector<stl::formula>& parts, std::size_t i,
                             const std::optional<stl::formula>& with) {
  std::vector<stl::formula> out;
  for (std::size_t j = 0; j < parts.size(); ++j)
    if (j != i)
      out.push_back(parts[j]);
    else if (with)
      out.push_back(*with);
  return stl::conjunction(out);
}

inline std::optional<stl::formula> with_window_start(const stl::formula& f, int start) {
  if (const auto* e = std::get_if<stl::nodes::eventually<stl::formula>>(&f.node().value))
    return stl::formula(stl::eventually(e->child, start, e->window.b));
  if (const auto* u = std::get_if<stl::nodes::until<stl::formula, stl::formula>>(&f.node().value))
    return stl::formula(stl::until(u->left, u->right, start, u->window.b));
  if (const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&f.node().value))
    return stl::formula(stl::always(g->child, start, g->window.b));
  return std::nullopt;
}

inline std::optional<int> window_start(const stl::formula& f) {
  if (const auto* e = std::get_if<stl::nodes::eventually<stl::formula>>(&f.node().value))
    return e->window.a;
  if (const auto* u = std::get_if<stl::nodes::until<stl::formula, stl::formula>>(&f.node().value))
    return u->window.a;
  return std::nullopt;
}

/// ψ of `F[a,b] ψ` / `φ U[a,b] ψ`.
inline const stl::formula* goal_of(const stl::formula& f) {
  if (const auto* e = std::get_if<stl::nodes::eventually<stl::formula>>(&f.node().value))
    return &e->child;
  if (const auto* u = std::get_if<stl::nodes::until<stl::formula, stl::formula>>(&f.node().value))
    return &u->right;
  return nullptr;
}

/// `F[a,b] G[c,d] ψ`: the inner always, or null.
inline const stl::nodes::always<stl::formula>* inner_dwell(const stl::formula& f) {
  if (const auto* e = std::get_if<stl::nodes::eventually<stl::formula>>(&f.node().value))
    return std::get_if<stl::nodes::always<stl::formula>>(&e->child.node().value);
  return nullptr;
}

/// The conjuncts (i among them, in order) that are not safety rules and have i's goal and
/// window: `F[a,b] ψ` and `φ U[a,b] ψ`, one deadline said once, moved together.
inline std::vector<std::size_t> same_deadline(const std::vector<stl::formula>& parts, std::size_t i,
                                              const scenario& s) {
  std::vector<std::size_t> out;
  const stl::formula* goal = goal_of(parts[i]);
  for (std::size_t j = 0; j < parts.size(); ++j) {
    if (j == i) {
      out.push_back(j);
      continue;
    }
    const stl::formula* g = goal_of(parts[j]);
    if (g && goal && *g == *goal && window_end(parts[j]) == window_end(parts[i]) &&
        window_start(parts[j]) == window_start(parts[i]) && !is_safety(parts[j], s))
      out.push_back(j);
  }
  return out;
}

inline void rank(std::vector<relaxation>& offers) {
  std::stable_sort(offers.begin(), offers.end(), [](const relaxation& a, const relaxation& b) {
    if (a.safety != b.safety) return !a.safety;
    const bool da = a.kind == relaxation_kind::drop, db = b.kind == relaxation_kind::drop;
    if (da != db) return !da;
    if (a.change != b.change) return a.change < b.change;
    return a.plan.effort < b.plan.effort;
  });
}

}  // namespace detail

/// The ranked, verified relaxations of `spec` in `s` (see the file comment). `spec` should
/// have no plan; if it has one, the offers are whatever its conjuncts allow.
inline relaxation_report relaxations(const scenario& s, const stl::formula& spec,
                                     const options& o = {}, const relax_means& m = {}) {
  relaxation_report rep;
  const double budget = std::min(m.seconds, o.time_limit);
  detail::verifier v(s, o, budget);
  const std::vector<stl::formula> parts = conjuncts_of(spec);
  const std::size_t n = parts.size();
  const int N = s.steps();
  const double dt = s.dt;

  diagnosis d;
  if (m.known) {
    d = *m.known;
  } else {
    d = detail::diagnose_within(s, spec, o, 0.5 * budget);
  }
  // An incomplete diagnosis names a conflict that may not be minimal and culprits that may be
  // missing: the search below then covers every conjunct (its changes, each one dropped, every
  // pair dropped, the safety rules dropped), so that its own checks decide `complete`.
  std::vector<std::size_t> members = d.conflict;
  if (members.empty())
    for (std::size_t i = 0; i < n; ++i) members.push_back(i);

  auto found = [&](relaxation r) {
    if (rep.offers.empty())
      rep.first_offer_seconds = std::isnan(v.first_offer_at) ? v.elapsed() : v.first_offer_at;
    rep.offers.push_back(std::move(r));
  };
  auto hint_for = [&](std::size_t i) -> std::optional<int> {
    for (const auto& f : d.window_fixes)
      if (f.conjunct == i) return f.end;
    return std::nullopt;
  };
  auto conj_label = [&](const std::vector<std::size_t>& is) {
    return is.size() == 1 ? " (conjunct " + std::to_string(is[0] + 1) + ")"
                          : " (conjuncts " + detail::list_indices(is) + ")";
  };

  // Window ends first, the diagnosis's fixes before the rest: the likeliest first offer.
  std::vector<std::size_t> order = members;
  std::stable_partition(order.begin(), order.end(),
                        [&](std::size_t i) { return hint_for(i).has_value(); });
  bool window_offer = false;
  bool second_pass = false;
  std::vector<bool> ended(n, false);  // window ends searched (with their group)
  auto try_changes = [&](std::size_t i) {
    const stl::formula& c = parts[i];
    if (detail::is_safety(c, s)) return;
    // A later deadline, for c and the conjuncts that share its goal and deadline (one phrase
    // of the command: `F[0,b] ψ & φ U[0,b] ψ`), which no end of c's alone would pass.
    if (const auto end = detail::window_end(c); end && !ended[i]) {
      const std::vector<std::size_t> group = detail::same_deadline(parts, i, s);
      int reach = N;
      for (std::size_t j : group) reach = std::min(reach, N - (stl::horizon(parts[j]) - *end));
      auto make = [&](int b) {
        std::vector<stl::formula> out = parts;
        for (std::size_t j : group) out[j] = *detail::with_window_end(parts[j], b);
        return stl::conjunction(out);
      };
      for (std::size_t j : group) ended[j] = true;
      std::optional<int> hint = second_pass ? std::nullopt : hint_for(i);
      int lo = *end;
      // Below a complete diagnosis's fix the conflict alone fails, so the whole spec does
      // (the fix was found with the conflict's other windows as given: not a bound when one
      // of them moves with c).
      const bool alone = std::none_of(group.begin(), group.end(), [&](std::size_t j) {
        return j != i && std::find(d.conflict.begin(), d.conflict.end(), j) != d.conflict.end();
      });
      if (hint && d.complete && alone && *hint - 1 > lo) lo = *hint - 1;
      if (auto r = detail::least(v, lo, reach, make, hint)) {
        relaxation x;
        x.kind = relaxation_kind::window_end;
        x.description = "reach " + detail::subject(*detail::goal_of(c), s) + " by " +
                        detail::secs(r->first * dt) + " s instead of " + detail::secs(*end * dt) +
                        " s" + conj_label(group);
        x.formula = make(r->first);
        x.conjuncts = group;
        x.change = (r->first - *end) * dt;
        x.unit = "s";
        x.window = r->first;
        x.plan = std::move(r->second);
        found(std::move(x));
        window_offer = true;
      }
    }
    // An earlier start.
    if (const auto start = detail::window_start(c); start && *start > 0) {
      // The largest a' < a that works: least over k = a - a'.
      auto make = [&](int k) {
        return detail::replaced(parts, i, detail::with_window_start(c, *start - k));
      };
      if (auto r = detail::least(v, 0, *start, make)) {
        relaxation x;
        x.kind = relaxation_kind::window_start;
        const int a = *start - r->first;
        x.description = "reach " + detail::subject(*detail::goal_of(c), s) + " from " +
                        detail::secs(a * dt) + " s on instead of " + detail::secs(*start * dt) +
                        " s" + conj_label({i});
        x.formula = make(r->first);
        x.conjuncts = {i};
        x.change = r->first * dt;
        x.unit = "s";
        x.window = a;
        x.plan = std::move(r->second);
        found(std::move(x));
        window_offer = true;
      }
    }
    // A shorter stay inside an eventually.
    if (const auto* g = detail::inner_dwell(c)) {
      const auto* e = std::get_if<stl::nodes::eventually<stl::formula>>(&c.node().value);
      const int c0 = g->window.a, d0 = g->window.b;
      auto make = [&](int k) {  // k steps shorter
        return detail::replaced(
            parts, i,
            stl::formula(stl::eventually(stl::formula(stl::always(g->child, c0, d0 - k)),
                                         e->window.a, e->window.b)));
      };
      if (auto r = detail::least(v, 0, d0 - c0, make)) {
        relaxation x;
        x.kind = relaxation_kind::dwell;
        x.description = "stay in " + detail::subject(g->child, s) + " " +
                        detail::secs((d0 - c0 - r->first) * dt) + " s instead of " +
                        detail::secs((d0 - c0) * dt) + " s" + conj_label({i});
        x.formula = make(r->first);
        x.conjuncts = {i};
        x.change = r->first * dt;
        x.unit = "s";
        x.window = d0 - r->first;
        x.plan = std::move(r->second);
        found(std::move(x));
      } else {
        // Neither alone: a later deadline with the stay cut to what the flight has left.
        const int b0 = e->window.b;
        auto make = [&](int k) {
          const int d = std::max(c0, std::min(d0, N - (b0 + k)));
          return detail::replaced(
              parts, i,
              stl::formula(stl::eventually(stl::formula(stl::always(g->child, c0, d)), e->window.a,
                                           b0 + k)));
        };
        if (auto r = detail::least(v, 0, N - b0 - c0, make)) {
          const int b = b0 + r->first, d = std::max(c0, std::min(d0, N - b));
          relaxation x;
          x.kind = relaxation_kind::dwell;
          x.description = "reach " + detail::subject(g->child, s) + " by " + detail::secs(b * dt) +
                          " s instead of " + detail::secs(b0 * dt) + " s and stay " +
                          detail::secs((d - c0) * dt) + " s instead of " +
                          detail::secs((d0 - c0) * dt) + " s" + conj_label({i});
          x.formula = make(r->first);
          x.conjuncts = {i};
          x.change = (b - b0 + d0 - d) * dt;
          x.unit = "s";
          x.window = d;
          x.plan = std::move(r->second);
          found(std::move(x));
        }
      }
    }
    // A limit loosened, or a top-level stay held from later.
    if (const auto* g = std::get_if<stl::nodes::always<stl::formula>>(&c.node().value)) {
      const std::vector<stl::predicate> ps = detail::limit_predicates(c, s);
      if (!ps.empty()) {
        const auto& ws = s.workspace;
        const double span = std::max(
            {ws.xmax - ws.xmin, ws.ymax - ws.ymin, ws.zmax - ws.zmin, 2 * s.max_speed, 1.0});
        const int steps = static_cast<int>(std::ceil(span / limit_resolution));
        // Each face alone (a band's upper face, say); all of them together if none alone helps.
        const int faces = static_cast<int>(ps.size());
        auto try_face = [&](int face) {
          auto make = [&](int k) {
            return detail::replaced(parts, i, detail::loosened(c, k * limit_resolution, face));
          };
          auto r = detail::least(v, 0, steps, make);
          if (!r) return false;
          relaxation x;
          x.kind = relaxation_kind::limit;
          const double delta = r->first * limit_resolution;
          std::string was, now;
          for (int j = 0; j < faces; ++j) {
            if (face >= 0 && face != j) continue;
            const auto& p = ps[static_cast<std::size_t>(j)];
            was += (was.empty() ? "" : " and ") + detail::limit_words(p);
            now += (now.empty() ? "" : " and ") + detail::limit_words(detail::loosened(p, delta));
          }
          x.description = now + " instead of " + was + " (looser by " + detail::metres(delta) +
                          " m)" + conj_label({i});
          x.formula = make(r->first);
          x.conjuncts = {i};
          x.change = delta;
          x.unit = "m";
          x.plan = std::move(r->second);
          found(std::move(x));
          return true;
        };
        bool any = false;
        if (faces > 1)
          for (int face = 0; face < faces; ++face) any = try_face(face) || any;
        if (!any) try_face(-1);
      } else if (g->window.b > g->window.a) {
        const int a0 = g->window.a, b0 = g->window.b;
        auto make = [&](int k) {
          return detail::replaced(parts, i, detail::with_window_start(c, a0 + k));
        };
        if (auto r = detail::least(v, 0, b0 - a0, make)) {
          relaxation x;
          x.kind = relaxation_kind::dwell;
          x.description = "keep " + detail::subject(g->child, s) + " from " +
                          detail::secs((a0 + r->first) * dt) + " s instead of " +
                          detail::secs(a0 * dt) + " s (to " + detail::secs(b0 * dt) +
                          " s: " + detail::secs((b0 - a0 - r->first) * dt) + " s instead of " +
                          detail::secs((b0 - a0) * dt) + " s)" + conj_label({i});
          x.formula = make(r->first);
          x.conjuncts = {i};
          x.change = r->first * dt;
          x.unit = "s";
          x.window = a0 + r->first;
          x.plan = std::move(r->second);
          found(std::move(x));
        }
      }
    }
  };
  // The conjuncts whose changes gave no offer with a check undecided in its share of the time
  // (the first plan of a late deadline is slow on a loaded machine): tried again at the end.
  std::vector<std::size_t> retry;
  auto try_once = [&](std::size_t i) {
    const std::size_t offers = rep.offers.size();
    const int undecided = v.undecided;
    try_changes(i);
    if (rep.offers.size() == offers && v.undecided > undecided) retry.push_back(i);
  };
  for (std::size_t i : order) try_once(i);
  // No change of the conflict's members helps. A conflict proven infeasible stays so whatever
  // the other conjuncts, but the spec may hold another one (`F[0,b] ψ` alone may be one and
  // `φ U[0,b] ψ` another; the diagnosis names one): the joint change below is then over every
  // window. An incomplete diagnosis or an undecided spec may name a set that was not shown to
  // conflict at all: every other conjunct's own change is tried first.
  const bool widened = rep.offers.empty() && members.size() < n;
  if (widened && (!d.complete || m.undecided))
    for (std::size_t i = 0; i < n; ++i)
      if (std::find(members.begin(), members.end(), i) == members.end()) try_once(i);

  // Several deadlines at once, when no single window change works.
  std::vector<std::size_t> windowed;
  for (std::size_t i = 0; i < n; ++i)
    if ((widened || std::find(members.begin(), members.end(), i) != members.end()) &&
        detail::window_end(parts[i]) && !detail::is_safety(parts[i], s))
      windowed.push_back(i);
  if (!window_offer && windowed.size() >= 2) {
    int most = 0;
    for (std::size_t i : windowed) {
      const int end = *detail::window_end(parts[i]);
      most = std::max(most, N - (stl::horizon(parts[i]) - end) - end);
    }
    auto make = [&](int k) {
      std::vector<stl::formula> out = parts;
      for (std::size_t i : windowed) {
        const int end = *detail::window_end(parts[i]);
        const int reach = N - (stl::horizon(parts[i]) - end);
        out[i] = *detail::with_window_end(parts[i], std::min(reach, end + k));
      }
      return stl::conjunction(out);
    };
    if (auto r = detail::least(v, 0, most, make)) {
      relaxation x;
      x.kind = relaxation_kind::joint_window;
      std::string what;
      std::vector<std::string> said;
      for (std::size_t i : windowed) {
        const int end = *detail::window_end(parts[i]);
        const int b = std::min(N - (stl::horizon(parts[i]) - end), end + r->first);
        const std::string one = detail::subject(*detail::goal_of(parts[i]), s) + " by " +
                                detail::secs(b * dt) + " s instead of " + detail::secs(end * dt) +
                                " s";
        if (std::find(said.begin(), said.end(), one) != said.end()) continue;  // one phrase
        said.push_back(one);
        what += (what.empty() ? "" : ", and ") + one;
      }
      x.description = "reach " + what + " (conjuncts " + detail::list_indices(windowed) + ")";
      x.formula = make(r->first);
      x.conjuncts = windowed;
      x.change = r->first * dt;
      x.unit = "s";
      x.plan = std::move(r->second);
      found(std::move(x));
    }
  }

  // Drops: goals first; a safety rule only when nothing else helps.
  auto text_of = [&](std::size_t i) {
    return d.conjuncts.size() > i ? d.conjuncts[i] : stl::to_string(parts[i], s.scene());
  };
  auto drop = [&](std::size_t i, bool safety) {
    const stl::formula f = detail::replaced(parts, i, std::nullopt);
    auto r = v.verify(f);
    if (!r) return;
    relaxation x;
    x.kind = relaxation_kind::drop;
    x.safety = safety;
    const std::string text = text_of(i);
    x.description = (safety ? "only by breaking a safety rule: fly without `" : "drop `") + text +
                    "`" + conj_label({i});
    x.formula = f;
    x.conjuncts = {i};
    x.plan = std::move(*r);
    found(std::move(x));
  };
  std::vector<std::size_t> culprits = d.culprits;
  if (!d.complete) {  // each conjunct, the conflict's members first
    culprits = members;
    for (std::size_t i = 0; i < n; ++i)
      if (std::find(culprits.begin(), culprits.end(), i) == culprits.end()) culprits.push_back(i);
  }
  if (n == 1) culprits.clear();  // dropping the only conjunct is no task
  for (std::size_t i : culprits)
    if (!detail::is_safety(parts[i], s)) drop(i, false);
  // Two conflicts (each needs its own change): two goals dropped, a conflict's member first.
  if (rep.offers.empty() && n > 2) {
    std::vector<std::size_t> goals;
    for (std::size_t i : members)
      if (!detail::is_safety(parts[i], s)) goals.push_back(i);
    for (std::size_t i = 0; i < n; ++i)
      if (!detail::is_safety(parts[i], s) &&
          std::find(goals.begin(), goals.end(), i) == goals.end())
        goals.push_back(i);
    int tries = 0;
    constexpr int most_pairs = 24;
    // Not every pair tried: no proof that none helps.
    if (goals.size() * (goals.size() - 1) / 2 > static_cast<std::size_t>(most_pairs))
      rep.complete = false;
    for (std::size_t a = 0; a < goals.size() && rep.offers.empty(); ++a)
      for (std::size_t b = a + 1; b < goals.size() && rep.offers.empty() && tries < most_pairs;
           ++b) {
        ++tries;
        const std::size_t i = std::min(goals[a], goals[b]), j = std::max(goals[a], goals[b]);
        std::vector<stl::formula> rest;
        for (std::size_t k = 0; k < n; ++k)
          if (k != i && k != j) rest.push_back(parts[k]);
        const stl::formula f = stl::conjunction(rest);
        auto r = v.verify(f);
        if (!r) continue;
        relaxation x;
        x.kind = relaxation_kind::drop;
        x.description = "drop `" + text_of(i) + "` and `" + text_of(j) + "` (conjuncts " +
                        std::to_string(i + 1) + " and " + std::to_string(j + 1) + ")";
        x.formula = f;
        x.conjuncts = {i, j};
        x.change = 1;  // after any single goal dropped
        x.plan = std::move(*r);
        found(std::move(x));
      }
  }
  if (rep.offers.empty()) {
    std::vector<std::size_t> safety;
    for (std::size_t i : culprits)
      if (detail::is_safety(parts[i], s)) safety.push_back(i);
    // Several: with all of them dropped and still no plan, none dropped alone helps (one
    // check for what would take one each).
    bool any = safety.size() == 1;
    if (safety.size() > 1) {
      std::vector<stl::formula> rest;
      for (std::size_t k = 0; k < n; ++k)
        if (std::find(safety.begin(), safety.end(), k) == safety.end()) rest.push_back(parts[k]);
      any = rest.empty() || v.verify(stl::conjunction(rest)).has_value();
    }
    if (any)
      for (std::size_t i : safety) drop(i, true);
  }

  // Second pass: the changes cut short above, each check now given all the time left (a drop
  // found meanwhile is ranked after any change found here).
  if (!retry.empty()) {
    second_pass = true;
    v.part_floor = 1.0;
    std::fill(ended.begin(), ended.end(), false);
    for (std::size_t i : retry) try_changes(i);
  }

  detail::rank(rep.offers);
  rep.complete = rep.complete && v.complete;
  rep.plans = v.plans;
  rep.seconds = v.elapsed();
  rep.undecided = m.undecided;
  rep.text = offers_text(rep);
  return rep;
}

}  // namespace vernacopter::plan
