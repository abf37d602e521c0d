#pragma once
/// \file
/// Seconds of a time limit to a steady_clock deadline, in one place.
///
/// Limits from no_time_limit_seconds (1e9 s, about 32 years) up, infinity included, mean no
/// limit: time_point::max(). Converting such a count to steady_clock's 64-bit nanoseconds would
/// overflow from about 9.22e9 s, and an overflowed deadline lies in the past (a limit of 1e10 s
/// ended the search after 0.02 s). NaN and negative limits give `start` (no time at all).

#include <chrono>
#include <cmath>

namespace vernacopter::milp {

inline constexpr double no_time_limit_seconds = 1e9;

inline std::chrono::steady_clock::time_point deadline_after(
    std::chrono::steady_clock::time_point start, double seconds) {
  using clock = std::chrono::steady_clock;
  if (seconds >= no_time_limit_seconds) return clock::time_point::max();
  if (!(seconds > 0)) return start;
  const auto span =
      std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds));
  // start + span cannot overflow for a start near now(); guard anyway.
  if (start > clock::time_point::max() - span) return clock::time_point::max();
  return start + span;
}

}  // namespace vernacopter::milp
