// text/names.hpp: one {enum, name} table gives both directions; a missing value or name is
// empty or nothing, never another entry's.
#include <vernacopter/text/names.hpp>

#include <boost/test/unit_test.hpp>

#include <string>

namespace text_names_test {

namespace text = vernacopter::text;

enum class colour { red, green, blue, unnamed };

constexpr text::name_table<colour, 3> colour_names{
    {{colour::red, "red"}, {colour::green, "green"}, {colour::blue, "blue"}}};

BOOST_AUTO_TEST_SUITE(text_names)

BOOST_AUTO_TEST_CASE(both_directions_from_one_table) {
  BOOST_TEST(text::name_of(colour_names, colour::green) == "green");
  BOOST_TEST(text::name_of(colour_names, colour::blue) == "blue");
  BOOST_TEST((text::parse_name(colour_names, "red") == colour::red));
  BOOST_TEST((text::parse_name(colour_names, "blue") == colour::blue));
  static_assert(text::parse_name(colour_names, "green") == colour::green);  // constexpr
  static_assert(text::name_of(colour_names, colour::red) == "red");
}

BOOST_AUTO_TEST_CASE(what_the_table_lacks) {
  BOOST_TEST(text::name_of(colour_names, colour::unnamed).empty());
  BOOST_TEST(!text::parse_name(colour_names, "Red"));  // exact match only
  BOOST_TEST(!text::parse_name(colour_names, "re"));
  BOOST_TEST(!text::parse_name(colour_names, ""));
}

BOOST_AUTO_TEST_CASE(joined_in_table_order) {
  BOOST_TEST(text::joined_names(colour_names) == "red, green, blue");
  BOOST_TEST(text::joined_names(colour_names, " or ") == "red or green or blue");
}

BOOST_AUTO_TEST_CASE(a_sentence_lists_the_names) {
  BOOST_TEST(text::listed_names(colour_names) == "red, green or blue");
  constexpr text::name_table<colour, 2> two{{{colour::red, "red"}, {colour::green, "green"}}};
  BOOST_TEST(text::listed_names(two) == "red or green");
  constexpr text::name_table<colour, 1> one{{{colour::blue, "blue"}}};
  BOOST_TEST(text::listed_names(one) == "blue");
  BOOST_TEST(text::unknown_name(colour_names, "--colour", "Red") ==
             "--colour must be red, green or blue, not 'Red'");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace text_names_test
