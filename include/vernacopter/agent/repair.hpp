#pragma once
/// \file
/// The syntax checker's deterministic repairs: edits of a specification that cannot change
/// what it means, tried before any model is asked.
///
/// - an unknown object name becomes the object name nearest to it (stl::name_distance:
///   case-insensitive, swaps count once) when that is within edit distance 2 and strictly
///   nearer than every other name (`inside(goall)` → `inside(goal)`; `obstacel1`, one swap
///   from obstacle1 and two edits from obstacle2..7, → `obstacle1`); a tie, or nothing within
///   2, is left to the model;
/// - a window end beyond the horizon is clamped to the horizon when only the end
///   overflows (`G[0, 40]` → `G[0, 35]` for N = 35, `F[0s, 30s]` → `F[0s, 24.5s]`); a start
///   beyond it, or nested windows that add up to more, are not.
///
///     if (auto r = agent::repair_spec(text, error, scenario, options)) text = r->text;

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "../mission/scenario.hpp"
#include "../stl/parse.hpp"
#include "../stl/scene.hpp"
#include "extract.hpp"

namespace vernacopter::agent {

struct spec_repair {
  std::string text;         ///< the repaired specification
  std::string description;  ///< what was changed, for the record
};

inline std::optional<spec_repair> repair_spec(std::string_view text, const stl::parse_error& e,
                                              const mission::scenario& s,
                                              const stl::parse_options& po) {
  const std::string& found = e.found();
  const std::size_t at = e.offset();
  if (found.empty() || at + found.size() > text.size() || text.substr(at, found.size()) != found)
    return std::nullopt;
  auto replaced = [&](const std::string& with) {
    // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on std::string::replace here.
    std::string out;
    out.reserve(text.size() + with.size());
    out.append(text.substr(0, at)).append(with).append(text.substr(at + found.size()));
    return out;
  };
  const std::string& msg = e.message();

  if (msg.starts_with("unknown object '")) {
    std::string name = found;
    std::string quote;
    if (name.size() >= 2 && (name.front() == '"' || name.front() == '\'') &&
        name.back() == name.front()) {
      quote = std::string(1, name.front());
      name = name.substr(1, name.size() - 2);
    }
    // The nearest object, if it is strictly nearer than every other: `obstacel1` is one
    // swap from obstacle1 and two edits from obstacle2..7, so it means obstacle1.
    const mission::object* only = nullptr;
    std::size_t best = std::string::npos, ties = 0;
    for (const auto& o : s.objects) {
      const std::size_t d = stl::name_distance(name, o.name);
      if (d < best)
        best = d, only = &o, ties = 1;
      else if (d == best)
        ++ties;
    }
    if (best > 2 || ties != 1) return std::nullopt;
    return spec_repair{replaced(quote + only->name + quote),
                       "object '" + name + "' read as '" + only->name + "'"};
  }

  if (msg.find("is beyond the horizon of") != std::string::npos) {
    // Only a window's end: the time is followed by ']' or ')' and preceded by ','.
    std::size_t after = at + found.size();
    while (after < text.size() && detail::is_space(text[after])) ++after;
    std::size_t before = at;
    while (before > 0 && detail::is_space(text[before - 1])) --before;
    if (after >= text.size() || (text[after] != ']' && text[after] != ')') || before == 0 ||
        text[before - 1] != ',')
      return std::nullopt;
    const bool seconds = (!found.empty() && found.back() == 's') || po.seconds;
    std::string with;
    if (seconds) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", s.steps() * s.dt);
      with = buf;
      if (found.back() == 's') with += 's';
    } else {
      with = std::to_string(s.steps());
    }
    return spec_repair{replaced(with), "window end " + found + " clamped to the horizon " + with};
  }
  return std::nullopt;
}

}  // namespace vernacopter::agent
