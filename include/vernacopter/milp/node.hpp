#pragma once
/// \file
/// Solver machinery, internal: users call milp::solve (solve.hpp) on a model (model.hpp).
///
/// Branch-and-bound nodes (branch_and_bound.hpp's search state): the chain of bound changes a
/// node shares with its ancestors, the node itself, and the queue of open nodes.

#include <cmath>
#include <cstddef>
#include <memory>
#include <queue>
#include <vector>

#include "model.hpp"
#include "simplex.hpp"

namespace vernacopter::milp::detail {

/// One branching decision: column `col` gets bounds [lo, up]; `parent` holds the earlier ones.
struct bound_change {
  std::shared_ptr<const bound_change> parent;
  int col;
  double lo, up;
};
/// A node of the search tree: its LP bound, where it sits, and how to rebuild its bounds.
struct node {
  double bound = -inf;
  int depth = 0;
  long seq = 0;
  std::shared_ptr<const bound_change> changes;
  std::shared_ptr<const lp_basis> basis;
  int branch_col = -1;
  bool branch_up = false;
  double distance = 0.0;   ///< fractionality removed by the branching that made this node
  double estimate = -inf;  ///< bound plus the pseudo-cost price of rounding what is left
  bool taken = false;      ///< popped from one order of node_queue (lazy deletion)
};
/// Open nodes in two orders, best bound and best estimate; a node taken through one order
/// is skipped when it surfaces in the other.
class node_queue {
 public:
  void push(std::shared_ptr<node> n) {
    by_bound_.push(n);
    by_estimate_.push(n);
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  const std::shared_ptr<node>& top() const {
    purge(by_bound_);
    return by_bound_.top();
  }
  /// The node comes out as a copy: the caller changes its bound, and the original still sits
  /// in the other order's heap (skipped there), whose order a changed key would break.
  std::shared_ptr<node> pop(bool by_estimate) {
    auto n = by_estimate ? take(by_estimate_) : take(by_bound_);
    n->taken = true;
    --size_;
    auto copy = std::make_shared<node>(*n);
    copy->taken = false;
    return copy;
  }

 private:
  struct worse_bound {
    bool operator()(const std::shared_ptr<node>& a, const std::shared_ptr<node>& b) const {
      if (a->bound != b->bound) return a->bound > b->bound;
      return a->seq > b->seq;  // older first: deterministic
    }
  };
  struct worse_estimate {
    bool operator()(const std::shared_ptr<node>& a, const std::shared_ptr<node>& b) const {
      if (a->estimate != b->estimate) return a->estimate > b->estimate;
      return a->seq > b->seq;
    }
  };
  template <class Q>
  static void purge(Q& q) {
    while (!q.empty() && q.top()->taken) q.pop();
  }
  template <class Q>
  static std::shared_ptr<node> take(Q& q) {
    purge(q);
    auto n = q.top();
    q.pop();
    return n;
  }
  mutable std::priority_queue<std::shared_ptr<node>, std::vector<std::shared_ptr<node>>,
                              worse_bound>
      by_bound_;
  mutable std::priority_queue<std::shared_ptr<node>, std::vector<std::shared_ptr<node>>,
                              worse_estimate>
      by_estimate_;
  std::size_t size_ = 0;
};

}  // namespace vernacopter::milp::detail
