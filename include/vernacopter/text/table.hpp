#pragma once
/// \file
/// `text::table`: a table as data (a heading, a header row, right- or left-aligned columns,
/// rows of cells), rendered to Markdown and to HTML by the same hands, so that a page never
/// parses the Markdown it was given to rebuild its tables.
///
///     text::table t{"reach_avoid", {"approach", "trials"}, {false, true}, {{"one-shot", "20"}}};
///     std::string md = text::markdown({t});   // ### reach_avoid, then | approach | trials | ...
///     std::string page = text::html({t});     // <h2>reach_avoid</h2><table>...

#include <cstddef>
#include <string>
#include <vector>

#include "xml.hpp"

namespace vernacopter::text {

struct table {
  /// Shown above the table (`### heading` / `<h2>`); empty for none.
  std::string heading;
  std::vector<std::string> header;
  /// One per column; true: numbers, right-aligned. Missing entries are left-aligned.
  std::vector<bool> right;
  /// Rows may be shorter than the header (missing cells are empty).
  std::vector<std::vector<std::string>> rows;
};

namespace detail {

inline void markdown_row(std::string& out, const std::vector<std::string>& cells,
                         std::size_t columns) {
  out += "|";
  for (std::size_t c = 0; c < columns; ++c) {
    const std::string& cell = c < cells.size() ? cells[c] : std::string();
    // (appended piecewise: g++ 12 warns falsely under -Wrestrict on `" " + std::string`)
    if (!cell.empty()) out.append(" ").append(cell);
    out += " |";
  }
  out += "\n";
}

}  // namespace detail

/// Each table as `### heading`, a blank line, the rows, then a blank line.
inline std::string markdown(const std::vector<table>& tables) {
  std::string out;
  for (const auto& t : tables) {
    if (!t.heading.empty()) out.append("### ").append(t.heading).append("\n\n");
    const std::size_t n = t.header.size();
    detail::markdown_row(out, t.header, n);
    out += "|";
    for (std::size_t c = 0; c < n; ++c) out += c < t.right.size() && t.right[c] ? "---:|" : "---|";
    out += "\n";
    for (const auto& r : t.rows) detail::markdown_row(out, r, n);
    out += "\n";
  }
  return out;
}

/// Each table as `<h2>heading</h2>` and a `<table>` (header cells `<th>`), every cell escaped.
inline std::string html(const std::vector<table>& tables) {
  std::string out;
  auto row = [&out](const std::vector<std::string>& cells, std::size_t n, const char* tag) {
    out += "<tr>";
    for (std::size_t c = 0; c < n; ++c) {
      out.append("<").append(tag).append(">");
      if (c < cells.size()) out += xml_escape(cells[c]);
      out.append("</").append(tag).append(">");
    }
    out += "</tr>\n";
  };
  for (const auto& t : tables) {
    if (!t.heading.empty()) out.append("<h2>").append(xml_escape(t.heading)).append("</h2>\n");
    out += "<table>\n";
    row(t.header, t.header.size(), "th");
    for (const auto& r : t.rows) row(r, t.header.size(), "td");
    out += "</table>\n";
  }
  return out;
}

}  // namespace vernacopter::text
