// The {enum, name} tables of the library (text/names.hpp): each spells the names the hand-written
// switches and if-chains did (the lists below are those), in the order reports list them, and
// parses every one of its names back to its value.
#include <vernacopter/agent/backend.hpp>
#include <vernacopter/agent/run_record.hpp>
#include <vernacopter/agent/verdict.hpp>
#include <vernacopter/eval/report.hpp>
#include <vernacopter/exports/format.hpp>
#include <vernacopter/milp/result.hpp>
#include <vernacopter/mission/scenario.hpp>
#include <vernacopter/plan/relax.hpp>
#include <vernacopter/plan/result.hpp>

#include <boost/test/unit_test.hpp>

#include <set>
#include <string>
#include <vector>

namespace agent_names_test {

namespace agent = vernacopter::agent;
namespace plan = vernacopter::plan;
namespace mission = vernacopter::mission;
namespace milp = vernacopter::milp;
namespace text = vernacopter::text;

/// The table's names in order, after checking that value i is entry i (so the table covers
/// the enum's first N values) and that each name parses back to its value.
template <class E, std::size_t N>
std::vector<std::string> names(const text::name_table<E, N>& t) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < N; ++i) {
    BOOST_TEST(static_cast<std::size_t>(t[i].value) == i);
    BOOST_TEST((text::parse_name(t, t[i].name) == t[i].value));
    BOOST_TEST(text::name_of(t, t[i].value) == t[i].name);
    out.emplace_back(t[i].name);
  }
  BOOST_TEST(std::set<std::string>(out.begin(), out.end()).size() == N);  // no name twice
  return out;
}

using list = std::vector<std::string>;

BOOST_AUTO_TEST_SUITE(enum_name_tables)

BOOST_AUTO_TEST_CASE(agent_tables) {
  BOOST_TEST(names(agent::run_status_names) ==
                 (list{"satisfied", "infeasible", "invalid_spec", "limit", "rejected", "no_spec",
                       "transcript_exhausted", "error", "relaxed"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(agent::approach_names) == (list{"vernacopter", "conventional"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(agent::time_unit_names) == (list{"seconds", "steps"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(agent::role_names) == (list{"system", "user", "assistant"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(agent::origin_names) == (list{"prompt", "person", "loop", "model"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(agent::purpose_names) == (list{"planner", "syntax_checker", "semantic_checker"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(agent::verdict_names) == (list{"accepted", "rejected", "no_verdict"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(agent::checkers_names) == (list{"none", "syntax", "semantic", "both"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(agent::backend_kind_names) == (list{"offline", "openai", "replay"}),
             boost::test_tools::per_element());
  BOOST_TEST(agent::to_string(agent::run_status::transcript_exhausted) == "transcript_exhausted");
  BOOST_TEST((agent::parse_approach("conventional") == agent::approach::conventional));
  BOOST_TEST(!agent::parse_approach("Conventional"));
  BOOST_TEST(!agent::parse_time_unit("s"));
}

BOOST_AUTO_TEST_CASE(planner_and_solver_tables) {
  BOOST_TEST(names(plan::status_names) ==
                 (list{"satisfied", "infeasible", "limit", "invalid_spec", "unverified", "error"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(milp::status_names) ==
                 (list{"optimal", "feasible", "infeasible", "unbounded", "limit", "error"}),
             boost::test_tools::per_element());
  BOOST_TEST(names(plan::relaxation_kind_names) ==
                 (list{"window_end", "window_start", "dwell", "limit", "joint_window", "drop"}),
             boost::test_tools::per_element());
  BOOST_TEST(
      names(mission::role_names) == (list{"goal", "obstacle", "key", "door", "bounds", "region"}),
      boost::test_tools::per_element());
  BOOST_TEST(text::joined_names(mission::role_names) ==
             "goal, obstacle, key, door, bounds, region");
}

BOOST_AUTO_TEST_CASE(checkers_from_and_to_the_two_flags) {
  // Each pair of flags has its own name and asks exactly the checkers it names.
  for (bool syntax : {false, true})
    for (bool semantic : {false, true}) {
      const agent::checkers c = agent::checkers_of(syntax, semantic);
      BOOST_TEST(agent::asks_syntax(c) == syntax);
      BOOST_TEST(agent::asks_semantic(c) == semantic);
    }
  BOOST_TEST((agent::checkers_of(true, true) == agent::checkers::both));
  BOOST_TEST((agent::parse_checkers("semantic") == agent::checkers::semantic));
  BOOST_TEST(!agent::parse_checkers("all"));
  BOOST_TEST(vernacopter::text::unknown_name(agent::checkers_names, "--checkers", "all") ==
             "--checkers must be none, syntax, semantic or both, not 'all'");
}

BOOST_AUTO_TEST_CASE(export_formats) {
  namespace ex = vernacopter::exports;
  BOOST_TEST(names(ex::format_names) == (list{"crazyswarm", "setpoints", "qgc-plan"}),
             boost::test_tools::per_element());
  BOOST_TEST((ex::parse_format("qgc-plan") == ex::format::qgc_plan));
  BOOST_TEST(!ex::parse_format("qgc_plan"));  // the enum's spelling is not the name
}

BOOST_AUTO_TEST_CASE(report_order_follows_the_tables) {
  namespace ev = vernacopter::eval;
  BOOST_TEST(ev::detail::approach_rank("vernacopter") == 0);
  BOOST_TEST(ev::detail::approach_rank("conventional") == 1);
  BOOST_TEST(ev::detail::approach_rank("something else") == 2);  // unknown names last
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace agent_names_test
