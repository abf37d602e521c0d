#pragma once
/// \file
/// Chat messages and the one interface every chat backend implements (OpenAI-compatible
/// HTTP, replay of a recorded transcript, the offline translator, a test's script).
///
///     agent::conversation c{{agent::role::system, prompt}, {agent::role::user, command}};
///     agent::chat_reply r = backend.chat(agent::purpose::planner, c, options);
///     std::cout << r.text << " (" << r.seconds << " s)\n";
///
/// A backend is told what a call is for (`purpose`): the HTTP backend ignores it, but a
/// replay serves the planning assistant's recorded replies and the checkers' recorded
/// verdicts from different places, and the offline translator can only play the planning
/// assistant. Faults are exceptions: `backend_error` (the backend cannot be used: bad URL,
/// rejected key, unreachable after its retries, a reply that is not a chat completion) and
/// `transcript_exhausted` (a replay was asked for more than was recorded).

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "../text/names.hpp"

namespace vernacopter::agent {

enum class role { system, user, assistant };

inline constexpr text::name_table<role, 3> role_names{
    {{role::system, "system"}, {role::user, "user"}, {role::assistant, "assistant"}}};

constexpr std::string_view to_string(role r) {
  return text::name_of(role_names, r);
}

constexpr std::optional<role> parse_role(std::string_view s) {
  return text::parse_name(role_names, s);
}

/// Who wrote a message, beyond its chat role: the loop's own feedback (nudges, checker
/// advice) is a `user` message too, but a translator that answers commands must not read it
/// as one.
enum class origin { prompt, person, loop, model };

inline constexpr text::name_table<origin, 4> origin_names{{{origin::prompt, "prompt"},
                                                           {origin::person, "person"},
                                                           {origin::loop, "loop"},
                                                           {origin::model, "model"}}};

constexpr std::string_view to_string(origin o) {
  return text::name_of(origin_names, o);
}

constexpr std::optional<origin> parse_origin(std::string_view s) {
  return text::parse_name(origin_names, s);
}

struct message {
  agent::role role = role::user;
  std::string content;
  agent::origin origin = origin::person;
  friend bool operator==(const message&, const message&) = default;
};

using conversation = std::vector<message>;

inline message system_message(std::string text) {
  return {role::system, std::move(text), origin::prompt};
}
inline message person_message(std::string text) {
  return {role::user, std::move(text), origin::person};
}
inline message feedback_message(std::string text) {
  return {role::user, std::move(text), origin::loop};
}
inline message assistant_message(std::string text) {
  return {role::assistant, std::move(text), origin::model};
}

/// What a call is for; see the file comment.
enum class purpose { planner, syntax_checker, semantic_checker };

inline constexpr text::name_table<purpose, 3> purpose_names{
    {{purpose::planner, "planner"},
     {purpose::syntax_checker, "syntax_checker"},
     {purpose::semantic_checker, "semantic_checker"}}};

constexpr std::string_view to_string(purpose p) {
  return text::name_of(purpose_names, p);
}

constexpr std::optional<purpose> parse_purpose(std::string_view s) {
  return text::parse_name(purpose_names, s);
}

struct chat_options {
  std::string model = "gpt-4o";
  double temperature = 0.3;       ///< the original VernaCopter's value
  std::optional<long> seed;       ///< sent when set (servers that honour it are reproducible)
  std::optional<int> max_tokens;  ///< sent when set
  double timeout = 120.0;  ///< seconds for one HTTP request, connection included; 1e9 or inf: none
};

struct chat_reply {
  std::string text;
  double seconds = 0.0;  ///< wall time of the call, retries included
  std::optional<long> prompt_tokens, completion_tokens;  ///< when the server reports them
  int tries = 1;                                         ///< HTTP attempts
  /// The backend declined the request on purpose (the offline translator does not
  /// understand the command); `text` says why. Asking again will not help.
  bool refused = false;
  /// A replay's verdict that the recording implies but does not hold in words (see
  /// replay.hpp); empty otherwise.
  std::string note;
};

/// The backend cannot be used; the message says why and what to check. Never holds a key.
class backend_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A replay was asked for a reply that the recording does not hold.
class transcript_exhausted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The backends of this library, by the names they give (`backend::name`) and that `--backend`
/// and the Python module choose them by; another backend may give another name.
enum class backend_kind { offline, openai, replay };

inline constexpr text::name_table<backend_kind, 3> backend_kind_names{
    {{backend_kind::offline, "offline"},
     {backend_kind::openai, "openai"},
     {backend_kind::replay, "replay"}}};

constexpr std::string_view to_string(backend_kind k) {
  return text::name_of(backend_kind_names, k);
}

constexpr std::optional<backend_kind> parse_backend_kind(std::string_view s) {
  return text::parse_name(backend_kind_names, s);
}

class backend {
 public:
  virtual ~backend() = default;
  /// "openai", "replay", "offline" (backend_kind_names), or a backend's own
  virtual std::string name() const = 0;
  /// The reply to `messages` (the whole conversation so far, system prompt first).
  virtual chat_reply chat(purpose p, const conversation& messages, const chat_options& o) = 0;
  /// Whether a model stands behind the backend that can act as the syntax and semantic
  /// checkers. The offline translator cannot: the loop then repairs syntax
  /// deterministically only and skips the semantic check, and says so in the record.
  virtual bool has_model() const { return true; }
  /// The same request always gets the same reply, so re-asking (nudging) is pointless.
  virtual bool deterministic() const { return false; }
};

}  // namespace vernacopter::agent
