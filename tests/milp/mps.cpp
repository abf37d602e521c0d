#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <vernacopter/milp/mps.hpp>

#include "hand_models.hpp"
#include "model_compare.hpp"
#include "oracle_support.hpp"
#include "random_models.hpp"

namespace milp_mps_test {

using namespace vernacopter::milp;
using vernacopter::test::check_same_model;
using namespace vernacopter::test::hand;

namespace {

std::string to_mps(const model& m, bool portable = false) {
  std::ostringstream os;
  write_options o;
  o.portable = portable;
  write_mps(os, m, o);
  return os.str();
}
model from_mps(const std::string& s, mps_format f = mps_format::automatic) {
  std::istringstream is(s);
  return read_mps(is, f);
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
/// Line number (1-based) of a format_error thrown while reading `text`, 0 if none.
int error_line(const std::string& text, std::string* message = nullptr) {
  try {
    from_mps(text);
  } catch (const format_error& e) {
    if (message) *message = e.message();
    return e.line();
  }
  return 0;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(mps)

BOOST_AUTO_TEST_CASE(round_trip_of_every_feature) {
  model m = mixed_model(objective_sense::maximize);
  int b = m.add_binary("b", 3);
  int k = m.add_integer("k", 2, inf, 0);          // integer without upper bound
  int f = m.add_continuous("f", 1.5, 1.5, 0);     // fixed
  int e = m.add_continuous("e", 0, inf, 0);       // no entries anywhere
  int n = m.add_continuous("n", -inf, -2, 0.25);  // MI + negative UP
  int u = m.add_continuous("u", 0, -1, 0);        // empty interval, kept as written
  m.add_row("free_row", -inf, inf, {{b, 1}, {k, 2}});
  m.add_row("ranged_odd", 0.1, 0.3, {{f, 1}, {n, -1}});
  m.add_row("empty_row", -1, 1, std::vector<int>{}, std::vector<double>{});
  m.add_row("neg", -inf, -1e-7, {{u, 1e20}, {k, -3}});
  m.add_quadratic(0, 0, 2.0);
  m.add_quadratic(0, 2, -1.0);
  m.add_quadratic(2, 0, 0.5);  // same entry as (0, 2): files carry the sum
  (void)e;
  const std::string text = to_mps(m);
  model r = from_mps(text);
  BOOST_TEST(r.name() == "mixed");
  check_same_model(m, r);
  // Writing the read model again gives the same text.
  BOOST_TEST(to_mps(r) == text);
}

BOOST_AUTO_TEST_CASE(what_the_writer_writes) {
  model m = negative_bounds_model();
  m.set_sense(objective_sense::maximize);
  m.set_objective_offset(2.5);
  m.add_binary("b");
  const std::string t = to_mps(m);
  BOOST_TEST(has_line(t, "NAME negative FREE"));
  BOOST_TEST(has_line(t, "OBJSENSE"));
  BOOST_TEST(has_line(t, "    MAX"));
  BOOST_TEST(has_line(t, " RHS obj -2.5"));  // minus the offset
  BOOST_TEST(has_line(t, " MARKER0 'MARKER' 'INTORG'"));
  BOOST_TEST(has_line(t, " BV BND b"));
  // UP before LO, so no reader's negative-UP rule can drop the lower bound of w.
  auto ls = lines_of(t);
  auto up = std::find(ls.begin(), ls.end(), " UP BND w -2");
  auto lo = std::find(ls.begin(), ls.end(), " LO BND w -6");
  BOOST_TEST_REQUIRE((up != ls.end() && lo != ls.end()));
  BOOST_TEST((up < lo));
  BOOST_TEST(has_line(t, " MI BND v"));
  BOOST_TEST(ls.back() == "ENDATA");

  const std::string p = to_mps(m, true);
  BOOST_TEST(!has_line(p, "OBJSENSE"));
  BOOST_TEST(!has_line(p, " RHS obj -2.5"));
  BOOST_TEST(has_line(p, " w obj -1"));             // negated cost
  BOOST_TEST(has_line(p, " obj_offset obj -2.5"));  // negated offset as a fixed column
  BOOST_TEST(has_line(p, " FX BND obj_offset 1"));
}

BOOST_AUTO_TEST_CASE(portable_files_read_back_as_the_negated_model) {
  model m = ranged_free_model();
  model r = from_mps(to_mps(m, true));
  BOOST_TEST((r.sense() == objective_sense::minimize));
  BOOST_TEST_REQUIRE(r.num_variables() == m.num_variables() + 1);
  for (int j = 0; j < m.num_variables(); ++j) BOOST_TEST(r.var(j).objective == -m.var(j).objective);
  BOOST_TEST(r.var(m.num_variables()).lower == 1.0);
  BOOST_TEST(r.var(m.num_variables()).upper == 1.0);
  BOOST_TEST(r.var(m.num_variables()).objective == 3.0);
  BOOST_TEST(r.objective_offset() == 0.0);
}

BOOST_AUTO_TEST_CASE(random_round_trips_are_exact) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      model m = vernacopter::test::random_model(seed);
      // Numbers without short decimal forms.
      for (int j = 0; j < m.num_variables(); ++j) m.var(j).objective *= 1.0 / 3.0 + seed * 1e-9;
      for (int i = 0; i < m.num_rows(); ++i)
        for (auto& v : m.constraint(i).value) v = v / 7.0 + 1e-13;
      if (seed % 3 == 0) m.add_quadratic(0, m.num_variables() - 1, 0.1 * seed);
      model r = from_mps(to_mps(m));
      // A ranged row's upper bound is rebuilt as lower + range: within an ulp or two.
      check_same_model(m, r, true, 1e-15);
    }
  }
}

BOOST_AUTO_TEST_CASE(names_are_made_safe_and_unique) {
  model m("my model");
  int a = m.add_continuous("x y", 0, 1, 1);
  int b = m.add_continuous("x_y", 0, 1, 1);  // what "x y" becomes: must not clash
  int c = m.add_continuous("x y", 0, 1, 1);
  int d = m.add_continuous("*star", 0, 1, 1);
  int e = m.add_continuous("quote'd\"", 0, 1, 1);
  m.add_row("obj", -inf, 1, {{a, 1}, {b, 1}});  // the objective row's usual name
  m.add_row("r 1", -inf, 1, {{c, 1}, {d, 1}, {e, 1}});
  m.add_row("r_1", -inf, 1, {{c, 1}});
  const std::string t = to_mps(m);
  model r = from_mps(t);
  std::set<std::string> cols, rows;
  for (auto& v : r.variables()) {
    BOOST_TEST(v.name.find_first_of(" '\"") == std::string::npos);
    BOOST_TEST(v.name.front() != '*');
    cols.insert(v.name);
  }
  for (auto& w : r.rows()) rows.insert(w.name);
  BOOST_TEST(cols.size() == 5u);
  BOOST_TEST(rows.size() == 3u);
  BOOST_TEST(r.var(0).name == "x_y");
  BOOST_TEST(r.var(1).name == "x_y_1");
  BOOST_TEST(r.constraint(0).name == "obj");
  BOOST_TEST(r.name() == "my_model");
  check_same_model(m, r, false);
}

BOOST_AUTO_TEST_CASE(reads_fixed_format_with_spaces_in_names) {
  // Columns 2-3, 5-12, 15-22, 25-36, 40-47, 50-61.
  const std::string text =
      "NAME          FIXED\n"
      "ROWS\n"
      " N  COST\n"
      " L  LIM 1\n"
      " G  LIM 2\n"
      "COLUMNS\n"
      "    MARKER                 'MARKER'                 'INTORG'\n"
      "    X ONE     COST               1.0   LIM 1              1.0\n"
      "    X ONE     LIM 2              1.0\n"
      "    MARKER                 'MARKER'                 'INTEND'\n"
      "    Y TWO     COST               2.0   LIM 2             -1.0\n"
      "RHS\n"
      "    RHS       LIM 1              4.0   LIM 2             -1.0\n"
      "BOUNDS\n"
      " UP BND       X ONE              3.0\n"
      " MI BND       Y TWO\n"
      "ENDATA\n";
  model m = from_mps(text);
  BOOST_TEST(m.name() == "FIXED");
  BOOST_TEST_REQUIRE(m.num_variables() == 2);
  BOOST_TEST(m.var(0).name == "X ONE");
  BOOST_TEST((m.var(0).type == var_type::integer));
  BOOST_TEST(m.var(0).lower == 0.0);
  BOOST_TEST(m.var(0).upper == 3.0);
  BOOST_TEST(m.var(1).name == "Y TWO");
  BOOST_TEST(m.var(1).lower == -inf);
  BOOST_TEST(m.var(1).objective == 2.0);
  BOOST_TEST_REQUIRE(m.num_rows() == 2);
  BOOST_TEST(m.constraint(0).name == "LIM 1");
  BOOST_TEST(m.constraint(0).upper == 4.0);
  BOOST_TEST(m.constraint(1).lower == -1.0);
  BOOST_TEST(m.constraint(1).value.size() == 2u);
  // The free reader alone cannot read it, the fixed reader alone can.
  BOOST_CHECK_THROW(from_mps(text, mps_format::free), format_error);
  BOOST_CHECK_NO_THROW(from_mps(text, mps_format::fixed));
}

BOOST_AUTO_TEST_CASE(reads_what_other_writers_write) {
  const std::string text =
      "* a comment\n"
      "NAME variants\n"
      "OBJSENSE MAXIMIZE\n"
      "ROWS\n"
      " N  cost\n"
      " N  spare\n"
      " E  eq_up\n"
      " E  eq_down\n"
      " G  g\n"
      " L  l\n"
      "COLUMNS\n"
      " MARKER 'MARKER' 'INTORG'\n"
      " i cost 1 eq_up 1\n"
      " i spare 5\n"
      " MARKER 'MARKER' 'INTEND'\n"
      " a eq_down 1 g 1\n"
      " a l 1 cost -1\n"
      " b cost 1\n"
      " c cost 1\n"
      " d cost 1\n"
      "RHS\n"
      " rhs1 eq_up 2 eq_down 3\n"
      " rhs1 g 1 l 9\n"
      " rhs1 cost 7\n"
      " other g 100\n"
      "RANGES\n"
      " rng eq_up 4 eq_down -1\n"
      " rng g -2 l 3\n"
      "BOUNDS\n"
      " UP bnd b -4\n"
      " LO bnd c 1\n"
      " UP bnd c -4\n"
      " BV bnd d\n"
      " UP other a 1\n"
      "QMATRIX\n"
      " a b 3\n"
      " b a 3\n"
      " a a 2\n"
      "ENDATA\n";
  model m = from_mps(text);
  BOOST_TEST((m.sense() == objective_sense::maximize));
  BOOST_TEST(m.objective_offset() == -7.0);
  BOOST_TEST_REQUIRE(m.num_variables() == 5);
  BOOST_TEST(m.var(0).lower == 0.0);  // integer in markers, no bounds: [0, 1]
  BOOST_TEST(m.var(0).upper == 1.0);
  BOOST_TEST(m.var(1).upper == inf);   // the second BOUNDS set is ignored
  BOOST_TEST(m.var(2).lower == -inf);  // negative UP, lower never set
  BOOST_TEST(m.var(3).lower == 1.0);   // negative UP after an explicit LO keeps it
  BOOST_TEST((m.var(4).type == var_type::binary));
  BOOST_TEST_REQUIRE(m.num_rows() == 5);
  BOOST_TEST(m.constraint(0).name == "spare");  // a second N row is a free row
  BOOST_TEST(m.constraint(0).lower == -inf);
  BOOST_TEST(m.constraint(0).upper == inf);
  BOOST_TEST(m.constraint(1).lower == 2.0);  // E with R > 0: [rhs, rhs + R]
  BOOST_TEST(m.constraint(1).upper == 6.0);
  BOOST_TEST(m.constraint(2).lower == 2.0);  // E with R < 0: [rhs + R, rhs]
  BOOST_TEST(m.constraint(2).upper == 3.0);
  BOOST_TEST(m.constraint(3).lower == 1.0);  // G: [rhs, rhs + |R|]
  BOOST_TEST(m.constraint(3).upper == 3.0);
  BOOST_TEST(m.constraint(4).lower == 6.0);  // L: [rhs − |R|, rhs]
  BOOST_TEST(m.constraint(4).upper == 9.0);
  auto q = vernacopter::test::merged_quadratic(m);
  BOOST_TEST(q.size() == 2u);
  BOOST_TEST((q[{1, 1}] == 2.0));
  BOOST_TEST((q[{1, 2}] == 3.0));  // both triangles of QMATRIX make one entry
}

BOOST_AUTO_TEST_CASE(objname_chooses_the_objective) {
  const std::string text =
      "NAME\nOBJNAME\n second\nROWS\n N first\n N second\n L r\nCOLUMNS\n x first 1 second 2\n"
      " x r 1\nRHS\n rhs r 1\nENDATA\n";
  model m = from_mps(text);
  BOOST_TEST(m.var(0).objective == 2.0);
  BOOST_TEST(m.num_rows() == 2);
}

BOOST_AUTO_TEST_CASE(an_unclosed_integer_block_is_read_as_integer_and_said) {
  // Line 7 opens the block; COLUMNS ends at line 10 with y and z inside it.
  const std::string text =
      "NAME t\nROWS\n N obj\n L r\nCOLUMNS\n x obj 1 r 1\n M 'MARKER' 'INTORG'\n y obj 1 r 1\n"
      " z obj 1 r 1\nRHS\n rhs r 4\nBOUNDS\n UP b y 3\n UP b z 3\nENDATA\n";
  std::istringstream is(text);
  std::vector<file_warning> warnings;
  const model m = read_mps(is, mps_format::automatic, &warnings);
  BOOST_TEST((m.var(0).type == var_type::continuous));
  BOOST_TEST((m.var(1).type == var_type::integer));
  BOOST_TEST((m.var(2).type == var_type::integer));
  BOOST_TEST_REQUIRE(warnings.size() == 1u);
  BOOST_TEST(warnings[0].line == 7);
  BOOST_TEST(warnings[0].message ==
             "the 'MARKER' 'INTORG' here is never closed by 'INTEND' before line 10; 2 columns "
             "after it are read as integer");
  // Closed blocks say nothing; neither does a file read without a warnings list.
  warnings.clear();
  std::istringstream closed(
      "NAME t\nROWS\n N obj\nCOLUMNS\n M 'MARKER' 'INTORG'\n y obj 1\n N 'MARKER' 'INTEND'\n"
      "RHS\nENDATA\n");
  read_mps(closed, mps_format::automatic, &warnings);
  BOOST_TEST(warnings.empty());
  BOOST_TEST((from_mps(text).var(2).type == var_type::integer));
}

BOOST_AUTO_TEST_CASE(errors_name_the_line) {
  const std::string head = "NAME t\nROWS\n N obj\n L r\nCOLUMNS\n";
  std::string msg;
  BOOST_TEST(error_line(head + " x obj 1 q 1\nRHS\nENDATA\n", &msg) == 6);
  BOOST_TEST(msg == "unknown row 'q' in COLUMNS");
  BOOST_TEST(error_line(head + " x obj one\nENDATA\n", &msg) == 6);
  BOOST_TEST(msg == "expected a number, found 'one'");
  // The objective's constant saturating to infinity (found in the LP reader by fuzz_model):
  // the model was solved as "infeasible".
  BOOST_TEST(error_line(head + " x obj 1\nRHS\n rhs obj 1e3010\nENDATA\n", &msg) == 8);
  BOOST_TEST(msg.rfind("objective constant (RHS of the objective row) inf is out of range", 0) ==
             0);
  BOOST_TEST(error_line(head + " x obj 1\nBOUNDS\n XX BND x 1\nENDATA\n", &msg) == 8);
  BOOST_TEST(msg == "unsupported bound type 'XX'");
  BOOST_TEST(error_line(head + " x obj 1\nBOUNDS\n UP BND y 1\nENDATA\n", &msg) == 8);
  BOOST_TEST(msg == "unknown column 'y' in BOUNDS");
  BOOST_TEST(error_line(head + " x obj 1\n", &msg) == 7);
  BOOST_TEST(msg == "unexpected end of file: no ENDATA");
  BOOST_TEST(error_line("NAME t\nCOLUMNS\n", &msg) == 2);
  BOOST_TEST(error_line("NAME t\nROWS\n X r\nCOLUMNS\nENDATA\n", &msg) == 3);
  BOOST_TEST(error_line("NAME t\nROWS\n N obj\n L r\n G r\nCOLUMNS\nENDATA\n", &msg) == 5);
  BOOST_TEST(msg == "row 'r' defined twice");
  // Issue 14: a repeated (column, row) entry was summed silently; inf and 1e308 were read.
  BOOST_TEST(error_line(head + " x obj 1 r 2\n x r 3\nENDATA\n", &msg) == 7);
  BOOST_TEST(msg == "column 'x' has a second entry for row 'r'");
  BOOST_TEST(error_line(head + " x obj 1 r inf\nENDATA\n", &msg) == 6);
  BOOST_TEST(msg.rfind("column 'x', row 'r': coefficient inf is out of range", 0) == 0);
  BOOST_TEST(error_line(head + " x obj -1e308\nENDATA\n", &msg) == 6);
  BOOST_TEST(msg.rfind("column 'x', objective: coefficient -1e+308 is out of range", 0) == 0);
  BOOST_TEST(error_line(head + " x obj 1\n y obj 1\n x r 1\nENDATA\n", &msg) == 8);
  BOOST_TEST(error_line(head + " x obj 1\nSOS\nENDATA\n", &msg) == 7);
  BOOST_TEST(error_line(head + " x obj 1\nRHS\n rhs r\nENDATA\n") == 8);
  // The message carries the line too.
  try {
    from_mps(head + " x obj 1 q 1\nENDATA\n");
    BOOST_FAIL("no error");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()) == "line 6: unknown row 'q' in COLUMNS");
  }
}

BOOST_AUTO_TEST_CASE(rejects_what_mps_cannot_express) {
  model m;
  int x = m.add_continuous("x", 0, 1);
  m.add_row("bad", 2, 1, {{x, 1}});
  std::ostringstream os;
  BOOST_CHECK_THROW(write_mps(os, m), std::invalid_argument);
}

// ---- external readers ---------------------------------------------------------------------

namespace {

struct oracles {
  std::optional<vernacopter::test::fs::path> cbc = vernacopter::test::find_program("cbc");
  std::optional<vernacopter::test::fs::path> glpsol = vernacopter::test::find_program("glpsol");
};

/// Both solvers read the portable file of `m` and find `expected` (for the file's own sense:
/// negated when `m` is a maximisation); cbc also reads the standard file of a minimisation.
void expect_oracles(const model& m, double expected) {
  oracles o;
  if (!o.cbc || !o.glpsol) {
    BOOST_TEST_MESSAGE("cbc or glpsol not installed: skipping the external check of " << m.name());
    return;
  }
  vernacopter::test::scratch_dir dir;
  const double file_optimum = m.sense() == objective_sense::maximize ? -expected : expected;
  auto portable = vernacopter::test::write_model(m, dir, m.name() + ".mps", true);
  auto cbc = vernacopter::test::run_cbc(*o.cbc, portable);
  BOOST_TEST_CONTEXT("cbc log:\n" << cbc.log) {
    BOOST_TEST(cbc.status == "optimal");
    BOOST_TEST(vernacopter::test::same_objective(cbc.objective, file_optimum));
  }
  auto glp = vernacopter::test::run_glpsol(*o.glpsol, portable);
  BOOST_TEST_CONTEXT("glpsol log:\n" << glp.log) {
    BOOST_TEST(glp.status == "optimal");
    BOOST_TEST(vernacopter::test::same_objective(glp.objective, file_optimum));
  }
  if (m.sense() == objective_sense::minimize) {
    auto standard = vernacopter::test::write_model(m, dir, m.name() + "_std.mps", false);
    auto s = vernacopter::test::run_cbc(*o.cbc, standard);
    BOOST_TEST_CONTEXT("cbc log:\n" << s.log) {
      BOOST_TEST(s.status == "optimal");
      BOOST_TEST(vernacopter::test::same_objective(s.objective, expected));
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
  const double cap = 15, best = knapsack_by_enumeration(value, weight, cap);
  expect_oracles(knapsack(value, weight, cap), best);
}

BOOST_AUTO_TEST_CASE(cbc_and_glpsol_report_infeasible_and_unbounded) {
  oracles o;
  if (!o.cbc || !o.glpsol) {
    BOOST_TEST_MESSAGE("cbc or glpsol not installed: skipping");
    return;
  }
  vernacopter::test::scratch_dir dir;
  model inf_model("infeasible");
  int x = inf_model.add_integer("x", 0, 10, 1);
  inf_model.add_row("odd", 1, 1, {{x, 2}});  // 2x = 1 has no integer solution
  model unb("unbounded");
  int a = unb.add_continuous("a", -inf, inf, 1);
  int b = unb.add_continuous("b", 0, inf, 0);
  unb.add_row("r", -inf, 3, {{a, 1}, {b, 1}});
  for (auto* m : {&inf_model, &unb}) {
    auto f = vernacopter::test::write_model(*m, dir, m->name() + ".mps", true);
    auto c = vernacopter::test::run_cbc(*o.cbc, f);
    auto g = vernacopter::test::run_glpsol(*o.glpsol, f);
    BOOST_TEST_CONTEXT(c.log << "\n" << g.log) {
      BOOST_TEST(c.status == m->name());
      BOOST_TEST(g.status == m->name());
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_mps_test
