#pragma once
/// \file
/// `parse_options`: what the spec parser (parse.hpp) is told about the scenario and its limits.
/// Apart from the parser so that a scenario can say how its specs are read
/// (`mission::scenario::parse_options()`) without pulling the parser in.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "box.hpp"

namespace vernacopter::stl {

struct parse_options {
  /// Bare numbers are seconds (converted with `dt`) instead of step indices.
  bool seconds = false;
  /// Seconds per step; needed for any time given in seconds. 0: unknown.
  double dt = 0.0;
  /// The scenario's last step N: no time, and no formula's look-ahead, may exceed it.
  /// Negative: unchecked (only `max_time` applies).
  int horizon = -1;
  /// The scenario's horizon in seconds when it is not a whole number of steps (25 s at dt =
  /// 0.7 s ends at step 35, 24.5 s): end times up to it round down onto N without a warning.
  /// 0: N·dt.
  double horizon_seconds = 0.0;
  /// Every part of the specification must sit under a temporal operator (G, F, U, R): a bare
  /// predicate or box at the top level would constrain step 0 only, which is never what was
  /// meant (the original VernaCopter prompt demanded one too).
  bool require_temporal = true;
  /// Margin of `inside(...)` / `outside(...)` when the text gives none.
  double tolerance = default_tolerance;
  /// Bounds that keep every input cheap: bytes of text, nesting depth (of brackets and of the
  /// resulting tree), formula nodes (a box counts 7), and any time in steps.
  std::size_t max_length = 64 * 1024;
  int max_depth = 64;
  std::size_t max_nodes = 100'000;
  int max_time = 1'000'000;
};

/// A time in seconds as the step the parser reads it as (dt > 0). A window is put on the
/// sample grid so that the sampled formula asks at least what the seconds ask:
/// - a window in which something must happen at some time (F, U: `every` false) keeps the
///   samples inside it: its start rounds up, its end down. "Reach it by 20 s" at dt = 0.7 is
///   by step 28 (19.6 s), "after 40 s" from step 58 (40.6 s);
/// - a window in which something must hold at every time (G, R: `every` true) takes the
///   samples that cover it: its start rounds down, its end up. "Stay 5 s", G[0s,5s], is steps
///   0 to 8 (5.6 s), never 4.9 s; "avoid X for the first 20 s" holds to step 29 (20.3 s).
/// Values within 1e-9 of a whole step are that step: 7 s at dt = 0.7 is 10 steps although
/// 7 / 0.7 is not exactly 10 in binary. Not range-checked (the parser checks the result
/// against its limits, and ends a covering window at the horizon).
inline double steps_of_seconds(double seconds, double dt, bool is_start, bool every = false) {
  double steps = seconds / dt;
  const double r = std::round(steps);
  if (std::abs(steps - r) <= 1e-9 * std::max(1.0, std::abs(r))) steps = r;
  return is_start != every ? std::ceil(steps) : std::floor(steps);
}

}  // namespace vernacopter::stl
