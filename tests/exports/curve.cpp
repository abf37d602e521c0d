// exports/ on hand-made paths, against values worked out by hand: the flight curve of a right
// angle (one cubic Hermite piece a step through the samples with their forward-Euler
// velocities), of a stop with given velocities, of unequal steps, the Crazyswarm2 CSV's layout
// and its numbers read back, setpoints on their grid, the flat-earth mapping, the corners and
// holds of a QGroundControl mission, and bad input refused.
#include <vernacopter/exports/crazyswarm.hpp>
#include <vernacopter/exports/curve.hpp>
#include <vernacopter/exports/qgc_plan.hpp>
#include <vernacopter/exports/setpoints.hpp>

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace exports_curve_test {

namespace ex = vernacopter::exports;
namespace mission = vernacopter::mission;

namespace {

// (0,0,0) at 0 s, (1,0,0) at 1 s, (1,1,0) at 2 s: v = (1,0,0) then (0,1,0).
mission::path right_angle() {
  return {{0.0, {0, 0, 0}}, {1.0, {1, 0, 0}}, {2.0, {1, 1, 0}}};
}

void close(const ex::vec3& got, const ex::vec3& want, double tol = 1e-12) {
  for (std::size_t i = 0; i < 3; ++i) BOOST_TEST(std::abs(got[i] - want[i]) <= tol);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(exports_curve)

BOOST_AUTO_TEST_CASE(a_right_angle_is_one_cubic_a_step_through_the_samples) {
  // Velocities (1,0,0), (0,1,0) and, the last repeated, (0,1,0). Step 0 from (0,0,0) at v =
  // (1,0,0) to (1,0,0) at v = (0,1,0): slope s = (1,0,0), c2 = 3s - 2v0 - v1 = (1,-1,0), c3 =
  // v0 + v1 - 2s = (-1,1,0). Step 1 is straight (both velocities the slope).
  const ex::curve c = ex::flight_curve(right_angle());
  BOOST_TEST(c.pieces.size() == 2u);
  BOOST_TEST(c.start() == 0.0);
  BOOST_TEST(c.end() == 2.0);
  close(c(0.0).p, {0, 0, 0});
  close(c(0.0).v, {1, 0, 0});
  close(c(0.0).a, {2, -2, 0});  // -2 a_0, a_0 = v1 - v0 = (-1,1,0)
  close(c(0.5).p, {0.625, -0.125, 0});
  close(c(0.5).v, {1.25, -0.25, 0});
  close(c.pieces[0].c[3], {-1, 1, 0});
  // At the corner: the sample itself, with its velocity; the acceleration 4 a_0 from the left
  // (the piece before) and 0 from the right (the straight piece after).
  close(c(1.0).p, {1, 0, 0});
  close(c(1.0).v, {0, 1, 0});
  close(c(1.0).a, {0, 0, 0});
  const auto& q = c.pieces[0];
  for (std::size_t i = 0; i < 3; ++i)
    BOOST_TEST(std::abs(2 * q.c[2][i] + 6 * q.c[3][i] -
                        4 * (i == 0   ? -1.0
                             : i == 1 ? 1.0
                                      : 0.0)) <= 1e-12);
  close(c(1.5).p, {1, 0.5, 0});
  close(c(2.0).p, {1, 1, 0});
  close(c(5.0).p, {1, 1, 0});  // clamped after the end
  // vx = 1 + 2t - 3t^2 peaks at t = 1/3 at 4/3; |a| peaks at 4 (the end of step 0).
  BOOST_TEST(std::abs(c.peak_speed - 4.0 / 3) <= 1e-12);
  BOOST_TEST(std::abs(c.peak_acceleration - 4.0) <= 1e-12);
}

BOOST_AUTO_TEST_CASE(given_velocities_are_the_curves_at_the_samples) {
  // A stop-to-stop metre along x in 1 s: x = 3t^2 - 2t^3, v = 6t - 6t^2 (1.5 at 0.5 s), a = 6
  // - 12t.
  const mission::path p = {{0.0, {0, 0, 1}}, {1.0, {1, 0, 1}}};
  const std::vector<ex::vec3> v = {{0, 0, 0}, {0, 0, 0}};
  const ex::curve c = ex::flight_curve(p, v);
  close(c(0.5).p, {0.5, 0, 1});
  close(c(0.5).v, {1.5, 0, 0});
  close(c(0.25).a, {3, 0, 0});
  close(c(1.0).v, {0, 0, 0});
  BOOST_TEST(std::abs(c.peak_speed - 1.5) <= 1e-12);
  BOOST_TEST(std::abs(c.peak_acceleration - 6) <= 1e-12);
}

BOOST_AUTO_TEST_CASE(unequal_steps_are_one_piece_each) {
  // Steps of 1 s and 3 s: the second is straight at (0,1,0) (its Euler velocity, repeated).
  const mission::path p = {{0.0, {0, 0, 0}}, {1.0, {1, 0, 0}}, {4.0, {1, 3, 0}}};
  const ex::curve c = ex::flight_curve(p);
  BOOST_TEST(c.pieces.size() == 2u);
  BOOST_TEST(c.pieces.back().duration == 3.0);
  close(c(1.0).p, {1, 0, 0});
  close(c(2.5).p, {1, 1.5, 0});
  close(c(2.5).v, {0, 1, 0});
}

BOOST_AUTO_TEST_CASE(the_crazyswarm_csv_reads_back_to_the_curve) {
  const ex::curve c = ex::flight_curve(right_angle());
  const std::string csv = ex::crazyswarm_csv(c);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  BOOST_TEST(line.rfind("Duration,x^0,x^1,", 0) == 0u);
  BOOST_TEST(line.find(",yaw^7") == line.size() - 6);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  BOOST_TEST(rows.size() == 2u);
  for (const auto& r : rows) BOOST_TEST(r.size() == 33u);
  // Step 0: duration 1, x = t + t^2 - t^3, y = -t^2 + t^3.
  const std::vector<double> x = {0, 1, 1, -1, 0, 0, 0, 0}, y = {0, 0, -1, 1, 0, 0, 0, 0};
  BOOST_TEST(rows[0][0] == 1.0);
  for (std::size_t d = 0; d < 8; ++d) {
    BOOST_TEST(rows[0][1 + d] == x[d]);
    BOOST_TEST(rows[0][9 + d] == y[d]);
    BOOST_TEST(rows[0][17 + d] == 0.0);  // z
    BOOST_TEST(rows[0][25 + d] == 0.0);  // yaw
  }
  // Step 1: straight from (1,0,0) at (0,1,0).
  BOOST_TEST(rows[1][1] == 1.0);
  BOOST_TEST(rows[1][10] == 1.0);
}

BOOST_AUTO_TEST_CASE(setpoints_sit_on_their_grid) {
  const ex::curve c = ex::flight_curve(right_angle());
  const auto sp = ex::setpoints(c, 4);  // 2 s at 4 Hz: 0, 0.25, ..., 2
  BOOST_TEST(sp.size() == 9u);
  BOOST_TEST(sp[2].t == 0.5);
  close(sp[2].s.p, {0.625, -0.125, 0});
  BOOST_TEST(sp[4].t == 1.0);
  close(sp[4].s.p, {1, 0, 0});
  const std::string csv = ex::setpoints_csv(sp);
  BOOST_TEST(csv.rfind("t,x,y,z,vx,vy,vz,ax,ay,az\n0,0,0,0,1,0,0,2,-2,0\n", 0) == 0u);
  BOOST_TEST(ex::setpoints_json(sp, 4)["setpoints"].size() == 9u);
  BOOST_CHECK_THROW(ex::setpoints(c, 0), std::invalid_argument);
  BOOST_CHECK_THROW(ex::setpoints(c, 1e8), std::invalid_argument);  // 2e8 setpoints
}

BOOST_AUTO_TEST_CASE(the_flat_earth_mapping) {
  // One degree of latitude is R*pi/180 = 111319.49 m; at 60 degrees a degree of longitude is
  // half that.
  const ex::geo_origin o{60, 10, 100};
  const double m = ex::earth_radius * std::numbers::pi / 180;
  const auto ll = ex::to_lat_lon(o, m / 2, m);
  BOOST_TEST(std::abs(ll[0] - 61) <= 1e-12);
  BOOST_TEST(std::abs(ll[1] - 11) <= 1e-9);
  BOOST_TEST(ex::origin_problem({89, 0, 0}) != "");
  BOOST_TEST(ex::origin_problem({0, 181, 0}) != "");
  BOOST_TEST(ex::origin_problem({47, 8, 500}) == "");
}

BOOST_AUTO_TEST_CASE(a_mission_has_its_corners_and_holds) {
  // Along x, a 2 s stop at (2,0,0), then up: corners at the start, (2,0,0) and the end.
  const mission::path p = {{0, {0, 0, 1}}, {1, {1, 0, 1}}, {2, {2, 0, 1}},
                           {3, {2, 0, 1}}, {4, {2, 0, 1}}, {5, {2, 0, 2}}};
  const auto m = ex::qgc_plan(p, {47, 8, 400});
  BOOST_TEST(m.corners.size() == 3u);
  BOOST_TEST(m.corners[1].arrive == 2u);
  BOOST_TEST(m.corners[1].leave == 4u);
  BOOST_TEST(m.corners[1].hold == 2.0);
  BOOST_TEST(m.corners[1].speed == 1.0);
  BOOST_TEST(m.corners[2].speed == 1.0);
  const auto& items = m.plan["mission"]["items"];
  BOOST_TEST(items.size() == 5u);  // waypoint, speed, waypoint, speed, waypoint
  BOOST_TEST(items[2]["command"] == 16);
  BOOST_TEST(items[2]["params"][0] == 2.0);
  BOOST_TEST(items[3]["command"] == 178);
  BOOST_TEST(items[4]["params"][6] == 2.0);
  BOOST_TEST(m.timing_note.find("not guaranteed") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused) {
  BOOST_CHECK_THROW(ex::flight_curve({{0, {0, 0, 0}}}), std::invalid_argument);
  BOOST_CHECK_THROW(ex::flight_curve({{0, {0, 0, 0}}, {0, {1, 0, 0}}}), std::invalid_argument);
  const std::vector<ex::vec3> one = {{0, 0, 0}}, nan = {{0, 0, 0}, {0, std::nan(""), 0}, {0, 0, 0}};
  BOOST_CHECK_THROW(ex::flight_curve(right_angle(), one), std::invalid_argument);
  BOOST_CHECK_THROW(ex::flight_curve(right_angle(), nan), std::invalid_argument);
  BOOST_CHECK_THROW(ex::qgc_plan(right_angle(), {90, 0, 0}), std::invalid_argument);
  BOOST_CHECK_THROW(ex::qgc_plan({}, {0, 0, 0}), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace exports_curve_test
