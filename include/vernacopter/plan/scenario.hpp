#pragma once
/// \file
/// Scenarios: the scene (named boxes with roles), the start state, the horizon and the
/// vehicle limits of one planning problem, read from a JSON file such as
/// share/scenarios/treasure_hunt.json.
///
///     plan::scenario s = plan::load_scenario(plan::find_scenario("treasure_hunt", dirs));
///     int N = s.steps();                        // floor(T / dt): 100 for 70 s at 0.7 s
///     const stl::box& key = s.box("door_key");
///     stl::formula f = stl::parse(text, s.scene());   // names resolve against the objects
///
/// The file format (keys other than these are errors, so a typo never goes unnoticed):
///
///     {
///       "name": "treasure_hunt",              required, an identifier
///       "title": "...",                       optional, defaults to name
///       "command": "...",                     optional, the task in words
///       "start": [x, y, z],                   required, inside the workspace
///       "start_velocity": [vx, vy, vz],       optional, zero by default, |v_i| <= max_speed
///       "horizon_s": 70.0,                    required, seconds, > 0
///       "dt": 0.7,                            required, seconds, > 0, at most horizon_s;
///                                             N = floor(horizon_s / dt) <= max_steps (10,000)
///       "max_speed": 0.5,                     required, per axis, m/s, > 0
///       "max_acceleration": 10.0,             required, per axis, m/s², > 0
///       "workspace": [xmin, xmax, ymin, ymax, zmin, zmax],   required
///       "objects": [ {"name": "door_key", "role": "key", "box": [6 numbers]}, ... ]
///     }
///
/// Roles: goal (to be reached), obstacle (never entered), key (reached before any goal),
/// door (not entered before the key), bounds (never left). Object names are identifiers
/// (letters, digits, underscores, not starting with a digit) because specs name them, and
/// unique. Object order is kept: the path analyzer and the prompts list objects in it.
///
/// Every malformed input is a `scenario_error` whose message names the origin and the key
/// path of the offending value, e.g. `bad.json: objects[3].box: y min 2 exceeds y max 1`.
///
/// Bounds: N is at most max_steps (10,000 steps: the planning MILP grows linearly in N, and
/// 1.4 million steps took 5 GB); a scenario file is at most max_scenario_bytes (1 MiB) and is
/// read no further (io/bounded_read.hpp).
///
/// This header depends on nlohmann/json; stl.hpp does not include it.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "../io/bounded_read.hpp"
#include "../stl/box.hpp"
#include "../stl/scene.hpp"

namespace vernacopter::plan {

/// A scenario file that cannot be read or does not describe a valid scenario.
class scenario_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The largest N = floor(horizon_s / dt) a scenario file may ask for (see the file comment).
inline constexpr int max_steps = 10'000;
/// The largest scenario file read.
inline constexpr std::size_t max_scenario_bytes = std::size_t(1) << 20;

/// What a box means for the task checks (task_check.hpp) and the prompts.
enum class role { goal, obstacle, key, door, bounds };

inline constexpr std::array<std::string_view, 5> role_names{"goal", "obstacle", "key", "door",
                                                            "bounds"};

constexpr std::string_view to_string(role r) {
  return role_names[static_cast<std::size_t>(r)];
}

/// The role called `name`, if there is one.
constexpr std::optional<role> parse_role(std::string_view name) {
  for (std::size_t i = 0; i < role_names.size(); ++i)
    if (role_names[i] == name) return static_cast<role>(i);
  return std::nullopt;
}

struct object {
  std::string name;
  plan::role role = role::obstacle;
  stl::box box;
  friend bool operator==(const object&, const object&) = default;
};

struct scenario {
  std::string name;
  std::string title;
  std::string command;  ///< the task as a person would say it
  std::array<double, 3> start{};
  std::array<double, 3> start_velocity{};
  double horizon_seconds = 0.0;
  double dt = 0.0;
  double max_speed = 0.0;         ///< per axis, m/s
  double max_acceleration = 0.0;  ///< per axis, m/s²
  stl::box workspace;             ///< positions stay inside (the floor is workspace.zmin)
  std::vector<object> objects;    ///< in file order

  /// N = floor(T / dt), the number of steps; samples are k = 0..N. The 1e-9 slack makes
  /// 70 / 0.7 (which is 100.00000000000001 or 99.99999999999999 in binary) give 100.
  int steps() const {
    const double n = std::floor(horizon_seconds / dt + 1e-9);
    return n < 1e9 ? static_cast<int>(n) : 1'000'000'000;  // no overflow for code-built ones
  }

  /// The object called `n`, or null.
  const object* find(std::string_view n) const {
    for (const auto& o : objects)
      if (o.name == n) return &o;
    return nullptr;
  }

  /// The box of the object called `n`; a scenario_error listing the names if there is none.
  const stl::box& box(std::string_view n) const {
    if (const object* o = find(n)) return o->box;
    std::string msg = "scenario '" + name + "' has no object '" + std::string(n) + "'; objects:";
    for (const auto& o : objects) msg.append(" ").append(o.name);
    throw scenario_error(msg);
  }

  /// The objects as an ordered name → box list (the form the spec parser's scene takes).
  std::vector<std::pair<std::string, stl::box>> boxes() const {
    std::vector<std::pair<std::string, stl::box>> out;
    out.reserve(objects.size());
    for (const auto& o : objects) out.emplace_back(o.name, o.box);
    return out;
  }

  /// The objects as the spec parser's scene (stl/scene.hpp): names, boxes, file order.
  stl::scene scene() const {
    stl::scene out;
    for (const auto& o : objects) out.add(o.name, o.box);
    return out;
  }

  /// The objects with role `r`, in file order.
  std::vector<const object*> with_role(role r) const {
    std::vector<const object*> out;
    for (const auto& o : objects)
      if (o.role == r) out.push_back(&o);
    return out;
  }

  friend bool operator==(const scenario&, const scenario&) = default;
};

namespace detail {

inline std::string format_number(double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// `s` for a message: control characters as \xNN (a NUL cut the message off at the name).
inline std::string printable(std::string_view s) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F)
      out.append("\\x").append(1, hex[u >> 4]).append(1, hex[u & 15]);
    else
      out += c;
  }
  return out;
}

inline bool is_identifier(std::string_view s) {
  if (s.empty()) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(s.front())) return false;
  return std::all_of(s.begin(), s.end(),
                     [&](char c) { return alpha(c) || (c >= '0' && c <= '9'); });
}

/// Reads the JSON value tree, remembering where it is so that every error says so.
class scenario_reader {
 public:
  explicit scenario_reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw scenario_error(origin_ + ": " + (path.empty() ? "" : path + ": ") + what);
  }

  static std::string type_name(const nlohmann::json& j) { return j.type_name(); }

  const nlohmann::json& member(const nlohmann::json& obj, const std::string& path,
                               const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing key '") + key + "'");
    return *it;
  }

  void only_keys(const nlohmann::json& obj, const std::string& path,
                 std::initializer_list<std::string_view> allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(path, "unknown key '" + printable(it.key()) + "' (expected one of: " + list + ")");
      }
  }

  double number(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number, found " + type_name(j));
    double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "expected a finite number");
    return v;
  }

  double positive(const nlohmann::json& j, const std::string& path) const {
    double v = number(j, path);
    if (!(v > 0)) fail(path, "must be positive, got " + format_number(v));
    return v;
  }

  std::string text(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, found " + type_name(j));
    return j.get<std::string>();
  }

  template <std::size_t N>
  std::array<double, N> numbers(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_array())
      fail(path, "expected an array of " + std::to_string(N) + " numbers, found " + type_name(j));
    if (j.size() != N)
      fail(path, "expected " + std::to_string(N) + " numbers, found " + std::to_string(j.size()));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = number(j[i], path + "[" + std::to_string(i) + "]");
    return out;
  }

  stl::box box(const nlohmann::json& j, const std::string& path) const {
    auto v = numbers<6>(j, path);
    static constexpr std::array<char, 3> axis{'x', 'y', 'z'};
    for (std::size_t a = 0; a < 3; ++a)
      if (v[2 * a] > v[2 * a + 1])
        fail(path, std::string(1, axis[a]) + " min " + format_number(v[2 * a]) + " exceeds " +
                       std::string(1, axis[a]) + " max " + format_number(v[2 * a + 1]));
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
  }

  scenario read(const nlohmann::json& root) const {
    if (!root.is_object())
      fail("", "expected a JSON object at the top level, found " + type_name(root));
    only_keys(root, "",
              {"name", "title", "command", "start", "start_velocity", "horizon_s", "dt",
               "max_speed", "max_acceleration", "workspace", "objects"});
    scenario s;
    s.name = text(member(root, "", "name"), "name");
    if (!is_identifier(s.name)) fail("name", "'" + printable(s.name) + "' is not an identifier");
    s.title = root.contains("title") ? text(root["title"], "title") : s.name;
    s.command = root.contains("command") ? text(root["command"], "command") : "";
    s.start = numbers<3>(member(root, "", "start"), "start");
    if (root.contains("start_velocity"))
      s.start_velocity = numbers<3>(root["start_velocity"], "start_velocity");
    s.horizon_seconds = positive(member(root, "", "horizon_s"), "horizon_s");
    s.dt = positive(member(root, "", "dt"), "dt");
    // Before the "no step fits" test: 1e-300 or 1e308 overflowed steps() into a false message.
    if (const double n = s.horizon_seconds / s.dt; !(n < max_steps + 1.0 - 1e-9))
      fail("dt", "horizon_s / dt = " + format_number(n) + " steps, more than the limit of " +
                     std::to_string(max_steps) + " (use a larger dt or a shorter horizon)");
    if (s.steps() < 1)
      fail("dt", "dt " + format_number(s.dt) + " exceeds the horizon " +
                     format_number(s.horizon_seconds) + " s: no step fits");
    s.max_speed = positive(member(root, "", "max_speed"), "max_speed");
    s.max_acceleration = positive(member(root, "", "max_acceleration"), "max_acceleration");
    s.workspace = box(member(root, "", "workspace"), "workspace");
    if (!s.workspace.contains(s.start[0], s.start[1], s.start[2]))
      fail("start", "the start position lies outside the workspace");
    for (std::size_t i = 0; i < 3; ++i)
      if (std::abs(s.start_velocity[i]) > s.max_speed)
        fail("start_velocity[" + std::to_string(i) + "]",
             "speed " + format_number(s.start_velocity[i]) + " exceeds max_speed " +
                 format_number(s.max_speed));

    const auto& objs = member(root, "", "objects");
    if (!objs.is_array()) fail("objects", "expected an array, found " + type_name(objs));
    for (std::size_t i = 0; i < objs.size(); ++i) {
      const std::string path = "objects[" + std::to_string(i) + "]";
      const auto& o = objs[i];
      if (!o.is_object()) fail(path, "expected an object, found " + type_name(o));
      only_keys(o, path, {"name", "role", "box"});
      object obj;
      obj.name = text(member(o, path, "name"), path + ".name");
      if (!is_identifier(obj.name))
        fail(path + ".name", "'" + printable(obj.name) +
                                 "' is not an identifier (letters, digits, underscores; "
                                 "specs refer to objects by name)");
      if (s.find(obj.name)) fail(path + ".name", "duplicate object name '" + obj.name + "'");
      std::string r = text(member(o, path, "role"), path + ".role");
      auto parsed = parse_role(r);
      if (!parsed) {
        std::string list;
        for (auto n : role_names) list += (list.empty() ? "" : ", ") + std::string(n);
        fail(path + ".role", "unknown role '" + printable(r) + "' (expected one of: " + list + ")");
      }
      obj.role = *parsed;
      obj.box = box(member(o, path, "box"), path + ".box");
      s.objects.push_back(std::move(obj));
    }
    return s;
  }

 private:
  std::string origin_;
};

/// "line L, column C" of a byte offset, for JSON syntax errors.
inline std::string line_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, col = 1;
    else
      ++col;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

}  // namespace detail

/// Parses the scenario in `json`; `origin` (a file name, say) prefixes every error message.
inline scenario parse_scenario(std::string_view json, std::string_view origin = "scenario") {
  nlohmann::json root;
  // The keys of the objects being read, innermost last: a repeated key is an error (the
  // parser kept the last value silently, so `"dt": 0.7, ..., "dt": 7` went unnoticed).
  std::vector<std::vector<std::string>> open_keys;
  auto no_repeats = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using ev = nlohmann::json::parse_event_t;
    if (event == ev::object_start) open_keys.emplace_back();
    if (event == ev::object_end && !open_keys.empty()) open_keys.pop_back();
    if (event == ev::key && !open_keys.empty()) {
      auto& keys = open_keys.back();
      const std::string k = parsed.get<std::string>();
      if (std::find(keys.begin(), keys.end(), k) != keys.end())
        throw scenario_error(std::string(origin) + ": duplicate key '" + detail::printable(k) +
                             "' in one object");
      keys.push_back(k);
    }
    return true;
  };
  try {
    root = nlohmann::json::parse(json.begin(), json.end(), no_repeats);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is one past the offending character.
    std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw scenario_error(std::string(origin) + ": invalid JSON at " +
                         detail::line_column(json, at) + ": " + what);
  } catch (const nlohmann::json::exception& e) {
    // Numbers out of double range are rejected by the parser itself.
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw scenario_error(std::string(origin) + ": invalid JSON: " + what);
  }
  return detail::scenario_reader(std::string(origin)).read(root);
}

/// Reads and parses a scenario file.
inline scenario load_scenario(const std::filesystem::path& file) {
  std::string text;
  try {
    text = io::read_bounded_file(file, max_scenario_bytes, "scenario file");
  } catch (const io::read_error& e) {
    throw scenario_error(e.what());
  }
  return parse_scenario(text, file.string());
}

/// The scenario names (file stems of *.json) in `dirs`, sorted, without repeats.
inline std::vector<std::string> available_scenarios(std::span<const std::filesystem::path> dirs) {
  std::vector<std::string> names;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(d, ec)) continue;
    for (const auto& e : std::filesystem::directory_iterator(d, ec))
      if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

/// Resolves a scenario argument. Something that looks like a file (contains a path separator
/// or ends in .json) must exist as given; a bare name such as `treasure_hunt` is looked up as
/// `<dir>/treasure_hunt.json` in `search_dirs`, first match wins, and if none matches the
/// error lists the names that do exist.
inline std::filesystem::path find_scenario(std::string_view name_or_file,
                                           std::span<const std::filesystem::path> search_dirs) {
  const std::filesystem::path arg{std::string(name_or_file)};
  std::error_code ec;
  const bool looks_like_file =
      name_or_file.find('/') != std::string_view::npos || arg.extension() == ".json";
  if (looks_like_file) {
    if (std::filesystem::is_regular_file(arg, ec)) return arg;
    // Say what it is instead: a directory, a device, a symlink loop are not "no such file".
    const auto st = std::filesystem::status(arg, ec);
    if (ec && st.type() != std::filesystem::file_type::not_found)
      throw scenario_error(std::string(name_or_file) +
                           ": cannot open the scenario file: " + ec.message());
    if (st.type() == std::filesystem::file_type::directory)
      throw scenario_error(std::string(name_or_file) + ": is a directory, not a scenario file");
    if (std::filesystem::exists(st)) return arg;  // a pipe or device: the bounded read decides
    throw scenario_error(std::string(name_or_file) + ": no such scenario file");
  }
  if (name_or_file.empty()) throw scenario_error("empty scenario name");
  for (const auto& d : search_dirs) {
    auto candidate = d / (std::string(name_or_file) + ".json");
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  // A file in the working directory named exactly so (without .json) still counts.
  if (std::filesystem::is_regular_file(arg, ec)) return arg;
  // Built piecewise: g++ 12 warns falsely (-Wrestrict) on a chain of + here.
  std::string msg = "unknown scenario '";
  msg += name_or_file;
  msg += '\'';
  auto names = available_scenarios(search_dirs);
  if (names.empty()) {
    msg += "; no scenarios found in";
    for (const auto& d : search_dirs) msg.append(" ").append(d.string());
  } else {
    msg += "; available:";
    for (const auto& n : names) msg.append(" ").append(n);
  }
  throw scenario_error(msg);
}

}  // namespace vernacopter::plan
