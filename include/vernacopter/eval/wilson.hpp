#pragma once
/// \file
/// The Wilson score interval of a proportion: k successes in n trials. Unlike the normal
/// approximation p ± z·√(p(1−p)/n) it stays inside [0, 1] and is not empty at 0/n or n/n,
/// which is exactly where the paper's table lives (50/50, 2/50).
///
///     eval::interval ci = eval::wilson(23, 45);   // 95 %: [0.3700, 0.6504]
///
/// With p = k/n and z the normal quantile (1.959964 for 95 %):
///     centre = (p + z²/2n) / (1 + z²/n),  half-width = z/(1 + z²/n) · √(p(1−p)/n + z²/4n²).
/// No trials give the uninformative [0, 1].

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vernacopter::eval {

struct interval {
  double low = 0.0, high = 1.0;
};

/// z of a two-sided 95 % interval.
inline constexpr double z95 = 1.959963984540054;

inline interval wilson(int successes, int trials, double z = z95) {
  if (trials < 0 || successes < 0 || successes > trials || !(z > 0))
    throw std::invalid_argument("wilson: need 0 <= successes <= trials and z > 0");
  if (trials == 0) return {0.0, 1.0};
  const double n = trials, p = successes / n, z2 = z * z;
  const double d = 1 + z2 / n;
  const double centre = (p + z2 / (2 * n)) / d;
  const double half = z / d * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  // The bounds are exactly 0 and 1 at 0/n and n/n; rounding must not move them past.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace vernacopter::eval
