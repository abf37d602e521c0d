#pragma once
/// \file
/// An evaluation campaign, the steps of `vernacopter eval` as a library: the trial list
/// (`trial_plan`), one shard of it (`shard_of`), what a resumed record file already holds
/// (`resume`), the trials run on a pool of threads with a progress line (`run_trials`) and the
/// report computed from the record file alone (`write_report`). The caller makes the backends
/// and runs each trial (`run_one`), so a program with other backends (the CLI's HTTP one, a
/// Python callback) runs the same campaign.
///
///     eval::trial_plan p;
///     p.add(group, "reach_avoid", "vernacopter", 1, 50, base_seed);   // trials 1..50
///     auto mine = eval::shard_of(p, {2, 4});                          // every 4th, from the 2nd
///     auto todo = eval::resume(eval::read_records(file), p, mine, file.string());
///     auto s = eval::run_trials(todo, jobs, run_one, write_line, progress);
///     auto r = eval::write_report(dir, file, scene_named, "offline");
///
/// A shard is a deterministic partition: trial i of the plan (0-based, in plan order) belongs to
/// shard (i mod N) + 1 of N, so the shards of one N are disjoint, cover the plan and differ in
/// size by one trial at most; a plan's identity (`plan_hash`) is its groups' configurations and
/// trial numbers, which is what `vernacopter eval merge` compares between shard directories.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "../agent/loop.hpp"
#include "../agent/record.hpp"
#include "../agent/replay.hpp"
#include "../io/bounded_read.hpp"
#include "../io/json.hpp"
#include "../io/redact.hpp"
#include "../mission/scenario.hpp"
#include "content_hash.hpp"
#include "figures.hpp"
#include "report.hpp"
#include "report_html.hpp"
#include "trial.hpp"
#include "trial_file.hpp"

namespace vernacopter::eval {

/// A campaign that cannot go on: a resume of another configuration, a record file that cannot
/// be read or written. The text names the file and what differs.
struct campaign_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What the trials of one scene and approach share (for a replay: one recording's): the loop's
/// configuration without its prompts (those are per scene, the caller's), the command and the
/// record's `config`. Trials index into these, so the planning of a million trials costs a
/// million small entries, not a million copies of the configuration.
struct trial_group {
  std::size_t scene = 0;  ///< the caller's index of the scene
  agent::run_config cfg;  ///< prompts empty
  bool seed_per_trial = false;
  std::optional<std::string> command;
  const agent::transcript* recording = nullptr;
  nlohmann::json config;
  std::string scenario, approach;  ///< the trials' key
  int first = 0, last = -1;        ///< the trials' numbers, first..last
};

/// One trial to run.
struct planned_trial {
  trial_key key;
  std::size_t group = 0;
  long seed = 0;
};

/// Every trial of a campaign, in plan order (groups in the order added, numbers ascending).
struct trial_plan {
  std::vector<trial_group> groups;
  std::vector<planned_trial> trials;

  /// Adds `g` with its trials numbered first..last of `scenario` and `approach`; trial k is sent
  /// the seed base_seed + k (the caller checks that it fits).
  void add(trial_group g, std::string scenario, std::string approach, int first, int last,
           long base_seed) {
    g.scenario = std::move(scenario);
    g.approach = std::move(approach);
    g.first = first;
    g.last = last;
    groups.push_back(std::move(g));
    const trial_group& a = groups.back();
    if (last >= first) trials.reserve(trials.size() + static_cast<std::size_t>(last - first + 1));
    for (int k = first; k <= last; ++k)
      trials.push_back({{a.scenario, a.approach, k}, groups.size() - 1, base_seed + k});
  }
};

/// The plan as data: each group's key, numbers and configuration. Two runs with the same plan
/// JSON run the same trials with the same configurations.
inline nlohmann::json plan_json(const trial_plan& p) {
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& g : p.groups)
    groups.push_back({{"scenario", g.scenario},
                      {"approach", g.approach},
                      {"first", g.first},
                      {"last", g.last},
                      {"config", g.config}});
  return {{"trials", p.trials.size()}, {"groups", std::move(groups)}};
}

inline std::string plan_hash(const nlohmann::json& plan) {
  return content_hash(io::dump(plan));
}

/// Shard `index` of `count` (1-based): see the file comment.
struct shard {
  long index = 1, count = 1;
  friend bool operator==(const shard&, const shard&) = default;
};

inline std::string to_string(const shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

/// "K/N" with 1 <= K <= N <= 1000000, or the reason it is not one.
inline std::optional<shard> parse_shard(const std::string& text, std::string& why) {
  const auto slash = text.find('/');
  auto whole = [](const std::string& s, long& out) {
    if (s.empty() || s.size() > 7 || s.find_first_not_of("0123456789") != std::string::npos)
      return false;
    out = std::stol(s);
    return true;
  };
  shard s;
  if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) ||
      !whole(text.substr(slash + 1), s.count) || s.count < 1 || s.count > 1000000 || s.index < 1 ||
      s.index > s.count) {
    why = "--shard takes K/N with whole numbers 1 <= K <= N <= 1000000, not '" + text + "'";
    return std::nullopt;
  }
  return s;
}

/// True when trial `i` (0-based, in plan order) belongs to shard `s`.
inline bool in_shard(std::size_t i, const shard& s) {
  return i % static_cast<std::size_t>(s.count) == static_cast<std::size_t>(s.index - 1);
}

/// The trials of `p` in shard `s`, in plan order.
inline std::vector<const planned_trial*> shard_of(const trial_plan& p, const shard& s = {}) {
  std::vector<const planned_trial*> out;
  out.reserve(p.trials.size() / static_cast<std::size_t>(s.count) + 1);
  for (std::size_t i = 0; i < p.trials.size(); ++i)
    if (in_shard(i, s)) out.push_back(&p.trials[i]);
  return out;
}

/// The configuration a record carries and --resume compares (no key, no timings): the options
/// of the loop and the backend. The caller adds what these do not hold (mode, simulate, seed,
/// the scenario and prompt files' hashes).
inline nlohmann::json config_json(const std::string& backend, const agent::run_config& c,
                                  const std::string& command, const std::string& replay_file,
                                  const std::string& base_url) {
  nlohmann::json j = {{"backend", backend},
                      {"approach", std::string(agent::to_string(c.approach))},
                      {"syntax_checker", c.syntax_checker},
                      {"semantic_checker", c.semantic_checker},
                      {"syntax_rounds", c.syntax_rounds},
                      {"semantic_rounds", c.semantic_rounds},
                      {"max_nudges", c.max_nudges},
                      {"times", std::string(agent::to_string(c.times))},
                      {"time_limit", c.planner.time_limit},
                      {"first_plan", c.planner.first_plan_only},
                      {"command", command}};
  if (backend == "openai") {
    j["model"] = c.chat.model;
    j["temperature"] = c.chat.temperature;
    j["max_tokens"] = c.chat.max_tokens ? nlohmann::json(*c.chat.max_tokens) : nlohmann::json();
    j["base_url"] = io::without_userinfo(base_url);  // never its password
  }
  if (!replay_file.empty()) j["replay"] = replay_file;
  // Only when asked: records made before --margin existed resume as they were.
  if (c.planner.margin > 0 || c.planner.largest_margin)
    j["margin"] =
        c.planner.largest_margin ? nlohmann::json("max") : nlohmann::json(c.planner.margin);
  return j;
}

/// What differs between a record's configuration and this run's, for a person: "simulate
/// (recorded true, now false), scenario_hash (...)"; empty when nothing does.
inline std::string config_difference(const nlohmann::json& recorded, const nlohmann::json& now) {
  std::string out;
  auto add = [&](const std::string& k, const nlohmann::json* r, const nlohmann::json* n) {
    if (!out.empty()) out += ", ";
    out += k + " (recorded " + (r ? io::dump(*r) : std::string("nothing")) + ", now " +
           (n ? io::dump(*n) : std::string("nothing")) + ")";
  };
  if (!recorded.is_object()) return "the record has no configuration";
  for (const auto& [k, v] : now.items())
    if (!recorded.contains(k) || recorded[k] != v)
      add(k, recorded.contains(k) ? &recorded[k] : nullptr, &v);
  for (const auto& [k, v] : recorded.items())
    if (!now.contains(k)) add(k, &v, nullptr);
  return out;
}

/// The first string of `config` that is not valid UTF-8 (its key), or nothing. A record holds
/// such a string with U+FFFD in its place, so it could never be resumed.
inline std::optional<std::string> not_utf8(const nlohmann::json& config) {
  for (const auto& [k, v] : config.items()) {
    if (!v.is_string()) continue;
    try {
      (void)v.dump();
    } catch (const nlohmann::json::type_error&) {
      return k;
    }
  }
  return std::nullopt;
}

/// What differs between two plans (plan_json), for a person; empty when nothing does.
inline std::string plan_difference(const nlohmann::json& recorded, const nlohmann::json& now) {
  if (recorded.value("trials", nlohmann::json()) != now.value("trials", nlohmann::json()))
    return "the number of trials (recorded " +
           io::dump(recorded.value("trials", nlohmann::json())) + ", now " +
           io::dump(now.value("trials", nlohmann::json())) + ")";
  const nlohmann::json none = nlohmann::json::array();
  const auto& rg = recorded.contains("groups") ? recorded["groups"] : none;
  const auto& ng = now.contains("groups") ? now["groups"] : none;
  if (rg.size() != ng.size())
    return "the number of scene and approach groups (recorded " + std::to_string(rg.size()) +
           ", now " + std::to_string(ng.size()) + ")";
  for (std::size_t i = 0; i < rg.size(); ++i) {
    if (rg[i] == ng[i]) continue;
    const std::string which = "group " + std::to_string(i + 1) + " (" +
                              ng[i].value("scenario", "") + "/" + ng[i].value("approach", "") + ")";
    for (const char* k : {"scenario", "approach", "first", "last"})
      if (rg[i].value(k, nlohmann::json()) != ng[i].value(k, nlohmann::json()))
        return which + ": " + k + " (recorded " + io::dump(rg[i].value(k, nlohmann::json())) +
               ", now " + io::dump(ng[i].value(k, nlohmann::json())) + ")";
    return which + ": " +
           config_difference(rg[i].value("config", nlohmann::json()),
                             ng[i].value("config", nlohmann::json()));
  }
  return "";
}

/// DIR/shard.json, written by a sharded run before its first trial: which shard the directory
/// holds and of what plan, so that a resume and `eval merge` can tell shards of one evaluation
/// from those of another.
struct shard_file {
  shard part;
  std::string plan_hash;
  nlohmann::json plan;
};

inline nlohmann::json shard_file_json(const trial_plan& p, const shard& s) {
  nlohmann::json plan = plan_json(p);
  const std::string h = plan_hash(plan);
  return {{"shard", s.index}, {"of", s.count}, {"plan_hash", h}, {"plan", std::move(plan)}};
}

/// DIR/shard.json read back, or nothing when there is none; campaign_error when it cannot be
/// read or is not one.
inline std::optional<shard_file> read_shard_file(const std::filesystem::path& dir) {
  const std::filesystem::path f = dir / "shard.json";
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(f, ec))) return std::nullopt;
  try {
    const nlohmann::json j =
        nlohmann::json::parse(io::read_bounded_file(f, std::size_t{1} << 30, "shard file"));
    shard_file s;
    s.part = {j.at("shard").get<long>(), j.at("of").get<long>()};
    s.plan_hash = j.at("plan_hash").get<std::string>();
    s.plan = j.at("plan");
    if (s.part.count < 1 || s.part.index < 1 || s.part.index > s.part.count ||
        !s.plan.at("groups").is_array() || plan_hash(s.plan) != s.plan_hash)
      throw std::runtime_error("its shard, count or plan do not agree");
    return s;
  } catch (const io::read_error& e) {
    throw campaign_error(e.what());
  } catch (const std::exception& e) {
    throw campaign_error(f.string() + ": not a shard file: " + e.what());
  }
}

/// Writes DIR/shard.json for shard `s` of `p`; campaign_error when it cannot.
inline void write_shard_file(const std::filesystem::path& dir, const trial_plan& p,
                             const shard& s) {
  const std::filesystem::path f = dir / "shard.json";
  io::output_file o(f);
  o << io::dump(shard_file_json(p, s), 1) << '\n';
  if (!o.close()) throw campaign_error("cannot write " + f.string());
}

/// Whether `dir` may take the trials of shard `s` of `p` (`s` null: of an unsharded run): the
/// reason it may not, or nothing.
inline std::optional<std::string> shard_mismatch(const std::filesystem::path& dir,
                                                 const trial_plan& p, const shard* s) {
  const auto f = read_shard_file(dir);
  if (!f) return std::nullopt;
  const std::string name = (dir / "shard.json").string();
  if (!s)
    return name + ": the directory holds shard " + to_string(f->part) +
           " of a sharded evaluation: resume it with --shard " + to_string(f->part);
  if (!(f->part == *s))
    return name + ": the directory holds shard " + to_string(f->part) + ", not " + to_string(*s);
  const nlohmann::json now = plan_json(p);
  if (f->plan_hash != plan_hash(now))
    return name +
           ": the directory holds a shard of another evaluation: " + plan_difference(f->plan, now) +
           "; resume with the same options and files";
  return std::nullopt;
}

/// The records of `file` (trial_file.hpp), or an empty set when there is no such file;
/// trial_error when it cannot be read or holds a line that is not a record.
inline trials_file read_records(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec))) return {};
  std::ifstream in;
  try {
    in = io::open_regular_file(file, "trial record file");
  } catch (const io::read_error& e) {
    throw trial_error(e.what());
  }
  return read_trials_file(in, file.string());
}

/// Which records are not counted because an earlier line recorded their trial, for a person;
/// nothing when there are none.
inline std::optional<std::string> duplicates_text(const trials_file& f, const std::string& file) {
  if (f.duplicates.empty()) return std::nullopt;
  const auto& d = f.duplicates.front();
  return file + " holds " + std::to_string(f.duplicates.size()) + " duplicate record" +
         (f.duplicates.size() == 1 ? "" : "s") + ", not counted (the first: line " +
         std::to_string(d.line) + ", " + to_string(d.key) + ", recorded at line " +
         std::to_string(d.first_line) + ")";
}

/// The trials of `mine` that `recorded` does not hold yet, in order. campaign_error when a
/// record of one of them was run with another configuration or seed, or (with `only_mine`, as a
/// shard is resumed) when the file holds a trial that is not one of `mine`.
inline std::vector<const planned_trial*> resume(const trials_file& recorded, const trial_plan& p,
                                                const std::vector<const planned_trial*>& mine,
                                                const std::string& file, bool only_mine = false) {
  std::map<trial_key, const recorded_trial*> done;
  for (const auto& r : recorded.records) done[r.t.key] = &r;
  std::vector<const planned_trial*> todo;
  for (const planned_trial* t : mine) {
    auto it = done.find(t->key);
    if (it == done.end()) {
      todo.push_back(t);
      continue;
    }
    const recorded_trial& r = *it->second;
    std::string differs = config_difference(r.config, p.groups[t->group].config);
    if (r.seed != nlohmann::json(t->seed))
      differs += (differs.empty() ? "" : ", ") + std::string("the trial's seed (recorded ") +
                 io::dump(r.seed) + ", now " + std::to_string(t->seed) + ")";
    if (!differs.empty())
      throw campaign_error(file + ":" + std::to_string(r.line) + " holds " + to_string(t->key) +
                           " run with another configuration: " + differs +
                           "; resume with the same options and files, or use another --out");
    done.erase(it);
  }
  if (only_mine && !done.empty()) {
    const recorded_trial& r = *done.begin()->second;
    throw campaign_error(file + ":" + std::to_string(r.line) + " holds " + to_string(r.t.key) +
                         ", which is not a trial of this shard: resume with the same --shard");
  }
  return todo;
}

/// "42 s", "3.5 min", "2.1 h".
inline std::string duration_text(double s) {
  char buf[32];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

/// What one trial gave: its record line and whether it succeeded, or the failure that stops the
/// campaign (a backend that cannot be used: the trial is not recorded).
struct trial_outcome {
  nlohmann::json line;
  bool success = false;
  std::optional<std::string> failure;
};

/// Where the progress line goes: "eval: 3/10 trials, 2 successes, 12 s elapsed, about 28 s
/// left", rewritten in place on a terminal, one line each otherwise.
struct progress_options {
  std::ostream* out = nullptr;  ///< none: no progress line
  bool terminal = false;
};

struct run_summary {
  int finished = 0, successes = 0;
  std::string failure;  ///< empty when every trial ran
};

/// Runs `todo` on `jobs` threads (the calling one among them). `run_one` runs a trial (it is
/// called from several threads at once, and an exception it throws is a failure); `write`
/// records its line, one call at a time, and returns an error text or empty. The first failure
/// stops the campaign: trials under way finish, no new one starts.
inline run_summary run_trials(const std::vector<const planned_trial*>& todo, int jobs,
                              const std::function<trial_outcome(const planned_trial&)>& run_one,
                              const std::function<std::string(const nlohmann::json&)>& write,
                              const progress_options& progress = {}) {
  run_summary s;
  std::mutex mu;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto t0 = std::chrono::steady_clock::now();
  auto fail = [&](const std::string& why) {  // under mu
    if (s.failure.empty()) s.failure = why;
    stop = true;
  };
  auto worker = [&] {
    for (;;) {
      if (stop) return;
      const std::size_t i = next++;
      if (i >= todo.size()) return;
      trial_outcome o;
      try {
        o = run_one(*todo[i]);
      } catch (const std::exception& e) {
        o.failure = e.what();
      }
      std::lock_guard<std::mutex> lock(mu);
      if (o.failure) return fail(*o.failure);
      if (auto why = write(o.line); !why.empty()) return fail(why);
      ++s.finished;
      s.successes += o.success;
      if (progress.out) {
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double left = el / s.finished * static_cast<double>(todo.size() - s.finished);
        *progress.out << (progress.terminal ? "\r" : "") << "eval: " << s.finished << "/"
                      << todo.size() << " trials, " << s.successes << " successes, "
                      << duration_text(el) << " elapsed, about " << duration_text(left) << " left"
                      << (progress.terminal ? "   " : "\n") << std::flush;
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(jobs), todo.size());
  for (std::size_t k = 0; k + 1 < n; ++k) pool.emplace_back(worker);
  if (n > 0) worker();
  for (auto& t : pool) t.join();
  if (progress.out && progress.terminal && s.finished > 0) *progress.out << '\n';
  return s;
}

/// The report's text: the tables as Markdown (DIR/report.md) and the aggregates (report.json,
/// and `eval --json`'s output).
struct report_text {
  std::string markdown;
  nlohmann::json aggregates;
};

/// Computes the report from `records_file` alone and writes DIR/report.md, report.json,
/// paths-SCENE.svg (for each scene `scene_named` finds), bars.svg and report.html; trial_error
/// or std::runtime_error when a file cannot be read or written.
inline report_text write_report(
    const std::filesystem::path& out_dir, const std::filesystem::path& records_file,
    const std::function<const mission::scenario*(const std::string&)>& scene_named,
    const std::string& backend_name) {
  std::vector<trial> trials;
  std::size_t duplicates = 0;
  {
    trials_file f = read_records(records_file);
    duplicates = f.duplicates.size();
    for (auto& r : f.records) trials.push_back(std::move(r.t));
  }
  std::sort(trials.begin(), trials.end(),
            [](const trial& x, const trial& y) { return x.key < y.key; });
  const auto tables = aggregate(trials);
  report_text r;
  r.markdown = markdown(tables);
  r.aggregates = {{"trials_file", records_file.string()},
                  {"trials", trials.size()},
                  {"duplicates_not_counted", duplicates},
                  {"tables", to_json(tables)}};
  std::vector<std::string> svgs;
  auto write_text = [&](const std::filesystem::path& f, const std::string& text) {
    io::output_file o(f);
    o << text;
    if (!o.close()) throw std::runtime_error("cannot write " + f.string());
  };
  write_text(out_dir / "report.md", r.markdown);
  write_text(out_dir / "report.json", io::dump(r.aggregates, 1) + "\n");
  for (const auto& tb : tables) {
    const mission::scenario* sc = scene_named(tb.scenario);
    if (!sc) continue;
    svgs.push_back(paths_svg(*sc, trials));
    write_text(out_dir / ("paths-" + tb.scenario + ".svg"), svgs.back());
  }
  svgs.push_back(bars_svg(tables));
  write_text(out_dir / "bars.svg", svgs.back());
  const std::string note = std::to_string(trials.size()) + " trials from " + records_file.string() +
                           "; backend " + backend_name + ".";
  write_text(out_dir / "report.html",
             report_html("vernacopter eval: goal-reaching and collision-free", tables, svgs, note));
  return r;
}

}  // namespace vernacopter::eval
