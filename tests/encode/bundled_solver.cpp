// The encoding solved by the bundled solver (milp/solve.hpp), in process, so many more random
// formulas than the cbc-based tests in encode.cpp can afford: on a pinned trace, ρ(φ, 0) ≥ 0
// is feasible exactly when the evaluator says so, and the largest robustness column is ρ.

#include <boost/test/unit_test.hpp>

#if __has_include(<vernacopter/milp/solve.hpp>)
#include <vernacopter/encode/encode.hpp>
#include <vernacopter/milp/solve.hpp>
#include <vernacopter/stl.hpp>

#include <cmath>
#include <random>
#include <string>

#include "../stl/random_formula.hpp"

namespace encode_bundled_solver_test {

using namespace vernacopter;

namespace {

struct pinned {
  milp::model m;
  model::trajectory_vars vars;
};

/// The trajectory pinned to `trace` by equality rows; the columns keep the box bounds
/// [−5, 5], which is where the big-M constants come from.
pinned pin(const Eigen::MatrixXd& trace) {
  pinned p;
  const int samples = static_cast<int>(trace.cols());
  p.vars.steps = samples - 1;
  p.vars.state.resize(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k)
    for (int i = 0; i < 6; ++i) {
      const int c = p.m.add_continuous("s", -5, 5);
      p.vars.state[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = c;
      const double v = i < trace.rows() ? trace(i, k) : 0.0;
      p.m.add_row("pin", v, v, {{c, 1.0}});
    }
  return p;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(encode_bundled_solver)

BOOST_AUTO_TEST_CASE(random_formulas_agree_with_the_evaluator) {
  std::mt19937 rng(77);
  stl::testing::random_formula_options o;
  o.max_depth = 3;
  o.max_window = 3;
  o.state_dims = 2;
  o.constants = true;
  int decided = 0, positive = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const stl::formula f = stl::testing::random_formula(rng, o);
    const int samples = stl::horizon(f) + 1 + static_cast<int>(rng() % 2);
    const Eigen::MatrixXd trace = stl::testing::random_trace(rng, 2, samples);
    const double rho = stl::robustness(f, trace);
    BOOST_TEST_CONTEXT("trial " << trial << ": " << stl::to_string(f) << ", rho = " << rho) {
      for (const auto enc :
           {encode::disjunction_encoding::standard, encode::disjunction_encoding::logarithmic}) {
        if (std::abs(rho) > 1e-6) {
          auto p = pin(trace);
          encode::encode(p.m, f, p.vars, {.segment_safety = false, .disjunctions = enc});
          const auto r = milp::solve(p.m);
          BOOST_TEST((r.status == milp::status::optimal || r.status == milp::status::infeasible),
                     r.message);
          BOOST_TEST((r.status == milp::status::optimal) == (rho > 0));
          ++decided;
          positive += rho > 0;
        }
        if (!std::isfinite(rho)) continue;
        for (const bool segments : {false, true}) {
          auto p = pin(trace);
          const auto s = encode::encode(p.m, f, p.vars,
                                        {.rho_min = -100.0,
                                         .segment_safety = segments,
                                         .disjunctions = enc,
                                         .robustness_variable = true});
          p.m.set_objective(s.robustness_column, -1.0);
          const auto r = milp::solve(p.m);
          BOOST_REQUIRE_MESSAGE(r.status == milp::status::optimal, r.message);
          const double best = r.x[static_cast<std::size_t>(s.robustness_column)];
          // Segment safety only strengthens the samples' semantics.
          if (segments)
            BOOST_TEST(best <= rho + 1e-5);
          else
            BOOST_TEST(std::abs(best - rho) < 1e-5);
        }
      }
    }
  }
  BOOST_TEST_MESSAGE(decided << " decided feasibility checks, " << positive << " satisfied");
  BOOST_TEST(positive > 20);
  BOOST_TEST(decided - positive > 20);
}

BOOST_AUTO_TEST_SUITE_END()

#else

BOOST_AUTO_TEST_CASE(encode_bundled_solver_absent) {
  BOOST_TEST_MESSAGE("milp/solve.hpp is not there yet: nothing to cross-check");
}

#endif

}  // namespace encode_bundled_solver_test
