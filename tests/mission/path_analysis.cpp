#include <vernacopter/mission/path_analysis.hpp>

#include <boost/test/unit_test.hpp>
#include <random>

namespace mission_path_analysis_test {

namespace vp = vernacopter::mission;
using vernacopter::stl::box;

namespace {

/// Waypoints at t = 0, 1, 2, ... along x only (y = z = 0).
vp::path along_x(std::initializer_list<double> xs) {
  vp::path p;
  double t = 0;
  for (double x : xs) p.push_back({t++, {x, 0, 0}});
  return p;
}

std::vector<vp::object> objects_of(std::initializer_list<std::pair<const char*, box>> list) {
  std::vector<vp::object> out;
  for (auto& [n, b] : list) out.push_back({n, vp::role::obstacle, b});
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(path_analysis)

BOOST_AUTO_TEST_CASE(spans_on_a_line) {
  auto p = along_x({0, 1, 2, 3, 4});
  // Entered half-way through segment 0, left half-way through segment 1.
  auto s = vp::inside_spans(p, box{0.5, 1.5, -1, 1, -1, 1});
  BOOST_REQUIRE(s.size() == 1u);
  BOOST_TEST(s[0].begin == 0.5);
  BOOST_TEST(s[0].end == 1.5);
  BOOST_TEST(s[0].first_sample == 1);
  BOOST_TEST(s[0].last_sample == 1);
  // Touching a face at a waypoint counts (closed box).
  s = vp::inside_spans(p, box{4, 5, 0, 0, 0, 0});
  BOOST_REQUIRE(s.size() == 1u);
  BOOST_TEST(s[0].begin == 4.0);
  BOOST_TEST(s[0].end == 4.0);
  BOOST_TEST(s[0].first_sample == 4);
  BOOST_TEST(s[0].last_sample == 4);
  BOOST_TEST(vp::inside_spans(p, box{0, 4, 0.01, 1, -1, 1}).empty());
  // The whole path.
  s = vp::inside_spans(p, box{-1, 5, -1, 1, -1, 1});
  BOOST_REQUIRE(s.size() == 1u);
  BOOST_TEST(s[0].begin == 0.0);
  BOOST_TEST(s[0].end == 4.0);
  BOOST_TEST(s[0].first_sample == 0);
  BOOST_TEST(s[0].last_sample == 4);
}

BOOST_AUTO_TEST_CASE(separate_visits_stay_separate_and_touching_ones_merge) {
  auto p = along_x({0, 1, 0, 1, 1});
  auto s = vp::inside_spans(p, box{0.5, 1.5, -1, 1, -1, 1});
  BOOST_REQUIRE(s.size() == 2u);
  BOOST_TEST(s[0].begin == 0.5);
  BOOST_TEST(s[0].end == 1.5);
  BOOST_TEST(s[1].begin == 2.5);
  BOOST_TEST(s[1].end == 4.0);
  BOOST_TEST(s[1].first_sample == 3);
  BOOST_TEST(s[1].last_sample == 4);
  auto a = vp::analyze_path(along_x({0, 1, 0, 1, 0, 1}),
                            objects_of({{"pad", {0.5, 1.5, -1, 1, -1, 1}}}));
  BOOST_TEST(a.objects[0].spans.size() == 3u);
  BOOST_TEST(a.text().substr(a.text().find('\n') + 1) ==
             "pad (obstacle): inside from 0.5 s to 1.5 s (step 1), inside from 2.5 s to 3.5 s "
             "(step 3), and inside from 4.5 s to 5 s (step 5)\n");
}

BOOST_AUTO_TEST_CASE(corner_cut_between_two_outside_samples) {
  // (0, 1) -> (1, 0) passes (0.5, 0.5), inside [0.4, 1] x [0.4, 1]; neither sample is.
  vp::path p{{0, {0, 1, 0}}, {1, {1, 0, 0}}};
  auto s = vp::inside_spans(p, box{0.4, 1, 0.4, 1, -1, 1});
  BOOST_REQUIRE(s.size() == 1u);
  BOOST_TEST(!s[0].has_samples());
  BOOST_TEST(s[0].begin == 0.4, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s[0].end == 0.6, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s[0].first_sample == 1);
  BOOST_TEST(s[0].last_sample == 0);
}

BOOST_AUTO_TEST_CASE(exact_spans_agree_with_dense_sampling) {
  // Independent truth: sample each segment 2000 times. Every dense point inside must lie in a
  // reported span, and every reported span longer than the sampling step must hold one.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 300; ++trial) {
    vp::path p;
    for (int k = 0; k < 5; ++k) p.push_back({0.7 * k, {u(rng), u(rng), u(rng)}});
    double c[3] = {u(rng) / 2, u(rng) / 2, u(rng) / 2};
    box b{c[0] - 0.6, c[0] + 0.6, c[1] - 0.5, c[1] + 0.4, c[2] - 0.7, c[2] + 0.3};
    auto spans = vp::inside_spans(p, b);
    for (std::size_t i = 1; i < spans.size(); ++i) BOOST_TEST(spans[i - 1].end < spans[i].begin);
    const int dense = 2000;
    std::vector<bool> hit(spans.size(), false);
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
      for (int j = 0; j <= dense; ++j) {
        double s = double(j) / dense;
        double t = p[k].t + s * (p[k + 1].t - p[k].t);
        std::array<double, 3> q;
        for (int i = 0; i < 3; ++i) q[i] = p[k].p[i] + s * (p[k + 1].p[i] - p[k].p[i]);
        if (!b.contains(q[0], q[1], q[2])) continue;
        bool in = false;
        for (std::size_t m = 0; m < spans.size(); ++m)
          if (spans[m].begin - 1e-9 <= t && t <= spans[m].end + 1e-9) in = hit[m] = true;
        BOOST_TEST(in, "trial " << trial << ": dense point at t = " << t << " not in a span");
      }
    for (std::size_t m = 0; m < spans.size(); ++m)
      if (spans[m].end - spans[m].begin > 2 * 0.7 / dense)
        BOOST_TEST(hit[m], "trial " << trial << ": span " << m << " not confirmed");
  }
}

BOOST_AUTO_TEST_CASE(text_one_line_per_object_in_scene_order) {
  vp::path p = along_x({0, 1, 0, 1, 1});
  p.push_back({5, {1, 1, 0}});
  p.push_back({6, {2, 0, 0}});  // segment 5 -> 6 crosses the "post" between samples
  auto a = vp::analyze_path(p, objects_of({{"room", {-1, 3, -1, 2, -1, 1}},
                                           {"pad", {0.5, 1.5, -0.5, 0.45, -1, 1}},
                                           {"far", {5, 6, 5, 6, 5, 6}},
                                           {"post", {1.4, 1.6, 0.4, 0.6, -1, 1}},
                                           {"start", {-0.1, 0.1, -0.1, 0.1, -0.1, 0.1}}}));
  BOOST_TEST(a.text() ==
             "Path: 7 waypoints from 0 s to 6 s, from (0, 0, 0) to (2, 0, 0).\n"
             "room (obstacle): inside the whole time\n"
             "pad (obstacle): inside from 0.5 s to 1.5 s (step 1) and inside from 2.5 s to 4.45 s "
             "(steps 3 to 4)\n"
             "far (obstacle): never inside\n"
             "post (obstacle): passes through between steps 5 and 6 (5.4 s to 5.6 s)\n"
             "start (obstacle): inside from 0 s to 0.1 s (step 0) and inside from 1.9 s "
             "to 2.1 s "
             "(step 2)\n");
  BOOST_TEST((a.objects[0].presence == vp::object_presence::kind::always));
  BOOST_TEST((a.objects[2].presence == vp::object_presence::kind::never));
  BOOST_TEST((a.objects[3].presence == vp::object_presence::kind::during));
}

BOOST_AUTO_TEST_CASE(single_waypoint_and_bad_paths) {
  vp::path one{{0, {0, 0, 0}}};
  auto a = vp::analyze_path(one, objects_of({{"here", {-1, 1, -1, 1, -1, 1}}}));
  BOOST_TEST(a.text() ==
             "Path: 1 waypoints from 0 s to 0 s, from (0, 0, 0) to (0, 0, 0).\n"
             "here (obstacle): inside the whole time\n");
  BOOST_CHECK_THROW(vp::analyze_path({}, objects_of({})), std::invalid_argument);
  vp::path backwards{{1, {0, 0, 0}}, {0.5, {1, 0, 0}}};
  BOOST_CHECK_THROW(vp::analyze_path(backwards, objects_of({})), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(path_from_states_uses_dt) {
  Eigen::MatrixXd st = Eigen::MatrixXd::Zero(6, 3);
  st(0, 1) = 1;
  st(2, 2) = 2;
  auto p = vp::path_from_states(st, 0.7);
  BOOST_REQUIRE(p.size() == 3u);
  BOOST_TEST(p[1].t == 0.7);
  BOOST_TEST(p[2].t == 1.4);
  BOOST_TEST(p[1].p[0] == 1.0);
  BOOST_TEST(p[2].p[2] == 2.0);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace mission_path_analysis_test
