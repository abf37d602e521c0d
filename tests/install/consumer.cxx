// A user's program against the installed headers, linking only vernacopter::vernacopter (Eigen
// and Boost): the README's snippet with its values printed and checked, and the planner and the
// solver on a scene built in code. Exit status 0 when every check holds.
#include <cmath>
#include <cstdio>
#include <vernacopter/milp/solve.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/stl.hpp>
#include <vernacopter/viz/page_assets.hpp>

// The install carries the pages' scripts and styles embedded (cmake/vernacopterPages.cmake).
#ifndef VERNACOPTER_PAGES_EMBEDDED
#error "the installed include directory has no vernacopter/viz/page_assets_embedded.hpp"
#endif

using namespace vernacopter::stl;

constexpr box goal{4, 5, 4, 5, 4, 5};  // xmin, xmax, ymin, ymax, zmin, zmax
constexpr box wall{0, 0.5, -1, 5, 0, 3};
constexpr auto spec = eventually(inside(goal), 0, 35) & always(outside(wall), 0, 35);
static_assert(horizon(spec) == 35);
static_assert(predicate_count(spec) == 12);  // 6 faces each

namespace {

int failures = 0;

void expect(const char* what, double got, double want) {
  const bool ok = std::abs(got - want) <= 1e-9 || got == want;
  std::printf("%-44s %12.6f  (expected %12.6f)%s\n", what, got, want, ok ? "" : "  MISMATCH");
  if (!ok) ++failures;
}

/// Straight line from `a` to `b`, one column per sample (x, y, z), plus three velocity rows.
Eigen::MatrixXd line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int samples) {
  Eigen::MatrixXd path = Eigen::MatrixXd::Zero(6, samples);
  for (int k = 0; k < samples; ++k) {
    const double s = double(k) / (samples - 1);
    path.col(k).head<3>() = (1 - s) * a + s * b;
    path.col(k).tail<3>() = (b - a) / (samples - 1);
  }
  return path;
}

}  // namespace

int main() {
  std::printf("spec: %s\n", to_string(spec).c_str());
  expect("flight.js embedded (its first line)",
         vernacopter::viz::pages::page("flight.js").rfind("// The flight viewer", 0), 0);

  // From (2, 2, 1) to the goal's centre: the wall (x ≤ 0.5) stays ≥ 1.4 + 0.1 away, and at
  // k = 35 the path is 0.4 inside every shrunk goal face, so ρ = 0.4 at every k.
  const Eigen::MatrixXd path = line({2, 2, 1}, {4.5, 4.5, 4.5}, 36);
  const double r = robustness(spec, path);                   // at k = 0
  const Eigen::VectorXd rs = robustness_signal(spec, path);  // every k, windows clipped
  expect("rho(spec, path)", r, 0.4);
  expect("rho(spec, path, k = 20)", rs[20], 0.4);
  expect("rho(spec, path, k = 35)", rs[35], 0.4);
  expect("signal length", double(rs.size()), 36);

  // Standing at the origin: the goal's x ≥ 4.1 face is 4.1 away.
  expect("rho(spec, origin)", robustness(spec, Eigen::MatrixXd::Zero(3, 36)), -4.1);

  // outside(wall) U[0,10] inside(goal): the goal is not reached by k = 10, so ρ is the best
  // inside() in the window, at k = 10 where z = 2: z − 4.1 = −2.1.
  auto u = until(outside(wall), inside(goal), 0, 10);
  expect("rho(outside U[0,10] inside, path)", robustness(u, path), -2.1);

  // !F[2,4] inside(goal) | G[0,3] (z − 0.5 ≥ 0): at k = 4, z = 1.4, so inside() is at best
  // −2.7 in the window and its negation 2.7; z − 0.5 ≥ 0.5 throughout.
  auto n = !eventually(inside(goal), 2, 4) | always(predicate({0.0, 0.0, 1.0}, 0.5), 0, 3);
  expect("rho(!F[2,4] inside | G[0,3] z >= 0.5, path)", robustness(n, path), 2.7);

  // A run-time formula from the compile-time one: same value.
  const formula f = spec;
  expect("rho(formula(spec), path)", robustness(f, path), r);

  // Robustness at compile time on a fixed signal.
  constexpr auto x = fixed_signal<1, 5>::scalar({100, -1, -2, 5, -1});
  constexpr auto g = always(predicate({1.0}, 0.0), 0, 1);
  static_assert(robustness(g, x) == -1);
  static_assert(robustness_signal(g, x)[4] == -1);

  // The horizon error.
  bool threw = false;
  try {
    robustness(spec, Eigen::MatrixXd::Zero(3, 35));
  } catch (const std::out_of_range& e) {
    threw = true;
    std::printf("35 samples: %s\n", e.what());
  }
  if (!threw) {
    std::printf("35 samples: no error  MISMATCH\n");
    ++failures;
  }

  // The solver: max x + y with x + 2y <= 4, x and y integers in [0, 3]: x = 3, y = 0.
  namespace milp = vernacopter::milp;
  milp::model m;
  m.set_sense(milp::objective_sense::maximize);
  const int xv = m.add_integer("x", 0, 3, 1.0);
  const int yv = m.add_integer("y", 0, 3, 1.0);
  m.add_row("cap", -milp::inf, 4.0, {{xv, 1.0}, {yv, 2.0}});
  const milp::result mr = milp::solve(m);
  expect("milp optimum of x + y", mr.objective, 3.0);

  // The planner: from the origin into a box 2 m away within 10 steps, around nothing.
  namespace plan = vernacopter::plan;
  namespace mission = vernacopter::mission;
  mission::scenario sc;
  sc.name = "consumer";
  sc.start = {0.0, 0.0, 1.0};
  sc.horizon_seconds = 7.0;
  sc.dt = 0.7;
  sc.max_speed = 1.0;
  sc.max_acceleration = 2.0;
  sc.workspace = box{-5, 5, -5, 5, 0, 5};
  sc.objects.push_back({"target", mission::role::goal, box{1.5, 2.5, -0.5, 0.5, 0.5, 1.5}});
  const plan::result pr = plan::solve(sc, eventually(inside(sc.box("target")), 0, 10));
  expect("planner status satisfied", pr.status == plan::status::satisfied, 1.0);
  expect("planner robustness >= 0", pr.robustness >= 0, 1.0);

  std::printf("%s\n", failures ? "FAILED" : "all values as expected");
  return failures ? 1 : 0;
}
