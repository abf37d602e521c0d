#pragma once
/// \file
/// The export formats by name, as `vernacopter export --format`, `--export FORMAT:FILE` and the
/// Python module's `export_plan` spell them: one table gives both directions.
///
///     exports::parse_format("qgc-plan");   // exports::format::qgc_plan
///     exports::to_string(format::setpoints);  // "setpoints"

#include <optional>
#include <string_view>

#include "../text/names.hpp"

namespace vernacopter::exports {

/// crazyswarm.hpp, setpoints.hpp, qgc_plan.hpp.
enum class format { crazyswarm, setpoints, qgc_plan };

inline constexpr text::name_table<format, 3> format_names{{{format::crazyswarm, "crazyswarm"},
                                                           {format::setpoints, "setpoints"},
                                                           {format::qgc_plan, "qgc-plan"}}};

constexpr std::string_view to_string(format f) {
  return text::name_of(format_names, f);
}

/// The format called `name` (crazyswarm, setpoints, qgc-plan), if there is one.
constexpr std::optional<format> parse_format(std::string_view name) {
  return text::parse_name(format_names, name);
}

}  // namespace vernacopter::exports
