// stl/scene.hpp: lookup by name and by alias, and what add() refuses.
#include <vernacopter/stl/scene.hpp>

#include <boost/test/unit_test.hpp>
#include <stdexcept>

namespace stl_scene_test {

namespace stl = vernacopter::stl;

BOOST_AUTO_TEST_SUITE(scene)

BOOST_AUTO_TEST_CASE(an_alias_finds_the_box_the_name_finds) {
  stl::scene s{{"goal", {0, 1, 0, 1, 0, 1}, {}}, {"bounds", {-5, 5, -5, 5, 0, 3}, {"region"}}};
  BOOST_TEST(s.find("region") == s.find("bounds"));
  BOOST_TEST(s.find("region")->xmax == 5.0);
  BOOST_TEST(s.find("Region") == nullptr);  // case-sensitive, as names are
  BOOST_TEST(s.contains("goal"));
  // Suggestions and the name list are of names, not aliases.
  BOOST_TEST(s.names().size() == 2u);
  BOOST_TEST(s.closest("regoin").empty());
}

BOOST_AUTO_TEST_CASE(add_refuses_a_name_or_alias_taken_or_empty) {
  stl::scene s;
  s.add("goal", {0, 1, 0, 1, 0, 1}, {"target"});
  const stl::box b{2, 3, 2, 3, 0, 1};
  BOOST_CHECK_THROW(s.add("target", b), std::invalid_argument);
  BOOST_CHECK_THROW(s.add("wall", b, {"goal"}), std::invalid_argument);
  BOOST_CHECK_THROW(s.add("wall", b, {"wall"}), std::invalid_argument);
  BOOST_CHECK_THROW(s.add("wall", b, {"w", "w"}), std::invalid_argument);
  BOOST_CHECK_THROW(s.add("wall", b, {""}), std::invalid_argument);
  BOOST_CHECK_THROW(s.add("wall", {3, 2, 2, 3, 0, 1}), std::invalid_argument);
  BOOST_TEST(s.size() == 1u);  // nothing half-added
  s.add("wall", b, {"w"});
  BOOST_TEST(s.find("w")->xmin == 2.0);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace stl_scene_test
