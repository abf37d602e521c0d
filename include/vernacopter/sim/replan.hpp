#pragma once
/// \file
/// Replanning in the air: a plan flown as simulate.hpp flies it, with the spec monitored on the
/// flown samples and the rest of the plan re-solved (plan/replan.hpp) when the flight strays.
///
///     sim::replan_options ro;
///     ro.margin = 0.06;                                    // what the replans keep
///     sim::flight f = sim::simulate_replanning(scenario, plan, spec, sim_options, ro);
///     for (const auto& e : f.replans) ...                  // where, when, why, how long
///
/// At each plan sample k the flight passes (0 < k < N), the flown state there (position and
/// velocity, interpolated between physics steps) is pushed into an stl::monitor; its robust
/// satisfaction interval is kept per sample (flight::monitor). Nothing is done once the
/// interval decides the spec (lower bound ≥ the threshold: satisfied whatever follows; upper
/// bound < 0: violated whatever follows). Otherwise the flight replans when
/// - the predicted robustness, ρ(spec) over the flown samples 0..k followed by the plan's
///   k+1..N (a value inside the monitor's interval: the future the plan promises), falls below
///   the threshold (replan_options::threshold; by default half the current plan's own
///   robustness: the plan has lost half its margin), unless the flown past alone caps the
///   robustness at the prediction (the interval's upper bound within 1 mm of it: no new
///   future can do better), or
/// - the tracking error at k (‖flown − planned position‖∞) exceeds the margin the current
///   plan's future keeps (its robustness, or the larger future margin of the replan it came
///   from: beyond it, a box face the plan keeps that far from is crossed) — also when the past
///   caps the prediction: a future further from the faces is then still worth having.
/// The replan (plan::replan: the flown past fixed, the previous plan's choices first, the
/// future at the margin asked where the past caps the whole formula's) is timed in wall clock.
/// The simulated flight waits for it (the physics does not advance while the planner runs; its
/// search is given replan_options::search_seconds, at most three quarters of the deadline),
/// and the answer is taken only if it came
/// within the deadline (by default the plan's sample period in flight time, dt / time_scale:
/// the new plan is needed before the next sample), is verified (ρ ≥ 0), and predicts a
/// robustness at least the old plan's prediction — or one within 1 mm of it (the cushions
/// under the past's cap) with a future that keeps a larger margin than the current one;
/// otherwise the old plan is kept, and a late answer is counted (replan_event::late).

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../plan/replan.hpp"
#include "../text/number.hpp"
#include "simulate.hpp"

namespace vernacopter::sim {

/// CPU seconds of the calling thread (the replans' own work, apart from the waits for a core
/// that wall clock counts on a loaded machine); NaN where the clock is missing.
inline double thread_cpu_seconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
    return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct replan_options {
  /// The margin the replans ask (plan::options::margin; the past may cap it: plan/replan.hpp).
  double margin = 0;
  /// Replan when the predicted robustness falls below this (m); NaN: half the current plan's
  /// robustness.
  double threshold = std::numeric_limits<double>::quiet_NaN();
  /// Wall-clock seconds a replan may take; NaN: dt / time_scale.
  double deadline = std::numeric_limits<double>::quiet_NaN();
  /// Wall-clock seconds the replan's search may take (capped at ¾ of the deadline). A replan
  /// is needed at once: the previous plan's choices answer within tens of milliseconds on an
  /// unloaded core, and the planner itself (route 2 of plan/replan.hpp), when those fail,
  /// rarely finds a plan from a gust-pushed state in the time a sample leaves (treasure hunt:
  /// none of 221 taken within 0.525 s, benchmarks/HISTORY.md; 10 seeds at the strong level
  /// flew the same with 0.2 s). 0.2 s leaves 50 ms of the 250 ms a replan may take (issue 29)
  /// for the model build and the verification.
  double search_seconds = 0.2;
  /// The planner's options for the replans (margin and fixed past are set per replan); its
  /// time_limit is capped at the deadline.
  plan::options planner{};
  int max_replans = 1000;
};

/// Flies `plan` (a satisfied plan::result of `spec` in `sc`) with replanning (see the file
/// comment). Throws like simulate().
inline flight simulate_replanning(const mission::scenario& sc, const plan::result& plan,
                                  const stl::formula& spec, const options& o,
                                  const replan_options& ro) {
  if (!plan.has_plan()) throw std::invalid_argument("simulate: the plan has no samples");
  if (!(ro.margin >= 0) || !std::isfinite(ro.margin))
    throw std::invalid_argument("replan: the margin must be finite and >= 0");
  const double deadline = std::isnan(ro.deadline) ? plan.dt / o.time_scale : ro.deadline;
  if (!(deadline > 0)) throw std::invalid_argument("replan: the deadline must be positive");
  if (!(ro.search_seconds > 0))
    throw std::invalid_argument("replan: the search time must be positive");
  const Eigen::Index n = plan.states.cols();
  std::vector<double> times;
  for (Eigen::Index k = 0; k < n; ++k) times.push_back(static_cast<double>(k) * plan.dt);
  plan::result current = plan;
  double future_margin = plan.robustness;  // what the current plan's future samples keep
  stl::monitor mon(spec);  // unbounded future: the interval never assumes what a gust may break
  std::vector<replan_event> events;
  std::vector<stl::robustness_interval> intervals;
  using clock = std::chrono::steady_clock;
  const auto metres = [](double v) { return text::format_fixed(v, 4); };
  constexpr double past_limited = 1e-3;  // m

  auto hook = [&](int k, const Eigen::MatrixXd& flown,
                  const Eigen::MatrixXd&) -> std::optional<Eigen::MatrixXd> {
    mon.push(flown.col(k));
    const stl::robustness_interval iv = mon.interval();
    intervals.push_back(iv);
    if (k == 0 || k >= n - 1 || static_cast<int>(events.size()) >= ro.max_replans)
      return std::nullopt;
    const double own = current.robustness;
    const double threshold = std::isnan(ro.threshold) ? 0.5 * std::max(0.0, own) : ro.threshold;
    if (iv.lower >= threshold || iv.violated()) return std::nullopt;  // decided either way
    Eigen::MatrixXd predicted_path = current.states;
    predicted_path.leftCols(k + 1) = flown;
    const double predicted = stl::robustness(spec, predicted_path);
    const double error =
        (flown.col(k).head<3>() - current.states.col(k).head<3>()).cwiseAbs().maxCoeff();
    // The past alone holds the prediction down (within a millimetre): no future can lift it,
    // but one can still keep clear of what the gusts do next (the tracking-error trigger).
    const bool past_bound = !(iv.upper - predicted > past_limited);
    replan_event e;
    e.predicted = predicted;
    e.sample = k;
    e.where = {flown(0, k), flown(1, k), flown(2, k)};
    e.t = times[static_cast<std::size_t>(k)] / o.time_scale;
    e.deadline = deadline;
    if (predicted < threshold && !past_bound)
      e.why = "predicted robustness " + metres(predicted) + " m below the threshold " +
              metres(threshold) + " m";
    else if (error > std::max(own, future_margin))
      e.why = "tracking error " + metres(error) + " m above the plan's margin " +
              metres(std::max(own, future_margin)) + " m";
    else
      return std::nullopt;
    plan::options po = ro.planner;
    po.margin = ro.margin;
    // The search gets at most three quarters of the deadline: the model build and the
    // verification after it need the rest, so a search cut at its limit still answers in time.
    po.time_limit = std::min({po.time_limit, ro.search_seconds, 0.75 * deadline});
    // Better: a higher prediction, or (within the cushions the margin asked leaves under the
    // past's cap) the same with a future kept further from the faces than the current one.
    // (Taking every verified replan of the old plan's choices when the drone is off the plan,
    // whatever its prediction, was measured worse: the plans slid down to margin 0.) The
    // replanner does not try the margins that cannot be better.
    const plan::replan_need need{predicted, past_limited,
                                 future_margin + plan::detail::future_step};
    const auto t0 = clock::now();
    const double cpu0 = thread_cpu_seconds();
    plan::replan_result rr = plan::replan(sc, spec, flown, current, po, need);
    e.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    e.cpu_seconds = thread_cpu_seconds() - cpu0;
    e.status = std::string(plan::to_string(rr.plan.status));
    e.route = rr.route;
    e.message = rr.plan.message.substr(0, rr.plan.message.find('\n'));
    e.margin = rr.plan.margin;
    e.robustness = rr.plan.robustness;
    e.future_margin = rr.future_margin;
    e.late = e.seconds > deadline;
    const bool better = need.met_by(rr.plan.robustness, rr.future_margin);
    e.taken = !e.late && rr.plan.status == plan::status::satisfied && rr.plan.states.cols() == n &&
              rr.plan.robustness >= 0 && better;
    events.push_back(e);
    if (!e.taken) return std::nullopt;
    future_margin = rr.future_margin;
    for (Eigen::Index j = k; j < n; ++j)
      events.back().path.push_back(
          {rr.plan.states(0, j), rr.plan.states(1, j), rr.plan.states(2, j)});
    current = std::move(rr.plan);
    return current.states;
  };
  Eigen::MatrixXd st = plan.states;
  flight f = fly(sc, times, st, &spec, o, hook);
  f.replans = std::move(events);
  f.monitor = std::move(intervals);
  return f;
}

}  // namespace vernacopter::sim
