// libFuzzer target for the reply extractor and the specification parser (built with clang only:
// -fsanitize=fuzzer,address,undefined; see tests/fuzz/tests.cmake).
//
// The first input byte picks the options (reply or bare spec, steps or seconds, horizon,
// require_temporal); the rest is the text. Beyond "no crash, no hang, no leak, no undefined
// behaviour", it checks properties and traps when one fails:
// - the extractor's spec is the reply's text at the offset it reports;
// - the parser throws only parse_error, with a position inside the text;
// - whatever parses prints, with and without scene names, to text that parses back to the
//   same formula.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vernacopter/agent/extract.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>

namespace stl = vernacopter::stl;

namespace fuzz_parse {

// The objects of both paper scenes (share/scenarios), so that corpus replies resolve.
const stl::scene& fuzz_scene() {
  static const stl::scene s{
      {"goal", {4.0, 5.0, 4.0, 5.0, 4.0, 5.0}},
      {"obstacle1", {-3.0, -1.0, -0.5, 1.5, 0.5, 2.5}},
      {"obstacle2", {-4.5, -3.0, 0.0, 2.25, 0.5, 2.0}},
      {"obstacle3", {-2.0, -1.0, 4.0, 5.0, 3.5, 4.5}},
      {"obstacle4", {3.0, 4.0, -3.5, -2.5, 1.0, 2.0}},
      {"obstacle5", {4.0, 5.0, 0.0, 1.0, 2.0, 3.5}},
      {"obstacle6", {2.0, 3.5, 1.5, 2.5, 3.75, 5.0}},
      {"obstacle7", {-2.0, -1.0, -2.0, -1.0, 1.0, 2.0}},
      {"door_key", {3.75, 4.75, 3.75, 4.75, 1.0, 2.0}},
      {"chest", {-4.25, -3.0, -4.5, -3.75, 0.0, 0.75}},
      {"door", {0.0, 0.5, -2.5, -1.0, 0.0, 2.5}},
      {"room_bounds", {-5.0, 5.0, -5.0, 5.0, 0.0, 3.0}},
      {"NE_inside_wall", {2.0, 5.0, 3.0, 3.5, 0.0, 3.0}},
      {"west_inside_wall", {-2.25, -1.75, -5.0, 3.5, 0.0, 3.0}},
  };
  return s;
}

void check(bool ok) {
  if (!ok) __builtin_trap();
}

void check_parse_error(const stl::parse_error& e, std::string_view text) {
  check(e.line() >= 1 && e.column() >= 1);
  check(e.offset() <= text.size());
  check(!std::string_view(e.what()).empty());
}

/// Printed text must parse back to `f` (times are steps then; nothing else is limited).
void check_round_trip(const stl::formula& f) {
  stl::parse_options o;
  o.require_temporal = false;
  o.max_length = std::size_t(1) << 30;
  o.max_nodes = std::size_t(1) << 30;
  o.max_depth = 1024;  // printing adds brackets; the tree depth is already bounded
  for (const std::string& text : {stl::to_string(f), stl::to_string(f, fuzz_scene())}) {
    try {
      check(stl::parse(text, fuzz_scene(), o) == f);
    } catch (const stl::parse_error&) {
      check(false);
    }
  }
}

int one_input(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t flags = data[0];
  std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);

  if (flags & 1) {  // a chat reply
    try {
      const auto x = vernacopter::agent::extract_spec(text);
      check(x.offset <= text.size() && text.substr(x.offset, x.spec.size()) == x.spec);
      text = text.substr(x.offset, x.spec.size());
    } catch (const vernacopter::agent::extract_error&) {
      return 0;
    }
  }

  stl::parse_options o;
  o.seconds = (flags & 2) != 0;
  o.require_temporal = (flags & 4) != 0;
  o.dt = (flags & 8) ? 0.7 : 0.0;
  o.horizon = (flags & 16) ? 100 : -1;
  if (flags & 32) o.max_depth = 8;
  try {
    const stl::formula f = stl::parse(text, fuzz_scene(), o);
    check_round_trip(f);
  } catch (const stl::parse_error& e) {
    check_parse_error(e, text);
  }
  return 0;
}

}  // namespace fuzz_parse
