#pragma once
/// \file
/// Scenario files: `parse_scenario` and `load_scenario` read the JSON format documented in
/// scenario.hpp, checking every value; `find_scenario` resolves a name such as `treasure_hunt`
/// against search directories. Files are read only up to max_scenario_bytes (scenario.hpp).
/// Needs nlohmann/json (CMake target vernacopter::json).

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "../io/bounded_read.hpp"
#include "../text/identifier.hpp"
#include "../text/number.hpp"
#include "scenario.hpp"

namespace vernacopter::mission {

namespace detail {

using text::format_number;
using text::is_identifier;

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

  /// A number of magnitude at most `limit` (what the planning model can represent).
  double at_most(double v, const std::string& path, double limit, const char* unit) const {
    if (std::abs(v) > limit)
      fail(path, format_number(v) + " is out of range: at most " + format_number(limit) + " " +
                     unit +
                     " in magnitude, what the planning model can represent (see "
                     "scenario.hpp)");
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
  template <std::size_t N>
  std::array<double, N> coordinates(const nlohmann::json& j, const std::string& path) const {
    auto v = numbers<N>(j, path);
    for (std::size_t i = 0; i < N; ++i)
      at_most(v[i], path + "[" + std::to_string(i) + "]", max_coordinate, "m");
    return v;
  }

  stl::box box(const nlohmann::json& j, const std::string& path) const {
    auto v = coordinates<6>(j, path);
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
    s.start = coordinates<3>(member(root, "", "start"), "start");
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
    s.max_speed = at_most(positive(member(root, "", "max_speed"), "max_speed"), "max_speed",
                          max_vehicle_limit, "m/s");
    s.max_acceleration = at_most(positive(member(root, "", "max_acceleration"), "max_acceleration"),
                                 "max_acceleration", max_vehicle_limit, "m/s²");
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
      only_keys(o, path, {"name", "role", "box", "aliases"});
      object obj;
      // The name, then the aliases: each an identifier that names no other object.
      auto check_name = [&](const std::string& n, const std::string& where) {
        if (!is_identifier(n))
          fail(where, "'" + printable(n) +
                          "' is not an identifier (letters, digits, underscores; specs refer "
                          "to objects by name)");
        if (s.find(n) || obj.answers_to(n)) fail(where, "duplicate object name '" + n + "'");
      };
      const std::string name = text(member(o, path, "name"), path + ".name");
      check_name(name, path + ".name");
      obj.name = name;
      if (o.contains("aliases")) {
        const auto& as = o["aliases"];
        if (!as.is_array()) fail(path + ".aliases", "expected an array, found " + type_name(as));
        for (std::size_t k = 0; k < as.size(); ++k) {
          const std::string where = path + ".aliases[" + std::to_string(k) + "]";
          std::string alias = text(as[k], where);
          check_name(alias, where);
          obj.aliases.push_back(std::move(alias));
        }
      }
      std::string r = text(member(o, path, "role"), path + ".role");
      auto parsed = parse_role(r);
      if (!parsed)
        fail(path + ".role", "unknown role '" + printable(r) +
                                 "' (expected one of: " + text::joined_names(role_names) + ")");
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

/// Reads and parses a scenario file; the file's text goes to `contents` when given.
inline scenario load_scenario(const std::filesystem::path& file, std::string* contents = nullptr) {
  std::string text;
  try {
    text = io::read_bounded_file(file, max_scenario_bytes, "scenario file");
  } catch (const io::read_error& e) {
    throw scenario_error(e.what());
  }
  scenario s = parse_scenario(text, file.string());
  if (contents) *contents = std::move(text);
  return s;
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
    if (std::filesystem::exists(st)) return arg;  // a pipe or device: the read refuses it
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

}  // namespace vernacopter::mission
