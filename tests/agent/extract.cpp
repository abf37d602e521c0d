// Extracting the specification from a chat reply: angle brackets (inline and block forms),
// fenced code blocks, the reasoning left over, and the no-spec error.
#include <boost/test/unit_test.hpp>

#include <string>
#include <vernacopter/agent/extract.hpp>

namespace agent_extract_test {

namespace agent = vernacopter::agent;
using source = agent::extracted_spec::source;

BOOST_AUTO_TEST_SUITE(extract_spec)

BOOST_AUTO_TEST_CASE(bracketed_spec_in_prose) {
  const std::string reply =
      "The drone must reach the goal.\nSpecification: "
      "<STL_formulas.inside_cuboid(objects[\"goal\"])"
      ".eventually(0, 35)>\nLet me know if this works.";
  const auto s = agent::extract_spec(reply);
  BOOST_TEST(s.spec == "STL_formulas.inside_cuboid(objects[\"goal\"]).eventually(0, 35)");
  BOOST_TEST(s.reasoning ==
             "The drone must reach the goal.\nSpecification:\nLet me know if this works.");
  BOOST_TEST(s.offset == reply.find("STL_formulas"));
  BOOST_TEST((s.from == source::angle_brackets));
}

BOOST_AUTO_TEST_CASE(the_last_bracket_pair_wins) {
  const auto s = agent::extract_spec("First try <F[0,3] inside(a)>, better: <F[0,5] inside(b)>.");
  BOOST_TEST(s.spec == "F[0,5] inside(b)");
  BOOST_TEST(s.reasoning == "First try <F[0,3] inside(a)>, better:\n.");
  // A stray '<' after the spec opens nothing.
  BOOST_TEST(agent::extract_spec("<F[0,5] inside(b)> (use a<b if needed)").spec ==
             "F[0,5] inside(b)");
}

BOOST_AUTO_TEST_CASE(comparisons_are_not_brackets) {
  BOOST_TEST(agent::extract_spec("<G[0,35] z >= 0.5 & F[0,35] x <= 1>").spec ==
             "G[0,35] z >= 0.5 & F[0,35] x <= 1");
  BOOST_TEST(agent::extract_spec("Spec: <G[0,35] z > 0.5 & x < 3>").spec ==
             "G[0,35] z > 0.5 & x < 3");
  BOOST_TEST(agent::extract_spec("<F[0,3] a -> G[0,3] b>").spec == "F[0,3] a -> G[0,3] b");
}

BOOST_AUTO_TEST_CASE(block_form) {
  const std::string reply =
      "Here it is:\n<\n  F[0,35] inside(goal) &\n  G[0,35] outside(wall)\n>\nDone.";
  const auto s = agent::extract_spec(reply);
  BOOST_TEST(s.spec == "\n  F[0,35] inside(goal) &\n  G[0,35] outside(wall)\n");
  BOOST_TEST(s.reasoning == "Here it is:\nDone.");
  BOOST_TEST(s.offset == reply.find('<') + 1);
}

BOOST_AUTO_TEST_CASE(multi_line_inline_spec) {
  // As in the corpus: the spec spans lines, the brackets hug it.
  const auto s = agent::extract_spec("<A.eventually(0, 30) &\nB.always(0, 100)>");
  BOOST_TEST(s.spec == "A.eventually(0, 30) &\nB.always(0, 100)");
  BOOST_TEST(s.reasoning.empty());
}

BOOST_AUTO_TEST_CASE(fenced_code_block) {
  const std::string reply =
      "I propose:\n```stl\nF[0,35] inside(goal)\n```\nand then, better:\n~~~\n  G[0,35] "
      "outside(wall)  \n~~~\nThanks.";
  const auto s = agent::extract_spec(reply);
  BOOST_TEST(s.spec == "G[0,35] outside(wall)");
  BOOST_TEST((s.from == source::code_fence));
  BOOST_TEST(s.offset == reply.find("G[0,35]"));
  BOOST_TEST(s.reasoning ==
             "I propose:\n```stl\nF[0,35] inside(goal)\n```\nand then, better:\nThanks.");
  // A closing fence must be at least as long as the opening one and carry no info string.
  BOOST_TEST(agent::extract_spec("````\nF[0,1] a\n```python\n````").spec == "F[0,1] a\n```python");
  // An unclosed fence runs to the end of the reply.
  BOOST_TEST(agent::extract_spec("text\n```\nF[0,1] a\n").spec == "F[0,1] a");
  // Brackets win over fences.
  BOOST_TEST(agent::extract_spec("```\nF[0,1] a\n```\nFinal: <F[0,2] b>").spec == "F[0,2] b");
}

BOOST_AUTO_TEST_CASE(no_spec_is_its_own_error) {
  for (const char* reply : {"", "Should the drone avoid the walls at all times?", "x < 5 and y > 3",
                            "< spaced >", "<<<", "``\nnot a fence\n``"}) {
    BOOST_TEST_CONTEXT(reply) {
      try {
        agent::extract_spec(reply);
        BOOST_ERROR("expected extract_error");
      } catch (const agent::extract_error& e) {
        BOOST_TEST(std::string(e.what()).find("no specification found") != std::string::npos);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(empty_brackets_give_an_empty_spec) {
  // Found, but empty: the parser then says so with a position.
  const auto s = agent::extract_spec("Spec: <>");
  BOOST_TEST(s.spec.empty());
  BOOST_TEST(s.reasoning == "Spec:");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace agent_extract_test
