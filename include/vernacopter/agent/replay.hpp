#pragma once
/// \file
/// Recorded transcripts and `replay_backend`, which serves a recording's replies in order.
///
///     auto runs = agent::read_transcripts("vernacopter-transcripts.jsonl");
///     agent::replay_backend b(runs.at(7));
///     auto reply = b.chat(agent::purpose::planner, messages, {});   // the recorded reply
///
/// The file format is that of share/vernacopter/corpus/vernacopter-transcripts.jsonl, one JSON
/// object a line: source, mode (automatic | conversation), scenario, run, model, syntax_checker,
/// semantic_checker, original_task_accomplished, messages [{role, content}]. The records that
/// `vernacopter plan --transcript-out` writes (record.hpp) add `calls`: every backend call
/// with its purpose and reply; `times` (steps | seconds: how bare numbers in their specs read);
/// and an `origin` per message.
///
/// What is served:
/// - with `calls` (our own records): each purpose's recorded replies in order;
/// - otherwise (the corpus) the messages are read in order. The planning assistant gets the
///   next `assistant` message; the person (conversation mode) the next `user` message. A
///   checker gets the `system` message right after the reply it judges when it is its verdict
///   (`Specification checker: ...` or `Syntax checker: ...`; the original wrote these into the
///   conversation). The original recorded only rejections: when the semantic checker was on
///   and no verdict follows a reply, the run went on as after an acceptance, so the replay
///   serves `<accepted>` with `chat_reply::note` saying that the recording implies it.
/// - anything else (more replies than recorded, a checker the recording did not run) throws
///   `transcript_exhausted`.
///
/// Reading is bounded (transcript_limits: 32 MiB a line, 1 GiB a file, a million transcripts)
/// and opens regular files only (io::open_regular_file: a FIFO would block, /dev/zero never
/// ends); `read_transcript` keeps only the transcript asked for.

#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "../io/bounded_read.hpp"
#include "backend.hpp"
#include "run_record.hpp"

namespace vernacopter::agent {

struct recorded_call {
  agent::purpose purpose = purpose::planner;
  std::string reply;
};

struct transcript {
  std::string source, mode, scenario, run, model;
  bool syntax_checker = false, semantic_checker = false;
  std::optional<bool> original_task_accomplished;
  conversation messages;
  std::vector<recorded_call> calls;  ///< empty for the corpus
  /// How bare numbers in the recorded specs read: the corpus's are step indices.
  std::string times = "steps";

  /// The person's first words (the command of a one-shot run), or empty.
  std::string first_command() const {
    for (const auto& m : messages)
      if (m.role == role::user && m.origin == origin::person) return m.content;
    return {};
  }
};

class transcript_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {

inline std::string json_text(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return {};
  if (j[key].is_string()) return j[key].get<std::string>();
  return j[key].dump();
}

}  // namespace detail

/// One transcript from its JSON object; `where` prefixes errors.
inline transcript transcript_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw transcript_error(where + ": expected a JSON object");
  transcript t;
  t.source = detail::json_text(j, "source");
  t.mode = detail::json_text(j, "mode");
  t.scenario = detail::json_text(j, "scenario");
  t.run = detail::json_text(j, "run");
  t.model = detail::json_text(j, "model");
  if (j.contains("times") && j["times"].is_string()) t.times = j["times"].get<std::string>();
  if (!parse_time_unit(t.times))
    throw transcript_error(where + ": times must be \"steps\" or \"seconds\"");
  auto flag = [&](const char* k) { return j.contains(k) && j[k].is_boolean() && j[k].get<bool>(); };
  t.syntax_checker = flag("syntax_checker");
  t.semantic_checker = flag("semantic_checker");
  if (j.contains("original_task_accomplished") && j["original_task_accomplished"].is_boolean())
    t.original_task_accomplished = j["original_task_accomplished"].get<bool>();
  if (j.contains("messages")) {
    if (!j["messages"].is_array()) throw transcript_error(where + ": messages must be an array");
    std::size_t i = 0;
    for (const auto& m : j["messages"]) {
      const std::string at = where + ": messages[" + std::to_string(i++) + "]";
      if (!m.is_object() || !m.contains("role") || !m["role"].is_string() ||
          !m.contains("content") || !m["content"].is_string())
        throw transcript_error(at + ": expected {\"role\": ..., \"content\": \"...\"}");
      const auto r = parse_role(m["role"].get<std::string>());
      if (!r) throw transcript_error(at + ": unknown role '" + m["role"].get<std::string>() + "'");
      message msg{*r, m["content"].get<std::string>(), origin::person};
      msg.origin = *r == role::assistant ? origin::model
                   : *r == role::system  ? origin::prompt
                                         : origin::person;
      if (m.contains("origin") && m["origin"].is_string())
        if (auto o = parse_origin(m["origin"].get<std::string>())) msg.origin = *o;
      t.messages.push_back(std::move(msg));
    }
  }
  if (j.contains("calls") && j["calls"].is_array()) {
    std::size_t i = 0;
    for (const auto& c : j["calls"]) {
      const std::string at = where + ": calls[" + std::to_string(i++) + "]";
      if (!c.is_object() || !c.contains("purpose") || !c["purpose"].is_string() ||
          !c.contains("reply") || !c["reply"].is_string())
        throw transcript_error(at + ": expected {\"purpose\": ..., \"reply\": \"...\"}");
      const auto p = parse_purpose(c["purpose"].get<std::string>());
      if (!p) throw transcript_error(at + ": unknown purpose");
      t.calls.push_back({*p, c["reply"].get<std::string>()});
    }
  }
  return t;
}

/// What a transcript file may hold: a bigger line or file, or more transcripts, is refused
/// (transcript_error naming the bound), so a hostile file costs bounded memory and time. A
/// line is one run (every reply twice: in the messages and in the calls); the HTTP backend
/// refuses replies over 16 MiB.
struct transcript_limits {
  std::size_t line_bytes = 32u << 20;  ///< 32 MiB
  std::size_t file_bytes = 1u << 30;   ///< 1 GiB
  std::size_t transcripts = 1000000;   ///< eval's most trials
};

/// Calls `each(transcript, index)` for every transcript of the JSON-lines stream `in` (blank
/// lines skipped), in order, until it returns false; `name` (the file) prefixes errors, with
/// the line number. Returns the number of transcripts read.
template <class Each>
std::size_t for_each_transcript(std::istream& in, const std::string& name, Each&& each,
                                const transcript_limits& limits = {}) {
  std::string line;
  std::size_t bytes = 0, count = 0;
  for (std::size_t n = 1;; ++n) {
    const io::line_end e = io::read_line(in, line, limits.line_bytes);
    const std::string where = name + ":" + std::to_string(n);
    if (e == io::line_end::none) break;
    if (e == io::line_end::too_long)
      throw transcript_error(where + ": the line is longer than the limit of " +
                             io::size_text(limits.line_bytes));
    bytes += line.size() + 1;
    if (bytes > limits.file_bytes)
      throw transcript_error(name + ": the transcript file is larger than the limit of " +
                             io::size_text(limits.file_bytes));
    if (in.bad()) throw transcript_error(where + ": read error");
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (count == limits.transcripts)
      throw transcript_error(name + ": more than " + std::to_string(limits.transcripts) +
                             " transcripts, the limit");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      throw transcript_error(where + ": invalid JSON: " + e.what());
    }
    if (!each(transcript_from_json(j, where), count++)) break;
    if (e == io::line_end::end) break;
  }
  return count;
}

/// The JSON-lines file `file`, opened (a regular file only: io::open_regular_file).
inline std::ifstream open_transcript_file(const std::string& file) {
  try {
    return io::open_regular_file(file, "transcript file");
  } catch (const io::read_error& e) {
    throw transcript_error(e.what());
  }
}

/// Every transcript of a JSON-lines file (blank lines skipped).
inline std::vector<transcript> read_transcripts(const std::string& file,
                                                const transcript_limits& limits = {}) {
  std::ifstream in = open_transcript_file(file);
  std::vector<transcript> out;
  for_each_transcript(
      in, file,
      [&](transcript t, std::size_t) {
        out.push_back(std::move(t));
        return true;
      },
      limits);
  return out;
}

/// Transcript `index` (0-based) of a file; a transcript_error naming the count otherwise. Only
/// that one is kept.
inline transcript read_transcript(const std::string& file, std::size_t index) {
  std::ifstream in = open_transcript_file(file);
  std::optional<transcript> found;
  const std::size_t n = for_each_transcript(in, file, [&](transcript t, std::size_t k) {
    if (k != index) return true;
    found = std::move(t);
    return false;
  });
  if (!found)
    throw transcript_error(file + " holds " + std::to_string(n) +
                           " transcripts; there is no index " + std::to_string(index));
  return std::move(*found);
}

class replay_backend : public backend {
 public:
  explicit replay_backend(transcript t) : t_(std::move(t)) {}

  std::string name() const override { return std::string(to_string(backend_kind::replay)); }
  bool deterministic() const override { return true; }
  const transcript& recording() const { return t_; }

  chat_reply chat(purpose p, const conversation&, const chat_options&) override {
    ++calls_;
    if (!t_.calls.empty()) return from_calls(p);
    switch (p) {
      case purpose::planner:
        return reply(next(role::assistant, "assistant reply"));
      case purpose::syntax_checker:
        return verdict("Syntax checker:", false);
      case purpose::semantic_checker:
        return verdict("Specification checker:", t_.semantic_checker);
    }
    throw transcript_exhausted("unknown purpose");
  }

  /// The person's next recorded words (conversation mode), or nothing when none are left.
  std::optional<std::string> next_person_turn() {
    for (std::size_t i = pos_; i < t_.messages.size(); ++i)
      if (is_person(t_.messages[i])) {
        pos_ = i + 1;
        return t_.messages[i].content;
      }
    return std::nullopt;
  }
  bool person_turns_left() const {
    for (std::size_t i = pos_; i < t_.messages.size(); ++i)
      if (is_person(t_.messages[i])) return true;
    return false;
  }
  int calls() const { return calls_; }

 private:
  static bool is_person(const message& m) {
    return m.role == role::user && m.origin == origin::person;
  }
  static chat_reply reply(std::string text) {
    chat_reply r;
    r.text = std::move(text);
    return r;
  }

  std::string next(role r, const char* what) {
    for (std::size_t i = pos_; i < t_.messages.size(); ++i)
      if (t_.messages[i].role == r && t_.messages[i].origin == origin::model) {
        pos_ = i + 1;
        return t_.messages[i].content;
      }
    throw transcript_exhausted(std::string("the recording holds no further ") + what + " (" +
                               std::to_string(served(r)) + " served)");
  }

  std::size_t served(role r) const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < pos_ && i < t_.messages.size(); ++i) n += t_.messages[i].role == r;
    return n;
  }

  chat_reply verdict(std::string_view prefix, bool implied_accept) {
    if (pos_ < t_.messages.size()) {
      const message& m = t_.messages[pos_];
      if (m.role == role::system && std::string_view(m.content).starts_with(prefix)) {
        ++pos_;
        // The original's request for a new spec follows; the loop writes its own.
        if (pos_ < t_.messages.size() && t_.messages[pos_].role == role::system &&
            !std::string_view(t_.messages[pos_].content).starts_with("Specification checker:") &&
            !std::string_view(t_.messages[pos_].content).starts_with("Syntax checker:"))
          ++pos_;
        std::string_view text = m.content;
        text.remove_prefix(prefix.size());
        while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
        return reply(std::string(text));
      }
    }
    if (implied_accept) {
      chat_reply r = reply("<accepted>");
      r.note =
          "implied by the recording: the original checker accepted here (only rejections "
          "were recorded)";
      return r;
    }
    throw transcript_exhausted(
        prefix.starts_with("Syntax")
            ? std::string("the recording holds no syntax checker reply here (the original left "
                          "none in the conversation)")
            : std::string("the recording holds no semantic checker verdict here (the original "
                          "ran without that checker)"));
  }

  chat_reply from_calls(purpose p) {
    std::size_t& at = cursor_[static_cast<std::size_t>(p)];
    for (; at < t_.calls.size(); ++at)
      if (t_.calls[at].purpose == p) return reply(t_.calls[at++].reply);
    throw transcript_exhausted("the recording holds no further " + std::string(to_string(p)) +
                               " reply");
  }

  transcript t_;
  std::size_t pos_ = 0;
  std::size_t cursor_[3] = {0, 0, 0};
  int calls_ = 0;
};

}  // namespace vernacopter::agent
