#pragma once
// The scene that the task checks and the sample check are tested on: a small treasure hunt on
// the z = 0.5 plane, start near the origin, key to the east, door in a wall to the north, chest
// behind it; everything inside a room. One copy, so the two checks are compared on the same
// boxes.

#include <array>
#include <initializer_list>
#include <vector>

#include <vernacopter/mission/path.hpp>
#include <vernacopter/mission/scenario.hpp>

namespace vernacopter::test::small_hunt {

inline const std::vector<mission::object> scene{
    {"key", mission::role::key, {3, 4, 0, 1, 0, 1}},
    {"chest", mission::role::goal, {0, 1, 4, 5, 0, 1}},
    {"door", mission::role::door, {-1, 2, 2, 2.5, 0, 1}},
    {"room", mission::role::bounds, {-2, 5, -2, 6, 0, 2}},
    {"pillar", mission::role::obstacle, {1.5, 2, -1, 1.5, 0, 2}},
};

/// A path through the points (x, y) at z = 0.5, one every 0.7 s.
inline mission::path through(std::initializer_list<std::array<double, 2>> xy) {
  mission::path p;
  double t = 0;
  for (auto [x, y] : xy) p.push_back({t, {x, y, 0.5}}), t += 0.7;
  return p;
}

}  // namespace vernacopter::test::small_hunt
