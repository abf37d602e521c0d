#pragma once
/// \file
/// A flight as SVG: the scene with the planned and the flown path (top and side views, as
/// svg.hpp draws them), and below it the tracking error over time against the box tolerance.
///
///     viz::write_flight_svg("flight.svg", scenario, flight);
///
/// The scene part is svg.hpp's document, nested as an inner `<svg>`; the chart shows ‖e‖ and
/// |e| per axis, the 0.1 m tolerance, the largest error, and the gusts as shaded spans.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "../io/redact.hpp"
#include "../sim/simulate.hpp"
#include "svg.hpp"

namespace vernacopter::viz {

struct flight_labels {
  std::string title;       ///< defaults to the scenario's title
  double tolerance = 0.1;  ///< m, drawn on the error chart
};

namespace detail {

/// The flown path thinned to about `hz` points per second (the last one kept).
inline mission::path thinned(const mission::path& p, double hz) {
  mission::path out;
  double next = -1;
  for (const auto& w : p)
    if (w.t >= next) out.push_back(w), next = w.t + 1 / hz;
  if (!p.empty() && !(out.back() == p.back())) out.push_back(p.back());
  return out;
}

inline void error_chart(std::string& out, const sim::flight& f, double left, double top,
                        double width, double height, double tolerance) {
  // Finite scales, whatever the flight: an infinite error once made the tick loop endless.
  auto finite_or = [](double v, double fallback) { return std::isfinite(v) ? v : fallback; };
  const double tmax = std::max(finite_or(f.sim_seconds, 1.0), 1e-9);
  const double emax = std::max({finite_or(f.error.max, 1e9), tolerance}) * 1.15;
  auto px = [&](double t) { return left + t / tmax * width; };
  auto py = [&](double e) { return top + height - e / emax * height; };
  emit(out, "<rect x=\"", num(left), "\" y=\"", num(top), "\" width=\"", num(width), "\" height=\"",
       num(height), "\" fill=\"#fbfbf8\" stroke=\"#222\"/>\n");
  for (const auto& g : f.gusts) {
    const double a = std::max(0.0, g.start), b = std::min(tmax, g.start + g.duration);
    if (a < b)
      emit(out, "<rect x=\"", num(px(a)), "\" y=\"", num(top), "\" width=\"", num(px(b) - px(a)),
           "\" height=\"", num(height), "\" fill=\"#9ecae1\" fill-opacity=\"0.45\"><title>gust ",
           num(g.velocity.norm()), " m/s</title></rect>\n");
  }
  const double ts = tick_step(tmax), es = tick_step(emax);
  // Counted loops: tick_step gives 5 to 10 ticks; 100 is a guard, never a step size.
  for (int k = 0; k <= 100 && k * ts <= tmax + 1e-9; ++k) {
    const double t = k * ts;
    emit(out, "<line x1=\"", num(px(t)), "\" y1=\"", num(top), "\" x2=\"", num(px(t)), "\" y2=\"",
         num(top + height), "\" stroke=\"#e3e3dc\"/><text x=\"", num(px(t)), "\" y=\"",
         num(top + height + 16), "\" text-anchor=\"middle\" class=\"tick\">", num(t), "</text>\n");
  }
  for (int k = 0; k <= 100 && k * es <= emax + 1e-12; ++k) {
    const double e = k * es;
    emit(out, "<line x1=\"", num(left), "\" y1=\"", num(py(e)), "\" x2=\"", num(left + width),
         "\" y2=\"", num(py(e)), "\" stroke=\"#e3e3dc\"/><text x=\"", num(left - 6), "\" y=\"",
         num(py(e) + 4), "\" text-anchor=\"end\" class=\"tick\">", num(e * 100) /* cm */,
         "</text>\n");
  }
  emit(out, "<line x1=\"", num(left), "\" y1=\"", num(py(tolerance)), "\" x2=\"", num(left + width),
       "\" y2=\"", num(py(tolerance)),
       "\" stroke=\"#8b2f2f\" stroke-dasharray=\"6 4\" stroke-width=\"1.5\"/>\n");
  emit(out, "<text x=\"", num(left + width - 4), "\" y=\"", num(py(tolerance) - 5),
       "\" text-anchor=\"end\" class=\"legend\">box tolerance ", num(tolerance * 100),
       " cm</text>\n");
  // Per axis (light), then the norm on top; about 1000 points each.
  const std::size_t step = std::max<std::size_t>(1, f.samples.size() / 1000);
  const char* colors[] = {"#ff9896", "#98df8a", "#aec7e8"};
  for (int axis = 0; axis < 4; ++axis) {
    emit(out, "<polyline fill=\"none\" stroke=\"", axis < 3 ? colors[axis] : "#d62728",
         "\" stroke-width=\"", axis < 3 ? "1" : "1.8", "\" points=\"");
    for (std::size_t i = 0; i < f.samples.size(); i += step) {
      const auto& s = f.samples[i];
      const double e = axis < 3 ? std::abs(s.p[axis] - s.ref[axis]) : s.error;
      emit(out, num(px(s.t)), ",", num(py(e)), " ");
    }
    out += "\"/>\n";
  }
  emit(out, "<circle cx=\"", num(px(f.error.t_max)), "\" cy=\"", num(py(f.error.max)),
       "\" r=\"4\" fill=\"#d62728\"><title>max ", num(f.error.max * 100), " cm at ",
       num(f.error.t_max), " s</title></circle>\n");
  emit(out, "<text x=\"", num(left + width / 2), "\" y=\"", num(top + height + 36),
       "\" text-anchor=\"middle\" class=\"axis\">t [s]</text>\n");
  emit(out, "<text x=\"", num(left - 38), "\" y=\"", num(top + height / 2),
       "\" text-anchor=\"middle\" class=\"axis\" transform=\"rotate(-90 ", num(left - 38), " ",
       num(top + height / 2), ")\">error [cm]</text>\n");
  emit(out, "<text x=\"", num(left), "\" y=\"", num(top - 10), "\" class=\"caption\">",
       "tracking error: max ", num(f.error.max * 100), " cm at ", num(f.error.t_max), " s, RMS ",
       num(f.error.rms * 100), " cm (red: |e|; light: x, y, z)</text>\n");
}

}  // namespace detail

/// The SVG document of a flight (see the file comment).
inline std::string render_flight_svg(const mission::scenario& s, const sim::flight& f,
                                     const flight_labels& labels = {}) {
  const mission::path flown = detail::thinned(f.flown, 20);
  svg_options so;
  so.title = labels.title.empty() ? s.title : labels.title;
  so.sample_markers = false;
  svg_document inner =
      scene_svg(s, {{&f.planned, "plan", "#1f5fbf"}, {&flown, "flight", "#d62728"}}, so);
  std::string& scene = inner.text;
  if (scene.rfind("<?xml", 0) == 0) scene.erase(0, scene.find('\n') + 1);
  const double w = inner.width, h = inner.height;
  const double chart_top = h + 40, chart_h = 200, total_h = chart_top + chart_h + 60;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  detail::emit(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"", detail::num(w),
               "\" height=\"", detail::num(total_h), "\" viewBox=\"0 0 ", detail::num(w), " ",
               detail::num(total_h),
               "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n");
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out += scene;  // nested <svg>: its own styles and coordinates
  out +=
      "<style>.tick{font-size:11px;fill:#333}.axis{font-size:13px;fill:#111}"
      ".caption{font-size:14px;font-weight:bold;fill:#111}.legend{font-size:12px;fill:#111}"
      "</style>\n";
  detail::error_chart(out, f, 64, chart_top, std::max(200.0, w - 100), chart_h, labels.tolerance);
  out += "</svg>\n";
  return out;
}

/// Writes render_flight_svg(...) to `file`; throws std::runtime_error if it cannot.
inline void write_flight_svg(const std::filesystem::path& file, const mission::scenario& s,
                             const sim::flight& f, const flight_labels& labels = {}) {
  const std::string doc = render_flight_svg(s, f, labels);  // first: a failure leaves no file
  io::output_file out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the SVG file");
  out << doc;
  if (!out.close()) throw std::runtime_error(file.string() + ": error while writing the SVG file");
}

}  // namespace vernacopter::viz
