#pragma once
/// \file
/// A top view of a scene and a path as text, for a terminal: the workspace's x–y rectangle in
/// `columns` × `rows` cells (y up), each object's box filled with its mark (goal G, obstacle
/// #, key K, door D, region .; bounds are the frame), the path's samples as `*`, the start
/// as `S`, the end as `E`. What the conversation shows with an offer (agent/loop.hpp). Plain text,
/// no plotting library: the layer of the path analyzer.
///
///     std::cout << mission::text_map(scenario, result.path());

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "path.hpp"
#include "scenario.hpp"

namespace vernacopter::mission {

inline std::string text_map(const scenario& s, const path& p, int columns = 48, int rows = 20) {
  columns = std::clamp(columns, 8, 200);
  rows = std::clamp(rows, 4, 100);
  const stl::box& w = s.workspace;
  const double sx = (w.xmax - w.xmin) / columns, sy = (w.ymax - w.ymin) / rows;
  if (!(sx > 0) || !(sy > 0)) return {};
  std::vector<std::string> grid(static_cast<std::size_t>(rows),
                                std::string(static_cast<std::size_t>(columns), ' '));
  auto cell = [&](double x, double y, char c) {
    const int i = static_cast<int>(std::floor((x - w.xmin) / sx));
    const int j = static_cast<int>(std::floor((y - w.ymin) / sy));
    if (i < 0 || j < 0 || i >= columns || j >= rows) return;
    grid[static_cast<std::size_t>(rows - 1 - j)][static_cast<std::size_t>(i)] = c;
  };
  auto mark = [](role r) {
    switch (r) {
      case role::goal:
        return 'G';
      case role::obstacle:
        return '#';
      case role::key:
        return 'K';
      case role::door:
        return 'D';
      case role::region:
        return '.';
      case role::bounds:
        return ' ';
    }
    return ' ';
  };
  for (const auto& o : s.objects) {
    if (o.role == role::bounds) continue;
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) {
        const double x = w.xmin + (i + 0.5) * sx, y = w.ymin + (j + 0.5) * sy;
        if (x >= o.box.xmin && x <= o.box.xmax && y >= o.box.ymin && y <= o.box.ymax)
          cell(x, y, mark(o.role));
      }
  }
  for (std::size_t k = 0; k + 1 < p.size(); ++k)  // the segments, densified
    for (int t = 0; t <= 8; ++t) {
      const double f = t / 8.0;
      cell(p[k].p[0] + f * (p[k + 1].p[0] - p[k].p[0]), p[k].p[1] + f * (p[k + 1].p[1] - p[k].p[1]),
           '*');
    }
  if (!p.empty()) {
    cell(p.front().p[0], p.front().p[1], 'S');
    cell(p.back().p[0], p.back().p[1], 'E');
  }
  std::string out = "+" + std::string(static_cast<std::size_t>(columns), '-') + "+\n";
  for (const auto& r : grid) out += "|" + r + "|\n";
  out += "+" + std::string(static_cast<std::size_t>(columns), '-') + "+\n";
  return out;
}

}  // namespace vernacopter::mission
