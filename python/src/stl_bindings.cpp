// The STL half of the Python module: scenarios, parse, Formula, robustness and the online
// monitor. The planner, the translator, the simulation and the agent are in plan_bindings.cpp.

#include <string>
#include <vector>

#include <vernacopter/agent/extract.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/caret.hpp>
#include <vernacopter/stl/measure.hpp>
#include <vernacopter/stl/monitor.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>
#include <vernacopter/stl/robustness.hpp>

#include "common.hpp"
#include "scenario_dirs.hpp"  // tools/vernacopter/: where `--scenario NAME` looks

namespace vernacopter::python {

exceptions& errors() {
  static exceptions e;
  return e;
}

namespace {

scenario_ptr load(const std::string& name_or_path, const std::vector<std::string>& extra_dirs) {
  const std::vector<std::filesystem::path> own(extra_dirs.begin(), extra_dirs.end());
  const std::vector<std::filesystem::path> dirs = cli::scenario_dirs(own);
  try {
    const std::filesystem::path file = mission::find_scenario(name_or_path, dirs);
    auto out = std::make_shared<scenario_object>();
    out->s = mission::load_scenario(file);
    out->file = file.string();
    return out;
  } catch (const mission::scenario_error& e) {
    PyErr_SetString(errors().scenario_error.ptr(), e.what());
    throw py::error_already_set();
  }
}

[[noreturn]] void raise_parse_error(const stl::parse_error& e, std::string_view text) {
  py::object err = errors().parse_error(e.what());
  err.attr("message") = e.message();
  err.attr("line") = e.line();
  err.attr("column") = e.column();
  err.attr("found") = e.found();
  err.attr("expected") = e.expected();
  err.attr("suggestions") = e.suggestions();
  err.attr("caret") = stl::caret_text(text, e.line(), e.column());
  PyErr_SetObject(errors().parse_error.ptr(), err.ptr());
  throw py::error_already_set();
}

formula_object parse(const std::string& text, const scenario_ptr& sc, bool seconds, bool reply) {
  std::string spec = text;
  if (reply) {
    try {
      spec = agent::extract_spec(text).spec;
    } catch (const agent::extract_error& e) {
      py::object err = errors().parse_error(e.what());
      err.attr("message") = e.what();
      err.attr("line") = 0;
      err.attr("column") = 0;
      err.attr("found") = "";
      err.attr("expected") = "a specification between < and >";
      err.attr("suggestions") = py::list();
      err.attr("caret") = "";
      PyErr_SetObject(errors().parse_error.ptr(), err.ptr());
      throw py::error_already_set();
    }
  }
  const stl::parse_options po = sc->s.parse_options(seconds);
  try {
    return formula_object{stl::parse(spec, sc->s.scene(), po), sc};
  } catch (const stl::parse_error& e) {
    raise_parse_error(e, spec);
  }
}

/// Runs an evaluation of `f` on the states with the GIL released; the evaluators' errors
/// (horizon past the trace, too few rows) become ValueError.
template <class G>
auto evaluate(const formula_object& f, const py::handle& states, G&& g) {
  const states_view v = states_view::of(states);
  try {
    py::gil_scoped_release release;
    return v.visit([&](const auto& m) { return g(f.f, m); });
  } catch (const std::out_of_range& e) {
    throw py::value_error(e.what());
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

py::tuple box_tuple(const stl::box& b) {
  return py::make_tuple(b.xmin, b.xmax, b.ymin, b.ymax, b.zmin, b.zmax);
}

}  // namespace

void bind_stl(py::module_& m) {
  py::class_<scenario_object, std::shared_ptr<scenario_object>>(m, "Scenario", R"(A planning scene
read from a scenario JSON file (load_scenario): the workspace, the objects with their boxes and
roles, the start, the vehicle limits and the time grid (dt, steps).)")
      .def_property_readonly(
          "name", [](const scenario_object& s) { return s.s.name; },
          "The scenario's name (reach_avoid, treasure_hunt, ...).")
      .def_property_readonly(
          "title", [](const scenario_object& s) { return s.s.title; }, "A one-line title.")
      .def_property_readonly(
          "command", [](const scenario_object& s) { return s.s.command; },
          "The task as a person would say it.")
      .def_property_readonly(
          "file", [](const scenario_object& s) { return s.file; },
          "The JSON file it was read from.")
      .def_property_readonly(
          "dt", [](const scenario_object& s) { return s.s.dt; }, "Seconds per planning step.")
      .def_property_readonly(
          "steps", [](const scenario_object& s) { return s.s.steps(); },
          "N: samples are k = 0..N, k*dt seconds from the start.")
      .def_property_readonly(
          "horizon_seconds", [](const scenario_object& s) { return s.s.horizon_seconds; },
          "The planning horizon in seconds.")
      .def_property_readonly(
          "start", [](const scenario_object& s) { return s.s.start; },
          "The start position (x, y, z), m.")
      .def_property_readonly(
          "max_speed", [](const scenario_object& s) { return s.s.max_speed; },
          "Speed limit per axis, m/s.")
      .def_property_readonly(
          "max_acceleration", [](const scenario_object& s) { return s.s.max_acceleration; },
          "Acceleration limit per axis, m/s^2.")
      .def_property_readonly(
          "workspace", [](const scenario_object& s) { return box_tuple(s.s.workspace); },
          "The workspace box (xmin, xmax, ymin, ymax, zmin, zmax), m.")
      .def_property_readonly(
          "objects",
          [](const scenario_object& s) {
            py::dict out;
            for (const auto& o : s.s.objects)
              out[py::str(o.name)] =
                  py::make_tuple(std::string(mission::to_string(o.role)), box_tuple(o.box));
            return out;
          },
          "The objects in file order: name -> (role, (xmin, xmax, ymin, ymax, zmin, zmax)).")
      .def("__repr__", [](const scenario_object& s) {
        return "Scenario('" + s.s.name + "', " + std::to_string(s.s.steps()) + " steps of " +
               py::str(py::float_(s.s.dt)).cast<std::string>() + " s)";
      });

  m.def("_load_scenario", &load, py::arg("name_or_path"), py::arg("extra_dirs"),
        "load_scenario without the package's own data directory (use load_scenario).");

  py::class_<formula_object>(m, "Formula", R"(A parsed STL formula (parse, translate). str() gives
it in the mathematical syntax with the scenario's names; horizon is the number of steps after
k = 0 that its value at 0 reads.)")
      .def("__str__", &formula_object::text)
      .def("__repr__", [](const formula_object& f) { return "Formula('" + f.text() + "')"; })
      .def_property_readonly(
          "horizon", [](const formula_object& f) { return stl::horizon(f.f); },
          "Steps after k = 0 that the formula's value at k = 0 depends on.")
      .def_property_readonly(
          "state_dims", [](const formula_object& f) { return stl::measure(f.f).state_dims; },
          "How many state rows it reads: 3 (positions) or up to 6 (velocities too).")
      .def_property_readonly(
          "scenario", [](const formula_object& f) { return f.scenario; },
          "The scenario whose names it uses.")
      .def(
          "seconds",
          [](const formula_object& f) {
            return stl::to_string_seconds(f.f, f.scenario->s.scene(), f.scenario->s.dt);
          },
          "The formula with every window in seconds (parse(..., seconds=True) reads it back).")
      .def(
          "__eq__", [](const formula_object& a, const formula_object& b) { return a.f == b.f; },
          py::is_operator());

  m.def("parse", &parse, py::arg("text"), py::arg("scenario"), py::kw_only(),
        py::arg("seconds") = false, py::arg("reply") = false,
        R"(Parses an STL specification against a scenario (as `vernacopter check` does).

text: the spec, in the VernaCopter method-chaining syntax or the mathematical one
  ('F[0,35] inside(goal) & G[0,35] outside(obstacle1)'); with reply=True a chat reply
  holding one between < and >.
scenario: a Scenario (load_scenario).
seconds: bare numbers in windows are seconds (otherwise steps, unless suffixed with s).
Returns a Formula. Raises ParseError (a ValueError) with .line, .column (1-based), .message,
.found, .expected, .suggestions and .caret (the line with a caret under the column).)");

  m.def(
      "robustness",
      [](const formula_object& f, const py::handle& states, int k) {
        return evaluate(f, states, [k](const stl::formula& g, const auto& map) {
          return stl::robustness(g, map, k);
        });
      },
      py::arg("formula"), py::arg("states"), py::arg("k") = 0,
      R"(The robustness rho(formula, k) of a trajectory (the independent evaluator the planner checks
its plans with).

states: numpy.ndarray, float64, shape (3, N+1) or (6, N+1): rows x, y, z (and vx, vy, vz),
  one column per sample. Read in place, never copied, in any memory order (C, Fortran or a
  strided view); another dtype raises TypeError, another shape or a negative stride
  ValueError. The GIL is released while it runs.
k: the sample to evaluate at. Raises ValueError if the formula's horizon runs past the last
  sample from k, or it reads velocities and states has 3 rows.)");

  m.def(
      "robustness_signal",
      [](const formula_object& f, const py::handle& states) {
        Eigen::VectorXd out = evaluate(f, states, [](const stl::formula& g, const auto& map) {
          return stl::robustness_signal(g, map);
        });
        return to_numpy(std::move(out));
      },
      py::arg("formula"), py::arg("states"),
      R"(rho(formula, k) for every sample k = 0..N as a numpy array (windows clipped at the last
sample). states as for robustness().)");

  py::class_<stl::robustness_interval>(m, "Interval", R"(rho(formula, 0) known to lie in
[lower, upper] (Monitor.interval).)")
      .def_readonly("lower", &stl::robustness_interval::lower, "Lower bound of rho.")
      .def_readonly("upper", &stl::robustness_interval::upper, "Upper bound of rho.")
      .def_property_readonly("satisfied", &stl::robustness_interval::satisfied,
                             "Every continuation satisfies the formula (lower > 0).")
      .def_property_readonly("violated", &stl::robustness_interval::violated,
                             "No continuation satisfies it (upper < 0).")
      .def_property_readonly("decided", &stl::robustness_interval::decided,
                             "satisfied or violated.")
      .def_property_readonly("exact", &stl::robustness_interval::exact, "lower == upper.")
      .def("__iter__",
           [](const stl::robustness_interval& r) {
             return py::iter(py::make_tuple(r.lower, r.upper));
           })
      .def("__repr__", [](const stl::robustness_interval& r) {
        return "Interval(" + py::repr(py::float_(r.lower)).cast<std::string>() + ", " +
               py::repr(py::float_(r.upper)).cast<std::string>() + ")";
      });

  struct monitor_object {
    stl::monitor m;
    formula_object f;
  };
  py::class_<monitor_object>(m, "Monitor", R"(Online monitor: rho(formula, 0) of a signal that
arrives one sample at a time, as a robust satisfaction interval after each sample
(include/vernacopter/stl/monitor.hpp).

    mon = Monitor(formula, scenario)   # bounds from the scenario's workspace; or Monitor(formula)
    for x in flown_states.T:
        mon.push(x)
        if mon.interval().violated: ...
    mon.finish()                       # the trace ends: the interval collapses to one value)")
      .def(py::init([](const formula_object& f, const std::optional<scenario_ptr>& sc) {
             try {
               if (sc)
                 return monitor_object{stl::monitor(f.f, stl::state_bounds::of((*sc)->s.workspace)),
                                       f};
               return monitor_object{stl::monitor(f.f), f};
             } catch (const std::invalid_argument& e) {
               throw py::value_error(e.what());
             }
           }),
           py::arg("formula"), py::arg("scenario") = py::none(),
           R"(formula: a Formula. scenario: when given, positions at samples not seen yet are taken
to lie in its workspace box (tighter intervals); otherwise they are unbounded.)")
      .def(
          "push",
          [](monitor_object& mo,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
            if (x.ndim() != 1)
              throw py::value_error("push: a sample is a 1-D array of 3 or 6 components");
            try {
              mo.m.push(x.data(), static_cast<int>(x.shape(0)));
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            } catch (const std::logic_error& e) {
              throw py::value_error(e.what());
            }
            return mo.m.interval();
          },
          py::arg("state"),
          R"(Adds the next sample (x, y, z[, vx, vy, vz]) and returns the interval after it. Raises
ValueError for a short or NaN state, a value outside the bounds, or a push after finish().)")
      .def(
          "interval", [](const monitor_object& mo) { return mo.m.interval(); },
          "rho(formula, 0) in [lower, upper], from the samples so far.")
      .def(
          "finish",
          [](monitor_object& mo) {
            try {
              mo.m.finish();
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
            return mo.m.interval();
          },
          "Ends the trace at the last sample (windows clipped there, as robustness_signal does) "
          "and returns the final interval.")
      .def_property_readonly(
          "samples", [](const monitor_object& mo) { return mo.m.samples(); },
          "Samples pushed so far.")
      .def_property_readonly(
          "horizon", [](const monitor_object& mo) { return mo.m.horizon(); },
          "Samples 0..horizon decide rho(formula, 0).")
      .def_property_readonly(
          "finished", [](const monitor_object& mo) { return mo.m.finished(); },
          "finish() was called.");
}

}  // namespace vernacopter::python
