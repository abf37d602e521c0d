#pragma once
/// \file
/// A plan as a QGroundControl `.plan` mission (PX4 or ArduPilot): waypoints at the path's
/// corners, with the plan's timing kept only as holds and leg speeds.
///
///     exports::geo_origin o{47.397742, 8.545594, 488.0};   // where local (0, 0, 0) is
///     exports::qgc_mission m = exports::qgc_plan(path, o);
///     write(m.plan.dump(4));                                 // the .plan file
///
/// The file follows QGroundControl's documented Plan format (docs/exports.md cites it):
/// `fileType` "Plan", `version` 1, `groundStation`, empty `geoFence` and `rallyPoints`
/// (version 2), and a `mission` (version 2, `firmwareType` 12 = PX4, `vehicleType` 2 =
/// quadrotor, `globalPlanAltitudeMode` 1 = relative, `plannedHomePosition` [lat, lon, AMSL alt]
/// = the origin) whose `items` are SimpleItems:
///
///   - MAV_CMD_NAV_WAYPOINT (16) at each corner, frame 3 (MAV_FRAME_GLOBAL_RELATIVE_ALT:
///     altitude above home), params [hold seconds, 0, 0, null, lat, lon, z], with
///     `Altitude` z, `AltitudeMode` 1 and `AMSLAltAboveTerrain` null, as QGroundControl
///     writes them;
///   - before each waypoint after the first, MAV_CMD_DO_CHANGE_SPEED (178), frame 2, params
///     [1 (ground speed), the leg's mean speed in m/s, −1 (throttle unchanged), 0, 0, 0, 0].
///
/// Local coordinates are metres east (x), north (y) and up (z) of the origin, taken to
/// latitude and longitude on a flat earth tangent at the origin: lat = lat₀ + y/R,
/// lon = lon₀ + x/(R·cos lat₀) (radians, R = 6 378 137 m, WGS-84's equatorial radius). Over a
/// room of 10 m the error against the ellipsoid is below a millimetre, far under GPS accuracy;
/// the approximation is not meant for kilometres.
///
/// Corners: from each kept waypoint the next kept one is the farthest whose straight line
/// passes within `tolerance` metres of every waypoint between, up to where the path stops;
/// waypoints that stay within `tolerance` of a corner are a hold there (their time span is the
/// hold). The mission loses the
/// plan's timing beyond that: an autopilot flies each leg with its own acceleration, cornering
/// and acceptance radius, so when it reaches each waypoint — and whether the specification's
/// deadlines are met — is not the plan's. `qgc_mission::timing_note` says so for the output.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../mission/path.hpp"

namespace vernacopter::exports {

/// Where local (0, 0, 0) is: degrees, and metres above mean sea level.
struct geo_origin {
  double lat = 0.0, lon = 0.0, alt = 0.0;
};

/// A corner of the mission: the waypoint index where it is reached and left, and its leg.
struct qgc_corner {
  std::size_t arrive = 0, leave = 0;  ///< path indices (leave > arrive: a hold)
  double hold = 0.0;                  ///< seconds
  double speed = 0.0;                 ///< the mean speed of the leg that ends here (m/s)
};

struct qgc_mission {
  nlohmann::json plan;
  std::vector<qgc_corner> corners;
  std::string timing_note;
};

inline constexpr double earth_radius = 6378137.0;

/// lat, lon (degrees) of local (x, y) metres from `o` (see the file comment).
inline std::array<double, 2> to_lat_lon(const geo_origin& o, double x, double y) {
  constexpr double deg = 180.0 / std::numbers::pi;
  const double lat0 = o.lat / deg;
  return {o.lat + y / earth_radius * deg, o.lon + x / (earth_radius * std::cos(lat0)) * deg};
}

/// A reason `o` cannot be an origin, or empty.
inline std::string origin_problem(const geo_origin& o) {
  if (!std::isfinite(o.lat) || std::abs(o.lat) > 85)
    return "the origin's latitude must be within ±85 degrees (the flat-earth mapping fails at the "
           "poles)";
  if (!std::isfinite(o.lon) || std::abs(o.lon) > 180)
    return "the origin's longitude must be within ±180 degrees";
  if (!std::isfinite(o.alt) || std::abs(o.alt) > 1e5)
    return "the origin's altitude must be a finite number of metres";
  return "";
}

namespace detail {

/// The distance from `q` to the segment a → b.
inline double to_segment(const mission::waypoint& a, const mission::waypoint& b,
                         const mission::waypoint& q) {
  double ab[3], aq[3], len2 = 0, dot = 0;
  for (int i = 0; i < 3; ++i) {
    ab[i] = b.p[i] - a.p[i];
    aq[i] = q.p[i] - a.p[i];
    len2 += ab[i] * ab[i];
    dot += ab[i] * aq[i];
  }
  const double s = len2 > 0 ? std::clamp(dot / len2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (int i = 0; i < 3; ++i) d2 += (aq[i] - s * ab[i]) * (aq[i] - s * ab[i]);
  return std::sqrt(d2);
}

inline double distance(const mission::waypoint& a, const mission::waypoint& b) {
  return std::hypot(a.p[0] - b.p[0], a.p[1] - b.p[1], a.p[2] - b.p[2]);
}

}  // namespace detail

/// The corners of `path` (see the file comment).
inline std::vector<qgc_corner> corners(const mission::path& path, double tolerance) {
  std::vector<qgc_corner> out;
  if (path.empty()) return out;
  auto hold_from = [&](std::size_t k) {  // the last waypoint still at path[k]
    std::size_t j = k;
    while (j + 1 < path.size() && detail::distance(path[j + 1], path[k]) <= tolerance) ++j;
    return j;
  };
  qgc_corner first;
  first.leave = hold_from(0);
  first.hold = path[first.leave].t - path[0].t;
  out.push_back(first);
  std::size_t from = first.leave;
  while (from + 1 < path.size()) {
    // The farthest `to` whose line from `from` passes every waypoint between within tolerance.
    std::size_t to = from + 1;
    for (std::size_t j = from + 2; j < path.size(); ++j) {
      // A leg ends where the path stops: what follows is a hold there, not a slower leg.
      if (detail::distance(path[j - 1], path[j]) <= tolerance) break;
      bool ok = true;
      for (std::size_t m = from + 1; m < j && ok; ++m)
        ok = detail::to_segment(path[from], path[j], path[m]) <= tolerance;
      if (!ok) break;
      to = j;
    }
    qgc_corner c;
    c.arrive = to;
    c.leave = hold_from(to);
    c.hold = path[c.leave].t - path[to].t;
    c.speed = detail::distance(path[from], path[to]) / (path[to].t - path[from].t);
    out.push_back(c);
    from = c.leave;
  }
  return out;
}

/// The mission of `path` from origin `o`; std::invalid_argument for a bad origin or path.
inline qgc_mission qgc_plan(const mission::path& path, const geo_origin& o,
                            double tolerance = 0.01) {
  mission::check_path(path);
  if (path.empty()) throw std::invalid_argument("an empty path has no mission");
  if (auto why = origin_problem(o); !why.empty()) throw std::invalid_argument(why);
  qgc_mission m;
  m.corners = corners(path, tolerance);
  nlohmann::json items = nlohmann::json::array();
  auto item = [&](int command, int frame, nlohmann::json params) {
    nlohmann::json j = {{"autoContinue", true},         {"command", command},
                        {"doJumpId", items.size() + 1}, {"frame", frame},
                        {"params", std::move(params)},  {"type", "SimpleItem"}};
    return j;
  };
  double fastest = 0;
  for (std::size_t i = 0; i < m.corners.size(); ++i) {
    const qgc_corner& c = m.corners[i];
    const mission::waypoint& w = path[c.arrive];
    if (i > 0) {
      items.push_back(item(178, 2, {1, c.speed, -1, 0, 0, 0, 0}));
      fastest = std::max(fastest, c.speed);
    }
    const auto ll = to_lat_lon(o, w.p[0], w.p[1]);
    nlohmann::json wp = item(16, 3, {c.hold, 0, 0, nullptr, ll[0], ll[1], w.p[2]});
    wp["AMSLAltAboveTerrain"] = nullptr;
    wp["Altitude"] = w.p[2];
    wp["AltitudeMode"] = 1;
    items.push_back(std::move(wp));
  }
  m.plan = {{"fileType", "Plan"},
            {"version", 1},
            {"groundStation", "vernacopter"},
            {"geoFence",
             {{"circles", nlohmann::json::array()},
              {"polygons", nlohmann::json::array()},
              {"version", 2}}},
            {"rallyPoints", {{"points", nlohmann::json::array()}, {"version", 2}}},
            {"mission",
             {{"version", 2},
              {"firmwareType", 12},
              {"vehicleType", 2},
              {"globalPlanAltitudeMode", 1},
              {"cruiseSpeed", fastest},
              {"hoverSpeed", fastest},
              {"plannedHomePosition", {o.lat, o.lon, o.alt}},
              {"items", std::move(items)}}}};
  m.timing_note = std::to_string(m.corners.size()) +
                  " waypoints; the plan's timing is kept only as holds and each leg's mean "
                  "speed: the autopilot's own acceleration, cornering and acceptance radius "
                  "decide when each waypoint is reached, so the specification's deadlines are "
                  "not guaranteed";
  return m;
}

}  // namespace vernacopter::exports
