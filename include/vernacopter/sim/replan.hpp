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
/// bound < 0: violated whatever follows), and when the flown past alone caps the robustness at
/// the prediction (the interval's upper bound within 1 mm of it: no new future can do better).
/// Otherwise the flight replans when
/// - the predicted robustness, ρ(spec) over the flown samples 0..k followed by the plan's
///   k+1..N (a value inside the monitor's interval: the future the plan promises), falls below
///   the threshold (replan_options::threshold; by default half the current plan's own
///   robustness: the plan has lost half its margin), or
/// - the tracking error at k (‖flown − planned position‖∞) exceeds the current plan's
///   robustness (its margin: beyond it, a box face the plan grazes at that margin is crossed).
/// The replan (plan::replan: the flown past fixed, the previous plan's choices first) is timed
/// in wall clock. The simulated flight waits for it (the physics does not advance while the
/// planner runs), and the answer is taken only if it came within the deadline (by default the
/// plan's sample period in flight time, dt / time_scale: the new plan is needed before the next
/// sample), is verified, and predicts a robustness at least the old plan's prediction;
/// otherwise the old plan is kept, and a late answer is counted (replan_event::late).

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../plan/replan.hpp"
#include "../text/number.hpp"
#include "simulate.hpp"

namespace vernacopter::sim {

struct replan_options {
  /// The margin the replans ask (plan::options::margin; the past may cap it: plan/replan.hpp).
  double margin = 0;
  /// Replan when the predicted robustness falls below this (m); NaN: half the current plan's
  /// robustness.
  double threshold = std::numeric_limits<double>::quiet_NaN();
  /// Wall-clock seconds a replan may take; NaN: dt / time_scale.
  double deadline = std::numeric_limits<double>::quiet_NaN();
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
  const Eigen::Index n = plan.states.cols();
  std::vector<double> times;
  for (Eigen::Index k = 0; k < n; ++k) times.push_back(static_cast<double>(k) * plan.dt);
  plan::result current = plan;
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
    // The past alone holds the prediction down (within a millimetre): no future can lift it.
    if (!(iv.upper - predicted > past_limited)) return std::nullopt;
    const double error =
        (flown.col(k).head<3>() - current.states.col(k).head<3>()).cwiseAbs().maxCoeff();
    replan_event e;
    e.predicted = predicted;
    e.sample = k;
    e.t = times[static_cast<std::size_t>(k)] / o.time_scale;
    e.deadline = deadline;
    if (predicted < threshold)
      e.why = "predicted robustness " + metres(predicted) + " m below the threshold " +
              metres(threshold) + " m";
    else if (error > own)
      e.why =
          "tracking error " + metres(error) + " m above the plan's margin " + metres(own) + " m";
    else
      return std::nullopt;
    plan::options po = ro.planner;
    po.margin = ro.margin;
    po.time_limit = std::min(po.time_limit, deadline);
    const auto t0 = clock::now();
    plan::replan_result rr = plan::replan(sc, spec, flown, current, po);
    e.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    e.status = std::string(plan::to_string(rr.plan.status));
    e.route = rr.route;
    e.margin = rr.plan.margin;
    e.robustness = rr.plan.robustness;
    e.late = e.seconds > deadline;
    e.taken = !e.late && rr.plan.status == plan::status::satisfied && rr.plan.states.cols() == n &&
              rr.plan.robustness >= predicted;
    events.push_back(e);
    if (!e.taken) return std::nullopt;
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
