#include <vernacopter/plan/lazy.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/robustness.hpp>

#include <boost/test/unit_test.hpp>
#include <random>

namespace plan_lazy_test {

namespace vp = vernacopter::plan;
namespace stl = vernacopter::stl;

namespace {

/// One post, x in [1, 2] and y in [-1, 1] (grown by the 0.1 m tolerance for outside()).
stl::scene post_scene() {
  stl::scene sc;
  sc.add("post", {1.0, 2.0, -1.0, 1.0, 0.0, 2.0});
  return sc;
}

/// 6 × n states at z = 1 with zero velocity through the given (x, y) points.
Eigen::MatrixXd through(std::initializer_list<std::pair<double, double>> xy) {
  Eigen::MatrixXd st = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(xy.size()));
  Eigen::Index k = 0;
  for (const auto& [x, y] : xy) {
    st(0, k) = x, st(1, k) = y, st(2, k) = 1.0;
    ++k;
  }
  return st;
}

/// Left of the post, left again, past its far y face, then beyond it: every sample is
/// outside, but the segment 1 → 2 crosses the post's corner region.
Eigen::MatrixXd corner_cut() {
  return through({{0, 0}, {0.5, 0}, {1.5, 1.5}, {3, 1.5}});
}

}  // namespace

BOOST_AUTO_TEST_SUITE(lazy)

BOOST_AUTO_TEST_CASE(split_finds_the_avoidance_conjunct) {
  const auto sc = post_scene();
  const auto s = vp::split_lazy(stl::parse("G[0,3] outside(post) & F[0,3] x >= 2.5", sc));
  BOOST_REQUIRE(s.lazy.size() == 1u);
  BOOST_TEST(s.rest.size() == 1u);
  BOOST_TEST(s.lazy[0].alternatives.size() == 6u);  // one per face of the box
  BOOST_TEST(s.lazy[0].enforced.size() == 4u);
  BOOST_TEST(s.lazy[0].committed.size() == 3u);
}

BOOST_AUTO_TEST_CASE(sample_check_passes_a_corner_cut_that_the_segment_check_catches) {
  const auto sc = post_scene();
  auto s = vp::split_lazy(stl::parse("G[0,3] outside(post)", sc));
  BOOST_TEST(vp::enforce_violations(s, corner_cut(), 0.0, false, 0) == 0);
  BOOST_TEST(vp::enforce_violations(s, corner_cut(), 0.0, true, 0) == 2);  // steps 1 and 2
  BOOST_TEST(!s.lazy[0].enforced[0]);
  BOOST_TEST(s.lazy[0].enforced[1]);
  BOOST_TEST(s.lazy[0].enforced[2]);
  BOOST_TEST(!s.lazy[0].enforced[3]);
}

BOOST_AUTO_TEST_CASE(commitments_fix_the_safe_segments_and_free_the_unsafe_one) {
  const auto sc = post_scene();
  const auto spec = stl::parse("G[0,3] outside(post)", sc);
  auto s = vp::split_lazy(spec);
  BOOST_TEST(vp::commit_segments(s, corner_cut(), 0.0, 0) == 1);
  const auto& l = s.lazy[0];
  BOOST_TEST(l.committed[0] >= 0);   // both ends left of the post
  BOOST_TEST(l.committed[1] == -1);  // the unsafe segment
  BOOST_TEST(l.committed[2] >= 0);   // both ends past the far y face
  BOOST_TEST(l.committed[0] != l.committed[2]);
  BOOST_TEST(l.held(0));
  BOOST_TEST(!l.held(1));
  BOOST_TEST(!l.held(2));
  BOOST_TEST(l.held(3));
  BOOST_TEST(l.enforced[1]);
  BOOST_TEST(l.enforced[2]);

  // The relaxed spec holds on the path itself, and binds the committed samples to their
  // side: moving a sample to another outside region breaks it, the spec itself does not mind.
  const auto relaxed = vp::relaxed_spec(s);
  BOOST_TEST(stl::robustness(relaxed, corner_cut()) >= 0.0);
  const auto moved = through({{3, 0}, {0.5, 0}, {1.5, 1.5}, {3, 1.5}});  // step 0 to the right
  BOOST_TEST(stl::robustness(spec, moved) > 0.0);
  BOOST_TEST(stl::robustness(relaxed, moved) < 0.0);
  // With no spread the free steps are ends of committed segments too.
  const auto free_moved = through({{0, 0}, {0.5, 0}, {1.5, -1.5}, {3, 1.5}});
  BOOST_TEST(stl::robustness(relaxed, free_moved) < 0.0);  // step 2 is an end of segment 2

  // Cleared, only the enforced steps 1 and 2 are left: step 0 may go anywhere.
  vp::clear_commitments(s);
  BOOST_TEST(s.lazy[0].committed == (std::vector<int>(3, -1)));
  BOOST_TEST(stl::robustness(vp::relaxed_spec(s), moved) >= 0.0);
  const auto inside = through({{0, 0}, {1.5, 0}, {1.5, 1.5}, {3, 1.5}});  // step 1 in the post
  BOOST_TEST(stl::robustness(vp::relaxed_spec(s), inside) < 0.0);
}

BOOST_AUTO_TEST_CASE(spread_frees_the_neighbours_and_a_safe_path_is_all_committed) {
  const auto sc = post_scene();
  auto s = vp::split_lazy(stl::parse("G[0,3] outside(post)", sc));
  BOOST_TEST(vp::commit_segments(s, corner_cut(), 0.0, 1) == 1);
  // Steps 0..3 are all within one step of the unsafe segment: nothing is committed.
  BOOST_TEST(s.lazy[0].committed == (std::vector<int>(3, -1)));
  BOOST_TEST(s.lazy[0].enforced == (std::vector<bool>(4, true)));

  auto t = vp::split_lazy(stl::parse("G[0,3] outside(post)", sc));
  const auto safe = through({{0, 0}, {0.5, 0}, {0.5, 1.5}, {3, 1.5}});
  BOOST_TEST(vp::commit_segments(t, safe, 0.0, 2) == 0);
  for (int c : t.lazy[0].committed) BOOST_TEST(c >= 0);
  for (int i = 0; i < 4; ++i) BOOST_TEST(t.lazy[0].held(i));
  BOOST_TEST(t.lazy[0].enforced == (std::vector<bool>(4, false)));
}

BOOST_AUTO_TEST_CASE(strengthened_untils_imply_the_spec_on_random_paths) {
  // ρ(G[0,b] φ ∧ F[a,b] ψ) ≤ ρ(φ U[a,b] ψ): the witness with the best ψ has φ on [0, b] ⊇ [0, j].
  auto sc = post_scene();
  sc.add("key", {-1.0, 0.0, 1.5, 2.5, 0.0, 2.0});
  const auto spec = stl::parse("(outside(post) U[2,6] inside(key)) & F[0,8] x >= 2.5", sc);
  const auto strong = vp::strengthen_untils(spec);
  BOOST_REQUIRE(strong.has_value());
  const auto split = vp::split_lazy(*strong);
  BOOST_REQUIRE(split.lazy.size() == 1u);  // G[0,6] outside(post) is lazy now
  BOOST_TEST(split.lazy[0].window.b == 6);
  BOOST_TEST(!vp::strengthen_untils(stl::parse("G[0,3] outside(post)", sc)).has_value());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-1.5, 3.5);
  int satisfied = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::MatrixXd st = Eigen::MatrixXd::Zero(6, 9);
    for (int k = 0; k < 9; ++k) st(0, k) = pos(rng), st(1, k) = pos(rng), st(2, k) = 1.0;
    const double weak = stl::robustness(spec, st), hard = stl::robustness(*strong, st);
    BOOST_TEST(hard <= weak);
    satisfied += hard >= 0;
  }
  BOOST_TEST(satisfied > 0);  // the property was not only checked on failing paths
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace plan_lazy_test
