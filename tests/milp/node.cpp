#include <vernacopter/milp/node.hpp>
#include <vernacopter/milp/solve.hpp>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "cbc_oracle.hpp"
#include "planning_model.hpp"

namespace milp_node_test {

using namespace vernacopter::milp;
using detail::node;
using detail::node_queue;

BOOST_AUTO_TEST_SUITE(milp_node)

// The search pops a node through one order (best bound or best estimate) and then raises its
// bound to the node's LP value, while the node still sits in the other order's heap. Before
// pop() handed out a copy, that changed key broke the bound heap's order: top() was not the
// smallest open bound, and the search's gap test closed with a better node still open (on
// plan3d_n50_o4_ev of benchmarks/milp/: "optimal 0.7917", with 0.7755 open; the wrong
// optimum was first put down to Gomory cuts from near-integer tableau rows). Here the bounds
// of popped nodes are raised as the search does, and every top() is checked against the
// smallest bound of the nodes still open, kept on the side.
BOOST_AUTO_TEST_CASE(top_is_the_smallest_open_bound_when_popped_nodes_change_their_bound) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    node_queue q;
    std::vector<std::shared_ptr<node>> open;  // what the queue should hold
    long seq = 0;
    auto push = [&](double bound) {
      auto n = std::make_shared<node>();
      n->bound = bound;
      n->estimate = bound + u(rng);  // a different order from the bound's
      n->seq = ++seq;
      q.push(n);
      open.push_back(n);
    };
    for (int k = 0; k < 40; ++k) push(u(rng));
    for (int step = 0; step < 400 && !q.empty(); ++step) {
      auto n = q.pop(step % 3 == 0);
      // The popped node is one of the open ones (by its sequence number, as pop may copy).
      auto it = std::find_if(open.begin(), open.end(),
                             [&](const std::shared_ptr<node>& o) { return o->seq == n->seq; });
      BOOST_REQUIRE(it != open.end());
      open.erase(it);
      // Its LP raises its bound (most of all past the others), and it has children.
      n->bound += 2.0 * u(rng);
      if (step < 300)
        for (int c = 0; c < 2; ++c) push(n->bound + u(rng));
      BOOST_REQUIRE_EQUAL(q.size(), open.size());
      if (open.empty()) break;
      double least = open.front()->bound;
      for (auto& o : open) least = std::min(least, o->bound);
      BOOST_REQUIRE_EQUAL(q.top()->bound, least);
    }
  }
}

// A popped node pushed back (a limit hit) is open again, once, in both orders.
BOOST_AUTO_TEST_CASE(a_node_pushed_back_is_open_again) {
  node_queue q;
  for (int k = 0; k < 3; ++k) {
    auto n = std::make_shared<node>();
    n->bound = k;
    n->estimate = -k;
    n->seq = k + 1;
    q.push(n);
  }
  auto n = q.pop(true);  // best estimate: bound 2
  BOOST_TEST(n->bound == 2.0);
  BOOST_TEST(q.size() == 2u);
  q.push(n);
  BOOST_TEST(q.size() == 3u);
  BOOST_TEST(q.pop(true)->bound == 2.0);
  BOOST_TEST(q.pop(false)->bound == 0.0);
  BOOST_TEST(q.pop(false)->bound == 1.0);
  BOOST_TEST(q.empty());
}

// The same fault at model size: on this 3-D planning model (20 steps, three obstacles, one
// goal: 626 columns, 380 binaries, 781 rows) the old queue stopped at "optimal 5.73911" (430
// nodes, with this branch's cuts); cbc proves 5.49954887.
BOOST_AUTO_TEST_CASE(the_search_keeps_the_optimum_of_a_3d_planning_model) {
  testing::planning_spec s = testing::scene_3d(20);
  s.obstacles.resize(3);
  s.goals.resize(1);
  const model m = testing::planning_model(s);
  const result r = solve(m);
  BOOST_REQUIRE(r.status == status::optimal);
  BOOST_CHECK_LE(m.check(r.x).max(), 1e-6);
  BOOST_TEST_MESSAGE(m.num_variables()
                     << " columns, " << m.num_integer() << " binaries, " << m.num_rows()
                     << " rows; ours: " << r.objective << ", " << r.nodes << " nodes");
  // Without cbc: its answer, cbc 2.10.8 (Debian) on this model written as portable CPLEX LP,
  // `cbc m.lp solve`: "Optimal solution found", "Objective value: 5.49954887" (230 nodes).
  double expected = 5.49954887;
  if (testing::have_cbc()) {
    const auto ref = testing::run_cbc(m, "node_plan3d");
    BOOST_REQUIRE_EQUAL(ref.status, "optimal");
    expected = ref.objective;
  }
  BOOST_CHECK_SMALL(r.objective - expected, 1e-6 * std::abs(expected));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace milp_node_test
