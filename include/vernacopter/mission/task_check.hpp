#pragma once
/// \file
/// The task checks behind the paper's tables, computed the same way for every planner:
///
/// - goal-reaching: every `goal` box is entered; where the scene has `key` boxes, every key is
///   entered first and each goal is entered at or after the moment the last key was first
///   reached; no `door` box is entered before that moment.
/// - collision-free: no `obstacle` box is entered and the path never leaves a `bounds` box.
///
/// Boxes are closed and there is no tolerance (touching a wall is a collision, touching the
/// goal reaches it). The path is checked along its straight segments, not only at the
/// waypoints (see path.hpp): that is the limit of densifying it, so a segment cutting an
/// obstacle's corner between two samples outside it fails the check.
///
///     mission::task_report r = mission::check_tasks(p, scenario);
///     if (!r.collision_free) for (auto& why : r.problems) std::cout << why << '\n';
///
/// A scene without goals is vacuously goal-reaching; `region` boxes (rooms, floors, landmarks)
/// are judged by the spec alone.

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "path.hpp"
#include "path_analysis.hpp"
#include "scenario.hpp"

namespace vernacopter::mission {

struct task_report {
  bool goal_reaching = false;
  bool collision_free = false;
  /// One sentence per failed condition: keys never reached first, then the rest in scene order.
  std::vector<std::string> problems;
  bool success() const { return goal_reaching && collision_free; }
  /// "goal-reaching: yes\ncollision-free: no\n  - obstacle 'wall' entered ...\n".
  std::string text() const {
    std::string out = "goal-reaching: ";
    out += goal_reaching ? "yes" : "no";
    out += "\ncollision-free: ";
    out += collision_free ? "yes" : "no";
    out += '\n';
    for (const auto& p : problems) out += "  - " + p + '\n';
    return out;
  }
};

inline task_report check_tasks(const path& p, const std::vector<object>& objects) {
  check_path(p);
  if (p.empty()) throw std::invalid_argument("check_tasks: the path has no waypoints");
  task_report r;
  r.goal_reaching = true;
  r.collision_free = true;
  auto when = [](const span& s) { return detail::describe_span(s); };

  // The moment every key has been reached: −∞ without keys, +∞ if one is never reached.
  double unlocked = -std::numeric_limits<double>::infinity();
  for (const auto& o : objects) {
    if (o.role != role::key) continue;
    auto spans = inside_spans(p, o.box);
    if (spans.empty()) {
      r.goal_reaching = false;
      r.problems.push_back("key '" + o.name + "' is never reached");
      unlocked = std::numeric_limits<double>::infinity();
    } else {
      unlocked = std::max(unlocked, spans.front().begin);
    }
  }

  for (const auto& o : objects) {
    const auto spans = inside_spans(p, o.box);
    switch (o.role) {
      case role::goal: {
        if (spans.empty()) {
          r.goal_reaching = false;
          r.problems.push_back("goal '" + o.name + "' is never reached");
        } else if (std::none_of(spans.begin(), spans.end(),
                                [&](const span& s) { return s.end >= unlocked; })) {
          r.goal_reaching = false;
          r.problems.push_back("goal '" + o.name +
                               "' is reached only before the key: " + when(spans.back()));
        }
        break;
      }
      case role::door:
        for (const auto& s : spans)
          if (s.begin < unlocked) {
            r.goal_reaching = false;
            r.problems.push_back("door '" + o.name + "' is entered before the key: " + when(s));
            break;
          }
        break;
      case role::obstacle:
        if (!spans.empty()) {
          r.collision_free = false;
          r.problems.push_back("obstacle '" + o.name + "' is entered: " + when(spans.front()) +
                               (spans.size() > 1
                                    ? " (and " + std::to_string(spans.size() - 1) + " more times)"
                                    : ""));
        }
        break;
      case role::bounds: {
        // A box is convex, so the straight path stays in it iff every waypoint does.
        for (std::size_t k = 0; k < p.size(); ++k)
          if (!detail::contains(o.box, p[k].p)) {
            r.collision_free = false;
            r.problems.push_back("the path leaves bounds '" + o.name + "': step " +
                                 std::to_string(k) + " at " + detail::format_seconds(p[k].t) +
                                 " s is at " + detail::format_point(p[k].p));
            break;
          }
        break;
      }
      case role::key:
      case role::region:  // a named place: the spec may ask for it, the task does not
        break;
    }
  }
  return r;
}

inline task_report check_tasks(const path& p, const scenario& s) {
  return check_tasks(p, s.objects);
}

}  // namespace vernacopter::mission
