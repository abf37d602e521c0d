#pragma once
/// \file
/// The paper's figure and its table as pictures, in the style of svg.hpp:
///
/// - `render_trials_svg`: every trial's path over the scene's top view (x–y), one panel per
///   approach side by side; trials that fail (not goal-reaching or not collision-free) are
///   drawn red and dashed with a cross at their end, the others thin and blue, so that a
///   bundle of good paths and the few bad ones both stay visible.
/// - `render_bar_chart`: grouped bars in [0, 1] with optional interval whiskers (a table's
///   percentages and their Wilson intervals, with the paper's figures as a bar of their own).
///
///     std::vector<viz::trial_panel> panels{{"vernacopter", {{&path, true}, ...}}, ...};
///     std::string svg = viz::render_trials_svg(scenario, panels, "Reach-avoid, 50 trials");

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../mission/path.hpp"
#include "../mission/scenario.hpp"
#include "svg.hpp"

namespace vernacopter::viz {

struct trial_path {
  const mission::path* path = nullptr;
  bool passed = true;  ///< goal-reaching and collision-free
};

struct trial_panel {
  std::string title;  ///< "vernacopter: 50 trials, 50 pass"
  std::vector<trial_path> trials;
};

inline std::string render_trials_svg(const mission::scenario& s, const std::vector<trial_panel>& ps,
                                     const std::string& title, double pixels_per_meter = 40.0) {
  if (!(pixels_per_meter > 0))
    throw std::invalid_argument("render_trials_svg: pixels_per_meter must be positive");
  using detail::emit;
  using detail::num;
  const stl::box& ws = s.workspace;
  const double margin_left = 64, margin_top = 70, gap = 84;
  std::vector<detail::view> views;
  double left = margin_left;
  for (std::size_t i = 0; i < std::max<std::size_t>(ps.size(), 1); ++i) {
    detail::view v{0, 1, ws.xmin, ws.xmax, ws.ymin, ws.ymax, left, margin_top, pixels_per_meter};
    if (v.height() < 1) v.vmax = v.vmin + 1 / pixels_per_meter;
    views.push_back(v);
    left += v.width() + gap;
  }
  const double width = std::max(left - gap + 30, margin_left + 720);  // room for the legend
  const double height = margin_top + views.front().height() + 90;
  std::string out;
  detail::document_start(out, width, height, margin_left, title);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const detail::view& w = views[i];
    detail::axes(out, w, "x [m]", "y [m]", ps[i].title);
    detail::boxes(out, w, s, true);
    // The passing trials first, so that the failing ones are drawn on top.
    for (int pass = 1; pass >= 0; --pass)
      for (std::size_t k = 0; k < ps[i].trials.size(); ++k) {
        const trial_path& t = ps[i].trials[k];
        if (!t.path || t.path->empty() || t.passed != (pass == 1)) continue;
        emit(out, "<polyline class=\"", t.passed ? "pass" : "fail", "\" fill=\"none\" stroke=\"",
             t.passed ? "#1f5fbf" : "#d62728", "\" stroke-opacity=\"", t.passed ? "0.45" : "0.9",
             "\" stroke-width=\"", t.passed ? "1.2" : "1.8", "\"",
             t.passed ? "" : " stroke-dasharray=\"6 3\"", " points=\"");
        for (const auto& q : *t.path) emit(out, num(w.px(q.p[0])), ",", num(w.py(q.p[1])), " ");
        emit(out, "\"><title>trial ", std::to_string(k + 1), t.passed ? "" : " (fails)",
             "</title></polyline>\n");
        if (!t.passed) {
          const double x = w.px(t.path->back().p[0]), y = w.py(t.path->back().p[1]);
          emit(out, "<path d=\"M", num(x - 5), " ", num(y - 5), " L", num(x + 5), " ", num(y + 5),
               " M", num(x - 5), " ", num(y + 5), " L", num(x + 5), " ", num(y - 5),
               "\" stroke=\"#d62728\" stroke-width=\"2\"/>\n");
        }
      }
  }
  const double ly = margin_top + views.front().height() + 62;
  emit(out, "<line x1=\"", num(margin_left), "\" y1=\"", num(ly - 4), "\" x2=\"",
       num(margin_left + 24), "\" y2=\"", num(ly - 4),
       "\" stroke=\"#1f5fbf\" stroke-width=\"1.5\"/><text x=\"", num(margin_left + 30), "\" y=\"",
       num(ly), "\" class=\"legend\">goal-reaching and collision-free</text>\n");
  emit(out, "<line x1=\"", num(margin_left + 260), "\" y1=\"", num(ly - 4), "\" x2=\"",
       num(margin_left + 284), "\" y2=\"", num(ly - 4),
       "\" stroke=\"#d62728\" stroke-width=\"1.8\" stroke-dasharray=\"6 3\"/><text x=\"",
       num(margin_left + 290), "\" y=\"", num(ly),
       "\" class=\"legend\">fails a task check (× at its end)</text>\n");
  out += "</svg>\n";
  return out;
}

struct bar {
  std::string label;
  double value = 0;  ///< in [0, 1]
  std::optional<std::pair<double, double>> whisker;
  std::string color = "#1f5fbf";
};

struct bar_group {
  std::string label;  ///< '\n' breaks it into lines
  std::vector<bar> bars;
};

/// Grouped vertical bars over 0–100 %, one legend entry per distinct bar label.
inline std::string render_bar_chart(const std::vector<bar_group>& groups,
                                    const std::string& title) {
  using detail::emit;
  using detail::num;
  const double left = 64, top = 56, plot_h = 260, bar_w = 22, group_gap = 34;
  double plot_w = group_gap;
  // A group is at least as wide as its label ("treasure_hunt"); its bars are centred in it.
  auto group_w = [&](const bar_group& g) {
    return std::max(static_cast<double>(g.bars.size()) * bar_w, 96.0);
  };
  for (const auto& g : groups) plot_w += group_w(g) + group_gap;
  plot_w = std::max(plot_w, 240.0);
  std::vector<std::pair<std::string, std::string>> legend;
  for (const auto& g : groups)
    for (const auto& b : g.bars)
      if (std::none_of(legend.begin(), legend.end(),
                       [&](const auto& e) { return e.first == b.label; }))
        legend.emplace_back(b.label, b.color);
  const double width = left + plot_w + 230;
  const double height = top + plot_h + 80;
  auto y_of = [&](double v) { return top + plot_h * (1 - std::clamp(v, 0.0, 1.0)); };
  std::string out;
  detail::document_start(out, width, height, left, title);
  for (int p = 0; p <= 100; p += 20) {
    const double y = y_of(p / 100.0);
    emit(out, "<line x1=\"", num(left), "\" y1=\"", num(y), "\" x2=\"", num(left + plot_w),
         "\" y2=\"", num(y), "\" stroke=\"#e3e3dc\"/><text x=\"", num(left - 8), "\" y=\"",
         num(y + 4), "\" text-anchor=\"end\" class=\"tick\">", std::to_string(p), " %</text>\n");
  }
  emit(out, "<rect x=\"", num(left), "\" y=\"", num(top), "\" width=\"", num(plot_w),
       "\" height=\"", num(plot_h), "\" fill=\"none\" stroke=\"#222\"/>\n");
  double x = left + group_gap;
  for (const auto& g : groups) {
    const double gx = x, gw = group_w(g);
    x += (gw - static_cast<double>(g.bars.size()) * bar_w) / 2;
    for (const auto& b : g.bars) {
      const double y = y_of(b.value);
      emit(out, "<rect class=\"bar\" x=\"", num(x), "\" y=\"", num(y), "\" width=\"",
           num(bar_w - 3), "\" height=\"", num(top + plot_h - y), "\" fill=\"",
           detail::xml_escape(b.color), "\"><title>", detail::xml_escape(g.label), ", ",
           detail::xml_escape(b.label), ": ", num(100 * b.value), " %</title></rect>\n");
      if (b.whisker) {
        const double cx = x + (bar_w - 3) / 2, y0 = y_of(b.whisker->first),
                     y1 = y_of(b.whisker->second);
        emit(out, "<path d=\"M", num(cx), " ", num(y0), " L", num(cx), " ", num(y1), " M",
             num(cx - 4), " ", num(y0), " L", num(cx + 4), " ", num(y0), " M", num(cx - 4), " ",
             num(y1), " L", num(cx + 4), " ", num(y1),
             "\" stroke=\"#111\" stroke-width=\"1.2\"/>\n");
      }
      x += bar_w;
    }
    // One line per '\n'-separated part of the label, so that long labels do not collide.
    x = gx + gw;
    double ty = top + plot_h + 18;
    for (std::size_t b = 0; b <= g.label.size();) {
      std::size_t e = g.label.find('\n', b);
      if (e == std::string::npos) e = g.label.size();
      emit(out, "<text x=\"", num((gx + x) / 2), "\" y=\"", num(ty),
           "\" text-anchor=\"middle\" class=\"legend\">",
           detail::xml_escape(std::string_view(g.label).substr(b, e - b)), "</text>\n");
      ty += 15;
      b = e + 1;
    }
    x += group_gap;
  }
  double ly = top + 10;
  for (const auto& [label, color] : legend) {
    emit(out, "<rect x=\"", num(left + plot_w + 20), "\" y=\"", num(ly),
         "\" width=\"14\" "
         "height=\"14\" fill=\"",
         detail::xml_escape(color), "\"/><text x=\"", num(left + plot_w + 40), "\" y=\"",
         num(ly + 11), "\" class=\"legend\">", detail::xml_escape(label), "</text>\n");
    ly += 22;
  }
  emit(out, "<text x=\"", num(left + plot_w + 20), "\" y=\"", num(ly + 14),
       "\" class=\"legend\">whiskers: 95 % Wilson interval</text>\n");
  out += "</svg>\n";
  return out;
}

}  // namespace vernacopter::viz
