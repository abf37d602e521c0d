// `vernacopter export`: a planned path for a real flight stack (Crazyswarm2, a setpoint follower
// such as PX4 offboard, QGroundControl), from the JSON that solve, plan or simulate printed.
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/io/bounded_read.hpp>
#include <vernacopter/mission/path.hpp>

#include "args.hpp"
#include "command.hpp"
#include "export_options.hpp"
#include "report_error.hpp"
#include "spec_input.hpp"

namespace export_command {

namespace cli = vernacopter::cli;
namespace mission = vernacopter::mission;
namespace io = vernacopter::io;

constexpr const char* help_head =
    R"(usage: vernacopter export --format FORMAT --from RESULT.json [--out FILE] [options]

Writes a planned path for a flight stack. RESULT.json is what `vernacopter solve` or `plan`
printed with --json (or solve wrote with --out): its "waypoints", [t, x, y, z] per sample,
and "velocities", [vx, vy, vz] per sample, if it has them;
`-` reads standard input. The same files come straight from solve, plan and simulate with
--export FORMAT:FILE.

formats:
  crazyswarm   the piecewise-polynomial CSV of Crazyswarm2's uav_trajectory (loadcsv,
               uploadTrajectory): Duration,x^0..x^7,y^0..y^7,z^0..z^7,yaw^0..yaw^7, one line per
               piece, yaw 0
  setpoints    t,x,y,z,vx,vy,vz,ax,ay,az at --rate Hz (CSV; JSON when --out ends in .json)
  qgc-plan     a QGroundControl .plan mission (PX4, ArduPilot) of waypoints at the path's
               corners with hold times and leg speeds, from --origin
Both crazyswarm and setpoints are one C1 curve, a cubic per planning step through both of its
samples with their velocities (the result's "velocities"; without them the forward-Euler
velocities of the waypoints): it passes every sample exactly, and its acceleration steps at
the samples. The output says the curve's peak speed and acceleration. qgc-plan keeps the
timing only as holds and mean leg speeds, which the output says too. docs/exports.md has the
details.

options:
)";

const cli::option_table options = cli::joined({
    cli::option_table{
        {"--format", "F", "crazyswarm, setpoints or qgc-plan"},
        {"--from", "FILE", "the JSON of solve, plan or simulate (`-`: standard input)"},
        {"--out", "FILE", "where the export goes (default: standard output)"},
    },
    cli::format_options,
    cli::option_table{
        {"--help", "", "this text"},
        {"--export", "FORMAT:FILE"},  // (solve's, plan's and simulate's: refused, pointing there)
    },
});

constexpr const char* help_tail = R"(
exit status: 0 written; 2 bad usage, a file that cannot be read or written, or a result
without a path.
)";

/// The path of a result JSON: its "waypoints" [[t, x, y, z], ...].
mission::path path_of(const nlohmann::json& j, const std::string& name) {
  if (!j.is_object() || !j.contains("waypoints") || !j["waypoints"].is_array())
    throw std::invalid_argument(name + " has no \"waypoints\": not the JSON of solve or plan");
  mission::path p;
  for (const auto& w : j["waypoints"]) {
    if (!w.is_array() || w.size() != 4)
      throw std::invalid_argument(name + ": a waypoint is not [t, x, y, z]");
    mission::waypoint q;
    q.t = w[0].get<double>();
    for (std::size_t i = 0; i < 3; ++i) q.p[i] = w[i + 1].get<double>();
    p.push_back(q);
  }
  if (p.size() < 2)
    throw std::invalid_argument(name + " holds no planned path (status " +
                                j.value("status", std::string("unknown")) + ")");
  mission::check_path(p);
  return p;
}

/// Its "velocities" [[vx, vy, vz], ...], one per waypoint, or none (a file without them).
std::vector<vernacopter::exports::vec3> velocities_of(const nlohmann::json& j,
                                                      const std::string& name,
                                                      std::size_t waypoints) {
  std::vector<vernacopter::exports::vec3> v;
  if (!j.contains("velocities")) return v;
  const auto& vs = j["velocities"];
  if (!vs.is_array() || vs.size() != waypoints)
    throw std::invalid_argument(name + ": \"velocities\" is not one [vx, vy, vz] per waypoint");
  for (const auto& x : vs) {
    if (!x.is_array() || x.size() != 3 || !x[0].is_number() || !x[1].is_number() ||
        !x[2].is_number())
      throw std::invalid_argument(name + ": a velocity is not [vx, vy, vz]");
    v.push_back({x[0].get<double>(), x[1].get<double>(), x[2].get<double>()});
  }
  return v;
}

int run(std::span<const std::string> argv) {
  cli::args a(argv, options);
  if (a.flag("--help")) {
    std::cout << cli::help_text(help_head, options, help_tail);
    return cli::exit_ok;
  }
  auto usage = [](const std::string& why) { return cli::usage_error("export", why); };
  if (!a.positional().empty()) return usage("unexpected argument '" + a.positional().front() + "'");
  if (a.value("--export"))
    return usage("--export belongs to plan, solve and simulate; use --format");
  if (!a.value("--format"))
    return usage("--format is required (" +
                 vernacopter::text::joined_names(vernacopter::exports::format_names) + ")");
  if (!a.value("--from")) return usage("--from RESULT.json is required");
  cli::export_request r;
  r.file = a.value("--out").value_or("-");
  if (auto why = cli::read_export_options(a, *a.value("--format"), r)) return usage(*why);
  const std::string from = *a.value("--from");
  constexpr std::size_t limit = 64 << 20;
  try {
    std::string text;
    if (from == "-") {
      auto t = io::read_bounded(std::cin, limit);
      if (!t)
        throw io::read_error("standard input is larger than the limit of " + io::size_text(limit));
      text = std::move(*t);
    } else {
      text = io::read_bounded_file(from, limit, "result file");
    }
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded()) throw std::invalid_argument(from + " is not JSON");
    const mission::path p = path_of(j, from);
    const std::string note = cli::write_export(r, p, velocities_of(j, from, p.size()));
    std::cerr << "vernacopter export: " << note
              << (r.file == "-" ? std::string() : "; written to " + r.file) << '\n';
  } catch (const std::exception& e) {
    return cli::report_error("export", e.what());
  }
  return cli::exit_ok;
}

const bool registered = cli::register_command(
    "export", {"write a planned path for Crazyswarm2, a setpoint follower or QGroundControl", run});

}  // namespace export_command
