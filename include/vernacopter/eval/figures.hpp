#pragma once
/// \file
/// The pictures of an evaluation from its trials and tables: the paper's figure (every path
/// over the scene, one panel per approach, failing trials marked: viz/trials_svg.hpp) and a
/// bar chart of the tables (ours with 95 % Wilson whiskers, the paper's beside them).
///
///     std::string svg = eval::paths_svg(scenario, trials);   // DIR/paths-SCENE.svg
///     std::string bars = eval::bars_svg(tables);              // DIR/bars.svg

#include <map>
#include <string>
#include <vector>

#include "../mission/scenario.hpp"
#include "../viz/trials_svg.hpp"
#include "report.hpp"

namespace vernacopter::eval {

/// The trials of `s` (by scenario name), one panel per approach in the tables' order.
inline std::string paths_svg(const mission::scenario& s, const std::vector<trial>& trials) {
  std::map<int, std::map<std::string, std::vector<const trial*>>> by;  // rank, approach
  for (const auto& t : trials)
    if (t.key.scenario == s.name)
      by[detail::approach_rank(t.key.approach)][t.key.approach].push_back(&t);
  std::vector<viz::trial_panel> panels;
  int total = 0;
  for (const auto& [rank, approaches] : by)
    for (const auto& [approach, ts] : approaches) {
      viz::trial_panel p;
      int pass = 0;
      for (const trial* t : ts) {
        p.trials.push_back({&t->path, t->goal_reaching && t->collision_free});
        pass += t->goal_reaching && t->collision_free;
      }
      p.title = approach + ": " + std::to_string(pass) + " of " + std::to_string(ts.size()) +
                " goal-reaching and collision-free";
      total += static_cast<int>(ts.size());
      panels.push_back(std::move(p));
    }
  return viz::render_trials_svg(s, panels,
                                s.title + " — " + std::to_string(total) + " trials, top view");
}

inline std::string bars_svg(const std::vector<table>& tables) {
  std::vector<viz::bar_group> groups;
  auto frac = [](int k, int n) { return n ? static_cast<double>(k) / n : 0.0; };
  for (const auto& tb : tables)
    for (const auto& r : tb.rows) {
      viz::bar_group g{tb.scenario + "\n" + r.approach, {}};
      if (r.trials > 0) {
        const interval a = wilson(r.goal_reaching, r.trials),
                       b = wilson(r.collision_free, r.trials);
        g.bars.push_back({"goal-reaching (ours)", frac(r.goal_reaching, r.trials),
                          std::pair{a.low, a.high}, "#1f5fbf"});
        g.bars.push_back({"collision-free (ours)", frac(r.collision_free, r.trials),
                          std::pair{b.low, b.high}, "#2ca02c"});
      }
      if (r.paper) {
        g.bars.push_back({"goal-reaching (paper)", frac(r.paper->goal_reaching, r.paper->trials),
                          std::nullopt, "#9ab7e6"});
        g.bars.push_back({"collision-free (paper)", frac(r.paper->collision_free, r.paper->trials),
                          std::nullopt, "#a6d9a6"});
      }
      groups.push_back(std::move(g));
    }
  return viz::render_bar_chart(groups, "Goal-reaching and collision-free trials");
}

}  // namespace vernacopter::eval
