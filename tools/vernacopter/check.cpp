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

#include <vernacopter/agent/extract.hpp>
#include <vernacopter/plan/scenario.hpp>
#include <vernacopter/stl/measure.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>

#include "args.hpp"
#include "command.hpp"
#include "report_error.hpp"
#include "spec_input.hpp"

namespace {

namespace cli = vernacopter::cli;
namespace stl = vernacopter::stl;
namespace plan = vernacopter::plan;
namespace agent = vernacopter::agent;

constexpr const char* help_text =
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
  --scenario S   a scenario name (reach_avoid, treasure_hunt: files shipped in
                 share/vernacopter/scenarios; VERNACOPTER_SCENARIO_PATH adds directories)
                 or a scenario JSON file
  --seconds      bare numbers in time windows are seconds
  --json         print one JSON object instead:
                   {"ok": true, "formula": "...", "horizon": N}
                   {"ok": false, "error": {"line": L, "column": C, "message": "...",
                    "found": "...", "expected": "...", "suggestions": [...]}}
                 with --reply also "spec" (the extracted text); line and column are 0 when the
                 reply holds no specification
  --reply FILE   the specification is the one in this chat reply
  --help         this text

exit status: 0 a valid specification; 1 an invalid one (or a reply without one); 2 bad usage,
an unknown or malformed scenario, or a file that cannot be read.
)";

std::string number(double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return std::string(buf, res.ptr);
}

/// JSON text; invalid UTF-8 in the input (echoed in messages) is replaced, never fatal.
std::string dump(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

int run(std::span<const std::string> argv) {
  cli::args a(argv, {"--seconds", "--json", "--help"}, {"--scenario", "--reply"});
  if (a.flag("--help")) {
    std::cout << help_text;
    return cli::exit_ok;
  }
  auto usage = [](const std::string& why) {
    return cli::report_error("check", why + " (see vernacopter check --help)");
  };
  const auto scenario_arg = a.value("--scenario");
  if (!scenario_arg) return usage("--scenario is required");
  const auto reply_file = a.value("--reply");
  const auto& pos = a.positional();
  if (reply_file && !pos.empty()) return usage("give either SPEC, '-' or --reply FILE, not both");
  if (!reply_file && pos.empty()) return usage("no specification: give SPEC, '-' or --reply FILE");
  if (pos.size() > 1)
    for (const auto& p : pos)
      if (p == "-") return usage("'-' (read standard input) cannot be combined with SPEC");

  const auto loaded = cli::load_scenario_arg("check", *scenario_arg);
  if (!loaded) return cli::exit_usage;
  const plan::scenario& sc = *loaded;

  // The input text: a spec, or a reply to extract one from.
  const auto read = cli::read_spec_input("check", reply_file, pos);
  if (!read) return cli::exit_usage;
  const std::string& input = *read;

  const bool json = a.flag("--json");
  nlohmann::json out;
  std::string spec = input;
  if (reply_file) {
    try {
      spec = agent::extract_spec(input).spec;
      out["spec"] = spec;
    } catch (const agent::extract_error& e) {
      if (json) {
        out["ok"] = false;
        out["error"] = {{"line", 0}, {"column", 0}, {"message", e.what()}};
        std::cout << dump(out) << '\n';
      } else {
        std::cout << "error: " << e.what() << '\n';
      }
      return cli::exit_negative;
    }
  }

  const stl::scene scene(sc.boxes());
  stl::parse_options options;
  options.seconds = a.flag("--seconds");
  options.dt = sc.dt;
  options.horizon = sc.steps();
  try {
    const stl::formula f = stl::parse(spec, scene, options);
    const std::string text = stl::to_string(f, scene);
    const int h = stl::horizon(f);
    if (json) {
      out["ok"] = true;
      out["formula"] = text;
      out["horizon"] = h;
      std::cout << dump(out) << '\n';
    } else {
      std::cout << text << "\nhorizon: " << h << " steps (" << number(h * sc.dt)
                << " s at dt = " << number(sc.dt) << " s; scenario " << sc.name
                << " has N = " << sc.steps() << ")\n";
    }
    return cli::exit_ok;
  } catch (const stl::parse_error& e) {
    if (json) {
      out["ok"] = false;
      out["error"] = {{"line", e.line()},         {"column", e.column()},
                      {"message", e.message()},   {"found", e.found()},
                      {"expected", e.expected()}, {"suggestions", e.suggestions()}};
      std::cout << dump(out) << '\n';
    } else {
      if (reply_file) std::cout << "specification: " << spec << '\n';
      std::cout << "error: " << e.what() << '\n'
                << cli::caret_display(cli::line_of(spec, e.line()), e.column());
    }
    return cli::exit_negative;
  }
}

const bool registered = cli::register_command(
    "check", {"parse and check a specification (or a chat reply) against a scenario", run});

}  // namespace
