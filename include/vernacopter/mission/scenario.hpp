#pragma once
/// \file
/// Scenarios: the scene (named boxes with roles), the start state, the horizon and the
/// vehicle limits of one planning problem. Reading them from JSON files is scenario_json.hpp's
/// (the only header of the planner that needs nlohmann/json).
///
///     mission::scenario s = mission::load_scenario(mission::find_scenario("treasure_hunt", dirs));
///     int N = s.steps();                        // floor(T / dt): 100 for 70 s at 0.7 s
///     const stl::box& key = s.box("door_key");
///     stl::formula f = stl::parse(text, s.scene());   // names resolve against the objects
///     stl::formula g = stl::parse(text, s.scene(), s.parse_options());  // and times against N
///
/// The file format (keys other than these are errors, so a typo never goes unnoticed):
///
///     {
///       "name": "treasure_hunt",              required, an identifier
///       "title": "...",                       optional, defaults to name
///       "command": "...",                     optional, the task in words
///       "start": [x, y, z],                   required, inside the workspace
///       "start_velocity": [vx, vy, vz],       optional, zero by default, |v_i| <= max_speed
///       "horizon_s": 70.0,                    required, seconds, > 0
///       "dt": 0.7,                            required, seconds, > 0, at most horizon_s;
///                                             N = floor(horizon_s / dt) <= max_steps (10,000)
///       "max_speed": 0.5,                     required, per axis, m/s, > 0
///       "max_acceleration": 10.0,             required, per axis, m/s², > 0
///       "workspace": [xmin, xmax, ymin, ymax, zmin, zmax],   required
///       "objects": [ {"name": "door_key", "role": "key", "box": [6 numbers]}, ... ]
///     }
///
/// An object may also carry `"aliases": ["name", ...]`: other names a spec may use for it (the
/// original experiments' treasure hunt once called `room_bounds` `region_bounds`, and models
/// wrote that). They follow the rules of names; printing and prompts use the name.
///
/// Roles: goal (to be reached), obstacle (never entered), key (reached before any goal),
/// door (not entered before the key), bounds (never left), region (a named place: a room, a
/// floor, a landmark that specs may name and no task check judges). Object names are identifiers
/// (letters, digits, underscores, not starting with a digit) because specs name them, and
/// unique. Object order is kept: the path analyzer and the prompts list objects in it.
///
/// Every malformed input is a `scenario_error` whose message names the origin and the key
/// path of the offending value, e.g. `bad.json: objects[3].box: y min 2 exceeds y max 1`.
///
/// Magnitudes: every coordinate (start, workspace, object boxes) is within ±max_coordinate
/// (1e6 m) and max_speed and max_acceleration are at most max_vehicle_limit (1e6 m/s, m/s²).
/// They become the bounds and big-M constants of the planning MILP, which the solver handles
/// with tolerances of 1e-6: far beyond, a solution within tolerance can be metres off (a
/// ±1e10 m workspace ended in "an integral LP solution failed verification"), and the reach-
/// avoid plans were measured right up to these limits.
///
/// Bounds: N is at most max_steps (10,000 steps: the planning MILP grows linearly in N, and
/// 1.4 million steps took 5 GB); a scenario file is at most max_scenario_bytes (1 MiB) and is
/// read no further (io/bounded_read.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../stl/box.hpp"
#include "../stl/parse_options.hpp"
#include "../stl/scene.hpp"
#include "../text/names.hpp"

namespace vernacopter::mission {

/// A scenario file that cannot be read or does not describe a valid scenario.
class scenario_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The largest N = floor(horizon_s / dt) a scenario file may ask for (see the file comment).
inline constexpr int max_steps = 10'000;
/// The largest magnitude of a coordinate in a scenario file, m (see the file comment).
inline constexpr double max_coordinate = 1e6;
/// The largest max_speed (m/s) and max_acceleration (m/s²) of a scenario file.
inline constexpr double max_vehicle_limit = 1e6;
/// The largest scenario file read.
inline constexpr std::size_t max_scenario_bytes = std::size_t(1) << 20;

/// What a box means for the task checks (task_check.hpp) and the prompts. A `region` is a
/// named place (a room, a floor, a landmark) that specs may mention but that no task check
/// judges: neither a goal every flight must reach nor something to avoid.
enum class role { goal, obstacle, key, door, bounds, region };

inline constexpr text::name_table<role, 6> role_names{{{role::goal, "goal"},
                                                       {role::obstacle, "obstacle"},
                                                       {role::key, "key"},
                                                       {role::door, "door"},
                                                       {role::bounds, "bounds"},
                                                       {role::region, "region"}}};

constexpr std::string_view to_string(role r) {
  return text::name_of(role_names, r);
}

/// The role called `name`, if there is one.
constexpr std::optional<role> parse_role(std::string_view name) {
  return text::parse_name(role_names, name);
}

struct object {
  std::string name;
  mission::role role = role::obstacle;
  stl::box box;
  std::vector<std::string> aliases{};  ///< other names a spec may use (see the file comment)
  /// Whether `n` is its name or one of its aliases.
  bool answers_to(std::string_view n) const {
    return name == n || std::find(aliases.begin(), aliases.end(), n) != aliases.end();
  }
  friend bool operator==(const object&, const object&) = default;
};

struct scenario {
  std::string name;
  std::string title;
  std::string command;  ///< the task as a person would say it
  std::array<double, 3> start{};
  std::array<double, 3> start_velocity{};
  double horizon_seconds = 0.0;
  double dt = 0.0;
  double max_speed = 0.0;         ///< per axis, m/s
  double max_acceleration = 0.0;  ///< per axis, m/s²
  stl::box workspace;             ///< positions stay inside (the floor is workspace.zmin)
  std::vector<object> objects;    ///< in file order

  /// N = floor(T / dt), the number of steps; samples are k = 0..N. The 1e-9 slack makes
  /// 70 / 0.7 (which is 100.00000000000001 or 99.99999999999999 in binary) give 100.
  int steps() const {
    const double n = std::floor(horizon_seconds / dt + 1e-9);
    return n < 1e9 ? static_cast<int>(n) : 1'000'000'000;  // no overflow for code-built ones
  }

  /// How specs for this scenario are read: its dt, its last step N as the horizon, and its
  /// horizon in seconds (so an end time up to T that rounds down onto N gives no warning);
  /// with `seconds`, bare numbers are seconds. The other fields keep the parser's defaults.
  stl::parse_options parse_options(bool seconds = false) const {
    stl::parse_options po;
    po.seconds = seconds;
    po.dt = dt;
    po.horizon = steps();
    po.horizon_seconds = horizon_seconds;
    return po;
  }

  /// The object called `n`, or null.
  const object* find(std::string_view n) const {
    for (const auto& o : objects)
      if (o.answers_to(n)) return &o;
    return nullptr;
  }

  /// The box of the object called `n`; a scenario_error listing the names if there is none.
  const stl::box& box(std::string_view n) const {
    if (const object* o = find(n)) return o->box;
    std::string msg = "scenario '" + name + "' has no object '" + std::string(n) + "'; objects:";
    for (const auto& o : objects) msg.append(" ").append(o.name);
    throw scenario_error(msg);
  }

  /// The objects as an ordered name → box list (the form the spec parser's scene takes).
  std::vector<std::pair<std::string, stl::box>> boxes() const {
    std::vector<std::pair<std::string, stl::box>> out;
    out.reserve(objects.size());
    for (const auto& o : objects) out.emplace_back(o.name, o.box);
    return out;
  }

  /// The objects as the spec parser's scene (stl/scene.hpp): names, boxes, file order.
  stl::scene scene() const {
    stl::scene out;
    for (const auto& o : objects) out.add(o.name, o.box, o.aliases);
    return out;
  }

  /// The objects with role `r`, in file order.
  std::vector<const object*> with_role(role r) const {
    std::vector<const object*> out;
    for (const auto& o : objects)
      if (o.role == r) out.push_back(&o);
    return out;
  }

  friend bool operator==(const scenario&, const scenario&) = default;
};

}  // namespace vernacopter::mission
