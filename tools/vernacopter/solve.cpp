// `vernacopter solve`: plans a specification in a scenario and reports the verified result,
// the path in words, the task checks, and optionally JSON, an SVG plot and the MILP itself.
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/milp/model_file.hpp>
#include <vernacopter/milp/ranges.hpp>
#include <vernacopter/mission/path_analysis.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/mission/task_check.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/plan/result_json.hpp>
#include <vernacopter/stl/measure.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>
#include <vernacopter/viz/svg.hpp>

#include "args.hpp"
#include "command.hpp"
#include "export_options.hpp"
#include "margin_option.hpp"
#include "output.hpp"
#include "planner_options.hpp"
#include "report_error.hpp"
#include "spec_input.hpp"

namespace solve_command {

namespace cli = vernacopter::cli;
namespace stl = vernacopter::stl;
namespace plan = vernacopter::plan;
namespace mission = vernacopter::mission;
namespace milp = vernacopter::milp;
namespace viz = vernacopter::viz;

constexpr const char* help_head =
    R"(usage: vernacopter solve --scenario NAME_OR_FILE [options] (SPEC | --reply FILE | -)

Plans a drone trajectory that satisfies a Signal Temporal Logic specification in a scenario:
the double integrator of the scenario, the big-M MILP encoding of the specification, the
bundled MILP solver, a QP polish that minimises the sum of squared accelerations, and an
independent robustness check of the result. Prints the formula, the solver's progress, the
status and robustness, the path in words (which objects it is inside, and when) and the task
checks (goal-reaching, collision-free, on the path between samples too). When no plan exists it
says which conjuncts of the specification conflict and offers the nearest tasks that can be
flown (a later deadline, an earlier start, a shorter stay, a looser limit, a goal dropped;
a safety rule only when nothing else helps), each verified by a plan, in what is left of the
time limit.

The specification is SPEC (several arguments are joined with spaces), standard input with `-`,
or the one inside a chat reply with --reply FILE. Syntax as for `vernacopter check`; times are
steps unless suffixed with s, or --seconds.

options:
)";

const cli::option_table own_options = {
    {"--time-limit", "S",
     "seconds for the MILP search (default 10; 1e9 or more: no limit); the\n"
     "first plan usually comes much sooner, the rest of the time improves it\n"
     "and its bound (the gap) until neither improves (no better plan and no\n"
     "gap a tenth smaller in the last third of the elapsed time, nor for\n"
     "2 s), when the command returns early. No first plan by half of it:\n"
     "the search gives up (status limit) and the rest goes to the offered\n"
     "relaxations, so that they come within the limit",
     cli::positive()},
    {"--first-plan", "", "stop at the first plan (then polish it)"},
    cli::robustness_weight_option,
    {"--margin", "M",
     "every predicate holds with robustness >= M metres (goals shrunk by M,\n"
     "avoided boxes grown by M; default 0); a scene too tight for M is planned\n"
     "at the largest margin it allows, and says so. `max`: the largest margin\n"
     "the scene allows (a bisection of first plans), with the bound it cannot\n"
     "exceed"},
    {"--no-polish", "", "keep the MILP's path (L1 effort) instead of the smoothed one"},
    {"--json", "", "print one JSON object instead of text"},
    {"--out", "FILE", "also write that JSON object to FILE"},
    {"--svg", "FILE", "write a plot of the scene and the path (top and side views)"},
    {"--export", "FORMAT:FILE",
     "also write the planned path for a flight stack: crazyswarm, setpoints or\n"
     "qgc-plan, with --rate, --origin, --tolerance (see vernacopter export --help)"},
    {"--export-mps", "FILE", "write the planning MILP as free MPS before solving"},
    {"--export-lp", "FILE", "write the planning MILP as CPLEX LP before solving"},
    {"--relax", "",
     "when no plan exists (or none was found in the time), fly the first of\n"
     "the offered relaxations: the result is `relaxed` (never `satisfied`)\n"
     "and the exit status 1"},
    {"--quiet", "", "no solver progress lines"},
    {"--help", "", "this text"},
};
const cli::option_table options =
    cli::joined({cli::spec_input_options, own_options, cli::unlisted(cli::format_options)});

constexpr const char* help_tail = R"(
JSON fields: status (satisfied, infeasible, limit, invalid_spec, unverified, error), message,
formula, horizon, robustness, goal_reaching, collision_free, task_problems, binaries, rows,
columns, nodes, gap, first_plan_seconds, solve_seconds, last_improvement_seconds,
stopped_stale (the search ended before the limit: the plan had stopped improving), polished,
effort, quadratic_cost, margin (planned at), margin_asked, margin_bound (a margin no plan
keeps, when the largest was searched), margin_bound_proved, path_analysis, waypoints ([t, x, y, z] per sample), velocities ([vx, vy, vz]), diagnosis
(for infeasible: conjuncts, conflict, culprits, window_fixes, text), relaxations (for
infeasible or limit: the ranked offers, each kind, description, formula, conjuncts, change, unit,
safety, effort, robustness of its verified plan), relaxations_complete, first_offer_seconds,
relaxations_seconds; with --relax and an offer: relaxation (the one flown), original_formula.

exit status: 0 a verified plan; 1 no plan (invalid specification, infeasible, time limit, or a
plan that fails verification); 2 bad usage, an unknown or malformed scenario, or a file that
cannot be read or written.
)";

int run(std::span<const std::string> argv) {
  cli::args a(argv, options);
  if (a.flag("--help")) {
    std::cout << cli::help_text(help_head, options, help_tail);
    return cli::exit_ok;
  }
  auto usage = [](const std::string& why) { return cli::usage_error("solve", why); };
  plan::options opt;
  try {
    cli::read_planner_options(a, opt);
  } catch (const std::invalid_argument& e) {
    return usage(e.what());
  }
  cli::margin_choice margin;
  if (auto why = cli::read_margin(a, margin, false)) return usage(*why);
  cli::apply_margin(margin, opt);
  opt.polish = !a.flag("--no-polish");
  const bool json = a.flag("--json");
  std::string export_error;
  const auto exported = cli::read_export_flag(a, export_error);
  if (!export_error.empty()) return usage(export_error);

  const auto in = cli::read_command_input("solve", a);
  if (!in) return cli::exit_usage;
  const mission::scenario& sc = in->scenario;

  nlohmann::json out = plan::unplanned_json(sc);
  auto emit_json = [&]() -> bool {
    if (json) std::cout << cli::dump(out) << '\n';
    const auto file = a.value("--out");
    return !file || cli::write_json_file("solve", *file, out);
  };
  auto negative = [&](const std::string& status, const std::string& message) {
    out["status"] = status;
    out["message"] = message;
    if (!json) std::cout << "status: " << status << '\n' << message << '\n';
    return emit_json() ? cli::exit_negative : cli::exit_usage;
  };

  const cli::planned_spec spec = cli::take_spec("solve", *in, a.flag("--seconds"), json, out);
  if (!spec.formula) return negative("invalid_spec", spec.error);
  const stl::formula& f = *spec.formula;
  const stl::scene scene = sc.scene();
  const std::string& text = spec.text;

  // The model as the planner builds it, for other solvers.
  for (const char* flag : {"--export-mps", "--export-lp"}) {
    const auto file = a.value(flag);
    if (!file) continue;
    try {
      const plan::problem p = plan::build_problem(sc, f, opt);
      milp::write_options wo;
      wo.portable = true;  // CBC and GLPK read it as meant too
      std::filesystem::path path = *file;
      vernacopter::io::output_file os(path);
      if (!os) throw std::runtime_error("cannot create '" + *file + "'");
      if (std::string(flag) == "--export-mps")
        milp::write_mps(os, p.model, wo);
      else
        milp::write_lp(os, p.model, wo);
      if (!os.close()) throw std::runtime_error("cannot write '" + *file + "'");
      if (!json) std::cout << "model written to " << *file << '\n';
    } catch (const std::invalid_argument& e) {
      return negative("invalid_spec", e.what());
    } catch (const std::exception& e) {
      return cli::report_error("solve", e.what());
    }
  }

  if (!json && !a.flag("--quiet")) {
    opt.verbosity = 1;
    opt.log = &std::cout;
  }
  const plan::options shared = plan::sharing_with_relaxations(opt);
  plan::result r = plan::solve(sc, f, shared);
  // No plan: the nearest tasks that have one (plan/relax.hpp), in the time left.
  std::optional<plan::relaxation_report> offers;
  // Undecided (limit) too: the offers then say that the task as given may have a plan.
  if (r.status == plan::status::infeasible || r.status == plan::status::limit) {
    plan::options ro = opt;
    ro.verbosity = 0;
    offers =
        plan::relaxations(sc, f, ro,
                          {plan::relaxation_budget(shared, r),
                           r.diagnosis ? &*r.diagnosis : nullptr, r.status == plan::status::limit});
    out["relaxations"] = plan::to_json(*offers, sc);
    out["relaxations_complete"] = offers->complete;
    out["first_offer_seconds"] = cli::num(offers->first_offer_seconds);
    out["relaxations_seconds"] = offers->seconds;
    if (!json && a.flag("--relax") && !offers->offers.empty())
      std::cout << "status of the task as given: " << plan::to_string(r.status) << '\n'
                << r.message << '\n'
                << offers->text;
  }
  const bool relaxed = offers && a.flag("--relax") && !offers->offers.empty();
  if (relaxed) {
    const plan::relaxation& x = offers->offers.front();
    if (!json) std::cout << "flying offer 1: " << x.description << '\n';
    out["original_formula"] = text;
    out["formula"] = stl::to_string(x.formula, scene);
    out["relaxation"] = x.description;
    const double spent = r.stats.seconds + offers->seconds;
    if (r.diagnosis) out["diagnosis"] = plan::to_json(*r.diagnosis);
    r = x.plan;
    r.stats.seconds += spent;
    r.message = "the task as given has no plan; flown instead: " + x.description;
  }
  const auto& st = r.stats;
  cli::add_margin_json(out, r);
  const auto rep = plan::add_result_json(out, r, sc);
  if (relaxed) out["status"] = "relaxed";  // never `satisfied`: the task as given has no plan
  const std::string status_word = relaxed ? "relaxed" : std::string(plan::to_string(r.status));
  if (rep) {
    const mission::path& p = rep->path;
    if (auto svg = a.value("--svg")) {
      try {
        viz::svg_options so;
        so.title = sc.title + " — " + status_word + ", robustness " + cli::number(r.robustness);
        viz::write_svg(*svg, sc, {{&p, "plan", "#1f5fbf"}}, so);
      } catch (const std::exception& e) {
        return cli::report_error("solve", e.what());
      }
    }
    if (exported) {
      try {
        const std::string note =
            cli::write_export(*exported, p, cli::state_velocities(r.states, p.size()));
        if (!json) std::cout << note << "; written to " << exported->file << '\n';
      } catch (const std::exception& e) {
        return cli::report_error("solve", e.what());
      }
    }
    if (!json) {
      std::cout << "status: " << status_word << "\nrobustness: " << cli::number(r.robustness)
                << " (independent check; margin " << cli::number(r.margin) << " m)\n"
                << "solver: " << st.binaries << " binaries, " << st.rows << " rows, " << st.columns
                << " columns; first plan " << cli::number(st.first_plan_seconds) << " s, "
                << st.nodes << " nodes, gap " << cli::number(st.gap) << ", "
                << (st.polished ? "polished" : "not polished") << ", " << cli::number(st.seconds)
                << " s in all\n"
                << "cost: sum |a| = " << cli::number(r.effort)
                << ", sum |a|^2 = " << cli::number(r.quadratic_cost) << '\n'
                << rep->analysis.text() << rep->tasks.text();
      if (!r.message.empty() && !relaxed)
        std::cout << r.message << '\n';  // "only with zero margin", say
      if (auto svg = a.value("--svg")) std::cout << "plot written to " << *svg << '\n';
    }
  } else {
    if (exported) std::cerr << "vernacopter solve: no plan to export\n";
    if (!json)
      std::cout << "status: " << plan::to_string(r.status) << '\n'
                << "solver: " << st.binaries << " binaries, " << st.rows << " rows, " << st.columns
                << " columns, " << st.nodes << " nodes, " << cli::number(st.seconds) << " s\n"
                << r.message << '\n'
                << (offers ? offers->text : "");
  }
  if (!emit_json()) return cli::exit_usage;
  return r.status == plan::status::satisfied && !relaxed ? cli::exit_ok : cli::exit_negative;
}

const bool registered =
    cli::register_command("solve", {"plan a trajectory for a specification and verify it", run});

}  // namespace solve_command
