// The streaming windowed extremum (window.hpp) against a brute-force loop, for every window
// [a, b] on short inputs, inputs chosen to stress block boundaries (monotone, ties,
// alternating, infinities),
// and in a constant expression.
#include <boost/test/unit_test.hpp>
#include <limits>
#include <random>
#include <vector>
#include <vernacopter/stl/window.hpp>

namespace stl_window_test {

using vernacopter::stl::detail::max_op;
using vernacopter::stl::detail::min_op;
using vernacopter::stl::detail::sliding;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

template <bool Min>
std::vector<double> brute(const std::vector<double>& in, int a, int b) {
  const long n = static_cast<long>(in.size());
  std::vector<double> out(in.size(), Min ? inf : -inf);
  for (long k = 0; k < n; ++k)
    for (long j = k + a; j <= k + static_cast<long>(b) && j < n; ++j) {
      const double v = in[static_cast<std::size_t>(j)];
      double& o = out[static_cast<std::size_t>(k)];
      o = Min ? (v < o ? v : o) : (v > o ? v : o);
    }
  return out;
}

template <class Op>
std::vector<double> fast(const std::vector<double>& in, int a, int b) {
  std::vector<double> out(in.size());
  std::vector<double> scratch(in.size());
  sliding<Op>(in.data(), out.data(), static_cast<int>(in.size()), a, b, scratch.data());
  return out;
}

void check_all_windows(const std::vector<double>& in) {
  const int n = static_cast<int>(in.size());
  for (int a = 0; a <= n + 1; ++a)
    for (int b = a; b <= n + 2; ++b) {
      BOOST_TEST(fast<min_op>(in, a, b) == brute<true>(in, a, b));
      BOOST_TEST(fast<max_op>(in, a, b) == brute<false>(in, a, b));
    }
}

constexpr std::array<double, 6> constexpr_min(int a, int b) {
  std::array<double, 6> in{3, 1, 4, 1, 5, 9}, out{};
  std::array<double, 6> scratch{};
  sliding<min_op>(in.data(), out.data(), 6, a, b, scratch.data());
  return out;
}
static_assert(constexpr_min(0, 1) == std::array<double, 6>{1, 1, 1, 1, 5, 9});
static_assert(constexpr_min(1, 3) == std::array<double, 6>{1, 1, 1, 5, 9, inf});
static_assert(constexpr_min(6, 9) == std::array<double, 6>{inf, inf, inf, inf, inf, inf});

}  // namespace

BOOST_AUTO_TEST_SUITE(window)

BOOST_AUTO_TEST_CASE(random_inputs_every_window) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> few(-3, 3);  // few values: many ties
  std::normal_distribution<double> any(0.0, 1.0);
  for (int n = 1; n <= 24; ++n)
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<double> in(static_cast<std::size_t>(n));
      for (double& v : in) v = trial % 2 ? few(rng) : any(rng);
      check_all_windows(in);
    }
}

BOOST_AUTO_TEST_CASE(adversarial_inputs) {
  for (int n : {1, 2, 7, 30}) {
    std::vector<double> up(static_cast<std::size_t>(n)), down(up), zigzag(up), infinite(up);
    const std::vector<double> flat(up.size(), 2.5);
    for (int i = 0; i < n; ++i) {
      up[std::size_t(i)] = i;
      down[std::size_t(i)] = -i;
      zigzag[std::size_t(i)] = i % 2 ? i : -i;
      infinite[std::size_t(i)] = i % 3 == 0 ? inf : i % 3 == 1 ? -inf : 0.0;
    }
    for (const auto& in : {up, down, flat, zigzag, infinite}) check_all_windows(in);
  }
}

BOOST_AUTO_TEST_CASE(long_input_wide_windows) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> in(3000);
  for (double& v : in) v = u(rng);
  for (auto [a, b] : {std::pair{0, 0}, {0, 1}, {0, 999}, {5, 2999}, {2999, 2999}, {0, 1 << 30}}) {
    BOOST_TEST(fast<min_op>(in, a, b) == brute<true>(in, a, b));
    BOOST_TEST(fast<max_op>(in, a, b) == brute<false>(in, a, b));
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_window_test
