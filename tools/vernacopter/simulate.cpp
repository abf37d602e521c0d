// `vernacopter simulate`: plans a specification as `solve` does, then flies the plan with the
// quadrotor model under the cascaded PID and judges the flight like a plan (sim/simulate.hpp).
#include <charconv>
#include <chrono>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/plan/result_json.hpp>
#include <vernacopter/sim/flight_json.hpp>
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/viz/flight_html.hpp>
#include <vernacopter/viz/flight_svg.hpp>

#include "args.hpp"
#include "command.hpp"
#include "export_options.hpp"
#include "flight_labels.hpp"
#include "margin_auto.hpp"
#include "margin_option.hpp"
#include "output.hpp"
#include "planner_options.hpp"
#include "replan_options.hpp"
#include "spec_input.hpp"

namespace simulate_command {

namespace cli = vernacopter::cli;
namespace stl = vernacopter::stl;
namespace plan = vernacopter::plan;
namespace mission = vernacopter::mission;
namespace sim = vernacopter::sim;
namespace viz = vernacopter::viz;

constexpr const char* help_head =
    R"(usage: vernacopter simulate --scenario NAME_OR_FILE [options] (SPEC | --reply FILE | -)

Plans the specification as `vernacopter solve` does, then flies the plan: a Crazyflie 2.x
rigid-body model (RK4 at 240 Hz) under a cascaded PID of the DSLPIDControl family (48 Hz) with
the plan's velocity and acceleration as feed-forward, the plan at its own timing, then a hover
at the end. The flown path is judged like a plan: tracking error (max, RMS, per axis), the
robustness of the specification on the flown path at the plan's sample times, goal-reaching and
collision-free on the flown path, and every promise of the plan the flight breaks, with where
and when.

options:
)";

const cli::option_table own_options = {
    {"--time-limit", "S", "seconds for the MILP search (default 10)", cli::positive()},
    {"--first-plan", "", "stop the search at the first plan (then polish it)"},
    cli::robustness_weight_option,
    {"--margin", "M",
     "the plan keeps robustness >= M metres on every predicate (a scene too\n"
     "tight for M is planned at the largest margin it allows, and says so);\n"
     "`max`: the largest margin the scene allows; `auto` (the default): the\n"
     "largest tracking error of calibration flights under these disturbances\n"
     "and rates, so that the flown path keeps robustness >= 0; `0`: none"},
    {"--margin-cache", "FILE",
     "where --margin auto caches its calibration (default\n"
     "$VERNACOPTER_CACHE_DIR/margins.json, else ~/.cache/vernacopter/margins.json)"},
    {"--wind", "X,Y,Z", "constant wind, m/s (world frame)"},
    {"--gust", "T,D,X,Y,Z", "a \"1 - cosine\" gust starting at T s, lasting D s, peak X,Y,Z m/s"},
    {"--gusts", "RATE,SPEED", "random horizontal gusts: RATE per second, SPEED m/s peak (seeded)"},
    {"--noise", "S", "sensor noise: S m on positions and S m/s on velocities (std. dev.)",
     cli::at_least(0)},
    {"--seed", "N", "seed of the random gusts and the noise (default 1)", cli::whole(0, 9e15)},
    {"--no-feed-forward", "", "position targets only, as the original VernaCopter flies"},
    {"--observer", "TAU",
     "the disturbance observer in the position loop: the external force\n"
     "(gusts through drag) estimated from the measured velocity, low-passed\n"
     "with time constant TAU s, subtracted from the force asked (default 0.1;\n"
     "0: off, the DSLPIDControl loop alone)",
     cli::between(0, 60, " s")},
    {"--time-scale", "K", "play the plan K times faster (the original: 5.6)", cli::positive()},
    {"--smoothing", "W", "reference corner smoothing window, s (default 0.25; 0: none)",
     cli::at_least(0)},
    {"--physics-hz", "F", "physics rate (default 240)", cli::range{0, 1e5, true, false, " Hz", {}}},
    {"--control-hz", "F", "controller rate (default 48; the physics rate must be a multiple)",
     cli::positive()},
    {"--hover", "S", "hover after the last sample, s (default 2)", cli::between(0, 3600, " s")},
    {"--replan", "",
     "replan in the air (sim/replan.hpp): the spec monitored on the flown\n"
     "samples, the rest of the plan re-solved from the flown state (the past\n"
     "fixed) when the predicted robustness falls below half the plan's or the\n"
     "tracking error passes its margin; the replans ask the margin asked\n"
     "(--margin M, auto's calibrated one, and the calibrated one for --margin\n"
     "0), capped by what the flown past allows; a replan slower than the\n"
     "plan's sample period (wall clock) keeps the old plan"},
    {"--replan-deadline", "S",
     "the wall-clock seconds a replan may take (default: the plan's sample\n"
     "period, dt / time scale)",
     cli::positive()},
    {"--replan-search", "S",
     "the wall-clock seconds a replan's search may take (default 0.2, at most\n"
     "three quarters of the deadline)",
     cli::range{0, 3600, true, false, " s", {}}},
    {"--slack", "M",
     "how far below zero the flown robustness of a conjunct may go before it\n"
     "is a broken promise (default 0: the flight judged as strictly as the\n"
     "plan; the spec's 0.1 m box tolerance is reported as its own allowance)",
     cli::at_least(0)},
    {"--json", "", "print one JSON object instead of text"},
    {"--csv", "FILE", "write the flight, one row per physics step"},
    {"--svg", "FILE",
     "write the planned and flown paths (top and side views) and the\n"
     "tracking error over time"},
    {"--html", "FILE", "write a self-contained 3-D viewer of the flight (no network needed)"},
    {"--export", "FORMAT:FILE",
     "also write the planned path for a flight stack: crazyswarm, setpoints or\n"
     "qgc-plan, with --rate, --origin, --tolerance (see vernacopter export --help)"},
    {"--quiet", "", "no solver progress lines"},
    {"--help", "", "this text"},
};
const cli::option_table options =
    cli::joined({cli::spec_input_options, own_options, cli::unlisted(cli::format_options)});

constexpr const char* help_tail = R"(
JSON fields: those of `vernacopter solve --json` for the plan (status: satisfied,
infeasible, ...; message, spec, error, warnings, formula, horizon, robustness, goal_reaching,
collision_free, task_problems, binaries, rows, columns, nodes, gap, first_plan_seconds,
solve_seconds, last_improvement_seconds, stopped_stale, polished, effort, quadratic_cost,
margin, margin_asked, margin_bound, margin_bound_proved, path_analysis, waypoints, velocities,
diagnosis), margin_auto ({metres, cached, cache_file, errors}, with --margin auto), and the
flight's: flown_robustness, flight_satisfies_spec (flown robustness >= 0), within_allowance
(flown robustness >= -0.1 m, the box tolerance), flown_goal_reaching, flown_collision_free,
flown_task_problems, max_tracking_error, rms_tracking_error, max_tracking_error_axis,
rms_tracking_error_axis, max_tracking_error_time, sim_seconds (simulated time),
compute_seconds, physics_hz, control_hz, feed_forward, time_scale, kept_promises,
broken_promises ([{what, t, where}]); with --replan also replans ([{sample, t, why, seconds,
deadline, taken, late, status, route, margin, robustness, predicted}]), replans_taken,
replans_late, replan_seconds_median, replan_seconds_max, replan_margin and monitor ([[lower,
upper]] per plan sample); output_errors (the files of --csv, --svg and --html that
could not be written; the result is printed all the same).

Bounds (exit 2, naming the bound, before planning): a flight takes at most 2,000,000 physics
steps, (plan duration / time scale + hover) x physics rate, and has at most 10,000 gusts, given
and random (rate x flight time). A flight that diverges (a state not finite, or more than 1e9 m
from the plan) stops there and is neither goal-reaching nor collision-free.

exit status: 0 a verified plan flown keeping its promises (the spec's conjuncts with robustness
>= -slack, goal-reaching, collision-free); 1 no plan, or a flight that breaks a promise of the
plan; 2 bad usage, an unknown or malformed scenario, or a file (or standard
output) that cannot be read or written.
)";

using cli::dump;
using cli::number;

void write_csv(const std::string& file, const sim::flight& f) {
  vernacopter::io::output_file out(file);
  if (!out) throw std::runtime_error("cannot write " + file);
  out << "t,x,y,z,vx,vy,vz,qw,qx,qy,qz,p,q,r,rpm0,rpm1,rpm2,rpm3,ref_x,ref_y,ref_z,error\n";
  char buf[512];
  for (const auto& s : f.samples) {
    std::snprintf(buf, sizeof buf,
                  "%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,"
                  "%.6g,%.6g,%.6g,%.9g,%.9g,%.9g,%.6g\n",
                  s.t, s.p.x(), s.p.y(), s.p.z(), s.v.x(), s.v.y(), s.v.z(), s.q.w(), s.q.x(),
                  s.q.y(), s.q.z(), s.w.x(), s.w.y(), s.w.z(), s.rpm[0], s.rpm[1], s.rpm[2],
                  s.rpm[3], s.ref.x(), s.ref.y(), s.ref.z(), s.error);
    out << buf;
  }
  if (!out.close()) throw std::runtime_error("error while writing " + file);
}

int run(std::span<const std::string> argv) {
  cli::args a(argv, options);
  if (a.flag("--help")) {
    std::cout << cli::help_text(help_head, options, help_tail);
    return cli::exit_ok;
  }
  auto usage = [](const std::string& why) { return cli::usage_error("simulate", why); };

  plan::options popt;
  sim::options so;
  cli::margin_choice margin;
  double replan_deadline = std::numeric_limits<double>::infinity();  // infinite: dt / time scale
  double replan_search = sim::replan_options{}.search_seconds;
  if (auto why = cli::read_margin(a, margin, true, {cli::margin_choice::automatic, 0}))
    return usage(*why);
  cli::apply_margin(margin, popt);
  try {
    // (the table holds the ranges of the single numbers)
    cli::read_planner_options(a, popt);
    if (auto v = a.numbers("--wind", 3)) so.disturb.wind = {(*v)[0], (*v)[1], (*v)[2]};
    if (auto g = a.numbers("--gust", 5)) {
      const auto& v = *g;
      if (!(v[1] > 0)) return usage("--gust needs a positive duration");
      so.disturb.gusts.push_back({v[0], v[1], {v[2], v[3], v[4]}});
    }
    if (auto g = a.numbers("--gusts", 2)) {
      const auto& v = *g;
      if (!(v[0] >= 0)) return usage("--gusts needs a rate >= 0");
      so.disturb.random_gust_rate = v[0];
      so.disturb.random_gust_speed = v[1];
    }
    so.disturb.position_noise = so.disturb.velocity_noise = a.number("--noise", 0.0);
    so.disturb.seed = static_cast<std::uint64_t>(a.whole("--seed").value_or(1));
    so.feed_forward = !a.flag("--no-feed-forward");
    so.observer_seconds = a.number("--observer", so.observer_seconds);
    so.time_scale = a.number("--time-scale", 1.0);
    so.smoothing = a.number("--smoothing", so.smoothing);
    so.physics_hz = a.number("--physics-hz", so.physics_hz);
    so.control_hz = a.number("--control-hz", so.control_hz);
    const double ratio = so.physics_hz / so.control_hz;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1)
      return usage("--physics-hz must be a whole multiple of --control-hz");
    so.hover_seconds = a.number("--hover", so.hover_seconds);
    replan_deadline = a.number("--replan-deadline", replan_deadline);
    replan_search = a.number("--replan-search", replan_search);
    so.robustness_slack = a.number("--slack", so.robustness_slack);
  } catch (const std::invalid_argument& e) {
    return usage(e.what());
  }
  const bool json = a.flag("--json");
  std::string export_error;
  const auto exported = cli::read_export_flag(a, export_error);
  if (!export_error.empty()) return usage(export_error);

  // The scenario and the spec's text, the spec read and planned as `solve` does (spec_input.hpp,
  // plan/result_json.hpp), then flown.
  const auto in = cli::read_command_input("simulate", a);
  if (!in) return cli::exit_usage;
  const mission::scenario& sc = in->scenario;
  try {  // the flight's size and gusts are bounded: refused before planning, not after
    sim::check_flight_size(sc.steps() * sc.dt, so);
  } catch (const std::invalid_argument& e) {
    std::string why = e.what();
    if (why.starts_with("simulate: ")) why.erase(0, 10);
    return usage(why);
  }
  std::optional<cli::auto_margin> automatic;
  if (margin.how == cli::margin_choice::automatic) {
    automatic = cli::resolve_auto_margin(sc, so, a.value("--margin-cache"));
    popt.margin = automatic->metres;
  }

  nlohmann::json out = plan::unplanned_json(sc);
  sim::add_unflown_json(out);
  auto negative = [&](const std::string& status, const std::string& message) {
    out["status"] = status;
    out["message"] = message;
    if (json)
      std::cout << dump(out) << '\n';
    else
      std::cout << "status: " << status << '\n' << message << '\n';
    return cli::exit_negative;
  };

  const cli::planned_spec spec = cli::take_spec("simulate", *in, a.flag("--seconds"), json, out);
  if (!spec.formula) return negative("invalid_spec", spec.error);
  const stl::formula& f = *spec.formula;
  if (!json && !a.flag("--quiet")) {
    popt.verbosity = 1;
    popt.log = &std::cout;
  }
  if (!json && automatic) std::cout << automatic->text() << '\n';
  if (automatic)
    out["margin_auto"] = {{"metres", automatic->metres},
                          {"cached", automatic->cached},
                          {"cache_file", automatic->cache_file},
                          {"errors", automatic->errors}};
  const plan::result r = plan::solve(sc, f, popt);
  cli::add_margin_json(out, r);
  plan::add_result_json(out, r, sc);
  if (r.status != plan::status::satisfied)
    return negative(std::string(plan::to_string(r.status)),
                    r.message.empty() ? "no verified plan to fly" : r.message);

  const auto t0 = std::chrono::steady_clock::now();
  const bool replan = a.flag("--replan");
  double replan_margin = automatic ? automatic->metres : popt.margin;  // asked, else calibrated
  if (replan && !(replan_margin > 0))
    replan_margin = cli::resolve_auto_margin(sc, so, a.value("--margin-cache")).metres;
  const sim::flight fl =
      replan ? sim::simulate_replanning(
                   sc, r, f, so,
                   cli::replan_options_of(popt, replan_margin, replan_deadline, replan_search))
             : sim::simulate(sc, r, f, so);
  const double compute =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sim::add_flight_details_json(out, fl, compute);
  if (replan) {
    out["replan_margin"] = replan_margin;
    sim::add_replan_json(out, fl);
  }

  // A file that cannot be written is exit 2, said on stderr and in the JSON; the result is
  // printed all the same.
  const viz::flight_labels labels = cli::flight_labels_of(sc, fl);
  cli::output_files files("simulate");
  files.write(a.value("--csv"), "--csv", [&](const std::string& f) { write_csv(f, fl); });
  files.write(a.value("--svg"), "--svg",
              [&](const std::string& f) { viz::write_flight_svg(f, sc, fl, labels); });
  files.write(a.value("--html"), "--html",
              [&](const std::string& f) { viz::write_flight_html(f, sc, fl, labels); });
  if (exported)
    files.write(exported->file, "--" + exported->format_name(), [&](const std::string&) {
      std::cerr << "vernacopter simulate: "
                << cli::write_export(*exported, r.path(),
                                     cli::state_velocities(r.states, r.path().size()))
                << '\n';
    });
  files.add_errors_to(out);
  if (json) {
    std::cout << dump(out) << '\n';
  } else {
    std::cout << "status: " << plan::to_string(r.status) << "\nrobustness: " << number(r.robustness)
              << " (of the plan, planned at margin " << number(r.margin) << " m)\n";
    if (!r.message.empty()) std::cout << r.message << '\n';
    std::cout << fl.text();
    files.print_written(std::cout);
  }
  if (files.failed()) return cli::exit_usage;
  return fl.kept_promises() ? cli::exit_ok : cli::exit_negative;
}

const bool registered = cli::register_command(
    "simulate",
    {"plan a specification, fly the plan with a quadrotor model, verify the flight", run});

}  // namespace simulate_command
