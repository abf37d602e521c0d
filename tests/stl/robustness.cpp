// Robustness on hand-computed cases and on RTAMT's published discrete-time examples; the
// edge cases of the semantics (clipping, identities of empty windows, the horizon error,
// reversed intervals); the trace types the evaluator accepts.
#include <boost/test/unit_test.hpp>
#include <climits>
#include <limits>
#include <random>
#include <vector>
#include <vernacopter/stl.hpp>

namespace stl_robustness_test {

using namespace vernacopter::stl;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<double> signal(const formula& f, const Eigen::MatrixXd& x) {
  const Eigen::VectorXd r = robustness_signal(f, x);
  return {r.data(), r.data() + r.size()};
}

/// RTAMT's test trace (tests/python/api/test_stl_discrete_time_offline_specification.py and
/// tests/python/semantics/test_stl_discrete_time_offline_evaluation.py in nickovic/rtamt):
/// time 0..4, req = [100, −1, −2, 5, −1], gnt = [20, −2, 10, 4, −1]. Row 0 is req, row 1 gnt;
/// the predicates `req ≥ 0` and `gnt ≥ 0` have exactly those robustness signals.
Eigen::MatrixXd rtamt_trace() {
  Eigen::MatrixXd x(2, 5);
  x << 100, -1, -2, 5, -1,  //
      20, -2, 10, 4, -1;
  return x;
}
const predicate req({1.0}, 0.0);
const predicate gnt({0.0, 1.0}, 0.0);

/// RTAMT's until, for comparison only: the prefix stops before the witness,
///   ρ(φ U[a,b] ψ, k) = max_{j ∈ [k+a, k+b]} min(ψ(j), min_{i ∈ [k, j−1]} φ(i)),
/// windows clipped at the end as RTAMT's offline monitor does.
std::vector<double> rtamt_until(const std::vector<double>& phi, const std::vector<double>& psi,
                                int a, int b) {
  const int n = static_cast<int>(phi.size());
  std::vector<double> out(phi.size(), -inf);
  for (int k = 0; k < n; ++k) {
    double prefix = inf;  // min φ over [k, j−1]
    for (int j = k; j <= std::min(k + b, n - 1); ++j) {
      if (j >= k + a)
        out[static_cast<std::size_t>(k)] = std::max(
            out[static_cast<std::size_t>(k)], std::min(psi[static_cast<std::size_t>(j)], prefix));
      prefix = std::min(prefix, phi[static_cast<std::size_t>(j)]);
    }
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(robustness_values)

// ---- RTAMT golden vectors ------------------------------------------------------------------
// RTAMT's unbounded `always`/`eventually`/`until` on a finite trace read to its end: that is
// our window [0, N] (N = 4). Where our semantics and RTAMT's agree, the published values are
// reproduced exactly; until is the one operator where they differ (see below).

BOOST_AUTO_TEST_CASE(rtamt_boolean_and_predicates) {
  const auto x = rtamt_trace();
  BOOST_TEST(signal(req, x) == (std::vector<double>{100, -1, -2, 5, -1}));
  BOOST_TEST(signal(req & gnt, x) == (std::vector<double>{20, -2, -2, 4, -1}));   // "req and gnt"
  BOOST_TEST(signal(req | gnt, x) == (std::vector<double>{100, -1, 10, 5, -1}));  // "req or gnt"
  BOOST_TEST(signal(!req, x) == (std::vector<double>{-100, 1, 2, -5, 1}));        // "not req"
  BOOST_TEST(signal(implies(req, gnt), x) == (std::vector<double>{20, 1, 10, 4, 1}));
  // "req >= gnt" is req − gnt ≥ 0; "req <= gnt" is gnt − req ≥ 0.
  BOOST_TEST(signal(predicate({1.0, -1.0}, 0.0), x) == (std::vector<double>{80, 1, -12, 1, 0}));
  BOOST_TEST(signal(predicate({-1.0, 1.0}, 0.0), x) == (std::vector<double>{-80, -1, 12, -1, 0}));
}

BOOST_AUTO_TEST_CASE(rtamt_always_and_eventually) {
  const auto x = rtamt_trace();
  BOOST_TEST(signal(always(req, 0, 1), x) == (std::vector<double>{-1, -2, -2, -1, -1}));
  BOOST_TEST(signal(always(req, 0, 4), x) == (std::vector<double>{-2, -2, -2, -1, -1}));
  BOOST_TEST(signal(eventually(req, 0, 1), x) == (std::vector<double>{100, -1, 5, 5, -1}));
  BOOST_TEST(signal(eventually(req, 0, 4), x) == (std::vector<double>{100, 5, 5, 5, -1}));
  // A window wider than the trace reads to its end, like RTAMT's unbounded operators.
  BOOST_TEST(signal(always(req, 0, 1000), x) == (std::vector<double>{-2, -2, -2, -1, -1}));
}

// RTAMT publishes `req until gnt` = `req until[0,1] gnt` = [20, −1, 10, 4, −1]. Its until
// requires req only on [k, j−1], before the sample j where gnt is met; the paper's (ours)
// requires it on [k, j], the witness included. At k = 2: RTAMT takes j = 2 with an empty
// prefix, min(gnt(2)) = 10; ours needs req(2) = −2 as well, min(10, −2) = −2, and no later j
// does better. At k = 1: RTAMT's best is j = 2, min(10, req(1) = −1) = −1; ours is
// min(10, −1, −2) = −2. Where req ≥ gnt at the witness (k = 0, 3, 4) the two agree.
BOOST_AUTO_TEST_CASE(rtamt_until_differs_where_the_witness_violates_the_left_side) {
  const auto x = rtamt_trace();
  const std::vector<double> rtamt_published{20, -1, 10, 4, -1};
  const std::vector<double> ours{20, -2, -2, 4, -1};
  // The transcription of RTAMT's definition reproduces its published vectors...
  BOOST_TEST(rtamt_until(signal(req, x), signal(gnt, x), 0, 4) == rtamt_published);
  BOOST_TEST(rtamt_until(signal(req, x), signal(gnt, x), 0, 1) == rtamt_published);
  // ...and ours gives, by the paper's definition (worked out above):
  BOOST_TEST(signal(until(req, gnt, 0, 4), x) == ours);
  BOOST_TEST(signal(until(req, gnt, 0, 1), x) == ours);
  // Exactly: ours(φ U ψ) = RTAMT(φ U (φ ∧ ψ)), so they agree whenever φ ≥ ψ at the witness.
  BOOST_TEST(rtamt_until(signal(req, x), signal(req & gnt, x), 0, 4) == ours);
  BOOST_TEST(rtamt_until(signal(req, x), signal(req & gnt, x), 0, 1) == ours);
}

BOOST_AUTO_TEST_CASE(ours_is_rtamt_until_with_the_witness_in_the_prefix) {
  // The identity above on many traces and windows, and ours ≤ RTAMT's.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> v(-5, 5);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 12, a = trial % 4, b = a + trial % 5;
    Eigen::MatrixXd x(2, n);
    for (int k = 0; k < n; ++k) x(0, k) = v(rng), x(1, k) = v(rng);
    const auto phi = signal(req, x), psi = signal(gnt, x), both = signal(req & gnt, x);
    const auto ours = signal(until(req, gnt, a, b), x);
    BOOST_TEST(ours == rtamt_until(phi, both, a, b));
    const auto theirs = rtamt_until(phi, psi, a, b);
    for (int k = 0; k < n; ++k) BOOST_TEST(ours[std::size_t(k)] <= theirs[std::size_t(k)]);
  }
}

// ---- hand-computed ---------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(windows_are_clipped_at_the_end_and_empty_windows_give_identities) {
  const auto x = rtamt_trace();  // req = [100, −1, −2, 5, −1], gnt = [20, −2, 10, 4, −1]
  // G[1,3] req: min req[1..3] = −2, min req[2..4] = −2, min req[3..4] = −1, req[4] = −1, and
  // at k = 4 the window [5, 7] is empty: +∞.
  BOOST_TEST(signal(always(req, 1, 3), x) == (std::vector<double>{-2, -2, -1, -1, inf}));
  // F[2,3] gnt: max(10, 4), max(4, −1), −1, then empty: −∞.
  BOOST_TEST(signal(eventually(gnt, 2, 3), x) == (std::vector<double>{10, 4, -1, -inf, -inf}));
  // req U[2,3] gnt. k = 0: j = 2: min(10, min(100, −1, −2)) = −2; j = 3: min(4, −2) = −2.
  // k = 1: j = 3: min(4, min(−1, −2, 5)) = −2; j = 4: min(−1, …) = −2 → −2.
  // k = 2: j = 4: min(−1, min(−2, 5, −1)) = −2. k = 3, 4: empty → −∞.
  BOOST_TEST(signal(until(req, gnt, 2, 3), x) == (std::vector<double>{-2, -2, -2, -inf, -inf}));
  // req R[1,2] gnt = min over j of max(gnt(j), max req[k..j]).
  // k = 0: j = 1: max(−2, 100) = 100; j = 2: max(10, 100) = 100 → 100.
  // k = 1: j = 2: max(10, −1) = 10; j = 3: max(4, 5) = 5 → 5.
  // k = 2: j = 3: max(4, 5) = 5; j = 4: max(−1, 5) = 5 → 5.
  // k = 3: j = 4: max(−1, 5) = 5. k = 4: empty → +∞.
  BOOST_TEST(signal(release(req, gnt, 1, 2), x) == (std::vector<double>{100, 5, 5, 5, inf}));
  // A window that starts beyond the trace is empty everywhere.
  BOOST_TEST(signal(always(req, 5, 9), x) == std::vector<double>(5, inf));
  BOOST_TEST(signal(eventually(req, 5, 5), x) == std::vector<double>(5, -inf));
  BOOST_TEST(signal(until(req, gnt, 7, 8), x) == std::vector<double>(5, -inf));
  BOOST_TEST(signal(release(req, gnt, 5, 6), x) == std::vector<double>(5, inf));
  // Point windows [a, a] shift the signal.
  BOOST_TEST(signal(always(req, 2, 2), x) == (std::vector<double>{-2, 5, -1, inf, inf}));
  // U[0,0] is min(φ, ψ) now; R[0,0] max.
  BOOST_TEST(signal(until(req, gnt, 0, 0), x) == signal(req & gnt, x));
  BOOST_TEST(signal(release(req, gnt, 0, 0), x) == signal(req | gnt, x));
}

BOOST_AUTO_TEST_CASE(empty_conjunction_and_disjunction) {
  const auto x = rtamt_trace();
  BOOST_TEST(signal(conjunction({}), x) == std::vector<double>(5, inf));
  BOOST_TEST(signal(disjunction({}), x) == std::vector<double>(5, -inf));
  BOOST_TEST(signal(formula(), x) == std::vector<double>(5, inf));  // default: "true"
  // Identities: ∧ with true and ∨ with false change nothing.
  BOOST_TEST(signal(formula(req) & conjunction({}), x) == signal(req, x));
  BOOST_TEST(signal(disjunction({formula(req), disjunction({})}), x) == signal(req, x));
}

BOOST_AUTO_TEST_CASE(nested_temporal_operators) {
  // x = [0, 1, 2, 3, 4, 5, 6, 7]; p: x − 3 ≥ 0 = [−3, −2, −1, 0, 1, 2, 3, 4].
  Eigen::MatrixXd x(1, 8);
  x << 0, 1, 2, 3, 4, 5, 6, 7;
  const predicate p({1.0}, 3.0);
  // F[0,2] p = [−1, 0, 1, 2, 3, 4, 4, 4]; G[1,2] of that = [0, 1, 2, 3, 4, 4, 4, +∞].
  BOOST_TEST(signal(always(eventually(p, 0, 2), 1, 2), x) ==
             (std::vector<double>{0, 1, 2, 3, 4, 4, 4, inf}));
  // G[0,1] on the +∞ tail keeps the finite neighbour: min(4, +∞) = 4 at k = 6.
  BOOST_TEST(signal(always(always(eventually(p, 0, 2), 1, 2), 0, 1), x) ==
             (std::vector<double>{0, 1, 2, 3, 4, 4, 4, inf}));
  // (¬p) U[0,7] p: ¬p = [3, 2, 1, 0, −1, …]; k = 0: j = 3: min(0, min(3, 2, 1, 0)) = 0, and
  // j = 4: min(1, −1) = −1 → 0. From k = 4 on, p holds at k itself but ¬p does not:
  // min(p(k), ¬p(k)) = −p(k) and later j are worse.
  BOOST_TEST(signal(until(!p, p, 0, 7), x) == (std::vector<double>{0, 0, 0, 0, -1, -2, -3, -4}));
}

BOOST_AUTO_TEST_CASE(robustness_at_k_reads_the_signal) {
  const auto x = rtamt_trace();
  const auto f = always(req, 0, 1);
  for (int k = 0; k < 4; ++k)
    BOOST_TEST(robustness(f, x, k) == signal(f, x)[static_cast<std::size_t>(k)]);
}

// ---- errors ----------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(a_horizon_longer_than_the_trace_is_an_error_at_k) {
  const auto x = rtamt_trace();  // N = 4
  BOOST_TEST(robustness(always(req, 0, 4), x) == -2);
  BOOST_CHECK_THROW(robustness(always(req, 0, 5), x), std::out_of_range);
  BOOST_CHECK_THROW(robustness(always(req, 0, 3), x, 2), std::out_of_range);
  BOOST_TEST(robustness(always(req, 0, 3), x, 1) == -2);
  BOOST_CHECK_THROW(robustness(req, x, -1), std::out_of_range);
  BOOST_CHECK_THROW(robustness(req, x, 5), std::out_of_range);
  BOOST_CHECK_THROW(robustness(until(req, eventually(gnt, 0, 3), 0, 2), x), std::out_of_range);
  BOOST_CHECK_THROW(robustness(formula(always(req, 0, 5)), x), std::out_of_range);
  // The message says what was needed.
  try {
    robustness(eventually(req, 2, 6), x);
    BOOST_FAIL("no error");
  } catch (const std::out_of_range& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("horizon is 6") != std::string::npos, what);
    BOOST_TEST(what.find("needs 7 samples") != std::string::npos, what);
    BOOST_TEST(what.find("has 5") != std::string::npos, what);
  }
  // The signal never throws for that: it clips.
  BOOST_TEST(signal(always(req, 0, 5), x).size() == 5u);
}

BOOST_AUTO_TEST_CASE(reversed_or_negative_intervals_are_errors) {
  BOOST_CHECK_THROW(interval(3, 2), std::invalid_argument);
  BOOST_CHECK_THROW(interval(-1, 2), std::invalid_argument);
  BOOST_CHECK_THROW(always(req, 1, 0), std::invalid_argument);
  BOOST_CHECK_THROW(eventually(req, 5, 4), std::invalid_argument);
  BOOST_CHECK_THROW(until(req, gnt, 2, 1), std::invalid_argument);
  BOOST_CHECK_THROW(release(req, gnt, -1, 1), std::invalid_argument);
  BOOST_CHECK_THROW(always(formula(req), 1, 0), std::invalid_argument);
  BOOST_CHECK_NO_THROW(always(req, 3, 3));
}

BOOST_AUTO_TEST_CASE(trace_shape_errors) {
  const predicate z({0.0, 0.0, 1.0}, 0.5);
  BOOST_CHECK_THROW(robustness_signal(z, Eigen::MatrixXd::Zero(2, 4)), std::invalid_argument);
  BOOST_CHECK_THROW(robustness_signal(formula(z), Eigen::MatrixXd::Zero(2, 4)),
                    std::invalid_argument);
  BOOST_CHECK_THROW(robustness_signal(z, Eigen::MatrixXd::Zero(3, 0)), std::invalid_argument);
  BOOST_CHECK_THROW(robustness(z, Eigen::MatrixXd::Zero(3, 0)), std::out_of_range);
  // Extra rows (velocities) are allowed and ignored.
  BOOST_TEST(robustness(z, Eigen::MatrixXd::Ones(6, 1)) == 0.5);
}

// ---- windows of any width -----------------------------------------------------------------

BOOST_AUTO_TEST_CASE(int_max_windows_mean_to_the_end) {
  Eigen::MatrixXd x(1, 5);
  x << 3, 1, 4, 1, 5;
  const predicate p({1.0}, 0.0);
  BOOST_TEST(signal(always(p, 0, INT_MAX), x) == (std::vector<double>{1, 1, 1, 1, 5}));
  BOOST_TEST(signal(eventually(p, 1, INT_MAX), x) == (std::vector<double>{5, 5, 5, 5, -inf}));
  BOOST_TEST(signal(always(p, INT_MAX, INT_MAX), x) == std::vector<double>(5, inf));
  // k = 0: best j is 2, min(4, min(3, 1, 4)) = 1; k = 2: j = 4: min(5, min(4, 1, 5)) = 1.
  BOOST_TEST(signal(until(p, p, 2, INT_MAX), x) == (std::vector<double>{1, 1, 1, -inf, -inf}));
  // Horizons saturate instead of overflowing.
  BOOST_TEST(horizon(always(always(p, 0, INT_MAX), 3, INT_MAX)) == INT_MAX);
  BOOST_CHECK_THROW(robustness(always(p, 0, INT_MAX), x, 2), std::out_of_range);
}

// ---- what the evaluator reads -------------------------------------------------------------

BOOST_AUTO_TEST_CASE(eigen_expressions_and_fixed_size_matrices) {
  Eigen::MatrixXd big(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) big(i, k) = i * 10 + k;
  const auto f =
      always(predicate({0.0, 1.0}, 12.0), 0, 2) & eventually(predicate({1.0}, 1.0), 0, 3);
  const Eigen::MatrixXd cols = big.middleCols(1, 5);
  const auto expected = signal(f, cols);
  BOOST_TEST(expected[0] == -1.0);  // y − 12 over y = 11..13 is −1; x − 1 max over 1..4 is 3
  // A block, a fixed-row matrix, a row-major copy and an expression all read the same.
  BOOST_TEST(signal(f, big.middleCols(1, 5)) == expected);
  const Eigen::Matrix<double, 2, Eigen::Dynamic> two = big.block(0, 1, 2, 5);
  BOOST_TEST(signal(f, two) == expected);
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = cols;
  const Eigen::VectorXd from_rm = robustness_signal(f, rm);
  BOOST_TEST(std::vector<double>(from_rm.data(), from_rm.data() + 5) == expected);
  const Eigen::VectorXd from_expr = robustness_signal(f, cols * 1.0);
  BOOST_TEST(std::vector<double>(from_expr.data(), from_expr.data() + 5) == expected);
  BOOST_TEST(robustness(f, big.middleCols(1, 5), 1) == expected[1]);
}

BOOST_AUTO_TEST_CASE(a_workspace_is_reusable_across_formulas_and_lengths) {
  robustness_workspace ws;
  const auto x = rtamt_trace();
  const auto big = until(always(req, 0, 2) | gnt, release(req, !gnt, 0, 1) & req, 1, 3);
  const Eigen::VectorXd first = robustness_signal(big, x, ws);
  const Eigen::MatrixXd longer = Eigen::MatrixXd::Random(2, 50);
  const Eigen::VectorXd other = robustness_signal(formula(big), longer, ws);
  BOOST_TEST(robustness_signal(req, x, ws).isApprox(robustness_signal(req, x)));
  BOOST_TEST(robustness_signal(big, x, ws) == first);
  BOOST_TEST(robustness_signal(big, longer, ws) == other);
  BOOST_TEST(robustness_signal(big, longer) == other);
}

BOOST_AUTO_TEST_CASE(the_issue_snippet) {
  constexpr box goal{4, 5, 4, 5, 4, 5};
  constexpr box wall{0, 0.5, -1, 5, 0, 3};
  constexpr auto spec = eventually(inside(goal), 0, 35) & always(outside(wall), 0, 35);
  static_assert(horizon(spec) == 35);
  static_assert(predicate_count(spec) == 12);
  // Straight from (−1, 2, 1) to (4.5, 4.5, 4.5), one column per sample, plus velocity rows.
  Eigen::MatrixXd path = Eigen::MatrixXd::Zero(6, 36);
  for (int k = 0; k < 36; ++k) {
    const double s = k / 35.0;
    path.col(k).head<3>() =
        (1 - s) * Eigen::Vector3d(-1, 2, 1) + s * Eigen::Vector3d(4.5, 4.5, 4.5);
  }
  // Goal: at k = 35 the point (4.5, 4.5, 4.5) is 0.4 inside every shrunk face. Wall: the path
  // crosses x ∈ [−0.1, 0.6] (k = 6..10) at y ∈ (2, 5) and z ∈ (1, 3): the best face there is
  // whichever of x ≤ −0.1, x ≥ 0.6 is closer, so the minimum over k is what the reference
  // computes below.
  const double r = robustness(spec, path);
  const Eigen::VectorXd rs = robustness_signal(spec, path);
  BOOST_TEST(rs.size() == 36);
  BOOST_TEST(r == rs[0]);
  BOOST_TEST(r < 0);  // it flies through the wall
  double worst = inf;
  for (int k = 0; k < 36; ++k) {
    const double px = path(0, k), py = path(1, k), pz = path(2, k);
    const double away = std::max({-0.1 - px, px - 0.6, -1.1 - py, py - 5.1, -0.1 - pz, pz - 3.1});
    worst = std::min(worst, away);
  }
  const double goal_best = 0.4;  // last sample, the centre of the goal
  BOOST_TEST(r == std::min(goal_best, worst), boost::test_tools::tolerance(1e-12));
  // Windows clipped at the end: at k = 35 only the last sample counts, where the best wall
  // face is x ≥ 0.6.
  BOOST_TEST(rs[35] == std::min(0.4, 4.5 - 0.6), boost::test_tools::tolerance(1e-12));

  constexpr auto u = until(outside(wall), inside(goal), 0, 10);
  constexpr auto n =
      (!eventually(inside(goal), 2, 4)) | always(predicate({0.0, 0.0, 1.0}, 0.5), 0, 3);
  static_assert(horizon(u) == 10 && horizon(n) == 4);
  // Far from the goal, ¬F[2,4] inside holds with margin ≥ the distance to the shrunk goal.
  const Eigen::MatrixXd still = Eigen::MatrixXd::Zero(3, 5);
  BOOST_TEST(robustness(n, still) == 4.1, boost::test_tools::tolerance(1e-12));
  // (0,0,0) is 0.1 inside the grown wall (faces x ≤ −0.1, z ≤ −0.1) and 4.1 from the
  // shrunk goal: every j gives min(−4.1, −0.1).
  BOOST_TEST(robustness(u, Eigen::MatrixXd::Zero(3, 11)) == -4.1,
             boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_robustness_test
