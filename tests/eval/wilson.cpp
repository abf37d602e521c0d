// eval/wilson.hpp against values worked out by hand from the closed forms: at 0/n the interval
// is [0, z²/(n+z²)], at n/n it is [n/(n+z²), 1]; 3/5 and the paper's 23/45 and 2/50 through
// the centre and half-width formulas (z² = 3.841459).
#include <vernacopter/eval/wilson.hpp>

#include <boost/test/unit_test.hpp>
#include <stdexcept>

namespace eval_wilson_test {

namespace ev = vernacopter::eval;

BOOST_AUTO_TEST_SUITE(wilson)

BOOST_AUTO_TEST_CASE(none_and_all_of_n) {
  // z²/(5 + z²) = 3.841459 / 8.841459 = 0.434482
  const auto none = ev::wilson(0, 5);
  BOOST_TEST(none.low == 0.0);
  BOOST_TEST(none.high == 0.434482, boost::test_tools::tolerance(1e-5));
  // 50/(50 + z²) = 50 / 53.841459 = 0.928652
  const auto all = ev::wilson(50, 50);
  BOOST_TEST(all.low == 0.928652, boost::test_tools::tolerance(1e-5));
  BOOST_TEST(all.high == 1.0);
}

BOOST_AUTO_TEST_CASE(three_of_five) {
  // p = 0.6, d = 1 + z²/5 = 1.768292, centre = (0.6 + 0.384146)/d = 0.556546,
  // half = (1.959964/d)·√(0.048 + 0.038415) = 1.108393 · 0.293963 = 0.325827
  const auto ci = ev::wilson(3, 5);
  BOOST_TEST(ci.low == 0.230719, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(ci.high == 0.882373, boost::test_tools::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(the_papers_conventional_figures) {
  // 23/45: d = 1.085366, centre = (0.511111 + 0.042683)/d = 0.510237,
  // half = 1.805808 · √(0.005553 + 0.000474) = 0.140193
  const auto ra = ev::wilson(23, 45);
  BOOST_TEST(ra.low == 0.370045, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(ra.high == 0.650430, boost::test_tools::tolerance(1e-4));
  // 2/50: d = 1.076829, centre = (0.04 + 0.038415)/d = 0.072820,
  // half = 1.820125 · √(0.000768 + 0.000384) = 0.061781
  const auto th = ev::wilson(2, 50);
  BOOST_TEST(th.low == 0.011039, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(th.high == 0.134601, boost::test_tools::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(wider_with_fewer_trials_and_symmetric) {
  const auto a = ev::wilson(1, 2), b = ev::wilson(10, 20);
  BOOST_TEST(a.low < b.low);
  BOOST_TEST(a.high > b.high);
  BOOST_TEST(a.low == 1 - a.high, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(no_trials_and_bad_counts) {
  const auto z = ev::wilson(0, 0);
  BOOST_TEST(z.low == 0.0);
  BOOST_TEST(z.high == 1.0);
  BOOST_CHECK_THROW(ev::wilson(3, 2), std::invalid_argument);
  BOOST_CHECK_THROW(ev::wilson(-1, 2), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace eval_wilson_test
