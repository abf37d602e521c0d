// The offline translator's speed (issue 26: under 1 ms per command, median): the paper's two
// commands, the warehouse scene's command, a refusal, the whole of commands.tsv (time per
// command, averaged over the set), and the median time of one command over every row of the
// development sets (commands.tsv, dev.tsv to dev4.tsv, families.tsv: the held-back files are not
// read here).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "../tests/agent/translate_set.hpp"

namespace {

namespace tr = vernacopter::translate;
namespace mission = vernacopter::mission;
namespace ts = translate_set;

const std::filesystem::path root = std::filesystem::path(__FILE__).parent_path().parent_path();

const std::map<std::string, mission::scenario>& scenes() {
  static const auto s = ts::scenarios(root / "share/scenarios");
  return s;
}

void one(benchmark::State& state, const std::string& scene, const std::string& command) {
  const auto& s = scenes().at(scene);
  const std::string text = command.empty() ? s.command : command;
  for (auto _ : state) {
    tr::translation t = tr::translate(text, s);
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
  std::vector<std::pair<const mission::scenario*, std::string>> cases;
  for (const auto& r : rows) cases.emplace_back(&scenes().at(r.scenario), r.command);
  for (auto _ : state)
    for (const auto& [s, c] : cases) {
      tr::translation t = tr::translate(c, *s);
      benchmark::DoNotOptimize(t);
    }
  // items/s is commands per second; the time per command is its inverse.
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cases.size()));
  state.counters["commands"] = static_cast<double>(cases.size());
}

/// The median over all rows of one translation (each row timed as the best of 5 runs, so that
/// a scheduling hiccup of the shared machine does not count), in microseconds.
void median_per_command(benchmark::State& state) {
  std::vector<std::pair<const mission::scenario*, std::string>> cases;
  for (const char* f :
       {"commands.tsv", "dev.tsv", "dev2.tsv", "dev3.tsv", "dev4.tsv", "families.tsv"})
    for (const auto& r : ts::load(root / "tests/data/translate" / f))
      cases.emplace_back(&scenes().at(r.scenario), r.command);
  std::vector<double> us;
  for (auto _ : state) {
    us.clear();
    for (const auto& [s, c] : cases) {
      double best = 1e300;
      for (int k = 0; k < 5; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        tr::translation t = tr::translate(c, *s);
        benchmark::DoNotOptimize(t);
        const auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
      }
      us.push_back(best);
    }
  }
  std::sort(us.begin(), us.end());
  state.counters["commands"] = static_cast<double>(us.size());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p90_us"] = us[us.size() * 9 / 10];
  state.counters["max_us"] = us.back();
}

}  // namespace

BENCHMARK(median_per_command)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(paper_reach_avoid)->Unit(benchmark::kMicrosecond);
BENCHMARK(paper_treasure_hunt)->Unit(benchmark::kMicrosecond);
BENCHMARK(warehouse_command)->Unit(benchmark::kMicrosecond);
BENCHMARK(refusal)->Unit(benchmark::kMicrosecond);
BENCHMARK(test_set)->Unit(benchmark::kMillisecond);
