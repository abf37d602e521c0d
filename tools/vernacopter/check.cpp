// `vernacopter check`: parses a specification (or the one in a chat reply) against a scenario
// and prints the normalized formula and its horizon, or the error with a caret.
#include <charconv>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/measure.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>

#include "args.hpp"
#include "command.hpp"
#include "output.hpp"
#include "report_error.hpp"
#include "spec_input.hpp"

namespace check_command {

namespace cli = vernacopter::cli;
namespace stl = vernacopter::stl;
namespace mission = vernacopter::mission;

constexpr const char* help_head =
    R"(usage: vernacopter check --scenario NAME_OR_FILE [--seconds] [--json] (SPEC | --reply FILE | -)

Parses a Signal Temporal Logic specification against the objects of a scenario, as the planner
would, and prints the normalized formula (boxes of the scenario written as inside(name) /
outside(name)) and its horizon in steps, or the first error with its line, column and a caret
under it.

The specification is SPEC (several arguments are joined with spaces), or read from standard
input with `-`, or extracted from a chat reply with --reply FILE (`-` for standard input): the
text between the last '<' and its '>', else the last fenced code block. Error positions are then
relative to that extracted text, which is printed with the error. Input is read up to 64 KiB;
scenario files up to 1 MiB, with at most 10,000 steps.

Both syntaxes are accepted:
  STL_formulas.inside_cuboid(objects["goal"]).eventually(0, 35) & inside(wall).always(0, 35)
  F[0,35] inside(goal) & G[0,35] !inside(wall) & G[0,35] z >= 0.5
Times are steps (k = 0..N, dt apart) unless suffixed with s (F[0s, 20s]); --seconds makes bare
numbers seconds too. Every part of the specification needs a temporal operator, and no time
may exceed the scenario's horizon N = floor(horizon_s / dt).

options:
)";

const cli::option_table options = {
    {"--scenario", "S",
     "a scenario name (reach_avoid, treasure_hunt: files shipped in\n"
     "share/vernacopter/scenarios; VERNACOPTER_SCENARIO_PATH adds directories)\n"
     "or a scenario JSON file"},
    {"--seconds", "", "bare numbers in time windows are seconds"},
    {"--json", "",
     "print one JSON object instead:\n"
     "  {\"ok\": true, \"formula\": \"...\", \"horizon\": N}\n"
     "  {\"ok\": false, \"error\": {\"line\": L, \"column\": C, \"message\": \"...\",\n"
     "   \"found\": \"...\", \"expected\": \"...\", \"suggestions\": [...]}}\n"
     "with --reply also \"spec\" (the extracted text); line and column are 0 when the\n"
     "reply holds no specification"},
    {"--reply", "FILE", "the specification is the one in this chat reply"},
    {"--help", "", "this text"},
};

constexpr const char* help_tail = R"(
exit status: 0 a valid specification; 1 an invalid one (or a reply without one); 2 bad usage,
an unknown or malformed scenario, or a file that cannot be read.
)";

int run(std::span<const std::string> argv) {
  cli::args a(argv, options);
  if (a.flag("--help")) {
    std::cout << cli::help_text(help_head, options, help_tail, 17);
    return cli::exit_ok;
  }
  const auto in = cli::read_command_input("check", a);
  if (!in) return cli::exit_usage;
  const mission::scenario& sc = in->scenario;
  const bool reply = in->is_reply;

  const bool json = a.flag("--json");
  const cli::spec_reading spec = cli::read_spec(in->text, reply, sc, a.flag("--seconds"));
  nlohmann::json out;
  if (reply && (spec.formula || spec.error->line > 0)) out["spec"] = spec.spec;
  if (spec.error) {
    const cli::spec_error& e = *spec.error;
    if (json) {
      out["ok"] = false;
      out["error"] = e.to_json();
      std::cout << cli::dump(out) << '\n';
    } else {
      if (reply && e.line > 0) std::cout << "specification: " << spec.spec << '\n';
      std::cout << "error: " << e.what << '\n' << e.caret;
    }
    return cli::exit_negative;
  }
  spec.report_warnings("check", json ? &out : nullptr);
  const stl::scene scene = sc.scene();
  const std::string text = stl::to_string(*spec.formula, scene);
  const int h = stl::horizon(*spec.formula);
  if (json) {
    out["ok"] = true;
    out["formula"] = text;
    out["horizon"] = h;
    std::cout << cli::dump(out) << '\n';
  } else {
    std::cout << text << "\nhorizon: " << h << " steps (" << cli::number(h * sc.dt)
              << " s at dt = " << cli::number(sc.dt) << " s; scenario " << sc.name
              << " has N = " << sc.steps() << ")\n";
  }
  return cli::exit_ok;
}

const bool registered = cli::register_command(
    "check", {"parse and check a specification (or a chat reply) against a scenario", run});

}  // namespace check_command
