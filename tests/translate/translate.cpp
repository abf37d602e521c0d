// The second-generation translator (include/vernacopter/translate/) over every test set in
// tests/data/translate/*.tsv and every scene in share/scenarios: right / refused / wrong per
// file (wrong: a translation whose behaviour differs from the intended spec on random paths,
// a translation where a refusal was intended without a diagnosis that the task cannot be flown,
// or such a diagnosis where a spec was intended). It fails on any wrong, and on a right-rate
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
    {"commands.tsv", 0.99},
    {"dev.tsv", 0.98},
    {"dev2.tsv", 0.98},
    {"dev3.tsv", 0.97},
    {"dev4.tsv", 0.96},
    {"dev5.tsv", 0.94},
    {"dev6.tsv", 0.96},
    {"families.tsv", 1.0},
    {"dev7.tsv", 0.94},
    {"families_words.tsv", 1.0},
    {"dev8.tsv", 0.69},
    {"dev9.tsv", 0.84},
    {"rules_order.tsv", 1.0},
    {"rules_times.tsv", 0.96},
    {"rules_terse.tsv", 1.0},
    {"rules_context.tsv", 0.86},
    {"rules_holds.tsv", 1.0},
    {"rules_speech.tsv", 1.0},
    {"rules_feasible.tsv", 1.0},
    {"rules_structure.tsv", 1.0},
    // heldback8.tsv and heldback9.tsv until 2026-12-25 late (see wrong_known)
    {"dev10.tsv", 0.90},
    {"dev11.tsv", 0.82},
    // measured once in aggregate after the rounds of 2026-12-25 night (see wrong_known)
    {"heldback10.tsv", 0.44},
    {"heldback11.tsv", 0.23}};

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
/// now. heldback10.tsv (h34w10, blind, 2c335c5) measured once in aggregate before the rounds that
/// followed it: 66 / 100 / 3 of 169. The order round h34o (steps "A and B, then C", a group's
/// "in this order:" list, a verb of passing after a comma, "before that" chained, "then" before
/// a stay; lists with commas alone and an unordered pass asked), the time round h34n (a stay
/// rounded short, orders read from two timed clauses, a deadline read as an avoidance's window,
/// orders into a door written as avoidances of it), the terse round h34c on dev9.tsv and h34f (a
/// finish said after an order word is a step too: "X, then land on Y"; nine intents written
/// unordered against the convention corrected) took them to the counts below. dev9.tsv's are
/// REFUSE rows whose goals the geometry makes unreachable (a way round walls too long for the
/// deadline, racks or walls grown by a margin closing the aisle), which no check of the
/// translator sees yet. The judge's paths are seeded by the line number, so a count can move
/// when lines move. Four REFUSE rows of dev9.tsv and commands.tsv:54 ask for a goal too far for
/// its deadline: the words are clear and the planner proves the spec infeasible and offers the
/// nearest plan (the relax flow), so the translator does not refuse them; since h35x it gives
/// the spec with a diagnosis (translate/feasibility.hpp), which a REFUSE row counts as right,
/// and so do dev9.tsv:105/189 and dev10.tsv:108/185 (goals walled off or a way round too long).
/// dev9.tsv:167 stays: its racks grown by 1 m leave a crack of zero width (robustness 0 on it),
/// which the diagnosis, sound, leaves open. After these rounds the held-back sets measured, once in
/// aggregate, heldback8.tsv 127 / 37 / 8 of 172, heldback9.tsv 97 / 74 / 3 of 174 and
/// heldback10.tsv 70 / 96 / 3 of 169. heldback8.tsv and heldback9.tsv were then retired as
/// dev10.tsv and dev11.tsv (measured four and three times) so that their wrongs and refusals can be
/// read. The holds round h35h corrected dev8.tsv:93 and dev10.tsv:31, 56 and 200 to the
/// conventions their headers adopt ("then finish at": one until per step; "reach Y without X":
/// until Y). heldback11.tsv (h35w11, blind, committed alone) measured 31 / 132 / 6 of 169 before
/// the rounds of that night (h35s, h35h, h35o, h35x on dev10.tsv and dev11.tsv), and after them,
/// once in aggregate, heldback10.tsv 75 / 91 / 3 and heldback11.tsv 39 / 123 / 7 of 169 each.
const std::map<std::string, int> wrong_known = {{"dev9.tsv", 1},
                                                {"dev10.tsv", 4},
                                                {"dev11.tsv", 1},
                                                {"heldback10.tsv", 3},
                                                {"heldback11.tsv", 7}};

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
  int right = 0, refused = 0, wrong = 0, refused_as_meant = 0, diagnosed_as_meant = 0;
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
        // A REFUSE row asks that the task not be flown: a spec the translator diagnoses as
        // infeasible says so before any plan (the planner then offers the nearest one).
        if (r.refuse() && t.infeasible) {
          ++n.diagnosed_as_meant;
          continue;
        }
        // A diagnosis of a task meant to fly (check_set.py proves each intent feasible) is a
        // false alarm: wrong.
        if (t.infeasible) {
          ++n.wrong;
          if (!unseen) BOOST_TEST(false, "diagnosed infeasible: " << *t.infeasible);
          continue;
        }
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
    if (n.diagnosed_as_meant > 0)
      std::cout << ", " << n.diagnosed_as_meant << " diagnosed infeasible";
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

// outside(X) (the box grown by the tolerance t) and !inside(X) (not in the box shrunk by it)
// differ on the band of width 2t round X's faces: for a point whose signed distance to the box
// is e (negative inside), outside(X) has robustness e − t and !inside(X) e + t. An order into
// a place ("the key, then the door") says "not yet in it", !inside; only words that avoid the
// door keep it clear. The judge's sign test sees the difference: it is one of meaning.
BOOST_AUTO_TEST_CASE(an_order_into_a_door_is_not_yet_in_it_and_an_avoidance_keeps_it_clear) {
  const auto& s = scenes().at("treasure_hunt");
  const stl::box door = s.objects[2].box;  // x 0 to 0.5, y -2.5 to -1, z 0 to 2.5
  BOOST_TEST_REQUIRE(s.objects[2].name == "door");
  const stl::formula out(stl::outside(door, 0.1)), not_in(!stl::formula(stl::inside(door, 0.1)));
  auto at = [](double x, double y, double z) {
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(6, 1);
    p(0, 0) = x;
    p(1, 0) = y;
    p(2, 0) = z;
    return p;
  };
  // 0.05 m outside the face x = 0.5 (e = 0.05), 0.05 m inside it (e = −0.05), 0.3 m outside,
  // and the middle of the door (nearest face 0.25 m away: e = −0.25)
  BOOST_TEST(stl::robustness(out, at(0.55, -1.75, 1.25)) == -0.05,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(stl::robustness(not_in, at(0.55, -1.75, 1.25)) == 0.15,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(stl::robustness(out, at(0.45, -1.75, 1.25)) == -0.15,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(stl::robustness(not_in, at(0.45, -1.75, 1.25)) == 0.05,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(stl::robustness(out, at(0.8, -1.75, 1.25)) == 0.2, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(stl::robustness(not_in, at(0.8, -1.75, 1.25)) == 0.4,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(stl::robustness(out, at(0.25, -1.75, 1.25)) == -0.35,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(stl::robustness(not_in, at(0.25, -1.75, 1.25)) == -0.15,
             boost::test_tools::tolerance(1e-9));
  // A flight that waits 0.05 m from the door's face, then goes to the key: "key, then door"
  // allows it (the door not yet entered), "keep out of the door until the key" does not.
  const int n = s.steps();
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(6, n + 1);
  for (int k = 0; k <= n; ++k) {
    const bool waiting = k < 10;
    x(0, k) = waiting ? 0.55 : 4.25;
    x(1, k) = waiting ? -1.75 : 4.25;
    x(2, k) = waiting ? 1.25 : 1.5;
  }
  const stl::formula key(stl::inside(s.objects[0].box, 0.1));
  BOOST_TEST_REQUIRE(s.objects[0].name == "door_key");
  const stl::formula order = stl::until(not_in, key, 0, n), avoid = stl::until(out, key, 0, n);
  BOOST_TEST(stl::robustness(order, x) == 0.15, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(stl::robustness(avoid, x) == -0.05, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(ts::sign_disagreements(order, avoid, {x}) == 1);
  // What the translator writes for each.
  const tr::translation o = tr::translate("get the key, then go through the door", s);
  BOOST_TEST_REQUIRE(!o.refused);
  BOOST_TEST(o.spec_text.find("!inside(door) U") != std::string::npos, o.spec_text);
  BOOST_TEST(o.spec_text.find("outside(door)") == std::string::npos, o.spec_text);
  const tr::translation a = tr::translate("stay out of the door until you have the key", s);
  BOOST_TEST_REQUIRE(!a.refused);
  BOOST_TEST(a.spec_text == "outside(door) U[0s,70s] inside(door_key)");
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

/// Context said around a task is skipped but said back word for word; context about a place
/// no directive names is a question naming its words, never dropped.
BOOST_AUTO_TEST_CASE(context_is_said_back_and_a_place_it_names_alone_is_asked_about) {
  const auto& depot = scenes().at("depot");
  const std::string c = "Go to pad C, but keep half a metre from the crate, the lid is loose.";
  const tr::translation t = tr::translate(c, depot);
  BOOST_TEST_REQUIRE(!t.refused, t.reason);
  BOOST_TEST_REQUIRE(t.context.size() == 1u);
  BOOST_TEST(c.substr(t.context[0].begin, t.context[0].end - t.context[0].begin) ==
             "the lid is loose");
  BOOST_TEST(t.text.find("Context, not read as a task: 'the lid is loose'") != std::string::npos);
  const std::string n = "Pillar 1 is in the way. Go to pad E within 50 seconds.";
  const tr::translation q = tr::translate(n, depot);
  BOOST_TEST(q.refused);
  BOOST_TEST(q.question);
  BOOST_TEST_REQUIRE(q.unread.size() == 1u);
  BOOST_TEST(n.substr(q.unread[0].begin, q.unread[0].end - q.unread[0].begin) ==
             "Pillar 1 is in the way");
  // the directive after "so" is read, and "it" is the place the context was about
  const tr::translation a =
      tr::translate("Pillar 1 is in the way, so do not hit it. Go to pad E.", depot);
  BOOST_TEST_REQUIRE(!a.refused, a.reason);
  BOOST_TEST(a.spec_text.find("outside(pillar_1)") != std::string::npos, a.spec_text);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace translate_translate_test
