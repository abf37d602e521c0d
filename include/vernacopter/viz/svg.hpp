#pragma once
/// \file
/// Plots of a scene and paths as self-contained SVG text: a top view (x–y) and a side view
/// (x–z) side by side, boxes coloured by role, each path with its sample markers, start and
/// end markers, axes with ticks and labels, and a legend. No dependencies; open the file in
/// any browser, or convert it with `rsvg-convert plot.svg -o plot.png`.
///
///     std::string svg = viz::render_svg(scenario, path);       // one path
///     viz::write_svg("plot.svg", scenario, {{planned, "plan"}, {flown, "flight", "#d62728"}});
///
/// Colours: goal green, obstacle grey-red, key gold, door brown, bounds a dashed outline; the
/// workspace is the plot area. Boxes are drawn translucent so overlapping projections stay
/// visible: bounds, obstacles, doors, keys, goals, then the paths on top.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "../io/redact.hpp"
#include "../mission/path.hpp"
#include "../mission/scenario.hpp"
#include "../text/number.hpp"
#include "../text/xml.hpp"

namespace vernacopter::viz {

/// A path to draw, with its legend label and stroke colour (any SVG colour).
struct labelled_path {
  const mission::path* path = nullptr;
  std::string label = "path";
  std::string color = "#1f5fbf";
};

struct svg_options {
  double pixels_per_meter = 48.0;
  std::string title;          ///< defaults to the scenario's title
  bool object_labels = true;  ///< object names at box centres (top view)
  bool sample_markers = true;
};

namespace detail {

/// Appends every piece to `out`. (Chains of `"literal" + std::string` make g++ 12 warn
/// falsely under -Wrestrict, and this allocates less.)
template <class... Pieces>
void emit(std::string& out, const Pieces&... pieces) {
  (out.append(std::string_view(pieces)), ...);
}

using text::xml_escape;

/// Coordinates with two decimals: plenty at screen resolution, and stable text.
inline std::string num(double v) {
  return text::format_decimals(v, 2);
}

/// The start of every SVG document of viz/: the declaration, the root element, the shared
/// style, a white background and the title at (title_x, 26).
inline void document_start(std::string& out, double width, double height, double title_x,
                           std::string_view title) {
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  emit(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"", num(width), "\" height=\"",
       num(height), "\" viewBox=\"0 0 ", num(width), " ", num(height),
       "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n");
  out +=
      "<style>.tick{font-size:11px;fill:#333}.axis{font-size:13px;fill:#111}"
      ".caption{font-size:14px;font-weight:bold;fill:#111}.label{fill:#111;paint-"
      "order:stroke;stroke:#fff;stroke-width:2.5px;stroke-linejoin:round}"
      ".title{font-size:17px;font-weight:bold;fill:#111}.legend{font-size:12px;fill:#111}"
      "</style>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  emit(out, "<text x=\"", num(title_x), "\" y=\"26\" class=\"title\">", xml_escape(title),
       "</text>\n");
}

struct role_style {
  const char* fill;
  const char* stroke;
  double opacity;
  const char* label;
};

inline role_style style_of(mission::role r) {
  switch (r) {
    case mission::role::goal:
      return {"#2ca02c", "#1b6e1b", 0.45, "goal"};
    case mission::role::obstacle:
      return {"#8f8f8f", "#8b2f2f", 0.55, "obstacle"};
    case mission::role::key:
      return {"#e6b800", "#9c7c00", 0.6, "key"};
    case mission::role::door:
      return {"#a0522d", "#5a2a12", 0.75, "door"};
    case mission::role::bounds:
      return {"none", "#333333", 1.0, "bounds"};
    case mission::role::region:
      return {"#6baed6", "#2b6f9e", 0.18, "region"};
  }
  return {"#888888", "#444444", 0.5, "object"};
}

/// One view: world axes (u, v) mapped into a pixel rectangle, v pointing up.
struct view {
  int u = 0, v = 1;  ///< world axes shown horizontally and vertically
  double umin = 0, umax = 1, vmin = 0, vmax = 1;
  double left = 0, top = 0, scale = 1;
  double width() const { return (umax - umin) * scale; }
  double height() const { return (vmax - vmin) * scale; }
  double px(double wu) const { return left + (wu - umin) * scale; }
  double py(double wv) const { return top + (vmax - wv) * scale; }
};

/// A tick step of 1, 2 or 5 times a power of ten giving about 5–10 ticks over `range`.
inline double tick_step(double range) {
  if (!(range > 0)) return 1.0;
  const double raw = range / 8.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

inline void axes(std::string& out, const view& w, const char* ulabel, const char* vlabel,
                 const std::string& caption) {
  detail::emit(out, "<rect x=\"", num(w.left), "\" y=\"", num(w.top), "\" width=\"", num(w.width()),
               "\" height=\"", num(w.height()),
               "\" fill=\"#fbfbf8\" stroke=\"#222\" stroke-width=\"1\"/>\n");
  auto ticks = [&](double lo, double hi, bool horizontal) {
    const double step = tick_step(hi - lo);
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9; t += step) {
      const double tv = std::abs(t) < 1e-12 ? 0.0 : t;
      if (horizontal) {
        const double x = w.px(tv), y = w.top + w.height();
        emit(out, "<line x1=\"", num(x), "\" y1=\"", num(w.top), "\" x2=\"", num(x), "\" y2=\"",
             num(y), "\" stroke=\"#e3e3dc\" stroke-width=\"0.8\"/>\n");
        emit(out, "<line x1=\"", num(x), "\" y1=\"", num(y), "\" x2=\"", num(x), "\" y2=\"",
             num(y + 5), "\" stroke=\"#222\"/>\n");
        emit(out, "<text x=\"", num(x), "\" y=\"", num(y + 17),
             "\" text-anchor=\"middle\" class=\"tick\">", num(tv), "</text>\n");
      } else {
        const double y = w.py(tv);
        emit(out, "<line x1=\"", num(w.left), "\" y1=\"", num(y), "\" x2=\"",
             num(w.left + w.width()), "\" y2=\"", num(y),
             "\" stroke=\"#e3e3dc\" stroke-width=\"0.8\"/>\n");
        emit(out, "<line x1=\"", num(w.left - 5), "\" y1=\"", num(y), "\" x2=\"", num(w.left),
             "\" y2=\"", num(y), "\" stroke=\"#222\"/>\n");
        emit(out, "<text x=\"", num(w.left - 8), "\" y=\"", num(y + 4),
             "\" text-anchor=\"end\" class=\"tick\">", num(tv), "</text>\n");
      }
    }
  };
  ticks(w.umin, w.umax, true);
  ticks(w.vmin, w.vmax, false);
  detail::emit(out, "<text x=\"", num(w.left + w.width() / 2), "\" y=\"",
               num(w.top + w.height() + 36), "\" text-anchor=\"middle\" class=\"axis\">", ulabel,
               "</text>\n");
  detail::emit(out, "<text x=\"", num(w.left - 38), "\" y=\"", num(w.top + w.height() / 2),
               "\" text-anchor=\"middle\" class=\"axis\" transform=\"rotate(-90 ", num(w.left - 38),
               " ", num(w.top + w.height() / 2), ")\">", vlabel, "</text>\n");
  detail::emit(out, "<text x=\"", num(w.left), "\" y=\"", num(w.top - 10), "\" class=\"caption\">",
               xml_escape(caption), "</text>\n");
}

inline void boxes(std::string& out, const view& w, const mission::scenario& s, bool labels) {
  // Clip drawing to the plot area so boxes reaching past the workspace stay inside the frame.
  auto draw = [&](const mission::object& o) {
    const role_style st = style_of(o.role);
    const double u0 = std::max(o.box.min(w.u), w.umin), u1 = std::min(o.box.max(w.u), w.umax);
    const double v0 = std::max(o.box.min(w.v), w.vmin), v1 = std::min(o.box.max(w.v), w.vmax);
    if (u0 > u1 || v0 > v1) return;
    emit(out, "<rect x=\"", num(w.px(u0)), "\" y=\"", num(w.py(v1)), "\" width=\"",
         num((u1 - u0) * w.scale), "\" height=\"", num((v1 - v0) * w.scale), "\" fill=\"", st.fill,
         "\" fill-opacity=\"", num(st.opacity), "\" stroke=\"", st.stroke, "\"");
    if (o.role == mission::role::bounds)
      out += " stroke-width=\"2\" stroke-dasharray=\"8 4\"";
    else
      out += " stroke-width=\"1\"";
    emit(out, "><title>", xml_escape(o.name), " (", std::string(mission::to_string(o.role)),
         ")</title></rect>\n");
  };
  // Bounds, then obstacles, then what the task is about, so walls never hide a target.
  for (mission::role r : {mission::role::bounds, mission::role::region, mission::role::obstacle,
                          mission::role::door, mission::role::key, mission::role::goal})
    for (const auto& o : s.objects)
      if (o.role == r) draw(o);
  if (!labels) return;
  // Objects with the same footprint in this view share one label ("door / above_door_wall");
  // labels of boxes much taller than wide run along them.
  std::vector<bool> done(s.objects.size(), false);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    if (o.role == mission::role::bounds || done[i]) continue;
    const double u0 = std::max(o.box.min(w.u), w.umin), u1 = std::min(o.box.max(w.u), w.umax);
    const double v0 = std::max(o.box.min(w.v), w.vmin), v1 = std::min(o.box.max(w.v), w.vmax);
    if (u0 > u1 || v0 > v1) continue;
    std::vector<std::string> names{o.name};
    for (std::size_t j = i + 1; j < s.objects.size(); ++j) {
      const auto& q = s.objects[j];
      if (q.role != mission::role::bounds && q.box.min(w.u) == o.box.min(w.u) &&
          q.box.max(w.u) == o.box.max(w.u) && q.box.min(w.v) == o.box.min(w.v) &&
          q.box.max(w.v) == o.box.max(w.v)) {
        names.push_back(q.name);
        done[j] = true;
      }
    }
    // One line per name; the font shrinks (down to 6.5 px) until the longest fits the box.
    const double du = (u1 - u0) * w.scale, dv = (v1 - v0) * w.scale;
    const bool vertical = dv > 2.5 * du;
    std::size_t chars = 1;
    for (const auto& n : names) chars = std::max(chars, n.size());
    const double room = vertical ? dv : du;
    const double font = std::clamp(room / (0.6 * static_cast<double>(chars)), 6.5, 10.0);
    const double lines = static_cast<double>(names.size());
    const double x = w.px((u0 + u1) / 2), y = w.py((v0 + v1) / 2);
    // Baseline of the first line, measured across the text direction from the centre.
    const double first = -(lines - 1) / 2 * font * 1.1 + font * 0.35;
    emit(out, "<text text-anchor=\"middle\" class=\"label\" font-size=\"", num(font), "\"");
    if (vertical) emit(out, " transform=\"rotate(-90 ", num(x), " ", num(y), ")\"");
    emit(out, ">");
    for (std::size_t m = 0; m < names.size(); ++m)
      emit(out, "<tspan x=\"", num(x), "\" y=\"",
           num(y + first + static_cast<double>(m) * font * 1.1), "\">", xml_escape(names[m]),
           "</tspan>");
    emit(out, "</text>\n");
  }
}

inline void paths(std::string& out, const view& w, const std::vector<labelled_path>& ps,
                  bool markers) {
  for (const auto& lp : ps) {
    if (!lp.path || lp.path->empty()) continue;
    const auto& p = *lp.path;
    const std::string color = xml_escape(lp.color);
    emit(out, "<polyline fill=\"none\" stroke=\"", color,
         "\" stroke-width=\"2\" stroke-linejoin=\"round\" points=\"");
    for (const auto& q : p) {
      emit(out, num(w.px(q.p[static_cast<std::size_t>(w.u)])), ",",
           num(w.py(q.p[static_cast<std::size_t>(w.v)])), " ");
    }
    out += "\"/>\n";
    if (markers)
      for (const auto& q : p)
        emit(out, "<circle cx=\"", num(w.px(q.p[static_cast<std::size_t>(w.u)])), "\" cy=\"",
             num(w.py(q.p[static_cast<std::size_t>(w.v)])), "\" r=\"2.2\" fill=\"", color,
             "\"/>\n");
    const auto& a = p.front().p;
    const auto& b = p.back().p;
    const double ax = w.px(a[static_cast<std::size_t>(w.u)]),
                 ay = w.py(a[static_cast<std::size_t>(w.v)]);
    emit(out, "<circle cx=\"", num(ax), "\" cy=\"", num(ay), "\" r=\"6\" fill=\"white\" stroke=\"",
         color, "\" stroke-width=\"2.5\"><title>start</title></circle>\n");
    const double bx = w.px(b[static_cast<std::size_t>(w.u)]),
                 by = w.py(b[static_cast<std::size_t>(w.v)]);
    emit(out, "<rect x=\"", num(bx - 5), "\" y=\"", num(by - 5),
         "\" width=\"10\" height=\"10\" fill=\"", color,
         "\" stroke=\"white\" stroke-width=\"1\"><title>end</title></rect>\n");
  }
}

}  // namespace detail

/// A rendered SVG document and its size in pixels: a picture that nests it reads the size
/// here, not back out of the text.
struct svg_document {
  std::string text;
  double width = 0, height = 0;
};

/// The SVG document for a scenario and any number of paths (none draws the scene only).
inline svg_document scene_svg(const mission::scenario& s, const std::vector<labelled_path>& ps,
                              const svg_options& opt = {}) {
  if (!(opt.pixels_per_meter > 0))
    throw std::invalid_argument("render_svg: pixels_per_meter must be positive");
  const stl::box& ws = s.workspace;
  const double k = opt.pixels_per_meter;
  const double margin_left = 64, margin_top = 64, gap = 84;
  detail::view top{0, 1, ws.xmin, ws.xmax, ws.ymin, ws.ymax, margin_left, margin_top, k};
  detail::view side{0, 2, ws.xmin, ws.xmax, ws.zmin, ws.zmax, 0, margin_top, k};
  side.left = top.left + top.width() + gap;
  // Flat workspaces still get a visible strip.
  if (top.height() < 1) top.vmax = top.vmin + 1 / k;
  if (side.height() < 1) side.vmax = side.vmin + 1 / k;

  // Legend: roles present in the scene, then the paths and the markers.
  struct entry {
    std::string kind, color, label;
    double opacity = 1.0;
  };
  std::vector<entry> legend;
  for (mission::role r : {mission::role::goal, mission::role::key, mission::role::door,
                          mission::role::obstacle, mission::role::region, mission::role::bounds}) {
    if (s.with_role(r).empty()) continue;
    const auto st = detail::style_of(r);
    legend.push_back({r == mission::role::bounds ? "bounds" : "box",
                      r == mission::role::bounds ? st.stroke : st.fill, st.label, st.opacity});
  }
  for (const auto& lp : ps)
    if (lp.path && !lp.path->empty()) legend.push_back({"path", lp.color, lp.label});
  if (!ps.empty()) {
    legend.push_back({"start", "#333333", "start"});
    legend.push_back({"end", "#333333", "end"});
  }

  const double plots_bottom = margin_top + std::max(top.height(), side.height());
  const double legend_top = std::max(side.top + side.height() + 60, margin_top + 20);
  const double legend_left = side.left;
  const double width = side.left + side.width() + 30;
  const double legend_bottom = legend_top + 22.0 * static_cast<double>(legend.size());
  const double height = std::max(plots_bottom + 50, legend_bottom + 10);

  std::string out;
  detail::document_start(out, width, height, margin_left, opt.title.empty() ? s.title : opt.title);

  detail::axes(out, top, "x [m]", "y [m]", "top view (x–y)");
  detail::boxes(out, top, s, opt.object_labels);
  detail::paths(out, top, ps, opt.sample_markers);
  detail::axes(out, side, "x [m]", "z [m]", "side view (x–z)");
  detail::boxes(out, side, s, false);
  detail::paths(out, side, ps, opt.sample_markers);

  double y = legend_top;
  for (const auto& e : legend) {
    const double x = legend_left;
    const std::string c = detail::xml_escape(e.color);
    if (e.kind == "box")
      detail::emit(out, "<rect x=\"", detail::num(x), "\" y=\"", detail::num(y - 10),
                   "\" width=\"22\" height=\"14\" fill=\"", c, "\" fill-opacity=\"",
                   detail::num(e.opacity), "\" stroke=\"#333\"/>\n");
    else if (e.kind == "bounds")
      detail::emit(out, "<rect x=\"", detail::num(x), "\" y=\"", detail::num(y - 10),
                   "\" width=\"22\" height=\"14\" fill=\"none\" stroke=\"", c,
                   "\" stroke-width=\"2\" stroke-dasharray=\"5 3\"/>\n");
    else if (e.kind == "path")
      detail::emit(out, "<line x1=\"", detail::num(x), "\" y1=\"", detail::num(y - 3), "\" x2=\"",
                   detail::num(x + 22), "\" y2=\"", detail::num(y - 3), "\" stroke=\"", c,
                   "\" stroke-width=\"2\"/><circle cx=\"", detail::num(x + 11), "\" cy=\"",
                   detail::num(y - 3), "\" r=\"2.2\" fill=\"", c, "\"/>\n");
    else if (e.kind == "start")
      detail::emit(out, "<circle cx=\"", detail::num(x + 11), "\" cy=\"", detail::num(y - 3),
                   "\" r=\"6\" fill=\"white\" stroke=\"", c, "\" stroke-width=\"2.5\"/>\n");
    else
      detail::emit(out, "<rect x=\"", detail::num(x + 6), "\" y=\"", detail::num(y - 8),
                   "\" width=\"10\" height=\"10\" fill=\"", c, "\"/>\n");
    detail::emit(out, "<text x=\"", detail::num(x + 30), "\" y=\"", detail::num(y + 1),
                 "\" class=\"legend\">", detail::xml_escape(e.label), "</text>\n");
    y += 22;
  }
  out += "</svg>\n";
  return {std::move(out), width, height};
}

/// scene_svg's text.
inline std::string render_svg(const mission::scenario& s, const std::vector<labelled_path>& ps,
                              const svg_options& opt = {}) {
  return scene_svg(s, ps, opt).text;
}

inline std::string render_svg(const mission::scenario& s, const mission::path& p,
                              const svg_options& opt = {}) {
  return render_svg(s, std::vector<labelled_path>{{&p, "plan", "#1f5fbf"}}, opt);
}

/// Writes render_svg(...) to `file`; throws std::runtime_error if it cannot.
inline void write_svg(const std::filesystem::path& file, const mission::scenario& s,
                      const std::vector<labelled_path>& ps, const svg_options& opt = {}) {
  io::output_file out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the SVG file");
  out << render_svg(s, ps, opt);
  if (!out.close()) throw std::runtime_error(file.string() + ": error while writing the SVG file");
}

}  // namespace vernacopter::viz
