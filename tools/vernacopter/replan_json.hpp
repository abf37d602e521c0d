#pragma once
// `simulate --replan`: the replans' options from the command's, and the JSON of a flight's
// replans and monitor (sim/replan.hpp).

#include <algorithm>
#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/plan/problem.hpp>
#include <vernacopter/sim/replan.hpp>

#include "output.hpp"

namespace vernacopter::cli {

/// The replans plan like the first plan (time limit, encoder choices), quietly, at `margin`,
/// within `deadline` wall-clock seconds (infinite: sim/replan.hpp's default, dt / time scale),
/// searching at most `search` seconds (NaN: sim/replan.hpp's default).
inline sim::replan_options replan_options_of(const plan::options& first, double margin,
                                             double deadline, double search) {
  sim::replan_options ro;
  ro.margin = margin;
  if (std::isfinite(deadline)) ro.deadline = deadline;
  if (!std::isnan(search)) ro.search_seconds = search;
  ro.planner = first;
  ro.planner.verbosity = 0;
  ro.planner.log = nullptr;
  ro.planner.on_progress = nullptr;
  return ro;
}

/// replans ([{sample, t, why, seconds, deadline, taken, late, status, route, margin,
/// future_margin, robustness, predicted}]), replans_taken, replans_late, replan_seconds_median,
/// replan_seconds_max and monitor ([[lower, upper]] per plan sample; null for an infinite bound).
inline void add_replan_json(nlohmann::json& out, const sim::flight& f) {
  out["replans"] = nlohmann::json::array();
  int taken = 0, late = 0;
  std::vector<double> seconds;
  for (const auto& e : f.replans) {
    out["replans"].push_back({{"sample", e.sample},
                              {"t", e.t},
                              {"why", e.why},
                              {"seconds", e.seconds},
                              {"deadline", e.deadline},
                              {"taken", e.taken},
                              {"late", e.late},
                              {"status", e.status},
                              {"route", e.route},
                              {"margin", e.margin},
                              {"future_margin", e.future_margin},
                              {"robustness", num(e.robustness)},
                              {"predicted", num(e.predicted)}});
    taken += e.taken;
    late += e.late;
    seconds.push_back(e.seconds);
  }
  out["replans_taken"] = taken;
  out["replans_late"] = late;
  std::sort(seconds.begin(), seconds.end());
  const std::size_t n = seconds.size();
  out["replan_seconds_median"] =
      n == 0 ? nlohmann::json() : num(0.5 * (seconds[(n - 1) / 2] + seconds[n / 2]));
  out["replan_seconds_max"] = seconds.empty() ? nlohmann::json() : num(seconds.back());
  out["monitor"] = nlohmann::json::array();
  for (const auto& iv : f.monitor) out["monitor"].push_back({num(iv.lower), num(iv.upper)});
}

}  // namespace vernacopter::cli
