// A user's program that reads scenario files, linking vernacopter::json: the installed
// reach-avoid scene found by name, a spec parsed against it. Exit status 0 when it works.
#include <cstdio>
#include <filesystem>
#include <vector>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl.hpp>

int main(int argc, char** argv) {
  namespace mission = vernacopter::mission;
  namespace stl = vernacopter::stl;
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer_json SCENARIO_DIR\n");
    return 2;
  }
  const std::vector<std::filesystem::path> dirs{argv[1]};
  const mission::scenario s = mission::load_scenario(mission::find_scenario("reach_avoid", dirs));
  const stl::formula f = stl::parse("F[0,35] inside(goal) & G[0,35] outside(obstacle1)", s.scene());
  std::printf("%s: N = %d, %s, horizon %d\n", s.name.c_str(), s.steps(),
              stl::to_string(f, s.scene()).c_str(), stl::horizon(f));
  return s.steps() == 35 && stl::horizon(f) == 35 ? 0 : 1;
}
