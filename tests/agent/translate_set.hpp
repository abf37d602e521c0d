#pragma once
// The translators' test sets (tests/translate/set.hpp) and the planner cross-check of one
// translation: plans of each of the intended and translated specifications satisfying the
// other. Shared by tests/agent/offline.cpp and benchmarks/translate_check.cpp.

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <vernacopter/mission/scenario.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/robustness.hpp>
#include <vernacopter/translate/translate.hpp>

#include "../translate/set.hpp"

namespace translate_set {

namespace plan = vernacopter::plan;

/// The planner cross-check of one pair: the plan of each satisfies the other.
struct cross_result {
  bool planned_intended = false, planned_translation = false;
  bool intended_plan_ok = false, translation_plan_ok = false;
  double rho_of_intended_plan = NAN, rho_of_translation_plan = NAN;
  double seconds_intended = NAN, seconds_translation = NAN;
  plan::status status_intended = plan::status::error, status_translation = plan::status::error;
  bool right() const {
    return planned_intended && planned_translation && intended_plan_ok && translation_plan_ok;
  }
};

inline cross_result cross_check(const mission::scenario& s, const stl::formula& intended_f,
                                const stl::formula& translated, const plan::options& o) {
  cross_result c;
  const plan::result a = plan::solve(s, intended_f, o);
  c.status_intended = a.status;
  c.seconds_intended = a.stats.seconds;
  if (a.status == plan::status::satisfied) {
    c.planned_intended = true;
    c.rho_of_intended_plan = stl::robustness(translated, a.states);
    c.intended_plan_ok = c.rho_of_intended_plan >= 0;
  }
  const plan::result b = plan::solve(s, translated, o);
  c.status_translation = b.status;
  c.seconds_translation = b.stats.seconds;
  if (b.status == plan::status::satisfied) {
    c.planned_translation = true;
    c.rho_of_translation_plan = stl::robustness(intended_f, b.states);
    c.translation_plan_ok = c.rho_of_translation_plan >= 0;
  }
  return c;
}

}  // namespace translate_set
