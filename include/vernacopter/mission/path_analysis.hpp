#pragma once
/// \file
/// The path analyzer: a plain-text account of where a path goes, for people and for the
/// semantic checker (which compares it with the task in words).
///
///     std::cout << mission::analyze_path(p, scenario).text();
///
///     Path: 36 waypoints from 0 s to 24.5 s, from (-3.5, -3.5, 0.5) to (4.5, 4.5, 4.5).
///     goal (goal): inside from 16.8 s to 24.5 s (steps 24 to 35)
///     obstacle1 (obstacle): never inside
///     room_bounds (bounds): inside the whole time
///     door (door): passes through between steps 57 and 58 (39.97 s to 40.31 s)
///
/// One line per object, in scene order, then nothing else. Boxes are closed, no tolerance;
/// segments between waypoints count (see path.hpp), so a crossing between two samples is
/// reported rather than missed. Times are seconds, steps are waypoint indices.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../text/number.hpp"
#include "path.hpp"
#include "scenario.hpp"

namespace vernacopter::mission {

/// Where the path is relative to one object.
struct object_presence {
  enum class kind { never, always, during };
  std::string name;
  mission::role role = role::obstacle;
  kind presence = kind::never;
  std::vector<span> spans;  ///< empty for never; one covering the path for always
};

struct path_analysis {
  std::size_t waypoints = 0;
  double begin = 0.0, end = 0.0;
  std::array<double, 3> first{}, last{};
  std::vector<object_presence> objects;  ///< scene order

  /// The header line then one line per object, each ending in '\n'.
  std::string text() const;
};

namespace detail {

using text::format_point;
using text::format_seconds;

inline std::string describe_span(const span& s) {
  if (!s.has_samples())
    return "passes through between steps " + std::to_string(s.last_sample) + " and " +
           std::to_string(s.first_sample) + " (" + format_seconds(s.begin) + " s to " +
           format_seconds(s.end) + " s)";
  if (s.begin == s.end && s.first_sample == s.last_sample)
    return "inside at " + format_seconds(s.begin) + " s (step " + std::to_string(s.first_sample) +
           ")";
  std::string steps = s.first_sample == s.last_sample ? "step " + std::to_string(s.first_sample)
                                                      : "steps " + std::to_string(s.first_sample) +
                                                            " to " + std::to_string(s.last_sample);
  return "inside from " + format_seconds(s.begin) + " s to " + format_seconds(s.end) + " s (" +
         steps + ")";
}

}  // namespace detail

inline std::string path_analysis::text() const {
  std::string out = "Path: " + std::to_string(waypoints) + " waypoints from " +
                    detail::format_seconds(begin) + " s to " + detail::format_seconds(end) +
                    " s, from " + detail::format_point(first) + " to " +
                    detail::format_point(last) + ".\n";
  for (const auto& o : objects) {
    out += o.name;
    out += " (";
    out += to_string(o.role);
    out += "): ";
    switch (o.presence) {
      case object_presence::kind::never:
        out += "never inside";
        break;
      case object_presence::kind::always:
        out += "inside the whole time";
        break;
      case object_presence::kind::during:
        for (std::size_t i = 0; i < o.spans.size(); ++i) {
          if (i > 0)
            out += o.spans.size() == 2 ? " and " : i + 1 == o.spans.size() ? ", and " : ", ";
          out += detail::describe_span(o.spans[i]);
        }
        break;
    }
    out += '\n';
  }
  return out;
}

/// Analyzes a path against objects (scene order kept). Throws std::invalid_argument for an
/// empty or malformed path.
inline path_analysis analyze_path(const path& p, const std::vector<object>& objects) {
  check_path(p);
  if (p.empty()) throw std::invalid_argument("analyze_path: the path has no waypoints");
  path_analysis a;
  a.waypoints = p.size();
  a.begin = p.front().t;
  a.end = p.back().t;
  a.first = p.front().p;
  a.last = p.back().p;
  for (const auto& obj : objects) {
    object_presence o{obj.name, obj.role, object_presence::kind::never, inside_spans(p, obj.box)};
    if (!o.spans.empty()) {
      const span& s = o.spans.front();
      const bool whole = o.spans.size() == 1 && s.begin == a.begin && s.end == a.end &&
                         s.first_sample == 0 && s.last_sample + 1 == static_cast<int>(p.size());
      o.presence = whole ? object_presence::kind::always : object_presence::kind::during;
    }
    a.objects.push_back(std::move(o));
  }
  return a;
}

inline path_analysis analyze_path(const path& p, const scenario& s) {
  return analyze_path(p, s.objects);
}

}  // namespace vernacopter::mission
