// libFuzzer target for the scenario reader (built with clang only:
// -fsanitize=fuzzer,address,undefined; see tests/fuzz/tests.cmake). Seeds: share/scenarios.
//
// The input is the JSON text. Beyond "no crash, no hang, no leak, no undefined behaviour",
// it traps when a property fails:
// - the reader throws only scenario_error, with a message that names the origin;
// - an accepted scenario has 1 <= N <= max_steps, a start inside the workspace, unique
//   identifier names, and renders to an SVG with no character that XML forbids.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/viz/svg.hpp>

namespace mission = vernacopter::mission;

namespace fuzz_scenario {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

int one_input(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mission::scenario s;
  try {
    s = mission::parse_scenario(text, "fuzz.json");
  } catch (const mission::scenario_error& e) {
    check(std::string_view(e.what()).rfind("fuzz.json", 0) == 0);
    return 0;
  }
  check(s.steps() >= 1 && s.steps() <= mission::max_steps);
  check(s.workspace.contains(s.start[0], s.start[1], s.start[2]));
  std::set<std::string> names;
  for (const auto& o : s.objects) check(names.insert(o.name).second);
  const std::string svg =
      vernacopter::viz::render_svg(s, std::vector<vernacopter::viz::labelled_path>{});
  for (char c : svg) {
    const auto u = static_cast<unsigned char>(c);
    check((u >= 0x20 && u != 0x7F) || c == '\t' || c == '\n' || c == '\r');
  }
  return 0;
}

}  // namespace fuzz_scenario
