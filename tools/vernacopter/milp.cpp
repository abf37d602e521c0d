// `vernacopter milp FILE.mps|FILE.lp`: solves any model file with the bundled solver.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <vernacopter/milp/model_file.hpp>
#include <vernacopter/milp/solve.hpp>

#include "args.hpp"
#include "command.hpp"
#include "output.hpp"
#include "report_error.hpp"

namespace milp_command {

namespace milp = vernacopter::milp;
namespace cli = vernacopter::cli;

constexpr const char* help_head =
    R"(usage: vernacopter milp FILE.mps|FILE.lp [options]

Solves a mixed-integer (or linear, or convex quadratic) model file with the bundled solver and
reports status, objective, best bound, gap, nodes and time. The format follows the extension:
free or fixed MPS (.mps) or CPLEX LP (.lp), at most 128 MiB; objective and matrix coefficients
must be finite and at most 1e15 in magnitude.

options:
)";

const cli::option_table options = {
    {"--time-limit", "S", "stop after S seconds (wall clock); default: none (so is 1e9 or more)",
     cli::positive()},
    {"--gap", "G", "stop when the relative gap is at most G; default: 1e-4", cli::at_least(0)},
    {"--feasibility", "", "stop at the first feasible solution"},
    {"--cuts", "FAMILIES",
     "root cut families, any of g (Gomory mixed-integer), m (mixed-integer\n"
     "rounding), c (knapsack cover), p (probing on binaries: fixings, bounds,\n"
     "implied-bound cuts), or none; default: gmc"},
    {"--solution", "OUT", "write the solution, one `name value` line per column, to OUT"},
    {"--json", "",
     "print one JSON object: status (optimal|feasible|infeasible|unbounded|limit|\n"
     "error), objective, bound, gap, nodes, seconds, first_incumbent_seconds,\n"
     "message; numbers that do not exist are null"},
    {"--verbose", "", "print the solver's progress log to stderr"},
    {"--help", "", "this text"},
};

constexpr const char* help_tail = R"(
exit status: 0 optimal or feasible (a solution exists); 1 infeasible, unbounded, or a limit
without a solution; 2 a file that cannot be read (the message names the line), bad options, or
a solver error.
)";

std::string number_text(double v) {
  return std::isnan(v) ? "-" : cli::number(v, 12);
}

int run(std::span<const std::string> argv) {
  cli::args a(argv, options);
  if (a.flag("--help")) {
    std::cout << cli::help_text(help_head, options, help_tail, 19);
    return cli::exit_ok;
  }
  if (a.positional().size() != 1) {
    return cli::report_error("milp", "expected one model file (see --help)");
  }
  const std::string file = a.positional()[0];

  milp::options opt;
  opt.time_limit = a.number("--time-limit", opt.time_limit);  // (ranges: the table's)
  opt.relative_gap = a.number("--gap", opt.relative_gap);
  opt.feasibility_only = a.flag("--feasibility");
  if (auto c = a.value("--cuts")) {
    opt.cuts = *c == "none" ? "" : *c;
    if (opt.cuts.find_first_not_of("gmcp") != std::string::npos)
      return cli::report_error("milp", "--cuts takes letters from g, m, c, p, or none");
  }
  opt.verbosity = a.flag("--verbose") ? 1 : 0;
  opt.log = &std::cerr;

  milp::model m;
  std::vector<milp::file_warning> warnings;
  try {
    m = milp::read_model_file(file, &warnings);
  } catch (const milp::format_error& e) {
    return cli::report_error("milp", file + ":" + std::to_string(e.line()) + ": " + e.message());
  } catch (const std::exception& e) {
    return cli::report_error("milp", e.what());
  }
  for (const auto& w : warnings)
    std::cerr << "vernacopter milp: " << file << ":" << w.line << ": warning: " << w.message
              << '\n';
  if (opt.verbosity > 0)
    std::cerr << "model " << m.name() << ": " << m.num_rows() << " rows, " << m.num_variables()
              << " columns (" << m.num_integer() << " integer), " << m.num_nonzeros()
              << " nonzeros\n";

  const milp::result r = milp::solve(m, opt);

  if (auto out = a.value("--solution")) {
    if (r.has_solution()) {
      vernacopter::io::output_file s(*out, std::ios::out);
      s << "# " << milp::to_string(r.status) << " objective " << std::setprecision(17)
        << r.objective << '\n';
      for (int j = 0; j < m.num_variables(); ++j)
        s << m.var(j).name << ' ' << r.x[static_cast<std::size_t>(j)] << '\n';
      s.close();  // the buffered text reaches the file (or fails: /dev/full) only here
      if (!s) {
        return cli::report_error("milp", "cannot write '" + *out + "'");
      }
    } else {
      std::cerr << "vernacopter milp: no solution to write to '" << *out << "'\n";
    }
  }

  if (a.flag("--json")) {
    nlohmann::json j;
    j["status"] = std::string(milp::to_string(r.status));
    j["objective"] = r.has_solution() ? r.objective : std::numeric_limits<double>::quiet_NaN();
    j["bound"] = r.bound;
    j["gap"] = r.gap;
    j["nodes"] = r.nodes;
    j["seconds"] = r.seconds;
    j["first_incumbent_seconds"] = r.first_incumbent_seconds;
    j["message"] = r.message;
    for (const auto& w : warnings)
      j["warnings"].push_back({{"line", w.line}, {"message", w.message}});
    // NaN and infinities become null.
    std::cout << cli::dump(j) << '\n';
  } else {
    std::cout << "status     " << milp::to_string(r.status) << '\n'
              << "objective  " << number_text(r.has_solution() ? r.objective : NAN) << '\n'
              << "bound      " << number_text(r.bound) << '\n'
              << "gap        " << number_text(r.gap) << '\n'
              << "nodes      " << r.nodes << '\n'
              << "seconds    " << number_text(r.seconds) << '\n';
    if (!r.message.empty()) std::cout << "message    " << r.message << '\n';
  }
  switch (r.status) {
    case milp::status::optimal:
    case milp::status::feasible:
      return cli::exit_ok;
    case milp::status::error:
      return cli::exit_usage;
    default:
      return cli::exit_negative;
  }
}

[[maybe_unused]] const bool registered =
    cli::register_command("milp", {"solve an MPS or LP model file with the bundled solver", run});

}  // namespace milp_command
