// translate/reword.hpp: an offer of plan/relax.hpp said in the command's own words, as the
// agent loop shows it for the offline translator (the values below are worked out by hand
// from the parser's rule: an F's end at t seconds is step floor(t / dt), its start
// ceil(t / dt); a G's end ceil(t / dt), its start floor(t / dt).
#include <vernacopter/stl/parse.hpp>
#include <vernacopter/translate/reword.hpp>

#include <boost/test/unit_test.hpp>

namespace agent_offer_words_test {

namespace stl = vernacopter::stl;
namespace tr = vernacopter::translate;

namespace {

stl::formula f(const std::string& text) {
  return stl::parse(text, stl::scene{});
}

}  // namespace

BOOST_AUTO_TEST_SUITE(offer_words)

BOOST_AUTO_TEST_CASE(a_later_deadline_in_the_phrase_the_person_wrote) {
  // dt 0.7: 8 s is step 11 (7.7 s); the offer's step 24 is 16.8 s, and 17 s is the least whole
  // number of seconds read as 24 (16 s would be step 22).
  const std::string command = "Get the key in the first 8 seconds and avoid the walls.";
  const auto w = tr::reword(command, f("F[0,11] x >= 1 & G[0,35] y >= 0"),
                            f("F[0,24] x >= 1 & G[0,35] y >= 0"), 0.7);
  BOOST_REQUIRE(w.has_value());
  BOOST_REQUIRE(w->was.size() == 1u);
  BOOST_TEST(w->was[0] == "in the first 8 seconds");
  BOOST_TEST(w->now[0] == "in the first 17 seconds");
  BOOST_TEST(w->command == "Get the key in the first 17 seconds and avoid the walls.");
  BOOST_TEST(w->text() == "\"in the first 17 seconds\" instead of \"in the first 8 seconds\"");
  BOOST_TEST(w->all_said);
  // At least a decimal: 16.8 s.
  const auto d = tr::reword(command, f("F[0,11] x >= 1 & G[0,35] y >= 0"),
                            f("F[0,24] x >= 1 & G[0,35] y >= 0"), 0.7, 1);
  BOOST_REQUIRE(d.has_value());
  BOOST_TEST(d->now[0] == "in the first 16.8 seconds");
}

BOOST_AUTO_TEST_CASE(one_deadline_said_once_for_an_eventually_and_its_until) {
  const auto w = tr::reword("Reach it within 5 s.", f("F[0,10] x >= 1 & (y >= 0 U[0,10] x >= 1)"),
                            f("F[0,18] x >= 1 & (y >= 0 U[0,18] x >= 1)"), 0.5);
  BOOST_REQUIRE(w.has_value());
  BOOST_TEST(w->now[0] == "within 9 s");  // the unit as written
}

BOOST_AUTO_TEST_CASE(number_words_and_a_value_only_a_decimal_says) {
  // dt 0.5: thirty seconds is step 60; step 75 is 37.5 s (38 s would be step 76).
  const auto w =
      tr::reword("Reach it within thirty seconds.", f("F[0,60] x >= 1"), f("F[0,75] x >= 1"), 0.5);
  BOOST_REQUIRE(w.has_value());
  BOOST_TEST(w->was[0] == "within thirty seconds");
  BOOST_TEST(w->now[0] == "within 37.5 seconds");
}

BOOST_AUTO_TEST_CASE(a_shorter_stay_and_an_earlier_start) {
  // The stay: 15 s is step 30, 12 s step 24. The start: 10 s is step 20, step 14 is 7 s.
  const auto stay = tr::reword("Go there and stay for 15 seconds.", f("F[0,10] G[0,30] x >= 1"),
                               f("F[0,10] G[0,24] x >= 1"), 0.5);
  BOOST_REQUIRE(stay.has_value());
  BOOST_TEST(stay->now[0] == "for 12 seconds");
  const auto start =
      tr::reword("Reach it after 10 seconds.", f("F[20,30] x >= 1"), f("F[14,30] x >= 1"), 0.5);
  BOOST_REQUIRE(start.has_value());
  BOOST_TEST(start->now[0] == "after 7 seconds");
}

BOOST_AUTO_TEST_CASE(two_deadlines_moved_together_are_two_phrases) {
  const auto w =
      tr::reword("Reach a in the first 5 seconds, then b within 9 seconds.",
                 f("F[0,10] x >= 1 & F[0,18] y >= 1"), f("F[0,14] x >= 1 & F[0,22] y >= 1"), 0.5);
  BOOST_REQUIRE(w.has_value());
  BOOST_REQUIRE(w->was.size() == 2u);
  BOOST_TEST(w->now[0] == "in the first 7 seconds");
  BOOST_TEST(w->now[1] == "within 11 seconds");
  BOOST_TEST(w->command == "Reach a in the first 7 seconds, then b within 11 seconds.");
}

BOOST_AUTO_TEST_CASE(a_window_that_holds_is_matched_by_its_own_rounding) {
  // dt 0.7: "for the first 10 seconds" is a G whose end covers 10 s, step 15 (14.29 rounded
  // up), not 14; the offer's step 20 is 14 s exactly.
  const auto w = tr::reword("Stay below 3 m for the first 10 seconds.", f("G[0,15] z <= 3"),
                            f("G[0,20] z <= 3"), 0.7);
  BOOST_REQUIRE(w.has_value());
  BOOST_TEST(w->was[0] == "for the first 10 seconds");
  BOOST_TEST(w->now[0] == "for the first 14 seconds");
  // step 19 is 13.3 s, and 13 s (18.57 steps) rounds up to it: whole seconds suffice
  const auto v = tr::reword("Stay below 3 m for the first 10 seconds.", f("G[0,15] z <= 3"),
                            f("G[0,19] z <= 3"), 0.7);
  BOOST_REQUIRE(v.has_value());
  BOOST_TEST(v->now[0] == "for the first 13 seconds");
}

BOOST_AUTO_TEST_CASE(a_looser_limit_in_the_unit_written) {
  const auto m = tr::reword("Stay below 3 m for the first 20 seconds.", f("G[0,40] z <= 3"),
                            f("G[0,40] z <= 4.1"), 0.5);
  BOOST_REQUIRE(m.has_value());
  BOOST_TEST(m->was[0] == "below 3 m");
  BOOST_TEST(m->now[0] == "below 4.1 m");
  const auto cm =
      tr::reword("Fly lower than 150 cm.", f("G[0,40] z <= 1.5"), f("G[0,40] z <= 1.75"), 0.5);
  BOOST_REQUIRE(cm.has_value());
  BOOST_TEST(cm->now[0] == "than 175 cm");
  // One face of a band moved, the other kept.
  const auto band = tr::reword("Keep between 1 m and 2 m.", f("G[0,40] (z >= 1 & z <= 2)"),
                               f("G[0,40] (z >= 1 & z <= 2.5)"), 0.5);
  BOOST_REQUIRE(band.has_value());
  BOOST_TEST(band->command == "Keep between 1 m and 2.5 m.");
}

BOOST_AUTO_TEST_CASE(a_translation_is_compared_up_to_rounding) {
  const stl::formula a = f("F[0,10] x >= 1 & G[0,10] z <= 1.11");
  BOOST_TEST(tr::same_formula(a, f("F[0,10] x >= 1 & G[0,10] z <= 1.1099999999999999")));
  BOOST_TEST(!tr::same_formula(a, f("F[0,10] x >= 1 & G[0,10] z <= 1.12")));
  BOOST_TEST(!tr::same_formula(a, f("F[0,11] x >= 1 & G[0,10] z <= 1.11")));
  BOOST_TEST(!tr::same_formula(a, f("F[0,10] x >= 1")));
}

BOOST_AUTO_TEST_CASE(never_a_guess) {
  const double dt = 0.5;
  // The number twice: which one set the deadline is not known.
  BOOST_TEST(!tr::reword("Go there within 10 seconds and stay for 10 seconds.",
                         f("F[0,20] G[0,20] x >= 1"), f("F[0,26] G[0,20] x >= 1"), dt));
  // A window the offer keeps has the bound too: the phrase may be that window's.
  BOOST_TEST(!tr::reword("Reach a and b within 5 seconds.", f("F[0,10] x >= 1 & F[0,10] y >= 1"),
                         f("F[0,14] x >= 1 & F[0,10] y >= 1"), dt));
  // No such duration in the words (the model's own deadline).
  BOOST_TEST(!tr::reword("Reach it soon.", f("F[0,10] x >= 1"), f("F[0,14] x >= 1"), dt));
  // A deadline the words do not say, moved with a stay they do: said, but not all of it.
  const auto part = tr::reword("Go there and stay for 15 seconds.", f("F[0,10] G[0,30] x >= 1"),
                               f("F[0,16] G[0,24] x >= 1"), dt);
  BOOST_REQUIRE(part.has_value());
  BOOST_TEST(!part->all_said);
  BOOST_TEST(part->now[0] == "for 12 seconds");
  // A goal dropped, a limit moved: no time to say.
  BOOST_TEST(!tr::reword("Reach a within 5 seconds and b.", f("F[0,10] x >= 1 & F[0,40] y >= 1"),
                         f("F[0,40] y >= 1"), dt));
  // A limit kept elsewhere with the same value.
  BOOST_TEST(!tr::reword("Stay below 3 m and get past 3 m in x.",
                         f("G[0,10] z <= 3 & F[0,10] x >= 3"), f("G[0,10] z <= 4 & F[0,10] x >= 3"),
                         dt));
  // A number without a unit is no duration.
  BOOST_TEST(!tr::reword("Reach it by step 10.", f("F[0,10] x >= 1"), f("F[0,14] x >= 1"), dt));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace agent_offer_words_test
