#pragma once
// `simulate --replan`: the replans' options from the command's (their JSON is
// sim/flight_json.hpp's add_replan_json).

#include <cmath>

#include <vernacopter/plan/problem.hpp>
#include <vernacopter/sim/replan.hpp>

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

}  // namespace vernacopter::cli
