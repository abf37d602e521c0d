// The VernaCopter agent loop in a few lines: a chat backend chosen from the environment, one
// command planned in a scenario through the planning assistant, the syntax checker and the
// semantic checker, and the plan printed.
//
//     example_agent_loop [SCENARIO [COMMAND]]
//
// Backend: an OpenAI-compatible server when OPENAI_BASE_URL or OPENAI_API_KEY is set (OpenAI,
// or a local Ollama / llama.cpp / vLLM server, see the README), otherwise the offline
// translator. SCENARIO is a name under share/scenarios or a JSON file (default reach_avoid);
// COMMAND defaults to the scenario's own task.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <vernacopter/agent/loop.hpp>
#include <vernacopter/agent/offline_backend.hpp>
#include <vernacopter/agent/openai.hpp>
#include <vernacopter/mission/scenario_json.hpp>

namespace agent = vernacopter::agent;
namespace mission = vernacopter::mission;

namespace {

// Where the scenarios and prompts are: the environment, else the source tree this was built from.
std::filesystem::path share_dir() {
  if (const char* d = std::getenv("VERNACOPTER_SHARE_DIR"); d && *d) return d;
  return VERNACOPTER_EXAMPLE_SHARE_DIR;
}

}  // namespace

int main(int argc, char** argv) try {
  const std::vector<std::filesystem::path> dirs{share_dir() / "scenarios"};
  const mission::scenario s =
      mission::load_scenario(mission::find_scenario(argc > 1 ? argv[1] : "reach_avoid", dirs));
  const std::string command = argc > 2 ? argv[2] : s.command;

  // The backend: a chat server if the environment names one, else the offline translator.
  std::unique_ptr<agent::backend> backend;
  auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
  };
  if (set("OPENAI_BASE_URL") || set("OPENAI_API_KEY"))
    backend = std::make_unique<agent::openai_backend>(agent::openai_config::from_environment());
  else
    backend = std::make_unique<agent::offline_backend>(s);

  agent::run_config config;  // both checkers, at most 5 rounds each, seconds in specs
  config.prompts = agent::load_prompts(share_dir() / "vernacopter" / "prompts");
  if (const char* m = std::getenv("OPENAI_MODEL"); m && *m) config.chat.model = m;
  config.planner.time_limit = 10;
  config.log = &std::cout;  // the assistant's replies, specs, planner and checker results

  const agent::run_record r = agent::run(config, *backend, s, command);

  std::cout << "\nbackend: " << r.backend << ", status: " << agent::to_string(r.status) << '\n';
  if (r.status != agent::run_status::satisfied) {
    std::cout << r.reason << '\n';
    return 1;
  }
  std::cout << "spec: " << r.formula << "\nrobustness: " << r.robustness << '\n'
            << r.path_analysis << "goal-reaching: " << (r.goal_reaching ? "yes" : "no")
            << ", collision-free: " << (r.collision_free ? "yes" : "no") << '\n';
  for (const auto& w : r.path)  // the timed waypoints a controller would track
    std::cout << "  t = " << w.t << " s: (" << w.p[0] << ", " << w.p[1] << ", " << w.p[2] << ")\n";
  return r.success() ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "example_agent_loop: " << e.what() << '\n';
  return 2;
}
