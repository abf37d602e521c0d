#pragma once
// The empty room that the until deadlines and the fixed choices are tested on: a at 4 m
// (Chebyshev) from the start, b 4 m beyond a, c near the start. dt 0.5 s, 1 m/s: 8 steps from
// the start to a, 8 more to b. One copy, so both read the same distances.

#include <string>

#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/parse.hpp>

namespace vernacopter::test::empty_room {

inline const mission::scenario& room() {
  static const mission::scenario s = mission::parse_scenario(R"({
    "name": "room", "start": [0.5, 0.5, 1.0], "horizon_s": 20.0, "dt": 0.5,
    "max_speed": 1.0, "max_acceleration": 4.0, "workspace": [0, 10, 0, 6, 0, 3],
    "objects": [
      {"name": "a", "role": "goal", "box": [4.5, 5.5, 0.0, 1.0, 0.5, 1.5]},
      {"name": "b", "role": "goal", "box": [8.5, 9.5, 0.0, 1.0, 0.5, 1.5]},
      {"name": "c", "role": "goal", "box": [0.5, 1.5, 4.5, 5.5, 0.5, 1.5]}
    ]})");
  return s;
}

/// A formula of the room (times in steps).
inline stl::formula parse(const std::string& text) {
  return stl::parse(text, room().scene());
}

}  // namespace vernacopter::test::empty_room
