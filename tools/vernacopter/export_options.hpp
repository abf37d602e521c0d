#pragma once
// What `vernacopter export` and the `--export FORMAT:FILE` option of plan, solve and simulate
// share: the formats (exports/), their options (--rate, --origin, --tolerance) and the writing
// of a path in one of them.

#include <iostream>
#include <optional>
#include <set>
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

/// The options of the exports, for the args scanner of a command that exports.
inline const std::set<std::string> export_options = {"--export", "--rate", "--origin",
                                                     "--tolerance"};

inline std::set<std::string> with_export_options(std::set<std::string> own) {
  own.insert(export_options.begin(), export_options.end());
  return own;
}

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
  r.rate = a.number("--rate", r.rate);
  if (!(r.rate > 0 && r.rate <= 10000))
    return "--rate must be a number of Hz from above 0 to 10000";
  r.tolerance = a.number("--tolerance", r.tolerance);
  if (!(r.tolerance >= 0 && r.tolerance <= 100))
    return "--tolerance must be a number of metres from 0 to 100";
  if (auto o = a.value("--origin")) {
    double v[3];
    std::size_t at = 0;
    for (int i = 0; i < 3; ++i) {
      const std::size_t comma = i < 2 ? o->find(',', at) : o->size();
      if (comma == std::string::npos) return "--origin takes LAT,LON,ALT, not '" + *o + "'";
      const std::string part = o->substr(at, comma - at);
      std::size_t used = 0;
      try {
        v[i] = std::stod(part, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (part.empty() || used != part.size())
        return "--origin takes three numbers LAT,LON,ALT, not '" + *o + "'";
      at = comma + 1;
    }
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
