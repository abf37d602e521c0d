// Entry point of the `vernacopter` program: dispatches to the registered subcommands.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "report_error.hpp"

namespace main_command {

void print_usage(std::ostream& os) {
  os << "usage: vernacopter <command> [options]\n\ncommands:\n";
  for (const auto& [name, cmd] : vernacopter::cli::commands())
    os << "  " << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ') << cmd.summary
       << '\n';
  os << "\n`vernacopter <command> --help` describes a command.\n";
}

}  // namespace main_command

int main(int argc, char** argv) {
  using namespace vernacopter::cli;
  if (argc < 2) {
    main_command::print_usage(std::cerr);
    return exit_usage;
  }
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    main_command::print_usage(std::cout);
    return exit_ok;
  }
  auto it = commands().find(name);
  if (it == commands().end()) {
    std::cerr << "vernacopter: unknown command '" << name << "'\n\n";
    main_command::print_usage(std::cerr);
    return exit_usage;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  json_errors() = has_json_flag(args);  // usage errors as JSON too (report_error.hpp)
  try {
    return it->second.run(args);
  } catch (const std::exception& e) {
    return report_error(name, e.what());
  }
}
