// The offline translator's speed (issue: under 1 ms per command): the paper's two commands,
// the warehouse scene's command, a refusal, and the whole test set of
// tests/data/translate/commands.tsv (time per command, averaged over the set).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "../tests/agent/translate_set.hpp"

namespace {

namespace agent = vernacopter::agent;
namespace plan = vernacopter::plan;
namespace ts = translate_set;

const std::filesystem::path root = std::filesystem::path(__FILE__).parent_path().parent_path();

const std::map<std::string, plan::scenario>& scenes() {
  static const auto s = ts::scenarios(root / "share/scenarios");
  return s;
}

void one(benchmark::State& state, const std::string& scene, const std::string& command) {
  const auto& s = scenes().at(scene);
  const std::string text = command.empty() ? s.command : command;
  for (auto _ : state) {
    agent::translation t = agent::translate(text, s);
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(state.iterations());
}

void paper_reach_avoid(benchmark::State& state) {
  one(state, "reach_avoid", "");
}
void paper_treasure_hunt(benchmark::State& state) {
  one(state, "treasure_hunt", "");
}
void warehouse_command(benchmark::State& state) {
  one(state, "warehouse", "");
}
void refusal(benchmark::State& state) {
  one(state, "treasure_hunt",
      "Do a backflip over the west wall, then land on the roof and be quick about it.");
}

void test_set(benchmark::State& state) {
  const auto rows = ts::load(root / "tests/data/translate/commands.tsv");
  std::vector<std::pair<const plan::scenario*, std::string>> cases;
  for (const auto& r : rows) cases.emplace_back(&scenes().at(r.scenario), r.command);
  for (auto _ : state)
    for (const auto& [s, c] : cases) {
      agent::translation t = agent::translate(c, *s);
      benchmark::DoNotOptimize(t);
    }
  // items/s is commands per second; the time per command is its inverse.
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cases.size()));
  state.counters["commands"] = static_cast<double>(cases.size());
}

}  // namespace

BENCHMARK(paper_reach_avoid)->Unit(benchmark::kMicrosecond);
BENCHMARK(paper_treasure_hunt)->Unit(benchmark::kMicrosecond);
BENCHMARK(warehouse_command)->Unit(benchmark::kMicrosecond);
BENCHMARK(refusal)->Unit(benchmark::kMicrosecond);
BENCHMARK(test_set)->Unit(benchmark::kMillisecond);
