#include <vernacopter/mission/scenario_json.hpp>
#include <vernacopter/viz/svg.hpp>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <sstream>

namespace viz_svg_test {

namespace vp = vernacopter::plan;
namespace vz = vernacopter::viz;
namespace pt = boost::property_tree;

namespace {

vp::scenario small_scene() {
  vp::scenario s;
  s.name = "small";
  s.title = "Small & <simple>";
  s.workspace = {-2, 2, -1, 3, 0, 2};
  s.objects = {{"goal", vp::role::goal, {1, 2, 2, 3, 0, 1}},
               {"wall", vp::role::obstacle, {-1, 0, 0, 1, 0, 2}},
               {"room", vp::role::bounds, {-2, 2, -1, 3, 0, 1.5}}};
  return s;
}

/// Every element named `tag` below `node`, depth first.
void collect(const pt::ptree& node, const std::string& tag, std::vector<const pt::ptree*>& out) {
  for (const auto& [name, child] : node) {
    if (name == tag) out.push_back(&child);
    collect(child, tag, out);
  }
}

std::vector<const pt::ptree*> elements(const pt::ptree& doc, const std::string& tag) {
  std::vector<const pt::ptree*> out;
  collect(doc, tag, out);
  return out;
}

double attr(const pt::ptree* e, const std::string& a) {
  // Read as text: get<double> trips g++'s -Wmaybe-uninitialized inside Boost.Optional.
  return std::stod(e->get<std::string>("<xmlattr>." + a));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(svg)

BOOST_AUTO_TEST_CASE(well_formed_with_scene_path_and_legend) {
  const auto s = small_scene();
  vp::path p{{0, {-1.5, -0.5, 0.5}}, {0.7, {0.5, 1.5, 1}}, {1.4, {1.5, 2.5, 0.5}}};
  vz::svg_options opt;
  opt.pixels_per_meter = 50;
  const std::string text = vz::render_svg(s, p, opt);
  std::istringstream in(text);
  pt::ptree doc;
  BOOST_REQUIRE_NO_THROW(pt::read_xml(in, doc));  // well-formed XML, escaping included
  BOOST_TEST(text.find("Small &amp; &lt;simple&gt;") != std::string::npos);

  // Two views: a polyline each, with one point per waypoint.
  auto lines = elements(doc, "polyline");
  BOOST_REQUIRE(lines.size() == 2u);
  std::istringstream pts(lines[0]->get<std::string>("<xmlattr>.points"));
  int count = 0;
  std::string tok;
  while (pts >> tok) ++count;
  BOOST_TEST(count == 3);

  // Independent mapping of the top view: plot area from (64, 64), 50 px/m, y up, so
  // waypoint 0 at (-1.5, -0.5) is at (64 + 0.5·50, 64 + (3 + 0.5)·50) = (89, 239).
  std::istringstream first(lines[0]->get<std::string>("<xmlattr>.points"));
  std::string p0;
  first >> p0;
  BOOST_TEST(p0 == "89,239");
  // Side view starts 84 px right of the top view's 200 px width; z = 0.5 of [0, 2] is
  // 64 + 1.5·50 = 139.
  std::istringstream second(lines[1]->get<std::string>("<xmlattr>.points"));
  second >> p0;
  BOOST_TEST(p0 == std::to_string(64 + 200 + 84 + 25) + ",139");

  // The goal's top-view rectangle: x 1..2, y 2..3 → left 64 + 3·50, top 64 + 0·50, 50 × 50.
  bool goal_rect = false;
  for (const auto* r : elements(doc, "rect"))
    if (r->get<std::string>("title", "") == "goal (goal)" && attr(r, "x") == 214 &&
        attr(r, "y") == 64 && attr(r, "width") == 50 && attr(r, "height") == 50)
      goal_rect = true;
  BOOST_TEST(goal_rect);

  // Legend names the roles present and the path.
  for (const char* label : {"goal", "obstacle", "bounds", "plan", "start", "end"})
    BOOST_TEST(text.find(std::string("class=\"legend\">") + label + "<") != std::string::npos,
               "legend entry " << label);
  BOOST_TEST(text.find("class=\"legend\">key<") == std::string::npos);
  // Axis titles and at least the tick label for 0 in each view.
  BOOST_TEST(text.find(">x [m]<") != std::string::npos);
  BOOST_TEST(text.find(">y [m]<") != std::string::npos);
  BOOST_TEST(text.find(">z [m]<") != std::string::npos);
  BOOST_TEST(text.find("class=\"tick\">0<") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(scene_only_and_several_paths) {
  const auto s = small_scene();
  std::string none = vz::render_svg(s, std::vector<vz::labelled_path>{});
  BOOST_TEST(none.find("<polyline") == std::string::npos);
  vp::path a{{0, {0, 0, 0.5}}, {1, {1, 1, 0.5}}};
  vp::path b{{0, {0, 0, 0.5}}, {1, {1, 2, 0.5}}};
  std::string two = vz::render_svg(s, {{&a, "plan", "#1f5fbf"}, {&b, "flight \"sim\"", "#d62728"}});
  std::istringstream in(two);
  pt::ptree doc;
  BOOST_REQUIRE_NO_THROW(pt::read_xml(in, doc));
  BOOST_TEST(elements(doc, "polyline").size() == 4u);
  BOOST_TEST(two.find("flight &quot;sim&quot;") != std::string::npos);
  BOOST_CHECK_THROW(vz::render_svg(s, a, vz::svg_options{-1, "", true, true}),
                    std::invalid_argument);
}

// The size a nesting picture reads (flight_svg.hpp) is the document's own, to its two decimals.
BOOST_AUTO_TEST_CASE(scene_svg_reports_the_size_its_root_element_has) {
  const auto s = small_scene();
  vz::svg_options opt;
  opt.pixels_per_meter = 37;  // a scale whose sizes are not whole pixels
  const vz::svg_document d = vz::scene_svg(s, {}, opt);
  BOOST_TEST(d.text == vz::render_svg(s, std::vector<vz::labelled_path>{}, opt));
  std::istringstream in(d.text);
  pt::ptree doc;
  BOOST_REQUIRE_NO_THROW(pt::read_xml(in, doc));
  const auto root = elements(doc, "svg");
  BOOST_REQUIRE(!root.empty());
  BOOST_TEST(attr(root[0], "width") == d.width, boost::test_tools::tolerance(0.005 / d.width));
  BOOST_TEST(attr(root[0], "height") == d.height, boost::test_tools::tolerance(0.005 / d.height));
  BOOST_TEST(d.width > 37 * 4);  // both views side by side: wider than the workspace's 4 m
}

// Issue 14: a control character in a scenario title made the SVG invalid XML (XML 1.0 allows
// none but tab, LF and CR, not even as a character reference).
BOOST_AUTO_TEST_CASE(control_characters_are_dropped) {
  auto s = small_scene();
  s.title = std::string(
                "a\x01"
                "b\x1F"
                "c\x7F") +
            '\0' + "d & e";  // (split: \x01b is one escape)
  const std::string svg = vz::render_svg(s, std::vector<vz::labelled_path>{});
  for (char c : svg) {
    const auto u = static_cast<unsigned char>(c);
    BOOST_TEST_REQUIRE(((u >= 0x20 && u != 0x7F) || c == '\t' || c == '\n' || c == '\r'));
  }
  BOOST_TEST(svg.find("abcd &amp; e") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(paper_scenes_render_and_write) {
  const auto dir = std::filesystem::path(VERNACOPTER_SHARE_DIR) / "scenarios";
  for (const char* name : {"reach_avoid", "treasure_hunt"}) {
    auto s = vp::load_scenario(dir / (std::string(name) + ".json"));
    vp::path p{{0, s.start}};
    const auto file =
        std::filesystem::temp_directory_path() / ("vernacopter-h7-" + std::string(name) + ".svg");
    vz::write_svg(file, s, {{&p, "plan", "#1f5fbf"}});
    pt::ptree doc;
    BOOST_REQUIRE_NO_THROW(pt::read_xml(file.string(), doc));
    // Every object drawn in both views (plus the plot frames and legend swatches).
    std::size_t titled = 0;
    for (const auto* r : elements(doc, "rect")) titled += r->count("title") ? 1 : 0;
    BOOST_TEST(titled == 2 * s.objects.size() + 2);  // + the end marker in each view
    std::filesystem::remove(file);
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace viz_svg_test
