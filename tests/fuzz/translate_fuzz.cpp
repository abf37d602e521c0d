// libFuzzer target for the offline translator, include/vernacopter/translate/ (built with clang
// only: -fsanitize=fuzzer,address,undefined; see tests/fuzz/tests.cmake).
//
// The first input byte picks the scene (the paper's two and the warehouse, embedded here so
// the target needs no files); the rest is the command. Beyond "no crash, no hang, no leak, no
// undefined behaviour", it traps when an answer is neither a refusal nor a specification that
// parses back:
// - a translation: spec engaged, spec_text parses with the scene's objects, dt and horizon to
//   the same formula, and the reply's <...> is that text (agent::extract_spec);
// - a refusal: no spec, a reason, unread spans inside the command, no <...> in the reply.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vernacopter/agent/extract.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/translate/translate.hpp>

namespace agent = vernacopter::agent;
namespace tr = vernacopter::translate;
namespace mission = vernacopter::mission;
namespace stl = vernacopter::stl;

namespace fuzz_translate {

const mission::scenario& scene(int which) {
  static const mission::scenario ra = mission::parse_scenario(R"({
    "name": "reach_avoid", "start": [-3.5, -3.5, 0.5], "horizon_s": 25.0, "dt": 0.7,
    "max_speed": 0.5, "max_acceleration": 10.0, "workspace": [-5, 5, -5, 5, 0, 5],
    "objects": [
      {"name": "goal", "role": "goal", "box": [4.0, 5.0, 4.0, 5.0, 4.0, 5.0]},
      {"name": "obstacle1", "role": "obstacle", "box": [-3.0, -1.0, -0.5, 1.5, 0.5, 2.5]},
      {"name": "obstacle2", "role": "obstacle", "box": [-4.5, -3.0, 0.0, 2.25, 0.5, 2.0]},
      {"name": "obstacle3", "role": "obstacle", "box": [-2.0, -1.0, 4.0, 5.0, 3.5, 4.5]},
      {"name": "obstacle4", "role": "obstacle", "box": [3.0, 4.0, -3.5, -2.5, 1.0, 2.0]},
      {"name": "obstacle5", "role": "obstacle", "box": [4.0, 5.0, 0.0, 1.0, 2.0, 3.5]},
      {"name": "obstacle6", "role": "obstacle", "box": [2.0, 3.5, 1.5, 2.5, 3.75, 5.0]},
      {"name": "obstacle7", "role": "obstacle", "box": [-2.0, -1.0, -2.0, -1.0, 1.0, 2.0]}]})");
  static const mission::scenario th = mission::parse_scenario(R"({
    "name": "treasure_hunt", "start": [3.0, -4.0, 0.5], "horizon_s": 70.0, "dt": 0.7,
    "max_speed": 0.5, "max_acceleration": 10.0, "workspace": [-5, 5, -5, 5, 0, 5],
    "objects": [
      {"name": "door_key", "role": "key", "box": [3.75, 4.75, 3.75, 4.75, 1.0, 2.0]},
      {"name": "chest", "role": "goal", "box": [-4.25, -3.0, -4.5, -3.75, 0.0, 0.75]},
      {"name": "door", "role": "door", "box": [0.0, 0.5, -2.5, -1.0, 0.0, 2.5]},
      {"name": "room_bounds", "role": "bounds", "box": [-5.0, 5.0, -5.0, 5.0, 0.0, 3.0]},
      {"name": "NE_inside_wall", "role": "obstacle", "box": [2.0, 5.0, 3.0, 3.5, 0.0, 3.0]},
      {"name": "south_mid_inside_wall", "role": "obstacle", "box": [0.0, 0.5, -5.0, -2.5, 0.0, 3.0]},
      {"name": "north_mid_inside_wall", "role": "obstacle", "box": [0.0, 0.5, -1.0, 5.0, 0.0, 3.0]},
      {"name": "west_inside_wall", "role": "obstacle", "box": [-2.25, -1.75, -5.0, 3.5, 0.0, 3.0]},
      {"name": "above_door_wall", "role": "obstacle", "box": [0.0, 0.5, -2.5, -1.0, 2.5, 3.0]}]})");
  static const mission::scenario wh = mission::parse_scenario(R"({
    "name": "warehouse", "start": [1.0, 1.0, 0.5], "horizon_s": 40.0, "dt": 0.8,
    "max_speed": 1.0, "max_acceleration": 5.0, "workspace": [0, 16, 0, 10, 0, 4],
    "objects": [
      {"name": "pickup_zone", "role": "goal", "box": [12.0, 13.5, 7.5, 9.0, 0.0, 1.2]},
      {"name": "dropoff_zone", "role": "goal", "box": [13.0, 15.0, 1.0, 2.5, 0.0, 1.0]},
      {"name": "charging_pad", "role": "goal", "box": [1.5, 2.5, 8.0, 9.0, 0.0, 0.6]},
      {"name": "keycard", "role": "key", "box": [4.5, 5.5, 8.0, 9.0, 1.0, 2.0]},
      {"name": "loading_gate", "role": "door", "box": [12.6, 13.0, 0.5, 3.0, 0.0, 2.0]},
      {"name": "warehouse", "role": "bounds", "box": [0.0, 16.0, 0.0, 10.0, 0.0, 3.8]},
      {"name": "shelf_1", "role": "obstacle", "box": [3.0, 4.0, 0.0, 6.0, 0.0, 3.5]},
      {"name": "shelf_2", "role": "obstacle", "box": [6.0, 7.0, 4.0, 10.0, 0.0, 3.5]},
      {"name": "shelf_3", "role": "obstacle", "box": [9.0, 10.0, 0.0, 6.0, 0.0, 3.5]},
      {"name": "forklift", "role": "obstacle", "box": [11.0, 12.5, 3.0, 4.5, 0.0, 2.0]},
      {"name": "pillar", "role": "obstacle", "box": [14.0, 14.6, 5.0, 5.6, 0.0, 4.0]}]})");
  return which == 0 ? ra : which == 1 ? th : wh;
}

void check(bool ok) {
  if (!ok) __builtin_trap();
}

int one_input(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const mission::scenario& s = scene(data[0] % 3);
  const std::string_view command(reinterpret_cast<const char*>(data + 1), size - 1);
  const tr::translation t = tr::translate(command, s);
  if (t.refused) {
    check(!t.spec.has_value() && t.spec_text.empty() && !t.reason.empty());
    for (const auto& u : t.unread) check(u.begin < u.end && u.end <= command.size());
    try {
      agent::extract_spec(t.text);
      check(false);  // a refusal must not look like a spec to the agent loop
    } catch (const agent::extract_error&) {
    }
    return 0;
  }
  check(t.spec.has_value() && !t.spec_text.empty() && t.unread.empty());
  const stl::parse_options o = s.parse_options();
  try {
    check(stl::parse(t.spec_text, s.scene(), o) == *t.spec);
    check(agent::extract_spec(t.text).spec == t.spec_text);
  } catch (const stl::parse_error&) {
    check(false);
  } catch (const agent::extract_error&) {
    check(false);
  }
  return 0;
}

}  // namespace fuzz_translate
