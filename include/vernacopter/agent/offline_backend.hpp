#pragma once
/// \file
/// `offline_backend`: the offline translator (translate/translate.hpp) behind the chat
/// interface, so that the loops run with no model at all.
///
///     agent::offline_backend b(scenario);
///     auto record = agent::run(config, b, scenario, "reach the goal, avoid all obstacles");
///
/// It plays the planning assistant only: it translates the person's latest words (the last
/// message of origin `person`; the loop's own nudges and advice are not commands) and
/// answers with the translator's reply: its sentences and its formula between < and >, every
/// time in seconds with the `s` suffix (so the loop's time unit does not matter). A command it
/// cannot translate is a refusal (`chat_reply::refused`): it would refuse again, so the loop does
/// not nudge. It has no model (`has_model()` is false): no syntax-checker rounds beyond the
/// deterministic repairs, no semantic check.

#include <string>

#include "../mission/scenario.hpp"
#include "../stl/print_scene.hpp"
#include "../translate/translate.hpp"
#include "backend.hpp"
#include "extract.hpp"

namespace vernacopter::agent {

class offline_backend : public backend {
 public:
  explicit offline_backend(mission::scenario s) : s_(std::move(s)), scene_(s_.scene()) {}

  std::string name() const override { return std::string(to_string(backend_kind::offline)); }
  bool has_model() const override { return false; }
  bool deterministic() const override { return true; }

  chat_reply chat(purpose p, const conversation& messages, const chat_options&) override {
    if (p != purpose::planner)
      throw backend_error("the offline translator can only play the planning assistant, not the " +
                          std::string(to_string(p)));
    const message* command = nullptr;
    for (auto it = messages.rbegin(); it != messages.rend() && !command; ++it)
      if (it->role == role::user && it->origin == origin::person) command = &*it;
    if (!command) throw backend_error("the offline translator got no command to translate");
    const translate::translation t = translate::translate(command->content, s_);
    chat_reply r;
    if (t.refused || !t.spec) {
      r.refused = true;
      r.text = t.text.empty() ? t.reason : t.text;
      if (!t.reason.empty() && r.text.find(t.reason) == std::string::npos)
        r.text += (r.text.empty() ? "" : "\n") + t.reason;
      // Strip any bracketed spec a refusal might carry, so that the loop sees none.
      for (char& c : r.text)
        if (c == '<' || c == '>') c = '"';
      return r;
    }
    // The translator's own reply: its sentences, then the spec in <...> with every time in
    // seconds (the `s` suffix reads the same whatever the loop's time unit). Should that
    // ever not hold a spec, the formula is printed instead (times in steps).
    r.text = t.text;
    try {
      (void)extract_spec(t.text);
    } catch (const extract_error&) {
      r.text += (r.text.empty() ? "<" : "\n<") + stl::to_string(*t.spec, scene_) + ">";
    }
    return r;
  }

 private:
  mission::scenario s_;
  stl::scene scene_;
};

}  // namespace vernacopter::agent
