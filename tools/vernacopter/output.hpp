#pragma once
// How every subcommand writes numbers and JSON: numbers for people with six significant digits
// (files and JSON keep full precision), JSON with invalid UTF-8 replaced (input is echoed in
// messages, and a stray byte must never make the answer unprintable), NaN and infinities as
// null, and --json usage errors as an object too.

#include <charconv>
#include <cmath>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/io/json.hpp>
#include <vernacopter/io/redact.hpp>

namespace vernacopter::cli {

/// `v` for a person: %g-style with `significant` digits ("0.7", "1.23457e+06", "nan").
inline std::string number(double v, int significant = 6) {
  char buf[48];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, significant);
  return std::string(buf, res.ptr);
}

using io::dump;  // JSON text, invalid UTF-8 replaced
using io::num;   // a JSON number, null for NaN and infinities

/// Writes `j` (indented) to `file`; false, with the reason on stderr, when that fails.
inline bool write_json_file(std::string_view command, const std::string& file,
                            const nlohmann::json& j) {
  io::output_file f(file);
  f << dump(j, 1) << '\n';
  if (f.close()) return true;
  std::cerr << "vernacopter " << command << ": cannot write " << file << '\n';
  return false;
}

/// The files a command writes once its result is known. A file that cannot be written is said on
/// stderr and kept (the JSON's output_errors, exit 2), and the result is printed all the same.
class output_files {
 public:
  explicit output_files(std::string_view command) : command_(command) {}

  /// Runs `write(file)` when `file` is given; `option` (--svg) names it in "svg written to F",
  /// or is empty for a file that is not announced.
  template <class Write>
  void write(const std::optional<std::string>& file, std::string_view option, Write&& write) {
    if (!file) return;
    try {
      write(*file);
      if (!option.empty()) written_.emplace_back(option.substr(2), *file);
    } catch (const std::exception& e) {
      std::cerr << "vernacopter " << command_ << ": " << e.what() << '\n';
      errors_.emplace_back(e.what());
    }
  }
  bool failed() const { return !errors_.empty(); }
  void add_errors_to(nlohmann::json& j) const {
    if (failed()) j["output_errors"] = errors_;
  }
  void print_written(std::ostream& os) const {
    for (const auto& [what, file] : written_) os << what << " written to " << file << '\n';
  }

 private:
  std::string command_;
  std::vector<std::pair<std::string, std::string>> written_;
  std::vector<std::string> errors_;
};

}  // namespace vernacopter::cli
