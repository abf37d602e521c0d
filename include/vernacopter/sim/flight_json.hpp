#pragma once
/// \file
/// The JSON fields of a simulated flight (simulate.hpp), as `plan --simulate --json`, eval's
/// trial records and `simulate --json` give them: the summary every one of them has, the detail
/// only `simulate` adds, and the replans and monitor of a flight with replanning.
///
///     nlohmann::json j;
///     sim::add_flight_json(j, f);   // flown_robustness, flown_goal_reaching, ...
///
/// Numbers that JSON cannot hold (NaN, infinities) are null (io/json.hpp). Needs nlohmann/json
/// (CMake target vernacopter::json).

#include <algorithm>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "../io/json.hpp"
#include "simulate.hpp"

namespace vernacopter::sim {

/// The flight's fields of a run's JSON object.
inline void add_flight_json(nlohmann::json& j, const flight& f) {
  j["flown_robustness"] = io::num(f.flown_robustness);
  j["flown_goal_reaching"] = f.flown_tasks.goal_reaching;
  j["flown_collision_free"] = f.flown_tasks.collision_free;
  j["max_tracking_error"] = f.error.max;
  j["rms_tracking_error"] = f.error.rms;
  j["kept_promises"] = f.kept_promises();
  j["flight_satisfies_spec"] = f.satisfies_spec();
  j["within_allowance"] = f.within_allowance();
}

/// The summary's fields before anything has flown (so that every field is always present).
inline void add_unflown_json(nlohmann::json& j) {
  j["flown_robustness"] = nullptr;
  j["flown_goal_reaching"] = false;
  j["flown_collision_free"] = false;
  j["max_tracking_error"] = nullptr;
  j["rms_tracking_error"] = nullptr;
  j["sim_seconds"] = 0.0;
  j["kept_promises"] = false;
  j["broken_promises"] = nlohmann::json::array();
}

/// The summary and the detail: task problems, the tracking error per axis and when it peaked,
/// simulated and compute time, rates, and each broken promise with where and when.
inline void add_flight_details_json(nlohmann::json& j, const flight& f, double compute_seconds) {
  auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
  add_flight_json(j, f);
  j["flown_task_problems"] = f.flown_tasks.problems;
  j["max_tracking_error_axis"] = vec(f.error.max_axis);
  j["rms_tracking_error_axis"] = vec(f.error.rms_axis);
  j["max_tracking_error_time"] = f.error.t_max;
  j["sim_seconds"] = f.sim_seconds;
  j["compute_seconds"] = compute_seconds;
  j["physics_hz"] = f.physics_hz;
  j["control_hz"] = f.control_hz;
  j["feed_forward"] = f.feed_forward;
  j["time_scale"] = f.time_scale;
  auto& broken = j["broken_promises"] = nlohmann::json::array();
  for (const auto& b : f.broken)
    broken.push_back(
        {{"what", b.what}, {"t", b.t}, {"where", {b.where[0], b.where[1], b.where[2]}}});
}

/// replans ([{sample, t, why, seconds, cpu_seconds, deadline, taken, late, status, route, message,
/// margin, future_margin, robustness, predicted}]), replans_taken, replans_late,
/// replan_seconds_median, replan_seconds_max and monitor ([[lower, upper]] per plan sample; null
/// for an infinite bound).
inline void add_replan_json(nlohmann::json& out, const flight& f) {
  using io::num;
  out["replans"] = nlohmann::json::array();
  int taken = 0, late = 0;
  std::vector<double> seconds;
  for (const auto& e : f.replans) {
    out["replans"].push_back({{"sample", e.sample},
                              {"t", e.t},
                              {"why", e.why},
                              {"seconds", e.seconds},
                              {"cpu_seconds", num(e.cpu_seconds)},
                              {"deadline", e.deadline},
                              {"taken", e.taken},
                              {"late", e.late},
                              {"status", e.status},
                              {"route", e.route},
                              {"message", e.message},
                              {"margin", e.margin},
                              {"future_margin", e.future_margin},
                              {"robustness", num(e.robustness)},
                              {"predicted", num(e.predicted)}});
    taken += e.taken;
    late += e.late;
    seconds.push_back(e.seconds);
  }
  out["replans_taken"] = taken;
  out["replans_late"] = late;
  std::sort(seconds.begin(), seconds.end());
  const std::size_t n = seconds.size();
  out["replan_seconds_median"] =
      n == 0 ? nlohmann::json() : num(0.5 * (seconds[(n - 1) / 2] + seconds[n / 2]));
  out["replan_seconds_max"] = seconds.empty() ? nlohmann::json() : num(seconds.back());
  out["monitor"] = nlohmann::json::array();
  for (const auto& iv : f.monitor) out["monitor"].push_back({num(iv.lower), num(iv.upper)});
}

}  // namespace vernacopter::sim
