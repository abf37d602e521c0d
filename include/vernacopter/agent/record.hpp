#pragma once
/// \file
/// A run's record as JSON: `to_json(run_record)` is what `vernacopter plan --json` prints
/// (and what `vernacopter eval` writes a line of per trial); `transcript_json` is the line
/// that `--transcript-out` appends: the corpus format (share/vernacopter/corpus, readable by
/// replay.hpp) with every backend call, so that the run can be replayed exactly, and the
/// whole result under "result".
///
///     std::cout << agent::to_json(record).dump() << '\n';
///     agent::append_transcript("runs.jsonl", agent::transcript_json(record));
///
/// Numbers that JSON cannot hold (NaN robustness without a plan) are null.

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "../io/json.hpp"
#include "../io/redact.hpp"
#include "run_record.hpp"

namespace vernacopter::agent {

namespace detail {

using io::num;

inline nlohmann::json triple_json(const std::array<double, 3>& p) {
  return {p[0], p[1], p[2]};
}

inline nlohmann::json path_json(const mission::path& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& w : p) out.push_back({w.t, w.p[0], w.p[1], w.p[2]});
  return out;
}

}  // namespace detail

inline nlohmann::json to_json(const attempt_record& a) {
  nlohmann::json j = {{"segment", a.segment},
                      {"source", a.source},
                      {"spec", a.spec},
                      {"formula", a.formula},
                      {"error", a.error},
                      {"warnings", a.warnings},
                      {"repair", a.repair},
                      {"planner_status", a.planner_status},
                      {"message", a.message},
                      {"robustness", detail::num(a.robustness)},
                      {"planner_seconds", a.planner_seconds},
                      {"verdict", a.verdict},
                      {"verdict_text", a.verdict_text}};
  return j;
}

inline nlohmann::json to_json(const segment_record& s) {
  nlohmann::json j = {{"index", s.index},
                      {"command", s.command},
                      {"spec", s.spec},
                      {"formula", s.formula},
                      {"start", detail::triple_json(s.start)},
                      {"start_velocity", detail::triple_json(s.start_velocity)},
                      {"time_offset", s.time_offset},
                      {"robustness", detail::num(s.robustness)},
                      {"goal_reaching", s.tasks.goal_reaching},
                      {"collision_free", s.tasks.collision_free},
                      {"analysis", s.analysis},
                      {"verdict", s.verdict},
                      {"accepted", s.accepted},
                      {"waypoints", detail::path_json(s.path)}};
  if (!s.relaxation.empty()) j["relaxation"] = s.relaxation;
  return j;
}

inline nlohmann::json to_json(const run_record& r) {
  nlohmann::json j = {{"status", std::string(to_string(r.status))},
                      {"reason", r.reason},
                      {"success", r.success()},
                      {"spec", r.spec},
                      {"formula", r.formula},
                      {"robustness", detail::num(r.robustness)},
                      {"goal_reaching", r.goal_reaching},
                      {"collision_free", r.collision_free},
                      {"task_problems", r.task_problems},
                      {"llm_calls", r.llm_calls},
                      {"syntax_rounds", r.syntax_rounds},
                      {"semantic_rounds", r.semantic_rounds},
                      {"nudges", r.nudges},
                      {"repairs", r.repairs},
                      {"seconds", r.seconds},
                      {"llm_seconds", r.llm_seconds},
                      {"planner_seconds", r.planner_seconds},
                      {"backend", r.backend},
                      {"backend_failed", r.backend_failed},
                      {"model", r.model},
                      {"mode", r.mode},
                      {"approach", r.approach},
                      {"scenario", r.scenario},
                      {"times", r.times},
                      {"syntax_checker", r.syntax_checker},
                      {"semantic_checker", r.semantic_checker},
                      {"semantic_note", r.semantic_note},
                      {"commands", r.commands},
                      {"path_analysis", r.path_analysis},
                      {"dt", r.dt},
                      {"waypoints", detail::path_json(r.path)}};
  j["tokens"] = r.tokens_reported ? nlohmann::json{{"prompt", r.prompt_tokens},
                                                   {"completion", r.completion_tokens}}
                                  : nlohmann::json();
  auto& v = j["velocities"] = nlohmann::json::array();
  for (Eigen::Index k = 0; k < r.states.cols(); ++k)
    v.push_back({r.states(3, k), r.states(4, k), r.states(5, k)});
  auto& segs = j["segments"] = nlohmann::json::array();
  for (const auto& s : r.segments) segs.push_back(to_json(s));
  auto& at = j["attempts"] = nlohmann::json::array();
  for (const auto& a : r.attempts) at.push_back(to_json(a));
  auto& rx = j["relaxations"] = nlohmann::json::array();
  for (const auto& x : r.relaxations) {
    rx.push_back({{"kind", x.kind},
                  {"description", x.description},
                  {"formula", x.formula},
                  {"change", x.change},
                  {"unit", x.unit},
                  {"safety", x.safety},
                  {"effort", detail::num(x.effort)},
                  {"robustness", detail::num(x.robustness)}});
    if (!x.words.empty()) rx.back()["words"] = x.words;
  }
  j["relaxations_seconds"] = r.relaxations_seconds;
  j["first_offer_seconds"] = detail::num(r.first_offer_seconds);
  j["relaxations_complete"] = r.relaxations_complete;
  return j;
}

/// The transcript line of a run (see the file comment). `run` names it (a trial number, say).
inline nlohmann::json transcript_json(const run_record& r, const std::string& run = "") {
  nlohmann::json j = {{"source", "vernacopter plan"},
                      {"mode", r.mode == "conversation" ? "conversation" : "automatic"},
                      {"scenario", r.scenario},
                      {"run", run},
                      {"model", r.model.empty() ? r.backend : r.model},
                      {"syntax_checker", r.syntax_checker},
                      // What the recording holds: a skipped checker left no replies to replay.
                      {"semantic_checker", r.semantic_checker && r.semantic_note.empty()},
                      {"task_accomplished", r.success()},
                      {"times", r.times}};
  auto& ms = j["messages"] = nlohmann::json::array();
  for (const auto& m : r.messages)
    ms.push_back({{"role", std::string(to_string(m.role))},
                  {"content", m.content},
                  {"origin", std::string(to_string(m.origin))}});
  auto& cs = j["calls"] = nlohmann::json::array();
  for (const auto& c : r.calls) {
    nlohmann::json cj = {{"purpose", std::string(to_string(c.purpose))},
                         {"segment", c.segment},
                         {"reply", c.reply},
                         {"seconds", c.seconds},
                         {"tries", c.tries}};
    if (c.prompt_tokens) cj["prompt_tokens"] = *c.prompt_tokens;
    if (c.completion_tokens) cj["completion_tokens"] = *c.completion_tokens;
    if (!c.note.empty()) cj["note"] = c.note;
    cs.push_back(std::move(cj));
  }
  j["result"] = to_json(r);
  return j;
}

using io::dump;

/// Appends one line to a JSON-lines file; std::runtime_error if it cannot be written.
inline void append_transcript(const std::string& file, const nlohmann::json& line) {
  io::output_file out(file, std::ios::binary | std::ios::app);  // redacted: no key is saved
  if (out) out << dump(line) << '\n';
  if (!out.close()) throw std::runtime_error("cannot write the transcript file " + file);
}

}  // namespace vernacopter::agent
