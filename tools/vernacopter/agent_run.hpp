#pragma once
// What `vernacopter plan` and `vernacopter eval` share, so that an evaluated trial is run exactly
// as `plan` runs it: the backend's name (default from the environment, the choice printed), the
// loop's options (checkers, approach, rounds, time unit, sampling, planner limits), the prompts
// (each filled once so that a broken file is a usage error), the backend itself, and the flight
// of the final path with its JSON fields. Each reader returns the usage error's text, or
// nothing when the options are good.

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <vernacopter/agent/loop.hpp>
#include <vernacopter/agent/offline_backend.hpp>
#include <vernacopter/agent/prompts.hpp>
#include <vernacopter/agent/replay.hpp>
#include <vernacopter/agent/replay_person.hpp>
#include <vernacopter/mission/scenario.hpp>
#include <vernacopter/sim/flight_json.hpp>
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/text/names.hpp>
#ifdef VERNACOPTER_AGENT_HTTP
#include <vernacopter/agent/openai.hpp>
#endif

#include "args.hpp"
#include "margin_auto.hpp"
#include "margin_option.hpp"
#include "output.hpp"
#include "prompt_dirs.hpp"

namespace vernacopter::cli {

/// The options of the backends (read by backend_choice, read_loop_options, read_http_options),
/// with `vernacopter plan`'s help.
inline const option_table backend_options = {
    {"--backend", "B",
     "offline, openai or replay; default openai when OPENAI_BASE_URL or\n"
     "OPENAI_API_KEY is set, otherwise offline (the choice is printed)"},
    {"--base-url", "U",
     "OpenAI-compatible server (default $OPENAI_BASE_URL, else\n"
     "https://api.openai.com/v1); the key is $OPENAI_API_KEY (optional)"},
    {"--model", "M", "model name (default gpt-4o)"},
    {"--temperature", "T", "sampling temperature (default 0.3)", between(0, 2)},
    {"--seed", "N", "sampling seed, for servers that honour it (a 64-bit integer)",
     whole(static_cast<double>(std::numeric_limits<long>::min()),
           static_cast<double>(std::numeric_limits<long>::max()))},
    {"--max-tokens", "N", "reply length limit (1 to 2147483647)",
     whole(1, std::numeric_limits<int>::max())},
    {"--timeout", "S", "seconds per HTTP request (default 120; 1e9 or more, or inf: none)",
     positive({}, "seconds; 1e9 or more, or inf, for no limit")},
    {"--retries", "N",
     "HTTP tries per call (default 5): 429, 5xx and network errors are\n"
     "retried after an exponential backoff with jitter, or the server's\n"
     "Retry-After; each retry is logged on stderr",
     whole(1, 100)},
};

/// The options of the loop (read_loop_options), with `vernacopter plan`'s help; --margin is
/// each command's own (its default differs).
inline const option_table loop_options = {
    {"--checkers", "C",
     "none, syntax, semantic or both (default both; with --backend replay the\n"
     "recording's own)"},
    {"--syntax-rounds", "N", "model rounds of the syntax checker (default 5, at most 10000)",
     whole(0, 10000)},
    {"--semantic-rounds", "N",
     "rounds of the semantic checker before `rejected` (default 5, at most\n"
     "10000)",
     whole(0, 10000)},
    {"--max-nudges", "N", "nudges for a reply without a specification (default 10, at most 10000)",
     whole(0, 10000)},
    {"--times", "U",
     "how bare numbers in specifications read: seconds (default; our prompts\n"
     "ask for seconds) or steps (default for replay and offline)"},
    {"--prompts", "DIR", "prompt files (default: the installed share/vernacopter/prompts)"},
    {"--time-limit", "S", "planner seconds per specification (default 10)", positive()},
    {"--first-plan", "", "stop each planning at its first verified plan (then polish it)"},
    {"--margin-cache", "FILE"},  // (in --margin's text)
};

/// `part` without its lines of --help: options a command takes and describes in its prose.
inline option_table unlisted(std::span<const option> part) {
  option_table t(part.begin(), part.end());
  for (option& o : t) o.help = {};
  return t;
}

/// --backend, or the default: replay when `replay_given`, openai when OPENAI_BASE_URL or
/// OPENAI_API_KEY is set, otherwise offline; a default is printed on stderr. Nothing, with the
/// usage error in `why`, for a name that is no backend.
inline std::optional<agent::backend_kind> backend_choice(std::string_view command, const args& a,
                                                         bool replay_given, std::string& why) {
  using agent::backend_kind;
  if (auto b = a.value("--backend")) {
    const auto k = agent::parse_backend_kind(*b);
    if (!k) why = text::unknown_name(agent::backend_kind_names, "--backend", *b);
    return k;
  }
  auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v && *v;  // an empty variable counts as unset
  };
  const bool have_env = set("OPENAI_BASE_URL") || set("OPENAI_API_KEY");
  const backend_kind k = replay_given ? backend_kind::replay
                         : have_env   ? backend_kind::openai
                                      : backend_kind::offline;
  std::cerr << "vernacopter " << command << ": backend " << agent::to_string(k)
            << (k == backend_kind::replay ? " (--replay given)"
                : k == backend_kind::openai
                    ? " (OPENAI_BASE_URL or OPENAI_API_KEY is set)"
                    : " (neither OPENAI_BASE_URL nor OPENAI_API_KEY is set)")
            << '\n';
  return k;
}

/// How a run meets its person: eval's --mode and a record's configuration; a recording's mode
/// (automatic or conversation, agent/replay.hpp) reads as one-shot unless it is conversation.
enum class run_mode { one_shot, conversation };

inline constexpr text::name_table<run_mode, 2> run_mode_names{
    {{run_mode::one_shot, "one-shot"}, {run_mode::conversation, "conversation"}}};

inline run_mode mode_of(const agent::transcript& t) {
  return text::parse_name(run_mode_names, t.mode).value_or(run_mode::one_shot);
}

/// Fills `cfg` (all but the approach, the prompts and the log) from the options. With a
/// `recording`, the checkers and the time unit default to the recording's.
inline std::optional<std::string> read_loop_options(const args& a, agent::backend_kind backend,
                                                    const agent::transcript* recording,
                                                    agent::run_config& cfg) {
  agent::checkers checkers = agent::checkers::both;
  if (auto c = a.value("--checkers")) {
    const auto named = agent::parse_checkers(*c);
    if (!named) return text::unknown_name(agent::checkers_names, "--checkers", *c);
    checkers = *named;
  } else if (recording) {
    checkers = agent::checkers_of(recording->syntax_checker, recording->semantic_checker);
  }
  cfg.syntax_checker = agent::asks_syntax(checkers);
  cfg.semantic_checker = agent::asks_semantic(checkers);
  // Every number that is sent or that a count is derived from is range-checked here.
  // (the table above holds the ranges)
  try {
    for (auto [flag, out] : {std::pair{"--syntax-rounds", &cfg.syntax_rounds},
                             std::pair{"--semantic-rounds", &cfg.semantic_rounds},
                             std::pair{"--max-nudges", &cfg.max_nudges}})
      if (auto v = a.whole(flag)) *out = static_cast<int>(*v);
    if (auto s = a.whole("--seed")) cfg.chat.seed = static_cast<long>(*s);
    if (auto m = a.whole("--max-tokens")) cfg.chat.max_tokens = static_cast<int>(*m);
    cfg.chat.temperature = a.number("--temperature", cfg.chat.temperature);
    cfg.chat.timeout = a.number("--timeout", cfg.chat.timeout);
    cfg.planner.time_limit = a.number("--time-limit", cfg.planner.time_limit);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  std::string times(agent::to_string(backend == agent::backend_kind::openai
                                         ? agent::time_unit::seconds
                                         : agent::time_unit::steps));
  if (recording) times = recording->times;
  if (auto t = a.value("--times")) times = *t;
  if (auto unit = agent::parse_time_unit(times))
    cfg.times = *unit;
  else
    return text::unknown_name(agent::time_unit_names, "--times", times);
  cfg.chat.model = a.value("--model").value_or(cfg.chat.model);
  cfg.planner.first_plan_only = a.flag("--first-plan");
  // --margin auto is resolved per scenario by the caller (resolve_loop_margin).
  margin_choice margin;
  if (auto why = read_margin(a, margin, true)) return why;
  if (margin.how != margin_choice::automatic) apply_margin(margin, cfg.planner);
  if (a.value("--base-url") && backend != agent::backend_kind::openai)
    return "--base-url goes with --backend openai";
  return std::nullopt;
}

/// Loads the prompts into `cfg` and fills every one for `sc` once; a prompt_error says what is
/// wrong.
inline void load_prompts_for(const args& a, const mission::scenario& sc, agent::run_config& cfg) {
  cfg.prompts = agent::load_prompts(prompt_dir(a.value("--prompts")));
  const auto values = agent::prompt_values(sc);
  for (const std::string* p :
       {&cfg.prompts.planner_one_shot, &cfg.prompts.planner_conversation,
        &cfg.prompts.syntax_checker, &cfg.prompts.semantic_checker, &cfg.prompts.conventional})
    (void)agent::fill(*p, values);
}

/// How to reach an OpenAI-compatible server: the environment, --base-url and --retries.
struct http_options {
  std::string base_url, api_key;
  int max_tries = 5;
};

inline std::optional<std::string> read_http_options(const args& a, http_options& h) {
#ifdef VERNACOPTER_AGENT_HTTP
  const agent::openai_config oc = agent::openai_config::from_environment();
  h.base_url = oc.base_url;
  h.api_key = oc.api_key;
  h.max_tries = oc.max_tries;
#endif
  if (auto u = a.value("--base-url")) h.base_url = *u;
  try {
    h.max_tries = static_cast<int>(a.whole("--retries").value_or(h.max_tries));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return std::nullopt;
}

/// The backend a run talks to; backend_error (with what to check) when it cannot be made.
/// `recording` is needed for replay.
inline std::unique_ptr<agent::backend> make_backend(agent::backend_kind kind,
                                                    const mission::scenario& sc,
                                                    const agent::run_config& cfg,
                                                    const http_options& http,
                                                    const agent::transcript* recording) {
  if (kind == agent::backend_kind::replay) {
    if (!recording) throw agent::backend_error("--backend replay needs --replay FILE");
    return std::make_unique<agent::replay_backend>(*recording);
  }
  if (kind == agent::backend_kind::openai) {
#ifdef VERNACOPTER_AGENT_HTTP
    agent::openai_config oc;
    oc.base_url = http.base_url;
    oc.api_key = http.api_key;
    oc.max_tries = http.max_tries;
    return std::make_unique<agent::openai_backend>(oc);
#else
    (void)http;
    throw agent::backend_error(
        "this build has no HTTP backend (configure with -DVERNACOPTER_WITH_HTTP=ON)");
#endif
  }
  if (cfg.approach == agent::approach::conventional)
    throw agent::backend_error(
        "the offline translator writes specifications, not waypoints; use --backend openai or "
        "replay for --approach conventional");
  return std::make_unique<agent::offline_backend>(sc);
}

/// The command a recording's run starts from: its first words for a one-shot recording, none
/// for a conversation (which is replayed turn by turn).
inline std::optional<std::string> recorded_command(const agent::transcript& t) {
  if (mode_of(t) == run_mode::conversation) return std::nullopt;
  return t.first_command();
}

/// A run without a person at the terminal: one-shot from `command`, or else the recorded
/// conversation of a replay backend; nothing when neither applies (the caller talks).
inline std::optional<agent::run_record> run_unattended(const agent::run_config& cfg,
                                                       agent::backend& b,
                                                       const mission::scenario& sc,
                                                       const std::optional<std::string>& command) {
  if (command) return agent::run(cfg, b, sc, *command);
  if (auto* replay = dynamic_cast<agent::replay_backend*>(&b)) {
    agent::replay_person person(*replay);
    return agent::converse(cfg, b, sc, person);
  }
  return std::nullopt;
}

/// The final path of a run, flown. One segment is judged against its spec too; the segments of
/// a conversation, which have a spec each, by the task checks only.
inline sim::flight fly(const mission::scenario& sc, const agent::run_record& rec) {
  if (rec.segments.size() <= 1 && !rec.formula.empty()) {
    return sim::simulate(sc, rec, stl::parse(rec.formula, sc.scene(), sc.parse_options()));
  }
  return sim::simulate(sc, rec.path, nullptr);
}

/// --margin auto (or `fallback` without --margin) for the loop's planner in `sc`: the margin
/// the calm-air flight of `fly` needs (margin_auto.hpp). Returns the line to report, if any.
inline std::optional<auto_margin> resolve_loop_margin(const args& a, const mission::scenario& sc,
                                                      agent::run_config& cfg,
                                                      margin_choice fallback = {}) {
  margin_choice m;
  if (read_margin(a, m, true, fallback) || m.how != margin_choice::automatic) return std::nullopt;
  auto_margin am = resolve_auto_margin(sc, sim::options{}, a.value("--margin-cache"));
  cfg.planner.largest_margin = false;
  cfg.planner.margin = am.metres;
  return am;
}

}  // namespace vernacopter::cli
