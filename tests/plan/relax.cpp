#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/relax.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/robustness.hpp>

#include <boost/test/unit_test.hpp>

#include "empty_room.hpp"

namespace plan_relax_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

namespace {

using vernacopter::test::empty_room::parse;
using vernacopter::test::empty_room::room;

/// The room with a wall across part of it, and (when `start_inside`) the start inside it.
vp::scenario walled(bool start_inside) {
  return vp::parse_scenario(std::string(R"({
    "name": "walled", "start": )") +
                            (start_inside ? "[3.0, 3.0, 1.0]" : "[0.5, 0.5, 1.0]") +
                            R"(, "horizon_s": 20.0, "dt": 0.5,
    "max_speed": 1.0, "max_acceleration": 4.0, "workspace": [0, 10, 0, 6, 0, 3],
    "objects": [
      {"name": "a", "role": "goal", "box": [4.5, 5.5, 0.0, 1.0, 0.5, 1.5]},
      {"name": "wall", "role": "obstacle", "box": [2.0, 4.0, 2.0, 4.0, 0.0, 3.0]}
    ]})");
}

/// Options whose time limits no test case here comes near (seconds in a release build), so that
/// what a test sees is the planner's answer, never a slow machine's: a sanitizer build on a
/// loaded CI machine once ran out of the 10 s default while proving a case infeasible.
vp::options patient() {
  vp::options o;
  o.time_limit = 600;
  o.diagnosis_time_limit = 600;
  return o;
}

/// The relaxation search with patient() time, given the planner's answer to f (or none).
vp::relaxation_report relaxed(const vp::scenario& s, const stl::formula& f,
                              const vp::result* r = nullptr) {
  return vp::relaxations(
      s, f, patient(),
      {.seconds = patient().time_limit, .known = r && r->diagnosis ? &*r->diagnosis : nullptr});
}

/// Whether the planner (its first verified plan, as the relaxations use it) plans f.
bool plannable(const vp::scenario& s, const stl::formula& f) {
  vp::options o = patient();
  o.first_plan_only = true;
  o.diagnose = false;
  return vp::solve(s, f, o).status == vp::status::satisfied;
}

/// Each offer's own plan, checked again by the robustness evaluator on the relaxed spec.
void require_verified(const vp::relaxation_report& rr) {
  for (const auto& x : rr.offers) {
    BOOST_TEST_CONTEXT(x.description) {
      BOOST_TEST((x.plan.status == vp::status::satisfied));
      BOOST_TEST(stl::robustness(x.formula, x.plan.states) >= 0.0);
    }
  }
}

const vp::relaxation* first_of(const vp::relaxation_report& rr, vp::relaxation_kind k) {
  for (const auto& x : rr.offers)
    if (x.kind == k) return &x;
  return nullptr;
}

/// The smallest end b of conjunct `i`'s window for which `text` (with "%" for b) is planned,
/// by trying every b from `from` on: the brute-force scan the bisection is checked against.
int smallest_end_by_scan(const std::string& text, int from) {
  for (int b = from; b <= room().steps(); ++b) {
    std::string t = text;
    t.replace(t.find('%'), 1, std::to_string(b));
    if (plannable(room(), parse(t))) return b;
  }
  return -1;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(relax)

BOOST_AUTO_TEST_CASE(a_later_deadline_is_the_smallest_one_a_scan_finds) {
  // a is 4 m away at 1 m/s (8 steps of 0.5 s): 4 steps cannot do.
  for (const std::string text : {"F[0,%] inside(a)", "F[0,%] inside(a) & F[0,40] inside(c)",
                                 "!inside(c) U[0,%] inside(a) & G[0,40] z >= 0.5"}) {
    BOOST_TEST_CONTEXT(text) {
      std::string given = text;
      given.replace(given.find('%'), 1, "4");
      const stl::formula f = parse(given);
      const vp::result r = vp::solve(room(), f, patient());
      BOOST_REQUIRE((r.status == vp::status::infeasible));
      const auto rr = relaxed(room(), f, &r);
      require_verified(rr);
      const auto* x = first_of(rr, vp::relaxation_kind::window_end);
      BOOST_REQUIRE(x != nullptr);
      const int scan = smallest_end_by_scan(text, 5);
      BOOST_REQUIRE(scan > 0);
      BOOST_TEST(std::abs(x->window - scan) <= 1, "offer " << x->window << ", scan " << scan);
      BOOST_TEST(x->change == (x->window - 4) * room().dt);
      // A deadline is a change, ranked before any dropped goal.
      BOOST_TEST((rr.offers.front().kind != vp::relaxation_kind::drop));
      BOOST_TEST(x->description.find("reach a by ") == 0u, x->description);
      BOOST_TEST(x->description.find("instead of 2.0 s") != std::string::npos, x->description);
    }
  }
}

BOOST_AUTO_TEST_CASE(without_a_diagnosis_it_diagnoses_itself) {
  const stl::formula f = parse("F[0,4] inside(a)");
  const auto rr = relaxed(room(), f);
  require_verified(rr);
  BOOST_REQUIRE(!rr.offers.empty());
  BOOST_TEST(rr.first_offer_seconds <= rr.seconds);
  // One conjunct: dropping it is no task.
  BOOST_TEST(!first_of(rr, vp::relaxation_kind::drop));
}

BOOST_AUTO_TEST_CASE(a_goal_inside_an_obstacle_drops_the_goal_never_the_avoidance) {
  const vp::scenario s = walled(false);
  const stl::formula f = stl::parse("F[0,40] inside(wall) & G[0,40] outside(wall)", s.scene());
  const vp::result r = vp::solve(s, f, patient());
  BOOST_REQUIRE((r.status == vp::status::infeasible));
  const auto rr = relaxed(s, f, &r);
  require_verified(rr);
  BOOST_REQUIRE(!rr.offers.empty());
  for (const auto& x : rr.offers) {
    BOOST_TEST(!x.safety, x.description);
    BOOST_TEST((x.conjuncts != std::vector<std::size_t>{1}), x.description);
  }
  BOOST_TEST((rr.offers.front().kind == vp::relaxation_kind::drop));
}

BOOST_AUTO_TEST_CASE(a_safety_rule_only_when_nothing_else_helps_and_said_plainly) {
  // The start is inside the wall: no later deadline helps, only flying without the avoidance.
  const vp::scenario s = walled(true);
  const stl::formula f = stl::parse("G[0,40] outside(wall) & F[0,20] inside(a)", s.scene());
  const vp::result r = vp::solve(s, f, patient());
  BOOST_REQUIRE((r.status == vp::status::infeasible));
  const auto rr = relaxed(s, f, &r);
  require_verified(rr);
  BOOST_REQUIRE(rr.offers.size() == 1u);
  BOOST_TEST(rr.offers[0].safety);
  BOOST_TEST(rr.offers[0].description.find("only by breaking a safety rule") == 0u,
             rr.offers[0].description);
}

BOOST_AUTO_TEST_CASE(contradictory_altitude_limits_are_loosened_by_the_gap) {
  // From step 4 on, z >= 2 and z <= 1.5 hold together once either moves by 0.5 m (and the
  // planner's margin, at most one resolution step); the start (z = 1) is before the window.
  const stl::formula f = parse("G[4,40] z >= 2 & G[4,40] z <= 1.5");
  const auto rr = relaxed(room(), f);
  BOOST_TEST_MESSAGE(rr.text);
  require_verified(rr);
  int limits = 0;
  for (const auto& x : rr.offers) {
    if (x.kind != vp::relaxation_kind::limit) continue;
    ++limits;
    BOOST_TEST(x.change >= 0.5);
    BOOST_TEST(x.change <= 0.5 + 2 * vp::limit_resolution);
    BOOST_TEST(x.unit == "m");
    BOOST_TEST(x.description.find("altitude") == 0u, x.description);
  }
  BOOST_TEST(limits == 2);  // either limit
  BOOST_REQUIRE(!rr.offers.empty());
  BOOST_TEST((rr.offers[0].kind == vp::relaxation_kind::limit));
}

BOOST_AUTO_TEST_CASE(a_band_is_loosened_on_the_face_that_needs_it) {
  // The band 0.5..1.5 m keeps the drone below z = 2.5: only its upper face needs to move.
  const stl::formula f = parse("G[0,40] (z >= 0.5 & z <= 1.5) & F[0,40] z >= 2.5");
  const auto rr = relaxed(room(), f);
  BOOST_TEST_MESSAGE(rr.text);
  require_verified(rr);
  const auto* x = first_of(rr, vp::relaxation_kind::limit);
  BOOST_REQUIRE(x != nullptr);
  BOOST_TEST(x->description.find("altitude at most 2.5") == 0u, x->description);
  BOOST_TEST(x->description.find("at least") == std::string::npos, x->description);
  BOOST_TEST(x->change >= 1.0);
  BOOST_TEST(x->change <= 1.0 + 2 * vp::limit_resolution);
}

BOOST_AUTO_TEST_CASE(a_stay_that_leaves_no_time_to_arrive_gets_a_later_deadline_and_less_stay) {
  // a is 8 to 9 steps away; F[0,4] G[0,36] fills the 40 steps: a later deadline alone has no
  // room (the window cannot end after step 4), a shorter stay alone still arrives too late.
  const stl::formula f = parse("F[0,4] G[0,36] inside(a)");
  const auto rr = relaxed(room(), f);
  BOOST_TEST_MESSAGE(rr.text);
  require_verified(rr);
  const auto* x = first_of(rr, vp::relaxation_kind::dwell);
  BOOST_REQUIRE(x != nullptr);
  BOOST_TEST(x->description.find("reach a by ") == 0u, x->description);
  BOOST_TEST(x->window < 36);
  BOOST_TEST(x->window >= 28);
}

BOOST_AUTO_TEST_CASE(a_stay_too_long_is_shortened_to_the_longest_that_works) {
  // In a from step 9 at the soonest, for 26 steps, then about 9 steps to c: 44 > 40; c first
  // makes a too late for its window (ending at 12, and at 14 at the latest).
  const std::string text = "F[0,12] G[0,%] inside(a) & F[0,40] inside(c)";
  std::string given = text;
  given.replace(given.find('%'), 1, "26");
  const stl::formula f = parse(given);
  const vp::result r = vp::solve(room(), f, patient());
  BOOST_REQUIRE((r.status == vp::status::infeasible));
  const auto rr = relaxed(room(), f, &r);
  require_verified(rr);
  BOOST_TEST_MESSAGE(rr.text);
  const auto* x = first_of(rr, vp::relaxation_kind::dwell);
  BOOST_REQUIRE(x != nullptr);
  BOOST_TEST(x->window < 26);
  // The next longer stay has no plan (the offer is the longest, to the planner's word).
  std::string longer = text;
  longer.replace(longer.find('%'), 1, std::to_string(x->window + 1));
  BOOST_TEST(!plannable(room(), parse(longer)));
  BOOST_TEST(x->description.find("stay in a ") == 0u, x->description);
}

BOOST_AUTO_TEST_CASE(offers_are_ranked_changes_first_then_least_change) {
  const stl::formula f = parse("F[0,4] inside(a) & F[0,40] inside(c)");
  const auto rr = relaxed(room(), f);
  BOOST_REQUIRE(rr.offers.size() >= 2u);
  for (std::size_t k = 1; k < rr.offers.size(); ++k) {
    const auto &p = rr.offers[k - 1], &q = rr.offers[k];
    BOOST_TEST(p.safety <= q.safety);
    const bool pd = p.kind == vp::relaxation_kind::drop, qd = q.kind == vp::relaxation_kind::drop;
    BOOST_TEST(pd <= qd);
    if (pd == qd && p.safety == q.safety) BOOST_TEST(p.change <= q.change);
  }
}

BOOST_AUTO_TEST_CASE(no_time_no_offer_and_not_complete) {
  const stl::formula f = parse("F[0,4] inside(a)");
  const vp::result r = vp::solve(room(), f, patient());
  const auto rr = vp::relaxations(room(), f, {},
                                  {.seconds = 0.0, .known = r.diagnosis ? &*r.diagnosis : nullptr});
  BOOST_TEST(rr.offers.empty());
  BOOST_TEST(!rr.complete);
}

BOOST_AUTO_TEST_CASE(staying_inside_a_bounds_object_is_a_safety_rule) {
  // `inside(hall)` prints as one box but is the conjunction of its faces: once read face by
  // face, which no face's text matched, and the rule was offered as a stay "kept from later".
  const vp::scenario s = vp::parse_scenario(R"({
    "name": "hall", "start": [0.5, 0.5, 1.0], "horizon_s": 20.0, "dt": 0.5,
    "max_speed": 1.0, "max_acceleration": 4.0, "workspace": [0, 10, 0, 6, 0, 3],
    "objects": [
      {"name": "a", "role": "goal", "box": [4.5, 5.5, 0.0, 1.0, 0.5, 1.5]},
      {"name": "hall", "role": "bounds", "box": [0, 10, 0, 6, 0, 3]},
      {"name": "wall", "role": "obstacle", "box": [2.0, 4.0, 2.0, 4.0, 0.0, 3.0]}
    ]})");
  BOOST_TEST(vp::detail::is_safety(stl::parse("G[0,40] inside(hall)", s.scene()), s));
  BOOST_TEST(vp::detail::is_safety(stl::parse("G[0,40] outside(wall)", s.scene()), s));
  BOOST_TEST(
      vp::detail::is_safety(stl::parse("G[0,40] (inside(hall) & outside(wall))", s.scene()), s));
  BOOST_TEST(!vp::detail::is_safety(stl::parse("G[0,40] inside(a)", s.scene()), s));
  BOOST_TEST(!vp::detail::is_safety(stl::parse("G[0,40] z <= 2", s.scene()), s));
}

BOOST_AUTO_TEST_CASE(one_deadline_of_an_eventually_and_its_until_moves_both) {
  // Each alone cannot be met (a is 8 steps away), so the diagnosis names one of them: moving
  // that one's deadline alone leaves the other's, and two conjuncts dropped is no task left.
  const std::string text = "F[0,%] inside(a) & !inside(b) U[0,%] inside(a)";
  std::string given = text;
  for (int k = 0; k < 2; ++k) given.replace(given.find('%'), 1, "4");
  const stl::formula f = parse(given);
  const vp::result r = vp::solve(room(), f, patient());
  BOOST_REQUIRE((r.status == vp::status::infeasible));
  const auto rr = relaxed(room(), f, &r);
  BOOST_TEST_MESSAGE(rr.text);
  require_verified(rr);
  BOOST_REQUIRE(!rr.offers.empty());
  const auto& x = rr.offers.front();
  BOOST_TEST((x.kind == vp::relaxation_kind::window_end));
  BOOST_TEST((x.conjuncts == std::vector<std::size_t>{0, 1}));
  BOOST_TEST(x.description.find("(conjuncts 1 and 2)") != std::string::npos, x.description);
  // The scan moves both ends alike.
  int scan = -1;
  for (int b = 5; b <= room().steps() && scan < 0; ++b) {
    std::string t = text;
    for (int k = 0; k < 2; ++k) t.replace(t.find('%'), 1, std::to_string(b));
    if (plannable(room(), parse(t))) scan = b;
  }
  BOOST_REQUIRE(scan > 0);
  BOOST_TEST(std::abs(x.window - scan) <= 1, "offer " << x.window << ", scan " << scan);
}

BOOST_AUTO_TEST_CASE(two_deadlines_that_conflict_move_together) {
  // b lies 4 m beyond a, on the way from a's side: the flight to b passes a. a by step 4 cannot
  // be met (8 steps away), and b by step 12 cannot either (16 steps): the diagnosis names a's
  // deadline, and no end of a's alone helps (b's stays too early), nor b's alone. Both later by
  // the same k steps: k = 4 at the least (b at 16), by a scan of k.
  const stl::formula f = parse("F[0,4] inside(a) & F[0,12] inside(b)");
  const vp::result r = vp::solve(room(), f, patient());
  BOOST_REQUIRE((r.status == vp::status::infeasible));
  const auto rr = relaxed(room(), f, &r);
  BOOST_TEST_MESSAGE(rr.text);
  require_verified(rr);
  const auto* x = first_of(rr, vp::relaxation_kind::joint_window);
  BOOST_REQUIRE(x != nullptr);
  BOOST_TEST((x->conjuncts == std::vector<std::size_t>{0, 1}));
  int scan = -1;
  for (int k = 1; k <= 20 && scan < 0; ++k)
    if (plannable(room(), parse("F[0," + std::to_string(4 + k) + "] inside(a) & F[0," +
                                std::to_string(12 + k) + "] inside(b)")))
      scan = k;
  BOOST_REQUIRE(scan > 0);
  BOOST_TEST(std::abs(x->change / room().dt - scan) <= 1,
             "offer " << x->change << " s, scan " << scan);
  BOOST_TEST(x->description.find("reach a by ") == 0u, x->description);
  BOOST_TEST(x->description.find(", and b by ") != std::string::npos, x->description);
  BOOST_TEST((rr.offers.front().kind != vp::relaxation_kind::drop));
}

BOOST_AUTO_TEST_CASE(an_undecided_task_gets_offers_said_to_be_for_an_undecided_one) {
  // The planner's `limit` (neither a plan nor a proof): the offers get half the limit after it,
  // and their text says that the task as given was not proven impossible.
  vp::options o;
  o.time_limit = 8;
  vp::result limit;
  limit.status = vp::status::limit;
  limit.stats.seconds = 8;
  BOOST_TEST(vp::relaxation_budget(o, limit) == 4.0);
  vp::result infeasible;
  infeasible.status = vp::status::infeasible;
  infeasible.stats.seconds = 3;
  BOOST_TEST(vp::relaxation_budget(o, infeasible) == 5.0);
  const stl::formula f = parse("F[0,4] inside(a)");
  const auto rr =
      vp::relaxations(room(), f, patient(), {.seconds = patient().time_limit, .undecided = true});
  require_verified(rr);
  BOOST_REQUIRE(!rr.offers.empty());
  BOOST_TEST(rr.undecided);
  BOOST_TEST(rr.text.find("The task as given was not decided within the time limit") == 0u,
             rr.text);
}

BOOST_AUTO_TEST_CASE(the_first_plan_search_leaves_the_offers_their_share_of_the_limit) {
  // Offers within the user's limit: the planner sharing with them gives up its search for a
  // first plan at 1 - undecided_share of the limit (options::first_plan_by), and an undecided
  // spec's offers get what is left of the limit, not a share on top of it.
  vp::options o;
  o.time_limit = 8;
  const vp::options shared = vp::sharing_with_relaxations(o);
  BOOST_TEST(shared.first_plan_by == 4.0);
  BOOST_TEST(shared.diagnosis_time_limit == 4.0);
  vp::result limit;
  limit.status = vp::status::limit;
  limit.stats.seconds = 4.25;
  BOOST_TEST(vp::relaxation_budget(shared, limit) == 3.75);
  // Not timed: with no time for a first plan, a feasible spec ends undecided, said so; a spec
  // proven infeasible without a solver (a too short deadline) stays infeasible; with the
  // patient limit's share it is planned as before.
  const stl::formula f = parse("F[0,30] inside(a)");
  vp::options none = patient();
  none.first_plan_by = 0;
  const vp::result r = vp::solve(room(), f, none);
  BOOST_TEST((r.status == vp::status::limit), r.message);
  BOOST_TEST(r.message.find("the rest is kept for the relaxations") != std::string::npos,
             r.message);
  BOOST_TEST((vp::solve(room(), parse("F[0,4] inside(a)"), none).status == vp::status::infeasible));
  BOOST_TEST((vp::solve(room(), f, vp::sharing_with_relaxations(patient())).status ==
              vp::status::satisfied));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_relax_test
