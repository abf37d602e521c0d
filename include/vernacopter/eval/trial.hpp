#pragma once
/// \file
/// One evaluated trial as a line of `DIR/trials.jsonl`, and read back. The line is the run's
/// transcript (record.hpp's `transcript_json`: the messages, every backend call, the whole
/// result under "result"), so `vernacopter plan --backend replay --replay DIR/trials.jsonl
/// --replay-index K` replays line K exactly; beside it:
///
///   trial          the trial's number: 1..N per scene and approach, or the transcript's index
///                  in the replayed file
///   seed           the sampling seed sent to the model (null when none was sent)
///   config         what was run (backend, model, mode, checkers, limits), compared on --resume
///   original_check the original VernaCopter's own check on our path's samples
///                  (mission/sample_check.hpp): {goal_reaching, collision_free, success}, null
///                  without a path
///   recorded_original  a replayed recording's own flag (`original_task_accomplished`)
///   flown          with --simulate: the flight's judgement (null when there was nothing to fly)
///
/// Wall-clock fields (every `seconds`, `llm_seconds`, `planner_seconds`) are the only ones that
/// differ between two runs of the same deterministic trial; `without_timings` drops them.
///
///     auto line = eval::trial_json(record, scenario, {3, seed, config, std::nullopt});
///     eval::trial t = eval::read_trial(line);    // what the report aggregates

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

#include <nlohmann/json.hpp>

#include "../agent/record.hpp"
#include "../mission/sample_check.hpp"
#include "../mission/scenario.hpp"

namespace vernacopter::eval {

/// What identifies a trial within one evaluation (for --resume and for sorting).
struct trial_key {
  std::string scenario, approach;
  int number = 0;
  friend auto operator<=>(const trial_key&, const trial_key&) = default;
};

struct trial_meta {
  int number = 0;
  std::optional<long> seed;
  nlohmann::json config = nlohmann::json::object();
  std::optional<bool> recorded_original;
};

inline nlohmann::json trial_json(const agent::run_record& r, const mission::scenario& s,
                                 const trial_meta& m) {
  nlohmann::json j = agent::transcript_json(r, std::to_string(m.number));
  j["source"] = "vernacopter eval";
  j["trial"] = m.number;
  j["seed"] = m.seed ? nlohmann::json(*m.seed) : nlohmann::json();
  j["config"] = m.config;
  if (r.path.empty()) {
    j["original_check"] = nullptr;
  } else {
    const mission::sample_report o = mission::check_samples(r.path, s);
    j["original_check"] = {{"goal_reaching", o.goal_reaching},
                           {"collision_free", o.collision_free},
                           {"success", o.success()}};
  }
  j["recorded_original"] =
      m.recorded_original ? nlohmann::json(*m.recorded_original) : nlohmann::json();
  return j;
}

/// A copy of `j` without its wall-clock fields (see the file comment).
inline nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* k : {"seconds", "llm_seconds", "planner_seconds"}) j.erase(k);
    for (auto& [k, v] : j.items()) v = without_timings(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_timings(v);
  }
  return j;
}

/// What the report needs of a trial.
struct trial {
  trial_key key;
  std::string mode, backend, model, status;
  bool goal_reaching = false, collision_free = false;
  std::optional<mission::sample_report> original_check;
  std::optional<bool> recorded_original;
  int llm_calls = 0;
  std::optional<long> prompt_tokens, completion_tokens;
  double seconds = 0;
  mission::path path;
  std::optional<bool> flown_goal_reaching, flown_collision_free;

  bool success() const { return status == "satisfied" && goal_reaching && collision_free; }
};

class trial_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a trials.jsonl line; trial_error names the missing field.
inline trial read_trial(const nlohmann::json& j) {
  auto need = [&](const nlohmann::json& o, const char* k) -> const nlohmann::json& {
    if (!o.is_object() || !o.contains(k)) throw trial_error(std::string("no field '") + k + "'");
    return o[k];
  };
  // Whole numbers only, in range: get<int>() of 1e20 would be undefined behaviour.
  auto whole = [&](const nlohmann::json& o, const char* k, long lo, long hi) -> long {
    const nlohmann::json& v = need(o, k);
    if (v.is_number_integer()) {
      if (v.is_number_unsigned() ? v.get<unsigned long>() <= static_cast<unsigned long>(hi)
                                 : v.get<long>() >= lo && v.get<long>() <= hi)
        return v.get<long>();
    }
    throw trial_error(std::string("'") + k + "' is not a whole number from " + std::to_string(lo) +
                      " to " + std::to_string(hi));
  };
  constexpr long int_max = std::numeric_limits<int>::max();
  constexpr long long_max = std::numeric_limits<long>::max();
  auto opt_bool = [](const nlohmann::json& o, const char* k) -> std::optional<bool> {
    if (o.is_object() && o.contains(k) && o[k].is_boolean()) return o[k].get<bool>();
    return std::nullopt;
  };
  try {
    const nlohmann::json& r = need(j, "result");
    trial t;
    t.key = {need(r, "scenario").get<std::string>(), need(r, "approach").get<std::string>(),
             static_cast<int>(whole(j, "trial", 0, int_max))};
    t.mode = need(r, "mode").get<std::string>();
    t.backend = need(r, "backend").get<std::string>();
    t.model = need(r, "model").get<std::string>();
    t.status = need(r, "status").get<std::string>();
    t.goal_reaching = need(r, "goal_reaching").get<bool>();
    t.collision_free = need(r, "collision_free").get<bool>();
    if (const auto& o = need(j, "original_check"); o.is_object())
      t.original_check = mission::sample_report{need(o, "goal_reaching").get<bool>(),
                                                need(o, "collision_free").get<bool>()};
    t.recorded_original = opt_bool(j, "recorded_original");
    t.llm_calls = static_cast<int>(whole(r, "llm_calls", 0, int_max));
    if (const auto& tk = need(r, "tokens"); tk.is_object()) {
      t.prompt_tokens = whole(tk, "prompt", 0, long_max);
      t.completion_tokens = whole(tk, "completion", 0, long_max);
    }
    t.seconds = need(r, "seconds").get<double>();
    for (const auto& w : need(r, "waypoints"))
      t.path.push_back({w.at(0).get<double>(),
                        {w.at(1).get<double>(), w.at(2).get<double>(), w.at(3).get<double>()}});
    if (j.contains("flown") && j["flown"].is_object()) {
      t.flown_goal_reaching = opt_bool(j["flown"], "flown_goal_reaching");
      t.flown_collision_free = opt_bool(j["flown"], "flown_collision_free");
    }
    return t;
  } catch (const nlohmann::json::exception& e) {
    throw trial_error(std::string("a field has the wrong type: ") + e.what());
  }
}

}  // namespace vernacopter::eval
