#pragma once
/// \file
/// A plan flown by the quadrotor under the cascaded PID, and the flight judged like a plan.
///
///     plan::result r = plan::solve(scenario, spec);
///     sim::flight f = sim::simulate(scenario, r, spec);         // default options
///     if (!f.kept_promises()) for (auto& b : f.broken) std::cout << b.what << '\n';
///
/// The drone starts hovering at the plan's first position and follows the reference of
/// reference.hpp (the plan at its own timing, then `hover_seconds` at the last position):
/// physics by RK4 at `physics_hz`, the controller at `control_hz` with its command held in
/// between, disturbances from disturbance.hpp. Every physics step is recorded.
///
/// Judgement, the same as for a plan:
/// - tracking error: ‖p(t) − p_ref(t)‖ against the exact plan motion (not the smoothed
///   reference), at every physics step: max, RMS, and per axis;
/// - flown robustness: ρ(spec, 0) on the flown states (position, velocity) sampled at the
///   plan's times (linear interpolation between physics steps);
/// - task checks (mission/task_check.hpp) on the flown path densified at the physics rate.
/// The verdict is one: the flown robustness, and whether the flight satisfies the spec (ρ ≥ 0 on
/// the flown samples, no tolerance). The spec's boxes are the scene's shrunk or grown by the
/// parser's tolerance (0.1 m); a flight that eats into it is reported against that named
/// allowance, separately (flight::within_allowance), never as a kept promise.
/// A promise of the plan — goal-reaching, collision-free, each conjunct of the spec with
/// robustness ≥ 0 (less `robustness_slack`, 0 unless asked) — that
/// the flight does not keep is listed in `broken`, each with when and where: the first
/// violating sample of a top-level conjunct of the spec, the moment an obstacle is entered (and how
/// deep), the closest approach to a goal or key never reached, the first moment outside the bounds.
///
/// A flight that diverges (a state that is not finite, or farther than max_tracking_error
/// from its reference: 1e9 m, where sums of squares start to lose meaning) stops there; it is
/// neither goal-reaching nor collision-free, and says when it diverged.
///
/// Bounds: a flight has at most max_physics_steps (2 million) physics steps, (plan duration /
/// time_scale + hover_seconds) × physics_hz, and at most max_gusts gusts (disturbance.hpp);
/// beyond, fly() throws std::invalid_argument naming the bound before allocating anything
/// (check_flight_size checks both up front). Every step is kept, about 210 bytes each.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "../mission/path.hpp"
#include "../mission/path_analysis.hpp"
#include "../mission/task_check.hpp"
#include "../stl/box.hpp"
#include "../stl/builders.hpp"
#include "../stl/formula.hpp"
#include "../stl/monitor.hpp"
#include "../stl/print_scene.hpp"
#include "../stl/robustness.hpp"
#include "../text/number.hpp"
#include "airframe.hpp"
#include "disturbance.hpp"
#include "pid_controller.hpp"
#include "quadrotor.hpp"
#include "reference.hpp"

namespace vernacopter::sim {

/// The most physics steps one flight may take (see the file comment).
inline constexpr double max_physics_steps = 2'000'000;
/// A flight farther than this from its reference (m) has diverged.
inline constexpr double max_tracking_error = 1e9;

struct options {
  airframe frame = crazyflie_2x();
  pid_gains gains = dsl_pid_gains();
  double physics_hz = 240;   ///< RK4 steps per second
  double control_hz = 48;    ///< controller updates per second; physics_hz must be a multiple
  bool feed_forward = true;  ///< the plan's velocity and acceleration into the position loop
  /// s, the time constant of the controller's disturbance observer (pid_controller.hpp); 0: off.
  /// On by default: at 0.1 s it halves the margin the strong gusts need (benchmarks/README.md,
  /// "Margins and the gust suite").
  double observer_seconds = 0.1;
  double smoothing = 0.25;     ///< s, the reference's moving-average width (reference.hpp)
  double time_scale = 1.0;     ///< plan seconds per flight second (the original: 5.6)
  double hover_seconds = 2.0;  ///< after the last sample
  /// How far (m) below zero the flown robustness of a spec conjunct may go before it counts as
  /// a broken promise: 0 judges the flight as strictly as the plan. The spec's boxes carry the
  /// parser's tolerance (0.1 m, docs/design.md); a flight within it is said so separately
  /// (flight::within_allowance), whatever the slack.
  double robustness_slack = 0;
  /// The allowance the report names: the spec's box tolerance.
  double allowance = stl::default_tolerance;
  disturbances disturb;
};

/// The flight at one physics step.
struct sample {
  double t = 0;
  vec3 p, v;
  Eigen::Quaterniond q;
  vec3 w;
  rotor_speeds rpm;
  vec3 ref;          ///< the exact plan position at t
  double error = 0;  ///< ‖p − ref‖
};

struct tracking_error {
  double max = 0, rms = 0;  ///< m, of the error's norm
  vec3 max_axis = vec3::Zero(), rms_axis = vec3::Zero();
  double t_max = 0;            ///< when the largest error occurs
  vec3 at_max = vec3::Zero();  ///< where the drone is then
};

/// Something the plan promised that the flight does not do.
struct broken_promise {
  std::string what;  ///< one sentence
  double t = 0;      ///< s, flight time
  std::array<double, 3> where{};
};

/// A replan in flight (replan.hpp): at which plan sample and flight time, why, how long the
/// planner took (wall clock), whether the controller took the new plan or it came too late.
struct replan_event {
  int sample = 0;
  double t = 0;              ///< s, flight time of the sample
  std::string why;           ///< "predicted robustness ... below ..." or "tracking error ..."
  double seconds = 0;        ///< wall-clock planner time
  double cpu_seconds = 0;    ///< the planner's CPU time (its thread's)
  double deadline = 0;       ///< s, wall clock
  bool taken = false;        ///< the new plan is flown from this sample on
  bool late = false;         ///< it took longer than the deadline: the old plan kept
  std::string status;        ///< the replan's plan::status
  std::string route;         ///< plan/replan.hpp's route
  std::string message;       ///< the replan's plan::result::message, its first line
  double margin = 0;         ///< the margin the new plan keeps
  double future_margin = 0;  ///< the margin its future samples keep (≥ margin)
  double robustness = std::numeric_limits<double>::quiet_NaN();  ///< the new plan's, past included
  /// What the old plan promised then: ρ over the flown past and its future. A new plan is taken
  /// only if its robustness is at least this.
  double predicted = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 3> where{};  ///< the flown position at the sample
  /// Taken: the new plan's positions from the sample on (what the flight is steered along).
  std::vector<std::array<double, 3>> path;
};

struct flight {
  std::vector<sample> samples;  ///< every physics step, from t = 0
  double sim_seconds = 0;       ///< simulated time
  double physics_hz = 0, control_hz = 0;
  bool feed_forward = false;
  double time_scale = 1;
  double arm = 0;           ///< m, the airframe's (for drawing)
  std::vector<gust> gusts;  ///< every gust that blew (given and random)
  tracking_error error;
  mission::path planned;           ///< the plan's samples, at flight times
  mission::path flown;             ///< the flown path, every physics step
  std::vector<double> plan_times;  ///< the flight times of the plan's samples
  Eigen::MatrixXd flown_states;    ///< 6 × samples: x y z vx vy vz at plan_times
  double planned_robustness = std::numeric_limits<double>::quiet_NaN();  ///< NaN without spec
  double flown_robustness = std::numeric_limits<double>::quiet_NaN();
  mission::task_report planned_tasks, flown_tasks;
  std::vector<broken_promise> broken;
  /// When the flight diverged (see the file comment) and stopped; NaN if it did not.
  double diverged_at = std::numeric_limits<double>::quiet_NaN();
  /// With replanning (replan.hpp): every replan, and the online monitor's robust satisfaction
  /// interval of the spec after each plan sample (one per sample flown; empty otherwise).
  std::vector<replan_event> replans;
  std::vector<stl::robustness_interval> monitor;

  double allowance = stl::default_tolerance;  ///< m, as in options

  bool kept_promises() const { return broken.empty(); }
  /// The flown path satisfies the specification: flown robustness ≥ 0, exactly.
  bool satisfies_spec() const { return flown_robustness >= 0; }
  /// The flown robustness is no more than the allowance below zero (the spec's box tolerance).
  bool within_allowance() const { return flown_robustness >= -allowance; }
  /// A few lines: tracking error, flown robustness, task checks, broken promises.
  std::string text() const;
};

namespace detail {

using text::format_point;
using text::format_seconds;

inline std::array<double, 3> arr(const vec3& v) {
  return {v.x(), v.y(), v.z()};
}

/// The flown position at time t, linear between physics steps.
inline vec3 position_at(const std::vector<sample>& s, double t, double h) {
  const double x = std::clamp(t / h, 0.0, static_cast<double>(s.size() - 1));
  const auto i = static_cast<std::size_t>(std::floor(x));
  if (i + 1 >= s.size()) return s.back().p;
  const double f = x - static_cast<double>(i);
  return s[i].p + f * (s[i + 1].p - s[i].p);
}

inline vec3 velocity_at(const std::vector<sample>& s, double t, double h) {
  const double x = std::clamp(t / h, 0.0, static_cast<double>(s.size() - 1));
  const auto i = static_cast<std::size_t>(std::floor(x));
  if (i + 1 >= s.size()) return s.back().v;
  const double f = x - static_cast<double>(i);
  return s[i].v + f * (s[i + 1].v - s[i].v);
}

/// How far inside a closed box a point is (≤ 0 outside).
inline double depth(const stl::box& b, const std::array<double, 3>& p) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double x = p[static_cast<std::size_t>(i)];
    d = std::min({d, x - b.min(i), b.max(i) - x});
  }
  return d;
}

/// Distance from a point to a closed box (0 inside).
inline double distance(const stl::box& b, const std::array<double, 3>& p) {
  double s = 0;
  for (int i = 0; i < 3; ++i) {
    const double x = p[static_cast<std::size_t>(i)];
    const double e = std::max({b.min(i) - x, 0.0, x - b.max(i)});
    s += e * e;
  }
  return std::sqrt(s);
}

inline std::string metres(double v) {
  return text::format_fixed(v, 3);
}

/// Broken promises of the spec: conjuncts that hold on the plan and fail on the flight.
inline void spec_breaks(flight& out, const stl::formula& spec, const Eigen::MatrixXd& planned,
                        const mission::scenario& sc, double slack) {
  const stl::scene scene = sc.scene();
  const int n = static_cast<int>(out.flown_states.cols());
  for (const stl::formula& c : stl::conjuncts_of(spec)) {
    if (stl::robustness(c, planned) < 0) continue;  // never promised
    const double rho = stl::robustness(c, out.flown_states);
    if (rho >= -slack) continue;
    broken_promise b;
    const std::string text = stl::to_string(c, scene);
    b.what = "the flight breaks " + text + " (robustness " + metres(rho) + " m, the plan's " +
             metres(stl::robustness(c, planned)) + " m)";
    int at = 0;
    if (const auto* a = std::get_if<stl::nodes::always<stl::formula>>(&c.node().value)) {
      const Eigen::VectorXd sig = stl::robustness_signal(a->child, out.flown_states);
      for (int k = a->window.a; k <= std::min(a->window.b, n - 1); ++k)
        if (sig[k] < -slack) {
          at = k;
          break;
        }
      b.what += ": first at step " + std::to_string(at);
    } else if (const auto* e = std::get_if<stl::nodes::eventually<stl::formula>>(&c.node().value)) {
      const Eigen::VectorXd sig = stl::robustness_signal(e->child, out.flown_states);
      double best = -std::numeric_limits<double>::infinity();
      for (int k = e->window.a; k <= std::min(e->window.b, n - 1); ++k)
        if (sig[k] > best) best = sig[k], at = k;
      b.what += ": never within its window; closest at step " + std::to_string(at);
    }
    b.t = out.plan_times[static_cast<std::size_t>(at)];
    b.where = {out.flown_states(0, at), out.flown_states(1, at), out.flown_states(2, at)};
    b.what += " (" + format_seconds(b.t) + " s, at " + format_point(b.where) + ")";
    out.broken.push_back(std::move(b));
  }
}

/// Broken promises of the task checks: conditions that hold on the plan and not on the flight.
inline void task_breaks(flight& out, const mission::scenario& sc, double h) {
  const auto& P = out.planned;
  const auto& F = out.flown;
  auto at = [&](double t) { return arr(position_at(out.samples, t, h)); };
  // Where a span of the flown path starts: its first sample inside (so the point is in the
  // box, not a rounding error outside its face), else the point between samples.
  auto entry = [&](const mission::span& sp) {
    return sp.has_samples() ? F[static_cast<std::size_t>(sp.first_sample)].p : at(sp.begin);
  };
  for (const mission::object& o : sc.objects) {
    const auto planned = mission::inside_spans(P, o.box);
    const auto flown = mission::inside_spans(F, o.box);
    switch (o.role) {
      case mission::role::obstacle:
        if (planned.empty() && !flown.empty()) {
          double deepest = 0;
          for (const auto& w : F) deepest = std::max(deepest, depth(o.box, w.p));
          const auto& first = flown.front();
          broken_promise b{"obstacle '" + o.name + "' is entered at " +
                               format_seconds(first.begin) + " s (until " +
                               format_seconds(first.end) + " s), up to " +
                               format_seconds(deepest * 1000) + " mm deep",
                           first.begin, entry(first)};
          b.what += ", at " + format_point(b.where);
          if (flown.size() > 1) b.what += " (" + std::to_string(flown.size()) + " entries)";
          out.broken.push_back(std::move(b));
        }
        break;
      case mission::role::goal:
      case mission::role::key:
        if (!planned.empty() && flown.empty()) {
          std::size_t best = 0;
          double d = std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i < F.size(); ++i)
            if (double di = distance(o.box, F[i].p); di < d) d = di, best = i;
          out.broken.push_back({std::string(mission::to_string(o.role)) + " '" + o.name +
                                    "' is never reached; closest " + metres(d) + " m away at " +
                                    format_seconds(F[best].t) + " s",
                                F[best].t, F[best].p});
        }
        break;
      case mission::role::bounds: {
        const auto outside = [&](const mission::path& p) {
          return std::find_if(p.begin(), p.end(), [&](const mission::waypoint& w) {
            return !o.box.contains(w.p[0], w.p[1], w.p[2]);
          });
        };
        const auto it = outside(F);
        if (outside(P) == P.end() && it != F.end())
          out.broken.push_back({"the flight leaves bounds '" + o.name + "' at " +
                                    format_seconds(it->t) + " s, at " + format_point(it->p),
                                it->t, it->p});
        break;
      }
      case mission::role::door:
        break;  // the order of key and door: below, from the task report
      case mission::role::region:
        break;  // named places are judged by the spec only
    }
  }
  // Key-before-door and goal-after-key: what the report adds beyond the above.
  if (out.planned_tasks.goal_reaching && !out.flown_tasks.goal_reaching)
    for (const auto& why : out.flown_tasks.problems)
      if (why.find("before the key") != std::string::npos) {
        // When: the first entry into the door or goal the sentence names.
        broken_promise b{"the flight breaks the order of the task: " + why, 0, at(0)};
        for (const mission::object& o : sc.objects)
          if (why.find("'" + o.name + "'") != std::string::npos)
            if (auto s = mission::inside_spans(F, o.box); !s.empty())
              b.t = s.front().begin, b.where = entry(s.front());
        out.broken.push_back(std::move(b));
      }
}

}  // namespace detail

/// The number of physics steps of a flight of `plan_seconds` (plan time) under `o`; throws
/// std::invalid_argument naming the bound when it exceeds max_physics_steps, or when the
/// disturbances are invalid or have more than max_gusts gusts. Cheap: callers check options
/// with it before planning.
inline double check_flight_size(double plan_seconds, const options& o) {
  if (!(o.time_scale > 0) || !(o.physics_hz > 0) || !(o.hover_seconds >= 0))
    throw std::invalid_argument(
        "simulate: time_scale and physics_hz must be positive, hover_seconds >= 0");
  const double duration = plan_seconds / o.time_scale + o.hover_seconds;
  const double steps = std::ceil(duration * o.physics_hz - 1e-9);
  if (!(steps <= max_physics_steps)) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "simulate: the flight needs %.4g physics steps ((%.4g s / time scale %.4g + "
                  "hover %.4g s) x %.4g Hz), more than the limit of %.0f (raise the time scale, "
                  "or lower the physics rate or the hover)",
                  steps, plan_seconds, o.time_scale, o.hover_seconds, o.physics_hz,
                  max_physics_steps);
    throw std::invalid_argument(buf);
  }
  disturbance_source(o.disturb, duration);  // throws for too many gusts
  return steps;
}

/// Called as the flight passes each plan sample k (replan.hpp): k, the flown states at the
/// plan's samples 0..k (6 × (k+1)) and the plan being flown; a plan it returns (6 × samples,
/// the same times) is flown from then on, and judged at the end in place of the first.
using sample_hook = std::function<std::optional<Eigen::MatrixXd>(int, const Eigen::MatrixXd&,
                                                                 const Eigen::MatrixXd&)>;

/// Flies the plan given by its sample `times` (plan seconds) and `planned` states (6 × samples:
/// positions and velocities; the first velocity is the drone's initial one) and judges the
/// flight (see the file comment); `spec` may be null (no robustness, task checks only). Throws
/// std::invalid_argument for inconsistent options, std::out_of_range if the spec's horizon
/// exceeds the plan.
inline flight fly(const mission::scenario& sc, const std::vector<double>& times,
                  const Eigen::MatrixXd& first_plan, const stl::formula* spec, const options& o,
                  const sample_hook& hook = {}) {
  Eigen::MatrixXd planned = first_plan;  // the plan flown: replaced when the hook replans
  if (planned.rows() != 6 || planned.cols() != static_cast<Eigen::Index>(times.size()))
    throw std::invalid_argument("simulate: need 6 state rows and one time per sample");
  Eigen::Matrix3Xd positions = planned.topRows(3);
  const vec3 start_velocity = planned.col(0).tail<3>();
  check(o.frame);
  if (!(o.physics_hz > 0) || !(o.control_hz > 0) || !std::isfinite(o.physics_hz))
    throw std::invalid_argument("simulate: physics_hz and control_hz must be positive");
  const double ratio = o.physics_hz / o.control_hz;
  const long every = std::lround(ratio);
  if (every < 1 || std::abs(ratio - static_cast<double>(every)) > 1e-9)
    throw std::invalid_argument("simulate: physics_hz must be a whole multiple of control_hz");
  if (!(o.hover_seconds >= 0)) throw std::invalid_argument("simulate: hover_seconds must be >= 0");
  reference ref(times, positions, o.smoothing, o.time_scale);
  const double h = 1.0 / o.physics_hz;
  const double duration = ref.end() + o.hover_seconds;
  const auto steps = static_cast<std::size_t>(check_flight_size(times.back(), o));

  flight out;
  out.physics_hz = o.physics_hz;
  out.control_hz = o.control_hz;
  out.feed_forward = o.feed_forward;
  out.time_scale = o.time_scale;
  out.arm = o.frame.arm;
  out.allowance = o.allowance;
  disturbance_source dist(o.disturb, duration);
  out.gusts = dist.gusts();
  pid_controller ctrl(o.frame, o.gains, o.feed_forward, o.observer_seconds);
  quad_state s = hovering_at(o.frame, positions.col(0));
  s.v = start_velocity;
  rotor_speeds cmd = s.rpm;
  out.samples.reserve(steps + 1);
  const auto n = static_cast<Eigen::Index>(times.size());
  Eigen::MatrixXd at_samples(6, n);  // for the hook: the flight at the plan's samples so far
  Eigen::Index next = 0;
  double sum2 = 0;
  vec3 sum2_axis = vec3::Zero();
  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) * h;
    sample smp{t, s.p, s.v, s.q, s.w, s.rpm, ref.exact(t).p, 0};
    const vec3 e = smp.p - smp.ref;
    smp.error = e.norm();
    if (!(smp.error <= max_tracking_error) || !s.v.allFinite() || !s.q.coeffs().allFinite() ||
        !s.w.allFinite() || !s.rpm.allFinite()) {
      if (i == 0) throw std::invalid_argument("simulate: the initial state is not finite");
      out.diverged_at = t;
      break;
    }
    sum2 += e.squaredNorm();
    sum2_axis += e.cwiseAbs2();
    if (smp.error > out.error.max) {
      out.error.max = smp.error;
      out.error.t_max = t;
      out.error.at_max = smp.p;
    }
    out.error.max_axis = out.error.max_axis.cwiseMax(e.cwiseAbs());
    out.samples.push_back(smp);
    for (; hook && next < n && times[static_cast<std::size_t>(next)] / o.time_scale <= t; ++next) {
      const double tk = times[static_cast<std::size_t>(next)] / o.time_scale;
      at_samples.col(next) << detail::position_at(out.samples, tk, h),
          detail::velocity_at(out.samples, tk, h);
      if (auto np = hook(static_cast<int>(next), at_samples.leftCols(next + 1), planned)) {
        if (np->rows() != 6 || np->cols() != n || !np->allFinite())
          throw std::invalid_argument("simulate: a replanned path needs 6 rows, one per sample");
        planned = std::move(*np);
        positions = planned.topRows(3);
        ref = reference(times, positions, o.smoothing, o.time_scale);
      }
    }
    if (i == steps) break;
    if (i % static_cast<std::size_t>(every) == 0) {
      measurement m = measure(s);
      m.p += dist.position_noise();
      m.v += dist.velocity_noise();
      const reference_point r = ref(t);
      cmd = ctrl.update(m, {r.p, r.v, r.a, 0.0}, h * static_cast<double>(every));
    }
    step(o.frame, s, cmd, h, dist.wind(t + h / 2));
  }
  const double count = static_cast<double>(out.samples.size());
  out.error.rms = std::sqrt(sum2 / count);
  out.error.rms_axis = (sum2_axis / count).cwiseSqrt();
  out.sim_seconds = out.samples.back().t;

  // The plan and the flight as paths, and the flight at the plan's sample times.
  out.flown_states.resize(6, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = times[static_cast<std::size_t>(k)] / o.time_scale;
    out.plan_times.push_back(t);
    out.planned.push_back({t, detail::arr(positions.col(k))});
    out.flown_states.col(k) << detail::position_at(out.samples, t, h),
        detail::velocity_at(out.samples, t, h);
  }
  out.flown.reserve(out.samples.size());
  for (const sample& x : out.samples) out.flown.push_back({x.t, detail::arr(x.p)});

  out.planned_tasks = mission::check_tasks(out.planned, sc);
  out.flown_tasks = mission::check_tasks(out.flown, sc);
  if (!std::isnan(out.diverged_at)) {
    // What the flight did before is no evidence of what it does after.
    const sample& last = out.samples.back();
    const std::string why = "the flight diverged at " + detail::format_seconds(out.diverged_at) +
                            " s (a state not finite, or more than " +
                            detail::format_seconds(max_tracking_error) +
                            " m from the plan) and was stopped; it was last at " +
                            detail::format_point(detail::arr(last.p));
    out.flown_tasks.goal_reaching = out.flown_tasks.collision_free = false;
    out.flown_tasks.problems.push_back(why);
    out.broken.push_back({why, out.diverged_at, detail::arr(last.p)});
  }
  if (spec) {
    out.planned_robustness = stl::robustness(*spec, planned);
    out.flown_robustness = stl::robustness(*spec, out.flown_states);
    if (!(o.robustness_slack >= 0))
      throw std::invalid_argument("simulate: robustness_slack must be >= 0");
    if (out.planned_robustness >= 0 && out.flown_robustness < -o.robustness_slack)
      detail::spec_breaks(out, *spec, planned, sc, o.robustness_slack);
  }
  detail::task_breaks(out, sc, h);
  return out;
}

/// Flies a plan: anything with a 6 × (N+1) (or 3 × (N+1)) `states` matrix and its `dt`, such
/// as plan::result. Its robustness is re-evaluated on the same samples.
template <class Plan>
requires requires(const Plan& r) {
  r.states;
  r.dt;
}
flight simulate(const mission::scenario& sc, const Plan& r, const stl::formula& spec,
                const options& o = {}) {
  if (r.states.cols() == 0) throw std::invalid_argument("simulate: the plan has no samples");
  const Eigen::Index n = r.states.cols();
  std::vector<double> times;
  for (Eigen::Index k = 0; k < n; ++k) times.push_back(static_cast<double>(k) * r.dt);
  Eigen::MatrixXd st = Eigen::MatrixXd::Zero(6, n);
  st.topRows(std::min<Eigen::Index>(6, r.states.rows())) =
      r.states.topRows(std::min<Eigen::Index>(6, r.states.rows()));
  return fly(sc, times, st, &spec, o);
}

/// Flies a timed path (waypoints joined by straight segments, as a conventional planner gives);
/// without a spec only the task checks judge it. The spec's samples are the waypoints.
inline flight simulate(const mission::scenario& sc, const mission::path& p,
                       const stl::formula* spec, const options& o = {}) {
  mission::check_path(p);
  if (p.empty()) throw std::invalid_argument("simulate: the path has no waypoints");
  std::vector<double> times;
  const auto n = static_cast<Eigen::Index>(p.size());
  Eigen::MatrixXd st = Eigen::MatrixXd::Zero(6, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& w = p[static_cast<std::size_t>(k)];
    times.push_back(w.t);
    st.col(k).head<3>() = vec3(w.p[0], w.p[1], w.p[2]);
    // The velocity that flies the segment after the waypoint (zero at the last, and at the first
    // so that the flight starts at rest).
    if (k > 0 && k + 1 < n) {
      const auto& q = p[static_cast<std::size_t>(k) + 1];
      st.col(k).tail<3>() =
          (vec3(q.p[0], q.p[1], q.p[2]) - vec3(w.p[0], w.p[1], w.p[2])) / (q.t - w.t);
    }
  }
  return fly(sc, times, st, spec, o);
}

inline std::string flight::text() const {
  using detail::metres;
  std::string out = "flight: " + detail::format_seconds(sim_seconds) + " s simulated, physics " +
                    detail::format_seconds(physics_hz) + " Hz, control " +
                    detail::format_seconds(control_hz) + " Hz, feed-forward " +
                    (feed_forward ? "on" : "off");
  if (time_scale != 1) out += ", played " + detail::format_seconds(time_scale) + "x faster";
  out += "\ntracking error: max " + metres(error.max) + " m at " +
         detail::format_seconds(error.t_max) + " s, RMS " + metres(error.rms) + " m (max x " +
         metres(error.max_axis.x()) + ", y " + metres(error.max_axis.y()) + ", z " +
         metres(error.max_axis.z()) + "; RMS x " + metres(error.rms_axis.x()) + ", y " +
         metres(error.rms_axis.y()) + ", z " + metres(error.rms_axis.z()) + ")\n";
  if (!std::isnan(flown_robustness)) {
    out += "flown robustness: " + metres(flown_robustness) + " m (plan " +
           metres(planned_robustness) + " m): the flight " +
           (satisfies_spec() ? "satisfies" : "violates") + " the specification\n";
    if (!satisfies_spec())
      out += "box tolerance allowance (" + metres(allowance) +
             " m, the spec's boxes against the scene's): " +
             (within_allowance() ? "the flight stays within it" : "exceeded") + "\n";
  }
  if (!replans.empty()) {
    int taken = 0, late = 0;
    for (const auto& e : replans) taken += e.taken, late += e.late;
    out += "replans: " + std::to_string(replans.size()) + " (" + std::to_string(taken) +
           " taken, " + std::to_string(late) + " too late)\n";
    for (const auto& e : replans) {
      out += "  - sample " + std::to_string(e.sample) + " (" + detail::format_seconds(e.t) +
             " s): " + e.why + "; " + detail::format_seconds(e.seconds * 1000) + " ms, ";
      out += e.taken ? "taken (" + e.route + ", margin " + metres(e.margin) + " m" +
                           (e.future_margin > e.margin
                                ? ", its future " + metres(e.future_margin) + " m"
                                : "") +
                           ")"
             : e.late ? "too late (deadline " + detail::format_seconds(e.deadline * 1000) +
                            " ms): the old plan kept"
             : e.status == "satisfied"
                 ? "no better (robustness " + metres(e.robustness) + " m, the old plan's " +
                       metres(e.predicted) + " m): the old plan kept"
             : e.route == "none" ? "skipped (" + e.message + "): the old plan kept"
                                 : "no plan (" + e.status + "): the old plan kept";
      out += '\n';
    }
  }
  out += "flown goal-reaching: ";
  out += flown_tasks.goal_reaching ? "yes" : "no";
  out += "\nflown collision-free: ";
  out += flown_tasks.collision_free ? "yes" : "no";
  out += '\n';
  if (broken.empty()) {
    out += "the flight keeps the plan's promises\n";
  } else {
    out += "broken promises:\n";
    for (const auto& b : broken) out += "  - " + b.what + '\n';
  }
  return out;
}

}  // namespace vernacopter::sim
