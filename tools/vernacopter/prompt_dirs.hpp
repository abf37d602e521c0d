#pragma once
// Where `vernacopter plan` finds its prompt files: --prompts DIR, else $VERNACOPTER_PROMPTS_DIR,
// else the installed tree relative to this executable (<prefix>/share/vernacopter/prompts),
// the configured install prefix, then the source tree. The first directory that holds the
// one-shot planner prompt wins.

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <vernacopter/agent/prompts.hpp>

#include "scenario_dirs.hpp"

namespace vernacopter::cli {

inline std::filesystem::path prompt_dir(const std::optional<std::string>& given) {
  namespace fs = std::filesystem;
  if (given) return *given;  // as given: load_prompts says what is missing
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("VERNACOPTER_PROMPTS_DIR"); env && *env) dirs.emplace_back(env);
  for (auto& d : data_dirs("prompts", fs::path("vernacopter") / "prompts"))
    dirs.push_back(std::move(d));
  std::error_code ec;
  for (const auto& d : dirs)
    if (fs::is_regular_file(d / agent::prompt_files[0], ec)) return d;
  // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on `" " + std::string`.
  std::string msg = "no prompt files found (tried";
  for (const auto& d : dirs) msg.append(" ").append(d.string());
  msg.append("); give --prompts DIR");
  throw agent::prompt_error(msg);
}

}  // namespace vernacopter::cli
