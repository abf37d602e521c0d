// Flights of real plans (sim/simulate.hpp): both paper scenes from the GPT-4o specs flown at the
// plan's timing are goal-reaching and collision-free with a tracking error below the 0.1 m box
// tolerance; feed-forward matters; a gust the margin cannot absorb is a broken promise, a small
// one is not; a conventional (waypoint) path flies too.
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/viz/flight_svg.hpp>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

namespace sim_simulate_test {

namespace fs = std::filesystem;
namespace vp = vernacopter::plan;
namespace sim = vernacopter::sim;
namespace stl = vernacopter::stl;

namespace {

struct planned {
  vp::scenario sc;
  stl::formula spec;
  vp::result plan;
};

/// The scene planned once from its GPT-4o spec, shared by the test cases.
const planned& scene(const std::string& name) {
  static std::map<std::string, planned> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  planned p;
  p.sc = vp::load_scenario(fs::path(VERNACOPTER_SHARE_DIR) / "scenarios" / (name + ".json"));
  std::ifstream in(fs::path(VERNACOPTER_TEST_DATA_DIR) / "specs" / (name + "_gpt4o.txt"));
  std::stringstream text;
  text << in.rdbuf();
  p.spec = stl::parse(text.str(), p.sc.scene());
  vp::options o;
  o.first_plan_only = true;  // then polished: a smooth plan, quickly
  o.time_limit = 60;
  p.plan = vp::solve(p.sc, p.spec, o);
  BOOST_TEST_REQUIRE((p.plan.status == vp::status::satisfied));
  return cache.emplace(name, std::move(p)).first->second;
}

void report(const std::string& what, const sim::flight& f) {
  BOOST_TEST_MESSAGE(what << ": max " << f.error.max << " m, RMS " << f.error.rms
                          << " m, flown robustness " << f.flown_robustness << ", "
                          << f.broken.size() << " broken promises");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(simulate)

BOOST_AUTO_TEST_CASE(paper_scenes_fly_as_planned) {
  for (const char* name : {"reach_avoid", "treasure_hunt"}) {
    const planned& p = scene(name);
    // The plan grazes its boxes (margin 0): judged with the spec's box tolerance as slack, the
    // allowance the report names (margin_calibration.cpp flies plans with the margin).
    sim::options o;
    o.robustness_slack = 0.1;
    const sim::flight f = sim::simulate(p.sc, p.plan, p.spec, o);
    report(name, f);
    BOOST_TEST(f.flown_tasks.goal_reaching);
    BOOST_TEST(f.flown_tasks.collision_free);
    BOOST_TEST(f.error.max < 0.1);
    BOOST_TEST(f.kept_promises());
    BOOST_TEST(f.within_allowance());
    BOOST_TEST(f.satisfies_spec() == (f.flown_robustness >= 0));
    BOOST_TEST((f.text().find(f.satisfies_spec()
                                  ? "the flight satisfies the specification"
                                  : "the flight violates the specification") != std::string::npos));
    for (const auto& b : f.broken) BOOST_TEST_MESSAGE("  " << b.what);
    // The robustness is that of the plan less at most the tracking error (ρ is 1-Lipschitz in
    // the positions of box predicates).
    BOOST_TEST(f.flown_robustness >= f.planned_robustness - f.error.max - 1e-9);
    BOOST_TEST(f.planned_robustness == p.plan.robustness, boost::test_tools::tolerance(1e-12));
    // The flight's length: the plan, then the hover.
    BOOST_TEST(f.sim_seconds == p.sc.steps() * p.sc.dt + 2.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(f.samples.size() == static_cast<std::size_t>(std::lround(f.sim_seconds * 240)) + 1);
    // It ends hovering at the last sample.
    const auto last = p.plan.states.col(p.plan.states.cols() - 1).head<3>();
    BOOST_TEST((f.samples.back().p - last).norm() < 0.05);
  }
}

BOOST_AUTO_TEST_CASE(feed_forward_and_playback_speed) {
  const planned& p = scene("treasure_hunt");
  sim::options o;
  const sim::flight with = sim::simulate(p.sc, p.plan, p.spec, o);
  o.feed_forward = false;
  const sim::flight without = sim::simulate(p.sc, p.plan, p.spec, o);
  o.time_scale = 5.6;  // the original: one target per control step, position targets only
  o.smoothing = 0;
  const sim::flight original = sim::simulate(p.sc, p.plan, p.spec, o);
  report("feed-forward", with);
  report("no feed-forward", without);
  report("5.6x playback, no feed-forward", original);
  BOOST_TEST(with.error.rms < without.error.rms);
  BOOST_TEST(with.error.max < without.error.max);
  BOOST_TEST(without.error.max < original.error.max);
  BOOST_TEST(original.sim_seconds == 70 / 5.6 + 2, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(gust_beyond_the_margin_is_a_broken_promise) {
  // The plan's closest approach to an obstacle, and a gust there blowing towards it.
  const planned& p = scene("reach_avoid");
  const vp::path plan = p.plan.path();
  double best = 1e9, when = 0;
  Eigen::Vector3d towards = Eigen::Vector3d::Zero();
  std::string which;
  for (const auto* o : p.sc.with_role(vp::role::obstacle))
    for (const auto& w : plan) {
      const Eigen::Vector3d q(w.p[0], w.p[1], w.p[2]);
      Eigen::Vector3d c;  // the closest point of the box
      for (int i = 0; i < 3; ++i) c[i] = std::clamp(q[i], o->box.min(i), o->box.max(i));
      if ((q - c).norm() < best)
        best = (q - c).norm(), when = w.t, towards = c - q, which = o->name;
    }
  BOOST_TEST_MESSAGE("closest approach " << best << " m to " << which << " at " << when << " s");
  BOOST_TEST_REQUIRE(best < 0.3);
  towards.normalize();
  sim::options o;
  o.robustness_slack = 0.1;  // the spec's box tolerance: the plan's margin is 0
  // 30 m/s against ~5.6 mN per m/s of drag and 0.4 N/m of position gain: ~0.3 m off the path
  // (15 m/s moves the drone only ~0.12 m: the Crazyflie's drag is small), for the DSL loop
  // alone; the default disturbance observer holds the drone closer (below).
  o.observer_seconds = 0;
  o.disturb.gusts.push_back({when - 1.5, 3.0, towards * 30.0});
  const sim::flight f = sim::simulate(p.sc, p.plan, p.spec, o);
  report("gust 30 m/s", f);
  o.observer_seconds = sim::options{}.observer_seconds;
  const sim::flight held = sim::simulate(p.sc, p.plan, p.spec, o);
  report("gust 30 m/s, the observer on", held);
  BOOST_TEST(held.error.max < f.error.max);
  o.observer_seconds = 0;
  BOOST_TEST(!f.flown_tasks.collision_free);
  BOOST_TEST_REQUIRE(!f.kept_promises());
  bool named = false;
  for (const auto& b : f.broken) {
    BOOST_TEST_MESSAGE("  " << b.what << " | t " << b.t);
    if (b.what.find("obstacle '" + which + "' is entered") != std::string::npos) {
      named = true;
      BOOST_TEST(std::abs(b.t - when) < 2.0);  // when: during the gust
      const auto& box = p.sc.box(which);       // where: at the obstacle's face
      BOOST_TEST(box.contains(b.where[0], b.where[1], b.where[2]));
    }
  }
  BOOST_TEST(named);
  BOOST_TEST(f.text().find("broken promises:") != std::string::npos);
  // A breeze of 2 m/s at the same place is absorbed by the margin.
  o.disturb.gusts = {{when - 1.5, 3.0, towards * 2.0}};
  const sim::flight calm = sim::simulate(p.sc, p.plan, p.spec, o);
  report("gust 2 m/s", calm);
  BOOST_TEST(calm.kept_promises());
  BOOST_TEST(calm.flown_tasks.collision_free);
}

BOOST_AUTO_TEST_CASE(the_observer_is_on_by_default_and_holds_the_plan_closer_in_gusts) {
  // The strong level of the gust suite (benchmarks/run_gusts.py) on the reach-avoid plan,
  // three seeds: the default flight (the observer at 0.1 s) strays less than the DSL loop
  // alone, flight by flight (the calibration manoeuvre: 0.101 against 0.224 m).
  BOOST_TEST(sim::options{}.observer_seconds == 0.1);
  const planned& p = scene("reach_avoid");
  sim::options o;
  o.disturb.random_gust_rate = 0.5;
  o.disturb.random_gust_speed = 8;
  o.disturb.position_noise = o.disturb.velocity_noise = 0.01;
  for (std::uint64_t seed : {1, 2, 3}) {
    o.disturb.seed = seed;
    o.observer_seconds = sim::options{}.observer_seconds;
    const sim::flight with = sim::simulate(p.sc, p.plan, p.spec, o);
    o.observer_seconds = 0;
    const sim::flight without = sim::simulate(p.sc, p.plan, p.spec, o);
    BOOST_TEST_MESSAGE("seed " << seed << ": max tracking error " << with.error.max
                               << " m with the observer, " << without.error.max << " m without");
    BOOST_TEST(with.error.max < without.error.max);
    BOOST_TEST(with.gusts.size() == without.gusts.size());  // the same air
  }
}

BOOST_AUTO_TEST_CASE(noise_and_wind_are_seeded) {
  const planned& p = scene("reach_avoid");
  sim::options o;
  o.disturb.wind = {0.5, -0.3, 0};
  o.disturb.position_noise = 0.002;
  o.disturb.velocity_noise = 0.005;
  o.disturb.random_gust_rate = 0.05;
  const sim::flight a = sim::simulate(p.sc, p.plan, p.spec, o);
  const sim::flight b = sim::simulate(p.sc, p.plan, p.spec, o);
  BOOST_TEST(a.error.max == b.error.max);
  BOOST_TEST((a.samples.back().p - b.samples.back().p).norm() == 0.0);
  o.disturb.seed = 2;
  const sim::flight c = sim::simulate(p.sc, p.plan, p.spec, o);
  BOOST_TEST((a.samples.back().p - c.samples.back().p).norm() > 0.0);
  report("wind and noise", a);
  BOOST_TEST(a.error.max < 0.1);
}

BOOST_AUTO_TEST_CASE(waypoint_paths_and_bad_options) {
  const planned& p = scene("reach_avoid");
  // A conventional plan: a few waypoints straight through an obstacle, flown as given — the
  // plan itself collides, so the flight breaks no promise by colliding too.
  const vp::path through{
      {0, {p.sc.start[0], p.sc.start[1], p.sc.start[2]}}, {10, {0, 0, 1}}, {20, {4.5, 4.5, 4.5}}};
  const sim::flight f = sim::simulate(p.sc, through, nullptr);
  BOOST_TEST(std::isnan(f.flown_robustness));
  BOOST_TEST(f.planned_tasks.collision_free == f.flown_tasks.collision_free);
  for (const auto& b : f.broken) BOOST_TEST(b.what.find("obstacle") == std::string::npos);
  sim::options bad;
  bad.control_hz = 100;  // 240 is not a multiple
  BOOST_CHECK_THROW(sim::simulate(p.sc, p.plan, p.spec, bad), std::invalid_argument);
}

// Issue 25: `simulate --wind 1e300,0,0` flew to positions of 1e301 m and beyond (NaN), reported
// the flight collision-free, and its error chart looped for ever on the infinite error. (A wind
// of 1e10 m/s blows the drone 1.7e8 m away without diverging, and is judged as any flight.)
BOOST_AUTO_TEST_CASE(a_diverging_flight_stops_and_is_neither_collision_free_nor_goal_reaching) {
  const planned& p = scene("reach_avoid");
  for (const double wind : {1e300, 1e200}) {
    BOOST_TEST_CONTEXT("wind " << wind) {
      sim::options o;
      o.disturb.wind = {wind, 0, 0};
      const sim::flight f = sim::simulate(p.sc, p.plan, p.spec, o);
      BOOST_TEST(!std::isnan(f.diverged_at));
      BOOST_TEST(f.diverged_at < 26.5);  // stopped before the end of the plan and the hover
      BOOST_TEST(!f.flown_tasks.collision_free);
      BOOST_TEST(!f.flown_tasks.goal_reaching);
      BOOST_TEST(!f.kept_promises());
      BOOST_TEST(std::isfinite(f.error.max));
      BOOST_TEST(std::isfinite(f.error.rms));
      BOOST_TEST(f.error.max <= sim::max_tracking_error);
      bool said = false;
      for (const auto& b : f.broken) said |= b.what.starts_with("the flight diverged at ");
      BOOST_TEST(said);
      for (const auto& smp : f.samples) BOOST_TEST_REQUIRE(smp.p.allFinite());
      const auto t0 = std::chrono::steady_clock::now();
      const std::string doc = vernacopter::viz::render_flight_svg(p.sc, f);
      BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5);
      BOOST_TEST(doc.size() < 2'000'000u);
      BOOST_TEST(doc.find("</svg>\n", doc.size() - 8) != std::string::npos);
    }
  }
  // A moderate wind does not diverge.
  sim::options o;
  o.disturb.wind = {0.5, 0, 0};
  BOOST_TEST(std::isnan(sim::simulate(p.sc, p.plan, p.spec, o).diverged_at));
}

// Issue 25: --time-scale 0.0003 took 3.7 GB, --physics-hz 1e5 --hover 3600 died in bad_alloc
// and a million random gusts a second ran for minutes. Each is refused, naming its bound.
BOOST_AUTO_TEST_CASE(flights_beyond_the_bounds_are_refused_naming_them) {
  const planned& p = scene("reach_avoid");  // 24.5 s of plan
  auto refused = [&](const sim::options& o, const std::string& words) {
    try {
      sim::simulate(p.sc, p.plan, p.spec, o);
    } catch (const std::invalid_argument& e) {
      BOOST_TEST_INFO(e.what());
      BOOST_TEST(std::string(e.what()).find(words) != std::string::npos);
      return;
    }
    BOOST_FAIL("not refused: " + words);
  };
  sim::options slow;
  slow.time_scale = 0.0003;  // 81,667 s of flight at 240 Hz: 19.6 million steps
  refused(slow, "the flight needs 1.96e+07 physics steps");
  refused(slow, "more than the limit of 2000000");
  sim::options fine;
  fine.physics_hz = 1e5;
  fine.control_hz = 1e5;
  fine.hover_seconds = 3600;
  refused(fine, "x 1e+05 Hz), more than the limit of 2000000");
  sim::options gusty;
  gusty.disturb.random_gust_rate = 1e6;
  refused(gusty, "2.65e+07 gusts in a flight of 26.5 s");
  refused(gusty, "more than the limit of 10000");
  BOOST_CHECK_THROW(sim::check_flight_size(24.5, slow), std::invalid_argument);
  // Up to the bound, the count is what the flight takes.
  sim::options edge;
  edge.hover_seconds = 2;
  BOOST_TEST(sim::check_flight_size(24.5, edge) == 6360.0);  // (24.5 + 2) s x 240 Hz
}

// Issue 25: every gust was scanned at every physics step. The incremental lookup gives the
// brute-force sum for increasing times, and for a time that goes back.
BOOST_AUTO_TEST_CASE(gust_lookup_matches_the_sum_over_all_gusts) {
  sim::disturbances d;
  d.wind = {0.1, 0, 0};
  d.random_gust_rate = 2;
  d.random_gust_duration = 1.5;
  d.gusts.push_back({50, 30, {0, 0, 1}});  // long, and given after earlier random ones
  d.gusts.push_back({0.5, 0.25, {1, 0, 0}});
  sim::disturbance_source src(d, 100);
  BOOST_TEST(src.gusts().size() > 150u);
  auto brute = [&](double t) {
    Eigen::Vector3d w = d.wind;
    for (const auto& g : src.gusts()) {
      const double tau = t - g.start;
      if (tau > 0 && tau < g.duration)
        w += g.velocity * (0.5 * (1 - std::cos(2 * std::numbers::pi * tau / g.duration)));
    }
    return w;
  };
  double worst = 0;
  for (int i = 0; i <= 24000; ++i) {
    const double t = i / 240.0;
    worst = std::max(worst, (src.wind(t) - brute(t)).norm());
  }
  for (const double t : {60.0, 0.6, 99.0, 10.0})
    worst = std::max(worst, (src.wind(t) - brute(t)).norm());
  BOOST_TEST(worst < 1e-12);
  BOOST_TEST(src.wind(60).z() > 0.5);  // the long gust, half-way
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace sim_simulate_test
