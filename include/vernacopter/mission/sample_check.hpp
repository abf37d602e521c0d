#pragma once
/// \file
/// The original VernaCopter's own success check, so that our runs can be compared with the
/// flags it recorded (`original_task_accomplished` in share/vernacopter/corpus). It looks at the
/// path's waypoints only (the planner's samples; for the conventional baseline the waypoints
/// and the points between them at dt), with closed boxes and no tolerance:
///
/// - goal-reaching: every `goal` box holds a sample, and no `door` sample comes before the
///   first sample in the `key` boxes. A key that is never reached is not a failure, and the
///   goal need not come after the key: the original checked only "door before key", and only
///   when both were entered.
/// - collision-free: no sample lies in an `obstacle` box. The `bounds` box is not checked.
///
/// The differences from task_check.hpp (which the tables report) are the point: a segment
/// that cuts an obstacle between two samples, a path that leaves the room, a chest reached
/// before the key or a key never reached pass here and fail there.
///
///     mission::sample_report r = mission::check_samples(path, scenario);
///     bool original_says_yes = r.success();

#include <algorithm>
#include <limits>
#include <vector>

#include "path.hpp"
#include "scenario.hpp"

namespace vernacopter::mission {

struct sample_report {
  bool goal_reaching = false;
  bool collision_free = false;
  bool success() const { return goal_reaching && collision_free; }
};

inline sample_report check_samples(const path& p, const std::vector<object>& objects) {
  auto first_inside = [&](const stl::box& b) {
    for (std::size_t k = 0; k < p.size(); ++k)
      if (detail::contains(b, p[k].p)) return static_cast<long>(k);
    return -1L;
  };
  sample_report r;
  r.goal_reaching = !p.empty();
  r.collision_free = true;
  // The sample at which the last key is first reached; none when a key never is.
  long unlocked = -1;
  bool all_keys = true;
  for (const auto& o : objects)
    if (o.role == role::key) {
      const long k = first_inside(o.box);
      if (k < 0) all_keys = false;
      unlocked = std::max(unlocked, k);
    }
  for (const auto& o : objects) {
    const long k = first_inside(o.box);
    switch (o.role) {
      case role::goal:
        if (k < 0) r.goal_reaching = false;
        break;
      case role::door:
        if (all_keys && unlocked >= 0 && k >= 0 && k < unlocked) r.goal_reaching = false;
        break;
      case role::obstacle:
        if (k >= 0) r.collision_free = false;
        break;
      case role::key:
      case role::bounds:
      case role::region:
        break;
    }
  }
  return r;
}

inline sample_report check_samples(const path& p, const scenario& s) {
  return check_samples(p, s.objects);
}

}  // namespace vernacopter::mission
