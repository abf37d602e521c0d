#pragma once
/// \file
/// The JSON form of the planner's answers, as `vernacopter solve --json`, `simulate --json`
/// and the Python module give them: a result (status, figures, with a plan its task checks,
/// the path in words and the waypoints; without one its diagnosis), a diagnosis, and the ranked
/// relaxations of a spec without a plan. Every field of a result is present whatever happened,
/// so that scripts need no special cases.
///
///     nlohmann::json out = plan::unplanned_json(sc);   // status error until it plans
///     const auto rep = plan::add_result_json(out, r, sc);
///
/// Numbers that JSON cannot hold (NaN, infinities) are null (io/json.hpp). Needs nlohmann/json
/// (CMake target vernacopter::json).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "../io/json.hpp"
#include "../mission/path_analysis.hpp"
#include "../mission/scenario.hpp"
#include "../mission/task_check.hpp"
#include "../stl/print_scene.hpp"
#include "diagnosis.hpp"
#include "relax.hpp"
#include "result.hpp"

namespace vernacopter::plan {

/// The fields of a run that has not planned yet (status error until it does).
inline nlohmann::json unplanned_json(const mission::scenario& sc) {
  return {{"scenario", sc.name},    {"status", "error"},
          {"message", ""},          {"robustness", nullptr},
          {"goal_reaching", false}, {"collision_free", false},
          {"binaries", 0},          {"rows", 0},
          {"columns", 0},           {"solve_seconds", 0.0},
          {"path_analysis", ""},    {"waypoints", nlohmann::json::array()}};
}

inline nlohmann::json to_json(const diagnosis& d) {
  nlohmann::json dj;
  dj["conjuncts"] = d.conjuncts;
  dj["conflict"] = d.conflict;
  dj["culprits"] = d.culprits;
  dj["window_fixes"] = nlohmann::json::array();
  for (const auto& fix : d.window_fixes)
    dj["window_fixes"].push_back({{"conjunct", fix.conjunct},
                                  {"end", fix.end},
                                  {"seconds", fix.seconds},
                                  {"whole", fix.whole}});
  dj["complete"] = d.complete;
  dj["text"] = d.text;
  return dj;
}

/// The offers of `rr`, best first, with their formulas in `sc`'s object names.
inline nlohmann::json to_json(const relaxation_report& rr, const mission::scenario& sc) {
  nlohmann::json out = nlohmann::json::array();
  const stl::scene scene = sc.scene();
  for (const auto& x : rr.offers)
    out.push_back({{"kind", std::string(to_string(x.kind))},
                   {"description", x.description},
                   {"formula", stl::to_string(x.formula, scene)},
                   {"conjuncts", x.conjuncts},
                   {"change", x.change},
                   {"unit", x.unit},
                   {"safety", x.safety},
                   {"effort", io::num(x.plan.effort)},
                   {"robustness", io::num(x.plan.robustness)}});
  return out;
}

/// A plan's path with its analysis and task checks, computed once for the JSON and the text.
struct result_report {
  mission::path path;
  mission::path_analysis analysis;
  mission::task_report tasks;
};

/// Adds what `r` says to `out`: status, figures, and with a plan the task checks, the path in
/// words and the waypoints (returned too); without one the diagnosis, if there is one.
inline std::optional<result_report> add_result_json(nlohmann::json& out, const result& r,
                                                    const mission::scenario& sc) {
  using io::num;
  const auto& st = r.stats;
  out["status"] = std::string(to_string(r.status));
  out["message"] = r.message;
  out["robustness"] = num(r.robustness);
  out["binaries"] = st.binaries;
  out["rows"] = st.rows;
  out["columns"] = st.columns;
  out["nodes"] = st.nodes;
  out["gap"] = num(st.gap);
  out["first_plan_seconds"] = num(st.first_plan_seconds);
  out["solve_seconds"] = st.seconds;
  out["last_improvement_seconds"] = num(st.last_improvement_seconds);
  out["stopped_stale"] = st.stopped_stale;
  out["polished"] = st.polished;
  out["effort"] = num(r.effort);
  out["quadratic_cost"] = num(r.quadratic_cost);
  if (!r.has_plan()) {
    if (r.diagnosis) out["diagnosis"] = to_json(*r.diagnosis);
    return std::nullopt;
  }
  result_report rep{r.path(), {}, {}};
  rep.analysis = mission::analyze_path(rep.path, sc);
  rep.tasks = mission::check_tasks(rep.path, sc);
  out["goal_reaching"] = rep.tasks.goal_reaching;
  out["collision_free"] = rep.tasks.collision_free;
  out["task_problems"] = rep.tasks.problems;
  out["path_analysis"] = rep.analysis.text();
  auto& w = out["waypoints"];
  auto& v = out["velocities"];
  for (Eigen::Index k = 0; k < r.states.cols(); ++k) {
    w.push_back({static_cast<double>(k) * r.dt, r.states(0, k), r.states(1, k), r.states(2, k)});
    v.push_back({r.states(3, k), r.states(4, k), r.states(5, k)});
  }
  return rep;
}

}  // namespace vernacopter::plan
