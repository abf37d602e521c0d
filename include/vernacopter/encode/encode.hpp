#pragma once
/// \file
/// STL → MILP: adds the constraints "ρ(φ, 0) ≥ rho_min" for a trajectory already in the model
/// (model/double_integrator.hpp), by big-M with every M computed from the column bounds.
///
///     milp::model m;
///     auto vars = model::add_dynamics(m, di);
///     encode::stats s = encode::encode(m, spec, vars);            // s.binaries, s.rows, ...
///     static_assert(encode::encoding_size(spec, 35).binaries == 1260);  // same count, no model
///
/// The formula is put in negation normal form first (stl::to_nnf), so only monotone nodes
/// are encoded; requirement.hpp describes the encoding node by node, choice.hpp the binaries,
/// bigm.hpp the rows that carry an M, segment.hpp the segment-safe `always`.
///
/// Figures for the paper's specs (from encoding_size; tests/encode/encode.cpp checks them):
///   reach-avoid, F[0,35] inside(goal) ∧ ⋀_{7 obstacles} G[0,35] outside(o), N = 35:
///     standard 1260 binaries, logarithmic 741; stlpy's one binary per predicate and step 1728.
///   treasure hunt (see the test), N = 100: standard 3247, logarithmic 1823; stlpy 4248.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "../milp/model.hpp"
#include "../model/double_integrator.hpp"
#include "../stl/measure.hpp"
#include "../stl/nnf.hpp"
#include "bigm.hpp"
#include "bounds.hpp"
#include "options.hpp"
#include "requirement.hpp"

namespace vernacopter::encode {

namespace detail {

/// Counts what the walk would add; usable in constexpr.
struct counting_sink {
  stats st;
  int next_column = 0;

  constexpr int binary(const char*) {
    ++st.binaries;
    return next_column++;
  }
  constexpr int continuous(const char*, double, double) {
    ++st.continuous;
    return next_column++;
  }
  template <class Fill>
  constexpr void row(const char*, double, double, Fill&&) {
    ++st.rows;
  }
  constexpr void predicate_row(const stl::predicate&, int, const activation&) { ++st.rows; }
};

/// Adds to a model.
class model_sink {
 public:
  model_sink(milp::model& m, const model::trajectory_vars& vars) : m_(m), vars_(vars) {}

  stats st;
  required_robustness r;
  int extra_from = 1 << 30;  ///< options::extra_from, extra
  double extra = 0.0;

  int binary(const char* tag) {
    ++st.binaries;
    return m_.add_binary(name(tag, m_.num_variables()));
  }
  int continuous(const char* tag, double lo, double hi) {
    ++st.continuous;
    return m_.add_continuous(name(tag, m_.num_variables()), lo, hi);
  }
  template <class Fill>
  void row(const char* tag, double lo, double hi, Fill&& fill) {
    milp::linear_expr e;
    fill(e);
    m_.add_row(name(tag, m_.num_rows()), lo, e, hi);
    ++st.rows;
  }
  void predicate_row(const stl::predicate& p, int k, const activation& act) {
    std::string label = name("stl_k", k);
    label += '_';
    label += std::to_string(m_.num_rows());
    required_robustness rk = r;
    if (k >= extra_from && rk.column < 0) rk.lo += extra, rk.hi += extra;
    const double M = add_predicate_row(m_, std::move(label), p, k,
                                       vars_.state[static_cast<std::size_t>(k)], act, rk);
    st.largest_big_m = std::max(st.largest_big_m, M);
    ++st.rows;
  }

 private:
  static std::string name(const char* tag, int i) {
    std::string s(tag);
    s += std::to_string(i);
    return s;
  }
  milp::model& m_;
  const model::trajectory_vars& vars_;
};

[[noreturn]] inline void throw_horizon(int horizon, int steps) {
  throw std::invalid_argument("encode: the formula's horizon is " + std::to_string(horizon) +
                              " steps but the trajectory has only " + std::to_string(steps) +
                              " (samples k = 0.." + std::to_string(steps) +
                              "); lengthen the plan or shorten the formula's windows");
}

}  // namespace detail

/// Adds ρ(φ, 0) ≥ rho_min (or ≥ r ≥ rho_min with the robustness column) for the trajectory
/// `vars`. Throws std::invalid_argument if φ's horizon exceeds vars.steps, or if an M would be
/// infinite because a column is unbounded.
template <stl::formula_expr F>
stats encode(milp::model& m, const F& phi, const model::trajectory_vars& vars,
             const options& opt = {}) {
  const auto f = stl::to_nnf(phi);
  const int h = stl::horizon(f);
  if (h > vars.steps) detail::throw_horizon(h, vars.steps);
  if (static_cast<int>(vars.state.size()) != vars.steps + 1)
    throw std::invalid_argument("encode: trajectory_vars has " + std::to_string(vars.state.size()) +
                                " samples for " + std::to_string(vars.steps) + " steps");
  detail::model_sink sink(m, vars);
  sink.r = {-1, opt.rho_min, opt.rho_min};
  if (opt.extra > 0) sink.extra_from = opt.extra_from, sink.extra = opt.extra;
  if (opt.robustness_variable) {
    // ρ(φ, 0) is at most its interval bound, and cannot usefully exceed every predicate's
    // bound (only a constant "true" would); the tighter this is, the smaller every M.
    const robustness_bounds b = bound_robustness(f, m, vars);
    double hi =
        std::min(b.hi.front(), std::isfinite(b.predicate_cap) ? b.predicate_cap : b.hi.front());
    if (!(hi >= opt.rho_min)) hi = opt.rho_min;
    sink.r.column = sink.continuous("rho", opt.rho_min, hi);
    sink.r.hi = hi;
    sink.st.robustness_column = sink.r.column;
  }
  walker<detail::model_sink> w(sink, opt);
  w.require(f, 0, activation{});
  return sink.st;
}

/// What encode(m, φ, vars, opt) adds for vars.steps == steps: binaries, continuous columns and
/// rows (robustness_column and largest_big_m stay at their defaults). constexpr for
/// compile-time formulas.
template <stl::formula_expr F>
constexpr stats encoding_size(const F& phi, int steps, const options& opt = {}) {
  const auto f = stl::to_nnf(phi);
  const int h = stl::horizon(f);
  if (h > steps) detail::throw_horizon(h, steps);
  detail::counting_sink sink;
  if (opt.robustness_variable) sink.continuous("rho", 0.0, 0.0);
  walker<detail::counting_sink> w(sink, opt);
  w.require(f, 0, activation{});
  return sink.st;
}

}  // namespace vernacopter::encode
