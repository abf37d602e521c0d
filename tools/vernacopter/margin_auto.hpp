#pragma once
// --margin auto: the margin the flight needs (sim/margin_calibration.hpp), calibrated once per
// scenario dynamics and flight model (disturbances, rates, time scale...) and cached in a small
// JSON file: --margin-cache FILE, else $VERNACOPTER_CACHE_DIR/margins.json, else
// $XDG_CACHE_HOME/vernacopter/margins.json, else ~/.cache/vernacopter/margins.json. A cache that
// cannot be read is recalibrated, one that cannot be written is said so, never an error.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/mission/scenario.hpp>
#include <vernacopter/sim/margin_calibration.hpp>

namespace vernacopter::cli {

struct auto_margin {
  double metres = 0;
  bool cached = false;     ///< read from the cache (else calibrated now)
  std::string cache_file;  ///< where it is (or would be) cached; empty: nowhere
  std::string note;        ///< what went wrong with the cache, if anything
  std::vector<double> errors;
  /// One line for the report.
  std::string text() const {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.4g m", metres);
    std::string s = std::string("margin auto: ") + buf + " (the largest tracking error of " +
                    std::to_string(errors.size()) + " calibration flights, " +
                    (cached ? "cached in " : "calibrated now") +
                    (cached               ? cache_file
                     : cache_file.empty() ? ""
                                          : ", cached in " + cache_file) +
                    ")";
    if (!note.empty()) s += "; " + note;
    return s;
  }
};

inline std::string default_margin_cache() {
  auto env = [](const char* n) -> std::string {
    const char* v = std::getenv(n);
    return v && *v ? v : "";
  };
  if (auto d = env("VERNACOPTER_CACHE_DIR"); !d.empty()) return d + "/margins.json";
  if (auto d = env("XDG_CACHE_HOME"); !d.empty()) return d + "/vernacopter/margins.json";
  if (auto d = env("HOME"); !d.empty()) return d + "/.cache/vernacopter/margins.json";
  return "";
}

/// What the calibration depends on, as the cache's key.
inline std::string calibration_key(const mission::scenario& sc, const sim::options& o,
                                   const sim::calibration_options& c) {
  std::ostringstream k;
  k.precision(17);
  const auto& d = o.disturb;
  k << "v1 dt " << sc.dt << " N " << sc.steps() << " v " << sc.max_speed << " a "
    << sc.max_acceleration << " start " << sc.start[0] << ',' << sc.start[1] << ',' << sc.start[2]
    << " | hz " << o.physics_hz << '/' << o.control_hz << " ff " << o.feed_forward << " smooth "
    << o.smoothing << " scale " << o.time_scale;
  // Keys of flights without the observer stay as they were before it existed.
  if (o.observer_seconds > 0) k << " observer " << std::to_string(o.observer_seconds);
  k << " | wind " << d.wind.x() << ',' << d.wind.y() << ',' << d.wind.z() << " gusts";
  for (const auto& g : d.gusts)
    k << ' ' << g.start << ',' << g.duration << ',' << g.velocity.x() << ',' << g.velocity.y()
      << ',' << g.velocity.z();
  k << " random " << d.random_gust_rate << ',' << d.random_gust_speed << ','
    << d.random_gust_duration << " noise " << d.position_noise << ',' << d.velocity_noise
    << " | flights " << c.flights << " seed " << c.seed << " reversal " << c.reversal_steps
    << " safety " << c.safety;
  return k.str();
}

/// The auto margin for flights of `sc` under `o`, from the cache or calibrated (and cached).
inline auto_margin resolve_auto_margin(const mission::scenario& sc, const sim::options& o,
                                       std::optional<std::string> cache_file) {
  const sim::calibration_options c;
  auto_margin m;
  m.cache_file = cache_file ? *cache_file : default_margin_cache();
  const std::string key = calibration_key(sc, o, c);
  nlohmann::json cache = nlohmann::json::object();
  if (!m.cache_file.empty()) {
    std::ifstream in(m.cache_file);
    if (in) {
      try {
        cache = nlohmann::json::parse(in);
        if (!cache.is_object()) cache = nlohmann::json::object();
        if (cache.contains(key)) {
          const auto& e = cache[key];
          m.metres = e.at("margin").get<double>();
          m.errors = e.at("errors").get<std::vector<double>>();
          if (m.metres >= 0 && m.metres <= 100) {
            m.cached = true;
            return m;
          }
        }
      } catch (const std::exception&) {
        cache = nlohmann::json::object();
        m.note = "the cache could not be read and was rewritten";
      }
    }
  }
  const sim::margin_calibration cal = sim::calibrate_margin(sc, o, c);
  m.metres = std::min(cal.margin, 100.0);
  m.errors = cal.errors;
  for (double& e : m.errors) e = std::min(e, 1e9);  // a diverged flight's inf: JSON has none
  if (m.cache_file.empty()) {
    m.note = "not cached (no cache directory: set VERNACOPTER_CACHE_DIR)";
    return m;
  }
  cache[key] = {{"scenario", sc.name}, {"margin", m.metres}, {"errors", m.errors}};
  std::error_code ec;
  const std::filesystem::path p(m.cache_file);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  std::ofstream out(m.cache_file, std::ios::trunc);
  out << cache.dump(1) << '\n';
  if (!out) {
    m.note = "could not write the cache";
    m.cache_file.clear();
  }
  return m;
}

}  // namespace vernacopter::cli
