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
///  1. the first plan at margin 0, as a point of the MILP (planner.hpp, margin_zero_point); none:
///     plan::solve's answer at margin 0 (diagnosed) is the answer;
///  2. bisection with that plan's choices fixed (plan_with_choices: a QP each): the largest
///     margin those choices allow, to the tolerance — quick, and a lower bound;
///  3. bisection above it with first plans of the spec at the margin (other choices), each in a
///     share of the time left: infeasible lowers `hi` (a proof), a plan raises `lo`, a probe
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
  // 1. The margin-0 plan's point.
  solver_stats stats;
  const normal_form nf(spec);
  const auto point = detail::margin_zero_point(s, nf, o, 0.5 * w.remaining(), stats);
  std::optional<detail::candidate> cand;
  if (point) {
    options o0 = o;
    o0.margin = target ? o.margin : 0;  // the margin asked, with those choices, first
    cand = detail::plan_with_choices(s, nf, o0, *point, w, stats);
    if (!cand && target) {
      o0.margin = 0;
      cand = detail::plan_with_choices(s, nf, o0, *point, w, stats);
    } else if (cand && target) {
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
  int probes = 0;
  // 2. The margin-0 plan's choices, by bisection over QPs.
  double choice_hi = hi;
  while (choice_hi - lo > tol && w.remaining() > 0.02) {
    const double mid = 0.5 * (lo + choice_hi);
    options om = o;
    om.margin = mid;
    ++probes;
    if (auto c = detail::plan_with_choices(s, nf, om, *point, w, stats)) {
      lo = std::min(c->checked(), hi);
      cand = std::move(c);
    } else {
      choice_hi = mid;
    }
  }
  if (o.verbosity > 0)
    log << "margin: " << lo << " with the margin-0 plan's choices (" << probes << " QPs), "
        << w.elapsed() << " s\n";
  detail::verify(std::move(*cand), best);
  best.stats = stats;
  // 3. Other choices, by first plans of the spec at the margin: the one asked first.
  std::string undecided;
  options probe = o;
  probe.largest_margin = probe.margin_fallback = probe.margin_from_zero = false;
  probe.diagnose = false;
  probe.first_plan_only = true;
  probe.verbosity = 0;
  probe.on_progress = nullptr;
  bool first_probe = target && !hi_proved;
  while ((first_probe || hi - lo > tol) && w.remaining() > 0.05) {
    const double mid = first_probe ? hi : 0.5 * (lo + hi);
    const int steps = std::max(1, static_cast<int>(std::ceil(std::log2((hi - lo) / tol))));
    probe.margin = mid;
    probe.time_limit = first_probe ? 0.5 * w.remaining() : w.remaining() / steps;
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
      if (first_probe) {  // the margin asked, planned: no search, no message
        best.margin = best.margin_asked = o.margin;
        if (!o.first_plan_only && w.remaining() > 0.05) {
          options f = o;
          f.margin_fallback = false;
          f.time_limit = w.remaining();
          if (result g = solve(s, spec, f); g.status == status::satisfied) best = std::move(g);
        }
        best.stats.seconds = w.elapsed();
        return best;
      }
    } else if (r.status == status::infeasible) {
      asked_proved = asked_proved || first_probe;
      hi = mid;
      why = "no plan keeps it (proved infeasible)";
      hi_proved = true;
    } else if (first_probe) {
      why = "no plan found there within half the time left";
      hi_proved = false;
      // then the margins between, by bisection
    } else {
      undecided = "; between " + detail::margin_text(mid) + " and " + detail::margin_text(hi) +
                  " not decided within the time limit";
      break;
    }
    first_probe = false;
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
