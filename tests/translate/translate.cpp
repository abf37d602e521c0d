// The second-generation translator (include/vernacopter/translate/) over every test set in
// tests/data/translate/*.tsv and every scene in share/scenarios: right / refused / wrong per
// file (wrong: a translation whose behaviour differs from the intended spec on random paths,
// or a translation where a refusal was intended). It fails on any wrong, and on a right-rate
// below the floor measured for the file. Also: the spec text parses back as the formula, every
// refusal names its words by span, and translating the translation's own explanation gives
// the same spec.
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <string_view>
#include <vector>
#include <vernacopter/agent/extract.hpp>
#include <vernacopter/translate/translate.hpp>

#include "set.hpp"

namespace translate_translate_test {

namespace tr = vernacopter::translate;
namespace agent = vernacopter::agent;
namespace mission = vernacopter::mission;
namespace stl = vernacopter::stl;
namespace ts = translate_set;
namespace fs = std::filesystem;

namespace {

using ts::scenes;

std::vector<fs::path> set_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(VERNACOPTER_TEST_DATA_DIR) / "translate"))
    if (e.path().extension() == ".tsv") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// The right-rate each file must keep (measured, rounded down): it cannot regress. A file
/// not listed must still have no wrong translation. The held-back sets (heldback*.tsv: the
/// grammar is never tuned on them) are measured in aggregate only, and their rows are never
/// printed, so that nobody tunes on them from a test log; none may hold a wrong translation.
/// dev3.tsv to dev9.tsv were the held-back heldback.tsv to heldback5.tsv, heldback7.tsv and
/// heldback6.tsv (117/23/2, 104/44/4, 104/52/7, 152/22/1, 121/62/2, 62/105/3 and 88/80/10 at
/// retirement), retired into development when their failures were seen or had to be read.
/// commands.tsv and dev4.tsv lost a row each to a question ("avoid X while you go to Y": the
/// whole flight there, only on the way in dev5.tsv), which is why they stand below 1 and 0.97.
const std::map<std::string, double> floors = {
    {"commands.tsv", 0.98},
    {"dev.tsv", 0.96},
    {"dev2.tsv", 0.96},
    {"dev3.tsv", 0.97},
    {"dev4.tsv", 0.96},
    {"dev5.tsv", 0.90},
    {"dev6.tsv", 0.93},
    {"families.tsv", 0.99},
    {"dev7.tsv", 0.92},
    {"families_words.tsv", 1.0},
    {"dev8.tsv", 0.55},
    {"dev9.tsv", 0.49},
    {"rules_order.tsv", 1.0},
    // measured once each, 2026-12-25, after that day's rounds (see wrong_known)
    {"heldback8.tsv", 0.72},
    {"heldback9.tsv", 0.50}};

/// Wrong translations a set is known to hold (issue 26's target is 0 everywhere): a set being
/// worked on prints its rows but does not fail them one by one; a held-back set is never looked
/// at row by row. A further wrong fails. dev7.tsv's 2 were taken to 0 by the round that read
/// it, dev8.tsv's 3 by the structure round h33g. heldback6.tsv to heldback8.tsv (heldback7.tsv is
/// dev8.tsv since), blind sets by three writers, were measured once in aggregate on 2026-12-25
/// after the rounds h32g and h32t: 90 / 80 / 8 of 178, 62 / 105 / 3 of 170 and 125 / 41 / 6 of 172
/// (right / refused / wrong; a REFUSE row translated counts as a wrong). After the rounds h33g
/// and h33t on dev8.tsv, with the stronger judge below, heldback6.tsv, heldback8.tsv and the new
/// heldback9.tsv measured 88 / 80 / 10 of 178, 124 / 39 / 9 of 172 and 88 / 79 / 7 of 174.
/// The judge was strengthened on 2026-12-25 (paths through the objects the two specs name, not
/// only the scene's random paths: tests/translate/set.hpp's `disagreements`). It found 26 wrong
/// translations in the tuned sets that the random paths had passed (orders reversed or dropped, a
/// list read as other rooms, stays rounded short); they are counted here, printed, and must go.
/// heldback6.tsv was retired as dev9.tsv on the evening of 2026-12-25 (measured twice, 49 % both
/// times) so that the rounds could read the terse operators' failures; its 10 wrongs are printed
/// now. The order round h34o took dev2.tsv's 4 to 0, dev3.tsv's 2 to 1, dev5.tsv's 6 to 5,
/// dev6.tsv's 6 to 1, dev7.tsv's 1 and families.tsv's 1 to 0 (steps "A and B, then C", a
/// group's "in this order:" list, a verb of passing after a comma, "before that" chained,
/// "then" before a stay, a door named as a step only not entered; lists with commas alone and
/// an unordered pass asked). The round h34f ordered a finish said after an order word ("X,
/// then land on Y": one until per step, the last included) and took dev4.tsv's 1 to 0, dev5.tsv's
/// 5 to 1 and dev8.tsv's 4 to 2 measured (nine intents written unordered against the convention
/// corrected). dev8.tsv stays at 3: its row "Be at the reception in the first 15 seconds, ..."
/// (an order read in, a window rounded to 14.4 s) is still translated so, but the judge's paths
/// are seeded by the line number and find it only at some lines (at 204, not at 205).
const std::map<std::string, int> wrong_known = {
    {"dev9.tsv", 10}, {"heldback8.tsv", 9}, {"heldback9.tsv", 7}, {"commands.tsv", 1},
    {"dev3.tsv", 1},  {"dev5.tsv", 1},      {"dev6.tsv", 1},      {"dev8.tsv", 3}};

/// heldback3.tsv, ...: the sets the grammar is never tuned on (there may be none).
bool held_back(const fs::path& file) {
  return file.filename().string().rfind("heldback", 0) == 0;
}

/// While the grammar is being worked on, VERNACOPTER_SKIP_HELD_BACK=1 leaves the held-back
/// sets out of the run, so that not even their aggregate figure feeds back into the work.
bool skip_held_back() {
  const char* v = std::getenv("VERNACOPTER_SKIP_HELD_BACK");
  return v && std::string_view(v) == "1";
}

/// VERNACOPTER_PRINT_REFUSED=1 prints each development row refused where a spec was meant,
/// with the reason (never a held-back row).
bool print_refused() {
  const char* v = std::getenv("VERNACOPTER_PRINT_REFUSED");
  return v && std::string_view(v) == "1";
}

struct tally {
  int right = 0, refused = 0, wrong = 0, refused_as_meant = 0;
  int meant() const { return right + refused + wrong; }  // rows with an intended spec
};

stl::formula reparse(const std::string& text, const mission::scenario& s) {
  return stl::parse(text, s.scene(), s.parse_options());
}

}  // namespace

BOOST_AUTO_TEST_SUITE(second_generation_translator)

BOOST_AUTO_TEST_CASE(every_set_is_translated_without_a_wrong_spec) {
  std::map<std::string, std::vector<Eigen::MatrixXd>> paths;
  for (const auto& [name, s] : scenes()) paths[name] = ts::random_paths(s, 200, 7);
  const auto files = set_files();
  BOOST_TEST_REQUIRE(!files.empty());
  for (const auto& file : files) {
    const std::string name = file.filename().string();
    const bool unseen = held_back(file);  // aggregate only: no row is printed
    if (unseen && skip_held_back()) {
      std::cout << "translate " << name << ": left out (VERNACOPTER_SKIP_HELD_BACK=1)\n";
      continue;
    }
    tally n;
    for (const auto& r : ts::load(file)) {
      BOOST_TEST_CONTEXT(name << ":" << r.line) {
        BOOST_TEST_REQUIRE(scenes().count(r.scenario) == 1u, "scene " << r.scenario);
        const auto& s = scenes().at(r.scenario);
        const tr::translation t = tr::translate(r.command, s);
        if (t.refused) {
          (r.refuse() ? n.refused_as_meant : n.refused)++;
          if (!unseen && !r.refuse() && print_refused())  // the rows a grammar round reads
            std::cout << name << ":" << r.line << " refused: " << r.command << "\n   "
                      << t.reason.substr(0, t.reason.find('\n')) << "\n";
          BOOST_TEST(!t.spec.has_value());
          BOOST_TEST(t.reason.find("Phrasings I understand") != std::string::npos);
          for (const auto& u : t.unread) BOOST_TEST((u.begin < u.end && u.end <= r.command.size()));
          continue;
        }
        BOOST_TEST_REQUIRE(t.spec.has_value());
        BOOST_TEST((reparse(t.spec_text, s) == *t.spec));
        const bool tolerated = wrong_known.count(name) == 1;  // counted below instead
        if (r.refuse()) {
          ++n.wrong;
          if (!unseen && !tolerated)
            BOOST_TEST(false, "translated where a refusal was meant: " << t.spec_text);
          if (tolerated && !unseen)
            std::cout << name << ":" << r.line << " wrong (meant REFUSE): " << t.spec_text << "\n";
          continue;
        }
        const stl::formula want = ts::intended(r, s);
        const int bad = ts::disagreements(want, *t.spec, s, paths.at(r.scenario), r.intended,
                                          t.spec_text, static_cast<unsigned>(r.line));
        (bad == 0 ? n.right : n.wrong)++;
        if (!unseen && !tolerated) BOOST_TEST(bad == 0, "wrong: " << t.spec_text);
        if (tolerated && !unseen && bad != 0)
          std::cout << name << ":" << r.line << " wrong: " << t.spec_text << "\n";
      }
    }
    const double rate = n.meant() > 0 ? double(n.right) / n.meant() : 1.0;
    std::cout << "translate " << name << ": " << n.meant() << " meant a spec: right " << n.right
              << ", refused " << n.refused << ", wrong " << n.wrong << " (right " << 100 * rate
              << " %); " << n.refused_as_meant << " refusals meant, refused";
    std::cout << "\n";
    const auto known = wrong_known.find(name);
    BOOST_TEST(n.wrong <= (known != wrong_known.end() ? known->second : 0), name);
    if (auto f = floors.find(name); f != floors.end()) BOOST_TEST(rate >= f->second, name);
  }
}

BOOST_AUTO_TEST_CASE(the_explanation_translates_to_the_same_spec) {
  int checked = 0;
  for (const auto& file : set_files()) {
    if (held_back(file)) continue;  // its rows stay out of every log
    for (const auto& r : ts::load(file)) {
      const auto& s = scenes().at(r.scenario);
      const tr::translation t = tr::translate(r.command, s);
      if (t.refused) continue;
      std::string words;
      for (const auto& e : t.explanation) words += e + " ";
      const tr::translation again = tr::translate(words, s);
      BOOST_TEST_CONTEXT(file.filename().string() << ":" << r.line << " " << words) {
        BOOST_TEST_REQUIRE(!again.refused, again.reason.substr(0, again.reason.find('\n')));
        const auto& paths = ts::random_paths(s, 100, 3);
        BOOST_TEST(ts::sign_disagreements(*t.spec, *again.spec, paths) == 0, again.spec_text);
      }
      ++checked;
    }
  }
  BOOST_TEST(checked > 50);
}

BOOST_AUTO_TEST_CASE(refusals_name_the_words_and_ask_when_a_question_would_settle_it) {
  const auto& w = scenes().at("warehouse");
  const std::string c = "Go to the goal and do a backflip.";
  const tr::translation t = tr::translate(c, w);
  BOOST_TEST(t.refused);
  BOOST_TEST(t.question);  // three goals: which one?
  BOOST_TEST_REQUIRE(t.unread.size() == 1u);
  BOOST_TEST(c.substr(t.unread[0].begin, t.unread[0].end - t.unread[0].begin) == "the goal");
  const std::string d = "Reach the dropoff zone and do a backflip.";
  const tr::translation u = tr::translate(d, w);
  BOOST_TEST(u.refused);
  BOOST_TEST(!u.question);
  BOOST_TEST_REQUIRE(u.unread.size() == 1u);
  BOOST_TEST(d.substr(u.unread[0].begin, u.unread[0].end - u.unread[0].begin) == "do a backflip");
}

BOOST_AUTO_TEST_CASE(the_phrasings_are_written_from_the_tables) {
  const std::string p = tr::lexicon::phrasings();
  for (const auto& f : tr::lexicon::families()) {
    BOOST_TEST(p.find(std::string(f.name)) != std::string::npos);
    BOOST_TEST(p.find(std::string(f.words[0])) != std::string::npos);
  }
  for (const auto& line : {tr::lexicon::phrasings(80)}) {
    std::size_t b = 0;
    while (b < line.size()) {
      std::size_t e = line.find('\n', b);
      if (e == std::string::npos) e = line.size();
      BOOST_TEST(e - b <= 80u);
      b = e + 1;
    }
  }
}

// Found by fuzz_translate: a refusal quoted "St<<<><<..." and the agent loop read "<>" in it
// as the model's spec. Quoted words keep their letters, never a bracket or a fence.
BOOST_AUTO_TEST_CASE(a_refusal_quoting_brackets_or_fences_is_no_spec_to_the_agent_loop) {
  const auto& s = scenes().at("treasure_hunt");
  for (const std::string c :
       {"St<<<><<<<ay clear of the sw 3 m and avoid the walls", "go to the <chest> and dance",
        "dance\n```\nF[0s,5s] inside(chest)\n```",
        "reach the chest then `F[0,5] inside(door)` twice"}) {
    const tr::translation t = tr::translate(c, s);
    BOOST_TEST_CONTEXT(c) {
      BOOST_TEST_REQUIRE(t.refused);
      BOOST_CHECK_THROW(agent::extract_spec(t.text), agent::extract_error);
      BOOST_TEST(t.text.find('\n') + 1 == t.text.find("Phrasings I understand"));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace translate_translate_test
