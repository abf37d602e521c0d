// `export_plan`: a plan's path in a flight stack's format, as `vernacopter export` writes it
// (tools/vernacopter/export_options.hpp's export_path, exports/).

#include <optional>
#include <string>
#include <vector>

#include <vernacopter/exports/format.hpp>
#include <vernacopter/mission/path.hpp>
#include <vernacopter/text/names.hpp>

#include "common.hpp"
#include "export_options.hpp"  // tools/vernacopter/: the formats as the CLI writes them

namespace vernacopter::python {

void bind_export(py::module_& m) {
  m.def(
      "_export",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& times,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& positions,
         const std::string& format, double rate, const std::optional<std::vector<double>>& origin,
         double tolerance, bool json,
         const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>&
             velocities) {
        const auto f = exports::parse_format(format);
        if (!f) throw py::value_error(text::unknown_name(exports::format_names, "format", format));
        if (!(rate > 0 && rate <= 10000)) throw py::value_error("rate must be in (0, 10000] Hz");
        if (!(tolerance >= 0 && tolerance <= 100))
          throw py::value_error("tolerance must be from 0 to 100 m");
        if (times.ndim() != 1 || positions.ndim() != 2 || positions.shape(0) < 3 ||
            positions.shape(1) != times.shape(0))
          throw py::value_error("the result's times and states do not match");
        cli::export_request r;
        r.format = *f;
        r.file = json ? "plan.json" : "plan.csv";  // setpoints: JSON or CSV by the name
        r.rate = rate;
        r.tolerance = tolerance;
        if (origin) {
          if (origin->size() != 3) throw py::value_error("origin is (lat, lon, alt)");
          r.origin = exports::geo_origin{(*origin)[0], (*origin)[1], (*origin)[2]};
          if (auto why = exports::origin_problem(*r.origin); !why.empty())
            throw py::value_error("origin: " + why);
        } else if (*f == exports::format::qgc_plan) {
          throw py::value_error("qgc-plan needs origin=(lat, lon, alt), where (0, 0, 0) is");
        }
        mission::path p;
        const auto t = times.unchecked<1>();
        const auto x = positions.unchecked<2>();
        for (py::ssize_t k = 0; k < times.shape(0); ++k)
          p.push_back({t(k), {x(0, k), x(1, k), x(2, k)}});
        std::vector<exports::vec3> v;
        if (velocities) {
          if (velocities->ndim() != 2 || velocities->shape(0) != 3 ||
              velocities->shape(1) != times.shape(0))
            throw py::value_error("the result's velocities do not match its times");
          const auto u = velocities->unchecked<2>();
          for (py::ssize_t k = 0; k < times.shape(0); ++k) v.push_back({u(0, k), u(1, k), u(2, k)});
        }
        try {
          const cli::export_text out = cli::export_path(r, p, v);
          return py::make_tuple(out.text, out.note);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
      },
      py::arg("times"), py::arg("positions"), py::arg("format"), py::arg("rate"), py::arg("origin"),
      py::arg("tolerance"), py::arg("json"), py::arg("velocities") = py::none(),
      "export_plan without the result object (use export_plan).");
}

}  // namespace vernacopter::python
