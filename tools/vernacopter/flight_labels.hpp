#pragma once
// The labels of a flight's pictures (--svg, --html of simulate; --html, --flight-svg of plan),
// one title for both commands.

#include <vernacopter/mission/scenario.hpp>
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/text/number.hpp>
#include <vernacopter/viz/flight_svg.hpp>

namespace vernacopter::cli {

/// "TITLE — flown, max tracking error 3.2 cm".
inline viz::flight_labels flight_labels_of(const mission::scenario& sc, const sim::flight& f) {
  viz::flight_labels labels;
  labels.title =
      sc.title + " — flown, max tracking error " + text::format_fixed(f.error.max * 100, 1) + " cm";
  return labels;
}

}  // namespace vernacopter::cli
