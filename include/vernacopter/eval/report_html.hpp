#pragma once
/// \file
/// `report_html`: an evaluation's tables and pictures on one self-contained page (the SVGs
/// inline, no script or style fetched; open it anywhere). A small script marks the body
/// with what the browser actually drew (`data-ready`, `data-svgs`, `data-drawn`: SVGs with
/// a non-empty bounding box, `data-tables`), which the headless browser test reads.
///
///     std::string page = eval::report_html("Evaluation", tables, {paths_ra, paths_th, bars});

#include <string>
#include <string_view>
#include <vector>

#include "../text/table.hpp"
#include "../text/xml.hpp"
#include "../viz/page_assets.hpp"
#include "report.hpp"

namespace vernacopter::eval {

namespace detail {

/// An SVG document without its XML declaration, to be placed inline in HTML.
inline std::string inline_svg(std::string_view svg) {
  if (svg.starts_with("<?xml")) {
    const auto e = svg.find("?>");
    svg.remove_prefix(e == std::string_view::npos ? 0 : e + 2);
    while (!svg.empty() && (svg.front() == '\n' || svg.front() == '\r')) svg.remove_prefix(1);
  }
  return std::string(svg);
}

}  // namespace detail

inline std::string report_html(const std::string& title, const std::vector<table>& tables,
                               const std::vector<std::string>& svgs, const std::string& note = "") {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
                    text::xml_escape(title) + "</title>\n<style>\n" +
                    std::string(viz::pages::page("report.css")) +
                    "</style>\n</head>\n<body>\n<h1>" + text::xml_escape(title) + "</h1>\n";
  if (!note.empty()) out += "<p>" + text::xml_escape(note) + "</p>\n";
  out += text::html(layout(tables));
  for (const auto& s : svgs) out += "<figure>\n" + detail::inline_svg(s) + "</figure>\n";
  out += "<script>\n" + std::string(viz::pages::page("report.js")) + "</script>\n</body></html>\n";
  return out;
}

}  // namespace vernacopter::eval
