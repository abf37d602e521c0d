#pragma once
/// \file
/// A flight as one self-contained HTML file: a small 3-D viewer written for this project
/// (canvas 2-D, inline JavaScript, no library, nothing fetched at view time), opened from disk
/// in any browser. The viewer's script and style are share/vernacopter/pages/flight.js and
/// flight.css, embedded by page_assets.hpp.
///
///     viz::write_flight_html("flight.html", scenario, flight);
///
/// It shows the boxes coloured by role (as svg.hpp: goal green, obstacle grey, key gold, door
/// brown, region pale blue, bounds dashed), the planned path (blue) and the flown path (red, drawn
/// up to the current time), and the drone — its four arms turned by the flown attitude — moving
/// along the flight. Controls: play/pause (space), speed, a time slider; drag to orbit, wheel to
/// zoom, double-click to reset the view. It shows the time and names the object the drone is in.
/// A replanned flight (sim/replan.hpp) also shows each taken replan's new plan from its sample
/// on (orange, dashed), a marker where each replan was asked (orange disc taken, grey ring
/// dropped, purple cross too late) and, in the bar, the last replan so far and why.
/// `flight.html#t=20` opens it at 20 s, `#t=20&paused` paused there.
///
/// The flight is embedded at 30 frames per second. For tests the page keeps its state on
/// `<body>`: data-time (flight seconds shown), data-frames (frames drawn), data-errors (script
/// errors caught), data-ready, data-replans (the replans drawn).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "../io/redact.hpp"
#include "../sim/simulate.hpp"
#include "flight_svg.hpp"
#include "page_assets.hpp"
#include "svg.hpp"

namespace vernacopter::viz {

namespace detail {

/// A JSON string literal that is also safe inside <script> (no "</", no raw control characters).
inline std::string js_string(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == '<' || c == '>' || c == '&') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

/// `v` to `digits` decimals for the page's data (not a number or infinite: 0, which JSON lacks).
inline std::string fixed(double v, int digits) {
  return text::format_decimals(std::isfinite(v) ? v : 0.0, digits);
}

}  // namespace detail

/// The HTML document of a flight (see the file comment).
inline std::string render_flight_html(const mission::scenario& s, const sim::flight& f,
                                      const flight_labels& labels = {}) {
  if (f.samples.empty()) throw std::invalid_argument("render_flight_html: the flight is empty");
  const std::string title = labels.title.empty() ? s.title : labels.title;
  const double fps = 30;
  // Built by appending (g++ 12 warns falsely under -Wrestrict on chains of "literal" + string).
  using detail::emit;
  using detail::fixed;
  std::string data;
  emit(data, "window.FLIGHT={\"title\":", detail::js_string(title), ",\"workspace\":[");
  for (int i = 0; i < 6; ++i)
    emit(data, i ? "," : "", fixed(i % 2 ? s.workspace.max(i / 2) : s.workspace.min(i / 2), 4));
  data += "],\"objects\":[";
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    emit(data, i ? ",{" : "{", "\"name\":", detail::js_string(o.name),
         ",\"role\":", detail::js_string(mission::to_string(o.role)), ",\"box\":[");
    for (int k = 0; k < 6; ++k)
      emit(data, k ? "," : "", fixed(k % 2 ? o.box.max(k / 2) : o.box.min(k / 2), 4));
    data += "]}";
  }
  data += "],\"plan\":[";
  for (std::size_t i = 0; i < f.planned.size(); ++i) {
    const auto& w = f.planned[i].p;
    emit(data, i ? ",[" : "[", fixed(w[0], 3), ",", fixed(w[1], 3), ",", fixed(w[2], 3), "]");
  }
  // Frames at `fps`: the nearest physics sample.
  std::string t = "[", p = "[", q = "[";
  const double h = f.samples.size() > 1 ? f.samples[1].t - f.samples[0].t : 1;
  const auto n = static_cast<std::size_t>(std::floor(f.sim_seconds * fps + 1e-9)) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    const double tk = static_cast<double>(k) / fps;
    const auto i = std::min(f.samples.size() - 1, static_cast<std::size_t>(std::lround(tk / h)));
    const auto& smp = f.samples[i];
    const char* sep = k ? "," : "";
    emit(t, sep, fixed(tk, 4));
    emit(p, sep, fixed(smp.p.x(), 4), ",", fixed(smp.p.y(), 4), ",", fixed(smp.p.z(), 4));
    emit(q, sep, fixed(smp.q.w(), 5), ",", fixed(smp.q.x(), 5), ",", fixed(smp.q.y(), 5), ",",
         fixed(smp.q.z(), 5));
  }
  emit(data, "],\"dt\":", fixed(1 / fps, 6), ",\"t\":", t, "],\"p\":", p, "],\"q\":", q,
       "],\"arm\":", fixed(f.arm, 5), ",\"replans\":[");
  int taken = 0, late = 0;
  for (std::size_t i = 0; i < f.replans.size(); ++i) {
    const auto& e = f.replans[i];
    taken += e.taken;
    late += e.late;
    emit(data, i ? ",{" : "{", "\"t\":", fixed(e.t, 3), ",\"taken\":", e.taken ? "true" : "false",
         ",\"late\":", e.late ? "true" : "false", ",\"why\":", detail::js_string(e.why),
         ",\"at\":[", fixed(e.where[0], 3), ",", fixed(e.where[1], 3), ",", fixed(e.where[2], 3),
         "],\"path\":[");
    for (std::size_t j = 0; j < e.path.size(); ++j)
      emit(data, j ? ",[" : "[", fixed(e.path[j][0], 3), ",", fixed(e.path[j][1], 3), ",",
           fixed(e.path[j][2], 3), "]");
    data += "]}";
  }
  data += "]};\n";

  std::string summary;
  emit(summary, "max tracking error ", fixed(f.error.max * 100, 1), " cm, RMS ",
       fixed(f.error.rms * 100, 1), " cm");
  if (!std::isnan(f.flown_robustness))
    emit(summary, "; flown robustness ", fixed(f.flown_robustness, 3));
  summary += f.flown_tasks.goal_reaching ? "; goal-reaching" : "; NOT goal-reaching";
  summary += f.flown_tasks.collision_free ? ", collision-free" : ", NOT collision-free";
  if (!f.replans.empty())
    emit(summary, "; ", std::to_string(f.replans.size()), " replan(s): ", std::to_string(taken),
         " taken, ", std::to_string(late), " too late");
  if (f.kept_promises())
    summary += "; the flight keeps the plan's promises";
  else
    emit(summary, "; ", std::to_string(f.broken.size()), " broken promise(s)");

  std::string out;
  emit(out, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>",
       detail::xml_escape(title),
       "</title>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       "<style>\n",
       pages::page("flight.css"), "</style>\n</head>\n<body>\n<div id=\"wrap\">\n<header><h1>",
       detail::xml_escape(title), "</h1><div id=\"summary\">", detail::xml_escape(summary),
       "</div><div class=\"legend\"><span style=\"background:#1f5fbf\"></span>plan"
       "<span style=\"background:#d62728\"></span>flight<span style=\"background:#2ca02c\">"
       "</span>goal<span style=\"background:#e6b800\"></span>key<span style=\"background:"
       "#a0522d\"></span>door<span style=\"background:#8f8f8f\"></span>obstacle",
       f.replans.empty() ? "" : "<span style=\"background:#ff7f0e\"></span>replanned",
       " — drag to orbit, wheel to zoom, double-click to reset, space to pause</div></header>\n"
       "<canvas id=\"view\"></canvas>\n<div id=\"bar\"><button id=\"play\">pause</button>"
       "<label>speed <select id=\"speed\"><option value=\"0.5\">0.5×</option><option "
       "value=\"1\" selected>1×</option><option value=\"2\">2×</option><option value=\"5\">"
       "5×</option><option value=\"10\">10×</option></select></label><input id=\"slider\" "
       "type=\"range\" min=\"0\" value=\"0\"><span id=\"clock\"></span><span "
       "id=\"visiting\"></span><span id=\"replans\"></span></div>\n</div>\n<script>\n",
       data, "</script>\n<script>\n", pages::page("flight.js"), "</script>\n</body>\n</html>\n");
  return out;
}

/// Writes render_flight_html(...) to `file`; throws std::runtime_error if it cannot.
inline void write_flight_html(const std::filesystem::path& file, const mission::scenario& s,
                              const sim::flight& f, const flight_labels& labels = {}) {
  const std::string doc = render_flight_html(s, f, labels);  // first: a failure leaves no file
  io::output_file out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the HTML file");
  out << doc;
  if (!out.close()) throw std::runtime_error(file.string() + ": error while writing the HTML file");
}

}  // namespace vernacopter::viz
