#include <vernacopter/encode/segment.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/plan/visit_order.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/robustness.hpp>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "../encode/cbc.hpp"
#include "empty_room.hpp"

namespace plan_visit_order_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;
namespace enc = vernacopter::encode;

namespace {

// The hall of legs.cpp (a wall across it, a door 0.5 m thick at its north end, steps of
// 0.5 m), with the room as a bounds box: the door's box shrunk by 0.1 m then meets the wall
// grown by 0.1 m and the room shrunk by 0.1 m face to face, so with any margin > 0 the door
// is the only way east. `east` lies just past the wall at the start's y.
const vp::scenario& hall() {
  static const vp::scenario s = vp::parse_scenario(R"({
    "name": "hall_room", "start": [0.5, 0.5, 1.0], "horizon_s": 20.0, "dt": 0.5,
    "max_speed": 1.0, "max_acceleration": 4.0, "workspace": [0, 10, 0, 6, 0, 3],
    "objects": [
      {"name": "key",  "role": "key",      "box": [1.0, 2.0, 2.5, 3.5, 0.5, 1.5]},
      {"name": "b",    "role": "goal",     "box": [6.0, 7.0, 4.5, 5.5, 0.5, 1.5]},
      {"name": "east", "role": "goal",     "box": [5.0, 6.0, 0.5, 1.5, 0.5, 1.5]},
      {"name": "door", "role": "door",     "box": [4.0, 4.5, 3.5, 6.0, 0.0, 3.0]},
      {"name": "wall", "role": "obstacle", "box": [4.0, 4.5, 0.0, 3.5, 0.0, 3.0]},
      {"name": "room", "role": "bounds",   "box": [0.0, 10.0, 0.0, 6.0, 0.0, 3.0]}
    ]})");
  return s;
}

const std::string walls = " & G[0s,20s] outside(wall) & G[0s,20s] inside(room)";

stl::formula spec(const std::string& text) {
  return stl::parse(text + walls, hall().scene(), {.seconds = false, .dt = hall().dt});
}

// b before the key, and the door shut until the key: b lies behind the door.
const std::string forbidden =
    "(!inside(door) U[0s,20s] inside(key)) & F[0s,20s] inside(key) & F[0s,20s] inside(b) & "
    "(!inside(key) U[0s,20s] inside(b))";
// The key first: the order the door allows.
const std::string allowed =
    "(!inside(door) U[0s,20s] inside(key)) & F[0s,20s] inside(key) & F[0s,20s] inside(b) & "
    "(!inside(b) U[0s,20s] inside(key))";

/// The "at least X s of flight" of a proof's text.
double seconds_of(const std::string& text) {
  const auto at = text.find("at least ");
  BOOST_REQUIRE(at != std::string::npos);
  return std::strtod(text.c_str() + at + 9, nullptr);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(visit_order)

BOOST_AUTO_TEST_CASE(segment_reading_keeps_the_door_between_samples) {
  // x only: the door is x in (1, 2) (a box shrunk to 1.1..1.9 by inside()), the key at x >= 4.
  const stl::box door{1, 2, -10, 10, -10, 10}, key{4, 5, -10, 10, -10, 10};
  const stl::formula u = stl::until(!stl::inside(door), stl::inside(key), 0, 3);
  auto trace = [](std::initializer_list<double> xs) {
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(xs.size()));
    Eigen::Index k = 0;
    for (double x : xs) t(0, k++) = x;
    return t;
  };
  const stl::formula seg = enc::segment_reading(stl::to_nnf(u));
  // Over the door between samples 0 and 1, the key at 2: the samples pass (x = 0.5 is 0.6
  // from the door's face), the segment 0 → 1 does not (its best face keeps x <= 1.1 at
  // both ends: 1.1 - 2.5 = -1.4).
  const auto jump = trace({0.5, 2.5, 4.5, 4.5});
  BOOST_TEST(stl::robustness(u, jump) == 0.4, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(stl::robustness(seg, jump) == -1.4, boost::test_tools::tolerance(1e-12));
  // The key at the first sample: no segment before the witness.
  const auto at_once = trace({4.5, 2.5, 1.5, 0.5});
  BOOST_TEST(stl::robustness(seg, at_once) == stl::robustness(u, at_once));
  // The door passed after the key: allowed.
  const auto after = trace({3.5, 4.5, 2.5, 0.5});
  BOOST_TEST(stl::robustness(seg, after) >= 0.0);
  // G outside(box) reads the same way: a segment through the box fails.
  const stl::formula g = stl::always(stl::outside(door), 0, 3);
  BOOST_TEST(stl::robustness(g, jump) > 0.0);
  BOOST_TEST(stl::robustness(enc::segment_reading(stl::to_nnf(g)), jump) < 0.0);
}

BOOST_AUTO_TEST_CASE(the_encoding_keeps_the_door_on_the_segments) {
  // The `jump` path of the case above as a path of the double integrator (dt 1 s, the start
  // moving at 2 m/s), fixed in the planning MILP of `!inside(door) U[0,3] inside(key)`: a
  // point of the model exists without segment safety, none with it (the bundled solver and,
  // where installed, cbc on the same model).
  const vp::scenario s = vp::parse_scenario(R"({
    "name": "line", "start": [0.5, 0.0, 1.0], "start_velocity": [2.0, 0.0, 0.0],
    "horizon_s": 3.0, "dt": 1.0, "max_speed": 3.0, "max_acceleration": 10.0,
    "workspace": [0, 6, -1, 1, 0, 2],
    "objects": [
      {"name": "door", "role": "door", "box": [1, 2, -2, 2, -1, 3]},
      {"name": "key",  "role": "key",  "box": [4, 5, -2, 2, -1, 3]}
    ]})");
  const auto f = stl::parse("!inside(door) U[0,3] inside(key)", s.scene());
  Eigen::MatrixXd path = Eigen::MatrixXd::Zero(6, 4);
  path.row(0) << 0.5, 2.5, 4.5, 4.5;
  path.row(2).setConstant(1.0);
  path.row(3) << 2, 2, 0, 0;
  for (bool safe : {false, true}) {
    vp::options o;
    o.segment_safety = safe;
    const vp::problem p = vp::build_problem(s, f, o);
    BOOST_TEST(vp::detail::complete(p, path, {}).has_value() == !safe);
    namespace oracle = vernacopter::encode::testing;
    if (oracle::have_cbc()) {
      vp::problem q = p;
      for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 3; ++i) {
          auto& v =
              q.model.var(p.vars.state[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)]);
          v.lower = v.upper = path(i, k);
        }
      BOOST_TEST(oracle::run_cbc(q.model).infeasible == safe);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_order_the_door_forbids_is_diagnosed) {
  // Before the until's left side was segment-safe this planned, the door passed between two
  // samples. Now: no way east before the key, with the planner's margin; the culprits named
  // and checked by planning the rest without them.
  const auto f = spec(forbidden);
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 1.0;
  const auto proof = vp::visit_order_conflict(hall(), vp::conjuncts_of(f), o);
  BOOST_REQUIRE(proof.has_value());
  BOOST_TEST(proof->text.find("No way leads from the start to inside(b)") != std::string::npos);
  // The two untils are the culprits: without either the rest plans (checked by planning; a
  // first plan, which returns as soon as it is found: the budget is for a slow sanitizer
  // build on a busy machine, where 5 s ran out before either plan).
  const auto d = vp::detail::proof_diagnosis(hall(), vp::normal_form(f), *proof, o, 60.0);
  BOOST_TEST(d.culprits == (std::vector<std::size_t>{0, 3}), boost::test_tools::per_element());
  BOOST_TEST(d.conflict == (std::vector<std::size_t>{0, 3, 4, 5}),
             boost::test_tools::per_element());
  // The planner at a margin: no plan keeps it, the proof says why (before any solver).
  o.diagnose = false;
  o.time_limit = 5;
  vp::options om = o;
  om.margin = 0.05;
  om.margin_fallback = false;
  const auto r = vp::solve(hall(), f, om);
  BOOST_TEST_CONTEXT(vp::to_string(r.status) << ": " << r.message) {
    BOOST_TEST((r.status == vp::status::infeasible));
    BOOST_TEST(r.message.find("No way leads from the start to inside(b)") != std::string::npos);
  }
  // Without one (margin 0, only the MILP's cushion of 1e-4): the proof holds at the cushion,
  // but a path with a sample on the key's face meets the spec with robustness exactly 0 (see
  // below), so the planner retries at zero margin and says so. A plan found is such a path;
  // a slow build may run out of time before it (limit), and a plan found may miss 0 by the
  // solver's rounding (unverified, said as such: the clang sanitizer build's); never is the
  // spec called infeasible. (This asked "not satisfied" with 0.5 s, which held only where the
  // retry ran out of time: the sanitizer builds.)
  const auto z = vp::solve(hall(), f, o);
  BOOST_TEST_MESSAGE("the zero-margin retry: " << vp::to_string(z.status) << ", " << z.message);
  BOOST_TEST_CONTEXT(vp::to_string(z.status) << ": " << z.message) {
    BOOST_TEST((z.status == vp::status::satisfied || z.status == vp::status::limit ||
                z.status == vp::status::unverified));
    if (z.status == vp::status::unverified)
      BOOST_TEST(z.message.find("within the solver's tolerances") != std::string::npos);
    if (z.status == vp::status::satisfied || z.status == vp::status::unverified) {
      BOOST_TEST(z.message.find("satisfiable only with zero margin") != std::string::npos);
      // The proof holds at every margin > 0, so no plan does better than 0 (up to rounding).
      const double rho = stl::robustness(f, z.states);
      BOOST_TEST(rho >= (z.status == vp::status::satisfied ? 0.0 : -1e-6));
      BOOST_TEST(rho <= 1e-9);
    }
  }
  // With margin 0 a sample on the key's face is inside it and outside it (robustness 0
  // both): the order is not forced, and nothing is proven.
  vp::options o0 = o;
  o0.margin = o0.cushion = 0;
  o0.bound_margin = 0;
  BOOST_TEST(!vp::visit_order_conflict(hall(), vp::conjuncts_of(f), o0).has_value());
}

BOOST_AUTO_TEST_CASE(the_key_one_step_too_late_is_proved_per_sample) {
  // The treasure hunt (GPT-4o's spec): the key by step 30 of 0.35 m per axis. Rounding the NE
  // wall north takes ceil((7.5 + E) / 0.35) = 22 steps and east ceil((1.75 + 2E) / 0.35) = 7
  // (E = margin + 0.1, the box tolerance), after the still first step: 30 up to E = 0.2, 31
  // beyond. The per-sample bound proves margin 0.1 (0.1001 with the cushion) and 0.125
  // infeasible, which the grid's continuous bound alone proves only from a margin of 0.3.
  const vp::scenario s = vp::load_scenario(std::filesystem::path(VERNACOPTER_SHARE_DIR) /
                                           "scenarios" / "treasure_hunt.json");
  std::ifstream in(std::filesystem::path(VERNACOPTER_TEST_DATA_DIR) / "specs" /
                   "treasure_hunt_gpt4o.txt");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto f = stl::parse(text, s.scene());
  const auto parts = vp::conjuncts_of(f);
  auto proof_at = [&](double m) {
    vp::options o;
    o.margin = m;
    return vp::visit_order_conflict(s, parts, o);
  };
  for (double m : {0.1, 0.106, 0.125}) {
    const auto p = proof_at(m);
    BOOST_TEST_INFO("margin " << m);
    BOOST_REQUIRE(p.has_value());
    BOOST_TEST(p->text.find("no sample can meet the last by step 30") != std::string::npos);
  }
  // Sound: at 0.0985 a path exists, built by hand (corner to corner at 0.35 m per axis and
  // step), checked by the evaluator on the samples and the segments, and a point of the
  // planning MILP (the cushion included) with its positions fixed.
  const double m = 0.0985, e = m + 0.1 + 5e-4;
  Eigen::MatrixXd path = Eigen::MatrixXd::Zero(6, s.steps() + 1);
  std::array<double, 3> p{3.0, -4.0, 0.5};
  int k = 1;  // sample 1 = sample 0: the start's velocity is 0
  auto go = [&](double x, double y, double z) {
    const std::array<double, 3> to{x, y, z};
    for (bool moved = true; moved && k < s.steps();) {
      moved = false;
      for (std::size_t i = 0; i < 3; ++i) {
        const double d = std::clamp(to[i] - p[i], -0.35, 0.35);
        moved = moved || std::abs(d) > 1e-12;
        p[i] += d;
      }
      if (moved) ++k;
      for (int i = 0; i < 3; ++i) path(i, k) = p[static_cast<std::size_t>(i)];
    }
  };
  for (int i = 0; i < 3; ++i) path(i, 0) = path(i, 1) = p[static_cast<std::size_t>(i)];
  go(2 - e, 3.5 + e, 1.5);
  go(3.75 + e, 3.75 + e, 1.5);  // the key, at sample 30
  BOOST_TEST(k == 30);
  for (auto [x, y, z] : {std::array<double, 3>{2 - e, 3.5 + e, 1.5},
                         {0.5 + e, -1 - e, 1.0},
                         {-e, -1 - e, 1.0},
                         {-1.75 + e, 3.5 + e, 1.0},
                         {-2.25 - e, 3.5 + e, 0.5},
                         {-3 - e, -3.75 - e, 0.5}})
    go(x, y, z);
  for (int j = k + 1; j <= s.steps(); ++j) path.col(j) = path.col(k);
  for (int j = 0; j < s.steps(); ++j)
    path.block(3, j, 3, 1) = (path.block(0, j + 1, 3, 1) - path.block(0, j, 3, 1)) / s.dt;
  BOOST_TEST(stl::robustness(f, path) >= m + 1e-4);
  BOOST_TEST(stl::robustness(enc::segment_reading(stl::to_nnf(f)), path) >= m + 1e-4);
  vp::options o;
  o.margin = m;
  BOOST_TEST(vp::detail::complete(vp::build_problem(s, f, o), path, {}).has_value());
  BOOST_TEST(!proof_at(m).has_value());
  // The key's own model at 0.1 by cbc, where installed: infeasible too.
  namespace oracle = vernacopter::encode::testing;
  if (oracle::have_cbc()) {
    const auto g = stl::parse(
        "F[0,30] inside(door_key) & G[0,100] outside(NE_inside_wall) & "
        "G[0,100] outside(south_mid_inside_wall) & G[0,100] outside(north_mid_inside_wall) & "
        "G[0,100] outside(west_inside_wall) & G[0,100] outside(above_door_wall) & "
        "G[0,100] inside(room_bounds)",
        s.scene());
    vp::options o1;
    o1.margin = 0.1;
    BOOST_TEST(oracle::run_cbc(vp::build_problem(s, g, o1).model).infeasible);
  }
}

BOOST_AUTO_TEST_CASE(the_order_the_door_allows_plans_and_keeps_the_door_shut) {
  const auto f = spec(allowed);
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 10;
  BOOST_TEST(!vp::visit_order_conflict(hall(), vp::conjuncts_of(f), o).has_value());
  const auto r = vp::solve(hall(), f, o);
  BOOST_TEST_INFO(r.message);
  BOOST_REQUIRE(r.status == vp::status::satisfied);
  BOOST_TEST(r.segment_robustness >= 0.0);
  // Densified: 20 points per segment, none inside the shrunk door before the key is first
  // reached.
  const stl::formula door = stl::inside(stl::box{4.0, 4.5, 3.5, 6.0, 0.0, 3.0});
  const stl::formula key = stl::inside(stl::box{1.0, 2.0, 2.5, 3.5, 0.5, 1.5});
  Eigen::MatrixXd one(6, 1);
  bool unlocked = false;
  for (Eigen::Index k = 0; k + 1 < r.states.cols() && !unlocked; ++k)
    for (int i = 0; i <= 20 && !unlocked; ++i) {
      one = r.states.col(k) + (r.states.col(k + 1) - r.states.col(k)) * (i / 20.0);
      if (stl::robustness(key, one) >= 0) unlocked = i == 0;
      if (!unlocked) BOOST_TEST(stl::robustness(door, one) < 0.0);
    }
}

BOOST_AUTO_TEST_CASE(travel_time_bound_against_hand_computed_distances) {
  // From the start (0.5, 0.5) to `east` (x >= 5.1, y <= 1.4 shrunk): round the wall's grown
  // end at y = 3.6 between x = 3.9 and 4.6. Chebyshev: to (4.6, 3.6) 4.1 m (a diagonal to
  // (3.6, 3.6), then along x), down to (5.1, 1.4) 2.2 m: 6.3 m, 6.3 s at 1 m/s per axis
  // (the straight way would be 4.6 m). The bound must not pass 6.3 s (sound) and may fall
  // short of it by the grid's two cells (about 0.11 m each) at most.
  vp::options o;
  auto proof = [&](int steps) {
    const auto f = spec("F[0," + std::to_string(steps) + "] inside(east)");
    return vp::visit_order_conflict(hall(), vp::conjuncts_of(f), o);
  };
  const auto p11 = proof(11);  // 5.5 s
  BOOST_REQUIRE(p11.has_value());
  const double need = seconds_of(p11->text);
  BOOST_TEST(need <= 6.3 + 1e-3);
  BOOST_TEST(need >= 6.3 - 0.25);
  BOOST_TEST(!proof(13).has_value());  // 6.5 s: it must not claim more than the truth
  BOOST_TEST(!proof(40).has_value());
  // Two legs in the empty room: a (x >= 4.6: 4.1 m) then b (x >= 8.6: 4.0 m more): 8.1 s.
  namespace room = vernacopter::test::empty_room;
  const auto ab =
      room::parse("(!inside(b) U[0,14] inside(a)) & F[0,14] inside(b) & G[0,40] z >= 0.2");
  const auto pab = vp::visit_order_conflict(room::room(), vp::conjuncts_of(ab), o);
  BOOST_REQUIRE(pab.has_value());
  BOOST_TEST(pab->text.find("Visiting inside(a) then inside(b)") != std::string::npos);
  const double two = seconds_of(pab->text);
  BOOST_TEST(two <= 8.1 + 1e-3);
  BOOST_TEST(two >= 8.1 - 0.5);
  const auto ab17 =
      room::parse("(!inside(b) U[0,17] inside(a)) & F[0,17] inside(b) & G[0,40] z >= 0.2");
  BOOST_TEST(!vp::visit_order_conflict(room::room(), vp::conjuncts_of(ab17), o).has_value());
}

BOOST_AUTO_TEST_CASE(an_order_in_a_cycle) {
  namespace room = vernacopter::test::empty_room;
  const auto f = room::parse("(!inside(b) U[0,40] inside(a)) & (!inside(a) U[0,40] inside(b))");
  const auto p = vp::visit_order_conflict(room::room(), vp::conjuncts_of(f), vp::options{});
  BOOST_REQUIRE(p.has_value());
  BOOST_TEST(p->text.find("cycle") != std::string::npos);
  BOOST_TEST(p->conjuncts == (std::vector<std::size_t>{0, 1}), boost::test_tools::per_element());
}

// b from the key, by hand: inside() keeps 0.1 m (and the margin 1e-4) from each face, so the
// key's x <= 1.8999 and b's x >= 6.1001, and the straight line between (1.8999, 3.3999) and
// (6.1001, 4.6001) crosses x = 4..4.5 at y >= 3.9, in the doorway above the wall grown to
// y <= 3.6: the L∞ distance 4.2002 m is the shortest way, 4.2002 s at 1 m/s per axis.
const std::string key_then_b = "F[0s,10s] (inside(key) & F[0s,%s] inside(b))";

std::string nested(const std::string& inner) {
  std::string s = key_then_b;
  return s.replace(s.find("%s"), 2, inner);
}

BOOST_AUTO_TEST_CASE(a_nested_eventually_too_short_for_its_leg) {
  // 3 s for the 4.2 m from the key to b: a proof, its bound between the deadline and the true
  // 4.2002 s; 5 s: no proof, and the planner flies it (the evaluator's verdict).
  const auto f = spec(nested("3s"));
  const auto p = vp::visit_order_conflict(hall(), vp::conjuncts_of(f), vp::options{});
  BOOST_REQUIRE(p.has_value());
  BOOST_TEST_INFO(p->text);
  BOOST_TEST(p->text.find("Going from inside(key) to inside(b)") != std::string::npos);
  BOOST_TEST(seconds_of(p->text) > 3.0);
  BOOST_TEST(seconds_of(p->text) <= 4.2002);
  BOOST_TEST(p->conjuncts.front() == 0u);
  const auto g = spec(nested("5s"));
  BOOST_TEST(!vp::visit_order_conflict(hall(), vp::conjuncts_of(g), vp::options{}));
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 30;
  const auto r = vp::solve(hall(), g, o);
  BOOST_TEST_INFO(r.message);
  BOOST_REQUIRE(r.status == vp::status::satisfied);
  BOOST_TEST(stl::robustness(g, r.states) >= 0.0);
}

BOOST_AUTO_TEST_CASE(the_diagnosis_keeps_to_the_time_limit) {
  // The nested eventually above, infeasible at every margin: the solve returns within its 2 s
  // (the diagnosis gets what the proof left, not diagnosis_time_limit on top) and names the
  // culprit: without the nested eventually only the walls and the room are left.
  const auto f = spec(nested("3s"));
  vp::options o;
  o.first_plan_only = true;
  o.time_limit = 2;
  o.diagnosis_time_limit = 60;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = vp::solve(hall(), f, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_INFO(r.message);
  BOOST_REQUIRE(r.status == vp::status::infeasible);
  // 0.75 s idle, 3.5 s in CI's loaded sanitizer build: what is checked is that the
  // diagnosis's own 60 s do not come on top of the 2 s
  BOOST_TEST(wall < o.time_limit + 0.25 * o.diagnosis_time_limit);
  BOOST_TEST(r.stats.seconds <= wall);
  BOOST_REQUIRE(r.diagnosis.has_value());
  BOOST_TEST(r.diagnosis->culprits == (std::vector<std::size_t>{0}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(the_relaxations_share_the_diagnosis_budget) {
  // A planner that decides nothing and spends all it is given: the relaxations together get
  // the budget (5 s), not options::time_limit (10 s) each, and the diagnosis says it is
  // incomplete. The budget leaves room for the checks without a solver, which take about
  // 0.5 s under the sanitizers (0.05 s optimized) and count against it.
  const auto f = spec("F[0s,20s] inside(key) & F[0s,20s] inside(b) & G[0s,20s] z >= 0.5");
  vp::diagnosis_means means;
  means.seconds = 5.0;  // 2 s left CI's loaded sanitizer build room for only 4 calls
  int calls = 0;
  means.plan = [&calls](const stl::formula&, double share) {
    ++calls;
    BOOST_TEST(share > 0.0);
    BOOST_TEST(share <= 5.0);
    std::this_thread::sleep_for(std::chrono::duration<double>(share));
    return vp::relaxation_verdict::unknown;
  };
  const auto d = vp::diagnose(hall(), f, vp::options{}, means);
  BOOST_TEST(calls >= 5);             // every conjunct dropped in turn, then the deletion filter
  BOOST_TEST(d.seconds < 5.0 + 1.0);  // not 10 s a call
  BOOST_TEST(!d.complete);
  BOOST_TEST(d.culprits.empty());
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_visit_order_test
