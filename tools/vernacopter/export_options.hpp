#pragma once
// What `vernacopter export` and the `--export FORMAT:FILE` option of plan, solve and simulate
// share: the formats (exports/), their options (--rate, --origin, --tolerance) and the writing
// of a path in one of them.

#include <iostream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <vernacopter/exports/crazyswarm.hpp>
#include <vernacopter/exports/curve.hpp>
#include <vernacopter/exports/format.hpp>
#include <vernacopter/exports/qgc_plan.hpp>
#include <vernacopter/exports/setpoints.hpp>
#include <vernacopter/io/redact.hpp>
#include <vernacopter/mission/path.hpp>

#include "args.hpp"
#include "output.hpp"

namespace vernacopter::cli {

/// The options of an export's format (read_export_options), with `vernacopter export`'s help;
/// the commands with --export FORMAT:FILE take them unlisted (their --export names them).
inline const option_table format_options = {
    {"--rate", "HZ", "setpoints per second (default 100)", range{0, 10000, true, false, " Hz", {}}},
    {"--origin", "LAT,LON,ALT",
     "where the scenario's (0, 0, 0) is: degrees and metres above mean sea\n"
     "level (qgc-plan; x is east, y north, z up)"},
    {"--tolerance", "M",
     "qgc-plan: how far a leg may pass from the path's waypoints (default\n"
     "0.01 m)",
     between(0, 100, " m")},
};

struct export_request {
  exports::format format = exports::format::crazyswarm;
  std::string file;  ///< "-": standard output
  double rate = 100;
  std::optional<exports::geo_origin> origin;
  double tolerance = 0.01;

  std::string format_name() const { return std::string(exports::to_string(format)); }
};

/// Reads the format called `format_name` and its options into `r` (the file set by the
/// caller): the usage error's text, or nothing.
inline std::optional<std::string> read_export_options(const args& a, std::string_view format_name,
                                                      export_request& r) {
  const auto f = exports::parse_format(format_name);
  if (!f) return text::unknown_name(exports::format_names, "the export format", format_name);
  r.format = *f;
  std::optional<std::vector<double>> o;
  try {
    r.rate = a.number("--rate", r.rate);
    r.tolerance = a.number("--tolerance", r.tolerance);
    o = a.numbers("--origin", 3);  // LAT,LON,ALT
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (o) {
    const auto& v = *o;
    r.origin = exports::geo_origin{v[0], v[1], v[2]};
    if (auto why = exports::origin_problem(*r.origin); !why.empty()) return "--origin: " + why;
  }
  if (r.format == exports::format::qgc_plan && !r.origin)
    return "qgc-plan needs --origin LAT,LON,ALT (where the scenario's (0, 0, 0) is)";
  return std::nullopt;
}

/// --export FORMAT:FILE and its options, or nothing when --export is absent; `error` gets the
/// usage error's text.
inline std::optional<export_request> read_export_flag(const args& a, std::string& error) {
  const auto e = a.value("--export");
  if (!e) {
    for (const char* o : {"--rate", "--origin", "--tolerance"})
      if (a.value(o)) error = std::string(o) + " goes with --export FORMAT:FILE";
    return std::nullopt;
  }
  const auto colon = e->find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == e->size()) {
    error = "--export takes FORMAT:FILE (" + text::listed_names(exports::format_names) +
            "), not '" + *e + "'";
    return std::nullopt;
  }
  export_request r;
  r.file = e->substr(colon + 1);
  if (auto why = read_export_options(a, e->substr(0, colon), r)) {
    error = *why;
    return std::nullopt;
  }
  return r;
}

/// The file's text for `path`, and what to say about it.
struct export_text {
  std::string text, note;
};

/// The velocity rows (3..5) of a 6 × (N+1) state trace as one triple per sample; empty (the
/// export then reads the path the forward-Euler way) unless there is one column per waypoint.
inline std::vector<exports::vec3> state_velocities(const Eigen::MatrixXd& states,
                                                   std::size_t waypoints) {
  std::vector<exports::vec3> v;
  if (states.rows() < 6 || static_cast<std::size_t>(states.cols()) != waypoints) return v;
  for (Eigen::Index k = 0; k < states.cols(); ++k)
    v.push_back({states(3, k), states(4, k), states(5, k)});
  return v;
}

/// `path` (with the velocity of each waypoint, or none: see exports/curve.hpp) in the format of
/// `r`; std::invalid_argument when it cannot be exported.
inline export_text export_path(const export_request& r, const mission::path& path,
                               std::span<const exports::vec3> velocities = {}) {
  export_text out;
  if (r.format == exports::format::qgc_plan) {
    const exports::qgc_mission m = exports::qgc_plan(path, *r.origin, r.tolerance);
    out.text = dump(m.plan, 4) + "\n";
    out.note = "qgc-plan: " + m.timing_note;
    return out;
  }
  const exports::curve c = exports::flight_curve(path, velocities);
  const std::string cut = std::string("; one cubic a step through every sample's position and ") +
                          (velocities.empty() ? "forward-Euler velocity" : "velocity") +
                          " (C1; the acceleration steps at the samples), peak " +
                          number(c.peak_speed, 3) + " m/s and " + number(c.peak_acceleration, 3) +
                          " m/s^2 per axis";
  if (r.format == exports::format::crazyswarm) {
    out.text = exports::crazyswarm_csv(c);
    out.note = "crazyswarm: " + std::to_string(c.pieces.size()) + " pieces, " +
               number(c.end() - c.start()) + " s" + cut;
    return out;
  }
  const auto sp = exports::setpoints(c, r.rate);
  const bool as_json = r.file.size() >= 5 && r.file.compare(r.file.size() - 5, 5, ".json") == 0;
  out.text =
      as_json ? dump(exports::setpoints_json(sp, r.rate), 1) + "\n" : exports::setpoints_csv(sp);
  out.note = "setpoints: " + std::to_string(sp.size()) + " at " + number(r.rate) + " Hz" +
             (as_json ? " (JSON)" : " (CSV)") + cut;
  return out;
}

/// Writes `path` as `r` asks (FILE "-": standard output); returns the note for a person;
/// std::runtime_error or std::invalid_argument when it cannot.
inline std::string write_export(const export_request& r, const mission::path& path,
                                std::span<const exports::vec3> velocities = {}) {
  const export_text t = export_path(r, path, velocities);
  if (r.file == "-") {
    std::cout << t.text;
  } else {
    io::output_file f(r.file);
    f << t.text;
    if (!f.close()) throw std::runtime_error("cannot write " + r.file);
  }
  return t.note;
}

}  // namespace vernacopter::cli
