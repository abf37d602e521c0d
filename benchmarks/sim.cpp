// Flight simulation figures (sim/simulate.hpp): the time to fly and judge the paper's plans
// (RK4 at 240 Hz, control at 48 Hz, task checks on the 240 Hz path, robustness at the plan's
// samples), and the tracking error of the three ways to fly them as counters:
//   ff        the plan at its own timing with velocity and acceleration feed-forward (default)
//   no_ff     the same with position targets only
//   original  the original VernaCopter's playback: one target per 48 Hz control step, i.e. the
//             plan 5.6x faster than planned, position targets only, no smoothing
// The plans are each scene's first plan of its GPT-4o spec (tests/data/specs/), polished,
// planned once before timing.
//
//   bench_sim                                   all
//   bench_sim --benchmark_filter=treasure_hunt/ff
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/stl/parse.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace plan = vernacopter::plan;
namespace mission = vernacopter::mission;
namespace sim = vernacopter::sim;
namespace stl = vernacopter::stl;
namespace fs = std::filesystem;

namespace {

const fs::path source_dir = fs::path(__FILE__).parent_path().parent_path();

struct planned {
  mission::scenario sc;
  stl::formula spec;
  plan::result r;
};

const planned& scene(const std::string& name) {
  static std::map<std::string, planned> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  planned p;
  p.sc = mission::load_scenario(source_dir / "share" / "scenarios" / (name + ".json"));
  std::ifstream in(source_dir / "tests" / "data" / "specs" / (name + "_gpt4o.txt"));
  std::stringstream text;
  text << in.rdbuf();
  p.spec = stl::parse(text.str(), p.sc.scene());
  plan::options o;
  o.first_plan_only = true;
  o.time_limit = 60;
  p.r = plan::solve(p.sc, p.spec, o);
  if (p.r.status != plan::status::satisfied) throw std::runtime_error(name + ": no plan");
  return cache.emplace(name, std::move(p)).first->second;
}

sim::options mode(const std::string& m) {
  sim::options o;
  if (m != "ff") o.feed_forward = false;
  if (m == "original") {
    o.time_scale = 5.6;
    o.smoothing = 0;
  }
  return o;
}

void fly(benchmark::State& state, const std::string& name, const std::string& m) {
  const planned& p = scene(name);
  const sim::options o = mode(m);
  sim::flight f;
  for (auto _ : state) {
    f = sim::simulate(p.sc, p.r, p.spec, o);
    benchmark::DoNotOptimize(f.error.max);
  }
  state.counters["sim_s"] = f.sim_seconds;
  state.counters["steps"] = static_cast<double>(f.samples.size() - 1);
  state.counters["max_err_m"] = f.error.max;
  state.counters["rms_err_m"] = f.error.rms;
  state.counters["flown_rho"] = f.flown_robustness;
  state.counters["goal"] = f.flown_tasks.goal_reaching;
  state.counters["no_collision"] = f.flown_tasks.collision_free;
  state.counters["broken"] = static_cast<double>(f.broken.size());
}

}  // namespace

BENCHMARK_CAPTURE(fly, treasure_hunt / ff, "treasure_hunt", "ff")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fly, treasure_hunt / no_ff, "treasure_hunt", "no_ff")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fly, treasure_hunt / original, "treasure_hunt", "original")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fly, reach_avoid / ff, "reach_avoid", "ff")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fly, reach_avoid / no_ff, "reach_avoid", "no_ff")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fly, reach_avoid / original, "reach_avoid", "original")
    ->Unit(benchmark::kMillisecond);
