#pragma once
// The planner's options that `solve` and the commands built on it (`simulate`) read alike:
// --time-limit, --robustness-weight and --first-plan. The margin has its own reader
// (margin_option.hpp): which margins a command takes differs.

#include <optional>
#include <string>

#include <vernacopter/milp/ranges.hpp>
#include <vernacopter/plan/problem.hpp>

#include "args.hpp"

namespace vernacopter::cli {

/// The range of --robustness-weight: it becomes an objective coefficient, and beyond
/// milp::max_coefficient the solver's arithmetic breaks (1e308 once hung the simplex).
inline const range robustness_weights =
    between(0, milp::max_coefficient, "", "larger weights break the solver's arithmetic");
inline const option robustness_weight_option = {
    "--robustness-weight", "W",
    "also maximise robustness, weighted W (0 to 1e15) against the L1 effort", robustness_weights};

/// Reads the options into `opt` (their ranges are the command's table's: --time-limit positive,
/// --robustness-weight robustness_weights); std::invalid_argument naming the option otherwise.
inline void read_planner_options(const args& a, plan::options& opt) {
  opt.time_limit = a.number("--time-limit", opt.time_limit);
  opt.robustness_weight = a.number("--robustness-weight", 0.0);
  opt.first_plan_only = a.flag("--first-plan");
}

}  // namespace vernacopter::cli
