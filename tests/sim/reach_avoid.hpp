#pragma once
// The reach-avoid paper scene and its GPT-4o specification, for the flight tests of tests/sim/.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/parse.hpp>

namespace vernacopter::test::paper_reach_avoid {

inline mission::scenario scene() {
  return mission::load_scenario(std::filesystem::path(VERNACOPTER_SHARE_DIR) / "scenarios" /
                                "reach_avoid.json");
}

inline stl::formula gpt4o_spec(const mission::scenario& sc) {
  std::ifstream in(std::filesystem::path(VERNACOPTER_TEST_DATA_DIR) / "specs" /
                   "reach_avoid_gpt4o.txt");
  std::stringstream text;
  text << in.rdbuf();
  return stl::parse(text.str(), sc.scene());
}

}  // namespace vernacopter::test::paper_reach_avoid
