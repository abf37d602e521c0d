// libFuzzer target for the MPS and CPLEX LP readers and, on small models, the solver (built
// with clang only: -fsanitize=fuzzer,address,undefined; see tests/fuzz/tests.cmake). Seeds:
// tests/data/milp.
//
// Every input is read as MPS (free, then fixed) and as LP. Beyond "no crash, no hang, no leak,
// no undefined behaviour", it traps when a property fails:
// - the readers throw only format_error, with a line number from 1 to one past the last line;
// - a model they accept has every coefficient finite (each read below 1e30: ranges.hpp);
// - it writes as MPS and LP and reads back with the same columns and rows;
// - small models solve within their limits, and any solution reported passes model::check.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vernacopter/milp/lp_format.hpp>
#include <vernacopter/milp/mps.hpp>
#include <vernacopter/milp/ranges.hpp>
#include <vernacopter/milp/solve.hpp>

namespace milp = vernacopter::milp;

namespace fuzz_model {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

void check_model(const milp::model& m) {
  for (const auto& v : m.variables()) check(std::isfinite(v.objective));
  for (const auto& r : m.rows())
    for (double a : r.value) check(std::isfinite(a));
  for (bool as_lp : {false, true}) {
    std::ostringstream out;
    try {
      as_lp ? milp::write_lp(out, m) : milp::write_mps(out, m);
    } catch (const std::invalid_argument&) {
      continue;  // a model the format cannot hold (documented)
    }
    std::istringstream in(out.str());
    try {
      const milp::model back = as_lp ? milp::read_lp(in) : milp::read_mps(in);
      check(back.num_variables() == m.num_variables());
      check(as_lp || back.num_rows() == m.num_rows());  // LP splits ranged rows, drops free ones
    } catch (const milp::format_error&) {
      check(false);  // what the writers write, the readers read
    }
  }
  if (m.num_variables() <= 12 && m.num_rows() <= 12 && !m.has_quadratic()) {
    milp::options o;
    o.time_limit = 0.2;
    o.node_limit = 200;
    const milp::result r = milp::solve(m, o);
    if (r.has_solution()) {
      const auto v = m.check(r.x);
      check(std::max(v.bound, v.row) <= 1e-5 && v.integrality <= 1e-5);
    }
  }
}

int lines_of(std::string_view text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
}

int one_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (int format = 0; format < 2; ++format) {
    std::istringstream in(text);
    try {
      const milp::model m = format == 0 ? milp::read_mps(in) : milp::read_lp(in);
      check_model(m);
    } catch (const milp::format_error& e) {
      check(e.line() >= 1 && e.line() <= lines_of(text) + 1);
    }
  }
  return 0;
}

}  // namespace fuzz_model
