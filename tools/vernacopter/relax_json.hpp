#pragma once
// The JSON form of the ranked relaxations of a spec without a plan (plan/relax.hpp), as
// `solve --json` prints them (`plan --json` has the same fields from agent/record.hpp).

#include <nlohmann/json.hpp>

#include <vernacopter/plan/relax.hpp>
#include <vernacopter/stl/print_scene.hpp>

#include "output.hpp"

namespace vernacopter::cli {

inline nlohmann::json to_json(const plan::relaxation_report& rr, const mission::scenario& sc) {
  nlohmann::json out = nlohmann::json::array();
  const stl::scene scene = sc.scene();
  for (const auto& x : rr.offers)
    out.push_back({{"kind", std::string(plan::to_string(x.kind))},
                   {"description", x.description},
                   {"formula", stl::to_string(x.formula, scene)},
                   {"conjuncts", x.conjuncts},
                   {"change", x.change},
                   {"unit", x.unit},
                   {"safety", x.safety},
                   {"effort", num(x.plan.effort)},
                   {"robustness", num(x.plan.robustness)}});
  return out;
}

}  // namespace vernacopter::cli
