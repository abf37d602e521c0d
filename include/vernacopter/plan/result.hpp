#pragma once
/// \file
/// What the planner (planner.hpp) answers: the status, the plan (states, accelerations, its
/// independently evaluated robustness and costs) and the figures of the run.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../milp/result.hpp"
#include "../mission/path.hpp"
#include "../text/names.hpp"
#include "diagnosis.hpp"

namespace vernacopter::plan {

using namespace mission;  // the scenes, paths and checks the planner works on

/// satisfied: a plan whose independently evaluated robustness is ≥ 0. infeasible: the solver
/// proved that no plan exists (see result::diagnosis). limit: the time limit passed before any
/// plan was found. invalid_spec: the specification does not fit the scenario (its horizon is
/// longer than the plan, say). unverified: the solver returned a plan that fails the
/// independent check (a numerical failure; the plan is still in the result for inspection).
/// error: the solver failed (result::message says how).
enum class status { satisfied, infeasible, limit, invalid_spec, unverified, error };

inline constexpr text::name_table<status, 6> status_names{{{status::satisfied, "satisfied"},
                                                           {status::infeasible, "infeasible"},
                                                           {status::limit, "limit"},
                                                           {status::invalid_spec, "invalid_spec"},
                                                           {status::unverified, "unverified"},
                                                           {status::error, "error"}}};

constexpr std::string_view to_string(status s) {
  return text::name_of(status_names, s);
}

/// Figures of one planning run.
struct solver_stats {
  int rows = 0;
  int columns = 0;
  int binaries = 0;  ///< integer columns of the model (all from the encoding)
  std::size_t nonzeros = 0;
  double largest_big_m = 0;  ///< the largest M of the encoding
  long nodes = 0;            ///< branch-and-bound nodes
  long lp_iterations = 0;
  milp::status milp_status = milp::status::error;
  double milp_seconds = 0;
  double first_plan_seconds = std::numeric_limits<double>::quiet_NaN();
  /// When the last better plan was found (the first plan, if none improved on it).
  double last_improvement_seconds = std::numeric_limits<double>::quiet_NaN();
  bool stopped_stale = false;  ///< the search stopped early: its plan had stopped improving
  double gap = std::numeric_limits<double>::infinity();  ///< of the L1 objective
  double milp_objective = std::numeric_limits<double>::quiet_NaN();
  double milp_bound = std::numeric_limits<double>::quiet_NaN();
  bool polished = false;  ///< the returned path is the QP polish's
  double polish_seconds = 0;
  int lazy_rounds = 0;  ///< relaxations solved by lazy avoidance (0 if not used)
  double seconds = 0;   ///< the whole solve() call, diagnosis included
};

struct result {
  plan::status status = status::error;
  std::string message;  ///< what went wrong, for every status but satisfied
  double dt = 0;
  int steps = 0;                  ///< N
  Eigen::MatrixXd states;         ///< 6 × (N+1): x y z vx vy vz per sample; empty if no plan
  Eigen::MatrixXd accelerations;  ///< 3 × N
  /// ρ(spec, 0) of `states` by the robustness evaluator; NaN without a plan.
  double robustness = std::numeric_limits<double>::quiet_NaN();
  /// With segment safety: the same evaluator on the spec as the segment-safe encoding reads
  /// it (encode::segment_reading: avoidances kept on the segments between samples, those of
  /// an until's left side included); +∞ without segment safety, NaN without a plan.
  double segment_robustness = std::numeric_limits<double>::quiet_NaN();
  double effort = std::numeric_limits<double>::quiet_NaN();          ///< Σ_k Σ_i |a_k,i|
  double quadratic_cost = std::numeric_limits<double>::quiet_NaN();  ///< Σ_k ‖a_k‖²
  /// The margin the plan was planned at (options::margin, or the largest the scene allows:
  /// largest_margin.hpp), the margin asked (+inf for options::largest_margin) and, when the
  /// largest margin was searched, a margin no plan keeps (proved, or not decided in time).
  double margin = 0;
  double margin_asked = 0;
  double margin_bound = std::numeric_limits<double>::quiet_NaN();
  bool margin_bound_proved = false;
  int margin_probes = 0;  ///< first plans of that search
  /// The plan as a point of its MILP (build_problem's columns), binaries included: what a
  /// replan (replan.hpp) reuses of its choices. Empty without a plan.
  std::vector<double> point;
  solver_stats stats;
  std::optional<plan::diagnosis> diagnosis;  ///< for status infeasible, if asked

  bool has_plan() const { return states.cols() > 0; }
  auto positions() const { return states.topRows(3); }
  auto velocities() const { return states.bottomRows(3); }
  /// The plan as timed waypoints (sample k at k·dt).
  mission::path path() const { return path_from_states(states, dt); }
};

}  // namespace vernacopter::plan
