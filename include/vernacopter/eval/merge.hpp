#pragma once
/// \file
/// The shards of one sharded evaluation (campaign.hpp) merged into one record file, as
/// `vernacopter eval merge DIR... --out DIR` does: every directory must hold a shard of the same
/// plan (DIR/shard.json: the same plan hash and shard count), and every record of a shard must
/// be one of that shard's trials, with its group's configuration and seed; otherwise
/// campaign_error names the file, the line and what differs. A trial recorded twice (in two
/// directories, or twice in one file) is counted once, the first in shard order, and reported;
/// the trials no directory holds are reported as missing.
///
///     auto m = eval::merge_shards({"s1", "s2", "s3", "s4"}, "all/trials.jsonl");
///     if (m.missing) ...   // m.first_missing names the first few
///
/// The merged file holds the shards' record lines unchanged, shard by shard (by K, then in the
/// order given), each in its own file's order.

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../agent/replay.hpp"
#include "../io/bounded_read.hpp"
#include "../io/json.hpp"
#include "../io/redact.hpp"
#include "campaign.hpp"
#include "trial.hpp"
#include "trial_file.hpp"

namespace vernacopter::eval {

struct merge_summary {
  long shard_count = 0;                  ///< N of the shards
  std::vector<long> shards_given;        ///< the K of every directory, in the order given
  std::vector<long> missing_shards;      ///< K of 1..N that no directory holds
  std::size_t planned = 0;               ///< the plan's trials
  std::size_t merged = 0;                ///< records written
  std::size_t duplicates = 0;            ///< records not counted: their trial was recorded before
  std::string first_duplicate;           ///< "s2/trials.jsonl:3 (reach_avoid/vernacopter trial 2)"
  std::size_t missing = 0;               ///< planned trials no directory recorded
  std::vector<trial_key> first_missing;  ///< the first (at most 5) of them, in plan order
  std::string backend;                   ///< the plan's backend (its first group's)
};

inline merge_summary merge_shards(const std::vector<std::filesystem::path>& dirs,
                                  const std::filesystem::path& out_file) {
  namespace fs = std::filesystem;
  if (dirs.empty()) throw campaign_error("no shard directory to merge");
  merge_summary m;
  std::vector<shard_file> parts;
  for (const auto& d : dirs) {
    auto f = read_shard_file(d);
    if (!f)
      throw campaign_error(d.string() +
                           " is not a shard directory: it has no shard.json (written by "
                           "`vernacopter eval --shard K/N`)");
    if (!parts.empty()) {
      if (f->part.count != parts.front().part.count)
        throw campaign_error(d.string() + " holds shard " + to_string(f->part) + ", " +
                             dirs.front().string() + " shard " + to_string(parts.front().part) +
                             ": merge shards of one count N");
      if (f->plan_hash != parts.front().plan_hash)
        throw campaign_error(d.string() + " holds a shard of another evaluation than " +
                             dirs.front().string() + ": " +
                             plan_difference(parts.front().plan, f->plan));
    }
    m.shards_given.push_back(f->part.index);
    parts.push_back(std::move(*f));
  }
  m.shard_count = parts.front().part.count;
  {
    std::vector<bool> seen(static_cast<std::size_t>(m.shard_count) + 1, false);
    for (long k : m.shards_given) seen[static_cast<std::size_t>(k)] = true;
    for (long k = 1; k <= m.shard_count; ++k)
      if (!seen[static_cast<std::size_t>(k)]) m.missing_shards.push_back(k);
  }

  // The plan's trials, from the shard file: plan order, each with its group.
  const nlohmann::json& plan = parts.front().plan;
  struct planned_key {
    std::size_t index, group;
  };
  std::map<trial_key, planned_key> index;
  std::vector<trial_key> keys;
  for (std::size_t g = 0; g < plan["groups"].size(); ++g) {
    const nlohmann::json& gr = plan["groups"][g];
    for (int k = gr.at("first").get<int>(); k <= gr.at("last").get<int>(); ++k) {
      trial_key key{gr.at("scenario").get<std::string>(), gr.at("approach").get<std::string>(), k};
      index.emplace(key, planned_key{keys.size(), g});
      keys.push_back(std::move(key));
    }
  }
  m.planned = keys.size();
  if (!plan["groups"].empty())
    m.backend = plan["groups"][0].value("config", nlohmann::json::object()).value("backend", "");

  // Which line of which file records each trial.
  std::vector<std::size_t> order(dirs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return parts[a].part.index < parts[b].part.index;
  });
  std::vector<bool> taken(keys.size(), false);
  std::vector<std::vector<bool>> keep(dirs.size());  // by line number
  for (std::size_t d : order) {
    const fs::path file = dirs[d] / "trials.jsonl";
    const trials_file f = read_records(file);
    for (const auto& dup : f.duplicates) {
      if (m.duplicates++ == 0)
        m.first_duplicate =
            file.string() + ":" + std::to_string(dup.line) + " (" + to_string(dup.key) + ")";
    }
    for (const recorded_trial& r : f.records) {
      const std::string where = file.string() + ":" + std::to_string(r.line);
      auto it = index.find(r.t.key);
      if (it == index.end())
        throw campaign_error(where + " holds " + to_string(r.t.key) +
                             ", which is not a trial of the evaluation");
      if (!in_shard(it->second.index, parts[d].part))
        throw campaign_error(where + " holds " + to_string(r.t.key) +
                             ", which is not a trial of "
                             "shard " +
                             to_string(parts[d].part));
      const nlohmann::json& gr = plan["groups"][it->second.group];
      const nlohmann::json config = gr.value("config", nlohmann::json());
      std::string differs = config_difference(r.config, config);
      const nlohmann::json seed = config.value("seed", nlohmann::json()).is_number_integer()
                                      ? nlohmann::json(config["seed"].get<long>() + r.t.key.number)
                                      : nlohmann::json();
      if (r.seed != seed)
        differs += (differs.empty() ? "" : ", ") + std::string("the trial's seed (recorded ") +
                   io::dump(r.seed) + ", planned " + io::dump(seed) + ")";
      if (!differs.empty())
        throw campaign_error(where + " holds " + to_string(r.t.key) +
                             " run with another configuration than its shard's: " + differs);
      if (taken[it->second.index]) {
        if (m.duplicates++ == 0) m.first_duplicate = where + " (" + to_string(r.t.key) + ")";
        continue;
      }
      taken[it->second.index] = true;
      if (keep[d].size() <= r.line) keep[d].resize(r.line + 1, false);
      keep[d][r.line] = true;
    }
  }
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (!taken[i] && m.missing++ < 5) m.first_missing.push_back(keys[i]);

  // The kept lines, unchanged.
  io::output_file out(out_file, std::ios::binary);
  if (!out) throw campaign_error("cannot write " + out_file.string());
  const std::size_t limit = agent::transcript_limits{}.line_bytes;
  for (std::size_t d : order) {
    const fs::path file = dirs[d] / "trials.jsonl";
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(file, ec))) continue;
    std::ifstream in = io::open_regular_file(file, "trial record file");
    std::string line;
    for (std::size_t n = 1;; ++n) {
      const io::line_end e = io::read_line(in, line, limit);
      if (e == io::line_end::none || e == io::line_end::too_long) break;
      if (n < keep[d].size() && keep[d][n]) {
        out << line << '\n';
        ++m.merged;
      }
      if (e == io::line_end::end) break;
    }
  }
  if (!out.close()) throw campaign_error("cannot write " + out_file.string());
  return m;
}

}  // namespace vernacopter::eval
