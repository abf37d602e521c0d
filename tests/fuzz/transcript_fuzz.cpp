// libFuzzer target for the transcript reader and the replay backend (built with clang only:
// -fsanitize=fuzzer,address,undefined; see tests/fuzz/tests.cmake). Seeds:
// tests/data/transcripts.
//
// The input is a JSON-lines file, read with small bounds (agent::transcript_limits). Beyond
// "no crash, no hang, no leak, no undefined behaviour", it traps when a property fails:
// - the reader throws only transcript_error, naming the file;
// - it reads no more transcripts than the bound, and no more than the input has lines;
// - every transcript read replays, throwing nothing but transcript_exhausted: the planning
//   assistant's replies run out within as many as were recorded, the checkers' are served
//   (an implied acceptance has no end: the loop's rounds bound it), the person's turns run out.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vernacopter/agent/replay.hpp>

namespace agent = vernacopter::agent;

namespace fuzz_transcript {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

void replay(const agent::transcript& t) {
  agent::replay_backend b(t);
  const std::size_t most = t.messages.size() + t.calls.size() + 1;
  for (agent::purpose p : {agent::purpose::planner, agent::purpose::syntax_checker,
                           agent::purpose::semantic_checker}) {
    std::size_t served = 0;
    try {
      for (; served <= most; ++served) (void)b.chat(p, {}, {});
      check(p != agent::purpose::planner);
    } catch (const agent::transcript_exhausted&) {
    }
  }
  std::size_t turns = 0;
  while (b.next_person_turn()) check(++turns <= t.messages.size());
  check(!b.person_turns_left());
}

int one_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  agent::transcript_limits limits;
  limits.line_bytes = 2048;
  limits.file_bytes = 3000;  // below -max_len, so that the file bound is reached too
  limits.transcripts = 8;
  std::istringstream in(text);
  std::size_t seen = 0;
  try {
    const std::size_t n = agent::for_each_transcript(
        in, "fuzz.jsonl",
        [&](const agent::transcript& t, std::size_t k) {
          check(k == seen++);
          replay(t);
          return true;
        },
        limits);
    check(n == seen && n <= limits.transcripts);
    check(n <= static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  } catch (const agent::transcript_error& e) {
    check(std::string_view(e.what()).rfind("fuzz.jsonl", 0) == 0);
  }
  return 0;
}

}  // namespace fuzz_transcript
