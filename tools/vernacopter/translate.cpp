// `vernacopter translate`: a command in plain English to an STL specification with the
// offline translator (include/vernacopter/translate/translate.hpp), no language model needed.
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <vernacopter/io/bounded_read.hpp>
#include <vernacopter/mission/scenario.hpp>
#include <vernacopter/translate/translate.hpp>

#include "args.hpp"
#include "command.hpp"
#include "output.hpp"
#include "spec_input.hpp"

namespace translate_command {

namespace cli = vernacopter::cli;
namespace io = vernacopter::io;
namespace tr = vernacopter::translate;

constexpr const char* help_head =
    R"(usage: vernacopter translate --scenario NAME_OR_FILE [--json] COMMAND...

Translates a command in plain English into a Signal Temporal Logic specification over the
objects of a scenario, deterministically and without a language model (the `offline` chat
backend). It prints how it read the command and the specification, or, when it is not sure,
a refusal that names the words it could not place (and asks, when a question would settle it:
"which one? 'the wall' could be ...").

  vernacopter translate --scenario reach_avoid "Reach the goal while avoiding all obstacles."
  vernacopter translate --scenario four_rooms "go to the blue room through the blue door,
      never touch the table, and finish in the corridor"

COMMAND is the words after the options, joined with spaces ('-' reads standard input). Times
in the specification are seconds from take-off with an `s` suffix; it parses with
`vernacopter check` and plans with `vernacopter solve`.

What it reads (from the translator's own tables, include/vernacopter/translate/lexicon.hpp):
)";

constexpr const char* help_middle = R"(
It refuses times beyond the horizon, unknown or ambiguous names, "near X" without a
distance, contradictions it can see (a start inside what must be avoided, a goal beyond a
limit), and any word it cannot place. A task whose words are clear but which cannot be
flown (a goal farther than max_speed allows by its deadline, or walled off by what is to be
kept clear) keeps its specification, so that `plan` can prove it and offer the nearest
plan, and says why first ("This cannot be flown as asked: ...").

options:
)";

const cli::option_table options = {
    {"--scenario", "S",
     "a scenario name (reach_avoid, treasure_hunt, warehouse, depot,\n"
     "office_building, four_rooms: files shipped in share/vernacopter/scenarios;\n"
     "VERNACOPTER_SCENARIO_PATH adds directories) or a scenario JSON file"},
    {"--json", "",
     "print one JSON object instead:\n"
     "  {\"refused\": false, \"spec\": \"...\", \"explanation\": [...], \"reason\": \"\",\n"
     "   \"question\": false, \"unread\": [], \"infeasible\": null, \"text\": \"...\"}\n"
     "  {\"refused\": true, \"spec\": null, \"reason\": \"...\", \"explanation\": [],\n"
     "   \"question\": true, \"unread\": [{\"begin\": B, \"end\": E, \"words\": \"...\"}],\n"
     "   \"infeasible\": null, \"text\": \"...\"}\n"
     "(unread spans are byte offsets into COMMAND; infeasible: why a spec cannot be\n"
     "flown, or null)"},
    {"--help", "", "this text"},
};

constexpr const char* help_tail = R"(
exit status: 0 translated; 1 refused; 2 bad usage, an empty command, or an unknown or
malformed scenario.
)";

std::string help_text() {
  std::string lines = tr::lexicon::phrasings(76), out = "  ";
  for (char c : lines) out += c == '\n' ? std::string("\n  ") : std::string(1, c);
  return help_head + out + "\n" + cli::help_text(help_middle, options, help_tail, 17);
}

int run(std::span<const std::string> argv) {
  cli::args a(argv, options);
  if (a.flag("--help")) {
    std::cout << help_text();
    return cli::exit_ok;
  }
  auto usage = [](const std::string& why) { return cli::usage_error("translate", why); };
  const auto scenario_arg = a.value("--scenario");
  if (!scenario_arg) return usage("--scenario is required");
  const auto& pos = a.positional();
  std::string command;
  if (pos.size() == 1 && pos[0] == "-") {
    // Read no further than the translator's limit: /dev/zero would grow forever.
    try {
      auto text = io::read_bounded(std::cin, tr::max_command_bytes);
      if (!text)
        return cli::report_error("translate", "standard input is larger than the limit of " +
                                                  io::size_text(tr::max_command_bytes) +
                                                  " (the longest command translated)");
      command = std::move(*text);
    } catch (const io::read_error& e) {
      return cli::report_error("translate", std::string("cannot read standard input: ") + e.what());
    }
  } else {
    for (const auto& p : pos) command += (command.empty() ? "" : " ") + p;
  }
  if (command.find_first_not_of(" \t\r\n") == std::string::npos)
    return usage("the command is empty: give the words to translate");

  const auto loaded = cli::load_scenario_arg("translate", *scenario_arg);
  if (!loaded) return cli::exit_usage;

  const tr::translation t = tr::translate(command, *loaded);
  if (a.flag("--json")) {
    nlohmann::json out;
    out["refused"] = t.refused;
    out["spec"] = t.refused ? nlohmann::json(nullptr) : nlohmann::json(t.spec_text);
    out["reason"] = t.reason;
    out["explanation"] = t.explanation;
    out["question"] = t.question;
    nlohmann::json spans = nlohmann::json::array();
    for (const auto& u : t.unread)
      spans.push_back({{"begin", u.begin},
                       {"end", u.end},
                       {"words", command.substr(u.begin, u.end - u.begin)}});
    out["unread"] = spans;
    out["infeasible"] = t.infeasible ? nlohmann::json(*t.infeasible) : nlohmann::json(nullptr);
    out["text"] = t.text;
    std::cout << cli::dump(out) << '\n';
  } else {
    std::cout << t.text << '\n';
    if (t.refused && !t.unread.empty()) {
      // The command with the unread words underlined (one line, tabs and newlines as blanks).
      std::string line = command, marks(command.size(), ' ');
      for (char& c : line)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
      for (const auto& u : t.unread)
        for (std::size_t i = u.begin; i < u.end && i < marks.size(); ++i) marks[i] = '^';
      while (!marks.empty() && marks.back() == ' ') marks.pop_back();
      std::cout << "\n  " << line << "\n  " << marks << '\n';
    }
  }
  return t.refused ? cli::exit_negative : cli::exit_ok;
}

const bool registered = cli::register_command(
    "translate", {"translate a command in structured English to STL, offline", run});

}  // namespace translate_command
