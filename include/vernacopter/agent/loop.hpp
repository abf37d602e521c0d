#pragma once
/// \file
/// The VernaCopter loops (paper Section III) over any chat backend:
///
///  1. planning assistant: the command goes to the model, whose reply must hold a spec
///     (`extract_spec`); a reply without one is nudged, at most `max_nudges` times (none when
///     the backend refused on purpose: a deterministic translator would refuse again);
///  2. syntax checker: a spec that does not parse, or that the planner finds infeasible or
///     unfit, is first repaired deterministically (repair.hpp: object names, window ends),
///     then sent to the model with the precise facts (line, column, caret and message; the
///     planner's diagnosis of conflicting conjuncts and of the window end that would work),
///     at most `syntax_rounds` model rounds;
///  3. semantic checker: the planned path in words (mission::analyze_path), the spec and the
///     command go to the model; its verdict is read strictly (verdict.hpp) and a rejection
///     goes back to the planning assistant, at most `semantic_rounds` rounds, then the run
///     ends `rejected`.
///
/// One-shot: `agent::run(config, backend, scenario, command)`. Conversation:
/// `agent::converse(config, backend, scenario, person)`: the person talks with the
/// assistant; a reply with a spec ends a turn and is planned; the person accepts the path or
/// not; an accepted segment is kept and the next one starts from its final state, velocity
/// included. The conventional baseline (`approach::conventional`) asks the model for
/// waypoints instead (waypoints.hpp) and judges them by the same task checks, and by the
/// workspace and the speed and acceleration limits a plan keeps: waypoints that break those
/// end `infeasible`, their path kept in the record (judged, and flown if asked) with why.
///
/// Both return a `run_record` with everything a caller reports or saves: the status, the
/// spec, the path (and the planner's states), task checks, every backend call, every
/// attempt, counts and timings (run_record.hpp; record.hpp writes it as JSON).
///
/// Without a model behind the backend (`backend::has_model()` false: the offline
/// translator), the syntax checker repairs deterministically only and the semantic check
/// is skipped; the record says so (`semantic_note`), and no verdict is invented.
///
/// Statuses: satisfied (a verified plan, accepted by the semantic checker when it ran),
/// infeasible (no plan exists for the last spec, syntax rounds spent), invalid_spec (the
/// last spec never parsed), limit (the planner's time ran out without a plan), rejected
/// (semantic rounds spent, or the person rejected the last path), no_spec (no reply held a
/// spec), transcript_exhausted (a replay ran out), error (a backend or solver failure;
/// `backend_failed` tells the first apart).

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "../mission/path_analysis.hpp"
#include "../mission/scenario.hpp"
#include "../mission/task_check.hpp"
#include "../mission/text_map.hpp"
#include "../plan/planner.hpp"
#include "../plan/relax.hpp"
#include "../stl/caret.hpp"
#include "../stl/parse.hpp"
#include "../stl/print_scene.hpp"
#include "../translate/reword.hpp"
#include "../translate/translate.hpp"
#include "backend.hpp"
#include "extract.hpp"
#include "prompts.hpp"
#include "repair.hpp"
#include "run_record.hpp"
#include "verdict.hpp"
#include "waypoints.hpp"

namespace vernacopter::agent {

namespace detail {

inline std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

inline std::string point(const Eigen::MatrixXd& st, Eigen::Index row0, Eigen::Index k) {
  return "(" + fmt(st(row0, k)) + ", " + fmt(st(row0 + 1, k)) + ", " + fmt(st(row0 + 2, k)) + ")";
}

/// One run of the loops: the state that run() and converse() share.
class session {
 public:
  session(const run_config& c, backend& b, const mission::scenario& s, std::string mode)
      : c_(c), b_(b), s_(s), t0_(std::chrono::steady_clock::now()) {
    r_.backend = b.name();
    r_.model = b.has_model() ? c.chat.model : "";
    r_.mode = std::move(mode);
    r_.approach = to_string(c.approach);
    r_.scenario = s.name;
    r_.times = to_string(c.times);
    r_.syntax_checker = c.syntax_checker;
    r_.semantic_checker = c.semantic_checker;
    r_.dt = s.dt;
    if (c.semantic_checker && !b.has_model())
      r_.semantic_note =
          "skipped: the " + b.name() +
          " backend has no model to judge the path; the independent robustness check and the "
          "task checks stand";
  }

  run_record& record() { return r_; }

  // ---- one-shot -----------------------------------------------------------------------------

  void one_shot(std::string_view command) {
    r_.commands.emplace_back(command);
    const std::string& prompt = c_.approach == approach::conventional ? c_.prompts.conventional
                                                                      : c_.prompts.planner_one_shot;
    r_.messages.push_back(system_message(fill(prompt, prompt_values(s_))));
    r_.messages.push_back(person_message(std::string(command)));
    show("command: " + std::string(command) + "\n");
    outcome o;
    if (auto spec = ask_for_spec())
      o = pursue(s_, std::string(command), *spec, 0);
    else
      o = {run_status::no_spec, no_spec_reason_, std::nullopt};
    if (o.status == run_status::infeasible || o.status == run_status::limit) {
      show_offers(nullptr, std::string(command));
      if (c_.take_first_relaxation && !offers_.offers.empty())
        o = relaxed(s_, std::string(command), 0, 0, o.reason);
    }
    finish(o, false);
  }

  // ---- conversation -------------------------------------------------------------------------

  void talk(person& p) {
    r_.messages.push_back(
        system_message(fill(c_.approach == approach::conventional ? c_.prompts.conventional
                                                                  : c_.prompts.planner_conversation,
                            prompt_values(s_))));
    mission::scenario seg = s_;
    std::string command;  // the person's words since the last accepted segment
    std::optional<outcome> last;
    bool person_rejected = false;
    double offset = 0;
    for (;;) {
      std::optional<std::string> words = p.say();
      if (!words) break;
      r_.commands.push_back(*words);
      command += (command.empty() ? "" : "\n") + *words;
      r_.messages.push_back(person_message(*words));
      const chat_reply reply = chat(purpose::planner, r_.messages);
      r_.messages.push_back(assistant_message(reply.text));
      std::string spec;
      try {
        spec = extract(reply.text);
      } catch (const extract_error&) {
        show("assistant: " + reply.text + "\n");
        continue;  // a question or an explanation: the person answers
      }
      show("assistant: " + reasoning_of(reply.text) + "\n");
      const int index = static_cast<int>(r_.segments.size());
      outcome o = pursue(seg, command, spec, index);
      last = o;
      person_rejected = false;
      if ((o.status == run_status::infeasible || o.status == run_status::limit) &&
          !offers_.offers.empty()) {
        show_offers(&seg, *words);  // the words the offline translator read
        if (const auto k = p.choose(r_.relaxations)) {
          o = relaxed(seg, command, index, *k, o.reason);
          o.seg->time_offset = offset;
          o.seg->accepted = true;
          show("flying offer " + std::to_string(*k + 1) + ": " + o.seg->relaxation + "\n");
          r_.messages.push_back(feedback_message(
              "No plan satisfies the command as given; the person chose to fly this instead: " +
              o.seg->relaxation + ", the formula <" + o.seg->formula + ">."));
          accept_segment(seg, *o.seg, index, offset);
          command.clear();
          last.reset();
          any_relaxed_ = true;
          continue;
        }
      }
      if (o.status != run_status::satisfied) {
        r_.messages.push_back(
            feedback_message("The planner could not use that: " + o.reason +
                             "\nWait for the person; they may rephrase or add to the command."));
        show("status: " + std::string(to_string(o.status)) + ": " +
             std::string(headline(o.reason)) + "\n");
        continue;
      }
      o.seg->time_offset = offset;
      show("path:\n" + o.seg->analysis + o.seg->tasks.text());
      if (!p.accept(*o.seg)) {
        person_rejected = true;
        r_.messages.push_back(feedback_message(
            "The person did not accept this path. Wait for them to say what to change."));
        continue;
      }
      o.seg->accepted = true;
      accept_segment(seg, *o.seg, index, offset);
      command.clear();
      last.reset();
    }
    if (!r_.segments.empty()) {
      finish_segments();
      return;
    }
    if (!last) {
      finish({run_status::no_spec, "the conversation ended without a specification", {}}, false);
      return;
    }
    if (last->status == run_status::satisfied && person_rejected)
      finish({run_status::rejected, "the person did not accept the last path", last->seg}, false);
    else
      finish(*last, false);
  }

  /// Ends the record: counts, timings.
  void close() {
    r_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

  void fail(run_status st, std::string reason, bool backend_failed) {
    r_.status = st;
    r_.reason = std::move(reason);
    r_.backend_failed = backend_failed;
    show("status: " + std::string(to_string(st)) + ": " + r_.reason + "\n");
  }

 private:
  struct outcome {
    run_status status = run_status::error;
    std::string reason;
    std::optional<segment_record> seg;
  };

  static std::string prompt_triple(const std::array<double, 3>& p) { return detail::triple(p); }

  void show(const std::string& text) const {
    if (c_.log) *c_.log << text << std::flush;
  }

  chat_reply chat(purpose p, const conversation& messages) {
    const chat_reply reply = b_.chat(p, messages, c_.chat);
    ++r_.llm_calls;
    r_.llm_seconds += reply.seconds;
    if (reply.prompt_tokens || reply.completion_tokens) r_.tokens_reported = true;
    r_.prompt_tokens += reply.prompt_tokens.value_or(0);
    r_.completion_tokens += reply.completion_tokens.value_or(0);
    r_.calls.push_back({p, static_cast<int>(r_.segments.size()), reply.text, reply.seconds,
                        reply.tries, reply.prompt_tokens, reply.completion_tokens, reply.note});
    return reply;
  }

  std::string extract(const std::string& reply) const {
    return c_.approach == approach::conventional ? extract_waypoints(reply)
                                                 : extract_spec(reply).spec;
  }
  static std::string reasoning_of(const std::string& reply) {
    try {
      const auto e = extract_spec(reply);
      return e.reasoning.empty() ? "<" + e.spec + ">" : e.reasoning + "\n<" + e.spec + ">";
    } catch (const extract_error&) {
      return reply;
    }
  }

  /// An accepted segment kept: the next one starts where it ends, velocity included.
  void accept_segment(mission::scenario& seg, const segment_record& done, int index,
                      double& offset) {
    offset += seg.steps() * seg.dt;
    const auto& st = done.states;
    if (st.cols() > 0) {
      const Eigen::Index k = st.cols() - 1;
      seg.start = {st(0, k), st(1, k), st(2, k)};
      for (std::size_t i = 0; i < 3; ++i)
        seg.start_velocity[i] =
            std::clamp(st(static_cast<Eigen::Index>(3 + i), k), -seg.max_speed, seg.max_speed);
    } else if (!done.path.empty()) {
      seg.start = done.path.back().p;
      seg.start_velocity = {0, 0, 0};
    }
    r_.segments.push_back(done);
    r_.messages.push_back(feedback_message(
        "The person accepted this path as segment " + std::to_string(index + 1) +
        ". The drone is now at " + prompt_triple(seg.start) + " moving at " +
        prompt_triple(seg.start_velocity) + " m/s. The next segment starts there and lasts " +
        detail::prompt_number(seg.steps() * seg.dt) +
        " s again. Wait for the person's next command."));
    show("segment " + std::to_string(index + 1) + " accepted; the next one starts at " +
         prompt_triple(seg.start) + "\n");
  }

  /// The ranked relaxations of a spec without a plan (plan/relax.hpp), in the time its
  /// planning left of the limit; recorded, and returned as text for the syntax checker.
  std::string relax(const mission::scenario& seg, const stl::formula& f, const plan::result& pr) {
    offers_ = plan::relaxations(
        seg, f, c_.planner,
        {plan::relaxation_budget(c_.planner, pr), pr.diagnosis ? &*pr.diagnosis : nullptr,
         pr.status == plan::status::limit});
    given_ = f;
    r_.relaxations.clear();
    const stl::scene scene = seg.scene();
    for (const auto& x : offers_.offers)
      r_.relaxations.push_back({std::string(plan::to_string(x.kind)),
                                x.description,
                                stl::to_string(x.formula, scene),
                                x.change,
                                x.unit,
                                x.safety,
                                x.plan.effort,
                                x.plan.robustness,
                                {}});
    r_.relaxations_seconds += offers_.seconds;
    r_.first_offer_seconds = offers_.first_offer_seconds;
    r_.relaxations_complete = offers_.complete;
    return offers_.text;
  }

  /// The offers in words, each with its path (a top view, and the planned flight in words).
  /// Without a model (the offline translator), each offer that moves a time or a limit the
  /// person said is also said in their words (translate/reword.hpp), and recorded so.
  void show_offers(const mission::scenario* seg, const std::string& command) {
    if (offers_.offers.empty()) {
      if (c_.offer_relaxations) show(offers_.text);
      return;
    }
    std::vector<std::string> notes(offers_.offers.size());
    if (!b_.has_model())
      for (std::size_t k = 0; k < offers_.offers.size(); ++k)
        if (auto w = in_words(seg ? *seg : s_, command, given_, offers_.offers[k].formula)) {
          notes[k] = "in your words: " + *w;
          r_.relaxations.at(k).words = *w;
        }
    show(plan::offers_text(offers_, notes));
    if (!seg) return;
    for (std::size_t k = 0; k < offers_.offers.size(); ++k) {
      const plan::result& pr = offers_.offers[k].plan;
      show("offer " + std::to_string(k + 1) + ", the path (top view: S start, E end, G goal, # " +
           "obstacle, K key, D door):\n" + mission::text_map(*seg, pr.path()) +
           mission::analyze_path(pr.path(), *seg).text());
    }
  }

  /// The offer `f` said in the command's words, if the offline translator reads the changed
  /// command as f itself (the fewest decimals that do): what the words say is what is flown.
  static std::optional<std::string> in_words(const mission::scenario& seg,
                                             const std::string& command, const stl::formula& given,
                                             const stl::formula& f) {
    for (int digits = 0; digits <= 2; ++digits) {
      const auto w = translate::reword(command, given, f, seg.dt, digits);
      if (!w) return std::nullopt;
      const translate::translation t = translate::translate(w->command, seg);
      if (!t.refused && t.spec && translate::same_formula(*t.spec, f)) return w->text();
    }
    return std::nullopt;
  }

  /// Offer k flown instead of the spec without a plan: a segment of status relaxed.
  outcome relaxed(const mission::scenario& seg, const std::string& command, int index,
                  std::size_t k, const std::string& why) {
    const plan::relaxation& x = offers_.offers.at(k);
    segment_record s;
    s.index = index;
    s.command = command;
    s.formula = r_.relaxations.at(k).formula;
    s.spec = s.formula;
    s.start = seg.start;
    s.start_velocity = seg.start_velocity;
    s.states = x.plan.states;
    s.path = x.plan.path();
    s.robustness = x.plan.robustness;
    s.relaxation = x.description;
    describe(s, seg);
    return {run_status::relaxed,
            "relaxed: flew \"" + x.description + "\" (" + std::string(headline(why)) +
                " for the task as given)",
            s};
  }

  /// Replies until one holds a spec, nudging; nothing when none does.
  std::optional<std::string> ask_for_spec() {
    for (;;) {
      const chat_reply reply = chat(purpose::planner, r_.messages);
      r_.messages.push_back(assistant_message(reply.text));
      try {
        std::string spec = extract(reply.text);
        show("assistant: " + reasoning_of(reply.text) + "\n");
        return spec;
      } catch (const extract_error& e) {
        show("assistant: " + reply.text + "\n");
        if (reply.refused) {
          no_spec_reason_ = "the " + b_.name() + " backend declined: " + detail::trim(reply.text);
          return std::nullopt;
        }
        if (r_.nudges >= c_.max_nudges) {
          no_spec_reason_ = "no reply held a specification (" + std::to_string(r_.nudges) +
                            " nudges): " + e.what();
          return std::nullopt;
        }
        ++r_.nudges;
        r_.messages.push_back(feedback_message(
            std::string(e.what()) + ". Reply with the complete " +
            (c_.approach == approach::conventional ? "waypoint lists" : "formula") +
            " between < and >."));
      }
    }
  }

  stl::parse_options parse_options(const mission::scenario& seg) const {
    return seg.parse_options(c_.times == time_unit::seconds);
  }

  /// A planned segment that satisfies its spec, or why there is none.
  struct realized {
    run_status status = run_status::error;
    std::string reason;
    segment_record seg;
  };

  /// Loop 2 for one spec: parse, repair, plan; the syntax checker's rounds.
  realized realize(const mission::scenario& seg, const std::string& command, std::string text,
                   int index) {
    const bool model_rounds = c_.syntax_checker && b_.has_model();
    offers_ = {};
    const stl::scene scene = seg.scene();
    const stl::parse_options po = parse_options(seg);
    std::string source = "planner";
    int rounds = 0, repairs = 0;
    for (;;) {
      attempt_record a;
      a.segment = index;
      a.source = source;
      a.spec = text;
      std::string facts;
      run_status failure = run_status::invalid_spec;
      if (c_.approach == approach::conventional) {
        try {
          auto points = parse_waypoints(text);
          realized out;
          out.status = run_status::satisfied;
          out.seg.index = index;
          out.seg.command = command;
          out.seg.spec = text;
          out.seg.start = seg.start;
          out.seg.start_velocity = seg.start_velocity;
          out.seg.path = waypoint_path(std::move(points), seg);
          a.formula = text;
          a.planner_status = "waypoints";
          // Judged like a plan: the drone's workspace and limits hold for waypoints too.
          if (const auto j = judge_waypoint_path(out.seg.path, seg); !j.flyable()) {
            out.status = run_status::infeasible;
            out.reason = "the waypoints cannot be flown: " + j.text();
            a.planner_status = "infeasible";
            a.message = out.reason;
          }
          r_.attempts.push_back(a);
          return out;
        } catch (const waypoint_error& e) {
          a.error = e.what();
          r_.attempts.push_back(a);
          if (!c_.syntax_checker || rounds >= c_.syntax_rounds)
            return {run_status::invalid_spec,
                    std::string("the waypoints cannot be read: ") + e.what(),
                    {}};
          // The baseline has no separate syntax checker: the planner hears the error.
          ++rounds;
          ++r_.syntax_rounds;
          r_.messages.push_back(feedback_message(std::string("Your waypoints cannot be read: ") +
                                                 e.what() +
                                                 ". Reply with three lists [[x...], [y...], "
                                                 "[z...]] of equal length between < and >."));
          const chat_reply reply = chat(purpose::planner, r_.messages);
          r_.messages.push_back(assistant_message(reply.text));
          try {
            text = extract_waypoints(reply.text);
          } catch (const extract_error&) {
          }
          source = "planner";
          continue;
        }
      }
      stl::formula f;
      std::vector<stl::parse_warning> warnings;
      try {
        f = stl::parse(text, scene, po, &warnings);
        for (const auto& w : warnings) {
          a.warnings.push_back(w.what());
          show("spec warning: " + w.what() + "\n");
        }
      } catch (const stl::parse_error& e) {
        a.error = e.what();
        if (c_.syntax_checker && repairs < 32)
          if (auto rep = repair_spec(text, e, seg, po)) {
            a.repair = rep->description;
            r_.attempts.push_back(a);
            show("repaired: " + rep->description + "\n");
            ++repairs;
            ++r_.repairs;
            text = rep->text;
            source = "repair";
            continue;
          }
        r_.attempts.push_back(a);
        show("spec error: " + std::string(e.what()) + "\n");
        facts = "It cannot be read: " + std::string(e.what()) + "\n" +
                stl::caret_text(text, e.line(), e.column()) + "Expected there: " + e.expected() +
                ".";
        if (!model_rounds || rounds >= c_.syntax_rounds)
          return {run_status::invalid_spec, e.what(), {}};
      }
      if (facts.empty()) {
        a.formula = stl::to_string(f, scene);
        show("spec: " + a.formula + "\n");
        plan::options po2 = c_.planner;
        if (c_.offer_relaxations) po2 = plan::sharing_with_relaxations(po2);
        const plan::result pr = plan::solve(seg, f, po2);
        a.planner_status = std::string(plan::to_string(pr.status));
        a.message = pr.message;
        a.robustness = pr.robustness;
        a.planner_seconds = pr.stats.seconds;
        r_.planner_seconds += pr.stats.seconds;
        r_.attempts.push_back(a);
        show("planner: " + a.planner_status +
             (pr.status == plan::status::satisfied ? ", robustness " + fmt(pr.robustness)
                                                   : ": " + pr.message) +
             "\n");
        switch (pr.status) {
          case plan::status::satisfied: {
            realized out;
            out.status = run_status::satisfied;
            segment_record& s = out.seg;
            s.index = index;
            s.command = command;
            s.spec = text;
            s.formula = a.formula;
            s.start = seg.start;
            s.start_velocity = seg.start_velocity;
            s.states = pr.states;
            s.path = pr.path();
            s.robustness = pr.robustness;
            return out;
          }
          case plan::status::infeasible:
            failure = run_status::infeasible;
            facts = "The planner found that no flight satisfies it.\n" + pr.message;
            break;
          case plan::status::invalid_spec:
            failure = run_status::invalid_spec;
            facts = "The planner cannot use it: " + pr.message;
            break;
          case plan::status::limit:
            // Undecided: the offers too (said to be for a task that may have a plan).
            offers_ = {};
            if (c_.offer_relaxations) relax(seg, f, pr);
            return {run_status::limit, pr.message, {}};
          case plan::status::unverified:
          case plan::status::error:
            return {run_status::error, "planner: " + pr.message, {}};
        }
        offers_ = {};
        if (failure == run_status::infeasible && c_.offer_relaxations)
          facts += "\n" + relax(seg, f, pr);
        if (!model_rounds || rounds >= c_.syntax_rounds) return {failure, pr.message, {}};
        // What the parser doubted may be why (a window cut at the scenario's end, say).
        for (const auto& w : a.warnings) facts += "\nThe parser also warned: " + w;
      }
      // The model's round: the spec and the facts to the syntax checker.
      ++rounds;
      ++r_.syntax_rounds;
      conversation m{system_message(fill(c_.prompts.syntax_checker, prompt_values(seg))),
                     feedback_message("The person's command:\n" + command + "\n\nThe formula:\n<" +
                                      text + ">\n\n" + facts)};
      const chat_reply reply = chat(purpose::syntax_checker, m);
      show("syntax checker: " + reply.text + "\n");
      try {
        text = extract_spec(reply.text).spec;
      } catch (const extract_error&) {
        // The round is spent; the same text fails again and uses the next one.
      }
      source = "syntax_checker";
    }
  }

  /// Fills in the analysis and the task checks of a planned segment.
  void describe(segment_record& s, const mission::scenario& seg) const {
    s.analysis = mission::analyze_path(s.path, seg).text();
    s.tasks = mission::check_tasks(s.path, seg);
    if (c_.approach == approach::conventional) judge_waypoint_path(s.path, seg).apply(s.tasks);
  }

  /// Loops 2 and 3 from a reply's spec: realize it, judge it, and on a rejection ask the
  /// planning assistant again.
  outcome pursue(const mission::scenario& seg, const std::string& command, std::string spec,
                 int index) {
    int rounds = 0;
    std::optional<segment_record> last_planned;
    for (;;) {
      realized z = realize(seg, command, spec, index);
      if (z.status != run_status::satisfied) {
        if (z.seg.path.empty()) return {z.status, z.reason, last_planned};
        describe(z.seg, seg);  // waypoints that cannot be flown: kept, to be judged and flown
        return {z.status, z.reason, z.seg};
      }
      describe(z.seg, seg);
      last_planned = z.seg;
      if (!c_.semantic_checker) return {run_status::satisfied, "", z.seg};
      if (!b_.has_model()) {
        z.seg.verdict = "skipped";
        r_.attempts.back().verdict = "skipped";
        return {run_status::satisfied, "", z.seg};
      }
      ++rounds;
      ++r_.semantic_rounds;
      const std::string shown_spec =
          c_.approach == approach::conventional ? z.seg.spec : z.seg.formula;
      conversation m{
          system_message(fill(c_.prompts.semantic_checker, prompt_values(seg))),
          feedback_message("The person's command:\n" + command + "\n\nThe " +
                           (c_.approach == approach::conventional ? "waypoints" : "STL formula") +
                           " it was planned from:\n" + shown_spec + "\n\nThe planned flight:\n" +
                           z.seg.analysis)};
      const chat_reply reply = chat(purpose::semantic_checker, m);
      const verdict v = parse_verdict(reply.text);
      z.seg.verdict = std::string(to_string(v.value));
      r_.attempts.back().verdict = z.seg.verdict;
      r_.attempts.back().verdict_text = v.reasoning;
      show("semantic checker: " + z.seg.verdict +
           (reply.note.empty() ? "" : " (" + reply.note + ")") +
           (v.reasoning.empty() ? "" : ": " + v.reasoning) + "\n");
      last_planned = z.seg;
      if (v.accepted()) return {run_status::satisfied, "", z.seg};
      const std::string why =
          v.value == verdict::kind::no_verdict
              ? "the checker gave no clear verdict (counted as a rejection): " + v.reasoning
              : v.reasoning;
      if (rounds >= c_.semantic_rounds)
        return {run_status::rejected,
                "the semantic checker rejected " + std::to_string(rounds) +
                    (rounds == 1 ? " path" : " paths") + "; last: " + why,
                last_planned};
      r_.messages.push_back(feedback_message(
          "The flight planned from your " +
          std::string(c_.approach == approach::conventional ? "waypoints" : "formula") + " <" +
          shown_spec + "> was checked against the command and rejected:\n" + why +
          "\nReply with a new " +
          (c_.approach == approach::conventional ? "waypoint list" : "formula") +
          " that fixes this, between < and >."));
      auto next = ask_for_spec();
      if (!next) return {run_status::no_spec, no_spec_reason_, last_planned};
      spec = *next;
    }
  }

  /// The record's final fields from one outcome (one-shot, or a conversation without an
  /// accepted segment).
  void finish(const outcome& o, bool) {
    r_.status = o.status;
    r_.reason = o.reason;
    if (o.seg) {
      segment_record s = *o.seg;
      if (o.status == run_status::satisfied || o.status == run_status::relaxed) {
        s.accepted = true;
        r_.segments.push_back(s);
      }
      adopt({s});
    }
    show("status: " + std::string(to_string(r_.status)) +
         (r_.reason.empty() ? "" : ": " + std::string(headline(r_.reason))) + "\n");
  }

  void finish_segments() {
    r_.status = any_relaxed_ ? run_status::relaxed : run_status::satisfied;
    r_.reason.clear();
    adopt(r_.segments);
    show("status: " + std::string(to_string(r_.status)) + ", " +
         std::to_string(r_.segments.size()) + " segment" + (r_.segments.size() == 1 ? "" : "s") +
         "\n");
  }

  /// The final path, states, spec and checks from segments end to end.
  void adopt(const std::vector<segment_record>& segs) {
    mission::path all;
    Eigen::MatrixXd states;
    double rho = std::numeric_limits<double>::infinity();
    std::string spec, formula;
    double offset = 0;
    for (const auto& s : segs) {
      for (std::size_t i = all.empty() ? 0 : 1; i < s.path.size(); ++i)
        all.push_back({s.path[i].t + offset, s.path[i].p});
      offset = all.empty() ? 0 : all.back().t;
      if (s.states.cols() > 0) {
        const Eigen::Index skip = states.cols() > 0 ? 1 : 0;
        Eigen::MatrixXd grown(6, states.cols() + s.states.cols() - skip);
        if (states.cols() > 0) grown.leftCols(states.cols()) = states;
        grown.rightCols(s.states.cols() - skip) = s.states.rightCols(s.states.cols() - skip);
        states = std::move(grown);
      }
      if (!std::isnan(s.robustness)) rho = std::min(rho, s.robustness);
      spec += (spec.empty() ? "" : "\n") + s.spec;
      formula += (formula.empty() ? "" : "\n") + s.formula;
    }
    r_.path = std::move(all);
    r_.states = std::move(states);
    r_.robustness = std::isinf(rho) ? std::numeric_limits<double>::quiet_NaN() : rho;
    r_.spec = spec;
    r_.formula = formula;
    if (!r_.path.empty()) {
      mission::task_report t = mission::check_tasks(r_.path, s_);
      if (c_.approach == approach::conventional) judge_waypoint_path(r_.path, s_).apply(t);
      r_.goal_reaching = t.goal_reaching;
      r_.collision_free = t.collision_free;
      r_.task_problems = t.problems;
      r_.path_analysis = mission::analyze_path(r_.path, s_).text();
    }
  }

  const run_config& c_;
  backend& b_;
  const mission::scenario& s_;
  run_record r_;
  std::chrono::steady_clock::time_point t0_;
  std::string no_spec_reason_;
  plan::relaxation_report offers_;  ///< for the last spec without a plan
  stl::formula given_;              ///< that spec
  bool any_relaxed_ = false;        ///< a segment flies an offer
};

template <class Body>
run_record guarded(session& s, Body&& body) {
  try {
    body();
  } catch (const transcript_exhausted& e) {
    s.fail(run_status::transcript_exhausted, e.what(), false);
  } catch (const backend_error& e) {
    s.fail(run_status::error, std::string("backend: ") + e.what(), true);
  } catch (const prompt_error& e) {
    s.fail(run_status::error, e.what(), false);
  } catch (const std::exception& e) {
    s.fail(run_status::error, e.what(), false);
  }
  s.close();
  return std::move(s.record());
}

}  // namespace detail

/// One-shot: plans `command` in scenario `s` through the loops (see the file comment).
/// Never throws for what a backend, a model or the planner does: the record's status and
/// reason say what happened.
inline run_record run(const run_config& c, backend& b, const mission::scenario& s,
                      std::string_view command) {
  detail::session ses(c, b, s, "one_shot");
  return detail::guarded(ses, [&] { ses.one_shot(command); });
}

/// Conversation mode with `p` (see the file comment).
inline run_record converse(const run_config& c, backend& b, const mission::scenario& s, person& p) {
  detail::session ses(c, b, s, "conversation");
  return detail::guarded(ses, [&] { ses.talk(p); });
}

}  // namespace vernacopter::agent
