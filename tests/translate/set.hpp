#pragma once
// The translators' test sets (tests/data/translate/*.tsv): loading them, the scenes they are
// written over (every scenario in share/scenarios), and telling whether a translation means
// what the intended specification means by robustness signs on random paths. Shared by
// tests/translate/translate.cpp, tests/agent/offline.cpp (with the planner cross-check of
// tests/agent/translate_set.hpp) and the benchmarks.

#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <vernacopter/mission/scenario.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/robustness.hpp>

namespace translate_set {

namespace mission = vernacopter::mission;
namespace stl = vernacopter::stl;

struct row {
  std::string scenario, command, intended;  ///< intended: a spec in steps, or "REFUSE"
  int line = 0;
  bool refuse() const { return intended == "REFUSE"; }
};

inline std::vector<row> load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::vector<row> out;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty() || text[0] == '#') continue;
    const auto a = text.find('\t'), b = text.find('\t', a + 1);
    if (a == std::string::npos || b == std::string::npos)
      throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": expected 3 fields");
    out.push_back({text.substr(0, a), text.substr(a + 1, b - a - 1), text.substr(b + 1), line});
  }
  return out;
}

/// Every scenario of `dir` (share/scenarios), by name.
inline std::map<std::string, mission::scenario> scenarios(const std::filesystem::path& dir) {
  std::map<std::string, mission::scenario> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") {
      mission::scenario s = mission::load_scenario(e.path());
      out.emplace(s.name, std::move(s));
    }
  return out;
}

#ifdef VERNACOPTER_SHARE_DIR
/// Every scenario of the source tree's share/scenarios, loaded once (the tests' build defines
/// VERNACOPTER_SHARE_DIR; the benchmarks pass their own folder to `scenarios`).
inline const std::map<std::string, mission::scenario>& scenes() {
  static const auto s = scenarios(std::filesystem::path(VERNACOPTER_SHARE_DIR) / "scenarios");
  return s;
}
#endif

/// The intended specification, parsed in steps.
inline stl::formula intended(const row& r, const mission::scenario& s) {
  return stl::parse(r.intended, s.scene(), s.parse_options());
}

/// Random 6 × (N+1) state traces that go through the scene's objects: from the start, through
/// 1 to 4 points (each inside a random object, mostly, or anywhere in the workspace), with
/// random travel times and pauses, plus a little noise. Such paths reach goals in every order
/// and at every time, so specs that differ in meaning disagree on some of them.
inline std::vector<Eigen::MatrixXd> random_paths(const mission::scenario& s, int count,
                                                 unsigned seed,
                                                 const std::vector<std::size_t>& focus = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = s.steps();
  std::vector<Eigen::MatrixXd> out;
  for (int c = 0; c < count; ++c) {
    std::vector<Eigen::Vector3d> pts;
    std::vector<int> at;  // arrival step of each point
    pts.emplace_back(s.start[0], s.start[1], s.start[2]);
    at.push_back(0);
    const int m = 1 + static_cast<int>(u(rng) * 4);
    std::vector<double> times;
    for (int i = 0; i < 2 * m; ++i) times.push_back(u(rng));
    std::sort(times.begin(), times.end());
    for (int i = 0; i < m; ++i) {
      Eigen::Vector3d p;
      const stl::box* b = &s.workspace;
      if (!focus.empty() && u(rng) < 0.85)
        b = &s.objects[focus[static_cast<std::size_t>(u(rng) * focus.size()) % focus.size()]].box;
      else if (!s.objects.empty() && u(rng) < 0.85)
        b = &s.objects[static_cast<std::size_t>(u(rng) * s.objects.size()) % s.objects.size()].box;
      // Inside the box, mostly away from its faces (beyond the tolerance).
      for (int a = 0; a < 3; ++a) {
        const double lo = b->min(a), hi = b->max(a), w = hi - lo;
        const double f = u(rng) < 0.8 ? 0.25 + 0.5 * u(rng) : u(rng);
        p[a] = lo + f * w;
      }
      // Arrive at times[2i], leave at times[2i+1] (a pause in between).
      pts.push_back(p);
      at.push_back(static_cast<int>(times[2 * i] * n));
      pts.push_back(p);
      at.push_back(static_cast<int>(times[2 * i + 1] * n));
    }
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(6, n + 1);
    std::size_t seg = 0;
    for (int k = 0; k <= n; ++k) {
      while (seg + 1 < pts.size() && at[seg + 1] <= k) ++seg;
      Eigen::Vector3d p;
      if (seg + 1 < pts.size()) {
        const int k0 = at[seg], k1 = at[seg + 1];
        const double t = k1 > k0 ? double(k - k0) / (k1 - k0) : 1.0;
        p = pts[seg] + t * (pts[seg + 1] - pts[seg]);
      } else {
        p = pts.back();
      }
      for (int a = 0; a < 3; ++a) x(a, k) = p[a] + 0.02 * (u(rng) - 0.5);
    }
    for (int k = 0; k < n; ++k)
      x.block(3, k, 3, 1) = (x.block(0, k + 1, 3, 1) - x.block(0, k, 3, 1)) / s.dt;
    out.push_back(std::move(x));
  }
  return out;
}

/// The objects a spec text names (`inside(pad_b)`, `outside(crate, 0.3)`), by index.
inline std::vector<std::size_t> named_objects(const mission::scenario& s,
                                              const std::vector<std::string>& texts) {
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const std::string& name = s.objects[i].name;
    bool found = false;
    for (const auto& t : texts)
      for (auto at = t.find(name); !found && at != std::string::npos; at = t.find(name, at + 1))
        found = (at == 0 || !word_char(t[at - 1])) &&
                (at + name.size() == t.size() || !word_char(t[at + name.size()]));
    if (found) out.push_back(i);
  }
  return out;
}

/// How many of `paths` the two formulas disagree on (robustness signs; a value within 1e-9 of
/// zero, a tie on a face, counts as agreeing).
inline int sign_disagreements(const stl::formula& f, const stl::formula& g,
                              const std::vector<Eigen::MatrixXd>& paths) {
  int bad = 0;
  for (const auto& p : paths) {
    const double a = stl::robustness(f, p), b = stl::robustness(g, p);
    if (std::abs(a) < 1e-9 || std::abs(b) < 1e-9) continue;
    if ((a >= 0) != (b >= 0)) ++bad;
  }
  return bad;
}

/// The judge of a translation: sign disagreements on the scene's random paths, plus on paths
/// that go through the objects the two specs name, in every order and with every pause. A
/// scene's own paths seldom visit two given pads, let alone in the wrong order with a long
/// stay, so an order the translation dropped ("go to B, then hover at D for 10 s" read as two
/// goals in any order) agreed with the intent on all of them.
inline int disagreements(const stl::formula& want, const stl::formula& got,
                         const mission::scenario& s, const std::vector<Eigen::MatrixXd>& paths,
                         const std::string& want_text, const std::string& got_text, unsigned seed) {
  int bad = sign_disagreements(want, got, paths);
  const auto focus = named_objects(s, {want_text, got_text});
  if (!focus.empty()) bad += sign_disagreements(want, got, random_paths(s, 200, seed, focus));
  return bad;
}

}  // namespace translate_set
