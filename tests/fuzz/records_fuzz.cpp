// libFuzzer target for the eval record reader (eval/trial_file.hpp) and the tables made from
// what it reads (built with clang only: -fsanitize=fuzzer,address,undefined; see
// tests/fuzz/tests.cmake). Seeds: tests/data/records.
//
// The input is a trials.jsonl file. Beyond "no crash, no hang, no leak, no undefined
// behaviour", it traps when a property fails:
// - the reader throws only trial_error, naming the file;
// - every trial is counted once: the records' keys are unique, and each duplicate points back
//   to an earlier line that recorded its trial;
// - `whole_bytes` ends at a newline, and the file's end is judged by it: a whole file ends at
//   whole_bytes, an unterminated or cut-short one has no newline after it;
// - the tables count the records, and print and dump as Markdown and JSON.
#include <cstddef>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>
#include <vernacopter/eval/report.hpp>
#include <vernacopter/eval/trial_file.hpp>

namespace ev = vernacopter::eval;

namespace fuzz_records {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

int one_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  ev::trials_file f;
  try {
    f = ev::read_trials_file(in, "fuzz.jsonl", 4096);
  } catch (const ev::trial_error& e) {
    check(std::string_view(e.what()).rfind("fuzz.jsonl", 0) == 0);
    return 0;
  }
  std::map<ev::trial_key, std::size_t> line_of;
  for (const auto& r : f.records) check(line_of.emplace(r.t.key, r.line).second);
  for (const auto& d : f.duplicates) {
    auto it = line_of.find(d.key);
    check(it != line_of.end() && it->second == d.first_line && d.first_line < d.line);
  }
  check(f.whole_bytes <= text.size());
  check(f.whole_bytes == 0 || text[f.whole_bytes - 1] == '\n');
  if (f.last == ev::trials_file::tail::whole)
    check(f.whole_bytes == text.size());
  else
    check(text.find('\n', f.whole_bytes) == std::string::npos && f.whole_bytes < text.size());
  std::vector<ev::trial> trials;
  for (const auto& r : f.records) trials.push_back(r.t);
  const auto tables = ev::aggregate(trials);
  std::size_t counted = 0;
  for (const auto& tb : tables)
    for (const auto& row : tb.rows) counted += static_cast<std::size_t>(row.trials);
  check(counted == trials.size());
  (void)ev::markdown(tables);
  (void)ev::to_json(tables).dump();
  return 0;
}

}  // namespace fuzz_records
