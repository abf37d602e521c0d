// Planner figures for the paper's scenarios with the specifications GPT-4o wrote
// (tests/data/specs/): size of our encoding next to stlpy's standard one (a binary per
// predicate and step), and the time to the first verified plan and its cost. Wall-clock
// figures; run on an idle machine (benchmarks/run_plan.sh also runs cbc and HiGHS on the same
// exported models).
//
//   bench_plan --benchmark_filter=encoding      sizes only (fast)
//   bench_plan                                  sizes, first plan, default 10 s plan
//
// The alarm: after the runs, each paper spec's first plan (the median of its repetitions) is
// held against the figures recorded in benchmarks/plan_first_plans.tsv (the one place they
// are written; benchmarks/README.md cites it), and a line starting "WARNING" is printed for
// one more than 25 % slower: by CPU seconds of the solve always, by wall clock only when the
// load average is below 1.5 (under load the wall clock says more of the machine than of us).
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/mission/task_check.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/stl/parse.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace plan = vernacopter::plan;
namespace mission = vernacopter::mission;
namespace stl = vernacopter::stl;
namespace fs = std::filesystem;

namespace {

// The source tree, for the scenarios and the spec fixtures (Ninja passes absolute paths).
const fs::path source_dir = fs::path(__FILE__).parent_path().parent_path();

struct instance {
  mission::scenario scenario;
  stl::formula spec;
};

/// `name` is a spec fixture of tests/data/specs/; its scenario is the name without the last
/// `_` part (treasure_hunt_until: the treasure hunt, the door as an until).
instance load(const std::string& name) {
  instance i;
  const std::string scene = name.substr(0, name.rfind('_'));
  i.scenario = mission::load_scenario(source_dir / "share" / "scenarios" / (scene + ".json"));
  std::ifstream in(source_dir / "tests" / "data" / "specs" / (name + ".txt"));
  std::stringstream text;
  text << in.rdbuf();
  i.spec = stl::parse(text.str(), i.scenario.scene());
  return i;
}

/// stlpy's standard encoding: one binary per predicate and step of every top-level window.
int stlpy_binaries(const stl::formula& f) {
  int n = 0;
  for (const auto& c : plan::conjuncts_of(f))
    c.visit([&](const auto& node) {
      using T = std::decay_t<decltype(node)>;
      if constexpr (std::is_same_v<T, stl::nodes::always<stl::formula>> ||
                    std::is_same_v<T, stl::nodes::eventually<stl::formula>>)
        n += stl::predicate_count(node.child) * (node.window.width() + 1);
    });
  return n;
}

void encoding(benchmark::State& state, const std::string& name, bool logarithmic) {
  const instance in = load(name);
  plan::options o;
  if (logarithmic) o.disjunctions = vernacopter::encode::disjunction_encoding::logarithmic;
  plan::problem p;
  for (auto _ : state) {
    p = plan::build_problem(in.scenario, in.spec, o);
    benchmark::DoNotOptimize(p.model.num_rows());
  }
  state.counters["binaries"] = p.model.num_integer();
  state.counters["rows"] = p.model.num_rows();
  state.counters["columns"] = p.model.num_variables();
  state.counters["stlpy_binaries"] = stlpy_binaries(in.spec);
}

/// Per spec, each first-plan repetition's (wall seconds to the first plan, CPU seconds of
/// the solve), for the alarm.
std::map<std::string, std::vector<std::pair<double, double>>>& first_plans() {
  static std::map<std::string, std::vector<std::pair<double, double>>> m;
  return m;
}

void planning(benchmark::State& state, const std::string& name, bool first_plan_only) {
  const instance in = load(name);
  plan::options o;
  o.first_plan_only = first_plan_only;
  o.time_limit = first_plan_only ? 120 : 10;
  plan::result r;
  double cpu = 0;
  for (auto _ : state) {
    const std::clock_t c0 = std::clock();
    r = plan::solve(in.scenario, in.spec, o);
    cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    benchmark::DoNotOptimize(r.states.data());  // a pointer: DoNotOptimize on a double lvalue
                                                // garbles it with some benchmark versions
  }
  state.counters["cpu_s"] = cpu;
  if (first_plan_only)
    first_plans()[name].emplace_back(
        r.status == plan::status::satisfied ? r.stats.first_plan_seconds : 1e9, cpu);
  const auto t =
      r.has_plan() ? mission::check_tasks(r.path(), in.scenario) : mission::task_report{};
  state.counters["satisfied"] = r.status == plan::status::satisfied;
  state.counters["first_plan_s"] = r.stats.first_plan_seconds;
  state.counters["total_s"] = r.stats.seconds;
  state.counters["robustness"] = r.robustness;
  state.counters["l1_cost"] = r.stats.milp_objective;
  state.counters["sum_a2"] = r.quadratic_cost;
  state.counters["gap"] = r.stats.gap;
  state.counters["lazy_rounds"] = r.stats.lazy_rounds;
  state.counters["goal_reaching"] = t.goal_reaching;
  state.counters["collision_free"] = t.collision_free;
}

BENCHMARK_CAPTURE(encoding, reach_avoid_standard, "reach_avoid_gpt4o", false);
BENCHMARK_CAPTURE(encoding, reach_avoid_logarithmic, "reach_avoid_gpt4o", true);
BENCHMARK_CAPTURE(encoding, treasure_hunt_standard, "treasure_hunt_gpt4o", false);
BENCHMARK_CAPTURE(encoding, treasure_hunt_logarithmic, "treasure_hunt_gpt4o", true);
BENCHMARK_CAPTURE(encoding, treasure_hunt_until_standard, "treasure_hunt_until", false);
// Single solves, repeated: the first plan is the figure the targets name.
#define VERNACOPTER_PLAN_BENCH(label, spec, first) \
  BENCHMARK_CAPTURE(planning, label, spec, first)  \
      ->Iterations(1)                              \
      ->Repetitions(3)                             \
      ->Unit(benchmark::kSecond)
VERNACOPTER_PLAN_BENCH(reach_avoid_first_plan, "reach_avoid_gpt4o", true);
VERNACOPTER_PLAN_BENCH(treasure_hunt_first_plan, "treasure_hunt_gpt4o", true);
VERNACOPTER_PLAN_BENCH(treasure_hunt_until_first_plan, "treasure_hunt_until", true);
VERNACOPTER_PLAN_BENCH(reach_avoid_10s, "reach_avoid_gpt4o", false);
VERNACOPTER_PLAN_BENCH(treasure_hunt_10s, "treasure_hunt_gpt4o", false);
VERNACOPTER_PLAN_BENCH(treasure_hunt_until_10s, "treasure_hunt_until", false);

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The alarm (see the file comment). Returns the number of warnings.
int first_plan_alarm() {
  const fs::path file = source_dir / "benchmarks" / "plan_first_plans.tsv";
  std::ifstream in(file);
  if (!in) {
    std::printf("WARNING: %s unreadable: no figures to hold the first plans against\n",
                file.c_str());
    return 1;
  }
  double load = -1;
  getloadavg(&load, 1);
  const bool judge_wall = load >= 0 && load < 1.5;
  std::printf("\nFirst plans against %s (load average %.2f%s):\n", file.c_str(), load,
              judge_wall ? "" : ", wall clock not judged");
  int warnings = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string spec;
    double wall_rec = 0, cpu_rec = 0;
    if (!(row >> spec >> wall_rec >> cpu_rec)) {
      std::printf("WARNING: %s: a line that is not 'spec wall_s cpu_s ...': %s\n", file.c_str(),
                  line.c_str());
      ++warnings;
      continue;
    }
    const auto it = first_plans().find(spec);
    if (it == first_plans().end()) continue;  // not run (--benchmark_filter)
    std::vector<double> wall, cpu;
    for (const auto& [w, c] : it->second) wall.push_back(w), cpu.push_back(c);
    const double w = median(wall), c = median(cpu);
    const bool slow_cpu = c > 1.25 * cpu_rec, slow_wall = judge_wall && w > 1.25 * wall_rec;
    std::printf("%s%s: first plan %.3g s wall (recorded %.3g), solve %.3g CPU s (recorded %.3g)",
                slow_cpu || slow_wall ? "WARNING: first plan slower than recorded: " : "  ",
                spec.c_str(), w, wall_rec, c, cpu_rec);
    if (slow_cpu) std::printf(", CPU +%.0f %%", 100 * (c / cpu_rec - 1));
    if (slow_wall) std::printf(", wall +%.0f %%", 100 * (w / wall_rec - 1));
    std::printf("\n");
    warnings += slow_cpu || slow_wall;
  }
  return warnings;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  first_plan_alarm();  // a warning, not a failure: a benchmark, not a test
  return 0;
}
