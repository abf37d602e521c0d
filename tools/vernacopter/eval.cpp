// `vernacopter eval`: the paper's tables and figure over N trials, for any backend. Each trial is
// run exactly as `vernacopter plan` runs it (agent_run.hpp) and saved as one line of
// DIR/trials.jsonl as soon as it ends; the report is computed from that file alone.
#include <unistd.h>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <vernacopter/agent/loop.hpp>
#include <vernacopter/agent/record.hpp>
#include <vernacopter/agent/replay.hpp>
#include <vernacopter/eval/campaign.hpp>
#include <vernacopter/eval/content_hash.hpp>
#include <vernacopter/eval/figures.hpp>
#include <vernacopter/eval/merge.hpp>
#include <vernacopter/eval/report.hpp>
#include <vernacopter/eval/report_html.hpp>
#include <vernacopter/eval/trial.hpp>
#include <vernacopter/eval/trial_file.hpp>
#include <vernacopter/io/bounded_read.hpp>
#include <vernacopter/io/redact.hpp>

#include "agent_run.hpp"
#include "args.hpp"
#include "command.hpp"
#include "corpus_dirs.hpp"
#include "dir_lock.hpp"
#include "output.hpp"
#include "spec_input.hpp"

namespace eval_command {

namespace cli = vernacopter::cli;
namespace mission = vernacopter::mission;
namespace agent = vernacopter::agent;
namespace ev = vernacopter::eval;
namespace io = vernacopter::io;
namespace fs = std::filesystem;

constexpr const char* help_head =
    R"(usage: vernacopter eval --scenario NAME_OR_FILE[,...] [--trials N] [options]
       vernacopter eval --replay CORPUS.jsonl [--scenario NAME,...] [options]
       vernacopter eval merge DIR... --out DIR    (see vernacopter eval merge --help)

Reproduces the paper's tables and figure: runs N one-shot trials of each scene's command per
approach, each exactly as `vernacopter plan` runs it, and reports goal-reaching and
collision-free counts with 95 % Wilson intervals, beside the paper's own figures for its two
scenes. With --replay, every transcript of the file is one trial (its scene, mode, checkers
and time unit as recorded), and no model is called.

Every trial is appended to DIR/trials.jsonl as soon as it ends (one JSON line: the whole
transcript, replayable with `vernacopter plan --backend replay --replay DIR/trials.jsonl
--replay-index K`, the result, the trial number and seed, the configuration, the original
VernaCopter's own sample-only check on our path, the recording's flag, the flight). The
report is computed from that file: DIR/report.md (also on standard output), DIR/report.json,
DIR/paths-SCENE.svg (every path over the scene's top view, one panel per approach, failing
trials marked), DIR/bars.svg and DIR/report.html (all of it on one self-contained page).

options:
)";

const cli::option_table options = cli::joined({
    cli::option_table{
        {"--scenario", "S[,S...]",
         "scenario names or files (with --replay: only the recordings of these)"},
        {"--trials", "N",
         "trials per scene and approach (default 50); with --replay, the first N\n"
         "recordings (default all)",
         cli::whole(1, 1e6)},
        {"--approach", "A[,A]", "vernacopter and/or conventional (default vernacopter)"},
        {"--mode", "M", "one-shot (default); conversation only with --replay (a recorded person)"},
        {"--command", "TEXT", "the command of every trial (default: each scene's own)"},
        {"--replay", "CORPUS",
         "evaluate the recordings of this file instead of calling a model (a\n"
         "bare name is an installed corpus: vernacopter-transcripts)"},
        {"--jobs", "J", "trials run in parallel threads (default 1); records are the same",
         cli::whole(1, 256)},
        {"--out", "DIR",
         "where the records and the report go (default eval-out); one run at a\n"
         "time (DIR/eval.lock): a second is refused, naming the first"},
        {"--resume", "",
         "continue DIR/trials.jsonl: trials already recorded are skipped; a\n"
         "record of another configuration (options, --simulate, --seed, the\n"
         "scenario or prompt files' contents) is refused, naming what differs"},
        {"--shard", "K/N",
         "run only shard K of N: trial i of the trial list (0-based, in the\n"
         "order scene, approach, number) when i mod N = K-1; the shards of one N\n"
         "are disjoint and cover every trial. DIR/shard.json records the shard\n"
         "and the trial list; `vernacopter eval merge` joins the shards' DIRs"},
        {"--simulate", "", "fly every planned path and report the flown checks too"},
        {"--first-plan", "", "stop each planning at its first verified plan (then polish it)"},
        {"--json", "", "print the aggregates as one JSON object instead of the tables"},
        {"--quiet", "", "no progress line"},
        {"--help", "", "this text"},
        {"--margin", "M"},  // (the loop's options are in the text after the table)
    },
    cli::unlisted(cli::backend_options),
    cli::unlisted(cli::loop_options),  // (its --first-plan is listed above)
});

constexpr const char* help_tail =
    R"(and the options of `vernacopter plan` for the loop and the backend: --backend, --base-url,
--model, --temperature, --seed (trial k is sent seed+k, default 0+k, which must fit in a
64-bit integer), --max-tokens,
--timeout, --retries, --checkers, --syntax-rounds, --semantic-rounds, --max-nudges, --times,
--prompts, --time-limit, --margin (M, max or auto: calm air; default 0), --margin-cache.

Before calling an HTTP endpoint it prints the most model calls the run can make. A backend
that cannot be used (refused key, unreachable) stops the evaluation; the trial is not
recorded, so --resume retries it. trials.jsonl is written in the order trials end (with
--jobs > 1 that is not trial order); every line carries its scene, approach and trial
number, and the report sorts by them and counts each trial once (a duplicate record is
reported, not counted). A last line without its newline (a killed run) is ended if it is a
record and removed otherwise; any other line that is not a record is an error.

exit status: 0 the evaluation is complete; 2 bad usage, an unreadable scenario, prompt,
corpus or record file, an empty corpus, a resume of another configuration (or of another
shard than DIR/shard.json's), DIR in use by another run, or a backend that cannot be used.
)";

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

/// Writes the report of `records_file` into `out_dir` and prints it (the tables, or with `json`
/// the aggregates); exit 0, or 2 when a file cannot be read or written.
int print_report(const std::string& command, const fs::path& out_dir, const fs::path& records_file,
                 const std::string& backend_name, bool json,
                 const std::function<const mission::scenario*(const std::string&)>& scene_named) {
  ev::report_text r;
  try {
    r = ev::write_report(out_dir, records_file, scene_named, backend_name);
  } catch (const std::exception& e) {
    return cli::report_error(command, e.what());
  }
  if (json)
    std::cout << cli::dump(r.aggregates) << '\n';
  else
    std::cout << r.markdown << "records: " << records_file.string()
              << "; report: " << (out_dir / "report.html").string() << '\n';
  return cli::exit_ok;
}

/// Takes `out_dir` for one run: creates it and locks it (the lock names `argv`).
std::optional<std::string> take_dir(const fs::path& out_dir, std::span<const std::string> argv,
                                    const std::string& who_first, cli::dir_lock& lock) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) return "cannot create " + out_dir.string() + ": " + ec.message();
  // The lock file is written past the redacting streams: no password of a URL, no secret.
  std::string who = who_first;
  for (const auto& w : argv) who += " " + vernacopter::io::without_userinfo(w);
  who = vernacopter::io::secrets::global().redact(who);
  return lock.acquire(out_dir, who);
}

constexpr const char* merge_help_head =
    R"(usage: vernacopter eval merge DIR... --out DIR [--scenario S[,S...]] [--json] [--quiet]

Merges the directories of a sharded evaluation (`vernacopter eval --shard K/N --out DIR`, one
directory per shard) into one: DIR/trials.jsonl holds every shard's records, unchanged, and
the report (report.md on standard output, report.json, the pictures, report.html) is computed
from it exactly as `vernacopter eval` computes its own, so the merge of the N shards gives the
tables of one unsharded run.

Every directory must hold a shard of the same evaluation (the same options, files and trial
list: DIR/shard.json's plan hash) and of the same N; a record that is not one of its shard's
trials, or was run with another configuration, is refused, naming its file and line. A trial
recorded twice is counted once (the first, by shard number) and reported; the shards and the
trials that no directory holds are reported as missing (a resume of the merged directory with
the evaluation's options, `vernacopter eval ... --resume --out DIR`, runs them).

options:
)";

const cli::option_table merge_options = {
    {"--out", "DIR", "where the merged records and the report go (must not hold trials yet)"},
    {"--scenario", "S[,S...]",
     "the scenario files of scenes not installed by name (for their pictures)"},
    {"--json", "", "print the aggregates as one JSON object instead of the tables"},
    {"--quiet", "", "no summary line on standard error"},
    {"--help", "", "this text"},
};

constexpr const char* merge_help_tail = R"(
exit status: 0 every trial of the evaluation is merged; 1 trials or shards are missing (the
report of those merged is written); 2 bad usage, a directory that is not a shard, shards of
different evaluations or counts, a record that is not its shard's, or a file that cannot be
read or written.
)";

int merge(std::span<const std::string> argv) {
  cli::args a(argv, merge_options);
  if (a.flag("--help")) {
    std::cout << cli::help_text(merge_help_head, merge_options, merge_help_tail);
    return cli::exit_ok;
  }
  auto usage = [](const std::string& why) { return cli::usage_error("eval merge", why); };
  if (a.positional().empty()) return usage("give the shard directories to merge");
  if (!a.value("--out")) return usage("--out DIR is required");
  std::vector<fs::path> dirs(a.positional().begin(), a.positional().end());
  const fs::path out_dir = *a.value("--out");
  for (const auto& d : dirs) {
    std::error_code ec;
    if (fs::equivalent(d, out_dir, ec))
      return usage("--out " + out_dir.string() + " is one of the shards: merge into another");
  }
  std::vector<mission::scenario> given;
  if (auto s = a.value("--scenario"))
    for (const auto& n : split_list(*s)) {
      if (n.empty()) return usage("--scenario has an empty name");
      auto sc = cli::load_scenario_arg("eval merge", n);
      if (!sc) return cli::exit_usage;
      given.push_back(std::move(*sc));
    }
  cli::dir_lock lock;
  if (auto why = take_dir(out_dir, argv, "vernacopter eval merge", lock))
    return cli::report_error("eval merge", *why);
  const fs::path records_file = out_dir / "trials.jsonl";
  ev::merge_summary m;
  try {
    std::error_code ec;
    if (fs::exists(records_file, ec) && fs::file_size(records_file) > 0)
      return usage(records_file.string() + " already holds trials: merge into another --out");
    m = ev::merge_shards(dirs, records_file);
  } catch (const std::exception& e) {
    return cli::report_error("eval merge", e.what());
  }
  if (!a.flag("--quiet") || m.missing || !m.missing_shards.empty() || m.duplicates) {
    std::cerr << "vernacopter eval merge: " << dirs.size() << " shard director"
              << (dirs.size() == 1 ? "y" : "ies") << " of " << m.shard_count << ", " << m.merged
              << " of " << m.planned << " trials merged";
    if (!m.missing_shards.empty()) {
      std::cerr << "; shard" << (m.missing_shards.size() == 1 ? "" : "s") << " missing:";
      for (std::size_t i = 0; i < m.missing_shards.size() && i < 10; ++i)
        std::cerr << ' ' << m.missing_shards[i] << '/' << m.shard_count;
      if (m.missing_shards.size() > 10) std::cerr << " ...";
    }
    if (m.missing) {
      std::cerr << "; " << m.missing << " trial" << (m.missing == 1 ? "" : "s")
                << " missing (the first: ";
      for (std::size_t i = 0; i < m.first_missing.size(); ++i)
        std::cerr << (i ? ", " : "") << ev::to_string(m.first_missing[i]);
      std::cerr << ")";
    }
    if (m.duplicates)
      std::cerr << "; " << m.duplicates << " duplicate record" << (m.duplicates == 1 ? "" : "s")
                << " not counted (the first: " << m.first_duplicate << ")";
    std::cerr << '\n';
  }
  std::deque<mission::scenario> loaded;  // pointers into it stay valid
  const int rc = print_report("eval merge", out_dir, records_file, m.backend, a.flag("--json"),
                              [&](const std::string& name) -> const mission::scenario* {
                                for (const auto& s : given)
                                  if (s.name == name) return &s;
                                for (const auto& s : loaded)
                                  if (s.name == name) return &s;
                                auto sc = cli::load_scenario_arg("eval merge", name);
                                if (!sc) return nullptr;
                                loaded.push_back(std::move(*sc));
                                return &loaded.back();
                              });
  if (rc != cli::exit_ok) return rc;
  return m.missing || !m.missing_shards.empty() ? cli::exit_negative : cli::exit_ok;
}

int run(std::span<const std::string> argv) {
  if (!argv.empty() && argv.front() == "merge") return merge(argv.subspan(1));
  cli::args a(argv, options);
  if (a.flag("--help")) {
    std::cout << cli::help_text(help_head, options, help_tail);
    return cli::exit_ok;
  }
  auto usage = [](const std::string& why) { return cli::usage_error("eval", why); };
  if (!a.positional().empty()) return usage("unexpected argument '" + a.positional().front() + "'");
  const bool json = a.flag("--json"), quiet = a.flag("--quiet");

  auto replay_file = a.value("--replay");
  if (replay_file) {
    try {
      replay_file = cli::transcript_file(*replay_file);
    } catch (const agent::transcript_error& e) {
      return cli::report_error("eval", e.what());
    }
  }
  std::string why_not;
  const auto chosen = cli::backend_choice("eval", a, replay_file.has_value(), why_not);
  if (!chosen) return usage(why_not);
  const agent::backend_kind backend = *chosen;
  const std::string backend_name(agent::to_string(backend));
  const bool openai = backend == agent::backend_kind::openai;
  if (backend == agent::backend_kind::replay && !replay_file)
    return usage("--backend replay needs --replay FILE");
  if (backend != agent::backend_kind::replay && replay_file)
    return usage("--replay goes with --backend replay");

  std::vector<agent::approach> approaches;
  for (const auto& n :
       split_list(a.value("--approach")
                      .value_or(std::string(agent::to_string(agent::approach::vernacopter))))) {
    auto ap = agent::parse_approach(n);
    if (!ap)
      return usage("--approach takes " +
                   vernacopter::text::joined_names(agent::approach_names, " and/or ") + ", not '" +
                   n + "'");
    if (std::find(approaches.begin(), approaches.end(), *ap) == approaches.end())
      approaches.push_back(*ap);
  }
  // No --mode with --replay: the recordings of both modes.
  std::optional<cli::run_mode> mode;
  if (auto m = a.value("--mode")) {
    mode = vernacopter::text::parse_name(cli::run_mode_names, *m);
    if (!mode) return usage(vernacopter::text::unknown_name(cli::run_mode_names, "--mode", *m));
  } else if (!replay_file) {
    mode = cli::run_mode::one_shot;
  }
  if (mode == cli::run_mode::conversation && !replay_file)
    return usage(
        "--mode conversation needs a person: only recorded conversations (--replay) "
        "can be evaluated");
  std::optional<int> trials_arg;
  int jobs = 1;
  long base_seed = 0;
  try {  // (the table holds the ranges; read_loop_options checks the range of --seed too)
    if (auto n = a.whole("--trials")) trials_arg = static_cast<int>(*n);
    jobs = static_cast<int>(a.whole("--jobs").value_or(1));
    base_seed = static_cast<long>(a.whole("--seed").value_or(0));
  } catch (const std::invalid_argument& e) {
    return usage(e.what());
  }
  ev::shard shard_arg;
  const bool sharded = a.value("--shard").has_value();
  if (sharded) {
    std::string why;
    auto s = ev::parse_shard(*a.value("--shard"), why);
    if (!s) return usage(why);
    shard_arg = *s;
  }
  // Trial k is sent seed+k: the last trial's seed must fit too (checked once the trials are
  // known).
  auto seeds_fit = [&](long last) {  // the highest trial number k, before seed+k is computed
    return base_seed <= std::numeric_limits<long>::max() - last;
  };
  auto seed_error = [&](long last) {
    return usage("--seed must be at most " +
                 std::to_string(std::numeric_limits<long>::max() - last) + " here: trial " +
                 std::to_string(last) + " is sent seed+" + std::to_string(last) +
                 ", which must be at most " + std::to_string(std::numeric_limits<long>::max()));
  };
  cli::http_options http;
  if (openai)
    if (auto why = cli::read_http_options(a, http)) return usage(*why);

  // The scenes, loaded once each (by name or file, as given or as recorded), with their
  // files' hashes for --resume.
  std::vector<mission::scenario> scenes;
  std::vector<std::string> scene_hash;
  std::map<std::string, std::size_t> scene_index;
  auto scene_of = [&](const std::string& arg) -> std::optional<std::size_t> {
    if (auto it = scene_index.find(arg); it != scene_index.end()) return it->second;
    std::string text;
    auto sc = cli::load_scenario_arg("eval", arg, &text);
    if (!sc) return std::nullopt;
    for (std::size_t i = 0; i < scenes.size(); ++i)
      if (scenes[i].name == sc->name) {
        if (!(scenes[i] == *sc)) {
          cli::report_error("eval", "two different scenarios are called '" + sc->name + "'");
          return std::nullopt;
        }
        return scene_index[arg] = i;
      }
    scenes.push_back(std::move(*sc));
    scene_hash.push_back(ev::content_hash(text));
    return scene_index[arg] = scenes.size() - 1;
  };
  std::vector<std::size_t> wanted;
  if (auto s = a.value("--scenario")) {
    for (const auto& n : split_list(*s)) {
      if (n.empty()) return usage("--scenario has an empty name");
      auto i = scene_of(n);
      if (!i) return cli::exit_usage;
      if (std::find(wanted.begin(), wanted.end(), *i) == wanted.end()) wanted.push_back(*i);
    }
  } else if (!replay_file) {
    return usage("--scenario is required");
  }

  // Every scene's prompts are read and checked once, now, and kept once per scene.
  std::map<std::size_t, agent::prompt_set> scene_prompts;
  std::string prompts_hash;
  auto config_for = [&](std::size_t scene, const agent::transcript* recording,
                        agent::approach ap) -> std::optional<agent::run_config> {
    agent::run_config cfg;
    if (auto why = cli::read_loop_options(a, backend, recording, cfg)) {
      usage(*why);
      return std::nullopt;
    }
    cfg.approach = ap;
    cli::resolve_loop_margin(a, scenes[scene], cfg);  // --margin auto, calm air
    if (!scene_prompts.count(scene)) {
      try {
        agent::run_config p;
        cli::load_prompts_for(a, scenes[scene], p);
        prompts_hash =
            ev::content_hash(p.prompts.planner_one_shot + '\0' + p.prompts.planner_conversation +
                             '\0' + p.prompts.syntax_checker + '\0' + p.prompts.semantic_checker +
                             '\0' + p.prompts.conventional);
        scene_prompts[scene] = std::move(p.prompts);
      } catch (const agent::prompt_error& e) {
        cli::report_error("eval", e.what());
        return std::nullopt;
      }
    }
    return cfg;
  };
  const bool simulate = a.flag("--simulate");
  // The rest of the configuration a record carries: what the options above do not hold.
  auto complete_config = [&](nlohmann::json& c, std::size_t scene, cli::run_mode m) {
    c["mode"] = std::string(vernacopter::text::name_of(cli::run_mode_names, m));
    c["simulate"] = simulate;
    c["seed"] = base_seed;
    c["scenario_hash"] = scene_hash[scene];
    c["prompts_hash"] = prompts_hash;
  };

  ev::trial_plan plan_list;
  std::vector<agent::transcript> recs;
  const std::string base_url = openai ? http.base_url : std::string();
  if (replay_file) {
    try {
      recs = agent::read_transcripts(*replay_file);
    } catch (const agent::transcript_error& e) {
      return cli::report_error("eval", e.what());
    }
    if (recs.empty())
      return cli::report_error("eval", *replay_file + " holds no transcripts: nothing to evaluate");
    if (approaches.size() != 1) return usage("--replay evaluates one approach");
    if (!recs.empty() && !seeds_fit(static_cast<long>(recs.size() - 1)))
      return seed_error(static_cast<long>(recs.size() - 1));
    for (std::size_t k = 0; k < recs.size(); ++k) {
      const auto& t = recs[k];
      const cli::run_mode recorded = cli::mode_of(t);
      if (mode && recorded != *mode) continue;
      if (t.scenario.empty())
        return cli::report_error(
            "eval", *replay_file + ": transcript " + std::to_string(k) + " names no scenario");
      auto i = scene_of(t.scenario);
      if (!i) return cli::exit_usage;
      if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), *i) == wanted.end()) continue;
      if (trials_arg && static_cast<int>(plan_list.trials.size()) >= *trials_arg) break;
      auto cfg = config_for(*i, &t, approaches.front());
      if (!cfg) return cli::exit_usage;
      ev::trial_group g;
      g.scene = *i;
      g.cfg = std::move(*cfg);
      g.command = a.value("--command") ? a.value("--command") : cli::recorded_command(t);
      g.recording = &t;
      g.config =
          ev::config_json(backend_name, g.cfg, g.command.value_or(""), *replay_file, base_url);
      complete_config(g.config, *i, recorded);
      plan_list.add(std::move(g), scenes[*i].name,
                    std::string(agent::to_string(approaches.front())), static_cast<int>(k),
                    static_cast<int>(k), base_seed);
    }
    if (plan_list.trials.empty())
      return cli::report_error("eval", "no transcript of " + *replay_file +
                                           " is of the scenes and mode asked for: nothing to "
                                           "evaluate");
  } else {
    const int n = trials_arg.value_or(50);
    if (!seeds_fit(n)) return seed_error(n);
    for (std::size_t i : wanted)
      for (agent::approach ap : approaches) {
        if (backend == agent::backend_kind::offline && ap == agent::approach::conventional)
          return usage(
              "the offline translator writes specifications, not waypoints; use --backend "
              "openai or replay for --approach conventional");
        auto cfg = config_for(i, nullptr, ap);
        if (!cfg) return cli::exit_usage;
        const std::string command = a.value("--command").value_or(scenes[i].command);
        if (command.find_first_not_of(" \t\r\n") == std::string::npos)
          return usage("scenario '" + scenes[i].name +
                       "' has no command of its own: give --command TEXT");
        ev::trial_group g;
        g.scene = i;
        g.cfg = std::move(*cfg);
        g.seed_per_trial = openai;
        g.command = command;
        g.config = ev::config_json(backend_name, g.cfg, command, "", base_url);
        complete_config(g.config, i, cli::run_mode::one_shot);
        plan_list.add(std::move(g), scenes[i].name, std::string(agent::to_string(ap)), 1, n,
                      base_seed);
      }
  }
  for (const auto& g : plan_list.groups)
    if (auto k = ev::not_utf8(g.config))
      return usage("the " + *k + (*k == "command" ? " (--command or the scenario's)" : "") +
                   " is not valid UTF-8: its record could not be read back as written");
  const std::vector<const ev::planned_trial*> mine = ev::shard_of(plan_list, shard_arg);

  // The output directory, ours alone until the report is written.
  const fs::path out_dir = a.value("--out").value_or("eval-out");
  const fs::path records_file = out_dir / "trials.jsonl";
  cli::dir_lock lock;
  if (auto why = take_dir(out_dir, argv, "vernacopter eval", lock))
    return cli::report_error("eval", *why);

  // The records so far.
  ev::trials_file recorded;
  try {
    if (fs::exists(records_file) && fs::file_size(records_file) > 0 && !a.flag("--resume"))
      return usage(records_file.string() +
                   " already holds trials: give --resume to continue it, or another --out");
    if (auto why = ev::shard_mismatch(out_dir, plan_list, sharded ? &shard_arg : nullptr))
      return cli::report_error("eval", *why);
    recorded = ev::read_records(records_file);
    if (recorded.last == ev::trials_file::tail::cut_short) {
      std::cerr << "vernacopter eval: the last line of " << records_file.string()
                << " was cut short (an interrupted run); it is removed and that trial runs "
                   "again\n";
      fs::resize_file(records_file, recorded.whole_bytes);
    } else if (recorded.last == ev::trials_file::tail::unterminated) {
      // A whole record without its newline: end the line before anything is appended to it.
      std::ofstream end_line(records_file, std::ios::binary | std::ios::app);
      end_line << '\n';
      if (!end_line.flush())
        return cli::report_error("eval", "cannot write " + records_file.string());
    }
  } catch (const std::exception& e) {
    return cli::report_error("eval", e.what());
  }
  if (auto d = ev::duplicates_text(recorded, records_file.string()))
    std::cerr << "vernacopter eval: " << *d << '\n';
  std::vector<const ev::planned_trial*> todo;
  try {
    todo = ev::resume(recorded, plan_list, mine, records_file.string(), sharded);
    if (sharded) ev::write_shard_file(out_dir, plan_list, shard_arg);
  } catch (const std::exception& e) {
    return cli::report_error("eval", e.what());
  }

  // What it will cost.
  if (!quiet || openai) {
    std::cerr << "vernacopter eval: " << mine.size() << " trials"
              << (sharded ? " (shard " + ev::to_string(shard_arg) + " of " +
                                std::to_string(plan_list.trials.size()) + ")"
                          : std::string())
              << ", " << (mine.size() - todo.size()) << " already recorded, " << todo.size()
              << " to run with " << jobs << (jobs == 1 ? " job" : " jobs") << '\n';
  }
  if (openai && !todo.empty()) {
    long most = 0;
    for (const ev::planned_trial* p : todo)
      most += agent::max_one_shot_calls(plan_list.groups[p->group].cfg);
    const agent::run_config& first = plan_list.groups[todo.front()->group].cfg;
    std::cerr << "vernacopter eval: at most " << most << " model calls ("
              << agent::max_one_shot_calls(first) << " per trial at most) to "
              << vernacopter::io::without_userinfo(http.base_url) << ", model " << first.chat.model
              << '\n';
  }

  // The trials.
  vernacopter::io::output_file sink(records_file, std::ios::binary | std::ios::app);
  if (!sink) return cli::report_error("eval", "cannot write " + records_file.string());
  auto run_one = [&](const ev::planned_trial& p) {
    const ev::trial_group& g = plan_list.groups[p.group];
    const mission::scenario& sc = scenes[g.scene];
    ev::trial_outcome o;
    agent::run_config cfg = g.cfg;
    cfg.prompts = scene_prompts.at(g.scene);
    if (g.seed_per_trial) cfg.chat.seed = p.seed;
    auto chat = cli::make_backend(backend, sc, cfg, http, g.recording);
    auto r = cli::run_unattended(cfg, *chat, sc, g.command);
    if (!r) throw std::runtime_error("trial " + std::to_string(p.key.number) + " has no command");
    const agent::run_record& rec = *r;
    if (rec.backend_failed) {
      o.failure = rec.reason;
      return o;
    }
    ev::trial_meta m;
    m.number = p.key.number;
    m.seed = p.seed;
    m.config = g.config;
    if (g.recording) m.recorded_original = g.recording->original_task_accomplished;
    o.line = ev::trial_json(rec, sc, m);
    if (simulate) {
      nlohmann::json f = nullptr;
      if (!rec.path.empty()) {
        try {
          const auto flight = cli::fly(sc, rec);
          f = nlohmann::json::object();
          vernacopter::sim::add_flight_json(f, flight);
        } catch (const std::exception& e) {
          f = {{"error", e.what()}};
        }
      }
      o.line["flown"] = f;
    }
    o.success = rec.success();
    return o;
  };
  auto write_line = [&](const nlohmann::json& line) -> std::string {
    sink << io::dump(line) << '\n';
    sink.flush();
    return sink ? std::string() : "cannot write " + records_file.string();
  };
  ev::progress_options progress;
  if (!quiet) progress = {&std::cerr, isatty(2) != 0};
  const ev::run_summary done = ev::run_trials(todo, jobs, run_one, write_line, progress);
  sink.close();
  if (!done.failure.empty())
    return cli::report_error("eval", done.failure + " (" + std::to_string(done.finished) +
                                         " trials recorded; --resume continues)");

  // The report, from the file alone.
  return print_report("eval", out_dir, records_file, backend_name, json,
                      [&](const std::string& name) -> const mission::scenario* {
                        for (const auto& s : scenes)
                          if (s.name == name) return &s;
                        if (auto i = scene_of(name)) return &scenes[*i];
                        return nullptr;
                      });
}

const bool registered = cli::register_command(
    "eval", {"the paper's tables and figure over N trials, for any backend", run});

}  // namespace eval_command
