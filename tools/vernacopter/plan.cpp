// `vernacopter plan`: a command in words to a verified flight, through the VernaCopter loops
// (agent/loop.hpp) over a chat backend: one-shot with --one-shot, else the conversation REPL.
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <vernacopter/agent/loop.hpp>
#include <vernacopter/agent/offline_backend.hpp>
#include <vernacopter/agent/record.hpp>
#include <vernacopter/agent/replay.hpp>
#include <vernacopter/agent/replay_person.hpp>
#include <vernacopter/plan/planner.hpp>
#include <vernacopter/sim/simulate.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/viz/flight_html.hpp>
#include <vernacopter/viz/flight_svg.hpp>
#include <vernacopter/viz/svg.hpp>
#ifdef VERNACOPTER_AGENT_HTTP
#include <vernacopter/agent/openai.hpp>
#endif

#include "agent_run.hpp"
#include "args.hpp"
#include "command.hpp"
#include "corpus_dirs.hpp"
#include "export_options.hpp"
#include "flight_labels.hpp"
#include "output.hpp"
#include "prompt_dirs.hpp"
#include "report_error.hpp"
#include "spec_input.hpp"

namespace plan_command {

namespace cli = vernacopter::cli;
namespace mission = vernacopter::mission;
namespace agent = vernacopter::agent;
namespace viz = vernacopter::viz;
namespace sim = vernacopter::sim;
namespace stl = vernacopter::stl;

constexpr const char* help_head =
    R"(usage: vernacopter plan --scenario NAME_OR_FILE [--one-shot TEXT] [options]

Plans a drone flight from a command in words. A planning assistant (a chat model, a recorded
transcript or the offline translator) turns the command into a Signal Temporal Logic
specification; the syntax checker repairs what does not parse or cannot be planned (simple
repairs first, then the model, with the precise error); the planner finds a verified path;
the semantic checker compares the path, described in words, with the command, and sends a
rejection back to the assistant. Without --one-shot it is a conversation on the terminal:
type to the assistant, accept or reject each planned path (y/n), `quit` to end; an accepted
segment is kept and the next one starts where it ends.

options:
)";

const cli::option_table options = cli::joined({
    cli::option_table{
        {"--scenario", "S",
         "a scenario name (reach_avoid, treasure_hunt) or a scenario JSON file\n"
         "(with --backend replay: defaults to the recording's)"},
        {"--one-shot", "TEXT", "plan this command once, without a conversation"},
    },
    cli::backend_options,
    cli::option_table{
        {"--replay", "FILE",
         "transcript file (JSON lines) for --backend replay, or the name of an\n"
         "installed one: vernacopter-transcripts (the 67 recorded GPT runs)"},
        {"--replay-index", "K", "which transcript of the file (default 0)", cli::whole(0, 9.3e18)},
        {"--approach", "A",
         "vernacopter (STL, default) or conventional (the model lists waypoints;\n"
         "waypoints that leave the workspace or break the speed or acceleration\n"
         "limits end infeasible, not goal-reaching, and say which)"},
    },
    cli::loop_options,
    cli::option_table{
        {"--margin", "M",
         "every predicate of the plan holds with robustness >= M metres; `auto`\n"
         "(the default): the margin the (calm-air) flight of --simulate needs,\n"
         "calibrated once per scenario and cached (--margin-cache FILE, default\n"
         "~/.cache/vernacopter/margins.json); `max`: the largest the scene\n"
         "allows; `0`: none. A scene too tight for M plans at the largest\n"
         "margin it allows, and says so"},
        {"--relax", "",
         "when the command has no plan, fly the first of the offered\n"
         "relaxations (the run ends `relaxed`, exit status 1); without it the\n"
         "offers are printed (and in the conversation, asked: y flies the\n"
         "first, a number another, n goes back to the command)"},
        {"--transcript-out", "F", "append the run's record to F (JSON lines; replayable)"},
        {"--svg", "F", "plot the final path (top and side views)"},
        {"--export", "FORMAT:FILE",
         "also write the final path for a flight stack: crazyswarm, setpoints or\n"
         "qgc-plan, with --rate, --origin, --tolerance (see vernacopter export --help)"},
        {"--simulate", "",
         "fly the final path (a Crazyflie model under cascaded PID, as\n"
         "`vernacopter simulate`) and judge the flight like the plan"},
        {"--html", "F", "write a self-contained 3-D viewer of that flight (implies --simulate)"},
        {"--flight-svg", "F",
         "plot the planned and flown paths and the tracking error (implies\n"
         "--simulate)"},
        {"--json", "", "print one JSON object (progress goes to standard error)"},
        {"--quiet", "", "no progress, only the summary"},
        {"--help", "", "this text"},
    },
    cli::unlisted(cli::format_options),
});

constexpr const char* help_tail = R"(
JSON fields: status (satisfied, infeasible, invalid_spec, limit, rejected, no_spec,
transcript_exhausted, error, relaxed: an offered relaxation flown, never a success), reason, success, spec, formula, robustness, goal_reaching,
collision_free, task_problems, llm_calls, syntax_rounds, semantic_rounds, nudges, repairs,
seconds, llm_seconds, planner_seconds, backend, model, mode, approach, scenario, times,
semantic_note, commands, path_analysis, dt, waypoints ([t, x, y, z]), velocities, segments,
attempts, tokens, relaxations (the ranked offers for the last spec without a plan, proven or
not decided in the time: kind, description, formula, change, unit, safety, effort, robustness,
words: with the offline backend, the times it moves in the command's words), relaxations_seconds,
first_offer_seconds, output_errors (the files of --transcript-out, --svg, --html and
--flight-svg that could not be written; the result is printed all the same).

The key and any user:password of the base URL are never printed, logged or saved: everything
the program writes (standard output and error, the JSON, transcripts) shows them as [hidden],
even when a server echoes them back.

exit status: 0 a satisfied plan that is goal-reaching and collision-free; 1 a run that ends
without one; 2 bad usage, an unreadable scenario, prompt or transcript, or a backend that
cannot be used (bad URL, refused key, a redirect, unreachable after retries, a reply over
16 MiB), or a file (or standard output) that cannot be written, with the reason on stderr.
)";

int run(std::span<const std::string> argv) {
  cli::args a(argv, options);
  if (a.flag("--help")) {
    std::cout << cli::help_text(help_head, options, help_tail);
    return cli::exit_ok;
  }
  auto usage = [](const std::string& why) { return cli::usage_error("plan", why); };
  if (!a.positional().empty())
    return usage("unexpected argument '" + a.positional().front() +
                 "' (give the command with --one-shot TEXT)");
  const bool json = a.flag("--json"), quiet = a.flag("--quiet");
  std::ostream& shown = json ? std::cerr : std::cout;
  std::string export_error;
  const auto exported = cli::read_export_flag(a, export_error);
  if (!export_error.empty()) return usage(export_error);

  // The backend.
  std::string why_not;
  const auto backend_kind =
      cli::backend_choice("plan", a, a.value("--replay").has_value(), why_not);
  if (!backend_kind) return usage(why_not);

  std::optional<agent::transcript> recording;
  if (*backend_kind == agent::backend_kind::replay) {
    const auto file = a.value("--replay");
    if (!file) return usage("--backend replay needs --replay FILE");
    std::size_t k = 0;
    try {
      k = static_cast<std::size_t>(a.whole("--replay-index").value_or(0));
    } catch (const std::invalid_argument& e) {
      return usage(e.what());
    }
    try {
      recording = agent::read_transcript(cli::transcript_file(*file), k);
    } catch (const agent::transcript_error& e) {
      return cli::report_error("plan", e.what());
    }
  } else if (a.value("--replay") || a.value("--replay-index")) {
    return usage("--replay and --replay-index go with --backend replay");
  }

  // The scenario.
  std::string scenario_arg;
  if (auto s = a.value("--scenario"))
    scenario_arg = *s;
  else if (recording && !recording->scenario.empty())
    scenario_arg = recording->scenario;
  else
    return usage("--scenario is required");
  const auto loaded = cli::load_scenario_arg("plan", scenario_arg);
  if (!loaded) return cli::exit_usage;
  const mission::scenario& sc = *loaded;

  // The loop's configuration, the prompts and the backend, as `eval` runs each trial.
  agent::run_config cfg;
  if (auto why = cli::read_loop_options(a, *backend_kind, recording ? &*recording : nullptr, cfg))
    return usage(*why);
  // The planner's margin: by default the one the flight needs (--margin auto).
  const auto automatic = cli::resolve_loop_margin(a, sc, cfg, {cli::margin_choice::automatic, 0});
  if (automatic && !quiet) shown << automatic->text() << '\n';
  cfg.approach = agent::approach::vernacopter;
  if (auto name = a.value("--approach")) {
    const auto ap = agent::parse_approach(*name);
    if (!ap)
      return usage(vernacopter::text::unknown_name(agent::approach_names, "--approach", *name));
    cfg.approach = *ap;
  }
  if (!quiet) cfg.log = &shown;
  cfg.offer_relaxations = true;
  cfg.take_first_relaxation = a.flag("--relax");
  cli::http_options http;
  if (*backend_kind == agent::backend_kind::openai)
    if (auto why = cli::read_http_options(a, http)) return usage(*why);
  std::unique_ptr<agent::backend> backend;
  try {
    cli::load_prompts_for(a, sc, cfg);
    backend = cli::make_backend(*backend_kind, sc, cfg, http, recording ? &*recording : nullptr);
  } catch (const agent::prompt_error& e) {
    return cli::report_error("plan", e.what());
  } catch (const agent::backend_error& e) {
    return cli::report_error("plan", e.what());
  }

  // The run.
  std::optional<std::string> command = a.value("--one-shot");
  if (!command && recording) command = cli::recorded_command(*recording);
  // An empty recording has no command; the replay then ends transcript_exhausted.
  if (command && !recording && command->find_first_not_of(" \t\r\n") == std::string::npos)
    return usage("--one-shot needs a command");
  agent::run_record rec;
  std::optional<std::string> input_error;
  if (auto unattended = cli::run_unattended(cfg, *backend, sc, command)) {
    rec = std::move(*unattended);
  } else {
    shown << "Conversation with the planning assistant (" << backend->name() << ") in scenario "
          << sc.name << ". Type a command; `quit` ends.\n";
    agent::stream_person person(std::cin, shown);
    cfg.log = &shown;  // the conversation is the point of this mode, even with --quiet
    rec = agent::converse(cfg, *backend, sc, person);
    input_error = person.error();
  }

  // Exit-2 errors after the run go into the JSON printed at the end (report_error.hpp).
  nlohmann::json errors = nlohmann::json::object();
  int code = rec.success() ? cli::exit_ok : cli::exit_negative;
  if (rec.backend_failed) code = cli::report_error("plan", rec.reason, errors);
  if (input_error) code = cli::report_error("plan", "standard input: " + *input_error, errors);

  cli::output_files files("plan");
  files.write(a.value("--transcript-out"), "", [&](const std::string& f) {
    agent::append_transcript(f, agent::transcript_json(rec));
  });
  if (!rec.path.empty())
    files.write(a.value("--svg"), "--svg", [&](const std::string& f) {
      viz::svg_options so;
      so.title = sc.title + " — " + std::string(agent::to_string(rec.status));
      viz::write_svg(f, sc, {{&rec.path, "plan", "#1f5fbf"}}, so);
    });
  if (exported && rec.path.empty()) std::cerr << "vernacopter plan: no planned path to export\n";
  if (exported && !rec.path.empty())
    files.write(exported->file, "--" + exported->format_name(), [&](const std::string&) {
      std::cerr << "vernacopter plan: "
                << cli::write_export(*exported, rec.path,
                                     cli::state_velocities(rec.states, rec.path.size()))
                << '\n';
    });
  std::optional<sim::flight> flight;
  if (a.flag("--simulate") || a.value("--html") || a.value("--flight-svg")) {
    if (rec.path.empty()) {  // (the conventional planner's waypoints have a path, no states)
      std::cerr << "vernacopter plan: no planned path to fly\n";
      if (code == cli::exit_ok) code = cli::exit_negative;
    } else {
      try {
        flight = cli::fly(sc, rec);
        if (!flight->kept_promises() && code == cli::exit_ok) code = cli::exit_negative;
      } catch (const std::exception& e) {
        code = cli::report_error("plan", e.what(), errors);
      }
    }
  }
  if (flight) {
    const viz::flight_labels labels = cli::flight_labels_of(sc, *flight);
    files.write(a.value("--html"), "--html",
                [&](const std::string& f) { viz::write_flight_html(f, sc, *flight, labels); });
    files.write(a.value("--flight-svg"), "--flight-svg",
                [&](const std::string& f) { viz::write_flight_svg(f, sc, *flight, labels); });
  }
  if (files.failed()) code = cli::exit_usage;
  if (json) {
    nlohmann::json j = agent::to_json(rec);
    if (flight) sim::add_flight_json(j, *flight);
    j["margin"] =
        cfg.planner.largest_margin ? nlohmann::json("max") : nlohmann::json(cfg.planner.margin);
    files.add_errors_to(j);
    j.update(errors);  // status error and the message, after an exit-2 error above
    std::cout << cli::dump(j) << '\n';
  } else {
    // The diagnosis under an infeasible reason was shown with the progress: shown once.
    const std::string reason(cfg.log == &std::cout ? agent::headline(rec.reason) : rec.reason);
    std::cout << "\nstatus: " << agent::to_string(rec.status)
              << (reason.empty() ? "" : " (" + reason + ")") << '\n';
    if (!rec.formula.empty()) std::cout << "spec: " << rec.formula << '\n';
    for (const auto& sg : rec.segments)
      if (!sg.relaxation.empty())
        std::cout << "relaxed (segment " << sg.index + 1 << "): " << sg.relaxation << '\n';
    const bool undecided = rec.status == agent::run_status::limit;
    if (!cfg.log && !rec.relaxations.empty() &&
        (rec.status == agent::run_status::infeasible || undecided)) {
      std::cout << (undecided ? "The task as given was not decided within the time limit; "
                                "these nearby tasks can be flown:\n"
                              : "The nearest tasks that can be flown:\n");
      for (std::size_t k = 0; k < rec.relaxations.size(); ++k) {
        std::cout << "  " << k + 1 << ". " << rec.relaxations[k].description << '\n';
        if (!rec.relaxations[k].words.empty())
          std::cout << "     in your words: " << rec.relaxations[k].words << '\n';
      }
    }
    if (!std::isnan(rec.robustness)) std::cout << "robustness: " << rec.robustness << '\n';
    if (!rec.path.empty()) {
      std::cout << rec.path_analysis << "goal-reaching: " << (rec.goal_reaching ? "yes" : "no")
                << "\ncollision-free: " << (rec.collision_free ? "yes" : "no") << '\n';
      for (const auto& p : rec.task_problems) std::cout << "  - " << p << '\n';
    }
    if (!rec.semantic_note.empty()) std::cout << "semantic checker " << rec.semantic_note << '\n';
    std::cout << "backend " << rec.backend << ": " << rec.llm_calls << " calls, "
              << rec.syntax_rounds << " syntax rounds, " << rec.semantic_rounds
              << " semantic rounds, " << rec.repairs << " repairs; " << rec.seconds << " s\n";
    if (flight) std::cout << '\n' << flight->text();
    files.print_written(std::cout);
  }
  return code;
}

const bool registered = cli::register_command(
    "plan", {"plan a flight from a command in words (planning assistant and checkers)", run});

}  // namespace plan_command
