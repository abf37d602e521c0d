#pragma once
/// \file
/// The largest margin a scene allows a specification, found with first plans (the planner's
/// fast routes), not one slow MILP that maximises the robustness.
///
/// Feasibility is monotone in the margin (a plan keeping m keeps every smaller one), so the
/// search keeps `lo`, a margin a verified plan keeps (raised to that plan's own robustness, often
/// more than it was asked), and `hi`, a margin no plan keeps: at the start the margin the caller
/// proved infeasible, or the interval bound of ρ(φ, 0) over the plan's column bounds
/// (encode/bounds.hpp: the workspace and the speed limit); then each probe proved infeasible.
///  0. a margin asked (not the largest): planned by the spec's own routes at that margin (legs,
///     deadlines, lazy rounds: as quick at M as at 0), its first plan within
///     tuning::margin_share of the time and improved in the same search unless only a first
///     plan was asked. That plan is the answer; infeasible proves `hi`; out of time leaves it
///     undecided, and step 3 does not probe it again;
///  1. the first plan at margin 0, as a point of the MILP (planner.hpp, margin_zero_point); none:
///     plan::solve's answer at margin 0 (diagnosed) is the answer;
///  2. bisection with that plan's choices fixed (plan_with_choices: a QP each): the largest
///     margin those choices allow, to the tolerance — quick, and a lower bound;
///  3. `hi` lowered to the smallest margin the visit-order proof refutes without a solver
///     (visit_order.hpp: the samples' reach; a bisection of tens of ms per step), then
///     bisection above `lo` with first plans of the spec at the margin (other choices), each in
///     a share of the time left (a first plan only: at most five times the margin-0 plan's
///     time, 1 s at least): infeasible lowers `hi` (a proof), a plan raises `lo`, a probe
///     that runs out of time ends the search, and the result says the margins between were not
///     decided;
///  4. unless only a first plan was asked, the plan at `lo` improved in the time left.
/// The search stops when hi − lo ≤ options::margin_tolerance or the time is up.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>

#include "../encode/bounds.hpp"
#include "../stl/nnf.hpp"
#include "../text/number.hpp"
#include "planner.hpp"

namespace vernacopter::plan {

namespace detail {

/// The interval bound of ρ(spec, 0): no plan has a larger robustness (+inf if unbounded).
inline double robustness_upper_bound(const scenario& s, const stl::formula& spec,
                                     const options& o) {
  options b = o;
  b.margin = b.cushion = 0;
  b.bound_margin = 0;
  b.robustness_weight = 0;
  try {
    const problem p = build_problem(s, spec, b);
    const encode::robustness_bounds rb =
        encode::bound_robustness(stl::to_nnf(spec), p.model, p.vars);
    double hi = rb.hi.empty() ? std::numeric_limits<double>::infinity() : rb.hi.front();
    if (std::isfinite(rb.predicate_cap)) hi = std::min(hi, rb.predicate_cap);
    return hi;
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
}

inline std::string margin_text(double m) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g m", m);
  return buf;
}

}  // namespace detail

inline result largest_margin(const scenario& s, const stl::formula& spec, const options& o,
                             double seconds, double hi, bool hi_proved) {
  const detail::stopwatch w{seconds};
  std::ostream& log = o.log ? *o.log : std::clog;
  // The margin asked (o.margin) is planned if it can be; only otherwise the largest one below.
  const bool target = !o.largest_margin && o.margin > 0;
  if (target && o.margin < hi) {
    hi = o.margin;  // not known to be infeasible: the first probe below tries it
    hi_proved = false;
  }
  // Why no plan keeps hi, as the result will say.
  std::string why = hi_proved ? "no plan keeps it (proved infeasible)" : "not decided";
  if (!std::isfinite(hi)) {
    hi = detail::robustness_upper_bound(s, spec, o);
    why = "the interval bound of the robustness over the workspace and the speed limit";
    hi_proved = true;
  }
  if (!std::isfinite(hi)) {
    hi = 1e3;  // no finite predicate: any margin; the search stops here
    why = "the search's cap";
  }
  const double tol = std::max(1e-6, o.margin_tolerance);
  bool asked_proved = target && hi_proved && hi >= o.margin;  // no plan keeps the margin asked
  const double asked = o.largest_margin ? std::numeric_limits<double>::infinity() : o.margin;
  result best;
  best.dt = s.dt;
  best.steps = s.steps();
  solver_stats stats;
  int probes = 0;
  // 0. The margin asked, by the routes at that margin. Before, the margin-0 plan came first and
  // its choices were bisected by QPs when they left no room for M (depot/door: the QPs took
  // three times the margin-0 plan, and this plan came after them).
  if (target && !hi_proved) {
    options d = o;
    d.largest_margin = d.margin_fallback = d.margin_from_zero = false;
    d.diagnose = false;
    d.time_limit = w.remaining();
    d.first_plan_by = o.tuning.margin_share * w.remaining();
    result r = solve(s, spec, d);
    ++probes;
    if (o.verbosity > 0)
      log << "margin " << o.margin << " by the routes at it: " << to_string(r.status) << ", "
          << r.stats.seconds << " s\n";
    if (r.status == status::satisfied && r.robustness >= o.margin) {
      r.margin = r.margin_asked = o.margin;  // the margin asked, planned: no search, no message
      r.stats.seconds = w.elapsed();
      return r;
    }
    stats.nodes += r.stats.nodes;
    stats.lazy_rounds += r.stats.lazy_rounds;
    stats.lp_iterations += r.stats.lp_iterations;
    if (r.status == status::infeasible) {
      asked_proved = hi_proved = true;
      why = "no plan keeps it (proved infeasible)";
    } else {
      why = "no plan found there within " + text::format_fixed(d.first_plan_by, 1) + " s";
    }
  }
  // 1. The margin-0 plan's point.
  const normal_form nf(spec);
  const double zero_from = w.elapsed();
  const auto point = detail::margin_zero_point(s, nf, o, 0.5 * w.remaining(), stats);
  const double zero_seconds = w.elapsed() - zero_from;
  std::optional<detail::candidate> cand;
  if (point) {
    options o0 = o;
    // The margin asked, with those choices, first (unless proved out of reach).
    o0.margin = target && !asked_proved ? o.margin : 0;
    cand = detail::plan_with_choices(s, nf, o0, *point, w, stats);
    if (!cand && o0.margin > 0) {
      o0.margin = 0;
      cand = detail::plan_with_choices(s, nf, o0, *point, w, stats);
    } else if (cand && o0.margin > 0) {
      // The margin asked, from the margin-0 plan's choices: a first plan, or the seed of
      // the search at that margin.
      if (o.first_plan_only) {
        stats.first_plan_seconds = stats.last_improvement_seconds = w.elapsed();
        detail::verify(std::move(*cand), best);
        best.stats = stats;
        best.margin = best.margin_asked = o.margin;
        best.stats.seconds = w.elapsed();
        return best;
      }
      options f = o;
      f.margin_fallback = false;
      f.time_limit = std::max(0.01, w.remaining());
      return solve(s, spec, f);
    }
  }
  if (!cand) {
    options o0 = o;
    o0.largest_margin = o0.margin_fallback = false;
    o0.margin = 0;
    o0.time_limit = std::max(0.01, w.remaining());
    result r = solve(s, spec, o0);
    r.margin_asked = asked;
    if (r.status == status::satisfied)
      r.message = "planned at margin 0: no plan with a margin found in time";
    r.stats.seconds = w.elapsed();
    return r;
  }
  stats.first_plan_seconds = w.elapsed();
  double lo = std::min(cand->checked(), hi);
  // 2. The margin-0 plan's choices, by bisection over QPs.
  double choice_hi = hi;
  int qps = 0;
  while (choice_hi - lo > tol && w.remaining() > 0.02) {
    const double mid = 0.5 * (lo + choice_hi);
    options om = o;
    om.margin = mid;
    ++probes, ++qps;
    if (auto c = detail::plan_with_choices(s, nf, om, *point, w, stats)) {
      lo = std::min(c->checked(), hi);
      cand = std::move(c);
    } else {
      choice_hi = mid;
    }
  }
  if (o.verbosity > 0)
    log << "margin: " << lo << " with the margin-0 plan's choices (" << qps << " QPs), "
        << w.elapsed() << " s\n";
  detail::verify(std::move(*cand), best);
  best.stats = stats;
  // 3. Other choices, by first plans of the spec at the margins between (the one asked was
  // step 0's).
  // The geometry's bound first (visit_order.hpp, per sample: no solver, tens of ms): the
  // smallest margin it refutes, by bisection, so that no probe is spent above it (the
  // treasure hunt's GPT-4o spec at 0.125 m: refuted from 0.1 m; probes above it ran out of time).
  if (o.fixed_past.size() == 0 && o.segment_safety) {
    options g = o;
    double refuted = hi, open = lo;
    while (refuted - open > tol && w.remaining() > 0.05) {
      g.margin = 0.5 * (open + refuted);
      (visit_order_conflict(s, nf.conjuncts, g) ? refuted : open) = g.margin;
    }
    if (refuted < hi) {
      hi = refuted;
      hi_proved = true;
      why = "no plan keeps it (proved without a solver: the samples' reach, visit_order.hpp)";
    }
    if (o.verbosity > 0)
      log << "margin: not " << hi << " by the geometry, " << w.elapsed() << " s\n";
  }
  std::string undecided;
  options probe = o;
  probe.largest_margin = probe.margin_fallback = probe.margin_from_zero = false;
  probe.diagnose = false;
  probe.first_plan_only = true;
  probe.verbosity = 0;
  probe.on_progress = nullptr;
  while (hi - lo > tol && w.remaining() > 0.05) {
    const double mid = 0.5 * (lo + hi);
    const int steps = std::max(1, static_cast<int>(std::ceil(std::log2((hi - lo) / tol))));
    probe.margin = mid;
    probe.time_limit = w.remaining() / steps;
    // A first plan only: a probe gets at most five times the margin-0 plan's time (1 s at
    // least); a margin that takes longer is left undecided rather than the limit spent on it.
    if (o.first_plan_only)
      probe.time_limit = std::min(probe.time_limit, std::max(1.0, 5 * zero_seconds));
    result r = solve(s, spec, probe);
    ++probes;
    best.stats.nodes += r.stats.nodes;
    best.stats.lazy_rounds += r.stats.lazy_rounds;
    if (o.verbosity > 0)
      log << "margin " << mid << ": " << to_string(r.status) << ", " << r.stats.seconds << " s\n";
    if (r.status == status::satisfied && r.robustness >= mid) {
      lo = std::min(r.robustness, hi);
      r.stats.nodes = best.stats.nodes;
      r.stats.lazy_rounds = best.stats.lazy_rounds;
      best = std::move(r);
    } else if (r.status == status::infeasible) {
      hi = mid;
      why = "no plan keeps it (proved infeasible)";
      hi_proved = true;
    } else {
      undecided = "; between " + detail::margin_text(mid) + " and " + detail::margin_text(hi) +
                  " not decided within the time limit";
      break;
    }
  }
  // 4. The plan at lo, improved with the time left unless only a first plan was asked.
  if (!o.first_plan_only && w.remaining() > 0.05) {
    options f = o;
    f.largest_margin = f.margin_fallback = false;
    f.margin = lo;
    f.time_limit = w.remaining();
    result r = solve(s, spec, f);
    if (r.status == status::satisfied && r.robustness >= lo) best = std::move(r);
  }
  best.margin = lo;
  best.margin_asked = asked;
  best.margin_bound = hi;
  best.margin_bound_proved = hi_proved;
  best.margin_probes = probes;
  const std::string largest = hi_proved && hi - lo <= tol + 1e-12
                                  ? "the largest margin the scene allows: "
                                  : "the largest margin found: ";
  const std::string head =
      o.largest_margin
          ? largest
          : (asked_proved ? "no plan keeps the margin " + detail::margin_text(o.margin)
                          : "no plan at the margin " + detail::margin_text(o.margin) + " found") +
                "; planned at " + largest;
  best.message = head + detail::margin_text(lo) + " (the plan's robustness " +
                 detail::margin_text(best.robustness) + "); not " + detail::margin_text(hi) + ": " +
                 why + undecided + " (" + std::to_string(probes) + " probes, tolerance " +
                 detail::margin_text(tol) + ")";
  best.stats.seconds = w.elapsed();
  return best;
}

}  // namespace vernacopter::plan
