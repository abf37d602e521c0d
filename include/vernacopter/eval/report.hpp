#pragma once
/// \file
/// The paper's tables from trial records (trial.hpp): one table per scene, one row per
/// approach, with goal-reaching and collision-free counts, percentages and 95 % Wilson
/// intervals (wilson.hpp), the paper's own figures beside them for its two scenes
/// (paper.hpp), the original's sample-only check on the same paths, the status breakdown and
/// the mean number of model calls per trial.
///
///     std::vector<eval::trial> ts = ...;              // read_trial of every line
///     auto tables = eval::aggregate(ts);
///     std::cout << eval::markdown(tables);            // also DIR/report.md
///     std::cout << eval::to_json(tables).dump();      // --json
///
/// "Success" is ours: status satisfied, goal-reaching and collision-free along the path
/// (task_check.hpp). A `relaxed` trial (an offered relaxation flown) counts in its row's
/// trials and its status column only, never in goal-reaching, collision-free or the checks of
/// its path: it flew another task. Rows come in the order vernacopter, conventional, then any
/// other; scenes in name order. An approach of the paper that was not run still gets its row, with
/// the paper's figures only.

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "../text/number.hpp"
#include "../text/table.hpp"
#include "paper.hpp"
#include "trial.hpp"
#include "wilson.hpp"

namespace vernacopter::eval {

/// Every status a run can end with is listed in the breakdown, in the order of
/// agent::run_status_names. `relaxed` (an offered relaxation flown, agent/run_record.hpp) is
/// counted apart, never as a success.

struct row {
  std::string approach;
  int trials = 0;
  int goal_reaching = 0, collision_free = 0, success = 0;
  int with_path = 0;  ///< trials with a path, on which the original's check ran
  int original_goal_reaching = 0, original_collision_free = 0, original_success = 0;
  int recorded = 0, recorded_success = 0;  ///< replayed recordings' own flags
  int flown = 0, flown_goal_reaching = 0, flown_collision_free = 0;
  std::map<std::string, int> status_counts;
  long calls = 0;
  std::optional<paper_figure> paper;
  double mean_calls() const { return trials ? static_cast<double>(calls) / trials : 0.0; }
};

struct table {
  std::string scenario;
  std::vector<row> rows;
};

namespace detail {

/// Where rows of approach `a` go: in agent::approach_names' order, unknown names last.
inline int approach_rank(std::string_view a) {
  const auto ap = agent::parse_approach(a);
  return ap ? static_cast<int>(*ap) : static_cast<int>(agent::approach_names.size());
}

inline std::string percent(int k, int n) {
  if (n == 0) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d/%d (%.0f %%)", k, n, 100.0 * k / n);
  return buf;
}

inline std::string ci_text(int k, int n) {
  if (n == 0) return "—";
  const interval ci = wilson(k, n);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f–%.0f %%", 100 * ci.low, 100 * ci.high);
  return buf;
}

}  // namespace detail

inline std::vector<table> aggregate(const std::vector<trial>& trials) {
  std::map<std::string, std::map<std::string, row>> by;
  for (const auto& t : trials) {
    row& r = by[t.key.scenario][t.key.approach];
    r.approach = t.key.approach;
    ++r.trials;
    ++r.status_counts[t.status];
    r.calls += t.llm_calls;
    // A relaxed trial flew another task than the one asked: its path says nothing of how the
    // task as given was met, so it is counted in its status column only.
    if (t.status == "relaxed") continue;
    r.goal_reaching += t.goal_reaching;
    r.collision_free += t.collision_free;
    r.success += t.success();
    if (t.original_check) {
      ++r.with_path;
      r.original_goal_reaching += t.original_check->goal_reaching;
      r.original_collision_free += t.original_check->collision_free;
      r.original_success += t.original_check->success();
    }
    if (t.recorded_original) {
      ++r.recorded;
      r.recorded_success += *t.recorded_original;
    }
    if (t.flown_goal_reaching && t.flown_collision_free) {
      ++r.flown;
      r.flown_goal_reaching += *t.flown_goal_reaching;
      r.flown_collision_free += *t.flown_collision_free;
    }
  }
  std::vector<table> out;
  for (auto& [scenario, rows] : by) {
    table tb{scenario, {}};
    for (auto& [approach, r] : rows) {
      r.paper = paper_figures(scenario, approach);
      tb.rows.push_back(r);
    }
    for (const auto& f : paper_table)
      if (f.scenario == scenario && !rows.count(std::string(f.approach))) {
        row r;
        r.approach = std::string(f.approach);
        r.paper = f;
        tb.rows.push_back(r);
      }
    std::stable_sort(tb.rows.begin(), tb.rows.end(), [](const row& a, const row& b) {
      return detail::approach_rank(a.approach) < detail::approach_rank(b.approach);
    });
    out.push_back(std::move(tb));
  }
  return out;
}

/// The tables laid out as text: per scenario, the results (under the scenario's name) and
/// the run statuses; markdown() and report_html() render this one layout.
inline std::vector<text::table> layout(const std::vector<table>& tables) {
  using detail::ci_text;
  using detail::percent;
  std::vector<text::table> out;
  for (const auto& tb : tables) {
    bool recorded = false, flown = false;
    for (const auto& r : tb.rows) {
      recorded = recorded || r.recorded > 0;
      flown = flown || r.flown > 0;
    }
    text::table res{tb.scenario,
                    {"approach", "trials", "goal-reaching", "95 % CI", "collision-free", "95 % CI",
                     "both", "original's check (samples)"},
                    {},
                    {}};
    if (recorded) res.header.push_back("recorded original");
    if (flown) {
      res.header.push_back("flown goal-reaching");
      res.header.push_back("flown collision-free");
    }
    res.header.push_back("paper: goal-reaching");
    res.header.push_back("paper: collision-free");
    res.right.assign(res.header.size(), true);
    res.right[0] = false;
    for (const auto& r : tb.rows) {
      std::vector<std::string> c{r.approach};
      const std::size_t measured = res.header.size() - 3;  // the columns before the paper's
      if (r.trials == 0) {
        c.push_back("not run");
      } else {
        c.insert(c.end(), {std::to_string(r.trials), percent(r.goal_reaching, r.trials),
                           ci_text(r.goal_reaching, r.trials), percent(r.collision_free, r.trials),
                           ci_text(r.collision_free, r.trials), percent(r.success, r.trials),
                           percent(r.original_success, r.trials)});
        if (recorded) c.push_back(percent(r.recorded_success, r.recorded));
        if (flown) {
          c.push_back(percent(r.flown_goal_reaching, r.flown));
          c.push_back(percent(r.flown_collision_free, r.flown));
        }
      }
      c.resize(measured + 1);
      if (r.paper) {
        c.push_back(percent(r.paper->goal_reaching, r.paper->trials));
        c.push_back(percent(r.paper->collision_free, r.paper->trials));
      }
      res.rows.push_back(std::move(c));
    }
    text::table status{"", {"approach"}, {false}, {}};
    for (const auto& st : agent::run_status_names) {
      std::string name(st.name);
      std::replace(name.begin(), name.end(), '_', ' ');  // "invalid spec", as people read it
      status.header.push_back(std::move(name));
    }
    status.header.push_back("model calls per trial");
    status.right.resize(status.header.size(), true);
    for (const auto& r : tb.rows) {
      if (r.trials == 0) continue;
      std::vector<std::string> c{r.approach};
      for (const auto& st : agent::run_status_names) {
        auto it = r.status_counts.find(std::string(st.name));
        c.push_back(std::to_string(it == r.status_counts.end() ? 0 : it->second));
      }
      c.push_back(text::format_fixed(r.mean_calls(), 2));
      status.rows.push_back(std::move(c));
    }
    out.push_back(std::move(res));
    out.push_back(std::move(status));
  }
  return out;
}

/// The tables as Markdown (see the file comment).
inline std::string markdown(const std::vector<table>& tables) {
  return text::markdown(layout(tables));
}

inline nlohmann::json to_json(const std::vector<table>& tables) {
  auto count = [](int k, int n) {
    const interval ci = wilson(k, n);
    return nlohmann::json{{"count", k},
                          {"trials", n},
                          {"fraction", n ? nlohmann::json(static_cast<double>(k) / n) : nullptr},
                          {"ci95", {ci.low, ci.high}}};
  };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& tb : tables) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : tb.rows) {
      nlohmann::json j = {{"approach", r.approach}, {"trials", r.trials}};
      if (r.trials > 0) {
        j["goal_reaching"] = count(r.goal_reaching, r.trials);
        j["collision_free"] = count(r.collision_free, r.trials);
        j["success"] = count(r.success, r.trials);
        j["original_check"] = {{"with_path", r.with_path},
                               {"goal_reaching", r.original_goal_reaching},
                               {"collision_free", r.original_collision_free},
                               {"success", r.original_success}};
        if (r.recorded)
          j["recorded_original"] = {{"trials", r.recorded}, {"success", r.recorded_success}};
        if (r.flown)
          j["flown"] = {{"trials", r.flown},
                        {"goal_reaching", r.flown_goal_reaching},
                        {"collision_free", r.flown_collision_free}};
        nlohmann::json st = nlohmann::json::object();
        for (const auto& s : agent::run_status_names) {
          auto it = r.status_counts.find(std::string(s.name));
          st[std::string(s.name)] = it == r.status_counts.end() ? 0 : it->second;
        }
        j["statuses"] = st;
        j["mean_calls"] = r.mean_calls();
      }
      if (r.paper)
        j["paper"] = {{"trials", r.paper->trials},
                      {"goal_reaching", r.paper->goal_reaching},
                      {"collision_free", r.paper->collision_free}};
      rows.push_back(std::move(j));
    }
    out.push_back({{"scenario", tb.scenario}, {"rows", std::move(rows)}});
  }
  return out;
}

}  // namespace vernacopter::eval
