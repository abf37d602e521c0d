// The parent's program: a compile-time formula evaluated on a path, as a user would.
#include <cstdio>
#include <vernacopter/stl.hpp>
#include <vernacopter/viz/page_assets.hpp>

// Through add_subdirectory the pages' scripts and styles are embedded too.
#ifndef VERNACOPTER_PAGES_EMBEDDED
#error "the vernacopter target does not carry vernacopter/viz/page_assets_embedded.hpp"
#endif

int main() {
  using namespace vernacopter::stl;
  constexpr box goal{4, 5, 4, 5, 4, 5};
  constexpr auto spec = eventually(inside(goal), 0, 3);
  static_assert(horizon(spec) == 3);
  Eigen::MatrixXd path = Eigen::MatrixXd::Constant(3, 4, 4.5);  // inside the goal throughout
  const double r = robustness(spec, path);
  std::printf("rho = %g\n", r);
  if (vernacopter::viz::pages::page("report.css").empty()) return 1;
  return r > 0.39 && r < 0.41 ? 0 : 1;  // 0.5 from every face, less the 0.1 m tolerance
}
