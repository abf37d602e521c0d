#pragma once
/// \file
/// `replay_person`: the person of a recorded conversation, for conversation mode over a
/// replay. It says the recorded user messages in order; it accepts a planned path when the
/// recording has no more words from the person after that turn (the original conversation
/// ended there) and otherwise goes on talking, which counts as not accepting it.
///
///     agent::replay_backend b(transcript);
///     agent::replay_person p(b);
///     auto record = agent::converse(config, b, scenario, p);

#include "replay.hpp"
#include "run_record.hpp"

namespace vernacopter::agent {

class replay_person : public person {
 public:
  explicit replay_person(replay_backend& b) : b_(b) {}
  std::optional<std::string> say() override { return b_.next_person_turn(); }
  bool accept(const segment_record&) override { return !b_.person_turns_left(); }

 private:
  replay_backend& b_;
};

}  // namespace vernacopter::agent
