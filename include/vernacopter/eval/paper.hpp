#pragma once
/// \file
/// The paper's own figures (van de Laar et al., VernaCopter, its table of results), as
/// data beside which `vernacopter eval` prints ours for the two paper scenes: 50 one-shot
/// trials per scene and planner; the conventional planner (the model writes the waypoints)
/// had 45 usable reach-avoid trials.
///
///     if (auto f = eval::paper_figures("treasure_hunt", "conventional")) // 2/50 and 26/50
///       std::cout << f->goal_reaching << "/" << f->trials << '\n';

#include <array>
#include <optional>
#include <string_view>

namespace vernacopter::eval {

struct paper_figure {
  std::string_view scenario, approach;
  int trials = 0;
  int goal_reaching = 0;
  int collision_free = 0;
};

inline constexpr std::array<paper_figure, 4> paper_table = {{
    {"reach_avoid", "vernacopter", 50, 50, 50},
    {"reach_avoid", "conventional", 45, 23, 16},
    {"treasure_hunt", "vernacopter", 50, 50, 50},
    {"treasure_hunt", "conventional", 50, 2, 26},
}};

/// The paper's row for a scene (by scenario name) and approach, or nothing.
constexpr std::optional<paper_figure> paper_figures(std::string_view scenario,
                                                    std::string_view approach) {
  for (const auto& f : paper_table)
    if (f.scenario == scenario && f.approach == approach) return f;
  return std::nullopt;
}

}  // namespace vernacopter::eval
