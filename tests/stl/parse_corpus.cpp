// Real model replies through the extractor and the parser: the recorded VernaCopter
// transcripts (share/vernacopter/corpus) and the fixtures in tests/data/replies (always),
// which hold a few of those replies and malformed variants of them.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>
#include <vernacopter/agent/extract.hpp>
#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/stl/print_scene.hpp>

namespace stl_parse_corpus_test {

namespace fs = std::filesystem;
namespace stl = vernacopter::stl;
namespace agent = vernacopter::agent;
namespace mission = vernacopter::mission;

namespace {

struct scenario_context {
  stl::scene scene;
  stl::parse_options options;
};

/// The shipped scenario `name`, with the options the planner uses: times in steps, the
/// scenario's horizon N and dt.
const scenario_context& context(const std::string& name) {
  static std::map<std::string, scenario_context> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const mission::scenario s =
      mission::load_scenario(fs::path(VERNACOPTER_SHARE_DIR) / "scenarios" / (name + ".json"));
  scenario_context c{s.scene(), s.parse_options()};
  return cache.emplace(name, std::move(c)).first->second;
}

struct outcome {
  enum kind { ok, no_spec, error } what = ok;
  std::string text;  // the normalized formula, or the error message
  std::string spec;
  int line = 0, column = 0;
};

/// The scene the model was shown: the objects dictionary of the transcript's system prompt,
/// `{'goal': (4.0, 5.0, 4.0, 5.0, 4.0, 5.0), ...}` (some early treasure_hunt runs called the
/// bounds `region_bounds`, which the shipped scenario keeps as an alias). Empty if there is none.
stl::scene prompt_scene(const nlohmann::json& record) {
  stl::scene s;
  for (const auto& m : record.at("messages")) {
    if (m.at("role") != "system") continue;
    const std::string text = m.at("content");
    const auto at = text.find("Objects dictionary");
    if (at == std::string::npos) continue;
    const auto open = text.find("{'", at), close = text.find('}', open);
    if (open == std::string::npos || close == std::string::npos) continue;
    // Entries 'name': (n, n, n, n, n, n), read by hand (std::regex trips g++ 12 warnings).
    std::istringstream dict(text.substr(open + 1, close - open - 1));
    for (;;) {
      std::string name;
      char c = 0;
      if (!(dict >> c) || c != '\'' || !std::getline(dict, name, '\'')) break;
      double v[6] = {};
      bool ok = static_cast<bool>(dict >> c) && c == ':' && (dict >> c) && c == '(';
      for (int i = 0; i < 6 && ok; ++i)
        ok = (dict >> v[i]) && (dict >> c) && c == (i < 5 ? ',' : ')');
      BOOST_TEST_REQUIRE(ok, "cannot read the box of " << name);
      s.add(name, stl::box{v[0], v[1], v[2], v[3], v[4], v[5]});
      if (!(dict >> c) || c != ',') break;
    }
    break;
  }
  return s;
}

outcome run(const std::string& reply, const std::string& scenario,
            const stl::scene* scene = nullptr) {
  outcome o;
  agent::extracted_spec x;
  try {
    x = agent::extract_spec(reply);
  } catch (const agent::extract_error& e) {
    o.what = outcome::no_spec;
    o.text = e.what();
    return o;
  }
  o.spec = x.spec;
  const auto& c = context(scenario);
  try {
    const stl::scene& sc = scene && !scene->empty() ? *scene : c.scene;
    o.text = stl::to_string(stl::parse(x.spec, sc, c.options), sc);
  } catch (const stl::parse_error& e) {
    o.what = outcome::error;
    o.text = e.what();
    o.line = e.line();
    o.column = e.column();
    // The position is exact: the offending token starts there.
    if (e.found() == "end of input")
      BOOST_TEST(e.offset() == x.spec.size(), e.what());
    else
      BOOST_TEST(x.spec.compare(e.offset(), e.found().size(), e.found()) == 0,
                 "error position does not point at '" << e.found() << "': " << e.what());
  }
  return o;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  BOOST_TEST_REQUIRE(static_cast<bool>(in), "cannot read " << p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (;;) {
    const std::size_t e = line.find('\t', b);
    out.push_back(line.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return out;
    b = e + 1;
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(parse_corpus)

// tests/data/replies/expected.tsv: one fixture per line, tab-separated:
//   file  scenario  ok       normalized formula
//   file  scenario  error    line  column  part of the message
//   file  scenario  no_spec
BOOST_AUTO_TEST_CASE(fixtures) {
  const fs::path dir = fs::path(VERNACOPTER_TEST_DATA_DIR) / "replies";
  std::istringstream manifest(read_file(dir / "expected.tsv"));
  std::string line;
  int count = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto f = split_tabs(line);
    BOOST_TEST_REQUIRE(f.size() >= 3u, "bad manifest line: " << line);
    ++count;
    BOOST_TEST_CONTEXT(f[0]) {
      const outcome o = run(read_file(dir / f[0]), f[1]);
      if (f[2] == "ok") {
        BOOST_REQUIRE(f.size() == 4u);
        BOOST_TEST(o.what == outcome::ok, o.text);
        BOOST_TEST(o.text == f[3]);
      } else if (f[2] == "error") {
        BOOST_REQUIRE(f.size() == 6u);
        BOOST_TEST(o.what == outcome::error, o.text);
        BOOST_TEST(o.line == std::stoi(f[3]), o.text);
        BOOST_TEST(o.column == std::stoi(f[4]), o.text);
        BOOST_TEST(o.text.find(f[5]) != std::string::npos, o.text);
      } else {
        BOOST_TEST(f[2] == "no_spec");
        BOOST_TEST(o.what == outcome::no_spec, o.text);
      }
    }
  }
  BOOST_TEST(count >= 20);
}

BOOST_AUTO_TEST_CASE(recorded_transcripts) {
  const fs::path file =
      fs::path(VERNACOPTER_SHARE_DIR) / "vernacopter" / "corpus" / "vernacopter-transcripts.jsonl";
  BOOST_TEST_REQUIRE(fs::is_regular_file(file), file.string()
                                                    << ": the recorded corpus is missing");
  std::istringstream in(read_file(file));
  std::string line;
  int replies = 0, parsed = 0, no_spec = 0, errors = 0;
  std::map<std::string, int> error_kinds;
  std::ostringstream failures;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto record = nlohmann::json::parse(line);
    const std::string scenario = record.at("scenario");
    const stl::scene shown = prompt_scene(record);
    if (!shown.empty()) {
      // Same boxes as the shipped scenario, by position (only names may differ).
      const auto& shipped = context(scenario).scene.objects();
      BOOST_TEST_REQUIRE(shown.size() == shipped.size());
      for (std::size_t i = 0; i < shipped.size(); ++i)
        BOOST_TEST((shown.objects()[i].bounds == shipped[i].bounds), shipped[i].name);
    }
    int index = 0;
    for (const auto& m : record.at("messages")) {
      ++index;
      if (m.at("role") != "assistant") continue;
      ++replies;
      const outcome o = run(m.at("content").get<std::string>(), scenario, &shown);
      const std::string where = scenario + " " + std::string(record.at("mode")) + " run " +
                                record.at("run").dump() + " message " + std::to_string(index);
      if (o.what == outcome::ok) {
        ++parsed;
        continue;
      }
      failures << "  " << where << ": " << o.text << '\n';
      if (o.what == outcome::no_spec) {
        ++no_spec;
        continue;
      }
      ++errors;
      // What each failure is about; all must be genuine defects of the reply.
      const char* kind = o.text.find("unknown object") != std::string::npos     ? "unknown object"
                         : o.text.find("unknown function") != std::string::npos ? "unknown function"
                         : o.text.find("no temporal operator") != std::string::npos
                             ? "no temporal operator"
                             : "other";
      ++error_kinds[kind];
    }
  }
  std::cout << "parse_corpus: " << replies << " assistant replies: " << parsed << " parse, "
            << no_spec << " hold no specification (questions, prose), " << errors
            << " are rejected:";
  for (const auto& [k, n] : error_kinds) std::cout << ' ' << k << " " << n << ';';
  std::cout << "\n" << failures.str();
  // The corpus as recorded (67 transcripts): see the report in tests/data/replies/README.md.
  BOOST_TEST(replies == 90);
  BOOST_TEST(parsed == 63);
  BOOST_TEST(no_spec == 20);
  BOOST_TEST(errors == 7);
  BOOST_TEST(error_kinds["no temporal operator"] == 5);
  BOOST_TEST(error_kinds["unknown function"] == 2);
  BOOST_TEST(error_kinds["other"] == 0);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_parse_corpus_test
