#pragma once
/// \file
/// The prompts: one text file per role under share/vernacopter/prompts/ (installed to
/// `<prefix>/share/vernacopter/prompts`), read at run time so that they can be edited or
/// replaced (`vernacopter plan --prompts DIR`), with `{{placeholders}}` filled from the
/// scenario.
///
///     agent::prompt_set p = agent::load_prompts(dir);
///     std::string system = agent::fill(p.planner_one_shot, agent::prompt_values(scenario));
///
/// Files: planner_one_shot.txt, planner_conversation.txt, syntax_checker.txt,
/// semantic_checker.txt, conventional.txt. Placeholders (an unknown one is an error, so a
/// typo in a prompt never reaches a model):
///
///     {{scenario}}          the scenario's title
///     {{objects}}           one line per object: "- goal (goal): x 4 to 5, y 4 to 5, z 4 to 5"
///     {{horizon_seconds}}   T, {{steps}} N = floor(T / dt), {{dt}} seconds per step
///     {{start}}             the start position "(x, y, z)", {{start_velocity}} likewise
///     {{max_speed}}, {{max_acceleration}}   per axis
///     {{workspace}}         "x -5 to 5, y -5 to 5, z 0 to 5"
///     {{example_command}}, {{example_spec}}, {{example_waypoints}}   a worked example built
///                           from this scene's own objects

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "../io/bounded_read.hpp"
#include "../mission/scenario.hpp"

namespace vernacopter::agent {

class prompt_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct prompt_set {
  std::filesystem::path dir;
  std::string planner_one_shot, planner_conversation, syntax_checker, semantic_checker,
      conventional;
};

/// The largest prompt file read (a FIFO or a device is refused: io/bounded_read.hpp).
inline constexpr std::size_t max_prompt_bytes = std::size_t(1) << 20;

inline constexpr const char* prompt_files[] = {"planner_one_shot.txt", "planner_conversation.txt",
                                               "syntax_checker.txt", "semantic_checker.txt",
                                               "conventional.txt"};

inline prompt_set load_prompts(const std::filesystem::path& dir) {
  prompt_set p;
  p.dir = dir;
  std::string* slots[] = {&p.planner_one_shot, &p.planner_conversation, &p.syntax_checker,
                          &p.semantic_checker, &p.conventional};
  for (std::size_t i = 0; i < std::size(prompt_files); ++i) {
    const auto file = dir / prompt_files[i];
    try {
      *slots[i] = io::read_bounded_file(file, max_prompt_bytes, "prompt file");
    } catch (const io::read_error& e) {
      throw prompt_error(e.what());
    }
    if (slots[i]->find_first_not_of(" \t\r\n") == std::string::npos)
      throw prompt_error(file.string() + ": the prompt is empty");
  }
  return p;
}

namespace detail {

/// Numbers as a person writes them: 0.7, 24.5, -3, 1e+06 only when needed.
inline std::string prompt_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}

inline std::string ranges(const stl::box& b) {
  return "x " + prompt_number(b.xmin) + " to " + prompt_number(b.xmax) + ", y " +
         prompt_number(b.ymin) + " to " + prompt_number(b.ymax) + ", z " + prompt_number(b.zmin) +
         " to " + prompt_number(b.zmax);
}

/// "(a, b, c)" with an opening text; appended piecewise: g++ 12 warns falsely (-Wrestrict) on
/// `"(" + std::string`.
inline std::string listed(const char* open, double a, double b, double c, const char* close) {
  std::string out(open);
  out.append(prompt_number(a)).append(", ").append(prompt_number(b)).append(", ");
  out.append(prompt_number(c)).append(close);
  return out;
}

inline std::string triple(const std::array<double, 3>& p) {
  return listed("(", p[0], p[1], p[2], ")");
}

}  // namespace detail

using prompt_values_map = std::map<std::string, std::string, std::less<>>;

/// The placeholder values for scenario `s` (see the file comment).
inline prompt_values_map prompt_values(const mission::scenario& s) {
  prompt_values_map v;
  v["scenario"] = s.title.empty() ? s.name : s.title;
  std::string objects;
  for (const auto& o : s.objects)
    objects += "- " + o.name + " (" + std::string(mission::to_string(o.role)) +
               "): " + detail::ranges(o.box) + "\n";
  if (!objects.empty()) objects.pop_back();
  v["objects"] = objects.empty() ? "(no objects)" : objects;
  const double T = s.steps() * s.dt;  // the last sample's time
  v["horizon_seconds"] = detail::prompt_number(T);
  v["steps"] = std::to_string(s.steps());
  v["dt"] = detail::prompt_number(s.dt);
  v["start"] = detail::triple(s.start);
  v["start_velocity"] = detail::triple(s.start_velocity);
  v["max_speed"] = detail::prompt_number(s.max_speed);
  v["max_acceleration"] = detail::prompt_number(s.max_acceleration);
  v["workspace"] = detail::ranges(s.workspace);

  // A worked example from the scene's own names: reach something, avoid something else.
  const mission::object* target = nullptr;
  for (mission::role r : {mission::role::goal, mission::role::key, mission::role::door})
    if (!target)
      if (auto w = s.with_role(r); !w.empty()) target = w.front();
  if (!target && !s.objects.empty()) target = &s.objects.front();
  const mission::object* avoid = nullptr;
  if (auto w = s.with_role(mission::role::obstacle); !w.empty()) avoid = w.front();
  const std::string t = detail::prompt_number(T),
                    half = detail::prompt_number(s.steps() / 2 * s.dt);
  if (target) {
    std::string cmd = "Get to the " + target->name + " within " + half + " seconds";
    std::string spec = "F[0s, " + half + "s] inside(" + target->name + ")";
    if (avoid) {
      cmd += " and never touch " + avoid->name;
      spec += " & G[0s, " + t + "s] outside(" + avoid->name + ")";
    }
    v["example_command"] = cmd + ".";
    v["example_spec"] = spec;
    const auto& b = target->box;
    const std::array<double, 3> c{(b.xmin + b.xmax) / 2, (b.ymin + b.ymax) / 2,
                                  (b.zmin + b.zmax) / 2};
    auto list = [](double a, double m, double z) { return detail::listed("[", a, m, z, "]"); };
    v["example_waypoints"] = "[" + list(s.start[0], (s.start[0] + c[0]) / 2, c[0]) + ", " +
                             list(s.start[1], (s.start[1] + c[1]) / 2, c[1]) + ", " +
                             list(s.start[2], (s.start[2] + c[2]) / 2, c[2]) + "]";
  } else {
    v["example_command"] = "Stay above half a metre the whole time.";
    v["example_spec"] = "G[0s, " + t + "s] z >= 0.5";
    v["example_waypoints"] = "[[" + detail::prompt_number(s.start[0]) + "], [" +
                             detail::prompt_number(s.start[1]) + "], [" +
                             detail::prompt_number(s.start[2]) + "]]";
  }
  return v;
}

/// `text` with every `{{name}}` replaced by its value; prompt_error for an unknown name or an
/// unclosed `{{`.
inline std::string fill(std::string_view text, const prompt_values_map& values) {
  std::string out;
  out.reserve(text.size() + 512);
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t open = text.find("{{", i);
    if (open == std::string_view::npos) {
      out.append(text.substr(i));
      break;
    }
    out.append(text.substr(i, open - i));
    const std::size_t close = text.find("}}", open + 2);
    if (close == std::string_view::npos)
      throw prompt_error("prompt: '{{' at byte " + std::to_string(open) + " is never closed");
    std::string_view key = text.substr(open + 2, close - open - 2);
    while (!key.empty() && key.front() == ' ') key.remove_prefix(1);
    while (!key.empty() && key.back() == ' ') key.remove_suffix(1);
    const auto it = values.find(key);
    if (it == values.end()) {
      std::string known;
      for (const auto& [k, _] : values) known += (known.empty() ? "" : ", ") + k;
      throw prompt_error("prompt: unknown placeholder {{" + std::string(key) +
                         "}} (known: " + known + ")");
    }
    out += it->second;
    i = close + 2;
  }
  return out;
}

}  // namespace vernacopter::agent
