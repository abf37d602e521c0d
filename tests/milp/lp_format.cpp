#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <vernacopter/milp/lp_format.hpp>

#include "hand_models.hpp"
#include "model_compare.hpp"
#include "oracle_support.hpp"
#include "random_models.hpp"

namespace milp_lp_format_test {

using namespace vernacopter::milp;
using vernacopter::test::check_same_model;
using namespace vernacopter::test::hand;

namespace {

std::string to_lp(const model& m, bool portable = false) {
  std::ostringstream os;
  write_options o;
  o.portable = portable;
  write_lp(os, m, o);
  return os.str();
}
model from_lp(const std::string& s) {
  std::istringstream is(s);
  return read_lp(is);
}
std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}
bool has_line(const std::string& text, const std::string& line) {
  auto ls = lines_of(text);
  return std::find(ls.begin(), ls.end(), line) != ls.end();
}
int error_line(const std::string& text, std::string* message = nullptr) {
  try {
    from_lp(text);
  } catch (const format_error& e) {
    if (message) *message = e.message();
    return e.line();
  }
  return 0;
}

/// What the LP format keeps of a model, stated independently of the writer: ranged rows
/// become a >= row and a <= row, rows without bounds disappear.
model lp_equivalent(const model& m) {
  model e(m.name());
  e.set_sense(m.sense());
  e.set_objective_offset(m.objective_offset());
  for (const auto& v : m.variables()) e.add_variable(v.name, v.type, v.lower, v.upper, v.objective);
  for (const auto& r : m.rows()) {
    if (r.lower == -inf && r.upper == inf) continue;
    if (r.lower != r.upper && r.lower != -inf && r.upper != inf) {
      e.add_row(r.name + "_lo", r.lower, inf, r.index, r.value);
      e.add_row(r.name + "_hi", -inf, r.upper, r.index, r.value);
    } else {
      e.add_row(r.name, r.lower, r.upper, r.index, r.value);
    }
  }
  for (const auto& q : m.quadratic()) e.add_quadratic(q.i, q.j, q.value);
  return e;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(lp_format)

BOOST_AUTO_TEST_CASE(round_trip_without_ranged_rows_is_exact) {
  model m = mixed_model(objective_sense::maximize);
  m.constraint(3).upper = inf;  // c4 was ranged
  m.add_binary("b", 3);
  int k = m.add_integer("k", 2, inf, 0);
  m.add_continuous("f", 1.5, 1.5, 0);
  m.add_continuous("unused", 0, inf, 0);  // kept by its 0 cost
  int n = m.add_continuous("n", -inf, -2, 0.25);
  int u = m.add_continuous("u", 0, -1, 0);
  m.add_integer("fixed_bin", 1, 1, 0);
  m.add_row("neg", -inf, -1e-7, {{u, 1e20}, {k, -3}, {n, 1.0 / 3.0}});
  m.add_row("empty", -1, inf, std::vector<int>{}, std::vector<double>{});
  m.add_quadratic(0, 0, 2.0);
  m.add_quadratic(0, 2, -1.0);
  m.add_quadratic(1, 1, 1.0 / 3.0);
  const std::string text = to_lp(m);
  model r = from_lp(text);
  // An empty row is written with a 0 entry for the first column; the model drops zeros.
  check_same_model(m, r);
  BOOST_TEST(to_lp(r) == text);
}

BOOST_AUTO_TEST_CASE(what_the_writer_writes) {
  model m = mixed_model(objective_sense::minimize);
  int x = 0;
  m.add_row("nothing", -inf, inf, {{x, 1}});
  const std::string t = to_lp(m);
  BOOST_TEST(has_line(t, "Minimize"));
  BOOST_TEST(has_line(t, " obj: + 1 x + 2 y - 1 z + 10"));
  BOOST_TEST(has_line(t, " c4_lo: + z >= 1"));
  BOOST_TEST(has_line(t, " c4_hi: + z <= 3"));
  BOOST_TEST(has_line(t, "\\ row nothing has no bounds and is left out"));
  BOOST_TEST(has_line(t, " -5 <= y <= 5"));
  BOOST_TEST(has_line(t, " z free"));
  BOOST_TEST(has_line(t, "Generals"));
  BOOST_TEST(has_line(t, " y"));
  BOOST_TEST(lines_of(t).back() == "End");
  const std::string p = to_lp(m, true);
  BOOST_TEST(has_line(p, " obj: + 1 x + 2 y - 1 z + 10 obj_offset"));
  BOOST_TEST(has_line(p, " obj_offset = 1"));
}

BOOST_AUTO_TEST_CASE(random_models_read_back_as_their_lp_equivalent) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      model m = vernacopter::test::random_model(seed);
      for (int j = 0; j < m.num_variables(); ++j) m.var(j).objective *= 1.0 / 3.0;
      for (int i = 0; i < m.num_rows(); ++i)
        for (auto& v : m.constraint(i).value) v = v / 7.0 - 1e-13;
      if (seed % 3 == 0) m.add_quadratic(0, m.num_variables() - 1, 0.1 * seed);
      if (seed % 5 == 0) m.add_quadratic(1, 1, 0.7);
      check_same_model(lp_equivalent(m), from_lp(to_lp(m)));
    }
  }
}

BOOST_AUTO_TEST_CASE(names_are_made_safe_unique_and_short) {
  model m("names");
  const std::vector<std::string> names = {"x[0]",
                                          "x_0_",
                                          "2x",
                                          "e1",
                                          "E",
                                          "eels",
                                          "free",
                                          "st",
                                          "x y",
                                          "inf",
                                          "a:b",
                                          std::string(300, 'n'),
                                          std::string(300, 'n')};
  std::vector<int> all;
  for (auto& n : names) all.push_back(m.add_continuous(n, 0, 1, 1));
  std::vector<double> ones(all.size(), 1.0);
  m.add_row("bounds", -inf, 3, all, ones);  // a keyword as a row name
  m.add_row("end", 1, inf, all, ones);
  const std::string t = to_lp(m);
  model r = from_lp(t);
  BOOST_TEST_REQUIRE(r.num_variables() == static_cast<int>(names.size()));
  std::set<std::string> unique;
  for (auto& v : r.variables()) {
    BOOST_TEST_CONTEXT(v.name) {
      BOOST_TEST(v.name.size() <= 102u);
      BOOST_TEST(!detail::lp_keyword(v.name));
      BOOST_TEST(!std::isdigit(static_cast<unsigned char>(v.name[0])));
      BOOST_TEST(v.name.find_first_of(" []:") == std::string::npos);
    }
    unique.insert(v.name);
  }
  BOOST_TEST(unique.size() == names.size());
  BOOST_TEST(r.var(0).name == "x_0_");
  BOOST_TEST(r.var(1).name == "x_0__1");
  BOOST_TEST(r.var(2).name == "_2x");
  BOOST_TEST(r.var(3).name == "_e1");
  BOOST_TEST(r.var(4).name == "_E");
  BOOST_TEST(r.var(5).name == "_eels");
  BOOST_TEST(r.var(6).name == "_free");
  BOOST_TEST(r.constraint(0).name == "_bounds");
  BOOST_TEST(r.constraint(1).name == "_end");
  check_same_model(m, r, false);
}

BOOST_AUTO_TEST_CASE(lines_stay_short) {
  model m("wide");
  std::vector<int> idx;
  std::vector<double> val;
  for (int j = 0; j < 2000; ++j) {
    idx.push_back(
        m.add_integer(std::string(90, 'v') + std::to_string(j), -1.0 / 3.0, 1e7 / 3.0, -1.0 / 7.0));
    val.push_back(1.0 / 3.0 + j);
  }
  m.add_row(std::string(120, 'r'), -inf, 1.0 / 7.0, idx, val);
  m.add_quadratic(0, 1, 1.0 / 3.0);
  m.add_quadratic(3, 3, 2.0 / 3.0);
  m.set_objective_offset(-1e-300);
  const std::string t = to_lp(m);
  for (auto& l : lines_of(t)) BOOST_TEST_REQUIRE(l.size() < 255u);
  check_same_model(m, from_lp(t), false);
}

BOOST_AUTO_TEST_CASE(reads_what_other_writers_write) {
  const std::string text =
      "\\* a GLPK-style comment *\\\n"
      "MAXIMUM\n"
      "  profit: 3x + 2 y\n"
      "   - 4 z + 1.5 + [ x^2 + 2 x * y ]\n"
      "such that\n"
      "  c1: x + y <= 4 \\ trailing comment\n"
      "  -2 <= x - z <= 8\n"
      "  c3: 2 x + 1 >= y + 0\n"  // not CPLEX (variables on the right) and rejected below
      "End\n";
  std::string msg;
  BOOST_TEST(error_line(text, &msg) == 8);
  BOOST_TEST(msg == "expected a number after '>='");

  const std::string good =
      "\\* a GLPK-style comment *\\\n"
      "MAXIMUM\n"
      "  profit: 3x + 2 y\n"
      "   - 4 z + 1.5 + [ x^2 + 2 x * y ]\n"
      "such that\n"
      "  c1: x + y <= 4 \\ trailing comment\n"
      "  -2 <= x - z <= 8\n"
      "  c3: 2 x + 1 >= 5\n"
      "  c4: x =< 3 c5: y => -1\n"
      "BOUND\n"
      "  -infinity <= z <= 10\n"
      "  y <= 7\n"
      "  3 >= x\n"
      "  w free\n"
      "  v = -2\n"
      "  1 <= t\n"
      "GEN\n"
      "  x\n"
      "BIN\n"
      "  b\n"
      "END\n";
  model m = from_lp(good);
  BOOST_TEST((m.sense() == objective_sense::maximize));
  BOOST_TEST(m.objective_offset() == 1.5);
  BOOST_TEST_REQUIRE(m.num_variables() == 7);  // x y z w v t b, in order of appearance
  BOOST_TEST(m.var(0).name == "x");
  BOOST_TEST(m.var(0).objective == 3.0);
  BOOST_TEST((m.var(0).type == var_type::integer));
  BOOST_TEST(m.var(0).upper == 3.0);
  BOOST_TEST(m.var(1).upper == 7.0);
  BOOST_TEST(m.var(2).objective == -4.0);
  BOOST_TEST(m.var(2).lower == -inf);
  BOOST_TEST(m.var(2).upper == 10.0);
  BOOST_TEST(m.var(3).lower == -inf);
  BOOST_TEST(m.var(3).upper == inf);
  BOOST_TEST(m.var(4).lower == -2.0);
  BOOST_TEST(m.var(4).upper == -2.0);
  BOOST_TEST(m.var(5).lower == 1.0);
  BOOST_TEST((m.var(6).type == var_type::binary));
  BOOST_TEST(m.var(6).upper == 1.0);
  // Without "/ 2" the bracket is the quadratic itself: x² is ½·2·x², 2xy is Q_xy = 2.
  auto q = vernacopter::test::merged_quadratic(m);
  BOOST_TEST((q[{0, 0}] == 2.0));
  BOOST_TEST((q[{0, 1}] == 2.0));
  BOOST_TEST_REQUIRE(m.num_rows() == 5);
  BOOST_TEST(m.constraint(0).upper == 4.0);
  BOOST_TEST(m.constraint(1).lower == -2.0);  // lo <= terms <= hi
  BOOST_TEST(m.constraint(1).upper == 8.0);
  BOOST_TEST(m.constraint(1).value[1] == -1.0);
  BOOST_TEST(m.constraint(2).lower == 4.0);  // the constant moved right
  BOOST_TEST(m.constraint(3).upper == 3.0);
  BOOST_TEST(m.constraint(4).lower == -1.0);
  BOOST_TEST(m.constraint(4).name == "c5");
}

BOOST_AUTO_TEST_CASE(errors_name_the_line) {
  {  // Issue 14: -1e308 in the objective read as a coefficient ("infeasible"), and `inf x`.
    std::string m;
    BOOST_TEST(error_line("Minimize\n obj: -1e308 x + y\nSubject To\n c: x + y >= 1\nEnd\n", &m) ==
               2);
    BOOST_TEST(m.rfind("coefficient of 'x' -1e+308 is out of range", 0) == 0);
    BOOST_TEST(error_line("Minimize\n obj: x\nSubject To\n c: inf x + y >= 1\nEnd\n", &m) == 4);
    BOOST_TEST(m.rfind("coefficient of 'x' inf is out of range", 0) == 0);
    // Found by fuzz_model: a constant that saturates to infinity (a model without columns was
    // then "infeasible", and the file written back did not read).
    BOOST_TEST(error_line("\\hteger\nMinimize\n obj: 1e3010\n\nEnd\n", &m) == 3);
    BOOST_TEST(m.rfind("constant term inf is out of range", 0) == 0);
    BOOST_TEST(error_line("Minimize\n obj: x\nSubject To\n c: x + 1e30 >= 1\nEnd\n", &m) == 4);
    BOOST_TEST(m.rfind("constant term 1e+30 is out of range", 0) == 0);
  }
  std::string msg;
  BOOST_TEST(error_line("Minimize\n obj: x\nSubject To\n c1: x + y\n + z >= 1\n c2: x <= \nEnd\n",
                        &msg) == 6);
  BOOST_TEST(msg == "expected a number after '<='");
  BOOST_TEST(error_line("Minimize\n obj: x\nSubject To\n c1: x y >= 1\nEnd\n", &msg) == 4);
  BOOST_TEST(msg == "expected '+' or '-' between terms");
  BOOST_TEST(error_line("Minimize\n obj: x\nSubject To\n c1: x >= 1\n c1: x <= 2\nEnd\n", &msg) ==
             5);
  BOOST_TEST(msg == "constraint 'c1' defined twice");
  BOOST_TEST(error_line("Minimize\n obj: x\nSubject To\n c1: x + [ x ^ 2 ] >= 1\nEnd\n", &msg) ==
             4);
  BOOST_TEST(msg == "quadratic constraints are not supported");
  BOOST_TEST(error_line("Minimize\n obj: x\nBounds\n x <= y\nEnd\n", &msg) == 4);
  BOOST_TEST(error_line("Minimize\n obj: x\nSOS\n s1: x:1\nEnd\n", &msg) == 3);
  BOOST_TEST(msg == "section 'SOS' is not supported");
  BOOST_TEST(error_line("Minimize\n obj: x # y\n", &msg) == 3);
  BOOST_TEST(msg == "unexpected end of file: no End");
  BOOST_TEST(error_line("Minimize\n obj: x + \xc3\xa9\nEnd\n", &msg) == 2);
  BOOST_TEST(error_line("Subject To\n c: x >= 1\nEnd\n", &msg) == 1);
  BOOST_TEST(error_line("Minimize\n obj: x\nSubject To\n c1: x + y >= 1 c2: x\nEnd\n", &msg) == 4);
  BOOST_TEST(msg == "constraint without a comparison");
  BOOST_TEST(error_line("Minimize\n obj: [ x ^ 3 ] / 2\nEnd\n", &msg) == 2);
  BOOST_TEST(msg == "only '^ 2' is supported");
}

// ---- external readers ---------------------------------------------------------------------

namespace {

/// cbc and glpsol read the portable file and find `expected`; the standard file too when it
/// has no objective constant (GLPK rejects it, CBC 2.10 drops it when minimising).
void expect_oracles(const model& m, double expected) {
  auto cbc_path = vernacopter::test::find_program("cbc");
  auto glpsol_path = vernacopter::test::find_program("glpsol");
  if (!cbc_path || !glpsol_path) {
    BOOST_TEST_MESSAGE("cbc or glpsol not installed: skipping the external check of " << m.name());
    return;
  }
  vernacopter::test::scratch_dir dir;
  std::vector<vernacopter::test::fs::path> files = {
      vernacopter::test::write_model(m, dir, m.name() + "_portable.lp", true)};
  if (m.objective_offset() == 0.0)
    files.push_back(vernacopter::test::write_model(m, dir, m.name() + ".lp", false));
  for (const auto& f : files) {
    auto cbc = vernacopter::test::run_cbc(*cbc_path, f);
    BOOST_TEST_CONTEXT("cbc log:\n" << cbc.log) {
      BOOST_TEST(cbc.status == "optimal");
      BOOST_TEST(vernacopter::test::same_objective(cbc.objective, expected));
    }
    auto glp = vernacopter::test::run_glpsol(*glpsol_path, f);
    BOOST_TEST_CONTEXT("glpsol log:\n" << glp.log) {
      BOOST_TEST(glp.status == "optimal");
      BOOST_TEST(vernacopter::test::same_objective(glp.objective, expected));
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(cbc_and_glpsol_read_mixed_models) {
  expect_oracles(mixed_model(objective_sense::minimize), 12.0);
  model mx = mixed_model(objective_sense::maximize);
  mx.set_name("mixed_max");
  expect_oracles(mx, 15.5);
}

BOOST_AUTO_TEST_CASE(cbc_and_glpsol_read_ranges_and_free_columns) {
  expect_oracles(ranged_free_model(), 12.0);
}

BOOST_AUTO_TEST_CASE(cbc_and_glpsol_read_negative_bounds) {
  expect_oracles(negative_bounds_model(), -5.0);
}

BOOST_AUTO_TEST_CASE(cbc_and_glpsol_solve_a_knapsack_like_enumeration) {
  const std::vector<double> value = {10, 13, 7, 8, 9, 4, 11}, weight = {5, 6, 3, 4, 5, 2, 6};
  expect_oracles(knapsack(value, weight, 15), knapsack_by_enumeration(value, weight, 15));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_lp_format_test
