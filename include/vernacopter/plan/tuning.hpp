#pragma once
/// \file
/// The planner's tuning: the numbers its first-plan routes (planner.hpp's first_plan_routes)
/// were tuned with on the paper's scenes and benchmarks/specs, in one place. None changes what
/// a plan means (every plan is verified, every route's spec is stronger than the spec); they
/// only decide how soon one is found. Reached as plan::options::tuning.
///
///     plan::options o;
///     o.tuning.grid_cells = 4e4;  // a coarser reach grid: faster deadlines, looser ones

namespace vernacopter::plan {

struct tuning {
  /// Cells of the reach grid (reach_grid.hpp) over the workspace, at most about this many:
  /// the untils' deadlines, the legs, the visit-order proofs and the choices' windows all
  /// read their reach times from it. About 0.1 to 0.2 m cells in the paper's rooms.
  double grid_cells = 1.5e5;
  /// A grid reach time stretched by `reach_slack` (plus two steps) for a deadline: the untils'
  /// first deadlines (until_deadlines.hpp), the legs' windows (legs.hpp), a confined nested
  /// eventually (choices.hpp); it covers acceleration from rest and the grid's coarseness.
  /// `wider_slack`: the untils' deadlines tried second, when the first leave no plan.
  double reach_slack = 1.3, wider_slack = 2.0;
  /// Shares of the time left to a first-plan route's end (the limit, or a choice's end), in
  /// the routes' order: legs, the untils given deadlines, wider deadlines, strengthened
  /// (lazy.hpp's strengthen_untils). A route that finds a plan ends the walk; one that runs
  /// out leaves the rest of the time to the next.
  double legs_share = 0.5, deadlines_share = 0.6, wider_deadlines_share = 0.5,
         strengthened_share = 0.5;
  /// A round of a route's lazy search that finds no plan in `stall_rounds` times its longest
  /// round before, and in at least `stall_seconds`, has stalled (lazy_search.hpp): the route
  /// hands over to the next and goes on, uncapped, only once the others have found nothing
  /// (the until spec's deadlines stalled 2.2 s at round 12 where the strengthened untils
  /// plan in 0.2 s).
  double stall_rounds = 3.0, stall_seconds = 0.3;
  /// Of the time left, what the alternatives of a choice (choices.hpp) share, the i-th of n
  /// taking choices_share / (n − i) of what the earlier left; and what the margin-0 first
  /// plan of a plan at a margin may take (planner.hpp's first_plan_from_margin_zero).
  double choices_share = 0.6, margin_zero_share = 0.5;
  /// Of the time limit, what a margin asked may take to find its first plan by the routes at
  /// that margin, before the search falls back to the margin-0 plan's choices and smaller
  /// margins (largest_margin.hpp).
  double margin_share = 0.5;

  bool operator==(const tuning&) const = default;
};

}  // namespace vernacopter::plan
