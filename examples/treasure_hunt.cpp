// The treasure hunt of the VernaCopter paper (Case II), planned end to end: load the scenario,
// parse a specification, plan, verify, describe the path in words, check the task, draw it,
// then fly it (a Crazyflie model under cascaded PID) and judge and draw the flight too.
//
//   example_treasure_hunt [--scenario FILE] [--svg FILE] [--time-limit S]
//
// Defaults: share/scenarios/treasure_hunt.json (looked up from the working directory and next
// to the executable), treasure_hunt.svg, 10 s. The flight goes next to the SVG:
// treasure_hunt_flight.svg (planned and flown paths, tracking error) and treasure_hunt.html
// (a 3-D viewer, open it in a browser). Exit status 0 when the plan is verified and meets the
// task and the flight keeps its promises, 1 otherwise, 2 for bad arguments or files.
#include <vernacopter/mission/path_analysis.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/mission/task_check.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/sim/margin_calibration.hpp>
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>
#include <vernacopter/viz/flight_html.hpp>
#include <vernacopter/viz/flight_svg.hpp>
#include <vernacopter/viz/svg.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace plan = vernacopter::plan;
namespace mission = vernacopter::mission;
namespace stl = vernacopter::stl;
namespace viz = vernacopter::viz;
namespace fs = std::filesystem;

// "Go to the key in the first 30 seconds, then to the chest; avoid the walls and stay in the
// room." In steps of 0.7 s: the key within 30 steps (21 s, inside the 30 s asked for), the
// chest after that and before the end (step 100, 70 s), every wall avoided and the room never
// left. The door is not mentioned: it opens with the key, and the task check below confirms
// that the plan enters it only afterwards.
constexpr const char* spec_text =
    "F[0,30] inside(door_key) & F[30,100] inside(chest)"
    " & G[0,100] outside(NE_inside_wall) & G[0,100] outside(south_mid_inside_wall)"
    " & G[0,100] outside(north_mid_inside_wall) & G[0,100] outside(west_inside_wall)"
    " & G[0,100] outside(above_door_wall) & G[0,100] inside(room_bounds)";

int main(int argc, char** argv) {
  fs::path scenario_file, svg = "treasure_hunt.svg";
  double time_limit = 10.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--scenario" || a == "--svg" || a == "--time-limit") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--scenario") scenario_file = v;
      if (a == "--svg") svg = v;
      if (a == "--time-limit") time_limit = std::atof(v.c_str());
    } else {
      std::cerr << "usage: " << argv[0]
                << " [--scenario FILE] [--svg FILE] [--time-limit SECONDS]\n";
      return 2;
    }
  }

  mission::scenario scenario;
  try {
    const fs::path exe_dir = fs::absolute(argv[0]).parent_path();
    const std::vector<fs::path> dirs{"share/scenarios",
                                     exe_dir / "../../../share/scenarios",         // build tree
                                     exe_dir / "../share/vernacopter/scenarios"};  // installed
    scenario = mission::load_scenario(
        scenario_file.empty() ? mission::find_scenario("treasure_hunt", dirs) : scenario_file);
  } catch (const mission::scenario_error& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }

  const stl::scene scene = scenario.scene();
  stl::formula spec;
  try {
    spec = stl::parse(spec_text, scene, scenario.parse_options());
  } catch (const stl::parse_error& e) {
    std::cerr << "specification: " << e.what() << '\n';
    return 2;
  }
  std::cout << scenario.title << "\ntask: " << scenario.command
            << "\nspecification: " << stl::to_string(spec, scene) << "\n\n";

  plan::options options;
  options.time_limit = time_limit;
  // The margin the flight below needs: the tracking error of calibration flights in calm air.
  options.margin = vernacopter::sim::calibrate_margin(scenario, {}).margin;
  options.verbosity = 1;
  options.log = &std::cout;
  const plan::result r = plan::solve(scenario, spec, options);

  std::cout << "\nstatus: " << plan::to_string(r.status) << '\n';
  if (!r.has_plan()) {
    std::cout << r.message << '\n';
    return 1;
  }
  std::cout << "robustness: " << r.robustness << " m (evaluated on the returned path)\n"
            << "first plan after " << r.stats.first_plan_seconds << " s, done after "
            << r.stats.seconds << " s; " << r.stats.binaries << " binaries, " << r.stats.rows
            << " rows in the full model\n"
            << "cost: sum of |a_k|^2 = " << r.quadratic_cost << "\n\n";

  const mission::path path = r.path();
  std::cout << mission::analyze_path(path, scenario).text() << '\n';
  const mission::task_report tasks = mission::check_tasks(path, scenario);
  std::cout << tasks.text();

  try {
    viz::svg_options so;
    so.title = scenario.title + " — robustness " + std::to_string(r.robustness).substr(0, 6);
    viz::write_svg(svg, scenario, {{&path, "plan", "#1f5fbf"}}, so);
    std::cout << "\nplot: " << svg.string() << '\n';
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }

  // The flight: the plan at its own timing, judged like the plan.
  const vernacopter::sim::flight flight = vernacopter::sim::simulate(scenario, r, spec);
  std::cout << '\n' << flight.text();
  try {
    fs::path flight_svg = svg, html = svg;
    flight_svg.replace_filename(svg.stem().string() + "_flight.svg");
    html.replace_extension(".html");
    viz::write_flight_svg(flight_svg, scenario, flight);
    viz::write_flight_html(html, scenario, flight);
    std::cout << "flight plot: " << flight_svg.string() << "\nflight viewer: " << html.string()
              << '\n';
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  return r.status == plan::status::satisfied && tasks.success() && flight.kept_promises() ? 0 : 1;
}
