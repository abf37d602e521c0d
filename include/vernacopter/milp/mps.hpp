#pragma once
/// \file
/// MPS files: write_mps writes free MPS, read_mps reads free and fixed MPS.
///
/// What write_mps writes, section by section:
///   NAME name FREE      (CBC needs the FREE tag to read the fields by whitespace)
///   OBJSENSE MAX        (maximisation only; see write_options::portable)
///   ROWS                N for the objective, then E / L / G; a row with two finite bounds is a
///                       G (or L) row with a RANGES entry; a row with none is an N row
///   COLUMNS             integer and binary columns inside 'MARKER' 'INTORG' / 'INTEND' blocks;
///                       a column without entries gets a 0 objective entry so it exists
///   RHS                 the objective's entry is minus the offset (the convention of CPLEX,
///                       CBC, HiGHS; GLPK reads the opposite sign)
///   RANGES              R = upper − lower of ranged rows
///   BOUNDS              every bound that differs from [0, +inf), and both bounds of every
///                       integer column (readers default integer columns to [0, 1]); UP comes
///                       before LO so the "negative UP clears the lower bound" rule of some
///                       readers never applies
///   QUADOBJ             the upper triangle of Q, duplicates summed
///   ENDATA
/// Names are made MPS-safe (printable ASCII without spaces or quotes, not starting with '*' or
/// '$') and unique per namespace (rows, columns) by appending "_1", "_2", ...
///
/// What read_mps accepts beyond that: fixed-column format, OBJSENSE value on the header line or
/// the next one, OBJNAME, several RHS/RANGES/BOUNDS sets (the first is used, as by CPLEX),
/// QMATRIX (both triangles), bound types LO UP FX FR MI PL BV LI UI, values of magnitude ≥ 1e30
/// as infinity. Rules where readers disagree, chosen as CPLEX documents them: the first N row is
/// the objective and later N rows are free rows; integer columns inside markers that no BOUNDS
/// line mentions are [0, 1]; an UP bound below zero on a column whose lower bound was never set
/// makes the lower bound −inf.

#include <algorithm>
#include <cstddef>
#include <istream>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "file_text.hpp"
#include "model.hpp"
#include "ranges.hpp"

namespace vernacopter::milp {

/// Which field layout read_mps expects. automatic tries free MPS, then fixed MPS (whose names
/// may contain spaces), and reports the error of the attempt that got further.
enum class mps_format { automatic, free, fixed };

namespace detail {

/// Printable ASCII without spaces or quotes; '*' and '$' may not start a name (comment marks).
inline std::string mps_safe_name(std::string_view n) {
  std::string s;
  s.reserve(n.size());
  for (char c : n) {
    bool ok = c > ' ' && c < 127 && c != '\'' && c != '"';
    s.push_back(ok ? c : '_');
  }
  if (!s.empty() && (s.front() == '*' || s.front() == '$')) s.insert(s.begin(), '_');
  return s;
}

}  // namespace detail

/// Writes `m` as free MPS. Throws std::invalid_argument for what MPS cannot express: a row whose
/// lower bound exceeds its upper bound, a bound of +inf below or −inf above.
inline void write_mps(std::ostream& os, const model& m, const write_options& opt = {}) {
  using detail::format_number;
  const auto& vars = m.variables();
  const auto& rows = m.rows();
  const bool negate = opt.portable && m.sense() == objective_sense::maximize;
  const double sign = negate ? -1.0 : 1.0;
  const bool offset_column = opt.portable && m.objective_offset() != 0.0;

  detail::name_table col_names, row_names;
  std::vector<std::string> cname(vars.size()), rname(rows.size());
  for (std::size_t j = 0; j < vars.size(); ++j)
    cname[j] = col_names.unique(detail::mps_safe_name(vars[j].name), detail::numbered("C", j));
  for (std::size_t i = 0; i < rows.size(); ++i)
    rname[i] = row_names.unique(detail::mps_safe_name(rows[i].name), detail::numbered("R", i));
  const std::string obj = row_names.unique("obj", "obj");
  const std::string offset_name = offset_column ? col_names.unique("obj_offset", "") : "";

  // Row types, right-hand sides and ranges.
  struct row_text {
    char type;
    double rhs = 0.0;
    std::optional<double> range;
  };
  std::vector<row_text> rt(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double lo = rows[i].lower, hi = rows[i].upper;
    if (lo > hi || lo == inf || hi == -inf)
      throw std::invalid_argument("write_mps: row '" + rows[i].name +
                                  "' has bounds MPS cannot express");
    if (lo == -inf && hi == inf) {
      rt[i] = {'N', 0.0, std::nullopt};
    } else if (lo == hi) {
      rt[i] = {'E', lo, std::nullopt};
    } else if (lo == -inf) {
      rt[i] = {'L', hi, std::nullopt};
    } else if (hi == inf) {
      rt[i] = {'G', lo, std::nullopt};
    } else {
      // Prefer the form that reproduces both bounds exactly in floating point.
      const double r = hi - lo;
      rt[i] = lo + r == hi || hi - r != lo ? row_text{'G', lo, r} : row_text{'L', hi, r};
    }
  }

  // Column-wise entries.
  std::vector<std::vector<std::pair<int, double>>> entries(vars.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < rows[i].index.size(); ++k)
      entries.at(static_cast<std::size_t>(rows[i].index[k]))
          .emplace_back(static_cast<int>(i), rows[i].value[k]);

  os << "* written by vernacopter: " << rows.size() << " rows, " << vars.size() << " columns ("
     << m.num_integer() << " integer), " << m.num_nonzeros() << " nonzeros\n";
  if (negate)
    os << "* maximisation written as minimisation of the negated objective: the optimum of the\n"
          "* original model is minus the optimum of this file\n";
  if (offset_column)
    os << "* the objective offset is the cost of column " << offset_name << ", fixed at 1\n";
  std::string model_name = detail::mps_safe_name(m.name());
  os << "NAME " << (model_name.empty() ? "vernacopter" : model_name) << " FREE\n";
  if (m.sense() == objective_sense::maximize && !negate) os << "OBJSENSE\n    MAX\n";
  os << "ROWS\n N " << obj << '\n';
  for (std::size_t i = 0; i < rows.size(); ++i) os << ' ' << rt[i].type << ' ' << rname[i] << '\n';

  os << "COLUMNS\n";
  bool in_marker = false;
  int markers = 0;
  for (std::size_t j = 0; j < vars.size(); ++j) {
    const bool integral = vars[j].type != var_type::continuous;
    if (integral != in_marker) {
      os << " MARKER" << markers++ << " 'MARKER' " << (integral ? "'INTORG'" : "'INTEND'") << '\n';
      in_marker = integral;
    }
    const double c = sign * vars[j].objective;
    if (c != 0.0 || entries[j].empty())
      os << ' ' << cname[j] << ' ' << obj << ' ' << format_number(c) << '\n';
    for (auto [i, v] : entries[j])
      os << ' ' << cname[j] << ' ' << rname[static_cast<std::size_t>(i)] << ' ' << format_number(v)
         << '\n';
  }
  if (in_marker) os << " MARKER" << markers++ << " 'MARKER' 'INTEND'\n";
  if (offset_column)
    os << ' ' << offset_name << ' ' << obj << ' ' << format_number(sign * m.objective_offset())
       << '\n';

  bool header = false;
  auto section = [&](const char* name) {
    if (!header) os << name << '\n';
    header = true;
  };
  if (m.objective_offset() != 0.0 && !offset_column) {
    section("RHS");
    os << " RHS " << obj << ' ' << format_number(-sign * m.objective_offset()) << '\n';
  }
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rt[i].type != 'N' && rt[i].rhs != 0.0) {
      section("RHS");
      os << " RHS " << rname[i] << ' ' << format_number(rt[i].rhs) << '\n';
    }
  header = false;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rt[i].range) {
      section("RANGES");
      os << " RNG " << rname[i] << ' ' << format_number(*rt[i].range) << '\n';
    }

  header = false;
  auto bound = [&](const char* type, const std::string& name, std::optional<double> v) {
    section("BOUNDS");
    os << ' ' << type << " BND " << name;
    if (v) os << ' ' << format_number(*v);
    os << '\n';
  };
  for (std::size_t j = 0; j < vars.size(); ++j) {
    const auto& v = vars[j];
    const bool integral = v.type != var_type::continuous;
    if (v.lower == inf || v.upper == -inf)
      throw std::invalid_argument("write_mps: column '" + v.name + "' has an impossible bound");
    if (v.type == var_type::binary && v.lower == 0.0 && v.upper == 1.0) {
      bound("BV", cname[j], std::nullopt);
    } else if (v.lower == v.upper) {
      bound("FX", cname[j], v.lower);
    } else if (v.lower == -inf && v.upper == inf) {
      bound("FR", cname[j], std::nullopt);
    } else {
      if (v.lower == -inf) bound("MI", cname[j], std::nullopt);
      if (v.upper != inf) bound("UP", cname[j], v.upper);
      if (v.lower != -inf && (v.lower != 0.0 || v.upper < 0.0 || integral))
        bound("LO", cname[j], v.lower);
      if (v.upper == inf && integral) bound("PL", cname[j], std::nullopt);
    }
  }
  if (offset_column) bound("FX", offset_name, 1.0);

  if (m.has_quadratic()) {
    std::map<std::pair<int, int>, double> q;
    for (const auto& t : m.quadratic()) q[{t.i, t.j}] += t.value;
    os << "QUADOBJ\n";
    for (auto [ij, v] : q)
      if (v != 0.0)
        os << ' ' << cname.at(static_cast<std::size_t>(ij.first)) << ' '
           << cname.at(static_cast<std::size_t>(ij.second)) << ' ' << format_number(sign * v)
           << '\n';
  }
  os << "ENDATA\n";
}

namespace detail {

/// One pass of the MPS reader over lines already split from the input.
class mps_reader {
 public:
  mps_reader(const std::vector<std::string>& lines, bool fixed) : lines_(lines), fixed_(fixed) {}

  /// Line where the last parse stopped (for choosing between free and fixed attempts).
  int line() const { return line_; }
  /// What the parse accepted but doubts, in file order.
  const std::vector<file_warning>& warnings() const { return warnings_; }

  model parse() {
    enum class sec {
      none,
      name,
      objsense,
      objname,
      rows,
      columns,
      rhs,
      ranges,
      bounds,
      quadobj,
      qmatrix
    };
    sec s = sec::none;
    bool done = false;
    for (std::size_t n = 0; n < lines_.size() && !done; ++n) {
      line_ = static_cast<int>(n) + 1;
      std::string_view l = lines_[n];
      if (l.empty() || l.front() == '*') continue;
      if (l.find_first_not_of(" \t") == std::string_view::npos) continue;
      if (l.front() != ' ' && l.front() != '\t') {
        auto f = split(l);
        const std::string& key = f[0];
        if (s == sec::columns) end_integer_block();
        if (key == "NAME") {
          need(s == sec::none, "NAME must come first");
          if (fixed_) {
            name_ = l.size() > 14 ? trim(l.substr(14)) : (f.size() > 1 ? f[1] : "");
          } else {
            if (f.size() > 1 && f.back() == "FREE") f.pop_back();
            for (std::size_t k = 1; k < f.size(); ++k) name_ += (k > 1 ? " " : "") + f[k];
          }
          s = sec::name;
        } else if (key == "OBJSENSE" || key == "OBJSENS") {
          need(s <= sec::objname, "OBJSENSE must come before ROWS");
          s = sec::objsense;
          if (f.size() > 1) set_sense(f[1]);
        } else if (key == "OBJNAME") {
          need(s <= sec::objname, "OBJNAME must come before ROWS");
          s = sec::objname;
          if (f.size() > 1) objname_ = f[1];
        } else if (key == "ROWS") {
          need(s <= sec::objname, "ROWS section out of order");
          s = sec::rows;
        } else if (key == "COLUMNS") {
          need(s == sec::rows, "COLUMNS must follow ROWS");
          finish_rows();
          s = sec::columns;
        } else if (key == "RHS") {
          need(s == sec::columns, "RHS must follow COLUMNS");
          s = sec::rhs;
        } else if (key == "RANGES") {
          need(s == sec::columns || s == sec::rhs, "RANGES must follow COLUMNS or RHS");
          s = sec::ranges;
        } else if (key == "BOUNDS") {
          need(s >= sec::columns && s < sec::bounds, "BOUNDS out of order");
          s = sec::bounds;
        } else if (key == "QUADOBJ" || key == "QMATRIX") {
          need(s >= sec::columns && s < sec::quadobj, key + " out of order");
          s = key == "QUADOBJ" ? sec::quadobj : sec::qmatrix;
        } else if (key == "ENDATA") {
          need(s >= sec::columns, "ENDATA before COLUMNS");
          done = true;
        } else {
          fail("unsupported or unknown section '" + key + "'");
        }
        continue;
      }
      auto f = fields(l);
      switch (s) {
        case sec::objsense:
          set_sense(f.at(0));
          break;
        case sec::objname:
          objname_ = f.at(0);
          break;
        case sec::rows:
          add_row_line(f);
          break;
        case sec::columns:
          add_column_line(f);
          break;
        case sec::rhs:
          add_rhs_line(f);
          break;
        case sec::ranges:
          add_range_line(f);
          break;
        case sec::bounds:
          add_bound_line(f);
          break;
        case sec::quadobj:
        case sec::qmatrix:
          add_quad_line(f, s == sec::qmatrix);
          break;
        default:
          fail("data line outside a section");
      }
    }
    if (!done) {
      line_ = static_cast<int>(lines_.size()) + 1;
      fail("unexpected end of file: no ENDATA");
    }
    return build();
  }

 private:
  struct row_data {
    std::string name;
    char type = 'N';
    double rhs = 0.0;
    std::optional<double> range;
    std::vector<int> index;
    std::vector<double> value;
  };
  struct col_data {
    std::string name;
    bool integer = false, binary = false;
    double obj = 0.0, lower = 0.0, upper = inf;
    bool lower_set = false, bounded = false;
  };

  [[noreturn]] void fail(const std::string& msg) const { throw format_error(line_, msg); }
  void need(bool ok, const std::string& msg) const {
    if (!ok) fail(msg);
  }

  static std::string trim(std::string_view s) {
    auto b = s.find_first_not_of(" \t");
    if (b == std::string_view::npos) return "";
    auto e = s.find_last_not_of(" \t");
    return std::string(s.substr(b, e - b + 1));
  }
  static std::vector<std::string> split(std::string_view l) {
    std::vector<std::string> f;
    std::size_t i = 0;
    while (i < l.size()) {
      while (i < l.size() && (l[i] == ' ' || l[i] == '\t')) ++i;
      std::size_t b = i;
      while (i < l.size() && l[i] != ' ' && l[i] != '\t') ++i;
      if (i > b) f.emplace_back(l.substr(b, i - b));
    }
    return f;
  }
  /// Free MPS: whitespace-separated. Fixed MPS: columns 2-3, 5-12, 15-22, 25-36, 40-47, 50-61;
  /// the last field of each kind may run to the end of the line. Empty fields are dropped, as
  /// readers of fixed MPS do for blank set names.
  std::vector<std::string> fields(std::string_view l) const {
    if (!fixed_) return split(l);
    static constexpr std::size_t start[] = {1, 4, 14, 24, 39, 49};
    static constexpr std::size_t stop[] = {3, 12, 22, 36, 47, 61};
    std::vector<std::string> f;
    for (std::size_t k = 0; k < 6; ++k) {
      if (start[k] >= l.size()) break;
      std::string_view piece = l.substr(start[k], (k == 5 ? l.size() : stop[k]) - start[k]);
      std::string t = trim(piece);
      if (!t.empty()) f.push_back(std::move(t));
    }
    // A field that spilled past its columns (wide numbers) leaves text between fields.
    for (std::size_t k = 0; k + 1 < 6; ++k)
      if (stop[k] < l.size() && start[k + 1] > stop[k] &&
          trim(l.substr(stop[k], std::min(start[k + 1], l.size()) - stop[k])) != "")
        return split(l);
    return f;
  }

  double number(const std::string& t) const {
    auto v = parse_number(t);
    if (!v) fail("expected a number, found '" + t + "'");
    return *v;
  }
  void set_sense(const std::string& t) {
    if (t == "MAX" || t == "MAXIMIZE" || t == "MAXIMISE")
      sense_ = objective_sense::maximize;
    else if (t == "MIN" || t == "MINIMIZE" || t == "MINIMISE")
      sense_ = objective_sense::minimize;
    else
      fail("OBJSENSE must be MIN or MAX, found '" + t + "'");
  }

  void add_row_line(const std::vector<std::string>& f) {
    need(f.size() == 2, "a ROWS line is a type (N, E, L, G) and a name");
    const std::string& t = f[0];
    char type = t.size() == 1 ? t[0] : '?';
    if (type >= 'a' && type <= 'z') type = static_cast<char>(type - 'a' + 'A');
    need(type == 'N' || type == 'E' || type == 'L' || type == 'G',
         "row type must be N, E, L or G, found '" + t + "'");
    need(!row_index_.count(f[1]) && f[1] != objective_, "row '" + f[1] + "' defined twice");
    if (type == 'N' && objective_.empty() && (objname_.empty() || objname_ == f[1])) {
      objective_ = f[1];
      return;
    }
    row_index_.emplace(f[1], static_cast<int>(rows_.size()));
    row_data r;
    r.name = f[1];
    r.type = type;
    rows_.push_back(std::move(r));
  }
  void finish_rows() {
    if (!objname_.empty() && objective_ != objname_)
      fail("OBJNAME row '" + objname_ + "' is not an N row");
  }

  /// Row index of a name, -1 for the objective; `what` names the section for the message.
  int row_of(const std::string& n, const char* what) const {
    if (n == objective_ && !objective_.empty()) return -1;
    auto it = row_index_.find(n);
    if (it == row_index_.end()) fail(std::string("unknown row '") + n + "' in " + what);
    return it->second;
  }
  int col_of(const std::string& n, const char* what) const {
    auto it = col_index_.find(n);
    if (it == col_index_.end()) fail(std::string("unknown column '") + n + "' in " + what);
    return it->second;
  }

  /// Readers differ on a block that COLUMNS ends without 'INTEND' (all integer, or an error);
  /// we read it as integer and say so.
  void end_integer_block() {
    if (!integer_block_) return;
    warnings_.push_back(
        {intorg_line_, "the 'MARKER' 'INTORG' here is never closed by 'INTEND' before line " +
                           std::to_string(line_) + "; " +
                           std::to_string(cols_.size() - intorg_cols_) +
                           " columns after it are read as integer"});
    integer_block_ = false;
  }

  void add_column_line(const std::vector<std::string>& f) {
    if (f.size() == 3 && f[1] == "'MARKER'") {
      if (f[2] == "'INTORG'") {
        if (!integer_block_) intorg_line_ = line_, intorg_cols_ = cols_.size();
        integer_block_ = true;
      } else if (f[2] == "'INTEND'")
        integer_block_ = false;
      else
        fail("unknown marker '" + f[2] + "'");
      return;
    }
    need(f.size() == 3 || f.size() == 5,
         "a COLUMNS line is a column name and one or two (row, value) pairs");
    if (cols_.empty() || cols_.back().name != f[0]) {
      need(!col_index_.count(f[0]), "entries of column '" + f[0] + "' are not contiguous");
      col_index_.emplace(f[0], static_cast<int>(cols_.size()));
      cols_.push_back({f[0]});
      cols_.back().integer = integer_block_;
      col_rows_.clear();
    }
    const int j = static_cast<int>(cols_.size()) - 1;
    for (std::size_t k = 1; k + 1 < f.size(); k += 2) {
      const int i = row_of(f[k], "COLUMNS");
      // A second entry for the same row was summed silently; readers disagree on it.
      need(col_rows_.insert(i).second,
           "column '" + f[0] + "' has a second entry for row '" + f[k] + "'");
      const double v = number(f[k + 1]);
      if (!file_coefficient_in_range(v))  // ranges.hpp: inf or 1e308 here broke the solve
        fail(file_coefficient_message("column '" + f[0] + "', " +
                                          (i < 0 ? "objective" : "row '" + f[k] + "'") +
                                          ": coefficient",
                                      v));
      if (i < 0) {
        cols_.back().obj += v;
      } else {
        rows_[static_cast<std::size_t>(i)].index.push_back(j);
        rows_[static_cast<std::size_t>(i)].value.push_back(v);
      }
    }
  }

  /// Pairs of (row, value) after an optional set name; only the first set counts.
  template <class F>
  void pairs(const std::vector<std::string>& f, std::string& set, const char* what, F apply) {
    need(f.size() >= 2 && f.size() <= 5, std::string("malformed ") + what + " line");
    std::size_t first = f.size() % 2;  // odd: a set name leads
    std::string name = first ? f[0] : "";
    if (set.empty() && !set_seen_[what]) set = name, set_seen_[what] = true;
    if (name != set) return;
    for (std::size_t k = first; k + 1 < f.size(); k += 2)
      apply(row_of(f[k], what), number(f[k + 1]));
  }
  void add_rhs_line(const std::vector<std::string>& f) {
    pairs(f, rhs_set_, "RHS", [&](int i, double v) {
      if (i < 0) {
        // The objective's constant: one that saturates to infinity leaves no finite model.
        if (!file_coefficient_in_range(v))
          fail(file_coefficient_message("objective constant (RHS of the objective row)", v));
        offset_ = -v;
      } else
        rows_[static_cast<std::size_t>(i)].rhs = v;
    });
  }
  void add_range_line(const std::vector<std::string>& f) {
    pairs(f, range_set_, "RANGES", [&](int i, double v) {
      if (i >= 0) rows_[static_cast<std::size_t>(i)].range = v;
    });
  }

  void add_bound_line(const std::vector<std::string>& f) {
    need(f.size() >= 2 && f.size() <= 4, "malformed BOUNDS line");
    std::string type = f[0];
    for (char& c : type)
      if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    const bool valued =
        type == "UP" || type == "LO" || type == "FX" || type == "LI" || type == "UI";
    const bool bare = type == "FR" || type == "MI" || type == "PL" || type == "BV";
    if (!valued && !bare) fail("unsupported bound type '" + f[0] + "'");
    // Fields after the type: [set] column [value]. BV may carry an ignored value.
    std::string set, col;
    std::optional<std::string> value;
    if (valued) {
      need(f.size() >= 3, "bound " + type + " needs a value");
      if (f.size() == 4) set = f[1];
      col = f[f.size() - 2];
      value = f.back();
    } else if (f.size() == 4 || (f.size() == 3 && col_index_.count(f[2]))) {
      set = f[1];
      col = f[2];
    } else {
      col = f[1];
    }
    if (bound_set_.empty() && !set_seen_["BOUNDS"]) bound_set_ = set, set_seen_["BOUNDS"] = true;
    if (set != bound_set_) return;
    auto& c = cols_[static_cast<std::size_t>(col_of(col, "BOUNDS"))];
    c.bounded = true;
    const double v = value ? infinity_clamp(number(*value)) : 0.0;
    if (type == "UP" || type == "UI") {
      if (v < 0.0 && c.lower == 0.0 && !c.lower_set) c.lower = -inf;
      c.upper = v;
    } else if (type == "LO" || type == "LI") {
      c.lower = v;
      c.lower_set = true;
    } else if (type == "FX") {
      c.lower = c.upper = v;
      c.lower_set = true;
    } else if (type == "FR") {
      c.lower = -inf, c.upper = inf;
      c.lower_set = true;
    } else if (type == "MI") {
      c.lower = -inf;
      c.lower_set = true;
    } else if (type == "PL") {
      c.upper = inf;
    } else {  // BV
      c.binary = true;
      c.lower = 0.0, c.upper = 1.0;
      c.lower_set = true;
    }
    if (type == "LI" || type == "UI") c.integer = true;
  }

  void add_quad_line(const std::vector<std::string>& f, bool full) {
    need(f.size() == 3, "a quadratic line is two column names and a value");
    int i = col_of(f[0], full ? "QMATRIX" : "QUADOBJ"),
        j = col_of(f[1], full ? "QMATRIX" : "QUADOBJ");
    double v = number(f[2]);
    if (!file_coefficient_in_range(v)) fail(file_coefficient_message("quadratic coefficient", v));
    // QMATRIX lists both triangles: average the pair into the upper-triangle entry.
    if (full && i != j) v *= 0.5;
    quad_.push_back({std::min(i, j), std::max(i, j), v});
  }

  model build() {
    model m(name_);
    m.set_sense(sense_);
    m.set_objective_offset(offset_);
    for (auto& c : cols_) {
      double lo = c.lower, hi = c.upper;
      if (c.integer && !c.binary && !c.bounded) lo = 0.0, hi = 1.0;
      var_type t = c.binary    ? var_type::binary
                   : c.integer ? var_type::integer
                               : var_type::continuous;
      m.add_variable(c.name, t, lo, hi, c.obj);
    }
    for (auto& r : rows_) {
      double lo = -inf, hi = inf, rhs = infinity_clamp(r.rhs);
      switch (r.type) {
        case 'E':
          lo = hi = rhs;
          break;
        case 'L':
          hi = rhs;
          break;
        case 'G':
          lo = rhs;
          break;
        default:
          break;  // N: a free row
      }
      if (r.range && r.type != 'N') {
        const double R = *r.range;
        if (r.type == 'G') hi = rhs + std::abs(R);
        if (r.type == 'L') lo = rhs - std::abs(R);
        if (r.type == 'E') (R >= 0 ? hi : lo) = rhs + R;
      }
      m.add_row(r.name, lo, hi, r.index, r.value);
    }
    for (auto& q : quad_) m.add_quadratic(q.i, q.j, q.value);
    return m;
  }

  const std::vector<std::string>& lines_;
  bool fixed_;
  int line_ = 0;
  std::string name_, objname_, objective_;
  objective_sense sense_ = objective_sense::minimize;
  double offset_ = 0.0;
  std::vector<row_data> rows_;
  std::vector<col_data> cols_;
  std::unordered_map<std::string, int> row_index_, col_index_;
  std::vector<quadratic_term> quad_;
  bool integer_block_ = false;
  int intorg_line_ = 0;          ///< where the open integer block began
  std::size_t intorg_cols_ = 0;  ///< columns before it
  std::vector<file_warning> warnings_;
  std::unordered_set<int> col_rows_;  ///< rows (-1: objective) of the current column's entries
  std::string rhs_set_, range_set_, bound_set_;
  std::map<std::string, bool> set_seen_;
};

inline std::vector<std::string> read_lines(std::istream& is) {
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(is, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(std::move(l));
  }
  return lines;
}

}  // namespace detail

/// Reads a free or fixed MPS model. Throws format_error naming the line of the first problem.
/// With `warnings`, appends what it accepted but doubts.
inline model read_mps(std::istream& is, mps_format format = mps_format::automatic,
                      std::vector<file_warning>* warnings = nullptr) {
  const auto lines = detail::read_lines(is);
  auto read = [&](bool fixed) {
    detail::mps_reader reader(lines, fixed);
    model m = reader.parse();
    if (warnings)
      warnings->insert(warnings->end(), reader.warnings().begin(), reader.warnings().end());
    return m;
  };
  if (format != mps_format::automatic) return read(format == mps_format::fixed);
  try {
    return read(false);
  } catch (const format_error& free_error) {
    try {
      return read(true);
    } catch (const format_error& fixed_error) {
      if (fixed_error.line() > free_error.line()) throw;
      throw free_error;
    }
  }
}

}  // namespace vernacopter::milp
