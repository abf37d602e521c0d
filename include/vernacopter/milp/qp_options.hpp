#pragma once
/// \file
/// What a QP solve (qp.hpp) is asked: limits, tolerances, scaling and logging.

#include <ostream>

#include "model.hpp"
#include "options.hpp"

namespace vernacopter::milp {

struct qp_options {
  double time_limit = inf;  ///< seconds, wall clock
  int max_iterations = 200;
  /// Relative primal residual, dual residual and complementarity at which the interior point
  /// method stops (measured on the equilibrated problem).
  double tolerance = 1e-8;
  /// Absolute violation of rows and bounds (model::check) the returned x may have.
  double feasibility_tolerance = 1e-7;
  /// Treat unfixed integer columns as continuous instead of rejecting the model.
  bool relax_integrality = false;
  bool scaling = true;          ///< Ruiz equilibration of [Q Aᵀ; A 0] and cost scaling
  int verbosity = 0;            ///< 0 silent, 1 summary, 2 a line per iteration
  std::ostream* log = nullptr;  ///< std::clog when null
};

/// Copies what a MILP solve was asked (time limit, log) into QP options.
inline qp_options make_qp_options(const options& o) {
  qp_options q;
  q.time_limit = o.time_limit;
  q.verbosity = o.verbosity;
  q.log = o.log;
  return q;
}

}  // namespace vernacopter::milp
