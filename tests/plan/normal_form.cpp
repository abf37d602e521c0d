// The spec's normal form: computed once, it holds what the planner's steps used to compute
// each for themselves (the NNF's conjuncts, the conjuncts as written), and of_nnf gives the
// same for a formula already in NNF without computing it again.
#include <vernacopter/plan/normal_form.hpp>
#include <vernacopter/plan/until_deadlines.hpp>
#include <vernacopter/stl/nnf.hpp>

#include <boost/test/unit_test.hpp>

#include "empty_room.hpp"

namespace plan_normal_form_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

using vernacopter::test::empty_room::parse;

BOOST_AUTO_TEST_SUITE(normal_form)

BOOST_AUTO_TEST_CASE(parts_are_the_nnf_conjuncts_and_conjuncts_the_written_ones) {
  // The second conjunct as written is one negation; in NNF it is one conjunction (to_nnf does
  // not flatten), so both lists have two entries, and they differ.
  const stl::formula spec = parse("F[0,10] inside(a) & !(F[0,20] inside(b) | G[0,5] z >= 2)");
  const vp::normal_form f(spec);
  BOOST_CHECK(f.spec == spec);
  BOOST_TEST(f.conjuncts.size() == 2u);
  BOOST_CHECK(f.conjuncts[1] == parse("!(F[0,20] inside(b) | G[0,5] z >= 2)"));
  BOOST_CHECK(f.nnf == stl::to_nnf(spec));
  BOOST_TEST(f.parts.size() == 2u);
  BOOST_CHECK(f.parts[0] == stl::to_nnf(parse("F[0,10] inside(a)")));
  BOOST_CHECK(f.parts[1] == stl::to_nnf(parse("G[0,20] !inside(b) & F[0,5] z < 2")));
  // Not a conjunction: one of each; the empty conjunction ("true"): none.
  const vp::normal_form one(parse("G[0,10] !inside(a)"));
  BOOST_TEST(one.conjuncts.size() == 1u);
  BOOST_TEST(one.parts.size() == 1u);
  BOOST_CHECK(one.parts[0] == stl::to_nnf(one.spec));
  const vp::normal_form none(stl::conjunction({}));
  BOOST_TEST(none.conjuncts.empty());
  BOOST_TEST(none.parts.empty());
}

BOOST_AUTO_TEST_CASE(of_nnf_is_the_normal_form_of_a_formula_already_in_nnf) {
  // What the planner hands its routes: its parts without those others imply, conjoined
  // (planner.hpp's solve_model); conjunction() flattens the nested conjunction.
  for (const char* text :
       {"F[0,10] inside(a) & !(F[0,20] inside(b) | G[0,5] z >= 2)",
        "(!inside(b) U[0,40] inside(a)) & F[0,40] inside(b) & F[0,30] inside(b)",
        "G[0,40] !inside(c) & (F[0,20] inside(a) | F[0,20] inside(b))", "F[0,4] inside(a)"}) {
    const vp::normal_form f(parse(text));
    const stl::formula lean = stl::conjunction(vp::detail::without_implied(f.parts));
    const vp::normal_form full(lean), quick = vp::normal_form::of_nnf(lean);
    BOOST_TEST_CONTEXT(text) {
      BOOST_CHECK(quick.spec == full.spec);
      BOOST_CHECK(quick.nnf == full.nnf);
      BOOST_TEST(quick.parts.size() == full.parts.size());
      for (std::size_t i = 0; i < full.parts.size() && i < quick.parts.size(); ++i)
        BOOST_CHECK(quick.parts[i] == full.parts[i]);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_normal_form_test
