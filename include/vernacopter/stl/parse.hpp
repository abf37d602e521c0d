#pragma once
/// \file
/// `parse`: specification text to `formula`. This is the bridge from a language model's reply
/// to the planner, so it reads two syntaxes and explains every rejection precisely; it never
/// executes anything.
///
///     stl::scene s = ...;  // goal, obstacle1, ...
///     formula f = stl::parse(R"(STL_formulas.inside_cuboid(objects["goal"]).eventually(0, 35)
///                               & STL_formulas.outside_cuboid(objects["obstacle1"]).always(0,
///                               35))", s);
///     formula g = stl::parse("F[0,35] inside(goal) & G[0,35] !inside(obstacle1)", s);
///
/// Grammar (loosest binding first; `to_string` of print.hpp writes a subset of it):
///
///     spec     := formula end
///     formula  := disj ( "->" formula )?                           right-associative
///     disj     := conj ( ("|" | "||") conj )*
///     conj     := binary ( ("&" | "&&") binary )*
///     binary   := unary ( ("U" | "R" | "until" | "release") window unary )?
///     unary    := ("!" | "~") unary
///               | ("G" | "F" | "always" | "eventually") window unary
///               | postfix
///     postfix  := primary ( "." method )*                 methods bind tighter than ! and G
///     method   := ("always" | "eventually") "(" time "," time ")"
///               | ("until" | "release") "(" formula "," time "," time ")"
///     primary  := "(" formula ")" | "true" | "false" | box | call | linear cmp linear
///     box      := ["STL_formulas" "."] ("inside_cuboid" | "outside_cuboid" | "inside" | "outside")
///                 "(" ["bounds" "="] object [ "," ["tolerance" "="] number ] ")"
///     object   := name | string | "objects" "[" (string | name) "]"
///               | ("(" | "[") number "," number "," ... 6 numbers ... (")" | "]")
///     call     := ("always" | "eventually") "(" formula "," time "," time ")"
///               | ("until" | "release") "(" formula "," formula "," time "," time ")"
///     window   := "[" time "," time "]"
///     cmp      := ">=" | "<=" | ">" | "<"
///     linear   := term ( ("+" | "-") term )*
///     term     := ["-" | "+"] ( number ["*" var] | var ["*" number] )
///     var      := "x" | "y" | "z" | "vx" | "vy" | "vz"
///     time     := number | number "s"
///
/// Meaning:
/// - `A.always(a, b)` is G[a,b] A, `A.eventually(a, b)` is F[a,b] A, `A.until(B, a, b)` is
///   A U[a,b] B (until as in nodes.hpp). `~` is Python's spelling of `!`. `A -> B` is ¬A ∨ B.
/// - `inside(goal)` is the box of the scene object `goal` shrunk by the tolerance (default
///   `parse_options::tolerance`, 0.1 m), `outside(goal)` the box grown by it: the builders of
///   builders.hpp. `inside_cuboid(objects["goal"])` is the same as `inside(goal)`.
/// - Comparisons are linear predicates on the state (x, y, z, vx, vy, vz): `2*x - y >= 1` is
///   a·x − b ≥ 0 with a = (2, −1, 0, ...), b = 1. `>` means the same as `>=` and `<` as `<=`:
///   robustness a·x − b does not distinguish them. `==` is rejected (an equality has no
///   robustness margin; write both inequalities).
/// - Times are steps by default; with `parse_options::seconds` bare numbers are seconds, and
///   a number with an `s` suffix (`30s`) always is. Seconds become steps with the scenario's
///   `dt` so that the sampled formula asks at least what the seconds ask
///   (`steps_of_seconds`): an F or U window keeps the samples inside it (start up, end
///   down; one that then holds no sample is an error), a G or R window takes the samples
///   that cover it (start down, end up, at most the horizon). In steps, a time must be a
///   whole number.
/// - `&` and `|` flatten as the builders do, so `parse(to_string(φ)) == φ`.
///
/// Every rejection throws `parse_error` with line, column, the token found and what was
/// expected; among them: unknown objects or functions (with the closest names), times that
/// are negative, not whole steps, beyond the horizon or reversed (a > b), a formula that looks
/// further ahead than the horizon, unbalanced brackets, and (with `require_temporal`) a part of
/// the specification under no temporal operator. Limits: input length, nesting depth, number
/// of nodes and time values are bounded (see `parse_options`); parsing is one pass without
/// backtracking, linear in the input.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "../text/number.hpp"
#include "box.hpp"
#include "builders.hpp"
#include "formula.hpp"
#include "lexer.hpp"
#include "parse_error.hpp"
#include "parse_options.hpp"
#include "predicate.hpp"
#include "scene.hpp"

namespace vernacopter::stl {

namespace detail {

/// A parsed sub-formula with what the checks above it need to know.
struct parsed {
  formula f;
  int horizon = 0;  ///< look-ahead in steps
  int depth = 1;    ///< tree depth (an upper bound: flattening may reduce it)
  /// The first leaf that no temporal operator covers, if any.
  bool has_bare = false;
  token bare;                ///< its first token
  std::size_t bare_end = 0;  ///< byte offset just past it
  bool bare_method = false;  ///< written in the method syntax
};

class parser {
 public:
  parser(std::string_view text, const scene& s, const parse_options& o,
         std::vector<parse_warning>& warnings)
      : text_(text), scene_(s), opt_(o), lex_(text), warnings_(warnings) {}

  formula run() {
    if (text_.size() > opt_.max_length)
      throw parse_error("the specification is " + std::to_string(text_.size()) +
                            " bytes long; the limit is " + std::to_string(opt_.max_length),
                        1, 1, 0, "", "a shorter specification");
    if (peek().kind == token_kind::end) fail(peek(), "the specification is empty", "a formula");
    parsed p = parse_formula();
    const token& t = peek();
    if (t.kind == token_kind::rparen || t.kind == token_kind::rbracket)
      fail(t, "unbalanced " + t.describe() + ": there is no opening bracket for it",
           "'&', '|', '->' or the end of the specification");
    if (t.kind == token_kind::name && (t.text == "and" || t.text == "or"))
      fail(t,
           "'" + std::string(t.text) + "' is not an operator here: write " +
               (t.text == "and" ? "'&'" : "'|'"),
           t.text == "and" ? "'&'" : "'|'");
    if (t.kind != token_kind::end) {
      const bool starts_formula = t.kind == token_kind::name || t.kind == token_kind::lparen ||
                                  t.kind == token_kind::not_op || t.kind == token_kind::number;
      fail(t,
           "unexpected " + t.describe() + " after a complete formula" +
               (starts_formula ? " (a missing '&' or '|' between two formulas?)" : ""),
           "'&', '|', '->' or the end of the specification");
    }
    if (opt_.require_temporal && p.has_bare) report_bare(p);
    return p.f;
  }

 private:
  // ---- tokens ------------------------------------------------------------------------------

  const token& peek(std::size_t k = 0) {
    while (tokens_.size() <= next_ + k) {
      if (!tokens_.empty() && tokens_.back().kind == token_kind::end)
        tokens_.push_back(tokens_.back());
      else
        tokens_.push_back(lex_.next());
    }
    return tokens_[next_ + k];
  }
  token take() {
    token t = peek();
    if (t.kind != token_kind::end) ++next_;
    last_end_ = t.offset + t.text.size();
    return t;
  }
  bool at(token_kind k, std::size_t ahead = 0) { return peek(ahead).kind == k; }
  bool at_name(std::string_view n, std::size_t ahead = 0) {
    const token& t = peek(ahead);
    return t.kind == token_kind::name && t.text == n;
  }
  /// Takes a token of kind `k` or fails with "expected <what>".
  token expect(token_kind k, const std::string& what, const std::string& context = "") {
    if (!at(k)) {
      const token& t = peek();
      fail(t,
           "expected " + what + (context.empty() ? "" : " " + context) + ", found " + t.describe(),
           what);
    }
    return take();
  }
  /// Takes the bracket closing `open`, naming where `open` was if it is missing.
  void close(token_kind k, const token& open) {
    const char* sym = k == token_kind::rparen ? "')'" : "']'";
    expect(k, sym,
           "to close the " + open.describe() + " at line " + std::to_string(open.line) +
               ", column " + std::to_string(open.column));
  }

  [[noreturn]] void fail(const token& t, const std::string& message, const std::string& expected,
                         std::vector<std::string> suggestions = {}) {
    std::string found = t.kind == token_kind::end ? "end of input" : std::string(t.text);
    throw parse_error(message, t.line, t.column, t.offset, found, expected, std::move(suggestions));
  }
  void warn(const token& t, std::string message) {
    warnings_.push_back({std::move(message), t.line, t.column, t.offset});
  }
  static std::string did_you_mean(const std::vector<std::string>& s) {
    if (s.empty()) return "";
    std::string out = "; did you mean ";
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (i) out += i + 1 == s.size() ? " or " : ", ";
      out += "'" + s[i] + "'";
    }
    return out + "?";
  }

  // ---- limits ------------------------------------------------------------------------------

  struct depth_guard {
    parser& p;
    explicit depth_guard(parser& q) : p(q) {
      if (++p.nesting_ > p.opt_.max_depth)
        p.fail(p.peek(),
               "the specification is nested deeper than " + std::to_string(p.opt_.max_depth) +
                   " levels",
               "a flatter formula");
    }
    ~depth_guard() { --p.nesting_; }
    depth_guard(const depth_guard&) = delete;
    depth_guard& operator=(const depth_guard&) = delete;
  };

  void count_nodes(std::size_t n, const token& at) {
    nodes_ += n;
    if (nodes_ > opt_.max_nodes)
      fail(at,
           "the specification is too large: more than " + std::to_string(opt_.max_nodes) +
               " formula nodes",
           "a smaller formula");
  }
  void check_depth(int depth, const token& at) {
    if (depth > opt_.max_depth)
      fail(at, "the formula is nested deeper than " + std::to_string(opt_.max_depth) + " levels",
           "a flatter formula");
  }

  // ---- combinators -------------------------------------------------------------------------

  static void merge_bare(parsed& into, const parsed& from) {
    if (!into.has_bare && from.has_bare) {
      into.has_bare = true;
      into.bare = from.bare;
      into.bare_end = from.bare_end;
      into.bare_method = from.bare_method;
    }
  }

  /// `&` or `|` of two or more operands, flattened exactly as the builders flatten.
  template <class Nary>
  parsed make_nary(std::vector<parsed>& ops, const token& at) {
    parsed out;
    std::vector<formula> cs;
    for (auto& p : ops) {
      // A spliced operand's children become ours: it adds no level.
      const bool spliced = std::holds_alternative<Nary>(p.f.node().value);
      detail::append_flat<Nary>(cs, p.f);
      out.horizon = std::max(out.horizon, p.horizon);
      out.depth = std::max(out.depth, spliced ? p.depth : p.depth + 1);
      merge_bare(out, p);
    }
    count_nodes(1, at);
    check_depth(out.depth, at);
    out.f = formula(Nary{std::move(cs)});
    return out;
  }

  parsed make_not(parsed c, const token& at) {
    count_nodes(1, at);
    check_depth(c.depth + 1, at);
    c.f = !c.f;
    c.depth += 1;
    return c;
  }

  /// Checks the look-ahead of a temporal operator written at `at`.
  int temporal_horizon(int inner, const interval& w, const token& at) {
    const int h = inner + w.b;
    if (opt_.horizon >= 0 && h > opt_.horizon)
      fail(at,
           "this " + at.describe() + " looks " + std::to_string(h) + " steps ahead (window end " +
               std::to_string(w.b) + " plus " + std::to_string(inner) +
               " for the formula inside it), beyond the horizon of " +
               std::to_string(opt_.horizon) + " steps",
           "nested windows whose ends add up to at most " + std::to_string(opt_.horizon));
    return h;
  }

  enum class unary_kind { always, eventually };
  parsed make_unary(unary_kind k, parsed c, const interval& w, const token& at) {
    count_nodes(1, at);
    check_depth(c.depth + 1, at);
    parsed out;
    out.horizon = temporal_horizon(c.horizon, w, at);
    out.depth = c.depth + 1;
    out.f = k == unary_kind::always ? formula(always(c.f, w.a, w.b))
                                    : formula(eventually(c.f, w.a, w.b));
    return out;
  }

  enum class binary_kind { until, release };
  parsed make_binary(binary_kind k, parsed l, parsed r, const interval& w, const token& at) {
    count_nodes(1, at);
    const int depth = std::max(l.depth, r.depth) + 1;
    check_depth(depth, at);
    parsed out;
    out.horizon = temporal_horizon(std::max(l.horizon, r.horizon), w, at);
    out.depth = depth;
    out.f = k == binary_kind::until ? formula(until(l.f, r.f, w.a, w.b))
                                    : formula(release(l.f, r.f, w.a, w.b));
    return out;
  }

  parsed leaf(formula f, const token& first, bool method) {
    parsed p;
    p.f = std::move(f);
    p.has_bare = true;
    p.bare = first;
    p.bare_end = last_end_;
    p.bare_method = method;
    return p;
  }

  // ---- grammar -----------------------------------------------------------------------------

  parsed parse_formula() {
    // Iterative, then folded from the right: a long chain of -> must not recurse.
    std::vector<parsed> ops;
    std::vector<token> arrows;
    ops.push_back(parse_disj());
    while (at(token_kind::arrow)) {
      arrows.push_back(take());
      ops.push_back(parse_disj());
    }
    parsed acc = std::move(ops.back());
    for (std::size_t i = ops.size() - 1; i-- > 0;) {
      parsed lhs = make_not(std::move(ops[i]), arrows[i]);
      std::vector<parsed> pair;
      pair.push_back(std::move(lhs));
      pair.push_back(std::move(acc));
      acc = make_nary<nodes::disjunction<std::vector<formula>>>(pair, arrows[i]);
    }
    return acc;
  }

  parsed parse_disj() {
    std::vector<parsed> ops;
    ops.push_back(parse_conj());
    token op;
    while (at(token_kind::or_op)) {
      op = take();
      ops.push_back(parse_conj());
    }
    if (ops.size() == 1) return std::move(ops.front());
    return make_nary<nodes::disjunction<std::vector<formula>>>(ops, op);
  }

  parsed parse_conj() {
    std::vector<parsed> ops;
    ops.push_back(parse_binary());
    token op;
    while (at(token_kind::and_op)) {
      op = take();
      ops.push_back(parse_binary());
    }
    if (ops.size() == 1) return std::move(ops.front());
    return make_nary<nodes::conjunction<std::vector<formula>>>(ops, op);
  }

  bool at_binary_operator() {
    return at_name("U") || at_name("R") ||
           ((at_name("until") || at_name("release")) && at(token_kind::lbracket, 1));
  }

  parsed parse_binary() {
    parsed lhs = parse_unary();
    if (!at_binary_operator()) return lhs;
    const token op = take();
    if (!at(token_kind::lbracket))
      fail(peek(),
           "expected '[' after " + op.describe() + ": " +
               (op.text == "U" || op.text == "until" ? "until" : "release") +
               " needs a time window, e.g. " + std::string(op.text) + "[0, 10]",
           "'['");
    const bool is_until = op.text == "U" || op.text == "until";
    const interval w = parse_window(!is_until);
    parsed rhs = parse_unary();
    parsed out = make_binary(is_until ? binary_kind::until : binary_kind::release, std::move(lhs),
                             std::move(rhs), w, op);
    if (at_binary_operator())
      fail(peek(), "until and release do not chain: bracket one side, e.g. (a U[0,5] b) U[0,5] c",
           "'&', '|', '->', ')' or the end");
    return out;
  }

  bool at_prefix_temporal() {
    return (at_name("G") || at_name("F") || at_name("always") || at_name("eventually")) &&
           at(token_kind::lbracket, 1);
  }

  parsed parse_unary() {
    depth_guard guard(*this);
    if (at(token_kind::not_op)) {
      const token op = take();
      return make_not(parse_unary(), op);
    }
    if (at_prefix_temporal()) {
      const token op = take();
      const bool is_always = op.text == "G" || op.text == "always";
      const interval w = parse_window(is_always);
      parsed child = parse_unary();
      return make_unary(is_always ? unary_kind::always : unary_kind::eventually, std::move(child),
                        w, op);
    }
    if (at_name("G") || at_name("F"))
      fail(peek(1),
           "expected '[' after " + peek().describe() + ": " +
               (peek().text == "G" ? "G (always)" : "F (eventually)") +
               " needs a time window, e.g. " + std::string(peek().text) + "[0, 10]",
           "'['");
    return parse_postfix();
  }

  parsed parse_postfix() {
    parsed p = parse_primary();
    while (at(token_kind::dot)) {
      take();
      const token m = peek();
      if (m.kind != token_kind::name)
        fail(m, "expected a temporal method after '.', found " + m.describe(),
             "always, eventually or until");
      static const std::vector<std::string_view> methods{"always", "eventually", "until",
                                                         "release"};
      if (std::find(methods.begin(), methods.end(), m.text) == methods.end()) {
        auto near = closest_names(m.text, methods);
        fail(m,
             "unknown method '" + std::string(m.text) +
                 "'; the temporal methods are always(t1, t2), eventually(t1, t2) and "
                 "until(other, t1, t2)" +
                 did_you_mean(near),
             "always, eventually or until", near);
      }
      take();
      const token open = expect(token_kind::lparen, "'('", "after ." + std::string(m.text));
      if (m.text == "always" || m.text == "eventually") {
        const interval w = parse_times(open, token_kind::rparen, m.text == "always");
        p = make_unary(m.text == "always" ? unary_kind::always : unary_kind::eventually,
                       std::move(p), w, m);
      } else {
        parsed other = parse_formula();
        expect(token_kind::comma, "','",
               "and the start time after the other formula of ." + std::string(m.text) +
                   "(other, t1, t2)");
        const interval w = parse_times(open, token_kind::rparen, m.text == "release");
        p = make_binary(m.text == "until" ? binary_kind::until : binary_kind::release, std::move(p),
                        std::move(other), w, m);
      }
    }
    return p;
  }

  static bool is_state_name(std::string_view n) {
    return std::find(state_names.begin(), state_names.end(), n) != state_names.end();
  }
  static bool is_box_function(std::string_view n) {
    return n == "inside" || n == "outside" || n == "inside_cuboid" || n == "outside_cuboid";
  }

  parsed parse_primary() {
    const token t = peek();
    switch (t.kind) {
      case token_kind::lparen: {
        take();
        parsed p = parse_formula();
        close(token_kind::rparen, t);
        return p;
      }
      case token_kind::number:
      case token_kind::minus:
      case token_kind::plus:
        return parse_comparison();
      case token_kind::name:
        break;
      case token_kind::end:
        fail(t, "expected a formula, found end of input", "a formula");
      default:
        fail(t, "expected a formula, found " + t.describe(),
             "a formula: inside(name), outside(name), G[a,b] ..., F[a,b] ..., a comparison "
             "such as z >= 0.5, or '('");
    }
    const std::string_view n = t.text;
    if (n == "true" || n == "false") {
      take();
      count_nodes(1, t);
      parsed p;
      p.f = n == "true" ? formula() : formula(nodes::disjunction<std::vector<formula>>{{}});
      return p;
    }
    if (n == "STL_formulas") {
      take();
      expect(token_kind::dot, "'.'", "after STL_formulas");
      const token fn = peek();
      if (fn.kind != token_kind::name || !is_box_function(fn.text)) {
        static const std::vector<std::string_view> fns{"inside_cuboid", "outside_cuboid"};
        auto near =
            fn.kind == token_kind::name ? closest_names(fn.text, fns) : std::vector<std::string>{};
        fail(fn,
             (fn.kind == token_kind::name
                  ? "unknown function 'STL_formulas." + std::string(fn.text) + "'"
                  : "expected a function name after 'STL_formulas.', "
                    "found " +
                        fn.describe()) +
                 "; the functions are STL_formulas.inside_cuboid(object) and "
                 "STL_formulas.outside_cuboid(object)" +
                 did_you_mean(near),
             "inside_cuboid or outside_cuboid", near);
      }
      return parse_box(t);
    }
    if (is_box_function(n) && at(token_kind::lparen, 1)) return parse_box(t);
    if ((n == "always" || n == "eventually" || n == "until" || n == "release") &&
        at(token_kind::lparen, 1))
      return parse_call();
    if (is_state_name(n)) return parse_comparison();
    unknown_name(t);
  }

  [[noreturn]] void unknown_name(const token& t) {
    const std::string n(t.text);
    if (scene_.contains(n))
      fail(t,
           "object '" + n + "' is a box, not a formula: write inside(" + n + ") or outside(" + n +
               ")",
           "a formula");
    if (is_box_function(n))
      fail(peek(1), "expected '(' after " + t.describe() + ", found " + peek(1).describe(), "'('");
    if (n == "objects")
      fail(t,
           "objects[...] is a box, not a formula: write "
           "STL_formulas.inside_cuboid(objects[\"name\"]) or "
           "STL_formulas.outside_cuboid(objects[\"name\"])",
           "a formula");
    if (n == "and" || n == "or" || n == "not")
      fail(t,
           "'" + n + "' is not an operator here: write " +
               (n == "and"  ? "'&'"
                : n == "or" ? "'|'"
                            : "'!'"),
           n == "and"  ? "'&'"
           : n == "or" ? "'|'"
                       : "'!'");
    std::vector<std::string_view> known{"inside",     "outside", "STL_formulas", "always",
                                        "eventually", "true",    "false"};
    known.insert(known.end(), state_names.begin(), state_names.end());
    for (const auto& o : scene_) known.push_back(o.name);
    auto near = closest_names(n, known);
    fail(t,
         "unknown name '" + n +
             "'; expected a formula: inside(name), outside(name), G[a,b] ..., F[a,b] ..., or "
             "a comparison on x, y, z, vx, vy, vz" +
             did_you_mean(near),
         "a formula", near);
  }

  // ---- boxes -------------------------------------------------------------------------------

  parsed parse_box(const token& first) {
    const token fn = take();  // inside, outside, inside_cuboid or outside_cuboid
    const bool is_inside = fn.text == "inside" || fn.text == "inside_cuboid";
    const bool method = first.text == "STL_formulas" || fn.text.ends_with("_cuboid");
    const token open = expect(token_kind::lparen, "'('", "after " + std::string(fn.text));
    if (at_name("bounds") && at(token_kind::assign, 1)) {
      take();
      take();
    }
    const box b = parse_object(fn);
    double tol = opt_.tolerance;
    if (at(token_kind::comma)) {
      take();
      if (at_name("tolerance") && at(token_kind::assign, 1)) {
        take();
        take();
      } else if (at(token_kind::name)) {
        fail(peek(),
             "unknown argument '" + std::string(peek().text) + "' of " + std::string(fn.text) +
                 "; the only other argument is tolerance=<meters>",
             "tolerance=<number>");
      }
      const token tt = peek();
      tol = parse_signed_number("the tolerance in meters");
      if (tol < 0)
        fail(tt, "the tolerance must not be negative, found " + source(tt, last_end_),
             "a tolerance >= 0");
    }
    close(token_kind::rparen, open);
    count_nodes(7, first);
    check_depth(2, first);
    // Huge coordinates plus a tolerance could overflow; no face may be infinite.
    for (int axis = 0; axis < 3; ++axis)
      if (!std::isfinite(std::abs(b.min(axis)) + tol) ||
          !std::isfinite(std::abs(b.max(axis)) + tol))
        fail(first, "the box and its tolerance overflow to an infinite bound", "finite numbers");
    if (is_inside) warn_if_emptied(b, tol, first);
    formula f = is_inside ? formula(inside(b, tol)) : formula(outside(b, tol));
    parsed p = leaf(std::move(f), first, method);
    p.depth = 2;
    return p;
  }

  /// `inside` shrinks the box by the tolerance on each side; narrower than twice it, no point
  /// is left, and every formula that needs it fails however the path flies.
  void warn_if_emptied(const box& b, double tol, const token& first) {
    static constexpr const char* axis_name[] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
      const double width = b.max(axis) - b.min(axis);
      if (width < 2 * tol) {
        warn(first, "'" + source(first, last_end_) + "' can never hold: the box is " +
                        number(width) + " m wide in " + axis_name[axis] +
                        ", and the tolerance of " + number(tol) +
                        " m on each side leaves no point inside it");
        return;
      }
    }
  }

  box parse_object(const token& fn) {
    const token t = peek();
    std::string name;
    token name_token = t;
    if (t.kind == token_kind::string) {
      take();
      name = std::string(t.content());
    } else if (t.kind == token_kind::name && t.text == "objects" && at(token_kind::lbracket, 1)) {
      take();
      const token open = take();
      name_token = peek();
      if (name_token.kind == token_kind::string)
        name = std::string(name_token.content());
      else if (name_token.kind == token_kind::name)
        name = std::string(name_token.text);
      else
        fail(name_token, "expected an object name in quotes, found " + name_token.describe(),
             "an object name such as \"" + first_name() + "\"");
      take();
      close(token_kind::rbracket, open);
    } else if (t.kind == token_kind::name) {
      take();
      name = std::string(t.text);
    } else if (t.kind == token_kind::lparen || t.kind == token_kind::lbracket) {
      return parse_tuple();
    } else {
      fail(t,
           "expected an object for " + std::string(fn.text) +
               ": a name, objects[\"name\"] or "
               "a box (xmin, xmax, ymin, ymax, zmin, zmax), found " +
               t.describe(),
           "an object");
    }
    if (const box* b = scene_.find(name)) return *b;
    auto near = scene_.closest(name);
    fail(name_token,
         "unknown object '" + name + "'" + cut_name_note(name_token) + "; " + object_list() +
             did_you_mean(near),
         "an object name", near);
  }

  /// A bare name that a non-ASCII character cut short (`göal` read as `g`): name that character,
  /// or the message talks about an object nobody wrote.
  std::string cut_name_note(const token& t) const {
    if (t.kind != token_kind::name) return "";
    const std::size_t end = t.offset + t.text.size();
    if (end >= text_.size() || static_cast<unsigned char>(text_[end]) < 0x80) return "";
    std::size_t len = 1;
    while (end + len < text_.size() && len < 4 &&
           (static_cast<unsigned char>(text_[end + len]) & 0xC0) == 0x80)
      ++len;
    return " (the name stops at '" + std::string(text_.substr(end, len)) +
           "': names are ASCII letters, digits and underscores)";
  }

  std::string first_name() const { return scene_.empty() ? "goal" : scene_.objects().front().name; }
  std::string object_list() const {
    if (scene_.empty()) return "the scene has no objects";
    std::string out = "the objects are ";
    std::size_t shown = 0;
    for (const auto& o : scene_) {
      if (shown == 24) {
        out += ", ... (" + std::to_string(scene_.size() - shown) + " more)";
        break;
      }
      out += (shown ? ", " : "") + o.name;
      ++shown;
    }
    return out;
  }

  box parse_tuple() {
    const token open = take();
    const token_kind closing =
        open.kind == token_kind::lparen ? token_kind::rparen : token_kind::rbracket;
    static constexpr const char* names[] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    double v[6];
    for (int i = 0; i < 6; ++i) {
      if (i)
        expect(token_kind::comma, "','",
               std::string("before ") + names[i] + " (a box has 6 numbers)");
      v[i] = parse_signed_number(names[i]);
    }
    if (at(token_kind::comma) && !at(closing, 1)) {
      fail(peek(1), "a box has exactly 6 numbers (xmin, xmax, ymin, ymax, zmin, zmax)",
           closing == token_kind::rparen ? "')'" : "']'");
    }
    if (at(token_kind::comma)) take();  // Python allows a trailing comma
    close(closing, open);
    const box b{v[0], v[1], v[2], v[3], v[4], v[5]};
    for (int axis = 0; axis < 3; ++axis)
      if (b.min(axis) > b.max(axis))
        fail(open,
             std::string("the box is empty: ") + names[2 * axis] + " " + number(b.min(axis)) +
                 " exceeds " + names[2 * axis + 1] + " " + number(b.max(axis)),
             "(xmin, xmax, ymin, ymax, zmin, zmax) with min <= max");
    return b;
  }

  static std::string number(double v) { return text::format_number(v); }

  double parse_signed_number(const std::string& what) {
    double sign = 1;
    if (at(token_kind::minus) || at(token_kind::plus))
      sign = take().kind == token_kind::minus ? -1 : 1;
    const token t = peek();
    if (t.kind != token_kind::number)
      fail(t, "expected " + what + " (a number), found " + t.describe(), "a number");
    if (t.seconds)
      fail(t, "expected " + what + " (a number in meters), found the time " + t.describe(),
           "a number");
    take();
    return sign * t.value;
  }

  // ---- temporal calls ----------------------------------------------------------------------

  parsed parse_call() {
    const token fn = take();
    const token open = take();  // '('
    parsed a = parse_formula();
    if (fn.text == "always" || fn.text == "eventually") {
      expect(token_kind::comma, "','",
             "and the start time in " + std::string(fn.text) + "(formula, t1, t2)");
      const interval w = parse_times(open, token_kind::rparen, fn.text == "always");
      return make_unary(fn.text == "always" ? unary_kind::always : unary_kind::eventually,
                        std::move(a), w, fn);
    }
    expect(token_kind::comma, "','",
           "and the second formula in " + std::string(fn.text) + "(left, right, t1, t2)");
    parsed b = parse_formula();
    expect(token_kind::comma, "','",
           "and the start time in " + std::string(fn.text) + "(left, right, t1, t2)");
    const interval w = parse_times(open, token_kind::rparen, fn.text == "release");
    return make_binary(fn.text == "until" ? binary_kind::until : binary_kind::release, std::move(a),
                       std::move(b), w, fn);
  }

  // ---- times -------------------------------------------------------------------------------

  /// `[a, b]`; `every`: the window of G or R (see steps_of_seconds).
  interval parse_window(bool every) {
    const token open = expect(token_kind::lbracket, "'['", "to start a time window");
    return parse_times(open, token_kind::rbracket, every);
  }

  /// `a, b` then the closing bracket of `open`.
  interval parse_times(const token& open, token_kind closing, bool every) {
    const token ta = peek();
    const int a = parse_time(true, every);
    expect(token_kind::comma, "','", "between the start and end times");
    const token tb = peek();
    const int b = parse_time(false, every);
    close(closing, open);
    if (a > b) {
      const bool converted = ta.seconds || tb.seconds || opt_.seconds;
      fail(ta,
           "the time window [" + std::string(ta.text) + ", " + std::string(tb.text) +
               "] is empty: " +
               (converted
                    ? "with dt = " + number(opt_.dt) + " s it covers steps " + std::to_string(a) +
                          " to " + std::to_string(b) + ", no sample"
                    : "its start " + std::to_string(a) + " is after its end " + std::to_string(b)),
           "a start time <= the end time");
    }
    return interval(a, b);
  }

  /// One time, in steps (see steps_of_seconds: `every` for the window of G or R).
  int parse_time(bool is_start, bool every) {
    const char* which = is_start ? "start time" : "end time";
    if (at(token_kind::minus)) {
      const token m = take();
      const token t = peek();
      fail(m,
           std::string("the ") + which + " must not be negative, found -" +
               (t.kind == token_kind::number ? std::string(t.text) : t.describe()),
           "a time >= 0");
    }
    const token t = peek();
    if (t.kind != token_kind::number)
      fail(t, std::string("expected the ") + which + " (a number), found " + t.describe(),
           "a time");
    take();
    const bool seconds = t.seconds || opt_.seconds;
    double steps = t.value;
    if (seconds) {
      if (!(opt_.dt > 0))
        fail(t,
             "the time " + std::string(t.text) +
                 " is in seconds, but no time step dt is known to convert it to steps",
             "a time in steps");
      steps = steps_of_seconds(t.value, opt_.dt, is_start, every);
      // A covering end past the last sample ends there: no sample lies after it.
      if (every && !is_start && opt_.horizon >= 0 && steps > opt_.horizon &&
          steps_of_seconds(t.value, opt_.dt, false) <= opt_.horizon)
        steps = opt_.horizon;
    } else if (steps != std::floor(steps)) {
      fail(t,
           "the time " + std::string(t.text) +
               " is not a whole number of steps; times are step indices k = 0, 1, ..., N" +
               (opt_.dt > 0 ? " (dt = " + number(opt_.dt) + " s); write " +
                                  number(std::floor(steps)) + " or " + number(std::ceil(steps)) +
                                  ", or " + std::string(t.text) + "s for seconds"
                            : ""),
           "a whole number of steps");
    }
    const std::string shown =
        std::string(t.text) + (seconds ? " (step " + number(steps) + ")" : std::string());
    if (!(steps <= opt_.max_time))
      fail(
          t,
          "the time " + shown + " exceeds the limit of " + std::to_string(opt_.max_time) + " steps",
          "a smaller time");
    if (opt_.horizon >= 0 && steps > opt_.horizon)
      fail(t,
           "the time " + shown + " is beyond the horizon of " + std::to_string(opt_.horizon) +
               " steps" +
               (opt_.dt > 0 ? " (" + number(opt_.horizon * opt_.dt) +
                                  " s at dt = " + number(opt_.dt) + " s)"
                            : ""),
           "a time <= " + std::to_string(opt_.horizon));
    if (seconds && !is_start) warn_if_cut_at_horizon(t);
    return static_cast<int>(steps);
  }

  /// An end time past the scenario's end rounds down onto N, so the window is cut short of
  /// what was written; the horizon check does not catch it (floor lands on N, not past it).
  void warn_if_cut_at_horizon(const token& t) {
    if (opt_.horizon < 0) return;
    const double last = opt_.horizon * opt_.dt;
    const double end = std::max(last, opt_.horizon_seconds);
    if (t.value <= end * (1 + 1e-12)) return;
    warn(t, "the end time " + std::string(t.text) + " is past the scenario's end (" + number(end) +
                " s); the window ends at its last sample, step " + std::to_string(opt_.horizon) +
                " (" + number(last) + " s)");
  }

  // ---- comparisons -------------------------------------------------------------------------

  struct linear_expr {
    std::array<double, max_state_dims> a{};
    double c = 0;
  };

  void parse_term(linear_expr& e, double sign) {
    if (at(token_kind::minus) || at(token_kind::plus))
      sign *= take().kind == token_kind::minus ? -1 : 1;
    const token t = peek();
    if (t.kind == token_kind::number) {
      if (t.seconds)
        fail(t, "a time such as " + t.describe() + " cannot appear in a comparison",
             "a plain number");
      take();
      if (at(token_kind::star)) {
        take();
        e.a[state_index(take_state())] += sign * t.value;
      } else {
        e.c += sign * t.value;
      }
    } else if (t.kind == token_kind::name && is_state_name(t.text)) {
      const int i = state_index(take_state());
      double coef = sign;
      if (at(token_kind::star)) {
        take();
        const token n = peek();
        if (n.kind != token_kind::number || n.seconds)
          fail(n, "expected a number after '*', found " + n.describe(), "a number");
        take();
        coef *= n.value;
      }
      e.a[static_cast<std::size_t>(i)] += coef;
    } else {
      fail(t,
           "expected a number or a state component (x, y, z, vx, vy, vz) in the comparison, "
           "found " +
               t.describe(),
           "a number or x, y, z, vx, vy, vz");
    }
  }

  std::string_view take_state() {
    const token t = peek();
    if (t.kind != token_kind::name || !is_state_name(t.text)) {
      std::vector<std::string_view> names(state_names.begin(), state_names.end());
      auto near =
          t.kind == token_kind::name ? closest_names(t.text, names) : std::vector<std::string>{};
      fail(t,
           "expected a state component (x, y, z, vx, vy, vz), found " + t.describe() +
               did_you_mean(near),
           "x, y, z, vx, vy or vz", near);
    }
    take();
    return t.text;
  }
  static int state_index(std::string_view n) {
    return static_cast<int>(std::find(state_names.begin(), state_names.end(), n) -
                            state_names.begin());
  }

  linear_expr parse_linear() {
    linear_expr e;
    parse_term(e, 1);
    while (at(token_kind::plus) || at(token_kind::minus))
      parse_term(e, take().kind == token_kind::minus ? -1 : 1);
    return e;
  }

  static bool is_comparison(token_kind k) {
    return k == token_kind::ge || k == token_kind::le || k == token_kind::gt || k == token_kind::lt;
  }

  parsed parse_comparison() {
    const token first = peek();
    const linear_expr lhs = parse_linear();
    const token op = peek();
    if (op.kind == token_kind::eq)
      fail(op,
           "'==' is not supported: an equality has no robustness margin; write both "
           "inequalities, e.g. z >= 1 & z <= 1",
           "'>=' or '<='");
    if (op.kind == token_kind::assign)
      fail(op, "'=' is not a comparison; write '>=' or '<='", "'>=' or '<='");
    if (!is_comparison(op.kind))
      fail(op,
           "expected a comparison ('>=' or '<=') after '" + source(first, last_end_) + "', found " +
               op.describe(),
           "'>=' or '<='");
    take();
    const linear_expr rhs = parse_linear();
    if (is_comparison(peek().kind) || at(token_kind::eq))
      fail(peek(), "comparisons do not chain: write 0 <= z & z <= 3 instead of 0 <= z <= 3",
           "'&' between two comparisons");
    const bool ge = op.kind == token_kind::ge || op.kind == token_kind::gt;
    std::array<double, max_state_dims> a{};
    for (std::size_t i = 0; i < a.size(); ++i) {
      a[i] = ge ? lhs.a[i] - rhs.a[i] : rhs.a[i] - lhs.a[i];
      if (!std::isfinite(a[i]))
        fail(first, "a coefficient of the comparison overflows", "finite numbers");
    }
    const double b = ge ? rhs.c - lhs.c : lhs.c - rhs.c;
    if (!std::isfinite(b))
      fail(first, "the constant of the comparison overflows", "finite numbers");
    count_nodes(1, first);
    return leaf(formula(predicate(a, b)), first, false);
  }

  // ---- the top-level rule ------------------------------------------------------------------

  std::string source(const token& from, std::size_t end) const {
    std::string s(text_.substr(from.offset, end > from.offset ? end - from.offset : 0));
    for (char& c : s)
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (s.size() > 80) s = s.substr(0, 77) + "...";
    return s;
  }

  [[noreturn]] void report_bare(const parsed& p) {
    const std::string leaf_text = source(p.bare, p.bare_end);
    const std::string n = opt_.horizon >= 0 ? std::to_string(opt_.horizon) : "N";
    const std::string example =
        p.bare_method ? leaf_text + ".always(0, " + n + ")" : "G[0," + n + "] " + leaf_text;
    fail(p.bare,
         "'" + leaf_text +
             "' has no temporal operator, so it would constrain only the first step (k = 0); "
             "the specification must start with a temporal operator (always, eventually, "
             "until) on every part, e.g. " +
             example,
         "a temporal operator");
  }

  std::string_view text_;
  const scene& scene_;
  const parse_options& opt_;
  lexer lex_;
  std::vector<token> tokens_;
  std::size_t next_ = 0;
  std::size_t last_end_ = 0;
  int nesting_ = 0;
  std::size_t nodes_ = 0;
  std::vector<parse_warning>& warnings_;
};

}  // namespace detail

/// Parses a specification (see the grammar above) against the objects of `s`. Throws
/// `parse_error` for every input it rejects; never anything else for any input. With
/// `warnings`, appends what it accepted but doubts (see parse_warning).
inline formula parse(std::string_view text, const scene& s, parse_options options = {},
                     std::vector<parse_warning>* warnings = nullptr) {
  std::vector<parse_warning> found;  // kept only if the whole text parses
  detail::parser p(text, s, options, found);
  formula f = p.run();
  if (warnings) warnings->insert(warnings->end(), found.begin(), found.end());
  return f;
}

}  // namespace vernacopter::stl
